"""eos_bridge.episode.api: argument checks and the assembly of an Episode from the Prolog side.

The Prolog goal eos:episode/2 is replaced by a fake engine that answers with canned
JSON, so these tests check the Python half of the contract only: what is sent
(the Setup pairs), what is read back, and what the Episode makes of it.  The real
runs are in tests/test_episode.py.
"""

import json

import pytest

from eos_bridge.episode import api
from eos_bridge.episode.api import AGENTS, JSON_KEYS, run_episode
from eos_bridge.bridge import Compound, PlString, Var


def canned_result(outcome="tip_grasp", info=3, grasp=2):
    return {
        "outcome": outcome,
        "cycles": {"info": info, "grasp": grasp, "total": info + grasp},
        "executions": {agent: (1 if agent in ("ep1", "post_shape", "ep1_set", "tip", "end")
                               else 0) for agent in AGENTS},
        "final": {"contacts": [{"finger": f, "link": 3, "point": [1.0, 2.0, 3.0], "tip": True}
                               for f in (1, 2, 3)],
                  "grasp_triangle_deg": [60.0, 60.0, 60.0], "plane_offset": 0.5,
                  "plane_offset_max": 12.0, "active_closure": outcome == "tip_grasp"},
        "estimated_shapes": [{"shape": "sphere", "params": [150, 0, -40, 30], "confidence": 0.8}],
        "config": {"mu": 0.5, "weights": [0.3, 0.7], "wrist_step": 1.0},
    }


def canned_trace(info=3, grasp=2):
    agents = ["ep1", "post_shape", "ep1_set"] * info
    entries = []
    for i in range(info + grasp):
        stage = "info" if i < info else "grasp"
        entries.append({"cycle": i + 1, "stage": stage,
                        "agent": agents[i] if stage == "info" else ("tip", "end")[(i - info) % 2],
                        "ratings": {"ep1": 0.7}, "wrist": [0.0, 0.0, 0.0],
                        "angles": {"1": [0, 360, 360], "2": [0, 360, 360], "3": [0, 0, 0]},
                        "contacts": {}, "objects": [["sphere", [150.0, 0.0, -40.0, 30.0]]]})
    return entries


class FakeEngine:
    """Answers the three calls of the contract; records what it was asked."""

    def __init__(self, result=None, trace=None, outcome=None):
        self.result = canned_result() if result is None else result
        self.trace = canned_trace() if trace is None else trace
        self.outcome = self.result["outcome"] if outcome is None else outcome
        self.calls = []

    def reset(self):
        self.calls.append(("reset",))

    def once(self, module, name, *args):
        self.calls.append((module, name) + args)
        assert module == "eos"
        if name == "episode":
            setup, out = args
            assert isinstance(out, Var)
            return (setup, self.outcome)
        if name == "result_json":  # result_json/2: the config's constants apart
            config = dict(self.result.get("config") or {})
            varying = {k: config.pop(k) for k in ("weights", "seed") if k in config}
            return (PlString(json.dumps(dict(self.result, config=varying))),
                    PlString(json.dumps(config)))
        if name == "trace_json":
            return (PlString(json.dumps(self.trace)),)
        raise AssertionError(f"unexpected call eos:{name}")


@pytest.fixture
def fake(monkeypatch):
    engine = FakeEngine()
    monkeypatch.setattr(api, "_engine", lambda: engine)
    return engine


# ---------------------------------------------------------------------------
# Validation: each bad argument is a ValueError naming it, and nothing runs
# ---------------------------------------------------------------------------


