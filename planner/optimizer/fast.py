"""The fast transition path: fatrop's stage structure, the Ipopt fallback rule and a reach
certificate that proves a transition infeasible before any solve (docs/optimizer.md).

The certificate is a necessary condition of the checker's own limits: at every knot the CoM must
lie within ``reach_max + feasibility_tol`` of each reach centre and, where the CoM box binds,
inside the box grown by ``feasibility_tol``. These are convex sets; a Lagrangian weighting
``lam`` of the squared-distance constraints whose minimum over the box is positive proves their
intersection empty (every candidate CoM violates some weighted constraint), so no trajectory
that the checker would accept exists, whatever the solver.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from planner.robot import EFFECTORS, Robot

from .config import OptimizerConfig
from .problem import NE, NU, NX, Layout
from .schedule import Schedule, reach_ball

#: Mirror-ascent steps on the multipliers per knot (the dual is concave in at most 4 weights).
CERTIFICATE_STEPS = 60


@dataclass(frozen=True)
class Certificate:
    """Proof that a transition is infeasible: the knot, the weights and the certified value.

    Attributes:
        knot: knot index where the reach balls (and box) do not intersect.
        effectors: the effectors whose reach balls take part.
        weights: their Lagrange weights (sum 1).
        value: min over the box of the weighted constraint sum [m^2]; > 0 proves emptiness.
    """

    knot: int
    effectors: tuple[str, ...]
    weights: tuple[float, ...]
    value: float

    def message(self) -> str:
        parts = ", ".join(f"{e} {w:.2f}" for e, w in zip(self.effectors, self.weights, strict=True))
        return (
            f"reach certificate: no CoM at knot {self.knot} is within reach of {parts} "
            f"(and inside the CoM box), by {self.value:.3g} m^2"
        )


def _knot_sets(sched: Schedule, robot: Robot, tol: float):
    """Distinct (knot, centres (m, 3), radii (m,), box or None) reach problems of a schedule."""
    seen = set()
    for k in range(1, sched.n_intervals + 1):
        contacts = sched.knot_contacts[k]
        if not contacts:
            continue
        h = float(sched.heading[k])
        names = tuple(e for e in EFFECTORS if e in contacts)
        balls = [reach_ball(robot, e, contacts[e], h) for e in names]
        centres = np.array([c for c, _ in balls])
        radii = np.array([r + tol for _, r in balls])
        b = sched.box_center[k]
        box = (b, h) if np.all(np.isfinite(b)) else None
        key = (names, centres.round(9).tobytes(), None if box is None else (b.tobytes(), h))
        if key in seen:
            continue
        seen.add(key)
        yield k, names, centres, radii, box


def _inner(lam, centres, radii, box, lo, hi):
    """(value, per-constraint terms ||r - c_e||^2 - h_e^2) at the minimiser r of
    sum lam_e (||r - c_e||^2 - h_e^2) over the box (or all of R^3)."""
    r = lam @ centres
    if box is not None:
        b, h = box
        c, s = np.cos(h), np.sin(h)
        rot = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        # the weighted sum is isotropic: its minimiser over a rotated box is the clipped centroid
        r = b + rot @ np.clip(rot.T @ (r - b), lo, hi)
    d2 = np.sum((r - centres) ** 2, axis=1) - radii**2
    return float(lam @ d2), d2


def reach_certificate(
    sched: Schedule, robot: Robot, box_lo, box_hi, tol: float
) -> Certificate | None:
    """A certificate that no CoM trajectory meets the reach and CoM-box limits within ``tol``
    at some knot, or None when none is found (which proves nothing: the NLP decides).

    Args:
        sched: the transition's (or sequence's) schedule.
        robot: reach limits [m] and shoulder offsets.
        box_lo: CoM box lower corner in the heading frame [m] (relative to the box centre).
        box_hi: its upper corner [m].
        tol: the checker's feasibility tolerance [m]: reach radii and box grow by it.
    """
    lo = np.asarray(box_lo, dtype=float) - tol
    hi = np.asarray(box_hi, dtype=float) + tol
    for k, names, centres, radii, box in _knot_sets(sched, robot, tol):
        m = len(names)
        lam = np.full(m, 1.0 / m)
        for _ in range(CERTIFICATE_STEPS):
            val, d2 = _inner(lam, centres, radii, box, lo, hi)
            if val > 1e-9:
                return Certificate(k, names, tuple(float(v) for v in lam), val)
            if np.all(d2 <= 0.0):  # r is inside every ball (and the box): no certificate exists
                break
            # mirror ascent on the simplex; d2 is the dual's gradient (Danskin)
            lam = lam * np.exp(np.clip(4.0 * d2, -30.0, 30.0))
            lam /= lam.sum()
    return None


def fatrop_structure(lay: Layout) -> dict[str, list[int] | int]:
    """fatrop's manual stage structure of a built NLP: states, controls (contacts' u and the
    lifted wrench sums) and path constraints (wrench, friction, reach, box rows) per stage."""
    nx, nu, ng = [], [], []
    for k in range(lay.n + 1):
        nx.append(NX)
        if k < lay.n:
            n_act = sum(i is not None for i in lay.u[k])
            nu.append(NU * n_act + 6)
            g = 6 + 6 * n_act
        else:
            nu.append(0)
            g = 0
        if lay.g_reach[k] is not None:
            g += NE + 3
        ng.append(g)
    return {"nx": nx, "nu": nu, "ng": ng, "N": lay.n}


def fatrop_options(opts: dict, lay: Layout) -> dict:
    """nlpsol options for fatrop on a built NLP: the equality rows (dynamics gaps, wrench sums)
    and, with ``structure_detection="manual"``, the declared stage structure."""
    out = dict(opts)
    eq = np.zeros(lay.ng, dtype=bool)
    for i in lay.g_gap:
        eq[i : i + NX] = True
    for i in lay.g_wrench:
        eq[i : i + 6] = True
    out["equality"] = eq.tolist()
    if out.get("structure_detection") == "manual":
        out.update(fatrop_structure(lay))
    return out


def solver_options(
    config: OptimizerConfig, solver: str | None = None
) -> tuple[str, dict[str, Any]]:
    """(nlpsol plugin, options) of ``solver`` (default ``config.solver``): Ipopt with the
    ``ipopt`` options, or another plugin with ``solver_options`` merged over fatrop's defaults."""
    if (solver or config.solver) == "ipopt":
        return "ipopt", {
            "ipopt": config.ipopt_options,
            "print_time": False,
            "error_on_fail": False,
        }
    opts: dict[str, Any] = {
        "structure_detection": "auto",
        "print_time": False,
        "error_on_fail": False,
        "fatrop": {"print_level": 0, "tol": config.ipopt_options["tol"], "max_iter": 200},
    }
    for k, v in config.solver_options.items():
        if isinstance(v, Mapping) and isinstance(opts.get(k), dict):
            opts[k] = {**opts[k], **v}
        else:
            opts[k] = v
    return config.solver, opts
