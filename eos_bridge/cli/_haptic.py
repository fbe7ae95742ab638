"""``eos haptic``: the control basis of seed 002 from the command line.

Every argument is checked before anything runs; a bad one is one line on standard
error naming it, and exit status 2.  Importing this module starts nothing.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

from ..checks.limits import ArgumentError
from ..checks.paths import check_writable_dir, check_writable_file
from ..haptic import (CANDIDATES, OBJECTS, Grid, HapticStore, Model, beside_eos, build_model,
                      compensation_study, describe, equilibrium_clusters, figure20_lines,
                      figure20_run, grasp_trial, params, phase_plane, recognise, reproduce,
                      shape, trials_per_second)
from ._common import error_line

__all__ = ["add_parser", "main_haptic"]

_SEED_MAX = 2**32 - 1
_TRIALS_MAX = 100000


def add_parser(commands) -> None:
    """Add ``haptic`` and its commands to the ``eos`` command's subparsers."""
    haptic = commands.add_parser(
        "haptic", help="the control basis of seed 002: grasp trials, haptic models, Tables 5-7",
        description="Seed 002's control basis: Phi1 moves the contacts downhill on the "
                    "squared wrench residual; the trace of (eps_w, d eps_w/dt) is the object's "
                    "haptic model (docs/haptic.md).")
    sub = haptic.add_subparsers(dest="haptic_command", metavar="COMMAND")
    objects = sub.add_parser("objects", help="the named planar objects")
    objects.add_argument("--json", action="store_true", help="print the list as JSON")

    trial = sub.add_parser("trial", help="one grasp trial of Phi1 under the supervisor")
    trial.add_argument("--object", metavar="NAME", help="a named object or circle-R (default square)")
    trial.add_argument("--contacts", metavar="2|3", help="the contacts (default 2)")
    trial.add_argument("--seed", metavar="N", help="seeds the initial contacts and the noise (default 0)")
    trial.add_argument("--theta", metavar="A,B[,C]",
                       help="initial contacts at these angles (degrees, about the centroid)")
    trial.add_argument("--noiseless", action="store_true", help="without the seed's sensor noise")
    trial.add_argument("--json", action="store_true", help="print the trial as JSON")
    trial.add_argument("--plot", metavar="DIR", help="write the trial's phase-plane trace (PNG) into DIR")

    model = sub.add_parser("model", help="build one haptic model from many trials")
    model.add_argument("--object", metavar="NAME", required=True, help="a named object or circle-R")
    model.add_argument("--contacts", metavar="2|3", help="the contacts (default 2)")
    model.add_argument("--trials", metavar="N", help="trials from random initial contacts (default 200)")
    model.add_argument("--store", metavar="FILE", help="an SQLite store to keep the trials in")
    model.add_argument("--plot", metavar="DIR", help="write the phase-plane figure (PNG) into DIR")
    model.add_argument("--json", action="store_true", help="print the model's summary as JSON")

    reproduce = sub.add_parser("reproduce", help="Tables 5-7 and Figures 11, 13-15 beside the seed")
    reproduce.add_argument("--trials", metavar="N", help="trials per model (default 200)")
    reproduce.add_argument("--out", metavar="DIR", help="where to write (default out/haptic)")
    reproduce.add_argument("--store", metavar="FILE",
                           help="the SQLite store of trials (default DIR/haptic.sqlite)")
    reproduce.add_argument("--json", action="store_true", help="print the result as JSON")

    fig20 = sub.add_parser("figure20", help="Section 4.2's run: a trapezoid among nine candidates")
    fig20.add_argument("--trials", metavar="N", help="trials per candidate model (default 100)")
    fig20.add_argument("--runs", metavar="N", help="runs (seeds 0..N-1) summarised (default 8)")
    fig20.add_argument("--mu-task", metavar="MU", help="the task's friction (default 0.1)")
    fig20.add_argument("--store", metavar="FILE", help="an SQLite store to keep the trials in")
    fig20.add_argument("--json", action="store_true", help="print the runs as JSON")

    comp = sub.add_parser("compensate", help="Section 4.1: random compensation against the "
                                             "fixed policy on one object")
    comp.add_argument("--object", metavar="NAME", help="the object (default square)")
    comp.add_argument("--contacts", metavar="2|3", help="the contacts (default 2)")
    comp.add_argument("--runs", metavar="N", help="trials under each policy (default 30)")
    comp.add_argument("--trials", metavar="N", help="trials of the object's model (default 200)")
    comp.add_argument("--mu-task", metavar="MU", help="the task's friction (default 0.1)")
    comp.add_argument("--store", metavar="FILE", help="an SQLite store to keep the trials in")
    comp.add_argument("--json", action="store_true", help="print the result as JSON")

    rec = sub.add_parser("recognise", help="match a new trial's trace against candidate models")
    rec.add_argument("--object", metavar="NAME", help="the object grasped (default circle)")
    rec.add_argument("--contacts", metavar="2|3", help="the contacts (default 2)")
    rec.add_argument("--seed", metavar="N", help="the trial's seed (default 1000000, beyond the models')")
    rec.add_argument("--candidates", metavar="A,B,...",
                     help="the candidate objects (default Figure 20's nine)")
    rec.add_argument("--trials", metavar="N", help="trials per candidate model (default 50)")
    rec.add_argument("--store", metavar="FILE", help="an SQLite store to keep the trials in")
    rec.add_argument("--json", action="store_true", help="print the result as JSON")

    beside = sub.add_parser("eos", help="the control basis beside the EOS on its sphere and cylinder")
    beside.add_argument("--trials", metavar="N", help="random-start trials per object (default 20)")
    beside.add_argument("--json", action="store_true", help="print the rows as JSON")

    bench = sub.add_parser("bench", help="trials per second on one core")
    bench.add_argument("--trials", metavar="N", help="trials timed (default 40)")
    bench.add_argument("--json", action="store_true", help="print the result as JSON")


