"""The parametric centroidal-dynamics NLP (CasADi SX, multiple shooting, stage-wise ordering).

Scaled variables (see docs/optimizer.md): per knot x = [r [m], L = l/M [m/s], K = k/M [m^2/s]];
per interval and end-effector u = [F (3, contact frame, body weights), z (2, CoP, contact frame
[m]), T (torque about the normal / (M|g|) [m])]. Contact poses, friction coefficients, reach
centres and CoM-box centres are NLP parameters; which contacts are active, the reach bounds and
the initial / final state are variable and constraint bounds. With ``masks=None`` every interval
carries all four end-effectors (inactive ones are fixed at zero through their bounds), so the NLP
depends only on the number of intervals.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from planner.robot import EFFECTORS, PALMS, Robot

from .config import OptimizerConfig
from .schedule import Schedule

NX, NU, NE = 9, 6, len(EFFECTORS)
NP_CONTACT = 14  # p (3), R (9, column-major), pyramid coefficient, torsion coefficient [m]
NP_KNOT = 3 * NE + 5  # reach centres (3 per effector), box centre (3), cos / sin heading
NPS = NP_KNOT + NP_CONTACT * NE  # parameters of one interval: knot k's, then its contacts'
NG_FRICTION, NG_BOX = 6, 3
NG_KNOT = NE + NG_BOX  # rows of a knot: reach (one per effector), CoM box

Masks = tuple[tuple[bool, ...], ...]


@dataclass
class Layout:
    """Index maps of one built NLP (variables, parameters, constraints), stage by stage."""

    n: int
    x: list[int] = field(default_factory=list)  # start of x_k, k = 0..N
    u: list[list[int | None]] = field(default_factory=list)  # start of u_{n,e} or None
    p_contact: list[int] = field(default_factory=list)  # start of interval n's contact params
    p_knot: list[int] = field(default_factory=list)  # start of knot k's params
    g_friction: list[list[int | None]] = field(default_factory=list)
    g_reach: list[int | None] = field(default_factory=list)  # 4 rows per knot (k >= 1)
    g_box: list[int | None] = field(default_factory=list)  # 3 rows per knot (k >= 1)
    g_gap: list[int] = field(default_factory=list)
    s: list[int] = field(default_factory=list)  # start of interval n's wrench sum (lifted only)
    g_wrench: list[int] = field(default_factory=list)  # its 6 defining equality rows
    nx: int = 0
    np: int = 0
    ng: int = 0


@dataclass
class Built:
    """A built NLP: solver function, layout, build time [s], cache key and the nlpsol plugin
    that solves it."""

    solver: ca.Function
    layout: Layout
    build_s: float
    key: tuple
    plugin: str = "ipopt"


def stage_parts(robot: Robot, config: OptimizerConfig) -> dict[str, ca.Function]:
    """SX functions of one knot (reach, box), one contact per effector (world force, moment,
    friction rows, cost) and one interval's dynamics ("dyn"): what :func:`build_nlp` inlines
    stage by stage and :mod:`planner.optimizer.stages` differentiates per interval."""
    dt, w = config.dt, config.weights
    gn = float(np.linalg.norm(robot.gravity))
    # the NLP holds scaled quantities; M^2 and (M |g|)^2 make their squares SI ones
    u_mom, u_rate = config.unit_factors(robot.mass, gn)
    ghat = ca.DM(np.asarray(robot.gravity) / gn)
    x, u = ca.SX.sym("x", NX), ca.SX.sym("u", NU)
    pk, q = ca.SX.sym("pk", NP_KNOT), ca.SX.sym("q", NP_CONTACT)
    r = x[0:3]
    reach = ca.vertcat(*[ca.sumsqr(r - pk[3 * j : 3 * j + 3]) for j in range(NE)])
    d = r - pk[3 * NE : 3 * NE + 3]
    c, s = pk[3 * NE + 3], pk[3 * NE + 4]
    box = ca.vertcat(c * d[0] + s * d[1], -s * d[0] + c * d[1], d[2])
    fns = {"knot": ca.Function("knot", [x, pk], [reach, box])}
    pos, rot, cf, ct = q[0:3], ca.reshape(q[3:12], 3, 3), q[12], q[13]
    fc, z, tq = u[0:3], u[3:5], u[5]
    fw = rot @ fc
    cop = pos + rot[:, 0] * z[0] + rot[:, 1] * z[1]
    moment = ca.cross(cop - r, fw) + tq * rot[:, 2]
    fric = ca.vertcat(
        fc[0] - cf * fc[2],
        fc[0] + cf * fc[2],
        fc[1] - cf * fc[2],
        fc[1] + cf * fc[2],
        tq - ct * fc[2],
        tq + ct * fc[2],
    )
    for e in EFFECTORS:
        lx, ly = robot.support(e)
        cost = w.force * ca.sumsqr(fc) + w.torque * u_rate * tq**2
        cost += w.lateral_force * (fc[0] ** 2 + fc[1] ** 2)
        cost += w.cop * ((z[0] / lx) ** 2 + (z[1] / ly) ** 2)
        fns[e] = ca.Function(e, [x, u, q], [fw, moment, fric, cost])
    fsum, msum = ca.SX.sym("fsum", 3), ca.SX.sym("msum", 3)
    lin_rate = ghat + fsum  # l' / (M |g|); msum is k' / (M |g|)
    l_next = x[3:6] + dt * gn * lin_rate
    k_next = x[6:9] + dt * gn * msum
    x_next = ca.vertcat(r + dt * l_next, l_next, k_next)
    cost = u_rate * (w.lin_mom_rate * ca.sumsqr(lin_rate) + w.ang_mom_rate * ca.sumsqr(msum))
    cost += u_mom * (w.lin_mom * ca.sumsqr(l_next) + w.ang_mom * ca.sumsqr(k_next))
    fns["dyn"] = ca.Function("dyn", [x, fsum, msum], [x_next, cost])
    return fns


def offsets(masks: Masks) -> tuple[np.ndarray, np.ndarray]:
    """(first variable, first row) of every interval k = 0..n of an NLP with active patterns
    ``masks`` (n: the last knot's)."""
    m = np.array([sum(mk) for mk in masks])
    nz = NX + NU * m + 6
    rows = NX + 6 + NG_FRICTION * m + np.where(np.arange(len(m)) > 0, NG_KNOT, 0)
    return np.concatenate([[0], np.cumsum(nz)]), np.concatenate([[0], np.cumsum(rows)])


def layout(masks: Masks) -> Layout:
    """The :class:`Layout` of the NLP of active patterns ``masks`` (one per interval), ordered
    as :func:`build_nlp` builds it."""
    n = len(masks)
    off, roff = offsets(masks)
    lay = Layout(n=n, nx=int(off[n]) + NX, np=NPS * n + NP_KNOT, ng=int(roff[n]) + NG_KNOT)
    for k in range(n + 1):
        lay.x.append(int(off[k]))
        lay.p_knot.append(NPS * k)
        knot = int(roff[k + 1]) - NG_KNOT if 0 < k < n else int(roff[k])
        lay.g_reach.append(knot if k else None)
        lay.g_box.append(knot + NE if k else None)
        if k == n:
            break
        g = int(roff[k])
        slot = {j: i for i, j in enumerate(j for j in range(NE) if masks[k][j])}
        lay.u.append([int(off[k]) + NX + NU * slot[j] if j in slot else None for j in range(NE)])
        lay.s.append(int(off[k]) + NX + NU * len(slot))
        lay.p_contact.append(NPS * k + NP_KNOT)
        lay.g_gap.append(g)
        lay.g_wrench.append(g + NX)
        lay.g_friction.append(
            [g + NX + 6 + NG_FRICTION * slot[j] if j in slot else None for j in range(NE)]
        )
    return lay


def build_nlp(
    n: int, robot: Robot, config: OptimizerConfig, masks: Masks | None = None
) -> tuple[dict[str, ca.SX], Layout]:
    """Symbolic NLP {x, p, f, g} of ``n`` intervals and its layout.

    Variables and constraints are ordered stage by stage: [x_k, u_k, s_k] and [gap_k, wrench_k,
    friction_k, reach_k, box_k] (gap_k = x_{k+1} - F(x_k, u_k, s_k)), as fatrop's structure
    detection needs. The total contact force and moment of interval k, s_k (6), is a variable
    defined by the equality rows wrench_k rather than inlined: the same optimum, but the
    Lagrangian Hessian stays sparse (inlined, the squared sums in the cost would couple every
    pair of contact variables of a stage with the CoM), which makes each Ipopt iteration cheaper.

    Args:
        n: number of intervals.
        robot: robot model (support rectangles for the CoP weights and constants).
        config: weights, dt.
        masks: per-interval active pattern (EFFECTORS order); None = all present (shared build).
    """
    masks = ((True,) * NE,) * n if masks is None else masks
    fns = stage_parts(robot, config)
    x_k = ca.SX.sym("x0", NX)
    xs, ps, gs, costs = [x_k], [], [], []
    for k in range(n + 1):
        pk = ca.SX.sym(f"pk{k}", NP_KNOT)
        ps.append(pk)
        if k < n:
            pc = ca.SX.sym(f"pc{k}", NP_CONTACT * NE)
            ps.append(pc)
            fsum, msum, fric_rows = ca.SX.zeros(3), ca.SX.zeros(3), []
            for j, e in enumerate(EFFECTORS):
                if not masks[k][j]:
                    continue
                u = ca.SX.sym(f"u{k}_{j}", NU)
                xs.append(u)
                fw, mom, fric, cost = fns[e](x_k, u, pc[NP_CONTACT * j : NP_CONTACT * (j + 1)])
                fsum, msum = fsum + fw, msum + mom
                fric_rows.append(fric)
                costs.append(cost)
            s_k = ca.SX.sym(f"s{k}", 6)  # a variable: the squared sums stay 6x6 blocks
            x_next_expr, cost = fns["dyn"](x_k, s_k[0:3], s_k[3:6])
            costs.append(cost)
            x_next = ca.SX.sym(f"x{k + 1}", NX)
            xs += [s_k, x_next]
            gs += [x_next - x_next_expr, s_k - ca.vertcat(fsum, msum), *fric_rows]
        if k >= 1:  # x_0 is fixed by its bounds: no path constraints there
            gs += list(fns["knot"](x_k, pk))
        if k == n:
            break
        x_k = x_next
    f = config.dt * ca.sum1(ca.vertcat(*costs))
    nlp = {"x": ca.vertcat(*xs), "p": ca.vertcat(*ps), "f": f, "g": ca.vertcat(*gs)}
    return nlp, layout(masks)


_EYE_F = np.eye(3).reshape(-1, order="F")
_FRICTION_LO = np.array([-np.inf, 0.0, -np.inf, 0.0, -np.inf, 0.0])
_FRICTION_HI = np.array([0.0, np.inf, 0.0, np.inf, 0.0, np.inf])


def _effector_constants(robot: Robot, config: OptimizerConfig) -> list[tuple]:
    """Per effector (EFFECTORS order): squared reach bounds, support (lx, ly), the shoulder's
    offset from the CoM in the feet frame (None for feet) and the control bounds."""
    out = []
    for e in EFFECTORS:
        rlo, rhi = robot.reach(e)
        lx, ly = robot.support(e)
        off = None
        if e in PALMS:  # as schedule.shoulder_offset_world, whose rotation is done per knot
            off = robot.shoulder_in_feet_frame(e) - np.array([0.0, 0.0, robot.com_height])
        hx, hy = 0.5 * lx * config.cop_margin, 0.5 * ly * config.cop_margin
        lo = np.array([-np.inf, -np.inf, 0.0, -hx, -hy, -np.inf])
        hi = np.array([np.inf, np.inf, np.inf, hx, hy, np.inf])
        out.append(((rlo**2, rhi**2), (lx, ly), off, lo, hi))
    return out


def assemble(
    lay: Layout,
    sched: Schedule,
    robot: Robot,
    config: OptimizerConfig,
    com_world: np.ndarray,
    com_vel_world: np.ndarray,
) -> dict[str, np.ndarray]:
    """Numeric solver arguments (x0 guess, bounds, parameters) of one instance."""
    n, inf = lay.n, np.inf
    p = np.zeros(lay.np)
    lbx, ubx = np.full(lay.nx, -inf), np.full(lay.nx, inf)
    lbg, ubg = np.zeros(lay.ng), np.zeros(lay.ng)
    x0 = np.zeros(lay.nx)
    # Initial state fixed; guess: CoM moving linearly to the last box centre.
    i0 = lay.x[0]
    lbx[i0 : i0 + 3] = ubx[i0 : i0 + 3] = com_world
    lbx[i0 + 3 : i0 + 6] = ubx[i0 + 3 : i0 + 6] = com_vel_world
    lbx[i0 + 6 : i0 + 9] = ubx[i0 + 6 : i0 + 9] = 0.0
    if sched.final_rest:
        iN = lay.x[n]
        lbx[iN + 3 : iN + 6] = ubx[iN + 3 : iN + 6] = 0.0
    target = sched.box_center[n] if np.all(np.isfinite(sched.box_center[n])) else com_world
    d = target - com_world
    xi = np.asarray(lay.x)[:, None] + np.arange(3)
    # elementwise as the per-knot expressions com + d * k / n and d / (n dt): the same bits
    x0[xi] = com_world + d * np.arange(n + 1)[:, None] / n
    x0[xi + 3] = d / (n * config.dt)
    x0[i0 : i0 + 6] = np.concatenate([com_world, com_vel_world])
    consts = _effector_constants(robot, config)
    _assemble_knots(lay, sched, config, consts, p, lbg, ubg)
    _assemble_intervals(lay, sched, config, consts, p, x0, lbx, ubx, lbg, ubg)
    return {"x0": x0, "lbx": lbx, "ubx": ubx, "lbg": lbg, "ubg": ubg, "p": p}


def _assemble_knots(lay, sched, config, consts, p, lbg, ubg) -> None:
    """Knot parameters (reach centres, box centre, heading) and the reach and box bounds."""
    lo, hi = np.asarray(config.final_com_lo), np.asarray(config.final_com_hi)
    finite = np.isfinite(np.asarray(sched.box_center, dtype=float)).all(axis=1)
    for k in range(lay.n + 1):
        pk, contacts, gi = lay.p_knot[k], sched.knot_contacts[k], lay.g_reach[k]
        h = sched.heading[k]
        ch, sh = np.cos(h), np.sin(h)
        for j, e in enumerate(EFFECTORS):
            c = contacts.get(e)
            if c is not None:
                o = consts[j][2]  # feet: no offset (x - 0.0 is x, bit for bit)
                if o is None:
                    p[pk + 3 * j : pk + 3 * j + 3] = c.position
                else:
                    off = np.array([ch * o[0] - sh * o[1], sh * o[0] + ch * o[1], o[2]])
                    p[pk + 3 * j : pk + 3 * j + 3] = c.position - off
            if gi is not None:
                lbg[gi + j], ubg[gi + j] = consts[j][0] if c is not None else (-np.inf, np.inf)
        ok = bool(finite[k])
        p[pk + 3 * NE : pk + 3 * NE + 3] = sched.box_center[k] if ok else 0.0
        p[pk + 3 * NE + 3 : pk + 3 * NE + 5] = ch, sh
        gb = lay.g_box[k]
        if gb is not None:
            lbg[gb : gb + 3], ubg[gb : gb + 3] = (lo, hi) if ok else (-np.inf, np.inf)


def _assemble_intervals(lay, sched, config, consts, p, x0, lbx, ubx, lbg, ubg) -> None:
    """Contact parameters, control and friction bounds, and the foot-force guess."""
    for k in range(lay.n):
        contacts = sched.interval_contacts[k]
        n_feet = sum(e.endswith("foot") for e in contacts)
        for j, e in enumerate(EFFECTORS):
            q = lay.p_contact[k] + NP_CONTACT * j
            c = contacts.get(e)
            ui, gi = lay.u[k][j], lay.g_friction[k][j]
            if c is None:
                if ui is not None:
                    lbx[ui : ui + NU] = ubx[ui : ui + NU] = 0.0
                    lbg[gi : gi + NG_FRICTION], ubg[gi : gi + NG_FRICTION] = -np.inf, np.inf
                p[q + 3 : q + 12] = _EYE_F
                continue
            if ui is None:
                raise ValueError(f"NLP built without {e} on interval {k}")
            _, (lx, ly), _, lo, hi = consts[j]
            p[q : q + 3] = c.position
            p[q + 3 : q + 12] = c.rotation.reshape(-1, order="F")
            p[q + 12] = c.mu / np.sqrt(2.0)
            p[q + 13] = config.torsion_factor * c.mu * 0.5 * min(lx, ly)
            lbx[ui : ui + NU], ubx[ui : ui + NU] = lo, hi
            lbg[gi : gi + NG_FRICTION], ubg[gi : gi + NG_FRICTION] = _FRICTION_LO, _FRICTION_HI
            if e.endswith("foot") and n_feet:
                x0[ui + 2] = 1.0 / (n_feet * max(c.normal[2], 0.3))


def unpack(lay: Layout, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """States (N+1, 9) and controls (N, 4, 6) (zeros where absent) from a solution vector."""
    states = x[np.asarray(lay.x)[:, None] + np.arange(NX)]
    ctrl = np.zeros((lay.n, NE, NU))
    for k, row in enumerate(lay.u):
        for j, i in enumerate(row):
            if i is not None:
                ctrl[k, j] = x[i : i + NU]
    return states, ctrl


def masks_key(masks: Sequence[Sequence[bool]]) -> Masks:
    return tuple(tuple(bool(v) for v in m) for m in masks)
