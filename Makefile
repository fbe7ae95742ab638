# make setup: bootstrap only (SWI-Prolog, valgrind, chromium, a C compiler if missing, a .venv,
#             an editable install, the viewer's plotly.js bundle)
# make test:  bootstrap, then the whole suite (pytest, which also runs the plunit files)
# make run:   bootstrap, then the thesis's baseline episode
# make examples: run every example of examples/; each checks what it prints (make test runs it)
# make test-cpu: the pinned-episode and quality tests again on numpy's next lower CPU level
# make constraints: pin again the versions of constraints.txt (UPGRADE=1: the newest allowed)
VENV   ?= .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
SUDO   := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

.PHONY: setup swipl valgrind browser compiler viewer-js test test-cpu run examples clean constraints

setup: swipl valgrind browser compiler $(STAMP) viewer-js

swipl:
	@command -v swipl >/dev/null 2>&1 || { \
	    echo "SWI-Prolog not found: installing Debian's swi-prolog-nox"; \
	    $(SUDO) apt-get update -qq && \
	    DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq swi-prolog-nox; }

# valgrind (callgrind) counts the instructions of `eos bench --instructions`
valgrind:
	@command -v valgrind >/dev/null 2>&1 || { \
	    echo "valgrind not found: installing Debian's valgrind"; \
	    $(SUDO) apt-get update -qq && \
	    DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq valgrind; }

# Debian's chromium: tests/test_view.py opens the episode viewer in it through Playwright
# (never `playwright install`, which downloads a browser build of its own).  If it cannot
# be installed, that test says so and skips, and fails under CI.
browser:
	@command -v chromium >/dev/null 2>&1 || { \
	    echo "chromium not found: installing Debian's chromium"; \
	    { $(SUDO) apt-get update -qq && \
	      DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq chromium; } || \
	    echo "chromium could not be installed: the viewer's browser test will skip"; }

# plotly.js's gl3d partial bundle (scatter, scatter3d, surface and five more trace types), which
# the viewer's page inlines instead of the plotly package's full bundle: 1.75 MB against 4.82,
# it opens in half the time.  eos_bridge/view/package.json pins its version and
# package-lock.json its sha512, which npm ci checks.  Without npm the page inlines the full
# bundle and says so.
VIEWJS := eos_bridge/view/plotly-gl3d.min.js
VIEWNPM := build/viewer-js
viewer-js: $(VIEWJS)
$(VIEWJS): eos_bridge/view/package.json eos_bridge/view/package-lock.json
	@command -v npm >/dev/null 2>&1 || { \
	    echo "npm not found: installing Debian's npm"; \
	    { $(SUDO) apt-get update -qq && \
	      DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq npm; } || true; }
	@if command -v npm >/dev/null 2>&1; then \
	    rm -rf $(VIEWNPM) && mkdir -p $(VIEWNPM) && \
	    cp eos_bridge/view/package.json eos_bridge/view/package-lock.json $(VIEWNPM)/ && \
	    npm ci --prefix $(VIEWNPM) --ignore-scripts --no-audit --no-fund --loglevel=error && \
	    cp $(VIEWNPM)/node_modules/plotly.js-gl3d-dist-min/plotly-gl3d.min.js $@.tmp && \
	    mv $@.tmp $@ && rm -rf $(VIEWNPM); \
	else echo "npm could not be installed: the viewer's pages inline plotly's full bundle"; fi

# a C compiler and Python's headers: setup.py builds the bridge's C extension
# (eos_bridge/bridge/_native.c) in the editable install below
compiler:
	@inc="$$(python3 -c 'import sysconfig; print(sysconfig.get_paths()["include"])')"; \
	command -v cc >/dev/null 2>&1 && [ -f "$$inc/Python.h" ] || { \
	    echo "a C compiler or Python's headers not found: installing Debian's build-essential and python3-dev"; \
	    $(SUDO) apt-get update -qq && \
	    DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq build-essential python3-dev; }

