"""The entry of the lean and rare foreign predicates (eos_bridge.lean.register_varargs):
the C helper's (eos_terms.c ``dispatch``) and the ctypes callback answer alike, hand a
None to the generic callback, and turn an exception or a flagged Ctrl-C into a Prolog
error naming the predicate."""

import pytest

from eos_bridge.bridge import _foreign as foreign, _lean as lean
from eos_bridge.bridge import PrologError, Var


@pytest.fixture(params=["c", "ctypes"])
def entry(request, eng):
    if request.param == "c" and lean.use_entry("c") != "c":  # "ctypes" when not built
        pytest.skip("the C helper is not built (make setup builds it when cc is present)")
    assert lean.use_entry(request.param) == request.param
    yield request.param
    lean.use_entry("c")


CALLS: list = []


def _body_of_t0(t0):
    CALLS.append(t0)
    value = foreign.read_term(t0)
    if value == "boom":
        raise ValueError("the body says boom")
    if value == "generic":
        return None
    if value == "fail":
        return 0
    return foreign.unify_value(t0 + 1, ["seen", value])


def _generic(*handles):
    return 1 if foreign.unify_value(handles[1], "generic answer") else 0


def _sum(p, x, k):
    if k < 0:
        return None
    if k == 0:
        return 0
    if k == 99:
        raise ZeroDivisionError("k is 99")
    return ("sum", p[0] + p[1] + p[2] + x, k, "yes")


def _sum_of_t0(t0):   # the same, as the ctypes entry runs it (rare._of_t0)
    from eos_bridge.bridge import _rare as rare

    return rare._of_t0(4, b"pfi", b"c(fia)", _sum)(t0)


@pytest.fixture
def registered(entry):
    lean.register_varargs("foreign", "entry_probe", 2, _body_of_t0, _generic)
    lean.register_varargs("foreign", "entry_sum", 4, _sum, None, (b"pfi", b"c(fia)", _sum_of_t0))
    CALLS.clear()
    return entry


@pytest.mark.parametrize("value, want", [(3, ["seen", 3]), ("x", ["seen", "x"]),
                                         ("generic", "generic answer")])
def test_a_body_answers_or_hands_the_call_to_the_generic_callback(eng, registered, value, want):
    assert eng.once("foreign", "entry_probe", value, Var())[-1] == want


def test_a_body_answering_zero_fails(eng, registered):
    assert eng.call("foreign", "entry_probe", "fail", Var()) is None


def test_an_exception_in_the_body_is_a_prolog_error_naming_the_predicate(eng, registered):
    with pytest.raises(PrologError, match="ValueError in foreign predicate entry_probe/2: the body says boom"):
        eng.once("foreign", "entry_probe", "boom", Var())
    with pytest.raises(PrologError, match="ZeroDivisionError in foreign predicate entry_sum/4: k is 99"):
        eng.once("foreign", "entry_sum", [1.0, 2.0, 3.0], 0.5, 99, Var())
    assert eng.once("foreign", "entry_probe", 1, Var())[-1] == ["seen", 1]   # and it goes on


def test_the_specs_read_the_arguments_and_unify_the_leaves(eng, registered):
    from eos_bridge.bridge import Compound

    got = eng.once("foreign", "entry_sum", [1, 2.5, 3.0], 0.25, 7, Var())[-1]
    assert got == Compound("sum", (6.75, 7, "yes"))
    assert eng.call("foreign", "entry_sum", [1.0, 2.0, 3.0], 0.5, 0, Var()) is None   # 0 fails
    # not of the form, or None: no generic callback here, so the call fails
    for args in (([1.0, 2.0], 0.5, 7), ([1.0, 2.0, 3.0], "x", 7), ([1.0, 2.0, 3.0], 0.5, 1.5),
                 ([1.0, 2.0, 3.0], float("inf"), 7), ([1.0, 2.0, 3.0], 0.5, -1)):
        assert eng.call("foreign", "entry_sum", *args, Var()) is None


