"""The stricter acceptances of ``--closure thesis|epsilon:E|physics`` (issue 12, item 5).

Real episodes (the default stays the thesis's run: tests/test_pinned.py pins it), a
real MuJoCo trial for ``physics``, the closure spec's tasks, and the bad values through
the real ``eos`` command.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from eos_bridge.quality import acceptance
from eos_bridge import cli
from eos_bridge.quality import measures as quality
from eos_bridge import run_episode
from eos_bridge.checks.limits import ArgumentError

R = 30.0


# --- parsing ------------------------------------------------------------------------------


@pytest.mark.parametrize("value, params", [
    (None, {}),
    ("thesis", {}),
    ("physics", {"closure_acceptance": "physics"}),
    ("epsilon:0.05", {"closure_acceptance": "epsilon", "closure_epsilon": 0.05}),
    ("epsilon:1", {"closure_acceptance": "epsilon", "closure_epsilon": 1.0}),
])
def test_closure_values_become_overrides(value, params):
    assert acceptance.closure_params(value) == params
    assert acceptance.closure_label(params) == (value or "thesis")


@pytest.mark.parametrize("value", ["epsilon:x", "epsilon:-1", "epsilon:0", "epsilon:1.5",
                                   "epsilon:nan", "epsilon:", "epsilon", "foo", "", 0.1])
def test_bad_closure_values_name_closure(value):
    with pytest.raises(ArgumentError) as info:
        acceptance.closure_params(value)
    assert info.value.argument == "closure"
    assert "thesis, epsilon:E" in info.value.reason


@pytest.mark.parametrize("args, message", [
    (["run", "--closure", "epsilon:x"], "--closure must be thesis, epsilon:E"),
    (["run", "--closure", "epsilon:-1"], "--closure must be thesis, epsilon:E"),
    (["run", "--closure", "foo"], "--closure must be thesis, epsilon:E"),
    (["run", "--param", "closure_acceptance=foo"],
     "--param closure_acceptance must be one of thesis, epsilon, physics"),
    (["run", "--closure", "physics", "--param", "closure_acceptance=epsilon"],
     "--closure and params both set the acceptance"),
    (["reproduce", "--only", "closures"], "--only must be a comma-separated list"),
])
def test_bad_closure_on_the_command_line_is_one_line_exit_2(args, message, capsys, monkeypatch):
    import eos_bridge.episode.api as api

    monkeypatch.setattr(api, "run_episode", lambda *a, **k: pytest.fail("an episode ran"))
    assert cli.main(args) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and message in err and "Traceback" not in err


# --- epsilon on the estimate --------------------------------------------------------------


def test_epsilon_on_a_sphere_estimate_is_quality_epsilon_of_that_sphere():
    a = np.radians([0.0, 120.0, 240.0])
    pts = np.column_stack([R * np.cos(a), R * np.sin(a), np.zeros(3)])
    sphere = ["sphere", [0.0, 0.0, 0.0, R]]
    eps = acceptance.grasp_epsilon(pts.tolist(), [0.0, 0.0, 0.0], R, 0.5, "none")
    assert eps == pytest.approx(quality.grasp_quality(pts, sphere, 0.5)["epsilon"])
    assert 0 < eps < 0.5 / math.sqrt(3) + 1e-9  # the 8-edge pyramid is inside the cone


def test_a_cylinder_estimate_is_centred_on_the_contacts_along_its_axis():
    pts = np.array([[30.0, 0.0, 7.0], [-15.0, 26.0, 9.0], [-15.0, -26.0, 11.0]])
    obj = acceptance.estimate_object([0.0, 0.0, -40.0], R, "z", pts)
    centre, rho = quality.object_frame(obj)
    assert centre.tolist() == pytest.approx([0.0, 0.0, 9.0]) and rho == R
    assert all(obj[1][4] < p[2] < obj[1][5] for p in pts)


# --- episodes -----------------------------------------------------------------------------


@pytest.fixture(scope="module")
def thesis():
    return run_episode(seed=0)


def test_the_default_is_the_thesis_run_and_its_config_names_no_acceptance(thesis):
    assert not any(k.startswith("closure_") for k in thesis.config)
    again = run_episode(seed=0, closure="thesis")
    assert again.to_json()["cycles"] == thesis.to_json()["cycles"]
    assert again.final == thesis.final


def test_a_low_epsilon_goal_accepts_the_thesis_grasp(thesis):
    est = thesis.final["estimated"]
    pts = quality.final_grasp(thesis.final)[0]
    x, y, z, r = est["params"][:4]
    eps = acceptance.grasp_epsilon(pts.tolist(), [x, y, z], r, 0.5, "none")
    assert eps > 0.05
    run = run_episode(seed=0, closure="epsilon:0.05")
    assert run.outcome == "tip_grasp" and run.cycles == thesis.cycles
    assert run.config["closure_acceptance"] == "epsilon"
    assert run.config["overrides"]["closure_epsilon"] == 0.05


def test_a_high_epsilon_goal_refuses_the_thesis_grasp(thesis):
    pts = quality.final_grasp(thesis.final)[0]
    est = thesis.final["estimated"]["params"]
    goal = acceptance.grasp_epsilon(pts.tolist(), est[:3], est[3], 0.5, "none") + 0.05
    run = run_episode(seed=0, closure=f"epsilon:{goal:.4f}")
    assert run.cycles["grasp"] > thesis.cycles["grasp"] or run.outcome != "tip_grasp"
    if run.outcome == "tip_grasp":  # then it ended where the estimate's epsilon reached E
        p = quality.final_grasp(run.final)[0]
        e = run.final["estimated"]["params"]
        assert acceptance.grasp_epsilon(p.tolist(), e[:3], e[3], 0.5, "none") >= goal


def test_physics_without_trials_never_accepts():
    run = run_episode(seed=0, closure="physics", max_cycles=700,
                      params={"closure_physics_checks": 0})
    assert run.outcome != "tip_grasp"


def test_physics_accepts_the_baseline_grasp_that_holds(thesis):
    from eos_bridge.quality import physics

    run = run_episode(seed=0, closure="physics")
    assert run.outcome == "tip_grasp" and run.cycles == thesis.cycles
    assert physics.verify_final(run.final, 0.5, find_grip=False)["held"]


# --- the sweep option ---------------------------------------------------------------------


def test_closure_in_a_spec_is_an_override_and_thesis_keeps_the_plain_key():
    from eos_bridge.experiments.sweep import parse_spec, spec_tasks

    spec = parse_spec({"name": "c", "axes": {"closure": ["thesis", "epsilon:0.1", "bad"]},
                       "fixed": {"radius": 25.0}})
    plain = spec_tasks(parse_spec({"name": "p", "fixed": {"radius": 25.0}}))[0]
    thesis_task, eps_task, bad_task = spec_tasks(spec)
    assert thesis_task["key"] == plain["key"] and "params" not in thesis_task["params"]
    assert eps_task["params"]["params"] == {"closure_acceptance": "epsilon",
                                            "closure_epsilon": 0.1}
    assert eps_task["kwargs"]["params"] == eps_task["params"]["params"]
    assert bad_task["refused"] and "closure must be" in bad_task["refused"]


def test_the_closure_section_counts_lost_grasps():
    from eos_bridge.experiments.closure_report import closure_section

    def rec(label, outcome, held, grasp):
        params = {"shape": "sphere", "radius": 30.0, "seed": 0}
        if label != "thesis":
            params["params"] = acceptance.closure_params(label)
        return {"experiment": "closure", "params": params,
                "result": {"outcome": outcome, "cycles": {"total": 600 + grasp, "grasp": grasp},
                           "verify": {"held": held} if outcome == "tip_grasp" else None}}

    lines = closure_section([rec("thesis", "tip_grasp", False, 100),
                             rec("epsilon:0.1", "ended", False, 150),
                             rec("physics", "tip_grasp", True, 130)])
    text = "\n".join(lines)
    assert "| `epsilon:0.1` | 1 | 0 | 1 | ended 1 | 0 | 0 | 0 |  | 50, 50 |" in text
    assert "| `physics` | 1 | 1 | 0 |  | 1 | 1 | 0 | 730 | 30, 30 |" in text


# --- the reproduction's physics verdicts, each grasp once -----------------------------------


def test_physics_verdicts_are_kept_by_the_grasp_and_read_back(tmp_path):
    import sqlite3

    from eos_bridge.experiments.quality_report import verify_results

    a = np.radians([0.0, 120.0, 240.0])
    final = {"contacts": [{"finger": i + 1, "link": 3, "tip": True,
                           "point": [R * math.cos(a[i]), R * math.sin(a[i]), 0.0]}
                          for i in range(3)],
             "objects": [["sphere", [0.0, 0.0, 0.0, R]]]}

    def record(mu):
        return {"result": {"final": final, "config": {"mu": mu}}}

    cache = tmp_path / "store.sqlite"
    first = [record(0.5)]
    verify_results(first, 1, cache, find_grip=False)
    assert first[0]["result"]["verify"]["held"]
    # mark the stored verdict: a read-back returns the mark, a check run again (a worker
    # process, a simulation) would return MuJoCo's verdict without it and overwrite the row
    with sqlite3.connect(cache) as db:
        (stored,) = db.execute("SELECT verify FROM physics").fetchone()
        marked = dict(json.loads(stored), read_back_mark=True)
        db.execute("UPDATE physics SET verify = ?", (json.dumps(marked),))
    db.close()
    again = [record(0.5)]
    verify_results(again, 1, cache, find_grip=False)
    assert again[0]["result"]["verify"] == dict(first[0]["result"]["verify"], read_back_mark=True)
    with sqlite3.connect(cache) as db:
        assert [json.loads(v) for (v,) in db.execute("SELECT verify FROM physics")] == [marked]
    db.close()
    other = [record(0.05)]  # another mu is another grasp
    verify_results(other, 1, cache, find_grip=False)
    with sqlite3.connect(cache) as db:
        assert db.execute("SELECT count(*) FROM physics").fetchone()[0] == 2
