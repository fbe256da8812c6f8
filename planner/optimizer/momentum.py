"""A linear-momentum certificate: an LP that proves a transition infeasible without the NLP.

Of the optimizer's constraints, only the linear-momentum dynamics, the friction pyramids (with
the normal forces), the reach limits and the CoM box restrict where the CoM can go. The CoP,
torsion and moment terms enter the angular momentum alone, and a transition constrains the
angular momentum only at its start. Keeping the linear dynamics, the pyramids, the upper reach
limits (each ball replaced by a circumscribed polytope) and the box, and dropping the rest (the
lower reach limits among it), gives a linear programme whose feasible set contains every
trajectory the checker accepts: every row is loosened by ``slack``, at least the checker's
``feasibility_tol`` in its units ([m], [m/s], body weights). When this LP is infeasible, no
trajectory within the checker's tolerance exists, and no solver can return one.

Build, then solve: :func:`build_momentum_lp` gives the inspectable LP of one schedule (rows
``lba <= A x <= uba``, bounds ``lbx <= x <= ubx``); :class:`MomentumCertifier` solves it with
HiGHS (CasADi's conic interface), one solver per sparsity pattern, built once.

Variables (scaled as the NLP's): per knot k = 0..N the CoM r_k [m] and L_k = l_k / M [m/s]
(columns 6k..6k+5), then per interval and contact in ``EFFECTORS`` order the force F (contact
frame, body weights). The dynamics rows are two-sided: their residuals may reach +-slack.
"""

from __future__ import annotations

import itertools
import time
from dataclasses import dataclass

import casadi as ca
import numpy as np
from scipy.sparse import coo_matrix, csc_matrix

from planner.robot import EFFECTORS, Robot

from .schedule import Schedule, reach_ball

#: Unit directions of the polytope circumscribing each reach ball: the 26 of a cube's faces,
#: edges and corners. A ball of radius R about c becomes the planes d . (r - c) <= R.
DIRECTIONS = np.array([d for d in itertools.product((-1, 0, 1), repeat=3) if any(d)], float)
DIRECTIONS /= np.linalg.norm(DIRECTIONS, axis=1, keepdims=True)

#: HiGHS statuses that prove the LP (zero cost: never unbounded) infeasible
INFEASIBLE = ("Infeasible", "Primal infeasible or unbounded")


@dataclass(frozen=True)
class MomentumCertificate:
    """Proof that no trajectory meets the linear-momentum relaxation within its slack.

    Attributes:
        status: HiGHS's status of the infeasible LP.
        n_variables: LP columns.
        n_rows: LP rows.
        solve_time_s: build and solve of the LP [s].
    """

    status: str
    n_variables: int
    n_rows: int
    solve_time_s: float

    def message(self) -> str:
        return (
            "momentum certificate: no contact forces in the friction pyramids move the CoM "
            f"within reach into the CoM box (LP of {self.n_variables} variables and "
            f"{self.n_rows} rows: {self.status})"
        )


@dataclass
class MomentumLP:
    """``lba <= a x <= uba``, ``lbx <= x <= ubx`` (zero cost) of one schedule.

    Attributes:
        a: (rows, variables) sparse matrix (CSC).
        lba, uba: row bounds; lbx, ubx: variable bounds.
        forces: per interval, (column, effector) of each contact's force F (3 columns).
    """

    a: csc_matrix
    lba: np.ndarray
    uba: np.ndarray
    lbx: np.ndarray
    ubx: np.ndarray
    forces: list[list[tuple[int, str]]]

    @property
    def key(self) -> tuple:
        """The sparsity pattern: one HiGHS solver serves every LP of the same key."""
        return (self.a.shape, self.a.indptr.tobytes(), self.a.indices.tobytes())

    def violation(self, x: np.ndarray) -> float:
        """Largest violation of the rows and bounds at ``x`` (0 when it is feasible)."""
        ax = self.a @ x
        parts = [self.lba - ax, ax - self.uba, self.lbx - x, x - self.ubx]
        return float(max(0.0, *(np.max(p, initial=0.0) for p in parts)))