class _Bad(Exception):
    pass


def _int(text, flag, low, high, default):
    if text is None:
        return default
    try:
        value = int(text)
    except ValueError:
        raise _Bad(f"{flag} must be an integer from {low} to {high}, got {text[:60]!r}") from None
    if not low <= value <= high:
        raise _Bad(f"{flag} must be an integer from {low} to {high}, got {value}")
    return value


def _float(text, flag, low, high, default):
    if text is None:
        return default
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not (math.isfinite(value) and low <= value <= high):
        raise _Bad(f"{flag} must be a number from {low:g} to {high:g}, got {text[:60]!r}")
    return value


def _object(text):
    name = text or "square"
    try:
        shape(name)
    except ValueError as error:
        raise _Bad(f"--object {error}") from None
    return name


def _dir(text, flag):
    if text is None:
        return None
    try:
        return check_writable_dir(flag, text, parents=True)
    except ArgumentError as error:
        raise _Bad(f"{flag} {error.reason}") from None


def _store_path(text, flag="--store"):
    if text is None:
        return None
    try:
        path = check_writable_file(flag, text)
    except ArgumentError as error:
        raise _Bad(f"{flag} {error.reason}") from None
    if path.exists() and path.stat().st_size > 0:
        with open(path, "rb") as handle:
            if handle.read(16) != b"SQLite format 3\x00":
                raise _Bad(f"{flag} {text} exists and is not an SQLite store")
    return path


def _thetas(text, contacts):
    if text is None:
        return None
    parts = text.split(",")
    try:
        values = [float(p) for p in parts]
    except ValueError:
        values = []
    if len(values) != contacts or not all(math.isfinite(v) for v in values):
        raise _Bad(f"--theta must be {contacts} angles in degrees, comma-separated, got {text[:60]!r}")
    return [math.radians(v) for v in values]


def _fmt_mu(mu):
    return "inf" if mu is None or not math.isfinite(mu) else f"{mu:.3f}"


