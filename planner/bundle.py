"""Model bundles: exported feasibility classifiers and dynamics regressors, run with numpy.

A bundle is a folder with ``bundle.json`` and one ``.npz`` weight file per network. Loading it
needs numpy only (no torch, no unpickling): the JSON lists each network's layers as plain ops
(``linear``, ``relu``, ``layernorm``, ``residual``) whose arrays are named entries of its npz.

Networks run in float32, as trained. Inputs are standardised with the statistics stored in the
bundle; an optional ``sincos`` or ``rotation`` encoding (see :func:`encode_inputs`) replaces
the angle features before standardisation. Regressor outputs are
(objective, com xyz, com_vel xyz) in the canonical frame: the objective through a ReLU (never
negative), then un-scaled with the stored output scale and offset and, when the output spec has
``objective_log1p``, taken back from log units (:func:`objective_from_log`); when it has a
``com_anchor`` (the input columns of the final left and right foot positions), the CoM was
learned relative to the final feet mean, which is added back.
"""

from __future__ import annotations

import json
import zipfile
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from planner.errors import DyncontactError, UnknownChoiceError
from planner.geometry import rpy_to_matrix
from planner.optimizer.config import OBJECTIVE_UNITS

BUNDLE_SCHEMA = "dyncontact.bundle/1"
BUNDLE_FILE = "bundle.json"
#: the command that gives the current default model (named when an older bundle is refused)
REPLACE_COMMAND = "python models/zoo.py download cdyn-mlp3x256"
#: the feasibility threshold of a category whose bundle stores none (bundles before issue 15)
DEFAULT_THRESHOLD = 0.5


class BundleError(DyncontactError):
    """A model bundle folder is missing files or has an unknown format."""


class QueryError(DyncontactError, ValueError):
    """A model was queried with inputs it cannot take (NaN or inf features)."""


ENCODINGS = ("raw", "sincos", "rotation")


def encode_inputs(x: np.ndarray, spec: Mapping) -> np.ndarray:
    """Apply the input encoding of ``spec`` to the angle columns ``angle_idx``.

    ``raw`` keeps the angles; ``sincos`` replaces each by its sine and cosine; ``rotation``
    replaces each (roll, pitch, yaw) triple by the contact frame's x axis and normal (the first
    and third columns of R = Rz Ry Rx, 6 values): continuous, and the normal that sets the
    friction cone is an input instead of a trigonometric function the network must learn.
    """
    x = np.asarray(x, dtype=np.float64)
    enc = spec.get("encoding", "raw")
    if enc == "raw":
        return x
    idx = np.asarray(spec["angle_idx"], dtype=int)
    keep = np.setdiff1d(np.arange(x.shape[1]), idx)
    if enc == "sincos":
        return np.concatenate([x[:, keep], np.sin(x[:, idx]), np.cos(x[:, idx])], axis=1)
    if enc != "rotation":
        raise UnknownChoiceError("input encoding", enc, ENCODINGS)
    if len(idx) % 3 or np.any(np.diff(idx.reshape(-1, 3), axis=1) != 1):
        raise BundleError(f"rotation encoding needs consecutive roll, pitch, yaw columns: {idx}")
    rpy = x[:, idx].reshape(len(x), -1, 3)
    rot = rpy_to_matrix(rpy)  # (N, poses, 3, 3)
    axes = np.concatenate([rot[..., :, 0], rot[..., :, 2]], axis=-1).reshape(len(x), -1)
    return np.concatenate([x[:, keep], axes], axis=1)


def objective_median(objective: np.ndarray) -> float:
    """J_median of the regressor's log-objective target: the median of the training rows'
    objectives, floored so that J / J_median stays finite."""
    return float(max(np.median(objective), 1e-9))


def log_objective(objective: np.ndarray, median: float) -> np.ndarray:
    """The regressor's objective target log(1 + J / J_median).

    The SI objective spans about seven decades; in log units its typical values stay O(1)
    beside the CoM targets. A negative J (solver noise) counts as 0, so the target stays >= 0
    under the network's ReLU.
    """
    return np.log1p(np.maximum(objective, 0.0) / median)


def objective_from_log(y: np.ndarray, median: float, y_max: float | None = None) -> np.ndarray:
    """Inverse of :func:`log_objective`: J = J_median expm1(y), with y first clamped at
    ``y_max`` (the largest target trained on) so that extrapolation in log units never predicts
    objectives beyond any label."""
    y = np.asarray(y, dtype=np.float64)
    if y_max is not None:
        y = np.minimum(y, float(y_max))
    return float(median) * np.expm1(y)


def _run_ops(ops, h: np.ndarray, w: Mapping[str, np.ndarray]) -> np.ndarray:
    for op in ops:
        kind = op["op"]
        if kind == "linear":
            h = h @ w[op["weight"]].T + w[op["bias"]]
        elif kind == "relu":
            h = np.maximum(h, 0.0)
        elif kind == "layernorm":
            mu = h.mean(axis=1, keepdims=True)
            var = h.var(axis=1, keepdims=True)
            h = (h - mu) / np.sqrt(var + op["eps"]) * w[op["weight"]] + w[op["bias"]]
        elif kind == "residual":
            h = h + _run_ops(op["body"], h, w)
        else:
            raise BundleError(
                f"unknown layer op {kind!r}; valid: linear, relu, layernorm, residual"
            )
    return h


