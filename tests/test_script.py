"""``eos prolog FILE.pl``: scripts exit as ``swipl`` would; halt never takes Python down.

Every test runs the real command in a subprocess (design.md section 11), since what is
tested is the process's exit status and what reaches its pipes.
"""

import shutil
import subprocess
import sys
import textwrap

import pytest


def eos(*args, stdin=None, cwd=None):
    return subprocess.run([sys.executable, "-m", "eos_bridge.cli", *args], input=stdin,
                          capture_output=True, text=True, timeout=90, cwd=cwd)


@pytest.fixture(scope="module")
def script(tmp_path_factory):
    path = tmp_path_factory.mktemp("scripts") / "s.pl"
    path.write_text(textwrap.dedent("""\
        main :- current_prolog_flag(argv, Argv), format("argv ~w~n", [Argv]).
        sure :- bb_put(stage, info), bb_get(stage, S), format("stage ~w~n", [S]).
        no :- writeln(trying), fail.
        oops :- X is foo + 1, writeln(X).
        three :- writeln(before), halt(3), writeln(never).
        zero :- writeln(before), halt.
        hidden :- G = halt(4), writeln(before), call(G), writeln(never).
        caught :- catch(halt(5), _, true), writeln(never).
        aborting :- writeln(before), abort.
        core :- foreign:fingertip(3, [0, 0, 0], [0, 90, 0], [_, _, _, [X, _, Z]]),
                format("tip ~1f ~1f~n", [X, Z]).
        """))
    return path


def test_success_exits_0_with_argv_and_the_foreign_predicates(script):
    done = eos("prolog", str(script), "--", "alpha", "--beta", "3")
    assert done.returncode == 0, done.stderr
    assert done.stdout == "argv [alpha,--beta,3]\n"
    done = eos("prolog", str(script), "-g", "sure", "-g", "core")
    assert done.returncode == 0, done.stderr
    # Equations (I-1)-(I-7): finger 3 with theta2 = 90 points its last two links up.
    assert done.stdout.splitlines() == ["stage info", "tip 20.0 60.0"]


def test_failure_exits_1_with_swipls_message(script):
    done = eos("prolog", str(script), "-g", "no")
    assert done.returncode == 1
    assert done.stdout == "trying\n"
    assert "-g no: false" in done.stderr


def test_an_uncaught_exception_exits_2_with_swipls_message(script):
    done = eos("prolog", str(script), "-g", "oops")
    assert done.returncode == 2
    assert "-g oops" in done.stderr and "Arithmetic" in done.stderr and "foo/0" in done.stderr
    assert "Traceback" not in done.stderr
    done = eos("prolog", str(script), "-g", "foo(")
    assert done.returncode == 2 and "Syntax error" in done.stderr


@pytest.mark.parametrize("goal, status", [("three", 3), ("zero", 0), ("hidden", 4),
                                          ("caught", 5)])
def test_halt_ends_the_run_with_its_status_and_flushed_output(script, goal, status):
    done = eos("prolog", str(script), "-g", goal)   # stdout is a pipe: fully buffered
    assert done.returncode == status, done.stderr
    assert done.stdout == "before\n" * (goal != "caught")
    assert "never" not in done.stdout
    assert "Traceback" not in done.stderr and "aborted" not in done.stderr.lower()


def test_abort_exits_1_as_swipl(script):
    done = eos("prolog", str(script), "-g", "aborting")
    assert (done.returncode, done.stdout) == (1, "before\n")
    assert "Execution Aborted" in done.stderr and "Traceback" not in done.stderr


def test_halt_in_a_directive_and_initialization_main(tmp_path):
    loading = tmp_path / "d.pl"
    loading.write_text(":- writeln(loading).\n:- halt(6).\n:- writeln(after).\n")
    done = eos("prolog", str(loading))
    assert (done.returncode, done.stdout) == (6, "loading\n")
    main = tmp_path / "m.pl"
    main.write_text(":- initialization(run, main).\n"
                    "run :- current_prolog_flag(argv, A), print(A), nl, halt(7).\n")
    done = eos("prolog", str(main), "--", "q")
    assert (done.returncode, done.stdout) == (7, "[q]\n")


def test_a_missing_file_is_bad_input():
    done = eos("prolog", "no/such/file.pl")
    assert done.returncode == 2
    assert done.stderr.strip() == "eos: error: file must be a Prolog file, got no/such/file.pl " \
                                  "(no such file)"


def test_the_interactive_top_level_still_halts_as_swipl():
    done = eos("prolog", stdin="X is 6 * 7, writeln(X).\nhalt(4).\n")
    assert done.returncode == 4
    assert "42" in done.stdout


def test_halt_under_the_python_api_is_cancelled_not_fatal():
    code = ("from eos_bridge.bridge import engine\n"
            "eng = engine()\n"
            "print(eng.call('user', 'halt', 3))\n"
            "print(eng.call('user', 'succ_or_zero', 1) if False else 'alive')\n")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=60)
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines() == ["None", "alive"]
    assert "halt(3) called inside the embedded engine was cancelled" in done.stderr


def test_a_scripts_halt_called_later_under_the_api_is_cancelled(tmp_path):
    path = tmp_path / "later.pl"
    path.write_text("later :- halt(9).\n")
    code = ("from eos_bridge.episode.script import run_script\n"
            "from eos_bridge.bridge import engine\n"
            f"print(run_script({str(path)!r}, ['true']))\n"
            "print(engine().call('user', 'later'))\n"
            "print('alive')\n")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=60)
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines() == ["0", "None", "alive"]
    assert "halt(9) called inside the embedded engine was cancelled" in done.stderr


@pytest.mark.parametrize("name", ["load.pl", "script.pl"])
def test_loading_into_a_plain_swipl_changes_nothing(name):
    """Outside the engine, halt stays SWI-Prolog's own and a reload adds no clause."""
    from eos_bridge.bridge import prolog_dir

    swipl = shutil.which("swipl")
    if swipl is None:
        pytest.skip("no swipl on PATH")
    path = str(prolog_dir() / name)
    count = ("aggregate_all(count, user:file_search_path(eos, _), N), "
             "format('eos paths ~w~n', [N])")
    done = subprocess.run([swipl, "-q", "-g", f"consult('{path}'), consult('{path}')",
                           "-g", count, "-g", "halt(3)"],
                          capture_output=True, text=True, timeout=90)
    assert done.returncode == 3, done.stderr
    assert "cancelled" not in done.stderr
    assert f"eos paths {1 if name == 'load.pl' else 0}" in done.stdout
