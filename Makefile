# dyncontact: every install step lives here, so a fresh machine needs only Python 3.11.
PY      ?= python3.11
VENV    ?= .venv
BIN     := $(VENV)/bin
PYTHON  := $(BIN)/python
export OMP_NUM_THREADS ?= 1
export DVC_NO_ANALYTICS ?= 1
export MPLBACKEND ?= Agg

.PHONY: setup demo test lint format bench mlflow-ui data train clean

# Create .venv only if missing, then install the project and its pinned dependencies.
$(VENV)/.installed: pyproject.toml constraints.txt
	@test -x $(PYTHON) || $(PY) -m venv $(VENV)
	$(PYTHON) -m pip install -q --upgrade pip
	$(PYTHON) -m pip install -q -c constraints.txt -e ".[dev]"
	@touch $@

setup: $(VENV)/.installed

# Plans the rubble corridor with hands and feet using the default model, which ships in the
# repository (models/zoo.yaml's default, models/zoo/cdyn-v4-resmlp); writes outputs/demo.json, .html and .png.
demo: setup
	$(PYTHON) planner/run.py env=rubble_corridor planner=learned model=default \
		time_limit=10 out=outputs/demo.json

# The whole test suite (what CI runs), one worker process per core; a module's tests share one
# worker, so its fixtures are built once.
test: setup
	$(PYTHON) -m pytest -q -n 2 --dist loadfile

lint: setup
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .

format: setup
	$(BIN)/ruff format .
	$(BIN)/ruff check --fix .

# Every benchmark; each prints its figures and ends with one JSON line.
bench: setup
	$(PYTHON) benchmarks/optimizer.py
	$(PYTHON) benchmarks/confirmation.py
	$(PYTHON) benchmarks/planning.py
	$(PYTHON) benchmarks/generation.py
	$(PYTHON) benchmarks/inference.py
	$(PYTHON) benchmarks/training.py
	$(PYTHON) benchmarks/soak.py

# The MLflow UI on the local SQLite store, for comparing runs and registered models.
mlflow-ui: setup
	$(BIN)/mlflow ui --backend-store-uri sqlite:///mlflow.db \
		--default-artifact-root ./mlartifacts --host 127.0.0.1 --port 5000

# Dataset v4 (at least dvc.yaml's n_v4 = 48,000 rows per category): pulled from the DVC remote
# you configure, or rebuilt (resumable) without one, then checked against the committed manifest.
data: setup
	$(PYTHON) datagen/fetch.py

# The zoo on v4 (make data first): four architectures with one recipe, each trained, registered
# as cdyn-v4-<arch> and published into models/zoo/ and models/zoo.yaml before the next starts
# (dvc.yaml's train stages; `dvc repro -s train@resmlp` makes one).
train: setup
	$(BIN)/dvc repro -s train

clean:
	rm -rf outputs multirun .pytest_cache