class _Rows:
    """Sparse rows built from dense blocks on a few columns, with their lower and upper bounds.

    ``add`` records plain lists and the matrix is assembled once: numpy's per-call cost on each
    of a schedule's many small blocks would rival HiGHS's solve of the LP."""

    def __init__(self) -> None:
        self.cols: list[int] = []  # every entry's column, row by row
        self.width: list[int] = []  # entries per row
        self.v: list[np.ndarray] = []
        self.lo: list[float] = []
        self.hi: list[float] = []
        self.n = 0

    def add(self, cols, block, lo, hi) -> None:
        """Rows ``lo <= block @ x[cols] <= hi``; block is (m, len(cols)), lo and hi scalars or
        (m,)."""
        block = np.atleast_2d(np.asarray(block, dtype=float))
        m, w = block.shape
        self.cols.extend(list(cols) * m)
        self.width.extend([w] * m)
        self.v.append(block.ravel())
        for out, b in ((self.lo, lo), (self.hi, hi)):
            if isinstance(b, float) or np.ndim(b) == 0:  # most bounds here: floats, np.ndim slower
                out.extend([float(b)] * m)
            else:
                out.extend(np.broadcast_to(np.asarray(b, dtype=float), (m,)).tolist())
        self.n += m

    def matrix(self, n: int) -> tuple[csc_matrix, np.ndarray, np.ndarray]:
        i = np.repeat(np.arange(self.n), self.width)
        j = np.array(self.cols, dtype=int)
        a = coo_matrix((np.concatenate(self.v), (i, j)), shape=(self.n, n)).tocsc()
        a.sort_indices()
        return a, np.array(self.lo, dtype=float), np.array(self.hi, dtype=float)


def build_momentum_lp(
    sched: Schedule,
    robot: Robot,
    com_world: np.ndarray,
    com_vel_world: np.ndarray,
    box_lo,
    box_hi,
    dt: float,
    slack: float,
) -> MomentumLP:
    """The linear-momentum relaxation of a schedule's NLP.

    Args:
        sched: contacts per interval and knot, headings and CoM boxes.
        robot: gravity, reach limits [m] and shoulder offsets.
        com_world: initial CoM [m]; com_vel_world: initial CoM velocity [m/s].
        box_lo: CoM box lower corner in the heading frame, relative to its centre [m].
        box_hi: its upper corner [m].
        dt: interval length [s].
        slack: how far every row and bound is loosened (>= the checker's feasibility_tol).
    """
    n, inf = sched.n_intervals, np.inf
    g = np.asarray(robot.gravity, dtype=float)
    gn = float(np.linalg.norm(g))
    nv = 6 * (n + 1)
    forces: list[list[tuple[int, str]]] = []
    for contacts in sched.interval_contacts:
        held = [e for e in EFFECTORS if e in contacts]
        forces.append([(nv + 3 * i, e) for i, e in enumerate(held)])
        nv += 3 * len(forces[-1])
    rows, eye = _Rows(), np.eye(3)
    for k, contacts in enumerate(sched.interval_contacts):
        x0, x1 = 6 * k, 6 * (k + 1)
        # |L_{k+1} - L_k - dt |g| sum_e R_e F_e - dt g| <= slack
        cols = [*range(x1 + 3, x1 + 6), *range(x0 + 3, x0 + 6)]
        blocks = [eye, -eye]
        for j, e in forces[k]:
            cols += [j, j + 1, j + 2]
            blocks.append(-dt * gn * contacts[e].rotation)
        rows.add(cols, np.hstack(blocks), dt * g - slack, dt * g + slack)
        # |r_{k+1} - r_k - dt L_{k+1}| <= slack
        cols = [*range(x1, x1 + 3), *range(x0, x0 + 3), *range(x1 + 3, x1 + 6)]
        rows.add(cols, np.hstack([eye, -eye, -dt * eye]), -slack, slack)
        for j, e in forces[k]:  # |F_x|, |F_y| <= mu / sqrt(2) F_z (+ slack)
            cf = contacts[e].mu / np.sqrt(2.0)
            cone = np.array([[1, 0, -cf], [-1, 0, -cf], [0, 1, -cf], [0, -1, -cf]], float)
            rows.add([j, j + 1, j + 2], cone, -inf, slack)
    _knot_rows(sched, robot, rows, box_lo, box_hi, slack)
    lbx, ubx = np.full(nv, -inf), np.full(nv, inf)
    lbx[0:3] = ubx[0:3] = com_world
    lbx[3:6] = ubx[3:6] = com_vel_world
    if sched.final_rest:  # a sequence ends at rest
        lbx[6 * n + 3 : 6 * n + 6], ubx[6 * n + 3 : 6 * n + 6] = -slack, slack
    for row in forces:
        for j, _ in row:
            lbx[j + 2] = -slack  # F_z >= 0
    a, lba, uba = rows.matrix(nv)
    return MomentumLP(a, lba, uba, lbx, ubx, forces)


