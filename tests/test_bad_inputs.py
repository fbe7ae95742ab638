"""Issue 9: the bad inputs that got through, through the real ``eos`` command.

The table runs every bad input through :func:`eos_bridge.cli.main` in this process
(what the console script calls; a sample goes through real subprocesses too, to
show the two agree).  Each must give exit status 2, exactly one line on standard
error that names the option, no traceback, and no file written; and none may start
an episode: ``run_episode``, ``run_jaw`` and ``reproduce`` are replaced by a trap,
so a bad input that slipped past the checks fails loudly (and costs no time).

Then one test per numbered defect of the issue that the table does not cover
(the API's errors, the 64-bit conversion, the help text, the package data).
Ctrl-C is tests/test_signals.py; the atomic writes tests/test_paths.py.
"""

from __future__ import annotations

import os
import subprocess
import sys
import tomllib
from pathlib import Path

import numpy as np
import pytest

from eos_bridge import cli
from eos_bridge.checks.limits import MAX_CYCLES_MAX, SEED_MAX, ArgumentError

ROOT = Path(__file__).resolve().parents[1]
LONG = "x" * 100_000  # a 100 kB value: echoed cut, never whole

# (arguments, the option the one line must name); FILE is a regular file and DIR a
# directory made in the test's folder, which is also the working directory.
TABLE = [
    # --- defect 2: integers that wrapped or overflowed on their way into Prolog
    (["run", "--max-cycles", "18446744073709551616"], "--max-cycles"),
    (["run", "--max-cycles", "9223372036854775807"], "--max-cycles"),
    (["run", "--max-cycles", str(MAX_CYCLES_MAX + 1)], "--max-cycles"),
    (["run", "--max-cycles", "0"], "--max-cycles"),
    (["run", "--max-cycles", "-5"], "--max-cycles"),
    (["run", "--max-cycles", "ten"], "--max-cycles"),
    (["run", "--max-cycles", "9" * 5000], "--max-cycles"),
    (["run", "--seed", "18446744073709551619"], "--seed"),   # 2**64 + 3 ran as seed 3
    (["run", "--seed", "18446744073709551615"], "--seed"),   # just below 2**64
    (["run", "--seed", "100000000000000"], "--seed"),        # overflows Seed*100003
    (["run", "--seed", str(SEED_MAX + 1)], "--seed"),
    (["run", "--seed", "-1"], "--seed"),
    (["run", "--seed", "1.5"], "--seed"),
    (["run", "--seed", ""], "--seed"),
    (["run", "--finger", "4"], "--finger"),
    (["run", "--finger", "0"], "--finger"),
    (["run", "--finger", "two"], "--finger"),
    (["run", "--finger", "18446744073709551617"], "--finger"),
    # --- defect 3: output paths that can't be written, refused before the work
    (["run", "--trace", "/sys/eos-trace.jsonl"], "--trace"),
    (["run", "--trace", "/dev/full"], "--trace"),
    (["run", "--trace", "FILE/trace.jsonl"], "--trace"),      # a file where a folder goes
    (["run", "--trace", "DIR"], "--trace"),
    (["run", "--trace", "no/such/trace.jsonl"], "--trace"),
    (["run", "--trace", ""], "--trace"),
    (["run", "--plot", "/sys/eos-figures"], "--plot"),
    (["run", "--plot", "/dev/full"], "--plot"),
    (["run", "--plot", "/dev/full/figures"], "--plot"),
    (["run", "--plot", "FILE"], "--plot"),
    (["run", "--plot", "FILE/figures"], "--plot"),
    (["run", "--plot", "no/such/figures"], "--plot"),
    (["run", "--trace", "out.x", "--plot", "out.x"], "--plot"),   # one path for both
    (["jaw", "--face", "square1", "--plot", "/sys/eos-figures"], "--plot"),
    (["jaw", "--face", "square1", "--plot", "/dev/full"], "--plot"),
    (["jaw", "--face", "square1", "--plot", "FILE/sub"], "--plot"),
    (["jaw", "--face", "square1", "--plot", ""], "--plot"),
    (["reproduce", "--out", "/sys/eos-reproduce"], "--out"),
    (["reproduce", "--out", "/dev/full"], "--out"),
    (["reproduce", "--out", "FILE"], "--out"),
    (["reproduce", "--out", "FILE/a/b"], "--out"),
    (["reproduce", "--out", ""], "--out"),
    # --- defect 7: extreme numbers, bounded to what the hand can meet
    (["run", "--radius", "1e308"], "--radius"),
    (["run", "--radius", "1e-300"], "--radius"),
    (["run", "--radius", "1000.5"], "--radius"),
    (["run", "--radius", "inf"], "--radius"),
    (["run", "--radius", "nan"], "--radius"),
    (["run", "--radius", "0"], "--radius"),
    (["run", "--radius", "abc"], "--radius"),
    (["run", "--shape", "cylinder", "--length", "1e-300"], "--length"),
    (["run", "--shape", "cylinder", "--length", "1e6"], "--length"),
    (["run", "--shape", "cylinder", "--length", "-1"], "--length"),
    (["run", "--center", "0,0,1e300"], "--center"),
    (["run", "--center", "1e308,0,0"], "--center"),           # blamed --radius
    (["run", "--center", "nan,0,0"], "--center"),
    (["run", "--center", "1,2"], "--center"),
    (["run", "--center", "1,2,3,4"], "--center"),
    (["run", "--center", "1,2,x"], "--center"),
    (["run", "--radius", "300", "--position", "5a"], "--radius"),  # inside the wrist
    # --- defect 8: the smaller things
    (["run", "--radius", "-inf"], "--radius"),                # was "expected one argument"
    (["run", "--radius", "-3"], "--radius"),
    (["run", "--weights", "-0.3,1.3"], "--weights"),          # likewise
    (["run", "--center", "-20000,0,0"], "--center"),
    (["run", "--weights", "0.5,0.6"], "--weights"),
    (["run", "--weights", "0.3"], "--weights"),
    (["run", "--weights", "a,b"], "--weights"),
    (["run", "--weights", "1e308,1e308"], "--weights"),
    (["run", "--plot", ""], "--plot"),                        # was silently ignored
    (["run", "--axis", "y"], "--axis"),                       # a sphere's: ignored
    (["run", "--length", "50"], "--length"),                  # likewise
    (["run", "--case", "sphere-II", "--axis", "z"], "--axis"),
    (["run", "--shape", "cylinder", "--axis", "x"], "--axis"),
    (["run", "--axis", "w"], "--axis"),
    (["run", "--position", LONG], "--position"),              # echoed whole
    (["run", "--shape", LONG], "--shape"),
    (["run", "--radius", LONG], "--radius"),
    (["run", "--case", LONG], "--case"),
    (["run", "--position", "1\n2"], "--position"),            # stays one line
    (["jaw", "--face", LONG], "--face"),
    (["jaw", "--face", "hexagon"], "--face"),
    (["run", "--shape", "cube"], "--shape"),
    (["run", "--case", "sphere-VI"], "--case"),
    (["run", "--case", "cylinder-II", "--shape", "sphere"], "--shape"),
    (["run", "--position", "6z"], "--position"),
    (["run", "--finger", "2", "--position", "5f"], "--position"),
    (["run", "--param", "ep1_noise"], "--param"),
    (["run", "--param", "no_such_constant=1"], "--param"),
    (["run", "--param", "ep1_noise=1e999"], "--param"),
    (["run", "--param", "ep1_noise=" + "9" * 400], "--param"),
    (["reproduce", "--only", "nonsense"], "--only"),
    (["reproduce", "--jobs", "0"], "--jobs"),
    (["reproduce", "--jobs", "-3"], "--jobs"),
]


