"""From an NLP solution vector to the physical-unit :class:`Trajectory` (world frame, SI)."""

from __future__ import annotations

import numpy as np

from planner.robot import EFFECTORS, Robot

from .config import INTEGRATION, OptimizerConfig
from .problem import NE, Layout, unpack
from .result import Trajectory
from .schedule import Schedule


def make_trajectory(
    lay: Layout, sched: Schedule, robot: Robot, config: OptimizerConfig, x: np.ndarray
) -> Trajectory:
    """Physical-unit trajectory from a solution vector ``x`` of the NLP with layout ``lay``."""
    states, ctrl = unpack(lay, x)
    n, mass, weight = lay.n, robot.mass, robot.weight
    active = np.array(sched.masks(), dtype=bool).reshape(n, NE)
    nan3 = np.full((n, NE, 3), np.nan)
    position, rpy, force = nan3.copy(), nan3.copy(), nan3.copy()
    cop = np.full((n, NE, 2), np.nan)
    torque = np.full((n, NE), np.nan)
    mu = np.full((n, NE), np.nan)
    for k, contacts in enumerate(sched.interval_contacts):
        for j, e in enumerate(EFFECTORS):
            c = contacts.get(e)
            if c is None:
                continue
            position[k, j], rpy[k, j], mu[k, j] = c.position, c.rpy, c.mu
            force[k, j] = weight * (c.rotation @ ctrl[k, j, 0:3])
            cop[k, j] = ctrl[k, j, 3:5]
            torque[k, j] = weight * ctrl[k, j, 5]
    knot_pos = np.full((n + 1, NE, 3), np.nan)
    for k, contacts in enumerate(sched.knot_contacts):
        for j, e in enumerate(EFFECTORS):
            if e in contacts:
                knot_pos[k, j] = contacts[e].position
    return Trajectory(
        times=config.dt * np.arange(n + 1),
        com=states[:, 0:3].copy(),
        lin_mom=mass * states[:, 3:6],
        ang_mom=mass * states[:, 6:9],
        active=active,
        position=position,
        rpy=rpy,
        mu=mu,
        force=force,
        cop=cop,
        torque_n=torque,
        knot_position=knot_pos,
        heading=np.asarray(sched.heading, dtype=float).copy(),
        box_center=np.asarray(sched.box_center, dtype=float).copy(),
        box_lo=config.final_com_lo,
        box_hi=config.final_com_hi,
        final_rest=sched.final_rest,
        cop_margin=config.cop_margin,
        torsion_factor=config.torsion_factor,
        integration=INTEGRATION,
    )
