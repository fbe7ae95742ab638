"""SWI-Prolog started for pyswip with its C-stack guard: a deep term is an error, not a crash.

pyswip starts SWI-Prolog on import with ``--nosignals``, and without its signal
handling SWI-Prolog cannot catch a C-stack overflow: reading, compiling or
converting a term nested some ten thousand deep (a line of an ``eos prolog`` script,
a ``--learned`` table, a Stansfield input) overran the C stack and the process
died of SIGSEGV with no message, where ``swipl`` says ``C-stack limit exceeded``.
So :func:`pyswip_module` starts SWI-Prolog first, through the same library pyswip
finds (its ``core`` module, imported alone), with its signal handling on but
``--sigalert=0`` (no signal for thread interrupts), and then gives Python back
every signal handler it had except SIGSEGV's, which is SWI-Prolog's C-stack guard:
Ctrl-C, SIGTERM and SIGPIPE behave as before.  pyswip's own start then finds
SWI-Prolog running and changes nothing.

Import this (``from ._swipl import pyswip_module``) before anything imports pyswip.
"""

from __future__ import annotations

import ctypes
import importlib
import importlib.util
import signal
import sys
import types

__all__ = ["pyswip_module"]

_KEEP = {signal.SIGSEGV}  # SWI-Prolog's C-stack guard


def _core():
    """pyswip's ``core`` (the library, found as pyswip finds it) without its package,
    whose import would start SWI-Prolog with ``--nosignals``."""
    if "pyswip.core" in sys.modules:
        return sys.modules["pyswip.core"]
    spec = importlib.util.find_spec("pyswip")
    stub = types.ModuleType("pyswip")
    stub.__path__ = list(spec.submodule_search_locations)
    stub.__spec__ = spec
    sys.modules["pyswip"] = stub
    try:
        return importlib.import_module("pyswip.core")
    finally:
        del sys.modules["pyswip"]


def _start(core) -> None:
    lib = core._lib
    is_initialised = lib.PL_is_initialised
    is_initialised.argtypes, is_initialised.restype = [ctypes.c_void_p, ctypes.c_void_p], \
        ctypes.c_int
    if is_initialised(None, None):
        return
    handlers = {}
    for number in signal.valid_signals():
        try:
            handlers[number] = signal.getsignal(number)
        except (OSError, ValueError):
            pass
    args = [b"python", b"-q", b"--sigalert=0"]
    if core.SWI_HOME_DIR:
        args.append(b"--home=" + str(core.SWI_HOME_DIR).encode())
    argv = (ctypes.c_char_p * (len(args) + 1))(*args, None)
    initialise = lib.PL_initialise
    initialise.argtypes, initialise.restype = [ctypes.c_int, ctypes.c_void_p], ctypes.c_int
    if not initialise(len(args), argv):
        return  # pyswip's own start says why
    # With its signals on, SWI-Prolog collects atoms and clauses in a thread of its own
    # ('gc'), at times of that thread's choosing; pyswip's --nosignals start had the
    # thread that found the garbage collect it.  Keep that: a run's whole work is then
    # done in its own thread, and callgrind's counts of it repeat (eos bench).
    new_term, to_term, call = lib.PL_new_term_ref, lib.PL_chars_to_term, lib.PL_call
    new_term.argtypes, new_term.restype = [], ctypes.c_size_t
    to_term.argtypes, to_term.restype = [ctypes.c_char_p, ctypes.c_size_t], ctypes.c_int
    call.argtypes, call.restype = [ctypes.c_size_t, ctypes.c_void_p], ctypes.c_int
    goal = new_term()
    if to_term(b"set_prolog_gc_thread(false)", goal):
        call(goal, None)
    for number, handler in handlers.items():
        if number in _KEEP or handler is None:  # None: not Python's to restore
            continue
        try:
            signal.signal(number, handler)
        except (OSError, ValueError, TypeError):
            pass


def pyswip_module():
    """The ``pyswip`` package, SWI-Prolog started with its C-stack guard (see above)."""
    if "pyswip" not in sys.modules:
        core = _core()
        _start(core)
    import pyswip

    if not hasattr(pyswip, "core"):  # imported under the stub: not set on the package
        pyswip.core = sys.modules["pyswip.core"]
    return pyswip
