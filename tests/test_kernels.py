"""The plain-float kernels of the rare calls (eos_bridge/sim.py) give the results of the
forms they replaced bit for bit: the grasp triangle's angles those of numpy's row-wise
formula, the collinearity decisions made on plain sums of squares those made on
numpy's lengths (sim._collinearity_exact), and the one-object shortcuts of EP1 and
next_contact the answers of the general path over several objects."""

import math
import random
import struct
import threading

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from eos_bridge import seeding, sim


def bits(value):
    """A result's exact form: floats by their bytes, containers element by element."""
    if isinstance(value, float):
        return struct.pack("<d", value)
    if isinstance(value, (list, tuple)):
        return type(value).__name__, [bits(v) for v in value]
    return value


def numpy_angles(pts):
    """The grasp triangle's angles as the vectorised numpy code computed them."""
    p = np.array(pts, dtype=float)
    a = np.roll(p, -1, axis=0) - p
    b = np.roll(p, -2, axis=0) - p
    norms = np.linalg.norm(np.cross(a, b), axis=-1)
    dots = np.einsum("ij,ij->i", a, b)
    return np.degrees(np.arctan2(norms, dots)).tolist()


def triangles(rng, n):
    """Random triangles over many scales, a fifth of them nearly degenerate (near
    both thresholds of the collinearity test), some on integer coordinates."""
    out = []
    for _ in range(n):
        scale = 10.0 ** rng.uniform(-3, 5)
        p0 = tuple(rng.uniform(-1, 1) * scale for _ in range(3))
        p1 = tuple(rng.uniform(-1, 1) * scale for _ in range(3))
        mode = rng.random()
        if mode < 0.15:    # nearly on the line p0 p1, up to the collinearity threshold
            t = rng.uniform(-2, 2)
            eps = 10.0 ** rng.uniform(-18, -6) * scale
            p2 = tuple(a + t * (b - a) + rng.uniform(-1, 1) * eps for a, b in zip(p0, p1))
        elif mode < 0.2:   # nearly p0, up to the coincidence threshold
            eps = 1e-12 * max(1.0, scale) * rng.choice([0.5, 1.0, 1.0 + 1e-13, 2.0])
            p2 = tuple(a + rng.uniform(-1, 1) * eps for a in p0)
        else:
            p2 = tuple(rng.uniform(-1, 1) * scale for _ in range(3))
        pts = (p0, p1, p2)
        if rng.random() < 0.1:
            pts = tuple(tuple(float(round(v)) for v in q) for q in pts)
        out.append(pts)
    return out


def test_angles_and_collinearity_are_the_reference_forms_bit_for_bit():
    rng = random.Random(10)
    decided = {None: 0, "two of the points coincide": 0, "the points lie on one straight line": 0}
    for pts in triangles(rng, 10000):
        problem = sim._collinearity(pts)
        assert problem == sim._collinearity_exact(pts), pts
        fused, angles, g = sim._triangle(pts)       # the one pass of grasp_triangle
        assert fused == problem, pts
        decided[problem] += 1
        if problem is None:
            assert bits(angles) == bits(numpy_angles(pts)), pts
            assert bits(sim._triangle_angles(pts)) == bits(angles)
            p = np.array(pts)
            assert bits(list(g)) == bits(np.cross(p[1] - p[0], p[2] - p[0]).tolist()), pts
    assert min(decided.values()) > 50  # every verdict is exercised


def test_a_decision_at_a_threshold_is_the_exact_lengths_one():
    # an edge of exactly the coincidence threshold, and just either side of it
    for k in (1.0, 1.0 + 2**-52, 1.0 - 2**-53):
        pts = ((0.0, 0.0, 0.0), (1e-12 * k, 0.0, 0.0), (0.0, 1.0, 0.0))
        assert sim._collinearity(pts) == sim._collinearity_exact(pts)
    assert sim._collinearity(((0.0, 0.0, 0.0), (1e-12, 0.0, 0.0), (0.0, 1.0, 0.0))) \
        == "two of the points coincide"
    # beyond the plain range: the exact lengths decide
    big = ((0.0, 0.0, 0.0), (1e70, 0.0, 0.0), (0.0, 1e70, 0.0))
    assert sim._collinearity(big) is None


