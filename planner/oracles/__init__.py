"""The planner's dynamics oracles (``planner=<kind>``): optimizer, quasi_static and learned.

Each evaluates one expansion's transitions in one batched call (:mod:`planner.oracles.base`).
"""

from __future__ import annotations

import inspect

from planner.bundle import load_bundle
from planner.errors import ConfigError, UnknownChoiceError
from planner.oracles.base import DynamicsOracle, TransitionBatch
from planner.oracles.learned import LearnedOracle
from planner.oracles.optimizer import OptimizerOracle
from planner.oracles.quasi_static import QuasiStaticOracle

_CLASSES = {"optimizer": OptimizerOracle, "quasi_static": QuasiStaticOracle}
_CLASSES["learned"] = LearnedOracle


def make_oracle(
    kind: str, robot=None, optimizer=None, model=None, bundle=None, **options
) -> DynamicsOracle:
    """Build the oracle named ``kind``.

    Args:
        kind: ``optimizer``, ``quasi_static`` or ``learned``.
        robot: the robot model (quasi_static).
        optimizer: a CentroidalOptimizer (optimizer, quasi_static).
        model: a model bundle folder (learned; the entry points resolve ``model=`` to one).
        bundle: an already loaded TransitionPredictor (learned; takes precedence over ``model``).
        **options: the oracle's own options (threshold, tol, ...).
    """
    if kind not in _CLASSES:
        raise UnknownChoiceError("planner oracle", kind, _CLASSES)
    params = inspect.signature(_CLASSES[kind]).parameters
    valid = [p for p in params if p not in ("robot", "optimizer", "bundle")]
    unknown = sorted(set(options) - set(valid))
    if unknown:  # a typo such as planner.oracle.treshold must not pass silently
        raise ConfigError(f"unknown option(s) {unknown} of the {kind} oracle; valid: {valid}")
    if kind == "quasi_static":
        return QuasiStaticOracle(robot, optimizer, **options)
    if kind == "optimizer":
        return OptimizerOracle(optimizer, **options)
    if bundle is None:
        if model is None:
            raise ConfigError(
                "planner=learned needs model=<bundle folder, registered name or zoo name>"
            )
        bundle = load_bundle(model)
    return LearnedOracle(bundle, **options)


__all__ = ["LearnedOracle", "QuasiStaticOracle", "TransitionBatch", "make_oracle"]
