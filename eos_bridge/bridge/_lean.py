"""The lean per-cycle bridge: scalar foreign predicates for the simulation modules.

The simulation modules (``prolog/sim.pl``) ask the numeric core, every cycle, for the
state of each finger that moved and, when the wrist moved, for the wrist's contacts.
Through the generic bridge (:func:`eos_bridge.foreign.register`) one such call cost
about half a cycle, almost all of it conversion: the environment read as text, the
result written as text and parsed by Prolog.  This module makes the same calls lean,
with the design kept (the geometry stays in :mod:`eos_bridge.sim`, in Python):

* the predicates are registered ``PL_FA_VARARGS`` (one C callback with the first
  term handle and the arity), so the callback reads its arguments at ``t0 + i``;
* inputs are scalars (the finger, the wrist's and the angles' coordinates, the
  stage as 0/1), read by one ``PL_get_float``/``PL_get_int64`` each into
  preallocated buffers;
* the environment crosses once: :func:`env_id` (``foreign:env_id(+Env, -Id)``) parses
  it and returns a small integer, and the per-cycle calls take that integer;
* a result is unified by one ``PL_unify_term`` call per output with a prototype of
  fixed argument types cached by the result's shape (the functor and atom handles
  are cached too), or by ``PL_unify_nil``/``PL_unify_int64`` for the common trivial
  outputs.

With the optional C helper (``eos_bridge/csrc/eos_terms.c``, a CPython extension module
built by ``make setup`` when a C compiler and Python's headers are present) the callbacks
read their scalars with one call (``get_floats``, a tuple of floats) and unify
``finger_cycle/15``'s five outputs with another (``unify_finger``, walking the Python
lists with the C API), with no ctypes marshalling; without it, the ctypes calls above
do the same (:func:`use_helper` chooses; the tests run both).  The helper is also the
predicates' entry (:func:`register_varargs`): the C function Prolog calls holds the GIL
and calls the Python body, as a ctypes callback (:func:`_wrap`, the fallback) does, at
about a fifth of its cost.

Only term conversion happens here; the numbers come from the same kernels as
:func:`eos_bridge.sim.finger_state` and :func:`eos_bridge.sim.wrist_touching`
(tests/test_lean.py checks that the two paths give the same terms).

The Prolog modes (module ``foreign``):

* ``env_id(+Env, -Id) is det``: Id identifies the parsed Env (the same objects give
  the same Id for the life of the process);
* ``finger_cycle(+N, +Wx, +Wy, +Wz, +T1, +T2, +T3, +Id, +Grasp, +MaxOverlap,
  -Joints, -Link1, -Link2, -Link3, -Tip) is det``: Grasp is 1 in the grasp stage
  (link-3 contacts get a tip status), else 0; the outputs are those of
  ``finger_state/7``'s ``[Joints, [Link1, Link2, Link3], Tip]``;
* ``wrist_cycle(+Wx, +Wy, +Wz, +Radius, +Id, -Contacts) is det``: as
  ``wrist_touching/4``.
"""

from __future__ import annotations

import ctypes as C
import importlib.machinery
import importlib.util
from pathlib import Path
from typing import Callable

from .. import sim
from . import _foreign as foreign

__all__ = ["env_id", "env_shapes", "register_lean", "register_varargs", "use_entry", "LEAN_PREDICATES"]

_lib = foreign._lib
term_t = foreign.term_t
atom_t = foreign.atom_t

_PL_ATOM, _PL_INTEGER, _PL_FLOAT, _PL_LIST = 2, 3, 5, 12
_PL_FA_VARARGS = 0x08

_get_float = foreign._get_float
_get_int64 = foreign._get_int64
_unify_nil = foreign._c("PL_unify_nil", C.c_int, term_t)
_unify_int64 = foreign._c("PL_unify_int64", C.c_int, term_t, C.c_int64)
_unify_term_address = C.cast(_lib.PL_unify_term, C.c_void_p).value

_VARARGS_TYPE = C.CFUNCTYPE(foreign.foreign_t, term_t, C.c_int, C.c_void_p)

# ----------------------------------------------------------------------------------
# Environments, parsed once

_ENV_IDS: dict = {}
_ENV_SHAPES: list = []


def env_id(objects) -> int:
    """The id of the parsed environment ``objects`` (parsed on first sight only).

    Raises ``ValueError`` naming the bad object, as :func:`eos_bridge.sim.finger_state`.
    """
    key = sim._freeze(objects)
    try:
        known = _ENV_IDS.get(key)
    except TypeError:  # unhashable: not a plain term; let the parser name the problem
        known = None
        key = None
    if known is not None:
        return known
    shapes = sim._shapes(objects)
    _ENV_SHAPES.append(shapes)
    ident = len(_ENV_SHAPES) - 1
    if key is not None:
        _ENV_IDS[key] = ident
    return ident


