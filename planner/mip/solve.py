"""plan_mip: build the mixed-integer contact planning problem, solve it with SCIP, read stances.

pyscipopt is imported here, on the first call, so that the planner's import chain does not need
it.
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from planner.conf import defaults
from planner.contact import Contact, Stance
from planner.errors import ConfigError, DyncontactError
from planner.geometry import frame_from_normal, matrix_to_rpy
from planner.mip.dynamics import Dynamics, add_dynamics
from planner.mip.footsteps import Footsteps, add_footsteps
from planner.mip.layout import Layout, StepLimits, forward_bounds, make_layout
from planner.mip.options import MipOptions
from planner.mip.regions import Region, foot_regions, make_region
from planner.optimizer import OptimizerConfig
from planner.robot import Robot
from planner.terrain import Environment
from planner.transitions.foot import KinematicLimits
from planner.transitions.steps import load_step_set

#: SCIP statuses with a solution to read
_FOUND = (
    "optimal",
    "gaplimit",
    "timelimit",
    "sollimit",
    "bestsollimit",
    "nodelimit",
    "userinterrupt",
)


@dataclass
class MipResult:
    """Outcome of :func:`plan_mip`.

    Attributes:
        found: a solution was found (``stances`` holds it).
        status: SCIP's status (``optimal``, ``gaplimit``, ``timelimit``, ``infeasible``, ...).
        stances: the start stance first, then one stance per step (what
            ``CentroidalOptimizer.solve_sequence(stances, com0, vel0)`` takes); empty if none.
        solve_s: wall time of build and solve [s].
        build_s: wall time of the build [s].
        objective: the MIP objective of the solution (None without one).
        n_contacts: contacts of the plan (2 start contacts + one per step).
        message: what happened, in words.
        first_solution_s: build time plus SCIP's time to its first solution [s] (None: none).
        gap: SCIP's relative gap at the end (None without a solution).
        stats: model size (variables, binaries, constraints, candidate regions per step).
        first_stances: the stances of SCIP's first solution (the same as ``stances`` when it
            found one only).
    """

    found: bool
    status: str
    stances: list[Stance]
    solve_s: float
    build_s: float
    objective: float | None
    n_contacts: int
    message: str
    first_solution_s: float | None = None
    gap: float | None = None
    stats: dict[str, Any] = field(default_factory=dict)
    first_stances: list[Stance] = field(default_factory=list)


def scip():
    """The pyscipopt module, or a DyncontactError saying how to install it."""
    try:
        import pyscipopt
    except ImportError as exc:
        raise DyncontactError(
            "the mixed-integer planner (planner.mip) needs SCIP's Python interface pyscipopt: "
            "run `pip install -c constraints.txt pyscipopt` or `make setup`"
        ) from exc
    return pyscipopt


@dataclass
class _Built:
    model: Any
    lay: Layout
    regions: list[Region]
    fs: Footsteps
    dyn: Dynamics
    yaw: float


def step_limits(name: str) -> tuple[StepLimits, KinematicLimits]:
    """The MIP's step limits and the kinematic limits of conf/transitions/<name>.yaml."""
    cfg = defaults(f"transitions/{name}.yaml")
    kin = KinematicLimits.from_config(cfg.get("kinematics"))
    return StepLimits.of(load_step_set(cfg), kin.max_step_height, kin.min_move), kin


def build_model(
    env: Environment,
    robot: Robot,
    n_contacts: int,
    opts: MipOptions,
    config: OptimizerConfig,
    com0: np.ndarray,
) -> _Built:
    """The SCIP model of an ``n_contacts`` plan on ``env`` (not solved)."""
    ps = scip()
    lim, kin = step_limits(opts.transitions)
    yaw = float(env.start.feet_yaw())
    lay = make_layout(n_contacts - 2, opts.first_foot, config)
    regions = foot_regions(
        env, yaw, robot.foot_size, robot.max_foot_tilt, kin.foot_margin, opts.footprint
    )
    first = env.start[lay.feet[0]], env.start[lay.feet[1]]
    start_regions = tuple(
        make_region(env.surface(c.surface), yaw, robot.foot_size, kin.foot_margin, opts.footprint)
        for c in first
    )
    heading = np.array([np.cos(yaw), np.sin(yaw), 0.0])
    centre = np.asarray(env.goal.center, dtype=float)
    g = float(centre @ heading[:2])
    fwd = forward_bounds(
        lay,
        (float(first[0].position @ heading), float(first[1].position @ heading)),
        (g - env.goal.radius, g + env.goal.radius),
        lim,
    )
    lo, hi = env.bounds()
    box = (lo - 0.5, hi + 0.5)
    model = ps.Model("dyncontact_mip")
    fs = add_footsteps(
        model,
        ps.quicksum,
        lay,
        (first[0].position, first[1].position),
        regions,
        fwd,
        box,
        yaw,
        lim,
        (centre, float(env.goal.radius), opts.goal_sides),
        opts.cost,
    )
    dyn = add_dynamics(
        model, ps.quicksum, lay, fs, regions, start_regions, robot, config, com0, yaw, opts
    )
    model.setObjective(
        opts.step_weight * ps.quicksum(fs.cost) + opts.rate_weight * ps.quicksum(dyn.cost),
        "minimize",
    )
    return _Built(model, lay, regions, fs, dyn, yaw)


