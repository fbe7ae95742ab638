"""The one adapter between Prolog and Python: term conversion and foreign predicates.

Everything that crosses the boundary goes through this module, in both directions:

* :func:`read_term` turns a Prolog term into Python values (numbers, ``str`` for atoms,
  lists, :class:`Compound`), and :func:`put_term` builds a Prolog term from Python
  values.  Both talk to ``libswipl`` directly through :mod:`ctypes`, one C call per
  cell, instead of through pyswip's generic conversion (``getTerm``), which builds
  Python wrapper objects and costs many times as much.
* :func:`register` makes a Python function a foreign predicate.  The wrapper converts
  the input arguments, calls the function, converts the result into the output
  arguments and unifies them; any Python exception becomes the Prolog exception
  ``error(python_error(Name/Arity, Class, Message), _)``.

The traps of pyswip 0.3.x that this module absorbs, each with a test in
``tests/test_bridge.py``:

* an exception inside a foreign predicate is printed to ``sys.unraisablehook`` and the
  call merely fails: here it is raised in Prolog, naming the predicate;
* a numpy float (``numpy.float64``) in an output makes the call fail silently: here
  every ``numbers.Real`` becomes a Prolog float, and numpy arrays become lists;
* a Python ``str`` becomes a Prolog string, not an atom: here it becomes an atom
  (use :class:`PlString` for a string);
* generic list conversion costs about 15 empty calls for 9 floats in and out: here a
  float list costs one C call per cell.

A foreign predicate cannot open a nested Prolog query; the numeric core never needs
to, so no foreign predicate here calls back into Prolog.

Importing this module starts the embedded SWI-Prolog (pyswip does so on import).
"""

from __future__ import annotations

import ctypes as C
import json
import math
import numbers
import re
import signal
import threading
from dataclasses import dataclass
from typing import Any, Callable, Sequence

import numpy as np

from ._swipl import pyswip_module

pyswip_module()  # starts the embedded SWI-Prolog, with its C-stack guard
from pyswip import core as _core  # noqa: E402

__all__ = [
    "Compound",
    "PlString",
    "PlainData",
    "Var",
    "read_term",
    "put_term",
    "register",
    "registered",
    "call",
    "consult",
    "PrologError",
    "FOREIGN_MODULE",
]

#: The Prolog module that holds the foreign predicates (see ``prolog/foreign.pl``).
FOREIGN_MODULE = "foreign"

# Our own handle on libswipl, so that the argument types declared here never
# change those pyswip declared on its handle.
_lib = C.CDLL(_core._path, mode=C.RTLD_GLOBAL)

term_t = C.c_size_t
atom_t = C.c_size_t
functor_t = C.c_size_t
foreign_t = C.c_size_t

_PL_VARIABLE, _PL_ATOM, _PL_INTEGER, _PL_RATIONAL, _PL_FLOAT = 1, 2, 3, 4, 5
_PL_STRING, _PL_TERM, _PL_NIL, _PL_BLOB, _PL_LIST_PAIR = 6, 7, 8, 9, 10


def _c(name: str, restype, *argtypes):
    function = getattr(_lib, name)
    function.restype = restype
    function.argtypes = list(argtypes)
    return function


