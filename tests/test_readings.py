"""The named settings of issue 8's six readings (``prolog/params.pl``, docs/fidelity.md).

Each reading has a named setting whose default is the thesis's reading and whose other
value restores the first pass's behaviour.  With all of them reverted and the constants of
the calibration before issue 8 (``wrist_step`` 0.85, ``grasp_wrist_step`` 2.6, commit
2e97645's parent), an episode is the first pass's: the numbers below are those of main at
c1a8163 (its README: the baseline seed 0 450 + 229 with these executions, the cylinder
395 + 177), and cylinder case III's tip grasp in 397 + 187 that docs/fidelity-pass2.md
quotes from before.  They were checked against c1a8163's own code run beside this tree
(every cycle's agent, wrist, angles, tips and objects equal for the baseline, the cylinder
and sphere-IV; cycles and executions equal for 14 episodes).
"""

import pytest

from eos_bridge import run_episode
from eos_bridge.cli import main
from eos_bridge.episode.overrides import param_defaults, setting_values, validate_overrides
from eos_bridge.episode.scene import ArgumentError

#: The third pass's readings reverted: the second pass's model (docs/fidelity.md).
SECOND_PASS = {"ep1_set_period": "info", "orientation_push": "estimate",
               "ep3_start_rate": "assumed", "decrease_rule": "factor", "ep1_slide": "touched"}

FIRST_PASS = {
    "orientation_centre": "estimate", "table6_turn": "plus90", "idle_agents": "noop",
    "rating_clamp": "none", "eq16_count": "readings", "table4_behind": "table5",
    "wrist_step": 0.85, "grasp_wrist_step": 2.6, **SECOND_PASS,
}

NAMES = ["orientation_centre", "table6_turn", "idle_agents", "rating_clamp", "eq16_count",
         "table4_behind"]

#: The third pass's readings (docs/fidelity.md, "Named settings"): name -> (default, the
#: behaviour before), the default the thesis's reading.
PASS3 = {"ep1_set_period": ("description", "info"), "orientation_push": ("object", "estimate"),
         "ep3_start_rate": ("listing5", "assumed"),
         "decrease_rule": ("step", "factor"), "ep1_slide": ("first_surface", "touched")}


def test_every_reading_has_a_setting_with_the_thesis_as_default():
    values = setting_values()
    defaults = param_defaults()
    assert sorted(values) == sorted(NAMES + list(PASS3))
    for name in NAMES:
        assert len(values[name]) == 2
        assert defaults[name] == values[name][0]
    for name, pair in PASS3.items():
        assert tuple(values[name]) == pair
        assert defaults[name] == pair[0]


@pytest.mark.parametrize("kwargs,cycles,executions", [
    ({}, (450, 229), {"end": 1, "ep1": 5, "ep1_set": 4, "ep3": 19, "finger1": 184,
                      "finger2": 185, "finger3": 174, "orientation": 1, "post_shape": 5,
                      "tip": 7, "wrist": 94}),
    ({"shape": "cylinder"}, (395, 177), None),
    ({"case": "cylinder-III"}, (397, 187), None),
])
def test_all_reverted_is_the_first_pass(kwargs, cycles, executions):
    ep = run_episode(seed=0, params=FIRST_PASS, **kwargs)
    assert ep.outcome == "tip_grasp"
    assert (ep.cycles["info"], ep.cycles["grasp"]) == cycles
    if executions is not None:
        assert ep.executions == executions


def test_default_config_does_not_list_the_new_settings():
    ep = run_episode(max_cycles=5)
    for name in ("table6_turn", "idle_agents", "rating_clamp", "eq16_count", "table4_behind",
                 *PASS3):
        assert name not in ep.config
    assert ep.config["orientation_centre"] == "object"


def test_a_departure_is_recorded_in_config():
    ep = run_episode(max_cycles=5, params={"idle_agents": "noop"})
    assert ep.config["idle_agents"] == "noop"
    assert ep.config["overrides"] == {"idle_agents": "noop"}
    assert "rating_clamp" not in ep.config


