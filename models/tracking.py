"""MLflow set-up: a SQLite store at the project root by default, a server when given."""

from __future__ import annotations

import fcntl
import os
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

DEFAULT_URI = "sqlite:///mlflow.db"
DEFAULT_ARTIFACTS = "mlartifacts"


def tracking_uri(configured: str | None = None) -> str:
    """``configured`` (``mlflow.tracking_uri=``), else ``MLFLOW_TRACKING_URI``, else SQLite."""
    return configured or os.environ.get("MLFLOW_TRACKING_URI") or DEFAULT_URI


def quiet() -> None:
    """No usage telemetry, progress bars or SQLAlchemy deprecation warnings from MLflow (these
    machines reach no outside service; command output stays readable). Call before importing it."""
    import warnings

    os.environ.setdefault("MLFLOW_DISABLE_TELEMETRY", "true")
    os.environ.setdefault("DO_NOT_TRACK", "true")
    os.environ.setdefault("MLFLOW_ENABLE_ARTIFACTS_PROGRESS_BAR", "false")
    warnings.filterwarnings("ignore", category=DeprecationWarning, module="sqlalchemy")


def sqlite_file(uri: str) -> Path | None:
    """The database file of a ``sqlite:///`` URI (relative to the working directory unless
    absolute); None for any other store."""
    prefix = "sqlite:///"
    return Path(uri[len(prefix) :]) if uri.startswith(prefix) else None


@contextmanager
def store_lock(uri: str) -> Iterator[None]:
    """Hold an ``flock`` on ``<database>.lock`` beside a SQLite store (nothing for a server).

    MLflow creates and migrates a new SQLite store on its first use; two processes doing that at
    once (two training sweeps started together on a fresh clone) both run the migrations and one
    fails ("duplicate column name"), as does the second of two ``create_experiment`` calls. The
    kernel releases the lock when its process ends, however it ends.
    """
    db = sqlite_file(uri)
    if db is None:
        yield
        return
    db.parent.mkdir(parents=True, exist_ok=True)
    with open(db.with_name(db.name + ".lock"), "a") as fh:
        fcntl.flock(fh, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(fh, fcntl.LOCK_UN)


def setup(uri: str | None, experiment: str, artifact_root: str = DEFAULT_ARTIFACTS) -> str:
    """Point MLflow at ``uri`` and return the id of ``experiment`` (created if missing).

    With a local (SQLite) store, a new experiment keeps its artifacts under ``artifact_root``;
    a tracking server decides its own artifact location. The store's creation and the
    experiment's are serialised across processes (:func:`store_lock`).
    """
    quiet()
    import mlflow

    uri = tracking_uri(uri)
    mlflow.set_tracking_uri(uri)
    with store_lock(uri):
        exp = mlflow.get_experiment_by_name(experiment)
        if exp is not None:
            return exp.experiment_id
        location = None
        if uri.startswith("sqlite:") or uri.startswith("file:"):
            location = Path(artifact_root).resolve().as_uri()
        return mlflow.create_experiment(experiment, artifact_location=location)


def flatten(d, prefix: str = "") -> dict[str, object]:
    """Nested mapping -> {"a.b.c": value} for MLflow params (values stringified if long)."""
    out: dict[str, object] = {}
    for k, v in d.items():
        key = f"{prefix}{k}"
        if isinstance(v, dict):
            out.update(flatten(v, key + "."))
        else:
            s = str(v)
            out[key] = s if len(s) <= 500 else s[:497] + "..."
    return out
