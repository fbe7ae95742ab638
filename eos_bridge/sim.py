"""Numeric core of the EOS rebuild: kinematics, contact, EP1 and grasp quality.

This module holds the geometry and physics that the thesis (A. Ordean, 1997,
*Enhanced Opportunistic System for Grasping*) computes for its simulated
three-fingered hand, as pure functions: numpy in, numpy out, no hidden state and
no mutable module state (the per-cycle path memoises the parsed environment, a
pure function of its argument).  The Prolog side (``prolog/``) owns control; it reaches
these functions through ``eos_bridge/foreign.py``.

Contents, by thesis section (line numbers refer to the seed
``seeds/000_d9b90850dc172b64.txt``):

* :func:`fingertip`, :func:`inverse_kinematics` -- Appendix I, Equations (I-1)
  to (I-25) (lines 4615-4872), with the hand of Listings 16-17 (lines 1798-1822).
* :func:`segment_contact`, :func:`wrist_contact`, :func:`object_bounds`,
  :func:`surface_distance`, :func:`surface_normal`, :func:`finger_contacts` --
  objects of Section 3.2 and contact detection of Section 3.3, Equations (5)-(9)
  (lines 2005-2183).
* :func:`ep1_probe`, :func:`classify_curvature` -- EP1 shape description of
  Section 4.1, Equations (10)-(15) (lines 2222-2400), and Appendix III
  (lines 4924-4956).
* :func:`grasp_triangle`, :func:`active_closure` -- grasp quality of Section 4.4,
  Equations (17)-(22) (lines 2505-2645).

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
"""

from __future__ import annotations

import math
import struct
import threading
from functools import lru_cache
from types import MappingProxyType
from typing import NamedTuple, Optional, Sequence

import numpy as np

from .seeding import seeded_normals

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

_ANGLE_TOL_DEG = 1e-7  # slack on the joint-range boundaries of the IK
_LENGTH_TOL = 1e-9  # slack on workspace sign and reach constraints
_AXES = "xyz"


# ---------------------------------------------------------------------------
# Validation helpers
# ---------------------------------------------------------------------------


def _array(value, name: str, shape: tuple) -> np.ndarray:
    """Return ``value`` as a finite float array of ``shape`` or raise naming it."""
    try:
        arr = np.array(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be numeric, got {value!r}") from exc
    if arr.shape != shape:
        raise ValueError(f"{name} must have shape {shape}, got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return arr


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


def _finger(finger) -> int:
    """Return ``finger`` as 1, 2 or 3, or raise naming it."""
    if isinstance(finger, (bool, np.bool_)) or not isinstance(finger, (int, np.integer)):
        raise ValueError(f"finger must be the integer 1, 2 or 3, got {finger!r}")
    if int(finger) not in FINGER_ORIGINS:
        raise ValueError(f"finger must be 1, 2 or 3, got {finger!r}")
    return int(finger)


class _Shape(NamedTuple):
    """An object term, parsed: ``axis`` is -1 for a sphere, else 0, 1 or 2."""

    kind: str
    centre: np.ndarray  # (3,); for a cylinder the axis slot holds 0
    radius: float
    axis: int
    lo: float  # cylinder Min along its axis (sphere: unused)
    hi: float  # cylinder Max along its axis (sphere: unused)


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
        params = np.array(obj[1], dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name}: parameters must be numeric, got {obj[1]!r}") from exc
    if params.ndim != 1 or not np.all(np.isfinite(params)):
        raise ValueError(f"{name}: parameters must be a flat list of finite numbers")
    if kind == "sphere":
        if len(obj) != 2 or params.shape != (4,):
            raise ValueError(f"{name}: a sphere is [\"sphere\", [Xc, Yc, Zc, R]], got {obj!r}")
        if not params[3] > 0:
            raise ValueError(f"{name}: sphere radius must be > 0, got {params[3]}")
        return _Shape("sphere", params[:3], float(params[3]), -1, -math.inf, math.inf)
    if params.shape != (6,):
        raise ValueError(f"{name}: a cylinder is [\"cyl\", [Xc, Yc, Zc, R, Min, Max]] with "
                         f"a zero marking the axis, got {obj!r}")
    radius, lo, hi = (float(v) for v in params[3:])
    if not radius > 0:
        raise ValueError(f"{name}: cylinder radius must be > 0, got {radius}")
    if not lo < hi:
        raise ValueError(f"{name}: cylinder needs Min < Max, got Min={lo}, Max={hi}")
    axis = _cylinder_axis(obj, params, name)
    centre = params[:3].copy()
    centre[axis] = 0.0
    return _Shape("cyl", centre, radius, axis, lo, hi)


def _cylinder_axis(obj, params: np.ndarray, name: str) -> int:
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
            f"{name}: cylinder axis is ambiguous: the term {params[:3].tolist()} has "
            f"{len(zeros)} zero markers in the (X, Y, Z) slots; exactly one marks the "
            f"axis (Section 3.2); add an axis tag: [\"cyl\", params, \"x\"|\"y\"|\"z\"]")
    return zeros[0]


# ---------------------------------------------------------------------------
# Scalar kernels: the arithmetic of small vectors, written once
# ---------------------------------------------------------------------------
#
# Every formula below works on plain floats (3-vectors as tuples), the per-cycle
# path and the public functions alike: numpy's per-call overhead on arrays of 3 is
# what made a rare call cost a millisecond.  Where the numpy code this replaced
# rounded in a particular order (its BLAS dot and matrix-vector products use fused
# multiply-adds, einsum pairs the first and last terms), the kernel rounds in the
# same order, so that the results -- and every episode -- are the same to the bit
# (tests/test_trace_hash.py).


def _fma_exact(x: float, y: float, z: float) -> float:
    """x * y + z rounded once (a fused multiply-add), exactly, by integer arithmetic."""
    nx, dx = x.as_integer_ratio()
    ny, dy = y.as_integer_ratio()
    nz, dz = z.as_integer_ratio()
    return (nx * ny * dz + nz * dx * dy) / (dx * dy * dz)


_SPLIT = 134217729.0  # 2**27 + 1: Veltkamp's split of a double into two halves
_fsum = math.fsum


def _fma(x: float, y: float, z: float) -> float:
    """:func:`_fma_exact`, the same double, faster where it is safe.

    Veltkamp's split writes x = xh + xl and y = yh + yl exactly with halves of at
    most 26 bits, so the four partial products are exact (within the range tested:
    no overflow, no underflow) and ``math.fsum`` rounds their exact sum with z once,
    as the integer arithmetic does (a zero result is +0.0 there, so here too).
    """
    if 1e-60 < abs(x) < 1e60 and 1e-60 < abs(y) < 1e60 and z - z == 0.0:
        c = _SPLIT * x
        xh = c - (c - x)
        xl = x - xh
        c = _SPLIT * y
        yh = c - (c - y)
        yl = y - yh
        r = _fsum((z, xh * yh, xh * yl, xl * yh, xl * yl))
        return r if r else 0.0
    if (x == 0.0 or y == 0.0) and x - x == 0.0 and y - y == 0.0 and z - z == 0.0:
        return z + 0.0  # exactly z; a zero is +0.0
    return _fma_exact(x, y, z)


def _norm_exact(v) -> float:
    """|v| as ``numpy.linalg.norm`` of a (3,) vector rounds it (its BLAS dot)."""
    a, b, c = v
    if a == 0.0 and b == 0.0 and c == 0.0:
        return 0.0
    return math.sqrt(_fma_exact(c, c, _fma_exact(b, b, a * a)))


def _norm(v) -> float:
    """:func:`_norm_exact`, the same double: its two fused multiply-adds as :func:`_fma`
    does them, a square's split needing one half only.

    A square whose low half is zero (the number has at most 26 significant bits, as
    small integers and halves do) is exact as a plain product, and so is the plain
    sum onto a zero: either way ``s + b * b`` is rounded once, as the fused
    multiply-add rounds it, and ``math.fsum`` is not needed.  The split is made
    where the rounded square lies in (1e-120, 1e120), so where |b| lies in (1e-60,
    1e60) up to a rounding: there it is exact (:func:`_fma`); elsewhere
    :func:`_fma` decides.
    """
    a, b, c = v
    s = a * a
    if s - s != 0.0:  # |a| beyond the doubles' squares: the exact path says so
        return _norm_exact(v)
    if b:
        q = b * b
        if not 1e-120 < q < 1e120:   # |b| beyond (1e-60, 1e60), give or take a rounding
            s = _fma(b, b, s)
        elif s:
            t = _SPLIT * b
            h = t - (t - b)
            lo = b - h
            s = _fsum((s, h * h, 2.0 * h * lo, lo * lo)) if lo else s + q
        else:   # fma(b, b, +0.0) is the rounded square
            s = q
    if c:
        q = c * c
        if not 1e-120 < q < 1e120:
            s = _fma(c, c, s)
        elif s:
            t = _SPLIT * c
            h = t - (t - c)
            lo = c - h
            s = _fsum((s, h * h, 2.0 * h * lo, lo * lo)) if lo else s + q
        else:   # fma(c, c, +0.0) is the rounded square
            s = q
    return _sqrt(s) if s else 0.0


def _norm_rows(v) -> float:
    """|v| as ``numpy.linalg.norm(..., axis=-1)`` rounds a row (a plain sum)."""
    a, b, c = v
    return math.sqrt((a * a + b * b) + c * c)


def _dot(u, v) -> float:
    """u . v as numpy's BLAS dot of two (3,) vectors rounds it."""
    return _fma(u[2], v[2], _fma(u[1], v[1], u[0] * v[0]))


def _unit_dot(x0: float, x1: float, x2: float, y0: float, y1: float, y2: float) -> float:
    """fma(x2, y2, fma(x1, y1, x0 * y0)) (:func:`_dot` of (x0, x1, x2) and (y0, y1,
    y2)) for a unit vector x (|xi| <= 2), the same double, each fused multiply-add
    as :func:`_fma` makes it, written out (twice, the same lines).

    Where |y| < 1e100 (checked once, on the plain sum of squares; the running sum
    z then stays finite, below 1e101) and a term has 1e-100 < |xi yi| (checked on
    its plain square), |xi| > 5e-201 and |yi| > 5e-101 are normal numbers below
    1e100: Veltkamp's split of each is exact and overflows nowhere, the partial
    products are exact (their lowest bits lie far above the subnormals) and
    ``math.fsum`` rounds their exact sum with z once, a zero as +0.0, as
    :func:`_fma_exact` does.  When yi has at most 26 significant bits (its low
    half is zero) the two products of xi's halves by yi are exact already.  A zero
    factor gives z + 0.0 (z, a zero as +0.0); any other term (a tiny one) goes to
    :func:`_fma`, and so does every term when |y| is not below 1e100.
    """
    z = x0 * y0
    if not y0 * y0 + y1 * y1 + y2 * y2 < 1e200:
        return _fma(x2, y2, _fma(x1, y1, z))
    t = x1 * y1
    if 1e-200 < t * t:
        c = _SPLIT * x1
        h = c - (c - x1)
        lo = x1 - h
        c = _SPLIT * y1
        yh = c - (c - y1)
        yl = y1 - yh
        if yl:
            z = _fsum((z, h * yh, h * yl, lo * yh, lo * yl)) or 0.0
        else:
            z = _fsum((z, h * y1, lo * y1)) or 0.0
    elif x1 == 0.0 or y1 == 0.0:
        z = z + 0.0
    else:
        z = _fma(x1, y1, z)
    t = x2 * y2
    if 1e-200 < t * t:
        c = _SPLIT * x2
        h = c - (c - x2)
        lo = x2 - h
        c = _SPLIT * y2
        yh = c - (c - y2)
        yl = y2 - yh
        if yl:
            return _fsum((z, h * yh, h * yl, lo * yh, lo * yl)) or 0.0
        return _fsum((z, h * y2, lo * y2)) or 0.0
    if x2 == 0.0 or y2 == 0.0:
        return z + 0.0
    return _fma(x2, y2, z)


def _dot_rows(u, v) -> float:
    """u . v as ``einsum("ij,ij->i")`` rounds a row."""
    return (u[0] * v[0] + u[2] * v[2]) + u[1] * v[1]


def _dot_gemv(u, v) -> float:
    """One entry of a (3, 3) @ (3,) product as numpy's BLAS rounds it."""
    return _fma(u[2], v[2], _fma(u[0], v[0], u[1] * v[1]))


def _sub(u, v) -> tuple:
    return (u[0] - v[0], u[1] - v[1], u[2] - v[2])


def _cross(u, v) -> tuple:
    return (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])


