"""Tests of eos_bridge.sim against hand-worked values of the thesis's equations.

Line numbers refer to the seed seeds/000_d9b90850dc172b64.txt.
"""

import doctest
import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from eos_bridge import sim

ORIGIN = np.zeros(3)
finite = st.floats(min_value=-200, max_value=200, allow_nan=False, allow_infinity=False)
vec3 = st.tuples(finite, finite, finite).map(np.array)


def local_tip(finger, angles):
    """Fingertip in the finger's own frame (origin at its link-1 origin)."""
    return sim.fingertip(finger, ORIGIN, angles)[3] - np.array(sim.FINGER_ORIGINS[finger])


def branch(finger):
    return (180.0, 360.0) if finger in sim.ELBOW_UP_FINGERS else (0.0, 180.0)


# ---------------------------------------------------------------------------
# Constants of Listings 16-17
# ---------------------------------------------------------------------------


def test_hand_constants_are_the_listings():
    assert sim.LINK_LENGTHS == (20.0, 50.0, 50.0)
    assert dict(sim.FINGER_ORIGINS) == {1: (0.0, -15.0, 40.0), 2: (0.0, 15.0, 40.0),
                                        3: (0.0, 0.0, -40.0)}
    assert sim.WRIST_RADIUS == 40.0
    with pytest.raises(TypeError):
        sim.FINGER_ORIGINS[1] = (0, 0, 0)  # no mutable module state


def test_docstring_examples():
    result = doctest.testmod(sim)
    assert result.attempted > 0 and result.failed == 0


# ---------------------------------------------------------------------------
# Forward kinematics, (I-1)-(I-7)
# ---------------------------------------------------------------------------


def test_fk_straight_finger3():
    np.testing.assert_allclose(
        sim.fingertip(3, [0, 0, 0], [0, 0, 0]),
        [[0, 0, -40], [20, 0, -40], [70, 0, -40], [120, 0, -40]], atol=1e-12)


def test_fk_straight_elbow_up_with_360():
    np.testing.assert_allclose(sim.fingertip(1, [0, 0, 0], [0, 360, 360])[3],
                               [120, -15, 40], atol=1e-12)
    np.testing.assert_allclose(sim.fingertip(1, [0, 0, 0], [0, 0, 0]),
                               sim.fingertip(1, [0, 0, 0], [0, 360, 360]), atol=1e-12)


def test_fk_finger3_theta2_90_points_up():
    j = sim.fingertip(3, [0, 0, 0], [0, 90, 0])
    np.testing.assert_allclose(j[2], [20, 0, 10], atol=1e-12)
    np.testing.assert_allclose(j[3], [20, 0, 60], atol=1e-12)


def test_fk_finger1_theta2_270_points_down():
    np.testing.assert_allclose(sim.fingertip(1, [0, 0, 0], [0, 270, 360])[3],
                               [20, -15, -60], atol=1e-12)


def test_fk_finger3_l_shape():
    # link 2 up (90), link 3 back to horizontal (90 + 270 = 360)
    np.testing.assert_allclose(sim.fingertip(3, [0, 0, 0], [0, 90, 270])[3],
                               [70, 0, 10], atol=1e-12)


def test_fk_theta1_turns_in_xy_plane_and_adds_wrist():
    j = sim.fingertip(2, [100, 5, -3], [90, 0, 0])
    np.testing.assert_allclose(j[0], [100, 20, 37], atol=1e-12)
    np.testing.assert_allclose(j[3], [100, 140, 37], atol=1e-12)


@given(st.sampled_from([1, 2]), st.floats(-90, 0), st.floats(180, 360), st.floats(180, 360))
def test_fk_elbow_up_matches_printed_form(finger, t1, t2, t3):
    # (I-3) as printed: cos(2pi - t2), cos(4pi - t2 - t3), z = -l2 sin(2pi - t2) - ...
    l1, l2, l3 = sim.LINK_LENGTHS
    a1, a2, a3 = np.radians([t1, t2, t3])
    rho = l1 + l2 * np.cos(2 * np.pi - a2) + l3 * np.cos(4 * np.pi - a2 - a3)
    z = -l2 * np.sin(2 * np.pi - a2) - l3 * np.sin(4 * np.pi - a2 - a3)
    np.testing.assert_allclose(local_tip(finger, [t1, t2, t3]),
                               [rho * np.cos(a1), rho * np.sin(a1), z], atol=1e-9)


@given(st.sampled_from([1, 2, 3]), vec3, st.tuples(finite, finite, finite))
def test_fk_link_lengths_preserved(finger, wrist, angles):
    j = sim.fingertip(finger, wrist, angles)
    assert j.shape == (4, 3)
    np.testing.assert_allclose(np.linalg.norm(np.diff(j, axis=0), axis=1), [20, 50, 50],
                               rtol=1e-9)
    np.testing.assert_allclose(j[0], wrist + np.array(sim.FINGER_ORIGINS[finger]), atol=1e-9)
    assert abs(j[1, 2] - j[0, 2]) < 1e-9  # link 1 stays in the x-y plane


