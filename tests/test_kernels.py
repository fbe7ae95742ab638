"""Properties of the numeric core's per-cycle and rare-call kernels (eos_bridge/sim.py)
that the worked values of tests/test_sim.py do not reach: the per-cycle culling never
drops a contact, a link touches an object exactly when it reaches its surface, the
degenerate-grasp decisions are scale-free and defined, and EP1's reading and slide
keep to the surface they read."""

import math
import random
from types import SimpleNamespace

import numpy as np
import pytest

from eos_bridge import sim

SPHERE = ["sphere", [150.0, 0.0, -40.0, 30.0]]
CYLINDERS = [["cyl", [150.0, 40.0, 0.0, 10.0, -20.0, 20.0]],
             ["cyl", [0.0, 40.0, -30.0, 10.0, 100.0, 200.0]],
             ["cyl", [140.0, 0.0, -30.0, 12.0, -30.0, 30.0]]]


def frame(obj):
    """A Section 3.2 object term read as ``centre``, ``radius``, ``axis`` (a cylinder's
    zero marker; -1 for a sphere) and ``lo``, ``hi`` along it, checked against
    ``sim.object_bounds`` (the box spans lo..hi along the axis, centre +- radius across)."""
    p = [float(v) for v in obj[1]]
    axis = p[:3].index(0.0) if obj[0] == "cyl" else -1
    lo, hi = (p[4], p[5]) if axis >= 0 else (-math.inf, math.inf)
    box = np.array([[c - p[3] for c in p[:3]], [c + p[3] for c in p[:3]]])
    if axis >= 0:
        box[:, axis] = lo, hi
    np.testing.assert_array_equal(sim.object_bounds(obj), box)
    return SimpleNamespace(centre=tuple(p[:3]), radius=p[3], axis=axis, lo=lo, hi=hi)


def random_objects(rng):
    objects = []
    for _ in range(rng.randint(1, 3)):
        if rng.random() < 0.5:
            objects.append(["sphere", [rng.uniform(0, 200), rng.uniform(-80, 80),
                                       rng.uniform(-80, 80), rng.uniform(5, 60)]])
        else:
            axis = rng.choice("xyz")
            c = [rng.uniform(0, 200), rng.uniform(-80, 80), rng.uniform(-80, 80)]
            c["xyz".index(axis)] = 0.0
            lo = rng.uniform(-100, 0)
            objects.append(["cyl", c + [rng.uniform(5, 60), lo, lo + rng.uniform(1, 150)], axis])
    return objects


def test_finger_state_skips_only_objects_out_of_reach():
    """finger_state skips an object whose bounding ball lies beyond a finger's (or a
    link's) reach; finger_contacts tests every link against every object: the same
    joints and contacts on random scenes, many of them touching."""
    rng = random.Random(5)
    touching = 0
    for _ in range(2000):
        objects = random_objects(rng)
        finger = rng.randint(1, 3)
        wrist = (rng.uniform(-50, 150), rng.uniform(-80, 80), rng.uniform(-80, 80))
        angles = (rng.uniform(-90, 90), rng.uniform(-10, 90), rng.uniform(-10, 360))
        joints, links, tip = sim.finger_state(finger, wrist, angles, objects)
        want = sim.finger_contacts(finger, wrist, angles, objects)
        assert joints == want.joints.tolist() and tip == 0
        for j in range(3):
            assert links[j] == [[objects[i][0], p.tolist()] for i, p in want.links[j]]
            touching += bool(links[j])
    assert touching > 300  # the contacts are exercised, not only the skips


@pytest.mark.parametrize("gap, touches", [(1e-6, False), (1e-3, False), (2.0, False),
                                          (-1e-6, True), (-1e-3, True), (-2.0, True)])
def test_a_link_touches_a_sphere_exactly_when_it_reaches_its_surface(gap, touches):
    """A sphere placed beside a link, its surface ``gap`` from the link's middle along
    a perpendicular: the link touches it when the gap is negative, never otherwise."""
    rng = random.Random(int(gap * 1e6))
    for _ in range(300):
        finger = rng.randint(1, 3)
        wrist = (rng.uniform(-20, 120), rng.uniform(-40, 40), rng.uniform(-40, 40))
        angles = (rng.uniform(-90, 90), rng.uniform(0, 360), rng.uniform(0, 360))
        joints = sim.fingertip(finger, wrist, angles)
        j = rng.randrange(3)
        a, b = joints[j], joints[j + 1]
        direction = (b - a) / np.linalg.norm(b - a)
        side = np.cross(direction, [rng.gauss(0, 1) for _ in range(3)])
        side /= np.linalg.norm(side)
        r = rng.uniform(1, 40)
        centre = (a + b) / 2 + side * (r + gap)
        _, links, _ = sim.finger_state(finger, wrist, angles, [["sphere", [*centre, r]]])
        assert bool(links[j]) == touches
        if touches:   # on the surface, or the link's start when it lies inside the solid
            point = links[j][0][1]
            distance = sim.surface_distance(point, ["sphere", [*centre, r]])
            assert abs(distance) < 1e-9 or (point == a.tolist() and distance < 0)