coord = st.floats(-200, 200)


@settings(max_examples=300, deadline=None)
@given(pts=st.tuples(*[st.tuples(coord, coord, coord)] * 3))
def test_collinearity_decisions_agree_on_arbitrary_points(pts):
    assert sim._collinearity(pts) == sim._collinearity_exact(pts)


SPHERE = ["sphere", [150.0, 0.0, -40.0, 30.0]]
CYLINDERS = [["cyl", [150.0, 40.0, 0.0, 10.0, -20.0, 20.0]],
             ["cyl", [0.0, 40.0, -30.0, 10.0, 100.0, 200.0]],
             ["cyl", [140.0, 0.0, -30.0, 12.0, -30.0, 30.0]]]
FAR = ["sphere", [-5000.0, 0.0, 0.0, 1.0]]   # never the nearest object


@pytest.mark.parametrize("obj", [SPHERE] + CYLINDERS)
def test_one_object_shortcuts_are_the_general_path(obj):
    """With one object, EP1 and next_contact take its distance from the norm they need
    anyway; with a second, far object they go the general way: the same answers."""
    one = sim._plain_env([obj])
    two = sim._plain_env([obj, FAR])
    rng = random.Random(hash(str(obj)) % 1000)
    read = 0
    for _ in range(1500):
        s = one[0]
        direction = [rng.uniform(-1, 1) for _ in range(3)]
        # points near the object's surface (within 12), so that most readings succeed
        radial = [rng.uniform(-1, 1) for _ in range(3)]
        if s.axis >= 0:
            radial[s.axis] = 0.0
        norm = float(np.linalg.norm(radial)) or 1.0
        depth = s.radius + rng.uniform(-12, 12)
        p = [c + r / norm * depth for c, r in zip((s.cx, s.cy, s.cz), radial)]
        if s.axis >= 0:
            p[s.axis] = rng.uniform(s.lo - 5, s.hi + 5)
        p = tuple(p)
        seed, noise = rng.randrange(2**40), rng.choice([0.0, 0.001])
        answers = []
        for shapes in (one, two):
            try:
                answers.append(sim._ep1_reading_plain(p, shapes, seed, 0.5, noise, noise,
                                                      10.0, noise))
            except ValueError as error:
                answers.append(str(error))
        assert bits(answers[0]) == bits(answers[1]), p
        read += not isinstance(answers[0], str)
        slid = [sim._next_contact_plain(p, shapes, direction, 3.0, 0.05) for shapes in (one, two)]
        assert bits(slid[0]) == bits(slid[1]), p
    assert read > 500


def test_the_probe_is_the_public_functions_on_the_surface():
    # the probe's own normal and gap come from one norm: same readings as the public
    # ep1_probe, which checks the surface and takes the normal by the public path
    for obj in [SPHERE] + CYLINDERS:
        s = sim._plain_env([obj])[0]
        for k in range(50):
            p = sim.next_contact([s.cx - s.radius, s.cy + 0.1, s.cz + 0.1 * k % 3], [obj],
                                 [0.0, 1.0, 0.0], 0.5 + k, depth=0.0)
            if p is None:
                continue
            got = sim._ep1_probe_plain(s, tuple(p), k, 0.5, 0.001, 0.001, 1.0, 1e-6, 0.001)
            u, v = sim._tangent_frame(sim._surface_normal_plain(s, p))
            ku, kv = sim._normal_curvature(s, u), sim._normal_curvature(s, v)
            draws = np.random.default_rng(k).standard_normal(4)
            want = ((0.5 * (ku + 1.0) + 0.001 * draws[1]) / (0.5 + 0.001 * draws[0]) - 1.0,
                    (0.5 * (kv + 1.0) + 0.001 * draws[3]) / (0.5 + 0.001 * draws[2]) - 1.0)
            assert bits(got) == bits(want)


@pytest.mark.parametrize("setter", ["direct", "dict"])
def test_both_state_setters_give_default_rng(setter, monkeypatch):
    if setter == "dict":
        monkeypatch.setattr(seeding, "_DIRECT", False)
    elif seeding._direct_state_setter() is None:
        pytest.skip("numpy's PCG64 state is not laid out as the direct setter needs")
    monkeypatch.setattr(seeding, "_LOCAL", threading.local())   # a new generator
    for seed in [0, 5, 63, 64, 2**32 - 1, 2**32, 2**32 + 1, 2**64 - 1] + list(range(1000, 1100)):
        assert seeding.seeded_normals(seed) == np.random.default_rng(seed).standard_normal(4).tolist()
    words = seeding._LOCAL.drawer[0]
    assert (words is None) == (setter == "dict")


