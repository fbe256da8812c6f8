"""Simplified dynamics of the MIP: CoM, point-contact forces in friction pyramids, reach, box.

The model is the whole-sequence optimizer's (:mod:`planner.optimizer.problem`) with its contact
wrenches restricted to point contacts at the foot centres (CoP at the centre, no torsion) and
without the angular momentum. Per interval k (``dt`` [s]) and foothold h in contact, the force
f_kh [body weights] is a world-frame vector; the semi-implicit Euler steps are the optimizer's:

    v_{k+1} = v_k + dt |g| (g_hat + sum_h f_kh),      c_{k+1} = c_k + dt v_{k+1}.

The angular momentum is left out: in the optimizer it is a free state (only weighed in the
cost, never bounded), so the bilinear moment (p_h - c_k) x f_kh changes none of its feasible
set; what [26] bounds with a convex relaxation only enters its cost. Friction is the optimizer's
inscribed pyramid |t_i . f| <= mu / sqrt(2) n . f in the contact frame of the foothold's region,
a row per region that the region's binary switches on (big-M = the row's largest value over the
force box). Reach at every knot as the optimizer's: |c_k - p_h| <= max leg reach (a convex
quadratic row, or an inscribed box), and c_kz - p_hz >= min reach (which implies
|c_k - p_h| >= min reach); the CoM box at the end of every step; rest at the last knot.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from planner.mip.footsteps import Footsteps
from planner.mip.layout import Layout
from planner.mip.regions import Region
from planner.optimizer import OptimizerConfig
from planner.robot import Robot


@dataclass
class Dynamics:
    """Handles of the dynamics variables: CoM [m], velocity [m/s] per knot, forces per interval
    ({foothold: 3 variables} [body weights]) and the rate cost terms."""

    com: list[list] = field(default_factory=list)
    vel: list[list] = field(default_factory=list)
    force: list[dict[int, list]] = field(default_factory=list)
    cost: list = field(default_factory=list)


def _friction_rows(frame: np.ndarray, mu: float) -> np.ndarray:
    """(4, 3) rows A with A f <= 0 <=> f in the inscribed pyramid of the contact frame."""
    t1, t2, n = frame[:, 0], frame[:, 1], frame[:, 2]
    cf = mu / np.sqrt(2.0)
    return np.array([t1 - cf * n, -t1 - cf * n, t2 - cf * n, -t2 - cf * n])


def _contact_forces(model, quicksum, k, hold, fs, regions, start_regions, fmax) -> list:
    """Force of foothold ``hold`` on interval k and its friction rows."""
    f = [model.addVar(f"f{k}_{hold}_{a}", lb=(0.0 if a == "z" else -fmax), ub=fmax) for a in "xyz"]
    if hold < 2:  # a start contact: its region is known
        for i, row in enumerate(
            _friction_rows(start_regions[hold].frame, start_regions[hold].surface.mu)
        ):
            model.addCons(
                quicksum(float(row[a]) * f[a] for a in range(3)) <= 0, name=f"fr{k}_{hold}_{i}"
            )
        return f
    for r, z in fs.choice[hold].items():
        reg = regions[r]
        for i, row in enumerate(_friction_rows(reg.frame, reg.surface.mu)):
            m = fmax * float(np.abs(row).sum())
            expr = quicksum(float(row[a]) * f[a] for a in range(3))
            model.addCons(expr <= m * (1 - z), name=f"fr{k}_{hold}_r{r}_{i}")
    return f


def add_dynamics(
    model,
    quicksum,
    lay: Layout,
    fs: Footsteps,
    regions: list[Region],
    start_regions: tuple[Region, Region],
    robot: Robot,
    config: OptimizerConfig,
    com0: np.ndarray,
    yaw: float,
    opts,
) -> Dynamics:
    """Add the CoM trajectory, forces and their rows over the layout's intervals."""
    dt, gn = config.dt, float(np.linalg.norm(robot.gravity))
    ghat = np.asarray(robot.gravity) / gn
    dyn = Dynamics(com=[list(map(float, com0))], vel=[[0.0, 0.0, 0.0]])
    for k, holds in enumerate(lay.interval_holds):
        forces = {
            h: _contact_forces(model, quicksum, k, h, fs, regions, start_regions, opts.force_max)
            for h in holds
        }
        dyn.force.append(forces)
        rate = [float(ghat[i]) + quicksum(f[i] for f in forces.values()) for i in range(3)]
        last = k + 1 == lay.n_intervals
        v = [0.0] * 3 if last else [model.addVar(f"v{k + 1}_{a}", lb=-5, ub=5) for a in "xyz"]
        c = [model.addVar(f"c{k + 1}_{a}", lb=-1e3, ub=1e3) for a in "xyz"]
        for i in range(3):
            # written as "... == 0": v may be the constant 0 (rest at the last knot)
            model.addCons(v[i] - dyn.vel[k][i] - dt * gn * rate[i] == 0, name=f"dv{k}_{i}")
            model.addCons(c[i] - dyn.com[k][i] - dt * v[i] == 0, name=f"dc{k}_{i}")
        dyn.vel.append(v)
        dyn.com.append(c)
        _rate_cost(model, quicksum, dyn, rate, k, dt, opts.cost)
    for k in range(1, lay.n_intervals + 1):
        for h in lay.knot_holds[k]:
            _reach_rows(
                model, quicksum, dyn.com[k], fs.pos[h], robot.leg_reach, opts.reach, f"{k}_{h}"
            )
    for k, (a, b) in lay.box_knots:
        _box_rows(model, dyn.com[k], fs.pos[a], fs.pos[b], robot.com_height, yaw, config, k)
    return dyn


