"""Shard rows from optimizer solves, and the keys by which a unit's dedupe compares them."""

from __future__ import annotations

import numpy as np

from planner.contact import Contact, Stance
from planner.transitions.categories import Move, poses_to_canonical, vectors_to_canonical


def solve_row(
    stance: Stance,
    com0: np.ndarray,
    com_vel0: np.ndarray,
    move: Move,
    mirrored: bool,
    x: np.ndarray,
    res,
    *,
    scene_seed: int,
    unit: int,
) -> dict:
    """The row (:func:`datagen.schema.arrow_schema`'s columns) of one solved transition: its
    canonical features ``x``, the label in the canonical frame and the world-frame problem."""
    origin, yaw = stance.feet_mean(), stance.feet_yaw()
    feasible = bool(res.feasible)
    if feasible:
        com_c = poses_to_canonical(np.asarray(res.com), np.zeros(3), origin, yaw, mirrored)[0, :3]
        vel_c = vectors_to_canonical(np.asarray(res.com_vel), yaw, mirrored)[0]
    eff, new = move
    return {
        "x": np.asarray(x, dtype=np.float32),
        "feasible": feasible,
        "objective": float(res.objective) if feasible else None,
        "com": com_c if feasible else None,
        "com_vel": vel_c if feasible else None,
        "mirrored": mirrored,
        "stance_effectors": list(stance.effectors),
        "stance_world": [c.pose6().tolist() for c in stance.contacts],
        "move_effector": eff,
        "new_pose_world": None if new is None else new.pose6().tolist(),
        "com0_world": com0.tolist(),
        "com_vel0_world": com_vel0.tolist(),
        "com_world": np.asarray(res.com).tolist() if feasible else None,
        "com_vel_world": np.asarray(res.com_vel).tolist() if feasible else None,
        "scene_seed": scene_seed,
        "unit": unit,
        "status": str(res.status),
        "iterations": int(res.iterations),
        "solve_ms": float(1e3 * res.solve_time_s),
    }


def row_problem(row: dict, mu: float = 0.5) -> tuple[Stance, Move, np.ndarray, np.ndarray]:
    """The world-frame transition problem a row was solved from: (stance, move, com0 [m],
    com_vel0 [m/s]), read from its provenance columns, the inverse of :func:`solve_row`.

    Rows do not store friction: ``mu`` is given to every contact (the tilted_random scenes'
    surfaces, which dataset v4 is generated on, all have mu = 0.5)."""
    stance = Stance(
        tuple(
            Contact(e, p[:3], p[3:], None, mu)
            for e, p in zip(row["stance_effectors"], row["stance_world"], strict=True)
        )
    )
    pose, eff = row["new_pose_world"], row["move_effector"]
    new = None if pose is None else Contact(eff, pose[:3], pose[3:], None, mu)
    return stance, (eff, new), np.array(row["com0_world"]), np.array(row["com_vel0_world"])


def state_key(stance: Stance, com: np.ndarray, com_vel: np.ndarray) -> tuple:
    """Equal stances (1 mm, 1 mrad) with equal CoM states (1 mm, 1 mm/s) share a key."""
    poses = tuple(
        (c.effector, *np.round(c.pose6() * 1e3).astype(int).tolist()) for c in stance.contacts
    )
    return poses, tuple(np.round(np.concatenate([com, com_vel]) * 1e3).astype(int).tolist())


def feature_key(x: np.ndarray) -> tuple:
    """Canonical features rounded to 1e-3 (1 mm, 1 mrad, 1 mm/s)."""
    return tuple(np.round(np.asarray(x, dtype=float) * 1e3).astype(int).tolist())