def test_seeded_normals_from_several_threads_at_once_are_default_rng():
    """Each thread draws on its own generator: readings interleaved across threads
    are each seed's default_rng draws."""
    seeds = [[t * 1000 + 7 * k for k in range(300)] for t in range(4)]
    got = {}

    def run(t):
        got[t] = [seeding.seeded_normals(seed) for seed in seeds[t]]

    threads = [threading.Thread(target=run, args=(t,)) for t in range(4)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    for t in range(4):
        assert got[t] == [np.random.default_rng(s).standard_normal(4).tolist() for s in seeds[t]]


def test_finger_state_near_the_surface_is_the_segment_test_and_the_exact_clearance():
    """Objects placed against a link, at their radius plus or minus 1e-12 .. 3: the
    contacts and tip status of finger_state are those of the segment test of every
    link and of the object's distance on numpy's rounding (no plain-norm filter)."""
    rng = random.Random(3)
    touched = 0
    for _ in range(3000):
        wrist = (rng.uniform(-20, 120), rng.uniform(-40, 40), rng.uniform(-40, 40))
        finger = rng.choice([1, 2, 3])
        angles = (rng.uniform(-90, 90), rng.uniform(0, 360), rng.uniform(0, 360))
        joints = sim._fk_scalar(finger, *wrist, *angles)
        j, t = rng.randrange(3), rng.choice([0.0, 1.0, rng.random()])
        at = [joints[j][q] + t * (joints[j + 1][q] - joints[j][q]) for q in range(3)]
        r = 10 ** rng.uniform(-2, 1.8)
        gap = rng.choice([0.0, 1.0, -1.0]) * 10 ** rng.uniform(-12, 0.5)
        n = [rng.gauss(0, 1) for _ in range(3)]
        if rng.random() < 0.4:
            norm = math.sqrt(sum(v * v for v in n))
            obj = ["sphere", [at[q] + n[q] / norm * (r + gap) for q in range(3)] + [r]]
        else:
            axis = rng.randrange(3)
            n[axis] = 0.0
            norm = math.sqrt(sum(v * v for v in n)) or 1.0
            centre = [at[q] + n[q] / norm * (r + gap) for q in range(3)]
            centre[axis] = 0.0
            lo = at[axis] - rng.choice([0.0, rng.uniform(0, 50)])
            obj = ["cyl", centre + [r, lo, lo + rng.uniform(1e-6, 50)], "xyz"[axis]]
        shapes = sim._plain_env([obj])
        _, links, tip = sim._finger_state(finger, *wrist, angles, shapes, True, 10.0)
        want = []
        for k in range(3):
            p1, p2 = joints[k], joints[k + 1]
            u = sim._segment_t_scalar(p1, p2, shapes[0])
            want.append([] if u is None else [[obj[0], [p1[q] + u * (p2[q] - p1[q])
                                                        for q in range(3)]]])
        assert bits(links) == bits(want), (obj, wrist, finger, angles)
        if links[2]:
            clear = sim._surface_distance_plain(shapes[0], joints[3]) > sim.PROBE_RADIUS
            far = math.dist(joints[3], links[2][0][1]) > 10.0
            assert tip == (0 if clear else 2 if far else 1)
        touched += any(links)
    assert touched > 1500


def test_finger_state_skips_only_links_that_touch_nothing():
    """The per-cycle finger_state skips an object beyond a finger's (or a link's) reach
    of its bounding ball; finger_contacts tests every link against every object: the
    joints and contact points are the same bit for bit, and the wrist's overlap test
    on plain fields is the interval overlap of the objects' bounding boxes."""
    rng = random.Random(5)
    touching = 0
    for _ in range(3000):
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
                objects.append(["cyl", c + [rng.uniform(5, 60), lo, lo + rng.uniform(0, 150)], axis])
        finger = rng.randint(1, 3)
        wrist = (rng.uniform(-50, 150), rng.uniform(-80, 80), rng.uniform(-80, 80))
        angles = (rng.uniform(-90, 90), rng.uniform(-10, 90), rng.uniform(-10, 360))
        joints, links, _ = sim.finger_state(finger, wrist, angles, objects)
        want = sim.finger_contacts(finger, wrist, angles, objects)
        assert bits(joints) == bits(want.joints.tolist())
        for j in range(3):
            assert bits(links[j]) == bits([[objects[i][0], p.tolist()] for i, p in want.links[j]])
            touching += bool(links[j])
        r = rng.uniform(1, 60)
        expected = []
        for i, o in enumerate(objects):
            (x0, y0, z0), (x1, y1, z1) = sim.object_bounds(o)
            if (x0 <= wrist[0] <= x1 and y0 <= wrist[1] + r and y1 >= wrist[1] - r
                    and z0 <= wrist[2] + r and z1 >= wrist[2] - r):
                expected.append([o[0], i])
        assert sim.wrist_touching(wrist, r, objects) == expected
    assert touching > 500  # the contacts are exercised, not only the skips


# ----------------------------------------------------------------------------------
# The rewritten EP1 and active-closure kernels against main 0110f4e's, verbatim
# (tests/sim_reference.py): the same results bit for bit, the same errors

import sim_reference as ref  # noqa: E402 - tests/ is on the path (conftest)


def outcome(function, *args):
    """The result of ``function(*args)`` in its exact form, or its error's type and text."""
    try:
        return bits(function(*args))
    except (ValueError, ZeroDivisionError, OverflowError) as error:
        return type(error).__name__, str(error)


def near_surface(rng, s, spread):
    """A point within ``spread`` of the surface of the plain object ``s``."""
    radial = [rng.uniform(-1, 1) for _ in range(3)]
    if rng.random() < 0.2:                   # some on an axis or a coordinate plane
        radial[rng.randrange(3)] = 0.0
    if s.axis >= 0:
        radial[s.axis] = 0.0
    norm = math.sqrt(sum(r * r for r in radial)) or 1.0
    depth = s.radius + rng.uniform(-spread, spread)
    p = [c + r / norm * depth for c, r in zip((s.cx, s.cy, s.cz), radial)]
    if s.axis >= 0:
        p[s.axis] = rng.uniform(s.lo - 5, s.hi + 5)
    if rng.random() < 0.1:
        p = [float(round(v * 2)) / 2 for v in p]     # on halves: the exact-square paths
    return tuple(p)


@pytest.mark.parametrize("obj", [SPHERE] + CYLINDERS + [["sphere", [1e9, 0.0, 0.0, 1e-3]]])
def test_ep1_kernels_are_the_reference_bit_for_bit(obj):
    shapes = sim._plain_env([obj])
    s = shapes[0]
    rng = random.Random(len(str(obj)))
    for k in range(2000):
        p = near_surface(rng, s, rng.choice([1e-9, 1e-3, 12.0]))
        seed, noise = rng.randrange(2**40), rng.choice([0.0, 0.001, 0.3])
        for many in (shapes, sim._plain_env([obj, FAR])):
            args = (p, many, seed, 0.5, noise, noise, 10.0, noise)
            assert outcome(sim._ep1_reading_plain, *args) == outcome(ref._ep1_reading_plain, *args), p
        tol = rng.choice([1e-6, 1e-3, 0.0])
        args = (s, p, seed, 0.5, noise, noise, 1.0, tol, noise)
        assert outcome(sim._ep1_probe_plain, *args) == outcome(ref._ep1_probe_plain, *args), p
        n = sim._vector([rng.uniform(-1, 1) for _ in range(3)], "n")
        if k % 7 == 0:
            n = (0.0, 0.0, rng.choice([1.0, -1.0]))      # vertical: the fallback direction
        assert bits(sim._tangent_frame(n)) == bits(ref._tangent_frame(n))


def test_the_probe_on_a_sphere_decides_at_the_thresholds_as_numpy_norm():
    s = sim._plain_env([SPHERE])[0]
    for gap in (1e-6, 1e-6 * (1 + 1e-15), 1e-6 * (1 - 1e-15), 0.0, -1e-6):
        p = (s.cx - (s.radius + gap), s.cy, s.cz)
        for tol in (1e-6, abs(gap)):
            args = (s, p, 3, 0.5, 0.001, 0.001, 1.0, tol, 0.001)
            assert outcome(sim._ep1_probe_plain, *args) == outcome(ref._ep1_probe_plain, *args)
    centre = ["sphere", [0.0, 0.0, 0.0, 1e-13]]      # the centre check's threshold
    c = sim._plain_env([centre])[0]
    for r in (1e-13, 1e-12, 1e-12 * (1 + 1e-15), 2e-12):
        args = (c, (r, 0.0, 0.0), 3, 0.5, 0.0, 0.0, 1.0, 1.0, 0.0)
        assert outcome(sim._ep1_probe_plain, *args) == outcome(ref._ep1_probe_plain, *args)


def test_triangle_and_active_closure_are_the_reference_bit_for_bit():
    rng = random.Random(6)
    for pts in triangles(rng, 6000):
        assert bits(sim._triangle(pts)) == bits(ref._triangle(pts)), pts
        centre = tuple(rng.uniform(-1, 1) * 100 for _ in range(3))
        if rng.random() < 0.2:
            centre = tuple(float(round(v)) for v in centre)
        radius, mu = rng.uniform(0.1, 50), rng.choice([0.0, 0.3, 0.5, 1.0])
        for axis in (-1, 0, 1, 2):
            args = (pts, centre, radius, mu, axis)
            assert outcome(sim._active_closure_plain, *args) \
                == outcome(ref._active_closure_plain, *args), args


def test_the_collinearity_scale_skips_what_max_of_abs_skips():
    # the scale is max(1.0, abs(x0), ...): by comparisons it is the same double
    for pts in [((0.0, -0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)),
                ((-3.0, 2.0, 1.0), (3.0, -2.0, 1.0), (0.5, 0.5, -3.0)),
                ((-1e70, 0.0, 0.0), (1.0, 1.0, 1.0), (2.0, 3.0, 4.0))]:
        assert sim._decide_collinearity(pts, 1.0, 1.0, 1.0, 1.0) \
            == ref._decide_collinearity(pts, 1.0, 1.0, 1.0, 1.0)


# ----------------------------------------------------------------------------------
# The fast paths of the rare calls' kernels (sim._triangle_fast, sim._unit_dot, the
# guards of sim._norm, sim._tangent_lists, sim._active_closure_fields) against the
# reference forms, bit for bit, with the edge cases their exactness arguments use

def special_triangles():
    """Right angles at each vertex (a zero dot, whose sign the fast path may flip),
    signed zeros, thin triangles near the collinearity test's thresholds, and
    coordinates at the ends of the plain range, beyond it, tiny, infinite, NaN."""
    out = []
    right = [(0.0, 0.0, 0.0), (3.0, 0.0, 0.0), (0.0, 4.0, 0.0)]
    for k in range(3):               # the right angle at vertex k
        pts = right[k:] + right[:k]
        out.append(tuple(pts))
        out.append(tuple(tuple(-v for v in p) for p in pts))        # -0.0 coordinates
        out.append(tuple((v, -0.0, w) for v, _, w in pts))
    for big in (1e10, 1e58, 2e59, 5e59, 1e60, 1e61, 1e150):
        out.append(((0.0, 0.0, 0.0), (big, 0.0, 0.0), (0.0, big, 0.0)))
        out.append(((big, big, 0.0), (big, -big, 1.0), (-big, 0.5 * big, big)))
    for tiny in (1e-11, 1e-12, 1e-13, 1e-100, 1e-200, 1e-310):
        out.append(((0.0, 0.0, 0.0), (tiny, 0.0, 0.0), (0.0, tiny, 0.0)))
        out.append(((100.0, 0.0, 0.0), (100.0 + tiny * 1e3, 0.0, 0.0), (100.0, 1.0, 0.0)))
    for eps in (1e-7, 1e-9, 1.0000001e-9, 0.9999999e-9, 1e-10, 1e-16):
        out.append(((0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.5, eps, 0.0)))      # collinear?
        out.append(((0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (1.0 + eps, eps, 0.0)))
    for scale in (1.0, 1e3):         # a thin triangle with a short edge of 2e-12 scale
        out.append(((0.0, 0.0, 0.0), (scale, 0.0, 0.0), (0.0, 2.1e-12 * scale, 0.0)))
        out.append(((0.0, 0.0, 0.0), (scale, 0.0, 0.0), (0.0, 1.9e-12 * scale, 0.0)))
    for bad in (math.inf, -math.inf, math.nan):
        for k in range(9):
            coords = [1.0, 2.0, 3.0, 4.0, -5.0, 6.0, 7.0, 8.0, -9.0]
            coords[k] = bad
            out.append((tuple(coords[0:3]), tuple(coords[3:6]), tuple(coords[6:9])))
    return out


def test_fast_triangle_is_the_reference_bit_for_bit():
    rng = random.Random(17)
    fast = 0
    cases = triangles(rng, 20000) + special_triangles()
    for pts in cases:
        assert outcome(sim._triangle, pts) == outcome(ref._triangle, pts), pts
        quick = sim._triangle_fast(pts)
        if quick is None:
            continue
        want = ref._triangle(pts)
        fast += 1                        # only where the verdict is None, the same values
        assert want[0] is None, pts
        assert bits(quick) == bits((want[1],) + tuple(want[2])), pts
    for pts in cases:                    # grasp_triangle's kernel: the answer or the error
        assert outcome(sim._grasp_triangle_plain, *pts) == outcome(
            lambda *p: _reference_grasp(p), *pts), pts
    assert fast > 0.7 * len(cases)       # the common case is the fast one


def _reference_grasp(pts):
    problem, angles, _ = ref._triangle(pts)
    if problem is not None:
        raise ValueError(f"p1, p2, p3 make no grasp triangle: {problem}")
    return angles


def test_numpy_arctan2_of_a_signed_zero_is_the_same():
    # _triangle_fast may give a zero dot the other sign: atan2(n, +0) = atan2(n, -0)
    y = np.array([1.0, 5e-324, 1e-300, 0.5, 3.0, 1e300, 7.0, 2.0 ** 52] * 2)
    for n in (1, 2, 3, 4, 16):
        plus, minus = np.zeros(n), np.zeros(n)
        minus[:] = -0.0
        assert np.arctan2(y[:n], plus).tobytes() == np.arctan2(y[:n], minus).tobytes()


def unit_vectors(rng, n):
    out = []
    for _ in range(n):
        v = [rng.gauss(0, 1) for _ in range(3)]
        mode = rng.random()
        if mode < 0.2:
            v[rng.randrange(3)] = rng.choice([0.0, -0.0])
        elif mode < 0.3:
            v[rng.randrange(3)] = rng.choice([1e-250, -1e-120, 1e-101, 5e-324])
        norm = math.sqrt(sum(x * x for x in v))
        out.append(tuple(x / norm for x in v))
    return out


def test_unit_dot_is_the_exact_fused_dot_bit_for_bit():
    rng = random.Random(23)
    for x in unit_vectors(rng, 6000):
        y = []
        for _ in range(3):
            mode = rng.random()
            if mode < 0.15:
                y.append(float(rng.randint(-300, 300)))                       # short
            elif mode < 0.25:
                y.append(rng.choice([0.0, -0.0, 5e-324, 1e-101, 1e-99, 1e99, 1e100,
                                     1.0000001e100, 1e200, -1e300]))
            else:
                y.append(rng.uniform(-1, 1) * 10.0 ** rng.uniform(-120, 120))
        want = sim._fma_exact(x[2], y[2], sim._fma_exact(x[1], y[1], x[0] * y[0]))
        assert bits(sim._unit_dot(*x, *y)) == bits(want), (x, y)
        assert bits(sim._dot(x, y)) == bits(want), (x, y)


def test_norm_guards_are_the_exact_norm_bit_for_bit():
    rng = random.Random(29)
    edges = [1e-60, 1e60, 1e-61, 1e61, 1.0000000000000002e-60, 0.9999999999999999e60,
             1e-120, 1e-160, 1e154, 1e-200, 0.5, 3.0, 2.0 ** 26 + 1.0, 0.0, -0.0]
    for _ in range(6000):
        v = []
        for _ in range(3):
            if rng.random() < 0.3:
                v.append(rng.choice(edges) * rng.choice([1.0, -1.0]))
            else:
                v.append(rng.uniform(-1, 1) * 10.0 ** rng.uniform(-70, 70))
        assert outcome(sim._norm, tuple(v)) == outcome(sim._norm_exact, tuple(v)), v


def test_tangent_lists_are_the_reference_frame_bit_for_bit():
    rng = random.Random(31)
    normals = [(0.0, 0.0, 1.0), (0.0, 0.0, -1.0), (-0.0, 0.0, 1.0), (0.0, -0.0, -1.0),
               (-0.0, -0.0, 1.0), (1.0, 0.0, 0.0), (-1.0, -0.0, 0.0), (0.0, 1.0, -0.0),
               (-0.0, -1.0, 0.0), (1e-10, 0.0, 1.0), (0.6, 0.8, 0.0), (-0.6, 0.0, -0.8)]
    normals += [tuple(v / math.sqrt(sum(w * w for w in n)) for v in n)
                for n in ([rng.gauss(0, 1) for _ in range(3)] for _ in range(3000))]
    for n in normals:
        u, v = sim._tangent_lists(*n)
        assert bits((tuple(u), tuple(v))) == bits(ref._tangent_frame(n)), n
        assert bits(sim._tangent_frame(n)) == bits(ref._tangent_frame(n)), n


def test_active_closure_fields_are_the_reference_in_its_order():
    rng = random.Random(37)
    centres = [(150.0, 0.0, -40.0), (0.0, 0.0, 0.0), (1e99, 0.0, 1.0), (1e101, 2.0, 3.0),
               (-1e200, 5.0, 0.0), (1e-300, 0.0, -0.0)]
    cases = [(((140.0, -20.0, -20.0), (140.0, 20.0, -20.0), (125.0, 0.0, -50.0)), c)
             for c in centres]
    cases += [(pts, tuple(rng.uniform(-1, 1) * 10.0 ** rng.uniform(-3, 4) for _ in range(3)))
              for pts in triangles(rng, 3000)]
    cases += [(pts, (1.0, 2.0, 3.0)) for pts in special_triangles() if pts[0][0] == pts[0][0]]
    cases += [(((0.0, 0.0, k), (10.0, 0.0, 0.0), (0.0, 10.0, 1.0)), (0.0, 0.0, 0.0))
              for k in (5.0, 0.0, -0.0)]        # a contact on the z axis (and on x's, y's)
    for pts, centre in cases:
        r = rng.choice([30.0, 0.5, 1e-3])
        mu = rng.choice([0.0, -0.0, 0.5, 0.5, 1.0, 1e-300, 1e300, math.inf])
        for axis in (-1, 0, 1, 2):
            args = (pts, centre, r, mu, axis)
            want = outcome(lambda *a: tuple(ref._active_closure_plain(*a)), *args)
            assert outcome(sim._active_closure_fields, *args) == want, args
            assert outcome(lambda *a: tuple(sim._active_closure_plain(*a)), *args) == want
    assert sim._active_closure_plain(*cases[0], 30.0, 0.5, -1)._fields == sim.ActiveClosure._fields


@pytest.mark.parametrize("obj", [SPHERE] + CYLINDERS + [["sphere", [1e9, 0.0, 0.0, 1e-3]]])
def test_next_contact_is_the_reference_bit_for_bit(obj):
    shapes = sim._plain_env([obj])
    s = shapes[0]
    rng = random.Random(len(str(obj)) + 1)
    for _ in range(3000):
        p = near_surface(rng, s, rng.choice([1e-9, 1e-3, 12.0]))
        d = tuple(rng.choice([0.0, -0.0, 1.0, rng.uniform(-1, 1)]) for _ in range(3))
        step = rng.choice([0.5, 3.0, 5.0, 1e-12])
        for many in (shapes, sim._plain_env([obj, FAR])):
            args = (p, many, d, step, rng.choice([0.05, 0.0]))
            assert outcome(sim._next_contact_plain, *args) == outcome(ref._next_contact_plain, *args)
    centre = (s.cx, s.cy, s.cz)     # a target at the centre (or on the axis): no normal
    assert sim._next_contact_plain(centre, shapes, (0.0, 0.0, 0.0), 1.0, 0.05) is None
