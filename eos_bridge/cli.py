"""The ``eos`` command.

``eos info`` starts the engine and reports what is loaded; ``eos prolog`` opens an
interactive SWI-Prolog top level with the whole system and the foreign predicates
loaded.  Bad usage gets one line on standard error and exit status 2.
"""

from __future__ import annotations

import argparse
import json
import sys

from . import __version__

__all__ = ["main"]


class _Parser(argparse.ArgumentParser):
    """argparse with one-line errors and exit status 2, never a traceback."""

    def error(self, message: str) -> None:  # noqa: D401 - argparse's interface
        self.exit(2, f"eos: error: {message}\n")


def _parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="eos", description="The Enhanced Opportunistic System for grasping (Ordean, 1997).")
    parser.add_argument("--version", action="version", version=f"eos-bridge {__version__}")
    commands = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    info = commands.add_parser("info", help="start the engine and report what is loaded")
    info.add_argument("--json", action="store_true", help="print the report as one JSON object")
    commands.add_parser("prolog", help="an interactive SWI-Prolog top level with the EOS loaded")
    return parser


def _info(as_json: bool) -> int:
    from . import foreign
    from .engine import engine
    from .foreign import Var

    eng = engine()
    (labels,) = eng.once("ib", "ib_labels", Var())
    (_, version) = eng.once("user", "current_prolog_flag", "version", Var())
    report = {
        "eos_bridge": __version__,
        "swi_prolog": version,
        "prolog_dir": str(eng.prolog_dir),
        "foreign_predicates": [f"{name}/{arity}" for name, arity in foreign.registered()],
        "ib_labels": labels,
    }
    if as_json:
        print(json.dumps(report))
    else:
        for key, value in report.items():
            print(f"{key}: {', '.join(value) if isinstance(value, list) else value}")
    return 0


def _prolog() -> int:
    from .engine import engine

    eng = engine()
    print("EOS loaded: bb_get/2, bb_put/2, controller:run/2, foreign:* are available. halt. to leave.")
    eng.call("user", "prolog")
    return 0


def main(argv: list[str] | None = None) -> int:
    """Run the ``eos`` command with ``argv`` (default: ``sys.argv[1:]``)."""
    args = _parser().parse_args(argv)
    if args.command == "info":
        return _info(args.json)
    if args.command == "prolog":
        return _prolog()
    _parser().print_usage(sys.stderr)
    return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
