"""The rare foreign calls on the lean bridge: ``ep1_reading``, ``grasp_triangle``,
``next_contact``, ``next_contact_first``, ``active_closure``, ``wrist_touching`` and
``classify_curvature``.

Through the generic bridge (:func:`eos_bridge.foreign.register`) one of these calls
cost 300-500 k instructions, almost all of it conversion (each argument read term by
term, the objects parsed again, the result written as text and parsed by Prolog).
Here each is registered ``PL_FA_VARARGS`` under its own name and arity
(:func:`eos_bridge.lean.register_varargs`), so no Prolog caller changes, and each
body is a plain function of its arguments:

* with the C helper (the extension module built from ``eos_terms.c``), the C function
  Prolog calls reads the arguments as the predicate's ``in_spec`` says (``p`` a list
  of exactly three finite numbers as a 3-tuple of floats, ``P`` three such lists,
  ``f`` a number, ``i`` an integer, ``a`` an atom's handle, ``e`` the parsed objects),
  calls the body with them, and unifies the leaves it returns with the last argument
  as its ``out_spec`` says (``unify_spec``'s notation); without the helper, the
  ctypes callback of :func:`_of_t0` does the same in Python (the tested fallback,
  :func:`eos_bridge.lean.use_entry` and :func:`eos_bridge.lean.use_helper`);
* the objects are recognised by their serialised form (``PL_record_external``, one
  C call): the same term gives the same bytes, so each environment is parsed once
  (the table :data:`_ENVS`, shared by both entries);
* anything that is not of that plain form (a list of another length, a pair for
  the noise, a non-finite number, an environment that does not parse, an output
  NaN) goes to the generic callback of the same predicate, so the answers and the
  error terms are the generic bridge's.

The numbers come from the same kernels as :mod:`eos_bridge.sim`'s public functions.
"""

from __future__ import annotations

import ctypes as C
from .. import sim
from . import _foreign as foreign, _lean as lean

__all__ = ["register_rare", "RARE_NAMES"]

_lib = foreign._lib
term_t = foreign.term_t
_record_external = foreign._c("PL_record_external", C.c_void_p, term_t, C.POINTER(C.c_size_t))
_erase_external = foreign._c("PL_erase_external", C.c_int, C.c_void_p)
_get_nil = foreign._c("PL_get_nil", C.c_int, term_t)

_PL_ATOM, _PL_INTEGER, _PL_FLOAT, _PL_LIST, _PL_FUNCTOR = 2, 3, 5, 12, 11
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


def _parse_env(t: int):
    """The parsed objects of the environment term at ``t``, or None if it is not a
    plain environment (then the generic bridge takes the call and names what is
    wrong, as it would have)."""
    try:
        return lean.env_shapes(lean.env_id(foreign.read_term(t)))
    except (TypeError, ValueError):
        return None


def _shapes(t: int):
    """The parsed objects of the term at ``t``, recognised by its serialised form
    (the C entry does the same with the same table, eos_terms.c ``env_of``)."""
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
        shapes = _parse_env(t)
        if shapes is None:
            return None
        if len(_ENVS) >= 256:
            _ENVS.clear()
        _ENVS[key] = shapes
    return shapes


# ----------------------------------------------------------------------------------
# Writing the results: with the C helper, one call of its unify_spec (eos_terms.c)
# with the leaves as arguments; without it, PL_unify_term with a prototype built
# from the spec once (lean._prototype)

_SPEC_PLANS: dict = {}


