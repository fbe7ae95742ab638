"""Run every plunit unit of prolog/tests/*.plt inside the embedded engine.

Each unit is one pytest test, so a failing plunit test fails pytest, and the plunit
report (SWI-Prolog prints it on standard error) is shown with the failure.
"""

import re
from pathlib import Path

import pytest

from eos_bridge.engine import prolog_dir

PLT_FILES = sorted((prolog_dir() / "tests").glob("*.plt"))
UNITS = [
    (path, unit)
    for path in PLT_FILES
    for unit in re.findall(r"^:- begin_tests\((\w+)", path.read_text(), re.M)
]


def test_units_found():
    assert len(PLT_FILES) >= 2, PLT_FILES
    assert {"ib", "rating", "controller"} <= {unit for _, unit in UNITS}


@pytest.fixture(scope="module")
def loaded(eng):
    for path in PLT_FILES:
        eng.consult(path)
    return eng


@pytest.mark.parametrize("path,unit", UNITS, ids=[f"{p.stem}:{u}" for p, u in UNITS])
def test_plunit(loaded, capfd, path: Path, unit: str):
    ok = loaded.call("plunit", "run_tests", unit) is not None
    report = capfd.readouterr().err
    assert ok, f"plunit unit {unit} of {path.name} failed:\n{report}"
