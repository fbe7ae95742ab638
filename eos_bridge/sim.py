"""Numeric core of the EOS rebuild: the hand, contact, EP1 and grasp quality.

This module holds the geometry that the thesis (A. Ordean, 1997, *Enhanced
Opportunistic System for Grasping*) computes for its simulated three-fingered hand,
as pure functions with no mutable module state (the parsed environment is memoised,
a pure function of its term).  The Prolog side (``prolog/``) owns control; it reaches
these functions through the foreign predicates of ``eos_bridge/bridge/_predicates.py``.

Each formula is written once, on plain floats (3-vectors as tuples or lists): the
kernel that the per-cycle path calls.  The public functions validate their arguments,
call the same kernel and return numpy arrays.  The sections follow the thesis (line
numbers refer to the seed ``seeds/000_d9b90850dc172b64.txt``):

* Section 3.1 and Appendix I: the hand of Listings 16-17 (lines 1798-1822),
  :func:`fingertip` (I-1)-(I-7) and :func:`inverse_kinematics` (I-8)-(I-25)
  (lines 4615-4872).
* Section 3.2: object terms; :func:`object_bounds`, :func:`surface_distance`,
  :func:`surface_normal`.
* Section 3.3: contact detection, Equations (5)-(9) (lines 2005-2183):
  :func:`segment_contact`, :func:`wrist_contact`, and what the simulation modules of
  Listing 19 ask once per cycle, :func:`finger_state`, :func:`wrist_touching`,
  :func:`tip_status`, :func:`hand_state`, :func:`finger_contacts`.
* Section 4.1 and Appendix III: EP1, Equations (10)-(15) (lines 2222-2400,
  4924-4956): :func:`ep1_probe`, :func:`classify_curvature`, :func:`ep1_reading`,
  :func:`next_contact`.
* Section 4.4: grasp quality, Equations (17)-(22) (lines 2505-2645):
  :func:`grasp_triangle`, :func:`active_closure`.

Conventions
-----------
* **Angles in the API are degrees** (as on the thesis's information board);
  radians are used only inside this module.
* Lengths are the thesis's units (the wrist half-side is 40, links 20/50/50).
* Objects are the thesis's own terms of Section 3.2, as Python sequences:
  ``["sphere", [Xc, Yc, Zc, R]]``, ``["cyl", [Xc, Yc, 0, R, Min, Max]]`` (axis
  along z: the zero in an axis slot marks the axis), ``["cyl", [0, Yc, Zc, R,
  Min, Max]]`` (along x), ``["cyl", [Xc, 0, Zc, R, Min, Max]]`` (along y).  A
  cylinder whose term has zeros in two or three of those slots (e.g. a z-axis
  cylinder centred at Yc = 0) cannot be read; such a term is a ``ValueError``
  unless it carries an explicit axis tag as a third element, ``["cyl",
  params, "z"]`` (fidelity: adapted -- an extension; the thesis has no tag).
* Every public function validates its arguments and raises ``ValueError``
  naming the bad argument.

Determinism
-----------
The arithmetic is Python's IEEE doubles and ``math``'s functions, so a machine and
its installed versions give the same answer to the bit, run after run.  Another
processor or C library may round ``sin``, ``cos``, ``atan2`` or ``acos`` differently
in the last place: the pinned episodes then keep their outcomes, cycles and
executions, and their floats agree within 1e-9 relative (tests/test_pinned.py).
No formula here copies numpy's or a BLAS's order of rounding.
"""

from __future__ import annotations

import math
from functools import lru_cache
from types import MappingProxyType
from typing import NamedTuple, Optional, Sequence

import numpy as np

__all__ = [
    "LINK_LENGTHS",
    "FINGER_ORIGINS",
    "WRIST_RADIUS",
    "THETA1_RANGE",
    "ELBOW_UP_FINGERS",
    "PROBE_RADIUS",
    "EP1_ROLL_LENGTH",
    "EP1_NOISE",
    "R_MAX",
    "SPHERE_RATIO",
    "SURFACE_TOL",
    "MAX_OVERLAP",
    "fingertip",
    "inverse_kinematics",
    "object_bounds",
    "surface_distance",
    "surface_normal",
    "segment_contact",
    "finger_contacts",
    "FingerContacts",
    "hand_state",
    "finger_state",
    "wrist_touching",
    "tip_status",
    "ep1_reading",
    "next_contact",
    "next_contact_first",
    "wrist_contact",
    "ep1_probe",
    "classify_curvature",
    "grasp_triangle",
    "active_closure",
    "ActiveClosure",
]

# ---------------------------------------------------------------------------
# Constants (immutable).  Sources: thesis listing/equation, or "assumed: why".
# ---------------------------------------------------------------------------

#: Link lengths [l1, l2, l3] of every finger (Listing 17, seed lines 1819-1821).
LINK_LENGTHS = (20.0, 50.0, 50.0)

#: Link-1 origins relative to the wrist centre (Listing 16, seed lines 1798-1800).
FINGER_ORIGINS = MappingProxyType(
    {1: (0.0, -15.0, 40.0), 2: (0.0, 15.0, 40.0), 3: (0.0, 0.0, -40.0)}
)

#: Half-side of the square wrist, ``wrist_radius`` (Section 3.1, seed line 1777).
WRIST_RADIUS = 40.0

#: Fingers whose joints 2 and 3 are elbow up, theta2, theta3 in [180, 360]
#: (Appendix I, seed lines 4643-4647); finger 3 is elbow down, in [0, 180].
ELBOW_UP_FINGERS = frozenset({1, 2})

#: theta1 range in degrees per finger ((I-8) and (I-18), seed lines 4750-4757,
#: 4791).
THETA1_RANGE = MappingProxyType({1: (-90.0, 0.0), 2: (0.0, 90.0), 3: (-90.0, 90.0)})

#: Radius of the hard hemispherical fingertip (Section 4.1.1, seed line 2235).
PROBE_RADIUS = 1.0

#: Assumed: arc length rolled on the object per EP1 direction.  Half a probe
#: radius (the fingertip turns about 30 degrees) -- a short local roll, as EP1
#: is local; the thesis gives no value.
EP1_ROLL_LENGTH = 0.5

#: Assumed: standard deviation of the measured arc length (length units) and
#: of the measured rolling angle (radians), "constant and low" (Section 4.1.1).
#: With EP1_ROLL_LENGTH it gives an absolute curvature error of about 0.003,
#: i.e. ~9 % relative error for R = 30 (still a sphere by SPHERE_RATIO almost
#: always) and ~30 % for R = 100 (often misread), Charlebois's finding (i).
EP1_NOISE = 0.001

#: Assumed: the "max" of Equations (11)-(15): a radius of curvature beyond it
#: counts as flat.  About four times the largest graspable radius (objects under
#: 80 units tall, Section 5.5), and 1/R_MAX is ~2.3 standard deviations of the
#: default EP1 error, so a flat direction reads flat ~98 % of the time.
R_MAX = 150.0

#: Assumed: the "approximately equal" of Equation (11): two radii of the same
#: sign whose ratio (larger / smaller magnitude) is at most this are equal.
SPHERE_RATIO = 1.5

#: Assumed: ``MaxDOverlap`` of Listing 19, how far from the fingertip a link-3
#: contact may lie and still be a fingertip contact (params.pl's ``max_overlap``,
#: calibrated on the baseline; grazing contacts of a nearly straight link are long).
MAX_OVERLAP = 10.0

#: Assumed: how far (length units) a point may lie from an object's surface and
#: still count as on it (floating-point slack for computed contact points).
SURFACE_TOL = 1e-6

#: Assumed: EP1's slide (:func:`next_contact`) ends this far inside the object, so
#: that the finger's link 3 registers the contact.
SLIDE_DEPTH = 0.05

_ANGLE_TOL_DEG = 1e-7  # slack on the joint-range boundaries of the IK
_LENGTH_TOL = 1e-9  # slack on workspace sign and reach constraints
_COINCIDE = 1e-12  # two contacts coincide within this fraction of the points' scale
_COLLINEAR = 1e-9  # collinear: doubled area within this fraction of two edges' product
_AXES = "xyz"