@pytest.mark.parametrize("finger", [0, 4, -1, 1.0, True, "1", None])
def test_fk_bad_finger(finger):
    with pytest.raises(ValueError, match="finger"):
        sim.fingertip(finger, [0, 0, 0], [0, 0, 0])


@pytest.mark.parametrize("wrist, angles, name", [
    ([0, 0], [0, 0, 0], "wrist"), ([0, 0, np.nan], [0, 0, 0], "wrist"),
    ([0, 0, 0], [0, 0], "angles_deg"), ([0, 0, 0], ["a", 0, 0], "angles_deg")])
def test_fk_bad_arrays(wrist, angles, name):
    with pytest.raises(ValueError, match=name):
        sim.fingertip(1, wrist, angles)


# ---------------------------------------------------------------------------
# Inverse kinematics, (I-8)-(I-25)
# ---------------------------------------------------------------------------


@pytest.mark.parametrize("finger, target, expected", [
    (3, [120, 0, 0], [0, 0, 0]),
    (1, [120, 0, 0], [0, 360, 360]),
    (2, [120, 0, 0], [0, 360, 360]),
    (3, [20, 0, 100], [0, 90, 0]),
    (3, [70, 0, 50], [0, 0, 90]),       # cos(theta3) = 0, link 2 horizontal
    (1, [70, 0, -50], [0, 360, 270]),    # the mirror for an elbow-up finger
    (2, [70 / math.sqrt(2), 70 / math.sqrt(2), -50], [45, 360, 270]),
    (1, [70 / math.sqrt(2), -70 / math.sqrt(2), -50], [-45, 360, 270]),
    (1, [20, 0, -100], [0, 270, 360]),
])
def test_ik_worked(finger, target, expected):
    np.testing.assert_allclose(sim.inverse_kinematics(finger, target), expected, atol=1e-9)


@pytest.mark.parametrize("finger, target, constraint", [
    (1, [-1, 0, -10], "px >= 0"),
    (3, [-1, 0, 10], "px >= 0"),
    (1, [50, 0, 1], "pz <= 0"),
    (3, [50, 0, -1], "pz >= 0"),
    (1, [50, 5, -10], "theta1"),
    (2, [50, -5, -10], "theta1"),
    (1, [200, 0, 0], "reach"),
    (3, [20, 0, 101], "reach"),
    (3, [50, 0, 0], "theta2"),         # needs link 2 below horizontal
    (1, [50, 0, 0], "theta2"),
])
def test_ik_outside_workspace_names_constraint(finger, target, constraint):
    with pytest.raises(ValueError, match=constraint):
        sim.inverse_kinematics(finger, target)


def test_ik_bad_finger_and_target():
    with pytest.raises(ValueError, match="finger"):
        sim.inverse_kinematics(5, [100, 0, 0])
    with pytest.raises(ValueError, match="target"):
        sim.inverse_kinematics(3, [100, 0])


@st.composite
def in_branch_angles(draw):
    finger = draw(st.sampled_from([1, 2, 3]))
    lo1, hi1 = sim.THETA1_RANGE[finger]
    lo, hi = branch(finger)
    angles = [draw(st.floats(lo1 + 1, hi1 - 1)), draw(st.floats(lo + 1, hi - 1)),
              draw(st.floats(lo + 1, hi - 1))]
    return finger, np.array(angles)


@given(in_branch_angles())
def test_ik_inverts_fk(case):
    finger, angles = case
    target = local_tip(finger, angles)
    rho = math.hypot(target[0], target[1])
    assume(rho > 1.0 and target[0] >= 0.0)  # theta1 defined, px >= 0 (I-20)
    assume(target[2] <= 0 if finger in sim.ELBOW_UP_FINGERS else target[2] >= 0)
    back = sim.inverse_kinematics(finger, target)
    np.testing.assert_allclose(back, angles, atol=1e-6)
    np.testing.assert_allclose(local_tip(finger, back), target, atol=1e-8)


@given(st.sampled_from([1, 2, 3]), st.floats(0, 125), st.floats(-125, 125), st.floats(-125, 125))
def test_fk_of_ik_is_target_or_named_error(finger, x, y, z):
    target = np.array([x, y, z])
    try:
        angles = sim.inverse_kinematics(finger, target)
    except ValueError as exc:
        assert "outside the workspace" in str(exc)
        assert any(k in str(exc) for k in ("px >=", "pz", "theta1", "theta2", "reach"))
        return
    np.testing.assert_allclose(local_tip(finger, angles), target, atol=1e-7)
    lo1, hi1 = sim.THETA1_RANGE[finger]
    lo, hi = branch(finger)
    assert lo1 - 1e-9 <= angles[0] <= hi1 + 1e-9
    assert lo - 1e-6 <= angles[1] <= hi + 1e-6 and lo - 1e-6 <= angles[2] <= hi + 1e-6


