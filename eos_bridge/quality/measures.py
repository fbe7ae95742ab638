"""Independent quality measures of a three-finger tip grasp (design.md §9).

The thesis accepts a grasp by its own active-closure test (Section 4.4,
Equations (19)-(22), :func:`eos_bridge.sim.active_closure`) on the EP1
*estimate*.  This module measures the final grasp on the *true* object, by the
criteria of the grasping literature that seed 003 (the ISRM 2017 proceedings,
chapter 1) uses, so that a reader can check the thesis's verdict:

* :func:`grasp_matrix` -- the grasp matrix G (6 x 9) of three hard-finger point
  contacts, ``w = G f`` (seed 003, Eq. 1.9); its smallest singular value; and the
  wrench-ellipsoid criterion ``Cr = det(G G^T)`` exactly as seed 003 defines it
  (its Eq. 1.10).  ``det(G G^T)`` is the *squared* volume of the ellipsoid
  ``{G f : |f| <= 1}`` up to the unit ball's volume; the volume proper is its
  square root, ``sqrt(det(G G^T))``.  Both are reported, named ``cr_det`` and
  ``ellipsoid_volume``; both come from the identity of :func:`wrench_ellipsoid`.
* :func:`ferrari_canny` -- the Ferrari-Canny epsilon: the radius of the largest
  ball about the origin inside the convex hull of the friction-cone edge
  wrenches (``scipy.spatial.ConvexHull``), each cone a pyramid of ``edges``
  edges with unit normal component (Ferrari and Canny's L1 measure: the sum of
  the normal forces is at most 1).  0 when the origin is not strictly inside
  (no force closure).
* :func:`lp_closure` -- an independent force-closure test by linear
  programming (``scipy.optimize.linprog``): contact forces inside the same
  pyramids resist every wrench (the edge wrenches span the wrench space and a
  strictly positive combination of them is zero: one LP).  True exactly when
  epsilon > 0 (a property test).
* :func:`li_angle` -- seed 003's force-closure angle test for three contacts
  (the Li algorithm, its Eq. 1.8): the grasp plane through the three contacts
  cuts each friction cone in a planar sector; the grasp is force closure when
  the planar grasp of those sectors is, i.e. when some point of the grasp
  triangle lies inside all three sectors (the three internal forces meet
  there).  ``alpha_min`` is the largest angle by which every sector may be
  narrowed and still hold such a point; force closure is ``alpha_min > 0``.
* :func:`grasp_quality` -- all of the above, plus the thesis's own test on the
  estimate and on the true object, as the JSON block ``final.quality``.

Conventions
-----------
* Contacts are hard-finger point contacts with Coulomb friction mu (the run's
  ``mu``); the force at a contact is ``f = f_n n + f_t1 t1 + f_t2 t2`` with
  ``n`` the inward surface normal of the true object and
  ``|f_t| <= mu f_n``.
* Wrenches are ``[f, (p - c) x f / rho]``: torques are taken about the object's
  centre ``c`` (a sphere's centre; a cylinder's axis point midway between its
  ends) and divided by **the object's radius rho = r** (the torque scale), so
  that force and torque have the same unit and the measures do not depend on
  the thesis's length unit.

Degenerate grasps and accuracy
------------------------------
* **Degenerate grasp.**  Three contacts on one line, or two that (nearly)
  coincide, resist no torque about that line: no closure, and G has rank 5.  The
  module decides it once, on the grasp triangle, in plain floating point (the
  same operations on every machine): the triangle is degenerate when its height
  over its longest side, ``2 A / L^2``, is at most :data:`DEGENERATE_HEIGHT`
  (1e-9; a triangle of 60 mm sides is then within 60 pm of a line).  A degenerate
  grasp has ``epsilon``, ``sigma_min``, ``cr_det`` and ``ellipsoid_volume``
  exactly 0, no closure by the LP or by Li's test, and ``degenerate`` says why;
  so no measure is the rounding noise of a rank-5 matrix (which is 0 on one
  processor and 3e-14 on another).
* **Thresholds of the hull.**  An epsilon at most :data:`EPSILON_FLOOR` (1e-12,
  in units of the unit normal force) is 0; the wrenches' rank is taken with
  tolerance :data:`RANK_TOL` (1e-9) of their largest entry; Li's planar grasp is
  closure at alpha = 0 when the origin is more than 1e-12 inside its hull, and
  ``alpha_min`` is the root of the origin's signed distance from that hull
  (``scipy.optimize.brentq``, to about 1e-15 rad), or the whole narrowest sector
  if closure holds to within 1e-9 of it.
* **Across machines** (another SIMD loop or BLAS kernel): the verdicts (LP, Li,
  thesis, degenerate) are the same unless a value lies within about 1e-14 of one
  of these thresholds; the figures agree to about 1e-12 absolute (every measure is
  O(1) in these units) and so within 1e-9 relative wherever the grasp triangle's
  height ratio is above 1e-6 (the hand's grasps are far from that: 0.47 and more
  on 27 grasped episodes of both shapes, three radii and fingers).  The tests
  hold the module to values derived by hand (``tests/test_quality.py``) and to
  independent computations within these tolerances
  (``tests/test_quality_tolerance.py``), never to one machine's bits.

scipy is imported by the four functions that call it, on first use: at the top it would
add half a second to the start of every ``eos`` command, which imports this room.
"""

