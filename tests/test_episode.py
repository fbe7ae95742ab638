"""Real episodes through the Prolog side (eos:episode/2, result_json/1, trace_json/1).

These need the lead's Prolog side (prolog/agents/*.pl, prolog/sim.pl, the
controller's plan, eos:episode/2); they are the "How we will know" list of
issue 3.  Line numbers refer to the seed seeds/000_d9b90850dc172b64.txt.
"""

import json
import subprocess
import sys

import pytest

from eos_bridge import run_episode
from eos_bridge.episode.api import AGENTS, JSON_KEYS
from eos_bridge.plot.episode import SHAPE_DESCRIPTION_AGENTS


@pytest.fixture(scope="module")
def baseline():
    """Sphere r 30, finger 3 at position 1, weights 0.30/0.70 (Section 5.1, lines 2714-2720)."""
    return run_episode(trace=True)


def test_baseline_reaches_a_tip_grasp_counted_by_stage(baseline):
    assert baseline.outcome == "tip_grasp" and baseline.success
    c = baseline.cycles
    assert c["info"] + c["grasp"] == c["total"] == len(baseline.trace)


def test_calibration_guard_baseline_info_stage_within_15_percent_of_its_target(baseline):
    """A calibration guard, not a finding: the baseline's 471 info cycles (seed lines
    2717-2720) are a training target the constants were fitted to (the mean over seeds
    0-7; docs/architecture.md section 8), so agreement here is by fitting and says nothing
    about the rules. It sees a change that moves seed 0's baseline off the target."""
    assert abs(baseline.cycles["info"] - 471) <= 0.15 * 471


@pytest.mark.xfail(strict=True, reason="the calibration has drifted off a target: with the "
                   "third pass's readings the grasp stage is 150 cycles against the "
                   "thesis's 208 (-28%; docs/fidelity-pass3.md); the constants were not "
                   "refitted")
def test_calibration_guard_baseline_grasp_stage_within_15_percent_of_its_target(baseline):
    """A calibration guard, not a finding: the baseline's 208 grasp cycles (seed lines
    2717-2720) are a training target (docs/architecture.md section 8)."""
    assert abs(baseline.cycles["grasp"] - 208) <= 0.15 * 208


def test_baseline_every_agent_executes(baseline):
    assert set(baseline.executions) == set(AGENTS)
    assert all(baseline.executions[a] >= 1 for a in AGENTS), baseline.executions
    assert sum(baseline.executions.values()) == baseline.cycles["total"]


def test_baseline_final_grasp(baseline):
    final = baseline.final
    tips = [c for c in final["contacts"] if c["tip"]]
    assert sorted(c["finger"] for c in tips) == [1, 2, 3]
    assert len(final["contacts"]) == 3
    assert all(a <= 90.0 + 1e-9 for a in final["grasp_triangle_deg"])   # (19)
    assert final["plane_offset"] < final["plane_offset_max"]             # (22)
    assert final["active_closure"] is True


def test_baseline_trace_shows_the_shape_description_pattern_then_the_stages(baseline):
    trace = baseline.trace
    assert [e["cycle"] for e in trace] == list(range(1, len(trace) + 1))
    head = []
    for entry in trace:
        if entry["agent"] not in SHAPE_DESCRIPTION_AGENTS:
            break
        head.append(entry["agent"])
    assert len(head) >= 6  # Figure 27: several ep1 -> post_shape -> ep1_set rounds
    assert head[:3] == ["ep1", "post_shape", "ep1_set"]
    stages = [e["stage"] for e in trace]
    first_grasp = stages.index("grasp")
    assert set(stages[:first_grasp]) == {"info"} and set(stages[first_grasp:]) == {"grasp"}
    assert first_grasp == baseline.cycles["info"]


def test_json_object_has_the_design_keys(baseline):
    doc = baseline.to_json()
    assert tuple(doc) == JSON_KEYS
    json.dumps(doc)
    assert "mu" in doc["config"] and doc["config"]["weights"] == [0.30, 0.70]


def test_same_seed_same_trace(baseline):
    again = run_episode(trace=True)
    assert again.trace == baseline.trace