def _scale(u, k: float) -> tuple:
    return (u[0] / k, u[1] / k, u[2] / k)


def _radial3(axis: int, v) -> tuple:
    """``v`` with the cylinder-axis component zeroed (``axis`` < 0: a sphere, as is)."""
    if axis < 0:
        return tuple(v)
    out = list(v)
    out[axis] = 0.0
    return tuple(out)


def _vector(value, name: str) -> tuple:
    """``value`` as 3 finite floats or a ``ValueError`` naming it (the public check)."""
    try:
        out = tuple(float(v) for v in value)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be numeric, got {value!r}") from exc
    if len(out) != 3:
        raise ValueError(f"{name} must have shape (3,), got ({len(out)},)")
    if not all(math.isfinite(v) for v in out):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return out


# ---------------------------------------------------------------------------
# Kinematics (Appendix I)
# ---------------------------------------------------------------------------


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
        Joint angles ``[theta1, theta2, theta3]`` in degrees.  Link 1 turns in
        the x-y plane by theta1; links 2 and 3 move in the vertical plane
        through it.  Any finite angles are accepted: the elbow branch (fingers
        1, 2 up, theta2, theta3 in [180, 360]; finger 3 down, in [0, 180]) is a
        constraint of the inverse kinematics, not of this formula.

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
    w = _vector(wrist, "wrist")
    a = _vector(angles_deg, "angles_deg")
    return np.array(_fk_scalar(f, *w, *a))


def _wrap_to_branch(deg: float, elbow_up: bool) -> float:
    """Reduce an angle to [0, 360), then pick 0 or 360 at the seam by branch."""
    w = deg % 360.0
    if elbow_up and w < _ANGLE_TOL_DEG:
        return 360.0
    if not elbow_up and w > 360.0 - _ANGLE_TOL_DEG:
        return 0.0
    return w


def _workspace_violation(f: int, p: np.ndarray) -> Optional[str]:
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
    p = _array(target, "target", (3,))
    problem = _workspace_violation(f, p)
    if problem is not None:
        raise ValueError(f"target {p.tolist()} is outside the workspace of finger {f}: {problem}")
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
            f"target {p.tolist()} is outside the workspace of finger {f}: theta2 in "
            f"[{lo:g}, {hi:g}] {eq} is violated: the elbow-{'up' if up else 'down'} "
            f"branch needs theta2 = {signed:.6g} (mod 360)")
    lo1, hi1 = THETA1_RANGE[f]
    d1 = min(hi1, max(lo1, d1))  # only rounding can leave the range here
    return np.array([d1, d2, d3])


# ---------------------------------------------------------------------------
# Objects and contact (Sections 3.2, 3.3)
# ---------------------------------------------------------------------------


def object_bounds(obj) -> np.ndarray:
    """Axis-aligned bounding box of an object term (Section 3.3.2).

    Parameters
    ----------
    obj : sequence
        A Section 3.2 object term (see the module docstring).

    Returns
    -------
    numpy.ndarray, shape (2, 3)
        ``[[MinX, MinY, MinZ], [MaxX, MaxY, MaxZ]]``.
    """
    s = _parse_object(obj)
    lo = s.centre - s.radius
    hi = s.centre + s.radius
    if s.axis >= 0:
        lo[s.axis], hi[s.axis] = s.lo, s.hi
    return np.stack([lo, hi])


def surface_distance(point, obj) -> float:
    """Signed distance from a point to an object's modelled surface.

    Parameters
    ----------
    point : array_like, shape (3,)
    obj : sequence
        A Section 3.2 object term.

    Returns
    -------
    float
        Negative inside the solid.  For a sphere ``|p - c| - R`` (7).  For a
        cylinder, the distance to its lateral surface with ``Min <= axis <=
        Max`` (8), the only surface the thesis models: ``rho - R`` within the
        axial range, ``sqrt((rho - R)^2 + excess^2)`` beyond it.
    """
    s = _plain_object(obj)
    return _surface_distance_plain(s, _vector(point, "point"))


def surface_normal(point, obj) -> np.ndarray:
    """Outward unit normal of an object at (or nearest to) a point.

    Parameters
    ----------
    point : array_like, shape (3,)
    obj : sequence
        A Section 3.2 object term.

    Returns
    -------
    numpy.ndarray, shape (3,)
        Sphere: ``(p - c) / |p - c|``.  Cylinder: the radial direction from the
        axis.

    Raises
    ------
    ValueError
        If ``point`` is the sphere's centre or on the cylinder's axis.
    """
    s = _plain_object(obj)
    p = _vector(point, "point")
    return np.array(_surface_normal_plain(s, p))


