"""``eos haptic``: help, JSON output, figures and bad input (one line, exit 2)."""

import json
import subprocess
import sys

import pytest

from eos_bridge import cli


def _run(*args, timeout=300):
    return subprocess.run([sys.executable, "-m", "eos_bridge.cli", "haptic", *args],
                          capture_output=True, text=True, timeout=timeout)


def test_help_names_every_command():
    done = _run("--help")
    assert done.returncode == 0
    for command in ("objects", "trial", "model", "reproduce", "figure20", "compensate",
                    "recognise", "eos",
                    "bench"):
        assert command in done.stdout


@pytest.mark.parametrize("args,names", [
    (["trial", "--object", "squar"], "--object unknown object 'squar'"),
    (["trial", "--contacts", "4"], "--contacts must be an integer from 2 to 3, got 4"),
    (["trial", "--seed", "-1"], "--seed must be an integer from 0"),
    (["trial", "--theta", "0,90,180"], "--theta must be 2 angles in degrees"),
    (["trial", "--theta", "0,nan"], "--theta must be 2 angles in degrees"),
    (["trial", "--object", "circle-0.5"], "--object unknown object 'circle-0.5'"),
    (["model", "--object", "square", "--trials", "0"], "--trials must be an integer from 1"),
    (["model", "--object", "square", "--trials", "x"], "--trials must be an integer from 1"),
    (["figure20", "--mu-task", "inf"], "--mu-task must be a number from 0 to 10"),
    ([], "a command is needed"),
])
def test_bad_input_is_one_line_and_exit_2(capsys, args, names):
    assert cli.main(["haptic", *args]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and names in err, err


def test_a_store_that_is_not_sqlite_is_refused_and_left_alone(tmp_path, capsys):
    other = tmp_path / "notes.txt"
    other.write_text("mine\n")
    assert cli.main(["haptic", "model", "--object", "square", "--store", str(other)]) == 2
    assert "is not an SQLite store" in capsys.readouterr().err
    assert other.read_text() == "mine\n"
    assert cli.main(["haptic", "model", "--object", "square", "--store", str(tmp_path)]) == 2
    assert "--store must name a file" in capsys.readouterr().err
    assert cli.main(["haptic", "model", "--object", "square", "--plot", str(other)]) == 2
    assert "--plot must name a directory" in capsys.readouterr().err


def test_trial_json_and_figure(tmp_path, capsys):
    assert cli.main(["haptic", "trial", "--object", "trapezoid", "--theta", "0,180", "--json",
                     "--plot", str(tmp_path / "fig")]) == 0
    record = json.loads(capsys.readouterr().out)
    assert record["object"] == "trapezoid" and record["contacts"] == 2
    assert record["outcome"] in ("converged", "limit")
    assert record["states"][0][3] is None                        # no rate at the first probe
    # the slanted sides of the trapezoid (15 over 45): mu0 = 1/3 when they stay there
    assert record["mu0_true"] == pytest.approx(1 / 3, abs=0.02)
    with open(record["figure"], "rb") as handle:
        assert handle.read(8) == b"\x89PNG\r\n\x1a\n"


def test_model_with_a_store_reads_its_trials_back(tmp_path, capsys):
    store = tmp_path / "h.sqlite"
    args = ["haptic", "model", "--object", "triangle", "--contacts", "3", "--trials", "6",
            "--store", str(store), "--json"]
    assert cli.main(args) == 0
    first = json.loads(capsys.readouterr().out)
    assert cli.main(args) == 0
    again = json.loads(capsys.readouterr().out)
    assert first == again and first["trials"] == 6 and first["visited_states"] > 0
    import sqlite3

    with sqlite3.connect(store) as db:
        assert db.execute("SELECT COUNT(*) FROM haptic_trials").fetchone()[0] == 6


def test_reproduce_writes_the_tables_beside_the_seed(tmp_path, capsys):
    out = tmp_path / "haptic"
    assert cli.main(["haptic", "reproduce", "--trials", "5", "--out", str(out), "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    tables = (out / "tables.md").read_text()
    # the seed's numbers stand beside ours (Tables 5-7)
    assert "| Triangular prism | 2 | 20 / 5 | 207 / " in tables
    assert "246 (47%) / " in tables and "884 (100%) / " in tables
    for k in ("2", "3"):
        for obj in ("triangle", "square", "circle"):
            matches, pct = result["similarity"][k][f"{obj}/{obj}"]
            assert pct == 100.0 and matches > 0
            row = [r for r in result["table5"] if r["object"] == obj and r["contacts"] == int(k)][0]
            assert matches == row["visited"] and row["trials"] == 5
    claims = {c["claim"]: c["holds"] for c in result["claims"]}
    assert claims["the diagonal is 100%"] is True
    assert len(claims) == 7 and all(isinstance(v, bool) for v in claims.values())
    assert tables.count("| yes |") + tables.count("| no |") == 7
    # Figure 11 without noise: the polygons never rise
    for row in result["figure11"]:
        if row["object"] in ("triangle", "irregular-triangle"):
            assert row["noiseless_rising"] == 0
    assert len(result["figures"]) == 4
    assert (out / "haptic.sqlite").is_file()


def test_figure20_and_bench_as_json(capsys):
    assert cli.main(["haptic", "figure20", "--trials", "3", "--runs", "2", "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["mu_task"] == 0.1 and len(result["runs"]) == 2
    for run in result["runs"]:
        assert run["outcome"] in ("converged", "limit")
        assert run["meets_task"] == (run["mu0"] is not None and run["mu0"] <= 0.1)
        if run["outcome"] == "converged":
            assert run["meets_task"]                 # the supervisor stops only on a good grasp
        assert run["steps"][-1].startswith(f"t = {run['probes'] - 1}: ")
    assert cli.main(["haptic", "bench", "--trials", "2", "--json"]) == 0
    bench = json.loads(capsys.readouterr().out)
    assert set(bench["trials_per_second"]) == {"square/2", "square/3", "circle/3"}
    assert all(v > 0 for v in bench["trials_per_second"].values())


def test_reproduce_refuses_an_out_that_is_a_file(tmp_path, capsys):
    target = tmp_path / "file"
    target.write_text("x")
    assert cli.main(["haptic", "reproduce", "--out", str(target)]) == 2
    assert "--out must name a directory" in capsys.readouterr().err and target.read_text() == "x"


def test_recognise_names_the_candidates_after_each_probe(capsys):
    assert cli.main(["haptic", "recognise", "--object", "circle", "--seed", "500", "--trials", "12",
                     "--candidates", "circle,triangle", "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    steps = result["steps"]
    assert steps[0] == {"t": 0, "candidates": ["circle", "triangle"]}
    assert steps[-1]["candidates"] == ["circle"]
    assert [s["t"] for s in steps] == sorted(s["t"] for s in steps)
    assert cli.main(["haptic", "recognise", "--candidates", "square,squar"]) == 2
    assert "--candidates: unknown object 'squar'" in capsys.readouterr().err


def test_compensate_sets_random_compensation_beside_the_fixed_policy(capsys):
    assert cli.main(["haptic", "compensate", "--object", "triangle", "--contacts", "3",
                     "--runs", "4", "--trials", "10", "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    fixed, comp = result["fixed_policy"], result["compensated"]
    assert fixed["mean_random_actions"] == 0 and fixed["limit"] == 0
    # a compensated trial ends before the limit only on a grasp that meets the task
    assert comp["meets_task"] >= result["runs"] - comp["limit"]
    assert cli.main(["haptic", "compensate", "--runs", "0"]) == 2
