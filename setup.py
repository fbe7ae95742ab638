"""The build of the bridge's C extension, eos_bridge.bridge._native; the rest of the
project's build is declared in pyproject.toml.

The extension is compiled against SWI-Prolog's headers (the include folder of the
``PLBASE`` that ``swipl --dump-runtime-variables`` reports) and not linked against
libswipl: its ``PL_*`` symbols resolve when it is imported, against the libswipl that
pyswip has loaded (``eos_bridge/bridge/_foreign.py``).
"""

import re
import shutil
import subprocess

from setuptools import Extension, setup


def swipl_include() -> str:
    """SWI-Prolog's include folder, from ``swipl --dump-runtime-variables``."""
    swipl = shutil.which("swipl")
    if swipl is None:
        raise SystemExit("eos-bridge: swipl not found: the bridge's C extension needs "
                         "SWI-Prolog's headers (make setup installs swi-prolog-nox)")
    variables = subprocess.run([swipl, "--dump-runtime-variables"], capture_output=True,
                               text=True, check=True).stdout
    base = re.search(r'^PLBASE="(.*)";$', variables, re.MULTILINE)
    if base is None:
        raise SystemExit("eos-bridge: swipl --dump-runtime-variables gave no PLBASE")
    return base.group(1) + "/include"


setup(ext_modules=[Extension("eos_bridge.bridge._native", ["eos_bridge/bridge/_native.c"],
                             include_dirs=[swipl_include()])])
