"""Optimizer-in-the-loop oracle: the centroidal optimizer on every edge (ground truth)."""

from __future__ import annotations

import time

import numpy as np

from planner.oracles.base import DynamicsOracle, OracleResult, TransitionBatch


class OptimizerOracle(DynamicsOracle):
    """Solves each transition with ``optimizer.solve_transition`` (paper section VI).

    Transitions left when the batch's deadline passes are reported infeasible, so the planner's
    time limit holds even though one solve takes tens of milliseconds.

    Args:
        optimizer: a :class:`planner.optimizer.CentroidalOptimizer`.
        record: keep every (stance, move, com, com_vel, result) in ``self.records`` (datagen).
    """

    name = "optimizer"

    def __init__(self, optimizer, record: bool = False):
        if optimizer is None:
            from planner.errors import ConfigError

            raise ConfigError("planner=optimizer needs a centroidal optimizer (conf/optimizer/)")
        self.optimizer = optimizer
        self.objective_units = str(getattr(optimizer.config, "objective_units", "scaled"))
        self.record = bool(record)
        self.records: list[tuple] = []
        self.calls, self.time_s, self.skipped = 0, 0.0, 0

    def evaluate(self, batch: TransitionBatch) -> OracleResult:
        t0 = time.perf_counter()
        k = len(batch)
        out = OracleResult.empty(k)
        for i, move in enumerate(batch.moves):
            if time.perf_counter() >= batch.deadline:
                self.skipped += k - i
                break
            res = self.optimizer.solve_transition(batch.stance, move, batch.com, batch.com_vel)
            self.calls += 1
            if self.record:
                self.records.append(
                    (batch.stance, move, np.array(batch.com), np.array(batch.com_vel), res)
                )
            if res.feasible:
                out.feasible[i] = True
                out.d_dyn[i] = res.objective
                out.com[i] = res.com
                out.com_vel[i] = res.com_vel
        self.time_s += time.perf_counter() - t0
        return out
