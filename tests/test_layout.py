"""The package's rooms: layered (import-linter's contract in pyproject.toml), each
with a docstring and the public names it says it has."""

import importlib
import pkgutil
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import eos_bridge

ROOT = Path(__file__).resolve().parents[1]
ROOMS = sorted(m.name for m in pkgutil.iter_modules(eos_bridge.__path__) if m.ispkg
               and m.name != "prolog")


def _lint(cwd: Path) -> subprocess.CompletedProcess:
    """lint-imports on the package found first from ``cwd``."""
    code = ("import sys; from importlinter.cli import lint_imports; "
            "sys.exit(lint_imports(config_filename='pyproject.toml', no_cache=True))")
    return subprocess.run([sys.executable, "-c", code], cwd=cwd, capture_output=True,
                          text=True, timeout=300, env={"PYTHONPATH": str(cwd), "PATH": "/usr/bin:/bin"})


def test_the_rooms_are_layered():
    done = _lint(ROOT)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-2000:]
    assert "Contracts: 1 kept, 0 broken." in done.stdout


def test_an_upward_import_breaks_the_contract(tmp_path):
    """The contract has teeth: checks/ (near the bottom) importing cli/ (the top) fails."""
    shutil.copytree(ROOT / "eos_bridge", tmp_path / "eos_bridge",
                    ignore=shutil.ignore_patterns("__pycache__", "*.so", "prolog"))
    shutil.copy(ROOT / "pyproject.toml", tmp_path)
    limits = tmp_path / "eos_bridge" / "checks" / "limits.py"
    limits.write_text(limits.read_text() + "\n\ndef _up():\n    from ..cli import main\n")
    done = _lint(tmp_path)
    assert done.returncode == 1, done.stdout[-3000:]
    assert "eos_bridge.checks.limits -> eos_bridge.cli" in done.stdout
    assert "Contracts: 0 kept, 1 broken." in done.stdout


@pytest.mark.parametrize("room", ROOMS)
def test_every_room_says_what_it_is_for_and_exports_what_it_lists(room):
    package = importlib.import_module(f"eos_bridge.{room}")
    assert package.__doc__ and len(package.__doc__.split()) >= 12, room
    for name in package.__all__:
        assert hasattr(package, name), f"eos_bridge.{room}.{name}"
    for sub in pkgutil.iter_modules(package.__path__):
        if sub.name in ("__main__", "_native"):   # the C entry loads after libswipl
            continue
        module = importlib.import_module(f"eos_bridge.{room}.{sub.name}")
        # a re-exported function named like its module would hide the module
        assert getattr(package, sub.name, module) is module, f"eos_bridge.{room}.{sub.name}"
