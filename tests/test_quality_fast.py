"""The plain-float quality measures (eos_bridge/quality.py) give the results of the numpy
and qhull forms they replaced (tests/quality_reference.py, from main 024fea8) bit for bit, on
random sphere and cylinder grasps and on degenerate ones (collinear contacts, mu = 0,
contacts coplanar with the centre, nearly coincident contacts); and li_angle's planar
test, decided without qhull wherever no rounding can change it, decides as qhull does."""

import math
import random
import struct

import numpy as np
import pytest

import quality_reference as ref
from eos_bridge import quality as q


def bits(value):
    """A result's exact form: floats by their bytes, containers element by element."""
    if isinstance(value, float):
        return struct.pack("<d", value)
    if isinstance(value, np.ndarray):
        return value.dtype.str, value.shape, value.tobytes()
    if isinstance(value, dict):
        return {k: bits(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return type(value).__name__, [bits(v) for v in value]
    return value


def sphere_grasp(rng):
    r = 10.0 ** rng.uniform(0, 2)
    c = [rng.uniform(-200, 200) for _ in range(3)]
    pts = []
    for _ in range(3):
        v = [rng.gauss(0, 1) for _ in range(3)]
        n = math.sqrt(sum(x * x for x in v))
        pts.append([c[k] + r * v[k] / n for k in range(3)])
    return pts, ["sphere", c + [r]]


def cylinder_grasp(rng):
    axis = rng.choice("xyz")
    k = "xyz".index(axis)
    r = 10.0 ** rng.uniform(0, 2)
    c = [rng.uniform(-200, 200) for _ in range(3)]
    c[k] = 0.0
    lo, hi = -50.0, 50.0
    pts = []
    for _ in range(3):
        a = rng.uniform(0, 2 * math.pi)
        p = list(c)
        others = [i for i in range(3) if i != k]
        p[others[0]] += r * math.cos(a)
        p[others[1]] += r * math.sin(a)
        p[k] = rng.uniform(lo, hi)
        pts.append(p)
    return pts, ["cyl", c + [r, lo, hi], axis]


def degenerate_grasp(rng):
    """Collinear (one line of a cylinder), coplanar with the centre (a sphere's great
    circle, or a cylinder's cross-section), or two contacts nearly coincident."""
    mode = rng.randrange(3)
    if mode == 0:
        pts, obj = cylinder_grasp(rng)
        k = "xyz".index(obj[2])
        for p in pts[1:]:
            for i in range(3):
                if i != k:
                    p[i] = pts[0][i]
        return pts, obj
    if mode == 1:
        if rng.random() < 0.5:
            c, r = [0.0, 0.0, 0.0], 30.0
            pts = [[r * math.cos(a), r * math.sin(a), 0.0]
                   for a in (rng.uniform(0, 2 * math.pi) for _ in range(3))]
            return pts, ["sphere", c + [r]]
        pts, obj = cylinder_grasp(rng)
        k = "xyz".index(obj[2])
        for p in pts:
            p[k] = pts[0][k]
        return pts, obj
    pts, obj = sphere_grasp(rng)
    eps = 10.0 ** rng.uniform(-9, -3)
    pts[1] = [v + eps * rng.uniform(-1, 1) for v in pts[0]]
    return pts, obj


def grasps(seed, n):
    rng = random.Random(seed)
    out = []
    for i in range(n):
        make = (sphere_grasp, cylinder_grasp, degenerate_grasp)[i % 3]
        pts, obj = make(rng)
        mu = rng.choice([0.0, 0.05, 0.2, 0.5, 1.0, 3.0])
        out.append((pts, obj, mu))
    return out


def reference_origin_inside(rows, tol=1e-9):
    return q._origin_inside_qhull(np.array(rows), tol)


def reference_quality(monkeypatch, *args):
    """grasp_quality with the reference's grasp matrix, edge wrenches and planar test."""
    with monkeypatch.context() as m:
        for name in ("grasp_matrix", "edge_wrenches"):
            m.setattr(q, name, getattr(ref, name))
        m.setattr(q, "_origin_inside", reference_origin_inside)
        return q.grasp_quality(*args)


def reference_li_angle(monkeypatch, *args):
    with monkeypatch.context() as m:
        m.setattr(q, "_origin_inside", reference_origin_inside)
        return q.li_angle(*args)


def test_every_measure_is_the_reference_bit_for_bit(monkeypatch):
    verdicts = {"lp": 0, "li": 0, "collinear": 0, "mu0": 0}
    for pts, obj, mu in grasps(10, 150):
        try:
            expected = reference_quality(monkeypatch, pts, obj, mu)
        except ValueError as exc:        # e.g. a contact on a cylinder's axis
            with pytest.raises(ValueError, match=str(exc)[:20]):
                q.grasp_quality(pts, obj, mu)
            continue
        got = q.grasp_quality(pts, obj, mu)
        assert bits(got) == bits(expected), (pts, obj, mu)
        centre, rho = q.object_frame(obj)
        normals = q.contact_normals(pts, obj)
        for m in (3, 4, 8, 13):
            assert bits(q.edge_wrenches(pts, normals, centre, rho, mu, m)) == \
                bits(ref.edge_wrenches(pts, normals, centre, rho, mu, m))
        assert bits(q.grasp_matrix(pts, normals, centre, rho)) == \
            bits(ref.grasp_matrix(pts, normals, centre, rho))
        verdicts["lp"] += got["force_closure_lp"]
        verdicts["li"] += got["li"]["force_closure"]
        verdicts["collinear"] += got["li"]["alpha_min_deg"] is None
        verdicts["mu0"] += mu == 0.0
    assert min(verdicts.values()) >= 5, verdicts   # every kind of case is exercised


def random_rows(rng):
    """Six points in 3-D around the origin: general, near a facet's plane, with two
    nearly equal, or with the origin near a facet (at about the tolerance 1e-9)."""
    rows = [[rng.uniform(-1, 1) for _ in range(3)] for _ in range(6)]
    mode = rng.randrange(4)
    if mode == 1:    # a fourth point nearly on the plane of three
        a, b, c = (np.array(r) for r in rows[:3])
        t, s = rng.uniform(0, 1), rng.uniform(0, 1)
        n = np.cross(b - a, c - a)
        p = a + t * (b - a) + s * (c - a) + 10.0 ** rng.uniform(-14, -7) * n
        rows[3] = p.tolist()
    elif mode == 2:  # two points nearly equal
        rows[5] = [v + 10.0 ** rng.uniform(-14, -6) * rng.uniform(-1, 1) for v in rows[4]]
    elif mode == 3:  # the origin at about 1e-9 (or 2e-9) from the plane of three points
        a, b, c = (np.array(r) for r in rows[:3])
        n = np.cross(b - a, c - a)
        n /= np.linalg.norm(n)
        shift = (n @ a) - rng.choice([1e-9, 2e-9]) * (1 + rng.uniform(-1e-6, 1e-6))
        rows = [(np.array(r) - shift * n).tolist() for r in rows]
    return [tuple(r) for r in rows]


def test_the_planar_test_decides_as_qhull():
    rng = random.Random(3)
    counts = {True: 0, False: 0, None: 0}
    for _ in range(3000):
        rows = random_rows(rng)
        plain = q._origin_inside_plain(rows)
        counts[plain] += 1
        expected = q._origin_inside_qhull(np.array(rows))
        if plain is not None:
            assert plain == expected, rows
        assert q._origin_inside(rows) == expected, rows
    assert counts[True] > 100 and counts[False] > 1000, counts
    assert counts[None] < 0.5 * sum(counts.values()), counts   # mostly decided without qhull


def test_li_angle_is_the_reference_on_the_bisections_own_points(monkeypatch):
    # the bisection drives the origin to within about 1e-9 of a facet: every one of
    # its 31 decisions must be qhull's, so alpha_min is the reference's to the bit
    for pts, obj, mu in grasps(11, 90):
        try:
            normals = q.contact_normals(pts, obj)
        except ValueError:
            continue
        expected = reference_li_angle(monkeypatch, pts, normals, mu)
        assert bits(q.li_angle(pts, normals, mu)) == bits(expected)