# the project and its extras at the versions of constraints.txt (docs/install.md)
EXTRAS := .[dev,physics,sweep,calibration,view]
$(STAMP): pyproject.toml setup.py constraints.txt eos_bridge/bridge/_native.c
	@[ -x $(PY) ] || python3 -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	@# setuptools' editable install always adds a note ("Editable installation ...
	@# folders with the same name as your package"): informational, so silenced here
	PYTHONWARNINGS='ignore:Editable installation' $(PY) -m pip install -q -c constraints.txt -e '$(EXTRAS)'
	@touch $@

# constraints.txt again from a fresh venv: the pinned versions kept and any new dependency
# of pyproject.toml added at its newest version; UPGRADE=1 resolves everything anew.
CVENV := build/constraints-venv
constraints:
	rm -rf $(CVENV)
	python3 -m venv $(CVENV)
	$(CVENV)/bin/python -m pip install -q --upgrade pip
	PYTHONWARNINGS='ignore:Editable installation' $(CVENV)/bin/python -m pip install -q \
	    $(if $(UPGRADE),,-c constraints.txt) -e '$(EXTRAS)'
	{ sed -n '/^#/p' constraints.txt; \
	  $(CVENV)/bin/python -m pip freeze --exclude-editable | grep -iv '^eos[-_]bridge'; \
	} > constraints.txt.tmp
	mv constraints.txt.tmp constraints.txt
	rm -rf $(CVENV)
	@git diff --stat -- constraints.txt 2>/dev/null || true

test: setup
	$(PY) -m pytest -q
	$(MAKE) --no-print-directory examples

# Another processor rounds numpy's SIMD kernels differently: run the pinned episodes and
# the grasp-quality tests with numpy's highest CPU feature level switched off
# (NPY_DISABLE_CPU_FEATURES, numpy's own switch): X86_V4 (AVX-512) where the processor has
# it, else X86_V3 (AVX2, FMA), since switching off what is absent changes nothing.
PINNED_TESTS := tests/test_pinned.py $(wildcard tests/test_quality*.py)
test-cpu: setup
	@level="$$($(PY) -c 'import numpy; f = numpy._core._multiarray_umath.__cpu_features__; print(next((l for l in ("X86_V4", "X86_V3") if f.get(l)), ""))')"; \
	if [ -z "$$level" ]; then \
	    echo "test-cpu: numpy reports neither X86_V4 nor X86_V3 here: no lower level to try"; \
	else \
	    [ "$$level" = X86_V4 ] || echo "test-cpu: this processor has no X86_V4 (switching it off would change nothing): switching off X86_V3"; \
	    echo "test-cpu: NPY_DISABLE_CPU_FEATURES=$$level"; \
	    NPY_DISABLE_CPU_FEATURES=$$level $(PY) -m pytest -q $(PINNED_TESTS); \
	fi

EXAMPLES_OUT := out/examples
examples: setup
	$(VENV)/bin/eos prolog examples/baseline.pl
	$(VENV)/bin/eos prolog examples/weights_sweep.pl
	$(VENV)/bin/eos prolog examples/new_agent/run.pl
	$(VENV)/bin/eos prolog examples/stansfield_fig9.pl
	$(PY) examples/custom_object.py --out $(EXAMPLES_OUT)/custom_object
	$(PY) examples/notebook_style.py --out $(EXAMPLES_OUT)/notebook_style
	$(PY) examples/jaw_face.py --out $(EXAMPLES_OUT)/jaw_face
	$(PY) examples/haptic_recognition.py --out $(EXAMPLES_OUT)/haptic_recognition

run: setup
	mkdir -p out
	$(VENV)/bin/eos run --plot out/baseline --trace out/baseline-trace.jsonl

clean:
	rm -rf $(VENV) out build *.egg-info eos_bridge/bridge/_native*.so $(VIEWJS)
