"""The bridge: term conversion, foreign-predicate errors, the engine's reset.

Each test of a pyswip trap names the trap the bridge absorbs: an exception in a
foreign predicate printed and the call merely failing, a numpy float in an output
failing silently, a ``str`` becoming a Prolog string.
"""

import re
import sys
from pathlib import Path

import numpy as np
import pytest

from eos_bridge import sim
from eos_bridge.bridge import (Compound, PlString, PrologError, Var, engine, prolog_dir, register,
                               registered)
from eos_bridge.bridge._predicates import PREDICATES

FIXTURES = Path(__file__).parent / "fixtures"


@pytest.fixture(scope="module")
def traps(eng):
    """Foreign predicates made for these tests, registered once."""

    def raise_value_error(x):
        raise ValueError(f"bad x: {x}")

    def numpy_float(x):
        return np.float64(x) * 2

    def an_atom():
        return "sphere"

    def a_string():
        return PlString("sphere")

    def numpy_list(xs):
        return np.asarray(xs) + 1.0

    def none_result(x):
        return None

    register("t_raise", ("float",), ("term",), raise_value_error)
    register("t_numpy_float", ("float",), ("term",), numpy_float)
    register("t_atom", (), ("term",), an_atom)
    register("t_string", (), ("term",), a_string)
    register("t_list", ("floats",), ("term",), numpy_list)
    register("t_none", ("float",), ("term",), none_result, True)
    return eng


# --- trap 1: an exception inside a foreign predicate ---------------------------------


def test_exception_reaches_prolog_naming_the_predicate(traps):
    with pytest.raises(PrologError) as info:
        traps.call("foreign", "t_raise", 1.5, Var())
    assert str(info.value) == "Python ValueError in foreign predicate t_raise/2: bad x: 1.5"


def test_exception_is_catchable_in_prolog(traps):
    # catch(foreign:t_raise(2, _), error(python_error(P, C, M), _), true)
    goal = Compound(
        "catch",
        (
            Compound(":", ("foreign", Compound("t_raise", (2, Var())))),
            Compound("error", (Compound("python_error", (Var(), Var(), Var())), Var())),
            "true",
        ),
    )
    args = traps.once("user", "call", goal)
    caught = args[0].args[1].args[0]
    assert caught.name == "python_error"
    indicator, cls, message = caught.args
    assert indicator == Compound("/", ("t_raise", 2))
    assert cls == "ValueError"
    assert message == "bad x: 2.0"


def test_exception_never_goes_to_unraisablehook(traps, monkeypatch):
    seen = []
    monkeypatch.setattr(sys, "unraisablehook", lambda info: seen.append(info))
    with pytest.raises(PrologError):
        traps.call("foreign", "t_raise", 1.0, Var())
    assert seen == []


def test_bad_input_type_names_the_element(traps):
    with pytest.raises(PrologError, match=r"t_list/2.*element 2"):
        traps.call("foreign", "t_list", [1.0, "x", 3.0], Var())


def test_sim_error_names_predicate_and_argument(eng):
    with pytest.raises(PrologError) as info:
        eng.call("foreign", "fingertip", 4, [0, 0, 0], [0, 90, 0], Var())
    assert "fingertip/4" in str(info.value)
    assert "finger" in str(info.value)
    assert info.value.term.args[0].args[1] == "ValueError"


# --- trap 2: numpy floats in outputs ----------------------------------------------


def test_numpy_float_output_unifies(traps):
    (_, y) = traps.once("foreign", "t_numpy_float", 1.25, Var())
    assert y == 2.5 and type(y) is float


def test_numpy_array_output_is_a_list(traps):
    (_, ys) = traps.once("foreign", "t_list", [1, 2.5, 3], Var())
    assert ys == [2.0, 3.5, 4.0]


