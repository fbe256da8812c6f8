"""One exported network run with numpy: inputs, the objective's log units, layer ops.

Networks run in float32, as trained. Inputs are the raw canonical features (the only encoding,
:data:`ENCODINGS`), plus the physics features when the input spec has ``physics``, standardised
with the statistics stored in the bundle. Regressor outputs are (objective, com xyz, com_vel xyz)
in the canonical frame: the objective through a ReLU (never negative), then un-scaled with the
stored output scale and offset and, when the output spec has ``objective_log1p``, taken back from
log units (:func:`objective_from_log`); when it has a ``com_anchor`` (the input columns of the
final left and right foot positions), the CoM was learned relative to the final feet mean, which
is added back.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from planner.errors import DyncontactError
from planner.forced import physics_features


class BundleError(DyncontactError):
    """A model bundle folder is missing files or has an unknown format."""


ENCODINGS = ("raw",)


def encode_inputs(x: np.ndarray, spec: Mapping) -> np.ndarray:
    """The network inputs of canonical features ``x`` (N, dim): the features, then, if ``spec``
    has ``physics`` (:func:`planner.forced.physics_spec`), the forced CoM accelerations
    [m/s^2] of the held and the final stance (:func:`planner.forced.physics_features`)."""
    check_encoding(spec)
    x = np.asarray(x, dtype=np.float64)
    phys = spec.get("physics")
    return x if phys is None else np.concatenate([x, physics_features(x, phys)], axis=1)


def check_encoding(spec: Mapping) -> None:
    """Raise :class:`BundleError` unless the input spec's ``encoding`` is one of ENCODINGS."""
    enc = spec.get("encoding", "raw")
    if enc not in ENCODINGS:
        raise BundleError(f"input encoding {enc!r} is not supported; valid: {', '.join(ENCODINGS)}")


def check_physics(phys, dim: int) -> None:
    """Raise :class:`BundleError` unless ``phys`` (an input spec's ``physics``; None: absent)
    names (roll, pitch, yaw) column triples of a ``dim``-feature vector."""
    if phys is None:
        return
    if not isinstance(phys, Mapping) or not {"mu", "held", "final"} <= set(phys):
        raise BundleError(f"input.physics must have keys mu, held, final; got {phys!r}")
    for key in ("held", "final"):
        cols = np.asarray(phys[key], dtype=int)
        if cols.size and (
            cols.ndim != 2 or cols.shape[1] != 3 or cols.min() < 0 or cols.max() >= dim
        ):
            raise BundleError(
                f"input.physics.{key} must list (roll, pitch, yaw) column triples in [0, {dim}); "
                f"got {phys[key]!r}"
            )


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
            h = h @ w[op["weight"]].T
            h += w[op["bias"]]  # in place: the product is a fresh array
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


def _columns(cols) -> slice | np.ndarray:
    """Column indices as a slice where they are consecutive (a view, not a gather), else an
    index array."""
    c = np.asarray(cols, dtype=int)
    if c.size and np.array_equal(c, np.arange(c[0], c[0] + c.size)):
        return slice(int(c[0]), int(c[0]) + c.size)
    return c


@dataclass
class Network:
    """One exported network: input spec, layer ops and weights.

    The spec's statistics are read into arrays once, at the first call (a query at batch 1 is
    mostly such overhead); the weights are looked up per call, so replacing them (a float16
    check) takes effect.
    """

    kind: str  # "classifier" or "regressor"
    spec: dict
    weights: dict[str, np.ndarray]

    @cached_property
    def _standardisation(self) -> tuple[np.ndarray, np.ndarray]:
        inp = self.spec["input"]
        return np.asarray(inp["mean"]), np.asarray(inp["std"])

    @cached_property
    def _outputs(self) -> tuple:
        o = self.spec["output"]
        log1p = o.get("objective_log1p")
        log1p_max = o.get("objective_log1p_max")
        a = o.get("com_anchor")
        anchor = None if a is None else (_columns(a["left"]), _columns(a["right"]))
        return (
            np.asarray(o["scale"]),
            np.asarray(o["offset"]),
            None if log1p is None else float(log1p),
            None if log1p_max is None else float(log1p_max),
            anchor,
        )

    def forward(self, x: np.ndarray) -> np.ndarray:
        """Batched forward pass on raw canonical features (K, dim) -> raw outputs."""
        mean, std = self._standardisation
        h = (encode_inputs(x, self.spec["input"]) - mean) / std
        # float32 like the trained torch networks: half the memory traffic of float64
        return _run_ops(self.spec["layers"], h.astype(np.float32), self.weights).astype(np.float64)

    def __call__(self, x: np.ndarray) -> np.ndarray:
        out = self.forward(np.atleast_2d(x))
        if self.kind == "classifier":
            return 1.0 / (1.0 + np.exp(-out[:, 0]))
        scale, offset, log1p, log1p_max, anchor = self._outputs
        y = out  # a fresh float64 array (forward's cast): rewritten in place
        np.maximum(y[:, :1], 0.0, out=y[:, :1])
        y *= scale
        y += offset
        if log1p is not None:
            y[:, 0] = objective_from_log(y[:, 0], log1p, log1p_max)
        if anchor is not None:  # the CoM was learned relative to the final feet mean
            x = np.atleast_2d(x)
            y[:, 1:4] += 0.5 * (x[:, anchor[0]] + x[:, anchor[1]])
        return y
