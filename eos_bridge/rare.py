"""The rare foreign calls on the lean bridge: ``ep1_reading``, ``grasp_triangle``,
``next_contact``, ``active_closure``, ``wrist_touching`` and ``classify_curvature``.

Through the generic bridge (:func:`eos_bridge.foreign.register`) one of these calls
cost 300-500 k instructions, almost all of it conversion (each argument read term by
term, the objects parsed again, the result written as text and parsed by Prolog) and,
for ``ep1_reading``, numpy's seeding.  Here each is registered ``PL_FA_VARARGS`` under
its own name and arity, so no Prolog caller changes:

* points and angles (lists of exactly three numbers) are read by one call of the C
  helper (``get_args``/``get_float_lists`` of the extension module built from
  ``eos_terms.c``: a tuple of floats) or, without it, into a C array by ctypes
  calls (the tested fallback, :func:`eos_bridge.lean.use_helper`);
* the objects are recognised by their serialised form (``PL_record_external``, one
  C call): the same term gives the same bytes, so each environment is parsed once
  (:func:`eos_bridge.lean.env_id`'s table);
* the result is unified by one call of the helper's ``unify_spec`` or, without it,
  by one ``PL_unify_term`` call with a cached prototype;
* anything that is not of that plain form (a list of another length, a pair for
  the noise, a non-finite number, an output NaN) goes to the generic callback of
  the same predicate, so the answers and the error terms are the generic bridge's.

The numbers come from the same kernels as :mod:`eos_bridge.sim`'s public functions.
``ep1_reading`` seeds its four normal draws as ``numpy.random.default_rng(seed)``
does, but the seeding (SeedSequence's hash, the PCG64 set-up) is done here, for a
block of 64 consecutive seeds at a time with numpy's uint32 arithmetic (a run's
probes take consecutive seeds), and the draws come from one reused Generator whose
state is set (:func:`seeded_normals`; tests/test_rare.py checks it bit for bit
against ``default_rng``).
"""

from __future__ import annotations

import ctypes as C
from . import foreign, lean, sim

__all__ = ["register_rare", "RARE_NAMES"]

_lib = foreign._lib
term_t = foreign.term_t
_record_external = foreign._c("PL_record_external", C.c_void_p, term_t, C.POINTER(C.c_size_t))
_erase_external = foreign._c("PL_erase_external", C.c_int, C.c_void_p)
_get_nil = foreign._c("PL_get_nil", C.c_int, term_t)
_unify_atom = foreign._c("PL_unify_atom", C.c_int, term_t, foreign.atom_t)

_PL_ATOM, _PL_FLOAT, _PL_LIST, _PL_FUNCTOR = 2, 5, 12, 11
_I, _D, _A = C.c_int, C.c_double, foreign.atom_t

# ----------------------------------------------------------------------------------
# Reading the arguments

_floats = (C.c_double * 9)()
_double = C.c_double()
_double_ptr = C.pointer(_double)
_int = C.c_int64()
_int_ptr = C.pointer(_int)
_size = C.c_size_t()
_size_ptr = C.pointer(_size)


def _lists_ctypes(t0: int, nargs: int, n: int) -> bool:
    head = foreign._new_term_ref()
    for a in range(nargs):
        rest = foreign._copy_term_ref(t0 + a)
        for k in range(n):
            if not foreign._get_list(rest, head, rest) or not foreign._get_float(head, _double_ptr):
                return False
            _floats[a * n + k] = _double.value
        if not _get_nil(rest):
            return False
    return True


def _read_lists(t0: int, nargs: int, n: int = 3):
    """The ``nargs`` arguments at t0, each a list of ``n`` finite numbers, as one
    tuple of floats; None if they are not of that form."""
    helper = lean._helper
    if helper is not None:
        return helper.get_float_lists(t0, nargs, n)
    if not _lists_ctypes(t0, nargs, n):
        return None
    values = _floats[:nargs * n]
    for v in values:
        if v - v != 0.0:  # inf or nan
            return None
    return values


def _args_ctypes(t0: int, spec: bytes) -> bool:
    k = 0
    for a, kind in enumerate(spec):
        if kind == 0x70:                                    # 'p': [X, Y, Z]
            if not _lists_ctypes(t0 + a, 1, 3):
                return False
            _args_out[k:k + 3] = _floats[:3]
            k += 3
        elif kind == 0x50:                                  # 'P': 3 lists of 3 numbers
            if _read_rows_ctypes(t0 + a, 3, 3) is None:
                return False
            _args_out[k:k + 9] = _floats[:9]
            k += 9
        elif kind == 0x61:                                  # 'a': an atom's handle
            atom = foreign.atom_t()
            if not foreign._get_atom(t0 + a, C.byref(atom)) or atom.value > 2**53:
                return False
            _args_out[k] = float(atom.value)
            k += 1
        elif kind == 0x66:                                  # 'f': a number
            if not foreign._get_float(t0 + a, _double_ptr):
                return False
            _args_out[k] = _double.value
            k += 1
        elif kind == 0x69:                                  # 'i': an integer
            if not foreign._get_int64(t0 + a, _int_ptr) or abs(_int.value) > 2**53:
                return False
            _args_out[k] = float(_int.value)
            k += 1
    return True


