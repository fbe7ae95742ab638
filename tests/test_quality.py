"""Grasp quality measures (eos_bridge.quality.measures) against values derived by hand and properties.

Tolerances: the measures are O(1) (unit normal force, torques over the object's radius) and
good to about 1e-12 absolute on any machine; analytic values are asserted to 1e-12
relative where the computation is a few roundings, 1e-9 where it is an SVD or a root."""

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings, strategies as st

from eos_bridge.quality import measures as q

R = 30.0
SPHERE = ["sphere", [0.0, 0.0, 0.0, R]]


def ring(longitudes, latitude=0.0, r=R, centre=(0.0, 0.0, 0.0)):
    lat = math.radians(latitude)
    return np.array([[centre[0] + r * math.cos(lat) * math.cos(math.radians(a)),
                      centre[1] + r * math.cos(lat) * math.sin(math.radians(a)),
                      centre[2] + r * math.sin(lat)] for a in longitudes])


EQ120 = ring([0, 120, 240])


def test_equatorial_120_grasp_matrix_is_analytic():
    # unit lever arms r_i summing to 0: G G^T = diag(3, 3, 3, 1.5, 1.5, 3)
    Q = q.grasp_quality(EQ120, SPHERE, 0.5)
    assert Q["cr_det"] == pytest.approx(27 * 1.5 * 1.5 * 3, rel=1e-12)
    assert Q["ellipsoid_volume"] == pytest.approx(math.sqrt(182.25), rel=1e-12)
    assert Q["sigma_min"] == pytest.approx(math.sqrt(1.5), rel=1e-12)
    assert Q["degenerate"] is None
    g = np.array(Q["grasp_matrix"])
    assert g @ g.T == pytest.approx(np.diag([3, 3, 3, 1.5, 1.5, 3]), abs=1e-12)


def test_antipodal_pair_and_a_third_contact_is_analytic():
    # r = (1,0,0), (-1,0,0), (0,1,0): s = (0,1,0), D = diag(1,2,3). G G^T decouples into
    # (fx, tz): [[3,-1],[-1,3]] -> 2, 4; (fz, tx): [[3,1],[1,1]] -> 2 +- sqrt 2; fy: 3;
    # ty: 2.  det = 96 = 12 A^2 (a^2 + b^2 + c^2) with A = 1, sides^2 = 4 + 2 + 2.
    pts = np.array([[R, 0, 0], [-R, 0, 0], [0, R, 0]])
    Q = q.grasp_quality(pts, SPHERE, 0.5)
    g = np.array(Q["grasp_matrix"])
    expected = sorted([2, 4, 2 + math.sqrt(2), 2 - math.sqrt(2), 3, 2])
    assert np.sort(np.linalg.eigvalsh(g @ g.T)) == pytest.approx(expected, abs=1e-12)
    assert Q["sigma_min"] == pytest.approx(math.sqrt(2 - math.sqrt(2)), rel=1e-12)
    assert Q["cr_det"] == pytest.approx(96.0, rel=1e-12)
    assert Q["ellipsoid_volume"] == pytest.approx(math.sqrt(96.0), rel=1e-12)
    # the normals lie in the grasp plane and meet at the centre: every sector is the
    # whole cone, and the forces at +-x may tilt toward +y by any angle below atan mu
    assert Q["li"]["alpha_min_deg"] == pytest.approx(math.degrees(math.atan(0.5)), rel=1e-9)
    assert Q["epsilon"] > 0 and Q["force_closure_lp"] and Q["li"]["force_closure"]
    assert Q["thesis_true"]["grasp_triangle_deg"] == pytest.approx([45, 45, 90])


