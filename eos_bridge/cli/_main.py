"""The ``eos`` command.

``eos run`` runs one episode (design.md §6); ``eos info`` starts the engine and
reports what is loaded; ``eos prolog`` opens an interactive SWI-Prolog top level with
the whole system and the foreign predicates loaded.  Bad usage gets one line on
standard error naming the option, and exit status 2, before anything runs or is
written.
"""

from __future__ import annotations

import argparse
import json
import math
import sys

from .. import __version__
from ..bridge import PrologError, Var, engine, registered
from ..checks.limits import (CENTER_MAX, LENGTH_MAX, LENGTH_MIN, MAX_CYCLES_MAX, RADIUS_MAX,
                             RADIUS_MIN, SEED_MAX, ArgumentError, clip)
from ..checks.paths import Outputs, check_writable_dir, check_writable_file
from ..episode import script
from ..episode.api import check_learned, run_episode, validate_run
from ..episode.calibrations import with_calibration
from ..episode.extensions import load_agents_dirs
from ..episode.overrides import parse_param, validate_overrides
from ..plot.episode import plot_episode
from ..quality.acceptance import merge
from ..stansfield import check_overrides, episode_stansfield, summary_lines
from ..view import write_view
from . import verify as verify_cli
from ._bench import main_bench, main_bench_sweep
from ._calibrate import add_parser as add_calibrate_parser
from ._calibrate import main_calibrate
from ._common import error_line
from ._haptic import add_parser as add_haptic_parser
from ._haptic import main_haptic
from ._jaw import jaw_command
from ._learn import main_learn
from ._reproduce import main_reproduce
from ._sensitivity import add_parser as add_sensitivity_parser
from ._sensitivity import main_sensitivity
from ._stansfield import stansfield_command
from ._sweep import add_commands, main_results, main_sweep
from ._view import check_view_option, view_command

__all__ = ["main"]


class _Parser(argparse.ArgumentParser):
    """argparse with one-line errors and exit status 2, never a traceback."""

    def error(self, message: str) -> None:  # noqa: D401 - argparse's interface
        self.exit(2, f"eos: error: {message}\n")