# ---------------------------------------------------------------------------
# Validation
# ---------------------------------------------------------------------------


def _scalar(value, name: str, *, positive=False, nonneg=False) -> float:
    """Return ``value`` as a finite float, optionally > 0 or >= 0."""
    if isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name} must be a number, got {value!r}")
    try:
        x = float(value)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be a number, got {value!r}") from exc
    if not math.isfinite(x):
        raise ValueError(f"{name} must be finite, got {value!r}")
    if positive and not x > 0:
        raise ValueError(f"{name} must be > 0, got {value!r}")
    if nonneg and not x >= 0:
        raise ValueError(f"{name} must be >= 0, got {value!r}")
    return x


def _vector(value, name: str) -> tuple:
    """``value`` as 3 finite floats or a ``ValueError`` naming it."""
    if isinstance(value, (str, bytes)):
        raise ValueError(f"{name} must be numeric, got {value!r}")
    try:
        out = tuple(float(v) for v in value)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be numeric, got {value!r}") from exc
    if len(out) != 3:
        raise ValueError(f"{name} must have shape (3,), got ({len(out)},)")
    if not all(math.isfinite(v) for v in out):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return out


def _rows(value, name: str, n: int) -> list:
    """``value`` as a list of ``n`` rows (each checked by its user)."""
    if isinstance(value, (str, bytes)) or not isinstance(value, (Sequence, np.ndarray)) \
            or len(value) != n:
        raise ValueError(f"{name} must be a list of {n} rows, got {value!r}")
    return list(value)


def _finger(finger) -> int:
    """Return ``finger`` as 1, 2 or 3, or raise naming it."""
    if isinstance(finger, (bool, np.bool_)) or not isinstance(finger, (int, np.integer)):
        raise ValueError(f"finger must be the integer 1, 2 or 3, got {finger!r}")
    if int(finger) not in FINGER_ORIGINS:
        raise ValueError(f"finger must be 1, 2 or 3, got {finger!r}")
    return int(finger)


def _seed(seed) -> int:
    if isinstance(seed, (bool, np.bool_)) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be an integer >= 0, got {seed!r}")
    return int(seed)


def _noise_pair(noise) -> tuple:
    """(sigma_s, sigma_theta) from a scalar or a pair, each finite and >= 0."""
    message = f"noise must be a number >= 0 or a pair (sigma_s, sigma_theta), got {noise!r}"
    if isinstance(noise, (bool, np.bool_, str, bytes)):
        raise ValueError(message)
    try:
        arr = np.array(noise, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(message) from exc
    if arr.shape not in ((), (2,)) or not np.all(np.isfinite(arr)) or np.any(arr < 0):
        raise ValueError(message)
    return (float(arr), float(arr)) if arr.shape == () else (float(arr[0]), float(arr[1]))


# ---------------------------------------------------------------------------
# 3-vectors
# ---------------------------------------------------------------------------


def _sub(u, v) -> tuple:
    return (u[0] - v[0], u[1] - v[1], u[2] - v[2])


def _dot(u, v) -> float:
    return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]


def _cross(u, v) -> tuple:
    return (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])


def _norm(v) -> float:
    return _sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])


# the per-cycle kernels call these often: a module-level name is one lookup, math.x two
_sqrt, _cos, _sin, _copysign = math.sqrt, math.cos, math.sin, math.copysign
_RADIANS = math.pi / 180.0   # math.radians(t) is t * (pi / 180)


# ---------------------------------------------------------------------------
# The hand and its kinematics (Section 3.1, Appendix I)
# ---------------------------------------------------------------------------


def _joints(finger: int, wx: float, wy: float, wz: float,
            t1: float, t2: float, t3: float) -> list:
    """The four joints of a finger, ``[[x, y, z], ...]``, Equations (I-1)-(I-7).

    Link 1 turns in the x-y plane by theta1; links 2 and 3 move in the vertical
    plane through it: rho is the distance from the link-1 origin in that plane, z
    the height, each joint the previous one plus its link.
    """
    l1, l2, l3 = LINK_LENGTHS
    ox, oy, oz = _ORIGINS[finger]
    t1, t2, t23 = t1 * _RADIANS, t2 * _RADIANS, (t2 + t3) * _RADIANS
    c1, s1 = _cos(t1), _sin(t1)
    rho2 = l1 + l2 * _cos(t2)
    rho3 = rho2 + l3 * _cos(t23)
    z2 = l2 * _sin(t2)
    z3 = z2 + l3 * _sin(t23)
    x0, y0, z0 = wx + ox, wy + oy, wz + oz
    return [[x0, y0, z0],
            [x0 + l1 * c1, y0 + l1 * s1, z0],
            [x0 + rho2 * c1, y0 + rho2 * s1, z0 + z2],
            [x0 + rho3 * c1, y0 + rho3 * s1, z0 + z3]]


_ORIGINS = dict(FINGER_ORIGINS)


def fingertip(finger, wrist, angles_deg) -> np.ndarray:
    """Global joint coordinates of one finger, Equations (I-1)-(I-7).

    Parameters
    ----------
    finger : int
        1, 2 or 3.  Finger origins relative to the wrist centre are those of
        Listing 16 (:data:`FINGER_ORIGINS`), link lengths those of Listing 17.
    wrist : array_like, shape (3,)
        Wrist centre ``[Wx, Wy, Wz]`` in the global frame.
    angles_deg : array_like, shape (3,)
        Joint angles ``[theta1, theta2, theta3]`` in degrees.  Any finite angles
        are accepted: the elbow branch (fingers 1, 2 up, theta2, theta3 in [180,
        360]; finger 3 down, in [0, 180]) is a constraint of the inverse
        kinematics, not of this formula.

    Returns
    -------
    numpy.ndarray, shape (4, 3)
        Rows: the link-1 origin, joint 2, joint 3 and the fingertip, global
        coordinates (finger frame + wrist + finger origin, (I-4), (I-7)).

    Examples
    --------
    A straight finger 3 points along +x: its tip is 120 ahead of its origin.

    >>> fingertip(3, [0, 0, 0], [0, 0, 0])[3]
    array([120.,   0., -40.])
    """
    f = _finger(finger)
    return np.array(_joints(f, *_vector(wrist, "wrist"), *_vector(angles_deg, "angles_deg")))


def _wrap_to_branch(deg: float, elbow_up: bool) -> float:
    """Reduce an angle to [0, 360), then pick 0 or 360 at the seam by branch."""
    w = deg % 360.0
    if elbow_up and w < _ANGLE_TOL_DEG:
        return 360.0
    if not elbow_up and w > 360.0 - _ANGLE_TOL_DEG:
        return 0.0
    return w


def _workspace_violation(f: int, p: tuple) -> Optional[str]:
    """The first Section I.3 constraint ``p`` violates for finger ``f``, or None."""
    l1, l2, l3 = LINK_LENGTHS
    px, py, pz = p
    if px < -_LENGTH_TOL:
        return f"px >= 0 ((I-20), Section I.3) is violated: px = {px:g}"
    if f in ELBOW_UP_FINGERS and pz > _LENGTH_TOL:
        return f"pz <= 0 ((I-21), elbow up, Section I.3.1) is violated: pz = {pz:g}"
    if f not in ELBOW_UP_FINGERS and pz < -_LENGTH_TOL:
        return f"pz >= 0 (Section I.3.2, elbow down) is violated: pz = {pz:g}"
    if f == 1 and py > _LENGTH_TOL:
        return f"theta1 in [-90, 0] ((I-8)) needs py <= 0: py = {py:g}"
    if f == 2 and py < -_LENGTH_TOL:
        return f"theta1 in [0, 90] ((I-8)) needs py >= 0: py = {py:g}"
    c = math.hypot(math.hypot(px, py) - l1, pz)
    if c > l2 + l3 + _LENGTH_TOL:
        return (f"reach c = sqrt((sqrt(px^2+py^2) - l1)^2 + pz^2) <= l2 + l3 "
                f"((I-22)-(I-25), cosine law) is violated: c = {c:g} > {l2 + l3:g}")
    if c < abs(l2 - l3) - _LENGTH_TOL:
        return (f"reach c >= |l2 - l3| ((I-22)-(I-25), cosine law) is violated: "
                f"c = {c:g} < {abs(l2 - l3):g}")
    return None


