"""Faults to inject into real data generation runs, through the generator config's targets.

``optimizer._target_=tests.faults.FaultyOptimizer +optimizer.fault_period=7`` makes some solves
of the real optimizer raise, and others claim feasibility with NaN labels;
``env._target_=tests.faults.crashing_scene +env.crash_period=4`` makes some scenes raise, which
crashes their work unit. Which calls fail is a function of the call's inputs (a hash), so a run
is as deterministic with faults as without, in any process.
"""

from __future__ import annotations

import dataclasses
import hashlib

import numpy as np

from planner.optimizer import CentroidalOptimizer
from planner.scenes import make_scene


def _bucket(*parts: object, period: int) -> int:
    text = repr([np.round(np.asarray(p, dtype=float), 9).tolist() for p in parts])
    return int(hashlib.sha1(text.encode()).hexdigest(), 16) % period


class FaultyOptimizer(CentroidalOptimizer):
    """The real optimizer, but of every ``fault_period`` solves (by a hash of the new contact
    and the initial CoM state) one raises RuntimeError and one returns feasible=True with NaN
    objective and CoM."""

    def __init__(self, robot, config=None, *, fault_period: int = 7, **overrides):
        super().__init__(robot, config, **overrides)
        self.fault_period = int(fault_period)

    def solve_transition(self, stance, move, com, com_vel, warm_start=None):
        new = move[1].pose6() if move[1] is not None else np.zeros(6)
        b = _bucket(new, com, com_vel, period=self.fault_period)
        if b == 0:
            raise RuntimeError("injected optimizer fault")
        res = super().solve_transition(stance, move, com, com_vel, warm_start)
        if b == 1:
            nan = np.full(3, np.nan)
            return dataclasses.replace(
                res, feasible=True, objective=float("nan"), com=nan, com_vel=nan
            )
        return res


def crashing_scene(name: str, seed: int, crash_period: int = 4, **kwargs):
    """``planner.scenes.make_scene``, raising for one scene seed in ``crash_period``."""
    if seed % int(crash_period) == 0:
        raise ValueError(f"injected scene generator crash (seed {seed})")
    return make_scene(name, seed=seed, **kwargs)


def slow_scene(name: str, seed: int, delay_s: float = 1.0, **kwargs):
    """``planner.scenes.make_scene`` after ``delay_s`` [s]: a unit that is surely still running
    when a test kills its worker (the scene, hence every row, is unchanged)."""
    import time

    time.sleep(float(delay_s))
    return make_scene(name, seed=seed, **kwargs)
