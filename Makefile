# dyncontact: every install step lives here, so a fresh machine needs only Python 3.11.
PY      ?= python3.11
VENV    ?= .venv
BIN     := $(VENV)/bin
PYTHON  := $(BIN)/python
export OMP_NUM_THREADS ?= 1
export DVC_NO_ANALYTICS ?= 1
export MPLBACKEND ?= Agg

.PHONY: setup demo test test-all lint format bench clean

# Create .venv only if missing, then install the project and its pinned dependencies.
$(VENV)/.installed: pyproject.toml constraints.txt
	@test -x $(PYTHON) || $(PY) -m venv $(VENV)
	$(PYTHON) -m pip install -q --upgrade pip
	$(PYTHON) -m pip install -q -c constraints.txt -e ".[dev]"
	@touch $@

setup: $(VENV)/.installed

demo: setup
	$(PYTHON) planner/show.py env=rubble_corridor out=outputs/demo

# The test suite CI runs (tests marked slow are skipped; `make test-all` runs them too).
test: setup
	$(PYTHON) -m pytest -m "not slow" -q

test-all: setup
	$(PYTHON) -m pytest -q

lint: setup
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .

format: setup
	$(BIN)/ruff format .
	$(BIN)/ruff check --fix .

bench: setup
	$(PYTHON) benchmarks/optimizer.py

clean:
	rm -rf outputs multirun .pytest_cache
