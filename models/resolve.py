"""The one model lookup: what a model reference (``model=``, ``--model``) names, as a folder.

:func:`resolve_model` tries, in this order, and takes the first that matches:

0. **``default``**: the zoo index's ``default:`` entry (models/zoo.yaml), the one source of the
   default model's name; configs and scripts say ``model=default`` rather than a name.

1. **A bundle folder**: a path holding ``bundle.json``, used as it is.
2. **The MLflow registry**: ``models:/NAME@ALIAS``, ``models:/NAME/VERSION``, or a bare
   ``NAME`` registered there (its ``champion`` alias), in the store at ``tracking_uri`` (else
   ``$MLFLOW_TRACKING_URI``, else ``sqlite:///mlflow.db``). The version's files are downloaded
   once into ``<cache>/registry``. A SQLite store whose file does not exist holds no model, so
   it is not opened: MLflow is not even imported (2 s), and no empty store is created.
3. **The zoo** (models/zoo.yaml): a bare zoo name. A ``bundled`` entry is its folder in the
   repository, each file checked against the index's sha256 (nothing copied, nothing
   registered); any other entry is downloaded into ``<cache>/zoo`` and verified.

``<cache>`` is ``$DYNCONTACT_CACHE``, else ``~/.cache/dyncontact``. Registering is a separate,
explicit step (``python models/zoo.py download NAME``, ``python models/register.py``).
"""

from __future__ import annotations

from pathlib import Path

from models.tracking import client, local_copy, model_version, parse, registered_names, sqlite_file
from models.tracking import tracking_uri as default_uri
from models.zoo_index import cache_root, fetch, load_index, zoo_default
from planner.bundle import BUNDLE_FILE, BundleError
from planner.errors import UnknownChoiceError

#: the reference that names the zoo index's default model
DEFAULT = "default"


def default_name() -> str:
    """The default model's name: models/zoo.yaml's ``default:``.

    Raises:
        BundleError: the index names no default.
    """
    name = zoo_default()
    if not name:
        raise BundleError("models/zoo.yaml: field 'default' is missing; name the model there")
    return str(name)


def resolve_model(ref: str | Path, tracking_uri: str | None = None) -> Path:
    """The local bundle folder that ``ref`` names (see the module docstring for the order).

    Raises:
        BundleError: ``ref`` is a path (it holds a ``/`` but is no ``models:/`` URI) without a
            ``bundle.json``.
        UnknownChoiceError: ``ref`` is neither registered nor in the zoo; the message lists
            the registered names and the zoo's.
        ZooChecksumError: a zoo file differs from the index.
    """
    ref = str(ref)
    if ref == DEFAULT:
        ref = default_name()
    if (Path(ref) / BUNDLE_FILE).is_file():
        return Path(ref)
    if "/" in ref and not ref.startswith("models:/"):
        raise BundleError(f"{ref}: not a model bundle folder (no {BUNDLE_FILE} there)")
    uri = default_uri(tracking_uri)
    mlc = _registry(uri)
    registered = registered_names(mlc) if mlc is not None else []
    if parse(ref)[0] in registered:
        return local_copy(mlc, model_version(mlc, ref), cache_root() / "registry")
    zoo = load_index()[0]
    if ref in zoo:
        return fetch(ref)
    raise UnknownChoiceError(
        "model",
        ref,
        [f"{n} (registered in {uri})" for n in registered] + [f"{n} (zoo)" for n in zoo],
    )


def _registry(uri: str):
    """An MlflowClient on ``uri``; None for a SQLite store whose file does not exist."""
    db = sqlite_file(uri)
    if db is not None and not db.is_file():
        return None
    return client(uri)
