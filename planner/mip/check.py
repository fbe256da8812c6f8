"""Independent checks of a MIP plan: footholds recomputed from the stances, and confirmation.

:func:`check_footsteps` knows nothing of the model: it takes the stances, recomputes each new
foot's distance to its surface's plane, its position against the polygon's edges (the centre,
or the whole rectangle), the step from the stance foot in the heading frame, the height
difference, and where the last stance's mean lies. :func:`confirm` runs the whole-sequence
optimizer on the stances (what the Fig. 7 runner must do with every MIP solution).
"""

from __future__ import annotations

import itertools
import time
from dataclasses import dataclass, field

import numpy as np

from planner.contact import Stance
from planner.mip.layout import StepLimits
from planner.optimizer import OptimizerError, SequenceResult, move_between
from planner.terrain import Environment


@dataclass
class FootstepReport:
    """Largest violations over the steps of a plan ([m]; <= tol is fine).

    Attributes:
        plane: distance of a new foot from its surface's plane.
        polygon: how far a new foot (centre, or rectangle corner) lies outside its polygon.
        step: how far a step leaves the step box (dx, dy) from the stance foot.
        height: excess of a height difference over the step height limit.
        advance: shortfall of a foot's forward advance over its previous hold.
        goal: distance of the last stance's mean feet position outside the goal disc.
        moves: feet that moved per step (must be exactly one foot, alternating).
    """

    plane: float = 0.0
    polygon: float = 0.0
    step: float = 0.0
    height: float = 0.0
    advance: float = 0.0
    goal: float = 0.0
    moves: list[str] = field(default_factory=list)

    def ok(self, tol: float = 1e-6) -> bool:
        worst = max(self.plane, self.polygon, self.step, self.height, self.advance, self.goal)
        alternating = all(a != b for a, b in itertools.pairwise(self.moves))
        return worst <= tol and alternating


def _outside(env: Environment, contact, size, footprint: bool) -> tuple[float, float]:
    """(plane distance, polygon violation) [m] of a foot contact on its surface."""
    s = env.surface(contact.surface)
    p = contact.position
    plane = abs(float(s.normal @ (p - s.vertices[0])))
    starts, inward = s.inward_edge_normals()
    pts = p[None, :]
    if footprint:
        hx, hy = 0.5 * size[0], 0.5 * size[1]
        local = np.array([[sx * hx, sy * hy, 0.0] for sx in (-1, 1) for sy in (-1, 1)])
        pts = p + local @ contact.rotation.T
    # distance outside = largest negative inward-normal offset over the edges and points
    off = np.einsum("ej,kej->ke", inward, pts[:, None, :] - starts[None, :, :])
    return plane, float(max(0.0, -off.min()))


def check_footsteps(
    env: Environment,
    stances: list[Stance],
    lim: StepLimits,
    foot_size: tuple[float, float],
    footprint: bool = False,
) -> FootstepReport:
    """Recompute a plan's footholds and steps (see the module docstring)."""
    rep = FootstepReport()
    yaw = float(stances[0].feet_yaw())
    rot = np.array([[np.cos(yaw), np.sin(yaw)], [-np.sin(yaw), np.cos(yaw)]])
    for a, b in itertools.pairwise(stances):
        foot, new = move_between(a, b)
        rep.moves.append(foot)
        other = b["right_foot" if foot == "left_foot" else "left_foot"]
        plane, poly = _outside(env, new, foot_size, footprint)
        rep.plane, rep.polygon = max(rep.plane, plane), max(rep.polygon, poly)
        d = rot @ (new.position - other.position)[:2]
        lat = lim.lateral(foot)
        step = max(lim.dx[0] - d[0], d[0] - lim.dx[1], lat[0] - d[1], d[1] - lat[1], 0.0)
        rep.step = max(rep.step, float(step))
        dz = abs(float(new.position[2] - other.position[2]))
        rep.height = max(rep.height, dz - lim.max_height)
        adv = float((rot @ (new.position - a[foot].position)[:2])[0])
        rep.advance = max(rep.advance, lim.min_move - adv)
    mean = stances[-1].feet_mean()[:2]
    rep.goal = max(0.0, float(np.linalg.norm(mean - np.asarray(env.goal.center))) - env.goal.radius)
    return rep


@dataclass
class Confirmation:
    """The whole-sequence optimizer's verdict on a MIP plan.

    Attributes:
        feasible: the optimizer found a dynamically feasible motion.
        status: its status; wall_s: its wall time, build included [s].
        result: the :class:`SequenceResult` (None when the plan had no stances).
    """

    feasible: bool
    status: str
    wall_s: float
    result: SequenceResult | None


def confirm(res, optimizer, start_com) -> Confirmation:
    """Solve the MIP plan ``res`` (a :class:`MipResult`) as one sequence from ``start_com`` [m]
    at rest: ``optimizer.solve_sequence(res.stances, start_com, zeros(3))``."""
    if not res.found or len(res.stances) < 2:
        return Confirmation(False, "no_plan", 0.0, None)
    t0 = time.perf_counter()
    try:
        out = optimizer.solve_sequence(res.stances, np.asarray(start_com, float), np.zeros(3))
    except OptimizerError as exc:  # solve_sequence reports bad input as a status already
        return Confirmation(False, f"invalid_input: {exc}", time.perf_counter() - t0, None)
    return Confirmation(bool(out.feasible), str(out.status), time.perf_counter() - t0, out)