# ---------------------------------------------------------------------------
# Objects and segment contact, Section 3.2 and (5)-(8)
# ---------------------------------------------------------------------------

SPHERE = ["sphere", [0, 0, 0, 10]]
ZCYL = ["cyl", [5, 7, 0, 10, -20, 20]]
XCYL = ["cyl", [0, 5, 5, 10, -30, 30]]
YCYL = ["cyl", [5, 0, 5, 10, -30, 30]]


def contact(p1, p2, obj):
    return sim.segment_contact(np.array(p1, float), np.array(p2, float), obj)


@pytest.mark.parametrize("p1, p2, obj, expected", [
    ([-50, 0, 0], [50, 0, 0], SPHERE, [-10, 0, 0]),
    ([50, 0, 0], [-50, 0, 0], SPHERE, [10, 0, 0]),          # nearest p1 of two
    ([3, 4, -50], [3, 4, 50], SPHERE, [3, 4, -math.sqrt(75)]),  # along z (case iv)
    ([0, -50, 6], [0, 50, 6], SPHERE, [0, -8, 6]),          # along y (case vi)
    ([-50, 10, 0], [50, 10, 0], SPHERE, [0, 10, 0]),        # tangent
    ([-30, -30, 0], [30, 30, 0], SPHERE, [-10 / math.sqrt(2), -10 / math.sqrt(2), 0]),
    ([0, 0, 0], [50, 0, 0], SPHERE, [0, 0, 0]),             # starts inside: p1
    ([10, 0, 0], [50, 0, 0], SPHERE, [10, 0, 0]),           # starts on the surface
    ([4, 4, 4], [4, 4, 4], SPHERE, [4, 4, 4]),              # a point inside (case vii)
    ([-50, 7, 0], [50, 7, 0], ZCYL, [-5, 7, 0]),
    ([5, 7, -10], [5, 7, 10], ZCYL, [5, 7, -10]),           # inside, along the axis
    ([5, 17, -50], [5, 17, 50], ZCYL, [5, 17, -20]),        # lying in the lateral surface
    ([0, 5, -50], [0, 5, 50], XCYL, [0, 5, -5]),
    ([-50, 0, 5], [50, 0, 5], YCYL, [-5, 0, 5]),
    ([8, 0, 5], [50, 0, 5], YCYL, [8, 0, 5]),
])
def test_segment_contact_worked(p1, p2, obj, expected):
    np.testing.assert_allclose(contact(p1, p2, obj), expected, atol=1e-9)


@pytest.mark.parametrize("p1, p2, obj", [
    ([-50, 20, 0], [50, 20, 0], SPHERE),       # misses
    ([-50, 0, 0], [-20, 0, 0], SPHERE),        # stops short
    ([20, 20, 20], [20, 20, 20], SPHERE),      # a point outside
    ([-50, 7, 30], [50, 7, 30], ZCYL),         # beyond Max: lateral surface only
    ([5, 20, -50], [5, 20, 50], ZCYL),         # parallel to the axis, outside
    ([5, 7, 50], [5, 8, 0], ZCYL),             # through the end cap only
    ([-50, 5, 40], [50, 5, 40], XCYL),         # passes above the x-cylinder
])
def test_segment_contact_none(p1, p2, obj):
    assert contact(p1, p2, obj) is None


def test_cylinder_cap_entry_then_side_exit_is_the_side():
    # enters through the top cap (no contact there), meets the side from inside
    np.testing.assert_allclose(contact([5, 7, 30], [25, 7, 10], ZCYL), [15, 7, 20], atol=1e-9)
    np.testing.assert_allclose(contact([5, 7, 30], [25, 7, -10], ZCYL), [15, 7, 10], atol=1e-9)


@pytest.mark.parametrize("obj, match", [
    (["cyl", [0, 3, 0, 10, -1, 10]], "ambiguous"),
    (["cyl", [2, 3, 4, 10, -1, 10]], "ambiguous"),
    (["cyl", [0, 0, 0, 10, -1, 10]], "ambiguous"),
    (["cyl", [0, 3, 0, 10, -1, 10], "y"], "axis tag"),
    (["cyl", [0, 3, 0, 10, -1, 10], "w"], "axis tag"),
    (["cyl", [1, 3, 0, 10, 5, 5]], "Min < Max"),
    (["cyl", [1, 3, 0, -2, 0, 5]], "radius"),
    (["cyl", [1, 3, 0, 10, 5]], "cylinder"),
    (["sphere", [0, 0, 0, 0]], "radius"),
    (["sphere", [0, 0, 0]], "sphere"),
    (["cube", [0, 0, 0, 1]], "shape"),
    ("sphere", "term"),
    (["sphere", [0, 0, "a", 1]], "numeric"),
])
def test_bad_objects(obj, match):
    with pytest.raises(ValueError, match=match):
        sim.segment_contact([0, 0, 0], [1, 1, 1], obj)


