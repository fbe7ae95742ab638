"""The embedded SWI-Prolog: one per process, loaded once, reset between runs.

:func:`engine` returns the process's :class:`Engine`; the first call starts SWI-Prolog
(through pyswip), registers the foreign predicates and loads ``prolog/load.pl`` (the
whole EOS) and ``prolog/script.pl`` (the script runner, with its guard that a halt
called from a goal does not end the Python process) from the installed package.  Every
later call returns the same engine.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path
from typing import Any

from . import _foreign as foreign
from ._foreign import Var

__all__ = ["Engine", "engine", "prolog_dir"]


def prolog_dir() -> Path:
    """The folder of the package's Prolog files (``eos_bridge.prolog``)."""
    spec = importlib.util.find_spec("eos_bridge.prolog")
    if spec is None or not spec.submodule_search_locations:
        raise RuntimeError("the package's Prolog files (eos_bridge.prolog) are not installed")
    return Path(list(spec.submodule_search_locations)[0])


class Engine:
    """The process's embedded Prolog with the whole EOS loaded."""

    def __init__(self) -> None:
        from . import _predicates as predicates  # registers the numeric core's foreign predicates

        predicates.register_all()
        self.prolog_dir = prolog_dir()
        foreign.consult(str(self.prolog_dir / "load.pl"))
        foreign.consult(str(self.prolog_dir / "script.pl"))
        self.once("eos_script", "set_engine_mode", "api")

    def consult(self, path: Path | str) -> None:
        """Load a Prolog file into module ``user``."""
        path = Path(path)
        if not path.is_file():
            raise FileNotFoundError(path)
        self.call("user", "consult", str(path))

    def call(self, module: str, name: str, *args: Any) -> tuple | None:
        """Call ``module:name(args...)`` once; see :func:`eos_bridge.bridge._foreign.call`."""
        return foreign.call(module, name, *args)

    def once(self, module: str, name: str, *args: Any) -> tuple:
        """Like :meth:`call`, but a failure is a ``PrologError``."""
        result = self.call(module, name, *args)
        if result is None:
            raise foreign.PrologError(f"{module}:{name}/{len(args)} failed")
        return result

    def reset(self) -> None:
        """Empty the IB and the trace: the start of a new run."""
        self.once("eos", "eos_reset")

    def bb_put(self, label: Any, value: Any) -> None:
        """Write ``value`` under ``label`` on the IB (as the experiment driver)."""
        self.once("eos", "bb_put", label, value)

    def bb_get(self, label: Any) -> Any:
        """Read ``label`` from the IB; ``KeyError`` if it has no value."""
        result = self.call("eos", "bb_get", label, Var())
        if result is None:
            raise KeyError(label)
        return result[1]

    def run_tests(self, path: Path | str) -> bool:
        """Load a plunit file and run its units; True if every test passed.

        The tests' own report goes to standard error.
        """
        self.consult(path)
        return self.call("user", "run_tests") is not None


_ENGINE: list[Engine] = []


def engine() -> Engine:
    """The process's engine, started on the first call."""
    if not _ENGINE:
        _ENGINE.append(Engine())
    return _ENGINE[0]
