# make setup: bootstrap only (SWI-Prolog if missing, a .venv, an editable install)
# make test:  bootstrap, then the whole suite (pytest, which also runs the plunit files)
# make run:   bootstrap, then the thesis's baseline episode
# make examples: run every example of examples/; each checks what it prints (make test runs it)
VENV   ?= .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
SUDO   := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

.PHONY: setup swipl test run examples clean

setup: swipl $(STAMP)

swipl:
	@command -v swipl >/dev/null 2>&1 || { \
	    echo "SWI-Prolog not found: installing Debian's swi-prolog-nox"; \
	    $(SUDO) apt-get update -qq && \
	    DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq swi-prolog-nox; }

$(STAMP): pyproject.toml
	@[ -x $(PY) ] || python3 -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	@# setuptools' editable install always adds a note ("Editable installation ...
	@# folders with the same name as your package"): informational, so silenced here
	PYTHONWARNINGS='ignore:Editable installation' $(PY) -m pip install -q -e '.[dev,physics,sweep]'
	@touch $@

test: setup
	$(PY) -m pytest -q
	$(MAKE) --no-print-directory examples

EXAMPLES_OUT := out/examples
examples: setup
	$(VENV)/bin/eos prolog examples/baseline.pl
	$(VENV)/bin/eos prolog examples/weights_sweep.pl
	$(VENV)/bin/eos prolog examples/new_agent/run.pl
	$(VENV)/bin/eos prolog examples/stansfield_fig9.pl
	$(PY) examples/custom_object.py --out $(EXAMPLES_OUT)/custom_object
	$(PY) examples/notebook_style.py --out $(EXAMPLES_OUT)/notebook_style
	$(PY) examples/jaw_face.py --out $(EXAMPLES_OUT)/jaw_face

run: setup
	mkdir -p out
	$(VENV)/bin/eos run --plot out/baseline --trace out/baseline-trace.jsonl

clean:
	rm -rf $(VENV) out build *.egg-info
