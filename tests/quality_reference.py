"""eos_bridge/quality.py as of main 024fea8 (numpy and qhull throughout): the reference
that tests/test_quality_fast.py holds the faster module to, bit for bit.  Kept verbatim
but for this docstring and the import of sim."""

from __future__ import annotations

import math
from typing import Optional, Sequence

import numpy as np

from eos_bridge import sim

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


def _tangents(n: np.ndarray) -> tuple:
    """Two unit tangents orthogonal to the unit normal ``n`` and to each other."""
    helper = np.array([1.0, 0.0, 0.0]) if abs(n[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    t1 = np.cross(n, helper)
    t1 /= np.linalg.norm(t1)
    return t1, np.cross(n, t1)


def grasp_matrix(contacts, normals, centre, rho) -> np.ndarray:
    """The grasp matrix G (6 x 9) of three hard-finger point contacts.

    Column block i maps contact i's force in its frame ``(n_i, t1_i, t2_i)`` to
    the object wrench ``[f, (p_i - c) x f / rho]``.  ``G G^T`` (and so the
    singular values and ``det(G G^T)``) does not depend on the tangents chosen.
    """
    pts = _points(contacts)
    nrm = np.asarray(normals, dtype=float).reshape(3, 3)
    c = np.asarray(centre, dtype=float).reshape(3)
    g = np.zeros((6, 9))
    for i in range(3):
        n = nrm[i] / np.linalg.norm(nrm[i])
        t1, t2 = _tangents(n)
        frame = np.column_stack([n, t1, t2])
        r = (pts[i] - c) / rho
        g[:3, 3 * i:3 * i + 3] = frame
        g[3:, 3 * i:3 * i + 3] = np.cross(r[None, :], frame.T).T
    return g


def edge_wrenches(contacts, normals, centre, rho, mu, edges=DEFAULT_EDGES) -> np.ndarray:
    """The wrenches (3 * edges, 6) of the friction pyramids' edges.

    Edge k of contact i is the force ``n_i + mu (cos a_k t1_i + sin a_k t2_i)``,
    ``a_k = 2 pi k / edges`` (unit normal component), and its wrench is
    ``[f, (p_i - c) x f / rho]``.
    """
    pts = _points(contacts)
    mu = _mu(mu)
    m = _edges(edges)
    nrm = np.asarray(normals, dtype=float).reshape(3, 3)
    c = np.asarray(centre, dtype=float).reshape(3)
    angles = 2.0 * math.pi * np.arange(m) / m
    rows = []
    for i in range(3):
        n = nrm[i] / np.linalg.norm(nrm[i])
        t1, t2 = _tangents(n)
        f = n[None, :] + mu * (np.cos(angles)[:, None] * t1 + np.sin(angles)[:, None] * t2)
        tau = np.cross((pts[i] - c)[None, :] / rho, f)
        rows.append(np.hstack([f, tau]))
    return np.vstack(rows)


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
    if sim._collinearity(pts) is not None or norm == 0.0:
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
                rows.append([b0, b1, x0 * b1 - x1 * b0])
        return _origin_inside(np.array(rows))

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


def _origin_inside(points: np.ndarray, tol: float = 1e-9) -> bool:
    """True if the origin lies strictly inside the convex hull of ``points`` (N, d):
    the points have full rank (``numpy.linalg.matrix_rank`` with tolerance 1e-9) and
    the origin is farther than ``tol`` from every facet of their hull.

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
    return bool(np.linalg.matrix_rank(points, tol=1e-9) >= d)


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
