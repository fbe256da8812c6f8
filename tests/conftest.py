"""Shared pytest configuration: single-threaded BLAS for the 2-core machine, repo paths."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("MPLBACKEND", "Agg")

ROOT = Path(__file__).resolve().parents[1]
CONF = ROOT / "conf"


@pytest.fixture(scope="session")
def root() -> Path:
    return ROOT


#: small work units, for data generation tests that solve a few dozen transitions
DATAGEN_SMALL = ["datagen.rows_per_unit=4", "datagen.max_solves_per_unit=16", "progress=false"]


def generate_config(out_dir, *overrides: str):
    """conf/generate.yaml composed for a run into ``out_dir`` with small work units."""
    from hydra import compose, initialize_config_dir

    with initialize_config_dir(config_dir=str(CONF), version_base="1.3"):
        return compose("generate", overrides=[f"out_dir={out_dir}", *DATAGEN_SMALL, *overrides])


def subprocess_env() -> dict[str, str]:
    """The environment of a child process: this checkout's code first."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT), env.get("PYTHONPATH", "")]).rstrip(os.pathsep)
    env.setdefault("OMP_NUM_THREADS", "1")
    env.pop("MLFLOW_TRACKING_URI", None)
    return env


@pytest.fixture(autouse=True)
def no_leaked_tracking_uri(monkeypatch):
    """``mlflow.set_tracking_uri`` exports ``MLFLOW_TRACKING_URI``: one test's store must not
    become the next test's default (the resolver reads that variable). Set and removed through
    monkeypatch, the variable is absent again after every test."""
    monkeypatch.setenv("MLFLOW_TRACKING_URI", "")
    monkeypatch.delenv("MLFLOW_TRACKING_URI")