def env_shapes(ident: int) -> tuple:
    """The parsed environment of :func:`env_id`'s ``ident``."""
    if not 0 <= ident < len(_ENV_SHAPES):
        raise ValueError(f"no environment has the id {ident}")
    return _ENV_SHAPES[ident]


# ----------------------------------------------------------------------------------
# PL_unify_term with fixed prototypes, cached by the shape of the term

_PROTOTYPES: dict = {}


def _prototype(types: tuple):
    function = _PROTOTYPES.get(types)
    if function is None:
        function = C.CFUNCTYPE(C.c_int, term_t, *types)(_unify_term_address)
        _PROTOTYPES[types] = function
    return function


_I, _D, _A = C.c_int, C.c_double, atom_t
#: [[X, Y, Z] x 4]: PL_LIST 4, then per joint PL_LIST 3 and three PL_FLOATs
_JOINTS_TYPES = (_I, _I) + (_I, _I, _I, _D, _I, _D, _I, _D) * 4
#: one contact [Shape, [X, Y, Z]]
_CONTACT_TYPES = (_I, _I, _I, _A, _I, _I, _I, _D, _I, _D, _I, _D)


def _unify_joints(t: int, joints: list) -> int:
    (a, b, c), (d, e, f), (g, h, i), (j, k, m) = joints
    L, F = _PL_LIST, _PL_FLOAT
    return _prototype(_JOINTS_TYPES)(
        t, L, 4,
        L, 3, F, a, F, b, F, c,
        L, 3, F, d, F, e, F, f,
        L, 3, F, g, F, h, F, i,
        L, 3, F, j, F, k, F, m)


def _unify_contacts(t: int, contacts: list) -> int:
    if not contacts:
        return _unify_nil(t)
    L, F, A = _PL_LIST, _PL_FLOAT, _PL_ATOM
    args = [L, len(contacts)]
    for kind, (x, y, z) in contacts:
        args += (L, 2, A, foreign._atom(kind), L, 3, F, x, F, y, F, z)
    return _prototype((_I, _I) + _CONTACT_TYPES * len(contacts))(t, *args)


_PAIRS_SPECS: dict = {}


def _unify_pairs(t: int, pairs: list) -> int:
    """[[Atom, Int], ...] (the wrist's contacts)."""
    if not pairs:
        return _unify_nil(t)
    n = len(pairs)
    if _helper is not None and n <= 64:   # one call of the helper's unify_spec
        spec = _PAIRS_SPECS.get(n)
        if spec is None:
            spec = _PAIRS_SPECS[n] = b"[" + b"[ai]" * n + b"]"
        return _helper.unify_spec(t, spec, *[x for pair in pairs for x in pair])
    L, A, N = _PL_LIST, _PL_ATOM, _PL_INTEGER
    args = [L, len(pairs)]
    for kind, index in pairs:
        args += (L, 2, A, foreign._atom(kind), N, index)
    return _prototype((_I, _I) + (_I, _I, _I, _A, _I, C.c_long) * len(pairs))(t, *args)


# ----------------------------------------------------------------------------------
# The callbacks

_double = C.c_double()
_double_ptr = C.pointer(_double)
_int = C.c_int64()
_int_ptr = C.pointer(_int)


def _float_at(t: int) -> float:
    if not _get_float(t, _double_ptr):
        raise TypeError(f"expected a number, got {foreign.read_term(t)!r}")
    return _double.value


def _int_at(t: int) -> int:
    if not _get_int64(t, _int_ptr):
        raise TypeError(f"expected an integer, got {foreign.read_term(t)!r}")
    return _int.value


# ----------------------------------------------------------------------------------
# The optional C helper (eos_bridge/csrc/eos_terms.c, built by `make setup` into the
# CPython extension module eos_bridge/_eos_terms.so): the same conversions, called
# directly from the callbacks (no ctypes marshalling).  Without it, the ctypes path
# above is used.

HELPER_PATH = Path(__file__).with_name("_eos_terms.so")
#: the eos_terms.c this module is written for (its EOS_TERMS_VERSION)
HELPER_VERSION = 3
HELPER_FUNCTIONS = ("init", "get_floats", "get_args", "record_key",
                    "unify_finger", "unify_spec", "errors", "environments", "register")
