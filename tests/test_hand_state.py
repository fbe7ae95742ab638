"""The per-cycle path (sim.hand_state on plain floats) agrees with the validated core."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from eos_bridge import sim

angle = st.floats(-30.0, 390.0, allow_nan=False)
coord = st.floats(-60.0, 60.0, allow_nan=False)


def objects_strategy():
    sphere = st.builds(lambda x, y, z, r: ["sphere", [x, y, z, r]],
                       st.floats(60, 200), coord, coord, st.floats(5, 45))
    cyl_z = st.builds(lambda x, y, r, lo, h: ["cyl", [x, y, 0.0, r, lo, lo + h], "z"],
                      st.floats(60, 200), coord, st.floats(5, 45), st.floats(-80, 0), st.floats(10, 100))
    cyl_y = st.builds(lambda x, z, r, lo, h: ["cyl", [x, 0.0, z, r, lo, lo + h], "y"],
                      st.floats(60, 200), coord, st.floats(5, 45), st.floats(-80, 0), st.floats(10, 100))
    return st.lists(st.one_of(sphere, cyl_z, cyl_y), min_size=1, max_size=3)


@settings(max_examples=300, deadline=None)
@given(wrist=st.tuples(st.floats(-20, 120), coord, coord),
       angles=st.lists(st.tuples(st.floats(-20, 20), angle, angle), min_size=3, max_size=3),
       objects=objects_strategy(), grasp=st.booleans())
def test_hand_state_agrees_with_the_core(wrist, angles, objects, grasp):
    state = sim.hand_state(list(wrist), [list(a) for a in angles], objects, 40.0, grasp=grasp, max_overlap=10.0)
    for k in range(3):
        joints, links, tip = state[k]
        expected = sim.fingertip(k + 1, wrist, angles[k])
        assert np.allclose(joints, expected, atol=1e-9)
        for j in range(3):
            want = [(o[0], sim.segment_contact(expected[j], expected[j + 1], o)) for o in objects]
            want = [(name, p) for name, p in want if p is not None]
            assert [name for name, _ in links[j]] == [name for name, _ in want]
            for (_, got), (_, p) in zip(links[j], want):
                assert np.allclose(got, p, atol=1e-7)
        if grasp and links[2]:
            assert tip == sim.tip_status(expected[3], links[2][0][1], objects, 10.0)
        else:
            assert tip == 0
    touched = [i for i, o in enumerate(objects) if sim.wrist_contact(wrist, 40.0, o)]
    assert [i for _, i in state[3]] == touched


def test_hand_state_names_a_bad_argument():
    with pytest.raises(ValueError, match="wrist"):
        sim.hand_state([0, 0], [[0, 0, 0]] * 3, [["sphere", [100, 0, 0, 10]]], 40.0)
    with pytest.raises(ValueError, match="angles"):
        sim.hand_state([0, 0, 0], [[0, 0, 0]] * 2, [["sphere", [100, 0, 0, 10]]], 40.0)
    with pytest.raises(ValueError, match="objects"):
        sim.hand_state([0, 0, 0], [[0, 0, 0]] * 3, [["cube", [1]]], 40.0)
