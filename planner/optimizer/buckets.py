"""Horizon buckets of the mapped whole-sequence NLPs (:mod:`planner.optimizer.sequence`).

A build of N intervals hosts any sequence of n <= N intervals. Its extra intervals are inactive:
their switch ``on`` is 0, so they add nothing to the objective and hold the last state; their
contacts are fixed at zero and their path rows unbounded. The optimum is the n-interval NLP's,
but not Ipopt's iterates (adaptive mu's quality function averages over the problem dimension):
docs/optimizer.md#whole-sequence-confirmation.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from typing import Any

import casadi as ca
import numpy as np

from planner.robot import Robot

from .config import OptimizerConfig
from .patterns import compose_patterns, pattern_layout
from .problem import (
    NE,
    NG_FRICTION,
    NP_CONTACT,
    NU,
    NX,
    Built,
    Layout,
    Masks,
    _stage_functions,
    assemble,
)
from .schedule import Schedule
from .sequence import ALL, NG_KNOT, StageFunctions, compose, shared_layout, stage_functions

#: bucket size [intervals]: a build of ``BUCKET_INTERVALS * ceil(n / BUCKET_INTERVALS)``
#: intervals hosts an n-interval sequence. 1 builds each length exactly: padding changed Ipopt's
#: iterates and cost 13 % per iteration for 15 padded intervals, a build ~0.1 s (cached per length)
BUCKET_INTERVALS = 1

#: Linear solves of whole sequences: ``min_refinement_steps: 0`` refines
#: a linear solve only where its residual asks for it (Ipopt's ``residual_ratio_max``), not at
#: least once: the same iterates and optima (objectives within 2e-15) at 0-20 % less time per
#: iteration (docs/optimizer.md#whole-sequence-confirmation)
SEQUENCE_REFINE: dict[str, Any] = {"min_refinement_steps": 0}

#: Ipopt's "acceptable" stop of whole sequences, at the agreement gate's accuracy (1e-3 relative
#: objective, 1 mm, 1 mm/s): an iterate whose objective changed by at most 1e-4 relative, with
#: unscaled constraint violation <= 1e-5 and complementarity <= 1e-4, ends the solve
#: (``Solved_To_Acceptable_Level``; the checker still recomputes every constraint). The scaled
#: overall error is left out (``acceptable_tol`` 1e20): its dual part stays at 1e-2 to 1e-1 in the
#: interior-point tail until the last full step, and that tail moves the objective by about 3e-4.
#: On 84 learned-planner sequences: 13 % fewer iterations, the same 84 verdicts, objectives within
#: 3.2e-5 relative and every knot's CoM within 0.71 mm of the converged solve's
#: (docs/optimizer.md#session-21-the-acceptable-stop-and-what-else-was-measured)
SEQUENCE_STOP: dict[str, Any] = {
    "acceptable_tol": 1e20,
    "acceptable_iter": 1,
    "acceptable_obj_change_tol": 1e-4,
    "acceptable_constr_viol_tol": 1e-5,
    "acceptable_compl_inf_tol": 1e-4,
}

#: Ipopt options of whole sequences over the optimizer's: the refinement rule and the stop above
SEQUENCE_IPOPT: dict[str, Any] = {**SEQUENCE_REFINE, **SEQUENCE_STOP}

#: Ipopt's iteration cap of whole sequences at least: 25-contact plans need up to 48 iterations
#: (benchmarks/confirmation_paths.py), so ipopt.yaml's 50 for transitions rejected feasible ones
#: (fast.yaml's Ipopt runs to 100 already; a larger cap of the optimizer's stays)
SEQUENCE_MIN_ITER = 100

#: per-pattern builds kept (the most recent): each plan the planner confirms has its own
#: pattern sequence, so an unbounded cache would grow with every plan of a long run
PATTERN_BUILDS = 4


def truncated(lay: Layout, n: int) -> Layout:
    """The first n intervals of a bucket's layout, with the bucket's vector sizes."""
    return Layout(
        n=n,
        x=lay.x[: n + 1],
        u=lay.u[:n],
        p_contact=lay.p_contact[:n],
        p_knot=lay.p_knot[: n + 1],
        g_friction=lay.g_friction[:n],
        g_reach=lay.g_reach[: n + 1],
        g_box=lay.g_box[: n + 1],
        g_gap=lay.g_gap[:n],
        s=lay.s[:n],
        g_wrench=lay.g_wrench[:n],
        nx=lay.nx,
        np=lay.np,
        ng=lay.ng,
    )


def pad_arguments(args: dict[str, np.ndarray], lay: Layout, n: int) -> dict[str, np.ndarray]:
    """Complete ``assemble``'s arguments for an n-interval sequence in a bucket of ``lay.n``.

    Padding intervals k >= n hold x_n: contacts fixed at zero, friction and knot rows
    unbounded, guesses x_k = x_n (as bounded: its fixed parts), s_k = 0, so their gap and wrench
    rows hold exactly from the first iterate; ``on`` (appended to p) is 1 on the n real intervals.
    """
    big, inf = lay.n, np.inf
    x0, lbx, ubx = args["x0"], args["lbx"], args["ubx"]
    lbg, ubg = args["lbg"], args["ubg"]
    i_n = lay.x[n]
    held = np.clip(x0[i_n : i_n + NX], lbx[i_n : i_n + NX], ubx[i_n : i_n + NX])
    eye = np.eye(3).reshape(-1, order="F")
    for k in range(n, big):
        u0, g = lay.u[k][0], lay.g_friction[k][0]
        lbx[u0 : u0 + NE * NU] = ubx[u0 : u0 + NE * NU] = x0[u0 : u0 + NE * NU] = 0.0
        x0[lay.s[k] : lay.s[k] + 6] = 0.0
        x0[lay.x[k + 1] : lay.x[k + 1] + NX] = held
        lbg[g : g + NE * NG_FRICTION], ubg[g : g + NE * NG_FRICTION] = -inf, inf
        r = lay.g_reach[k + 1]
        lbg[r : r + NG_KNOT], ubg[r : r + NG_KNOT] = -inf, inf
        for j in range(NE):
            q = lay.p_contact[k] + NP_CONTACT * j
            args["p"][q + 3 : q + 12] = eye
    on = (np.arange(big) < n).astype(float)
    return {**args, "p": np.concatenate([args["p"], on])}


class MappedSequences:
    """Mapped whole-sequence solvers: one per horizon bucket (the default) or, with
    ``patterns = True``, one per contact-pattern sequence; built on first use.

    With ``patterns`` (the default) each interval carries only its active effectors
    (:mod:`planner.optimizer.patterns`): about 17 % less time per Ipopt iteration at the same
    optimum (objectives within 4e-8), for a build per sequence (0.05 s, and 0.1 s for the first
    one, which builds the stage functions of each pattern) instead of one per length (0.04 s).
    ``patterns = False`` gives the shared mapped build, one per horizon bucket
    (docs/optimizer.md#whole-sequence-confirmation).

    Args:
        robot: robot model.
        config: optimizer configuration (weights, dt).
        solver_options: ``() -> (plugin, nlpsol options)`` of the optimizer (Ipopt).
        bucket: bucket size [intervals]; a sequence of n intervals is solved in the build of
            ``bucket * ceil(n / bucket)`` intervals (1: one build per length, no padding).
    """

    def __init__(
        self,
        robot: Robot,
        config: OptimizerConfig,
        solver_options: Callable[[], tuple[str, dict[str, Any]]],
        bucket: int = BUCKET_INTERVALS,
    ) -> None:
        self.robot, self.config, self.bucket = robot, config, int(bucket)
        self.patterns = True
        #: per-pattern builds the optimizer keeps, the most recent (``PATTERN_BUILDS``)
        self.pattern_builds = PATTERN_BUILDS
        #: Ipopt options of sequence builds, over the optimizer's (``SEQUENCE_IPOPT``)
        self.ipopt: dict[str, Any] = dict(SEQUENCE_IPOPT)
        self._options = solver_options
        self._stages: dict[tuple, StageFunctions] = {}
        self._base: dict[str, ca.Function] | None = None  # shared by every pattern's stages

    def stages(self, mask: tuple[bool, ...] = ALL, variant: int | None = None) -> StageFunctions:
        """The stage functions of an interval with active effectors ``mask`` (cached): both
        variants, or only ``variant`` (0: first interval, 1: the others)."""
        key = (mask, variant)
        if key not in self._stages:
            which = (0, 1) if variant is None else (variant,)
            if self._base is None:
                self._base = _stage_functions(self.robot, self.config)
            self._stages[key] = stage_functions(self.robot, self.config, mask, which, self._base)
        return self._stages[key]

    def horizon(self, n: int) -> int:
        """Intervals of the build hosting an n-interval sequence."""
        return max(2, self.bucket * math.ceil(n / self.bucket))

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

    def build(self, n_bucket: int) -> Built:
        """Compose and initialise the solver of ``n_bucket`` intervals (timed, build_s [s])."""
        t0 = time.perf_counter()
        nlp, fns = compose(n_bucket, self.stages())
        solver = ca.nlpsol("sequence", "ipopt", nlp, {**self.options(), **fns})
        lay = shared_layout(n_bucket)
        return Built(solver, lay, time.perf_counter() - t0, ("sequence", n_bucket))

    def build_patterns(self, masks: Masks) -> Built:
        """Compose and initialise the solver of a sequence of patterns ``masks`` (timed)."""
        t0 = time.perf_counter()
        nlp, fns = compose_patterns(masks, self.stages)
        solver = ca.nlpsol("sequence", "ipopt", nlp, {**self.options(), **fns})
        key = ("sequence_patterns", masks)
        return Built(solver, pattern_layout(masks), time.perf_counter() - t0, key)

    def arguments(
        self,
        bucket: Built,
        sched: Schedule,
        com_world: np.ndarray,
        com_vel_world: np.ndarray,
    ) -> tuple[Built, dict[str, np.ndarray]]:
        """(the bucket's solver with the schedule's layout, solver arguments) of a sequence;
        a pattern build (``key[0] == "sequence_patterns"``) is its own layout, ``on`` all 1."""
        n = sched.n_intervals
        if bucket.key[0] == "sequence_patterns":
            args = assemble(bucket.layout, sched, self.robot, self.config, com_world, com_vel_world)
            return bucket, {**args, "p": np.concatenate([args["p"], np.ones(n)])}
        view = Built(bucket.solver, truncated(bucket.layout, n), bucket.build_s, bucket.key)
        args = assemble(view.layout, sched, self.robot, self.config, com_world, com_vel_world)
        return view, pad_arguments(args, bucket.layout, n)