def _check(args) -> dict:
    """Every argument of the command, checked; a :class:`_Bad` names the first wrong."""
    c = args.haptic_command
    out = {}
    if c == "trial":
        out["object"] = _object(args.object)
        out["contacts"] = _int(args.contacts, "--contacts", 2, 3, 2)
        out["seed"] = _int(args.seed, "--seed", 0, _SEED_MAX, 0)
        out["thetas"] = _thetas(args.theta, out["contacts"])
        out["plot"] = _dir(args.plot, "--plot")
    elif c == "model":
        out["object"] = _object(args.object)
        out["contacts"] = _int(args.contacts, "--contacts", 2, 3, 2)
        out["trials"] = _int(args.trials, "--trials", 1, _TRIALS_MAX, 200)
        out["store"] = _store_path(args.store)
        out["plot"] = _dir(args.plot, "--plot")
    elif c == "reproduce":
        out["trials"] = _int(args.trials, "--trials", 1, _TRIALS_MAX, None)
        out["out"] = _dir(args.out or "out/haptic", "--out")
        folder = Path(args.out or "out/haptic")
        if args.store:
            out["store"] = _store_path(args.store)
        elif folder.is_dir():
            out["store"] = _store_path(str(folder / "haptic.sqlite"), "--out's store")
        else:
            out["store"] = None
    elif c == "figure20":
        out["trials"] = _int(args.trials, "--trials", 1, _TRIALS_MAX, 100)
        out["runs"] = _int(args.runs, "--runs", 1, 1000, 8)
        out["mu_task"] = _float(args.mu_task, "--mu-task", 0.0, 10.0, 0.1)
        out["store"] = _store_path(args.store)
    elif c == "compensate":
        out["object"] = _object(args.object)
        out["contacts"] = _int(args.contacts, "--contacts", 2, 3, 2)
        out["runs"] = _int(args.runs, "--runs", 1, 10000, 30)
        out["trials"] = _int(args.trials, "--trials", 1, _TRIALS_MAX, 200)
        out["mu_task"] = _float(args.mu_task, "--mu-task", 0.0, 10.0, 0.1)
        out["store"] = _store_path(args.store)
    elif c == "recognise":
        out["object"] = _object(args.object or "circle")
        out["contacts"] = _int(args.contacts, "--contacts", 2, 3, 2)
        out["seed"] = _int(args.seed, "--seed", 0, _SEED_MAX, 1000000)
        names = CANDIDATES if args.candidates is None else \
            [n.strip() for n in args.candidates.split(",")]
        if not names or len(set(names)) != len(names):
            raise _Bad(f"--candidates must name distinct objects, got {args.candidates[:60]!r}")
        for name in names:
            try:
                _object(name)
            except _Bad:
                raise _Bad(f"--candidates: unknown object {name[:60]!r}") from None
        out["candidates"] = list(names)
        out["trials"] = _int(args.trials, "--trials", 1, _TRIALS_MAX, 50)
        out["store"] = _store_path(args.store)
    elif c == "eos":
        out["trials"] = _int(args.trials, "--trials", 1, 10000, 20)
    elif c == "bench":
        out["trials"] = _int(args.trials, "--trials", 1, 100000, 40)
    return out


def main_haptic(args) -> int:
    """Run ``eos haptic COMMAND``; returns the exit status."""
    if args.haptic_command is None:
        return error_line("a command is needed: objects, trial, model, reproduce, figure20, "
                          "compensate, recognise, eos or bench (eos haptic --help)",
                          command="eos haptic")
    try:
        checked = _check(args)
    except _Bad as bad:
        return error_line(str(bad), command="eos haptic")
    return _COMMANDS[args.haptic_command](args, checked)


def _objects(args, c) -> int:
    if args.json:
        print(json.dumps({name: describe(name) for name in OBJECTS}, indent=1))
    else:
        for name in OBJECTS:
            print(describe(name))
        print("circle-R: a circle of radius R mm (1 to 500)")
    return 0


def _trial(args, c) -> int:
    result = grasp_trial(c["object"], c["contacts"], c["seed"], noise=not args.noiseless,
                         thetas=c["thetas"])
    figure = None
    if c["plot"] is not None:
        p = params()
        model = Model(c["object"], c["contacts"],
                      grid=Grid(tuple(p["grid_eps"]), tuple(p["grid_rate"])))
        model.add_trial(result.interpolated, result.mu0, final=result.final_state,
                        gradients=result.gradients)
        c["plot"].mkdir(parents=True, exist_ok=True)
        figure = str(phase_plane(model, c["plot"] / f"trial_{c['object']}_{c['contacts']}_{c['seed']}.png"))
    if args.json:
        record = result.to_dict()
        record["figure"] = figure
        print(json.dumps(record))
        return 0
    rises = sum(1 for s in result.states if s[3] is not None and s[3] > 0)
    print(f"{result.object}, {result.contacts} contacts, seed {result.seed}: {result.outcome} "
          f"after {result.probes} probes; eps_w {result.states[0][2]:.4g} -> {result.states[-1][2]:.4g}; "
          f"mu0 {_fmt_mu(result.mu0)} (true contacts {_fmt_mu(result.mu0_true)}); "
          f"{rises} probes with eps_w rising")
    if figure:
        print(f"figure: {figure}")
    return 0


