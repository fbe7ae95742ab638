"""The initial condition of Section 2.2.1 and the contact-position map of Figure 39.

Line numbers refer to the seed seeds/000_d9b90850dc172b64.txt.
"""

import dataclasses
import doctest
import math

import numpy as np
import pytest

from eos_bridge.episode import scene as S
from eos_bridge import sim
from eos_bridge.episode.scene import ArgumentError, initial_scene



def links_touching(scene):
    """Every (finger, link, object index, point) contact of the open hand at the start."""
    found = []
    for f in (1, 2, 3):
        contacts = sim.finger_contacts(f, scene.wrist, scene.angles[f], scene.env)
        for link, hits in enumerate(contacts.links, start=1):
            found.extend((f, link, i, p) for i, p in hits)
    return found


def assert_one_tip_contact(scene):
    """Only the touching finger's tip touches, on the touched object, at `contact`."""
    tip = sim.fingertip(scene.finger, scene.wrist, scene.angles[scene.finger])[3]
    np.testing.assert_allclose(tip, scene.contact, atol=1e-12)
    assert abs(sim.surface_distance(tip, scene.env[scene.touched])) < 1e-9
    found = links_touching(scene)
    assert [(f, link, i) for f, link, i, _ in found] == [(scene.finger, 3, scene.touched)]
    np.testing.assert_allclose(found[0][3], tip, atol=1e-9)
    for term in scene.env:
        assert not sim.wrist_contact(scene.wrist, sim.WRIST_RADIUS, term)


# ---------------------------------------------------------------------------
# The map
# ---------------------------------------------------------------------------


def test_positions_are_1_and_every_ring_by_sector():
    names = S.positions()
    assert names[0] == "1" and len(names) == 1 + 4 * 8 == len(set(names))
    assert {"1", "2a", "3a", "3f", "3g", "4f", "4g", "5f", "5g"} <= set(names)  # seed 3351-3468
    assert names[1:9] == ["2a", "2b", "2c", "2d", "2e", "2f", "2g", "2h"]


def test_position_angles():
    assert S.position_angles("1") == (0.0, 0.0)
    assert S.position_angles("2a") == (15.0, 22.5)
    assert S.position_angles("5h") == (60.0, 337.5)
    assert S.position_angles("3F") == (30.0, 247.5)  # names are case-insensitive


def test_clockwise_from_twelve_seen_from_the_hand():
    # Seen from the hand (looking +x, z up) screen-right is -y, Figure 39's "-Y axis"
    # (seed line 3340) and Table 5's "right: Ymax < Yo" (line 1497).
    dy, dz = S.front_offset("3b", 1.0)
    assert dy < 0 < dz  # b: up and to the right
    dy, dz = S.front_offset("3d", 1.0)
    assert dy < 0 and dz < 0  # d: down and to the right
    dy, dz = S.front_offset("3g", 1.0)
    assert dy > 0 < dz  # g: up and to the left


@pytest.mark.parametrize("ring", [2, 3, 4, 5])
def test_f_and_g_share_their_horizontal_placement(ring):
    # "the number of cycles at each of these positions is identical and so is their
    # horizontal placement" (seed lines 3462-3463): mirror images about the horizontal.
    f = S.front_offset(f"{ring}f", 30.0)
    g = S.front_offset(f"{ring}g", 30.0)
    assert f[0] == pytest.approx(g[0]) and f[1] == pytest.approx(-g[1])


def test_ring_radius_in_the_front_view():
    for name in S.positions()[1:]:
        alpha = S.RING_POLAR_DEG[int(name[0])]
        assert np.linalg.norm(S.front_offset(name, 30.0)) == pytest.approx(30 * math.sin(math.radians(alpha)))


@pytest.mark.parametrize("position", S.positions())
def test_sphere_surface_point_is_at_the_ring_polar_angle(position):
    p, n = S.surface_point("sphere", 30.0, position)
    assert np.linalg.norm(p) == pytest.approx(30.0)
    np.testing.assert_allclose(n, p / 30.0)
    alpha, _ = S.position_angles(position)
    assert math.degrees(math.acos(-n[0])) == pytest.approx(alpha, abs=1e-9)
    np.testing.assert_allclose(p[1:], S.front_offset(position, 30.0))