def test_axis_tag_disambiguates():
    obj = ["cyl", [0, 3, 0, 10, -1, 10], "z"]  # a z-cylinder centred at x = 0
    np.testing.assert_allclose(contact([-50, 3, 5], [50, 3, 5], obj), [-10, 3, 5], atol=1e-9)
    obj = ["cyl", [0, 3, 0, 10, -1, 10], "x"]
    np.testing.assert_allclose(contact([5, 3, 50], [5, 3, -50], obj), [5, 3, 10], atol=1e-9)


def test_object_bounds_and_surface_helpers():
    np.testing.assert_allclose(sim.object_bounds(["sphere", [1, 2, 3, 4]]),
                               [[-3, -2, -1], [5, 6, 7]])
    np.testing.assert_allclose(sim.object_bounds(ZCYL), [[-5, -3, -20], [15, 17, 20]])
    np.testing.assert_allclose(sim.object_bounds(XCYL), [[-30, -5, -5], [30, 15, 15]])
    assert sim.surface_distance([0, 0, 13], SPHERE) == pytest.approx(3)
    assert sim.surface_distance([0, 0, 4], SPHERE) == pytest.approx(-6)
    assert sim.surface_distance([5, 17, 24], ZCYL) == pytest.approx(4)  # beyond Max
    assert sim.surface_distance([5, 20, 0], ZCYL) == pytest.approx(3)
    np.testing.assert_allclose(sim.surface_normal([5, 17, 3], ZCYL), [0, 1, 0])
    with pytest.raises(ValueError, match="point"):
        sim.surface_normal([5, 7, 3], ZCYL)


segments = st.tuples(vec3, vec3)
spheres = st.tuples(st.floats(-30, 30), st.floats(-30, 30), st.floats(-30, 30),
                    st.floats(1, 60)).map(lambda c: ["sphere", list(c)])


@given(segments, spheres)
def test_sphere_contact_properties(seg, obj):
    p1, p2 = seg
    c, r = np.array(obj[1][:3]), obj[1][3]
    q = sim.segment_contact(p1, p2, obj)
    d = p2 - p1
    t_near = np.clip((c - p1) @ d / (d @ d), 0, 1) if d @ d > 0 else 0.0
    gap = np.linalg.norm(p1 + t_near * d - c) - r  # the segment's closest approach
    if q is None:
        assert gap > -1e-7
        return
    assert gap < 1e-6
    if np.linalg.norm(p1 - c) <= r:
        np.testing.assert_allclose(q, p1)
        return
    assert abs(sim.surface_distance(q, obj)) < 1e-7 * max(1.0, r)
    t = (q - p1) @ d / (d @ d)
    assert -1e-9 <= t <= 1 + 1e-9
    np.testing.assert_allclose(p1 + t * d, q, atol=1e-7)
    before = p1 + np.linspace(0, t, 50)[:-1, None] * d  # nothing nearer p1 is inside
    assert np.all(np.linalg.norm(before - c, axis=1) >= r - 1e-7)


cylinders = st.tuples(st.sampled_from("xyz"), st.floats(-30, 30), st.floats(-30, 30),
                      st.floats(1, 40), st.floats(-60, 0), st.floats(1, 60))


@given(segments, cylinders)
@settings(max_examples=200, deadline=None)
def test_cylinder_contact_properties(seg, cyl):
    p1, p2 = seg
    axis, u, v, r, lo, length = cyl
    k = "xyz".index(axis)
    params = [u, v]
    params.insert(k, 0.0)
    obj = ["cyl", params + [r, lo, lo + length], axis]
    q = sim.segment_contact(p1, p2, obj)
    d = p2 - p1
    ts = np.linspace(0, 1, 2001)
    pts = p1 + ts[:, None] * d
    off = np.delete(pts - np.array(params), k, axis=1)
    f = np.linalg.norm(off, axis=1) - r
    ax = pts[:, k]
    inrange = (ax >= lo) & (ax <= lo + length)
    crossings = np.flatnonzero(inrange[:-1] & inrange[1:] & (np.sign(f[:-1]) != np.sign(f[1:])))
    if q is None:
        assert not (inrange[0] and f[0] < -1e-9)  # p1 inside would be a contact
        assert len(crossings) == 0
        return
    t = (q - p1) @ d / (d @ d) if d @ d > 0 else 0.0
    assert -1e-9 <= t <= 1 + 1e-9
    np.testing.assert_allclose(p1 + t * d, q, atol=1e-6)
    p1_inside = f[0] <= 1e-9 and lo - 1e-9 <= ax[0] <= lo + length + 1e-9
    if p1_inside:
        np.testing.assert_allclose(q, p1)
        return
    assert abs(sim.surface_distance(q, obj)) < 1e-6 * max(1.0, r)
    assert all(ts[i + 1] >= t - 1e-3 for i in crossings)  # no crossing nearer p1


