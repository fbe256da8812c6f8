"""Optimizer-in-the-loop oracle: the centroidal optimizer on every edge (ground truth)."""

from __future__ import annotations

import time

from planner.errors import ConfigError
from planner.oracles.base import DynamicsOracle, OracleResult, TransitionBatch


class OptimizerOracle(DynamicsOracle):
    """Solves each transition with ``optimizer.solve_transition`` (paper section VI).

    Transitions left when the batch's deadline passes are reported infeasible, so that the
    planner's time limit holds.
    """

    name = "optimizer"

    def __init__(self, optimizer):
        if optimizer is None:
            raise ConfigError("planner=optimizer needs a centroidal optimizer (conf/optimizer/)")
        self.optimizer = optimizer
        self.calls, self.time_s = 0, 0.0

    def evaluate(self, batch: TransitionBatch) -> OracleResult:
        t0 = time.perf_counter()
        k = len(batch)
        out = OracleResult.empty(k)
        for i, move in enumerate(batch.moves):
            if time.perf_counter() >= batch.deadline:
                break
            res = self.optimizer.solve_transition(batch.stance, move, batch.com, batch.com_vel)
            self.calls += 1
            if res.feasible:
                out.feasible[i] = True
                out.d_dyn[i] = res.objective
                out.com[i] = res.com
                out.com_vel[i] = res.com_vel
        self.time_s += time.perf_counter() - t0
        return out
