"""Plan files (schema ``dyncontact.plan/1``): writer, reader, the Fig. 8 metrics and a summary.

Keys: schema, env, seed, planner, model, surfaces, robot, success, solutions,
tested_sequences, contacts, timings, dynamics, metrics; plus planning_success, message, stances,
predicted_com, search and goal.

``dynamics.steps`` has one entry per knot of the optimized trajectory: ``t`` [s], ``com`` [m],
``lin_mom`` [kg m/s], ``ang_mom`` [kg m^2/s] at the knot, and ``contacts``, the wrenches applied
from ``t`` to the next knot (``force`` [N, world], ``cop`` [m, contact frame], ``torque_n`` [N m,
about the contact normal]); the last knot has no wrenches (empty ``contacts``).

``metrics`` (Fig. 8 columns 4-12, means over the trajectory; forces in body weights):
objective, lin_mom [kg m/s], lin_mom_rate [kg m/s^2], ang_mom [kg m^2/s], ang_mom_rate [N m],
force_rms (RMS over contacts of |f| / Mg per step), torque [N m] (|torque_n|), lateral_force
(|f_xy| in the contact frame / Mg), cop_clearance [m] (distance of the CoP to the rectangle's
boundary).
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from planner.atomic import write_text
from planner.errors import DyncontactError
from planner.geometry import rpy_to_matrix
from planner.robot import Robot

SCHEMA = "dyncontact.plan/1"
REQUIRED = ("schema", "env", "seed", "planner", "model", "surfaces", "robot", "success")
REQUIRED += ("solutions", "tested_sequences", "contacts", "timings", "dynamics", "metrics")
METRICS = ("objective", "lin_mom", "lin_mom_rate", "ang_mom", "ang_mom_rate", "force_rms")
METRICS += ("torque", "lateral_force", "cop_clearance")


def _contact(c) -> dict:
    """A contact as plan files list it (its friction is its surface's)."""
    return {k: v for k, v in c.to_dict().items() if k != "mu"}


def plan_contacts(path) -> list:
    """The contacts of a search path: the start stance's, then each move's new contact."""
    if not path:
        return []
    return [*path[0].stance.contacts, *(s.move[1] for s in path[1:] if s.move and s.move[1])]


def num_contacts(path) -> int:
    """Contacts of a sequence: the start stance's plus one per move to a new contact."""
    return len(plan_contacts(path))


def _clean(obj):
    """NaN/inf -> None, recursively, so plan files are strict JSON."""
    if isinstance(obj, float):
        return obj if np.isfinite(obj) else None
    if isinstance(obj, Mapping):
        return {k: _clean(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_clean(v) for v in obj]
    return obj


def dynamics_steps(traj) -> list[dict]:
    """Knot-by-knot steps of a :class:`planner.optimizer.Trajectory` (see module docstring)."""
    steps = []
    for n in range(len(traj.times)):
        contacts = {}
        if n < traj.n_intervals:
            for e, w in traj.contacts(n).items():
                contacts[e] = {
                    "position": w.position.tolist(),
                    "rpy": w.rpy.tolist(),
                    "force": w.force_world.tolist(),
                    "cop": w.cop_contact.tolist(),
                    "torque_n": float(w.torque_n),
                    "mu": float(w.mu),
                }
        steps.append(
            {
                "t": float(traj.times[n]),
                "com": traj.com[n].tolist(),
                "lin_mom": traj.lin_mom[n].tolist(),
                "ang_mom": traj.ang_mom[n].tolist(),
                "contacts": contacts,
            }
        )
    return steps


def compute_metrics(
    steps: list[Mapping], support: Mapping[str, list[float]], weight: float, objective: float | None
) -> dict[str, float | None]:
    """Fig. 8 columns 4-12 from plan-file steps (see module docstring); ``weight`` [N]."""
    if len(steps) < 2:
        return dict.fromkeys(METRICS)
    t = np.array([s["t"] for s in steps])
    lin = np.array([s["lin_mom"] for s in steps])
    ang = np.array([s["ang_mom"] for s in steps])
    dt = np.diff(t)[:, None]
    rms, torque, lateral, clear = [], [], [], []
    for s in steps[:-1]:
        fs = []
        for e, c in s["contacts"].items():
            f = np.asarray(c["force"])
            fc = rpy_to_matrix(np.asarray(c["rpy"])).T @ f
            fs.append(np.dot(f, f))
            torque.append(abs(c["torque_n"]))
            lateral.append(np.hypot(fc[0], fc[1]) / weight)
            lx, ly = 0.5 * np.asarray(support[e])
            cop = np.asarray(c["cop"])
            clear.append(min(lx - abs(cop[0]), ly - abs(cop[1])))
        if fs:
            rms.append(np.sqrt(np.mean(fs)) / weight)

    def mean(v):
        return float(np.mean(v)) if len(v) else None

    return {
        "objective": objective,
        "lin_mom": mean(np.linalg.norm(lin, axis=1)),
        "lin_mom_rate": mean(np.linalg.norm(np.diff(lin, axis=0) / dt, axis=1)),
        "ang_mom": mean(np.linalg.norm(ang, axis=1)),
        "ang_mom_rate": mean(np.linalg.norm(np.diff(ang, axis=0) / dt, axis=1)),
        "force_rms": mean(rms),
        "torque": mean(torque),
        "lateral_force": mean(lateral),
        "cop_clearance": mean(clear),
    }


def plan_to_dict(
    result,
    env,
    robot: Robot,
    *,
    planner: str,
    seed: int,
    model=None,
    timings: Mapping | None = None,
    dt: float = 0.2,
) -> dict:
    """The plan-file dictionary of a :class:`planner.confirmation.PlanResult`; ``dt`` [s]."""
    path = result.path()
    seq = result.sequence
    traj = getattr(seq, "trajectory", None)
    steps = dynamics_steps(traj) if traj is not None else []
    objective = float(seq.objective) if seq is not None else np.nan
    objective = objective if np.isfinite(objective) else None
    support = robot.support_dict()
    mu = sorted({float(s.mu) for s in env.surfaces})
    return {
        "schema": SCHEMA,
        "env": env.name,
        "seed": int(seed),
        "planner": planner,
        "model": model,
        "surfaces": [s.to_dict() for s in env.surfaces],
        "robot": {
            "mass": float(robot.mass),
            "gravity": list(robot.gravity),
            "mu": mu[0] if len(mu) == 1 else mu,
            "support": support,
        },
        "success": bool(result.success),
        "planning_success": bool(result.planning_success),
        "message": result.message,
        "solutions": [
            {
                "found_at_s": float(s.found_at_s),
                "cost": float(s.cost),
                "num_contacts": num_contacts(s.state.path()),
            }
            for s in result.search.solutions
        ],
        "tested_sequences": int(result.tested_sequences),
        "contacts": [_contact(c) for c in plan_contacts(path)],
        "stances": [[_contact(c) for c in s.stance.contacts] for s in path],
        "predicted_com": [[float(v) for v in s.com] for s in path],
        "timings": dict(timings or {}),
        "dynamics": {
            "dt": float(dt),
            "feasible": bool(result.dynamics_feasible),
            "objective": objective,
            "integration": getattr(traj, "integration", "semi_implicit_euler"),
            "steps": steps,
        },
        "metrics": compute_metrics(steps, support, robot.weight, objective)
        if result.dynamics_feasible
        else dict.fromkeys(METRICS),
        "search": {
            "expansions": result.search.expansions,
            "generated": result.search.generated,
            "elapsed_s": result.search.elapsed_s,
            "exhausted": result.search.exhausted,
        },
        "goal": env.goal.to_dict(),
    }


def write_plan(data: Mapping, path: str | Path) -> Path:
    """Write a plan dictionary as strict JSON, atomically (:mod:`planner.atomic`)."""
    return write_text(path, json.dumps(_clean(data), indent=1, allow_nan=False))


def read_plan(path: str | Path) -> dict:
    """Read and check a plan file; raises DyncontactError naming missing keys."""
    data = json.loads(Path(path).read_text())
    missing = [k for k in REQUIRED if k not in data]
    if missing:
        raise DyncontactError(f"{path}: not a plan file, missing keys {missing}")
    if data["schema"] != SCHEMA:
        raise DyncontactError(f"{path}: schema {data['schema']!r}, expected {SCHEMA!r}")
    return data


def summary(data: dict) -> str:
    """One screen of text about a plan dictionary."""
    t = data["timings"]

    def s(x, fmt="{:.3f} s"):
        return "-" if x is None else fmt.format(x)

    lines = [
        f"dyncontact plan: env={data['env']} planner={data['planner']} seed={data['seed']}",
        f"  success:        {data['success']}  ({data['message']})",
        f"  solutions:      {len(data['solutions'])} improving; contacts in the plan: "
        f"{len(data['contacts'])}; sequences optimized: {data['tested_sequences']}",
        f"  first solution: {s(t['first_solution_s'])}",
        f"  planning time:  {s(t['planning_s'])}  ({data['search']['expansions']} expansions)",
        f"  dynamics time:  {s(t['dynamics_s'])}",
        f"  objective:      {s(data['dynamics']['objective'], '{:.2f}')}",
    ]
    if data["solutions"]:
        costs = ", ".join(f"{x['cost']:.2f}@{x['found_at_s']:.2f}s" for x in data["solutions"][-5:])
        lines.append(f"  costs (last 5): {costs}")
    for k, v in data.get("files", {}).items():
        lines.append(f"  {k + ':':15} {v}")
    return "\n".join(lines)