def _open_store(path):
    return HapticStore(path) if path is not None else None


def _model(args, c) -> int:
    store = _open_store(c["store"])
    try:
        model = build_model(c["object"], c["contacts"], c["trials"], store=store)
    finally:
        if store is not None:
            store.close()
    figure = None
    if c["plot"] is not None:
        c["plot"].mkdir(parents=True, exist_ok=True)
        figure = str(phase_plane(model, c["plot"] / f"model_{c['object']}_{c['contacts']}.png"))
    clusters = equilibrium_clusters(model)
    summary = {"object": model.name, "contacts": model.contacts, "trials": model.trials,
               "probes": model.probes, "visited_states": model.visited,
               "upper_half_visits": model.upper_half(),
               "clusters": [list(cl) for cl in clusters], "figure": figure}
    if args.json:
        print(json.dumps(summary))
    else:
        print(f"{model.name}, {model.contacts} contacts: {model.trials} trials, {model.probes} probes, "
              f"{model.visited} visited states, {model.upper_half()} visits with eps_w rising; "
              f"{len(clusters)} clusters of equilibria")
        if figure:
            print(f"figure: {figure}")
    return 0


def _reproduce(args, c) -> int:
    out = c["out"]
    out.mkdir(parents=True, exist_ok=True)
    store_path = c["store"] or out / "haptic.sqlite"
    with HapticStore(store_path) as store:
        result = reproduce(out, c["trials"], store=store)
    if args.json:
        print(json.dumps(result))
    else:
        print((out / "tables.md").read_text(), end="")
        print(f"written: {out / 'tables.md'}, {out / 'haptic.json'}, "
              + ", ".join(result["figures"]))
    return 0


def _figure20(args, c) -> int:
    store = _open_store(c["store"])
    try:
        models = {n: {k: build_model(n, k, c["trials"], store=store) for k in (2, 3)}
                  for n in CANDIDATES}
    finally:
        if store is not None:
            store.close()
    runs = []
    for seed in range(c["runs"]):
        r = figure20_run(models, seed=seed, mu_task=c["mu_task"])
        runs.append({"seed": seed, "outcome": r.outcome, "probes": r.probes,
                     "contacts": len(r.final_points), "mu0": r.mu0_true if math.isfinite(r.mu0_true) else None,
                     "meets_task": r.mu0_true <= c["mu_task"], "candidates": r.candidates,
                     "steps": figure20_lines(r, CANDIDATES, c["mu_task"])})
    met = [r for r in runs if r["meets_task"]]
    if args.json:
        print(json.dumps({"trials_per_model": c["trials"], "mu_task": c["mu_task"], "runs": runs}))
        return 0
    print(f"Figure 20: a trapezoid among {len(CANDIDATES)} candidates ({', '.join(CANDIDATES)}), "
          f"mu_task = {c['mu_task']:g}, two contacts at theta = (0, pi); models of "
          f"{c['trials']} trials each")
    for r in runs:
        print(f"  seed {r['seed']}: {r['outcome']} at t = {r['probes'] - 1}, {r['contacts']} contacts, "
              f"mu0 {_fmt_mu(r['mu0'])}{' (meets the task)' if r['meets_task'] else ''}, "
              f"{len(r['candidates'] or [])} candidates left")
    print(f"{len(met)} of {len(runs)} runs end with a grasp needing mu <= {c['mu_task']:g}")
    shown = met[0] if met else runs[0]
    print(f"the steps of seed {shown['seed']}{' (the first that meets the task)' if met else ''}:")
    for line in shown["steps"]:
        print(f"  {line}")
    return 0


