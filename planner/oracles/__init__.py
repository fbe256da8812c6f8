"""Dynamics oracles of the planner: ``optimizer``, ``quasi_static`` and ``learned``.

Public API:
    DynamicsOracle, TransitionBatch, OracleResult: the batched interface.
    OptimizerOracle, QuasiStaticOracle, LearnedOracle; TransitionPredictor, the interface the
        learned oracle queries (planner.bundle.ModelBundle implements it).
    ORACLES, make_oracle: the registry selected by ``planner=<kind>``.
"""

from __future__ import annotations

import inspect

from planner.bundle import load_bundle
from planner.errors import ConfigError, UnknownChoiceError
from planner.oracles.base import DynamicsOracle, OracleResult, TransitionBatch
from planner.oracles.learned import LearnedOracle, TransitionPredictor
from planner.oracles.optimizer import OptimizerOracle
from planner.oracles.quasi_static import QuasiStaticOracle

ORACLES = ("optimizer", "quasi_static", "learned")


def make_oracle(
    kind: str,
    robot=None,
    optimizer=None,
    model=None,
    bundle=None,
    **options,
) -> DynamicsOracle:
    """Build the oracle named ``kind``.

    Args:
        kind: one of ``ORACLES``.
        robot: the robot model (quasi_static).
        optimizer: a CentroidalOptimizer (optimizer).
        model: a model bundle folder (learned; the entry points resolve ``model=`` to one).
        bundle: an already loaded TransitionPredictor (learned; takes precedence over ``model``).
        **options: the oracle's own options (n_edges, threshold, ...).
    """
    classes = {
        "quasi_static": QuasiStaticOracle,
        "optimizer": OptimizerOracle,
        "learned": LearnedOracle,
    }
    if kind not in classes:
        raise UnknownChoiceError("planner oracle", kind, ORACLES)
    valid = [
        p
        for p in inspect.signature(classes[kind]).parameters
        if p not in ("robot", "optimizer", "bundle")
    ]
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


__all__ = [
    "ORACLES",
    "DynamicsOracle",
    "LearnedOracle",
    "OptimizerOracle",
    "OracleResult",
    "QuasiStaticOracle",
    "TransitionBatch",
    "TransitionPredictor",
    "make_oracle",
]