def _surface_normal_plain(s, p) -> tuple:
    r = _radial3(s.axis, (p[0] - s.cx, p[1] - s.cy, p[2] - s.cz))
    norm = _norm(r)
    if norm <= 1e-12 * max(1.0, s.radius):
        raise ValueError(f"point {list(p)} is at the centre/axis of obj: no normal")
    return _scale(r, norm)


def segment_contact(p1, p2, obj) -> Optional[np.ndarray]:
    """Contact point of a link segment with an object (Section 3.3.1).

    Parameters
    ----------
    p1 : array_like, shape (3,)
        Start of the segment: the preceding joint of the link.
    p2 : array_like, shape (3,)
        End of the segment (the next joint or the fingertip).
    obj : sequence
        A Section 3.2 object term: ``["sphere", [Xc, Yc, Zc, R]]`` or
        ``["cyl", [...six numbers...]]`` with one zero marking the axis (or an
        explicit axis tag, see the module docstring).

    Returns
    -------
    numpy.ndarray, shape (3,), or None
        Of the (up to two) points where the segment meets the surface, the one
        nearest ``p1`` ("the one which is nearest to the preceding joint",
        seed line 2150); None if the segment misses the object.

    Notes
    -----
    * A segment starting inside (or on) the solid returns ``p1`` itself: the
      overlap stands for the force the link applies (seed lines 2144-2150),
      and its deepest end is the preceding joint.  The thesis does not say what
      happens in this case (fidelity: assumed).
    * Cylinders: only the lateral surface with ``Min <= axis <= Max`` is tested,
      as in Equations (8); the flat end caps are not modelled, so a segment
      entering through a cap alone gives None (fidelity: faithful).
    * Zero-length segments and segments parallel to a cylinder's axis (the
      special cases of (6)) are handled: they touch only if ``p1`` is inside
      or on the solid, or (parallel to the axis) if the segment lies in the
      lateral surface, where the contact is its entry into ``[Min, Max]``.
    """
    s = _plain_object(obj)
    a = _vector(p1, "p1")
    b = _vector(p2, "p2")
    t = _segment_t_scalar(a, b, s)
    if t is None:
        return None
    return np.array([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])])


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
    """Joint coordinates and link contacts of one finger in one call.

    Parameters
    ----------
    finger : int
        1, 2 or 3.
    wrist : array_like, shape (3,)
        Wrist centre, global frame.
    angles_deg : array_like, shape (3,)
        Joint angles in degrees.
    objects : sequence of object terms
        The environment ``env`` (Section 3.2), possibly empty.

    Returns
    -------
    FingerContacts
        ``joints`` (4, 3) and ``links``, the contacts of each link with each
        object, found as by :func:`segment_contact`.
    """
    f = _finger(finger)
    w = _vector(wrist, "wrist")
    a = _vector(angles_deg, "angles_deg")
    joints = _fk_scalar(f, *w, *a)
    links = ([], [], [])
    for i, s in enumerate(_plain_env(objects)):
        for k in range(3):
            p1, p2 = joints[k], joints[k + 1]
            t = _segment_t_scalar(p1, p2, s)
            if t is not None:
                links[k].append((i, np.array([p1[0] + t * (p2[0] - p1[0]),
                                              p1[1] + t * (p2[1] - p1[1]),
                                              p1[2] + t * (p2[2] - p1[2])])))
    return FingerContacts(np.array(joints), links)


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

    Returns
    -------
    bool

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
        return _wrist_touches(wx, wy, wz, r, _plain_object(obj))
    (minx, miny, minz), (maxx, maxy, maxz) = object_bounds(obj)
    in_x = minx <= wx <= maxx

    def hits(lo, hi, c):
        wlo, whi = c - r, c + r
        if literal:
            return (wlo <= lo <= whi) or (wlo <= hi <= whi)
        return lo <= whi and hi >= wlo

    return bool(in_x and hits(miny, maxy, wy) and hits(minz, maxz, wz))


# ---------------------------------------------------------------------------
# EP1 (Section 4.1, Appendix III)
# ---------------------------------------------------------------------------


def _normal_curvature(s, direction) -> float:
    """Normal curvature of the object along a unit tangent (convex positive)."""
    if s.axis < 0:
        return 1.0 / s.radius
    d = direction[s.axis]
    return (1.0 - d * d) / s.radius


def _tangent_frame(normal) -> tuple:
    """EP1 roll directions: u = z x n (horizontal), or y if n is vertical; v = n x u.

    As tuples; :func:`_tangent_lists` makes them.
    """
    u, v = _tangent_lists(normal[0], normal[1], normal[2])
    return tuple(u), tuple(v)


def _tangent_lists(n0: float, n1: float, n2: float) -> tuple:
    """:func:`_tangent_frame` of (n0, n1, n2) as two lists.

    The cross products are :func:`_cross`'s, written out (``1.0 * x`` is ``x``;
    ``0.0 * n2``, whose sign is that of n2, is taken once), and so is
    :func:`_norm` of u, whose last component (a zero) it skips.
    """
    z = 0.0 * n2
    u0, u1, u2 = z - n1, n0 - z, 0.0 * n1 - 0.0 * n0
    s = u0 * u0     # _norm((u0, u1, u2)), written out: u2 is a zero
    if s - s != 0.0:
        norm = _norm_exact((u0, u1, u2))
    else:
        if u1:
            q = u1 * u1
            if not 1e-120 < q < 1e120:
                s = _fma(u1, u1, s)
            elif s:
                t = _SPLIT * u1
                h = t - (t - u1)
                lo = u1 - h
                s = _fsum((s, h * h, 2.0 * h * lo, lo * lo)) if lo else s + q
            else:
                s = q
        norm = _sqrt(s) if s else 0.0
    if norm > 1e-9:
        u0, u1, u2 = u0 / norm, u1 / norm, u2 / norm
    else:
        u0, u1, u2 = 0.0, 1.0, 0.0
    return [u0, u1, u2], [n1 * u2 - n2 * u1, n2 * u0 - n0 * u2, n0 * u1 - n1 * u0]