@pytest.mark.parametrize("seed", [1, 2])
def test_other_seeds_still_grasp(seed):
    assert run_episode(seed=seed).outcome == "tip_grasp"


def test_cylinder_r30_reaches_a_tip_grasp():
    # Section 5.2.2: a simple cylinder is grasped from the side.
    assert run_episode(shape="cylinder", radius=30).outcome == "tip_grasp"


def test_cli_run_json_trace_and_plot(tmp_path):
    trace = tmp_path / "t.jsonl"
    figs = tmp_path / "figs"
    done = subprocess.run([sys.executable, "-m", "eos_bridge.cli", "run", "--json",
                           "--trace", str(trace), "--plot", str(figs)],
                          capture_output=True, text=True, timeout=900)
    assert done.returncode == 0, done.stderr
    doc = json.loads(done.stdout)
    assert tuple(doc) == JSON_KEYS and doc["outcome"] in ("tip_grasp", "ended", "cycle_limit")
    assert len(trace.read_text().splitlines()) == doc["cycles"]["total"]
    assert (figs / "profile.png").is_file()


def test_episode_is_deterministic_in_prolog():
    """eos:episode/2 is det: it leaves no choice point (the top level would ask for more)."""
    from eos_bridge.episode.api import setup_terms
    from eos_bridge.bridge import engine
    from eos_bridge.bridge import Compound, Var
    from eos_bridge.episode.scene import initial_scene

    eng = engine()
    det = Var()
    goal = Compound(",", (Compound(":", ("eos", Compound("episode", (setup_terms(initial_scene(), (0.3, 0.7), 0, 2000), Var())))),
                          Compound("deterministic", (det,))))
    (done,) = eng.once("user", "call", goal)
    assert done.args[1].args[0] == "true"


def test_memoised_simulation_matches_a_fresh_one(baseline):
    """sim.pl recomputes a finger only when its inputs change: the IB it leaves at the end
    equals what the full per-cycle computation (sim.hand_state) gives from the final state."""
    from eos_bridge import sim
    from eos_bridge.bridge import engine

    eng = engine()
    run_episode()  # the baseline again, so the engine's IB holds its final state
    wrist = eng.bb_get("wrist_coord")
    angles = [eng.bb_get(f"f{n}_angles") for n in (1, 2, 3)]
    env = eng.bb_get("env")
    fresh = sim.hand_state(wrist, angles, env, 40.0, grasp=True, max_overlap=sim.MAX_OVERLAP)
    for n in (1, 2, 3):
        joints, links, tip = fresh[n - 1]
        assert eng.bb_get(f"f{n}_joint_coord") == joints
        assert eng.bb_get(f"f{n}_contact")[1:] == links
        assert eng.bb_get(f"tip{n}") == tip
    assert eng.bb_get("wrist_contact") == (["true", fresh[3]] if fresh[3] else ["fail", []])


@pytest.mark.parametrize("kwargs", [
    {},
    {"params": {"ep1_noise": 0}},
    {"params": {"orientation_centre": "estimate", "table4_behind": "printed"}},
    {"closure": "epsilon:0.07"},
    {"weights": (1.0, 0.0), "seed": 3},
])
def test_result_with_its_constants_apart_is_the_whole_result(kwargs):
    """run_episode reads eos:result_json/2 (the constants written once per overrides)
    and merges them back: the same object as eos:result_json/1, key order included,
    and the second run under the same overrides reads the kept text."""
    from eos_bridge.episode.api import with_constants  # the merge alone: to_json() adds keys of its own
    from eos_bridge.bridge import engine
    from eos_bridge.bridge import Var

    eng = engine()
    for _ in range(2):
        run_episode(max_cycles=20, **kwargs)
        (whole,) = eng.once("eos", "result_json", Var())
        text, constants = eng.once("eos", "result_json", Var(), Var())
        assert json.loads(text)["config"].keys() == {"weights", "seed"}
        merged = with_constants(json.loads(text), constants)
        assert json.dumps(merged) == json.dumps(json.loads(whole))