def inverse_kinematics(finger, target) -> np.ndarray:
    """Joint angles reaching a fingertip target, Equations (I-8)-(I-19).

    Parameters
    ----------
    finger : int
        1, 2 (elbow up) or 3 (elbow down).
    target : array_like, shape (3,)
        Fingertip target ``[px, py, pz]`` in the finger's own frame (origin at
        its link-1 origin, axes parallel to the global ones).

    Returns
    -------
    numpy.ndarray, shape (3,)
        ``[theta1, theta2, theta3]`` in degrees, in the finger's branch:
        theta1 in [-90, 0] (finger 1), [0, 90] (finger 2), [-90, 90] (finger
        3); theta2, theta3 in [180, 360] (elbow up) or [0, 180] (elbow down).
        The thesis writes these ranges open; the closed ends are the straight
        finger (theta3 = 360 or 0) and a horizontal link 2, so a target at full
        reach is reachable (fidelity: adapted).

    Raises
    ------
    ValueError
        For a bad ``finger`` or ``target``, or a target outside the workspace;
        the message names the violated constraint of Section I.3: ``px >= 0``
        (I-20); ``pz <= 0`` for fingers 1, 2 (I-21, assumed mirror of finger
        3's) or ``pz >= 0`` for finger 3 (I.3.2); the theta1 range (I-8);
        the reach of the cosine law (I-22)-(I-25); or the theta2 range of
        Section I.2.1 / (I-19) when the branch cannot reach the target.

    Notes
    -----
    The printed derivation (seed lines 4748-4797) is damaged; this is the
    solution it outlines.  theta1 = atan2(py, px) (I-8); with a = sqrt(px^2 +
    py^2) - l1, b = pz and c^2 = a^2 + b^2, the cosine law gives cos(theta3) =
    (c^2 - l2^2 - l3^2) / (2 l2 l3), theta3 = acos(.) elbow down (I-18) or
    360 - acos(.) elbow up (I-17); then theta2 = atan2(b, a) - atan2(l3 sin
    theta3, l2 + l3 cos theta3), written with atan2 so that every quadrant is
    handled (the thesis's acos form of (I-19) is not legible).  The equation
    numbers (I-20), (I-21) of the lost fingers-1/2 sign constraints (seed line
    4823) are assumed.
    """
    f = _finger(finger)
    p = _vector(target, "target")
    problem = _workspace_violation(f, p)
    if problem is not None:
        raise ValueError(f"target {list(p)} is outside the workspace of finger {f}: {problem}")
    l1, l2, l3 = LINK_LENGTHS
    px, py, pz = p
    up = f in ELBOW_UP_FINGERS
    t1 = math.atan2(py, px) if math.hypot(px, py) > _LENGTH_TOL else 0.0
    a = math.hypot(px, py) - l1
    cos3 = (a * a + pz * pz - l2 * l2 - l3 * l3) / (2.0 * l2 * l3)
    t3 = math.acos(min(1.0, max(-1.0, cos3)))
    if up:
        t3 = 2.0 * math.pi - t3
    t2 = math.atan2(pz, a) - math.atan2(l3 * math.sin(t3), l2 + l3 * math.cos(t3))
    d1 = math.degrees(t1)
    d2 = _wrap_to_branch(math.degrees(t2), up)
    d3 = _wrap_to_branch(math.degrees(t3), up)
    lo, hi = (180.0, 360.0) if up else (0.0, 180.0)
    if not lo - _ANGLE_TOL_DEG <= d2 <= hi + _ANGLE_TOL_DEG:
        eq = "(Section I.2.1)" if up else "(I-19)"
        signed = (math.degrees(t2) + 180.0) % 360.0 - 180.0
        raise ValueError(
            f"target {list(p)} is outside the workspace of finger {f}: theta2 in "
            f"[{lo:g}, {hi:g}] {eq} is violated: the elbow-{'up' if up else 'down'} "
            f"branch needs theta2 = {signed:.6g} (mod 360)")
    lo1, hi1 = THETA1_RANGE[f]
    d1 = min(hi1, max(lo1, d1))  # only rounding can leave the range here
    return np.array([d1, d2, d3])


# ---------------------------------------------------------------------------
# Objects (Section 3.2)
# ---------------------------------------------------------------------------


class _Shape(NamedTuple):
    """An object term, parsed onto plain floats.

    ``axis`` is -1 for a sphere, else 0, 1 or 2; a cylinder's centre has 0 in its
    axis slot and ``lo``, ``hi`` are its Min and Max along the axis.  ``bound``:
    every point of the solid lies within it of the centre.
    """

    kind: str
    cx: float
    cy: float
    cz: float
    radius: float
    axis: int
    lo: float
    hi: float
    bound: float

    @property
    def centre(self) -> tuple:
        return (self.cx, self.cy, self.cz)


def _parse_object(obj, name: str = "obj") -> _Shape:
    """Parse a Section 3.2 object term, raising ``ValueError`` naming ``name``."""
    if isinstance(obj, (str, bytes)) or not isinstance(obj, (Sequence, np.ndarray)):
        raise ValueError(f"{name} must be a term [shape, params], got {obj!r}")
    if len(obj) not in (2, 3):
        raise ValueError(f"{name} must be [shape, params] or [\"cyl\", params, axis], got {obj!r}")
    kind = obj[0]
    if not isinstance(kind, str) or kind not in ("sphere", "cyl"):
        raise ValueError(f"{name}: shape must be \"sphere\" or \"cyl\", got {kind!r}")
    try:
        params = [float(v) for v in obj[1]]
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name}: parameters must be numeric, got {obj[1]!r}") from exc
    if not all(math.isfinite(v) for v in params):
        raise ValueError(f"{name}: parameters must be a flat list of finite numbers")
    if kind == "sphere":
        if len(obj) != 2 or len(params) != 4:
            raise ValueError(f"{name}: a sphere is [\"sphere\", [Xc, Yc, Zc, R]], got {obj!r}")
        cx, cy, cz, r = params
        if not r > 0:
            raise ValueError(f"{name}: sphere radius must be > 0, got {r}")
        return _Shape("sphere", cx, cy, cz, r, -1, -math.inf, math.inf, r)
    if len(params) != 6:
        raise ValueError(f"{name}: a cylinder is [\"cyl\", [Xc, Yc, Zc, R, Min, Max]] with "
                         f"a zero marking the axis, got {obj!r}")
    r, lo, hi = params[3:]
    if not r > 0:
        raise ValueError(f"{name}: cylinder radius must be > 0, got {r}")
    if not lo < hi:
        raise ValueError(f"{name}: cylinder needs Min < Max, got Min={lo}, Max={hi}")
    axis = _cylinder_axis(obj, params, name)
    centre = params[:3]
    centre[axis] = 0.0
    return _Shape("cyl", *centre, r, axis, lo, hi, math.hypot(r, max(abs(lo), abs(hi))))


def _cylinder_axis(obj, params: list, name: str) -> int:
    """The axis index of a cylinder term: its zero marker or its explicit tag."""
    zeros = [i for i in range(3) if params[i] == 0.0]
    if len(obj) == 3:
        tag = obj[2]
        if not isinstance(tag, str) or tag not in ("x", "y", "z"):
            raise ValueError(f"{name}: axis tag must be \"x\", \"y\" or \"z\", got {tag!r}")
        axis = _AXES.index(tag)
        if axis not in zeros:
            raise ValueError(f"{name}: axis tag {tag!r} but the {tag} slot is "
                             f"{params[axis]}, not the zero marker")
        return axis
    if len(zeros) != 1:
        raise ValueError(
            f"{name}: cylinder axis is ambiguous: the term {params[:3]} has "
            f"{len(zeros)} zero markers in the (X, Y, Z) slots; exactly one marks the "
            f"axis (Section 3.2); add an axis tag: [\"cyl\", params, \"x\"|\"y\"|\"z\"]")
    return zeros[0]


