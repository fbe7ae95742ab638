"""Where the composite objects' secondary features are touched (Figures 35 and 38).

Line numbers refer to the seed seeds/000_d9b90850dc172b64.txt.  The captions of
Figure 38 (seed lines 3280-3286) name who meets the cylinder-based objects'
sphere: cylinder cases II and III "Sphere Contact (Finger 3)", case IV
"Cylinder Contact (Fingers 1, 2, & 3)" (the sphere is not met).  Figure 35 (seed
lines 3185-3198): sphere case III "No Cylinder Contact", case IV "Cylinder
Contact (Fingers 1 & 2)" early in shape matching (cycle 15, seed line 3204).
These are read from the traces: a link contact whose shape is the secondary's.
Sphere case II (finger 3 at cycle 154) and cylinder case II are not reproduced
(docs/fidelity-pass2.md): they are asserted as the thesis has them and marked as
known differences (``xfail(strict=True)``), so that a change that brings either
back is seen.
"""

import pytest

from eos_bridge import run_episode


def first_touches(episode, secondary):
    """{finger: (cycle, stage)} of the first link contact with the secondary's shape."""
    first = {}
    for entry in episode.trace:
        for finger, contact in entry["contacts"].items():
            if any(point[0] == secondary for link in contact[1:] for point in link):
                first.setdefault(int(finger), (entry["cycle"], entry["stage"]))
    return first


def test_cylinder_case_iii_sphere_met_by_finger_3_in_the_wrap():
    # the -90 degree turn about x (Table 6's Front Side Grasp of a cylinder) brings
    # the sphere on the left (+y) under the cylinder, in finger 3's path
    episode = run_episode(case="cylinder-III", max_cycles=150, trace=True)
    touched = first_touches(episode, "sphere")
    assert set(touched) == {3}, touched
    cycle, stage = touched[3]
    trace = episode.trace
    matching = next(e["cycle"] for e in trace if e["agent"] == "orientation")
    assert stage == "info" and cycle > matching   # met as the wrap is attempted


@pytest.mark.xfail(strict=True, reason="a known difference (docs/fidelity-pass2.md, 'Not "
                   "reproduced'): in the assumed scene the wrap passes short of the sphere "
                   "behind the cylinder (finger 3 within 5.0 units at seed 0); none touches it")
def test_cylinder_case_ii_sphere_met_by_finger_3():
    # Figure 38, case II: "Sphere Contact (Finger 3)" (seed line 3286)
    episode = run_episode(case="cylinder-II", trace=True)
    assert set(first_touches(episode, "sphere")) == {3}


def test_cylinder_case_iv_sphere_not_met():
    episode = run_episode(case="cylinder-IV", trace=True)
    assert first_touches(episode, "sphere") == {}
    assert episode.outcome == "tip_grasp"


@pytest.mark.xfail(strict=True, reason="a known difference (docs/fidelity-pass2.md, 'Not "
                   "reproduced'): in the assumed scene the wrap passes short of the cylinder "
                   "behind the sphere (fingers 1 and 3 within 3.1 units at seed 0); none "
                   "touches it")
def test_sphere_case_ii_cylinder_met_by_finger_3_well_into_shape_matching():
    # Figure 35, case II: "Cylinder Contact (Finger 3)", "well into the shape matching
    # period, cycle #154" (seed lines 3191, 3200-3202)
    episode = run_episode(case="sphere-II", trace=True)
    touched = first_touches(episode, "cyl")
    assert set(touched) == {3}, touched
    matching = next(e["cycle"] for e in episode.trace if e["agent"] == "orientation")
    cycle, stage = touched[3]
    assert stage == "info" and cycle > matching + 30   # not at its beginning (case IV's 15)


def test_sphere_case_iii_cylinder_not_met():
    episode = run_episode(case="sphere-III", trace=True)
    assert first_touches(episode, "cyl") == {}


def test_sphere_case_iv_cylinder_met_by_fingers_1_and_2_early_in_shape_matching():
    episode = run_episode(case="sphere-IV", trace=True)
    touched = first_touches(episode, "cyl")
    assert set(touched) == {1, 2}, touched
    matching = next(e["cycle"] for e in episode.trace if e["agent"] == "orientation")
    assert all(stage == "info" and matching < cycle <= matching + 30
               for cycle, stage in touched.values()), (matching, touched)
