"""One MIP trial's solve: plan with a given number of contacts, confirm the reported plan.

The solve path of Fig. 7's MIP arm (:func:`planner.experiments.mip_arm.mip_trial`), with
SCIP's first incumbent and its time to the gap limit.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

from planner.mip.check import Confirmation, confirm
from planner.mip.solve import MipResult, plan_mip
from planner.robot import Robot
from planner.terrain import Environment

#: SCIP statuses that mean the solve stopped because the gap limit was met (optimal: gap 0)
GAP_REACHED = ("gaplimit", "optimal")


@dataclass(frozen=True)
class MipAttempt:
    """A planned and confirmed MIP trial.

    Attributes:
        res: the MIP's result (stances, SCIP status, times, gap).
        mip_s: wall time of the :func:`plan_mip` call, build and solve [s].
        confirmation: the whole-sequence optimizer on ``res.stances`` (status ``no_plan``
            without a solution).
    """

    res: MipResult
    mip_s: float
    confirmation: Confirmation

    def solver_times(self) -> dict[str, float | None]:
        """SCIP's figures of the trial: ``first_incumbent_s`` (build + time to its first
        solution [s]), ``gap_reached_s`` (build + solve until the gap limit was met [s]; None
        when the solve stopped otherwise, e.g. at the time cap) and ``final_gap`` (relative)."""
        r = self.res
        return {
            "first_incumbent_s": r.first_solution_s,
            "gap_reached_s": r.solve_s if r.found and r.status in GAP_REACHED else None,
            "final_gap": r.gap,
        }


def plan_and_confirm(
    env: Environment,
    robot: Robot,
    optimizer,
    n_contacts: int,
    cap_s: float,
    seed: int = 0,
    options: dict | None = None,
) -> MipAttempt:
    """Plan ``n_contacts`` contacts on ``env`` within ``cap_s`` [s] (SCIP seeded by ``seed``,
    ``options`` overriding :class:`MipOptions`), then confirm the reported plan with
    ``optimizer`` (a CentroidalOptimizer) from the scene's start CoM at rest."""
    t0 = time.perf_counter()
    res = plan_mip(env, robot, n_contacts, cap_s, seed=seed, options=options)
    mip_s = time.perf_counter() - t0
    conf = confirm(res, optimizer, env.start_com(robot.com_height))  # "no_plan" without one
    return MipAttempt(res, mip_s, conf)