_new_term_ref = _c("PL_new_term_ref", term_t)
_new_term_refs = _c("PL_new_term_refs", term_t, C.c_int)
_copy_term_ref = _c("PL_copy_term_ref", term_t, term_t)
_term_type = _c("PL_term_type", C.c_int, term_t)
_get_float = _c("PL_get_float", C.c_int, term_t, C.POINTER(C.c_double))
_get_int64 = _c("PL_get_int64", C.c_int, term_t, C.POINTER(C.c_int64))
_get_atom = _c("PL_get_atom", C.c_int, term_t, C.POINTER(atom_t))
_atom_chars = _c("PL_atom_chars", C.c_char_p, atom_t)
_get_string = _c("PL_get_string", C.c_int, term_t, C.POINTER(C.c_char_p), C.POINTER(C.c_size_t))
_get_list = _c("PL_get_list", C.c_int, term_t, term_t, term_t)
_get_name_arity = _c("PL_get_name_arity", C.c_int, term_t, C.POINTER(atom_t), C.POINTER(C.c_size_t))
_get_arg = _c("PL_get_arg", C.c_int, C.c_size_t, term_t, term_t)
_put_float = _c("PL_put_float", C.c_int, term_t, C.c_double)
_put_int64 = _c("PL_put_int64", C.c_int, term_t, C.c_int64)
_put_atom = _c("PL_put_atom", C.c_int, term_t, atom_t)
_put_nil = _c("PL_put_nil", C.c_int, term_t)
_put_variable = _c("PL_put_variable", C.c_int, term_t)
_put_term = _c("PL_put_term", C.c_int, term_t, term_t)
_put_string_nchars = _c("PL_put_string_nchars", C.c_int, term_t, C.c_size_t, C.c_char_p)
_cons_list = _c("PL_cons_list", C.c_int, term_t, term_t, term_t)
_cons_functor_v = _c("PL_cons_functor_v", C.c_int, term_t, functor_t, term_t)
_new_atom = _c("PL_new_atom", atom_t, C.c_char_p)
_new_functor = _c("PL_new_functor", functor_t, atom_t, C.c_size_t)
_unify = _c("PL_unify", C.c_int, term_t, term_t)
_compare = _c("PL_compare", C.c_int, term_t, term_t)
_raise_exception = _c("PL_raise_exception", C.c_int, term_t)
_open_foreign_frame = _c("PL_open_foreign_frame", C.c_size_t)
_discard_foreign_frame = _c("PL_discard_foreign_frame", None, C.c_size_t)
_predicate = _c("PL_predicate", C.c_void_p, C.c_char_p, C.c_int, C.c_char_p)
_call_predicate = _c("PL_call_predicate", C.c_int, C.c_void_p, C.c_int, C.c_void_p, term_t)
_PL_Q_NODEBUG, _PL_Q_CATCH_EXCEPTION = 0x04, 0x08
_get_nchars = _c("PL_get_nchars", C.c_int, term_t, C.POINTER(C.c_size_t), C.POINTER(C.c_char_p), C.c_uint)
_put_term_from_chars = _c("PL_put_term_from_chars", C.c_int, term_t, C.c_int, C.c_size_t, C.c_char_p)
_CVT_WRITEQ, _BUF_DISCARDABLE, _REP_UTF8 = 0x200, 0x0, 0x100000
_register_foreign_in_module = _c(
    "PL_register_foreign_in_module", C.c_int, C.c_char_p, C.c_char_p, C.c_int, C.c_void_p, C.c_int
)


# ----------------------------------------------------------------------------------
# Python images of Prolog terms


@dataclass(frozen=True)
class Compound:
    """A compound Prolog term ``name(arg1, ...)`` that is not a list."""

    name: str
    args: tuple

    def __repr__(self) -> str:
        return f"{self.name}({', '.join(map(repr, self.args))})"


class PlString(str):
    """A ``str`` that :func:`put_term` makes a Prolog string instead of an atom."""


class Var:
    """A fresh Prolog variable, for an output argument."""

    def __repr__(self) -> str:
        return "_"


_atom_cache: dict[str, int] = {}
_functor_cache: dict[tuple[str, int], int] = {}
_name_cache: dict[int, str] = {}


def _atom(name: str) -> int:
    handle = _atom_cache.get(name)
    if handle is None:
        handle = _new_atom(name.encode("utf-8"))  # registered: kept for the process
        _atom_cache[name] = handle
        _name_cache[handle] = name
    return handle


def _functor(name: str, arity: int) -> int:
    key = (name, arity)
    handle = _functor_cache.get(key)
    if handle is None:
        handle = _new_functor(_atom(name), arity)
        _functor_cache[key] = handle
    return handle


def _atom_name(handle: int) -> str:
    name = _name_cache.get(handle)
    if name is None:  # not one of ours: it may be garbage-collected, so not cached
        name = _atom_chars(handle).decode("utf-8")
    return name


# ----------------------------------------------------------------------------------
# Prolog -> Python


