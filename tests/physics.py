"""Shared physics checks of the optimizer tests: constraints and the objective recomputed from a
returned trajectory's arrays alone, independently of the NLP's expressions."""

from __future__ import annotations

import numpy as np

from planner.geometry import rpy_to_matrix
from planner.optimizer import INTEGRATION, OptimizerConfig, check_trajectory
from planner.optimizer.check import dynamics_residuals
from planner.optimizer.sequence import SEQUENCE_STOP
from planner.robot import EFFECTORS, Robot

#: largest dynamics residual of a converged solve ([m], [m/s], [m^2/s])
TOL_DYN = 1e-6
#: largest recomputed residual of a whole sequence, which stops at Ipopt's acceptable level
#: (``SEQUENCE_STOP``: NLP rows violated by up to v = 1e-5). A dynamics residual adds a gap
#: row's violation (state units) to the wrench-sum rows' (body weights, entering the state
#: through dt |g| ~ 1.96): at most v (1 + dt |g|), about 3e-5
TOL_SEQUENCE = SEQUENCE_STOP["acceptable_constr_viol_tol"] * (
    1.0 + OptimizerConfig().dt * float(np.linalg.norm(Robot().gravity))
)


def assert_physical(
    res, robot: Robot, final_rest: bool = False, tol_dyn: float = TOL_DYN, tol_path: float = 1e-5
) -> None:
    """Recompute every constraint on the returned trajectory: dynamics residuals below
    ``tol_dyn``, path constraints (friction, CoP, torsion, reach, CoM box) below ``tol_path``."""
    traj = res.trajectory
    rep = check_trajectory(traj, robot)
    v = rep.violations
    for key in ("dynamics_com", "dynamics_lin", "dynamics_ang"):
        assert v[key] < tol_dyn, (key, v[key])
    for key in ("friction_cone", "friction_pyramid", "normal_force", "cop", "torsion"):
        assert v[key] < tol_path, (key, v[key])
    assert v["reach"] < tol_path and v["com_box"] < tol_path
    assert traj.integration == INTEGRATION == res.integration
    # Direct spot checks, independent of the checker's code paths.
    act = traj.active
    f_c = np.einsum("neji,nej->nei", _rot(traj.rpy[act]), traj.force[act][:, None, :])[:, 0]
    assert np.all(f_c[:, 2] >= -1e-6 * robot.weight)
    mu = traj.mu[act]
    assert np.all(np.hypot(f_c[:, 0], f_c[:, 1]) <= mu * f_c[:, 2] + 1e-5 * robot.weight)
    assert np.all(np.isnan(traj.force[~act]))
    if final_rest:
        assert np.linalg.norm(traj.lin_mom[-1]) / robot.mass < 1e-6
    np.testing.assert_allclose(res.com, traj.com[-1])


def _rot(rpy: np.ndarray) -> np.ndarray:
    return rpy_to_matrix(rpy)[:, None]


def objective_from_trajectory(traj, robot: Robot, config: OptimizerConfig) -> float:
    """The documented objective (docs/optimizer.md), recomputed from a returned trajectory:
    momenta, rates and torques in SI units, forces in body weights, independently of the NLP's
    expressions (which hold scaled quantities)."""
    w = config.weights
    weight = robot.mass * float(np.linalg.norm(robot.gravity))
    dt = traj.dt[:, None]
    lin, ang = traj.lin_mom, traj.ang_mom
    lin_rate = np.diff(traj.lin_mom, axis=0) / dt
    ang_rate = np.diff(traj.ang_mom, axis=0) / dt
    total = w.lin_mom * np.sum(lin[1:] ** 2) + w.ang_mom * np.sum(ang[1:] ** 2)
    total += w.lin_mom_rate * np.sum(lin_rate**2) + w.ang_mom_rate * np.sum(ang_rate**2)
    for k, j in zip(*np.nonzero(traj.active), strict=True):
        f_c = rpy_to_matrix(traj.rpy[k, j]).T @ traj.force[k, j] / weight
        lx, ly = robot.support(EFFECTORS[j])
        z = traj.cop[k, j]
        total += w.force * f_c @ f_c + w.lateral_force * (f_c[0] ** 2 + f_c[1] ** 2)
        total += w.cop * ((z[0] / lx) ** 2 + (z[1] / ly) ** 2)
        total += w.torque * traj.torque_n[k, j] ** 2
    assert np.allclose(traj.dt, config.dt)
    return float(config.dt * total)


