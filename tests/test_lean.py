"""The lean per-cycle predicates (eos_bridge/lean.py) build the same terms as the generic ones."""

import json

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from eos_bridge.bridge import PrologError, Var

from test_hand_state import angle, coord, objects_strategy
from test_pinned import FIXTURE


@pytest.fixture(params=["helper", "ctypes"])
def path(request, eng):
    """Both paths of the lean and rare predicates: the C helper (if built: its entry and
    its conversions) and pure ctypes (ctypes callbacks and ctypes conversions)."""
    from eos_bridge.bridge import _lean as lean

    if request.param == "helper" and not lean.use_helper(True):
        pytest.skip("the C helper is not built (make setup builds it when cc is present)")
    if request.param == "ctypes":
        lean.use_helper(False)
        assert lean.use_entry("ctypes") == "ctypes"
    yield request.param
    lean.use_entry("c")
    lean.use_helper(True)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(finger=st.sampled_from([1, 2, 3]), wrist=st.tuples(st.floats(-20, 120), coord, coord),
       angles=st.tuples(st.floats(-20, 20), angle, angle), objects=objects_strategy(),
       grasp=st.booleans())
def test_finger_cycle_is_finger_state(eng, path, finger, wrist, angles, objects, grasp):
    (_, ident) = eng.once("foreign", "env_id", objects, Var())
    lean = eng.once("foreign", "finger_cycle", finger, *wrist, *angles, ident, int(grasp), 10.0,
                    Var(), Var(), Var(), Var(), Var())[-5:]
    generic = eng.once("foreign", "finger_state", finger, list(wrist), list(angles), objects,
                       "true" if grasp else "false", 10.0, Var())[-1]
    joints, l1, l2, l3, tip = lean
    assert [joints, [l1, l2, l3], tip] == generic


@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(wrist=st.tuples(st.floats(-20, 120), coord, coord), objects=objects_strategy())
def test_wrist_cycle_is_wrist_touching(eng, path, wrist, objects):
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
    ((1, "x", 0.0, 0.0, 0.0, 0.0, 0.0, 0), "expected a number, got 'x'"),
    ((1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 99999), "no environment has the id"),
])
def test_finger_cycle_errors_reach_prolog_naming_the_predicate(eng, path, args, message):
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
def test_cycle_and_public_functions_agree_exactly(eng, path, finger, wrist, angles, objects):
    from eos_bridge import sim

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


@settings(max_examples=100, deadline=None)
@given(p=st.lists(st.tuples(st.floats(100, 160), st.floats(-30, 30), st.floats(-60, 0)),
                  min_size=3, max_size=3),
       axis=st.sampled_from(["none", "z", "y"]))
def test_rare_calls_from_prolog_are_the_public_functions(eng, p, axis):
    from eos_bridge import sim
    from eos_bridge.bridge import Compound

    pts = [list(v) for v in p]
    centre = [140.0, 1.0, -30.0]
    try:
        want = sim.grasp_triangle(*pts).tolist()
    except ValueError:
        want = None
    if want is not None:
        assert eng.once("foreign", "grasp_triangle", *pts, Var())[-1] == want
    closure = sim.active_closure(pts, centre, 30.0, 0.5, axis=None if axis == "none" else axis)
    got = eng.once("foreign", "active_closure", pts, centre, 30.0, 0.5, axis, Var())[-1]
    assert isinstance(got, Compound) and got.name == "closure"
    assert repr(got.args[:2]) == repr((closure.plane_offset, closure.plane_offset_max))
    env = [["sphere", centre + [30.0]]]
    point = [centre[0] - 30.0 + 0.1, pts[0][1] / 3, centre[2] + pts[0][2] / 6]
    reading = eng.once("foreign", "ep1_reading", point, env, 11, 0.5, 0.001, Var())[-1]
    assert reading == sim.ep1_reading(point, env, 11, rolls=0.5, noise=0.001)
    slid = eng.call("foreign", "next_contact", point, env, [0.0, 1.0, 0.0], 2.0, Var())
    want_slid = sim.next_contact(point, env, [0.0, 1.0, 0.0], 2.0)
    assert (slid[-1] if slid else None) == want_slid