@pytest.mark.parametrize("latitude", [10.0, 20.0, 26.0])
def test_li_sectors_of_a_ring_off_the_equator(latitude):
    # a 120-degree ring at latitude b: the plane z = R sin b meets each inward normal at
    # b, so each sector's half-angle is phi = acos(cos(atan mu) / cos b); the projected
    # normals meet at the ring's centre, so the margin is the whole sector
    mu = 0.5
    Q = q.grasp_quality(ring([0, 120, 240], latitude=latitude), SPHERE, mu)
    phi = math.degrees(math.acos(math.cos(math.atan(mu)) / math.cos(math.radians(latitude))))
    assert Q["li"]["sector_deg"] == pytest.approx([phi] * 3, rel=1e-12)
    assert Q["li"]["alpha_min_deg"] == pytest.approx(phi, rel=1e-9)
    assert Q["li"]["force_closure"]
    # beyond atan mu = 26.57 degrees the plane misses every cone
    missed = q.grasp_quality(ring([0, 120, 240], latitude=27.0), SPHERE, mu)["li"]
    assert missed["alpha_min_deg"] is None and missed["reason"] == \
        "the grasp plane misses a friction cone"


def test_equatorial_120_epsilon_is_mu_over_root3_from_below():
    # The wrench u = (-s x, c x) (an in-plane force with a torque about the same axis)
    # has support h = max(s, -s/2 + mu sqrt(3)/2): at s = mu/sqrt(3) that is mu/sqrt(3),
    # so the cone's epsilon is at most mu/sqrt(3); the inscribed pyramids approach it.
    mu = 0.5
    known = mu / math.sqrt(3)
    values = {m: q.grasp_quality(EQ120, SPHERE, mu, edges=m)["epsilon"] for m in (4, 8, 64)}
    assert all(0 < v <= known + 1e-12 for v in values.values())
    assert values[64] == pytest.approx(known, rel=5e-3)
    assert values[4] < values[8] < values[64]
    Q = q.grasp_quality(EQ120, SPHERE, mu)
    assert Q["force_closure_lp"] and Q["li"]["force_closure"]
    assert Q["li"]["alpha_min_deg"] == pytest.approx(math.degrees(math.atan(mu)), rel=1e-6)
    assert Q["thesis_true"]["active_closure"]


@pytest.mark.parametrize("name, contacts, obj, mu", [
    ("one hemisphere", ring([0, 120, 240], latitude=45), SPHERE, 0.5),
    ("mu = 0", EQ120, SPHERE, 0.0),
    ("collinear, on one line of a cylinder",
     np.array([[15.0, 0.0, -20.0], [15.0, 0.0, 0.0], [15.0, 0.0, 20.0]]),
     ["cyl", [0.0, 1.0, 0.0, 15.0, -40.0, 40.0], "z"], 0.5),
])
def test_non_closure_cases_fail_every_test(name, contacts, obj, mu):
    Q = q.grasp_quality(contacts, obj, mu)
    assert Q["epsilon"] == 0.0
    assert not Q["force_closure_lp"]
    assert not Q["li"]["force_closure"]
    assert not Q["thesis_true"]["active_closure"]


def test_torque_scale_is_the_radius():
    # a scaled copy of a grasp has the same measures: torques are divided by r
    small = q.grasp_quality(EQ120 / 3, ["sphere", [0, 0, 0, R / 3]], 0.4)
    big = q.grasp_quality(EQ120, SPHERE, 0.4)
    assert small["epsilon"] == pytest.approx(big["epsilon"])
    assert small["cr_det"] == pytest.approx(big["cr_det"])
    assert big["torque_scale"] == R


unit = st.tuples(*[st.floats(-1, 1, allow_nan=False)] * 3).filter(
    lambda v: 0.1 < math.sqrt(sum(x * x for x in v)))


@settings(max_examples=25, deadline=None)
@given(st.tuples(unit, unit, unit), st.floats(0.0, 1.2), st.integers(3, 12))
def test_epsilon_positive_exactly_when_lp_resists_every_unit_wrench(dirs, mu, edges):
    pts = np.array([np.array(d) / np.linalg.norm(d) * R for d in dirs])
    normals = q.contact_normals(pts, SPHERE)
    w = q.edge_wrenches(pts, normals, np.zeros(3), R, mu, edges)
    eps = q.ferrari_canny(w)
    assume(not 0 < eps < 1e-7)  # within qhull's tolerance of the boundary: undecidable
    assert (eps > 0) == q.lp_closure(w)