@pytest.mark.parametrize("axis", ["z", "y"])
@pytest.mark.parametrize("position", S.positions())
def test_cylinder_surface_point_carries_the_front_view_offset(axis, position):
    p, n = S.surface_point("cylinder", 30.0, position, axis=axis)
    np.testing.assert_allclose(p[1:], S.front_offset(position, 30.0))  # the same (y, z)
    i = "xyz".index(axis)
    radial = p.copy()
    radial[i] = 0.0
    assert np.linalg.norm(radial) == pytest.approx(30.0)  # on the lateral surface
    assert n[i] == 0.0 and np.linalg.norm(n) == pytest.approx(1.0) and n[0] < 0


# ---------------------------------------------------------------------------
# Scenes
# ---------------------------------------------------------------------------


def test_baseline_scene():
    s = initial_scene()
    assert s.env == [["sphere", [150.0, 0.0, -40.0, 30.0]]]
    assert s.wrist == [0.0, 0.0, 0.0] and s.contact == [120.0, 0.0, -40.0]
    assert s.angles == {1: [0.0, 360.0, 360.0], 2: [0.0, 360.0, 360.0], 3: [0.0, 0.0, 0.0]}
    assert (s.finger, s.position, s.primary, s.touched, s.case) == (3, "1", 0, 0, None)
    assert s.normal == [-1.0, 0.0, 0.0]
    assert_one_tip_contact(s)


def test_scene_is_frozen():
    s = initial_scene()
    with pytest.raises(dataclasses.FrozenInstanceError):
        s.finger = 2


@pytest.mark.parametrize("shape,axis", [("sphere", "z"), ("cylinder", "z"), ("cylinder", "y")])
@pytest.mark.parametrize("position", S.positions())
def test_finger3_touches_every_position_with_its_tip_only(shape, axis, position):
    # Table 11 (seed line 3375): finger 3 ran at every position.
    s = initial_scene(shape=shape, axis=axis, position=position)
    assert_one_tip_contact(s)
    assert s.normal[0] < 0  # the contact faces the hand


@pytest.mark.parametrize("finger", [1, 2])
def test_fingers_1_and_2_at_position_1(finger):
    s = initial_scene(finger=finger)
    origin = np.array(sim.FINGER_ORIGINS[finger])
    np.testing.assert_allclose(s.contact, origin + [120, 0, 0])
    np.testing.assert_allclose(s.env[0][1][:3], origin + [150, 0, 0])
    assert_one_tip_contact(s)


def test_finger2_double_contact_positions_are_table_10s():
    # With finger 2 on an r30 sphere, exactly 4f, 4g, 5f, 5g put finger 1 inside the
    # sphere: the positions of Table 10 with a "double finger contact" (seed lines
    # 3404-3411).  By default a start with another finger touching is refused.
    refused = []
    for p in S.positions():
        try:
            initial_scene(finger=2, position=p)
        except ArgumentError as error:
            assert error.argument == "position" and "finger 1" in str(error)
            refused.append(p)
    assert refused == ["4f", "4g", "5f", "5g"]
    s = initial_scene(finger=2, position="5f", allow_other_contacts=True)
    assert {(f, link) for f, link, _, _ in links_touching(s)} == {(2, 3), (1, 3)}


def test_finger1_mirror_positions():
    refused = [p for p in S.positions()
               if not _fits(finger=1, position=p)]
    assert refused == ["4b", "4c", "5b", "5c"]


def _fits(**kwargs):
    try:
        initial_scene(**kwargs)
        return True
    except ArgumentError:
        return False


