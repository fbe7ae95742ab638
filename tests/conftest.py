"""Shared fixtures: the process's one embedded engine, the reproduction at one seed."""

import subprocess
import sys

import pytest


@pytest.fixture(scope="session")
def eng():
    """The embedded SWI-Prolog with the whole EOS loaded (one per process)."""
    from eos_bridge.bridge import engine

    return engine()


@pytest.fixture(scope="session")
def full_reproduction(tmp_path_factory):
    """``eos reproduce`` of every experiment at seed 0, without ablations, run once.

    ``(out, completed process)``.  tests/test_reproduce.py reads it and runs every
    ``--only`` from its store; tests/test_stansfield.py reads its complex runs.
    """
    out = tmp_path_factory.mktemp("full") / "out"
    done = subprocess.run([sys.executable, "-m", "eos_bridge.cli", "reproduce", "--seeds", "1",
                           "--ablations", "none", "--out", str(out), "--jobs", "2"],
                          capture_output=True, text=True, timeout=1800)
    assert done.returncode == 0, done.stderr
    return out, done
