"""``eos prolog FILE.pl``: experiments written in Prolog, run with the EOS loaded.

:func:`run_script` consults a Prolog file in the process's engine (the whole EOS and
the foreign predicates loaded), runs its goal and returns the exit status SWI-Prolog
would give (``prolog/script.pl``, design.md section 11): 0 on success, 1 if the goal
failed, 2 if it raised an exception nobody caught (with SWI-Prolog's message on
standard error), N if the script called ``halt(N)``.

Plain ``swipl FILE.pl`` cannot run these scripts on SWI-Prolog 9.0: the numeric core
is Python, and only a Python process that embeds SWI-Prolog (pyswip) can register it
as foreign predicates.  SWI-Prolog gains the opposite direction, Prolog embedding
Python (janus, ``library(janus)``), in 9.1.12.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Sequence

from ..bridge import PlString, PrologError, Var, engine
from .scene import ArgumentError

__all__ = ["run_script", "interactive"]


def _engine():
    return engine()


def run_script(path, goals: Sequence[str] = (), args: Sequence[str] = ()) -> int:
    """Consult ``path`` and run ``goals`` (default: its main goal, else ``main``).

    Parameters
    ----------
    path : str or pathlib.Path
        A Prolog file.
    goals : sequence of str
        Goals as ``swipl -g`` takes them (text, read in module ``user``), run
        in order; the first that does not succeed decides the status.
    args : sequence of str
        What ``current_prolog_flag(argv, Argv)`` gives the script.

    Returns
    -------
    int
        The exit status: 0, 1 (a goal failed, or the script called
        ``abort``), 2 (an uncaught exception), or the N of the script's
        ``halt(N)``.

    Raises
    ------
    eos_bridge.episode.scene.ArgumentError
        (a ``ValueError``) if ``path`` is not a readable file, or a goal or an
        argument is not a string.
    """
    file = Path(path)
    if not file.is_file():
        raise ArgumentError("file", f"must be a Prolog file, got {path} "
                                    f"({'a directory' if file.is_dir() else 'no such file'})")
    for name, values in (("goal", goals), ("args", args)):
        if isinstance(values, (str, bytes)) or not all(isinstance(v, str) for v in values):
            raise ArgumentError(name, f"must be a list of strings, got {values!r}")

    eng = _engine()
    # Nothing of Python's may stay buffered: a halt that goal expansion cannot
    # see ends the process from inside SWI-Prolog.
    sys.stdout.flush()
    sys.stderr.flush()
    try:
        (_, _, _, status) = eng.once("eos_script", "run_script", str(file.resolve()),
                                     [PlString(g) for g in goals], list(args), Var())
    except PrologError:
        # halt(N) in the script unwinds past run_script/4 ('$aborted'); so does
        # abort/0, which swipl reports and ends with status 1.
        halted = eng.call("eos_script", "script_halt_status", Var())
        if halted is None:
            print("% Execution Aborted", file=sys.stderr, flush=True)
            return 1
        status = halted[0]
    return int(status)


def interactive() -> int:
    """The interactive top level (``eos prolog`` without a file); ``halt.`` leaves it."""
    eng = _engine()
    eng.once("eos_script", "set_engine_mode", "interactive")
    print("EOS loaded: bb_get/2, bb_put/2, controller:run/2, foreign:* are available. "
          "halt. to leave.")
    sys.stdout.flush()
    eng.call("user", "prolog")
    return 0