#: a flat three-row rubble field, goal 1.2 m ahead: a quick planning problem
FLAT = [
    "env=rubble_field",
    "env.max_tilt_deg=0.001",
    "+env.start_tilt_deg=0.0",
    "+env.rows=3",
    "+env.goal_x=1.2",
]


def check_plan_physics(data: dict, robot: Robot) -> None:
    """Recompute the physics of a plan file from its numbers only."""
    from planner.terrain import Environment

    env = Environment.from_dict(
        {
            "surfaces": data["surfaces"],
            "goal": data["goal"],
            "start": data["stances"][0],
            "name": data["env"],
        }
    )
    steps = data["dynamics"]["steps"]
    eff = ("left_foot", "right_foot", "left_palm", "right_palm")
    n = len(steps) - 1
    times = np.array([s["t"] for s in steps])
    com = np.array([s["com"] for s in steps])
    lin = np.array([s["lin_mom"] for s in steps])
    ang = np.array([s["ang_mom"] for s in steps])
    force, cop_w, tq_w = np.zeros((n, 4, 3)), np.zeros((n, 4, 3)), np.zeros((n, 4, 3))
    weight = robot.weight
    sid = {s.id: i for i, s in enumerate(env.surfaces)}
    contact_poses = {
        (c["effector"], tuple(np.round(c["position"], 9))): c["surface"] for c in data["contacts"]
    }
    for k, s in enumerate(steps[:-1]):
        assert "left_foot" in s["contacts"] or "right_foot" in s["contacts"]
        for e, c in s["contacts"].items():
            R = rpy_to_matrix(np.asarray(c["rpy"]))
            f = np.asarray(c["force"])
            fc = R.T @ f / weight
            srf = env.surface(contact_poses[(e, tuple(np.round(c["position"], 9)))])
            # the contact presses on its surface: frame z along the surface normal, its friction
            assert np.allclose(R[:, 2], srf.normal, atol=1e-9)
            assert c["mu"] == srf.mu
            assert fc[2] >= -1e-6
            assert np.hypot(fc[0], fc[1]) <= srf.mu * fc[2] + 1e-3  # friction cone
            half = 0.5 * np.asarray(data["robot"]["support"][e])
            assert np.all(np.abs(c["cop"]) <= half + 1e-6)  # CoP in the rectangle
            key = (e, tuple(np.round(c["position"], 9)))
            assert key in contact_poses
            i = sid[contact_poses[key]]
            assert env.queries.footprint_inside(
                np.array([i]),
                np.asarray(c["position"])[None],
                R[None],
                tuple(data["robot"]["support"][e]),
            )[0]
            j = eff.index(e)
            force[k, j] = f
            cop_w[k, j] = np.asarray(c["position"]) + R[:, :2] @ np.asarray(c["cop"])
            tq_w[k, j] = R[:, 2] * c["torque_n"]
    res = dynamics_residuals(
        times, com, lin, ang, force, cop_w, tq_w, robot.mass, np.asarray(data["robot"]["gravity"])
    )
    # whole sequences stop at Ipopt's acceptable level (SEQUENCE_STOP): residuals up to ~3e-5
    assert max(float(np.abs(r).max()) for r in res) < TOL_SEQUENCE
    assert np.abs(lin[-1] / robot.mass).max() < 1e-6  # comes to rest
    assert env.goal.contains(
        np.mean(
            [c["position"] for c in data["stances"][-1] if c["effector"].endswith("foot")], axis=0
        )
    )
