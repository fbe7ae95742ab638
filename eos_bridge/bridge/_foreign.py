"""The Python side of the bridge: the images of Prolog terms, the foreign predicates'
registry, goals called from Python, Ctrl-C during a goal.

Both directions go through the C extension :mod:`eos_bridge.bridge._native`
(``_native.c``): a foreign predicate is a row (name, argument spec, result spec,
Python function) that :func:`register` hands to its one entry, which reads the
arguments by the spec, calls the function and unifies what it returns by the result
spec; :func:`call` runs a goal with the same conversion of its arguments and answer.

Python values and Prolog terms correspond so: integers (numpy's too) are Prolog
integers (int64: a larger one raises ``OverflowError``, never wraps), other reals
floats, ``str`` atoms (:class:`PlString` strings), lists, tuples and numpy arrays
lists, :class:`Compound` compound terms, ``bool`` the atoms ``true``/``false``,
``None`` the atom ``none``, :class:`Var` a fresh variable (one per object).  A Prolog
term reads back as ``int``, ``float``, ``str``, :class:`PlString`, ``list``,
:class:`Compound` or :class:`Var`.

A Python exception in a foreign predicate arrives in Prolog as
``error(python_error(Name/Arity, Class, Message), _)``; a Prolog exception of a goal
called from Python arrives as :class:`PrologError` with SWI-Prolog's own message.
A foreign predicate cannot open a nested Prolog query; none here needs to.
"""

from __future__ import annotations

import ctypes
import signal
import threading
from dataclasses import dataclass
from typing import Any, Callable, Sequence

from ._swipl import pyswip_module

__all__ = ["Compound", "PlString", "Var", "PrologError", "register", "registered", "call",
           "consult", "native", "ARGUMENT_KINDS", "RESULT_KINDS", "FOREIGN_MODULE"]

#: The Prolog module that holds the foreign predicates (see ``prolog/foreign.pl``).
FOREIGN_MODULE = "foreign"


@dataclass(frozen=True)
class Compound:
    """A compound Prolog term ``name(arg1, ...)`` that is not a list."""

    name: str
    args: tuple

    def __repr__(self) -> str:
        return f"{self.name}({', '.join(map(repr, self.args))})"


class PlString(str):
    """A ``str`` that becomes a Prolog string instead of an atom."""


class Var:
    """A fresh Prolog variable, for an output argument."""

    def __repr__(self) -> str:
        return "_"


class PrologError(RuntimeError):
    """A Prolog goal called from Python raised an exception.

    ``str(error)`` is the message SWI-Prolog prints for it; ``error.term`` is the
    exception term, read back as Python values.
    """

    def __init__(self, message: str, term: Any = None):
        super().__init__(message)
        self.term = term


#: What a foreign predicate's argument may be, and what the function gets for it (the
#: C entry's one-letter code of each kind; ``_native.c`` reads them).  A bad argument is
#: a ``TypeError`` naming it ("expected a number, got 'x'").
ARGUMENT_KINDS = {
    "int": "i",      # an integer: int
    "float": "f",    # a number: float
    "floats": "F",   # a proper list of numbers: a list of floats
    "point": "p",    # a list of exactly 3 finite numbers: a 3-tuple of floats
    "points": "P",   # a list of exactly 3 such lists: a 3-tuple of 3-tuples
    "atom": "a",     # an atom: str
    "env": "e",      # a list of objects: parsed once (see environments), then by value
    "term": "t",     # any term: its Python image
}

#: What a foreign predicate's output is made from.
RESULT_KINDS = {
    "term": "t",     # any value, by its type (the correspondence above)
    "float": "f",    # a number
    "int": "i",      # an integer
    "floats": "F",   # a sequence of numbers
    "atom": "a",     # a str
}

_MISSING = ("the bridge's C extension eos_bridge.bridge._native is not built: `make setup` "
            "builds it (it needs a C compiler and Python's headers: Debian's build-essential "
            "and python3-dev)")
_NATIVE: list = []


def native():
    """The C extension, imported once SWI-Prolog has started.

    Its ``PL_*`` symbols resolve against the libswipl pyswip loaded, made global here.
    """
    if not _NATIVE:
        core = pyswip_module().core
        ctypes.CDLL(core._path, mode=ctypes.RTLD_GLOBAL)
        try:
            from . import _native  # noqa: PLC0415 - needs libswipl loaded first
        except ImportError as error:
            raise ImportError(_MISSING) from error
        _native.init(Var, Compound, PlString, _INTERRUPT)
        _NATIVE.append(_native)
    return _NATIVE[0]


# ----------------------------------------------------------------------------------
# Foreign predicates

_REGISTERED: dict[tuple[str, int], Callable] = {}


