"""The ``eos`` command, run as a user runs it (a subprocess)."""

import json
import subprocess
import sys

import pytest


def eos(*args, stdin=None):
    return subprocess.run(
        [sys.executable, "-m", "eos_bridge.cli", *args],
        input=stdin,
        capture_output=True,
        text=True,
        timeout=60,
    )


def test_info_json_lists_the_foreign_predicates():
    done = eos("info", "--json")
    assert done.returncode == 0, done.stderr
    report = json.loads(done.stdout)
    assert "fingertip/4" in report["foreign_predicates"]
    assert report["ib_labels"] == []
    # the version as SWI-Prolog writes it (9.0.4), not its flag's integer (90004)
    major, minor, patch = (int(part) for part in report["swi_prolog"].split("."))
    assert major >= 9 and 0 <= minor < 100 and 0 <= patch < 100


@pytest.mark.parametrize("args", [("bogus",), ("info", "--nope"), ()])
def test_bad_usage_is_one_line_and_status_2(args):
    done = eos(*args)
    assert done.returncode == 2
    assert "Traceback" not in done.stderr
    assert len(done.stderr.strip().splitlines()) <= 2  # usage line + error line at most


def test_prolog_top_level_has_the_system_loaded():
    done = eos(
        "prolog",
        stdin="bb_put(stage, info), bb_get(stage, S), foreign:fingertip(3, [0,0,0], [0,90,0], [_, _, _, [X, _, Z]]).\nhalt.\n",
    )
    assert done.returncode == 0, done.stderr
    assert "S = info" in done.stdout
    assert "X = 20.0" in done.stdout and "Z = 60.0" in done.stdout


def test_an_error_is_one_line_cut_at_its_bound_with_its_commands_prefix(capsys):
    from eos_bridge.cli._common import MAX_ERROR, error_line

    assert error_line("bad\nvalue  here", status=1) == 1
    assert capsys.readouterr().err == "eos: error: bad value here\n"
    assert error_line("x" * (MAX_ERROR + 50), command="eos haptic") == 2
    err = capsys.readouterr().err
    assert err == f"eos haptic: error: {'x' * MAX_ERROR}...\n"
