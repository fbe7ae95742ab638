# make setup: bootstrap only (SWI-Prolog if missing, a .venv, an editable install)
# make test:  bootstrap, then the whole suite (pytest, which also runs the plunit files)
# make run:   bootstrap, then the thesis's baseline episode
# make examples: run every example of examples/; each checks what it prints (make test runs it)
VENV   ?= .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
SUDO   := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

.PHONY: setup swipl valgrind helper test run examples clean

setup: swipl valgrind $(STAMP) helper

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

# the optional C helper of eos_bridge/lean.py and rare.py (term conversion only), a
# CPython extension module; without a C compiler or Python's headers the pure-ctypes
# path is used.  Its PL_* symbols resolve at import against the libswipl that pyswip
# loaded (RTLD_GLOBAL).
HELPER := eos_bridge/_eos_terms.so
helper: $(HELPER)
$(HELPER): eos_bridge/csrc/eos_terms.c $(STAMP)
	@inc="$$($(PY) -c 'import sysconfig; print(sysconfig.get_paths()["include"])')"; \
	[ -f "$$inc/Python.h" ] || ! command -v apt-get >/dev/null 2>&1 || { \
	    echo "Python's headers not found: installing Debian's python3-dev"; \
	    $(SUDO) apt-get update -qq && \
	    DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq python3-dev || true; }
	@if command -v cc >/dev/null 2>&1; then \
	    cc -O2 -shared -fPIC -I"$$(swipl --dump-runtime-variables | sed -n 's/^PLBASE="\(.*\)";/\1/p')/include" \
	        -I"$$($(PY) -c 'import sysconfig; print(sysconfig.get_paths()["include"])')" \
	        -o $@.tmp $< && mv $@.tmp $@ || { rm -f $@.tmp $@; \
	        echo "the C helper did not build: the pure-ctypes path is used"; }; \
	else echo "no C compiler: the lean bridge uses its pure-ctypes path"; fi

$(STAMP): pyproject.toml
	@[ -x $(PY) ] || python3 -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	@# setuptools' editable install always adds a note ("Editable installation ...
	@# folders with the same name as your package"): informational, so silenced here
	PYTHONWARNINGS='ignore:Editable installation' $(PY) -m pip install -q -e '.[dev,physics,sweep,calibration]'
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
	rm -rf $(VENV) out build *.egg-info $(HELPER)