@pytest.mark.parametrize("kwargs,argument", [
    (dict(weights=(0.5, 0.6)), "weights"), (dict(weights=(-0.2, 1.2)), "weights"),
    (dict(weights=(1.0,)), "weights"), (dict(weights="0.3,0.7"), "weights"),
    (dict(weights=(0.3, "0.7")), "weights"), (dict(weights=None), "weights"),
    (dict(weights=(float("nan"), 1.0)), "weights"),
    (dict(seed=-1), "seed"), (dict(seed=1.5), "seed"), (dict(seed=True), "seed"),
    (dict(seed="0"), "seed"),
    (dict(max_cycles=-5), "max_cycles"), (dict(max_cycles=0), "max_cycles"),
    (dict(max_cycles=10.0), "max_cycles"),
    (dict(radius=-3), "radius"), (dict(radius="big"), "radius"),
    (dict(shape="cube"), "shape"), (dict(case="sphere-VI"), "case"),
    (dict(finger=4), "finger"), (dict(position="9z"), "position"), (dict(axis="w"), "axis"),
    (dict(center=(1, 2)), "center"), (dict(shape="cylinder", length=0), "length"),
    (dict(radius=300, position="5a"), "radius"), (dict(finger=2, position="5f"), "position"),
])
def test_bad_arguments_raise_naming_them_and_run_nothing(fake, kwargs, argument):
    with pytest.raises(ValueError) as info:
        run_episode(**kwargs)
    assert info.value.argument == argument
    assert str(info.value).startswith(argument + " ")
    assert fake.calls == []


def test_weights_within_1e9_of_one_are_accepted(fake):
    run_episode(weights=(0.3, 0.7 + 5e-10))
    with pytest.raises(ValueError, match="^weights"):
        run_episode(weights=(0.3, 0.7 + 5e-9))


# ---------------------------------------------------------------------------
# What is sent
# ---------------------------------------------------------------------------


def test_the_setup_sent_to_prolog(fake):
    run_episode(weights=(0.2, 0.8), seed=7, max_cycles=123)
    assert fake.calls[0] == ("reset",)
    (_, name, setup, out) = fake.calls[1]
    assert name == "episode" and isinstance(out, Var)
    assert all(isinstance(p, Compound) and p.name == "-" and len(p.args) == 2 for p in setup)
    pairs = dict(p.args for p in setup)
    assert list(pairs) == ["env", "wrist", "angles", "finger", "contact", "weights", "seed",
                           "max_cycles", "params", "trace"]
    assert pairs["params"] == []  # no overrides
    assert pairs["trace"] == "none"          # no trace asked for: no per-cycle snapshot
    assert pairs["env"] == [["sphere", [150.0, 0.0, -40.0, 30.0]]]
    assert pairs["wrist"] == [0.0, 0.0, 0.0]
    assert pairs["angles"] == [[0.0, 360.0, 360.0], [0.0, 360.0, 360.0], [0.0, 0.0, 0.0]]
    assert pairs["finger"] == 3 and type(pairs["finger"]) is int
    assert pairs["contact"] == [120.0, 0.0, -40.0]
    assert pairs["weights"] == [0.2, 0.8]
    assert pairs["seed"] == 7 and pairs["max_cycles"] == 123
    assert [c[1] for c in fake.calls[2:]] == ["result_json"]


def test_a_case_sends_both_objects(fake):
    ep = run_episode(case="cylinder-V")
    pairs = dict(p.args for p in fake.calls[1][2])
    assert len(pairs["env"]) == 2 and pairs["finger"] == 2
    assert ep.objects == pairs["env"]
    assert ep.config["case"] == "cylinder-V" and ep.config["shape"] == "cylinder"


# ---------------------------------------------------------------------------
# What comes back
# ---------------------------------------------------------------------------