def read_term(t: int) -> Any:
    """Convert the Prolog term at handle ``t`` into Python values.

    Integers become ``int``, floats ``float``, atoms ``str`` (``[]`` is the empty
    list), strings :class:`PlString`, proper lists ``list``, other compounds
    :class:`Compound` and unbound variables :class:`Var`.  A partial list ends in a
    ``Var`` element-less tail and is read as far as it is bound.
    """
    kind = _term_type(t)
    if kind == _PL_FLOAT:
        value = C.c_double()
        _get_float(t, C.byref(value))
        return value.value
    if kind == _PL_INTEGER:
        value = C.c_int64()
        if _get_int64(t, C.byref(value)):
            return value.value
        raise OverflowError("a Prolog integer does not fit in 64 bits")
    if kind == _PL_LIST_PAIR:
        items = []
        head = _new_term_ref()
        rest = _copy_term_ref(t)
        while _get_list(rest, head, rest):
            items.append(read_term(head))
        return items
    if kind == _PL_NIL:
        return []
    if kind == _PL_ATOM:
        handle = atom_t()
        _get_atom(t, C.byref(handle))
        return _atom_name(handle.value)
    if kind == _PL_STRING:
        chars = C.c_char_p()
        length = C.c_size_t()
        _get_string(t, C.byref(chars), C.byref(length))
        return PlString(C.string_at(chars, length.value).decode("utf-8"))
    if kind == _PL_TERM:
        name = atom_t()
        arity = C.c_size_t()
        _get_name_arity(t, C.byref(name), C.byref(arity))
        arg = _new_term_ref()
        args = []
        for index in range(1, arity.value + 1):
            _get_arg(index, t, arg)
            args.append(read_term(arg))
        return Compound(_atom_name(name.value), tuple(args))
    if kind == _PL_VARIABLE:
        return Var()
    if kind == _PL_RATIONAL:
        value = C.c_double()
        _get_float(t, C.byref(value))
        return value.value
    raise TypeError(f"cannot convert a Prolog term of type {kind}")


_BARE_ATOM = re.compile(r"(?<![\w.\"])([a-z][A-Za-z0-9_]*)(?![\w(])")
_TEXT_OK = re.compile(r"[^\[\]0-9eE.,+\-\"a-zA-Z_]")


def read_text_term(t: int) -> Any:
    """:func:`read_term` by way of the term's text, for large ground data (the lean path).

    SWI-Prolog writes the term (one C call); numbers, proper lists and plain atoms
    are then read by the JSON decoder, atoms becoming ``str`` as with
    :func:`read_term`.  Anything else (compounds, quoted atoms, strings, special
    floats, variables) falls back to :func:`read_term`, so the result is always the
    same as :func:`read_term`'s.
    """
    length = C.c_size_t()
    chars = C.c_char_p()
    if _get_nchars(t, C.byref(length), C.byref(chars), _CVT_WRITEQ | _BUF_DISCARDABLE | _REP_UTF8):
        text = C.string_at(chars, length.value).decode("utf-8")
        if not _TEXT_OK.search(text) and "'" not in text:
            try:
                return json.loads(_BARE_ATOM.sub(r'"\1"', text))
            except ValueError:
                pass
    return read_term(t)


def _term_text(value: Any) -> str | None:
    """The Prolog text of ``value`` if it is plain data (floats, ints, plain atoms, lists)."""
    kind = type(value)
    if kind is float:
        return repr(value) if math.isfinite(value) else None
    if kind is list or kind is tuple:
        parts = []
        for item in value:
            text = _term_text(item)
            if text is None:
                return None
            parts.append(text)
        return "[" + ",".join(parts) + "]"
    if kind is int:
        return str(value) if _INT64_MIN <= value <= _INT64_MAX else None  # put_term raises
    if kind is str:
        return value if _PLAIN_ATOM.fullmatch(value) else None
    if kind is bool:
        return "true" if value else "false"
    if isinstance(value, np.ndarray):
        return _term_text(value.tolist())
    if isinstance(value, np.floating):
        return _term_text(float(value))
    if isinstance(value, np.integer):
        return _term_text(int(value))
    return None


_PLAIN_ATOM = re.compile(r"[a-z][A-Za-z0-9_]*")


def put_text_term(t: int, value: Any) -> None:
    """:func:`put_term` by way of text for plain data (one C call), else :func:`put_term`.

    Floats are written by ``repr``, which SWI-Prolog reads back to the same double.
    """
    text = _term_text(value)
    if text is None:
        put_term(t, value)
        return
    data = text.encode("utf-8")
    if not _put_term_from_chars(t, _REP_UTF8, len(data), data):
        raise ValueError(f"SWI-Prolog could not read back {text[:80]!r}")


def read_floats(t: int) -> list[float]:
    """Read a proper Prolog list of numbers at ``t`` as a list of floats (the lean path).

    Raises ``TypeError`` naming the first element that is not a number.
    """
    values = []
    head = _new_term_ref()
    rest = _copy_term_ref(t)
    value = C.c_double()
    while _get_list(rest, head, rest):
        if not _get_float(head, C.byref(value)):
            raise TypeError(f"element {len(values) + 1} of a number list is {read_term(head)!r}")
        values.append(value.value)
    if _term_type(rest) != _PL_NIL:
        raise TypeError("expected a proper list of numbers")
    return values


