"""The foreign predicates of the table (eos_bridge/bridge/_predicates.py) answer as
eos_bridge.sim's public functions: the per-cycle calls on scalars build the terms of
finger_state and wrist_touching, the rare calls the public functions' values, and
a bad argument is the public function's error, naming the predicate."""

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from eos_bridge import sim
from eos_bridge.bridge import Compound, PrologError, Var

from test_hand_state import angle, coord, objects_strategy


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(finger=st.sampled_from([1, 2, 3]), wrist=st.tuples(st.floats(-20, 120), coord, coord),
       angles=st.tuples(st.floats(-20, 20), angle, angle), objects=objects_strategy(),
       grasp=st.booleans())
def test_finger_cycle_is_finger_state(eng, finger, wrist, angles, objects, grasp):
    (_, ident) = eng.once("foreign", "env_id", objects, Var())
    cycle = eng.once("foreign", "finger_cycle", finger, *wrist, *angles, ident, int(grasp), 10.0,
                    Var(), Var(), Var(), Var(), Var())[-5:]
    state = eng.once("foreign", "finger_state", finger, list(wrist), list(angles), objects,
                       "true" if grasp else "false", 10.0, Var())[-1]
    joints, l1, l2, l3, tip = cycle
    assert [joints, [l1, l2, l3], tip] == state


@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(wrist=st.tuples(st.floats(-20, 120), coord, coord), objects=objects_strategy())
def test_wrist_cycle_is_wrist_touching(eng, wrist, objects):
    (_, ident) = eng.once("foreign", "env_id", objects, Var())
    cycle = eng.once("foreign", "wrist_cycle", *wrist, 40.0, ident, Var())[-1]
    assert cycle == eng.once("foreign", "wrist_touching", list(wrist), 40.0, objects, Var())[-1]


def test_env_id_is_one_per_environment(eng):
    a = [["sphere", [150.0, 0.0, -40.0, 30.0]]]
    b = [["sphere", [150.0, 0.0, -40.0, 31.0]]]
    ida = eng.once("foreign", "env_id", a, Var())[-1]
    assert eng.once("foreign", "env_id", a, Var())[-1] == ida
    assert eng.once("foreign", "env_id", b, Var())[-1] != ida


@pytest.mark.parametrize("args,message", [
    ((4, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0), "finger must be 1, 2 or 3"),
    ((1, "x", 0.0, 0.0, 0.0, 0.0, 0.0, 0), "expected a number, got 'x'"),
    ((1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 99999), "no environment has the id"),
])
def test_finger_cycle_errors_reach_prolog_naming_the_predicate(eng, args, message):
    with pytest.raises(PrologError, match=f"finger_cycle/15.*{message}"):
        eng.once("foreign", "finger_cycle", *args, 0, 10.0, Var(), Var(), Var(), Var(), Var())


def test_a_bad_environment_is_named(eng):
    with pytest.raises(PrologError, match="env_id/2.*objects\\[0\\]"):
        eng.once("foreign", "env_id", [["cube", [1]]], Var())


# One geometry: the public, validated functions of sim.py and the per-cycle calls run
# the same kernels, so they agree exactly (==), not merely to a tolerance.

@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(finger=st.sampled_from([1, 2, 3]), wrist=st.tuples(st.floats(-20, 120), coord, coord),
       angles=st.tuples(st.floats(-20, 20), angle, angle), objects=objects_strategy())
def test_cycle_and_public_functions_agree_exactly(eng, finger, wrist, angles, objects):
    (_, ident) = eng.once("foreign", "env_id", objects, Var())
    joints, l1, l2, l3, tip = eng.once("foreign", "finger_cycle", finger, *wrist, *angles, ident,
                                       1, 10.0, Var(), Var(), Var(), Var(), Var())[-5:]
    public = sim.fingertip(finger, wrist, angles).tolist()
    assert joints == public
    for j, link in enumerate((l1, l2, l3)):
        want = [[o[0], sim.segment_contact(public[j], public[j + 1], o)] for o in objects]
        assert link == [[name, p.tolist()] for name, p in want if p is not None]
    contacts = sim.finger_contacts(finger, wrist, angles, objects)
    assert [[objects[i][0], p.tolist()] for i, p in contacts.links[2]] == l3
    want_tip = sim.tip_status(public[3], l3[0][1], objects, 10.0) if l3 else 0
    assert tip == want_tip


coord3 = st.tuples(st.floats(100, 160), st.floats(-30, 30), st.floats(-60, 0))


