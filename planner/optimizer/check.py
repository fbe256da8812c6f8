"""Independent physics check of a centroidal trajectory.

Recomputes, from the returned arrays only (physical units, world frame) and the robot model, every
constraint of the optimizer and reports the largest violation of each family in scaled units:
lengths [m], velocities (momentum / M) [m/s], angular momentum / M [m^2/s], forces in body weights.
Used by the optimizer to decide feasibility and by plan-file tests.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from planner.geometry import rpy_to_matrix
from planner.robot import EFFECTORS, Robot

from .config import INTEGRATION
from .result import Trajectory
from .schedule import shoulder_offset_world


@dataclass
class CheckReport:
    """Largest violation per constraint family (0 when satisfied), scaled units.

    Families: dynamics_com [m], dynamics_lin [m/s], dynamics_ang [m^2/s], normal_force,
    friction_cone (true cone mu), friction_pyramid (inner pyramid mu/sqrt 2), torsion [m] (all in
    body weights), cop [m], reach [m], com_box [m], initial_ang_mom [m^2/s], final_velocity [m/s],
    finite (1 when any value is NaN/inf).
    """

    violations: dict[str, float]

    @property
    def max_violation(self) -> float:
        return max(self.violations.values()) if self.violations else 0.0

    def ok(self, tol: float) -> bool:
        return self.max_violation <= tol

    def worst(self) -> tuple[str, float]:
        name = max(self.violations, key=self.violations.get)
        return name, self.violations[name]


def dynamics_residuals(
    times: np.ndarray,
    com: np.ndarray,
    lin_mom: np.ndarray,
    ang_mom: np.ndarray,
    force_world: np.ndarray,
    cop_world: np.ndarray,
    torque_world: np.ndarray,
    mass: float,
    gravity: np.ndarray,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Semi-implicit Euler residuals of the centroidal dynamics (paper eq. 3).

    l_{n+1} = l_n + dt (M g + sum f), r_{n+1} = r_n + dt l_{n+1} / M,
    k_{n+1} = k_n + dt sum((c_e - r_n) x f_e + tau_e), with c_e the CoP point in the world.

    Args:
        times: (N+1,) [s]; com, lin_mom, ang_mom: (N+1, 3) [m], [kg m/s], [kg m^2/s].
        force_world: (N, E, 3) [N], zero for inactive contacts; cop_world: (N, E, 3) [m];
        torque_world: (N, E, 3) [N m] (torque about the normal times the normal).
        mass: [kg]; gravity: (3,) [m/s^2].

    Returns:
        (N, 3) residuals of r [m], l / M [m/s], k / M [m^2/s].
    """
    dt = np.diff(times)[:, None]
    fsum = force_world.sum(axis=1)
    lin_next = lin_mom[:-1] + dt * (mass * np.asarray(gravity) + fsum)
    com_next = com[:-1] + dt * lin_mom[1:] / mass
    lever = cop_world - com[:-1, None, :]
    moment = np.cross(lever, force_world).sum(axis=1) + torque_world.sum(axis=1)
    ang_next = ang_mom[:-1] + dt * moment
    return (
        com[1:] - com_next,
        (lin_mom[1:] - lin_next) / mass,
        (ang_mom[1:] - ang_next) / mass,
    )


def _pos(x: np.ndarray) -> float:
    return float(np.max(x, initial=0.0)) if x.size else 0.0


def _reach_violation(traj: Trajectory, robot: Robot) -> float:
    """Largest reach-limit violation [m] over knots 1..N and the contacts held there: feet from
    the CoM, palms from the shoulder (rigid on the CoM, turned with the knot's heading)."""
    n = traj.n_intervals
    p = np.asarray(traj.knot_position[1 : n + 1])  # (N, E, 3)
    held = np.all(np.isfinite(p), axis=-1)
    if not held.any():
        return 0.0
    # shoulder minus CoM in the feet frame; zero for feet (schedule.shoulder_offset_world)
    off = np.array([shoulder_offset_world(robot, e, 0.0) for e in EFFECTORS])  # (E, 3)
    h = np.asarray(traj.heading[1 : n + 1], dtype=float)[:, None]
    c, s = np.cos(h), np.sin(h)
    off_w = np.stack([c * off[:, 0] - s * off[:, 1], s * off[:, 0] + c * off[:, 1]], axis=-1)
    off_w = np.concatenate([off_w, np.broadcast_to(off[:, 2], (n, len(EFFECTORS)))[..., None]], -1)
    d = np.linalg.norm(np.asarray(traj.com[1 : n + 1])[:, None, :] + off_w - p, axis=-1)
    lims = np.array([robot.reach(e) for e in EFFECTORS])  # (E, 2)
    viol = np.maximum(lims[:, 0] - d, d - lims[:, 1])[held]
    return float(max(0.0, viol.max()))