def _noise_pair(noise) -> tuple:
    """(sigma_s, sigma_theta) from a scalar or a pair, each finite and >= 0."""
    if type(noise) is float and math.isfinite(noise) and noise >= 0:  # the per-call case
        return noise, noise
    message = f"noise must be a number >= 0 or a pair (sigma_s, sigma_theta), got {noise!r}"
    if isinstance(noise, (bool, np.bool_)):
        raise ValueError(message)
    try:
        arr = np.array(noise, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(message) from exc
    if arr.shape not in ((), (2,)) or not np.all(np.isfinite(arr)) or np.any(arr < 0):
        raise ValueError(message)
    return (float(arr), float(arr)) if arr.shape == () else (float(arr[0]), float(arr[1]))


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

    Raises
    ------
    ValueError
        Naming ``point`` if it is off the surface, or the bad argument.

    Notes
    -----
    The absolute error of k is roughly constant (about
    sqrt(sigma_theta^2 + sigma_s^2)/s), so the relative error grows with the
    object's radius relative to the probe, as Charlebois found (Section 4.1.3,
    seed lines 2386-2390: accuracy decreases as "the relative curvature radius
    of the object w.r.t. the probe increases", as the arc length decreases and
    as the rolling angle decreases).  The roll is idealised: the normal
    curvature at the contact point holds along the whole roll, and the
    cylinder's rims are ignored (fidelity: assumed -- the thesis calls
    Charlebois's C routine, which is not available).
    """
    s = _plain_object(obj)
    p = _vector(point, "point")
    if isinstance(seed, (bool, np.bool_)) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be an integer >= 0, got {seed!r}")
    length = _scalar(rolls, "rolls", positive=True)
    sig_s, sig_t = _noise_pair(noise)
    rf = _scalar(probe_radius, "probe_radius", positive=True)
    tol = _scalar(tol, "tol", nonneg=True)
    return _ep1_probe_plain(s, p, int(seed), length, sig_s, sig_t, rf, tol, noise)


def _ep1_probe_plain(s, p, seed: int, length: float, sig_s: float, sig_t: float, rf: float,
                     tol: float, noise) -> tuple:
    """:func:`ep1_probe` on validated plain floats and a parsed object.

    On a sphere the norm of the radial only decides the two checks (on the surface,
    off the centre): a plain norm decides them where it clears both thresholds by
    far more than the few units in the last place by which it can differ from
    numpy's (:func:`_norm`), which decides them otherwise.
    """
    _, cx, cy, cz, radius, axis, _, _, _, _ = s
    rx, ry, rz = p[0] - cx, p[1] - cy, p[2] - cz
    if axis < 0:
        rho = _sqrt(rx * rx + ry * ry + rz * rz)
        slack = 1e-12 * (rho + radius)
        if not (1e-140 < rho < 1e140 and abs(rho - radius) + slack <= tol
                and rho - slack > 1e-12 * (radius if radius > 1.0 else 1.0)):   # max(1.0, r)
            _probe_checks(s, p, (rx, ry, rz), tol)  # raises where numpy's norm fails them
        # a sphere's normal curvature is the same in every direction
        ku = kv = 1.0 / radius
    else:
        radial = _radial3(axis, (rx, ry, rz))
        rho = _probe_checks(s, p, radial, tol)
        u, v = _tangent_lists(radial[0] / rho, radial[1] / rho, radial[2] / rho)  # _scale
        ku, kv = _normal_curvature(s, u), _normal_curvature(s, v)
    # default_rng(seed).standard_normal(4), bit for bit
    draw_su, draw_tu, draw_sv, draw_tv = seeded_normals(seed)
    s_u, s_v = length + sig_s * draw_su, length + sig_s * draw_sv
    k = 1.0 / rf    # the same double each time it was written
    theta_u = length * (ku + k) + sig_t * draw_tu
    theta_v = length * (kv + k) + sig_t * draw_tv
    if s_u <= 0.0 or s_v <= 0.0:
        raise ValueError(f"noise {noise!r} is too large for rolls {length:g}: "
                         f"a measured arc length came out <= 0")
    return theta_u / s_u - k, theta_v / s_v - k


def _probe_checks(s, p, radial, tol: float) -> float:
    """The probe's checks on numpy's norm of ``radial`` (returned): ``p`` on the
    surface within ``tol``, and off the centre/axis."""
    rho = _norm(radial)  # for the gap and the normal (:func:`_surface_normal_plain`)
    gap = _distance_at(s, rho, p)
    if abs(gap) > tol:
        raise ValueError(f"point {list(p)} is not on the surface of obj "
                         f"(distance {gap:.3g} > tol {tol:g})")
    if rho <= 1e-12 * max(1.0, s.radius):
        raise ValueError(f"point {list(p)} is at the centre/axis of obj: no normal")
    return rho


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

    Parameters
    ----------
    ku, kv : float
        Curvatures along u and v (convex positive), as from :func:`ep1_probe`.
    r_max : float, optional
        The "max" of (11)-(15) (assumed default :data:`R_MAX` = 150).
    ratio : float, optional
        Tolerance of the "approximately equal" of (11), >= 1 (assumed default
        :data:`SPHERE_RATIO` = 1.5).

    Returns
    -------
    str
        One of ``"sphere"``, ``"flat"``, ``"cylinder"``, ``"paraboloid"``,
        ``"hyperboloid"``.

    Notes
    -----
    fidelity: adapted -- (11)-(15) as printed overlap and leave gaps: (12)
    asks ru ~ rv beyond max, (13) "one >> the other" with the larger beyond
    max, (15) also "one much larger".  Here the "much larger" of (13) is the
    r_max threshold itself (a radius within r_max beside one beyond it differs
    by the gap between a graspable radius, <= 40, and r_max), any two radii
    beyond r_max are flat, and (15)'s "one much larger" is dropped.  The
    thesis's classes assume convex objects (positive radii); a concave reading
    (both negative, or one negative beside a flat one) is classed by the same
    magnitude rules -- the geometric type of the point (umbilic, planar,
    parabolic, elliptic, hyperbolic) does not depend on the normal's sign.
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


# ---------------------------------------------------------------------------
# Grasp quality (Section 4.4)
# ---------------------------------------------------------------------------


def _triangle_angles(pts) -> list:
    """Interior angles (degrees) at each vertex of the triangle of three 3-tuples."""
    return _triangle(pts, check=False)[1]


def _triangle(pts, check: bool = True) -> tuple:
    """``(problem, angles, g)`` of the triangle of three 3-tuples, in one pass.

    ``problem`` is :func:`_collinearity`'s verdict (``check=False``: not made);
    without one, ``angles`` are the interior angles in degrees and ``g`` is (p1 -
    p0) x (p2 - p0).  The common case is :func:`_triangle_fast`'s; the rest, and
    ``check=False``, :func:`_triangle_general`'s.
    """
    if check:
        fast = _triangle_fast(pts)
        if fast is not None:
            angles, gx, gy, gz = fast
            return None, angles, (gx, gy, gz)
    return _triangle_general(pts, check)


def _triangle_general(pts, check: bool = True) -> tuple:
    """:func:`_triangle` for any three points: the reference form.

    At vertex i, with a = p[i+1] - p[i] and b = p[i+2] - p[i], the angle is
    atan2(|a x b|, a . b), the norm and the dot rounded as numpy's row-wise ones
    (:func:`_norm_rows`, :func:`_dot_rows`), written out on plain floats; the
    arctangents are numpy's (its SIMD arctan2 rounds differently from
    ``math.atan2`` in about 2 % of arguments), one call for the three.  The
    doubled area of the collinearity test, |(p1 - p0) x -(p0 - p2)|, is the first
    of those norms: the two cross products differ at most in the signs of zeros.
    """
    (x0, y0, z0), (x1, y1, z1), (x2, y2, z2) = pts
    # vertex 0: a = p1 - p0 (the edge p0 p1), b = p2 - p0
    ax, ay, az = x1 - x0, y1 - y0, z1 - z0
    bx, by, bz = x2 - x0, y2 - y0, z2 - z0
    gx, gy, gz = ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx
    n0 = _sqrt((gx * gx + gy * gy) + gz * gz)
    d0 = (ax * bx + az * bz) + ay * by
    la = _sqrt(ax * ax + ay * ay + az * az)
    # vertex 1: a = p2 - p1 (the edge p1 p2), b = p0 - p1
    ax, ay, az = x2 - x1, y2 - y1, z2 - z1
    bx, by, bz = x0 - x1, y0 - y1, z0 - z1
    cx, cy, cz = ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx
    n1 = _sqrt((cx * cx + cy * cy) + cz * cz)
    d1 = (ax * bx + az * bz) + ay * by
    lb = _sqrt(ax * ax + ay * ay + az * az)
    # vertex 2: a = p0 - p2 (the edge p2 p0), b = p1 - p2
    ax, ay, az = x0 - x2, y0 - y2, z0 - z2
    bx, by, bz = x1 - x2, y1 - y2, z1 - z2
    cx, cy, cz = ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx
    n2 = _sqrt((cx * cx + cy * cy) + cz * cz)
    d2 = (ax * bx + az * bz) + ay * by
    if check:
        lc = _sqrt(ax * ax + ay * ay + az * az)
        problem = _decide_collinearity(pts, la, lb, lc, n0)
        if problem is not None:
            return problem, None, None
    return None, _arctan_degrees(n0, n1, n2, d0, d1, d2), (gx, gy, gz)


def _triangle_fast(pts) -> Optional[tuple]:
    """``(angles, gx, gy, gz)`` of :func:`_triangle` for a triangle that is plainly
    one, or None (then :func:`_triangle_general` decides).

    The same doubles as :func:`_triangle_general`, with fewer operations:

    * The edges are taken once: A = p1 - p0, B = p2 - p0, E = p2 - p1.  The general
      form's other differences are their negations, exactly (round to nearest is
      symmetric), up to the signs of zeros: p0 - p1 = -A, p0 - p2 = -B, p1 - p2 =
      -E.  So the cross products at vertices 1 and 2 are A x E and B x E (each
      component the same rounded products, subtracted in the same order, up to
      the sign of a zero, which squaring removes: the norms are the same), the dot
      at vertex 2 is B . E (the products of two negations are the same products)
      and the dot at vertex 1 is -(E . A) (a negated sum of negated products).  A
      dot can thus differ only in the sign of a zero, and atan2(n, +0) = atan2(n,
      -0) = pi / 2 for n > 0; n = 0 with a zero dot cannot happen here, as |a x
      b|^2 + (a . b)^2 = |a|^2 |b|^2 (exactly, for the computed edges) and both
      are computed to a few units in the last place of |a| |b| > 1e-24.
    * The collinearity test (:func:`_collinearity`) is not made, but its verdict
      None is proved, on plain sums of squares (la2 = |A|^2, lc2 = |B|^2, g2 =
      |A x B|^2, each within 3 units in the last place of its value), by two
      comparisons that hold only far from the thresholds:

      - ``g2 > K_AREA la2 lc2`` with K_AREA = 1e-18 (1 + 2e-12): the doubled
        area, numpy's norm of the same computed A x B, then exceeds 1e-9 times
        numpy's lengths of A and of p0 - p2 = -B by far more than their roundings
        (a few 1e-16, relatively).
      - ``g2 > 4e-24 u2 far`` with far = max(la2, lc2) and u2 = 1 + 2 (|p0|^2 +
        far), u2 < 1e119: u2 bounds the square of the scale max(1, |coordinate|)
        (a coordinate of p1 or p2 is at most |p0| + |A| or |p0| + |B|, and (a +
        b)^2 <= 2 a^2 + 2 b^2); every edge X of the exact triangle has |X| >=
        2 area / max(|A|, |B|) (2 area = |A x B| = |A x E| <= |X| times the other
        edge), and the computed A x B is within 6e-16 |A| |B| of the exact one,
        which is below 1e-6 of it by the first comparison; so every edge exceeds
        1.9e-12 times the scale, where the test's threshold is 1e-12 times it.
        u2 < 1e119 keeps every coordinate below 5e59 (no overflow anywhere); a
        NaN or an infinity fails a comparison.
    """
    (x0, y0, z0), (x1, y1, z1), (x2, y2, z2) = pts
    ax, ay, az = x1 - x0, y1 - y0, z1 - z0          # A = p1 - p0
    bx, by, bz = x2 - x0, y2 - y0, z2 - z0          # B = p2 - p0
    gx, gy, gz = ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx
    g2 = (gx * gx + gy * gy) + gz * gz
    la2 = ax * ax + ay * ay + az * az
    lc2 = bx * bx + by * by + bz * bz
    far = la2 if la2 > lc2 else lc2
    u2 = 1.0 + 2.0 * ((x0 * x0 + y0 * y0 + z0 * z0) + far)
    if not (u2 < 1e119 and g2 > _K_AREA * la2 * lc2 and g2 > 4e-24 * u2 * far):
        return None
    ex, ey, ez = x2 - x1, y2 - y1, z2 - z1          # E = p2 - p1
    cx, cy, cz = ay * ez - az * ey, az * ex - ax * ez, ax * ey - ay * ex    # A x E
    hx, hy, hz = by * ez - bz * ey, bz * ex - bx * ez, bx * ey - by * ex    # B x E
    try:
        args, y, x, out, view = _ATAN_LOCAL.buffers
    except AttributeError:
        args, y, x, out, view = _atan_buffers()
    _pack6(args, 0, _sqrt(g2), _sqrt((cx * cx + cy * cy) + cz * cz),
           _sqrt((hx * hx + hy * hy) + hz * hz), (ax * bx + az * bz) + ay * by,
           -((ex * ax + ez * az) + ey * ay), (bx * ex + bz * ez) + by * ey)
    _arctan2(y, x, out)
    t0, t1, t2 = view
    return [t0 * _DEGREES, t1 * _DEGREES, t2 * _DEGREES], gx, gy, gz


def _arctan_degrees(n0: float, n1: float, n2: float, d0: float, d1: float, d2: float) -> list:
    """[atan2(n0, d0), atan2(n1, d1), atan2(n2, d2)] in degrees, numpy's arctangents."""
    try:
        args, y, x, out, view = _ATAN_LOCAL.buffers
    except AttributeError:
        args, y, x, out, view = _atan_buffers()
    _pack6(args, 0, n0, n1, n2, d0, d1, d2)
    _arctan2(y, x, out)
    t0, t1, t2 = view
    return [t0 * _DEGREES, t1 * _DEGREES, t2 * _DEGREES]