def _parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="eos", description="The Enhanced Opportunistic System for grasping (Ordean, 1997).")
    parser.add_argument("--version", action="version", version=f"eos-bridge {__version__}")
    commands = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    info = commands.add_parser("info", help="start the engine and report what is loaded")
    info.add_argument("--json", action="store_true", help="print the report as one JSON object")
    prolog = commands.add_parser(
        "prolog", help="a SWI-Prolog top level with the EOS loaded, or run FILE.pl as swipl would",
        description="Without FILE: an interactive top level. With FILE: consult it, run GOAL "
                    "(default: its initialization(G, main), else main) and exit 0 on success, "
                    "1 on failure, 2 on an uncaught exception, N on halt(N).")
    prolog.add_argument("file", nargs="?", metavar="FILE.pl", help="a Prolog script to run")
    prolog.add_argument("-g", "--goal", action="append", default=[], metavar="GOAL",
                        help="the goal to run (repeatable; default main)")
    prolog.add_argument("args", nargs="*", metavar="ARGS",
                        help="after --: what current_prolog_flag(argv, Argv) gives the script")
    run = commands.add_parser("run", help="run one episode (default: the thesis's baseline)")
    run.add_argument("--shape", metavar="sphere|cylinder", help="the object (default sphere)")
    run.add_argument("--radius", metavar="R",
                     help=f"its radius, {RADIUS_MIN:g} to {RADIUS_MAX:g} (default 30)")
    run.add_argument("--axis", metavar="y|z",
                     help="a cylinder's axis (default z, standing; y lies across the hand)")
    run.add_argument("--length", metavar="L",
                     help=f"a cylinder's length, {LENGTH_MIN:g} to {LENGTH_MAX:g} (default 80)")
    run.add_argument("--center", metavar="X,Y,Z",
                     help=f"the object's centre, each coordinate from {-CENTER_MAX:g} to "
                          f"{CENTER_MAX:g} (default: the wrist at the origin)")
    run.add_argument("--case", metavar="NAME",
                     help="a composite object: sphere-I..sphere-V, cylinder-I..cylinder-V")
    run.add_argument("--finger", metavar="1|2|3",
                     help="the finger in initial contact (default 3; 2 for a case)")
    run.add_argument("--position", metavar="P",
                     help="its contact position: 1, 2a..5h (default 1)")
    run.add_argument("--weights", metavar="WD,WO[,WL]",
                     help="rating weights, each >= 0, summing to 1 (default 0.30,0.70); WL "
                          "weighs the learned sub-rating of Equation (24) and needs --learned")
    run.add_argument("--learned", metavar="TABLE.pl",
                     help="a table of learned sub-ratings (eos learn), Equation (24)")
    run.add_argument("--context", action="store_true",
                     help="record each cycle's learned context in the trace")
    run.add_argument("--seed", metavar="N",
                     help=f"seed of the EP1 noise, 0 to {SEED_MAX} (default 0)")
    run.add_argument("--max-cycles", metavar="N",
                     help=f"cycle limit, 1 to {MAX_CYCLES_MAX} (default 2000)")
    run.add_argument("--param", metavar="NAME=VALUE", action="append", default=[],
                     help="change a constant of prolog/params.pl for this run (VALUE as JSON, "
                          "or a word); repeatable, e.g. --param ep1_noise=0")
    run.add_argument("--calibration", metavar="NAME|FILE",
                     help="apply a calibration's overrides of params.pl (eos calibrate; "
                          "--param wins); default none, the uncalibrated model")
    run.add_argument("--closure", metavar="thesis|epsilon:E|physics",
                     help="beyond the thesis: what the grasp stage asks besides the thesis's "
                          "active-closure test (default thesis; epsilon:E, 0 < E <= 1: the "
                          "Ferrari-Canny epsilon on the estimate >= E; physics: the MuJoCo "
                          "check holds the true object)")
    run.add_argument("--agents-dir", metavar="DIR", action="append", default=[],
                     help="load the agent files of DIR and add their agents to this run "
                          "(examples/new_agent); repeatable")
    run.add_argument("--json", action="store_true", help="print the result as one JSON object")
    run.add_argument("--trace", metavar="FILE", help="write one JSON line per cycle")
    run.add_argument("--plot", metavar="DIR", help="write the figures (PNG) into DIR")
    run.add_argument("--view", metavar="PAGE.html",
                     help="write the episode's viewer page (one HTML file; eos view)")
    verify_cli.add_options(run, with_flag=True)
    verify = commands.add_parser("verify", help="simulate a run's final grasp in MuJoCo "
                                                "(input: eos run --json output)")
    verify.add_argument("file", nargs="?", metavar="FILE", help="the run's JSON (default: stdin)")
    verify.add_argument("--json", action="store_true", help="print the run with 'verify' added")
    verify.add_argument("--plot", metavar="FILE.png",
                        help="draw the grasp with its contact forces into FILE.png")
    verify_cli.add_options(verify, with_flag=False)
    run.add_argument("--stansfield", action="store_true",
                     help="add Stansfield's grasp sets for the object as sensed and as modelled")
    bench = commands.add_parser("bench", help="what a cycle costs, beside an empty foreign call")
    bench.add_argument("--json", action="store_true", help="print the figures as one JSON object")
    bench.add_argument("--instructions", action="store_true",
                       help="instructions per cycle by callgrind (valgrind; slow: minutes)")
    bench.add_argument("--memory", action="store_true",
                       help="peak memory over a 50,000-cycle weights-1,0 run (about a minute)")
    bench.add_argument("--sweep", action="store_true",
                       help="instead: episodes per second of sweeps at 1 and 2 workers, local "
                            "and on a LocalCluster, and the store's and Dask's overhead")

    add_commands(commands)

    add_sensitivity_parser(commands)
    add_calibrate_parser(commands)
    reproduce = commands.add_parser("reproduce", help="rerun every Chapter 5 experiment, "
                                                      "compared with the thesis")
    reproduce.add_argument("--out", metavar="DIR", default="out/reproduce",
                           help="where to write results.json, findings.json, report.md "
                                "(default out/reproduce)")
    reproduce.add_argument("--only", metavar="NAME,...", help="only these experiments: "
                           "behaviour, table8, complex, table9, positions, table12, jaw; "
                           "and, beyond the default, closure (Table 8's radii under every "
                           "--closure acceptance)")
    reproduce.add_argument("--jobs", metavar="N", help="worker processes (default: the cores)")
    reproduce.add_argument("--seeds", metavar="N", help="run every experiment at seeds 0..N-1 "
                           "and judge each finding over them (default 10)")
    reproduce.add_argument("--store", metavar="FILE", help="the results store (default "
                           "DIR/store.sqlite); a rerun resumes from it")
    reproduce.add_argument("--ablations", metavar="NAME,...|none", help="the ablations to run "
                           "(default all that this model has but the optional ones; "
                           "'readings': issue 8's readings, each reverted alone, at 1 seed, "
                           "and the third pass's, each at its other value, at 3 seeds)")
    reproduce.add_argument("--physics", metavar="table8|all|none",
                           help="which grasped runs the MuJoCo check covers (default table8: "
                                "Table 8's at every seed, the grip needed searched at the first; "
                                "all: every grasped run, hours of CPU at 10 seeds)")
    reproduce.add_argument("--calibration", metavar="NAME|FILE",
                           help="run every experiment under a calibration's overrides "
                                "(eos calibrate); default none, the uncalibrated model")
    reproduce.add_argument("--quiet", action="store_true", help="no progress bar")
    learn = commands.add_parser("learn", help="learn the third sub-rating of Equation (24) "
                                              "from finished episodes; --evaluate tests it")
    learn.add_argument("store", metavar="STORE", nargs="?",
                       help="a results store of eos sweep (SQLite), or episodes as JSON lines")
    learn.add_argument("--out", metavar="PATH",
                       help="the table to write (TABLE.pl); with --evaluate the report's "
                            "directory (default out/learn)")
    learn.add_argument("--scale", metavar="TAU", default="auto",
                       help="cycles of advantage that squash to 0.73; auto (default): the "
                            "median |advantage| of the table's rows")
    learn.add_argument("--min-visits", metavar="N", default="5",
                       help="leave out rows seen fewer times (default 5)")
    learn.add_argument("--evaluate", action="store_true",
                       help="learn on training scenes, compare on held-out ones, rerun Table 12; "
                            "writes report.md and figures")
    learn.add_argument("--train", metavar="N", help="training episodes (default 96)")
    learn.add_argument("--heldout", metavar="N", help="held-out scenes (default 16)")
    learn.add_argument("--wl", metavar="W,...", help="learned weights tried (default 0.1,0.2,0.3)")
    learn.add_argument("--jobs", metavar="N", help="worker processes (default 2)")
    learn.add_argument("--quick", action="store_true",
                       help="a tiny evaluation (a few short episodes), to check the pipeline")
    stansfield = commands.add_parser("stansfield", help="Stansfield's grasp set (seed 001) of an "
                                                        "aspect polyhedron in FILE")
    stansfield.add_argument("file", metavar="FILE", help="a .json file or a Prolog term")
    stansfield.add_argument("--support", metavar="table|none",
                            help="none admits top/bottom oppositions (default table)")
    stansfield.add_argument("--span", metavar="S", help="the hand's span (default 185)")
    stansfield.add_argument("--json", action="store_true", help="print the result as JSON")
    jaw = commands.add_parser("jaw", help="the jaw gripper's EOS (Chapter 6) on one object face")
    jaw.add_argument("--face", metavar="NAME", required=True,
                     help="triangle1..3, square1..3, pentagon1..3 (Section 6.3), or quad1")
    jaw.add_argument("--dual", action="store_true",
                     help="the dual EOS of Section 6.5.1: one EOS per disc, verified together")
    jaw.add_argument("--json", action="store_true", help="print the result as one JSON object")
    jaw.add_argument("--plot", metavar="DIR", help="write the figure (PNG) into DIR")
    jaw.add_argument("--view", metavar="PAGE.html",
                     help="write the run's viewer page (one HTML file; single EOS only)")
    view = commands.add_parser(
        "view", help="write an episode's viewer page (one HTML file that works offline)",
        description="Write TRACE's interactive viewer: the hand at each cycle in 3D, a cycle "
                    "slider, the agent execution profile and every agent's ratings.")
    view.add_argument("trace", metavar="TRACE.jsonl", help="a trace of eos run --trace "
                      "(eos run --trace FILE --view PAGE also records the sub-ratings)")
    view.add_argument("--out", metavar="PAGE.html",
                      help="the page to write (default: TRACE with the suffix .html)")
    add_haptic_parser(commands)
    return parser


