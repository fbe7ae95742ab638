"""``eos calibrate SPEC``: an Optuna fit of the open constants to the training findings.

The options, the spec and the study are checked first (one line and exit status 2 for
what is wrong); :func:`eos_bridge.calibration.run_calibration` does the work and writes
the named calibration.
"""

from __future__ import annotations

import sys
from pathlib import Path

from ..calibration import (check_calibration, check_workers, load_calibration_spec,
                           run_calibration, shipped_specs)
from ..checks.limits import ArgumentError
from ..experiments import SpecError, SweepInterrupted
from ._common import add_worker_options, error_line

__all__ = ["add_parser", "main_calibrate"]


def add_parser(commands) -> None:
    """Add ``eos calibrate`` to the ``eos`` command's subparsers."""
    cal = commands.add_parser("calibrate", help="fit the open constants to the training "
                                                "findings (Optuna; a TOML spec)")
    cal.add_argument("spec", metavar="SPEC", help="a calibration spec (TOML) or a shipped "
                                                  f"one's name ({', '.join(shipped_specs())})")
    cal.add_argument("--store", metavar="FILE", help="the results store (default "
                                                     "DIR/store.sqlite)")
    cal.add_argument("--trials", metavar="N", help="finish the fit at N trials in all "
                                                   "(default the spec's); a rerun resumes")
    cal.add_argument("--out", metavar="DIR", default="out/calibrate",
                     help="where to write NAME.toml, calibration.json, .md and history.png "
                          "(default out/calibrate)")
    cal.add_argument("--study", metavar="FILE", help="Optuna's SQLite storage (default "
                                                     "DIR/study.sqlite)")
    add_worker_options(cal)


def main_calibrate(args) -> int:
    """``eos calibrate``: check everything (exit 2 with one line if bad), then fit."""
    try:
        jobs, scheduler = check_workers(args.jobs, args.scheduler)
    except SpecError as error:
        return error_line(str(error))
    trials = None
    if args.trials is not None:
        text = str(args.trials).strip()
        trials = int(text) if text.isdigit() else 0
        if trials < 1:
            return error_line(f"--trials must be an integer >= 1, got {args.trials[:40]!r}")
    out = Path(args.out)
    if out.exists() and not out.is_dir():
        return error_line(f"--out {args.out} is a file, not a folder")
    for flag, value in (("--store", args.store), ("--study", args.study)):
        if value is not None and (Path(value).is_dir() or not Path(value).parent.is_dir()):
            return error_line(f"{flag} must name a file in an existing folder, got {value[:80]}")
    try:
        spec = load_calibration_spec(args.spec)
        check_calibration(spec, Path(args.study) if args.study else out / "study.sqlite")
    except ImportError:
        return error_line("eos calibrate needs Optuna: pip install 'eos-bridge[calibration]'")
    except (SpecError, ArgumentError) as error:
        return error_line(str(error))
    try:
        result = run_calibration(spec, out, store=args.store, study=args.study, trials=trials,
                                 jobs=jobs, scheduler=scheduler, quiet=args.quiet,
                                 note=None if args.quiet else
                                 (lambda line: print(line, file=sys.stderr)))
    except SweepInterrupted as stop:
        print(f"eos: interrupted: {stop.done} of {stop.total} episodes of the trials done "
              "(rerun to resume the fit)", file=sys.stderr)
        return 130
    best = result["best"]
    print(f"{spec.name}: {len(result['trials'])} trials ({result['ran_now']} now), "
          f"{result['episodes']} episodes ({result['episodes_run']} run now), "
          f"{result['wall_s']:.1f} s; best trial {best['number']} loss {best['loss']:.4f}; "
          f"{result['paths']['calibration']}")
    return 0
