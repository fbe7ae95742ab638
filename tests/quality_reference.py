"""The parts of eos_bridge/quality.py that became plain-float code, as they were on main
024fea8 (numpy and qhull throughout): the reference that tests/test_quality_fast.py holds
the faster module to, bit for bit.  Kept verbatim; the unchanged parts are imported.
li_angle itself only hands its planar test's rows on as plain tuples now: its reference
is the module's li_angle with the planar test swapped for qhull's,
eos_bridge.quality._origin_inside_qhull (024fea8's _origin_inside, unchanged but for its
name)."""

from __future__ import annotations

import math

import numpy as np

from eos_bridge.quality import DEFAULT_EDGES, _edges, _mu, _points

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