def _info(as_json: bool) -> int:
    eng = engine()
    (labels,) = eng.once("ib", "ib_labels", Var())
    (_, version) = eng.once("user", "current_prolog_flag", "version", Var())
    report = {
        "eos_bridge": __version__,
        "swi_prolog": f"{version // 10000}.{version // 100 % 100}.{version % 100}",
        "prolog_dir": str(eng.prolog_dir),
        "foreign_predicates": [f"{name}/{arity}" for name, arity in registered()],
        "ib_labels": labels,
    }
    if as_json:
        print(json.dumps(report))
    else:
        for key, value in report.items():
            print(f"{key}: {', '.join(value) if isinstance(value, list) else value}")
    return 0


def _prolog(args) -> int:
    if args.file is None:
        if args.goal or args.args:
            print("eos: error: -g and ARGS need a FILE.pl", file=sys.stderr)
            return 2
        return script.interactive()
    try:
        return script.run_script(args.file, args.goal, args.args)
    except ValueError as error:  # an ArgumentError naming the argument
        print(f"eos: error: {error}", file=sys.stderr)
        return 2


class _BadOption(Exception):
    """A bad ``eos run`` option: ``flag`` and the rest of the message."""

    def __init__(self, flag: str, reason: str):
        super().__init__(f"{flag} {reason}")
        self.flag, self.reason = flag, reason


