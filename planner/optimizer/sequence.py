"""The whole-sequence NLP: one mapped stage function per contact pattern, built per sequence.

Interval k carries only its active effectors, like ``build_nlp(n, robot, config, masks)`` (the
per-structure build), whose variables, parameters, rows and :func:`layout` it keeps, plus the n
switches ``on`` (all 1, :mod:`planner.optimizer.stages`) appended to p. The NLP is composed of
one ``Function.map`` of each pattern's SX stage function over all the intervals with that
pattern (:func:`groups`), whose outputs index vectors put back into stage order: composing a
sequence costs milliseconds instead of the seconds of expanding it into one SX graph. A stage's
Lagrangian is linear in ``x_{k+1}``, so the Hessian is block diagonal in the ``z_k``.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

import casadi as ca
import numpy as np

from planner.robot import Robot

from .config import OptimizerConfig
from .problem import NG_KNOT, NP_KNOT, NPS, NX, Built, Masks, assemble, layout, offsets, stage_parts
from .schedule import Schedule
from .stages import StageFunctions, stage_functions

#: Linear solves of whole sequences: ``min_refinement_steps: 0`` refines a linear solve only
#: where its residual asks for it (Ipopt's ``residual_ratio_max``), not at least once: the same
#: iterates and optima in less time per iteration (docs/optimizer.md#whole-sequence-confirmation)
SEQUENCE_REFINE: dict[str, Any] = {"min_refinement_steps": 0}

#: Ipopt's "acceptable" stop of whole sequences, at the agreement gate's accuracy (1e-3 relative
#: objective, 1 mm, 1 mm/s): an iterate whose objective changed by at most 1e-4 relative, with
#: unscaled constraint violation <= 1e-5 and complementarity <= 1e-4, ends the solve
#: (``Solved_To_Acceptable_Level``; the checker still recomputes every constraint). The scaled
#: overall error is left out (``acceptable_tol`` 1e20): its dual part stays at 1e-2 to 1e-1 in the
#: interior-point tail until the last full step, a tail that moves the objective by about 3e-4.
SEQUENCE_STOP: dict[str, Any] = {
    "acceptable_tol": 1e20,
    "acceptable_iter": 1,
    "acceptable_obj_change_tol": 1e-4,
    "acceptable_constr_viol_tol": 1e-5,
    "acceptable_compl_inf_tol": 1e-4,
}

#: Ipopt options of whole sequences over the optimizer's: the refinement rule and the stop above
SEQUENCE_IPOPT: dict[str, Any] = {**SEQUENCE_REFINE, **SEQUENCE_STOP}

#: Ipopt's iteration cap of whole sequences at least: feasible 25-contact plans need up to about
#: 50 iterations (a larger cap of the optimizer's stays)
SEQUENCE_MIN_ITER = 100

#: sequence builds kept (the most recent): each plan the planner confirms has its own pattern
#: sequence, so an unbounded cache would grow with every plan of a long run
PATTERN_BUILDS = 4

#: (mask, first interval) -> the stage functions of such an interval
Stages = Callable[[tuple[bool, ...], bool], StageFunctions]


def _jacobian_pattern(masks: Masks, stages: Stages) -> tuple[ca.Sparsity, list[int]]:
    """Sparsity of dg/dw and the permutation from stage-ordered to CCS-ordered nonzeros."""
    n = len(masks)
    off, roff = offsets(masks)
    rows, cols = [], []
    for k in range(n + 1):
        st = stages(masks[min(k, n - 1)], k == 0)
        sp = st.knot_jac.sparsity_out(0) if k == n else st.jac.sparsity_out(0)
        r, c = (np.asarray(v) for v in sp.get_triplet())
        nz = int(off[k + 1] - off[k]) if k < n else NX
        # columns [0, nz) are z_k's, the rest x_{k+1}'s (the next interval's first NX)
        cols.append(np.where(c < nz, off[k] + c, off[min(k + 1, n)] + c - nz))
        rows.append(r + roff[k])
    row, col = np.concatenate(rows), np.concatenate(cols)
    perm = np.lexsort((row, col))  # column-major order, rows ascending within a column
    ncol = int(off[n]) + NX
    colind = np.concatenate([[0], np.cumsum(np.bincount(col, minlength=ncol))])
    sp = ca.Sparsity(int(roff[n]) + NG_KNOT, ncol, colind.tolist(), row[perm].tolist())
    return sp, perm.tolist()


def groups(masks: Masks) -> list[tuple[bool, list[int]]]:
    """(first, intervals) solved by one mapped stage function each: interval 0 alone (it has no
    knot rows), then the other intervals grouped by pattern, in the order of each pattern's
    first interval."""
    by: dict[tuple[bool, ...], list[int]] = {}
    for k in range(1, len(masks)):
        by.setdefault(masks[k], []).append(k)
    return [(True, [0])] + [(False, ks) for ks in by.values()]


def _ranges(starts: np.ndarray, ks: list[int], size: int) -> list[int]:
    """Indices ``starts[k] .. starts[k] + size`` for every k of ``ks``, in that order."""
    return (np.asarray(starts)[ks][:, None] + np.arange(size)).ravel().tolist()


def _group_views(w, p, lam, masks: Masks, ks: list[int]) -> tuple[list, ca.MX]:
    """[z, xn, p, on] of intervals ``ks`` (one column each) and their multipliers."""
    n, (off, roff) = len(masks), offsets(masks)
    k0, L = ks[0], len(ks)
    nz, rows = int(off[k0 + 1] - off[k0]), int(roff[k0 + 1] - roff[k0])
    z = ca.reshape(w[_ranges(off, ks, nz)], nz, L)
    xn = ca.reshape(w[_ranges(off[1:], ks, NX)], NX, L)
    pv = ca.reshape(p[_ranges(NPS * np.arange(n), ks, NPS)], NPS, L)
    on = ca.reshape(p[[NPS * n + NP_KNOT + k for k in ks]], 1, L)
    lam_r = ca.reshape(lam[_ranges(roff, ks, rows)], rows, L)
    return [z, xn, pv, on], lam_r


def _stage_order(blocks: list[tuple[list[int], np.ndarray, int]], total: int) -> list[int]:
    """Positions in the concatenated group outputs of every stage-ordered entry.

    ``blocks``: per group (its intervals, each interval's first stage-ordered entry, entries per
    interval), in concatenation order; a group's output holds interval after interval.
    """
    pos, at = np.empty(total, dtype=np.int64), 0
    for ks, first, size in blocks:
        for i, k in enumerate(ks):
            pos[first[k] : first[k] + size] = at + i * size + np.arange(size)
        at += len(ks) * size
    return pos.tolist()


def compose(masks: Masks, stages: Stages) -> tuple[dict[str, ca.MX], dict[str, ca.Function]]:
    """The NLP {x, p, f, g} of a sequence with patterns ``masks`` and its derivative functions
    (nlpsol options ``grad_f``, ``jac_g``, ``hess_lag``), as MX graphs of one mapped stage
    function per pattern (:func:`groups`): a few maps however often the patterns alternate."""
    n = len(masks)
    if n < 2:
        raise ValueError(f"a mapped sequence NLP needs >= 2 intervals, got {n}")
    off, roff = offsets(masks)
    w = ca.MX.sym("x", int(off[n]) + NX)
    p = ca.MX.sym("p", NPS * n + NP_KNOT + n)
    lam, sigma = ca.MX.sym("lam_g", int(roff[n]) + NG_KNOT), ca.MX.sym("lam_f")
    f, g, grad, jnz, hnz = 0, [], [], [], []
    nnz_j, nnz_h, blocks = np.zeros(n, dtype=np.int64), np.zeros(n, dtype=np.int64), []
    for first, ks in groups(masks):
        st = stages(masks[ks[0]], first)
        args, lam_r = _group_views(w, p, lam, masks, ks)
        call = (lambda fn: fn) if len(ks) == 1 else (lambda fn: fn.map(len(ks)))  # noqa: B023
        gi, ci = call(st.value)(*args)
        f += ca.sum2(ci)
        g.append(ca.vec(gi))
        grad.append(ca.vec(call(st.grad)(*args)))
        jnz.append(call(st.jac)(*args).nz[:])
        hnz.append(call(st.hess)(args[0], args[2], args[3], sigma, lam_r).nz[:])
        nnz_j[ks], nnz_h[ks] = st.jac.nnz_out(0), st.hess.nnz_out(0)
        blocks.append((ks, st.hess.sparsity_out(0)))
    first_j = np.concatenate([[0], np.cumsum(nnz_j)])
    first_h = np.concatenate([[0], np.cumsum(nnz_h)])
    sizes = [(ks, int(nnz_j[ks[0]]), int(nnz_h[ks[0]])) for ks, _ in blocks]
    row_pos = _stage_order(
        [(ks, roff, int(roff[ks[0] + 1] - roff[ks[0]])) for ks, _ in blocks], int(roff[n])
    )
    var_pos = _stage_order(
        [(ks, off, int(off[ks[0] + 1] - off[ks[0]])) for ks, _ in blocks], int(off[n])
    )
    j_pos = _stage_order([(ks, first_j, nj) for ks, nj, _ in sizes], int(first_j[n]))
    h_pos = _stage_order([(ks, first_h, nh) for ks, _, nh in sizes], int(first_h[n]))
    hsp = [None] * n
    for ks, sp in blocks:
        for k in ks:
            hsp[k] = sp
    st = stages(masks[-1], False)
    last = [w[int(off[n]) :], p[NPS * n : NPS * n + NP_KNOT]]
    g_all = ca.vertcat(ca.vertcat(*g)[row_pos], st.knot(*last))
    jac_sp, perm = _jacobian_pattern(masks, stages)
    # perm indexes the stage-ordered nonzeros, the last knot's after the intervals': the
    # intervals' are looked up in the grouped outputs, the knot's follow them unchanged
    nj, perm = int(first_j[n]), np.asarray(perm)
    j_index = np.where(perm < nj, np.asarray(j_pos)[np.minimum(perm, nj - 1)], perm).tolist()
    j_all = ca.vertcat(ca.vertcat(*jnz), st.knot_jac(*last).nz[:])
    hsp.append(st.knot_hess.sparsity_out(0))
    h_all = ca.vertcat(ca.vertcat(*hnz)[h_pos], st.knot_hess(*last, lam[int(roff[n]) :]).nz[:])
    fns = {
        "grad_f": ca.Function(
            "nlp_grad_f",
            [w, p],
            [f, ca.vertcat(ca.vertcat(*grad)[var_pos], ca.DM.zeros(NX))],
            ["x", "p"],
            ["f", "grad_f_x"],
        ),
        "jac_g": ca.Function(
            "nlp_jac_g",
            [w, p],
            [g_all, ca.MX(jac_sp, j_all[j_index])],
            ["x", "p"],
            ["g", "jac_g_x"],
        ),
        "hess_lag": ca.Function(
            "nlp_hess_l",
            [w, p, sigma, lam],
            [ca.MX(ca.diagcat(*hsp), h_all)],
            ["x", "p", "lam_f", "lam_g"],
            ["hess_gamma_x_x"],
        ),
    }
    return {"x": w, "p": p, "f": f, "g": g_all}, fns


class MappedSequences:
    """Whole-sequence solvers, one per contact-pattern sequence, built on first use; their stage
    functions are cached per pattern, shared by every sequence.

    Args:
        robot: robot model.
        config: optimizer configuration (weights, dt).
        solver_options: ``() -> (plugin, nlpsol options)`` of the optimizer (Ipopt).
    """

    def __init__(
        self,
        robot: Robot,
        config: OptimizerConfig,
        solver_options: Callable[[], tuple[str, dict[str, Any]]],
    ) -> None:
        self.robot, self.config = robot, config
        #: sequence builds the optimizer keeps, the most recent (``PATTERN_BUILDS``)
        self.pattern_builds = PATTERN_BUILDS
        #: Ipopt options of sequence builds, over the optimizer's (``SEQUENCE_IPOPT``)
        self.ipopt: dict[str, Any] = dict(SEQUENCE_IPOPT)
        self._options = solver_options
        self._stages: dict[tuple, StageFunctions] = {}
        self._parts: dict[str, ca.Function] | None = None  # shared by every pattern's stages

    def stages(self, mask: tuple[bool, ...], first: bool) -> StageFunctions:
        """The stage functions of an interval with active effectors ``mask`` (cached), the
        first interval's (no knot rows) or an inner one's."""
        key = (mask, first)
        if key not in self._stages:
            if self._parts is None:
                self._parts = stage_parts(self.robot, self.config)
            self._stages[key] = stage_functions(self.config, mask, first, self._parts)
        return self._stages[key]

    def options(self) -> dict[str, Any]:
        """nlpsol options of sequence builds: the optimizer's Ipopt ones, ``self.ipopt`` over
        its ``ipopt`` options, and at least ``SEQUENCE_MIN_ITER`` iterations unless
        ``self.ipopt`` sets ``max_iter``."""
        opts = dict(self._options()[1])
        ipopt = {**opts.get("ipopt", {}), **self.ipopt}
        if "max_iter" not in self.ipopt:
            ipopt["max_iter"] = max(int(ipopt.get("max_iter", 3000)), SEQUENCE_MIN_ITER)
        opts["ipopt"] = ipopt
        return opts

    def build(self, masks: Masks) -> Built:
        """Compose and initialise the solver of a sequence of patterns ``masks`` (timed,
        ``build_s`` [s])."""
        t0 = time.perf_counter()
        nlp, fns = compose(masks, self.stages)
        solver = ca.nlpsol("sequence", "ipopt", nlp, {**self.options(), **fns})
        return Built(solver, layout(masks), time.perf_counter() - t0, ("sequence", masks))

    def arguments(
        self, built: Built, sched: Schedule, com_world: np.ndarray, com_vel_world: np.ndarray
    ) -> dict[str, np.ndarray]:
        """Solver arguments of a schedule in its build: ``assemble``'s, ``on`` all 1."""
        args = assemble(built.layout, sched, self.robot, self.config, com_world, com_vel_world)
        return {**args, "p": np.concatenate([args["p"], np.ones(sched.n_intervals)])}
