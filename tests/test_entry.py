"""The one entry of every foreign predicate (eos_bridge.bridge.register, _native.c): the
arguments read as the argument spec says, the outputs unified as the result spec says,
and every error (a bad argument, an exception of the function, a result that does not
fit, a flagged Ctrl-C) a Prolog error naming the predicate."""

import math
import signal
import subprocess
import sys

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from eos_bridge.bridge import Compound, PlString, PrologError, Var, register, registered


def _echo(*args):
    return list(args)


@pytest.mark.parametrize("kind, value, want", [
    ("int", 7, 7),
    ("int", -2**63, -2**63),
    ("float", 2, 2.0),
    ("float", -0.5, -0.5),
    ("floats", [1, 2.5, -3], [1.0, 2.5, -3.0]),
    ("floats", [], []),
    ("point", [1, 2.5, 3], (1.0, 2.5, 3.0)),
    ("points", [[1, 2, 3], [4, 5, 6], [7, 8, 9.5]],
     ((1.0, 2.0, 3.0), (4.0, 5.0, 6.0), (7.0, 8.0, 9.5))),
    ("atom", "sphere", "sphere"),
    ("term", Compound("f", (1, "x", [2.0], PlString("s"))), Compound("f", (1, "x", [2.0], "s"))),
])
def test_an_argument_is_read_as_its_kind_says(eng, kind, value, want):
    seen = []
    register("t_kind", (kind,), (), lambda v: seen.append(v))
    eng.once("foreign", "t_kind", value)
    assert seen == [want] and type(seen[0]) is type(want)
    if kind == "floats":
        assert all(type(v) is float for v in seen[0])


@pytest.mark.parametrize("kind, value, message", [
    ("int", 2.5, "expected an integer, got 2.5"),
    ("float", "x", "expected a number, got 'x'"),
    ("float", [0.001, 0.002], r"expected a number, got \[0.001, 0.002\]"),
    ("floats", [1.0, "x"], "element 2 of a number list is 'x'"),
    ("floats", Compound("f", (1,)), "expected a proper list of numbers, got f\\(1\\)"),
    ("point", [1.0, 2.0], r"expected a point \[X, Y, Z\] of finite numbers, got \[1.0, 2.0\]"),
    ("point", [1.0, 2.0, 3.0, 4.0], "expected a point"),
    ("point", [1.0, 2.0, float("inf")], "expected a point"),
    ("points", [[1, 2, 3], [4, 5, 6]], "expected three points"),
    ("points", [[1, 2, 3], [4, 5, 6], [7, 8]], "expected three points"),
    ("atom", 3, "expected an atom, got 3"),
])
def test_a_bad_argument_is_a_type_error_naming_the_predicate(eng, kind, value, message):
    register("t_kind", (kind,), (), lambda v: pytest.fail("the function ran"))
    with pytest.raises(PrologError, match=f"TypeError in foreign predicate t_kind/1: {message}"):
        eng.once("foreign", "t_kind", value)


@pytest.mark.parametrize("kind, value, want", [
    ("term", np.array([[1, 2], [3, 4]]), [[1, 2], [3, 4]]),
    ("term", (1.5, np.float64(2.5), np.int64(3), np.bool_(True), None), [1.5, 2.5, 3, "true", "none"]),
    ("float", np.float64(0.25), 0.25),
    ("float", 3, 3.0),
    ("int", np.int64(-4), -4),
    ("floats", np.array([1, 2]), [1.0, 2.0]),
    ("floats", (0.5, 1), [0.5, 1.0]),
    ("atom", "flat", "flat"),
])
def test_an_output_is_made_as_its_kind_says(eng, kind, value, want):
    register("t_out", (), (kind,), lambda: value)
    (got,) = eng.once("foreign", "t_out", Var())
    assert got == want and type(got) is type(want)