def _flag(argument: str) -> str:
    return "--" + argument.replace("_", "-")


def _float(text: str | None, argument: str, low: float, high: float):
    """A number option in ``[low, high]``; the message echoes the text as given."""
    if text is None:
        return None
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not (math.isfinite(value) and low <= value <= high):
        raise _BadOption(_flag(argument), f"must be a number from {low:g} to {high:g}, "
                                          f"got {clip(text)}")
    return value


def _int(text: str | None, argument: str, low: int, high: int):
    """An integer option in ``[low, high]``, checked before Prolog sees it (no wrapping)."""
    if text is None:
        return None
    try:
        value = int(text.strip())
    except ValueError:  # also a number of more than 4300 digits
        value = None
    if value is None or not low <= value <= high:
        raise _BadOption(_flag(argument), f"must be an integer from {low} to {high}, "
                                          f"got {clip(text)}")
    return value


def _floats(text: str | None, argument: str, count: int, what: str, low: float, high: float):
    if text is None:
        return None
    try:
        values = [float(p) for p in text.split(",")]
    except ValueError:
        values = []
    if len(values) != count or not all(math.isfinite(v) and low <= v <= high for v in values):
        raise _BadOption(_flag(argument), f"must be {what}, got {clip(text)}")
    return values


def _weights(text: str | None):
    values = None
    if text is not None and text.count(",") == 2:   # WD,WO,WL: Equation (24)
        values = _floats(text, "weights", 3, "three numbers WD,WO,WL, each >= 0, summing to 1",
                         0.0, math.inf)
    else:
        values = _floats(text, "weights", 2, "two numbers WD,WO (or three WD,WO,WL), each "
                         ">= 0, summing to 1", 0.0, math.inf)
    if values is not None and abs(sum(values) - 1.0) > 1e-9:
        raise _BadOption("--weights", f"must sum to 1, got {clip(text)} "
                                      f"(sum {sum(values):.12g})")
    return values


