"""The initial condition of an episode: an object touched by one fingertip.

Section 2.2.1 (seed lines 806-813) starts the info stage with "one of the robot
fingers ... in contact with the object" whose type and location are unknown.
Chapter 5 names where that contact is by the contact-position map of Figure 39
(seed lines 3338-3346), whose drawing the scan lost.  This module defines the map
(see ``docs/contact-map.md``), the composite objects of Figures 33 and 36 (seed
lines 3127-3292), and builds the scene: the objects, the wrist and the open hand,
placed so that the touching finger's fingertip lies exactly on the surface at the
named position.

The contact-position map
------------------------
The map is a 2D figure in the object's **front view**, the view of the hand
looking along its approach vector +x (Section 2.3.2, seed lines 1419-1421), and
"the contact points are points in 3D, with corresponding x-coordinates" (seed
line 3344): a position is a (y, z) offset from the centre of the front view,
carried along x onto the first surface point the hand meets.

* Position ``"1"`` is the centre of the front view: the point of the object
  nearest the hand, whose normal faces -x.
* Rings ``2``-``5`` lie at polar angles 15, 30, 45 and 60 degrees from that front
  pole (:data:`RING_POLAR_DEG`): in the front view a ring is the circle of radius
  ``R sin(angle)`` around the centre, R the touched object's radius.
* Sectors ``a``-``h`` are eight 45-degree wedges, clockwise as seen from the hand
  and starting at 12 o'clock; a position sits at its wedge's centre angle
  (``a`` 22.5 degrees clockwise from +z, ``b`` 67.5, ..., ``h`` 337.5).  Seen from
  the hand (looking +x, z up) screen-right is -y, the "-Y axis" of Figure 39 (seed
  line 3340), and it agrees with Table 5's "right: Ymax < Yo" (seed line 1497).
  So the clockwise angle ``phi`` gives the front-view direction
  ``(dy, dz) = (-sin phi, cos phi)``.

The offset of a ring-``k`` sector-``s`` position is ``R sin(alpha_k) (-sin phi_s,
cos phi_s)``.  On a sphere the point is at polar angle ``alpha_k``; on a cylinder
whose axis is z (standing) the same offset gives the lateral-surface point at
height ``dz`` above the centre and at angle ``asin(dy / R)`` around the axis; on a
cylinder along y (lying across the hand) the point at ``dy`` along the axis and
``asin(dz / R)`` around it.  A cylinder along x points at the hand: the hand meets
only its flat end cap, which the thesis's cylinder model (Equations (8): the
lateral surface, seed lines 2125-2126) does not contain, so no position exists
on it and ``axis="x"`` is refused for the touched object.

Everything here is pure Python and numpy; no Prolog is started.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass, field
from typing import Optional, Sequence

import numpy as np

from .. import sim
from ..checks.limits import (CENTER_MAX, LENGTH_MAX, LENGTH_MIN, RADIUS_MAX, RADIUS_MIN, ArgumentError,
                     check_real, clip, shown)

__all__ = [
    "ArgumentError",
    "Scene",
    "initial_scene",
    "positions",
    "position_angles",
    "front_offset",
    "surface_point",
    "object_term",
    "CASES",
    "SHAPES",
    "RING_POLAR_DEG",
    "SECTOR_CENTRE_DEG",
    "OPEN_ANGLES",
    "DEFAULT_RADIUS",
    "DEFAULT_CYLINDER_LENGTH",
    "SECONDARY_RADIUS",
]

#: Polar angle (degrees) of each ring from the front pole, position "1" being 0.
#: Assumed: Figure 39 is lost; four equal 15-degree steps keep ring 5 (60 degrees)
#: well on the visible front hemisphere.
RING_POLAR_DEG = {2: 15.0, 3: 30.0, 4: 45.0, 5: 60.0}

#: Centre angle (degrees, clockwise from +z as seen from the hand) of each sector.
SECTOR_CENTRE_DEG = {s: 22.5 + 45.0 * i for i, s in enumerate("abcdefgh")}

#: The open posture of every finger: straight forward along +x (tip at origin + 120 x).
OPEN_ANGLES = {1: (0.0, 360.0, 360.0), 2: (0.0, 360.0, 360.0), 3: (0.0, 0.0, 0.0)}

#: The thesis's baseline radius (Section 5.1, seed line 2714).
DEFAULT_RADIUS = 30.0

#: Assumed default cylinder length: 80, the hand's opening (the 80 units between
#: the link-1 origins of fingers 1/2 and 3, Section 5.5, seed lines 3586-3588) and
#: the wrist's width (2 x 40).  Once the cylinder is turned for the Front Side Grasp
#: its length lies across the hand, longer than the 30 units between fingers 1 and 2
#: (seed lines 3606-3609), so all three fingers can reach it.
DEFAULT_CYLINDER_LENGTH = 80.0

#: Radius of every secondary feature of the composite objects: the one size the
#: text gives (the r 10 sphere of cylinder case III, seed lines 3596-3598); the
#: sphere cases' cylinder has "small radius" (seed lines 3210-3211).
SECONDARY_RADIUS = 10.0

#: How far the radial cylinders of sphere cases II and III stick out beyond the
#: sphere's surface (assumed: one link length, so the wrapping fingers reach it).
_PROTRUSION = 50.0

#: Length of sphere case V's standing cylinder (assumed: shorter than the sphere).
_FRONT_CYLINDER_LENGTH = 40.0

#: Length of sphere case IV's cylinder lying across the top (assumed: the wrist's
#: width, so both fingers 1 and 2 meet it, Figure 35 caption, seed line 3196).
_TOP_CYLINDER_LENGTH = 80.0

SHAPES = ("sphere", "cylinder")
_ROMAN = ("I", "II", "III", "IV", "V")
#: The composite objects of Figures 33 and 36 (and the simple cases I).
CASES = tuple(f"{shape}-{n}" for shape in SHAPES for n in _ROMAN)

#: Finger of the initial contact in the composite-object experiments: "finger 2
#: is in contact with the sphere or cylinder ... at the y-z plane center of the
#: object" (seed lines 3139-3140, 3217-3219).
_CASE_FINGER = 2
_DEFAULT_FINGER = 3


# ---------------------------------------------------------------------------
# The map
# ---------------------------------------------------------------------------


def positions() -> list[str]:
    """Every position of the contact-position map, in reading order.

    Returns
    -------
    list of str
        ``"1"``, then ``"2a"`` ... ``"2h"``, ``"3a"`` ... ``"5h"`` (33 positions).
    """
    return ["1"] + [f"{ring}{s}" for ring in RING_POLAR_DEG for s in SECTOR_CENTRE_DEG]


def _position(position) -> str:
    """Normalise a position name (``3F`` -> ``"3f"``, ``1`` -> ``"1"``) or raise."""
    known = positions()
    if isinstance(position, bool) or not isinstance(position, (str, numbers.Integral)):
        raise ArgumentError("position", f"must be one of 1, 2a..5h, got {shown(position)}")
    name = str(position).strip().lower()
    if name not in known:
        raise ArgumentError("position", f"must be one of 1, 2a..5h (rings 2-5, sectors a-h), "
                                        f"got {shown(position)}")
    return name


def position_angles(position) -> tuple:
    """Polar and sector angles of a position.

    Parameters
    ----------
    position : str
        A name from :func:`positions`.

    Returns
    -------
    (float, float)
        ``(alpha, phi)`` in degrees: the polar angle from the front pole (0 for
        ``"1"``) and the clockwise angle from +z seen from the hand (0 for ``"1"``).
    """
    name = _position(position)
    if name == "1":
        return 0.0, 0.0
    return RING_POLAR_DEG[int(name[0])], SECTOR_CENTRE_DEG[name[1]]


def front_offset(position, radius) -> np.ndarray:
    """The front-view offset ``(dy, dz)`` of a position on an object of ``radius``.

    Parameters
    ----------
    position : str
        A name from :func:`positions`.
    radius : float
        The touched object's radius R (0.01 to 1000, :mod:`eos_bridge.checks.limits`).

    Returns
    -------
    numpy.ndarray, shape (2,)
        ``R sin(alpha) (-sin phi, cos phi)``: global y and z offsets from the
        centre of the object's front view.

    Examples
    --------
    Sector ``a`` of ring 3 is up and to the hand's right (-y):

    >>> front_offset("3a", 30.0).round(3)
    array([-5.74 , 13.858])
    """
    r = _radius(radius)
    alpha, phi = (math.radians(v) for v in position_angles(position))
    rho = r * math.sin(alpha)
    return np.array([-rho * math.sin(phi), rho * math.cos(phi)])


def surface_point(shape, radius, position, *, axis="z", length=None) -> tuple:
    """The map's surface point and outward normal, relative to the object's centre.

    Parameters
    ----------
    shape : {"sphere", "cylinder"}
    radius : float
        R, 0.01 to 1000.
    position : str
        A name from :func:`positions`.
    axis : {"z", "y"}, optional
        A cylinder's axis (ignored for a sphere).  ``"x"`` is refused: such a
        cylinder shows the hand only its end cap, which is not modelled.
    length : float, optional
        A cylinder's length (default :data:`DEFAULT_CYLINDER_LENGTH`); the
        position's offset along the axis must lie within half of it.

    Returns
    -------
    (numpy.ndarray, numpy.ndarray)
        ``(p, n)``, each shape (3,): the point relative to the centre (a
        cylinder's centre is the middle of its axis segment) and the unit outward
        normal there.  ``n[0] < 0`` always: the point faces the hand.
    """
    kind = _shape(shape)
    r = _radius(radius)
    dy, dz = front_offset(position, r)
    if kind == "sphere":
        p = np.array([-math.sqrt(max(r * r - dy * dy - dz * dz, 0.0)), dy, dz])
        return p, p / r
    ax = _axis(axis)
    half = _length(length) / 2.0
    if ax == "x":
        raise ArgumentError("axis", "x has no contact position: a cylinder along x points at "
                                    "the hand, which meets only its flat end cap, and the cylinder "
                                    "model (Equations (8)) has the lateral surface only; use y or z")
    along, across = (dz, dy) if ax == "z" else (dy, dz)
    if abs(along) > half:
        raise ArgumentError("position", f"{_position(position)!r} lies off the cylinder: its offset "
                                        f"{along:.4g} along the {ax} axis exceeds half the length "
                                        f"({half:g}); choose a position nearer 1 or a longer length")
    x = -math.sqrt(r * r - across * across)
    p = np.array([x, dy, dz])
    n = p.copy()
    n[1 if ax == "y" else 2] = 0.0
    return p, n / r


# ---------------------------------------------------------------------------
# Validation helpers
# ---------------------------------------------------------------------------


def _radius(radius) -> float:
    return check_real(radius, "radius", RADIUS_MIN, RADIUS_MAX)


def _length(length) -> float:
    return DEFAULT_CYLINDER_LENGTH if length is None else check_real(length, "length", LENGTH_MIN,
                                                                     LENGTH_MAX)


def _shape(shape) -> str:
    if not isinstance(shape, str) or shape not in SHAPES:
        raise ArgumentError("shape", f"must be sphere or cylinder, got {shown(shape)}")
    return shape


def _axis(axis) -> str:
    if not isinstance(axis, str) or axis not in ("x", "y", "z"):
        raise ArgumentError("axis", f"must be x, y or z, got {shown(axis)}")
    return axis


def _finger(finger) -> int:
    if isinstance(finger, (bool, np.bool_)) or not isinstance(finger, numbers.Integral) \
            or int(finger) not in (1, 2, 3):
        raise ArgumentError("finger", f"must be 1, 2 or 3, got {shown(finger)}")
    return int(finger)


def _case(case) -> Optional[str]:
    if case is None:
        return None
    if isinstance(case, str):
        for known in CASES:
            if case.strip().lower() == known.lower():
                return known
    raise ArgumentError("case", f"must be one of {', '.join(CASES)}, got {shown(case)}")


def _center(center) -> Optional[np.ndarray]:
    if center is None:
        return None
    message = f"must be three numbers X,Y,Z, got {clip(repr(center))}"
    if isinstance(center, (str, bytes)) or not isinstance(center, (Sequence, np.ndarray)):
        raise ArgumentError("center", message)
    items = list(center)
    if len(items) != 3 or any(isinstance(v, (bool, np.bool_)) or not isinstance(v, numbers.Real)
                              for v in items):
        raise ArgumentError("center", message)
    values = []
    for axis, v in zip("XYZ", items):
        try:
            values.append(check_real(v, "center", -CENTER_MAX, CENTER_MAX))
        except ArgumentError:
            raise ArgumentError("center", f"must have each coordinate from {-CENTER_MAX:g} to "
                                          f"{CENTER_MAX:g} (around the origin, where the wrist "
                                          f"starts), got {axis} = {shown(v)}") from None
    return np.array(values, dtype=float)


# ---------------------------------------------------------------------------
# Object terms
# ---------------------------------------------------------------------------


def object_term(shape, centre, radius, *, axis="z", length=None) -> list:
    """The Section 3.2 term of a sphere or an axis-aligned cylinder.

    Parameters
    ----------
    shape : {"sphere", "cylinder"}
    centre : array_like, shape (3,)
        The centre (a cylinder's: the middle of its axis segment).
    radius : float
    axis : {"x", "y", "z"}, optional
        A cylinder's axis.
    length : float, optional
        A cylinder's length (default :data:`DEFAULT_CYLINDER_LENGTH`).

    Returns
    -------
    list
        ``["sphere", [Xc, Yc, Zc, R]]``; or ``["cyl", [Xc, Yc, 0, R, Min, Max]]``
        (axis z; likewise for x and y: the zero marks the axis, Min and Max are
        along it), with the explicit tag ``["cyl", params, axis]`` when another
        slot is zero too and the plain term would be ambiguous (see
        :mod:`eos_bridge.sim`).
    """
    kind = _shape(shape)
    c = [float(v) for v in np.asarray(centre, dtype=float)]
    r = _radius(radius)
    if kind == "sphere":
        return ["sphere", [c[0], c[1], c[2], r]]
    ax = _axis(axis)
    i = "xyz".index(ax)
    half = _length(length) / 2.0
    slots = list(c)
    slots[i] = 0.0
    params = slots + [r, c[i] - half, c[i] + half]
    ambiguous = sum(1 for v in slots if v == 0.0) > 1
    return ["cyl", params, ax] if ambiguous else ["cyl", params]


@dataclass(frozen=True)
class _Part:
    """One object of a scene, relative to the primary's centre."""

    shape: str
    offset: np.ndarray
    radius: float
    axis: Optional[str] = None
    length: Optional[float] = None


def _parts(case: Optional[str], shape: str, r: float, axis: str, length: float) -> tuple:
    """The objects of a case (primary first) and the index of the touched one."""
    primary = _Part(shape, np.zeros(3), r, axis if shape == "cylinder" else None,
                    length if shape == "cylinder" else None)
    if case is None or case.endswith("-I"):
        return [primary], 0
    kind, number = case.split("-")
    s = SECONDARY_RADIUS
    if kind == "sphere":
        # a cylinder of radius s fused into a sphere of radius r
        root = math.sqrt(max(r * r - s * s, 0.0))  # the cylinder's end circle lies on the sphere
        radial = r + _PROTRUSION - root
        mid = root + radial / 2.0
        secondary = {
            "II": _Part("cylinder", np.array([mid, 0.0, 0.0]), s, "x", radial),       # behind
            "III": _Part("cylinder", np.array([0.0, mid, 0.0]), s, "y", radial),      # left (+y)
            "IV": _Part("cylinder", np.array([0.0, 0.0, r]), s, "y", _TOP_CYLINDER_LENGTH),
            "V": _Part("cylinder", np.array([-r, 0.0, 0.0]), s, "z", _FRONT_CYLINDER_LENGTH),
        }[number]
    else:
        # a sphere of radius s touching a standing cylinder of radius r, length L
        secondary = {
            "II": _Part("sphere", np.array([r + s, 0.0, 0.0]), s),                     # behind
            "III": _Part("sphere", np.array([0.0, r + s, 0.0]), s),                    # left (+y)
            "IV": _Part("sphere", np.array([0.0, 0.0, length / 2.0 + s]), s),          # on top
            "V": _Part("sphere", np.array([-(r + s), 0.0, 0.0]), s),                   # in front
        }[number]
    return [primary, secondary], (1 if number == "V" else 0)


# ---------------------------------------------------------------------------
# The scene
# ---------------------------------------------------------------------------


@dataclass(frozen=True)
class Scene:
    """The initial condition of Section 2.2.1: the objects, the open hand, one contact.

    Attributes
    ----------
    env : list
        The object terms (Section 3.2), the primary feature first.
    wrist : list of float
        The wrist centre ``[Wx, Wy, Wz]``.
    angles : dict
        ``{1: [...], 2: [...], 3: [...]}``: every finger open (:data:`OPEN_ANGLES`).
    finger : int
        The finger touching the object.
    position : str
        The contact position (a name from :func:`positions`).
    contact : list of float
        The contact point: the touching finger's fingertip, on the touched
        object's surface at ``position``.
    primary : int
        Index in ``env`` of the primary feature (the object to grasp; Section
        5.2.2); always 0.
    touched : int
        Index in ``env`` of the object the finger touches: the primary, except
        in cases ``sphere-V`` and ``cylinder-V``, where the finger touches the
        secondary feature in front (seed lines 3128-3131, 3208-3212, 3268).
    normal : list of float
        The touched object's outward unit normal at ``contact``.
    shape, radius, axis, length, case : the primary's description (``axis`` and
        ``length`` are None for a sphere; ``case`` None for a simple object).
    """

    env: list
    wrist: list
    angles: dict
    finger: int
    position: str
    contact: list
    primary: int = 0
    touched: int = 0
    normal: list = field(default_factory=list)
    shape: str = "sphere"
    radius: float = DEFAULT_RADIUS
    axis: Optional[str] = None
    length: Optional[float] = None
    case: Optional[str] = None

    def to_dict(self) -> dict:
        """The scene as a JSON-ready dict (``angles`` keyed by ``"1"``, ``"2"``, ``"3"``)."""
        return {
            "env": self.env, "wrist": self.wrist,
            "angles": {str(k): v for k, v in self.angles.items()},
            "finger": self.finger, "position": self.position, "contact": self.contact,
            "primary": self.primary, "touched": self.touched, "normal": self.normal,
            "shape": self.shape, "radius": self.radius, "axis": self.axis,
            "length": self.length, "case": self.case,
        }


def _open_tip(finger: int, wrist) -> np.ndarray:
    """The open finger's tip: its link-1 origin + (l1 + l2 + l3, 0, 0).

    Written out rather than through :func:`sim.fingertip`, whose cos/sin of 360
    degrees leave ~1e-14 of rounding; the two agree to that, far inside every
    contact tolerance, and the scene's numbers stay round.
    """
    reach = sum(sim.LINK_LENGTHS)
    return np.asarray(wrist, dtype=float) + np.asarray(sim.FINGER_ORIGINS[finger]) + [reach, 0.0, 0.0]


def _check_start(env: list, wrist: np.ndarray, finger: int, touched: int,
                 radius: float, position: str, allow_other_contacts: bool = False) -> None:
    """Refuse a start where the object meets the wrist or any link but the tip.

    With ``allow_other_contacts`` the other fingers' links may touch (a double
    contact from the start); the wrist and the touching finger's own links may not.
    """
    for i, term in enumerate(env):
        if sim.wrist_contact(wrist, sim.WRIST_RADIUS, term):
            raise ArgumentError(
                "radius", f"{radius:g} is too large for position {position!r}: the object "
                          f"{term!r} would start inside or touching the wrist (Equation (9)); "
                          f"choose a smaller radius or a position nearer 1")
    tip = sim.fingertip(finger, wrist, OPEN_ANGLES[finger])[3]  # as the simulation sees it
    for f in (1, 2, 3):
        contacts = sim.finger_contacts(f, wrist, OPEN_ANGLES[f], env)
        for link, found in enumerate(contacts.links, start=1):
            for index, point in found:
                allowed = (f == finger and link == 3 and index == touched
                           and float(np.linalg.norm(point - tip)) <= 1e-6)
                if allowed or (allow_other_contacts and f != finger):
                    continue
                hint = ("; the Python API's allow_other_contacts=True accepts this double "
                        "contact" if f != finger else "")
                raise ArgumentError(
                    "position", f"{position!r} does not fit: the object {env[index]!r} would "
                                f"start touching link {link} of finger {f} (Section 2.2.1: one "
                                f"finger touches the object); choose another position, a "
                                f"smaller radius or (a cylinder) another length{hint}")
    if abs(sim.surface_distance(tip, env[touched])) > 1e-9:  # pragma: no cover - a bug
        raise RuntimeError("the fingertip is not on the touched object's surface")
    found = [p for i, p in sim.finger_contacts(finger, wrist, OPEN_ANGLES[finger], env).links[2]
             if i == touched]
    if not found:  # pragma: no cover - a grazing contact the link test misses
        raise ArgumentError("position", f"{position!r}: the fingertip's contact is not detected")


def initial_scene(shape=None, radius=DEFAULT_RADIUS, axis="z", length=None, center=None,
                  case=None, finger=None, position="1", *, allow_other_contacts=False) -> Scene:
    """Build the initial condition of an episode (Section 2.2.1).

    Parameters
    ----------
    shape : {"sphere", "cylinder"}, optional
        The primary object's shape; default ``"sphere"``, or the case's.  Given
        together with ``case`` it must agree with it.
    radius : float, optional
        The primary object's radius, 0.01 to 1000 (default 30, the thesis's baseline).
    axis : {"z", "y", "x"}, optional
        A cylinder's axis (default ``"z"``, standing: Section 5.2.2 grasps a
        simple cylinder from the side, a Front Side Grasp).  ``"x"`` (pointing at
        the hand) has no contact position (see the module notes).  Composite
        cases need ``"z"``.  Ignored for a sphere.
    length : float, optional
        A cylinder's length, 0.01 to 10000 (default :data:`DEFAULT_CYLINDER_LENGTH`, 80),
        centred on its centre.  Ignored for a sphere.
    center : sequence of 3 numbers, optional
        Where to put the primary object's centre.  Default: the wrist is at the
        origin and the object is placed so the fingertip touches it; with
        ``center`` the object is put there and the wrist moved instead.  Each
        coordinate within 10000 of the origin.
    case : str, optional
        A composite object of Figures 33 and 36: ``"sphere-I"`` ... ``"sphere-V"``
        (a sphere with a cylinder: none, behind, on the left, on top, in front),
        ``"cylinder-I"`` ... ``"cylinder-V"`` (a cylinder with a sphere, likewise);
        see ``docs/contact-map.md``.
    finger : {1, 2, 3}, optional
        The finger in initial contact; default 3 (the thesis's baseline), or 2
        for a case (the finger of the composite-object experiments).
    position : str, optional
        The contact position on the touched object (default ``"1"``).
    allow_other_contacts : bool, optional
        Accept a start where the object also touches another finger's links
        (default False: Section 2.2.1 has one finger in contact).  With finger 2
        and a sphere of radius 30, positions 4f, 4g, 5f and 5g put finger 1's
        tip inside the sphere, and positions 4b, 4c, 5b, 5c do so for finger 1
        with finger 2: the positions of Table 10 that show a "double finger
        contact" (seed lines 3404-3411); see ``docs/contact-map.md``.

    Returns
    -------
    Scene

    Raises
    ------
    ArgumentError
        (a ``ValueError``) naming the bad argument: ``radius``/``length`` not a
        number in its range, an unknown ``shape``, ``case``, ``finger``, ``position`` or
        ``axis``, ``center`` not three numbers within range, a ``shape`` or ``axis`` that
        contradicts ``case``; ``radius`` when the object would start inside or
        touching the wrist; ``position`` when it would start touching another
        link than the touching fingertip, or when the position lies off a
        cylinder.

    Examples
    --------
    The baseline: finger 3's open tip at (120, 0, -40) touches a sphere of radius
    30 at its front pole.

    >>> s = initial_scene()
    >>> s.env, s.contact
    ([['sphere', [150.0, 0.0, -40.0, 30.0]]], [120.0, 0.0, -40.0])
    """
    the_case = _case(case)
    r = _radius(radius)
    if length is not None:
        _length(length)
    ax = _axis(axis)
    pos = _position(position)
    c = _center(center)
    if the_case is None:
        kind = "sphere" if shape is None else _shape(shape)
    else:
        case_shape = the_case.split("-")[0]
        kind = case_shape if shape is None else _shape(shape)
        if kind != case_shape:
            raise ArgumentError("shape", f"{shown(shape)} contradicts case {the_case!r}, whose primary "
                                         f"object is a {case_shape}")
        if kind == "cylinder" and ax != "z":
            raise ArgumentError("axis", f"must be z for case {the_case!r} (its placements are "
                                        f"defined for a standing cylinder), got {shown(axis)}")
    f = (_CASE_FINGER if the_case else _DEFAULT_FINGER) if finger is None else _finger(finger)
    L = _length(length) if kind == "cylinder" else None

    parts, touched = _parts(the_case, kind, r, ax, L if L is not None else DEFAULT_CYLINDER_LENGTH)
    hit = parts[touched]
    p_rel, normal = surface_point(hit.shape, hit.radius, pos, axis=hit.axis or "z",
                                  length=hit.length)
    if c is None:
        wrist = np.zeros(3)
        tip = _open_tip(f, wrist)
        primary_centre = (tip - p_rel) - hit.offset
    else:
        primary_centre = c
        contact = c + hit.offset + p_rel
        wrist = contact - (_open_tip(f, np.zeros(3)))
        tip = _open_tip(f, wrist)
    centres = [primary_centre + part.offset for part in parts]
    if c is None:
        centres[touched] = tip - p_rel  # the fewest roundings: the tip lies on the surface
    env = [object_term(part.shape, centre, part.radius, axis=part.axis or "z", length=part.length)
           for part, centre in zip(parts, centres)]
    if not isinstance(allow_other_contacts, (bool, np.bool_)):
        raise ArgumentError("allow_other_contacts", f"must be True or False, got "
                                                    f"{shown(allow_other_contacts)}")
    _check_start(env, wrist, f, touched, r, pos, bool(allow_other_contacts))
    return Scene(
        env=env,
        wrist=[float(v) for v in wrist],
        angles={k: [float(v) for v in a] for k, a in OPEN_ANGLES.items()},
        finger=f,
        position=pos,
        contact=[float(v) for v in tip],
        primary=0,
        touched=touched,
        normal=[float(v) + 0.0 for v in normal],
        shape=kind,
        radius=r,
        axis=ax if kind == "cylinder" else None,
        length=L,
        case=the_case,
    )
