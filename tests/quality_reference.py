"""The parts of eos_bridge/quality.py that became plain-float code, as they were on main
024fea8 (numpy and qhull throughout): the reference that tests/test_quality_fast.py holds
the faster module to, bit for bit.  Kept verbatim; the unchanged parts are imported."""

from __future__ import annotations

import math

import numpy as np

from eos_bridge.quality import DEFAULT_EDGES, _edges, _mu, _plane, _points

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