def test_idle_agents_noop_brings_back_the_livelock():
    """Sphere r 20 grasps in the second pass's model; with the first pass's no-op agents
    the wrist wins cycle after cycle doing nothing, to the cycle limit (issue 8, change 3)."""
    ep = run_episode(seed=0, radius=20.0, params={"idle_agents": "noop", **SECOND_PASS},
                     trace=True)
    assert ep.outcome == "cycle_limit"
    idle = [t for t in ep.trace if t["agent"] == "wrist" and t["changes"] == 0]
    assert len(idle) > 100
    assert run_episode(seed=0, radius=20.0, params=SECOND_PASS).outcome == "tip_grasp"


@pytest.mark.parametrize("name", NAMES + list(PASS3))
def test_a_setting_takes_only_its_values(name):
    with pytest.raises(ArgumentError, match=f"{name} must be one of"):
        validate_overrides({name: "sideways"})
    assert validate_overrides({name: setting_values()[name][1]}) == {
        name: setting_values()[name][1]}


def test_bad_setting_on_the_command_line_exits_2(capsys, tmp_path):
    assert main(["run", "--param", "table6_turn=minus45"]) == 2
    err = capsys.readouterr().err
    assert "table6_turn must be one of figure38, plus90" in err
    assert err.count("\n") == 1


def test_ep1_set_in_shape_description_only_grasps_sphere_17_5():
    """M1: with ep1_set's pre-condition failing once shape matching has begun, no stray
    slide moves the hand orientation has just centred, and sphere r 17.5 (a loop to the
    cycle limit in the second pass's model, finger 2 off the centre) is grasped in 805 + 137
    at seed 0, the other readings as the second pass read them."""
    ep = run_episode(seed=0, radius=17.5, params=dict(SECOND_PASS, ep1_set_period="description"))
    assert ep.outcome == "tip_grasp"
    assert (ep.cycles["info"], ep.cycles["grasp"]) == (805, 137)
    assert run_episode(seed=0, radius=17.5, max_cycles=1200,
                       params=SECOND_PASS).outcome == "cycle_limit"


def test_push_by_the_true_radius_with_m1_gives_one_baseline():
    """M1 + M2: with ep1_set in shape description only and Listing 11's push by the true
    radius, the baseline is 439 + 195 at seeds 1 and 2 (seed 0: 441 + 195): the grasp
    stage no longer depends on the EP1 estimate's error."""
    p = dict(SECOND_PASS, ep1_set_period="description", orientation_push="object")
    got = [run_episode(seed=s, params=p) for s in (0, 1, 2)]
    assert [(e.cycles["info"], e.cycles["grasp"]) for e in got] == [
        (441, 195), (439, 195), (439, 195)]


def test_ep3_start_listing5_shortens_the_info_stage():
    """R1: ep3 starting shape matching at Listing 5's 0.20 rather than the assumed 0.5
    lets the wrist win more turns there: in the second pass's model the baseline's info stage
    is 475 -> 334 cycles at seed 0 (grasp 188 -> 206)."""
    ep = run_episode(seed=0, params=dict(SECOND_PASS, ep3_start_rate="listing5"))
    assert ep.outcome == "tip_grasp"
    assert (ep.cycles["info"], ep.cycles["grasp"]) == (334, 206)


def test_decrease_as_a_step_ends_weights_0_1():
    """R2: with "decrease" a subtraction floored at 0 the opportunistic sub-ratings can
    reach 0, and at Wd = 0 the run ends by the end agent (the thesis's "inappropriate
    termination", seed lines 3502-3506) where the multiplying decrease grasps."""
    ep = run_episode(seed=0, weights=(0.0, 1.0), params=dict(SECOND_PASS, decrease_rule="step"))
    assert ep.outcome == "ended"
    assert run_episode(seed=0, weights=(0.0, 1.0), params=SECOND_PASS).outcome == "tip_grasp"
