"""The rare foreign calls on the lean bridge (eos_bridge/rare.py) answer as the public
functions of eos_bridge.sim, on both conversion paths, and hand every call that is not
of the plain form to the generic bridge (same answers, same errors)."""

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from eos_bridge import sim
from eos_bridge.bridge import Compound, PrologError, Var

from test_lean import path  # noqa: F401 - the fixture: the C helper and pure ctypes


coord3 = st.tuples(st.floats(100, 160), st.floats(-30, 30), st.floats(-60, 0))


@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(p=st.lists(coord3, min_size=3, max_size=3), axis=st.sampled_from(["none", "z", "y", "x"]),
       seed=st.integers(0, 2**40), as_int=st.booleans())
def test_rare_calls_are_the_public_functions(eng, path, p, axis, seed, as_int):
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


def test_calls_of_another_form_go_to_the_generic_bridge(eng, path):
    env = [["sphere", [150.0, 0.0, -40.0, 30.0]]]
    point = [120.5, 0.0, -40.0]
    # a noise pair: the generic reader's error (a number is asked for)
    with pytest.raises(PrologError, match="ep1_reading/6: expected a number, got \\[0.001, 0.002\\]"):
        eng.once("foreign", "ep1_reading", point, env, 7, 0.5, [0.001, 0.002], Var())
    # an integer noise and seed read as numbers
    zero = eng.once("foreign", "ep1_reading", point, env, 7, 1, 0, Var())[-1]
    assert zero == sim.ep1_reading(point, env, 7, rolls=1, noise=0)
    # collinear contacts: NaN in the closure, written by the generic bridge
    line = [[120.0, 0.0, 0.0], [130.0, 0.0, 0.0], [140.0, 0.0, 0.0]]
    (*_, closure) = eng.once("foreign", "active_closure", line, [150.0, 0.0, 0.0], 30.0, 0.5,
                             "none", Var())
    assert closure.args[3:] == ("false", "false", "false")
    # bad arguments: the generic bridge's errors, naming the predicate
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


def test_an_environment_is_recognised_by_its_value_not_its_first_sight(eng, path):
    """Two environments in turn, each seen again: each call answers for its own."""
    a = [["sphere", [150.0, 0.0, -40.0, 30.0]]]
    b = [["sphere", [150.0, 0.0, -40.0, 25.0]]]
    point = [120.5, 0.0, -40.0]
    for env in (a, b, a, b):
        slid = eng.call("foreign", "next_contact", point, env, [0.0, 1.0, 0.0], 2.0, Var())
        assert (slid[-1] if slid else None) == sim.next_contact(point, env, [0.0, 1.0, 0.0], 2.0)

