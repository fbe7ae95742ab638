"""``eos sensitivity SPEC``: Morris screening of the open constants against every finding.

The options and the spec are checked first (one line and exit status 2 for what is
wrong); :func:`eos_bridge.calibration.run_sensitivity` does the work.
"""

from __future__ import annotations

import sys
from pathlib import Path

from ..calibration import check_sensitivity, check_workers, load_sensitivity_spec, run_sensitivity
from ..checks.limits import ArgumentError
from ..experiments import SpecError, SweepInterrupted
from ._common import add_worker_options, error_line

__all__ = ["add_parser", "main_sensitivity"]


def add_parser(commands) -> None:
    """Add ``eos sensitivity`` to the ``eos`` command's subparsers."""
    sens = commands.add_parser("sensitivity", help="Morris screening of the open constants "
                                                   "against every finding (a TOML spec)")
    sens.add_argument("spec", metavar="SPEC", help="a sensitivity spec (TOML): constants, "
                                                   "ranges, experiments, seeds, trajectories")
    sens.add_argument("--out", metavar="DIR", default="out/sensitivity",
                      help="where to write sensitivity.json, .md and .png "
                           "(default out/sensitivity)")
    sens.add_argument("--store", metavar="FILE", help="the results store (default "
                                                      "DIR/store.sqlite); a rerun resumes")
    add_worker_options(sens)


def main_sensitivity(args) -> int:
    """``eos sensitivity``: check everything (exit 2 with one line if bad), then run."""
    try:
        jobs, scheduler = check_workers(args.jobs, args.scheduler)
    except SpecError as error:
        return error_line(str(error))
    out = Path(args.out)
    if out.exists() and not out.is_dir():
        return error_line(f"--out {args.out} is a file, not a folder")
    try:
        spec = load_sensitivity_spec(args.spec)
        check_sensitivity(spec)  # SALib and the overrides checked before anything runs
    except ImportError:
        return error_line("eos sensitivity needs SALib: pip install 'eos-bridge[calibration]'")
    except (SpecError, ArgumentError) as error:
        return error_line(str(error))
    try:
        result = run_sensitivity(spec, out, store=args.store, jobs=jobs,
                                 scheduler=scheduler, quiet=args.quiet,
                                 note=None if args.quiet else
                                 (lambda line: print(line, file=sys.stderr)))
    except SweepInterrupted as stop:
        print(f"eos: interrupted: {stop.done} of {stop.total} done (rerun to finish the rest)",
              file=sys.stderr)
        return 130
    print(f"{spec.name}: {len(result['samples'])} points, {result['runs']} episodes "
          f"({result['ran']} run now), {len(result['indices'])} findings moved; "
          f"{result['wall_s']:.1f} s; {out / 'sensitivity.md'}")
    return 0
