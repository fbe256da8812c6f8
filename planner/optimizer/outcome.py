"""One solve's outcome: an nlpsol call checked by recomputation, or a certificate's verdict."""

from __future__ import annotations

import time

import casadi as ca
import numpy as np

from planner.robot import Robot

from .check import check_trajectory
from .config import INTEGRATION, OptimizerConfig
from .problem import Built
from .result import TransitionResult
from .schedule import Schedule
from .trajectory import make_trajectory

SUCCESS = ("Solve_Succeeded", "Solved_To_Acceptable_Level")


def certified(name: str, message: str, t0: float) -> TransitionResult:
    """An infeasible result proved by certificate ``name`` (no solve), timed from t0 [s]
    (``time.perf_counter``)."""
    res = TransitionResult.failed(name, message)
    res.solve_time_s, res.solver = time.perf_counter() - t0, name
    return res


def checked_solve(
    solver: ca.Function,
    built: Built,
    sched: Schedule,
    args: dict,
    name: str,
    robot: Robot,
    config: OptimizerConfig,
    resolved_on_failure: bool = False,
) -> TransitionResult:
    """One nlpsol call on assembled arguments, its trajectory rebuilt and checked
    (:func:`check_trajectory`): feasible only if the solver succeeded and every constraint
    holds within ``config.feasibility_tol``.

    Args:
        solver: the nlpsol Function of ``built`` (or its Ipopt fallback).
        built: the build the arguments were assembled for (layout, key).
        sched: the schedule solved.
        args: nlpsol arguments (x0, bounds, p, multipliers).
        name: the solver's name in the result (``fatrop``, ``ipopt``, ``ipopt_fallback``, ...).
        robot, config: what the trajectory is rebuilt and checked with.
        resolved_on_failure: the caller solves again when the solver reports a failure (the
            fast path's fallback), so the failed iterate is never read: it is then neither
            rebuilt nor checked, and the result carries only the status, the iterations and
            the solve time.
    """
    t0 = time.perf_counter()
    sol = solver(**args)
    solve_s = time.perf_counter() - t0
    stats = solver.stats()
    status = str(stats.get("return_status", "unknown"))
    success = bool(stats.get("success", False)) or status in SUCCESS
    if resolved_on_failure and not success:
        res = TransitionResult.failed(status, f"solver: {status}")
        res.iterations = int(stats.get("iter_count", -1))
        res.solve_time_s, res.solver = solve_s, name
        return res
    x = np.asarray(sol["x"]).ravel()
    traj = make_trajectory(built.layout, sched, robot, config, x)
    report = check_trajectory(traj, robot)
    viol = report.max_violation
    feasible = success and viol <= config.feasibility_tol
    if feasible:
        message = ""
    elif not success:
        message = f"solver: {status}"
    else:
        name_, val = report.worst()
        message = f"solver converged but {name_} violated by {val:.3g}"
    objective = float(sol["f"])
    return TransitionResult(
        feasible=feasible,
        objective=objective if np.isfinite(objective) else float("inf"),
        com=traj.com[-1].copy(),
        com_vel=traj.lin_mom[-1] / robot.mass,
        status=status,
        message=message,
        iterations=int(stats.get("iter_count", -1)),
        solve_time_s=solve_s,
        trajectory=traj,
        max_violation=viol,
        violations=report.violations,
        integration=INTEGRATION,
        solver=name,
        raw={
            "key": built.key,
            "x": x,
            "lam_x": np.asarray(sol["lam_x"]).ravel(),
            "lam_g": np.asarray(sol["lam_g"]).ravel(),
        },
    )