@pytest.fixture
def workdir(tmp_path, monkeypatch):
    """A working directory with FILE (a regular file) and DIR (a folder) in it."""
    (tmp_path / "FILE").write_text("a file, not a folder\n")
    (tmp_path / "DIR").mkdir()
    monkeypatch.chdir(tmp_path)
    return tmp_path


def _snapshot(folder: Path) -> dict:
    return {str(p.relative_to(folder)): p.stat().st_size for p in folder.rglob("*")}


@pytest.fixture
def no_runs(monkeypatch):
    """Make starting any episode fail the test: bad input must fail before that."""
    import eos_bridge.episode.api
    import eos_bridge.jaw.gripper
    import eos_bridge.experiments.reproduce

    def trap(*args, **kwargs):
        raise AssertionError("a bad input started a run")

    monkeypatch.setattr(eos_bridge.episode.api, "run_episode", trap)
    monkeypatch.setattr(eos_bridge.jaw.gripper, "run_jaw", trap)
    monkeypatch.setattr(eos_bridge.experiments.reproduce, "reproduce", trap)


def _main(argv) -> int:
    try:
        return cli.main(list(argv))
    except SystemExit as stop:  # argparse's own errors
        return stop.code


def _check_one_line(status, out, err, flag):
    assert status == 2, err
    assert out == ""
    assert "Traceback" not in err
    lines = err.splitlines()
    assert len(lines) == 1, err
    assert lines[0].startswith(f"eos: error: {flag} "), lines[0][:200]
    assert len(lines[0]) < 500  # a long value is cut, never echoed whole


