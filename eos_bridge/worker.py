"""One local worker process of ``eos sweep`` / ``eos reproduce`` (``python -m eos_bridge.worker``).

It reads one task per line (JSON) on standard input, runs it in its own embedded
engine (:func:`eos_bridge.sweep.execute`) and writes one JSON line per result on its
standard output, which it keeps for the results alone: anything else printed
(Prolog's warnings, say) goes to standard error.

It dies with its parent: ``PR_SET_PDEATHSIG`` (SIGKILL) on Linux, and a check of
the parent's pid (the ``EOS_PARENT_PID`` environment variable) before each task and
while idle, so a SIGKILL of the parent leaves no worker behind.  It ignores SIGINT:
a Ctrl-C reaches the whole process group, and the parent alone decides what to do
(it stops the workers and says how far it got); so no worker prints a traceback.
"""

from __future__ import annotations

import json
import os
import select
import signal
import sys

__all__ = ["die_with_parent", "main"]

_PR_SET_PDEATHSIG = 1


def die_with_parent(parent_pid: int | None) -> None:
    """Have the kernel SIGKILL this process when its parent dies (Linux), and check now.

    Elsewhere the pid check in :func:`main` is the watchdog.
    """
    if sys.platform.startswith("linux"):
        import ctypes

        try:
            libc = ctypes.CDLL(None, use_errno=True)
            libc.prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
        except (OSError, AttributeError):  # pragma: no cover - no prctl: the watchdog remains
            pass
    if parent_pid is not None and os.getppid() != parent_pid:
        os._exit(1)  # the parent died before prctl took effect


def main() -> int:
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    parent = os.environ.get("EOS_PARENT_PID")
    parent_pid = int(parent) if parent and parent.isdigit() else None
    die_with_parent(parent_pid)
    out = os.fdopen(os.dup(1), "w", encoding="utf-8")
    os.dup2(2, 1)  # stray prints go to stderr, never into the results
    sys.stdout = sys.stderr
    from .sweep import execute

    fd, pending = sys.stdin.fileno(), b""
    while True:
        while b"\n" not in pending:
            ready, _, _ = select.select([fd], [], [], 2.0)
            if parent_pid is not None and os.getppid() != parent_pid:
                return 1
            if ready:
                chunk = os.read(fd, 1 << 16)
                if not chunk:
                    return 0
                pending += chunk
        line, pending = pending.split(b"\n", 1)
        reply = execute(json.loads(line))
        out.write(json.dumps(reply, separators=(",", ":")) + "\n")
        out.flush()

if __name__ == "__main__":
    sys.exit(main())
