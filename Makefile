# conjunct — each target sets up .venv itself.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin

.PHONY: run test bench docs clean

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install -q --upgrade pip

$(VENV)/.installed: pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install -q -e .
	touch $@

$(VENV)/.installed-test: pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install -q -e '.[test,dask]'
	touch $@ $(VENV)/.installed

# numba's disk cache (cache=True) notices edits to the file that holds a jitted
# function, not to the jitted functions it calls in other files, so an edit in
# numerics/ would leave stale kernels in use: drop all cached kernels whenever a
# file with jitted code is newer than the last drop
NUMBA_SOURCES := $(shell grep -rl --include='*.py' -e 'import numba' src/conjunct)

$(VENV)/.numba-sources: $(NUMBA_SOURCES) | $(BIN)/python
	find src -name '*.nbi' -delete -o -name '*.nbc' -delete
	touch $@

run: $(VENV)/.installed $(VENV)/.numba-sources
	$(BIN)/conjunct run

test: $(VENV)/.installed-test $(VENV)/.numba-sources
	$(BIN)/python -m pytest -q

# the documentation site into docs/_build/html: API reference, guide, the gallery executed (warnings are errors,
# internal links checked); CONJUNCT_FAST=1 make docs runs the gallery at coarse settings
$(VENV)/.installed-docs: pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install -q -e '.[docs]'
	touch $@ $(VENV)/.installed

docs: $(VENV)/.installed-docs $(VENV)/.numba-sources
	$(BIN)/sphinx-build -E -W --keep-going -q -b html docs docs/_build/html
	@echo "docs: open docs/_build/html/index.html"

bench: $(VENV)/.installed-test $(VENV)/.numba-sources
	$(BIN)/python benchmarks/run_all.py

clean:
	rm -rf $(VENV) results .pytest_cache docs/_build docs/generated docs/auto_examples
