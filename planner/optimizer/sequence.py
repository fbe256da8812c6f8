"""Whole-sequence NLPs composed from one stage function mapped over the horizon (no rebuilds).

The shared NLP of :func:`planner.optimizer.problem.build_nlp` (``masks=None``: every interval
carries all four end-effectors) is a chain of identical stages. Interval k contributes the
variables ``z_k = [x_k (9), u_k (4 x 6), s_k (6)]`` and the rows ``[gap_k, wrench_k,
friction_k, reach(x_k), box(x_k)]`` (no knot rows at k = 0, where x_0 is fixed); the last knot
adds ``[reach(x_N), box(x_N)]``. Here that chain is one MX graph: the SX stage function (built
once per optimizer) called through ``Function.map``, so composing N intervals costs
milliseconds instead of the seconds of expanding N stages into one SX graph and differentiating
it. The derivatives Ipopt needs are composed the same way from the stage's own sparse SX
Jacobian, gradient and Hessian (``jac_g``, ``grad_f``, ``hess_lag`` nlpsol options): CasADi's
MX AD would evaluate them through dense directional sweeps, about 10x slower per call.

A stage's Lagrangian is linear in ``x_{k+1}`` (it enters only its gap row), so the Hessian is
block diagonal in the ``z_k`` and its nonzeros are the stages' in order; the Jacobian's are a
fixed permutation of the stages', computed once per horizon with numpy.

A per-interval parameter ``on`` multiplies the cost and the state increment (``x_{k+1} = x_k +
on (F(x_k, u_k, s_k) - x_k)``): 1 on real intervals, 0 on the padding with which a bucket build
hosts a shorter sequence (:mod:`planner.optimizer.buckets`). Variables, parameters and rows keep
:func:`build_nlp`'s order and :class:`Layout`, so ``assemble``, ``unpack`` and the trajectory
code apply unchanged.
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np

from planner.robot import EFFECTORS, Robot

from .config import OptimizerConfig
from .problem import (
    NE,
    NG_BOX,
    NG_FRICTION,
    NP_CONTACT,
    NP_KNOT,
    NU,
    NX,
    Layout,
    _stage_functions,
)

NZ = NX + NE * NU + 6  # variables of one interval: x_k, u_k (all effectors), s_k
NPS = NP_KNOT + NP_CONTACT * NE  # parameters of one interval: knot k's, then its contacts'
ROWS_FIRST = NX + 6 + NE * NG_FRICTION  # gap, wrench sums, friction
NG_KNOT = NE + NG_BOX  # reach (one per effector), CoM box
ROWS_INNER = ROWS_FIRST + NG_KNOT
ALL = (True,) * NE  # every effector carried: the shared NLP's interval


@dataclass
class StageFunctions:
    """SX functions of one interval and of the last knot, with their sparse derivatives.

    ``value[i](z, xn, p, on) -> (g, c)``, ``jac[i] -> dg/d[z, xn]``, ``grad[i] -> dc/dz``,
    ``hess[i](z, p, on, sigma, lam) -> triu d2(sigma c + lam' g)/dz2`` with i = 0 for the first
    interval (no knot rows) and 1 for the others (None where not built); ``c`` already
    includes dt and ``on``.
    ``knot(x, pk) -> g``, ``knot_jac``, ``knot_hess(x, pk, lam)`` for the last knot.
    """

    value: tuple[ca.Function | None, ca.Function | None]
    jac: tuple[ca.Function | None, ca.Function | None]
    grad: tuple[ca.Function | None, ca.Function | None]
    hess: tuple[ca.Function | None, ca.Function | None]
    knot: ca.Function
    knot_jac: ca.Function
    knot_hess: ca.Function


def _stage_expressions(
    robot: Robot,
    config: OptimizerConfig,
    mask: tuple[bool, ...] = ALL,
    base: dict[str, ca.Function] | None = None,
) -> tuple[list, list, ca.SX, ca.Function]:
    """Symbols [z, xn, p, on], rows [gap, wrench, friction, knot], the weighted cost and the
    knot function (reach, box) of an interval whose active effectors are ``mask`` (EFFECTORS
    order): z holds only their u, and only their friction rows exist (the per-structure
    build's interval); p holds every effector's contact parameters, as in the shared NLP.
    ``base``: the knot, contact and dynamics functions of ``robot`` and ``config`` when the
    caller has them (``problem._stage_functions``), else built here."""
    fns = base if base is not None else _stage_functions(robot, config)
    active = [j for j in range(NE) if mask[j]]
    nz = NX + NU * len(active) + 6
    z, xn = ca.SX.sym("z", nz), ca.SX.sym("xn", NX)
    p, on = ca.SX.sym("p", NPS), ca.SX.sym("on")
    x, u, s = z[0:NX], z[NX : nz - 6], z[nz - 6 :]
    pk, pc = p[0:NP_KNOT], p[NP_KNOT:]
    fsum, msum = ca.SX.zeros(3), ca.SX.zeros(3)
    fric, costs = [], []
    for i, j in enumerate(active):
        e = EFFECTORS[j]
        q = pc[NP_CONTACT * j : NP_CONTACT * (j + 1)]
        fw, mom, fr, cost = fns[e](x, u[NU * i : NU * (i + 1)], q)
        fsum, msum = fsum + fw, msum + mom
        fric.append(fr)
        costs.append(cost)
    x_next, cost = fns["dyn"](x, s[0:3], s[3:6])
    costs.append(cost)
    # on = 1: x_{k+1} = F(x_k, ...); on = 0 (padding): x_{k+1} = x_k, the state is held
    gap = xn - (x + on * (x_next - x))
    reach, box = fns["knot"](x, pk)
    rows = [gap, s - ca.vertcat(fsum, msum), *fric, reach, box]
    return [z, xn, p, on], rows, config.dt * on * ca.sum1(ca.vertcat(*costs)), fns["knot"]


def stage_functions(
    robot: Robot,
    config: OptimizerConfig,
    mask: tuple[bool, ...] = ALL,
    variants: tuple[int, ...] = (0, 1),
    base: dict[str, ca.Function] | None = None,
) -> StageFunctions:
    """Build the stage functions and their derivatives (SX, once per optimizer and contact
    pattern ``mask``; ~6 ms per variant). ``variants`` (0: first interval, 1: the others)
    names those built; the others are None (a sequence has one first interval, so the
    per-pattern builds need variant 0 of one pattern only). ``base`` as in
    :func:`_stage_expressions` (the same for every pattern: built once per optimizer)."""
    (z, xn, p, on), rows, cost, knot = _stage_expressions(robot, config, mask, base)
    sigma = ca.SX.sym("sigma")
    value, jac, grad, hess = [None, None], [None, None], [None, None], [None, None]
    for i in variants:
        name, g = ("first", ca.vertcat(*rows[:-2])) if i == 0 else ("inner", ca.vertcat(*rows))
        lam = ca.SX.sym("lam", g.shape[0])
        lag = sigma * cost + ca.dot(lam, g)
        # the Lagrangian is linear in x_{k+1}: the Hessian is block diagonal in the z_k
        if ca.jacobian(ca.gradient(lag, xn), ca.vertcat(z, xn)).nnz():
            raise RuntimeError("stage Lagrangian not linear in x_{k+1}: compose() needs it")
        value[i] = ca.Function(f"{name}_value", [z, xn, p, on], [g, cost])
        jac[i] = ca.Function(f"{name}_jac", [z, xn, p, on], [ca.jacobian(g, ca.vertcat(z, xn))])
        grad[i] = ca.Function(f"{name}_grad", [z, xn, p, on], [ca.gradient(cost, z)])
        h = ca.triu(ca.hessian(lag, z)[0])
        hess[i] = ca.Function(f"{name}_hess", [z, p, on, sigma, lam], [h])
    x, pk = ca.SX.sym("x", NX), ca.SX.sym("pk", NP_KNOT)
    gk = ca.vertcat(*knot(x, pk))
    lam_k = ca.SX.sym("lam", NG_KNOT)
    return StageFunctions(
        value=(value[0], value[1]),
        jac=(jac[0], jac[1]),
        grad=(grad[0], grad[1]),
        hess=(hess[0], hess[1]),
        knot=ca.Function("knot", [x, pk], [gk]),
        knot_jac=ca.Function("knot_jac", [x, pk], [ca.jacobian(gk, x)]),
        knot_hess=ca.Function(
            "knot_hess", [x, pk, lam_k], [ca.triu(ca.hessian(ca.dot(lam_k, gk), x)[0])]
        ),
    )


def row_offset(k: int, n: int) -> int:
    """First constraint row of interval k (k = n: the last knot's rows) of an n-interval NLP."""
    return 0 if k == 0 else ROWS_FIRST + ROWS_INNER * (min(k, n) - 1)


def shared_layout(n: int) -> Layout:
    """The :class:`Layout` of ``build_nlp(n, ..., masks=None)``, computed without building it.

    ``np`` excludes the n padding switches ``on``, which follow the other parameters.
    """
    lay = Layout(n=n, nx=NZ * n + NX, np=NPS * n + NP_KNOT, ng=row_offset(n, n) + NG_KNOT)
    for k in range(n + 1):
        lay.x.append(NZ * k)
        lay.p_knot.append(NPS * k)
        knot = row_offset(k, n) + (ROWS_FIRST if k < n else 0)
        lay.g_reach.append(knot if k else None)
        lay.g_box.append(knot + NE if k else None)
        if k == n:
            break
        lay.u.append([NZ * k + NX + NU * j for j in range(NE)])
        lay.s.append(NZ * k + NX + NE * NU)
        lay.p_contact.append(NPS * k + NP_KNOT)
        g = row_offset(k, n)
        lay.g_gap.append(g)
        lay.g_wrench.append(g + NX)
        lay.g_friction.append([g + NX + 6 + NG_FRICTION * j for j in range(NE)])
    return lay


def _jacobian_pattern(n: int, st: StageFunctions) -> tuple[ca.Sparsity, list[int]]:
    """Sparsity of dg/dw and the permutation from stage-ordered to CCS-ordered nonzeros."""
    rows, cols = [], []
    for k in range(n + 1):
        sp = st.knot_jac.sparsity_out(0) if k == n else st.jac[min(k, 1)].sparsity_out(0)
        r, c = sp.get_triplet()
        rows.append(np.asarray(r) + row_offset(k, n))
        cols.append(np.asarray(c) + NZ * k)
    row, col = np.concatenate(rows), np.concatenate(cols)
    perm = np.lexsort((row, col))  # column-major order, rows ascending within a column
    ncol = NZ * n + NX
    colind = np.concatenate([[0], np.cumsum(np.bincount(col, minlength=ncol))])
    sp = ca.Sparsity(row_offset(n, n) + NG_KNOT, ncol, colind.tolist(), row[perm].tolist())
    return sp, perm.tolist()


def _split(w: ca.MX, p: ca.MX, lam: ca.MX, n: int) -> dict[str, ca.MX]:
    """Stage-wise views of the NLP vectors: columns are intervals."""
    z = ca.reshape(w[: NZ * n], NZ, n)
    ni = ROWS_INNER * (n - 1)
    return {
        "z": z,
        "xn": ca.horzcat(z[0:NX, 1:], w[NZ * n :]),
        "x_last": w[NZ * n :],
        "p": ca.reshape(p[: NPS * n], NPS, n),
        "pk_last": p[NPS * n : NPS * n + NP_KNOT],
        "on": p[NPS * n + NP_KNOT :].T,
        "lam0": lam[:ROWS_FIRST],
        "lam": ca.reshape(lam[ROWS_FIRST : ROWS_FIRST + ni], ROWS_INNER, n - 1),
        "lam_last": lam[ROWS_FIRST + ni :],
    }


def _nonzeros(*blocks: ca.MX) -> ca.MX:
    return ca.vertcat(*[b.nz[:] for b in blocks])


def compose(n: int, st: StageFunctions) -> tuple[dict[str, ca.MX], dict[str, ca.Function]]:
    """The n-interval NLP {x, p, f, g} and its derivative functions (nlpsol options), as MX
    graphs of mapped stage functions."""
    if n < 2:
        raise ValueError(f"a mapped sequence NLP needs >= 2 intervals, got {n}")
    w = ca.MX.sym("x", NZ * n + NX)
    p = ca.MX.sym("p", NPS * n + NP_KNOT + n)
    lam, sigma = ca.MX.sym("lam_g", row_offset(n, n) + NG_KNOT), ca.MX.sym("lam_f")
    v = _split(w, p, lam, n)
    first = [v["z"][:, 0], v["xn"][:, 0], v["p"][:, 0], v["on"][0]]
    rest = [v["z"][:, 1:], v["xn"][:, 1:], v["p"][:, 1:], v["on"][1:]]
    last = [v["x_last"], v["pk_last"]]
    g0, c0 = st.value[0](*first)
    g1, c1 = st.value[1].map(n - 1)(*rest)
    f, g = c0 + ca.sum2(c1), ca.vertcat(g0, ca.vec(g1), st.knot(*last))
    grad = ca.vertcat(st.grad[0](*first), ca.vec(st.grad[1].map(n - 1)(*rest)), ca.DM.zeros(NX))
    jac_sp, perm = _jacobian_pattern(n, st)
    jnz = _nonzeros(st.jac[0](*first), st.jac[1].map(n - 1)(*rest), st.knot_jac(*last))
    h0 = st.hess[0](first[0], first[2], first[3], sigma, v["lam0"])
    h1 = st.hess[1].map(n - 1)(rest[0], rest[2], rest[3], sigma, v["lam"])
    hn = st.knot_hess(*last, v["lam_last"])
    blocks = [st.hess[0].sparsity_out(0)] + [st.hess[1].sparsity_out(0)] * (n - 1)
    hess_sp = ca.diagcat(*blocks, st.knot_hess.sparsity_out(0))
    fns = {
        "grad_f": ca.Function("nlp_grad_f", [w, p], [f, grad], ["x", "p"], ["f", "grad_f_x"]),
        "jac_g": ca.Function(
            "nlp_jac_g", [w, p], [g, ca.MX(jac_sp, jnz[perm])], ["x", "p"], ["g", "jac_g_x"]
        ),
        "hess_lag": ca.Function(
            "nlp_hess_l",
            [w, p, sigma, lam],
            [ca.MX(hess_sp, _nonzeros(h0, h1, hn))],
            ["x", "p", "lam_f", "lam_g"],
            ["hess_gamma_x_x"],
        ),
    }
    return {"x": w, "p": p, "f": f, "g": g}, fns