@pytest.mark.parametrize("kind, value, message", [
    ("float", "x", "the result must be a number, got 'x'"),
    ("int", 2.5, "the result must be an integer, got 2.5"),
    ("int", 2**64, "the integer 18446744073709551616 does not fit in 64 bits"),
    ("floats", [1.0, "x"], r"the result must be a list of numbers, got \[1.0, 'x'\]"),
    ("atom", 1, "the result must be an atom \\(a str\\), got 1"),
    ("term", {1, 2}, "cannot convert set to a Prolog term"),
])
def test_an_output_that_does_not_fit_its_kind_is_an_error(eng, kind, value, message):
    register("t_out", (), (kind,), lambda: value)
    with pytest.raises(PrologError, match=f"in foreign predicate t_out/1: {message}"):
        eng.once("foreign", "t_out", Var())


def test_several_outputs_and_their_count(eng):
    register("t_two", ("float",), ("float", "term"), lambda x: (x / 2, [x]))
    assert eng.once("foreign", "t_two", 3, Var(), Var())[1:] == (1.5, [3.0])
    assert eng.call("foreign", "t_two", 3, 1.5, [4.0]) is None    # a bound output unifies
    register("t_two", ("float",), ("float", "term"), lambda x: (x,))
    with pytest.raises(PrologError, match=r"ValueError in foreign predicate t_two/3: "
                                          r"returned \(3.0,\) for 2 outputs"):
        eng.once("foreign", "t_two", 3, Var(), Var())


def test_semidet_fails_on_none_and_det_makes_none_an_atom(eng):
    register("t_maybe", ("int",), ("term",), lambda k: None if k else [k], True)
    assert eng.call("foreign", "t_maybe", 1, Var()) is None
    assert eng.once("foreign", "t_maybe", 0, Var())[1] == [0]
    register("t_maybe", ("int",), ("term",), lambda k: None)
    assert eng.once("foreign", "t_maybe", 1, Var())[1] == "none"
    register("t_test", ("int",), (), lambda k: k > 0, True)
    assert eng.call("foreign", "t_test", 1) == (1,)
    assert eng.call("foreign", "t_test", 0) is None


def test_registering_again_replaces_the_row_and_registered_lists_it(eng):
    register("t_again", ("int",), ("int",), lambda k: k + 1)
    assert eng.once("foreign", "t_again", 1, Var())[1] == 2
    register("t_again", ("int",), ("int",), lambda k: k * 10)
    assert eng.once("foreign", "t_again", 1, Var())[1] == 10
    assert ("t_again", 2) in registered()


def test_an_unknown_kind_is_refused_before_prolog_sees_it(eng):
    with pytest.raises(ValueError, match="unknown argument kind 'flot': one of int, float"):
        register("t_bad", ("flot",), (), print)
    with pytest.raises(ValueError, match="unknown result kind 'point'"):
        register("t_bad", (), ("point",), print)
    with pytest.raises(TypeError, match="a sequence of kinds"):
        register("t_bad", "int", (), print)
    assert ("t_bad", 1) not in registered() and ("t_bad", 0) not in registered()


def test_a_variable_output_is_shared_and_an_input_variable_is_a_var(eng):
    x = Var()
    register("t_vars", ("term",), ("term",), lambda v: [x, x, v])
    (arg, (a, b, c)) = eng.once("foreign", "t_vars", Var(), Var())
    assert all(isinstance(v, Var) for v in (arg, a, b, c))
    goal = Compound(",", (Compound(":", ("foreign", Compound("t_vars", (1, [Var(), Var(), Var()])))),
                          "true"))
    assert eng.call("user", "call", goal) is not None
    y = Var()
    goal = Compound(":", ("foreign", Compound("t_vars", (2, [y, 1, y]))))   # [X, X, 2] = [Y, 1, Y]
    assert eng.call("user", "call", goal) is None