def _atan_buffers() -> tuple:
    """This thread's arrays for the triangle's arctangents (made on its first call).

    The six arguments are written into one array in place (a tuple is converted to
    a new array on every call) and numpy's arctan2 of its halves is written into a
    second one, read back through a memoryview.  Each thread has its own (the
    reproduction's Dask workers call the kernels from several threads), so no
    lock is needed: within a thread the write, the arctangents and the read are
    one uninterrupted sequence of the kernel's own.
    """
    args, out = np.empty(6), np.empty(3)
    buffers = _ATAN_LOCAL.buffers = (args, args[:3], args[3:], out, memoryview(out))
    return buffers


_arctan2 = np.arctan2
_pack6 = struct.Struct("6d").pack_into
_ATAN_LOCAL = threading.local()
_DEGREES = 180.0 / math.pi  # math.degrees(x) is x * (180 / pi), one rounding


#: below this the plain sums of squares of :func:`_collinearity` neither overflow
#: nor lose their relative accuracy to the range's ends (an edge is at most twice
#: it, a doubled area four times its square); beyond it the exact lengths decide
#: (and overflow where they do)
_PLAIN_RANGE = 1e60
#: the relative margin by which a plain length must clear a threshold for the
#: decision to be that of the exact lengths (they differ by a few 1e-16)
_DECIDED = 1e-12
#: :func:`_triangle_fast`'s margin on the doubled area's threshold (squared)
_K_AREA = 1e-18 * (1.0 + 2 * _DECIDED)


def _collinearity(pts) -> Optional[str]:
    """Why three points (3-tuples) make no triangle, or None.

    Two points coincide when an edge is at most 1e-12 of the points' scale; the
    points are collinear when twice the triangle's area is at most 1e-9 of the
    product of two edges.  The lengths are numpy's (:func:`_norm`, fused
    multiply-adds); only the decisions are returned, so they are made on plain
    sums of squares wherever those clear the thresholds by far more than the few
    units in the last place by which the two roundings differ, and on the exact
    lengths (:func:`_collinearity_exact`) otherwise (:func:`_decide_collinearity`).
    """
    (x0, y0, z0), (x1, y1, z1), (x2, y2, z2) = pts
    ax, ay, az = x1 - x0, y1 - y0, z1 - z0          # edges[0]
    bx, by, bz = x2 - x1, y2 - y1, z2 - z1          # edges[1]
    cx, cy, cz = x0 - x2, y0 - y2, z0 - z2          # edges[2]
    ux, uy, uz = -cx, -cy, -cz
    gx, gy, gz = ay * uz - az * uy, az * ux - ax * uz, ax * uy - ay * ux
    return _decide_collinearity(pts, math.sqrt(ax * ax + ay * ay + az * az),
                                math.sqrt(bx * bx + by * by + bz * bz),
                                math.sqrt(cx * cx + cy * cy + cz * cz),
                                math.sqrt(gx * gx + gy * gy + gz * gz))


def _decide_collinearity(pts, la: float, lb: float, lc: float, area2: float) -> Optional[str]:
    """:func:`_collinearity`'s verdict from the plain lengths of the edges p0 p1, p1 p2
    and p2 p0 and the plain doubled area."""
    (x0, y0, z0), (x1, y1, z1), (x2, y2, z2) = pts
    # max(1.0, abs(x0), ..., abs(z2)) by comparisons, written out (a builtin call per
    # value costs more): the same double, as max keeps the first of equals and a NaN
    # never wins
    scale = 1.0
    if x0 > scale:
        scale = x0
    elif -x0 > scale:
        scale = -x0
    if y0 > scale:
        scale = y0
    elif -y0 > scale:
        scale = -y0
    if z0 > scale:
        scale = z0
    elif -z0 > scale:
        scale = -z0
    if x1 > scale:
        scale = x1
    elif -x1 > scale:
        scale = -x1
    if y1 > scale:
        scale = y1
    elif -y1 > scale:
        scale = -y1
    if z1 > scale:
        scale = z1
    elif -z1 > scale:
        scale = -z1
    if x2 > scale:
        scale = x2
    elif -x2 > scale:
        scale = -x2
    if y2 > scale:
        scale = y2
    elif -y2 > scale:
        scale = -y2
    if z2 > scale:
        scale = z2
    elif -z2 > scale:
        scale = -z2
    if not scale < _PLAIN_RANGE:  # also a NaN
        return _collinearity_exact(pts)
    tiny = 1e-12 * scale
    shortest = min(la, lb, lc)
    if shortest <= tiny * (1.0 - _DECIDED):
        return "two of the points coincide"
    if not shortest > tiny * (1.0 + _DECIDED):
        return _collinearity_exact(pts)
    bound = 1e-9 * la * lc
    if area2 <= bound * (1.0 - _DECIDED):
        return "the points lie on one straight line"
    if not area2 > bound * (1.0 + _DECIDED):
        return _collinearity_exact(pts)
    return None