def _freeze(value):
    """A term as nested tuples, a memo's key."""
    return tuple(_freeze(v) for v in value) if isinstance(value, (list, tuple)) else value


def _parse_env(objects, name: str) -> tuple:
    if isinstance(objects, (str, bytes)) or not isinstance(objects, (Sequence, np.ndarray)):
        raise ValueError(f"{name} must be a list of object terms, got {objects!r}")
    return tuple(_parse_object(o, f"{name}[{i}]") for i, o in enumerate(objects))


_parse_env_memo = lru_cache(maxsize=64)(_parse_env)
_parse_object_memo = lru_cache(maxsize=256)(_parse_object)


def _shapes(objects, name: str = "objects") -> tuple:
    """The environment ``objects`` parsed (memoised by value: the env rarely changes)."""
    try:
        return _parse_env_memo(_freeze(objects), name)
    except TypeError:  # unhashable (not a plain term): parse it to name the problem
        return _parse_env(objects, name)


def _shape(obj, name: str = "obj") -> _Shape:
    """One object term parsed (memoised by value)."""
    try:
        return _parse_object_memo(_freeze(obj), name)
    except TypeError:
        return _parse_object(obj, name)


def _off_axis(vx: float, vy: float, vz: float, axis: int) -> tuple:
    """(vx, vy, vz) without its component along a cylinder's axis (``axis`` < 0: as is)."""
    if axis < 0:
        return vx, vy, vz
    if axis == 0:
        return 0.0, vy, vz
    if axis == 1:
        return vx, 0.0, vz
    return vx, vy, 0.0


def _radial(s: _Shape, p) -> tuple:
    """p minus the centre, without the component along a cylinder's axis."""
    return _off_axis(p[0] - s.cx, p[1] - s.cy, p[2] - s.cz, s.axis)


def _distance(s: _Shape, p) -> float:
    """Signed distance of ``p`` from the modelled surface, (7) and (8)."""
    gap = _norm(_radial(s, p)) - s.radius
    if s.axis < 0:
        return gap
    z = p[s.axis]
    excess = max(s.lo - z, 0.0, z - s.hi)
    return gap if excess == 0.0 else math.hypot(gap, excess)


def _normal(s: _Shape, p) -> tuple:
    """The outward unit normal at (or nearest to) ``p``: the radial direction."""
    r = _radial(s, p)
    norm = _norm(r)
    if norm <= 1e-12 * max(1.0, s.radius):
        raise ValueError(f"point {list(p)} is at the centre/axis of obj: no normal")
    return (r[0] / norm, r[1] / norm, r[2] / norm)


def object_bounds(obj) -> np.ndarray:
    """Axis-aligned bounding box of an object term (Section 3.3.2).

    Returns
    -------
    numpy.ndarray, shape (2, 3)
        ``[[MinX, MinY, MinZ], [MaxX, MaxY, MaxZ]]``.
    """
    s = _shape(obj)
    lo = [c - s.radius for c in s.centre]
    hi = [c + s.radius for c in s.centre]
    if s.axis >= 0:
        lo[s.axis], hi[s.axis] = s.lo, s.hi
    return np.array([lo, hi])


def surface_distance(point, obj) -> float:
    """Signed distance from a point to an object's modelled surface.

    Negative inside the solid.  For a sphere ``|p - c| - R`` (7).  For a cylinder,
    the distance to its lateral surface with ``Min <= axis <= Max`` (8), the only
    surface the thesis models: ``rho - R`` within the axial range, ``sqrt((rho -
    R)^2 + excess^2)`` beyond it.
    """
    return _distance(_shape(obj), _vector(point, "point"))


def surface_normal(point, obj) -> np.ndarray:
    """Outward unit normal of an object at (or nearest to) a point.

    Sphere: ``(p - c) / |p - c|``.  Cylinder: the radial direction from the axis.
    Raises ``ValueError`` if ``point`` is the sphere's centre or on the cylinder's
    axis.
    """
    return np.array(_normal(_shape(obj), _vector(point, "point")))


# ---------------------------------------------------------------------------
# Contact detection (Section 3.3)
# ---------------------------------------------------------------------------


def _segment_t(p1, p2, s: _Shape) -> Optional[float]:
    """Contact parameter t in [0, 1] of the segment p1 -> p2 with an object, or None.

    Solves |w + t d|^2 = R^2 over the radial components (all three for a sphere
    (7), the two off-axis ones for a cylinder (8)), a form that covers the seven
    special directions of (6) without case analysis; a cylinder root counts only
    with Min <= axis coordinate <= Max.  Of two roots the smaller qualifying one
    wins ("the one which is nearest to the preceding joint", seed line 2150).  A
    segment whose start is inside (or on) the solid gets t = 0 (the overlap stands
    for the force the link applies, seed lines 2144-2150); one parallel to a
    cylinder's axis touches only lying in its lateral surface, at its entry into
    [Min, Max].
    """
    x1, y1, z1 = p1
    _, cx, cy, cz, radius, ax, s_lo, s_hi, _ = s
    dx, dy, dz = p2[0] - x1, p2[1] - y1, p2[2] - z1
    wx, wy, wz = x1 - cx, y1 - cy, z1 - cz
    if ax == 0:
        dx = wx = 0.0
    elif ax == 1:
        dy = wy = 0.0
    elif ax == 2:
        dz = wz = 0.0
    a = dx * dx + dy * dy + dz * dz
    b = dx * wx + dy * wy + dz * wz
    c = wx * wx + wy * wy + wz * wz - radius * radius
    if ax >= 0:
        eps = 1e-12 * (1.0 + abs(s_lo) + abs(s_hi))
        z1 = p1[ax]
        dz_ax = p2[ax] - z1
        lo, hi = s_lo - eps, s_hi + eps
        if c <= 0.0 and lo <= z1 <= hi:
            return 0.0
        if a == 0.0:  # parallel to the axis: it touches only lying in the lateral surface
            if abs(c) <= 1e-12 * radius ** 2 and dz_ax != 0.0:
                t_in = ((s_lo - z1) if dz_ax > 0.0 else (s_hi - z1)) / dz_ax
                if 0.0 <= t_in <= 1.0:
                    return t_in
            return None
    else:
        if c <= 0.0:
            return 0.0
        if a == 0.0:
            return None
    disc = b * b - a * c
    if disc < -1e-12 * (b * b + abs(a * c)):
        return None
    sq = _sqrt(disc) if disc > 0.0 else 0.0
    q = -(b + _copysign(sq, b))     # the stable form of the two roots
    r1 = q / a
    r2 = c / q if q != 0.0 else r1
    if r2 < r1:
        r1, r2 = r2, r1
    for t in (r1, r2):
        if -1e-12 <= t <= 1.0 + 1e-12 and (ax < 0 or lo <= z1 + t * dz_ax <= hi):
            return min(max(t, 0.0), 1.0)
    return None


def _along(p1, p2, t: float) -> list:
    return [p1[0] + t * (p2[0] - p1[0]), p1[1] + t * (p2[1] - p1[1]), p1[2] + t * (p2[2] - p1[2])]


def segment_contact(p1, p2, obj) -> Optional[np.ndarray]:
    """Contact point of a link segment with an object (Section 3.3.1).

    Parameters
    ----------
    p1 : array_like, shape (3,)
        Start of the segment: the preceding joint of the link.
    p2 : array_like, shape (3,)
        End of the segment (the next joint or the fingertip).
    obj : sequence
        A Section 3.2 object term.

    Returns
    -------
    numpy.ndarray, shape (3,), or None
        Of the (up to two) points where the segment meets the surface, the one
        nearest ``p1``; None if the segment misses the object.

    Notes
    -----
    * A segment starting inside (or on) the solid returns ``p1`` itself; the
      thesis does not say what happens in this case (fidelity: assumed).
    * Cylinders: only the lateral surface with ``Min <= axis <= Max`` is tested,
      as in Equations (8); the flat end caps are not modelled, so a segment
      entering through a cap alone gives None (fidelity: faithful).
    """
    s = _shape(obj)
    a, b = _vector(p1, "p1"), _vector(p2, "p2")
    t = _segment_t(a, b, s)
    return None if t is None else np.array(_along(a, b, t))


