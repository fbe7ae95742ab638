"""``eos reproduce``: every Chapter 5 experiment rerun and judged beside the thesis.

The options are checked first (one line and exit status 2 for a bad one, before any
run); :func:`eos_bridge.experiments.reproduce.reproduce` does the work.
"""

from __future__ import annotations

import sys
from collections import Counter
from pathlib import Path
from typing import Optional

from ..checks.limits import ArgumentError
from ..checks.paths import check_writable_dir
from ..episode.calibrations import load_calibration
from ..experiments import (ABLATIONS, DEFAULT_SEEDS, EXPERIMENTS, OPTIONAL_EXPERIMENTS,
                           PHYSICS_SCOPES, StoreError, StoreFull, SweepInterrupted)
from ..experiments import reproduce as reproduction  # its reproduce(), looked up when called
from ..experiments.readings import GROUP
from ._common import error_line

__all__ = ["main_reproduce"]


def _check_out(out) -> int | None:
    """``--out``: writable before the work (exit 2 naming --out), or None."""
    try:
        check_writable_dir("--out", out if out is not None else "out/reproduce", parents=True)
    except ArgumentError as error:
        text = " ".join(f"--out {error.reason}".split())  # one line, as eos run's errors
        if len(text) > 400:
            text = text[:400] + "..."
        return error_line(text)
    return None


def main_reproduce(args) -> int:
    """``eos reproduce``: check the options (one line and exit 2 if bad), then run."""
    bad = _check_out(args.out)
    if bad is not None:
        return bad
    return _reproduce(args.out, args.only, args.jobs, seeds=args.seeds, store=args.store,
                      ablations=args.ablations, quiet=args.quiet, physics=args.physics,
                      calibration=args.calibration)


def _reproduce(out: Optional[str], only: Optional[str], jobs: Optional[str],
               seeds: Optional[str] = None, store: Optional[str] = None,
               ablations: Optional[str] = None, quiet: bool = False,
               physics: Optional[str] = None, calibration: Optional[str] = None) -> int:
    names = None
    if only is not None:
        names = [n.strip() for n in only.split(",") if n.strip()]
        unknown = [n for n in names if n not in EXPERIMENTS + OPTIONAL_EXPERIMENTS]
        if not names or unknown:
            return error_line(f"--only must be a comma-separated list of "
                          f"{', '.join(EXPERIMENTS + OPTIONAL_EXPERIMENTS)}, got {only[:80]}")
        names = list(dict.fromkeys(names))
    n_jobs = None
    if jobs is not None:
        try:
            n_jobs = int(str(jobs).strip())
        except ValueError:
            n_jobs = 0
        if n_jobs < 1:
            return error_line(f"--jobs must be an integer >= 1, got {jobs[:80]}")
    n_seeds = DEFAULT_SEEDS
    if seeds is not None:
        try:
            n_seeds = int(str(seeds).strip())
        except ValueError:
            n_seeds = 0
        if not 1 <= n_seeds <= 1000:
            return error_line(f"--seeds must be an integer in [1, 1000], got {seeds[:80]}")
    chosen = None
    if ablations is not None:
        known = [a["name"] for a in ABLATIONS]
        chosen = [] if ablations.strip() == "none" else \
            [a.strip() for a in ablations.split(",") if a.strip()]
        if ablations.strip() != "none" and (not chosen or any(a not in known + [GROUP]
                                                              for a in chosen)):
            return error_line(f"--ablations must be none or a comma-separated list of "
                          f"{GROUP}, {', '.join(known)}, got {ablations[:80]}")
        group = [a["name"] for a in ABLATIONS if a.get("group") == GROUP]
        chosen = list(dict.fromkeys(n for a in chosen for n in (group if a == GROUP else [a])))

    scope = "table8" if physics is None else physics.strip()
    if scope not in PHYSICS_SCOPES:
        return error_line(f"--physics must be one of {', '.join(PHYSICS_SCOPES)}, "
                      f"got {physics[:80]}")
    if calibration is not None:
        try:
            load_calibration(calibration)   # checked here; reproduce names it in the report
        except ArgumentError as error:
            return error_line(f"--calibration {error.reason}")
    target = Path(out or "out/reproduce")
    if target.exists() and not target.is_dir():
        return error_line(f"--out must name a directory, got the file {target}")
    if store is not None:
        sp = Path(store)
        if sp.is_dir() or not sp.parent.is_dir():
            return error_line(f"--store must name a file in an existing folder, got {store[:80]}")

    try:
        done = reproduction.reproduce(target, names, n_jobs, seeds=n_seeds, store=store,
                                      ablations=chosen, quiet=quiet, physics=scope,
                                      calibration=calibration, note=None if quiet else
                                      (lambda line: print(line, file=sys.stderr)))
    except SweepInterrupted as stop:
        print(f"eos: interrupted: {stop.done} of {stop.total} done (in the store; rerun to "
              "finish the rest)", file=sys.stderr)
        return 130
    except KeyboardInterrupt:
        print("eos: interrupted", file=sys.stderr)
        return 130
    except StoreFull as full:  # a fault, not bad input: exit 1 as eos run's write failures
        print(f"eos: error: {full}; the store is sound: free some space and rerun to finish",
              file=sys.stderr)
        return 1
    except StoreError as error:
        return error_line(f"--store {error}")
    verdicts = Counter(f["verdict"] for f in done["findings"] if not f.get("construction"))
    by_construction = sum(1 for f in done["findings"] if f.get("construction"))
    s = done["summary"]
    workers = f"on {s['workers']} worker processes" if s["workers"] else "from the store"
    capped = f" (--jobs {s['capped']} capped at the runs to do)" if s.get("capped") else ""
    print(f"{len(done['records'])} runs at {n_seeds} seed{'s' if n_seeds > 1 else ''} "
          f"({s['ran']} run now {workers}{capped}) in {done['wall_s']:.1f} s; findings: "
          + ", ".join(f"{v} {k}" for k, v in sorted(verdicts.items()))
          + f"; {by_construction} agree by construction")
    for key in ("results", "findings_path", "report", "store"):
        print(f"wrote {done[key]}")
    return 0
