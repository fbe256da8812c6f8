"""Whole-sequence NLPs without inactive contacts: one mapped stage function per contact pattern.

The shared mapped NLP (:mod:`planner.optimizer.sequence`) carries all four end-effectors on
every interval; the inactive ones are fixed at zero and their six friction rows are unbounded.
Ipopt removes the fixed variables but keeps the unbounded rows (each with a free slack) in its
KKT system, so a 25-contact plan factorizes about 7,300 inequality rows where 4,500 are live.
Here interval k carries only its active effectors, like ``build_nlp(n, masks)`` (the
per-structure build), and the NLP is composed from runs of equal patterns, each run one
``Function.map`` of that pattern's SX stage function. Stage functions are cached per pattern;
the composition (MX, ~10 ms) is per sequence.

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


def runs(masks: Masks) -> list[tuple[int, int]]:
    """[a, b) interval ranges solved by one stage function each: interval 0 alone (it has no
    knot rows), then maximal runs of equal patterns."""
    out, a = [(0, 1)], 1
    for k in range(2, len(masks) + 1):
        if k == len(masks) or masks[k] != masks[a]:
            out.append((a, k))
            a = k
    return out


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


def _run_views(w, p, lam, masks: Masks, a: int, b: int) -> tuple[list, ca.MX]:
    """[z, xn, p, on] of intervals [a, b) (columns) and their multipliers."""
    n, (off, roff) = len(masks), _sizes(masks)
    nz, L = int(off[a + 1] - off[a]), b - a
    z = ca.reshape(w[int(off[a]) : int(off[b])], nz, L)
    xn = ca.reshape(w[[int(off[k + 1]) + i for k in range(a, b) for i in range(NX)]], NX, L)
    pv = ca.reshape(p[NPS * a : NPS * b], NPS, L)
    on = p[NPS * n + NP_KNOT + a : NPS * n + NP_KNOT + b].T
    lam_r = ca.reshape(lam[int(roff[a]) : int(roff[b])], int(roff[a + 1] - roff[a]), L)
    return [z, xn, pv, on], lam_r


def compose_patterns(
    masks: Masks, stages: Stages
) -> tuple[dict[str, ca.MX], dict[str, ca.Function]]:
    """The NLP {x, p, f, g} of a sequence with patterns ``masks`` and its derivative functions
    (nlpsol options), as MX graphs of per-pattern mapped stage functions."""
    n = len(masks)
    if n < 2:
        raise ValueError(f"a mapped sequence NLP needs >= 2 intervals, got {n}")
    off, roff = _sizes(masks)
    w = ca.MX.sym("x", int(off[n]) + NX)
    p = ca.MX.sym("p", NPS * n + NP_KNOT + n)
    lam, sigma = ca.MX.sym("lam_g", int(roff[n]) + NG_KNOT), ca.MX.sym("lam_f")
    f, g, grad, jnz, hnz, hsp = 0, [], [], [], [], []
    for a, b in runs(masks):
        i = min(a, 1)
        st = stages(masks[a], i)
        args, lam_r = _run_views(w, p, lam, masks, a, b)
        call = (lambda fn: fn) if b - a == 1 else (lambda fn: fn.map(b - a))  # noqa: B023
        gi, ci = call(st.value[i])(*args)
        f += ca.sum2(ci)
        g.append(ca.vec(gi))
        grad.append(ca.vec(call(st.grad[i])(*args)))
        jnz.append(call(st.jac[i])(*args).nz[:])
        hnz.append(call(st.hess[i])(args[0], args[2], args[3], sigma, lam_r).nz[:])
        hsp += [st.hess[i].sparsity_out(0)] * (b - a)
    st = stages(masks[-1], 1)
    last = [w[int(off[n]) :], p[NPS * n : NPS * n + NP_KNOT]]
    g.append(st.knot(*last))
    grad.append(ca.DM.zeros(NX))
    jnz.append(st.knot_jac(*last).nz[:])
    hnz.append(st.knot_hess(*last, lam[int(roff[n]) :]).nz[:])
    hsp.append(st.knot_hess.sparsity_out(0))
    g_all, jac_sp, perm = ca.vertcat(*g), *_jacobian_pattern(masks, stages)
    fns = {
        "grad_f": ca.Function(
            "nlp_grad_f", [w, p], [f, ca.vertcat(*grad)], ["x", "p"], ["f", "grad_f_x"]
        ),
        "jac_g": ca.Function(
            "nlp_jac_g",
            [w, p],
            [g_all, ca.MX(jac_sp, ca.vertcat(*jnz)[perm])],
            ["x", "p"],
            ["g", "jac_g_x"],
        ),
        "hess_lag": ca.Function(
            "nlp_hess_l",
            [w, p, sigma, lam],
            [ca.MX(ca.diagcat(*hsp), ca.vertcat(*hnz))],
            ["x", "p", "lam_f", "lam_g"],
            ["hess_gamma_x_x"],
        ),
    }
    return {"x": w, "p": p, "f": f, "g": g_all}, fns