def _wrist_touches(wx: float, wy: float, wz: float, r: float, s: _Shape) -> bool:
    """Equation (9) read as interval overlap (:func:`wrist_contact`'s default)."""
    _, cx, cy, cz, radius, axis, s_lo, s_hi, _ = s
    if axis == 0:
        if not s_lo <= wx <= s_hi:
            return False
    elif not cx - radius <= wx <= cx + radius:
        return False
    if axis == 1:
        if not (s_lo <= wy + r and s_hi >= wy - r):
            return False
    elif not (cy - radius <= wy + r and cy + radius >= wy - r):
        return False
    if axis == 2:
        return s_lo <= wz + r and s_hi >= wz - r
    return cz - radius <= wz + r and cz + radius >= wz - r


def wrist_contact(wrist, radius, obj, *, literal: bool = False) -> bool:
    """Whether the square wrist touches an object, Equation (9) (Section 3.3.2).

    Parameters
    ----------
    wrist : array_like, shape (3,)
        Wrist centre ``[Wx, Wy, Wz]``; the wrist is the square of half-side
        ``radius`` in the plane x = Wx (Figure 12).
    radius : float
        Wrist half-side (``wrist_radius``, 40 in the thesis).
    obj : sequence
        A Section 3.2 object term; its bounding box stands for it.
    literal : bool, optional
        If True, apply (9) as printed: ``MinX <= Wx <= MaxX`` and
        (``Wymin <= MinY <= Wymax`` or ``Wymin <= MaxY <= Wymax``) and the same
        in z.  Default False: interval overlap (see Notes).

    Notes
    -----
    fidelity: adapted -- as printed, (9) asks that an edge of the box (MinY or
    MaxY) fall within the wrist's y range, so it misses an object wider than
    the wrist that covers it completely (MinY < Wymin and MaxY > Wymax), which
    the text ("compares the wrist coordinates with each object") plainly means
    to count.  The default reads (9) as interval overlap, ``MinY <= Wymax and
    MaxY >= Wymin`` (likewise in z), which contains the literal reading.  The
    scan's ``Wzmin = wrist Z maximum`` and ``Wyzmax`` (seed lines 2164, 2183)
    are read as ``Wzmax``.
    """
    wx, wy, wz = _vector(wrist, "wrist")
    r = _scalar(radius, "radius", positive=True)
    if not literal:
        return _wrist_touches(wx, wy, wz, r, _shape(obj))
    (minx, miny, minz), (maxx, maxy, maxz) = object_bounds(obj)

    def edge_within(lo, hi, c):
        return (c - r <= lo <= c + r) or (c - r <= hi <= c + r)

    return bool(minx <= wx <= maxx and edge_within(miny, maxy, wy)
                and edge_within(minz, maxz, wz))


# What the simulation modules of Listing 19 ask once per cycle

_FINGER_REACH = sum(LINK_LENGTHS) * (1.0 + 1e-9) + 1e-6
_LINK_REACH = tuple(length * (1.0 + 1e-9) + 1e-6 for length in LINK_LENGTHS)


def _tip_status(tip, contact, shapes, limit: float, probe_radius: float = PROBE_RADIUS) -> int:
    """Listing 19's ``tipN``: 0 when the fingertip is clear of every object by more
    than the probe's radius (a contact of the side of link 3), else 1, or 2 when the
    contact lies farther than ``limit`` (``MaxDOverlap``) from the tip."""
    for s in shapes:
        if not _distance(s, tip) > probe_radius:
            return 2 if math.dist(tip, contact) > limit else 1
    return 0


def _finger_state(finger: int, wx: float, wy: float, wz: float, a, shapes, grasp: bool,
                  limit: float) -> list:
    """``[Joints, [L1, L2, L3], Tip]`` of one finger (:func:`finger_state`)."""
    t1, t2, t3 = a
    joints = _joints(finger, wx, wy, wz, t1, t2, t3)
    links = [[], [], []]
    ox, oy, oz = joints[0]
    for s in shapes:
        kind, cx, cy, cz, _, _, _, _, bound = s
        # every point of the finger lies within its length of its link-1 origin, and
        # of each link within the link's length of its start: an object whose bounding
        # ball is farther cannot touch it
        dx, dy, dz = cx - ox, cy - oy, cz - oz
        reach = _FINGER_REACH + bound
        if dx * dx + dy * dy + dz * dz > reach * reach:
            continue
        for j in (0, 1, 2):
            p1 = joints[j]
            dx, dy, dz = cx - p1[0], cy - p1[1], cz - p1[2]
            reach = _LINK_REACH[j] + bound
            if dx * dx + dy * dy + dz * dz > reach * reach:
                continue
            p2 = joints[j + 1]
            t = _segment_t(p1, p2, s)
            if t is not None:
                links[j].append([kind, _along(p1, p2, t)])
    if grasp and links[2]:
        return [joints, links, _tip_status(joints[3], links[2][0][1], shapes, limit)]
    return [joints, links, 0]


def _wrist_touching(wx: float, wy: float, wz: float, r: float, shapes) -> list:
    """``[[ShapeName, Index], ...]`` of the objects the wrist touches (9)."""
    touched = []
    for i, s in enumerate(shapes):
        if _wrist_touches(wx, wy, wz, r, s):
            touched.append([s.kind, i])
    return touched


def finger_state(finger, wrist, angles_deg, objects, *, grasp=False,
                 max_overlap=MAX_OVERLAP) -> list:
    """One finger's state for a cycle: ``[Joints, [L1, L2, L3], Tip]``.

    ``Joints`` are the (4, 3) joints of :func:`fingertip` as lists, each ``Li`` the
    list of ``[ShapeName, Point]`` contacts of link i (in the order of ``objects``;
    Listing 19's ``ContactPt``, as :func:`segment_contact` finds them) and ``Tip``
    the ``tipN`` value of :func:`tip_status` (0 unless ``grasp`` and link 3 touches).
    The simulation module calls it only for a finger whose wrist, angles,
    environment or stage changed since its last call.
    """
    f = _finger(finger)
    wx, wy, wz = _vector(wrist, "wrist")
    a = _vector(angles_deg, "angles_deg")
    limit = _scalar(max_overlap, "max_overlap", nonneg=True)
    return _finger_state(f, wx, wy, wz, a, _shapes(objects), bool(grasp), limit)


def wrist_touching(wrist, radius, objects) -> list:
    """The objects the wrist touches, ``[[ShapeName, Index], ...]`` (Equation 9)."""
    wx, wy, wz = _vector(wrist, "wrist")
    r = _scalar(radius, "radius", positive=True)
    return _wrist_touching(wx, wy, wz, r, _shapes(objects))


def hand_state(wrist, angles, objects, wrist_radius, *, grasp=False,
               max_overlap=MAX_OVERLAP) -> list:
    """Everything the simulation modules need for one cycle, in one call:
    ``[F1, F2, F3, WristContacts]``, each ``Fk`` as :func:`finger_state` gives it and
    ``WristContacts`` as :func:`wrist_touching`."""
    wx, wy, wz = _vector(wrist, "wrist")
    a = [_vector(row, f"angles[{k}]") for k, row in enumerate(_rows(angles, "angles", 3))]
    r = _scalar(wrist_radius, "wrist_radius", positive=True)
    limit = _scalar(max_overlap, "max_overlap", nonneg=True)
    shapes = _shapes(objects)
    fingers = [_finger_state(k + 1, wx, wy, wz, a[k], shapes, bool(grasp), limit)
               for k in range(3)]
    return fingers + [_wrist_touching(wx, wy, wz, r, shapes)]


class FingerContacts(NamedTuple):
    """Joints and per-link contacts of one finger (the data of Listing 19).

    Attributes
    ----------
    joints : numpy.ndarray, shape (4, 3)
        Link-1 origin, joint 2, joint 3, fingertip (as :func:`fingertip`).
    links : tuple of three lists
        For links 1, 2, 3 (segments J1-J2, J2-J3, J3-tip): a list of
        ``(object_index, point)`` pairs, ``point`` a (3,) array, one for every
        object the link touches, in the order of ``objects``.
    """

    joints: np.ndarray
    links: tuple