def test_an_exception_is_the_python_error_term_and_the_engine_goes_on(eng):
    def boom(k):
        raise ZeroDivisionError(f"k is {k}")

    register("t_boom", ("int",), ("term",), boom)
    goal = Compound("catch", (Compound(":", ("foreign", Compound("t_boom", (99, Var())))),
                              Compound("error", (Var(), Var())), "true"))
    (caught,) = eng.once("user", "call", goal)
    error = caught.args[1].args[0]
    assert error == Compound("python_error", (Compound("/", ("t_boom", 2)), "ZeroDivisionError",
                                              "k is 99"))
    assert isinstance(error.args[2], PlString)
    assert eng.once("user", "atom_length", "abc", Var())[1] == 3


def test_a_flagged_ctrl_c_is_raised_by_the_next_foreign_call(eng):
    """The flag set by SIGINT during a goal: the next foreign call raises it in Prolog
    before its function runs, and the goal's caller gets KeyboardInterrupt."""
    from eos_bridge.bridge import _foreign

    calls = []
    register("t_probe", ("int",), ("int",), lambda k: calls.append(k) or k)
    # the flag is the bridge's only under Python's own handler (a console script's main
    # thread); say so here rather than inherit whatever an earlier test left in force
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    _foreign._INTERRUPT.append(True)
    try:
        with pytest.raises(KeyboardInterrupt) as info:
            eng.once("foreign", "t_probe", 5, Var())
    finally:
        _foreign._INTERRUPT.clear()
        signal.signal(signal.SIGINT, previous)
    assert isinstance(info.value.__context__, PrologError)
    assert str(info.value.__context__) == ("Python KeyboardInterrupt in foreign predicate "
                                           "t_probe/2: interrupted")
    assert calls == []
    assert eng.once("foreign", "t_probe", 5, Var())[1] == 5


_leaf = st.one_of(
    st.floats(width=64),
    st.integers(-(2**63), 2**63 - 1),
    st.sampled_from(["sphere", "cyl", "", "[]", "a b", "Quoted", "é", "true", "none"]),
    st.text(max_size=5).map(PlString),
)
_values = st.recursive(
    _leaf, lambda inner: st.one_of(st.lists(inner, max_size=4),
                                   st.builds(lambda n, a: Compound(n, tuple(a)),
                                             st.sampled_from(["f", "-", "closure"]),
                                             st.lists(inner, min_size=1, max_size=3))),
    max_leaves=20)


@settings(max_examples=300, deadline=None)
@given(value=_values)
def test_a_value_crosses_both_ways_unchanged(eng, value):
    """Python -> Prolog -> Python -> Prolog: the same term (==, which compares float bits)."""
    register("t_echo", ("term",), ("term",), lambda v: v)
    back = Var()
    goal = Compound(",", (Compound(":", ("foreign", Compound("t_echo", (value, back)))),
                          Compound("==", (value, back))))
    assert eng.call("user", "call", goal) is not None
    (_, read) = eng.once("user", "=", value, Var())
    assert repr(read) == repr(value) and type(read) is type(value)


def test_nan_and_infinities_cross(eng):
    register("t_echo", ("term",), ("term",), lambda v: v)
    (_, got) = eng.once("foreign", "t_echo", [math.inf, -math.inf], Var())
    assert got == [math.inf, -math.inf]
    register("t_nan", (), ("float",), lambda: math.nan)
    (got,) = eng.once("foreign", "t_nan", Var())
    assert math.isnan(got)


def test_without_the_c_extension_the_bridge_says_so(tmp_path):
    code = ("import sys\n"
            "class Block:\n"
            "    def find_spec(self, name, path=None, target=None):\n"
            "        if name == 'eos_bridge.bridge._native':\n"
            "            raise ImportError('not here')\n"
            "sys.meta_path.insert(0, Block())\n"
            "from eos_bridge.bridge import engine\n"
            "try:\n"
            "    engine()\n"
            "except ImportError as error:\n"
            "    print(error)\n")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=120)
    assert done.returncode == 0, done.stderr[-2000:]
    assert done.stdout.startswith("the bridge's C extension eos_bridge.bridge._native is not "
                                  "built: `make setup` builds it")
