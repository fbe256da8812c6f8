"""Footstep part of the MIP: foot positions, region assignment (big-M), step limits, goal.

Foot positions p_h [m] (world frame) are continuous; each step's binaries z_{j,r} (one per
candidate region, sum 1) switch its region's rows on: ``n_r . p = d_r`` and
``E_r p >= e_r`` (:mod:`planner.mip.regions`), each relaxed by a big-M sized from the box the
foothold lies in, so no row is looser than it needs to be.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from planner.mip.layout import Layout, StepLimits
from planner.mip.regions import Region


@dataclass
class Footsteps:
    """Handles of the footstep variables of a built model.

    Attributes:
        pos: per foothold, 3 SCIP variables or floats (the start contacts) [m].
        choice: per foothold, {region index: binary} (empty for the start contacts).
        cost: terms of the step cost (SCIP expressions).
    """

    pos: list[list] = field(default_factory=list)
    choice: list[dict[int, object]] = field(default_factory=list)
    cost: list = field(default_factory=list)


def _big_m(a: np.ndarray, rhs: float, lo: np.ndarray, hi: np.ndarray) -> float:
    """Smallest M with a . p >= rhs - M for every p in the box [lo, hi]."""
    worst = float(np.sum(np.where(a > 0, a * lo, a * hi)))
    return max(0.0, rhs - worst)


def _assign(model, quicksum, p, boxes, regions, cand, name: str) -> dict[int, object]:
    """Binaries of one foothold over its candidate regions and the rows they switch on."""
    lo, hi = boxes
    z = {r: model.addVar(f"{name}_z{r}", vtype="B") for r in cand}
    model.addCons(quicksum(z.values()) == 1, name=f"{name}_one")
    for r, zr in z.items():
        reg = regions[r]
        n_p = quicksum(float(reg.normal[i]) * p[i] for i in range(3))
        m_up = _big_m(-reg.normal, -reg.offset, lo, hi)
        m_dn = _big_m(reg.normal, reg.offset, lo, hi)
        model.addCons(n_p <= reg.offset + m_up * (1 - zr), name=f"{name}_r{r}_plane_hi")
        model.addCons(n_p >= reg.offset - m_dn * (1 - zr), name=f"{name}_r{r}_plane_lo")
        for e, (a, b) in enumerate(zip(reg.edge_normals, reg.edge_rhs, strict=True)):
            m = _big_m(a, float(b), lo, hi)
            expr = quicksum(float(a[i]) * p[i] for i in range(3))
            model.addCons(expr >= float(b) - m * (1 - zr), name=f"{name}_r{r}_e{e}")
    return z


def add_footsteps(
    model,
    quicksum,
    lay: Layout,
    start: tuple[np.ndarray, np.ndarray],
    regions: list[Region],
    fwd_bounds: np.ndarray,
    world_box: tuple[np.ndarray, np.ndarray],
    yaw: float,
    lim: StepLimits,
    goal: tuple[np.ndarray, float, int],
    cost: str,
) -> Footsteps:
    """Add footholds 2..N+1 with their assignment, step, advance and goal rows.

    Args:
        start: positions of footholds 0 and 1 [m].
        fwd_bounds: (N + 2, 2) bounds along the heading [m] (:func:`forward_bounds`).
        world_box: (lo, hi) world box of every foothold [m].
        yaw: the fixed heading of the feet [rad].
        goal: (centre (2,) [m], radius [m], polygon sides).
        cost: ``quadratic`` or ``l1`` step cost.
    """
    h = np.array([np.cos(yaw), np.sin(yaw), 0.0])
    side = np.array([-np.sin(yaw), np.cos(yaw), 0.0])
    fs = Footsteps([list(map(float, start[0])), list(map(float, start[1]))], [{}, {}])
    for hold in range(2, lay.n_steps + 2):
        lo, hi = world_box[0].copy(), world_box[1].copy()
        if abs(h[1]) < 1e-9:  # heading along +-x: the forward bounds are x bounds
            f = np.sort(fwd_bounds[hold] * h[0])
            lo[0], hi[0] = max(lo[0], f[0]), min(hi[0], f[1])
        p = [
            model.addVar(f"p{hold}_{a}", lb=float(lo[i]), ub=float(hi[i]))
            for i, a in enumerate("xyz")
        ]
        fs.pos.append(p)
        b = fwd_bounds[hold]
        cand = [
            r for r, reg in enumerate(regions) if reg.forward[1] >= b[0] and reg.forward[0] <= b[1]
        ]
        fs.choice.append(_assign(model, quicksum, p, (lo, hi), regions, cand, f"h{hold}"))
        fwd = quicksum(float(h[i]) * p[i] for i in range(3))
        if np.all(np.isfinite(b)) and b[0] <= b[1]:
            model.addCons(fwd >= float(b[0]), name=f"h{hold}_fwd_lo")
            model.addCons(fwd <= float(b[1]), name=f"h{hold}_fwd_hi")
    for j in range(1, lay.n_steps + 1):
        _step_rows(model, quicksum, fs, lay, j, h, side, lim, cost)
    _goal_rows(model, quicksum, fs, lay, goal)
    return fs


def _step_rows(model, quicksum, fs: Footsteps, lay: Layout, j: int, h, side, lim, cost) -> None:
    """Step j: the landing lies in the step box from the stance foot and ahead of its last hold."""
    new, stay, old = fs.pos[1 + j], fs.pos[j], fs.pos[j - 1]
    d = [new[i] - stay[i] for i in range(3)]
    fwd = quicksum(float(h[i]) * d[i] for i in range(2))
    lat = quicksum(float(side[i]) * d[i] for i in range(2))
    lat_lo, lat_hi = lim.lateral(lay.feet[1 + j])
    model.addCons(fwd >= lim.dx[0], name=f"s{j}_dx_lo")
    model.addCons(fwd <= lim.dx[1], name=f"s{j}_dx_hi")
    model.addCons(lat >= lat_lo, name=f"s{j}_dy_lo")
    model.addCons(lat <= lat_hi, name=f"s{j}_dy_hi")
    model.addCons(d[2] <= lim.max_height, name=f"s{j}_dz_hi")
    model.addCons(d[2] >= -lim.max_height, name=f"s{j}_dz_lo")
    move = [new[i] - old[i] for i in range(3)]
    model.addCons(
        quicksum(float(h[i]) * move[i] for i in range(2)) >= lim.min_move, name=f"s{j}_advance"
    )
    if cost == "quadratic":
        t = model.addVar(f"s{j}_cost", lb=0.0)
        model.addCons(t >= quicksum(m * m for m in move), name=f"s{j}_cost_def")
        fs.cost.append(t)
    else:
        for i, m in enumerate(move):
            t = model.addVar(f"s{j}_abs{i}", lb=0.0)
            model.addCons(t >= m, name=f"s{j}_abs{i}_p")
            model.addCons(t >= -m, name=f"s{j}_abs{i}_n")
            fs.cost.append(t)


def _goal_rows(model, quicksum, fs: Footsteps, lay: Layout, goal) -> None:
    """The last stance's mean feet position lies in the polygon inscribed in the goal disc."""
    centre, radius, sides = goal
    a, c = lay.final
    mean = [0.5 * (fs.pos[a][i] + fs.pos[c][i]) for i in range(2)]
    for k in range(int(sides)):
        ang = 2 * np.pi * (k + 0.5) / sides
        u = np.array([np.cos(ang), np.sin(ang)])
        expr = quicksum(float(u[i]) * (mean[i] - float(centre[i])) for i in range(2))
        model.addCons(expr <= radius * np.cos(np.pi / sides), name=f"goal{k}")