@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(p=st.lists(coord3, min_size=3, max_size=3), axis=st.sampled_from(["none", "z", "y", "x"]),
       seed=st.integers(0, 2**40), as_int=st.booleans())
def test_the_agents_calls_are_the_public_functions(eng, p, axis, seed, as_int):
    pts = [[round(v) for v in q] if as_int else list(q) for q in p]   # integers read as numbers
    try:
        want = sim.grasp_triangle(*pts).tolist()
    except ValueError:
        want = None
    if want is not None:
        assert eng.once("foreign", "grasp_triangle", *pts, Var())[-1] == want
    else:
        with pytest.raises(PrologError, match="ValueError.*no grasp triangle"):
            eng.once("foreign", "grasp_triangle", *pts, Var())
    centre = [140.0, 1.0, -30.0]
    try:
        closure = sim.active_closure(pts, centre, 30.0, 0.5, axis=None if axis == "none" else axis)
    except ValueError:
        closure = None
    if closure is not None:
        got = eng.once("foreign", "active_closure", pts, centre, 30.0, 0.5, axis, Var())[-1]
        assert isinstance(got, Compound) and got.name == "closure"
        want_args = (closure.plane_offset, closure.plane_offset_max, closure.angles.tolist(),
                     *("true" if b else "false"
                       for b in (closure.angles_ok, closure.offset_ok, closure.closure)))
        assert repr(got.args) == repr(want_args)
    env = [["sphere", centre + [30.0]], ["cyl", [150.0, 40.0, 0.0, 10.0, -20.0, 20.0]]]
    point = [centre[0] - 30.0 + 0.1, pts[0][1] / 3, centre[2] + pts[0][2] / 6]
    reading = eng.once("foreign", "ep1_reading", point, env, seed, 0.5, 0.001, Var())[-1]
    assert reading == sim.ep1_reading(point, env, seed, rolls=0.5, noise=0.001)
    for direction in ([0.0, 1.0, 0.0], [0, 0, -1]):
        slid = eng.call("foreign", "next_contact", point, env, direction, 2.0, Var())
        assert (slid[-1] if slid else None) == sim.next_contact(point, env, direction, 2.0)
    wrist = [pts[1][0] - 150.0, pts[1][1], pts[1][2] + 30.0]
    touching = eng.once("foreign", "wrist_touching", wrist, 40.0, env, Var())[-1]
    assert touching == sim.wrist_touching(wrist, 40.0, env)
    ku, kv = 1 / (1 + abs(pts[0][1])), 1 / (1 + abs(pts[2][1]))
    assert eng.once("foreign", "classify_curvature", ku, kv, 150.0, 1.5, Var())[-1] \
        == sim.classify_curvature(ku, kv, r_max=150.0, ratio=1.5)


def test_arguments_of_another_form_get_the_public_functions_answers_and_errors(eng):
    env = [["sphere", [150.0, 0.0, -40.0, 30.0]]]
    point = [120.5, 0.0, -40.0]
    # a noise pair: a number is asked for
    with pytest.raises(PrologError, match="ep1_reading/6: expected a number, got \\[0.001, 0.002\\]"):
        eng.once("foreign", "ep1_reading", point, env, 7, 0.5, [0.001, 0.002], Var())
    # an integer noise and seed read as numbers
    zero = eng.once("foreign", "ep1_reading", point, env, 7, 1, 0, Var())[-1]
    assert zero == sim.ep1_reading(point, env, 7, rolls=1, noise=0)
    # collinear contacts: NaN in the closure
    line = [[120.0, 0.0, 0.0], [130.0, 0.0, 0.0], [140.0, 0.0, 0.0]]
    (*_, closure) = eng.once("foreign", "active_closure", line, [150.0, 0.0, 0.0], 30.0, 0.5,
                             "none", Var())
    assert closure.args[3:] == ("false", "false", "false")
    # bad arguments: the public functions' errors, naming the predicate
    with pytest.raises(PrologError, match="grasp_triangle/4"):
        eng.once("foreign", "grasp_triangle", [1.0, 2.0], [1.0, 2.0, 3.0], [4.0, 5.0, 6.0], Var())
    with pytest.raises(PrologError, match="next_contact/5.*nothing to touch"):
        eng.once("foreign", "next_contact", point, [], [0.0, 1.0, 0.0], 2.0, Var())
    with pytest.raises(PrologError, match="ep1_reading/6.*seed"):
        eng.once("foreign", "ep1_reading", point, env, -1, 0.5, 0.001, Var())
    with pytest.raises(PrologError, match="wrist_touching/4.*radius"):
        eng.once("foreign", "wrist_touching", [0.0, 0.0, 0.0], -1.0, env, Var())
    with pytest.raises(PrologError, match="ep1_reading/6.*from the nearest"):
        eng.once("foreign", "ep1_reading", [0.0, 0.0, 0.0], env, 7, 0.5, 0.001, Var())