# ----------------------------------------------------------------------------------
# Python -> Prolog


_INT64_MIN, _INT64_MAX = -2**63, 2**63 - 1


def _too_big(value: int) -> None:
    """ctypes would wrap an integer outside int64 silently (2**64 + 3 -> 3): refuse it."""
    text = str(value)
    shown = text if len(text) <= 40 else f"{text[:20]}...({len(text)} digits)"
    raise OverflowError(f"the integer {shown} does not fit in 64 bits (a Prolog integer on "
                        f"the bridge is an int64)")


def put_term(t: int, value: Any) -> None:
    """Make the term handle ``t`` refer to the Prolog image of ``value``.

    ``bool`` becomes the atom ``true``/``false``; integers (numpy's too) Prolog
    integers (an int outside int64 raises ``OverflowError``, never wraps); other
    reals (numpy's too) floats; ``str`` atoms (:class:`PlString`
    strings); lists, tuples and numpy arrays lists (nested by shape);
    :class:`Compound` compound terms; ``None`` the atom ``none``; a :class:`Var` a
    variable, the same one wherever the same ``Var`` object occurs in ``value``.
    """
    _put(t, value, {})


def _put(t: int, value: Any, variables: dict) -> None:
    kind = type(value)
    if kind is float:  # the common cases first, by exact type (the per-cycle path)
        _put_float(t, value)
        return
    if kind is list:
        _put_nil(t)
        head = _new_term_ref()
        for item in reversed(value):
            if type(item) is float:
                _put_float(head, item)
            else:
                _put(head, item, variables)
            _cons_list(t, head, t)
        return
    if kind is str:
        _put_atom(t, _atom(value))
        return
    if kind is int:
        if not _INT64_MIN <= value <= _INT64_MAX:
            _too_big(value)
        _put_int64(t, value)
        return
    if isinstance(value, bool) or isinstance(value, np.bool_):
        _put_atom(t, _atom("true" if value else "false"))
    elif isinstance(value, (int, np.integer)):
        if not _INT64_MIN <= int(value) <= _INT64_MAX:
            _too_big(int(value))
        _put_int64(t, int(value))
    elif isinstance(value, numbers.Real):
        _put_float(t, float(value))
    elif isinstance(value, PlString):
        data = value.encode("utf-8")
        _put_string_nchars(t, len(data), data)
    elif isinstance(value, str):
        _put_atom(t, _atom(value))
    elif isinstance(value, np.ndarray):
        _put(t, value.tolist(), variables)
    elif isinstance(value, (list, tuple)):
        _put_nil(t)
        head = _new_term_ref()
        for item in reversed(value):
            _put(head, item, variables)
            _cons_list(t, head, t)
    elif isinstance(value, Compound):
        args = _new_term_refs(len(value.args))
        for index, arg in enumerate(value.args):
            _put(args + index, arg, variables)
        _cons_functor_v(t, _functor(value.name, len(value.args)), args)
    elif value is None:
        _put_atom(t, _atom("none"))
    elif isinstance(value, Var):
        known = variables.get(id(value))
        if known is None:
            _put_variable(t)
            variables[id(value)] = _copy_term_ref(t)
        else:
            _put_term(t, known)
    else:
        raise TypeError(f"cannot convert {type(value).__name__} to a Prolog term")


class PlainData:
    """A foreign predicate's result that its maker vouches is plain data.

    Plain data is nested lists (or tuples) of floats, ints, bools and ``str`` that are
    plain atoms (``[a-z][A-Za-z0-9_]*``) -- no :class:`PlString`, no compounds.  It
    crosses to Prolog by the JSON encoder (C speed) and one parse, the cheapest path
    there is; a value that turns out not to be plain data (a NaN, a quoted atom)
    falls back to :func:`put_text_term`, so the term built is always the same.
    """

    __slots__ = ("value",)

    def __init__(self, value: Any):
        self.value = value


_QUOTED = re.compile(r'"([^"]*)"')


def _plain_data_text(value: Any) -> str | None:
    try:
        text = json.dumps(value, allow_nan=False, separators=(",", ":"))
    except (TypeError, ValueError):
        return None
    if not text.startswith("[") or "null" in text or "{" in text:
        return None
    if '"' in text:
        if not all(_PLAIN_ATOM.fullmatch(atom) for atom in _QUOTED.findall(text)):
            return None
        text = text.replace('"', "")
    return text


