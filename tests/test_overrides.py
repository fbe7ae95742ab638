"""Overrides of prolog/params.pl for one run: ``params=`` in the API, ``--param`` on the CLI."""

import pytest

from eos_bridge import run_episode
from eos_bridge.cli import main
from eos_bridge.bridge import Compound, PrologError, Var
from eos_bridge.episode.overrides import param_defaults, parse_param, validate_overrides
from eos_bridge.episode.scene import ArgumentError

SHORT = dict(max_cycles=15, trace=True)       # shape description (EP1) is cycles 1-11


def test_defaults_are_the_file():
    defaults = param_defaults()
    assert defaults["ep1_noise"] == 0.001
    assert defaults["default_sub_rating"]["wrist"] == 0.7
    assert defaults["agents"][0] == "end"


def test_override_changes_one_run_only():
    plain = run_episode(**SHORT)
    quiet = run_episode(params={"ep1_noise": 0}, **SHORT)
    again = run_episode(**SHORT)
    assert quiet.config["ep1_noise"] == 0.0
    assert quiet.config["overrides"] == {"ep1_noise": 0.0}
    assert plain.config["ep1_noise"] == again.config["ep1_noise"] == 0.001
    assert quiet.estimated_shapes != plain.estimated_shapes
    assert again.estimated_shapes == plain.estimated_shapes
    assert again.trace == plain.trace


def test_pair_list_override_reaches_the_ib(eng):
    subs = dict(param_defaults()["default_sub_rating"], wrist=0.25)
    ep = run_episode(params={"default_sub_rating": subs}, max_cycles=1)
    assert ep.config["default_sub_rating"]["wrist"] == 0.25


@pytest.mark.parametrize("params,needle", [
    ({"no_such_constant": 1}, "no_such_constant"),
    ({"ep1_noise": "loud"}, "ep1_noise"),
    ({"ep1_noise": True}, "ep1_noise"),
    ({"ep1_noise": float("nan")}, "ep1_noise"),
    ({"org_f1": [0, 1]}, "org_f1"),
    ({"default_sub_rating": {"wrist": 0.5}}, "default_sub_rating"),
    ({"agents": ["end", 3] + ["x"] * 9}, "agents[1]"),
    ([("ep1_noise", 0)], "mapping"),
])
def test_bad_overrides_name_the_argument(params, needle):
    with pytest.raises(ArgumentError) as info:
        validate_overrides(params)
    assert info.value.argument == "params"
    assert needle in str(info.value)


def test_prolog_refuses_an_unknown_name_and_keeps_none(eng):
    eng.once("params", "set_overrides", [Compound("-", ("ep1_noise", 0.0))])
    with pytest.raises(PrologError, match="no_such"):
        eng.once("params", "set_overrides", [Compound("-", ("ep1_noise", 0.5)),
                                              Compound("-", ("no_such", 1))])
    (pairs,) = eng.once("params", "overrides", Var())
    assert pairs == []
    assert eng.once("params", "param", "ep1_noise", Var())[1] == 0.001


def test_reset_drops_overrides(eng):
    eng.once("params", "set_overrides", [Compound("-", ("ep1_noise", 0.0))])
    eng.reset()
    assert eng.once("params", "param", "ep1_noise", Var())[1] == 0.001


@pytest.mark.parametrize("text,expected", [
    ("ep1_noise=0", ("ep1_noise", 0)),
    ("mu= 0.3", ("mu", 0.3)),
    ("org_f1=[1,2,3]", ("org_f1", [1, 2, 3])),
    ("name=word", ("name", "word")),
])
def test_parse_param(text, expected):
    assert parse_param(text) == expected


@pytest.mark.parametrize("argv,needle", [
    (["--param", "foo=1"], "--param has no constant foo"),
    (["--param", "ep1_noise"], "--param must be NAME=VALUE"),
    (["--param", "ep1_noise=x"], "--param ep1_noise must be"),
    (["--param", "mu=1", "--param", "mu=2"], "--param gives mu twice"),
])
def test_cli_bad_param(capsys, argv, needle):
    assert main(["run", *argv]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and needle in err
