"""Model bundles: exported feasibility classifiers and dynamics regressors, run with numpy.

A bundle is a folder with ``bundle.json`` and one ``.npz`` weight file per network. Loading it
needs numpy only (no torch, no unpickling): the JSON lists each network's layers as plain ops
(``linear``, ``relu``, ``layernorm``, ``residual``) whose arrays are named entries of its npz.
The networks and how they run are :mod:`planner.network`'s; this module reads, checks and serves
them.
"""

from __future__ import annotations

import json
import zipfile
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from planner.errors import DyncontactError, UnknownChoiceError
from planner.network import BundleError, Network, check_encoding, check_physics
from planner.optimizer.config import OBJECTIVE_UNITS

BUNDLE_SCHEMA = "dyncontact.bundle/1"
BUNDLE_FILE = "bundle.json"
#: the commands that give a current bundle (named when an older bundle is refused)
REPLACE_COMMAND = "python models/zoo.py list"
#: datasets whose bundles are no longer read
RETIRED_DATASETS = ("v1", "v2", "v3")
_CURRENT_MODELS = (
    f"the current models are trained on dataset v4 (`{REPLACE_COMMAND}` lists them, "
    "`model=default` plans with the default one)"
)
#: the feasibility threshold of a category whose bundle stores none
DEFAULT_THRESHOLD = 0.5


class QueryError(DyncontactError, ValueError):
    """A model was queried with inputs it cannot take (NaN or inf features)."""


class ModelBundle:
    """Classifier and regressor of every category, loaded from a bundle folder.

    Implements the planner's model-bundle interface used by the learned oracle:
    ``predict(category, X) -> (probability, objective, com, com_vel)``.

    A category entry holds one ``classifier`` and one ``regressor``, or, in an ensemble,
    ``members``: a list of such pairs (models/ensemble.py) whose predictions ``predict``
    averages and whose spread ``spread`` reports.
    """

    def __init__(self, path: str | Path):
        self.path = Path(path)
        meta_path = self.path / BUNDLE_FILE
        self.meta = _read_meta(meta_path)
        #: (category, kind) -> the networks of that task, one per ensemble member
        self.ensembles: dict[tuple[int, str], tuple[Network, ...]] = {}
        for cat, entry in self.meta["categories"].items():
            members = entry.get("members", [entry]) if isinstance(entry, Mapping) else [entry]
            if not isinstance(members, list) or not members:
                raise BundleError(
                    f"{meta_path}: category {cat} members must be a non-empty list of "
                    "classifier and regressor entries"
                )
            for kind in ("classifier", "regressor"):
                self.ensembles[(int(cat), kind)] = tuple(
                    self._network(meta_path, cat, kind, m, i if len(members) > 1 else None)
                    for i, m in enumerate(members)
                )

    def _network(self, meta_path: Path, cat: str, kind: str, entry, member: int | None):
        where = f"category {cat}" + ("" if member is None else f" member {member}")
        spec = entry.get(kind) if isinstance(entry, Mapping) else None
        if not isinstance(spec, Mapping) or not {"file", "input", "layers"} <= set(spec):
            raise BundleError(
                f"{meta_path}: {where} has no {kind} entry with file, input and layers"
            )
        try:
            check_encoding(spec["input"])
            check_physics(spec["input"].get("physics"), len(_feature_names(int(cat))))
        except BundleError as exc:
            raise BundleError(f"{meta_path}: {where} {kind}: {exc}") from None
        f = _weight_file(self.path, spec["file"], f"{where} {kind}")
        return Network(kind, spec, _load_weights(f))

    @property
    def name(self) -> str:
        return str(self.meta.get("name", self.path.name))

    @property
    def categories(self) -> tuple[int, ...]:
        return tuple(sorted({c for c, _ in self.ensembles}))

    def net(self, category: int, kind: str) -> Network:
        """The network of a task (an ensemble's first member's)."""
        return self.members(category, kind)[0]

    def members(self, category: int, kind: str) -> tuple[Network, ...]:
        """The networks of a task, one per ensemble member (one for a plain bundle)."""
        if (category, kind) not in self.ensembles:
            raise UnknownChoiceError(
                f"{kind} category in bundle {self.name}", category, self.categories
            )
        return self.ensembles[(category, kind)]

    def threshold(self, category: int) -> float:
        """The category's feasibility threshold: the probability at or above which the planner
        counts a transition feasible (``threshold.value`` in ``bundle.json``, chosen by
        models/export.py); ``DEFAULT_THRESHOLD`` where none is stored."""
        self.net(category, "classifier")  # an unknown category is an error naming the valid ones
        entry = self.meta["categories"][str(category)].get("threshold") or {}
        value = entry.get("value") if isinstance(entry, Mapping) else None
        return DEFAULT_THRESHOLD if value is None else float(value)

    def predict(self, category: int, X: np.ndarray):
        """(feasibility probability (K,), objective (K,), com (K, 3), com_vel (K, 3)),
        all in the canonical frame of the category's features ``X`` (K, dim)."""
        ps, ys = self._outputs(category, X)
        # one network per task: its outputs as they are (a mean of one, without the copies)
        p = ps[0] if len(ps) == 1 else np.mean(ps, axis=0)
        y = ys[0] if len(ys) == 1 else np.mean(ys, axis=0)
        return p, y[:, 0], y[:, 1:4], y[:, 4:7]

    def spread(self, category: int, X: np.ndarray):
        """The ensemble's uncertainty: the standard deviation over its members of each output
        of :meth:`predict` (probability (K,), objective (K,), com (K, 3) [m], com_vel (K, 3)
        [m/s]); zero for a bundle of one network per task."""
        ps, ys = self._outputs(category, X)
        p, y = np.std(ps, axis=0), np.std(ys, axis=0)
        return p, y[:, 0], y[:, 1:4], y[:, 4:7]

    def _outputs(self, category: int, X: np.ndarray) -> tuple[list, list]:
        """Every member's probability (K,) and regressor outputs (K, 7)."""
        X = np.atleast_2d(np.asarray(X, dtype=np.float64))
        check_finite(category, X, self.name)  # NaN in, NaN out: the search would follow it
        p = [net(X) for net in self.members(category, "classifier")]
        y = [net(X) for net in self.members(category, "regressor")]
        return p, y