def test_center_places_the_object_and_moves_the_wrist():
    base = initial_scene(position="3c")
    moved = initial_scene(position="3c", center=[10.0, -20.0, 30.0])
    assert moved.env[0][1][:3] == [10.0, -20.0, 30.0]
    shift = np.array(moved.wrist) - np.array(base.wrist)
    np.testing.assert_allclose(np.array(moved.contact) - base.contact, shift, atol=1e-12)
    np.testing.assert_allclose(np.array(moved.env[0][1][:3]) - base.env[0][1][:3], shift,
                               atol=1e-12)
    assert_one_tip_contact(moved)


def test_cylinder_terms():
    s = initial_scene(shape="cylinder")  # finger 3, position 1: Yc = 0 -> ambiguous
    assert s.env == [["cyl", [150.0, 0.0, 0.0, 30.0, -80.0, 0.0], "z"]]
    assert s.length == S.DEFAULT_CYLINDER_LENGTH == 80.0 and s.axis == "z"
    s2 = initial_scene(shape="cylinder", finger=2, length=60)
    assert s2.env == [["cyl", [150.0, 15.0, 0.0, 30.0, 10.0, 70.0]]]  # plain: one zero
    s3 = initial_scene(shape="cylinder", axis="y")
    assert s3.env == [["cyl", [150.0, 0.0, -40.0, 30.0, -40.0, 40.0]]]
    for s_ in (s, s2, s3):
        sim.object_bounds(s_.env[0])  # readable by the numeric core


def test_object_term_tags_only_ambiguous_cylinders():
    assert S.object_term("cylinder", [1, 2, 3], 5, axis="x", length=4) == \
        ["cyl", [0.0, 2.0, 3.0, 5.0, -1.0, 3.0]]
    assert S.object_term("cylinder", [1, 0, 3], 5, axis="x", length=4) == \
        ["cyl", [0.0, 0.0, 3.0, 5.0, -1.0, 3.0], "x"]
    assert S.object_term("sphere", [1, 2, 3], 5) == ["sphere", [1.0, 2.0, 3.0, 5.0]]


def test_position_off_a_short_cylinder():
    with pytest.raises(ArgumentError) as info:
        initial_scene(shape="cylinder", length=20, position="5a")
    assert info.value.argument == "position"


def test_cylinder_along_x_has_no_position():
    with pytest.raises(ArgumentError) as info:
        initial_scene(shape="cylinder", axis="x")
    assert info.value.argument == "axis"


def test_object_inside_the_wrist_names_radius():
    with pytest.raises(ArgumentError) as info:
        initial_scene(radius=300, position="5a")
    assert info.value.argument == "radius" and "wrist" in str(info.value)


@pytest.mark.parametrize("kwargs,argument", [
    (dict(radius=-3), "radius"), (dict(radius=0), "radius"), (dict(radius="30"), "radius"),
    (dict(radius=float("nan")), "radius"), (dict(radius=True), "radius"),
    (dict(shape="cube"), "shape"), (dict(shape="cyl"), "shape"),
    (dict(case="sphere-VI"), "case"), (dict(case=3), "case"),
    (dict(finger=0), "finger"), (dict(finger=4), "finger"), (dict(finger=2.0), "finger"),
    (dict(finger=True), "finger"),
    (dict(position="6z"), "position"), (dict(position=""), "position"),
    (dict(position=None), "position"), (dict(position="1a"), "position"),
    (dict(axis="w"), "axis"), (dict(axis=None), "axis"),
    (dict(center=[1, 2]), "center"), (dict(center="1,2,3"), "center"),
    (dict(center=[1, 2, "a"]), "center"), (dict(center=[1, 2, float("inf")]), "center"),
    (dict(length=0, shape="cylinder"), "length"), (dict(length=-1, shape="cylinder"), "length"),
    (dict(case="cylinder-II", shape="sphere"), "shape"),
    (dict(case="cylinder-II", axis="y"), "axis"),
    (dict(allow_other_contacts="yes"), "allow_other_contacts"),
])
def test_bad_arguments_name_themselves(kwargs, argument):
    with pytest.raises(ValueError) as info:
        initial_scene(**kwargs)
    assert isinstance(info.value, ArgumentError)
    assert info.value.argument == argument
    assert str(info.value).startswith(argument + " ")


