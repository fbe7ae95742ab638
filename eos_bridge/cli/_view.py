"""``eos view TRACE.jsonl [--out PAGE.html]``: a trace's viewer page, and the check of the
``--view`` option of ``eos run`` and ``eos jaw`` (the parser is ``_main.py``'s)."""

from __future__ import annotations

import importlib.util
from pathlib import Path

from ..checks.limits import ArgumentError, clip
from ..checks.paths import check_writable_file
from ..view import TraceError, read_trace_file, write_view
from ._common import error_line

__all__ = ["view_command", "check_view_option", "available"]


def available() -> bool:
    """Whether plotly (the ``view`` extra) is installed, without importing it."""
    return importlib.util.find_spec("plotly") is not None


def check_view_option(flag: str, path) -> None:
    """``--view``/``--out``: plotly installed and the path writable, or ArgumentError."""
    if not available():
        raise ArgumentError(flag.lstrip("-"), "needs plotly: pip install 'eos-bridge[view]' "
                                              "(make setup installs it)")
    check_writable_file(flag, path)


def view_command(args) -> int:
    """``eos view``: read and check TRACE, then write the page; one line and exit 2 on bad input."""
    out = args.out if args.out is not None else str(Path(args.trace).with_suffix(".html"))
    try:
        if Path(out).resolve() == Path(args.trace).resolve():
            raise ArgumentError("out", f"names the trace itself, {clip(out)}")
        check_view_option("--out", out)
        entries = read_trace_file(args.trace)
    except ArgumentError as error:
        return error_line(f"--{error.argument} {error.reason}")
    except TraceError as error:
        return error_line(str(error))
    try:
        written = write_view(entries, out, title=f"EOS trace {Path(args.trace).name}: "
                                                 f"{len(entries)} cycles")
    except OSError as error:
        return error_line(f"could not write {clip(out)} ({error.strerror or error}); nothing was "
                      f"written", 1)
    print(f"view: {written['path']} ({written['bytes'] / 1e6:.1f} MB, {written['frames']} of "
          f"{written['cycles']} cycles as frames)")
    return 0