_helper = None
_LOADED: dict = {}


def _load_helper():
    """The helper module, or None if it is not built, does not load, or is an older
    or partial build (its VERSION or one of :data:`HELPER_FUNCTIONS` missing)."""
    path = HELPER_PATH
    if path in _LOADED:
        return _LOADED[path]
    module = None
    if path.is_file():
        name = "eos_bridge.bridge._eos_terms"
        try:
            loader = importlib.machinery.ExtensionFileLoader(name, str(path))
            spec = importlib.util.spec_from_file_location(name, path, loader=loader)
            module = importlib.util.module_from_spec(spec)
            loader.exec_module(module)
        except (ImportError, OSError):   # not an extension module (a ctypes-era build)
            module = None
        if module is not None and (getattr(module, "VERSION", None) != HELPER_VERSION
                                   or not all(hasattr(module, f) for f in HELPER_FUNCTIONS)):
            module = None
        if module is not None:
            module.init(foreign._atom_cache, foreign._atom)   # the same atom handles
            module.errors(foreign._raise_in_prolog, foreign._INTERRUPT)   # as _wrap's
            from . import _rare as rare   # noqa: PLC0415 - rare imports this module
            module.environments(rare._ENVS, rare._parse_env)   # the table rare._shapes keeps
    _LOADED[path] = module
    return module


def use_helper(flag: bool = True) -> bool:
    """Use the C helper for the lean and rare calls if ``flag`` and it is built;
    returns whether it is.

    ``use_helper(False)`` selects the pure-ctypes path (the tested fallback).
    """
    global _helper
    _helper = _load_helper() if flag else None
    return _helper is not None


def _finger_cycle(t0: int) -> int:
    helper = _helper
    if helper is not None:   # the C helper: one call to read, one to unify
        v = helper.get_floats(t0, 10)
        if v.__class__ is int:
            raise TypeError(f"expected a number, got {foreign.read_term(t0 + v - 1)!r}")
        n, wx, wy, wz, a1, a2, a3, ident, grasp, limit = v
        if n not in (1.0, 2.0, 3.0):
            raise ValueError(f"finger must be 1, 2 or 3, got {foreign.read_term(t0)!r}")
        i = int(ident)
        if ident != i:
            raise TypeError(f"expected an integer, got {foreign.read_term(t0 + 7)!r}")
        shapes = _ENV_SHAPES[i] if 0 <= i < len(_ENV_SHAPES) else env_shapes(i)
        joints, links, tip = sim._finger_state(int(n), wx, wy, wz, (a1, a2, a3), shapes,
                                               grasp == 1.0, limit)
        return helper.unify_finger(t0 + 10, joints, links, tip)
    n = _int_at(t0)
    if n not in (1, 2, 3):
        raise ValueError(f"finger must be 1, 2 or 3, got {n}")
    wx, wy, wz = _float_at(t0 + 1), _float_at(t0 + 2), _float_at(t0 + 3)
    angles = (_float_at(t0 + 4), _float_at(t0 + 5), _float_at(t0 + 6))
    shapes = env_shapes(_int_at(t0 + 7))
    grasp = _int_at(t0 + 8) == 1
    limit = _float_at(t0 + 9)
    joints, (l1, l2, l3), tip = sim._finger_state(n, wx, wy, wz, angles, shapes, grasp, limit)
    return int(_unify_joints(t0 + 10, joints)
               and _unify_contacts(t0 + 11, l1)
               and _unify_contacts(t0 + 12, l2)
               and _unify_contacts(t0 + 13, l3)
               and _unify_int64(t0 + 14, tip))


def _wrist_cycle(t0: int) -> int:
    if _helper is not None:
        v = _helper.get_floats(t0, 5)
        if v.__class__ is int:
            raise TypeError(f"expected a number, got {foreign.read_term(t0 + v - 1)!r}")
        wx, wy, wz, radius, ident = v
        if ident != int(ident):
            raise TypeError(f"expected an integer, got {foreign.read_term(t0 + 4)!r}")
        ident = int(ident)
    else:
        wx, wy, wz = _float_at(t0), _float_at(t0 + 1), _float_at(t0 + 2)
        radius = _float_at(t0 + 3)
        ident = _int_at(t0 + 4)
    if not radius > 0:
        raise ValueError(f"radius must be > 0, got {radius}")
    shapes = env_shapes(ident)
    return _unify_pairs(t0 + 5, sim._wrist_touching(wx, wy, wz, radius, shapes))


