"""A local worker process of eos (``python -m eos_bridge._worker``), one of a
:func:`eos_bridge.experiments._executor.local_pool`.

multiprocessing spawns it (a fresh interpreter) and hands it over to
``multiprocessing.spawn``; :func:`start`, the pool's initializer, then readies it:

* it dies with its parent: ``PR_SET_PDEATHSIG`` (SIGKILL) on Linux, and a check of
  the parent's pid right after, so a SIGKILL of the parent leaves no worker behind;
* it ignores SIGINT (from its very first line here): a Ctrl-C reaches the whole
  process group, and the parent alone decides what to do (it stops the workers and
  says how far it got), so no worker prints a traceback;
* anything printed to its standard output (Prolog's warnings, say) goes to standard
  error, never into the parent's output;
* its embedded engine is started before its first task (unless the pool's work
  needs none).
"""

from __future__ import annotations

import signal

if __name__ == "__main__":  # first: a Ctrl-C while the worker starts is the parent's
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # (it was blocked since the spawn)
    signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})

import os  # noqa: E402
import sys  # noqa: E402

from .bridge import engine as start_engine

__all__ = ["die_with_parent", "start"]

_PR_SET_PDEATHSIG = 1


def die_with_parent(parent_pid: int | None) -> None:
    """Have the kernel SIGKILL this process when its parent dies (Linux), and check now."""
    if sys.platform.startswith("linux"):
        import ctypes

        try:
            libc = ctypes.CDLL(None, use_errno=True)
            libc.prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
        except (OSError, AttributeError):  # pragma: no cover - no prctl
            pass
    if parent_pid is not None and os.getppid() != parent_pid:
        os._exit(1)  # the parent died before prctl took effect


def start(parent_pid: int, engine: bool = True) -> None:
    """The pool's initializer: ready this worker (see the module docstring)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    die_with_parent(parent_pid)
    os.dup2(2, 1)  # stray prints go to stderr
    sys.stdout = sys.stderr
    if engine:
        start_engine()


if __name__ == "__main__":
    from multiprocessing import spawn

    try:
        spawn.freeze_support()  # runs the worker's multiprocessing side, then exits
    except (EOFError, BrokenPipeError):  # the parent went (a Ctrl-C) before handing over
        os._exit(1)  # its work: nothing to say, the parent says how far it got
    sys.exit("eos_bridge._worker is started by eos's local pool, not by hand")