def test_an_environment_is_recognised_by_its_value_not_its_first_sight(eng):
    """Two environments in turn, each seen again: each call answers for its own."""
    a = [["sphere", [150.0, 0.0, -40.0, 30.0]]]
    b = [["sphere", [150.0, 0.0, -40.0, 25.0]]]
    point = [120.5, 0.0, -40.0]
    for env in (a, b, a, b):
        slid = eng.call("foreign", "next_contact", point, env, [0.0, 1.0, 0.0], 2.0, Var())
        assert (slid[-1] if slid else None) == sim.next_contact(point, env, [0.0, 1.0, 0.0], 2.0)



_ENV = [["sphere", [150.0, 0.0, -40.0, 30.0]]]
_POINT = [120.5, 0.0, -40.0]
_PTS = [[120.0, 0.0, 0.0], [130.0, 5.0, 0.0], [140.0, 0.0, 3.0]]
_ON_AXIS = [[140.0, 0.0, 0.0]] + _PTS[1:]   # a contact on a cylinder's axis: no normal


@pytest.mark.parametrize("name, args, public", [
    ("next_contact", (_POINT, _ENV, [0.0, 1.0, 0.0], 0.0),
     lambda: sim.next_contact(_POINT, _ENV, [0.0, 1.0, 0.0], 0.0)),
    ("next_contact_first", (_POINT, _ENV, [0.0, 1.0, 0.0], float("inf")),
     lambda: sim.next_contact_first(_POINT, _ENV, [0.0, 1.0, 0.0], float("inf"))),
    ("next_contact", (_POINT, [["cube", [1]]], [0.0, 1.0, 0.0], 1.0),
     lambda: sim.next_contact(_POINT, [["cube", [1]]], [0.0, 1.0, 0.0], 1.0)),
    ("ep1_reading", (_POINT, _ENV, 7, -0.5, 0.001),
     lambda: sim.ep1_reading(_POINT, _ENV, 7, rolls=-0.5, noise=0.001)),
    ("ep1_reading", (_POINT, _ENV, 7, 0.5, -0.001),
     lambda: sim.ep1_reading(_POINT, _ENV, 7, rolls=0.5, noise=-0.001)),
    ("wrist_touching", ([0.0, 0.0, 0.0], 0.0, _ENV), lambda: sim.wrist_touching([0.0] * 3, 0.0, _ENV)),
    ("active_closure", (_PTS, [140.0, 0.0, 0.0], -30.0, 0.5, "none"),
     lambda: sim.active_closure(_PTS, [140.0, 0.0, 0.0], -30.0, 0.5)),
    ("active_closure", (_PTS, [140.0, 0.0, 0.0], 30.0, -0.5, "none"),
     lambda: sim.active_closure(_PTS, [140.0, 0.0, 0.0], 30.0, -0.5)),
    ("active_closure", (_ON_AXIS, [140.0, 0.0, 0.0], 30.0, 0.5, "z"),
     lambda: sim.active_closure(_ON_AXIS, [140.0, 0.0, 0.0], 30.0, 0.5, axis="z")),
    ("classify_curvature", (0.1, 0.1, 150.0, 0.5),
     lambda: sim.classify_curvature(0.1, 0.1, r_max=150.0, ratio=0.5)),
])
def test_a_bad_value_is_the_public_functions_error(eng, name, args, public):
    with pytest.raises(ValueError) as want:
        public()
    with pytest.raises(PrologError) as got:
        eng.once("foreign", name, *args, Var())
    assert str(got.value) == (f"Python ValueError in foreign predicate {name}/{len(args) + 1}: "
                              f"{want.value}")


def test_an_axis_that_is_none_of_the_four_is_named(eng):
    with pytest.raises(PrologError, match="active_closure/6: axis must be none, x, y or z, got 'w'"):
        eng.once("foreign", "active_closure", _PTS, [140.0, 0.0, 0.0], 30.0, 0.5, "w", Var())
