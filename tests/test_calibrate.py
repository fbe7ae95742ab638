"""``eos calibrate SPEC.toml`` (Optuna) and ``--calibration NAME|FILE``.

The fit's objective is computed from the training findings only (a held-out finding's
score changing leaves it unchanged); a fit on SQLite resumes (the trial count goes on,
an interrupted trial is finished, a repeated episode read back from the store); a
calibration's overrides reach ``eos run``, ``eos sweep``, ``eos reproduce`` and
``run_episode`` beneath an explicit ``--param``, and they are part of the store's key;
bad input is one line and exit 2.
"""

import json

import optuna
import pytest

from eos_bridge.episode.api import run_episode
from eos_bridge.calibration import (apply_to_spec, load_calibration, load_calibration_spec,
                                    objective, run_calibration, shipped_specs,
                                    training_scores)
from eos_bridge.cli import main
from eos_bridge.experiments.findings import TRAINING
from eos_bridge.episode.overrides import param_defaults
from eos_bridge.experiments.store import Store
from eos_bridge.experiments.sweep import load_spec, spec_tasks

TINY = """
name = "tiny"
experiments = ["table9"]
seeds = [0, 1, 2]
trials = 1
constants = ["wrist_step"]
"""


def _file(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(text)
    return path


def _found(shares: dict) -> list:
    return [{"id": fid, "seeds": {"holds": k, "of": 3},
             "set": "training" if fid in TRAINING else "held out"}
            for fid, k in shares.items()]


def _baseline_records(info: int, grasp: int) -> list:
    return [{"experiment": "table9", "params": {"shape": "sphere", "finger": 3, "seed": s},
             "result": {"outcome": "tip_grasp", "cycles": {"info": info, "grasp": grasp,
                                                           "total": info + grasp}}}
            for s in (0, 1, 2)]


# ---------------------------------------------------------------------------
# The objective sees the training findings only
# ---------------------------------------------------------------------------


def test_a_held_out_finding_never_moves_the_objective():
    records = _baseline_records(498, 150)
    base = {"F1": 3, "F3": 0, "F9": 3, "F10": 0, "F13": 3, "F20": 3}
    scores = training_scores(_found(base), records)
    assert set(scores) == {"F3", "F9", "F10", "F0 info", "F0 grasp"}
    # every held-out finding flipped: the same scores, the same objective
    flipped = dict(base, F1=0, F13=0, F20=0)
    assert training_scores(_found(flipped), records) == scores
    assert objective(training_scores(_found(flipped), records)) == objective(scores)
    # a training finding moving does move it, by one seed's share
    better = training_scores(_found(dict(base, F3=1)), records)
    assert objective(better) == pytest.approx(objective(scores) - 1 / 3)


def test_the_objective_is_zero_at_the_thesis_and_refuses_a_held_out_name():
    records = _baseline_records(471, 208)
    scores = training_scores(_found({"F3": 3, "F9": 3, "F10": 3}), records)
    assert objective(scores) == 0.0
    off = training_scores(_found({"F3": 3}), _baseline_records(471 + 47, 208))
    assert objective(off) == pytest.approx(47 / 471)         # 47 cycles over 471
    with pytest.raises(ValueError, match="F13 is not a training target"):
        objective({"F13": 1.0})


def _run(experiment, seed, outcome="tip_grasp", total=600, **params):
    return {"experiment": experiment, "params": dict(params, seed=seed),
            "result": {"outcome": outcome, "cycles": {"info": total - 200, "grasp": 200,
                                                      "total": total}}}


def _table12(seed, totals: dict) -> list:
    """Table 12's 21 weights; ``totals`` {Wd: total} for the stable ones, the rest loop."""
    runs = []
    for i in range(21):
        wd = round(i * 0.05, 2)
        total = totals.get(wd)
        runs.append(_run("table12", seed, "tip_grasp" if total else "cycle_limit",
                         total or 2000, weights=[wd, round(1 - wd, 2)]))
    return runs


def test_the_companions_count_one_radius_and_one_weight():
    thesis = {0.05: 700, 0.10: 690, 0.15: 680, 0.20: 600, 0.25: 650, 0.30: 660, 0.35: 700,
              0.40: 800, 0.45: 932}
    grasped = {r: 17.5 <= r <= 37.5 for r in (10.0, 20.0, 30.0, 40.0)}
    # seed 0 is the thesis's; at seed 1 sphere r 30 ends, Wd 0.50 is stable (1000
    # cycles: one weight against (23), which F11 and F12 do not read) and the fall from
    # 932 rises once (Wo 0.70: 640, then 0.75: 650)
    records = [_run("table8", s, "tip_grasp" if ok and not (s == 1 and r == 30.0) else "ended",
                    shape="sphere", radius=r) for s in (0, 1) for r, ok in grasped.items()]
    records += _table12(0, thesis) + _table12(1, {**thesis, 0.50: 1000, 0.30: 640})
    scores = training_scores([], records)
    assert scores["F3 radii"] == pytest.approx((1 + 3 / 4) / 2)
    assert scores["F9 points"] == pytest.approx((1 + 20 / 21) / 2)
    assert scores["F10 gap"] == pytest.approx(0.0)          # the fewest at Wo 0.80 both
    assert scores["F11 gap"] == pytest.approx(0.0)
    assert scores["F12 steps"] == pytest.approx((1 + 3 / 4) / 2)   # one step of four rises
    loss = objective(scores)
    assert loss == pytest.approx((1 - 1.75 / 2) + (1 - (1 + 20 / 21) / 2) + (1 - 1.75 / 2))
    # the fewest cycles at Wo 0.95: 0.15 from 0.80, over 0.45
    moved = _table12(0, {**thesis, 0.05: 500})
    assert training_scores([], moved)["F10 gap"] == pytest.approx(0.15 / 0.45)


# ---------------------------------------------------------------------------
# A real fit: it resumes on SQLite
# ---------------------------------------------------------------------------


def test_a_fit_resumes_its_trial_count_and_its_interrupted_trial(tmp_path):
    spec = load_calibration_spec(_file(tmp_path, "tiny.toml", TINY))
    out = tmp_path / "out"
    first = run_calibration(spec, out, jobs=2)
    assert [t["number"] for t in first["trials"]] == [0]
    today = param_defaults()["wrist_step"]
    assert first["trials"][0]["values"] == {"wrist_step": today}  # trial 0: today's model
    assert first["episodes_run"] == 18                           # Table 9 x 3 seeds
    assert set(first["best"]["scores"]) <= {"F0 info", "F0 grasp"}
    written = (out / "tiny.toml").read_text()
    assert load_calibration(out / "tiny.toml") == {"wrist_step": today}
    assert "[params]" in written and (out / "history.png").read_bytes()[:4] == b"\x89PNG"
    table = (out / "calibration.md").read_text()
    assert "objective version 2" in table and "F3 radii, the share of Table 8's" in table
    # an interrupted fit: a trial asked, its point drawn, never told
    study = optuna.load_study(study_name="tiny", storage=f"sqlite:///{out / 'study.sqlite'}")
    asked = study.ask()
    asked.suggest_float("wrist_step", 0.4, 1.6)
    # the command again, on the same storage, to 3 trials in all
    assert main(["calibrate", str(tmp_path / "tiny.toml"), "--out", str(out), "--jobs", "2",
                 "--trials", "3", "--quiet"]) == 0
    data = json.loads((out / "calibration.json").read_text())
    assert [t["number"] for t in data["trials"]] == [0, 1, 2]    # the count went on
    assert data["ran_now"] == 2                                  # the asked one finished
    assert asked.number == 1 and data["trials"][1]["values"] == asked.params
    again = run_calibration(spec, out, jobs=2, trials=3)         # nothing left to do
    assert again["ran_now"] == 0 and again["episodes"] == 0
    assert again["best"] == dict(data["best"])


def test_a_start_calibration_is_the_first_trial_after_todays(tmp_path):
    text = TINY.replace("trials = 1", 'trials = 2\nstarts = ["training-3seeds"]')
    spec = load_calibration_spec(_file(tmp_path, "tiny.toml", text))
    fitted = load_calibration("training-3seeds")["wrist_step"]
    assert spec.starts == [{"wrist_step": fitted}]
    result = run_calibration(spec, tmp_path / "out", jobs=2)
    values = [t["values"]["wrist_step"] for t in result["trials"]]
    assert values == [param_defaults()["wrist_step"], fitted]


def test_fixed_from_fixes_a_calibrations_other_constants_beneath_params(tmp_path):
    text = TINY + 'fixed_from = "training-wide-3seeds"\n[params]\nmu = 0.7\n'
    spec = load_calibration_spec(_file(tmp_path, "tiny.toml", text))
    wide = load_calibration("training-wide-3seeds")
    assert "wrist_step" not in spec.params                   # the one fitted is not fixed
    assert spec.params["mu"] == 0.7                           # [params] wins
    assert spec.params["default_sub_rating"] == wide["default_sub_rating"]
    assert set(spec.params) == set(wide) - {"wrist_step"}


def test_a_study_of_another_spec_is_refused(tmp_path, capsys):
    out = tmp_path / "out"
    spec = load_calibration_spec(_file(tmp_path, "tiny.toml", TINY))
    run_calibration(spec, out, jobs=1)
    other = _file(tmp_path, "other.toml", TINY.replace("[0, 1, 2]", "[0, 1, 3]"))
    assert main(["calibrate", str(other), "--out", str(out), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert "was made by another spec or objective" in err and err.count("\n") == 1


# ---------------------------------------------------------------------------
# --calibration: its overrides beneath --param, in the store's key
# ---------------------------------------------------------------------------


CAL = """
name = "mine"
[params]
wrist_step = 1.2
ep1_noise = 0.0
"""


def test_run_episode_applies_a_calibration_and_params_win(tmp_path):
    cal = _file(tmp_path, "mine.toml", CAL)
    ep = run_episode(calibration=str(cal), max_cycles=30)
    assert ep.config["overrides"] == {"ep1_noise": 0.0, "wrist_step": 1.2}
    ep = run_episode(calibration=cal, params={"wrist_step": 0.8}, max_cycles=30)
    assert ep.config["overrides"] == {"ep1_noise": 0.0, "wrist_step": 0.8}
    assert ep.config["wrist_step"] == 0.8


def test_eos_run_calibration_and_param(tmp_path, capsys):
    cal = _file(tmp_path, "mine.toml", CAL)
    assert main(["run", "--calibration", str(cal), "--param", "wrist_step=0.8",
                 "--max-cycles", "30", "--json"]) == 0
    config = json.loads(capsys.readouterr().out)["config"]
    assert config["overrides"] == {"ep1_noise": 0.0, "wrist_step": 0.8}


def test_a_calibration_is_part_of_the_store_key(tmp_path):
    cal = _file(tmp_path, "mine.toml", CAL)
    plain = spec_tasks(load_spec("table9"))
    spec = load_spec("table9")
    apply_to_spec(spec, cal)
    calibrated = spec_tasks(spec)
    assert calibrated[0]["params"]["params"] == {"ep1_noise": 0.0, "wrist_step": 1.2}
    assert {t["key"] for t in plain}.isdisjoint(t["key"] for t in calibrated)
    # the spec's own constants win: here a params.wrist_step axis
    spec = load_spec("table9")
    spec.axes["params.wrist_step"] = [0.7]
    apply_to_spec(spec, cal)
    assert spec.params == {"ep1_noise": 0.0}
    assert spec_tasks(spec)[0]["params"]["params"] == {"ep1_noise": 0.0, "wrist_step": 0.7}


def test_eos_sweep_calibration_reaches_the_stored_rows(tmp_path):
    cal = _file(tmp_path, "mine.toml", CAL)
    store = tmp_path / "s.sqlite"
    assert main(["sweep", "table9", "--store", str(store), "--seeds", "0", "--set",
                 "shape=sphere", "--set", "finger=3", "--set", "max_cycles=30",
                 "--set", "params.wrist_step=0.9", "--calibration", str(cal), "--jobs", "1",
                 "--quiet"]) == 0
    with Store(store) as st:
        rows = st.rows()
    assert [r["params"]["params"] for r in rows] == [{"ep1_noise": 0.0, "wrist_step": 0.9}]


# ---------------------------------------------------------------------------
# Bad input: one line, exit 2, nothing run
# ---------------------------------------------------------------------------


@pytest.mark.parametrize("text,message", [
    (TINY.replace('"wrist_step"', '"agents"'), "'agents' is not an open constant"),
    (TINY + "[ranges]\nwrist_step = [0.1, 1.0]\n", "leaves the range the text allows"),
    (TINY.replace("[0, 1, 2]", "[0, 1]"), "at least 3 seeds"),
    (TINY.replace('["table9"]', '["positions"]'), "the training findings' experiments"),
    (TINY + "trajectories = 4\n", "a sensitivity spec's key"),
    (TINY.replace("trials = 1", "trials = 0"), "trials must be an integer >= 1"),
    (TINY + 'starts = ["nosuchname"]\n', "starts: 'nosuchname' is neither a calibration"),
    (TINY + 'fixed_from = "nosuchname"\n', "fixed_from: 'nosuchname' is neither a calibration"),
    (TINY + 'fixed_from = 3\n', "fixed_from must name a calibration"),
    (TINY + 'starts = ["training-3seeds"]\n[ranges]\nwrist_step = [0.7, 1.6]\n',
     "starts: training-3seeds's wrist_step = 0.68"),
])
def test_a_bad_spec_is_one_line_and_exit_2(tmp_path, capsys, text, message):
    out = tmp_path / "out"
    assert main(["calibrate", str(_file(tmp_path, "c.toml", text)), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1 and "Traceback" not in err
    assert not out.exists()


@pytest.mark.parametrize("argv", [
    ["run"], ["sweep", "table9", "--store", "{tmp}/s.sqlite"],
    ["reproduce", "--out", "{tmp}/r", "--only", "table9", "--seeds", "1"],
])
@pytest.mark.parametrize("calibration,message", [
    ("{tmp}/missing.toml", "no such file"),
    ("nosuchname", "neither a calibration file"),
    ("{tmp}/bad.toml", "params has no constant nosuch"),
])
def test_a_bad_calibration_is_one_line_and_exit_2(tmp_path, capsys, argv, calibration,
                                                  message):
    _file(tmp_path, "bad.toml", "[params]\nnosuch = 1\n")
    args = [a.replace("{tmp}", str(tmp_path)) for a in argv]
    assert main(args + ["--calibration", calibration.replace("{tmp}", str(tmp_path))]) == 2
    err = capsys.readouterr().err
    assert "--calibration" in err and message in err and err.count("\n") == 1
    assert not (tmp_path / "s.sqlite").exists() and not (tmp_path / "r").exists()


@pytest.mark.parametrize("name,spec", [("demo-3seeds", "demo"), ("training-3seeds", "training"),
                                       ("training-wide-3seeds", "training-wide"),
                                       ("training-wide-f3-3seeds", "training-wide-f3")])
def test_the_shipped_calibration_is_its_fit_over_todays_defaults(name, spec):
    """A shipped calibration's [params] are its shipped spec's fixed params and its fitted
    cells over today's params.pl: a Table 7 cell is shipped as the whole
    default_sub_rating, so a change of another cell in params.pl makes this calibration
    stale (refit it), and this test says so."""
    import tomllib

    from eos_bridge.calibration import named_calibrations, open_overrides
    from eos_bridge.episode.calibrations import NAMED_DIR

    assert name in named_calibrations()
    data = tomllib.loads((NAMED_DIR / f"{name}.toml").read_text())
    fixed = load_calibration_spec(spec).params or {}
    expected = {**fixed, **open_overrides(data["fitted"], {**param_defaults(), **fixed})}
    assert load_calibration(name) == expected
    ep = run_episode(calibration=name, max_cycles=5)
    assert ep.config["default_sub_rating"] == expected.get("default_sub_rating",
                                                            param_defaults()["default_sub_rating"])


def test_eos_reproduce_runs_under_a_calibration(tmp_path):
    cal = _file(tmp_path, "mine.toml", CAL)
    out = tmp_path / "r"
    assert main(["reproduce", "--out", str(out), "--only", "table9", "--seeds", "1",
                 "--ablations", "none", "--physics", "none", "--quiet",
                 "--calibration", str(cal)]) == 0
    records = json.loads((out / "results.json").read_text())
    assert len(records) == 6
    assert all(r["params"]["params"] == {"ep1_noise": 0.0, "wrist_step": 1.2} for r in records)
    opening = (out / "report.md").read_text()
    assert f"Every run is under the calibration `{cal}`" in opening
    assert "calibrated on the baseline's total only" not in opening


@pytest.mark.parametrize("name", shipped_specs())
def test_every_shipped_spec_loads_and_eos_calibrate_names_it(name, capsys):
    spec = load_calibration_spec(name)
    assert spec.name == name and len(spec.seeds) >= 3
    assert set(spec.experiments) <= {"table8", "table9", "table12"}
    with pytest.raises(SystemExit):
        main(["calibrate", "--help"])
    assert name in capsys.readouterr().out
