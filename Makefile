# Two entry points on a fresh machine with only Python 3.11+:
#   make demo   -> flagship scenario with plots and summary under results/demo
#   make test   -> lint + API reference (make docs) + test suite
SHELL := /bin/bash
.SHELLFLAGS := -o pipefail -c
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed-stamp
FMU_STAMP := build/fmus/.built-stamp
PYTEST_ARGS ?=

.PHONY: all venv fmus fmus3 demo test test-all test-fast test-claims lint docs bench clean

all: test

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e ".[dev]"
	touch $(STAMP)

venv: $(STAMP)

$(FMU_STAMP): $(STAMP) build_fmus.py $(shell find fmus wmr_models wmr_fmi_tools wmr_apps/systems wmr_apps/cases \( -name '*.py' -o -name '*.md' -o -name '*.json' \) -not -path '*/__pycache__/*' 2>/dev/null)
	$(BIN)/python build_fmus.py
	touch $(FMU_STAMP)

fmus: $(FMU_STAMP)

# FMI 3.0 builds of the same wrappers (pythonfmu3) into build/fmus3/ (not needed by make test:
# the FMI 3.0 tests build their own copy)
fmus3: $(STAMP)
	$(BIN)/python build_fmus.py --fmi 3

lint: $(STAMP)
	$(BIN)/ruff check .

demo: $(FMU_STAMP)
	rm -rf results/demo && mkdir -p results/demo
	$(BIN)/wmr-cases run omni-mu-sweep --out results/demo/mu_sweep > results/demo/mu_sweep.log
	$(BIN)/wmr-cosim run scenarios/omni3_ct_circle_fast.toml --out results/demo/cosim_circle \
		--animate -q > results/demo/cosim_circle.log
	$(BIN)/python -m cosim.report results/demo | tee results/demo/summary.txt
	@echo "plots, animation and summaries in results/demo/ (the table above: summary.txt)"

# the API reference from the docstrings (Sphinx: autodoc, napoleon, MathJax), warnings are errors
docs: $(STAMP)
	$(BIN)/sphinx-build -W --keep-going -q -b html docs/api build/docs
	@echo "API reference: build/docs/index.html"

# the default tier (what CI runs): lint, the API reference, every test not marked slow
test: lint docs $(FMU_STAMP)
	$(BIN)/python -m pytest -n 2 -m "not slow" $(PYTEST_ARGS)

test-fast: test

# every tier, the slow system tests (whole scenarios, long co-simulations) included
test-all: lint docs $(FMU_STAMP)
	$(BIN)/python -m pytest -n 2 $(PYTEST_ARGS)

# the README's figures, fast tier (closed forms and short runs; also part of test-fast)
test-claims: $(STAMP)
	$(BIN)/python -m pytest -m "not slow" tests/test_readme_claims.py $(PYTEST_ARGS)

# every benchmark; each rewrites its table in docs/performance.md (compliant_cosim after
# compliant_wmr3: it copies the monolithic instants)
bench: $(FMU_STAMP)
	$(BIN)/python -m bench
	$(BIN)/python -m bench.wmr3
	$(BIN)/python -m bench.container
	$(BIN)/python -m bench.compliant_wmr3
	$(BIN)/python -m bench.compliant_cosim
	$(BIN)/python -m bench.compliant_case
	$(BIN)/python -m bench.compliant_speed --repeat 3

clean:
	rm -rf build results .pytest_cache