def _axis(text: str | None):
    if text is None:
        return None
    if text == "x":
        raise _BadOption("--axis", "must be y or z: a cylinder along x points at the hand, which "
                                   "meets only its flat end cap, and the cylinder model "
                                   "(Equations (8)) has the lateral surface only")
    if text not in ("y", "z"):
        raise _BadOption("--axis", f"must be y or z, got {clip(text)}")
    return text


def _run_arguments(args) -> dict:
    """The keywords of :func:`eos_bridge.episode.api.run_episode` from the command line."""
    kwargs = {
        "shape": args.shape,
        "radius": _float(args.radius, "radius", RADIUS_MIN, RADIUS_MAX),
        "axis": _axis(args.axis),
        "length": _float(args.length, "length", LENGTH_MIN, LENGTH_MAX),
        "center": _floats(args.center, "center", 3, f"three numbers X,Y,Z, each from "
                          f"{-CENTER_MAX:g} to {CENTER_MAX:g}", -CENTER_MAX, CENTER_MAX),
        "case": args.case,
        "finger": _finger(args.finger),
        "position": args.position,
        "weights": _weights(args.weights),
        "seed": _int(args.seed, "seed", 0, SEED_MAX),
        "max_cycles": _int(args.max_cycles, "max_cycles", 1, MAX_CYCLES_MAX),
        "params": _params(args.param),
        "learned": args.learned,
        "context": True if args.context else None,
        "agents_dir": args.agents_dir or None,
        "closure": _closure(args.closure, args.param),
        "calibration": args.calibration,
    }
    return {k: v for k, v in kwargs.items() if v is not None}


def _closure(text: str | None, items: list):
    """``--closure`` checked (with ``--param``'s acceptance), or a ``_BadOption``."""
    if text is None:
        return None
    try:
        merge(_params(items), text)
    except ArgumentError as error:
        raise _BadOption("--closure", error.reason) from None
    return text


def _finger(text: str | None):
    if text is None:
        return None
    if text.strip() not in ("1", "2", "3"):
        raise _BadOption("--finger", f"must be 1, 2 or 3, got {clip(text)}")
    return int(text)


def _params(items: list) -> dict | None:
    if not items:
        return None
    params = {}
    for item in items:
        try:
            name, value = parse_param(item)
        except ValueError as error:
            raise _BadOption("--param", str(error)) from None
        if name in params:
            raise _BadOption("--param", f"gives {clip(name)} twice")
        params[name] = value
    return params


def _summary(episode) -> str:
    c = episode.cycles
    lines = [
        f"outcome: {episode.outcome}" + (" (success)" if episode.success else ""),
        f"cycles: info {c.get('info')}, grasp {c.get('grasp')}, total {c.get('total')}",
        "executions: " + ", ".join(f"{agent} {n}" for agent, n in episode.executions.items()),
    ]
    cfg = episode.config
    scene = f"{cfg.get('case') or cfg.get('shape')} r={cfg.get('radius'):g}, finger " \
            f"{cfg.get('finger')} at position {cfg.get('position')}, weights " \
            f"{'/'.join(f'{w:.2f}' for w in cfg.get('weights', []))}, seed {cfg.get('seed')}"
    lines.insert(0, f"scene: {scene}")
    lines.append(f"wall: {episode.wall_s:.2f} s")
    return "\n".join(lines)


