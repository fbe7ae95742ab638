"""The quality measures (eos_bridge.quality.measures) against independent computations, within stated
tolerances, and their degenerate grasps decided by an explicit threshold on every machine.

Independent computations: det(G G^T) in exact rational arithmetic (it depends on the contact
points alone), G G^T and its eigenvalues from the points alone, numpy's det and SVD where the
grasp is well conditioned, the Ferrari-Canny epsilon by brute-force enumeration of the hull's
facets (numpy, no qhull), and Li's margin by an LP test of the planar grasp on either side of
it.  A subprocess with numpy's SIMD loops (X86_V3) switched off and another OpenBLAS kernel
stands for another processor: the same verdicts, the figures within 1e-12.
"""

import itertools
import json
import math
import os
import platform
import random
import subprocess
import sys
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import linprog

from eos_bridge.quality import measures as q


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
    others = [i for i in range(3) if i != k]
    pts = []
    for _ in range(3):
        a = rng.uniform(0, 2 * math.pi)
        p = list(c)
        p[others[0]] += r * math.cos(a)
        p[others[1]] += r * math.sin(a)
        p[k] = rng.uniform(-50.0, 50.0)
        pts.append(p)
    return pts, ["cyl", c + [r, -50.0, 50.0], axis]


def near_degenerate_grasp(rng):
    """Two contacts a tiny distance apart (1e-13 to 1e-5 of the sphere's radius)."""
    pts, obj = sphere_grasp(rng)
    d = 10.0 ** rng.uniform(-13, -5) * obj[1][3]
    pts[1] = [v + d * rng.uniform(-1, 1) for v in pts[0]]
    return pts, obj


def grasps(seed, n, kinds=(sphere_grasp, cylinder_grasp, near_degenerate_grasp)):
    rng = random.Random(seed)
    out = []
    for i in range(n):
        pts, obj = kinds[i % len(kinds)](rng)
        out.append((pts, obj, rng.choice([0.0, 0.2, 0.5, 1.0, 3.0])))
    return out


def exact_cr(pts, rho):
    """det(G G^T) = 12 A^2 (a^2 + b^2 + c^2) / rho^6 in exact rationals of the float inputs."""
    p = [[Fraction(v) for v in row] for row in pts]
    u = [p[1][k] - p[0][k] for k in range(3)]
    v = [p[2][k] - p[0][k] for k in range(3)]
    n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
    area2 = sum(x * x for x in n) / 4
    sides2 = sum(sum((p[i][k] - p[j][k]) ** 2 for k in range(3))
                 for i, j in ((0, 1), (1, 2), (2, 0)))
    return float(12 * area2 * sides2 / Fraction(rho) ** 6)


def gram_from_points(pts, centre, rho):
    """G G^T from the contact points alone: [[3 I, -[s]x], [[s]x, sum |r|^2 I - r r^T]]."""
    r = (np.asarray(pts, dtype=float) - centre) / rho

    def skew(v):
        return np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])

    s = r.sum(axis=0)
    d = sum(float(v @ v) * np.eye(3) - np.outer(v, v) for v in r)
    return np.block([[3 * np.eye(3), -skew(s)], [skew(s), d]])


def exact_gram(pts, centre, rho):
    """G G^T from the contact points alone (see gram_from_points), in exact rationals."""
    c = [Fraction(float(v)) for v in centre]
    r = [[(Fraction(v) - c[k]) / Fraction(rho) for k, v in enumerate(p)] for p in pts]
    s = [sum(v[k] for v in r) for k in range(3)]
    m = [[Fraction(0)] * 6 for _ in range(6)]
    for k in range(3):
        m[k][k] = Fraction(3)
    skew = [[0, -s[2], s[1]], [s[2], 0, -s[0]], [-s[1], s[0], 0]]
    for i in range(3):
        for j in range(3):
            m[i][3 + j] = -skew[i][j]
            m[3 + i][j] = skew[i][j]
            m[3 + i][3 + j] = sum((sum(x * x for x in v) if i == j else 0) - v[i] * v[j]
                                  for v in r)
    return m


def eigenvalues_below(m, lam) -> int:
    """How many eigenvalues of the exact symmetric matrix m lie below lam: the negative
    pivots of m - lam I (Sylvester's law of inertia), in exact arithmetic."""
    a = [[m[i][j] - (lam if i == j else 0) for j in range(6)] for i in range(6)]
    negative = 0
    for k in range(6):
        if a[k][k] == 0:
            return eigenvalues_below(m, lam * (1 + Fraction(1, 10 ** 30)))
        negative += a[k][k] < 0
        for i in range(k + 1, 6):
            f = a[i][k] / a[k][k]
            for j in range(k + 1, 6):
                a[i][j] -= f * a[k][j]
    return negative