def _knot_rows(sched: Schedule, robot: Robot, rows: _Rows, box_lo, box_hi, slack: float) -> None:
    """Reach polytopes and CoM-box rows of knots 1..N (r_k: columns 6k..6k+2)."""
    lo, hi = np.asarray(box_lo, dtype=float), np.asarray(box_hi, dtype=float)
    for k in range(1, sched.n_intervals + 1):
        cols = [6 * k, 6 * k + 1, 6 * k + 2]
        h = float(sched.heading[k])
        for e, c in sched.knot_contacts[k].items():
            centre, radius = reach_ball(robot, e, c, h)
            rows.add(cols, DIRECTIONS, -np.inf, radius + slack + DIRECTIONS @ centre)
        b = np.asarray(sched.box_center[k], dtype=float)
        if np.all(np.isfinite(b)):  # lo - slack <= Rz(h)^T (r - b) <= hi + slack
            ch, sh = np.cos(h), np.sin(h)
            axes = np.array([[ch, sh, 0.0], [-sh, ch, 0.0], [0.0, 0.0, 1.0]])
            rows.add(cols, axes, lo - slack + axes @ b, hi + slack + axes @ b)


class MomentumCertifier:
    """Solves momentum LPs with HiGHS; one CasADi conic solver per sparsity pattern."""

    def __init__(self) -> None:
        self._solvers: dict[tuple, tuple[ca.Function, ca.Sparsity]] = {}

    @property
    def n_builds(self) -> int:
        return len(self._solvers)

    def certify(self, lp: MomentumLP) -> str | None:
        """HiGHS's status when it proves ``lp`` infeasible, else None (which proves nothing).

        Solved without presolve (faster on these LPs); the few that HiGHS then ends with status
        "Unknown" are solved again with presolve."""
        status = self._solve(lp, presolve=False)
        if status == "Unknown":
            status = self._solve(lp, presolve=True)
        return status if status in INFEASIBLE else None

    def _solve(self, lp: MomentumLP, presolve: bool) -> str:
        key = (lp.key, presolve)
        if key not in self._solvers:
            a = lp.a
            sp = ca.Sparsity(a.shape[0], a.shape[1], a.indptr.tolist(), a.indices.tolist())
            highs = {"output_flag": False, "presolve": "on" if presolve else "off"}
            opts = {"error_on_fail": False, "highs": highs}
            self._solvers[key] = (ca.conic("momentum_lp", "highs", {"a": sp}, opts), sp)
        solver, sp = self._solvers[key]
        solver(
            a=ca.DM(sp, lp.a.data),
            g=np.zeros(lp.a.shape[1]),
            lba=lp.lba,
            uba=lp.uba,
            lbx=lp.lbx,
            ubx=lp.ubx,
        )
        return str(solver.stats().get("return_status", ""))

    def __call__(self, sched: Schedule, robot: Robot, com_world, com_vel_world, config):
        """A :class:`MomentumCertificate` for a schedule, or None; ``config`` gives the box, dt
        and ``feasibility_tol`` (the slack is 1.5 times it: a margin over HiGHS's own
        tolerances)."""
        t0 = time.perf_counter()
        lp = build_momentum_lp(
            sched,
            robot,
            com_world,
            com_vel_world,
            config.final_com_lo,
            config.final_com_hi,
            config.dt,
            1.5 * config.feasibility_tol,
        )
        status = self.certify(lp)
        if status is None:
            return None
        return MomentumCertificate(status, lp.a.shape[1], lp.a.shape[0], time.perf_counter() - t0)