def unify_value(t: int, value: Any) -> bool:
    """Unify the term at ``t`` with the Prolog image of ``value`` (the lean path for data)."""
    fresh = _new_term_ref()
    if type(value) is PlainData:
        text = _plain_data_text(value.value)
        if text is None:
            put_text_term(fresh, value.value)
        else:
            data = text.encode("utf-8")
            if not _put_term_from_chars(fresh, _REP_UTF8, len(data), data):
                raise ValueError(f"SWI-Prolog could not read back {text[:80]!r}")
    elif type(value) is list:
        put_text_term(fresh, value)
    else:
        put_term(fresh, value)
    return bool(_unify(t, fresh))


# ----------------------------------------------------------------------------------
# Foreign predicates


_FOREIGN_TYPES: dict[int, Any] = {}
_KEEP_ALIVE: list[Any] = []
_REGISTERED: dict[tuple[str, int], Callable] = {}


def _raise_in_prolog(indicator: str, arity: int, error: BaseException) -> None:
    exception = _new_term_ref()
    put_term(
        exception,
        Compound(
            "error",
            (
                Compound(
                    "python_error",
                    (Compound("/", (indicator, arity)), type(error).__name__, PlString(str(error))),
                ),
                Var(),
            ),
        ),
    )
    _raise_exception(exception)


def register(
    name: str,
    function: Callable,
    inputs: Sequence[str],
    outputs: Sequence[str] = (),
    *,
    semidet: bool = False,
    module: str = FOREIGN_MODULE,
) -> None:
    """Register ``function`` as the foreign predicate ``module:name/arity``.

    Parameters
    ----------
    name : str
        The predicate's name.
    function : callable
        Called with one Python value per input argument.  Its result fills the output
        arguments: the value itself for one output, a tuple for several, ignored for
        none.  With ``semidet=True`` a result of ``None`` (one output) or ``False``
        (no output) makes the predicate fail instead.
    inputs : sequence of str
        One converter name per input argument, in order: ``"floats"`` (a flat list of
        numbers, the lean path), ``"float"``, ``"int"`` or ``"term"`` (anything, by
        :func:`read_term`).
    outputs : sequence of str
        One name per output argument (documentation only: every output is converted
        by :func:`put_term`).
    semidet : bool
        Whether a ``None``/``False`` result means failure.
    module : str
        The Prolog module the predicate lives in.

    Notes
    -----
    The arity is ``len(inputs) + len(outputs)``; inputs come first.  A Python
    exception raised by ``function`` or by a conversion becomes the Prolog exception
    ``error(python_error(Name/Arity, ExceptionClass, Message), _)``.
    """
    arity = len(inputs) + len(outputs)
    callback = generic_callback(name, function, inputs, outputs, semidet=semidet)
    ctype = _FOREIGN_TYPES.get(arity)
    if ctype is None:
        ctype = C.CFUNCTYPE(foreign_t, *([term_t] * arity))
        _FOREIGN_TYPES[arity] = ctype
    c_callback = ctype(callback)
    _KEEP_ALIVE.append(c_callback)
    ok = _register_foreign_in_module(
        module.encode(), name.encode(), arity, C.cast(c_callback, C.c_void_p), 0
    )
    if not ok:
        raise RuntimeError(f"could not register foreign predicate {module}:{name}/{arity}")
    _REGISTERED[(name, arity)] = function


def generic_callback(name: str, function: Callable, inputs: Sequence[str],
                     outputs: Sequence[str] = (), *, semidet: bool = False) -> Callable:
    """The Python callback of :func:`register` (of the term handles, returning 0 or 1),
    not registered: the lean bridge hands it the calls its fast paths do not take."""
    readers = [_READERS[kind] for kind in inputs]
    n_in = len(readers)
    n_out = len(outputs)
    arity = n_in + n_out

    def callback(*handles):
        try:
            if _INTERRUPT:
                raise KeyboardInterrupt("interrupted")
            args = [reader(handle) for reader, handle in zip(readers, handles)]
            result = function(*args)
            if n_out == 0:
                return 0 if (semidet and result is False) else 1
            if n_out == 1:
                if semidet and result is None:
                    return 0
                return 1 if unify_value(handles[n_in], result) else 0
            if semidet and result is None:
                return 0
            if len(result) != n_out:
                raise ValueError(f"returned {len(result)} values for {n_out} outputs")
            for handle, value in zip(handles[n_in:], result):
                if not unify_value(handle, value):
                    return 0
            return 1
        except BaseException as error:  # noqa: BLE001 - every error must reach Prolog
            try:
                _raise_in_prolog(name, arity, error)
            except BaseException:  # pragma: no cover - conversion of the error failed
                pass
            return 0

    return callback