# ---------------------------------------------------------------------------
# Finger contacts (Listing 19 data)
# ---------------------------------------------------------------------------


def test_finger_contacts_per_link():
    objects = [["sphere", [95, 0, -40, 10]], ["sphere", [10, 0, -40, 5]],
               ["sphere", [300, 0, 0, 5]]]
    fc = sim.finger_contacts(3, [0, 0, 0], [0, 0, 0], objects)
    np.testing.assert_allclose(fc.joints, sim.fingertip(3, [0, 0, 0], [0, 0, 0]))
    (i1, q1), = fc.links[0]
    assert i1 == 1
    np.testing.assert_allclose(q1, [5, 0, -40])
    assert fc.links[1] == []
    (i3, q3), = fc.links[2]
    assert i3 == 0
    np.testing.assert_allclose(q3, [85, 0, -40])
    assert sim.finger_contacts(3, [0, 0, 0], [0, 0, 0], []).links == ([], [], [])
    with pytest.raises(ValueError, match=r"objects\[1\]"):
        sim.finger_contacts(3, [0, 0, 0], [0, 0, 0], [objects[0], ["cyl", [0, 0, 0, 1, 0, 1]]])


# ---------------------------------------------------------------------------
# Wrist contact, (9)
# ---------------------------------------------------------------------------

BALL = ["sphere", [50, 0, 0, 30]]  # box x [20, 80], y [-30, 30], z [-30, 30]


@pytest.mark.parametrize("wrist, obj, literal, expected", [
    ([40, 0, 0], BALL, False, True),
    ([40, 0, 0], BALL, True, True),        # MinY = -30 lies in [-40, 40]
    ([10, 0, 0], BALL, False, False),      # Wx outside [MinX, MaxX]
    ([40, 100, 0], BALL, False, False),    # wrist y [60, 140] clear of [-30, 30]
    ([40, 0, -75], BALL, False, False),    # wrist z [-115, -35] ends 5 below MinZ = -30
    ([40, 0, -65], BALL, False, True),     # wrist z [-105, -25] reaches MinZ = -30
])
def test_wrist_contact_worked(wrist, obj, literal, expected):
    assert sim.wrist_contact(wrist, 40, obj, literal=literal) is expected


def test_wrist_contact_edge_overlap_both_readings():
    obj = ["sphere", [50, 65, 0, 30]]  # MinY = 35 inside the wrist's [-40, 40]
    assert sim.wrist_contact([40, 0, 0], 40, obj)
    assert sim.wrist_contact([40, 0, 0], 40, obj, literal=True)


def test_wrist_contact_object_larger_than_wrist():
    big = ["cyl", [50, 0, 0, 60, -200, 200], "z"]  # box y [-60, 60] covers [-40, 40]
    assert sim.wrist_contact([40, 0, 0], 40, big) is True
    assert sim.wrist_contact([40, 0, 0], 40, big, literal=True) is False  # (9) as printed


def test_wrist_contact_bad_args():
    with pytest.raises(ValueError, match="radius"):
        sim.wrist_contact([0, 0, 0], 0, BALL)
    with pytest.raises(ValueError, match="wrist"):
        sim.wrist_contact([0, 0], 40, BALL)


# ---------------------------------------------------------------------------
# EP1, Section 4.1 and Appendix III
# ---------------------------------------------------------------------------


@pytest.mark.parametrize("R", [5.0, 30.0, 200.0])
def test_ep1_noise_free_is_exact(R):
    ku, kv = sim.ep1_probe([R, 0, 0], ["sphere", [0, 0, 0, R]], 3, noise=0)
    assert ku == pytest.approx(1 / R, abs=1e-12) and kv == pytest.approx(1 / R, abs=1e-12)
    ku, kv = sim.ep1_probe([0, 0, R], ["sphere", [0, 0, 0, R]], 3, noise=(0, 0))  # n vertical
    assert ku == pytest.approx(1 / R, abs=1e-12) and kv == pytest.approx(1 / R, abs=1e-12)


def test_ep1_converges_as_noise_falls():
    obj, point = ["sphere", [0, 0, 0, 30]], [0, 30, 0]
    errors = [np.mean([abs(sim.ep1_probe(point, obj, s, noise=n)[0] - 1 / 30)
                       for s in range(200)]) for n in (1e-2, 1e-3, 1e-4)]
    assert errors[0] > 5 * errors[1] > 25 * errors[2]