def _env_id(t0: int) -> int:
    ident = env_id(foreign.read_term(t0))
    return _unify_int64(t0 + 1, ident)


#: (name, arity, callback of t0): the lean predicates
LEAN_PREDICATES = (
    ("env_id", 2, _env_id),
    ("finger_cycle", 15, _finger_cycle),
    ("wrist_cycle", 6, _wrist_cycle),
)

_KEEP: list = []


def _wrap(name: str, arity: int, body: Callable[[int], int], generic: Callable = None):
    """The ctypes callback of ``body`` (of t0, returning 0/1); a body that returns None
    hands the call to ``generic`` (of the term handles: eos_bridge/rare.py).

    The entry of :func:`register_varargs` without the C helper (the tested fallback):
    the helper's ``register`` does the same in C (eos_terms.c, ``dispatch``).
    """
    def callback(t0, _arity, _context):
        try:
            if foreign._INTERRUPT:  # Ctrl-C during the query (see foreign._on_sigint)
                raise KeyboardInterrupt("interrupted")
            answer = body(t0)
            if answer is None:
                return 0 if generic is None else generic(*range(t0, t0 + arity))
            return 1 if answer else 0
        except BaseException as error:  # noqa: BLE001 - every error must reach Prolog
            try:
                foreign._raise_in_prolog(name, arity, error)
            except BaseException:  # pragma: no cover - conversion of the error failed
                pass
            return 0

    return _VARARGS_TYPE(callback)


#: every predicate of :func:`register_varargs`: (module, name, arity) -> (body, generic, specs)
_VARARGS: dict = {}
_ENTRY = ["c"]


def register_varargs(module: str, name: str, arity: int, body: Callable,
                     generic: Callable = None, specs: tuple = None) -> None:
    """Register ``module:name/arity`` as a ``PL_FA_VARARGS`` foreign predicate that calls
    ``body``.

    Without ``specs``, ``body(t0)`` gets the first term handle and answers 1 (succeed),
    0 (fail) or None (``generic`` takes the call, with the ``arity`` term handles).
    With ``specs = (in_spec, out_spec, body_of_t0)``, ``body`` gets the arguments as
    ``in_spec`` reads them and may also return the leaves of ``out_spec``, unified with
    the last argument (eos_terms.c ``register``; ``body_of_t0`` does the same in Python,
    for the ctypes entry: eos_bridge/rare.py).  An exception the body raises, and a
    Ctrl-C flagged during the query, reach Prolog as
    ``error(python_error(Name/Arity, Type, Message), _)``.  The entry is the C helper's
    (a C function per predicate, eos_terms.c ``dispatch``) when it is built, else a
    ctypes callback (:func:`_wrap`); :func:`use_entry` chooses.

    Raises ``RuntimeError`` if Prolog refuses the registration.
    """
    _VARARGS[(module, name, arity)] = (body, generic, specs)
    helper = _load_helper() if _ENTRY[0] == "c" else None
    if helper is not None:
        if specs is None:
            ok = helper.register(module, name, arity, body, generic)
        else:
            ok = helper.register(module, name, arity, body, generic, specs[0], specs[1])
    else:
        c_callback = _wrap(name, arity, body if specs is None else specs[2], generic)
        _KEEP.append(c_callback)
        ok = foreign._register_foreign_in_module(
            module.encode(), name.encode(), arity, C.cast(c_callback, C.c_void_p), _PL_FA_VARARGS)
    if not ok:
        raise RuntimeError(f"could not register foreign predicate {module}:{name}/{arity}")


def use_entry(kind: str = "c") -> str:
    """Enter the predicates of :func:`register_varargs` through the C helper (``"c"``,
    if it is built) or through ctypes callbacks (``"ctypes"``, the tested fallback),
    registering each again; returns the entry in use."""
    if kind not in ("c", "ctypes"):
        raise ValueError(f"entry must be 'c' or 'ctypes', got {kind!r}")
    _ENTRY[0] = kind if kind == "ctypes" or _load_helper() is not None else "ctypes"
    for (module, name, arity), (body, generic, specs) in list(_VARARGS.items()):
        register_varargs(module, name, arity, body, generic, specs)
    return _ENTRY[0]


def register_lean(module: str = foreign.FOREIGN_MODULE) -> None:
    """Register the predicates of :data:`LEAN_PREDICATES` into ``module`` (and load the
    C helper if it is built)."""
    use_helper(True)
    for name, arity, body in LEAN_PREDICATES:
        register_varargs(module, name, arity, body)
        foreign._REGISTERED[(name, arity)] = body