from __future__ import annotations

import math
from typing import NamedTuple, Optional

import numpy as np

from .. import sim

__all__ = [
    "DEFAULT_EDGES",
    "DEGENERATE_HEIGHT",
    "EPSILON_FLOOR",
    "RANK_TOL",
    "contact_normals",
    "object_frame",
    "GraspTriangle",
    "grasp_triangle",
    "grasp_matrix",
    "wrench_ellipsoid",
    "edge_wrenches",
    "ferrari_canny",
    "lp_closure",
    "li_angle",
    "thesis_test",
    "grasped_object",
    "grasp_quality",
    "final_grasp",
    "final_quality",
]

#: Assumed: edges of the pyramid that stands for each friction cone (a parameter
#: of :func:`ferrari_canny`); 8 keeps the pyramid within 8 % of the cone.
DEFAULT_EDGES = 8

#: Assumed: the grasp triangle is degenerate (collinear contacts, or two that nearly
#: coincide) when its height over its longest side is at most this; far above the
#: rounding of the triangle's area (about 1e-16 of L^2) and far below any grasp the
#: hand makes (its fingertips are millimetres apart).
DEGENERATE_HEIGHT = 1e-9

#: Assumed: an epsilon at most this (unit normal force) is 0, the origin on the
#: hull's boundary within qhull's rounding (about 1e-15 here).
EPSILON_FLOOR = 1e-12

#: Assumed: relative tolerance (of the largest entry) of the wrenches' rank.
RANK_TOL = 1e-9

#: Assumed: margin of the origin inside Li's planar hull (its points are O(1))
#: below which the planar grasp is not closure at alpha = 0.
_PLANAR_FLOOR = 1e-12

#: Li's alpha_min is the whole narrowest sector when the planar grasp is still
#: closure with every sector narrowed by this fraction of it less than that.
_WHOLE_SECTOR = 1e-9

#: Li's alpha_min counts as closure above this many degrees (the root is good to
#: about 1e-13 degrees).
_LI_MIN_DEG = 1e-6


def _points(contacts) -> np.ndarray:
    pts = np.asarray(contacts, dtype=float)
    if pts.shape != (3, 3) or not np.all(np.isfinite(pts)):
        raise ValueError(f"contacts must be three finite points (3 x 3), got {contacts!r}")
    return pts


def _mu(mu) -> float:
    if isinstance(mu, bool) or not isinstance(mu, (int, float, np.floating, np.integer)) \
            or not math.isfinite(float(mu)) or float(mu) < 0:
        raise ValueError(f"mu must be a finite number >= 0, got {mu!r}")
    return float(mu)


def _edges(edges) -> int:
    if isinstance(edges, bool) or not isinstance(edges, (int, np.integer)) or int(edges) < 3:
        raise ValueError(f"edges must be an integer >= 3, got {edges!r}")
    return int(edges)