def _collinearity_exact(pts) -> Optional[str]:
    """:func:`_collinearity` on numpy's lengths throughout."""
    edges = [_sub(pts[1], pts[0]), _sub(pts[2], pts[1]), _sub(pts[0], pts[2])]
    lengths = [_norm(e) for e in edges]
    scale = max(1.0, max(abs(v) for p in pts for v in p))
    if min(lengths) <= 1e-12 * scale:
        return "two of the points coincide"
    back = edges[2]
    area2 = _norm(_cross(edges[0], (-back[0], -back[1], -back[2])))
    if area2 <= 1e-9 * lengths[0] * lengths[2]:
        return "the points lie on one straight line"
    return None


def grasp_triangle(p1, p2, p3) -> np.ndarray:
    """Interior angles of the grasp triangle of three contacts (Section 4.4).

    Parameters
    ----------
    p1, p2, p3 : array_like, shape (3,)
        Contact points (fingertips of fingers 1, 2, 3).

    Returns
    -------
    numpy.ndarray, shape (3,)
        Angles in degrees at ``p1``, ``p2`` and ``p3``; they sum to 180.

    Raises
    ------
    ValueError
        If two points coincide or the three are collinear (no grasp plane;
        condition (i) of active closure, Section 4.4).
    """
    return np.array(_grasp_triangle_plain(_vector(p1, "p1"), _vector(p2, "p2"), _vector(p3, "p3")))


def _grasp_triangle_plain(p1, p2, p3) -> list:
    fast = _triangle_fast((p1, p2, p3))
    if fast is not None:
        return fast[0]
    problem, angles, _ = _triangle_general((p1, p2, p3))
    if problem is not None:
        raise ValueError(f"p1, p2, p3 make no grasp triangle: {problem}")
    return angles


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

    Returns
    -------
    ActiveClosure
        See its attributes.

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
    rows = _rows(contacts, "contacts", 3)
    pts = tuple(_vector(row, "contacts") for row in rows)
    c = _vector(center, "center")
    r = _scalar(radius, "radius", positive=True)
    mu = _scalar(mu, "mu", nonneg=True)
    if axis is not None and (not isinstance(axis, str) or axis not in ("x", "y", "z")):
        raise ValueError(f"axis must be None, \"x\", \"y\" or \"z\", got {axis!r}")
    closure = _active_closure_plain(pts, c, r, mu, -1 if axis is None else _AXES.index(axis))
    return closure._replace(angles=np.array(closure.angles))


def _active_closure_plain(pts, c, r: float, mu: float, axis: int) -> ActiveClosure:
    """:func:`active_closure` on validated plain floats (``angles`` a list)."""
    return _new_tuple(ActiveClosure, _active_closure_fields(pts, c, r, mu, axis))


_new_tuple = tuple.__new__   # a NamedTuple from its fields in one call (as its _make)


def _active_closure_fields(pts, c, r: float, mu: float, axis: int) -> tuple:
    """:func:`_active_closure_plain` as a plain 7-tuple, in the fields' order of
    :class:`ActiveClosure`: ``(angles, angles_ok, plane_offset, plane_offset_max,
    offset_ok, non_collinear, closure)``, ``angles`` a list of 3 floats, the rest
    floats and bools.

    ``r sin(atan(mu))`` is a pure function of the two floats: sin(atan(mu)) is
    kept by ``mu`` (:func:`_sin_atan`) and multiplied by ``r`` as before.
    """
    s = _SIN_ATAN.get(mu)
    limit = r * (_sin_atan(mu) if s is None else s)
    fast = _triangle_fast(pts)
    if fast is None:
        problem, angles, g = _triangle_general(pts)
        if problem is not None:
            return [math.nan] * 3, False, math.nan, limit, False, False, False
        gx, gy, gz = g
    else:
        angles, gx, gy, gz = fast
    a0, a1, a2 = angles
    angles_ok = a0 <= 90.0 + 1e-9 and a1 <= 90.0 + 1e-9 and a2 <= 90.0 + 1e-9
    norm = _norm((gx, gy, gz))
    g0, g1, g2 = gx / norm, gy / norm, gz / norm    # _scale(g, norm)
    if axis < 0:    # |fma(g2, c2 - z0, fma(g1, c1 - y0, g0 * (c0 - x0)))|
        x0, y0, z0 = pts[0]
        d = abs(_unit_dot(g0, g1, g2, c[0] - x0, c[1] - y0, c[2] - z0))
    else:   # r max_i |_dot_gemv(radial_i, g)| / _norm_rows(radial_i), written out
        cx, cy, cz = c
        rows = []
        for px, py, pz in pts:
            vx, vy, vz = px - cx, py - cy, pz - cz      # _radial3(axis, _sub(p, c))
            if axis == 0:
                vx = 0.0
            elif axis == 1:
                vy = 0.0
            else:
                vz = 0.0
            rows.append((vx, vy, vz, _sqrt((vx * vx + vy * vy) + vz * vz)))
        for row in rows:
            if row[3] <= 1e-12 * r:
                raise ValueError("contacts: a contact lies on the cylinder's axis: no normal")
        d = None
        for vx, vy, vz, n in rows:
            # _dot_gemv(v, g) = fma(v2, g2, fma(v0, g0, v1 * g1)): the products and the
            # fused multiply-adds commute, so it is _unit_dot of g's (g1, g0, g2)
            q = abs(_unit_dot(g1, g0, g2, vy, vx, vz)) / n
            if d is None or q > d:      # max keeps the first of the largest
                d = q
        d = r * d
    offset_ok = d < limit
    return angles, angles_ok, d, limit, offset_ok, True, angles_ok and offset_ok


def _sin_atan(mu: float) -> float:
    """sin(atan(mu)), kept in :data:`_SIN_ATAN` unless ``mu`` is a zero (0.0 and
    -0.0 are one key, and their values differ in sign)."""
    s = math.sin(math.atan(mu))
    if mu:
        if len(_SIN_ATAN) >= 64:
            _SIN_ATAN.clear()
        _SIN_ATAN[mu] = s
    return s


#: sin(atan(mu)) by mu (a run has one or two); see :func:`_sin_atan`
_SIN_ATAN: dict = {}


# ---------------------------------------------------------------------------
# Hand-level queries: what the simulation modules ask once per cycle
# ---------------------------------------------------------------------------


def _parse_env(objects, name: str = "objects") -> list:
    if isinstance(objects, (str, bytes)) or not isinstance(objects, (Sequence, np.ndarray)):
        raise ValueError(f"{name} must be a list of object terms, got {objects!r}")
    return [_parse_object(o, f"{name}[{i}]") for i, o in enumerate(objects)]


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
    shapes = _plain_env(objects)
    if not shapes:
        return 0
    return _tip_status_scalar(t, c, shapes, limit, probe_radius)


def hand_state(wrist, angles, objects, wrist_radius, *, grasp=False, max_overlap=MAX_OVERLAP) -> list:
    """Everything the simulation modules need for one cycle, in one call.

    Parameters
    ----------
    wrist : array_like, shape (3,)
        The wrist centre.
    angles : array_like, shape (3, 3)
        The joint angles (degrees) of fingers 1, 2, 3.
    objects : sequence of object terms
        The environment ``env``.
    wrist_radius : float
        The wrist's half-side (40).
    grasp : bool, optional
        Whether the stage is grasp (then link-3 contacts get a tip status).
    max_overlap : float, optional
        ``MaxDOverlap`` for :func:`tip_status`.

    Returns
    -------
    list
        ``[F1, F2, F3, WristContacts]``: each ``Fk = [Joints, [L1, L2, L3], Tip]``
        with ``Joints`` the (4, 3) joints of :func:`fingertip` as a list, each
        ``Li`` the list of ``[ShapeName, Point]`` contacts of link i (in the
        order of ``objects``; Listing 19's ``ContactPt``) and ``Tip`` the
        ``tipN`` value (0 unless ``grasp`` and link 3 touches);
        ``WristContacts`` the list of ``[ShapeName, Index]`` of the objects the
        wrist touches (Equation 9).

    Notes
    -----
    This is the per-cycle path, so it runs on plain floats
    (:func:`_fk_scalar`, :func:`_segment_t_scalar`) rather than on numpy's
    small arrays, whose per-call overhead would dominate; a test checks that it
    agrees with :func:`fingertip`, :func:`segment_contact`, :func:`tip_status`
    and :func:`wrist_contact`.
    """
    wx, wy, wz = _floats(wrist, "wrist", 3)
    a = [_floats(row, f"angles[{k}]", 3) for k, row in enumerate(_rows(angles, "angles", 3))]
    r = _scalar(wrist_radius, "wrist_radius", positive=True)
    limit = _scalar(max_overlap, "max_overlap", nonneg=True)
    shapes = _plain_env(objects)
    fingers = [_finger_state(k + 1, wx, wy, wz, a[k], shapes, grasp, limit) for k in range(3)]
    return fingers + [_wrist_touching(wx, wy, wz, r, shapes)]


