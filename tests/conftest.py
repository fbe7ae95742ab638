"""Shared fixtures: the process's one embedded engine."""

import pytest


@pytest.fixture(scope="session")
def eng():
    """The embedded SWI-Prolog with the whole EOS loaded (one per process)."""
    from eos_bridge.engine import engine

    return engine()
