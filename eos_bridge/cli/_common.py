"""What every subcommand's handler shares: its one error line, and the workers' options."""

from __future__ import annotations

import sys

__all__ = ["error_line", "add_worker_options"]

#: An error line longer than this is cut (a value echoed back can be any length).
MAX_ERROR = 400


def error_line(message: str, status: int = 2, command: str = "eos") -> int:
    """Print one line ``COMMAND: error: MESSAGE`` on standard error; return ``status``.

    Whitespace runs (a newline of an echoed value too) become one space, and a message
    over :data:`MAX_ERROR` characters is cut there, so it is always one line.
    """
    text = " ".join(str(message).split())
    if len(text) > MAX_ERROR:
        text = text[:MAX_ERROR] + "..."
    print(f"{command}: error: {text}", file=sys.stderr)
    return status


def add_worker_options(parser) -> None:
    """``--jobs``, ``--scheduler`` and ``--quiet``, as a command that runs episodes on the
    sweep's workers takes them (checked by :func:`eos_bridge.calibration.check_workers`)."""
    parser.add_argument("--jobs", metavar="N", help="local worker processes (default: the cores)")
    parser.add_argument("--scheduler", metavar="local:N|ADDRESS",
                        help="run on a Dask cluster: local:N starts a LocalCluster of N "
                             "workers on 127.0.0.1; else a scheduler's address")
    parser.add_argument("--quiet", action="store_true", help="no progress bar, no notes")