def test_episode_fields_and_to_json(fake):
    ep = run_episode(position="3f", seed=4, trace=True)
    doc = ep.to_json()
    assert tuple(doc) == JSON_KEYS
    assert doc["outcome"] == "tip_grasp" and doc["success"] is True
    assert doc["cycles"] == {"info": 3, "grasp": 2, "total": 5}
    assert set(doc["executions"]) == set(AGENTS) and len(AGENTS) == 11
    assert isinstance(doc["final"]["contacts"], list)
    assert isinstance(doc["estimated_shapes"], list)
    assert doc["objects"] == ep.scene.env
    assert doc["seed"] == 4 and isinstance(doc["seed"], int)
    assert isinstance(doc["wall_s"], float) and doc["wall_s"] >= 0
    cfg = doc["config"]
    assert cfg["mu"] == 0.5 and cfg["wrist_step"] == 1.0  # the Prolog side's constants
    assert cfg["position"] == "3f" and cfg["finger"] == 3 and cfg["shape"] == "sphere"
    assert cfg["radius"] == 30.0 and cfg["weights"] == [0.3, 0.7] and cfg["seed"] == 4
    assert cfg["max_cycles"] == 2000 and cfg["case"] is None
    json.dumps(doc)  # JSON-ready
    assert ep.trace == canned_trace()
    for key in ("outcome", "cycles", "executions", "final", "estimated_shapes", "objects",
                "config", "seed", "wall_s"):
        assert getattr(ep, key) == doc[key]


@pytest.mark.parametrize("outcome,success", [("tip_grasp", True), ("ended", False),
                                             ("cycle_limit", False)])
def test_success_is_a_tip_grasp_only(monkeypatch, outcome, success):
    engine = FakeEngine(result=canned_result(outcome))
    monkeypatch.setattr(api, "_engine", lambda: engine)
    ep = run_episode()
    assert ep.outcome == outcome and ep.success is success
    assert ep.to_json()["success"] is success


def test_no_trace_asked_for_none_kept(fake):
    ep = run_episode()
    assert ep.trace == []
    assert [c[1] for c in fake.calls[1:]] == ["episode", "result_json"]


def test_write_trace_writes_one_line_per_cycle(fake, tmp_path):
    ep = run_episode(trace=True)
    path = ep.write_trace(tmp_path / "trace.jsonl")
    lines = path.read_text().splitlines()
    assert len(lines) == len(ep.trace) == ep.cycles["total"]
    assert [json.loads(line) for line in lines] == ep.trace


def test_plot_of_an_episode_without_a_trace_is_refused(fake, tmp_path):
    ep = run_episode()                  # trace=False: nothing to draw the profile from
    with pytest.raises(ValueError, match="no trace to plot"):
        ep.plot(tmp_path / "figs")
    assert not (tmp_path / "figs").exists()


def test_plot_writes_the_figures(fake, tmp_path):
    ep = run_episode(trace=True)
    paths = ep.plot(tmp_path / "figs")
    names = [p.name for p in paths]
    assert names[:3] == ["profile.png", "profile_info.png", "profile_grasp.png"]
    assert all(p.is_file() and p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" for p in paths)


@pytest.mark.parametrize("result,outcome,message", [
    ({k: v for k, v in canned_result().items() if k != "cycles"}, None, "lacks cycles"),
    (canned_result("won"), None, "unknown outcome"),
    (canned_result("tip_grasp"), "ended", "says 'ended'"),
])
def test_a_broken_contract_is_an_error(monkeypatch, result, outcome, message):
    engine = FakeEngine(result=result, outcome=outcome or result.get("outcome"))
    monkeypatch.setattr(api, "_engine", lambda: engine)
    with pytest.raises(RuntimeError, match=message):
        run_episode()


def test_a_result_that_is_not_json_is_an_error(monkeypatch):
    engine = FakeEngine()
    engine.once = lambda module, name, *args: (args[0], "tip_grasp") if name == "episode" \
        else (PlString("not json"), PlString("{}"))
    monkeypatch.setattr(api, "_engine", lambda: engine)
    with pytest.raises(RuntimeError, match="not JSON"):
        run_episode()
    engine.once = lambda module, name, *args: (args[0], "tip_grasp") if name == "episode" \
        else (PlString(json.dumps(canned_result())), PlString("not json"))
    with pytest.raises(RuntimeError, match="not JSON"):
        run_episode()


def test_run_episode_is_exported():
    import eos_bridge

    assert eos_bridge.run_episode is run_episode