def _check_run(args) -> dict:
    """Every ``eos run`` option checked, in CLI words, before anything runs or is written."""
    kwargs = _run_arguments(args)
    if "calibration" in kwargs:  # its overrides beneath --param's, checked with them

        merged = with_calibration(kwargs.pop("calibration"), kwargs.get("params"))
        if merged:
            kwargs["params"] = merged
    scene, run_params = validate_run(**{k: v for k, v in kwargs.items()
                                        if k not in ("params", "learned", "context",
                                                     "agents_dir", "closure")})

    check_learned(kwargs.get("learned"), run_params["weights"])
    if scene.shape == "sphere":
        for flag, value in (("--axis", args.axis), ("--length", args.length)):
            if value is not None:
                what = f"case {scene.case}'s primary object" if scene.case else "the object"
                raise _BadOption(flag, f"applies to a cylinder only, and {what} is a sphere")
    if "params" in kwargs:
        validate_overrides(kwargs["params"])

        merge(kwargs["params"], None)  # a named acceptance (issue 12)

        check_overrides(kwargs["params"])
    if "agents_dir" in kwargs:
        load_agents_dirs(kwargs["agents_dir"])
    if args.trace is not None:
        check_writable_file("--trace", args.trace)
    if args.plot is not None:
        check_writable_dir("--plot", args.plot)
    if args.trace is not None and args.plot is not None:
        from pathlib import Path

        if Path(args.trace).resolve() == Path(args.plot).resolve():
            raise _BadOption("--plot", f"names the same path as --trace, {clip(args.plot)}")
    if args.view is not None:
        from pathlib import Path


        check_view_option("--view", args.view)
        for flag, other in (("--trace", args.trace), ("--plot", args.plot)):
            if other is not None and Path(other).resolve() == Path(args.view).resolve():
                raise _BadOption("--view", f"names the same path as {flag}, {clip(args.view)}")
    return kwargs


class _VerifyFailed(Exception):
    """``eos run --verify``: the physics check raised (the outputs are not committed)."""


class _StansfieldFailed(Exception):
    """``eos run --stansfield``: her rules raised; leaving the outputs block aborts them."""


def _run(args) -> int:
    from pathlib import Path

    try:
        kwargs = _check_run(args)
    except ArgumentError as error:
        flag = "--param" if error.argument == "params" else _flag(error.argument)
        return error_line(f"{flag} {error.reason}")
    except _BadOption as error:
        return error_line(str(error))
    try:
        grip, density = verify_cli.check_options(args)
    except ValueError as error:
        return error_line(str(error))


    stansfield = None
    figures = []
    try:
        with Outputs() as out:  # the trace and the figures appear together, or not at all
            # the trace streams into its staged file as the cycles run
            trace_file = out.file(args.trace) if args.trace else None
            episode = run_episode(**kwargs, trace=bool(args.plot or args.view),
                                  trace_file=trace_file, detail=bool(args.view))
            if args.stansfield:  # read from the engine right after the episode

                try:
                    stansfield = episode_stansfield()
                except PrologError as error:  # raised out of the block: nothing is committed
                    raise _StansfieldFailed(error) from None
            if args.plot:
                stage = out.directory(args.plot)
                figures = [Path(args.plot) / p.relative_to(stage)
                           for p in plot_episode(episode, stage)]
            if args.view:
                write_view(episode, out.file(args.view))
            result = episode.to_json()
            if args.verify:  # inside the block: a check that fails leaves nothing written
                try:
                    result["verify"] = verify_cli.verify_result(result, grip, density)
                except Exception as error:  # MuJoCo's own errors have no common base
                    raise _VerifyFailed(error) from None
    except _StansfieldFailed as failed:
        return error_line(f"Stansfield's rules failed: {failed.args[0]}; nothing was written", 1)
    except _VerifyFailed as failed:
        return error_line(f"the physics check failed: {failed.args[0]}; nothing was written", 1)
    except PrologError as error:
        return error_line(f"the Prolog side failed: {error}", 1)
    except OSError as error:
        return error_line(f"could not write the outputs ({error.strerror or error}); "
                      f"nothing was written", 1)
    if stansfield is not None:
        result["stansfield"] = stansfield
    if args.json:
        print(json.dumps(result))
    else:
        print(_summary(episode))
        if args.verify:
            print(verify_cli.summary_line(result["verify"]))
        if stansfield is not None:
            print("\n".join(summary_lines(stansfield)))
        if args.trace:
            print(f"trace: {args.trace}")
        for path in figures:
            print(f"figure: {path}")
        if args.view:
            print(f"view: {args.view}")
    return 0


