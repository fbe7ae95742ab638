"""The lean per-cycle predicates (eos_bridge/lean.py) build the same terms as the generic ones."""

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from eos_bridge.foreign import PrologError, Var

from test_hand_state import angle, coord, objects_strategy


@settings(max_examples=150, deadline=None)
@given(finger=st.sampled_from([1, 2, 3]), wrist=st.tuples(st.floats(-20, 120), coord, coord),
       angles=st.tuples(st.floats(-20, 20), angle, angle), objects=objects_strategy(),
       grasp=st.booleans())
def test_finger_cycle_is_finger_state(eng, finger, wrist, angles, objects, grasp):
    (_, ident) = eng.once("foreign", "env_id", objects, Var())
    lean = eng.once("foreign", "finger_cycle", finger, *wrist, *angles, ident, int(grasp), 10.0,
                    Var(), Var(), Var(), Var(), Var())[-5:]
    generic = eng.once("foreign", "finger_state", finger, list(wrist), list(angles), objects,
                       "true" if grasp else "false", 10.0, Var())[-1]
    joints, l1, l2, l3, tip = lean
    assert [joints, [l1, l2, l3], tip] == generic


@settings(max_examples=100, deadline=None)
@given(wrist=st.tuples(st.floats(-20, 120), coord, coord), objects=objects_strategy())
def test_wrist_cycle_is_wrist_touching(eng, wrist, objects):
    (_, ident) = eng.once("foreign", "env_id", objects, Var())
    lean = eng.once("foreign", "wrist_cycle", *wrist, 40.0, ident, Var())[-1]
    assert lean == eng.once("foreign", "wrist_touching", list(wrist), 40.0, objects, Var())[-1]


def test_env_id_is_one_per_environment(eng):
    a = [["sphere", [150.0, 0.0, -40.0, 30.0]]]
    b = [["sphere", [150.0, 0.0, -40.0, 31.0]]]
    ida = eng.once("foreign", "env_id", a, Var())[-1]
    assert eng.once("foreign", "env_id", a, Var())[-1] == ida
    assert eng.once("foreign", "env_id", b, Var())[-1] != ida


@pytest.mark.parametrize("args,message", [
    ((4, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0), "finger must be 1, 2 or 3"),
    ((1, "x", 0.0, 0.0, 0.0, 0.0, 0.0, 0), "expected a number"),
    ((1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 99999), "no environment has the id"),
])
def test_finger_cycle_errors_reach_prolog_naming_the_predicate(eng, args, message):
    with pytest.raises(PrologError, match=f"finger_cycle/15.*{message}"):
        eng.once("foreign", "finger_cycle", *args, 0, 10.0, Var(), Var(), Var(), Var(), Var())


def test_a_bad_environment_is_named(eng):
    with pytest.raises(PrologError, match="env_id/2.*objects\\[0\\]"):
        eng.once("foreign", "env_id", [["cube", [1]]], Var())