def test_a_flagged_ctrl_c_stops_the_call_before_the_body(eng, registered):
    foreign._INTERRUPT.append(True)
    try:
        with pytest.raises((PrologError, KeyboardInterrupt), match="interrupted|^$"):
            eng.once("foreign", "entry_probe", 5, Var())
    finally:
        foreign._INTERRUPT.clear()
    assert CALLS == []
    assert eng.once("foreign", "entry_probe", 5, Var())[-1] == ["seen", 5]


def test_registering_again_replaces_the_body(eng, registered):
    lean.register_varargs("foreign", "entry_probe", 2, lambda t0: foreign.unify_value(t0 + 1, "new"))
    try:
        assert eng.once("foreign", "entry_probe", 1, Var())[-1] == "new"
    finally:
        lean.register_varargs("foreign", "entry_probe", 2, _body_of_t0, _generic)


def test_the_c_entry_refuses_a_malformed_spec(eng):
    helper = lean._load_helper()
    if helper is None:
        pytest.skip("the C helper is not built (make setup builds it when cc is present)")
    for out_spec in (b"[ff", b"q", b"ff", b"c[f]"):
        with pytest.raises(ValueError, match="specs"):
            helper.register("foreign", "entry_bad", 1, _sum, None, b"f", out_spec)
    with pytest.raises(TypeError):
        helper.register("foreign", "entry_bad", 1, "not callable", None)


from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

_leaves = st.one_of(st.integers(-2**63, 2**63 - 1), st.floats(allow_nan=False),
                    st.sampled_from(["sphere", "cyl", "x", "", "[]", "a b"]),
                    st.builds(lambda n: foreign.Compound("p", (n,)), st.integers(0, 3)))
_terms = st.recursive(_leaves, lambda inner: st.lists(inner, max_size=4), max_leaves=14)


@settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(a=_terms, b=_terms, same=st.booleans())
def test_a_record_key_is_the_same_exactly_for_the_same_term(eng, a, b, same):
    helper = lean._load_helper()
    if helper is None:
        pytest.skip("the C helper is not built (make setup builds it when cc is present)")
    if same:
        b = a
    t = foreign._new_term_refs(2)
    foreign.put_term(t, a)
    foreign.put_term(t + 1, b)
    identical = eng.call("user", "==", a, b) is not None
    assert (helper.record_key(t) == helper.record_key(t + 1)) == identical


@pytest.mark.parametrize("spec, leaves, want", [
    (b"[fff]", (1.0, 2.5, -0.0), [1.0, 2.5, -0.0]),
    (b"[ff[fff][fff][fff]]", tuple(float(i) for i in range(11)),
     [0.0, 1.0, [2.0, 3.0, 4.0], [5.0, 6.0, 7.0], [8.0, 9.0, 10.0]]),
    (b"[[f][]f[f[f]]]", (1.0, 2.0, 3.0, 4.0), [[1.0], [], 2.0, [3.0, [4.0]]]),
    (b"[]", (), []),
])
def test_lists_of_floats_are_built_as_their_spec_says(eng, entry, spec, leaves, want):
    from eos_bridge.bridge import _rare as rare

    body = lambda x: leaves   # noqa: E731
    lean.register_varargs("foreign", "entry_lists", 2, body, None,
                          (b"f", spec, rare._of_t0(2, b"f", spec, body)))
    assert eng.once("foreign", "entry_lists", 1.0, Var())[-1] == want


def test_leaves_that_do_not_match_the_spec_are_an_error(eng, entry):
    from eos_bridge.bridge import _rare as rare

    for leaves in ((1.0, 2.0), (1.0, 2.0, 3.0, 4.0), (1.0, "x", 3.0)):
        body = lambda x, leaves=leaves: leaves   # noqa: E731
        lean.register_varargs("foreign", "entry_lists", 2, body, None,
                              (b"f", b"[fff]", rare._of_t0(2, b"f", b"[fff]", body)))
        with pytest.raises(PrologError, match="entry_lists/2"):
            eng.once("foreign", "entry_lists", 1.0, Var())
