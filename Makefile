# One-command entry points.  `make paper`, `make reproduce` and `make test` create the
# environment in .venv (from the pinned requirements.txt) when it is missing or out of date,
# then run.  Times and disk use of each target: README, "Quick start".
PYTHON ?= python3
VENV   ?= .venv
BIN     = $(VENV)/bin
JOBS   ?= 2
# The pinned numpy 2.4.6 and scipy 1.17.1 have wheels for Python >= 3.11 only.
PYTHON_FLOOR = 3.11

.PHONY: env paper reproduce demo test test-all bench clean-results

env: $(VENV)/.installed

$(VENV)/.installed: requirements.txt pyproject.toml
	@$(PYTHON) -c 'import sys; sys.exit(sys.version_info < tuple(map(int, "$(PYTHON_FLOOR)".split("."))))' \
	  || { echo "cvbvs needs Python >= $(PYTHON_FLOOR) (the pinned numpy and scipy have no wheels for older ones);" \
	            "$(PYTHON) is $$($(PYTHON) --version 2>&1). Use e.g.: make env PYTHON=python3.11" >&2; exit 1; }
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --upgrade pip
	$(BIN)/python -m pip install -r requirements.txt
	$(BIN)/python -m pip install --no-deps -e .
	touch $@

paper: env
	. $(BIN)/activate && snakemake -j$(JOBS) --configfile config/paper.yaml

reproduce: env
	. $(BIN)/activate && snakemake -j$(JOBS)

demo: env
	. $(BIN)/activate && cvbvs point --profile diagnostic -o results/demo/diagnostic.nc

test: env
	. $(BIN)/activate && python -m pytest

test-all: env
	. $(BIN)/activate && python -m pytest -m "slow or not slow"

bench: env
	. $(BIN)/activate && python benchmarks/core.py && python benchmarks/integrators.py

clean-results:
	rm -rf results .snakemake
