"""Rows of the static balance LP: the optimizer's contact model and the CoM's region, linear.

A :class:`BalanceProblem` asks for a static CoM ``c`` [m] and wrenches of the ``held`` contacts
that balance gravity, with ``c`` within the reach of the ``reach`` contacts and (optionally) in
the optimizer's CoM box. The contact model is planner/optimizer/problem.py's: per contact, in its
frame, a force F [body weights] in the pyramid ``|F_x|, |F_y| <= a F_z`` (a = mu / sqrt(2)), a
CoP z in the support rectangle (half sizes h, times ``cop_margin``) and a torque T about the
normal with ``|T| <= ct F_z``, ``ct = torsion_factor mu min(l_x, l_y) / 2``. The moment about the
contact origin, ``(z_y F_z, -z_x F_z, z_x F_y - z_y F_x + T)``, is bilinear; with ``p = z F_z``
and the total normal moment ``m_z`` as variables it is linear, and the lever term is bounded by
a share ``s`` in [0, 1]:

    |m_z| + s (h_x |F_y| + h_y |F_x|) + (1 - s) a (|p_x| + |p_y|) <= ct F_z

so every LP answer maps to an optimizer-admissible (F, z, T) with ``T = m_z - z_x F_y + z_y F_x``
(an inner approximation: the exact set is not convex). s = 0 keeps the whole pyramid (slopes),
s = 1 the whole rectangle (one foot on flat ground); a problem is feasible when one of
``lever_shares`` finds it so.

Reach, as the optimizer's knot constraints: ``||c - q|| <= r_max`` with q the foot position, or
the palm position minus the shoulder's offset from the CoM
(planner.optimizer.schedule.shoulder_offset_world), as tangent planes in 14 directions refined by
cutting planes to ``reach_tol``; the minimum reach as the sufficient half-space
``n . (c - q) >= r_min`` (n: the contact normal). The CoM box is the optimizer's final box
(``final_com_lo/hi`` in the heading frame around the feet mean + com_height).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from planner.contact import Contact
from planner.optimizer.config import OptimizerConfig
from planner.optimizer.schedule import shoulder_offset_world
from planner.robot import Robot

NV = 11  # per contact: Fz, Fx+, Fx-, Fy+, Fy-, px+, px-, py+, py-, mz+, mz-
DIRS = np.array(
    [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]]
    + [[x, y, z] for x in (1, -1) for y in (1, -1) for z in (1, -1)],
    dtype=float,
)
DIRS /= np.linalg.norm(DIRS, axis=1, keepdims=True)


@dataclass(frozen=True)
class BalanceProblem:
    """One static balance problem.

    Attributes:
        held: contacts carrying the weight.
        reach: (contact, heading [rad]) pairs whose reach limits bound c.
        box: (centre [m], heading [rad]) of the CoM box, or None.
        c_nom: CoM the L1 pull aims at [m], world.
        fixed: c is fixed at c_nom (a given CoM is checked, not chosen).
    """

    held: tuple[Contact, ...]
    reach: tuple[tuple[Contact, float], ...]
    box: tuple[np.ndarray, float] | None
    c_nom: np.ndarray
    fixed: bool = False


class BalanceRows:
    """The LP rows of one contact (wrench map and cone rows) and of a problem's CoM region,
    from the robot and the optimizer's config (cop_margin, torsion_factor, final_com_lo/hi)."""

    def __init__(self, robot: Robot, config: OptimizerConfig):
        self.robot: Robot = robot
        self.config: OptimizerConfig = config
        g = np.asarray(robot.gravity, dtype=float)
        up = -g / np.linalg.norm(g)
        self.up = up
        # moment of the weight about the origin, in body weights: c x g_hat = up x c
        self.up_x = np.array([[0, -up[2], up[1]], [up[2], 0, -up[0]], [-up[1], up[0], 0]])
        self._cache: dict = {}

    def contact_block(self, c: Contact, s: float):
        """(G (6, NV) world force and moment about the origin, A_ub (5, NV)) of one contact
        with lever share ``s``."""
        key = (c.effector, c.position.tobytes(), c.rpy.tobytes(), c.mu, s)
        hit = self._cache.get(key)
        if hit is not None:
            return hit
        lx, ly = self.robot.support(c.effector)
        hx, hy = 0.5 * lx * self.config.cop_margin, 0.5 * ly * self.config.cop_margin
        a = c.mu / np.sqrt(2.0)  # as problem.py's pyramid coefficient
        ct = self.config.torsion_factor * c.mu * 0.5 * min(lx, ly)
        R, p = c.rotation, c.position
        G = np.zeros((6, NV))
        G[:3, :5] = np.column_stack([R[:, 2], R[:, 0], -R[:, 0], R[:, 1], -R[:, 1]])
        G[3:, :5] = np.cross(p, G[:3, :5].T).T
        # local moment (p_y, -p_x, m_z) rotated to the world
        G[3:, 5], G[3:, 6], G[3:, 7], G[3:, 8] = -R[:, 1], R[:, 1], R[:, 0], -R[:, 0]
        G[3:, 9], G[3:, 10] = R[:, 2], -R[:, 2]
        A = np.zeros((5, NV))
        A[0, [1, 2]], A[0, 0] = 1.0, -a
        A[1, [3, 4]], A[1, 0] = 1.0, -a
        A[2, [5, 6]], A[2, 0] = 1.0, -hx
        A[3, [7, 8]], A[3, 0] = 1.0, -hy
        A[4, [9, 10]], A[4, 0] = 1.0, -ct
        A[4, [1, 2]], A[4, [3, 4]] = s * hy, s * hx
        A[4, 5:9] = (1.0 - s) * a
        hit = (G, A)
        if len(self._cache) > 100_000:
            self._cache.clear()
        self._cache[key] = hit
        return hit

    def centres(self, prob: BalanceProblem) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(reach centres q (m, 3), (r_min, r_max) (m, 2), contact normals (m, 3)), deduplicated."""
        seen: dict[bytes, tuple] = {}
        for c, heading in prob.reach:
            q = c.position - shoulder_offset_world(self.robot, c.effector, heading)
            key = q.round(12).tobytes() + c.effector.encode()
            seen.setdefault(key, (q, self.robot.reach(c.effector), c.normal))
        vals = list(seen.values())
        if not vals:
            return np.zeros((0, 3)), np.zeros((0, 2)), np.zeros((0, 3))
        return (
            np.array([v[0] for v in vals]),
            np.array([v[1] for v in vals], dtype=float),
            np.array([v[2] for v in vals]),
        )

    def com_rows(self, prob: BalanceProblem, cuts: list) -> tuple[np.ndarray, np.ndarray]:
        """Rows (A (r, 3), b (r,)) of A c <= b: reach planes, min-reach half-spaces, the box."""
        q, radii, normals = self.centres(prob)
        m = len(q)
        # tangent planes u . c <= r_max + u . q of every ball, then its cuts, then min reach
        rows = [np.tile(DIRS, (m, 1))]
        rhs = [(radii[:, 1, None] + q @ DIRS.T).reshape(-1)]
        for j, u in cuts:
            rows.append(u[None])
            rhs.append(np.array([radii[j, 1] + u @ q[j]]))
        rows.append(-normals)
        rhs.append(-radii[:, 0] - np.einsum("ij,ij->i", normals, q))
        if prob.box is not None:
            centre, h = prob.box
            ch, sh = np.cos(h), np.sin(h)
            axes = np.array([[ch, sh, 0.0], [-sh, ch, 0.0], [0.0, 0.0, 1.0]])
            lo, hi = np.asarray(self.config.final_com_lo), np.asarray(self.config.final_com_hi)
            rows += [axes, -axes]
            rhs += [hi + axes @ centre, -lo - axes @ centre]
        return np.concatenate(rows), np.concatenate(rhs)
