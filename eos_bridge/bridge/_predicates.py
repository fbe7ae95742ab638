"""The one table of the foreign predicates, registered into Prolog module ``foreign``.

Each row of :data:`PREDICATES` is a Prolog predicate: its name, its argument spec (what
each input is read as), its result spec (what each output is made from; semidet: a
``None`` result fails) and the Python function behind it.  The table is the whole
interface between the Prolog rules and the numbers; the conversion and the error
handling are the C entry's (:func:`eos_bridge.bridge.register`).

=====================================================  ==================================
Prolog                                                 Python (``eos_bridge.sim``)
=====================================================  ==================================
``fingertip(+Finger, +Wrist, +Angles, -Joints)``       :func:`~eos_bridge.sim.fingertip`
``inverse_kinematics(+Finger, +Target, -Angles)``      :func:`~eos_bridge.sim.inverse_kinematics`
``segment_contact(+P1, +P2, +Object, -Point)``         :func:`~eos_bridge.sim.segment_contact`
                                                       (fails when there is no contact)
``wrist_contact(+Wrist, +Radius, +Object)``            :func:`~eos_bridge.sim.wrist_contact`
                                                       (semidet)
``ep1_probe(+Point, +Object, +Seed, +Roll, +Noise,     :func:`~eos_bridge.sim.ep1_probe`
-Ku, -Kv)``
``classify_curvature(+Ku, +Kv, +RMax, +Ratio,          :func:`~eos_bridge.sim.classify_curvature`
-Class)``
``grasp_triangle(+P1, +P2, +P3, -Angles)``             :func:`~eos_bridge.sim.grasp_triangle`
``active_closure(+Contacts, +Centre, +Radius, +Mu,     :func:`~eos_bridge.sim.active_closure`
+Axis, -Closure)``                                     ``Closure = closure(D, DMax, Angles,
                                                       AnglesOk, OffsetOk, Verdict)``
``finger_state(+Finger, +Wrist, +Angles, +Env,        :func:`~eos_bridge.sim.finger_state`
+Grasp, +MaxOverlap, -State)``
``wrist_touching(+Wrist, +Radius, +Env, -Contacts)``   :func:`~eos_bridge.sim.wrist_touching`
``ep1_reading(+Point, +Env, +Seed, +Roll, +Noise,      :func:`~eos_bridge.sim.ep1_reading`
-Reading)``
``next_contact(+Point, +Env, +Direction, +Step,        :func:`~eos_bridge.sim.next_contact`
-Point)``                                              (fails off the object)
``next_contact_first(+Point, +Env, +Direction, +Step,  :func:`~eos_bridge.sim.next_contact_first`
-Point)``                                              (over every object; fails off all)
``grasp_epsilon(+Contacts, +Centre, +Radius, +Mu,      :func:`eos_bridge.quality.acceptance.grasp_epsilon`
+Axis, -Epsilon)``                                     (beyond the thesis, issue 12)
``grasp_holds(+Contacts, +Env, +Mu, -Held)``           :func:`eos_bridge.quality.acceptance.grasp_holds`
                                                       (``true``/``false``; MuJoCo)
``env_id(+Env, -Id)``                                  :func:`env_id`: the objects, parsed
                                                       once, as an integer
``finger_cycle(+N, +Wx, +Wy, +Wz, +T1, +T2, +T3, +Id,  ``finger_state`` on scalars (the
+Grasp, +MaxOverlap, -Joints, -Link1, -Link2, -Link3,  simulation module's per-cycle call;
-Tip)``                                                Grasp 1 in the grasp stage, else 0)
``wrist_cycle(+Wx, +Wy, +Wz, +Radius, +Id,             ``wrist_touching`` on scalars
-Contacts)``
=====================================================  ==================================

Points and angles are lists of numbers; objects are the thesis's terms,
``[sphere, [Xc, Yc, Zc, R]]`` and ``[cyl, [...]]``.  Angles are degrees.

The functions of the calls a run makes often (the per-cycle ``finger_cycle`` and
``wrist_cycle``, the rare calls of the agents and sensors) run :mod:`eos_bridge.sim`'s
kernels on what the C entry read (``point`` and ``env`` arguments are already of their
form and parsed); what the kernels do not check, they check as the public functions
do, with the same messages, before calling them.  The others call the public
functions.
"""

from __future__ import annotations

import math
from typing import Callable, NamedTuple

from .. import sim
from ._foreign import Compound, native, register

__all__ = ["PREDICATES", "Row", "register_all", "env_id", "env_shapes"]


class Row(NamedTuple):
    """One foreign predicate: the arguments of :func:`eos_bridge.bridge.register`."""

    name: str
    args: tuple
    results: tuple
    function: Callable
    semidet: bool = False


# ----------------------------------------------------------------------------------
# Environments, parsed once: the per-cycle calls take their integer id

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
    _ENV_SHAPES.append(sim._shapes(objects))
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
# The functions

_INF = math.inf


def _finger_cycle(finger, wx, wy, wz, t1, t2, t3, ident, grasp, max_overlap):
    if finger not in (1, 2, 3):
        raise ValueError(f"finger must be 1, 2 or 3, got {finger}")
    joints, (l1, l2, l3), tip = sim._finger_state(finger, wx, wy, wz, (t1, t2, t3),
                                                  env_shapes(ident), grasp == 1, max_overlap)
    return joints, l1, l2, l3, tip


