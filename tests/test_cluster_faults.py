"""Faults of the sweep's model key, its cluster, its spec and the engine's deep terms.

Through the real ``eos`` command in a subprocess where the fault is in a command;
a real Dask cluster started by the sweep's own code for its security.  Each test
failed before the change it comes with.
"""

import json
import os
import shutil
import socket
import subprocess
import sys
from pathlib import Path

import pytest

from eos_bridge import store as store_mod
from eos_bridge.engine import prolog_dir

PACKAGE = Path(store_mod.__file__).resolve().parent


def eos(*args, timeout=120, **kw):
    return subprocess.run([sys.executable, "-m", "eos_bridge.cli", *args],
                          capture_output=True, text=True, timeout=timeout, **kw)


def one_line(done, needle):
    """Exit 2, exactly one line on stderr naming ``needle``, no traceback."""
    lines = done.stderr.strip().splitlines()
    assert done.returncode == 2, done.stderr
    assert len(lines) == 1, done.stderr
    assert needle in lines[0], lines[0]
    assert "Traceback" not in done.stderr
    return lines[0]


# ---------------------------------------------------------------------------
# The model version covers every file that can decide a result
# ---------------------------------------------------------------------------


@pytest.fixture
def package_copy(tmp_path):
    """A copy of the package's tree (Python, specs, C source) and of its Prolog folder."""
    pkg = tmp_path / "eos_bridge"
    shutil.copytree(PACKAGE, pkg, ignore=shutil.ignore_patterns("__pycache__", "*.so"))
    pl = tmp_path / "prolog"
    shutil.copytree(prolog_dir(), pl, ignore=shutil.ignore_patterns("__pycache__"))
    return [("eos_bridge", pkg), ("prolog", pl)]


VERSIONS = {"numpy": "1", "scipy": "1", "pyswip": "0.3", "swipl": "90004"}


@pytest.mark.parametrize("relative", [
    "eos_bridge/seeding.py",        # left out of the old list of names
    "eos_bridge/physics.py",
    "eos_bridge/specs/radius-demo.toml",
    "eos_bridge/csrc/eos_terms.c",
    "prolog/params.pl",
    "prolog/agents/ep1.pl",
])
def test_the_model_key_moves_with_an_edit_of_each_kind_of_file(package_copy, relative):
    before = store_mod.model_digest(package_copy, VERSIONS)
    label, rest = relative.split("/", 1)
    target = dict(package_copy)[label] / rest
    assert target.is_file(), target
    target.write_bytes(target.read_bytes() + b"\n")  # one byte more
    assert store_mod.model_digest(package_copy, VERSIONS) != before


def test_the_model_key_covers_a_new_file_and_a_rename(package_copy):
    pkg = dict(package_copy)["eos_bridge"]
    before = store_mod.model_digest(package_copy, VERSIONS)
    (pkg / "brand_new_module.py").write_text("X = 1\n")
    added = store_mod.model_digest(package_copy, VERSIONS)
    assert added != before
    (pkg / "brand_new_module.py").rename(pkg / "renamed_module.py")
    assert store_mod.model_digest(package_copy, VERSIONS) not in (before, added)


def test_the_model_key_ignores_byte_code_and_moves_with_a_library(package_copy):
    pkg = dict(package_copy)["eos_bridge"]
    before = store_mod.model_digest(package_copy, VERSIONS)
    (pkg / "__pycache__").mkdir(exist_ok=True)
    (pkg / "__pycache__" / "sim.cpython-311.pyc").write_bytes(b"\0\1\2")
    assert store_mod.model_digest(package_copy, VERSIONS) == before
    for name in VERSIONS:
        assert store_mod.model_digest(package_copy, dict(VERSIONS, **{name: "9"})) != before


def test_the_model_key_is_the_same_whatever_the_prolog_folder_s_place(package_copy, tmp_path):
    """Installed, the Prolog folder is inside the package; editable, beside it."""
    pkg, pl = dict(package_copy)["eos_bridge"], dict(package_copy)["prolog"]
    beside = store_mod.model_digest(package_copy, VERSIONS)
    shutil.move(str(pl), str(pkg / "prolog"))
    inside = store_mod.model_digest([("eos_bridge", pkg), ("prolog", pkg / "prolog")], VERSIONS)
    assert inside == beside


def test_the_model_version_names_the_libraries():
    versions = store_mod._library_versions()
    import numpy
    import scipy

    assert versions["numpy"] == numpy.__version__ and versions["scipy"] == scipy.__version__
    assert versions["swipl"].isdigit() and int(versions["swipl"]) >= 90000
    assert versions["pyswip"].startswith("0.3")