@dataclass
class Network:
    """One exported network: input spec, layer ops and weights."""

    kind: str  # "classifier" or "regressor"
    spec: dict
    weights: dict[str, np.ndarray]

    def forward(self, x: np.ndarray) -> np.ndarray:
        """Batched forward pass on raw canonical features (K, dim) -> raw outputs."""
        inp = self.spec["input"]
        h = (encode_inputs(x, inp) - np.asarray(inp["mean"])) / np.asarray(inp["std"])
        # float32 like the trained torch networks: half the memory traffic of float64
        return _run_ops(self.spec["layers"], h.astype(np.float32), self.weights).astype(np.float64)

    def __call__(self, x: np.ndarray) -> np.ndarray:
        out = self.forward(np.atleast_2d(x))
        if self.kind == "classifier":
            return 1.0 / (1.0 + np.exp(-out[:, 0]))
        o = self.spec["output"]
        y = np.concatenate([np.maximum(out[:, :1], 0.0), out[:, 1:]], axis=1)
        y = y * np.asarray(o["scale"]) + np.asarray(o["offset"])
        if "objective_log1p" in o:
            y[:, 0] = objective_from_log(
                y[:, 0], float(o["objective_log1p"]), o.get("objective_log1p_max")
            )
        if "com_anchor" in o:  # the CoM was learned relative to the final feet mean
            a = o["com_anchor"]
            x = np.atleast_2d(x)
            y[:, 1:4] += 0.5 * (x[:, a["left"]] + x[:, a["right"]])
        return y


class ModelBundle:
    """Classifier and regressor of every category, loaded from a bundle folder.

    Implements the planner's model-bundle interface used by the learned oracle:
    ``predict(category, X) -> (probability, objective, com, com_vel)``.
    """

    def __init__(self, path: str | Path):
        self.path = Path(path)
        meta_path = self.path / BUNDLE_FILE
        self.meta = _read_meta(meta_path)
        self.nets: dict[tuple[int, str], Network] = {}
        for cat, entry in self.meta["categories"].items():
            for kind in ("classifier", "regressor"):
                spec = entry.get(kind) if isinstance(entry, Mapping) else None
                if not isinstance(spec, Mapping) or not {"file", "input", "layers"} <= set(spec):
                    raise BundleError(
                        f"{meta_path}: category {cat} has no {kind} entry with file, input "
                        "and layers"
                    )
                f = _weight_file(self.path, spec["file"], f"category {cat} {kind}")
                self.nets[(int(cat), kind)] = Network(kind, spec, _load_weights(f))

    @property
    def name(self) -> str:
        return str(self.meta.get("name", self.path.name))

    @property
    def categories(self) -> tuple[int, ...]:
        return tuple(sorted({c for c, _ in self.nets}))

    def net(self, category: int, kind: str) -> Network:
        if (category, kind) not in self.nets:
            raise UnknownChoiceError(
                f"{kind} category in bundle {self.name}", category, self.categories
            )
        return self.nets[(category, kind)]

    def threshold(self, category: int) -> float:
        """The category's feasibility threshold: the probability at or above which the planner
        counts a transition feasible. ``bundle.json`` stores it per category (``threshold.value``,
        chosen on validation scenes for a stated rate of infeasible transitions passed as
        feasible, see models/bundling.py); a bundle or category without one gets
        ``DEFAULT_THRESHOLD``."""
        self.net(category, "classifier")  # an unknown category is an error naming the valid ones
        entry = self.meta["categories"][str(category)].get("threshold") or {}
        value = entry.get("value") if isinstance(entry, Mapping) else None
        return DEFAULT_THRESHOLD if value is None else float(value)

    def predict(self, category: int, X: np.ndarray):
        """(feasibility probability (K,), objective (K,), com (K, 3), com_vel (K, 3)),
        all in the canonical frame of the category's features ``X`` (K, dim)."""
        X = np.atleast_2d(np.asarray(X, dtype=np.float64))
        check_finite(category, X, self.name)  # NaN in, NaN out: the search would follow it
        p = self.net(category, "classifier")(X)
        y = self.net(category, "regressor")(X)
        return p, y[:, 0], y[:, 1:4], y[:, 4:7]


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
            f"longer read: `{REPLACE_COMMAND}` gives the current default model"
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
        # ValueError: "Cannot load file containing pickled data when allow_pickle=False" (a
        # pickle file, or an object array inside the npz), or a non-numeric dtype;
        # AttributeError: np.load returned a single array, not an npz archive
        raise BundleError(
            f"{f}: refused as a weight file ({exc}); bundles hold plain numeric arrays and "
            "pickled objects are never loaded"
        ) from exc


def check_finite(category: int, X: np.ndarray, model: str) -> None:
    """Raise :class:`QueryError` naming the features of ``X`` that hold NaN or inf."""
    bad = ~np.isfinite(X)
    if bad.any():
        rows, cols = np.nonzero(bad)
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