def _compensate(args, c) -> int:
    store = _open_store(c["store"])
    try:
        result = compensation_study(c["object"], c["contacts"], c["runs"], c["trials"],
                                    mu_task=c["mu_task"], store=store)
    finally:
        if store is not None:
            store.close()
    if args.json:
        print(json.dumps(result))
        return 0
    print(f"{result['object']}, {result['contacts']} contacts, {result['runs']} trials each, "
          f"mu_task = {result['mu_task']:g}, the object's model of {result['trials_per_model']} trials:")
    for label, key in (("fixed policy (Phi1 alone)", "fixed_policy"),
                       ("random compensation (Section 4.1)", "compensated")):
        r = result[key]
        print(f"  {label}: {r['meets_task']} of {result['runs']} need mu <= {result['mu_task']:g}; "
              f"{r['limit']} at the probe limit; {r['mean_probes']:.1f} probes and "
              f"{r['mean_random_actions']:.1f} random actions per trial")
    return 0


def _recognise(args, c) -> int:
    store = _open_store(c["store"])
    try:
        models = {n: {c["contacts"]: build_model(n, c["contacts"], c["trials"], store=store)}
                  for n in c["candidates"]}
    finally:
        if store is not None:
            store.close()
    trial = grasp_trial(c["object"], c["contacts"], c["seed"])
    states = [(s[2], s[3]) for s in trial.states]
    steps = []
    for i in range(1, len(states) + 1):
        names = recognise(states[:i], models, c["contacts"])
        if not steps or steps[-1][1] != names:
            steps.append((i - 1, names))
    if args.json:
        print(json.dumps({"object": c["object"], "contacts": c["contacts"], "seed": c["seed"],
                          "trials_per_model": c["trials"], "probes": trial.probes,
                          "mu0": trial.mu0 if math.isfinite(trial.mu0) else None,
                          "steps": [{"t": t, "candidates": n} for t, n in steps]}))
        return 0
    print(f"{c['object']}, {c['contacts']} contacts, seed {c['seed']}: {trial.outcome} after "
          f"{trial.probes} probes, mu0 {_fmt_mu(trial.mu0)}; candidates ({c['trials']} trials "
          f"per model):")
    for t, names in steps:
        print(f"  t = {t}: {', '.join(names) if names else 'none'}")
    return 0


def _eos(args, c) -> int:
    rows = beside_eos(random_trials=c["trials"])
    if args.json:
        print(json.dumps(rows))
    else:
        print(_format_beside(rows))
    return 0


def _format_beside(rows) -> str:
    """``eos haptic eos``: the rows of :func:`eos_bridge.haptic.beside_eos` in words."""
    lines = []
    for row in rows:
        q = row["eos_quality"]
        lines += [
            f"{row['object']}: EOS {row['eos_outcome']}, final.quality epsilon "
            f"{q['epsilon']:.4f} at mu {q['mu']:g} (LP force closure {q['force_closure_lp']}); "
            f"mu0 in space {row['eos_mu0_space']:.3f}",
            f"  cross-section: a circle of radius {row['section_radius']:.2f}; the EOS's contacts at "
            + ", ".join(f"{a:.0f}" for a in row["eos_contact_angles_deg"])
            + f" deg need mu0 {row['eos_mu0_section']:.3f}",
            f"  control basis: Phi1 from the EOS's contacts ends at "
            + ", ".join(f"{a:.0f}" for a in row["phi1_from_eos_angles_deg"])
            + f" deg ({row['phi1_from_eos_probes']} probes): mu0 {row['phi1_from_eos_mu0_section']:.3f}"
            f" in the section, {row['phi1_from_eos_mu0_space']:.3f} in space; from "
            f"{row['phi1_random_trials']} random starts median mu0 in space "
            f"{row['phi1_random_median_mu0_space']:.3f} (max {row['phi1_random_max_mu0_space']:.3f})",
            f"  less friction (mu0 in space, Phi1 from the EOS's contacts against the EOS): "
            f"{row['less_friction']}",
        ]
    return "\n".join(lines)


def _bench(args, c) -> int:
    import os


    result = {}
    for obj, k in (("square", 2), ("square", 3), ("circle", 3)):
        result[f"{obj}/{k}"] = trials_per_second(obj, k, c["trials"])
    if args.json:
        print(json.dumps({"trials_per_second": result, "trials": c["trials"],
                          "cpus": os.cpu_count()}))
    else:
        for key, value in result.items():
            print(f"{key}: {value:.1f} trials per second (one core, the seed's noise)")
    return 0


_COMMANDS = {"objects": _objects, "trial": _trial, "model": _model, "reproduce": _reproduce,
             "figure20": _figure20, "compensate": _compensate, "recognise": _recognise,
             "eos": _eos, "bench": _bench}