@pytest.mark.parametrize("scale", [1e-3, 1.0, 150.0, 1e5])
def test_degenerate_grasps_are_decided_by_scale_free_thresholds(scale):
    """Two contacts within 1e-12 of the points' scale coincide; a doubled area within
    1e-9 of two edges' product is collinear: decided by the size of the margin, not by
    the last bits, at every scale, and the closure test answers "no closure" for both."""
    s = max(1.0, 2 * scale)
    base = [(scale, 0.0, 0.0), (2 * scale, 0.0, 0.0)]
    cases = {
        "coincide": [(scale, 0.0, 0.0), (scale + 1e-13 * s, 0.0, 0.0), (scale, scale, 0.0)],
        "line": base + [(1.5 * scale, 1e-11 * scale, 0.0)],
        "thin": base + [(1.5 * scale, 1e-7 * scale, 0.0)],
        "short": [(scale, 0.0, 0.0), (scale + 1e-10 * s, 0.0, 0.0), (scale, scale, 0.0)],
    }
    for name, pts in cases.items():
        closure = sim.active_closure(pts, (1.5 * scale, 0.0, 0.0), scale, 0.5)
        if name in ("coincide", "line"):
            with pytest.raises(ValueError, match="coincide" if name == "coincide" else "line"):
                sim.grasp_triangle(*pts)
            assert not closure.non_collinear and not closure.closure
            assert all(math.isnan(a) for a in closure.angles) and math.isnan(closure.plane_offset)
        else:
            angles = sim.grasp_triangle(*pts)
            assert abs(angles.sum() - 180.0) < 1e-9 and closure.non_collinear


@pytest.mark.parametrize("obj", [SPHERE] + CYLINDERS)
def test_ep1_reads_at_the_radially_nearest_surface_point(obj):
    """A contact inside (or just outside) the object is read where its radial meets the
    surface: ep1_reading is ep1_probe there, with that point's normal and frame."""
    rng = random.Random(len(str(obj)))
    s = frame(obj)
    for k in range(200):
        radial = [rng.uniform(-1, 1) for _ in range(3)]
        if s.axis >= 0:
            radial[s.axis] = 0.0
        n = np.array(radial) / np.linalg.norm(radial)
        surface = np.array(s.centre) + n * s.radius
        if s.axis >= 0:
            surface[s.axis] = rng.uniform(s.lo, s.hi)
        inside = surface - n * rng.uniform(-5, 5)
        ku, kv, normal, u, v = sim.ep1_reading(inside, [obj], k, noise=0.001)
        assert np.allclose(normal, n, atol=1e-12)
        assert (ku, kv) == pytest.approx(sim.ep1_probe(surface, obj, k, noise=0.001), abs=1e-12)
        assert abs(np.dot(u, n)) < 1e-12 and abs(np.dot(v, n)) < 1e-12 and abs(u[2]) < 1e-12


@pytest.mark.parametrize("obj", [SPHERE] + CYLINDERS)
def test_next_contact_slides_on_the_touched_surface_and_stops_at_its_edges(obj):
    rng = random.Random(len(str(obj)) + 1)
    s = frame(obj)
    slid = stopped = 0
    for _ in range(400):
        radial = [-1.0, rng.uniform(-1, 1), rng.uniform(-1, 1)]
        if s.axis >= 0:
            radial[s.axis] = 0.0
        if s.axis == 0:
            radial[1] = radial[1] or 1.0
        n = np.array(radial) / np.linalg.norm(radial)
        p = np.array(s.centre) + n * (s.radius - 0.05)
        if s.axis >= 0:
            p[s.axis] = rng.uniform(s.lo, s.hi)
        d = [rng.uniform(-1, 1) for _ in range(3)]
        new = sim.next_contact(p, [obj], d, rng.uniform(0.5, 60))
        if new is None:
            stopped += 1
            continue
        slid += 1
        assert sim.surface_distance(new, obj) == pytest.approx(-0.05, abs=1e-9)
        assert sim.surface_normal(new, obj)[0] < 0      # still on the face the hand sees
        if s.axis >= 0:
            assert s.lo <= new[s.axis] <= s.hi
    if s.axis == 0:    # an x-axis cylinder shows the hand no face that looks along -x
        assert slid == 0
    else:
        assert slid > 100 and stopped > 0
    # a target at the centre (on the axis) has no normal: the slide stops
    assert sim.next_contact(list(s.centre), [obj], [0.0, 0.0, 0.0], 1.0) is None


def test_the_first_surface_slide_meets_the_nearest_object_ahead_not_one_behind_the_hand():
    """next_contact_first (the setting ep1_slide = first_surface): of the objects on the
    slid point's line along +x, the first surface ahead of the fingertip; an object wholly
    behind it (behind the hand) is never met."""
    touched = ["sphere", [150.0, 0.0, -40.0, 30.0]]
    behind = ["sphere", [-300.0, 0.0, -40.0, 10.0]]          # on the same line, behind the wrist
    ahead = ["cyl", [200.0, 0.0, 0.0, 40.0, -60.0, -20.0], "z"]   # behind the touched sphere
    p = [120.05, 0.0, -40.0]
    new = sim.next_contact_first(p, [touched, behind], [0.0, 1.0, 0.0], 2.0)
    assert new == pytest.approx([150.0 - math.sqrt(900.0 - 4.0) + 0.05, 2.0, -40.0])
    # slid past the sphere's silhouette, the line meets the cylinder behind it
    far = sim.next_contact_first(p, [touched, behind, ahead], [0.0, 1.0, 0.0], 31.0)
    assert far == pytest.approx([200.0 - math.sqrt(1600.0 - 961.0) + 0.05, 31.0, -40.0])
    assert sim.next_contact_first(p, [touched, behind], [0.0, 1.0, 0.0], 31.0) is None
