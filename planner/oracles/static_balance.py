"""Static balance LP of the optimizer's contact model, many problems in one block-diagonal LP.

The problem, the contact model and its rows are :mod:`planner.oracles.balance_rows`'s (its
docstring derives them); this module stacks them and solves.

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

from planner.errors import ConfigError
from planner.oracles.balance_rows import NV, BalanceProblem, BalanceRows


@dataclass
class BalanceSolution:
    """Per problem: feasible, CoM [m], and per held contact (contact frame) the force F [body
    weights], the CoP z [m] and the torque T about the normal [body weights m]."""

    feasible: bool
    com: np.ndarray
    force: np.ndarray  # (n, 3)
    cop: np.ndarray  # (n, 2)
    torque: np.ndarray  # (n,)


class StaticBalanceLP(BalanceRows):
    """Builds and solves :class:`BalanceProblem` batches (see the module docstring).

    Args:
        robot, config: as for :class:`BalanceRows`.
        lever_shares: the shares s tried in turn (each in [0, 1]).
        tol: largest total slack of a feasible problem [body weights, m].
        reach_tol: largest reach-ball violation of a returned CoM [m].
        max_cut_rounds: cutting-plane rounds; a problem still outside a ball is infeasible.
    """

    def __init__(self, robot, config, lever_shares, tol, reach_tol, max_cut_rounds):
        super().__init__(robot, config)
        self.shares = tuple(float(s) for s in lever_shares)
        if not self.shares or not all(0.0 <= s <= 1.0 for s in self.shares):
            raise ConfigError(
                f"planner.oracle.lever_shares must be shares in [0, 1], got {lever_shares!r}"
            )
        self.tol, self.reach_tol = float(tol), float(reach_tol)
        self.max_cut_rounds = int(max_cut_rounds)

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