def _spec_plan(spec: bytes) -> tuple:
    """(types, ops) of PL_unify_term for ``spec`` (unify_spec's notation: ``f`` a float,
    ``a`` an atom, ``i`` an integer, ``[...]`` a list, ``c(...)`` a compound named by the
    next leaf): ``ops`` has a constant (int) or a leaf's kind (str) per argument."""
    plan = _SPEC_PLANS.get(spec)
    if plan is not None:
        return plan
    types: list = []
    ops: list = []

    def item(k: int) -> int:
        c = spec[k:k + 1]
        if c in (b"f", b"a", b"i"):
            types.extend((_I, {b"f": _D, b"a": _A, b"i": C.c_long}[c]))
            ops.extend(({b"f": _PL_FLOAT, b"a": _PL_ATOM, b"i": _PL_INTEGER}[c], c.decode()))
            return k + 1
        if c == b"[" or spec[k:k + 2] == b"c(":
            close = b"]" if c == b"[" else b")"
            k += 1 if c == b"[" else 2
            slot = len(ops)
            types.extend((_I, _I if c == b"[" else C.c_size_t))
            ops.extend((_PL_LIST if c == b"[" else _PL_FUNCTOR, None))
            n = 0
            while spec[k:k + 1] != close:
                if k >= len(spec):
                    raise ValueError(f"malformed spec {spec!r}")
                k = item(k)
                n += 1
            ops[slot + 1] = n if c == b"[" else ("functor", n)
            return k + 1
        raise ValueError(f"malformed spec {spec!r}")

    if item(0) != len(spec):
        raise ValueError(f"malformed spec {spec!r}")
    plan = _SPEC_PLANS[spec] = (tuple(types), tuple(ops))
    return plan


def _unify_leaves(t: int, spec: bytes, leaves) -> int:
    """Unify the term at ``t`` with ``spec``'s term, its leaves taken in order."""
    helper = lean._helper
    if helper is not None:
        return helper.unify_spec(t, spec, *leaves)
    types, ops = _spec_plan(spec)
    args = []
    it = iter(leaves)
    for op in ops:
        if op.__class__ is int:
            args.append(op)
        elif op == "f":
            args.append(float(next(it)))
        elif op == "a":
            leaf = next(it)
            args.append(foreign._atom(leaf) if isinstance(leaf, str) else leaf)
        elif op == "i":
            args.append(int(next(it)))
        else:   # ("functor", n): the compound's name is the next leaf
            args.append(foreign._functor(next(it), op[1]))
    return lean._prototype(types)(t, *args)


# ----------------------------------------------------------------------------------
# The bodies: each takes its arguments as its in_spec reads them (eos_terms.c
# read_args: 'p' a 3-tuple of floats, 'P' three of them, 'f' a float, 'i' an int,
# 'a' an atom's handle, 'e' the parsed objects) and returns the leaves of its
# out_spec (unified with the last argument), 0 to fail, or None to hand the call
# to the generic callback of the same predicate

_AXES = {"none": -1, "x": 0, "y": 1, "z": 2}


def _grasp_triangle(p1, p2, p3):
    return sim._grasp_triangle(p1, p2, p3)


def _next_contact(p, shapes, d, step):
    if not step > 0 or not shapes:
        return None
    new = sim._next_contact(p, shapes, d, step)
    return 0 if new is None else new


def _next_contact_first(p, shapes, d, step):
    if not step > 0 or not shapes:
        return None
    new = sim._next_contact_first(p, shapes, d, step)
    return 0 if new is None else new


def _ep1_reading(p, shapes, seed, length, noise):
    if seed < 0 or not length > 0 or noise < 0 or not shapes:
        return None
    ku, kv, n, u, w = sim._ep1_reading(p, shapes, seed, length, noise, noise, 10.0)
    return (ku, kv, *n, *u, *w)


_AXIS_BY_ATOM: dict = {}
_TRUTH = ("false", "true")


def _active_closure(pts, c, r, mu, axis_atom):
    if not r > 0 or mu < 0:
        return None
    if not _AXIS_BY_ATOM:
        _AXIS_BY_ATOM.update({foreign._atom(name): axis for name, axis in _AXES.items()})
    axis = _AXIS_BY_ATOM.get(axis_atom)
    if axis is None:
        return None
    angles, angles_ok, offset, offset_max, offset_ok, non_collinear, closure = \
        sim._active_closure(pts, c, r, mu, axis)
    if not non_collinear:  # NaN in the result: the generic writer's business
        return None
    return ("closure", offset, offset_max, *angles,
            _TRUTH[angles_ok], _TRUTH[offset_ok], _TRUTH[closure])