def test_radius_message_shows_the_number():
    with pytest.raises(ArgumentError, match=r"^radius must be a number from 0.01 to 1000, got -3$"):
        initial_scene(radius=-3)


# ---------------------------------------------------------------------------
# Composite objects (Figures 33, 36; seed lines 3127-3292)
# ---------------------------------------------------------------------------


def table5_class(scene):
    """Table 5 (seed line 1487): where the secondary lies w.r.t. the primary's centre."""
    (xmin, ymin, zmin), (xmax, ymax, zmax) = sim.object_bounds(scene.env[1])
    lo, hi = sim.object_bounds(scene.env[0])
    xo, yo, zo = (lo + hi) / 2
    for name, holds in (("above", zmin >= zo), ("below", zmax < zo), ("in-front", xmax < xo),
                        ("behind", xmin > xo), ("right", ymax < yo), ("left", ymin > yo)):
        if holds:
            return name
    return "other"


@pytest.mark.parametrize("case,where", [
    ("sphere-II", "behind"), ("sphere-III", "left"), ("sphere-IV", "above"),
    ("sphere-V", "in-front"), ("cylinder-II", "behind"), ("cylinder-III", "left"),
    ("cylinder-IV", "above"), ("cylinder-V", "in-front")])
def test_secondary_features_lie_where_the_case_says(case, where):
    s = initial_scene(case=case)
    assert len(s.env) == 2 and table5_class(s) == where
    primary, secondary = s.env
    assert primary[0] == ("sphere" if case.startswith("sphere") else "cyl")
    assert secondary[0] == ("cyl" if case.startswith("sphere") else "sphere")
    assert s.finger == 2 and s.primary == 0  # finger 2, seed lines 3139, 3217
    assert s.touched == (1 if case.endswith("-V") else 0)
    assert_one_tip_contact(s)


@pytest.mark.parametrize("case", ["sphere-I", "cylinder-I"])
def test_case_I_is_the_simple_object(case):
    s = initial_scene(case=case)
    simple = initial_scene(shape=case.split("-")[0], finger=2)
    assert s.env == simple.env and s.case == case


def test_case_contact_is_at_the_yz_centre():
    # "at the y-z plane center of the object" (seed line 3140), also in case V where
    # the finger touches the secondary feature in front.
    for case in S.CASES:
        s = initial_scene(case=case)
        lo, hi = sim.object_bounds(s.env[0])
        np.testing.assert_allclose(s.contact[1:], ((lo + hi) / 2)[1:], atol=1e-9)


def test_cylinder_case_III_is_80_units_across():
    # "the radius of the cylinder was 30 units and the radius of the sphere was 10
    # units, thus the combined height of this object is 80 units" (seed lines 3596-3598),
    # once the object is turned for the side grasp; before, it is 80 across in y.
    s = initial_scene(case="cylinder-III")
    boxes = np.array([sim.object_bounds(t) for t in s.env])
    assert boxes[:, 1, 1].max() - boxes[:, 0, 1].min() == pytest.approx(80.0)
    assert s.env[1][1][3] == S.SECONDARY_RADIUS == 10.0


def test_sphere_case_IV_is_under_the_graspable_height():
    # Section 5.5 (seed lines 3586-3589): within 5% of 80 units is not graspable.
    s = initial_scene(case="sphere-IV")
    boxes = np.array([sim.object_bounds(t) for t in s.env])
    assert boxes[:, 1, 2].max() - boxes[:, 0, 2].min() < 0.95 * 80


def test_case_names_are_case_insensitive_and_finger_can_be_chosen():
    s = initial_scene(case="Sphere-ii", finger=3)
    assert s.case == "sphere-II" and s.finger == 3
    assert_one_tip_contact(s)


def test_doctests():
    result = doctest.testmod(S)
    assert result.attempted > 0 and result.failed == 0