def finger_state(finger, wrist, angles_deg, objects, *, grasp=False, max_overlap=MAX_OVERLAP) -> list:
    """One finger's part of :func:`hand_state`: ``[Joints, [L1, L2, L3], Tip]``.

    The simulation module calls it only for a finger whose wrist, angles,
    environment or stage changed since its last call (the result is a pure
    function of those), so a cycle in which one finger moves costs one finger.
    """
    f = _finger(finger)
    wx, wy, wz = _floats(wrist, "wrist", 3)
    a = _floats(angles_deg, "angles_deg", 3)
    limit = _scalar(max_overlap, "max_overlap", nonneg=True)
    return _finger_state(f, wx, wy, wz, a, _plain_env(objects), grasp, limit)


def wrist_touching(wrist, radius, objects) -> list:
    """The wrist's part of :func:`hand_state`: ``[[ShapeName, Index], ...]`` touched (Eq. 9)."""
    wx, wy, wz = _floats(wrist, "wrist", 3)
    r = _scalar(radius, "radius", positive=True)
    return _wrist_touching(wx, wy, wz, r, _plain_env(objects))


_FINGER_REACH = sum(LINK_LENGTHS) * (1.0 + 1e-9) + 1e-6
_LINK_REACH = tuple(length * (1.0 + 1e-9) + 1e-6 for length in LINK_LENGTHS)


def _finger_state(finger: int, wx: float, wy: float, wz: float, a, shapes, grasp: bool,
                  limit: float) -> list:
    t1, t2, t3 = a
    joints = _fk_scalar(finger, wx, wy, wz, t1, t2, t3)
    links = [[], [], []]
    ox, oy, oz = joints[0]
    for s in shapes:
        # every point of the finger lies within its length (120) of its link-1 origin:
        # an object whose bounding ball is farther cannot touch it (an exact test);
        # so for each link, within the link's length of its start
        cx, cy, cz, bound = s[1], s[2], s[3], s[9]  # s.cx, s.cy, s.cz, s.bound
        dx, dy, dz = cx - ox, cy - oy, cz - oz
        reach = _FINGER_REACH + bound
        if dx * dx + dy * dy + dz * dz > reach * reach:
            continue
        for j in _LINKS:
            p1 = joints[j]
            dx, dy, dz = cx - p1[0], cy - p1[1], cz - p1[2]
            reach = _LINK_REACH[j] + bound
            if dx * dx + dy * dy + dz * dz > reach * reach:
                continue
            p2 = joints[j + 1]
            t = _segment_t_scalar(p1, p2, s)
            if t is not None:
                x1, y1, z1 = p1
                x2, y2, z2 = p2
                links[j].append([s[0], [x1 + t * (x2 - x1), y1 + t * (y2 - y1),
                                        z1 + t * (z2 - z1)]])
    if grasp and links[2]:
        return [joints, links, _tip_status_scalar(joints[3], links[2][0][1], shapes, limit)]
    return [joints, links, 0]


_LINKS = (0, 1, 2)


def _wrist_touching(wx: float, wy: float, wz: float, r: float, shapes) -> list:
    touched = []
    for i, s in enumerate(shapes):
        if _wrist_touches(wx, wy, wz, r, s):
            touched.append([s[0], i])  # s.kind
    return touched


def _fk_scalar(finger: int, wx: float, wy: float, wz: float,
               t1: float, t2: float, t3: float) -> list:
    """:func:`fingertip` on plain floats: the four joints as ``[[x, y, z], ...]``.

    ``math.radians(t)`` is ``t * (pi / 180)``, one rounding: written so here.
    """
    l1, l2, l3 = LINK_LENGTHS
    ox, oy, oz = _ORIGINS[finger]
    t1 *= _RADIANS
    t2 *= _RADIANS
    t23 = t2 + t3 * _RADIANS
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


_RADIANS = math.pi / 180.0  # math.radians's factor (CPython's degToRad)
_cos, _sin = math.cos, math.sin
_ORIGINS = {f: tuple(o) for f, o in FINGER_ORIGINS.items()}


class _Plain(NamedTuple):
    """A parsed object on plain floats, for the per-cycle path (the kernels read its
    fields by unpacking or by index: a NamedTuple's attribute is a descriptor call)."""

    kind: str
    cx: float
    cy: float
    cz: float
    radius: float
    axis: int
    lo: float
    hi: float
    shape: _Shape
    bound: float  # every point of the solid lies within this of (cx, cy, cz)


def _rows(value, name: str, n: int) -> list:
    if isinstance(value, (str, bytes)) or not isinstance(value, (Sequence, np.ndarray)) or len(value) != n:
        raise ValueError(f"{name} must be a list of {n} rows, got {value!r}")
    return list(value)


def _floats(value, name: str, n: int) -> tuple:
    """``value`` as ``n`` finite floats (the cheap check of the per-cycle path)."""
    try:
        out = tuple(float(v) for v in value)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be {n} numbers, got {value!r}") from exc
    if len(out) != n or not all(math.isfinite(v) for v in out):
        raise ValueError(f"{name} must be {n} finite numbers, got {value!r}")
    return out


def _freeze(value):
    return tuple(_freeze(v) for v in value) if isinstance(value, (list, tuple)) else value


@lru_cache(maxsize=64)
def _plain_env_cached(frozen: tuple) -> tuple:
    return tuple(_plain(s) for s in _parse_env(frozen))


def _plain_env(objects) -> tuple:
    """The parsed environment on plain floats; the env rarely changes, so it is memoised."""
    try:
        return _plain_env_cached(_freeze(objects))
    except TypeError:  # unhashable: not a plain term; let the parser name the problem
        return tuple(_plain(s) for s in _parse_env(objects))


def _plain(s: _Shape) -> _Plain:
    cx, cy, cz = (float(v) for v in s.centre)
    r = float(s.radius)
    bound = r if s.axis < 0 else math.hypot(r, max(abs(s.lo), abs(s.hi)))
    return _Plain(s.kind, cx, cy, cz, r, s.axis, float(s.lo), float(s.hi), s, bound)


def _segment_t_scalar(p1: list, p2: list, s: _Plain) -> Optional[float]:
    """Contact parameter t in [0, 1] of the segment p1 -> p2 with a plain object, or None.

    Solves |w + t d|^2 = R^2 over the radial components (all three for a sphere
    (7), the two off-axis ones for a cylinder (8)), a form that covers the seven
    special directions of (6) without case analysis; a cylinder root counts only
    with Min <= axis coordinate <= Max.  A segment whose start is inside (or on)
    the solid gets t = 0; one parallel to a cylinder's axis touches only lying in
    its lateral surface, at its entry into [Min, Max].  The one kernel behind
    :func:`segment_contact`, :func:`finger_contacts` and the per-cycle
    :func:`finger_state`.
    """
    x1, y1, z1 = p1
    x2, y2, z2 = p2
    _, cx, cy, cz, radius, ax, s_lo, s_hi, _, _ = s
    dx, dy, dz = x2 - x1, y2 - y1, z2 - z1
    wx, wy, wz = x1 - cx, y1 - cy, z1 - cz
    if ax >= 0:
        if ax == 0:
            dx = wx = 0.0
        elif ax == 1:
            dy = wy = 0.0
        else:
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
    q = -(b + _copysign(sq, b))
    r1 = q / a
    r2 = c / q if q != 0.0 else r1
    if r2 < r1:
        r1, r2 = r2, r1
    # the smaller qualifying root wins, clamped to [0, 1] as min(max(t, 0.0), 1.0)
    # does it (a -0.0 stays -0.0)
    if -1e-12 <= r1 <= 1.0 + 1e-12 and (ax < 0 or lo <= z1 + r1 * dz_ax <= hi):
        return 0.0 if r1 < 0.0 else (1.0 if r1 > 1.0 else r1)
    if -1e-12 <= r2 <= 1.0 + 1e-12 and (ax < 0 or lo <= z1 + r2 * dz_ax <= hi):
        return 0.0 if r2 < 0.0 else (1.0 if r2 > 1.0 else r2)
    return None


_sqrt, _copysign = math.sqrt, math.copysign


def _surface_distance_plain(s: _Plain, p) -> float:
    """:func:`surface_distance` on plain floats."""
    return _distance_at(s, _norm(_radial3(s.axis, (p[0] - s.cx, p[1] - s.cy, p[2] - s.cz))), p)