def test_the_table_is_big_enough():
    assert len(TABLE) >= 60
    assert len({" ".join(args) for args, _ in TABLE}) == len(TABLE)


@pytest.mark.parametrize("argv,flag", TABLE, ids=[" ".join(a)[:60] for a, _ in TABLE])
def test_bad_input_is_one_line_exit_2_and_nothing_written(workdir, no_runs, capsys, argv, flag):
    before = _snapshot(workdir)
    status = _main(argv + (["--trace", "t.jsonl", "--plot", "figs"]
                           if argv[0] == "run" and "--trace" not in argv and "--plot" not in argv
                           else []))
    out, err = capsys.readouterr()
    _check_one_line(status, out, err, flag)
    assert _snapshot(workdir) == before  # no trace, no figures, no probe file left
    assert not Path("/sys/eos-trace.jsonl").exists() and not Path("/sys/eos-figures").exists()


SAMPLE = [(argv, flag) for argv, flag in TABLE if argv[1:] in (
    ["--max-cycles", "18446744073709551616"], ["--trace", "/dev/full"], ["--out", "FILE/a/b"],
    ["--center", "1e308,0,0"], ["--radius", "-inf"], ["--position", LONG])]


def test_the_real_command_agrees_with_main(workdir):
    """A sample of the table through the installed ``eos`` script, all at once."""
    script = Path(sys.executable).with_name("eos")
    procs = [(subprocess.Popen([str(script), *argv], stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True), flag)
             for argv, flag in SAMPLE]
    before = _snapshot(workdir)
    for proc, flag in procs:
        out, err = proc.communicate(timeout=120)
        _check_one_line(proc.returncode, out, err, flag)
    assert _snapshot(workdir) == before