def finger_contacts(finger, wrist, angles_deg, objects) -> FingerContacts:
    """Joint coordinates and link contacts of one finger, with the objects' indices."""
    f = _finger(finger)
    joints = _joints(f, *_vector(wrist, "wrist"), *_vector(angles_deg, "angles_deg"))
    links = ([], [], [])
    for i, s in enumerate(_shapes(objects)):
        for k in range(3):
            t = _segment_t(joints[k], joints[k + 1], s)
            if t is not None:
                links[k].append((i, np.array(_along(joints[k], joints[k + 1], t))))
    return FingerContacts(np.array(joints), links)


def tip_status(tip, contact, objects, max_overlap, *, probe_radius=PROBE_RADIUS) -> int:
    """The ``tipN`` value of Listing 19 for a link-3 contact.

    Parameters
    ----------
    tip : array_like, shape (3,)
        The fingertip (the far end of link 3).
    contact : array_like, shape (3,)
        The link-3 contact point (the entry nearest joint 3).
    objects : sequence of object terms
        The environment.
    max_overlap : float
        ``MaxDOverlap``: how far the link may reach into the object before the
        fingertip contact counts as too deep.
    probe_radius : float, optional
        The hemispherical fingertip's radius.

    Returns
    -------
    int
        0 for a contact of the side of link 3 (the fingertip itself is clear of
        every object by more than ``probe_radius``), 1 for a fingertip contact,
        2 for a fingertip contact whose overlap (the distance from the contact
        to the tip) exceeds ``max_overlap``.
    """
    t = _vector(tip, "tip")
    c = _vector(contact, "contact")
    limit = _scalar(max_overlap, "max_overlap", nonneg=True)
    rf = _scalar(probe_radius, "probe_radius", positive=True)
    return _tip_status(t, c, _shapes(objects), limit, rf)


# ---------------------------------------------------------------------------
# EP1 (Section 4.1, Appendix III)
# ---------------------------------------------------------------------------


def _tangent_frame(n) -> tuple:
    """EP1's roll directions at the unit normal n: u = z x n / |z x n| (horizontal),
    or the global y axis when n is vertical; v = n x u."""
    u = (-n[1], n[0], 0.0)
    norm = _norm(u)
    u = (u[0] / norm, u[1] / norm, 0.0) if norm > 1e-9 else (0.0, 1.0, 0.0)
    return u, _cross(n, u)


def _normal_curvature(s: _Shape, direction) -> float:
    """Normal curvature of the object along a unit tangent (convex positive)."""
    if s.axis < 0:
        return 1.0 / s.radius
    d = direction[s.axis]
    return (1.0 - d * d) / s.radius


def _ep1_draws(seed: int) -> list:
    """EP1's four measurement errors (s_u, theta_u, s_v, theta_v), unit normal draws
    of a generator seeded by the probe's own seed."""
    return np.random.default_rng(seed).standard_normal(4).tolist()


def _ep1_curvatures(s: _Shape, n, seed: int, length: float, sig_s: float, sig_t: float,
                    rf: float) -> tuple:
    """(ku, kv) measured by rolling the fingertip of radius rf along u and v at the
    point of normal n: theta = s (k + 1/rf) (Appendix III), s and theta measured with
    Gaussian noise, k = theta_m / s_m - 1/rf."""
    u, v = _tangent_frame(n)
    ku, kv = _normal_curvature(s, u), _normal_curvature(s, v)
    e_su, e_tu, e_sv, e_tv = _ep1_draws(seed)
    s_u, s_v = length + sig_s * e_su, length + sig_s * e_sv
    if s_u <= 0.0 or s_v <= 0.0:
        raise ValueError(f"noise ({sig_s:g}, {sig_t:g}) is too large for rolls {length:g}: "
                         f"a measured arc length came out <= 0")
    theta_u = length * (ku + 1.0 / rf) + sig_t * e_tu
    theta_v = length * (kv + 1.0 / rf) + sig_t * e_tv
    return theta_u / s_u - 1.0 / rf, theta_v / s_v - 1.0 / rf


def ep1_probe(point, obj, seed, *, rolls=EP1_ROLL_LENGTH, noise=EP1_NOISE,
              probe_radius=PROBE_RADIUS, tol=SURFACE_TOL) -> tuple:
    """Simulated EP1: curvatures from two rolls of the fingertip (Section 4.1).

    The hard hemispherical fingertip of radius ``probe_radius`` rolls without
    slip in the cross-hair pattern of Figure 17: once along ``u``, the unit
    tangent perpendicular to the surface normal ``n`` and to the global z axis
    (``u = z x n / |z x n|``, or the global y axis when ``n`` is vertical), and
    once along ``v = n x u``.  Rolling through arc length ``s`` on a surface of
    normal curvature ``k`` turns the fingertip by ``theta = s (k + 1/rf)``
    (rolling contact, Appendix III).  The sensor measures ``s`` and ``theta``
    with constant Gaussian noise and EP1 returns ``k = theta_m / s_m - 1/rf``.

    Parameters
    ----------
    point : array_like, shape (3,)
        The contact point; it must lie on the object's surface within ``tol``.
    obj : sequence
        The object term touched (Section 3.2).
    seed : int
        Seed (>= 0) of ``numpy.random.default_rng``: the same seed gives the
        same readings.  Four normal draws are taken, (s_u, theta_u, s_v,
        theta_v), whatever ``noise`` is.
    rolls : float, optional
        Arc length rolled on the object in each direction (assumed default
        :data:`EP1_ROLL_LENGTH` = 0.5).
    noise : float or (float, float), optional
        Standard deviations (sigma_s, sigma_theta) of the measured arc length
        (length units) and rolling angle (radians); a scalar sets both (assumed
        default :data:`EP1_NOISE` = 0.001).  ``noise=0`` gives the exact
        curvatures up to rounding.
    probe_radius : float, optional
        Fingertip radius rf (1, Section 4.1.1).
    tol : float, optional
        Allowed distance of ``point`` from the surface.

    Returns
    -------
    (float, float)
        ``(ku, kv)``: estimated normal curvatures along u and v, convex
        positive (sphere 1/R; cylinder (1/R)(1 - (t . axis)^2); plane 0).

    Notes
    -----
    The absolute error of k is roughly constant (about
    sqrt(sigma_theta^2 + sigma_s^2)/s), so the relative error grows with the
    object's radius relative to the probe, as Charlebois found (Section 4.1.3,
    seed lines 2386-2390).  The roll is idealised: the normal curvature at the
    contact point holds along the whole roll, and the cylinder's rims are ignored
    (fidelity: assumed -- the thesis calls Charlebois's C routine, which is not
    available).
    """
    s = _shape(obj)
    p = _vector(point, "point")
    seed = _seed(seed)
    length = _scalar(rolls, "rolls", positive=True)
    sig_s, sig_t = _noise_pair(noise)
    rf = _scalar(probe_radius, "probe_radius", positive=True)
    tol = _scalar(tol, "tol", nonneg=True)
    gap = _distance(s, p)
    if abs(gap) > tol:
        raise ValueError(f"point {list(p)} is not on the surface of obj "
                         f"(distance {gap:.3g} > tol {tol:g})")
    return _ep1_curvatures(s, _normal(s, p), seed, length, sig_s, sig_t, rf)