def _classify_curvature(ku, kv, r_max, ratio):
    if not r_max > 0 or ratio < 1.0:
        return None
    return (sim.classify_curvature(ku, kv, r_max=r_max, ratio=ratio),)


def _wrist_touching(t0: int):
    """Of t0 (its output's length varies): the wrist and radius, the objects."""
    v = _args(t0, b"pf")
    if v is None or not v[3] > 0:
        return None
    shapes = _shapes(t0 + 2)
    if shapes is None:
        return None
    return lean._unify_pairs(t0 + 3, sim._wrist_touching(v[0], v[1], v[2], v[3], shapes))


def _of_t0(arity: int, in_spec: bytes, out_spec: bytes, body):
    """``body`` as a callback of t0 (the ctypes entry): its arguments read and its
    answer unified in Python as the C entry does (eos_terms.c ``dispatch``)."""
    numbers = in_spec.replace(b"e", b"-")
    kinds = bytes(c for c in in_spec if c != 0x2d)   # what body gets, in order
    envs = [a for a, c in enumerate(in_spec) if c == 0x65]

    def callback(t0: int):
        v = _args(t0, numbers)
        if v is None:
            return None
        shapes = []
        for a in envs:     # after the numbers: either way a call not of the form is generic
            parsed = _shapes(t0 + a)
            if parsed is None:
                return None
            shapes.append(parsed)
        args = []
        k = 0
        for c in kinds:
            if c == 0x70:                                   # 'p'
                args.append(tuple(v[k:k + 3]))
                k += 3
            elif c == 0x50:                                 # 'P'
                args.append((tuple(v[k:k + 3]), tuple(v[k + 3:k + 6]), tuple(v[k + 6:k + 9])))
                k += 9
            elif c == 0x66:                                 # 'f'
                args.append(v[k])
                k += 1
            elif c in (0x69, 0x61):                         # 'i', 'a'
                args.append(int(v[k]))
                k += 1
            else:                                           # 'e'
                args.append(shapes.pop(0))
        answer = body(*args)
        if answer.__class__ is tuple or answer.__class__ is list:
            return _unify_leaves(t0 + arity - 1, out_spec, answer)
        return answer

    return callback


#: (name, arity, in_spec, out_spec, body): a body of t0 where both specs are None
RARE = (
    ("grasp_triangle", 4, b"ppp", b"[fff]", _grasp_triangle),
    ("next_contact", 5, b"pepf", b"[fff]", _next_contact),
    ("next_contact_first", 5, b"pepf", b"[fff]", _next_contact_first),
    ("ep1_reading", 6, b"peiff", b"[ff[fff][fff][fff]]", _ep1_reading),
    ("active_closure", 6, b"Ppffa", b"c(ff[fff]aaa)", _active_closure),
    ("wrist_touching", 4, None, None, _wrist_touching),
    ("classify_curvature", 5, b"ffff", b"a", _classify_curvature),
)
RARE_NAMES = frozenset(entry[0] for entry in RARE)


def register_rare(predicates, module: str = foreign.FOREIGN_MODULE) -> None:
    """Register the predicates of :data:`RARE` into ``module``; ``predicates`` is
    :data:`eos_bridge.predicates.PREDICATES`, whose generic callbacks take the calls
    that are not of the plain form."""
    table = {entry[0]: entry for entry in predicates}
    for name, arity, in_spec, out_spec, body in RARE:
        _, function, inputs, outputs, semidet = table[name]
        generic = foreign.generic_callback(name, function, inputs, outputs, semidet=semidet)
        specs = None if in_spec is None else (in_spec, out_spec,
                                              _of_t0(arity, in_spec, out_spec, body))
        lean.register_varargs(module, name, arity, body, generic, specs)
        foreign._REGISTERED[(name, arity)] = function