_args_out = (C.c_double * 16)()
_SPEC_SIZES = {}


def _args(t0: int, spec: bytes):
    """The arguments at t0, ... as ``spec`` reads them (the helper's ``get_args``,
    eos_terms.c: ``p`` a list of 3 numbers, ``P`` a list of 3 such lists, ``f`` a
    number, ``i`` an integer, ``a`` an atom's handle, ``-`` skipped) as one list of
    finite floats; None if one is not of its form."""
    helper = lean._helper
    if helper is not None:
        return helper.get_args(t0, spec)
    if not _args_ctypes(t0, spec):
        return None
    size = _SPEC_SIZES.get(spec)
    if size is None:
        size = _SPEC_SIZES[spec] = sum({0x70: 3, 0x50: 9, 0x66: 1, 0x69: 1, 0x61: 1}.get(c, 0)
                                           for c in spec)
    values = _args_out[:size]
    for v in values:
        if v - v != 0.0:  # inf or nan
            return None
    return values


def _read_rows_ctypes(t: int, rows: int, n: int = 3):
    """The list at t of ``rows`` lists of ``n`` numbers into _floats, by ctypes calls;
    True, or None if it is not of that form."""
    head = foreign._new_term_ref()
    rest = foreign._copy_term_ref(t)
    for r in range(rows):
        if not foreign._get_list(rest, head, rest) or not _lists_ctypes(head, 1, n):
            return None
        _floats[r * n:r * n + n] = _floats[:n]
    if not _get_nil(rest):
        return None
    return True


_ENVS: dict = {}


def _shapes(t: int):
    """The parsed objects of the term at ``t``, recognised by its serialised form."""
    helper = lean._helper
    key = helper.record_key(t) if helper is not None else None
    if key is None:
        record = _record_external(t, _size_ptr)
        if not record:
            return None
        try:
            key = C.string_at(record, _size.value)
        finally:
            _erase_external(record)
    shapes = _ENVS.get(key)
    if shapes is None:
        shapes = lean.env_shapes(lean.env_id(foreign.read_term(t)))
        if len(_ENVS) >= 256:
            _ENVS.clear()
        _ENVS[key] = shapes
    return shapes


# ----------------------------------------------------------------------------------
# Writing the results: with the C helper, one call of its unify_spec (eos_terms.c)
# with the numbers and atoms as arguments; without it, PL_unify_term
# with a cached prototype (lean._prototype)

_POINT_TYPES = (_I, _I, _I, _D, _I, _D, _I, _D)


def _unify_point(t: int, p) -> int:
    helper = lean._helper
    if helper is not None:
        return helper.unify_spec(t, b"[fff]", *p)
    L, F = _PL_LIST, _PL_FLOAT
    return lean._prototype(_POINT_TYPES)(t, L, 3, F, p[0], F, p[1], F, p[2])


_READING_TYPES = (_I, _I, _I, _D, _I, _D) + _POINT_TYPES * 3


def _unify_reading(t: int, ku: float, kv: float, n, u, v) -> int:
    helper = lean._helper
    if helper is not None:
        return helper.unify_spec(t, b"[ff[fff][fff][fff]]", ku, kv, *n, *u, *v)
    L, F = _PL_LIST, _PL_FLOAT
    return lean._prototype(_READING_TYPES)(
        t, L, 5, F, ku, F, kv,
        L, 3, F, n[0], F, n[1], F, n[2],
        L, 3, F, u[0], F, u[1], F, u[2],
        L, 3, F, v[0], F, v[1], F, v[2])


_CLOSURE_TYPES = ((_I, C.c_size_t, _I, _D, _I, _D) + _POINT_TYPES
                  + (_I, _A, _I, _A, _I, _A))


