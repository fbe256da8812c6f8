"""Quasi-static oracle: static equilibrium of each new stance by one LP (paper VIII, [8]).

Each contact's wrench cone is spanned by forces at the 4 corners of its support rectangle, each
inside a friction pyramid of ``n_edges`` edges lying on the true cone (an inner, conservative
linearisation). The CoM is a decision variable on the XY plane, bounded to the XY bounding box of
the feet rectangles (origin inside: the feet mean), at ``com_height`` above the mean feet position,
pulled towards the feet mean by a small L1 cost. Static balance requires

    sum_i lam_i u_i = -g / |g|                  (forces, in body weights)
    sum_i lam_i (p_i x u_i) + F x c = 0          (moments about the origin, F = -g / |g|)

with lam >= 0. All K children of an expansion go into one block-diagonal LP with elastic slacks
on the equalities; minimising the total slack decouples the blocks, and a block is feasible when
its slack is below ``tol``. Solved with scipy's HiGHS. No dynamics cost, CoM velocity zero.
"""

from __future__ import annotations

import time

import numpy as np
from scipy.optimize import linprog
from scipy.sparse import block_diag, csr_matrix, hstack

from planner.contact import Stance
from planner.oracles.base import DynamicsOracle, OracleResult, TransitionBatch
from planner.robot import FEET, Robot


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise cross product of (K, 3) arrays (np.cross is slow on small arrays)."""
    return np.stack(
        [
            a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1],
            a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2],
            a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0],
        ],
        axis=1,
    )


def _skew(v: np.ndarray) -> np.ndarray:
    x, y, z = v
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


class QuasiStaticOracle(DynamicsOracle):
    """Static balance of the stances after each transition.

    Args:
        robot: mass, gravity, support sizes, com_height.
        n_edges: edges of each linearised friction pyramid (>= 3).
        tol: largest total slack [body weights] of a feasible stance.
    """

    name = "quasi_static"

    def __init__(self, robot: Robot, n_edges: int = 4, tol: float = 1e-7):
        self.robot, self.n_edges, self.tol = robot, int(n_edges), float(tol)
        g = np.asarray(robot.gravity, dtype=float)
        self.F = -g / np.linalg.norm(g)
        th = 2 * np.pi * np.arange(self.n_edges) / self.n_edges
        self._edges_unit = np.c_[np.cos(th), np.sin(th), np.zeros_like(th)]
        self.calls, self.time_s = 0, 0.0
        self.pull = 1e-3  # [1/m] cost pulling the CoM to the feet mean; < 1 keeps slack first
        self._Fx = _skew(self.F)  # F x c = Fx @ c
        self._b = np.concatenate([self.F, -self._Fx[:, 2] * robot.com_height])
        self._cache: dict = {}

    def _generators(self, c) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(unit generators U (4E, 3), moments p x U about the world origin, corners (4, 3)) of
        one contact, cached by pose (children of an expansion share most contacts)."""
        key = (c.effector, c.position.tobytes(), c.rpy.tobytes(), c.mu)
        hit = self._cache.get(key)
        if hit is None:
            lx, ly = 0.5 * np.asarray(self.robot.support(c.effector))
            R = c.rotation
            loc = np.array([[lx, ly, 0], [-lx, ly, 0], [-lx, -ly, 0], [lx, -ly, 0]])
            pts = c.position + loc @ R.T  # (4, 3)
            u = (self._edges_unit * c.mu + np.array([0.0, 0.0, 1.0])) @ R.T
            u /= np.linalg.norm(u, axis=1, keepdims=True)  # (E, 3) world
            P = np.repeat(pts, len(u), axis=0)
            U = np.tile(u, (4, 1))
            hit = (U, _cross(P, U), pts)
            if len(self._cache) > 200_000:
                self._cache.clear()
            self._cache[key] = hit
        return hit

    def _block(self, stance: Stance):
        """(A (6, n), b (6,), n_lambda, origin, com bounds) of one stance's equilibrium."""
        origin = stance.feet_mean()
        gens = [self._generators(c) for c in stance.contacts]
        U = np.concatenate([g[0] for g in gens])
        Mo = np.concatenate([g[1] for g in gens]) - _cross(origin[None], U)
        cxy = (
            np.concatenate(
                [
                    g[2][:, :2]
                    for g, c in zip(gens, stance.contacts, strict=True)
                    if c.effector in FEET
                ]
            )
            - origin[:2]
        )
        n = len(U)
        A = np.zeros((6, n + 4))  # lam, then c_xy = d+ - d- relative to the feet mean
        A[:3, :n] = U.T
        A[3:, :n] = Mo.T
        A[3:, n : n + 2] = self._Fx[:, :2]
        A[3:, n + 2 :] = -self._Fx[:, :2]
        return A, self._b, n, origin, (cxy.min(0), cxy.max(0))

    def static_feasible(self, stances: list[Stance]) -> tuple[np.ndarray, np.ndarray]:
        """(feasible (K,), CoM (K, 3) world [m]) of the stances, one LP for all."""
        k = len(stances)
        if k == 0:
            return np.zeros(0, dtype=bool), np.zeros((0, 3))
        blocks = [self._block(s) for s in stances]
        A = block_diag([blk[0] for blk in blocks], format="csr")
        eye = csr_matrix(np.eye(6 * k))
        A_eq = hstack([A, eye, -eye], format="csr")
        b_eq = np.concatenate([blk[1] for blk in blocks])
        bounds = []
        cost = []
        for _, _, n, _, (lo, hi) in blocks:
            bounds += [(0, None)] * n + [(0, hi[0]), (0, hi[1]), (0, -lo[0]), (0, -lo[1])]
            cost += [0.0] * n + [self.pull] * 4
        bounds += [(0, None)] * (12 * k)
        nx = A.shape[1]
        cost = np.concatenate([cost, np.ones(12 * k)])
        res = linprog(cost, A_eq=A_eq, b_eq=b_eq, bounds=bounds, method="highs")
        com = np.full((k, 3), np.nan)
        if res.status != 0:
            return np.zeros(k, dtype=bool), com
        x = res.x
        slack = x[nx:].reshape(2, k, 6).sum(axis=(0, 2))
        feasible = slack <= self.tol
        col = 0
        for i, (_, _, n, origin, _) in enumerate(blocks):
            cxy = x[col + n : col + n + 2] - x[col + n + 2 : col + n + 4]
            com[i] = origin + np.array([cxy[0], cxy[1], self.robot.com_height])
            col += n + 4
        return feasible, com

    def evaluate(self, batch: TransitionBatch) -> OracleResult:
        t0 = time.perf_counter()
        k = len(batch)
        feasible, com = self.static_feasible(batch.stances)
        self.calls += k
        self.time_s += time.perf_counter() - t0
        return OracleResult(feasible, np.zeros(k), com, np.zeros((k, 3)))
