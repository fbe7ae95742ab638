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
  ``ellipsoid_volume``.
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
"""

from __future__ import annotations

import math
from functools import lru_cache
from typing import Optional, Sequence

import numpy as np

from . import sim

__all__ = [
    "DEFAULT_EDGES",
    "contact_normals",
    "object_frame",
    "grasp_matrix",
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
    return np.stack([-sim.surface_normal(p, obj) for p in pts])


def _tangents(n) -> tuple:
    """Two unit tangents orthogonal to the unit normal ``n`` and to each other.

    On plain floats (3-tuples), with numpy's roundings (:func:`eos_bridge.sim._norm`;
    a cross product is the same products and differences in numpy).
    """
    helper = (1.0, 0.0, 0.0) if abs(n[0]) < 0.9 else (0.0, 1.0, 0.0)
    t1 = sim._cross(n, helper)
    norm = sim._norm(t1)
    t1 = (t1[0] / norm, t1[1] / norm, t1[2] / norm)
    return t1, sim._cross(n, t1)


def _unit_rows(normals) -> list:
    """The three normals as unit 3-tuples, each divided by its numpy norm."""
    rows = np.asarray(normals, dtype=float).reshape(3, 3).tolist()
    return [tuple(x / sim._norm(v) for x in v) for v in rows]


@lru_cache(maxsize=16)
def _cone_directions(m: int) -> tuple:
    """``(cos a_k, sin a_k)`` of the pyramid's edges ``a_k = 2 pi k / m``, numpy's values."""
    angles = 2.0 * math.pi * np.arange(m) / m
    return tuple(zip(np.cos(angles).tolist(), np.sin(angles).tolist()))


def grasp_matrix(contacts, normals, centre, rho) -> np.ndarray:
    """The grasp matrix G (6 x 9) of three hard-finger point contacts.

    Column block i maps contact i's force in its frame ``(n_i, t1_i, t2_i)`` to
    the object wrench ``[f, (p_i - c) x f / rho]``.  ``G G^T`` (and so the
    singular values and ``det(G G^T)``) does not depend on the tangents chosen.
    """
    pts = _points(contacts).tolist()
    c0, c1, c2 = np.asarray(centre, dtype=float).reshape(3).tolist()
    columns = []
    for p, n in zip(pts, _unit_rows(normals)):
        t1, t2 = _tangents(n)
        r = ((p[0] - c0) / rho, (p[1] - c1) / rho, (p[2] - c2) / rho)
        for e in (n, t1, t2):
            columns.append(e + sim._cross(r, e))
    return np.array(columns).T


def edge_wrenches(contacts, normals, centre, rho, mu, edges=DEFAULT_EDGES) -> np.ndarray:
    """The wrenches (3 * edges, 6) of the friction pyramids' edges.

    Edge k of contact i is the force ``n_i + mu (cos a_k t1_i + sin a_k t2_i)``,
    ``a_k = 2 pi k / edges`` (unit normal component), and its wrench is
    ``[f, (p_i - c) x f / rho]``.
    """
    pts = _points(contacts)
    mu = _mu(mu)
    m = _edges(edges)
    c0, c1, c2 = np.asarray(centre, dtype=float).reshape(3).tolist()
    directions = _cone_directions(m)
    rows = []
    for p, n in zip(pts.tolist(), _unit_rows(normals)):
        n0, n1, n2 = n
        (u0, u1, u2), (v0, v1, v2) = _tangents(n)
        r = ((p[0] - c0) / rho, (p[1] - c1) / rho, (p[2] - c2) / rho)
        for ck, sk in directions:
            f = (n0 + mu * (ck * u0 + sk * v0), n1 + mu * (ck * u1 + sk * v1),
                 n2 + mu * (ck * u2 + sk * v2))
            rows.append(f + sim._cross(r, f))
    return np.array(rows)


def ferrari_canny(wrenches) -> float:
    """The Ferrari-Canny epsilon of a set of wrenches (N, 6).

    The radius of the largest ball about the origin inside their convex hull
    (``scipy.spatial.ConvexHull``); 0 if the hull is flat (fewer than six
    independent wrenches, e.g. mu = 0 or collinear contacts) or if the origin is
    not strictly inside it.
    """
    from scipy.spatial import ConvexHull
    from scipy.spatial import QhullError

    w = np.asarray(wrenches, dtype=float)
    if w.ndim != 2 or w.shape[1] != 6:
        raise ValueError(f"wrenches must have shape (N, 6), got {w.shape}")
    if w.shape[0] < 7 or np.linalg.matrix_rank(w, tol=1e-9 * max(1.0, np.abs(w).max())) < 6:
        return 0.0
    try:
        hull = ConvexHull(w)
    except QhullError:
        return 0.0
    offsets = -hull.equations[:, -1]  # unit facet normals: n . x + offset <= 0 inside
    eps = float(offsets.min())
    return eps if eps > 1e-12 else 0.0


def lp_closure(wrenches) -> bool:
    """True if forces in the pyramids resist every wrench: one LP (``linprog``).

    The edge wrenches ``w_i`` positively span the wrench space (force closure:
    every wrench, and so each of the 12 unit wrenches ``+-e_k``, is a
    non-negative combination of them) exactly when they span it (rank 6) and
    some strictly positive combination of them is zero (Goldman and Tucker's
    theorem of the alternative): find ``lam >= 1`` with ``W^T lam = 0``
    (``scipy.optimize.linprog``, HiGHS).  One LP gives the same verdict as the
    12 LPs ``W^T lam = +-e_k, lam >= 0`` (checked on 1,500 random sphere and
    cylinder grasps, 437 of them closure) at about a sixth of the cost.
    """
    from scipy.optimize import linprog

    w = np.asarray(wrenches, dtype=float)
    if w.ndim != 2 or w.shape[1] != 6:
        raise ValueError(f"wrenches must have shape (N, 6), got {w.shape}")
    n = w.shape[0]
    if n < 7 or np.linalg.matrix_rank(w, tol=1e-9 * max(1.0, np.abs(w).max())) < 6:
        return False
    res = linprog(np.zeros(n), A_eq=w.T, b_eq=np.zeros(6), bounds=(1.0, None), method="highs")
    return res.status == 0


def _plane(pts: np.ndarray) -> Optional[np.ndarray]:
    g = np.cross(pts[1] - pts[0], pts[2] - pts[0])
    norm = float(np.linalg.norm(g))
    if sim._triangle(pts.tolist())[0] is not None or norm == 0.0:
        return None
    return g / norm


def li_angle(contacts, normals, mu) -> dict:
    """Seed 003's force-closure angle (the Li algorithm) for three contacts.

    Returns
    -------
    dict
        ``alpha_min_deg``: the margin in degrees (None if the contacts are
        collinear or the grasp plane misses a friction cone); ``sector_deg``: the
        half-angles of the three planar sectors (None where the plane misses the
        cone); ``force_closure``: ``alpha_min > 0``; ``reason`` when it fails.

    Notes
    -----
    The grasp plane (through the three contacts, unit normal g) cuts contact
    i's friction cone (half-angle ``theta = atan mu`` about the inward normal
    n_i) in a sector about n_i's projection, of half-angle ``phi_i`` with
    ``cos theta = cos beta_i cos phi_i``, ``beta_i = asin |g . n_i|``; none if
    ``beta_i >= theta``.  Three forces in equilibrium are coplanar, in the
    plane of the three contacts, so the grasp is force closure when the planar
    grasp of the sectors is: the origin lies strictly inside the convex hull of
    the six planar edge wrenches ``(b, x_i x b / rho)``.  ``alpha_min`` is the
    largest alpha for which that still holds with every sector's half-angle
    narrowed to ``phi_i - alpha``, found by bisection.
    """
    pts = _points(contacts)
    mu = _mu(mu)
    nrm = np.asarray(normals, dtype=float).reshape(3, 3)
    g = _plane(pts)
    if g is None:
        return {"alpha_min_deg": None, "sector_deg": None, "force_closure": False,
                "reason": "the contacts are collinear: no grasp plane"}
    theta = math.atan(mu)
    e1 = (pts[1] - pts[0]) / np.linalg.norm(pts[1] - pts[0])
    e2 = np.cross(g, e1)
    xy = np.column_stack([(pts - pts[0]) @ e1, (pts - pts[0]) @ e2])
    axes, phis = [], []
    for i in range(3):
        n = nrm[i] / np.linalg.norm(nrm[i])
        beta = math.asin(min(1.0, abs(float(n @ g))))
        if beta >= theta:
            phis.append(None)
            axes.append(None)
            continue
        phis.append(math.acos(min(1.0, math.cos(theta) / math.cos(beta))))
        u = np.array([n @ e1, n @ e2])
        axes.append(u / np.linalg.norm(u))
    sector_deg = [None if p is None else math.degrees(p) for p in phis]
    if any(p is None for p in phis):
        return {"alpha_min_deg": None, "sector_deg": sector_deg, "force_closure": False,
                "reason": "the grasp plane misses a friction cone"}
    rho = float(max(np.linalg.norm(xy - xy.mean(axis=0), axis=1).max(), 1e-12))
    centred = ((xy - xy.mean(axis=0)) / rho).tolist()
    axes = [u.tolist() for u in axes]  # plain floats: the same arithmetic, without numpy scalars

    def planar_closure(alpha: float) -> bool:
        """Force closure of the planar grasp with every sector narrowed by alpha."""
        rows = []
        for i in range(3):
            psi = phis[i] - alpha
            if psi <= 0:
                return False
            u0, u1 = axes[i]
            x0, x1 = centred[i]
            for side in (1.0, -1.0):
                c, s_ = math.cos(side * psi), math.sin(side * psi)
                b0, b1 = c * u0 - s_ * u1, s_ * u0 + c * u1  # an edge of sector i
                rows.append((b0, b1, x0 * b1 - x1 * b0))
        return _origin_inside(rows)

    lo, hi = 0.0, min(phis)
    if not planar_closure(lo):
        return {"alpha_min_deg": 0.0, "sector_deg": sector_deg, "force_closure": False,
                "reason": "the planar grasp of the three sectors is not force closure"}
    for _ in range(30):  # to 1e-9 of the sector's half-angle
        mid = 0.5 * (lo + hi)
        if planar_closure(mid):
            lo = mid
        else:
            hi = mid
    alpha = math.degrees(lo)
    return {"alpha_min_deg": alpha, "sector_deg": sector_deg, "force_closure": alpha > 1e-6}


def _origin_inside(points, tol: float = 1e-9) -> bool:
    """True if the origin lies strictly inside the convex hull of ``points`` (N, d):
    the points have full rank (``numpy.linalg.matrix_rank`` with tolerance 1e-9) and
    the origin is farther than ``tol`` from every facet of their hull.

    Six points in 3-D (the planar test of :func:`li_angle`) are decided on plain
    floats by :func:`_origin_inside_plain`, which enumerates the hull's facets; only
    where that leaves the answer open (near-degenerate points, or the origin's
    distance from a facet near a threshold) does qhull decide
    (:func:`_origin_inside_qhull`), so that the decisions are qhull's.
    """
    if len(points) == 6 and len(points[0]) == 3:
        decided = _origin_inside_plain(points, tol)
        if decided is not None:
            return decided
    return _origin_inside_qhull(np.asarray(points, dtype=float), tol)


#: relative distance of a point from a candidate facet's plane, over the facet's
#: sine, below which :func:`_origin_inside_plain` leaves the facet structure to
#: qhull (qhull merges facets only within about 1e-15 of its points' scale)
_FACET_MARGIN = 1e-12
#: relative margin, divided by the facet's sine, by which a facet's distance from
#: the origin must clear a threshold of :func:`_origin_inside_qhull` for the plain
#: decision to be its own (both hyperplanes are good to a few 1e-15 of the scale
#: over the sine)
_DISTANCE_MARGIN = 1e-13
#: squared sine of a triple's largest angle below which its plane is left to
#: qhull (sine 1e-3: the plane's unit normal is then good to about 1.4e-12)
_FLAT_SIN2 = 1e-6
#: the tolerance of :func:`_origin_inside_qhull`'s rank
_RANK_TOL = 1e-9


def _origin_inside_plain(points, tol: float = 1e-9) -> Optional[bool]:
    """:func:`_origin_inside_qhull`'s answer for six points in 3-D, or None when open.

    A hull facet of points in general position is a triple whose plane has every
    other point strictly on one side; its distance from the origin (positive
    inside) is that of the plane with its unit normal pointing away from the other
    points, the form of qhull's ``equations``.  The answer is given only when it
    cannot depend on roundings.  The points are exact doubles, so an edge ``a =
    p_j - p_i`` is good to one rounding and ``a x b`` (at the triangle's largest
    angle) to about 6 of its length's roundings: the plane's unit normal is good
    to about 1.4e-15 over the triple's sine (above 1e-3, else open) and every
    distance from it (points within 2 sqrt(3) of the scale of one another) to
    about 5e-15 of the scale over the sine.  Open also when a point lies within
    1e-12 of the scale over the sine of a triple's plane (so that the hull is
    simplicial and its facets are exactly these triples, as qhull finds them),
    or when a facet's distance from the origin is within 1e-13 of the scale over
    its sine of ``tol`` or, for the nearest facet, of the rank's tolerance 1e-9; a
    facet clearly nearer than ``tol`` decides False at once (qhull's hull has it
    too).  The facets of the last complete scan are tried first (:func:`_scan`).
    """
    scale = 1.0
    for p in points:
        for v in p:
            if v > scale:
                scale = v
            elif -v > scale:
                scale = -v
    margin = _FACET_MARGIN * scale
    near = _DISTANCE_MARGIN * scale
    pts = tuple(points)
    hint = _FACET_HINT[0]
    nearest = _STALE
    if hint is not None:  # last call's facets: still the hull's, if each is still a facet
        nearest = _scan(pts, hint, margin, near, tol, None)
    if nearest is _STALE:
        found = []
        nearest = _scan(pts, _TRIPLES, margin, near, tol, found)
        if found and nearest is not None and nearest is not False:
            _FACET_HINT[0] = tuple(found)
    if nearest is None or nearest is False:
        return nearest
    if math.inf > nearest > max(tol, _RANK_TOL):
        # every facet clears tol; and the points' smallest singular value is at
        # least the origin's distance from the hull's boundary (a ball of that
        # radius lies inside it), so above the rank's tolerance by far more than
        # the SVD's error: numpy's rank is full
        return True
    return None


#: the facets found by the last complete scan of :func:`_origin_inside_plain` (a
#: hint: a bisection's hulls mostly share their facets)
_FACET_HINT = [None]
_STALE = object()


def _scan(pts, triples, margin: float, near: float, tol: float, found):
    """The facets among ``triples`` of the six points ``pts`` (see
    :func:`_origin_inside_plain`): their smallest distance from the origin less its
    margin, False if one is clearly nearer than ``tol``, None if open.  With
    ``found`` a list, every triple is tried and the facets are appended to it;
    with None, ``triples`` are a complete facet set of earlier points (a closed
    surface) and a triple that is no longer a facet gives ``_STALE``.  If each of
    them is still a facet, they are still all the hull's facets: a closed surface
    of hull facets, each edge in two of them, is the whole boundary (two facets
    of a simplicial hull meet at each edge, and its facets are connected).
    """
    nearest = math.inf  # the facets' smallest distance, less its margin
    sqrt = math.sqrt
    for triple in triples:
        i, j, k, a, b, c = triple
        xi, yi, zi = pts[i]
        xj, yj, zj = pts[j]
        xk, yk, zk = pts[k]
        # the normal from the two edges at the triangle's largest angle (opposite
        # its longest edge): a triangle with two nearly equal points is then as
        # well conditioned as its shape allows
        ux, uy, uz = xj - xi, yj - yi, zj - zi
        vx, vy, vz = xk - xi, yk - yi, zk - zi
        wx, wy, wz = xk - xj, yk - yj, zk - zj
        lu = ux * ux + uy * uy + uz * uz
        lv = vx * vx + vy * vy + vz * vz
        lw = wx * wx + wy * wy + wz * wz
        if lw >= lu and lw >= lv:      # at p_i: u x v
            ab2 = lu * lv
            bx, by, bz = xi, yi, zi
        elif lv >= lu:                 # at p_j: (p_i - p_j) x (p_k - p_j) = -u x w
            ux, uy, uz = -ux, -uy, -uz
            vx, vy, vz = wx, wy, wz
            ab2 = lu * lw
            bx, by, bz = xj, yj, zj
        else:                          # at p_k: (p_i - p_k) x (p_j - p_k) = -v x -w
            ux, uy, uz = -vx, -vy, -vz
            vx, vy, vz = -wx, -wy, -wz
            ab2 = lv * lw
            bx, by, bz = xk, yk, zk
        nx, ny, nz = uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx
        nn2 = nx * nx + ny * ny + nz * nz
        if not nn2 > _FLAT_SIN2 * ab2:
            return None  # a nearly collinear triple: its plane is ill-conditioned
        nn = sqrt(nn2)
        over_sin = sqrt(ab2) / nn
        s = nx * bx + ny * by + nz * bz
        lim = margin * over_sin * nn  # the margin on the unnormalised n . p - s
        x, y, z = pts[a]
        d = nx * x + ny * y + nz * z - s
        if d > lim:
            side = 1.0
        elif d < -lim:
            side = -1.0
        else:
            return None
        x, y, z = pts[b]
        d = (nx * x + ny * y + nz * z - s) * side
        if not d > lim:
            if d < -lim:
                if found is None:
                    return _STALE  # a facet of the hint is no longer one
                continue  # points on both sides: not a facet
            return None
        x, y, z = pts[c]
        d = (nx * x + ny * y + nz * z - s) * side
        if not d > lim:
            if d < -lim:
                if found is None:
                    return _STALE
                continue
            return None
        distance = -side * s / nn  # the outward normal is -side * n / |n|
        slack = near * over_sin
        if distance < tol - slack:
            return False  # a facet at most tol from the origin (or facing it)
        if distance - slack < nearest:
            nearest = distance - slack
        if found is not None:
            found.append(triple)
    return nearest


#: every triple (i, j, k) of six points with the other three (a, b, c)
_TRIPLES = tuple((i, j, k) + tuple(m for m in range(6) if m not in (i, j, k))
                 for i in range(6) for j in range(i + 1, 6) for k in range(j + 1, 6))


def _origin_inside_qhull(points: np.ndarray, tol: float = 1e-9) -> bool:
    """:func:`_origin_inside` by qhull (``scipy.spatial.ConvexHull``), any N and d.

    The hull is built first and the rank is computed only when it could change the
    answer: an origin at distance m from every facet means that the points reach at
    least m along every direction, so that their smallest singular value is at
    least m; with m above twice the rank's tolerance (hull and singular values
    are both good to about 1e-15 here) the rank is full (the SVD is a third of a
    planar test of :func:`li_angle`).
    """
    from scipy.spatial import ConvexHull
    from scipy.spatial import QhullError

    d = points.shape[1]
    if points.shape[0] <= d:
        return False
    try:
        hull = ConvexHull(points)
    except QhullError:
        return False
    sides = hull.equations[:, -1]
    if not np.all(sides < -tol):
        return False
    if -float(sides.max()) > 2e-9:
        return True
    return bool(np.linalg.matrix_rank(points, tol=_RANK_TOL) >= d)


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
        (its square root), ``li`` (:func:`li_angle`), ``thesis_true`` and
        ``thesis_estimate`` (:func:`thesis_test`), and the conventions used.
    """
    pts = _points(contacts)
    mu = _mu(mu)
    m = _edges(edges)
    centre, rho = object_frame(obj)
    normals = contact_normals(pts, obj)
    g = grasp_matrix(pts, normals, centre, rho)
    gg = g @ g.T
    cr = float(np.linalg.det(gg))
    w = edge_wrenches(pts, normals, centre, rho, mu, m)
    out = {
        "epsilon": ferrari_canny(w),
        "force_closure_lp": lp_closure(w),
        "sigma_min": float(np.linalg.svd(g, compute_uv=False).min()),
        "cr_det": cr,
        "ellipsoid_volume": math.sqrt(max(cr, 0.0)),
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
