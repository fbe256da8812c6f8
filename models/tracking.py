"""MLflow: a SQLite store at the project root by default, a server when given, and the model
registry (bundle registration, local copies of registered versions).

References: ``models:/NAME@ALIAS``, ``models:/NAME/VERSION``, or a bare ``NAME`` meaning
``models:/NAME@champion``. :func:`models.resolve.resolve_model` decides what a reference names;
this module makes the MLflow calls (MLflow is imported inside them, when one runs).
"""

from __future__ import annotations

import fcntl
import hashlib
import os
import re
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from planner.bundle import BUNDLE_FILE
from planner.errors import ConfigError, UnknownChoiceError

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


DEFAULT_ALIAS = "champion"
_URI = re.compile(r"^models:/(?P<name>[^/@]+)(?:@(?P<alias>[^/]+)|/(?P<version>\d+))?$")


def parse(ref: str) -> tuple[str, str | None, str | None]:
    """(name, alias, version) of a model reference; a bare name means its champion alias."""
    m = _URI.match(ref)
    if m is None:
        if ref.startswith("models:/") or "/" in ref:
            raise ConfigError(
                f"bad model reference {ref!r}; use models:/NAME@ALIAS, models:/NAME/VERSION or NAME"
            )
        return ref, DEFAULT_ALIAS, None
    alias, version = m["alias"], m["version"]
    return m["name"], alias if alias or version else DEFAULT_ALIAS, version


def client(uri: str | None = None):
    """An MlflowClient on ``uri`` (see :func:`tracking_uri`)."""
    quiet()
    from mlflow import MlflowClient

    return MlflowClient(tracking_uri=tracking_uri(uri))


def registered_names(client) -> list[str]:
    return sorted(rm.name for rm in client.search_registered_models())


def model_version(client, ref: str):
    """The MLflow ModelVersion a reference points to; unknown names list the registered ones."""
    from mlflow.exceptions import MlflowException

    name, alias, version = parse(ref)
    names = registered_names(client)
    if name not in names:
        raise UnknownChoiceError("registered model", name, names or ["<none registered>"])
    try:
        if version is not None:
            return client.get_model_version(name, version)
        return client.get_model_version_by_alias(name, alias)
    except MlflowException as exc:
        versions = [v.version for v in client.search_model_versions(f"name='{name}'")]
        raise UnknownChoiceError(
            f"version or alias of {name}", version or alias, [f"version {v}" for v in versions]
        ) from exc


def local_copy(client, mv, cache_dir: str | Path) -> Path:
    """The bundle folder of model version ``mv``, downloaded into ``cache_dir`` once."""
    import mlflow

    # keyed by the version's source URI (its run), so two stores never share a cache entry
    key = hashlib.sha256(str(mv.source).encode()).hexdigest()[:16]
    dst = Path(cache_dir) / mv.name / key
    local = dst / "bundle"
    if (local / BUNDLE_FILE).is_file():
        return local
    dst.mkdir(parents=True, exist_ok=True)
    got = Path(
        mlflow.artifacts.download_artifacts(
            artifact_uri=mv.source, dst_path=str(dst), tracking_uri=client.tracking_uri
        )
    )
    if got != local:
        got.rename(local)
    if not (local / BUNDLE_FILE).is_file():
        raise FileNotFoundError(
            f"{mv.source}: registered model {mv.name} v{mv.version} holds no {BUNDLE_FILE}"
        )
    return local


def register_bundle(
    bundle_dir: str | Path,
    name: str,
    alias: str | None = DEFAULT_ALIAS,
    tracking_uri: str | None = None,
    experiment: str = "dyncontact",
    tags: dict | None = None,
):
    """Log a bundle folder as a run's artifacts and register it as a new version of ``name``.

    The bundle is loaded first, so a folder the planner would refuse is never registered.
    Returns the MLflow ModelVersion.
    """
    import mlflow
    from mlflow.exceptions import MlflowException

    from planner.bundle import load_bundle

    meta = load_bundle(bundle_dir).meta
    exp_id = setup(tracking_uri, experiment)
    mlc = client(mlflow.get_tracking_uri())
    tags = {k: str(v) for k, v in (tags or {}).items()}
    with mlflow.start_run(experiment_id=exp_id, run_name=f"register-{name}") as run:
        mlflow.set_tags({"kind": "bundle", "model_name": name, **tags})
        mlflow.log_artifacts(str(bundle_dir), artifact_path="bundle")
        for k, v in (meta.get("metrics") or {}).items():
            if isinstance(v, (int, float)):
                mlflow.log_metric(k, float(v))
        source = f"{run.info.artifact_uri}/bundle"
    try:
        mlc.create_registered_model(name, description=meta.get("description", ""))
    except MlflowException:
        pass  # already registered
    mv = mlc.create_model_version(name, source=source, run_id=run.info.run_id, tags=tags)
    if alias:
        mlc.set_registered_model_alias(name, alias, mv.version)
    return mv
