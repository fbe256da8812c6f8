"""Quasi-static oracle (paper section VIII's baseline): a transition is feasible when it can be
walked statically with the optimizer's contact and kinematic model.

The optimizer's move (e, target) from S0 to S1 (planner/optimizer/schedule.py) is phase 1 in S0,
phase 2 in the held stance H = S0 without e (a palm being added: H = S0; broken: H = S1) and
touchdown at its last knot. With the CoM c still from lift-off to touchdown, c must be

* statically balanced on H (:mod:`planner.oracles.static_balance`, one LP);
* within reach of S0's contacts at S0's heading and of S1's at S1's heading;
* inside the optimizer's final CoM box of S1 (``com_box``; the box binds at touchdown).

Continuity is implied, not checked: the static CoMs balanced on a stance S and within its reach
form a convex set B(S) (a polyhedron's projection intersected with convex sets), and H is part of
S0 and S1, so c lies in B(S0) and B(S1); the parent's CoM, this oracle's answer for the move into
S0, lies in B(S0) too, so the straight path to c stays in B(S0). Only the root's CoM (the scene's
nominal start CoM) is checked, once. The reported ``com`` is c (velocity 0, objective 0).
"""

from __future__ import annotations

import time

import numpy as np

from planner.conf import defaults
from planner.contact import Stance
from planner.optimizer.config import OptimizerConfig
from planner.oracles.balance_rows import BalanceProblem
from planner.oracles.base import DynamicsOracle, OracleResult, TransitionBatch
from planner.oracles.static_balance import BalanceSolution, StaticBalanceLP
from planner.robot import Robot


def _options() -> dict:
    """The oracle's defaults: conf/planner/quasi_static.yaml's ``oracle`` keys."""
    opts = defaults("planner/quasi_static.yaml")["oracle"]
    for k in ("_target_", "kind"):
        opts.pop(k, None)
    return opts


class QuasiStaticOracle(DynamicsOracle):
    """Quasi-static feasibility of each transition (see the module docstring).

    Args:
        robot: mass, gravity, supports, reach limits, shoulder offsets, com_height.
        optimizer: a CentroidalOptimizer or an OptimizerConfig whose constraint parameters
            (cop_margin, torsion_factor, final_com_lo/hi) apply; None: the config defaults.
        tol, lever_shares, com_box, reach_tol, max_cut_rounds: as in
            conf/planner/quasi_static.yaml (None: the value there).
    """

    name = "quasi_static"

    def __init__(
        self,
        robot: Robot,
        optimizer=None,
        tol: float | None = None,
        lever_shares: list[float] | None = None,
        com_box: bool | None = None,
        reach_tol: float | None = None,
        max_cut_rounds: int | None = None,
    ):
        given = {
            "tol": tol,
            "lever_shares": lever_shares,
            "com_box": com_box,
            "reach_tol": reach_tol,
            "max_cut_rounds": max_cut_rounds,
        }
        opts = {**_options(), **{k: v for k, v in given.items() if v is not None}}
        config = getattr(optimizer, "config", optimizer)
        self.config: OptimizerConfig = OptimizerConfig() if config is None else config
        self.robot, self.com_box = robot, bool(opts.pop("com_box"))
        self.lp = StaticBalanceLP(robot, self.config, **opts)
        self.calls, self.time_s = 0, 0.0
        self._own: dict[bytes, None] = {}  # CoMs this oracle returned (parents known balanced)
        self._root: dict[tuple, bool] = {}

    def _box(self, stance: Stance):
        centre = stance.feet_mean() + np.array([0.0, 0.0, self.robot.com_height])
        return (centre, stance.feet_yaw()) if self.com_box else None, centre

    def transition_problem(self, before: Stance, move, after: Stance) -> BalanceProblem:
        """The static balance problem of one transition (held stance, reach set, box)."""
        effector = move[0]
        held = tuple(c for c in before.contacts if c.effector != effector)
        h0, h1 = before.feet_yaw(), after.feet_yaw()
        reach = tuple((c, h0) for c in before.contacts) + tuple((c, h1) for c in after.contacts)
        box, centre = self._box(after)
        return BalanceProblem(held, reach, box, centre)

    def stance_problem(self, stance: Stance, com: np.ndarray | None = None) -> BalanceProblem:
        """Static balance of a stance held still (with its CoM box), at ``com`` if given."""
        h = stance.feet_yaw()
        box, centre = self._box(stance)
        fixed = com is not None
        c_nom = np.asarray(com, dtype=float) if fixed else centre
        return BalanceProblem(
            stance.contacts, tuple((c, h) for c in stance.contacts), box, c_nom, fixed
        )

    def solve(self, problems: list[BalanceProblem]) -> list[BalanceSolution]:
        """The LP's solutions (forces, CoPs, torques, CoM) of ``problems``."""
        return self.lp.solve(problems)

    def static_feasible(self, stances: list[Stance]) -> tuple[np.ndarray, np.ndarray]:
        """(feasible (K,), CoM (K, 3) world [m]) of stances held still, one LP for all."""
        sols = self.solve([self.stance_problem(s) for s in stances])
        feasible = np.array([s.feasible for s in sols], dtype=bool)
        com = np.array([s.com for s in sols]).reshape(-1, 3)
        return feasible, com

    def _parent_ok(self, batch: TransitionBatch) -> bool:
        """Whether the batch's CoM is a static CoM of its stance (checked at the root only)."""
        com = np.asarray(batch.com, dtype=float)
        if com.tobytes() in self._own:
            return True
        key = (hash(batch.stance), com.tobytes())
        if key not in self._root:
            self._root[key] = self.solve([self.stance_problem(batch.stance, com)])[0].feasible
        return self._root[key]

    def evaluate(self, batch: TransitionBatch) -> OracleResult:
        t0 = time.perf_counter()
        k = len(batch)
        out = OracleResult.empty(k)
        if k and self._parent_ok(batch):
            probs = [
                self.transition_problem(batch.stance, m, s)
                for m, s in zip(batch.moves, batch.stances, strict=True)
            ]
            for j, sol in enumerate(self.solve(probs)):
                out.feasible[j] = sol.feasible
                if sol.feasible:
                    out.com[j] = sol.com
                    if len(self._own) > 200_000:
                        self._own.clear()
                    self._own[sol.com.tobytes()] = None
        out.d_dyn[:] = 0.0
        out.com_vel[:] = 0.0
        self.calls += k
        self.time_s += time.perf_counter() - t0
        return out
