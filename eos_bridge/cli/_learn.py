"""``eos learn``: a learned sub-rating table from finished episodes, or ``--evaluate``."""

from __future__ import annotations

import sqlite3
import sys
from pathlib import Path

from ..checks.limits import ArgumentError
from ..checks.paths import check_writable_dir, check_writable_file
from ..episode.learned import check_table
from ..learning import LearnError, Plan, check_source, learn_table, open_episodes, verdict
from ..learning.evaluate import evaluate  # from its module: the function shares its name

__all__ = ["main_learn", "main_evaluate"]


def main_learn(args) -> int:
    """``eos learn``: write a table from a store, or ``--evaluate`` (learn_eval)."""
    if args.evaluate:
        return main_evaluate(args)
    if not args.store:
        print("eos: error: eos learn needs STORE (or --evaluate)", file=sys.stderr)
        return 2
    if not args.out:
        print("eos: error: --out TABLE.pl is needed", file=sys.stderr)
        return 2
    try:  # a new or regular file in a folder that can be written: never a device or pipe
        out = check_writable_file("--out", args.out)
    except ArgumentError as error:
        print(f"eos: error: --out {error.reason}", file=sys.stderr)
        return 2
    try:
        scale = "auto" if args.scale == "auto" else float(args.scale)
        min_visits = int(args.min_visits)
        rows, n, tau = learn_table(open_episodes(args.store), out, scale, min_visits,
                                   source=str(args.store))
    except (LearnError, sqlite3.Error, OSError) as error:
        print(f"eos: error: {error}", file=sys.stderr)
        return 2
    except ValueError as error:
        print(f"eos: error: --scale or --min-visits: {error}", file=sys.stderr)
        return 2
    try:
        check_table(out)
    except ArgumentError as error:  # pragma: no cover - the writer and reader disagree
        print(f"eos: error: the table written does not read back: {error.reason}",
              file=sys.stderr)
        return 1
    print(f"{out}: {len(rows)} rows from {n} episodes (tau {tau:.4g} cycles)")
    return 0


def _positive_int(text, flag: str) -> int:
    try:
        value = int(str(text).strip())
    except ValueError:
        value = 0
    if value < 1:
        raise LearnError(f"{flag} must be an integer >= 1, got {text}")
    return value


def main_evaluate(args) -> int:
    """``eos learn [STORE] --evaluate [--out DIR] [--train N] [--heldout N] [--wl ...]``."""
    try:
        plan = Plan.quick() if args.quick else Plan()
        if args.train:
            plan.train = _positive_int(args.train, "--train")
            plan.curve = tuple(n for n in plan.curve if n < plan.train)
        if args.heldout:
            plan.heldout = _positive_int(args.heldout, "--heldout")
        if args.jobs:
            plan.jobs = _positive_int(args.jobs, "--jobs")
        if args.wl:
            try:
                wl = tuple(float(w) for w in args.wl.split(","))
            except ValueError:
                wl = ()
            if not wl or not all(0 < w < 1 for w in wl):
                raise LearnError(f"--wl must be numbers in (0, 1), got {args.wl}")
            plan.wl = wl
        try:  # made (with its parents) if missing: the default works in a fresh clone
            out = check_writable_dir("--out", args.out or "out/learn", parents=True)
        except ArgumentError as error:
            raise LearnError(f"--out {error.reason}") from None
        store = Path(args.store) if args.store else None
        if store is not None and not store.is_file():
            raise LearnError(f"STORE {store}: no such file")
        if store is not None:
            check_source(store)  # a damaged or foreign store: said before anything runs
        summary = evaluate(plan, out, store)
    except LearnError as error:
        print(f"eos: error: {error}", file=sys.stderr)
        return 2
    for line in verdict(summary, plan):
        print(line)
    print(f"report: {out / 'report.md'}")
    return 0