def test_ep1_noise_model_is_the_documented_one():
    # k = theta_m / s_m - 1/rf, theta = s (k + 1/rf), draws (s_u, theta_u, s_v, theta_v)
    R, s, seed = 30.0, sim.EP1_ROLL_LENGTH, 11
    z = np.random.default_rng(seed).standard_normal(4)
    obj, point = ["sphere", [0, 0, 0, R]], [R, 0, 0]
    ku, kv = sim.ep1_probe(point, obj, seed, noise=(0.0, 0.002))
    assert ku - 1 / R == pytest.approx(0.002 * z[1] / s, rel=1e-9)
    assert kv - 1 / R == pytest.approx(0.002 * z[3] / s, rel=1e-9)
    ku, kv = sim.ep1_probe(point, obj, seed, noise=(0.002, 0.0))
    assert ku == pytest.approx(s * (1 / R + 1) / (s + 0.002 * z[0]) - 1, rel=1e-12)
    ku, kv = sim.ep1_probe(point, obj, seed, noise=0, rolls=0.25, probe_radius=2.0)
    assert ku == pytest.approx(1 / R, abs=1e-12)


def test_ep1_seeded():
    obj, point = ["sphere", [0, 0, 0, 30]], [30, 0, 0]
    assert sim.ep1_probe(point, obj, 7) == sim.ep1_probe(point, obj, 7)
    assert sim.ep1_probe(point, obj, 7) != sim.ep1_probe(point, obj, 8)


def relative_error(R, seeds=400):
    obj = ["sphere", [0, 0, 0, R]]
    ks = np.array([sim.ep1_probe([R, 0, 0], obj, s) for s in range(seeds)])
    return float(np.mean(np.abs(ks * R - 1)))


def test_ep1_accuracy_falls_with_relative_radius():
    # Charlebois, Section 4.1.3 (seed line 2388): accuracy falls as the relative
    # curvature radius of the object w.r.t. the probe increases.
    e10, e30, e60 = relative_error(10), relative_error(30), relative_error(60)
    assert e10 < e30 < e60
    assert e60 > 3 * e10


def test_ep1_defaults_keep_r30_a_sphere():
    obj = ["sphere", [0, 0, 0, 30]]
    classes = [sim.classify_curvature(*sim.ep1_probe([0, -30, 0], obj, s)) for s in range(500)]
    assert classes.count("sphere") / len(classes) > 0.95
    big = ["sphere", [0, 0, 0, 150]]
    classes = [sim.classify_curvature(*sim.ep1_probe([0, -150, 0], big, s)) for s in range(500)]
    assert classes.count("sphere") / len(classes) < 0.6  # R >> probe degrades


def test_ep1_z_cylinder_side():
    obj = ["cyl", [5, 7, 0, 20, -50, 50]]
    ku, kv = sim.ep1_probe([5, 27, 10], obj, 0, noise=0)
    assert ku == pytest.approx(1 / 20, abs=1e-12) and kv == pytest.approx(0, abs=1e-12)
    ku, kv = sim.ep1_probe([5 + 20 / math.sqrt(2), 7 + 20 / math.sqrt(2), 0], obj, 1)
    assert ku == pytest.approx(1 / 20, abs=0.015) and kv == pytest.approx(0, abs=0.015)


def test_ep1_x_cylinder_top_and_side():
    obj = ["cyl", [0, 10, 20, 5, -50, 50]]
    ku, kv = sim.ep1_probe([3, 10, 25], obj, 0, noise=0)   # n = +z: u falls back to y
    assert ku == pytest.approx(0.2, abs=1e-12) and kv == pytest.approx(0, abs=1e-12)
    ku, kv = sim.ep1_probe([3, 15, 20], obj, 0, noise=0)   # n = +y: u = z x n = -x
    assert ku == pytest.approx(0, abs=1e-12) and kv == pytest.approx(0.2, abs=1e-12)


@pytest.mark.parametrize("point, obj", [
    ([31, 0, 0], ["sphere", [0, 0, 0, 30]]),
    ([0, 0, 0], ["sphere", [0, 0, 0, 30]]),
    ([5, 27, 60], ["cyl", [5, 7, 0, 20, -50, 50]]),   # beyond Max
])
def test_ep1_point_off_surface(point, obj):
    with pytest.raises(ValueError, match="point"):
        sim.ep1_probe(point, obj, 0)


def test_ep1_tolerance_and_bad_args():
    obj = ["sphere", [0, 0, 0, 30]]
    sim.ep1_probe([30 + 1e-8, 0, 0], obj, 0)  # within the default tolerance: no error
    for kwargs, name in [({"seed": -1}, "seed"), ({"seed": 1.5}, "seed"),
                         ({"seed": True}, "seed"), ({"rolls": 0}, "rolls"),
                         ({"noise": -1}, "noise"), ({"noise": (1, 2, 3)}, "noise"),
                         ({"probe_radius": 0}, "probe_radius")]:
        args = {"seed": 0, **kwargs}
        seed = args.pop("seed")
        with pytest.raises(ValueError, match=name):
            sim.ep1_probe([30, 0, 0], obj, seed, **args)


