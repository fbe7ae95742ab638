"""``eos sensitivity SPEC.toml``: Morris screening (SALib) of the open constants.

The spec is checked before anything runs (one line, exit 2); a point's constants are
merged into their params.pl constants (a cell of Table 7's defaults into the whole
dict); one small screening runs for real on the sweep's workers and store, and a rerun
resumes from the store.
"""

import json

import pytest

from eos_bridge.calibration import (OPEN_CONSTANTS, load_sensitivity_spec, open_overrides,
                                    run_sensitivity)
from eos_bridge.cli import main
from eos_bridge.episode.overrides import param_defaults


def _spec(tmp_path, text):
    path = tmp_path / "s.toml"
    path.write_text(text)
    return path


def test_every_open_constant_is_assumed_in_params_pl(eng):
    from eos_bridge.bridge import Var

    defaults = param_defaults()
    for name, (lo, hi, why) in OPEN_CONSTANTS.items():
        base, _, key = name.partition(".")
        _, source = eng.once("params", "param_source", base, Var())
        assert str(source).startswith("assumed"), name
        assert lo < hi and why
        value = defaults[base][key] if key else defaults[base]
        assert lo <= value <= hi, (name, value)        # today's value lies in the range
    assert "default_sub_rating.finger1" not in OPEN_CONSTANTS   # printed: 0.60, line 1642


def test_a_cell_is_merged_into_its_constant():
    defaults = param_defaults()
    got = open_overrides({"default_sub_rating.wrist": 0.55, "wrist_step": 1.2}, defaults)
    assert got["wrist_step"] == 1.2
    assert got["default_sub_rating"] == dict(defaults["default_sub_rating"], wrist=0.55)
    assert defaults["default_sub_rating"]["wrist"] == 0.7        # the defaults untouched


@pytest.mark.parametrize("text,message", [
    ('constants = ["wrist_step"]\nfoo = 1\n', "unknown key 'foo'"),
    ('constants = ["agents"]\n', "'agents' is not an open constant"),
    ('constants = ["default_sub_rating.finger1"]\n', "is not an open constant"),
    ('constants = ["wrist_step"]\n[ranges]\nwrist_step = [0.1, 1.0]\n',
     "leaves the range the text allows, [0.4, 1.6]"),
    ('constants = ["wrist_step"]\n[ranges]\nwrist_step = [1.0, 0.5]\n', "LOW < HIGH"),
    ('constants = ["wrist_step"]\nlevels = 3\n', "levels must be even"),
    ('constants = ["wrist_step"]\nexperiments = ["jaw"]\n', "experiments must be"),
    ('constants = ["wrist_step"]\n[params]\nwrist_step = 1.0\n', "fixes wrist_step"),
    ('constants = ["wrist_step"]\n[params]\nnosuch = 1\n', "params has no constant nosuch"),
    ('constants = ["wrist_step"\n', "not TOML"),
])
def test_a_bad_spec_is_one_line_and_exit_2(tmp_path, capsys, text, message):
    out = tmp_path / "out"
    assert main(["sensitivity", str(_spec(tmp_path, text)), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1 and "Traceback" not in err
    assert not out.exists()


def test_out_that_is_a_file_is_refused(tmp_path, capsys):
    spec = _spec(tmp_path, 'constants = ["wrist_step"]\n')
    target = tmp_path / "taken"
    target.write_text("not ours")
    assert main(["sensitivity", str(spec), "--out", str(target)]) == 2
    assert "is a file" in capsys.readouterr().err
    assert target.read_text() == "not ours"


def test_all_names_every_open_constant(tmp_path):
    spec = load_sensitivity_spec(_spec(tmp_path, 'constants = "all"\ntrajectories = 3\n'))
    assert spec.constants == list(OPEN_CONSTANTS)
    assert spec.points == 3 * (len(OPEN_CONSTANTS) + 1)
    assert spec.experiments == ["table8", "complex", "table9", "positions", "table12"]


def test_a_small_screening_runs_and_resumes(tmp_path):
    spec = load_sensitivity_spec(_spec(tmp_path, """
name = "tiny"
experiments = ["table9"]
seeds = [0]
trajectories = 2
levels = 2
constants = ["wrist_step"]
"""))
    out = tmp_path / "out"
    result = run_sensitivity(spec, out, jobs=2)
    assert len(result["samples"]) == 4                  # 2 trajectories x (1 + 1)
    # six Table 9 episodes a point; a point drawn twice runs once
    assert result["runs"] == 6 * len({tuple(row) for row in result["samples"]})
    assert {v for row in result["samples"] for v in row} == {0.4, 1.6}   # the 2-level grid
    # the baseline's info stage depends on the wrist's step: an effect was measured
    assert result["indices"]["F0 info"]["mu_star"][0] > 0
    assert "F1" in result["no_data"]                    # table8 not in the spec
    text = (out / "sensitivity.md").read_text()
    assert "| `wrist_step` | 0.4-1.6 |" in text and "F0 info (T)" in text
    assert (out / "sensitivity.png").read_bytes()[:4] == b"\x89PNG"
    assert json.loads((out / "sensitivity.json").read_text())["scores"] == result["scores"]
    again = run_sensitivity(spec, out, jobs=2)
    assert again["ran"] == 0 and again["indices"] == result["indices"]


@pytest.mark.parametrize("command", ["sensitivity", "calibrate"])
@pytest.mark.parametrize("flags, message", [
    (["--scheduler", "bogus://x"], "--scheduler: unknown protocol 'bogus'"),
    (["--scheduler", "tcp://127.0.0.1:99999"], "--scheduler must be local:N or tcp://HOST:PORT"),
    (["--scheduler", "local:0"], "--scheduler local:N needs N >= 1"),
    (["--jobs", "2", "--scheduler", "local:1"], "--jobs and --scheduler exclude each other"),
])
def test_the_worker_flags_are_checked_as_eos_sweep_checks_them(tmp_path, capsys, command,
                                                                flags, message):
    """eos sensitivity and eos calibrate check --jobs and --scheduler before anything
    runs, with eos sweep's address check: one line, exit 2, nothing written."""
    out = tmp_path / "out"
    assert main([command, "demo", "--out", str(out), *flags]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"eos: error: {message}") and err.count("\n") == 1
    assert not out.exists()
