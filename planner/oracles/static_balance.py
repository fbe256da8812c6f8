"""Static balance LP of the optimizer's contact model, many problems in one block-diagonal LP.

A :class:`BalanceProblem` asks for a static CoM ``c`` [m] (velocity 0) and contact wrenches of
the ``held`` contacts that balance gravity, with ``c`` inside the reach limits of the ``reach``
contacts and (optionally) inside the optimizer's CoM box. The contact model is the optimizer's
(planner/optimizer/problem.py): per contact, in its frame, a force F [body weights] in the inner
square pyramid ``|F_x|, |F_y| <= mu / sqrt(2) F_z``, a CoP z in the support rectangle (times
``cop_margin``) and a torque T about the normal with ``|T| <= ct F_z``,
``ct = torsion_factor mu min(l_x, l_y) / 2``. The moment of a contact about its origin is
``(z_y F_z, -z_x F_z, z_x F_y - z_y F_x + T)``: bilinear. The LP uses ``p = z F_z`` and the
total normal moment ``m_z`` as variables, which makes the first two rows linear, and bounds
the lever term ``|z_x F_y| <= min(h_x |F_y|, a |p_x|)`` (``|z_x| <= h_x``,
``|F_y| <= a F_z``) by ``s h_x |F_y| + (1 - s) a |p_x|`` for a share ``s`` in [0, 1]:

    |m_z| + s (h_x |F_y| + h_y |F_x|) + (1 - s) a (|p_x| + |p_y|) <= ct F_z

so every LP solution maps to an optimizer-admissible (F, z, T) (``T = m_z - z_x F_y + z_y F_x``)
and the LP is an inner, sound approximation (the exact set is not convex: two forces with
opposite tangential parts at opposite CoPs make a couple that no single CoP carries). s = 0
keeps the whole pyramid for a CoP near the centre (slopes), s = 1 the whole rectangle for small
tangential forces (one foot on flat ground); the problems one share refuses are solved again
with the next of ``lever_shares``, and a problem is feasible when one share finds it so.

Reach, as the optimizer's knot constraints: ``||c - q|| <= r_max`` with q the foot position, or
for a palm the palm position minus the shoulder's offset from the CoM at the stance heading
(planner.optimizer.schedule.shoulder_offset_world). The balls enter the LP as tangent planes,
starting from 14 directions and refined by cutting planes until the returned CoM is within
``reach_tol`` of every ball (exact up to that tolerance). The (non-convex) minimum reach enters
as the sufficient half-space ``n . (c - q) >= r_min`` (n: the contact normal): the CoM (or
shoulder) at least r_min off the contact's plane. The CoM box is the optimizer's final box
(``final_com_lo/hi`` in the heading frame around the feet mean + com_height).

Equality rows (forces and moments about the world origin, body weights and bw m) carry elastic
slacks; the inequality rows on c share one slack per problem; minimising the slacks plus a
small L1 pull of c to ``c_nom`` decouples the blocks; a problem is feasible when its slack is
below ``tol``. Solved with scipy's HiGHS.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np
from scipy.optimize import linprog
from scipy.sparse import block_diag

from planner.contact import Contact
from planner.errors import ConfigError
from planner.optimizer.config import OptimizerConfig
from planner.optimizer.schedule import shoulder_offset_world
from planner.robot import Robot

NV = 11  # per contact: Fz, Fx+, Fx-, Fy+, Fy-, px+, px-, py+, py-, mz+, mz-
_DIRS = np.array(
    [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]]
    + [[x, y, z] for x in (1, -1) for y in (1, -1) for z in (1, -1)],
    dtype=float,
)
_DIRS /= np.linalg.norm(_DIRS, axis=1, keepdims=True)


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


@dataclass
class BalanceSolution:
    """Per problem: feasible, CoM [m], and per held contact (contact frame) the force F [body
    weights], the CoP z [m] and the torque T about the normal [body weights m]."""

    feasible: bool
    com: np.ndarray
    force: np.ndarray  # (n, 3)
    cop: np.ndarray  # (n, 2)
    torque: np.ndarray  # (n,)


class StaticBalanceLP:
    """Builds and solves :class:`BalanceProblem` batches (see the module docstring).

    Args:
        robot: supports, reach limits, gravity, shoulder offsets.
        config: the optimizer's config (cop_margin, torsion_factor, final_com_lo/hi).
        lever_shares: the shares s tried in turn (each in [0, 1]).
        tol: largest total slack of a feasible problem [body weights, m].
        reach_tol: largest reach-ball violation of a returned CoM [m].
        max_cut_rounds: cutting-plane rounds; a problem still outside a ball is infeasible.
    """

    def __init__(self, robot, config, lever_shares, tol, reach_tol, max_cut_rounds):
        self.robot: Robot = robot
        self.config: OptimizerConfig = config
        self.shares = tuple(float(s) for s in lever_shares)
        if not self.shares or not all(0.0 <= s <= 1.0 for s in self.shares):
            raise ConfigError(
                f"planner.oracle.lever_shares must be shares in [0, 1], got {lever_shares!r}"
            )
        self.tol, self.reach_tol = float(tol), float(reach_tol)
        self.max_cut_rounds = int(max_cut_rounds)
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
        rows = [np.tile(_DIRS, (m, 1))]
        rhs = [(radii[:, 1, None] + q @ _DIRS.T).reshape(-1)]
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

    def _block(self, prob: BalanceProblem, cuts: list, s: float):
        """Dense LP block: (A_eq, b_eq, A_ub, b_ub, cost, upper bounds) of one problem.

        Variables: [contacts (NV each), d+ (3), d- (3), sigma (1), eq slacks + (6), - (6)],
        all >= 0, with c = c_nom + d+ - d-.
        """
        blocks = [self.contact_block(c, s) for c in prob.held]
        n = NV * len(blocks)
        nv = n + 7 + 12
        A_eq = np.zeros((6, nv))
        for i, (G, _) in enumerate(blocks):
            A_eq[:, NV * i : NV * (i + 1)] = G
        A_eq[3:, n : n + 3], A_eq[3:, n + 3 : n + 6] = self.up_x, -self.up_x
        A_eq[:, n + 7 : n + 13], A_eq[:, n + 13 :] = np.eye(6), -np.eye(6)
        b_eq = np.concatenate([self.up, -self.up_x @ prob.c_nom])
        Ac, bc = self.com_rows(prob, cuts)
        A_ub = np.zeros((5 * len(blocks) + len(Ac), nv))
        for i, (_, A) in enumerate(blocks):
            A_ub[5 * i : 5 * i + 5, NV * i : NV * (i + 1)] = A
        r0 = 5 * len(blocks)
        A_ub[r0:, n : n + 3], A_ub[r0:, n + 3 : n + 6] = Ac, -Ac
        A_ub[r0:, n + 6] = -1.0
        b_ub = np.concatenate([np.zeros(r0), bc - Ac @ prob.c_nom])
        cost = np.concatenate([np.zeros(n), np.full(6, 1e-3), np.ones(13)])
        upper = np.full(nv, np.inf)
        if prob.fixed:
            upper[n : n + 6] = 0.0
        return A_eq, b_eq, A_ub, b_ub, cost, upper

    def _lp(self, probs, cuts, s):
        """Solve problems ``probs`` with their cuts in one LP: [x of each, None where no answer].
        A batch HiGHS cannot solve is solved block by block, so that one block's numerical
        failure does not refuse its siblings."""
        parts = [self._block(p, c, s) for p, c in zip(probs, cuts, strict=True)]
        A_eq = block_diag([b[0] for b in parts], format="csr")
        A_ub = block_diag([b[2] for b in parts], format="csr")
        upper = np.concatenate([b[5] for b in parts])
        res = linprog(
            np.concatenate([b[4] for b in parts]),
            A_ub=A_ub,
            b_ub=np.concatenate([b[3] for b in parts]),
            A_eq=A_eq,
            b_eq=np.concatenate([b[1] for b in parts]),
            bounds=np.column_stack([np.zeros_like(upper), upper]),
            method="highs",
        )
        if res.status != 0:
            if len(probs) == 1:
                return [None]
            return [self._lp([p], [c], s)[0] for p, c in zip(probs, cuts, strict=True)]
        sizes = np.cumsum([0] + [b[4].size for b in parts])
        return [res.x[a:b] for a, b in itertools.pairwise(sizes)]

    def solve(self, probs: list[BalanceProblem]) -> list[BalanceSolution]:
        """Solutions of ``probs``: each lever share in turn on the problems still refused."""
        out = [self._infeasible(p) for p in probs]
        todo = list(range(len(probs)))
        for s in self.shares:
            sols = self._solve_share([probs[i] for i in todo], s)
            for i, sol in zip(todo, sols, strict=True):
                out[i] = sol
            todo = [i for i in todo if not out[i].feasible]
            if not todo:
                break
        return out

    def _solve_share(self, probs: list[BalanceProblem], s: float) -> list[BalanceSolution]:
        """Solutions with share ``s`` (one LP per cutting-plane round, over the open problems)."""
        out: list[BalanceSolution | None] = [None] * len(probs)
        cuts: list[list] = [[] for _ in probs]
        todo = list(range(len(probs)))
        for _ in range(self.max_cut_rounds + 1):
            if not todo:
                break
            xs = self._lp([probs[i] for i in todo], [cuts[i] for i in todo], s)
            again = []
            for i, x in zip(todo, xs, strict=True):
                if x is None:  # no LP answer: refused (out[i] stays None until the end)
                    continue
                sol, cut = self._read(probs[i], x)
                out[i] = sol
                if cut is not None:
                    cuts[i].append(cut)
                    again.append(i)
            todo = again
        for i, sol in enumerate(out):  # outside a ball after the last round, or no LP answer
            if sol is None or i in todo:
                out[i] = self._infeasible(probs[i])
        return out  # type: ignore[return-value]

    def _infeasible(self, prob: BalanceProblem) -> BalanceSolution:
        n = len(prob.held)
        nan = np.full
        return BalanceSolution(
            False, nan(3, np.nan), nan((n, 3), np.nan), nan((n, 2), np.nan), nan(n, np.nan)
        )

    def _read(self, prob: BalanceProblem, x: np.ndarray):
        """(solution, cut (centre index, direction) or None) of one block's LP answer."""
        n = NV * len(prob.held)
        slack = x[n + 6 :].sum()
        com = prob.c_nom + x[n : n + 3] - x[n + 3 : n + 6]
        if slack > self.tol:
            return self._infeasible(prob), None
        q, radii, _ = self.centres(prob)
        if len(q):
            d = np.linalg.norm(com - q, axis=1) - radii[:, 1]
            j = int(np.argmax(d))
            if d[j] > self.reach_tol and not prob.fixed:
                u = (com - q[j]) / np.linalg.norm(com - q[j])
                return self._infeasible(prob), (j, u)
            if d[j] > self.reach_tol:
                return self._infeasible(prob), None
        v = x[:n].reshape(-1, NV)
        fz = v[:, 0]
        force = np.column_stack([v[:, 1] - v[:, 2], v[:, 3] - v[:, 4], fz])
        safe = np.where(fz > 0, fz, 1.0)
        cop = np.column_stack([v[:, 5] - v[:, 6], v[:, 7] - v[:, 8]]) / safe[:, None]
        cop[fz <= 0] = 0.0
        mz = v[:, 9] - v[:, 10]
        torque = mz - cop[:, 0] * force[:, 1] + cop[:, 1] * force[:, 0]
        return BalanceSolution(True, com, force, cop, torque), None