def _value_flags(parser: argparse.ArgumentParser) -> set:
    """Every option string, of every command, that takes one value."""
    flags = set()
    for action in parser._actions:  # argparse keeps no public list
        if isinstance(action, argparse._SubParsersAction):
            for sub in action.choices.values():
                flags |= _value_flags(sub)
        elif action.option_strings and action.nargs is None:
            flags.update(action.option_strings)
    return flags


def _attach_values(argv: list, flags: set) -> list:
    """``--radius -inf`` as ``--radius=-inf``: argparse takes ``-inf`` (or ``-0.3,1.3``) for
    an option, not a value, and would say "expected one argument"."""
    out = []
    i = 0
    while i < len(argv):
        token = argv[i]
        if token == "--":
            out.extend(argv[i:])
            break
        if token in flags and i + 1 < len(argv) and argv[i + 1].startswith("-") \
                and not argv[i + 1].startswith("--") and argv[i + 1] != "-":
            out.append(f"{token}={argv[i + 1]}")
            i += 2
            continue
        out.append(token)
        i += 1
    return out


def _main(argv: list[str] | None) -> int:
    parser = _parser()
    argv = list(sys.argv[1:] if argv is None else argv)
    script_args = []
    if argv[:1] == ["prolog"] and "--" in argv:  # eos prolog FILE.pl [-g GOAL] -- ARGS
        cut = argv.index("--")
        argv, script_args = argv[:cut], argv[cut + 1:]
    args = parser.parse_args(_attach_values(argv, _value_flags(parser)))
    if args.command == "prolog":
        args.args = list(args.args) + script_args
    if args.command == "run":
        return _run(args)
    if args.command == "verify":
        return verify_cli.main_verify(args)
    if args.command == "info":
        return _info(args.json)
    if args.command == "prolog":
        return _prolog(args)
    if args.command == "reproduce":
        return main_reproduce(args)
    if args.command in ("sweep", "results"):
        return main_sweep(args) if args.command == "sweep" else main_results(args)
    if args.command == "sensitivity":
        return main_sensitivity(args)
    if args.command == "calibrate":
        return main_calibrate(args)
    if args.command == "learn":
        return main_learn(args)
    if args.command == "stansfield":
        return stansfield_command(args)
    if args.command == "jaw":
        return jaw_command(args)
    if args.command == "view":
        return view_command(args)
    if args.command == "haptic":
        return main_haptic(args)
    if args.command == "bench":
        if args.sweep:
            return main_bench_sweep(args.json)
        return main_bench(args.json, instructions=args.instructions, long_run=args.memory)
    parser.print_usage(sys.stderr)
    return 2


def main(argv: list[str] | None = None) -> int:
    """Run the ``eos`` command with ``argv`` (default: ``sys.argv[1:]``).

    A Ctrl-C anywhere is one line on standard error and exit status 130 (128 +
    SIGINT), with no traceback and no partial output (issue 9).
    """
    try:
        return _main(argv)
    except KeyboardInterrupt:
        print(("\n" if sys.stderr.isatty() else "") + "eos: interrupted", file=sys.stderr)
        return 130

