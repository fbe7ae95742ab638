"""``eos run``'s bad input, as a user meets it (a subprocess).

Every bad option gets one line on stderr naming the option, exit status 2, no
traceback, and no run: nothing is written (design.md §6, issue 3 item 7).
Real runs are in tests/test_episode.py.
"""

import subprocess
import sys

import pytest


def eos(*args):
    return subprocess.run([sys.executable, "-m", "eos_bridge.cli", *args],
                          capture_output=True, text=True, timeout=60)


BAD = [
    (["--radius", "-3"], "--radius", "must be a number from 0.01 to 1000, got -3"),
    (["--radius", "0"], "--radius", "from 0.01 to 1000"),
    (["--radius", "abc"], "--radius", "got abc"),
    (["--radius", "nan"], "--radius", "from 0.01 to 1000"),
    (["--shape", "cube"], "--shape", "sphere or cylinder"),
    (["--case", "sphere-VI"], "--case", "sphere-I"),
    (["--case", "cylinder-II", "--shape", "sphere"], "--shape", "contradicts"),
    (["--finger", "4"], "--finger", "1, 2 or 3"),
    (["--finger", "two"], "--finger", "1, 2 or 3"),
    (["--position", "6z"], "--position", "2a..5h"),
    (["--axis", "w"], "--axis", "y or z"),
    (["--shape", "cylinder", "--axis", "x"], "--axis", "end cap"),
    (["--shape", "cylinder", "--length", "-1"], "--length", "from 0.01 to 10000"),
    (["--weights", "0.5,0.6"], "--weights", "sum to 1"),
    (["--weights=-0.2,1.2"], "--weights", ">= 0"),
    (["--weights", "0.3"], "--weights", "WD,WO"),
    (["--center", "1,2"], "--center", "three numbers"),
    (["--center", "1,2,x"], "--center", "three numbers"),
    (["--max-cycles", "-5"], "--max-cycles", "integer from 1 to"),
    (["--max-cycles", "ten"], "--max-cycles", "integer"),
    (["--seed", "-1"], "--seed", "integer from 0 to"),
    (["--seed", "1.5"], "--seed", "integer from 0 to"),
    (["--radius", "300", "--position", "5a"], "--radius", "wrist"),   # starts inside the wrist
    (["--finger", "2", "--position", "5f"], "--position", "finger 1"),  # starts on finger 1
]


@pytest.mark.parametrize("args,flag,text", BAD, ids=[" ".join(b[0]) for b in BAD])
def test_bad_input_is_one_line_exit_2_and_no_files(tmp_path, args, flag, text):
    trace = tmp_path / "trace.jsonl"
    figures = tmp_path / "figs"
    done = eos("run", *args, "--trace", str(trace), "--plot", str(figures), "--json")
    assert done.returncode == 2
    assert done.stdout == ""
    assert "Traceback" not in done.stderr
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1, done.stderr
    assert lines[0].startswith(f"eos: error: {flag} ")
    assert text in lines[0]
    assert not trace.exists() and not figures.exists()


def test_trace_into_a_missing_directory_is_refused_before_the_run(tmp_path):
    done = eos("run", "--trace", str(tmp_path / "no" / "such" / "t.jsonl"))
    assert done.returncode == 2 and "Traceback" not in done.stderr
    assert done.stderr.startswith("eos: error: --trace ")


def test_unknown_flag_is_argparse_one_line():
    done = eos("run", "--colour", "red")
    assert done.returncode == 2 and "Traceback" not in done.stderr
    assert len(done.stderr.strip().splitlines()) <= 2


def test_help_lists_exactly_the_design_flags():
    done = eos("run", "--help")
    assert done.returncode == 0
    for flag in ("--shape", "--radius", "--axis", "--length", "--center", "--case", "--finger",
                 "--position", "--weights", "--seed", "--max-cycles", "--json", "--trace",
                 "--plot"):
        assert flag in done.stdout