def _distance_at(s: _Plain, rho: float, p) -> float:
    """:func:`surface_distance` of ``p`` given ``rho``, its distance from the centre
    (a sphere) or the axis (a cylinder)."""
    if s.axis < 0:
        return rho - s.radius
    z = p[s.axis]
    excess = max(s.lo - z, 0.0, z - s.hi)
    return rho - s.radius if excess == 0.0 else math.hypot(rho - s.radius, excess)


def _plain_object(obj, name: str = "obj") -> _Plain:
    """One object term parsed onto plain floats (memoised as the environment is)."""
    try:
        return _plain_object_cached(_freeze(obj), name)
    except TypeError:  # unhashable: let the parser name the problem
        return _plain(_parse_object(obj, name))


@lru_cache(maxsize=256)
def _plain_object_cached(frozen, name: str) -> _Plain:
    return _plain(_parse_object(frozen, name))


def _tip_status_scalar(tip: list, contact: list, shapes: list, limit: float,
                       probe_radius: float = PROBE_RADIUS) -> int:
    """:func:`tip_status` on plain floats and plain shapes.

    The fingertip is clear when every object's surface distance exceeds the probe's
    radius.  Only that decision is used, so each distance is taken on a plain
    norm first, and on numpy's rounding (:func:`_surface_distance_plain`) only
    when the two could fall on either side of the radius (the plain norm is within
    a few 1e-16 of it, relatively).
    """
    x, y, z = tip
    for s in shapes:
        vx, vy, vz = x - s.cx, y - s.cy, z - s.cz
        if s.axis == 0:
            vx = 0.0
        elif s.axis == 1:
            vy = 0.0
        elif s.axis == 2:
            vz = 0.0
        rho = math.sqrt(vx * vx + vy * vy + vz * vz)
        gap = _distance_at(s, rho, tip) - probe_radius
        if not abs(gap) > 1e-12 * (1.0 + rho + s.radius + probe_radius):
            gap = _surface_distance_plain(s, tip) - probe_radius
        if not gap > 0.0:
            return 2 if math.dist(tip, contact) > limit else 1
    return 0


def _wrist_touches(wx: float, wy: float, wz: float, r: float, s: _Plain) -> bool:
    """:func:`wrist_contact` (interval overlap reading) on a plain shape."""
    _, cx, cy, cz, radius, axis, s_lo, s_hi, _, _ = s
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


def _touched_shape(point, objects) -> tuple:
    return _touched_shape_plain(point, _plain_env(objects))


def _touched_shape_plain(point, shapes) -> tuple:
    if not shapes:
        raise ValueError("objects is empty: there is nothing to touch")
    best, best_distance = 0, abs(_surface_distance_plain(shapes[0], point))
    for i in range(1, len(shapes)):
        distance = abs(_surface_distance_plain(shapes[i], point))
        if distance < best_distance:
            best, best_distance = i, distance
    return best, shapes[best], best_distance


def ep1_reading(point, objects, seed, *, rolls=EP1_ROLL_LENGTH, noise=EP1_NOISE, tol=10.0) -> list:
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
    if isinstance(seed, (bool, np.bool_)) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be an integer >= 0, got {seed!r}")
    length = _scalar(rolls, "rolls", positive=True)
    sig_s, sig_t = _noise_pair(noise)
    return _ep1_reading_plain(p, _plain_env(objects), int(seed), length, sig_s, sig_t,
                              tol, noise)


def _ep1_reading_plain(p, shapes, seed: int, length: float, sig_s: float, sig_t: float,
                       tol: float, noise) -> list:
    """:func:`ep1_reading` on validated plain floats and parsed objects."""
    if len(shapes) == 1:  # the one object: its distance from the norm of the radial below
        shape = shapes[0]
    else:
        _, shape, distance = _touched_shape_plain(p, shapes)
    _, cx, cy, cz, radius, axis, _, _, _, _ = shape
    r0, r1, r2 = p[0] - cx, p[1] - cy, p[2] - cz
    if axis >= 0:  # _radial3
        if axis == 0:
            r0 = 0.0
        elif axis == 1:
            r1 = 0.0
        else:
            r2 = 0.0
    norm = _norm((r0, r1, r2))
    if len(shapes) == 1:
        distance = abs(norm - radius) if axis < 0 else abs(_distance_at(shape, norm, p))
    if distance > tol:
        raise ValueError(f"point {list(p)} is {distance:.3g} from the nearest object's surface")
    n0, n1, n2 = normal = (r0 / norm, r1 / norm, r2 / norm)     # _scale(radial, norm)
    on_surface = [cx + n0 * radius, cy + n1 * radius, cz + n2 * radius]
    if axis >= 0:
        on_surface[axis] = p[axis]
    ku, kv = _ep1_probe_plain(shape, on_surface, seed, length, sig_s, sig_t,
                              PROBE_RADIUS, 1e-6, noise)
    u, v = _tangent_lists(n0, n1, n2)
    return [ku, kv, [n0, n1, n2], u, v]


def next_contact(point, objects, direction, step, *, depth=0.05) -> Optional[list]:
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
    s_ = _scalar(step, "step", positive=True)
    return _next_contact_plain(p, _plain_env(objects), d, s_, depth)


def next_contact_first(point, objects, direction, step, *, depth=0.05) -> Optional[list]:
    """The next EP1 contact where the slide meets the first surface along its way.

    The named setting ``ep1_slide`` = ``first_surface`` (docs/fidelity.md, M3): in a
    scene of several objects the fingertip slid ``step`` along ``direction`` from
    ``point`` touches the first surface met coming from the hand (along +x) at the
    slid point's ``y`` and ``z``, over every object: the point is ``depth`` inside that
    surface along +x.  :func:`next_contact` projects the slid point radially onto the
    touched object only, so a probe on a small object creeps towards its silhouette and
    never reaches an object behind it.  With one object it is :func:`next_contact`.

    Returns
    -------
    list or None
        The new point ``[X, Y, Z]``; ``None`` when the line misses every object.
    """
    p = _vector(point, "point")
    d = _vector(direction, "direction")
    s_ = _scalar(step, "step", positive=True)
    shapes = _plain_env(objects)
    if len(shapes) == 1:
        return _next_contact_plain(p, shapes, d, s_, depth)
    y, z = p[1] + s_ * d[1], p[2] + s_ * d[2]
    nearest = None
    for shape in shapes:
        x = _front_x(shape, y, z)
        if x is not None and (nearest is None or x < nearest):
            nearest = x
    return None if nearest is None else [nearest + depth, y, z]


def _front_x(shape, y: float, z: float) -> Optional[float]:
    """The smallest ``x`` where the line through ``(y, z)`` along x meets ``shape``'s
    surface, or None (a cylinder along x: the line never crosses its lateral surface)."""
    _, cx, cy, cz, radius, axis, lo, hi, _, _ = shape
    if axis == 0:
        return None
    if axis < 0:
        q = radius * radius - (y - cy) ** 2 - (z - cz) ** 2
    elif axis == 1:
        q = radius * radius - (z - cz) ** 2 if lo <= y <= hi else -1.0
    else:
        q = radius * radius - (y - cy) ** 2 if lo <= z <= hi else -1.0
    return None if q < 0 else cx - math.sqrt(q)


def _next_contact_plain(p, shapes, d, s_: float, depth: float) -> Optional[list]:
    """:func:`next_contact` on validated plain floats and parsed objects (the
    object's fields unpacked, :func:`_radial3` and :func:`_scale` written out)."""
    shape = shapes[0] if len(shapes) == 1 else _touched_shape_plain(p, shapes)[1]
    _, cx, cy, cz, radius, axis, lo, hi, _, _ = shape
    t0, t1, t2 = p[0] + s_ * d[0], p[1] + s_ * d[1], p[2] + s_ * d[2]     # the target
    r0, r1, r2 = t0 - cx, t1 - cy, t2 - cz
    if axis == 0:
        r0 = 0.0
    elif axis == 1:
        r1 = 0.0
    elif axis == 2:
        r2 = 0.0
    norm = _norm((r0, r1, r2))
    if norm == 0.0:
        return None
    n0 = r0 / norm
    if n0 >= -1e-9:  # the hand approaches along +x: only the front face is reachable
        return None
    reach = radius - depth
    new = [cx + n0 * reach, cy + r1 / norm * reach, cz + r2 / norm * reach]
    if axis >= 0:
        new[axis] = coordinate = (t0, t1, t2)[axis]
        if not lo <= coordinate <= hi:
            return None
    return new
