"""``eos learn``: a learned sub-rating table from finished episodes, or ``--evaluate``."""

from __future__ import annotations

import sqlite3
import sys

from ..checks.limits import ArgumentError
from ..checks.paths import check_writable_file
from ..episode.learned import check_table
from ..learning.credit import LearnError, learn_table
from ..learning.evaluate import main_evaluate
from ..learning.store import open_episodes

__all__ = ["main_learn"]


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
