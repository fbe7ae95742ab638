"""Issue 9, defect 4: Ctrl-C is one line and exit status 130, with real signals.

``eos run`` used to exit 1 with "Python KeyboardInterrupt in foreign predicate
ep1_reading/6", a ctypes traceback, or a raw pointer in "Domain error:
foreign_return_value expected, found 1404...".  Each test here starts the real
``eos`` script, waits until it is at a given stage (read from the libraries it has
mapped, /proc/PID/maps), sends it a real SIGINT, and checks that it says exactly
``eos: interrupted``, exits 130 and leaves no output file.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from eos_bridge.bridge import Compound, PrologError, Var, _foreign, register, registered

EOS = Path(sys.executable).with_name("eos")
pytestmark = pytest.mark.skipif(not Path("/proc/self/maps").exists(),
                                reason="reads the stage of the process from /proc (Linux)")


def _mapped(pid: int, names) -> bool:
    try:
        maps = Path(f"/proc/{pid}/maps").read_text()
    except OSError:
        return False
    return all(name in maps for name in names.split("+"))


def _interrupt(args, stage: str, after: float = 0.0, cwd=None):
    """Run ``eos ARGS``; SIGINT once the libraries ``stage`` ("a+b") are mapped, + ``after`` s."""
    proc = subprocess.Popen([str(EOS), *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, cwd=cwd)
    deadline = time.monotonic() + 120
    while not _mapped(proc.pid, stage):
        assert proc.poll() is None, f"eos ended before {stage} was loaded: {proc.stderr.read()}"
        assert time.monotonic() < deadline, f"{stage} never loaded"
        time.sleep(0.002)
    time.sleep(after)
    assert proc.poll() is None, "eos ended before the signal: make the run longer"
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=120)
    return proc.returncode, out, err


def _check(status, out, err):
    assert (status, err) == (130, "eos: interrupted\n"), err[-3000:]
    assert out == ""


LONG_RUN = ["run", "--weights", "1,0", "--max-cycles", "200000"]


def test_ctrl_c_in_the_episode(tmp_path):
    """Deep in the Prolog run, between and inside foreign predicates: no trace, no figures."""
    trace, figs = tmp_path / "t.jsonl", tmp_path / "figs"
    # numpy.random's generator is loaded by the first EP1 reading (cycle 1): the run is on
    _check(*_interrupt([*LONG_RUN, "--trace", str(trace), "--plot", str(figs)],
                       "libswipl+_pcg64", after=1.0))
    assert sorted(tmp_path.iterdir()) == []


def test_ctrl_c_while_the_engine_starts(tmp_path):
    _check(*_interrupt(LONG_RUN, "libswipl"))


def test_ctrl_c_while_importing():
    _check(*_interrupt(LONG_RUN, "numpy"))


@pytest.mark.parametrize("args", [["jaw", "--face", "triangle1"], ["bench"], ["info"]],
                         ids=["jaw", "bench", "info"])
def test_ctrl_c_in_the_other_commands(args):
    _check(*_interrupt(args, "libswipl"))


def test_sigint_inside_a_foreign_predicate_is_keyboard_interrupt(eng):
    """In this process: the interrupt unwinds the query, then the engine works on."""
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    calls = []

    def ping():
        calls.append(1)
        if len(calls) == 3:
            os.kill(os.getpid(), signal.SIGINT)

    if ("t_sigint", 0) not in registered():
        register("t_sigint", (), (), ping)
    loop = Compound(";", (Compound(",", (Compound("between", (1, 100000, Var())),
                                         Compound(",", (Compound(":", ("foreign", "t_sigint")),
                                                        "fail")))), "true"))
    try:
        with pytest.raises(KeyboardInterrupt) as info:
            eng.call("user", "call", loop)
        assert not isinstance(info.value, PrologError)
        assert len(calls) <= 5  # stopped at the next foreign call, not after 100000
        assert signal.getsignal(signal.SIGINT) is signal.default_int_handler  # restored
        assert eng.call("user", "true") == ()  # the engine is usable again
        assert not _foreign._INTERRUPT  # the flag is down again
    finally:
        signal.signal(signal.SIGINT, previous)