def test_numpy_output_checked_in_prolog(traps):
    # foreign:t_numpy_float(1.25, Y), Y =:= 2.5, float(Y)
    y = Var()
    goal = Compound(
        ",",
        (
            Compound(":", ("foreign", Compound("t_numpy_float", (1.25, y)))),
            Compound(",", (Compound("float", (y,)), Compound("=:=", (y, 2.5)))),
        ),
    )
    assert traps.call("user", "call", goal) is not None


# --- trap 3: str becomes a Prolog string --------------------------------------------


def test_str_output_is_an_atom(traps):
    a = Var()
    goal = Compound(",", (Compound(":", ("foreign", Compound("t_atom", (a,)))), Compound("atom", (a,))))
    assert traps.call("user", "call", goal) is not None


def test_plstring_output_is_a_string(traps):
    s = Var()
    goal = Compound(",", (Compound(":", ("foreign", Compound("t_string", (s,)))), Compound("string", (s,))))
    assert traps.call("user", "call", goal) is not None


def test_python_str_argument_is_an_atom(eng):
    assert eng.call("user", "atom", "sphere") is not None
    assert eng.call("user", "string", "sphere") is None
    assert eng.call("user", "string", PlString("sphere")) is not None


# --- conversion round trips ----------------------------------------------------------


@pytest.mark.parametrize(
    "value",
    [
        0,
        -7,
        2**40,
        1.5,
        -0.0,
        "info",
        [],
        [1, 2.5, "a", [3, []]],
        Compound("f", (1, "x", [2.0])),
        Compound(":", ("wrist", "iterations")),
        PlString("a string"),
    ],
)
def test_round_trip(eng, value):
    (_, back) = eng.once("user", "=", value, Var())
    assert back == value and type(back) is type(value)


def test_bool_and_none_become_atoms(eng):
    (_, back) = eng.once("user", "=", [True, False, None], Var())
    assert back == ["true", "false", "none"]


def test_unconvertible_value_is_a_type_error(eng):
    with pytest.raises(TypeError, match="set"):
        eng.call("user", "=", {1, 2}, Var())


def test_semidet_none_fails(traps):
    assert traps.call("foreign", "t_none", 1.0, Var()) is None


# --- the numeric core's predicates ---------------------------------------------------


def test_every_predicate_of_the_table_registered(eng):
    rows = {(row.name, len(row.args) + len(row.results)) for row in PREDICATES}
    assert len(rows) == len(PREDICATES) and rows <= set(registered())


def test_fingertip_through_prolog_matches_python(eng):
    angles = [10.0, 60.0, 45.0]
    (_, _, _, joints) = eng.once("foreign", "fingertip", 3, [1.0, 2.0, 3.0], angles, Var())
    assert np.allclose(joints, sim.fingertip(3, [1.0, 2.0, 3.0], angles))


def test_segment_contact_fails_without_contact(eng):
    assert eng.call("foreign", "segment_contact", [-50, 0, 40], [50, 0, 40], ["sphere", [0, 0, 0, 30]], Var()) is None
    (_, _, _, point) = eng.once("foreign", "segment_contact", [-50, 0, 0], [50, 0, 0], ["sphere", [0, 0, 0, 30]], Var())
    assert point == pytest.approx([-30.0, 0.0, 0.0])


def test_active_closure_through_prolog(eng):
    r = 30.0
    contacts = [[0, r * np.cos(a), r * np.sin(a)] for a in np.radians([90, 210, 330])]
    (*_, closure) = eng.once("foreign", "active_closure", contacts, [0, 0, 0], r, 0.5, "none", Var())
    assert closure.name == "closure"
    d, d_max, angles, angles_ok, offset_ok, verdict = closure.args
    assert d == pytest.approx(0.0, abs=1e-9)
    assert d_max == pytest.approx(30 * 0.5 / np.sqrt(1.25))
    assert angles == pytest.approx([60.0, 60.0, 60.0])
    assert (angles_ok, offset_ok, verdict) == ("true", "true", "true")


# --- params.pl and sim.py agree on the hand ------------------------------------------


