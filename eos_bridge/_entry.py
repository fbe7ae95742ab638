"""The ``eos`` console script: Ctrl-C is one line and exit 130 from the first moment.

Until :func:`eos_bridge.cli.main` is running (and handles ``KeyboardInterrupt``
itself), a SIGINT would interrupt the imports with a traceback; this module, which
only the console script imports, answers it with the same one line instead.
"""

import os
import signal
import sys


def _early_interrupt(signum, frame) -> None:  # pragma: no cover - timing-dependent
    os.write(2, b"eos: interrupted\n")
    os._exit(130)


signal.signal(signal.SIGINT, _early_interrupt)


def main() -> int:
    """Import the command with the early handler in force, then run it with Python's own."""
    from .cli._main import main as cli_main  # imported here: after the early handler is set

    signal.signal(signal.SIGINT, signal.default_int_handler)
    return cli_main()


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