def test_center_out_of_range_blames_center_not_radius(no_runs, capsys):
    assert _main(["run", "--center", "1e308,0,0"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("eos: error: --center ") and "radius" not in err


def test_negative_values_are_values(no_runs, capsys):
    """``--radius -inf``: argparse said "expected one argument"; now the range is checked."""
    assert _main(["run", "--radius", "-inf"]) == 2
    assert "from 0.01 to 1000, got -inf" in capsys.readouterr().err
    assert _main(["run", "--weights", "-0.3,1.3"]) == 2
    assert "got -0.3,1.3" in capsys.readouterr().err
    assert _main(["run", "--radius", "--seed", "3"]) == 2  # a flag is still a flag
    assert "expected one argument" in capsys.readouterr().err


def test_cli_messages_use_cli_words(no_runs, capsys):
    for argv in (["run", "--weights", "-0.3,1.3"], ["run", "--center", "1e308,0,0"]):
        assert _main(argv) == 2
        err = capsys.readouterr().err
        assert "(wd, wo)" not in err and "[" not in err  # not the API's tuple or list


def test_a_long_value_is_cut(no_runs, capsys):
    assert _main(["run", "--position", LONG]) == 2
    err = capsys.readouterr().err
    assert "(100000 characters)" in err and len(err) < 300


def test_help_states_the_ranges_and_offers_only_working_axes(capsys):
    with pytest.raises(SystemExit):
        cli.main(["run", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    for needle in ("0.01 to 1000", "0.01 to 10000", "-10000 to 10000", f"0 to {SEED_MAX}",
                   f"1 to {MAX_CYCLES_MAX}", "--axis y|z"):
        assert needle in text, needle
    assert "x|y|z" not in text


# --- defect 2: the API and the 64-bit conversion --------------------------------------


@pytest.mark.parametrize("kwargs,argument", [
    ({"seed": 2**64 + 3}, "seed"),
    ({"seed": 10**14}, "seed"),
    ({"seed": SEED_MAX + 1}, "seed"),
    ({"seed": np.uint64(2**63)}, "seed"),
    ({"max_cycles": 2**64}, "max_cycles"),
    ({"max_cycles": MAX_CYCLES_MAX + 1}, "max_cycles"),
    ({"radius": 1e-300}, "radius"),
    ({"radius": 1e308}, "radius"),
    ({"radius": 10**400}, "radius"),
    ({"shape": "cylinder", "length": 1e-300}, "length"),
    ({"center": (1e308, 0, 0)}, "center"),
    ({"center": (0, 0, 10**400)}, "center"),
    ({"weights": {0.3: "wd", 0.7: "wo"}}, "weights"),   # a dict has no order
    ({"weights": {"wd": 0.3, "wo": 0.7}}, "weights"),
    ({"weights": {0.3, 0.7}}, "weights"),
    ({"weights": (10**400, 0)}, "weights"),
])
def test_api_raises_value_error_naming_the_argument(kwargs, argument):
    from eos_bridge import run_episode
    from eos_bridge.bridge import PrologError

    with pytest.raises(ValueError) as info:
        run_episode(**kwargs)
    assert not isinstance(info.value, PrologError)
    assert isinstance(info.value, ArgumentError) and info.value.argument == argument
    assert str(info.value).startswith(f"{argument} ")


def test_jaw_max_cycles_is_bounded():
    from eos_bridge.jaw.gripper import run_jaw

    with pytest.raises(ArgumentError, match="^max_cycles must be an integer from 1 to"):
        run_jaw("square1", max_cycles=2**64)


def test_the_largest_seed_runs_its_ep1(eng):
    """SEED_MAX * 100003 + Index fits the bridge: EP1 (cycle 1) reads with it."""
    from eos_bridge import run_episode

    episode = run_episode(seed=SEED_MAX, max_cycles=3)
    assert episode.seed == SEED_MAX and episode.config["seed"] == SEED_MAX
    assert episode.executions["ep1"] >= 1


@pytest.mark.parametrize("value", [2**63, 2**64 + 3, -(2**63) - 1, 10**30, np.uint64(2**63)])
def test_the_bridge_refuses_integers_outside_int64(eng, value):
    from eos_bridge.bridge import Var

    for term in (value, [1.0, value], [1, [value]]):
        with pytest.raises(OverflowError, match="does not fit in 64 bits"):
            eng.call("user", "=", term, Var())
    assert eng.call("user", "true") == ()   # and the engine goes on


@pytest.mark.parametrize("value", [2**63 - 1, -(2**63), 0, np.int64(-(2**63))])
def test_int64_bounds_cross_exactly(eng, value):
    from eos_bridge.bridge import Var

    (_, back) = eng.once("user", "=", value, Var())
    assert back == int(value) and type(back) is int
    (result, _) = eng.once("user", "is", Var(), value)  # Prolog sees the same number
    assert result == int(value)


def test_overflow_reaches_the_caller_not_a_wrapped_run(eng):
    """Past validation (setup built by hand), the conversion still refuses a wrap."""
    from eos_bridge.episode.api import setup_terms
    from eos_bridge.bridge import Var
    from eos_bridge.episode.scene import initial_scene

    setup = setup_terms(initial_scene(), (0.3, 0.7), 0, 2**64)  # would have run 0 cycles
    eng.reset()
    with pytest.raises(OverflowError):
        eng.once("eos", "episode", setup, Var())


# --- defect 8: eos info and make setup --------------------------------------------------


def test_info_prints_the_version_as_written(capsys):
    assert cli.main(["info"]) == 0
    line = next(l for l in capsys.readouterr().out.splitlines() if l.startswith("swi_prolog:"))
    version = line.split(": ")[1]
    assert version.count(".") == 2 and version.replace(".", "").isdigit(), version


def test_every_prolog_folder_is_declared_package_data():
    """Each folder of Prolog files is a package with its data (else ~190 lines of warnings)."""
    config = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]
    packages, data = set(config["packages"]), config["package-data"]
    folders = {p.parent for p in (ROOT / "prolog").rglob("*.pl*")}
    for folder in folders:
        name = ".".join(("eos_bridge", *folder.relative_to(ROOT).parts))
        assert name in packages, name
        patterns = data.get(name, [])
        assert all(any(f.match(p) for p in patterns) for f in folder.glob("*.pl*")), name
        for pattern in patterns:
            assert "/" not in pattern, f"{name}: {pattern} reaches into a subfolder"


def test_make_setup_prints_no_setuptools_warnings(tmp_path):
    """Build the package as pip would: no warning from the build backend."""
    done = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "-w", str(tmp_path),
                           str(ROOT)], capture_output=True, text=True, timeout=600,
                          env={**os.environ, "PIP_NO_INPUT": "1"})
    assert done.returncode == 0, done.stderr[-2000:]
    assert "Warning" not in done.stdout + done.stderr, (done.stdout + done.stderr)[-3000:]