def classify_curvature(ku, kv, *, r_max=R_MAX, ratio=SPHERE_RATIO) -> str:
    """Local shape class from two curvatures, Equations (10)-(15).

    With ru = 1/ku, rv = 1/kv (10) (k = 0 is an infinite radius), a direction
    is *flat* when ``|r| > r_max``.  Then, exhaustively and disjointly:

    ============================================  ===============  =========
    condition                                     class            thesis
    ============================================  ===============  =========
    both directions flat                          ``"flat"``       (12)
    exactly one direction flat                    ``"cylinder"``   (13)
    neither flat, opposite signs                  ``"hyperboloid"``  (15)
    neither flat, same sign, max/min <= ratio     ``"sphere"``     (11)
    neither flat, same sign, max/min > ratio      ``"paraboloid"`` (14)
    ============================================  ===============  =========

    (max/min is the larger radius magnitude over the smaller.)

    Notes
    -----
    fidelity: adapted -- (11)-(15) as printed overlap and leave gaps: (12)
    asks ru ~ rv beyond max, (13) "one >> the other" with the larger beyond
    max, (15) also "one much larger".  Here the "much larger" of (13) is the
    r_max threshold itself, any two radii beyond r_max are flat, and (15)'s "one
    much larger" is dropped.  A concave reading is classed by the same magnitude
    rules: the geometric type of the point does not depend on the normal's sign.
    """
    k1 = _scalar(ku, "ku")
    k2 = _scalar(kv, "kv")
    r_max = _scalar(r_max, "r_max", positive=True)
    ratio = _scalar(ratio, "ratio")
    if ratio < 1.0:
        raise ValueError(f"ratio must be >= 1, got {ratio!r}")
    flat1 = abs(k1) * r_max < 1.0  # |1/k| > r_max, with k = 0 an infinite radius
    flat2 = abs(k2) * r_max < 1.0
    if flat1 and flat2:
        return "flat"
    if flat1 or flat2:
        return "cylinder"
    if k1 * k2 < 0.0:
        return "hyperboloid"
    big, small = max(abs(k1), abs(k2)), min(abs(k1), abs(k2))  # curvatures: radii inverted
    return "sphere" if big <= ratio * small else "paraboloid"


def _touched(p, shapes) -> tuple:
    """(shape, |distance|) of the object whose surface is nearest ``p`` (the first of
    equals)."""
    if not shapes:
        raise ValueError("objects is empty: there is nothing to touch")
    best, best_distance = shapes[0], abs(_distance(shapes[0], p))
    for s in shapes[1:]:
        distance = abs(_distance(s, p))
        if distance < best_distance:
            best, best_distance = s, distance
    return best, best_distance


def _ep1_reading(p, shapes, seed: int, length: float, sig_s: float, sig_t: float,
                 tol: float) -> list:
    """``[Ku, Kv, Normal, U, V]`` at ``p`` (:func:`ep1_reading`)."""
    s, distance = _touched(p, shapes)
    if distance > tol:
        raise ValueError(f"point {list(p)} is {distance:.3g} from the nearest object's surface")
    n = _normal(s, p)
    ku, kv = _ep1_curvatures(s, n, seed, length, sig_s, sig_t, PROBE_RADIUS)
    u, v = _tangent_frame(n)
    return [ku, kv, list(n), list(u), list(v)]


def ep1_reading(point, objects, seed, *, rolls=EP1_ROLL_LENGTH, noise=EP1_NOISE,
                tol=10.0) -> list:
    """A simulated EP1 at a contact point of the environment (Listing 21's ``do_ep1``).

    The object touched is the one whose surface is nearest ``point``.  A contact
    point may lie inside the object (a link that starts inside it touches at its
    start, and overlap stands for force), so the roll is made at the surface point
    radially nearest ``point``, which must lie within ``tol`` of it.  Besides the
    curvatures of :func:`ep1_probe`, the reading holds the surface normal
    (assumption (i) of Section 4.1.1: it can be derived) and the two rolling
    directions.

    Returns
    -------
    list
        ``[Ku, Kv, Normal, U, V]``, the three vectors as lists.
    """
    p = _vector(point, "point")
    seed = _seed(seed)
    length = _scalar(rolls, "rolls", positive=True)
    sig_s, sig_t = _noise_pair(noise)
    tol = _scalar(tol, "tol", nonneg=True)
    return _ep1_reading(p, _shapes(objects), seed, length, sig_s, sig_t, tol)


def _next_contact(p, shapes, d, step: float, depth: float = SLIDE_DEPTH) -> Optional[list]:
    """The point ``step`` along ``d`` from ``p``, projected radially onto the touched
    object ``depth`` inside its surface; None when it leaves the object's front face
    or a cylinder's ends (:func:`next_contact`)."""
    s = shapes[0] if len(shapes) == 1 else _touched(p, shapes)[0]
    target = (p[0] + step * d[0], p[1] + step * d[1], p[2] + step * d[2])
    r = _radial(s, target)
    norm = _norm(r)
    if norm == 0.0:
        return None
    n = (r[0] / norm, r[1] / norm, r[2] / norm)
    if n[0] >= -1e-9:  # the hand approaches along +x: only the front face is reachable
        return None
    reach = s.radius - depth
    new = [s.cx + n[0] * reach, s.cy + n[1] * reach, s.cz + n[2] * reach]
    if s.axis >= 0:
        new[s.axis] = target[s.axis]
        if not s.lo <= target[s.axis] <= s.hi:
            return None
    return new


def next_contact(point, objects, direction, step, *, depth=SLIDE_DEPTH) -> Optional[list]:
    """The next EP1 contact: slide ``step`` from ``point`` along ``direction`` on the surface.

    The probing fingertip slides over the object it touches (Listing 9, Figure
    8): the new point is ``point + step * direction`` projected radially back
    onto that object's surface, ``depth`` inside it so that the finger's link 3
    registers the contact.  ``None`` when the move leaves the object (past a
    cylinder's end, or a sphere's silhouette as seen from the hand, i.e. the
    new normal no longer faces -x).

    Returns
    -------
    list or None
        The new point ``[X, Y, Z]``.
    """
    p = _vector(point, "point")
    d = _vector(direction, "direction")
    step = _scalar(step, "step", positive=True)
    depth = _scalar(depth, "depth", nonneg=True)
    return _next_contact(p, _shapes(objects), d, step, depth)


def _line_crossing(s: _Shape, y: float, z: float) -> Optional[tuple]:
    """(x_in, x_out): where the line through (y, z) along +x enters and leaves the
    solid ``s``, or None (a miss; a cylinder along x: the line never crosses its
    lateral surface)."""
    if s.axis == 0:
        return None
    if s.axis < 0:
        q = s.radius * s.radius - (y - s.cy) ** 2 - (z - s.cz) ** 2
    elif s.axis == 1:
        q = s.radius * s.radius - (z - s.cz) ** 2 if s.lo <= y <= s.hi else -1.0
    else:
        q = s.radius * s.radius - (y - s.cy) ** 2 if s.lo <= z <= s.hi else -1.0
    if q < 0.0:
        return None
    half = _sqrt(q)
    return s.cx - half, s.cx + half


def _next_contact_first(p, shapes, d, step: float, depth: float = SLIDE_DEPTH) -> Optional[list]:
    """The slid point on the first surface met along +x over every object that is not
    wholly behind the fingertip, ``depth`` inside it; with one object
    :func:`_next_contact` (:func:`next_contact_first`)."""
    if len(shapes) == 1:
        return _next_contact(p, shapes, d, step, depth)
    y, z = p[1] + step * d[1], p[2] + step * d[2]
    fronts = []
    for s in shapes:
        crossing = _line_crossing(s, y, z)
        if crossing is not None and crossing[1] >= p[0]:
            fronts.append(crossing[0])
    return [min(fronts) + depth, y, z] if fronts else None


def next_contact_first(point, objects, direction, step, *, depth=SLIDE_DEPTH) -> Optional[list]:
    """The next EP1 contact where the slide meets the first surface along its way.

    The named setting ``ep1_slide`` = ``first_surface`` (docs/fidelity.md, M3): in a
    scene of several objects the fingertip slid ``step`` along ``direction`` from
    ``point`` touches the first surface met coming from the hand (along +x) at the
    slid point's ``y`` and ``z``, over every object that is not wholly behind the
    fingertip (its far side along the line short of ``point``'s x: an object behind
    the hand is never met): the point is ``depth`` inside that surface along +x.
    :func:`next_contact` projects the slid point radially onto the
    touched object only, so a probe on a small object creeps towards its silhouette and
    never reaches an object behind it.  With one object it is :func:`next_contact`.

    Returns
    -------
    list or None
        The new point ``[X, Y, Z]``; ``None`` when the line misses every object (or,
        with one object, when the slide leaves its front face).
    """
    p = _vector(point, "point")
    d = _vector(direction, "direction")
    step = _scalar(step, "step", positive=True)
    depth = _scalar(depth, "depth", nonneg=True)
    return _next_contact_first(p, _shapes(objects), d, step, depth)