def _wrist_cycle(wx, wy, wz, radius, ident):
    if not radius > 0:
        raise ValueError(f"radius must be > 0, got {radius}")
    return sim._wrist_touching(wx, wy, wz, radius, env_shapes(ident))


def _wrist_touching(wrist, radius, shapes):
    if not 0.0 < radius < _INF:
        sim._scalar(radius, "radius", positive=True)
    return sim._wrist_touching(*wrist, radius, shapes)


def _ep1_reading(point, shapes, seed, roll, noise):
    if seed < 0 or not 0.0 < roll < _INF or not 0.0 <= noise < _INF:
        sim._seed(seed)
        sim._scalar(roll, "rolls", positive=True)
        sim._noise_pair(noise)
    return sim._ep1_reading(point, shapes, seed, roll, noise, noise, 10.0)


def _next_contact(point, shapes, direction, step):
    if not 0.0 < step < _INF:
        sim._scalar(step, "step", positive=True)
    return sim._next_contact(point, shapes, direction, step)


def _next_contact_first(point, shapes, direction, step):
    if not 0.0 < step < _INF:
        sim._scalar(step, "step", positive=True)
    return sim._next_contact_first(point, shapes, direction, step)


_AXES = {"none": -1, "x": 0, "y": 1, "z": 2}


def _active_closure(contacts, centre, radius, mu, axis):
    if not 0.0 < radius < _INF:
        sim._scalar(radius, "radius", positive=True)
    if not 0.0 <= mu < _INF:
        sim._scalar(mu, "mu", nonneg=True)
    index = _AXES.get(axis)
    if index is None:
        raise ValueError(f"axis must be none, x, y or z, got {axis!r}")
    result = sim._active_closure(contacts, centre, radius, mu, index)
    return Compound("closure", (result.plane_offset, result.plane_offset_max, result.angles,
                                result.angles_ok, result.offset_ok, result.closure))


def _classify_curvature(ku, kv, r_max, ratio):
    return sim.classify_curvature(ku, kv, r_max=r_max, ratio=ratio)


def _wrist_contact(wrist, radius, obj):
    return bool(sim.wrist_contact(wrist, radius, obj))


def _ep1_probe(point, obj, seed, roll, noise):
    return sim.ep1_probe(point, obj, seed, rolls=roll, noise=noise)


def _finger_state(finger, wrist, angles, env, grasp, max_overlap):
    return sim.finger_state(finger, wrist, angles, env, grasp=grasp == "true",
                            max_overlap=max_overlap)


def _grasp_epsilon(contacts, centre, radius, mu, axis):
    from ..quality.acceptance import grasp_epsilon  # noqa: PLC0415 - quality's scipy, on first use

    return grasp_epsilon(contacts, centre, radius, mu, axis)


def _grasp_holds(contacts, env, mu):
    from ..quality.acceptance import grasp_holds  # noqa: PLC0415 - MuJoCo, on first use

    return "true" if grasp_holds(contacts, env, mu) else "false"


_F, _I, _T = "float", "int", "term"

#: Every foreign predicate of the numeric core: (name, argument spec, result spec,
#: function, semidet).
PREDICATES = (
    Row("fingertip", (_I, "floats", "floats"), (_T,), sim.fingertip),
    Row("inverse_kinematics", (_I, "floats"), (_T,), sim.inverse_kinematics),
    Row("segment_contact", ("floats", "floats", _T), (_T,), sim.segment_contact, True),
    Row("wrist_contact", ("floats", _F, _T), (), _wrist_contact, True),
    Row("ep1_probe", ("floats", _T, _I, _F, _F), (_F, _F), _ep1_probe),
    Row("classify_curvature", (_F, _F, _F, _F), ("atom",), _classify_curvature),
    Row("grasp_triangle", ("point", "point", "point"), ("floats",), sim._grasp_triangle),
    Row("active_closure", ("points", "point", _F, _F, "atom"), (_T,), _active_closure),
    Row("finger_state", (_I, "floats", "floats", _T, "atom", _F), (_T,), _finger_state),
    Row("wrist_touching", ("point", _F, "env"), (_T,), _wrist_touching),
    Row("ep1_reading", ("point", "env", _I, _F, _F), (_T,), _ep1_reading),
    Row("next_contact", ("point", "env", "point", _F), ("floats",), _next_contact, True),
    Row("next_contact_first", ("point", "env", "point", _F), ("floats",), _next_contact_first,
        True),
    # beyond the thesis (issue 12): the stricter acceptances of prolog/acceptance.pl, trial.pl
    Row("grasp_epsilon", (_T, "floats", _F, _F, _T), (_F,), _grasp_epsilon),
    Row("grasp_holds", (_T, _T, _F), ("atom",), _grasp_holds),
    # the simulation modules' per-cycle calls (prolog/sim.pl)
    Row("env_id", (_T,), (_I,), env_id),
    Row("finger_cycle", (_I, _F, _F, _F, _F, _F, _F, _I, _I, _F), (_T, _T, _T, _T, _I),
        _finger_cycle),
    Row("wrist_cycle", (_F, _F, _F, _F, _I), (_T,), _wrist_cycle),
)

_DONE: list[bool] = []


def register_all() -> None:
    """Register every predicate of :data:`PREDICATES` (once per process)."""
    if _DONE:
        return
    native().environments(sim._shapes)   # how an "env" argument is parsed
    for row in PREDICATES:
        register(*row)
    _DONE.append(True)