def exact_sigma_min(pts, centre, rho) -> float:
    """The smallest singular value of G to about 1e-13 relative: the smallest eigenvalue of
    the exact G G^T by geometric bisection on exact inertia counts."""
    m = exact_gram(pts, centre, rho)
    lo, hi = 1e-40, 10.0
    for _ in range(48):
        mid = math.sqrt(lo * hi)
        if eigenvalues_below(m, Fraction(mid)):
            hi = mid
        else:
            lo = mid
    return math.sqrt(math.sqrt(lo * hi))


def test_cr_det_is_the_exact_determinant_even_for_flat_triangles():
    # the closed form keeps its digits down to the degenerate threshold (height 1e-9 of
    # the longest side), where numpy's det of G G^T is rounding noise of either sign
    flat = 0
    for pts, obj, mu in grasps(1, 150):
        Q = q.grasp_quality(pts, obj, mu)
        tri = q.grasp_triangle(pts)
        if tri.degenerate:
            assert Q["cr_det"] == 0.0 and Q["ellipsoid_volume"] == 0.0
            continue
        exact = exact_cr(pts, Q["torque_scale"])
        assert Q["cr_det"] == pytest.approx(exact, rel=1e-12), (pts, obj)
        assert Q["ellipsoid_volume"] == pytest.approx(math.sqrt(exact), rel=1e-12)
        flat += tri.height_ratio < 1e-6
    assert flat >= 10


def test_the_grasp_matrix_and_its_singular_values_against_the_points_alone():
    checked = 0
    for pts, obj, mu in grasps(2, 120, (sphere_grasp, cylinder_grasp)):
        Q = q.grasp_quality(pts, obj, mu)
        centre, rho = q.object_frame(obj)
        g = np.array(Q["grasp_matrix"])
        gram = gram_from_points(pts, centre, rho)
        scale = np.abs(gram).max()
        assert g @ g.T == pytest.approx(gram, abs=1e-12 * scale)
        if q.grasp_triangle(pts).height_ratio > 1e-3:  # well conditioned: numpy's forms too
            sv = np.linalg.svd(g, compute_uv=False)
            assert Q["cr_det"] == pytest.approx(np.linalg.det(g @ g.T), rel=1e-9)
            assert Q["cr_det"] == pytest.approx(float(np.prod(sv ** 2)), rel=1e-9)
            checked += 1
    assert checked > 100


def test_sigma_min_is_the_exact_smallest_singular_value():
    # an SVD of G (LAPACK) against exact arithmetic on G G^T from the points alone: within
    # 1e-9 relative down to the degenerate threshold, 1e-15 absolute below it
    flat = 0
    for pts, obj, mu in grasps(6, 45):
        Q = q.grasp_quality(pts, obj, mu)
        centre, rho = q.object_frame(obj)
        exact = exact_sigma_min(pts, centre, rho)
        if Q["degenerate"]:
            assert Q["sigma_min"] == 0.0 and exact < 1e-8
            continue
        assert Q["sigma_min"] == pytest.approx(exact, rel=1e-9, abs=1e-15), (pts, obj)
        flat += q.grasp_triangle(pts).height_ratio < 1e-6
    assert flat >= 3


def brute_force_epsilon(w):
    """The Ferrari-Canny epsilon by enumerating the hull's facets (numpy only): every plane
    a . x = 1 through six of the wrenches with every wrench on its side (a . w <= 1) bounds
    the hull and faces away from the origin; epsilon is the nearest, 1 / |a|."""
    idx = np.array(list(itertools.combinations(range(len(w)), 6)))
    m = w[idx]
    keep = np.abs(np.linalg.det(m)) > 1e-10
    a = np.linalg.solve(m[keep], np.ones((int(keep.sum()), 6, 1)))[..., 0]
    support = (w @ a.T <= 1 + 1e-9).all(axis=0)
    return float((1.0 / np.linalg.norm(a[support], axis=1)).min())


def test_epsilon_is_the_nearest_facet_found_without_qhull():
    closure = 0
    for pts, obj, mu in grasps(3, 60, (sphere_grasp, cylinder_grasp)):
        centre, rho = q.object_frame(obj)
        w = q.edge_wrenches(pts, q.contact_normals(pts, obj), centre, rho, mu, edges=4)
        eps = q.ferrari_canny(w)
        if eps == 0.0:
            assert not q.lp_closure(w)
            continue
        assert eps == pytest.approx(brute_force_epsilon(w), rel=1e-9), (pts, obj, mu)
        # and the ball of radius epsilon lies inside: support >= epsilon in any direction
        u = np.random.default_rng(closure).normal(size=(2000, 6))
        u /= np.linalg.norm(u, axis=1)[:, None]
        assert (w @ u.T).max(axis=0).min() >= eps * (1 - 1e-12)
        closure += 1
    assert closure >= 10