def test_both_paths_give_the_pinned_episode(path):
    from test_pinned import close, record

    got, want = record("baseline"), json.loads(FIXTURE.read_text())["baseline"]
    assert got["agents"] == want["agents"] and got["cycles"] == want["cycles"]
    assert not close(got["floats"], want["floats"])


# The C helper (eos_bridge/_eos_terms.so, a CPython extension module built from
# eos_bridge/csrc/eos_terms.c): an old or partial build is never used, and its
# conversions refuse what is not of their form.

def _helper_or_skip():
    from eos_bridge.bridge import _lean as lean

    helper = lean._load_helper()
    if helper is None:
        pytest.skip("the C helper is not built (make setup builds it when cc is present)")
    return helper


def test_an_old_or_partial_helper_build_is_not_used(eng, tmp_path, monkeypatch):
    from eos_bridge.bridge import _lean as lean

    real = _helper_or_skip()
    swipl = __import__("eos_bridge.bridge._foreign", fromlist=["_core"])._core._path
    garbage = tmp_path / "_eos_terms.so"
    garbage.write_bytes(b"\x7fELF not a library")
    try:
        for stand_in in (tmp_path / "missing.so", garbage, swipl):   # swipl: no PyInit (ctypes-era)
            monkeypatch.setattr(lean, "HELPER_PATH", type(garbage)(stand_in))
            monkeypatch.setattr(lean, "_LOADED", {})
            assert lean._load_helper() is None
            assert lean.use_helper(True) is False and lean._helper is None
        monkeypatch.setattr(lean, "HELPER_PATH", type(garbage)(real.__file__))
        monkeypatch.setattr(lean, "_LOADED", {})
        monkeypatch.setattr(lean, "HELPER_VERSION", real.VERSION + 1)       # an older build
        assert lean._load_helper() is None
        monkeypatch.setattr(lean, "_LOADED", {})
        monkeypatch.setattr(lean, "HELPER_VERSION", real.VERSION)
        monkeypatch.setattr(lean, "HELPER_FUNCTIONS", lean.HELPER_FUNCTIONS + ("get_more",))
        assert lean._load_helper() is None                                  # a partial build
    finally:
        monkeypatch.undo()
        lean.use_helper(True)
    assert lean._helper is real


def test_the_helper_converts_and_refuses(eng):
    from eos_bridge.bridge import _foreign as foreign

    helper = _helper_or_skip()
    t0 = foreign._new_term_refs(4)
    for i, value in enumerate((1, 2.5, "x", [1, 2, 3])):
        foreign.put_term(t0 + i, value)
    assert helper.get_floats(t0, 2) == (1.0, 2.5)
    assert helper.get_floats(t0, 3) == 3                      # the 1-based position of 'x'
    assert helper.get_args(t0, b"if-p") == (1.0, 2.5, 1.0, 2.0, 3.0)
    assert helper.get_args(t0, b"ii") is None                 # 2.5 is no integer
    assert helper.get_args(t0 + 3, b"p") == (1.0, 2.0, 3.0)
    assert helper.get_args(t0 + 2, b"p") is None              # "x" is no list of 3 numbers
    key = helper.record_key(t0 + 3)
    foreign.put_term(t0 + 2, [1, 2, 3])
    assert helper.record_key(t0 + 2) == key and isinstance(key, bytes)
    foreign.put_term(t0 + 2, foreign.Var())
    assert helper.unify_spec(t0 + 2, b"c([fi]a)", "p", 0.5, 7, "q") == 1
    assert foreign.read_term(t0 + 2) == foreign.Compound("p", ([0.5, 7], "q"))
    assert helper.unify_spec(t0 + 2, b"c([fi]a)", "p", 0.5, 8, "q") == 0   # bound: unified
    with pytest.raises(ValueError, match="too few items"):
        helper.unify_spec(t0 + 2, b"[ff]", 1.0)
    with pytest.raises(ValueError, match="do not match"):
        helper.unify_spec(t0 + 2, b"[f]", 1.0, 2.0)
    with pytest.raises(ValueError, match="malformed"):
        helper.unify_spec(t0 + 2, b"[f", 1.0)
    with pytest.raises(TypeError):
        helper.unify_spec(t0 + 2, b"[f]", "one")
    with pytest.raises(ValueError, match="4 points"):
        helper.unify_finger(t0 + 2, [[0.0, 0.0, 0.0]] * 3, [[], [], []], 0)