def _rate_cost(model, quicksum, dyn: Dynamics, rate, k: int, dt: float, cost: str) -> None:
    """Cost terms of the linear momentum rate of interval k [body weights]."""
    if cost == "quadratic":
        t = model.addVar(f"rate{k}_cost", lb=0.0)
        model.addCons(t >= dt * quicksum(r * r for r in rate), name=f"rate{k}_cost_def")
        dyn.cost.append(t)
        return
    for i, r in enumerate(rate):
        t = model.addVar(f"rate{k}_abs{i}", lb=0.0)
        model.addCons(t >= r, name=f"rate{k}_abs{i}_p")
        model.addCons(t >= -r, name=f"rate{k}_abs{i}_n")
        dyn.cost.append(dt * t)


def reach_box(reach_max: float) -> tuple[float, float]:
    """Half extents (horizontal, vertical) [m] of the box inscribed in the reach ball:
    horizontal 0.4 of the radius, vertical the rest (2 a^2 + b^2 = R^2)."""
    a = 0.4 * reach_max
    return a, float(np.sqrt(reach_max**2 - 2 * a * a))


def _reach_rows(model, quicksum, c, p, reach, mode: str, name: str) -> None:
    """|c - p| <= reach max (ball or inscribed box) and c_z - p_z >= reach min."""
    d = [c[i] - p[i] for i in range(3)]
    model.addCons(d[2] >= reach[0], name=f"reach{name}_lo")
    if mode == "quadratic":
        model.addCons(quicksum(x * x for x in d) <= reach[1] ** 2, name=f"reach{name}_hi")
        return
    a, b = reach_box(reach[1])
    for i, lim in ((0, a), (1, a)):
        model.addCons(d[i] <= lim, name=f"reach{name}_{i}_hi")
        model.addCons(d[i] >= -lim, name=f"reach{name}_{i}_lo")
    model.addCons(d[2] <= b, name=f"reach{name}_z_hi")


def _box_rows(model, c, pa, pb, com_height, yaw, config: OptimizerConfig, k: int) -> None:
    """The CoM box about mean feet + [0, 0, com_height], in the heading frame."""
    d = [c[i] - 0.5 * (pa[i] + pb[i]) - (com_height if i == 2 else 0.0) for i in range(3)]
    cs, sn = np.cos(yaw), np.sin(yaw)
    local = [cs * d[0] + sn * d[1], -sn * d[0] + cs * d[1], d[2]]
    for i in range(3):
        model.addCons(local[i] >= config.final_com_lo[i], name=f"box{k}_{i}_lo")
        model.addCons(local[i] <= config.final_com_hi[i], name=f"box{k}_{i}_hi")