# ---------------------------------------------------------------------------
# Grasp quality (Section 4.4)
# ---------------------------------------------------------------------------


def _triangle(pts) -> tuple:
    """``(problem, angles, g)`` of the triangle of three points.

    ``problem`` says why the points make no triangle, or is None: two coincide when
    an edge is at most 1e-12 of the points' scale (max(1, |coordinate|)); they are
    collinear when twice the area, |g| with g = (p1 - p0) x (p2 - p0), is at most
    1e-9 of the product of the two edges at p0.  Otherwise ``angles`` are the
    interior angles at p0, p1, p2 in degrees, each atan2(|u x v|, u . v) of the two
    edges u, v leaving the vertex (|u x v| is the same doubled area at every vertex).
    """
    (x0, y0, z0), (x1, y1, z1), (x2, y2, z2) = pts
    ax, ay, az = x1 - x0, y1 - y0, z1 - z0      # the edges: a = p1 - p0,
    bx, by, bz = x2 - x1, y2 - y1, z2 - z1      # b = p2 - p1,
    cx, cy, cz = x0 - x2, y0 - y2, z0 - z2      # c = p0 - p2
    la = _sqrt(ax * ax + ay * ay + az * az)
    lb = _sqrt(bx * bx + by * by + bz * bz)
    lc = _sqrt(cx * cx + cy * cy + cz * cz)
    scale = max(1.0, abs(x0), abs(y0), abs(z0), abs(x1), abs(y1), abs(z1),
                abs(x2), abs(y2), abs(z2))
    if not min(la, lb, lc) > _COINCIDE * scale:
        return "two of the points coincide", None, None
    g = (cy * az - cz * ay, cz * ax - cx * az, cx * ay - cy * ax)   # c x a = (p1 - p0) x (p2 - p0)
    area2 = _sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2])
    if not area2 > _COLLINEAR * la * lc:
        return "the points lie on one straight line", None, None
    angles = [_atan2(area2, -(ax * cx + ay * cy + az * cz)) * _DEGREES,   # at p0: a, -c
              _atan2(area2, -(bx * ax + by * ay + bz * az)) * _DEGREES,   # at p1: b, -a
              _atan2(area2, -(cx * bx + cy * by + cz * bz)) * _DEGREES]   # at p2: c, -b
    return None, angles, g


_atan2 = math.atan2
_DEGREES = 180.0 / math.pi   # math.degrees(x) is x * (180 / pi)


def _grasp_triangle(p1, p2, p3) -> list:
    problem, angles, _ = _triangle((p1, p2, p3))
    if problem is not None:
        raise ValueError(f"p1, p2, p3 make no grasp triangle: {problem}")
    return angles


def grasp_triangle(p1, p2, p3) -> np.ndarray:
    """Interior angles of the grasp triangle of three contacts (Section 4.4).

    Returns the angles in degrees at ``p1``, ``p2`` and ``p3`` (they sum to 180).
    Raises ``ValueError`` if two points coincide or the three are collinear (no
    grasp plane; condition (i) of active closure, Section 4.4).
    """
    return np.array(_grasp_triangle(_vector(p1, "p1"), _vector(p2, "p2"), _vector(p3, "p3")))


class ActiveClosure(NamedTuple):
    """Result of :func:`active_closure`.

    Attributes
    ----------
    angles : numpy.ndarray, shape (3,)
        Grasp-triangle angles (degrees) at contacts 1, 2, 3; NaN if collinear.
    angles_ok : bool
        Equation (19): every angle <= 90 degrees.
    plane_offset : float
        d of (20): distance between the grasp plane and the centre of the
        circular grasp profile (NaN if collinear).
    plane_offset_max : float
        r sin(atan mu), the bound of (22).
    offset_ok : bool
        Equation (22): d < r sin(atan mu).
    non_collinear : bool
        Condition (i): three contacts, not on one line.
    closure : bool
        The verdict: non_collinear and angles_ok and offset_ok.
    """

    angles: np.ndarray
    angles_ok: bool
    plane_offset: float
    plane_offset_max: float
    offset_ok: bool
    non_collinear: bool
    closure: bool


def _active_closure(pts, c, r: float, mu: float, axis: int) -> ActiveClosure:
    """:func:`active_closure` on plain floats (``axis`` -1 for a sphere; ``angles`` a
    list)."""
    limit = r * math.sin(math.atan(mu))
    problem, angles, g = _triangle(pts)
    if problem is not None:
        return ActiveClosure([math.nan] * 3, False, math.nan, limit, False, False, False)
    angles_ok = all(a <= 90.0 + 1e-9 for a in angles)
    norm = _norm(g)
    g = (g[0] / norm, g[1] / norm, g[2] / norm)
    if axis < 0:
        # the sphere: the distance from the grasp plane to the centre
        d = abs(_dot(g, _sub(c, pts[0])))
    else:
        # the cylinder: r max_i |g . n_i|, n_i the radial normal at contact i
        radials = [_off_axis(*_sub(p, c), axis) for p in pts]
        norms = [_norm(v) for v in radials]
        if min(norms) <= 1e-12 * r:
            raise ValueError("contacts: a contact lies on the cylinder's axis: no normal")
        d = r * max(abs(_dot(v, g)) / n for v, n in zip(radials, norms))
    offset_ok = d < limit
    return ActiveClosure(angles, angles_ok, d, limit, offset_ok, True, angles_ok and offset_ok)


def active_closure(contacts, center, radius, mu, *, axis=None) -> ActiveClosure:
    """Geometric active-closure test of a three-finger tip grasp (Section 4.4).

    Parameters
    ----------
    contacts : array_like, shape (3, 3)
        The three fingertip contacts (rows: fingers 1, 2, 3).
    center : array_like, shape (3,)
        The object's centre (sphere) or a point of its axis (cylinder).
    radius : float
        r, the object's radius: the radius of the circle of Figure 23.
    mu : float
        Coefficient of friction, >= 0; theta_max = atan(mu) (18).
    axis : {None, "x", "y", "z"}, optional
        None for a sphere; the axis of a cylinder.

    Notes
    -----
    Reading of Section 4.4 (seed lines 2505-2645; fidelity: adapted where
    Figure 23 is lost).  The grasp plane passes through the three contacts;
    internal forces lie in it, and at a contact they make the angle alpha with
    the object's normal, where ``d = r sin(alpha)`` (20).  They stay inside
    the friction cone when alpha < theta_max = atan(mu) (21), i.e.
    ``d < r sin(atan mu)`` (22) (strict, as printed; so mu = 0 never passes).

    * Sphere: d is the perpendicular distance from the grasp plane to the
      sphere's centre (the centre of the great circle that is the grasp
      profile when d = 0), r the sphere's radius.
    * Cylinder: the grasp profile is the circular cross-section; at contact i
      the angle between the radial normal n_i and the plane is
      ``asin|g . n_i|`` (g the plane's unit normal), and ``d = r max_i |g .
      n_i|``.  For a grasp plane parallel to the axis this is the distance
      from the plane to the axis; for one perpendicular to it, 0.

    Condition (ii) is then the conjunction of (19) (every grasp-triangle angle
    <= 90 degrees, the frictionless optimum) and (22).
    """
    pts = tuple(_vector(row, "contacts") for row in _rows(contacts, "contacts", 3))
    c = _vector(center, "center")
    r = _scalar(radius, "radius", positive=True)
    mu = _scalar(mu, "mu", nonneg=True)
    if axis is not None and (not isinstance(axis, str) or axis not in ("x", "y", "z")):
        raise ValueError(f"axis must be None, \"x\", \"y\" or \"z\", got {axis!r}")
    closure = _active_closure(pts, c, r, mu, -1 if axis is None else _AXES.index(axis))
    return closure._replace(angles=np.array(closure.angles))