def object_frame(obj) -> tuple:
    """The torque reference and scale of an object term: ``(centre, rho)``.

    A sphere's centre; a cylinder's axis point midway between its ends.  ``rho``
    is the object's radius (the torque scale of every measure here).
    """
    s = sim._parse_object(obj)
    centre = np.array(s.centre, dtype=float)
    if s.axis >= 0:
        centre[s.axis] = 0.5 * (s.lo + s.hi)
    return centre, float(s.radius)


def contact_normals(contacts, obj) -> np.ndarray:
    """Inward unit normals (3, 3) of the object at the contacts (rows)."""
    pts = _points(contacts)
    return np.stack([-np.asarray(sim.surface_normal(p, obj), dtype=float) for p in pts])


class GraspTriangle(NamedTuple):
    """The triangle of three contacts (:func:`grasp_triangle`)."""

    area: float            # A
    longest: float         # L, its longest side
    sides2: float          # a^2 + b^2 + c^2
    height_ratio: float    # 2 A / L^2 (0 if the three points coincide)
    normal: Optional[tuple]  # unit normal of (p2 - p1) x (p3 - p1); None if degenerate
    degenerate: Optional[str]  # why, or None


def grasp_triangle(contacts) -> GraspTriangle:
    """The grasp triangle of three contacts and whether it is degenerate.

    In plain Python floats, so that the decision is the same on every machine.
    The area comes from the cross product of the two sides that meet opposite the
    longest one (the best conditioned pair); the triangle is degenerate when
    ``2 A / L^2 <= DEGENERATE_HEIGHT``: the contacts are on one line, or two of
    them coincide (then ``2 A <= d L`` with d their distance).
    """
    p = [tuple(float(v) for v in row) for row in _points(contacts)]
    opposite = [_dist2(p[1], p[2]), _dist2(p[2], p[0]), _dist2(p[0], p[1])]
    i = max(range(3), key=opposite.__getitem__)  # the vertex opposite the longest side
    o, b, c = p[i], p[(i + 1) % 3], p[(i + 2) % 3]  # a cyclic shift keeps the orientation
    u = (b[0] - o[0], b[1] - o[1], b[2] - o[2])
    v = (c[0] - o[0], c[1] - o[1], c[2] - o[2])
    n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
    area2 = math.sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2])
    longest2 = opposite[i]
    ratio = area2 / longest2 if longest2 > 0 else 0.0
    why = None
    if not ratio > DEGENERATE_HEIGHT:
        why = (f"the contacts are collinear or two of them coincide: the grasp triangle's "
               f"height is {ratio:.3g} of its longest side (at most {DEGENERATE_HEIGHT:g})")
    normal = None if why else (n[0] / area2, n[1] / area2, n[2] / area2)
    return GraspTriangle(0.5 * area2, math.sqrt(longest2), sum(opposite), ratio, normal, why)


def _dist2(a, b) -> float:
    dx, dy, dz = a[0] - b[0], a[1] - b[1], a[2] - b[2]
    return dx * dx + dy * dy + dz * dz


def _unit_rows(normals) -> np.ndarray:
    rows = np.asarray(normals, dtype=float).reshape(3, 3)
    return rows / np.sqrt((rows * rows).sum(axis=1))[:, None]