def test_hand_constants_agree(eng):
    def param(name):
        return eng.once("params", "param", name, Var())[1]

    assert param("wrist_radius") == sim.WRIST_RADIUS
    for finger in (1, 2, 3):
        assert param(f"org_f{finger}") == list(sim.FINGER_ORIGINS[finger])
        assert param(f"f{finger}_links") == list(sim.LINK_LENGTHS)


def test_ep1_constants_agree(eng):
    """sim.py's defaults are params.pl's values, so Python and Prolog runs agree."""

    def param(name):
        return eng.once("params", "param", name, Var())[1]

    assert param("probe_radius") == sim.PROBE_RADIUS
    assert param("ep1_roll") == sim.EP1_ROLL_LENGTH
    assert param("ep1_noise") == sim.EP1_NOISE
    assert param("r_max") == sim.R_MAX
    assert param("sphere_ratio") == sim.SPHERE_RATIO
    assert param("max_overlap") == sim.MAX_OVERLAP


def test_every_constant_in_the_ledger(eng):
    ledger = (Path(__file__).parents[1] / "docs" / "fidelity.md").read_text()
    section = ledger.split("## Constants (prolog/params.pl)")[1].split("\n## ")[0]
    names = [row.split("|")[1].strip().strip("`") for row in section.splitlines() if row.startswith("| `")]
    name = Var()
    (_, _, constants) = eng.once("user", "findall", name, Compound(":", ("params", Compound("param", (name, Var())))), Var())
    assert constants, "params.pl has no constants"
    assert sorted(set(constants)) == sorted(set(names))


# --- the engine -----------------------------------------------------------------------


def test_one_engine_per_process(eng):
    assert engine() is eng


def test_prolog_files_ship_with_the_package():
    assert (prolog_dir() / "load.pl").is_file()
    assert (prolog_dir() / "ib.pl").is_file()


def test_prolog_error_message_is_swi_prologs(eng):
    with pytest.raises(PrologError, match="not sufficiently instantiated"):
        eng.call("user", "atom_length", Var(), Var())


def test_failing_goal_returns_none(eng):
    assert eng.call("user", "fail") is None


def test_missing_label_is_key_error(eng):
    eng.reset()
    with pytest.raises(KeyError):
        eng.bb_get("no_such_label")


def test_consult_missing_file(eng, tmp_path):
    with pytest.raises(FileNotFoundError):
        eng.consult(tmp_path / "absent.pl")


def _toy_run(eng, seed, cycles=40):
    eng.once("user", "toy_setup", seed)
    (_, outcome) = eng.once("controller", "run", cycles, Var())
    (entries,) = eng.once("controller", "trace_entries", Var())
    return outcome, entries


@pytest.fixture(scope="module")
def toy(eng):
    eng.consult(FIXTURES / "toy_eos.pl")
    return eng


def test_two_runs_in_a_row_identical(toy):
    first = _toy_run(toy, 7)
    second = _toy_run(toy, 7)
    assert first[0] == "cycle_limit"
    assert len(first[1]) == 40
    assert first == second


def test_reset_forgets_the_previous_run(toy):
    _toy_run(toy, 1, cycles=5)
    toy.reset()
    assert toy.once("ib", "ib_labels", Var())[0] == []
    assert toy.once("controller", "trace_entries", Var())[0] == []


def test_runs_depend_on_the_seed(toy):
    executed = {}
    for seed in (1, 2, 3):
        _, entries = _toy_run(toy, seed)
        executed[seed] = [e.args[2] for e in entries]
    assert len({tuple(v) for v in executed.values()}) > 1


def test_failing_plunit_test_is_reported(eng, tmp_path, capfd):
    plt = tmp_path / "failing.plt"
    plt.write_text(":- begin_tests(deliberately_failing).\ntest(one_is_two) :- 1 =:= 2.\n:- end_tests(deliberately_failing).\n")
    eng.consult(plt)
    assert eng.call("plunit", "run_tests", "deliberately_failing") is None
    assert "one_is_two" in capfd.readouterr().err