def _unify_closure(t: int, result) -> int:
    angles, angles_ok, offset, offset_max, offset_ok, _, closure = result   # one unpacking
    helper = lean._helper
    if helper is not None:
        return helper.unify_spec(t, b"c(ff[fff]aaa)", "closure", offset, offset_max, *angles,
                                 "true" if angles_ok else "false",
                                 "true" if offset_ok else "false",
                                 "true" if closure else "false")
    true, false = foreign._atom("true"), foreign._atom("false")
    L, F, A = _PL_LIST, _PL_FLOAT, _PL_ATOM
    return lean._prototype(_CLOSURE_TYPES)(
        t, _PL_FUNCTOR, foreign._functor("closure", 6),
        F, result.plane_offset, F, result.plane_offset_max,
        L, 3, F, angles[0], F, angles[1], F, angles[2],
        A, true if result.angles_ok else false,
        A, true if result.offset_ok else false,
        A, true if result.closure else false)


# ----------------------------------------------------------------------------------
# The callbacks: each returns the answer, or None to hand the call to the generic one

_AXES = {"none": -1, "x": 0, "y": 1, "z": 2}


def _grasp_triangle(t0: int):
    v = _read_lists(t0, 3)
    if v is None:
        return None
    angles = sim._grasp_triangle_plain(v[0:3], v[3:6], v[6:9])
    return _unify_point(t0 + 3, angles)


def _next_contact(t0: int):
    v = _args(t0, b"p-pf")
    if v is None or not v[6] > 0:
        return None
    shapes = _shapes(t0 + 1)
    if not shapes:
        return None
    new = sim._next_contact_plain(tuple(v[0:3]), shapes, v[3:6], v[6], 0.05)
    return 0 if new is None else _unify_point(t0 + 4, new)


def _ep1_reading(t0: int):
    v = _args(t0, b"p-iff")
    if v is None or v[3] < 0 or not v[4] > 0 or v[5] < 0:
        return None
    shapes = _shapes(t0 + 1)
    if not shapes:
        return None
    noise = v[5]
    ku, kv, n, u, w = sim._ep1_reading_plain(tuple(v[0:3]), shapes, int(v[3]), v[4], noise,
                                             noise, 10.0, noise)
    return _unify_reading(t0 + 5, ku, kv, n, u, w)


_AXIS_BY_ATOM: dict = {}


def _active_closure(t0: int):
    v = _args(t0, b"Ppffa")
    if v is None or not v[12] > 0 or v[13] < 0:
        return None
    if not _AXIS_BY_ATOM:
        _AXIS_BY_ATOM.update({float(foreign._atom(name)): axis for name, axis in _AXES.items()})
    axis = _AXIS_BY_ATOM.get(v[14])
    if axis is None:
        return None
    pts = (v[0:3], v[3:6], v[6:9])
    result = sim._active_closure_plain(pts, v[9:12], v[12], v[13], axis)
    if not result.non_collinear:  # NaN in the result: the generic writer's business
        return None
    return _unify_closure(t0 + 5, result)


def _wrist_touching(t0: int):
    v = _args(t0, b"pf")
    if v is None or not v[3] > 0:
        return None
    shapes = _shapes(t0 + 2)
    if shapes is None:
        return None
    return lean._unify_pairs(t0 + 3, sim._wrist_touching(v[0], v[1], v[2], v[3], shapes))


def _classify_curvature(t0: int):
    v = _args(t0, b"ffff")
    if v is None:
        return None
    ku, kv, r_max, ratio = v
    if not r_max > 0 or ratio < 1.0:
        return None
    return _unify_atom(t0 + 4, foreign._atom(sim.classify_curvature(ku, kv, r_max=r_max,
                                                                    ratio=ratio)))


#: (name, arity, fast callback of t0)
RARE = (
    ("grasp_triangle", 4, _grasp_triangle),
    ("next_contact", 5, _next_contact),
    ("ep1_reading", 6, _ep1_reading),
    ("active_closure", 6, _active_closure),
    ("wrist_touching", 4, _wrist_touching),
    ("classify_curvature", 5, _classify_curvature),
)
RARE_NAMES = frozenset(name for name, _, _ in RARE)

_KEEP: list = []


def register_rare(predicates, module: str = foreign.FOREIGN_MODULE) -> None:
    """Register the predicates of :data:`RARE` into ``module``; ``predicates`` is
    :data:`eos_bridge.predicates.PREDICATES`, whose generic callbacks take the calls
    that are not of the plain form."""
    table = {entry[0]: entry for entry in predicates}
    for name, arity, fast in RARE:
        _, function, inputs, outputs, semidet = table[name]
        generic = foreign.generic_callback(name, function, inputs, outputs, semidet=semidet)
        c_callback = lean._wrap(name, arity, fast, generic)
        _KEEP.append(c_callback)
        ok = foreign._register_foreign_in_module(
            module.encode(), name.encode(), arity, C.cast(c_callback, C.c_void_p),
            lean._PL_FA_VARARGS)
        if not ok:
            raise RuntimeError(f"could not register foreign predicate {module}:{name}/{arity}")
        foreign._REGISTERED[(name, arity)] = function