def _tangents(n) -> tuple:
    """Two unit tangents (numpy arrays) orthogonal to the unit normal ``n`` and to
    each other."""
    n = np.asarray(n, dtype=float)
    helper = np.array([1.0, 0.0, 0.0]) if abs(n[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    t1 = np.cross(n, helper)
    t1 /= math.sqrt(float(t1 @ t1))
    return t1, np.cross(n, t1)


def grasp_matrix(contacts, normals, centre, rho) -> np.ndarray:
    """The grasp matrix G (6 x 9) of three hard-finger point contacts.

    Column block i maps contact i's force in its frame ``(n_i, t1_i, t2_i)`` to
    the object wrench ``[f, (p_i - c) x f / rho]``.  ``G G^T`` (and so the
    singular values and ``det(G G^T)``) does not depend on the tangents chosen,
    nor on the normals: each frame is orthonormal.
    """
    pts = _points(contacts)
    nrm = _unit_rows(normals)
    c = np.asarray(centre, dtype=float).reshape(3)
    g = np.empty((6, 9))
    for i in range(3):
        frame = np.column_stack((nrm[i],) + _tangents(nrm[i]))
        r = (pts[i] - c) / rho
        g[:3, 3 * i:3 * i + 3] = frame
        g[3:, 3 * i:3 * i + 3] = np.cross(r, frame.T).T
    return g


def wrench_ellipsoid(contacts, rho) -> tuple:
    """Seed 003's ``Cr = det(G G^T)`` and the ellipsoid's volume ``sqrt(Cr)``.

    With orthonormal contact frames ``G G^T = [[3 I, -[s]x], [[s]x, D]]`` with
    ``r_i = (p_i - c) / rho``, ``s = sum r_i`` and ``D = sum (|r_i|^2 I - r_i r_i^T)``,
    so ``det(G G^T) = 27 det(J)``, J the Schur complement ``D - (|s|^2 I - s s^T) / 3``:
    the inertia tensor of unit masses at the r_i about their centroid.  For three
    points in a plane its eigenvalues are m1, m2 and m1 + m2 (m the in-plane second
    moments), with ``m1 m2 = 4 A^2 / (3 rho^4)`` and ``m1 + m2 = (a^2 + b^2 + c^2) /
    (3 rho^2)``.  Hence ::

        det(G G^T) = 12 A^2 (a^2 + b^2 + c^2) / rho^6

    (A the grasp triangle's area, a, b, c its sides).  Computed so, it keeps its
    digits as the triangle flattens, where an LU factorisation of G G^T (error
    about 1e-15 of its largest entry, to the fifth power) loses them all; 0 for a
    degenerate triangle (:func:`grasp_triangle`).
    """
    tri = grasp_triangle(contacts)
    if tri.degenerate:
        return 0.0, 0.0
    cr = 12.0 * tri.area ** 2 * tri.sides2 / rho ** 6
    return cr, math.sqrt(cr)


def edge_wrenches(contacts, normals, centre, rho, mu, edges=DEFAULT_EDGES) -> np.ndarray:
    """The wrenches (3 * edges, 6) of the friction pyramids' edges.

    Edge k of contact i is the force ``n_i + mu (cos a_k t1_i + sin a_k t2_i)``,
    ``a_k = 2 pi k / edges`` (unit normal component), and its wrench is
    ``[f, (p_i - c) x f / rho]``.
    """
    pts = _points(contacts)
    mu = _mu(mu)
    m = _edges(edges)
    nrm = _unit_rows(normals)
    c = np.asarray(centre, dtype=float).reshape(3)
    cos = np.array([math.cos(2.0 * math.pi * k / m) for k in range(m)])[:, None]
    sin = np.array([math.sin(2.0 * math.pi * k / m) for k in range(m)])[:, None]
    rows = []
    for i in range(3):
        t1, t2 = _tangents(nrm[i])
        f = nrm[i] + mu * (cos * t1 + sin * t2)
        rows.append(np.hstack([f, np.cross((pts[i] - c) / rho, f)]))
    return np.vstack(rows)


def _full_rank(w: np.ndarray) -> bool:
    return bool(np.linalg.matrix_rank(w, tol=RANK_TOL * max(1.0, float(np.abs(w).max()))) == 6)


def ferrari_canny(wrenches) -> float:
    """The Ferrari-Canny epsilon of a set of wrenches (N, 6).

    The radius of the largest ball about the origin inside their convex hull
    (``scipy.spatial.ConvexHull``); 0 if the hull is flat (rank below 6 with
    tolerance :data:`RANK_TOL`, e.g. mu = 0 or collinear contacts) or if the
    origin is not inside it by more than :data:`EPSILON_FLOOR`.
    """
    from scipy.spatial import ConvexHull, QhullError  # on first use (docstring)

    w = np.asarray(wrenches, dtype=float)
    if w.ndim != 2 or w.shape[1] != 6:
        raise ValueError(f"wrenches must have shape (N, 6), got {w.shape}")
    if w.shape[0] < 7 or not _full_rank(w):
        return 0.0
    try:
        hull = ConvexHull(w)
    except QhullError:
        return 0.0
    eps = float(-hull.equations[:, -1].max())  # unit facet normals: n . x + offset <= 0 inside
    return eps if eps > EPSILON_FLOOR else 0.0


def lp_closure(wrenches) -> bool:
    """True if forces in the pyramids resist every wrench: one LP (``linprog``).

    The edge wrenches ``w_i`` positively span the wrench space (force closure:
    every wrench, and so each of the 12 unit wrenches ``+-e_k``, is a
    non-negative combination of them) exactly when they span it (rank 6) and
    some strictly positive combination of them is zero (Goldman and Tucker's
    theorem of the alternative): find ``lam >= 1`` with ``W^T lam = 0``
    (``scipy.optimize.linprog``, HiGHS).  One LP gives the same verdict as the
    12 LPs ``W^T lam = +-e_k, lam >= 0`` (a test checks it).
    """
    from scipy.optimize import linprog  # on first use (docstring)

    w = np.asarray(wrenches, dtype=float)
    if w.ndim != 2 or w.shape[1] != 6:
        raise ValueError(f"wrenches must have shape (N, 6), got {w.shape}")
    n = w.shape[0]
    if n < 7 or not _full_rank(w):
        return False
    res = linprog(np.zeros(n), A_eq=w.T, b_eq=np.zeros(6), bounds=(1.0, None), method="highs")
    return res.status == 0


def _hull_margin(points) -> float:
    """The origin's signed distance from the boundary of the convex hull of
    ``points`` (N, d): positive inside; 0 if the points span no full-dimensional
    hull (nothing is inside it; the limit of a hull that flattens)."""
    from scipy.spatial import ConvexHull, QhullError  # on first use (docstring)

    try:
        hull = ConvexHull(np.asarray(points, dtype=float))
    except QhullError:
        return 0.0
    return float(-hull.equations[:, -1].max())


def li_angle(contacts, normals, mu) -> dict:
    """Seed 003's force-closure angle (the Li algorithm) for three contacts.

    Returns
    -------
    dict
        ``alpha_min_deg``: the margin in degrees (None if the grasp triangle is
        degenerate or the grasp plane misses a friction cone); ``sector_deg``: the
        half-angles of the three planar sectors (None where the plane misses the
        cone); ``force_closure``: ``alpha_min > 0`` (above 1e-6 degrees);
        ``reason`` when it fails.

    Notes
    -----
    The grasp plane (through the three contacts, unit normal g) cuts contact
    i's friction cone (half-angle ``theta = atan mu`` about the inward normal
    n_i) in a sector about n_i's projection, of half-angle ``phi_i`` with
    ``cos theta = cos beta_i cos phi_i``, ``beta_i = asin |g . n_i|``; none if
    ``beta_i >= theta``.  Three forces in equilibrium are coplanar, in the
    plane of the three contacts, so the grasp is force closure when the planar
    grasp of the sectors is: the origin lies strictly inside the convex hull of
    the six planar edge wrenches ``(b, x_i x b / rho)``.  Narrowing every
    sector's half-angle to ``phi_i - alpha`` shrinks their positive span, so
    closure holds below one alpha and fails above it: ``alpha_min`` is that
    alpha, the root of the origin's signed distance from the hull
    (``scipy.optimize.brentq``), and at most ``min phi_i`` (that, if closure holds
    to within 1e-9 of it).
    """
    from scipy.optimize import brentq  # on first use (docstring)

    pts = _points(contacts)
    mu = _mu(mu)
    nrm = _unit_rows(normals)
    tri = grasp_triangle(pts)
    if tri.degenerate:
        return {"alpha_min_deg": None, "sector_deg": None, "force_closure": False,
                "reason": tri.degenerate + ": no grasp plane"}
    g = np.array(tri.normal)
    theta = math.atan(mu)
    e1 = pts[1] - pts[0]
    e1 /= math.sqrt(float(e1 @ e1))
    e2 = np.cross(g, e1)
    xy = np.column_stack([(pts - pts[0]) @ e1, (pts - pts[0]) @ e2])
    axes, phis = [], []
    for n in nrm:
        beta = math.asin(min(1.0, abs(float(n @ g))))
        if beta >= theta:
            phis.append(None)
            axes.append(None)
            continue
        phis.append(math.acos(min(1.0, math.cos(theta) / math.cos(beta))))
        u = np.array([n @ e1, n @ e2])
        axes.append(u / math.hypot(u[0], u[1]))
    sector_deg = [None if p is None else math.degrees(p) for p in phis]
    if any(p is None for p in phis):
        return {"alpha_min_deg": None, "sector_deg": sector_deg, "force_closure": False,
                "reason": "the grasp plane misses a friction cone"}
    centred = xy - xy.mean(axis=0)
    centred /= np.sqrt((centred * centred).sum(axis=1)).max()

    def margin(alpha: float) -> float:
        """The origin's margin inside the planar hull, every sector narrowed by alpha."""
        rows = []
        for phi, (u0, u1), (x0, x1) in zip(phis, axes, centred):
            psi = max(phi - alpha, 0.0)
            for side in (1.0, -1.0):
                c, s_ = math.cos(side * psi), math.sin(side * psi)
                b0, b1 = c * u0 - s_ * u1, s_ * u0 + c * u1  # an edge of the sector
                rows.append((b0, b1, x0 * b1 - x1 * b0))
        return _hull_margin(rows)

    top = min(phis)
    if not margin(0.0) > _PLANAR_FLOOR:
        return {"alpha_min_deg": 0.0, "sector_deg": sector_deg, "force_closure": False,
                "reason": "the planar grasp of the three sectors is not force closure"}
    # at alpha = top the narrowest sector is a ray (three rays: a flat hull, undecided);
    # closure within _WHOLE_SECTOR of it is closure of the whole sector
    near_top = top * (1.0 - _WHOLE_SECTOR)
    alpha = top if margin(near_top) > 0 else brentq(margin, 0.0, near_top, xtol=1e-15)
    alpha_deg = math.degrees(alpha)
    return {"alpha_min_deg": alpha_deg, "sector_deg": sector_deg,
            "force_closure": alpha_deg > _LI_MIN_DEG}


def thesis_test(contacts, obj, mu) -> dict:
    """The thesis's active-closure test (19)(22) on an object term, as JSON."""
    s = sim._parse_object(obj)
    axis = None if s.axis < 0 else "xyz"[s.axis]
    centre, radius = object_frame(obj)
    ac = sim.active_closure(contacts, centre, radius, mu, axis=axis)
    angles = None if not ac.non_collinear else [float(a) for a in ac.angles]
    return {"grasp_triangle_deg": angles,
            "plane_offset": None if math.isnan(ac.plane_offset) else float(ac.plane_offset),
            "plane_offset_max": float(ac.plane_offset_max),
            "angles_ok": bool(ac.angles_ok), "offset_ok": bool(ac.offset_ok),
            "active_closure": bool(ac.closure)}


def grasped_object(contacts, objects) -> tuple:
    """The object the three contacts touch: ``(index, term, worst distance)``.

    The object whose surface is nearest to all three contacts (smallest largest
    distance), so that a composite scene is measured on the part grasped.
    """
    pts = _points(contacts)
    best = None
    for k, obj in enumerate(objects):
        worst = max(abs(sim.surface_distance(p, obj)) for p in pts)
        if best is None or worst < best[2]:
            best = (k, obj, worst)
    if best is None:
        raise ValueError("objects is empty")
    return best


def estimate_term(shape: dict) -> list:
    """An object term of an estimated shape (``{"shape", "params"}``), or ValueError."""
    params = list(shape["params"])
    if shape["shape"] == "sphere":
        return ["sphere", [float(v) for v in params[:4]]]
    if shape["shape"] == "cylinder":
        x, y, z, r, axis = params[:5]
        centre = [float(x), float(y), float(z)]
        k = "xyz".index(str(axis))
        centre[k] = 0.0
        return ["cyl", centre + [float(r), -1e9, 1e9], str(axis)]
    raise ValueError(f"no object term for an estimated {shape['shape']}")


def grasp_quality(contacts, obj, mu, *, edges=DEFAULT_EDGES, estimate: Optional[list] = None
                  ) -> dict:
    """Every measure of a three-contact grasp of the true object ``obj``.

    Parameters
    ----------
    contacts : array_like (3, 3)
        The fingertip contacts of fingers 1, 2, 3.
    obj : sequence
        The true object term (Section 3.2) at the end of the run.
    mu : float
        Coefficient of friction.
    edges : int
        Edges of each friction pyramid (>= 3).
    estimate : sequence, optional
        The object term of the shape the thesis's test used.

    Returns
    -------
    dict
        ``epsilon``, ``force_closure_lp``, ``grasp_matrix`` (6 x 9 rows),
        ``sigma_min``, ``cr_det`` (det(G G^T), seed 003's Cr), ``ellipsoid_volume``
        (its square root), ``degenerate`` (None, or why the grasp triangle is
        degenerate: then every measure is 0 and no test finds closure), ``li``
        (:func:`li_angle`), ``thesis_true`` and ``thesis_estimate``
        (:func:`thesis_test`), and the conventions used.
    """
    pts = _points(contacts)
    mu = _mu(mu)
    m = _edges(edges)
    centre, rho = object_frame(obj)
    normals = contact_normals(pts, obj)
    tri = grasp_triangle(pts)
    g = grasp_matrix(pts, normals, centre, rho)
    cr, volume = wrench_ellipsoid(pts, rho)
    if tri.degenerate:  # no closure, rank 5: defined answers, not rounding noise
        epsilon, closure_lp, sigma_min = 0.0, False, 0.0
    else:
        w = edge_wrenches(pts, normals, centre, rho, mu, m)
        epsilon, closure_lp = ferrari_canny(w), lp_closure(w)
        sigma_min = float(np.linalg.svd(g, compute_uv=False)[-1])
    out = {
        "epsilon": epsilon,
        "force_closure_lp": closure_lp,
        "sigma_min": sigma_min,
        "cr_det": cr,
        "ellipsoid_volume": volume,
        "degenerate": tri.degenerate,
        "li": li_angle(pts, normals, mu),
        "thesis_true": thesis_test(pts, obj, mu),
        "thesis_estimate": None if estimate is None else thesis_test(pts, estimate, mu),
        "grasp_matrix": [[float(v) for v in row] for row in g],
        "mu": mu,
        "cone_edges": m,
        "torque_reference": [float(v) for v in centre],
        "torque_scale": rho,
        "contact_model": "hard finger (point contact with Coulomb friction)",
    }
    return out


def final_grasp(final: dict) -> Optional[tuple]:
    """``(contacts (3, 3), object index, object term, gap)`` of a run's ``final``
    block: one fingertip contact per finger 1, 2, 3 and the object they touch
    (:func:`grasped_object`); None without three fingertip contacts or objects."""
    contacts = {}
    for c in final.get("contacts") or []:
        if c.get("tip") and c.get("finger") in (1, 2, 3) and c["finger"] not in contacts:
            contacts[c["finger"]] = [float(v) for v in c["point"]]
    objects = final.get("objects")
    if sorted(contacts) != [1, 2, 3] or not objects:
        return None
    pts = np.array([contacts[1], contacts[2], contacts[3]])
    index, obj, gap = grasped_object(pts, objects)
    return pts, index, obj, gap


def final_quality(final: dict, mu, *, edges=DEFAULT_EDGES) -> Optional[dict]:
    """``final.quality`` of a run's ``final`` block, or None without a tip grasp.

    Uses ``final["contacts"]`` (one fingertip contact per finger 1, 2, 3),
    ``final["objects"]`` (the true objects at the end of the run; the grasped one
    by :func:`grasped_object`) and ``final["estimated"]`` (the shape the thesis's
    test used).  Without three fingertip contacts there is no grasp to measure.
    """
    grasp = final_grasp(final)
    if grasp is None:
        return None
    pts, index, obj, gap = grasp
    estimate = None
    if final.get("estimated"):
        try:
            estimate = estimate_term(final["estimated"])
        except (ValueError, KeyError, TypeError):
            estimate = None
    out = grasp_quality(pts, obj, mu, edges=edges, estimate=estimate)
    out["object_index"] = int(index)
    out["contact_gap"] = float(gap)
    return out
