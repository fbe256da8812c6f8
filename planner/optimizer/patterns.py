"""Whole-sequence NLPs without inactive contacts: one mapped stage function per contact pattern.

The shared mapped NLP (:mod:`planner.optimizer.sequence`) carries all four end-effectors on
every interval; the inactive ones are fixed at zero and their six friction rows are unbounded.
Ipopt removes the fixed variables but keeps the unbounded rows (each with a free slack) in its
KKT system, so a 25-contact plan factorizes about 7,300 inequality rows where 4,500 are live.
Here interval k carries only its active effectors, like ``build_nlp(n, masks)`` (the
per-structure build), and the NLP is composed of one ``Function.map`` of each pattern's SX
stage function over all the intervals with that pattern (:func:`groups`), whose outputs index
vectors put back into stage order. Stage functions are cached per pattern; the composition
(MX) is per sequence.

Variables, parameters and rows are ``build_nlp(n, robot, config, masks)``'s, with its
:class:`Layout` (:func:`pattern_layout`), plus the n switches ``on`` (all 1) appended to p so
that the stage functions are the shared path's.
"""

from __future__ import annotations

from collections.abc import Callable

import casadi as ca
import numpy as np

from .problem import NE, NG_FRICTION, NP_KNOT, NU, NX, Layout, Masks
from .sequence import NG_KNOT, NPS, StageFunctions

#: (mask, variant) -> stage functions with that variant (0: first interval, 1: the others)
Stages = Callable[[tuple[bool, ...], int], StageFunctions]


def _sizes(masks: Masks) -> tuple[np.ndarray, np.ndarray]:
    """(first variable, first row) of every interval k = 0..n (n: the last knot's)."""
    m = np.array([sum(mk) for mk in masks])
    nz = NX + NU * m + 6
    rows = NX + 6 + NG_FRICTION * m + np.where(np.arange(len(m)) > 0, NG_KNOT, 0)
    return np.concatenate([[0], np.cumsum(nz)]), np.concatenate([[0], np.cumsum(rows)])


def pattern_layout(masks: Masks) -> Layout:
    """The :class:`Layout` of ``build_nlp(len(masks), ..., masks)``, computed without building.

    ``np`` excludes the n switches ``on``, which follow the other parameters.
    """
    n = len(masks)
    off, roff = _sizes(masks)
    lay = Layout(n=n, nx=int(off[n]) + NX, np=NPS * n + NP_KNOT, ng=int(roff[n]) + NG_KNOT)
    for k in range(n + 1):
        lay.x.append(int(off[k]))
        lay.p_knot.append(NPS * k)
        knot = int(roff[k + 1]) - NG_KNOT if 0 < k < n else int(roff[k])
        lay.g_reach.append(knot if k else None)
        lay.g_box.append(knot + NE if k else None)
        if k == n:
            break
        active = [j for j in range(NE) if masks[k][j]]
        g = int(roff[k])
        slot = {j: i for i, j in enumerate(active)}
        lay.u.append([int(off[k]) + NX + NU * slot[j] if j in slot else None for j in range(NE)])
        lay.s.append(int(off[k]) + NX + NU * len(active))
        lay.p_contact.append(NPS * k + NP_KNOT)
        lay.g_gap.append(g)
        lay.g_wrench.append(g + NX)
        lay.g_friction.append(
            [g + NX + 6 + NG_FRICTION * slot[j] if j in slot else None for j in range(NE)]
        )
    return lay


def _jacobian_pattern(masks: Masks, stages: Stages) -> tuple[ca.Sparsity, list[int]]:
    """Sparsity of dg/dw and the permutation from stage-ordered to CCS-ordered nonzeros."""
    n = len(masks)
    off, roff = _sizes(masks)
    rows, cols = [], []
    for k in range(n + 1):
        st = stages(masks[min(k, n - 1)], min(k, 1))
        sp = st.knot_jac.sparsity_out(0) if k == n else st.jac[min(k, 1)].sparsity_out(0)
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


def groups(masks: Masks) -> list[tuple[int, list[int]]]:
    """(variant, intervals) solved by one mapped stage function each: interval 0 alone (variant
    0: it has no knot rows), then the other intervals grouped by pattern (variant 1), in the
    order of each pattern's first interval."""
    by: dict[tuple[bool, ...], list[int]] = {}
    for k in range(1, len(masks)):
        by.setdefault(masks[k], []).append(k)
    return [(0, [0])] + [(1, ks) for ks in by.values()]


def _ranges(starts: np.ndarray, ks: list[int], size: int) -> list[int]:
    """Indices ``starts[k] .. starts[k] + size`` for every k of ``ks``, in that order."""
    return (np.asarray(starts)[ks][:, None] + np.arange(size)).ravel().tolist()


def _group_views(w, p, lam, masks: Masks, ks: list[int]) -> tuple[list, ca.MX]:
    """[z, xn, p, on] of intervals ``ks`` (one column each) and their multipliers."""
    n, (off, roff) = len(masks), _sizes(masks)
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


def compose_patterns(
    masks: Masks, stages: Stages
) -> tuple[dict[str, ca.MX], dict[str, ca.Function]]:
    """The NLP {x, p, f, g} of a sequence with patterns ``masks`` and its derivative functions
    (nlpsol options), as MX graphs of one mapped stage function per pattern (:func:`groups`):
    a group's outputs are put back into stage order by index vectors, so the graph holds a
    few maps however often the patterns alternate."""
    n = len(masks)
    if n < 2:
        raise ValueError(f"a mapped sequence NLP needs >= 2 intervals, got {n}")
    off, roff = _sizes(masks)
    w = ca.MX.sym("x", int(off[n]) + NX)
    p = ca.MX.sym("p", NPS * n + NP_KNOT + n)
    lam, sigma = ca.MX.sym("lam_g", int(roff[n]) + NG_KNOT), ca.MX.sym("lam_f")
    f, g, grad, jnz, hnz = 0, [], [], [], []
    nnz_j, nnz_h, blocks = np.zeros(n, dtype=np.int64), np.zeros(n, dtype=np.int64), []
    for i, ks in groups(masks):
        st = stages(masks[ks[0]], i)
        args, lam_r = _group_views(w, p, lam, masks, ks)
        call = (lambda fn: fn) if len(ks) == 1 else (lambda fn: fn.map(len(ks)))  # noqa: B023
        gi, ci = call(st.value[i])(*args)
        f += ca.sum2(ci)
        g.append(ca.vec(gi))
        grad.append(ca.vec(call(st.grad[i])(*args)))
        jnz.append(call(st.jac[i])(*args).nz[:])
        hnz.append(call(st.hess[i])(args[0], args[2], args[3], sigma, lam_r).nz[:])
        nnz_j[ks], nnz_h[ks] = st.jac[i].nnz_out(0), st.hess[i].nnz_out(0)
        blocks.append((ks, st.hess[i].sparsity_out(0)))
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
    st = stages(masks[-1], 1)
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
