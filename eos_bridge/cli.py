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
import sys

from . import __version__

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
    commands.add_parser("prolog", help="an interactive SWI-Prolog top level with the EOS loaded")
    run = commands.add_parser("run", help="run one episode (default: the thesis's baseline)")
    run.add_argument("--shape", metavar="sphere|cylinder", help="the object (default sphere)")
    run.add_argument("--radius", metavar="R", help="its radius (default 30)")
    run.add_argument("--axis", metavar="x|y|z", help="a cylinder's axis (default z)")
    run.add_argument("--length", metavar="L", help="a cylinder's length (default 80)")
    run.add_argument("--center", metavar="X,Y,Z",
                     help="the object's centre (default: wrist at the origin)")
    run.add_argument("--case", metavar="NAME",
                     help="a composite object: sphere-I..sphere-V, cylinder-I..cylinder-V")
    run.add_argument("--finger", metavar="1|2|3",
                     help="the finger in initial contact (default 3; 2 for a case)")
    run.add_argument("--position", metavar="P",
                     help="its contact position: 1, 2a..5h (default 1)")
    run.add_argument("--weights", metavar="WD,WO", help="rating weights (default 0.30,0.70)")
    run.add_argument("--seed", metavar="N", help="seed of the EP1 noise (default 0)")
    run.add_argument("--max-cycles", metavar="N", help="cycle limit (default 2000)")
    run.add_argument("--param", metavar="NAME=VALUE", action="append", default=[],
                     help="change a constant of prolog/params.pl for this run (VALUE as JSON, "
                          "or a word); repeatable, e.g. --param ep1_noise=0")
    run.add_argument("--json", action="store_true", help="print the result as one JSON object")
    run.add_argument("--trace", metavar="FILE", help="write one JSON line per cycle")
    run.add_argument("--plot", metavar="DIR", help="write the figures (PNG) into DIR")
    bench = commands.add_parser("bench", help="what a cycle costs, beside an empty foreign call")
    bench.add_argument("--json", action="store_true", help="print the figures as one JSON object")
    reproduce = commands.add_parser("reproduce", help="rerun every Chapter 5 experiment, "
                                                      "compared with the thesis")
    reproduce.add_argument("--out", metavar="DIR", default="out/reproduce",
                           help="where to write results.json, findings.json, report.md "
                                "(default out/reproduce)")
    reproduce.add_argument("--only", metavar="NAME,...", help="only these experiments: "
                           "behaviour, table8, complex, table9, positions, table12")
    reproduce.add_argument("--jobs", metavar="N", help="worker processes (default: the cores)")
    jaw = commands.add_parser("jaw", help="the jaw gripper's EOS (Chapter 6) on one object face")
    jaw.add_argument("--face", metavar="NAME", required=True,
                     help="triangle1..3, square1..3, pentagon1..3 (Section 6.3), or quad1")
    jaw.add_argument("--dual", action="store_true",
                     help="the dual EOS of Section 6.5.1: one EOS per disc, verified together")
    jaw.add_argument("--json", action="store_true", help="print the result as one JSON object")
    jaw.add_argument("--plot", metavar="DIR", help="write the figure (PNG) into DIR")
    return parser


def _info(as_json: bool) -> int:
    from . import foreign
    from .engine import engine
    from .foreign import Var

    eng = engine()
    (labels,) = eng.once("ib", "ib_labels", Var())
    (_, version) = eng.once("user", "current_prolog_flag", "version", Var())
    report = {
        "eos_bridge": __version__,
        "swi_prolog": version,
        "prolog_dir": str(eng.prolog_dir),
        "foreign_predicates": [f"{name}/{arity}" for name, arity in foreign.registered()],
        "ib_labels": labels,
    }
    if as_json:
        print(json.dumps(report))
    else:
        for key, value in report.items():
            print(f"{key}: {', '.join(value) if isinstance(value, list) else value}")
    return 0


def _prolog() -> int:
    from .engine import engine

    eng = engine()
    print("EOS loaded: bb_get/2, bb_put/2, controller:run/2, foreign:* are available. halt. to leave.")
    eng.call("user", "prolog")
    return 0


class _BadOption(Exception):
    """A bad ``eos run`` option: ``flag`` and the rest of the message."""

    def __init__(self, flag: str, reason: str):
        super().__init__(f"{flag} {reason}")
        self.flag, self.reason = flag, reason


def _flag(argument: str) -> str:
    return "--" + argument.replace("_", "-")