def planar_closure_lp(pts, normals, mu, alpha):
    """Li's planar grasp with every sector narrowed by alpha, decided by an LP: its six
    planar edge wrenches (force in the plane, torque about the plane's normal) span the
    plane's wrenches and some strictly positive combination of them is zero."""
    pts = np.asarray(pts, dtype=float)
    longest = max(range(3), key=lambda i: np.linalg.norm(pts[(i + 1) % 3] - pts[(i + 2) % 3]))
    e1 = pts[(longest + 2) % 3] - pts[(longest + 1) % 3]   # another in-plane basis
    g = np.cross(pts[1] - pts[0], pts[2] - pts[0])
    g /= np.linalg.norm(g)
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(g, e1)
    rows = []
    for p, n in zip(pts, normals):
        n = n / np.linalg.norm(n)
        phi = math.acos(math.cos(math.atan(mu)) / math.cos(math.asin(abs(n @ g))))
        axis = math.atan2(n @ e2, n @ e1)
        x = np.array([p @ e1, p @ e2])
        for side in (1, -1):
            a = axis + side * (phi - alpha)
            b = np.array([math.cos(a), math.sin(a)])
            rows.append([b[0], b[1], x[0] * b[1] - x[1] * b[0]])
    w = np.array(rows)
    w[:, 2] /= np.abs(w[:, 2]).max()
    if np.linalg.matrix_rank(w, tol=1e-9) < 3:
        return False
    res = linprog(np.zeros(6), A_eq=w.T, b_eq=np.zeros(3), bounds=(1.0, None), method="highs")
    return res.status == 0


def test_li_margin_is_where_the_planar_lp_changes_its_verdict():
    # a sphere's sectors are equal and its normals meet at the centre of the contacts'
    # circle: the margin is the whole sector for an acute grasp triangle, less (a root)
    # for an obtuse one; a cylinder's sectors differ
    checked = {"root": 0, "whole sector": 0, "none": 0}
    for pts, obj, mu in grasps(4, 90, (sphere_grasp, cylinder_grasp)):
        normals = q.contact_normals(pts, obj)
        li = q.li_angle(pts, normals, mu)
        alpha = li["alpha_min_deg"]
        if not alpha:
            assert not li["force_closure"]
            if alpha == 0.0:
                assert not planar_closure_lp(pts, normals, mu, 0.0)
            checked["none"] += 1
            continue
        a = math.radians(alpha)
        assert planar_closure_lp(pts, normals, mu, a * (1 - 1e-6))
        if alpha == pytest.approx(min(li["sector_deg"]), rel=1e-12):
            checked["whole sector"] += 1   # nothing beyond: a sector narrower than 0
        else:
            assert not planar_closure_lp(pts, normals, mu, a * (1 + 1e-6))
            checked["root"] += 1
    assert min(checked.values()) >= 8, checked


# -- degenerate grasps: decided by the triangle's height over its longest side --------------

TRIPLE = [[30.0, 0.0, 0.0], [-15.0, 25.98, 0.0], [-15.0, -25.98, 0.0]]
SPHERE = ["sphere", [0.0, 0.0, 0.0, 30.0]]


def two_nearly_coincide(d, scale=1.0, shift=0.0):
    """TRIPLE (scaled, shifted) with contact 2 moved to d from contact 1 on the sphere."""
    pts = [[v * scale + shift for v in p] for p in TRIPLE]
    r = 30.0 * scale
    a = d / r  # an arc of length d on the equator
    pts[1] = [shift + r * math.cos(a), shift + r * math.sin(a), shift]
    return pts, ["sphere", [shift, shift, shift, r]]


@pytest.mark.parametrize("d", [0.0, 1e-14, 1e-12, 1e-10, 3e-8])
@pytest.mark.parametrize("scale, shift", [(1.0, 0.0), (1e-3, 0.0), (1e3, 0.0), (1.0, 1e4)])
def test_nearly_coincident_contacts_are_no_grasp_below_the_threshold(d, scale, shift):
    # height over the longest side is about d / 52 (of the scale): at most 1e-9 is
    # degenerate whatever the units or the position
    pts, obj = two_nearly_coincide(d * scale, scale, shift)
    Q = q.grasp_quality(pts, obj, 0.5)
    assert Q["degenerate"] and "collinear or two of them coincide" in Q["degenerate"]
    assert (Q["epsilon"], Q["sigma_min"], Q["cr_det"], Q["ellipsoid_volume"]) == (0, 0, 0, 0)
    assert not Q["force_closure_lp"] and not Q["li"]["force_closure"]
    assert Q["li"]["alpha_min_deg"] is None and "no grasp plane" in Q["li"]["reason"]


