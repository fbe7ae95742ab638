"""The numeric core's foreign predicates, registered into Prolog module ``foreign``.

Each entry of :data:`PREDICATES` names a Prolog predicate, the function of
:mod:`eos_bridge.sim` behind it and the modes of its arguments (inputs first).  The
table is the whole interface between the Prolog rules and the numbers; the
conversion and the error handling are :func:`eos_bridge.foreign.register`'s.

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
+Grasp, +MaxOverlap, -State)``                         (the per-cycle call)
``wrist_touching(+Wrist, +Radius, +Env, -Contacts)``   :func:`~eos_bridge.sim.wrist_touching`
``ep1_reading(+Point, +Env, +Seed, +Roll, +Noise,      :func:`~eos_bridge.sim.ep1_reading`
-Reading)``
``next_contact(+Point, +Env, +Direction, +Step,        :func:`~eos_bridge.sim.next_contact`
-Point)``                                              (fails off the object)
``next_contact_first(+Point, +Env, +Direction, +Step,  :func:`~eos_bridge.sim.next_contact_first`
-Point)``                                              (over every object; fails off all)
``grasp_epsilon(+Contacts, +Centre, +Radius, +Mu,      :func:`eos_bridge.acceptance.grasp_epsilon`
+Axis, -Epsilon)``                                     (beyond the thesis, issue 12)
``grasp_holds(+Contacts, +Env, +Mu, -Held)``           :func:`eos_bridge.acceptance.grasp_holds`
                                                       (``true``/``false``; MuJoCo)
=====================================================  ==================================

Points and angles are flat lists of numbers; objects are the thesis's terms,
``[sphere, [Xc, Yc, Zc, R]]`` and ``[cyl, [...]]``.  Angles are degrees.
"""

from __future__ import annotations

from .. import sim
from . import _foreign as foreign
from ._foreign import Compound, PlainData

__all__ = ["PREDICATES", "register_all"]


def _fingertip(finger, wrist, angles):
    return sim.fingertip(finger, wrist, angles)


def _wrist_contact(wrist, radius, obj):
    return bool(sim.wrist_contact(wrist, radius, obj))


def _ep1_probe(point, obj, seed, roll, noise):
    return sim.ep1_probe(point, obj, seed, rolls=roll, noise=noise)


def _classify_curvature(ku, kv, r_max, ratio):
    return sim.classify_curvature(ku, kv, r_max=r_max, ratio=ratio)


def _active_closure(contacts, centre, radius, mu, axis):
    result = sim.active_closure(contacts, centre, radius, mu, axis=None if axis == "none" else axis)
    return Compound(
        "closure",
        (
            result.plane_offset,
            result.plane_offset_max,
            result.angles,
            result.angles_ok,
            result.offset_ok,
            result.closure,
        ),
    )


def _finger_state(finger, wrist, angles, env, grasp, max_overlap):
    return PlainData(sim.finger_state(finger, wrist, angles, env, grasp=grasp == "true",
                                      max_overlap=max_overlap))


def _grasp_triangle(p1, p2, p3):
    return sim.grasp_triangle(p1, p2, p3).tolist()


def _ep1_reading(point, env, seed, roll, noise):
    return sim.ep1_reading(point, env, seed, rolls=roll, noise=noise)


def _grasp_epsilon(contacts, centre, radius, mu, axis):
    from ..acceptance import grasp_epsilon

    return grasp_epsilon(contacts, centre, radius, mu, axis)


def _grasp_holds(contacts, env, mu):
    from ..acceptance import grasp_holds

    return "true" if grasp_holds(contacts, env, mu) else "false"


#: (name, function, input kinds, output names, semidet)
PREDICATES = (
    ("fingertip", _fingertip, ("int", "floats", "floats"), ("Joints",), False),
    ("inverse_kinematics", sim.inverse_kinematics, ("int", "floats"), ("Angles",), False),
    ("segment_contact", sim.segment_contact, ("floats", "floats", "term"), ("Point",), True),
    ("wrist_contact", _wrist_contact, ("floats", "float", "term"), (), True),
    ("ep1_probe", _ep1_probe, ("floats", "term", "int", "float", "float"), ("Ku", "Kv"), False),
    ("classify_curvature", _classify_curvature, ("float", "float", "float", "float"), ("Class",), False),
    ("grasp_triangle", _grasp_triangle, ("floats", "floats", "floats"), ("Angles",), False),
    ("active_closure", _active_closure, ("term", "floats", "float", "float", "term"), ("Closure",), False),
    ("finger_state", _finger_state, ("int", "floats", "floats", "data", "term", "float"), ("State",), False),
    ("wrist_touching", sim.wrist_touching, ("floats", "float", "data"), ("Contacts",), False),
    ("ep1_reading", _ep1_reading, ("floats", "data", "int", "float", "float"), ("Reading",), False),
    ("next_contact", sim.next_contact, ("floats", "data", "floats", "float"), ("Point",), True),
    ("next_contact_first", sim.next_contact_first, ("floats", "data", "floats", "float"),
     ("Point",), True),
    # beyond the thesis (issue 12): the stricter acceptances of prolog/acceptance.pl, trial.pl
    ("grasp_epsilon", _grasp_epsilon, ("term", "floats", "float", "float", "term"), ("Epsilon",), False),
    ("grasp_holds", _grasp_holds, ("term", "term", "float"), ("Held",), False),
)

_DONE: list[bool] = []


def register_all() -> None:
    """Register every predicate of :data:`PREDICATES` (once per process)."""
    if _DONE:
        return
    from ._lean import register_lean
    from ._rare import RARE_NAMES, register_rare

    for name, function, inputs, outputs, semidet in PREDICATES:
        if name not in RARE_NAMES:                  # those: eos_bridge/rare.py
            foreign.register(name, function, inputs, outputs, semidet=semidet)
    register_lean()
    register_rare(PREDICATES)
    _DONE.append(True)