def _configure(model, time_limit_s: float, seed: int, opts: MipOptions) -> None:
    ps = scip()
    if not opts.verbose:
        model.hideOutput()
    model.setParam("limits/time", max(float(time_limit_s), 0.01))
    model.setParam("limits/gap", float(opts.gap))
    if opts.solutions:
        model.setParam("limits/solutions", int(opts.solutions))
    model.setParam("randomization/randomseedshift", int(seed) % 2**31)
    model.setParam("parallel/maxnthreads", int(opts.threads))
    model.setParam("lp/threads", int(opts.threads))
    # SCIP's wheel links its own Ipopt and MUMPS; calling them in a process that has loaded
    # CasADi's corrupts the heap (munmap_chunk(): invalid pointer, in subnlp on the convex reach
    # rows). The NLP relaxation is only used by heuristics here: off.
    model.setParam("nlp/disable", True)
    if opts.emphasis != "default":
        model.setEmphasis(getattr(ps.SCIP_PARAMEMPHASIS, opts.emphasis.upper()))


def plan_mip(
    env: Environment,
    robot: Robot,
    n_contacts: int,
    time_limit_s: float,
    seed: int = 0,
    options: MipOptions | Mapping[str, Any] | None = None,
    optimizer_config: OptimizerConfig | None = None,
) -> MipResult:
    """Plan ``n_contacts`` foot contacts from ``env``'s start stance to its goal with SCIP.

    Args:
        env: the scene (its ground surfaces are the footholds' regions).
        robot: the robot model (mass, gravity, foot size, leg reach, tilt limit).
        n_contacts: contacts of the plan, the 2 start contacts included (>= 3).
        time_limit_s: cap on build plus solve [s] (SCIP's ``limits/time`` gets the rest).
        seed: SCIP's random seed shift.
        options: :class:`MipOptions` or a mapping of its fields (defaults conf/mip/default.yaml).
        optimizer_config: timing, CoM box and reach settings shared with the optimizer that
            confirms the plan (defaults conf/optimizer/fast.yaml).

    Returns:
        A :class:`MipResult`; ``found`` False when SCIP proves infeasibility or stops without a
        solution.
    """
    if (
        isinstance(n_contacts, bool)
        or not isinstance(n_contacts, (int, np.integer))
        or n_contacts < 3
    ):
        raise ConfigError(
            "plan_mip: n_contacts must be an integer >= 3 (the 2 start contacts and a step), "
            f"got {n_contacts!r}"
        )
    opts = MipOptions.of(options)
    config = optimizer_config or OptimizerConfig()
    t0 = time.perf_counter()
    built = build_model(env, robot, int(n_contacts), opts, config, env.start_com(robot.com_height))
    build_s = time.perf_counter() - t0
    model = built.model
    # the cap covers the whole trial: SCIP gets what the build left of it
    _configure(model, float(time_limit_s) - build_s, seed, opts)
    model.optimize()
    return _result(env, built, int(n_contacts), time.perf_counter() - t0, build_s)


def _result(env: Environment, built: _Built, n_contacts: int, solve_s: float, build_s: float):
    """The :class:`MipResult` of a solved model."""
    model = built.model
    status = str(model.getStatus())
    stats = {
        "variables": model.getNVars(transformed=False),
        "binaries": sum(len(c) for c in built.fs.choice),
        "constraints": model.getNConss(transformed=False),
        "regions_per_step": [len(c) for c in built.fs.choice[2:]],
        "nodes": model.getNNodes(),
    }
    sols = model.getSols()
    if not sols or status not in _FOUND:
        msg = f"SCIP stopped with status {status} and no solution"
        return MipResult(False, status, [], solve_s, build_s, None, n_contacts, msg, stats=stats)
    first = min(sols, key=model.getSolTime)
    return MipResult(
        True,
        status,
        read_stances(env, built, model, model.getBestSol()),
        solve_s,
        build_s,
        float(model.getObjVal()),
        n_contacts,
        f"SCIP {status}: {len(sols)} solution(s), gap {model.getGap():.3g}",
        first_solution_s=build_s + float(model.getSolTime(first)),
        gap=float(model.getGap()),
        stats=stats,
        first_stances=read_stances(env, built, model, first),
    )


def read_stances(env: Environment, built: _Built, model, sol) -> list[Stance]:
    """The start stance and one stance per step of the SCIP solution ``sol``.

    Each foot is projected onto its region's plane (the rows hold to SCIP's 1e-6 feasibility
    tolerance; the projection moves it by no more) and gets that region's contact frame at the
    fixed yaw.
    """
    stances = [env.start]
    current = dict(env.start.items())
    for hold in range(2, built.lay.n_steps + 2):
        choice = built.fs.choice[hold]
        r = max(choice, key=lambda k: model.getSolVal(sol, choice[k]))
        reg = built.regions[r]
        p = np.array([model.getSolVal(sol, v) for v in built.fs.pos[hold]])
        p = p - (reg.normal @ p - reg.offset) * reg.normal
        foot = built.lay.feet[hold]
        rpy = matrix_to_rpy(frame_from_normal(reg.normal, built.yaw))
        current[foot] = Contact(foot, p, rpy, reg.surface.id, reg.surface.mu)
        stances.append(Stance(tuple(current.values())))
    return stances