def _box_violation(traj: Trajectory) -> float:
    """Largest violation [m] of the CoM box at the knots that have one (heading frame)."""
    n = traj.n_intervals
    b = np.asarray(traj.box_center[1 : n + 1], dtype=float)
    has = np.all(np.isfinite(b), axis=-1)
    if not has.any():
        return 0.0
    h = np.asarray(traj.heading[1 : n + 1], dtype=float)[has]
    d = np.asarray(traj.com[1 : n + 1])[has] - b[has]
    ch, sh = np.cos(h), np.sin(h)
    loc = np.stack([ch * d[:, 0] + sh * d[:, 1], -sh * d[:, 0] + ch * d[:, 1], d[:, 2]], axis=1)
    lo, hi = np.asarray(traj.box_lo), np.asarray(traj.box_hi)
    return float(max(0.0, (lo - loc).max(), (loc - hi).max()))


def check_trajectory(traj: Trajectory, robot: Robot) -> CheckReport:
    """Recompute every optimizer constraint on ``traj``; see :class:`CheckReport`."""
    v: dict[str, float] = {}
    arrays = [traj.times, traj.com, traj.lin_mom, traj.ang_mom]
    act = np.asarray(traj.active, dtype=bool)
    for a in (traj.force, traj.cop, traj.torque_n, traj.position, traj.rpy):
        arrays.append(np.asarray(a)[act])
    if not all(np.all(np.isfinite(a)) for a in arrays):
        return CheckReport({"finite": 1.0})
    if traj.integration != INTEGRATION:
        raise ValueError(f"cannot check integration scheme {traj.integration!r}")
    weight, mass = robot.weight, robot.mass
    rot = rpy_to_matrix(np.where(act[..., None], traj.rpy, 0.0))  # (N, E, 3, 3)
    force = np.where(act[..., None], traj.force, 0.0)
    cop = np.where(act[..., None], traj.cop, 0.0)
    tq = np.where(act, traj.torque_n, 0.0)
    pos = np.where(act[..., None], traj.position, 0.0)
    cop_world = pos + rot[..., 0] * cop[..., :1] + rot[..., 1] * cop[..., 1:2]
    torque_world = rot[..., 2] * tq[..., None]
    res = dynamics_residuals(
        traj.times,
        traj.com,
        traj.lin_mom,
        traj.ang_mom,
        force,
        cop_world,
        torque_world,
        mass,
        np.asarray(robot.gravity),
    )
    for name, r in zip(("dynamics_com", "dynamics_lin", "dynamics_ang"), res, strict=True):
        v[name] = float(np.abs(r).max(initial=0.0))
    fc = np.einsum("neji,nej->nei", rot, force)[act] / weight  # contact frame, body weights
    mu = np.asarray(traj.mu)[act]
    fn = fc[:, 2]
    v["normal_force"] = _pos(-fn)
    v["friction_cone"] = _pos(np.hypot(fc[:, 0], fc[:, 1]) - mu * fn)
    c = mu / np.sqrt(2.0)
    v["friction_pyramid"] = _pos(np.maximum(np.abs(fc[:, 0]), np.abs(fc[:, 1])) - c * fn)
    sizes = np.array([robot.support(e) for e in EFFECTORS])  # (E, 2)
    sizes = np.broadcast_to(sizes, (*act.shape, 2))[act]
    v["cop"] = _pos(np.abs(cop[act]) - 0.5 * traj.cop_margin * sizes)
    ct = traj.torsion_factor * mu * 0.5 * sizes.min(axis=1)  # [m]
    v["torsion"] = _pos(np.abs(tq[act]) / weight - ct * fn)
    v["reach"] = _reach_violation(traj, robot)
    v["com_box"] = _box_violation(traj)
    v["initial_ang_mom"] = float(np.abs(traj.ang_mom[0]).max() / mass)
    v["final_velocity"] = float(np.abs(traj.lin_mom[-1]).max() / mass) if traj.final_rest else 0.0
    return CheckReport(v)