def registered() -> list[tuple[str, int]]:
    """The ``(name, arity)`` of every foreign predicate registered so far."""
    return sorted(_REGISTERED)


def _read_float(t: int) -> float:
    value = C.c_double()
    if not _get_float(t, C.byref(value)):
        raise TypeError(f"expected a number, got {read_term(t)!r}")
    return value.value


def _read_int(t: int) -> int:
    value = C.c_int64()
    if not _get_int64(t, C.byref(value)):
        raise TypeError(f"expected an integer, got {read_term(t)!r}")
    return value.value


_READERS: dict[str, Callable[[int], Any]] = {
    "floats": read_floats,
    "float": _read_float,
    "int": _read_int,
    "term": read_term,
    "data": read_text_term,
}


# ----------------------------------------------------------------------------------
# Python -> Prolog queries


# Ctrl-C during a query.  Python's own SIGINT handler raises KeyboardInterrupt at any
# bytecode, which inside a ctypes callback escapes as a printed traceback and a garbage
# return value ("foreign_return_value expected, found 1404..."): so while a query runs,
# SIGINT only sets a flag; the next foreign predicate raises it in Prolog, which unwinds
# the query, and call() raises KeyboardInterrupt when the query is back (test_signals.py).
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


class PrologError(RuntimeError):
    """A Prolog goal called from Python raised an exception.

    ``str(error)`` is the message SWI-Prolog prints for it; ``error.term`` is the
    exception term as read by :func:`read_term`.
    """

    def __init__(self, message: str, term: Any = None):
        super().__init__(message)
        self.term = term


_PYCALL: list[int] = []


def consult(path: str) -> None:
    """Load a Prolog file into module ``user``, by ``consult/1`` itself.

    The bootstrap: it needs nothing loaded, so the engine loads ``prolog/load.pl``
    (which defines ``eos:pycall/2``) with it.  A file that does not load raises
    :class:`PrologError`; the details are on standard error, where SWI-Prolog
    prints them.
    """
    frame = _open_foreign_frame()
    try:
        ref = _new_term_ref()
        put_term(ref, path)
        predicate = _predicate(b"consult", 1, b"user")
        if not _call_predicate(None, _PL_Q_NODEBUG | _PL_Q_CATCH_EXCEPTION, predicate, ref):
            raise PrologError(f"could not load {path}")
    finally:
        _discard_foreign_frame(frame)


def call(module: str, name: str, *args: Any) -> tuple | None:
    """Call the goal ``module:name(args...)`` once, as ``eos:pycall/2`` does.

    Every argument is converted by :func:`put_term`; pass :class:`Var` for an output.
    Returns the arguments as the goal left them, read by :func:`read_term` (so the
    outputs are at the positions of the ``Var`` arguments), or ``None`` if the goal
    failed.  The goal is built from bound values, never from text.

    Raises
    ------
    PrologError
        If the goal raised an exception; the message is SWI-Prolog's own.
    KeyboardInterrupt
        If SIGINT (Ctrl-C) arrived while the goal ran (main thread): the next
        foreign predicate called raised it in Prolog, so the goal stopped there.
    """
    if not _PYCALL:
        _PYCALL.append(_predicate(b"pycall", 2, b"eos"))
    previous = _catch_sigint()
    frame = _open_foreign_frame()
    try:
        refs = _new_term_refs(2)
        put_term(refs, Compound(":", (module, Compound(name, tuple(args)) if args else name)))
        if not _call_predicate(None, _PL_Q_NODEBUG | _PL_Q_CATCH_EXCEPTION, _PYCALL[0], refs):
            raise PrologError(f"eos:pycall/2 failed for {module}:{name}/{len(args)}")
        status = read_term(refs + 1)
        if status == "true":
            goal = read_term(refs)
            return goal.args[1].args if args else ()
        if status == "false":
            return None
        raise PrologError(str(status.args[0]), status.args[1])
    finally:
        _discard_foreign_frame(frame)
        _release_sigint(previous)
