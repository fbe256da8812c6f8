"""Foot contact candidates: step set -> vertical projection -> footprint -> tilt -> kinematics.

Everything is batched with numpy over the N steps of the step set (paper section V, [36]).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, fields

import numpy as np

from planner.conf import defaults
from planner.contact import Contact, Stance
from planner.errors import ConfigError
from planner.geometry import frame_from_normal, matrix_to_rpy, mean_yaw, wrap_angle
from planner.robot import PALMS, Robot
from planner.terrain import Environment
from planner.transitions.adjust import fit_inside


@dataclass(frozen=True)
class KinematicLimits:
    """Kinematic feasibility limits besides the robot's reach (conf/transitions/ ``kinematics``).

    Attributes:
        max_step_height: largest height difference between the feet [m].
        foot_margin: clearance of a foot rectangle from its polygon's edges [m].
        palm_margin: same for palms [m].
        min_move: candidates closer than this to the effector's current position [m] (and within
            1 deg of its yaw) are no-ops and dropped.
        adjust_radius: a foot candidate that overhangs its surface moves up to this far within
            it to fit (:mod:`planner.transitions.adjust`; 0: dropped) [m].
        adjust_yaw_deg: and turns by 0 or +/- this much [deg] (0: no turn).
    """

    max_step_height: float
    foot_margin: float
    palm_margin: float
    min_move: float
    adjust_radius: float = 0.0
    adjust_yaw_deg: float = 0.0

    @classmethod
    def from_config(cls, cfg: Mapping | None = None) -> KinematicLimits:
        """From a ``kinematics`` mapping; None: conf/transitions/paper60.yaml's (the planner's
        default transition model)."""
        if cfg is None:
            cfg = defaults("transitions/paper60.yaml")["kinematics"]
        cfg = dict(cfg)
        names = {f.name for f in fields(cls)}
        optional = {"adjust_radius", "adjust_yaw_deg"}
        unknown, missing = set(cfg) - names, names - optional - set(cfg)
        if unknown or missing:
            raise ConfigError(
                f"kinematics option(s) unknown {sorted(unknown)}, missing {sorted(missing)}; "
                f"valid: {sorted(names)}"
            )
        return cls(**{k: float(v) for k, v in cfg.items()})


def rotate_z(v_local: np.ndarray, yaw: np.ndarray) -> np.ndarray:
    """Rotate (K, 3) or (3,) local vectors about z by yaw (K,) [rad] -> (K, 3)."""
    c, s = np.cos(yaw), np.sin(yaw)
    v = np.broadcast_to(v_local, (len(np.atleast_1d(yaw)), 3))
    return np.stack([c * v[:, 0] - s * v[:, 1], s * v[:, 0] + c * v[:, 1], v[:, 2]], axis=-1)


def rectangles_overlap(c_a, yaw_a, c_b, yaw_b, size) -> np.ndarray:
    """Separating-axis test of two batches of yawed rectangles on the XY plane.

    Args:
        c_a, c_b: (K, 2) centres [m]; yaw_a, yaw_b: (K,) headings [rad]; size: (length, width) [m].

    Returns:
        (K,) bool, True where the rectangles overlap.
    """
    hx, hy = 0.5 * float(size[0]), 0.5 * float(size[1])

    def axes(y):
        return np.stack([np.cos(y), np.sin(y)], -1), np.stack([-np.sin(y), np.cos(y)], -1)

    (ax, ay), (bx, by) = axes(np.asarray(yaw_a)), axes(np.asarray(yaw_b))
    d = np.asarray(c_b) - np.asarray(c_a)
    sep = np.zeros(len(d), dtype=bool)
    for u in (ax, ay, bx, by):

        def radius(x, y, u=u):
            return hx * np.abs(np.sum(u * x, -1)) + hy * np.abs(np.sum(u * y, -1))

        sep |= np.abs(np.sum(d * u, -1)) > radius(ax, ay) + radius(bx, by)
    return ~sep


def shoulder_world(robot: Robot, palm: str, feet_mean: np.ndarray, heading: np.ndarray):
    """Approximated shoulder [m] of ``palm``'s arm: shoulder_offset in the mean-feet frame.

    Args:
        feet_mean: (K, 3) or (3,) mean feet positions [m]; heading: (K,) mean feet yaw [rad].
    """
    return np.asarray(feet_mean) + rotate_z(robot.shoulder_in_feet_frame(palm), heading)


#: entries a FootTransitions or PalmTransitions cache keeps (poses of the feet)
CACHE_SIZE = 4096


def reach_ok(dist: np.ndarray, reach: tuple[float, float]) -> np.ndarray:
    return (dist >= reach[0]) & (dist <= reach[1])


class FootTransitions:
    """Foot candidates of a stance from a step set, filtered on the scene's ground surfaces and
    on kinematics (the robot's reach limits, foot size and tilt limit)."""

    def __init__(self, env: Environment, robot: Robot, steps, limits: KinematicLimits):
        self.env, self.robot, self.steps, self.limits = env, robot, steps, limits
        self.queries = env.queries
        self.ids = [s.id for s in env.surfaces]
        self.mus = np.array([s.mu for s in env.surfaces])
        self._steps = {f: steps.for_foot(f) for f in ("left_foot", "right_foot")}
        self._cache: dict[tuple, tuple | None] = {}

    def candidates(self, stance: Stance, foot: str) -> list[Contact]:
        """Valid new contacts of ``foot`` (the other foot stays), in step-set order."""
        other = stance["right_foot" if foot == "left_foot" else "left_foot"]
        placed = self._placed(foot, other)
        if placed is None:
            return []
        pos, yaw, idx, R, ok, made = placed
        ok = ok & self.kinematic_ok(stance, foot, pos, yaw, other)
        cur = stance[foot]
        moved = (np.linalg.norm(pos - cur.position, axis=1) >= self.limits.min_move) | (
            np.abs(wrap_angle(yaw - cur.yaw)) > np.deg2rad(1.0)
        )
        ok &= moved
        sel = np.flatnonzero(ok)
        if len(sel) == 0:
            return []
        new = [int(i) for i in sel if int(i) not in made]
        if new:  # matrix_to_rpy works row by row: the same angles in any batch
            rpy = matrix_to_rpy(R[new])
            for j, i in enumerate(new):
                made[i] = Contact(foot, pos[i], rpy[j], self.ids[idx[i]], float(self.mus[idx[i]]))
        return [made[int(i)] for i in sel]

    def _placed(self, foot: str, other: Contact):
        """The step set placed on the terrain from ``other``: (positions, yaws, surfaces, frames,
        footprint inside, {row: Contact}), or None when no step lands on the ground. Cached per
        pose of the other foot, which searches meet again and again (contacts are immutable)."""
        key = (foot, other.position.tobytes(), other.rpy.tobytes())
        if key in self._cache:
            return self._cache[key]
        if len(self._cache) >= CACHE_SIZE:
            self._cache.clear()
        st = self._steps[foot]
        yaw_o = other.yaw
        xy = (
            other.position[:2]
            + rotate_z(np.c_[st[:, :2], np.zeros(len(st))], np.full(len(st), yaw_o))[:, :2]
        )
        yaw = wrap_angle(yaw_o + st[:, 2])
        idx, z, n = self.queries.project_vertical(xy, "ground", max_tilt=self.robot.max_foot_tilt)
        keep = idx >= 0
        placed = None
        if np.any(keep):
            xy, yaw, idx, z, n = xy[keep], yaw[keep], idx[keep], z[keep], n[keep]
            pos = np.c_[xy, z]
            R = frame_from_normal(n, yaw)
            ok = self.queries.footprint_inside(
                idx, pos, R, self.robot.foot_size, self.limits.foot_margin
            )
            if self.limits.adjust_radius > 0 and not np.all(ok):
                ok |= self._adjust(~ok, idx, pos, yaw, R, n)
            placed = (pos, yaw, idx, R, ok, {})
        self._cache[key] = placed
        return placed

    def _adjust(self, bad, idx, pos, yaw, R, n) -> np.ndarray:
        """Move the overhanging rows ``bad`` of the placed steps, in place, where they can fit;
        returns the rows moved."""
        lim = self.limits
        turn = np.deg2rad(lim.adjust_yaw_deg)
        offsets = np.array([0.0, turn, -turn]) if turn > 0 else np.zeros(1)
        rows = np.flatnonzero(bad)
        p, y, r, fits = fit_inside(
            self.queries,
            idx[rows],
            pos[rows],
            yaw[rows],
            n[rows],
            self.robot.foot_size,
            lim.foot_margin,
            lim.adjust_radius,
            offsets,
        )
        rows = rows[fits]
        pos[rows], yaw[rows], R[rows] = p[fits], wrap_angle(y[fits]), r[fits]
        moved = np.zeros(len(bad), dtype=bool)
        moved[rows] = True
        return moved

    def kinematic_ok(
        self, stance: Stance, foot: str, pos: np.ndarray, yaw: np.ndarray, other: Contact
    ) -> np.ndarray:
        """Reach of both feet and of the stance's palms after moving ``foot`` to ``pos`` (K, 3).

        The nominal CoM is ``com_height`` above the new mean feet position; feet must lie within
        ``leg_reach`` of it, palms within ``arm_reach`` of their approximated shoulders, the feet
        must not overlap and their height difference stays within ``max_step_height``.
        """
        r = self.robot
        mean = 0.5 * (pos + other.position)
        com = mean + np.array([0.0, 0.0, r.com_height])
        ok = reach_ok(np.linalg.norm(com - pos, axis=1), r.leg_reach)
        ok &= reach_ok(np.linalg.norm(com - other.position, axis=1), r.leg_reach)
        ok &= np.abs(pos[:, 2] - other.position[2]) <= self.limits.max_step_height
        k = len(pos)
        ok &= ~rectangles_overlap(
            pos[:, :2],
            yaw,
            np.broadcast_to(other.position[:2], (k, 2)),
            np.full(k, other.yaw),
            r.foot_size,
        )
        heading = mean_yaw(yaw, other.yaw)
        for palm in PALMS:
            if palm in stance:
                sh = shoulder_world(r, palm, mean, heading)
                ok &= reach_ok(np.linalg.norm(sh - stance[palm].position, axis=1), r.arm_reach)
        return ok