def _float(text: str | None, argument: str, what: str = "a number > 0"):
    if text is None:
        return None
    try:
        return float(text)
    except ValueError:
        raise _BadOption(_flag(argument), f"must be {what}, got {text}") from None


def _int(text: str | None, argument: str, what: str):
    if text is None:
        return None
    try:
        return int(text.strip())
    except ValueError:
        raise _BadOption(_flag(argument), f"must be {what}, got {text}") from None


def _floats(text: str | None, argument: str, count: int, what: str):
    if text is None:
        return None
    parts = text.split(",")
    try:
        values = [float(p) for p in parts]
    except ValueError:
        values = []
    if len(values) != count:
        raise _BadOption(_flag(argument), f"must be {what}, got {text}")
    return values


def _run_arguments(args) -> dict:
    """The keywords of :func:`eos_bridge.api.run_episode` from the command line."""
    kwargs = {
        "shape": args.shape,
        "radius": _float(args.radius, "radius"),
        "axis": args.axis,
        "length": _float(args.length, "length"),
        "center": _floats(args.center, "center", 3, "three numbers X,Y,Z"),
        "case": args.case,
        "finger": _int(args.finger, "finger", "1, 2 or 3"),
        "position": args.position,
        "weights": _floats(args.weights, "weights", 2,
                           "two numbers WD,WO, each >= 0, summing to 1"),
        "seed": _int(args.seed, "seed", "an integer >= 0"),
        "max_cycles": _int(args.max_cycles, "max_cycles", "an integer >= 1"),
        "params": _params(args.param),
    }
    return {k: v for k, v in kwargs.items() if v is not None}


def _params(items: list) -> dict | None:
    from .overrides import parse_param

    if not items:
        return None
    params = {}
    for item in items:
        try:
            name, value = parse_param(item)
        except ValueError as error:
            raise _BadOption("--param", str(error)) from None
        if name in params:
            raise _BadOption("--param", f"gives {name} twice")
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


def _run(args) -> int:
    from pathlib import Path

    from .api import run_episode, validate_run
    from .scene import ArgumentError

    try:
        kwargs = _run_arguments(args)
        validate_run(**{k: v for k, v in kwargs.items() if k != "params"})
        if "params" in kwargs:
            from .overrides import validate_overrides

            validate_overrides(kwargs["params"])
        for flag, value, kind in (("--trace", args.trace, "file"), ("--plot", args.plot, "dir")):
            if value is None:
                continue
            target = Path(value)
            if kind == "file" and target.is_dir():
                raise _BadOption(flag, f"must name a file, got the directory {value}")
            if kind == "dir" and target.exists() and not target.is_dir():
                raise _BadOption(flag, f"must name a directory, got the file {value}")
            parent = target.parent
            if not parent.is_dir():
                raise _BadOption(flag, f"needs an existing directory {parent}, got {value}")
    except ArgumentError as error:
        flag = "--param" if error.argument == "params" else _flag(error.argument)
        print(f"eos: error: {flag} {error.reason}", file=sys.stderr)
        return 2
    except _BadOption as error:
        print(f"eos: error: {error}", file=sys.stderr)
        return 2

    from .foreign import PrologError

    try:
        episode = run_episode(**kwargs)
    except PrologError as error:
        message = " ".join(str(error).split())
        print(f"eos: error: the Prolog side failed: {message}", file=sys.stderr)
        return 1
    if args.trace:
        episode.write_trace(args.trace)
    figures = episode.plot(args.plot) if args.plot else []
    if args.json:
        print(json.dumps(episode.to_json()))
    else:
        print(_summary(episode))
        if args.trace:
            print(f"trace: {args.trace}")
        for path in figures:
            print(f"figure: {path}")
    return 0


def main(argv: list[str] | None = None) -> int:
    """Run the ``eos`` command with ``argv`` (default: ``sys.argv[1:]``)."""
    args = _parser().parse_args(argv)
    if args.command == "run":
        return _run(args)
    if args.command == "info":
        return _info(args.json)
    if args.command == "prolog":
        return _prolog()
    if args.command == "reproduce":
        from .reproduce import main_reproduce

        return main_reproduce(args.out, args.only, args.jobs)
    if args.command == "jaw":
        from .jaw import jaw_command

        return jaw_command(args)
    if args.command == "bench":
        from .bench import main_bench

        return main_bench(args.json)
    _parser().print_usage(sys.stderr)
    return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