# ---------------------------------------------------------------------------
# Curvature classes, (10)-(15)
# ---------------------------------------------------------------------------


@pytest.mark.parametrize("ku, kv, expected", [
    (1 / 30, 1 / 30, "sphere"),
    (1 / 30, 1 / 35, "sphere"),
    (1 / 20, 1 / 30, "sphere"),          # ratio exactly 1.5
    (1 / 150, 1 / 150, "sphere"),        # radius exactly r_max is not beyond it
    (1 / 151, 1 / 151, "flat"),
    (0.0, 0.0, "flat"),
    (1e-4, -1e-4, "flat"),
    (1 / 1000, 1 / 300, "flat"),         # both beyond max, not equal
    (1 / 30, 0.0, "cylinder"),
    (0.0, 1 / 30, "cylinder"),
    (1 / 30, -1e-3, "cylinder"),
    (1 / 30, 1 / 100, "paraboloid"),
    (1 / 10, 1 / 30, "paraboloid"),
    (1 / 30, -1 / 30, "hyperboloid"),
    (-1 / 50, 1 / 10, "hyperboloid"),
    (-1 / 30, -1 / 30, "sphere"),        # concave: classed by magnitude
    (-1 / 30, 0.0, "cylinder"),
])
def test_classify_table(ku, kv, expected):
    assert sim.classify_curvature(ku, kv) == expected


def test_classify_keywords():
    assert sim.classify_curvature(1 / 30, 1 / 100, ratio=4) == "sphere"
    assert sim.classify_curvature(1 / 30, 1 / 100, r_max=50) == "cylinder"
    assert sim.classify_curvature(1 / 30, 1 / 100, r_max=20) == "flat"
    for kwargs, name in [({"r_max": 0}, "r_max"), ({"ratio": 0.5}, "ratio")]:
        with pytest.raises(ValueError, match=name):
            sim.classify_curvature(0.1, 0.1, **kwargs)
    with pytest.raises(ValueError, match="ku"):
        sim.classify_curvature(math.nan, 0.1)
    with pytest.raises(ValueError, match="kv"):
        sim.classify_curvature(0.1, math.inf)


curv = st.one_of(st.just(0.0), st.floats(-1, 1, allow_nan=False))


@given(curv, curv)
def test_classify_exhaustive_disjoint_symmetric(ku, kv):
    r_max, ratio = sim.R_MAX, sim.SPHERE_RATIO
    fu, fv = abs(ku) * r_max < 1, abs(kv) * r_max < 1
    big, small = max(abs(ku), abs(kv)), min(abs(ku), abs(kv))
    table = {
        "flat": fu and fv,
        "cylinder": fu != fv,
        "hyperboloid": not fu and not fv and ku * kv < 0,
        "sphere": not fu and not fv and ku * kv > 0 and big <= ratio * small,
        "paraboloid": not fu and not fv and ku * kv > 0 and big > ratio * small,
    }
    assert sum(table.values()) == 1
    got = sim.classify_curvature(ku, kv)
    assert table[got]
    assert sim.classify_curvature(kv, ku) == got
    assert sim.classify_curvature(-ku, -kv) == got


# ---------------------------------------------------------------------------
# Grasp triangle and active closure, (17)-(22)
# ---------------------------------------------------------------------------


def circle_points(degrees, r=30.0, x=0.0):
    """Points at the given polar angles on the circle of radius r in the plane x."""
    return np.array([[x, r * math.cos(math.radians(a)), r * math.sin(math.radians(a))]
                     for a in degrees])


def test_grasp_triangle_equilateral_and_right():
    np.testing.assert_allclose(sim.grasp_triangle(*circle_points([90, 210, 330])), [60, 60, 60])
    np.testing.assert_allclose(sim.grasp_triangle([0, 0, 0], [3, 0, 0], [0, 4, 0]),
                               [90, math.degrees(math.atan2(4, 3)),
                                math.degrees(math.atan2(3, 4))])


@given(vec3, vec3, vec3)
def test_grasp_triangle_sums_to_180(a, b, c):
    try:
        angles = sim.grasp_triangle(a, b, c)
    except ValueError:
        cross = np.linalg.norm(np.cross(b - a, c - a))
        assert cross <= 1e-6 * max(1.0, np.linalg.norm(b - a) * np.linalg.norm(c - a))
        return
    assert angles.sum() == pytest.approx(180, abs=1e-9)
    assert np.all(angles > 0)