def _read_meta(meta_path: Path) -> dict:
    """``bundle.json``, checked for its schema and objective units."""
    if not meta_path.is_file():
        raise BundleError(f"{meta_path.parent}: not a model bundle (no {BUNDLE_FILE})")
    try:
        meta = json.loads(meta_path.read_text(encoding="utf-8"))
    except (ValueError, RecursionError) as exc:  # JSON syntax, or text that is no UTF-8
        raise BundleError(f"{meta_path}: not valid JSON ({exc})") from exc
    if not isinstance(meta, dict) or meta.get("schema") != BUNDLE_SCHEMA:
        got = meta.get("schema") if isinstance(meta, dict) else type(meta).__name__
        raise BundleError(f"{meta_path}: schema {got!r}, expected {BUNDLE_SCHEMA!r}")
    units = meta.get("objective_units")
    if units != OBJECTIVE_UNITS:  # another objective is another optimum: other labels
        raise BundleError(
            f"{meta_path}: objective_units {units!r} (dataset "
            f"{meta.get('dataset_version')!r}); the planner's optimizer uses "
            f"{OBJECTIVE_UNITS!r}. Bundles trained on the retired scaled objective are no "
            f"longer read: {_CURRENT_MODELS}"
        )
    if meta.get("dataset_version") in RETIRED_DATASETS:
        raise BundleError(
            f"{meta_path}: trained on dataset {meta['dataset_version']!r}, which is retired: "
            f"{_CURRENT_MODELS}"
        )
    if not isinstance(meta.get("categories"), dict):
        raise BundleError(f"{meta_path}: 'categories' must map category numbers to networks")
    for cat, entry in meta["categories"].items():
        if not str(cat).isdigit():
            raise BundleError(f"{meta_path}: category {cat!r} is not a category number")
        _check_threshold(meta_path, cat, entry)
    return meta


def _check_threshold(meta_path: Path, cat: str, entry) -> None:
    """A stored threshold is absent, null or a probability in [0, 1] (a value beyond 1 would
    silently make every transition infeasible)."""
    th = entry.get("threshold") if isinstance(entry, Mapping) else None
    if th is None:
        return
    value = th.get("value") if isinstance(th, Mapping) else th
    ok = value is None or (
        isinstance(value, int | float) and not isinstance(value, bool) and 0.0 <= value <= 1.0
    )
    if not isinstance(th, Mapping) or not ok:
        raise BundleError(
            f"{meta_path}: categories.{cat}.threshold.value must be a probability in [0, 1] "
            f"or null, got {value!r}"
        )


def _weight_file(folder: Path, name, what: str) -> Path:
    """The weight file ``name`` of a bundle: a plain file name inside the bundle folder (a
    bundle from a registry or download must not read files elsewhere)."""
    if (
        not isinstance(name, str)
        or not name
        or name in (".", "..")
        or "/" in name
        or "\\" in name
        or Path(name).is_absolute()
    ):
        raise BundleError(
            f"{folder / BUNDLE_FILE}: {what} file {name!r} is not a plain file name inside the "
            "bundle folder"
        )
    f = folder / name
    if not f.is_file():
        raise BundleError(f"{f}: missing weight file of {what}")
    return f


def _load_weights(f: Path) -> dict[str, np.ndarray]:
    """The arrays of an ``.npz`` weight file, never unpickled: an object array, or a pickle
    under an .npz name, is refused before any of its bytes is executed."""
    try:
        with np.load(f, allow_pickle=False) as z:
            return {k: z[k].astype(np.float32) for k in z.files}
    except (ValueError, OSError, EOFError, zipfile.BadZipFile, AttributeError) as exc:
        # ValueError: pickled data (a pickle file, an object array) or a non-numeric dtype;
        # AttributeError: np.load returned a single array, not an npz archive
        raise BundleError(
            f"{f}: refused as a weight file ({exc}); bundles hold plain numeric arrays and "
            "pickled objects are never loaded"
        ) from exc


def check_finite(category: int, X: np.ndarray, model: str) -> None:
    """Raise :class:`QueryError` naming the features of ``X`` that hold NaN or inf."""
    if np.isfinite(X).all():
        return
    rows, cols = np.nonzero(~np.isfinite(X))
    names = _feature_names(category)
    which = sorted({names[c] if c < len(names) else f"column {c}" for c in cols})
    raise QueryError(
        f"model {model}, category {category}: non-finite inputs in {len(set(rows))} of "
        f"{len(X)} rows, features {which} (first: row {rows[0]}, value {X[rows[0], cols[0]]})"
    )


def _feature_names(category: int) -> list[str]:
    from planner.transitions.categories import CATEGORIES, feature_names

    return feature_names(category) if 0 <= category < len(CATEGORIES) else []


def load_bundle(path: str | Path) -> ModelBundle:
    """Load a bundle folder (numpy only)."""
    return ModelBundle(path)
