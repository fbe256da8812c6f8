# dyncontact: every install step lives here, so a fresh machine needs only Python 3.11.
PY      ?= python3.11
VENV    ?= .venv
BIN     := $(VENV)/bin
PYTHON  := $(BIN)/python
export OMP_NUM_THREADS ?= 1
export DVC_NO_ANALYTICS ?= 1
export MPLBACKEND ?= Agg

.PHONY: setup demo test test-all lint format bench mlflow-ui data data-v1 train clean

# Create .venv only if missing, then install the project and its pinned dependencies.
$(VENV)/.installed: pyproject.toml constraints.txt
	@test -x $(PYTHON) || $(PY) -m venv $(VENV)
	$(PYTHON) -m pip install -q --upgrade pip
	$(PYTHON) -m pip install -q -c constraints.txt -e ".[dev]"
	@touch $@

setup: $(VENV)/.installed

# Plans the rubble corridor with hands and feet using the bundled default model (registered into
# the local MLflow store from the zoo on first use); writes outputs/demo.json, .html and .png.
demo: setup
	$(PYTHON) planner/run.py env=rubble_corridor planner=learned model=cdyn-mlp3x256 \
		time_limit=10 out=outputs/demo.json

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

# Every speed benchmark; each prints its figures and ends with one JSON line.
bench: setup
	$(PYTHON) benchmarks/optimizer.py
	$(PYTHON) benchmarks/planner.py
	$(PYTHON) benchmarks/datagen.py
	$(PYTHON) benchmarks/inference.py
	$(PYTHON) benchmarks/learned_planner.py

# The MLflow UI on the local SQLite store, for comparing runs and registered models.
mlflow-ui: setup
	$(BIN)/mlflow ui --backend-store-uri sqlite:///mlflow.db \
		--default-artifact-root ./mlartifacts --host 127.0.0.1 --port 5000

# Dataset v3 (10 categories x 20000 rows, SI objective; resumable) and the default model trained
# on it; data-v1 rebuilds the first published version (scaled objective).
data: setup
	$(BIN)/dvc repro datagen_v3

data-v1: setup
	$(BIN)/dvc repro datagen

train: setup
	$(PYTHON) models/train.py -m category=0,1,2,3,4,5,6,7,8,9 model=mlp3x256 data=datasets/v3
	$(PYTHON) models/register.py name=cdyn-mlp3x256 model=mlp3x256 data=datasets/v3

clean:
	rm -rf outputs multirun .pytest_cache