@pytest.mark.parametrize("pts", [
    ([0, 0, 0], [1, 1, 1], [2, 2, 2]),
    ([0, 0, 0], [0, 0, 0], [2, 2, 2]),
    ([5, 5, 5], [5, 5, 5], [5, 5, 5]),
])
def test_grasp_triangle_degenerate(pts):
    with pytest.raises(ValueError, match="p1, p2, p3"):
        sim.grasp_triangle(*pts)
    with pytest.raises(ValueError, match="p2"):
        sim.grasp_triangle([0, 0, 0], [1, 1], [0, 0, 1])


def test_plane_offset_max_hand_worked():
    # r = 30, mu = 0.5: sin(atan 0.5) = 0.5 / sqrt(1.25), so 30 * 0.4472135955 = 13.416407865
    res = sim.active_closure(circle_points([90, 210, 330]), [0, 0, 0], 30, 0.5)
    assert res.plane_offset_max == pytest.approx(13.416407864998739, rel=1e-12)
    assert res.plane_offset_max == pytest.approx(30 * 0.5 / math.sqrt(1.25))


def test_active_closure_equilateral_on_great_circle():
    res = sim.active_closure(circle_points([90, 210, 330]), [0, 0, 0], 30, 0.5)
    assert res.plane_offset == pytest.approx(0, abs=1e-12)
    np.testing.assert_allclose(res.angles, [60, 60, 60])
    assert res.non_collinear and res.angles_ok and res.offset_ok and res.closure


@pytest.mark.parametrize("x, ok", [(10.0, True), (13.0, True), (14.0, False), (20.0, False)])
def test_active_closure_plane_offset(x, ok):
    # contacts on the small circle where the plane x = const cuts the sphere
    r_small = math.sqrt(30 ** 2 - x ** 2)
    res = sim.active_closure(circle_points([90, 210, 330], r_small, x), [0, 0, 0], 30, 0.5)
    assert res.plane_offset == pytest.approx(x)
    assert res.angles_ok
    assert res.offset_ok is ok and res.closure is ok


def test_active_closure_obtuse_triangle():
    res = sim.active_closure(circle_points([0, 10, 20]), [0, 0, 0], 30, 0.5)
    assert res.angles[1] == pytest.approx(170)  # inscribed angle over the 340-degree arc
    assert not res.angles_ok and res.offset_ok and not res.closure


def test_active_closure_right_angle_is_allowed():
    res = sim.active_closure(circle_points([0, 90, 180]), [0, 0, 0], 30, 0.5)
    assert res.angles[1] == pytest.approx(90)
    assert res.angles_ok and res.closure


def test_active_closure_collinear_and_frictionless():
    res = sim.active_closure([[0, 0, 0], [0, 1, 1], [0, 2, 2]], [0, 0, 0], 30, 0.5)
    assert not res.non_collinear and not res.closure and math.isnan(res.plane_offset)
    res = sim.active_closure(circle_points([90, 210, 330]), [0, 0, 0], 30, 0.0)
    assert res.plane_offset_max == 0.0 and not res.offset_ok  # (22) is strict


def test_active_closure_cylinder():
    # z-cylinder, axis through (50, 0), r = 20; grasp plane x = 60, parallel to the axis
    y = math.sqrt(20 ** 2 - 10 ** 2)
    pts = [[60, y, 10], [60, -y, 10], [60, y, -10]]
    res = sim.active_closure(pts, [50, 0, 0], 20, 1.0, axis="z")
    assert res.plane_offset == pytest.approx(10)
    assert res.plane_offset_max == pytest.approx(20 * math.sin(math.pi / 4))
    assert res.closure
    y = math.sqrt(20 ** 2 - 15 ** 2)
    pts = [[65, y, 10], [65, -y, 10], [65, y, -10]]
    res = sim.active_closure(pts, [50, 0, 0], 20, 1.0, axis="z")
    assert res.plane_offset == pytest.approx(15) and not res.closure
    # plane perpendicular to the axis: normals lie in the plane, d = 0
    pts = circle_points([90, 210, 330], 20, 7.0)
    res = sim.active_closure(pts, [-3, 0, 0], 20, 0.1, axis="x")
    assert res.plane_offset == pytest.approx(0, abs=1e-12) and res.closure


def test_active_closure_bad_args():
    pts = circle_points([90, 210, 330])
    for args, name in [((pts[:2], [0, 0, 0], 30, 0.5), "contacts"),
                       ((pts, [0, 0], 30, 0.5), "center"),
                       ((pts, [0, 0, 0], 0, 0.5), "radius"),
                       ((pts, [0, 0, 0], 30, -0.1), "mu")]:
        with pytest.raises(ValueError, match=name):
            sim.active_closure(*args)
    with pytest.raises(ValueError, match="axis"):
        sim.active_closure(pts, [0, 0, 0], 30, 0.5, axis="w")
