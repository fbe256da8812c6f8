"""One interval of the whole-sequence NLP as SX functions with their sparse derivatives.

Interval k contributes the variables ``z_k = [x_k (9), u_k (6 per active effector), s_k (6)]``
and the rows ``[gap_k, wrench_k, friction_k, reach(x_k), box(x_k)]`` (no knot rows at k = 0,
where x_0 is fixed); the last knot adds ``[reach(x_N), box(x_N)]``. The derivatives Ipopt needs
are the stage's own sparse SX Jacobian, gradient and Hessian, which :mod:`sequence` maps over
the horizon: CasADi's MX AD of a mapped graph would evaluate them through dense directional
sweeps, about 10x slower per call.

A per-interval parameter ``on`` (1 on every interval) scales the state increment and the cost,
``x_{k+1} = x_k + on (F(x_k, u_k, s_k) - x_k)``: as a parameter it keeps the gap rows' rounding
that of that sum, which CasADi would otherwise fold into ``F`` (the same optimum, objectives
about 1e-13 apart).
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca

from planner.robot import EFFECTORS

from .config import OptimizerConfig
from .problem import NE, NG_KNOT, NP_CONTACT, NP_KNOT, NPS, NU, NX


@dataclass
class StageFunctions:
    """SX functions of one interval (first or inner) and of the last knot.

    ``value(z, xn, p, on) -> (g, c)``, ``jac -> dg/d[z, xn]``, ``grad -> dc/dz``,
    ``hess(z, p, on, sigma, lam) -> triu d2(sigma c + lam' g)/dz2``; ``c`` includes dt and
    ``on``. ``knot(x, pk) -> g``, ``knot_jac``, ``knot_hess(x, pk, lam)`` for the last knot.
    """

    value: ca.Function
    jac: ca.Function
    grad: ca.Function
    hess: ca.Function
    knot: ca.Function
    knot_jac: ca.Function
    knot_hess: ca.Function


def _stage_expressions(
    config: OptimizerConfig, mask: tuple[bool, ...], parts: dict[str, ca.Function]
) -> tuple[list, list, ca.SX, ca.Function]:
    """Symbols [z, xn, p, on], rows [gap, wrench, friction, knot], the weighted cost and the
    knot function (reach, box) of an interval whose active effectors are ``mask`` (EFFECTORS
    order): z holds only their u and only their friction rows exist; p holds every effector's
    contact parameters. ``parts``: :func:`planner.optimizer.problem.stage_parts`."""
    active = [j for j in range(NE) if mask[j]]
    nz = NX + NU * len(active) + 6
    z, xn = ca.SX.sym("z", nz), ca.SX.sym("xn", NX)
    p, on = ca.SX.sym("p", NPS), ca.SX.sym("on")
    x, u, s = z[0:NX], z[NX : nz - 6], z[nz - 6 :]
    pk, pc = p[0:NP_KNOT], p[NP_KNOT:]
    fsum, msum = ca.SX.zeros(3), ca.SX.zeros(3)
    fric, costs = [], []
    for i, j in enumerate(active):
        q = pc[NP_CONTACT * j : NP_CONTACT * (j + 1)]
        fw, mom, fr, cost = parts[EFFECTORS[j]](x, u[NU * i : NU * (i + 1)], q)
        fsum, msum = fsum + fw, msum + mom
        fric.append(fr)
        costs.append(cost)
    x_next, cost = parts["dyn"](x, s[0:3], s[3:6])
    costs.append(cost)
    gap = xn - (x + on * (x_next - x))
    reach, box = parts["knot"](x, pk)
    rows = [gap, s - ca.vertcat(fsum, msum), *fric, reach, box]
    return [z, xn, p, on], rows, config.dt * on * ca.sum1(ca.vertcat(*costs)), parts["knot"]


def stage_functions(
    config: OptimizerConfig, mask: tuple[bool, ...], first: bool, parts: dict[str, ca.Function]
) -> StageFunctions:
    """The stage functions of an interval with active effectors ``mask``: the first interval
    (``first``: no knot rows) or an inner one. ``parts`` as in :func:`_stage_expressions`."""
    (z, xn, p, on), rows, cost, knot = _stage_expressions(config, mask, parts)
    name, g = ("first", ca.vertcat(*rows[:-2])) if first else ("inner", ca.vertcat(*rows))
    sigma, lam = ca.SX.sym("sigma"), ca.SX.sym("lam", g.shape[0])
    lag = sigma * cost + ca.dot(lam, g)
    # the Lagrangian is linear in x_{k+1}: the Hessian is block diagonal in the z_k
    if ca.jacobian(ca.gradient(lag, xn), ca.vertcat(z, xn)).nnz():
        raise RuntimeError("stage Lagrangian not linear in x_{k+1}: the composition needs it")
    x, pk = ca.SX.sym("x", NX), ca.SX.sym("pk", NP_KNOT)
    gk = ca.vertcat(*knot(x, pk))
    lam_k = ca.SX.sym("lam", NG_KNOT)
    return StageFunctions(
        value=ca.Function(f"{name}_value", [z, xn, p, on], [g, cost]),
        jac=ca.Function(f"{name}_jac", [z, xn, p, on], [ca.jacobian(g, ca.vertcat(z, xn))]),
        grad=ca.Function(f"{name}_grad", [z, xn, p, on], [ca.gradient(cost, z)]),
        hess=ca.Function(f"{name}_hess", [z, p, on, sigma, lam], [ca.triu(ca.hessian(lag, z)[0])]),
        knot=ca.Function("knot", [x, pk], [gk]),
        knot_jac=ca.Function("knot_jac", [x, pk], [ca.jacobian(gk, x)]),
        knot_hess=ca.Function(
            "knot_hess", [x, pk, lam_k], [ca.triu(ca.hessian(ca.dot(lam_k, gk), x)[0])]
        ),
    )
