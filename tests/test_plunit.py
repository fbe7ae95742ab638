"""Run every plunit unit of the ``.plt`` files inside the embedded engine.

Each ``.plt`` sits beside the ``.pl`` it tests (``prolog/ib.plt`` beside
``prolog/ib.pl``), so plunit's ``load_test_files/1`` finds it once the engine has loaded
that file.  Each unit is one pytest test, so a failing plunit test fails pytest, and the
plunit report (SWI-Prolog prints it on standard error) is shown with the failure.
"""

import re
from pathlib import Path

import pytest

from eos_bridge.bridge import prolog_dir

PLT_FILES = sorted(prolog_dir().rglob("*.plt"))
UNITS = [
    (path, unit)
    for path in PLT_FILES
    for unit in re.findall(r"^:- begin_tests\((\w+)", path.read_text(), re.M)
]


def test_units_found():
    assert len(PLT_FILES) >= 9, PLT_FILES
    assert {"ib", "rating", "controller", "haptic_supervisor"} <= {unit for _, unit in UNITS}


def test_every_plt_sits_beside_the_file_it_tests():
    assert [p for p in PLT_FILES if not p.with_suffix(".pl").is_file()] == []


@pytest.fixture(scope="module")
def loaded(eng):
    # The haptic supervisor is not part of load.pl's EOS: load it, then let plunit find
    # the test file of every loaded file, as the .plt headers' command does.
    eng.consult(prolog_dir() / "haptic" / "supervisor.pl")
    eng.once("plunit", "load_test_files", [])
    return eng


def test_load_test_files_finds_every_plt(loaded):
    missing = [p for p in PLT_FILES if loaded.call("user", "source_file", str(p)) is None]
    assert missing == []


@pytest.mark.parametrize("path,unit", UNITS, ids=[f"{p.stem}:{u}" for p, u in UNITS])
def test_plunit(loaded, capfd, path: Path, unit: str):
    ok = loaded.call("plunit", "run_tests", unit) is not None
    report = capfd.readouterr().err
    assert ok, f"plunit unit {unit} of {path.name} failed:\n{report}"
