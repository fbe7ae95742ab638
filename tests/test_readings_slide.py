"""M3: an EP1 slide that meets the first surface along its way over all objects.

``ep1_slide`` = ``first_surface`` (docs/fidelity.md, "Named settings: the third pass"):
:func:`eos_bridge.sim.next_contact_first` against :func:`~eos_bridge.sim.next_contact`
on worked geometry, and sphere case V, whose probe creeps along the small front cylinder
with the default and reaches the sphere behind it with ``first_surface``.
"""

import math

import pytest

from eos_bridge import run_episode, sim

#: Sphere case V's scene at the start (Figure 33): the sphere behind the small cylinder.
CASE_V = [["sphere", [160.0, 15.0, 40.0, 30.0]], ["cyl", [130.0, 15.0, 0.0, 10.0, 20.0, 60.0]]]


def test_one_object_is_next_contact():
    env = [["sphere", [130.0, 0.0, 0.0, 30.0]]]
    point = [100.0, 0.0, 0.0]
    for direction in ([0.0, 1.0, 0.0], [0.0, 0.0, -1.0]):
        assert sim.next_contact_first(point, env, direction, 5.0) == \
            sim.next_contact(point, env, direction, 5.0)


def test_the_slide_off_the_small_cylinder_meets_the_sphere():
    # at y 24.3 on the r 10 cylinder (y 5 ... 25), 5 more along +y leaves it: the
    # default's radial projection pulls the tip back onto the cylinder, near its
    # silhouette; the first surface along +x at y 29.3, z 45 is the sphere's
    point = [130.0 - math.sqrt(100.0 - 9.3 ** 2) + 0.05, 24.3, 45.0]
    on_cylinder = sim.next_contact(point, CASE_V, [0.0, 1.0, 0.0], 5.0)
    assert on_cylinder[1] < 25.0 and on_cylinder[0] < 130.0
    got = sim.next_contact_first(point, CASE_V, [0.0, 1.0, 0.0], 5.0)
    want_x = 160.0 - math.sqrt(900.0 - 14.3 ** 2 - 5.0 ** 2) + 0.05
    assert got == pytest.approx([want_x, 29.3, 45.0], abs=1e-9)


def test_the_nearer_surface_wins_and_a_miss_fails():
    # at y 20 both lie on the line along x: the cylinder's front (121.34) is nearer
    # the hand than the sphere's (about 130.4)
    got = sim.next_contact_first([121.0, 15.0, 45.0], CASE_V, [0.0, 1.0, 0.0], 5.0)
    assert got == pytest.approx([130.0 - math.sqrt(75.0) + 0.05, 20.0, 45.0], abs=1e-9)
    # far to the side: no object on the line
    assert sim.next_contact_first([121.0, 15.0, 45.0], CASE_V, [0.0, -1.0, 0.0], 50.0) is None


def test_sphere_case_v_finds_the_sphere_in_shape_description():
    """Seed lines 3209-3212: in case V both shapes are found during shape description.
    In the second pass's model (every third-pass reading reverted) the grasp comes only
    after 888 info cycles at seed 0 (nothing touches from the centring on the front
    cylinder onwards, for hundreds of cycles); with ``first_surface`` alone case V is
    475 + 229, beside case I's 475 + 188 there."""
    second = {"ep1_set_period": "info", "orientation_push": "estimate",
              "ep3_start_rate": "assumed", "decrease_rule": "factor", "ep1_slide": "touched"}
    ep = run_episode(seed=0, case="sphere-V", params=dict(second, ep1_slide="first_surface"))
    assert ep.outcome == "tip_grasp"
    assert (ep.cycles["info"], ep.cycles["grasp"]) == (475, 229)
    assert run_episode(seed=0, case="sphere-V", params=second).cycles["info"] == 888