@pytest.mark.parametrize("d", [1e-7, 1e-5, 1e-2])
def test_contacts_apart_above_the_threshold_are_measured(d):
    pts, obj = two_nearly_coincide(d)
    Q = q.grasp_quality(pts, obj, 0.5)
    assert Q["degenerate"] is None
    assert Q["cr_det"] == pytest.approx(exact_cr(pts, 30.0), rel=1e-12)
    sigma = exact_sigma_min(pts, np.zeros(3), 30.0)
    assert 0 < Q["sigma_min"] == pytest.approx(sigma, rel=1e-9)
    assert Q["sigma_min"] < 10 * d / 30.0  # about the lever arm d / rho of the near pair


def test_collinear_contacts_are_no_grasp_with_any_perturbation_below_the_threshold():
    cyl = ["cyl", [0.0, 1.0, 0.0, 15.0, -40.0, 40.0], "z"]
    for lateral in (0.0, 1e-12, 1e-9):  # contact 2 off the line by this (mm), on the surface
        a = lateral / 15.0
        pts = [[15.0, 0.0, -20.0], [15.0 * math.cos(a), 15.0 * math.sin(a), 0.0],
               [15.0, 0.0, 20.0]]
        Q = q.grasp_quality(pts, cyl, 0.5)
        assert Q["degenerate"] and Q["cr_det"] == Q["sigma_min"] == Q["epsilon"] == 0.0
        assert not Q["force_closure_lp"] and not Q["thesis_true"]["active_closure"]


def test_the_threshold_is_exactly_the_documented_ratio():
    tri = q.grasp_triangle([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.5, 1e-9, 0.0]])
    assert tri.longest == 1.0 and tri.area == pytest.approx(0.5e-9)
    assert tri.height_ratio == pytest.approx(1e-9) and q.DEGENERATE_HEIGHT == 1e-9
    assert q.grasp_triangle([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.5, 2e-9, 0.0]]).degenerate \
        is None
    assert q.grasp_triangle([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.5, 5e-10, 0.0]]).degenerate
    assert q.grasp_triangle([[1.0, 2.0, 3.0]] * 3).degenerate  # all three coincide


# -- another processor: numpy's SIMD loops off, another OpenBLAS kernel ---------------------

_CHILD = """
import json, sys
sys.path.insert(0, sys.argv[1])
from numpy._core._multiarray_umath import __cpu_features__
from eos_bridge.quality import measures as q
from test_quality_tolerance import grasps
out = {"x86_v3": bool(__cpu_features__.get("X86_V3")), "results": []}
for pts, obj, mu in grasps(*CROSS):
    Q = q.grasp_quality(pts, obj, mu)
    out["results"].append([Q[k] for k in FIELDS] + [Q["li"][k] for k in LI])
print(json.dumps(out))
"""
CROSS = (5, 45)  # the grasps compared: grasps(seed, n)
FIELDS = ("epsilon", "sigma_min", "cr_det", "ellipsoid_volume", "force_closure_lp", "degenerate",
          "grasp_matrix")
LI = ("alpha_min_deg", "force_closure")


def _x86_v3() -> bool:
    from numpy._core._multiarray_umath import __cpu_features__

    return platform.machine() in ("x86_64", "AMD64") and bool(__cpu_features__.get("X86_V3"))


@pytest.mark.skipif(not _x86_v3(), reason="needs an x86-64 processor with X86_V3 (AVX2) "
                    "not already switched off")
def test_another_processors_kernels_give_the_same_verdicts_and_figures_within_1e_12():
    env = dict(os.environ, NPY_DISABLE_CPU_FEATURES="X86_V3", OPENBLAS_CORETYPE="Sandybridge")
    code = f"FIELDS = {FIELDS!r}\nLI = {LI!r}\nCROSS = {CROSS!r}\n" + _CHILD
    done = subprocess.run([sys.executable, "-c", code, str(Path(__file__).parent)], env=env,
                          capture_output=True, text=True, timeout=120, check=True)
    child = json.loads(done.stdout)
    assert not child["x86_v3"]  # the switch took effect
    names = FIELDS + tuple("li." + k for k in LI)
    for (pts, obj, mu), theirs in zip(grasps(*CROSS), child["results"], strict=True):
        Q = q.grasp_quality(pts, obj, mu)
        ours = [Q[k] for k in FIELDS] + [Q["li"][k] for k in LI]
        for name, a, b in zip(names, ours, theirs):
            if isinstance(a, float):
                assert b == pytest.approx(a, rel=1e-9, abs=1e-12), (name, pts, obj, mu)
            elif name == "grasp_matrix":
                assert np.array(b) == pytest.approx(np.array(a), abs=1e-12)
            else:
                assert a == b, (name, pts, obj, mu)