def _codes(kinds: Sequence[str], table: dict, what: str) -> str:
    if isinstance(kinds, str):
        raise TypeError(f"the {what} spec must be a sequence of kinds, got {kinds!r}")
    for kind in kinds:
        if kind not in table:
            raise ValueError(f"unknown {what} kind {kind!r}: one of {', '.join(table)}")
    return "".join(table[kind] for kind in kinds)


def register(name: str, args: Sequence[str], results: Sequence[str], function: Callable,
             semidet: bool = False, *, module: str = FOREIGN_MODULE) -> None:
    """Make ``function`` the foreign predicate ``module:name/arity`` (one row of the table).

    Parameters
    ----------
    name : str
        The predicate's name.
    args : sequence of str
        The argument spec: one kind of :data:`ARGUMENT_KINDS` per input argument.
    results : sequence of str
        The result spec: one kind of :data:`RESULT_KINDS` per output argument.  The
        outputs follow the inputs, so the arity is ``len(args) + len(results)``.
    function : callable
        Called with one value per input argument.  Its result fills the outputs: the
        value itself for one output, a sequence of as many values for several,
        ignored for none.
    semidet : bool
        Whether a result of ``None`` (a false one, without outputs) makes the
        predicate fail.
    module : str
        The Prolog module the predicate lives in.

    Registering a name and arity again replaces the row.  A Python exception raised by
    ``function`` or by a conversion becomes the Prolog exception
    ``error(python_error(Name/Arity, ExceptionClass, Message), _)``.
    """
    codes_in = _codes(args, ARGUMENT_KINDS, "argument")
    codes_out = _codes(results, RESULT_KINDS, "result")
    native().register(module, name, function, codes_in, codes_out, bool(semidet))
    _REGISTERED[(name, len(codes_in) + len(codes_out))] = function


def registered() -> list[tuple[str, int]]:
    """The ``(name, arity)`` of every foreign predicate registered so far."""
    return sorted(_REGISTERED)


# ----------------------------------------------------------------------------------
# Goals called from Python


# Ctrl-C during a goal.  While a goal runs, SIGINT only sets a flag; the next foreign
# predicate raises it in Prolog, which unwinds the goal, and call() raises
# KeyboardInterrupt when the goal is back (tests/test_signals.py).  Python's own
# handler would raise KeyboardInterrupt inside whatever foreign predicate runs, as a
# Python error of that predicate.
_INTERRUPT: list[bool] = []


def _on_sigint(signum, frame) -> None:
    _INTERRUPT.append(True)


def _catch_sigint():
    """Install the flag-setting handler if Python's default one is in force (main thread)."""
    if threading.current_thread() is not threading.main_thread():
        return None
    previous = signal.getsignal(signal.SIGINT)
    if previous is not signal.default_int_handler:
        return None  # someone else's (a worker that ignores SIGINT, a test): leave it
    signal.signal(signal.SIGINT, _on_sigint)
    return previous


def _release_sigint(previous) -> None:
    """Put the default handler back; a Ctrl-C met meanwhile becomes KeyboardInterrupt here."""
    if previous is None:
        return
    signal.signal(signal.SIGINT, previous)
    if _INTERRUPT:
        _INTERRUPT.clear()
        raise KeyboardInterrupt


def consult(path: str) -> None:
    """Load a Prolog file into module ``user``, by ``consult/1`` itself.

    The bootstrap: it needs nothing loaded, so the engine loads ``prolog/load.pl``
    (which defines ``eos:pycall/2``) with it.  A file that does not load raises
    :class:`PrologError`; the details are on standard error, where SWI-Prolog
    prints them.
    """
    if native().call("user", "consult", (path,)) is None:
        raise PrologError(f"could not load {path}")


def call(module: str, name: str, *args: Any) -> tuple | None:
    """Call the goal ``module:name(args...)`` once, as ``eos:pycall/2`` does.

    Pass :class:`Var` for an output.  Returns the arguments as the goal left them (so
    the outputs are at the positions of the ``Var`` arguments), or ``None`` if the goal
    failed.  The goal is built from the values, never from text.

    Raises
    ------
    PrologError
        If the goal raised an exception; the message is SWI-Prolog's own.
    KeyboardInterrupt
        If SIGINT (Ctrl-C) arrived while the goal ran (main thread): the next
        foreign predicate called raised it in Prolog, so the goal stopped there.
    """
    previous = _catch_sigint()
    try:
        goal = Compound(":", (module, Compound(name, args) if args else name))
        answer = native().call("eos", "pycall", (goal, Var()))
        if answer is None:
            raise PrologError(f"eos:pycall/2 failed for {module}:{name}/{len(args)}")
        goal, status = answer
        if status == "true":
            return goal.args[1].args if args else ()
        if status == "false":
            return None
        raise PrologError(str(status.args[0]), status.args[1])
    finally:
        _release_sigint(previous)