def _lp_closure_12(w):
    """The definition: each of the 12 unit wrenches +-e_k is a non-negative combination."""
    from scipy.optimize import linprog

    for k in range(6):
        for sign in (1.0, -1.0):
            target = np.zeros(6)
            target[k] = sign
            res = linprog(np.ones(len(w)), A_eq=w.T, b_eq=target, bounds=(0, None),
                          method="highs")
            if res.status != 0:
                return False
    return True


def test_one_lp_closure_agrees_with_the_twelve_unit_wrench_lps():
    rng = np.random.default_rng(7)
    cyl = ["cyl", [0.0, 0.0, 0.0, R, -40.0, 40.0], "z"]
    verdicts = []
    for k in range(120):
        if k % 2:
            obj, v = SPHERE, rng.normal(size=(3, 3))
            pts = R * v / np.linalg.norm(v, axis=1)[:, None]
        else:
            obj, a = cyl, rng.uniform(0, 2 * np.pi, 3)
            pts = np.column_stack([R * np.cos(a), R * np.sin(a), rng.uniform(-30, 30, 3)])
        mu = float(rng.choice([0.0, 0.2, 0.5, 1.0]))
        centre, rho = q.object_frame(obj)
        w = q.edge_wrenches(pts, q.contact_normals(pts, obj), centre, rho, mu, 8)
        fast = q.lp_closure(w)
        assert fast == _lp_closure_12(w)
        verdicts.append(fast)
    assert 20 < sum(verdicts) < 100  # both verdicts were tried


def test_li_angle_agrees_with_epsilon_away_from_the_boundary():
    rng = np.random.default_rng(12)
    checked = 0
    for _ in range(40):
        v = rng.normal(size=(3, 3))
        pts = R * v / np.linalg.norm(v, axis=1)[:, None]
        mu = float(rng.uniform(0.05, 1.0))
        Q = q.grasp_quality(pts, SPHERE, mu, edges=16)
        alpha = Q["li"]["alpha_min_deg"]
        if alpha is not None and 0 < alpha < 1.0:
            continue  # near the boundary the pyramid and the cone may differ
        assert Q["li"]["force_closure"] == (Q["epsilon"] > 0)
        checked += 1
    assert checked > 25


def test_bad_arguments_name_themselves():
    with pytest.raises(ValueError, match="mu"):
        q.grasp_quality(EQ120, SPHERE, -1)
    with pytest.raises(ValueError, match="edges"):
        q.grasp_quality(EQ120, SPHERE, 0.5, edges=2)
    with pytest.raises(ValueError, match="contacts"):
        q.grasp_quality(EQ120[:2], SPHERE, 0.5)


def test_final_quality_needs_three_tip_contacts():
    final = {"contacts": [{"finger": 1, "point": [0, 0, 30], "tip": True}],
             "objects": [SPHERE]}
    assert q.final_quality(final, 0.5) is None


def test_episode_carries_the_true_final_objects_and_the_quality(eng):
    from eos_bridge import run_episode

    ep = run_episode(trace=True)
    final = ep.final
    assert final["objects"] == ep.trace[-1]["objects"]
    assert final["objects"] != ep.objects  # orientation moved the object
    best = max(ep.estimated_shapes, key=lambda s: s["confidence"])
    assert final["estimated"] == best
    quality = final["quality"]
    # the thesis's test on the estimate is the controller's own verdict
    est = quality["thesis_estimate"]
    assert est["plane_offset"] == pytest.approx(final["plane_offset"], rel=1e-9)
    assert est["active_closure"] == final["active_closure"]
    assert quality["epsilon"] > 0 and quality["force_closure_lp"]
    assert quality["contact_gap"] < 1e-6
    assert ep.to_json()["final"]["quality"]["torque_scale"] == 30.0
