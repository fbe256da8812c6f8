"""CentroidalOptimizer: builds (once, cached) and solves the centroidal momentum NLP."""

from __future__ import annotations

import time
from collections.abc import Iterable, Mapping, Sequence
from typing import Any

import casadi as ca
import numpy as np

from planner.contact import Stance
from planner.robot import EFFECTORS, Robot

from .compiled import compile_cache
from .config import OptimizerConfig
from .fast import fatrop_options, reach_certificate, solver_options
from .heap import keep_freed_memory
from .momentum import MomentumCertifier
from .outcome import certified, checked_solve
from .problem import Built, Masks, assemble, build_nlp, masks_key
from .result import SequenceResult, TransitionResult
from .schedule import Move, Schedule, build_schedule, transition_schedule
from .sequence import MappedSequences


class CentroidalOptimizer:
    """Fixed-timing centroidal momentum optimizer (paper section IV).

    Usage::

        opt = CentroidalOptimizer(robot)                       # defaults
        opt = CentroidalOptimizer(robot, cfg, dt=0.2)           # config plus field overrides
        opt = hydra.utils.instantiate(cfg.optimizer, robot=robot)   # conf/optimizer/fast.yaml
        res = opt.solve_transition(stance, ("left_foot", new_contact), com, com_vel)

    The NLP is built once per horizon length and contact structure (``config.structure``: by
    default per structure for transitions; whole sequences beyond the per-structure horizon one
    mapped build per sequence of contact patterns, the latest ``sequences.pattern_builds``
    kept), cached in ``self.builds``; ``build_count`` counts builds, and solving more instances
    never rebuilds a cached one.

    Args:
        robot: robot model.
        config: an OptimizerConfig, a mapping of its fields, or None for defaults.
        **overrides: OptimizerConfig fields replacing those of ``config`` (Hydra passes YAML keys).
    """

    def __init__(
        self,
        robot: Robot,
        config: OptimizerConfig | Mapping[str, Any] | None = None,
        **overrides: Any,
    ) -> None:
        if isinstance(robot, Mapping):  # un-instantiated Hydra node
            robot = Robot(**{k: v for k, v in robot.items() if k != "_target_"})
        if config is None:
            config = OptimizerConfig()
        elif isinstance(config, Mapping):
            config = OptimizerConfig(**{str(k): v for k, v in config.items()})
        self.robot = robot
        self.config = config.with_overrides(**overrides) if overrides else config
        self.builds: dict[tuple, Built] = {}
        self._evicted_build_s = 0.0  # build time [s] of sequence builds no longer cached
        self.build_count = 0
        self.sequences = MappedSequences(
            self.robot, self.config, lambda: self._solver_options("ipopt")
        )
        self._nlps: dict[tuple, dict] = {}  # symbolic NLPs kept for the fallback solver
        self._fallbacks: dict[tuple, ca.Function] = {}
        self.momentum = MomentumCertifier()  # the LPs of config.momentum_certificate
        # compiled per-structure solvers, kept on disk (config.jit; planner/optimizer/compiled.py)
        self.compiled = compile_cache(self.config.jit)

    # ----------------------------------------------------------------------------- building
    def _solver_options(self, solver: str | None = None) -> tuple[str, dict[str, Any]]:
        return solver_options(self.config, solver)

    def built(
        self,
        n_intervals: int,
        masks: Sequence[Sequence[bool]] | None = None,
        knots: Sequence[Sequence[bool]] | None = None,
    ) -> Built:
        """The cached NLP for ``n_intervals`` (and ``masks`` if structures are not shared).

        fatrop (``solver``) solves per-structure builds only, one build per pattern of the
        contacts bounding each knot's reach (``knots``, EFFECTORS order); shared builds use
        Ipopt. CasADi 3.8's fatrop interface leaves the multipliers of rows without bounds at
        their values from the previous solve, and they enter the Hessian: on a build whose
        unbounded rows change between solves (the reach row of a palm placed in one instance
        and not in the next) labels would depend on the order of the solves.
        """
        per = masks is not None and self.config.per_structure(n_intervals)
        key_masks = masks_key(masks) if per else None
        plugin, opts = self._solver_options()
        if not per:
            plugin, opts = "ipopt", self._solver_options("ipopt")[1]
        key: tuple = (n_intervals, key_masks)
        if plugin == "fatrop" and knots is not None:
            key = (n_intervals, key_masks, masks_key(knots))
        if key not in self.builds:
            t0 = time.perf_counter()
            nlp, lay = build_nlp(n_intervals, self.robot, self.config, key_masks)
            if plugin == "fatrop":
                opts = fatrop_options(opts, lay)
            solver = self._nlpsol("centroidal", plugin, nlp, opts)
            self.builds[key] = Built(solver, lay, time.perf_counter() - t0, key, plugin)
            self.build_count += 1
            if self.config.fallback != "none" and plugin != "ipopt":
                self._nlps[key] = nlp
        return self.builds[key]

    def _nlpsol(self, name: str, plugin: str, nlp: dict, opts: dict[str, Any]) -> ca.Function:
        """A per-structure solver: compiled (``config.jit``) or built from its expressions."""
        if self.compiled is None:
            return ca.nlpsol(name, plugin, nlp, opts)
        return self.compiled.nlpsol(name, plugin, nlp, opts)

    def maps_sequence(self, sched: Schedule) -> bool:
        """Whether a schedule is solved in a mapped sequence build (whole sequences beyond the
        per-structure horizon, always by Ipopt)."""
        n = sched.n_intervals
        return sched.final_rest and n >= 2 and not self.config.per_structure(n)

    def sequence_built(self, masks: Masks) -> Built:
        """The cached mapped build of a sequence of contact patterns ``masks``; the oldest
        builds beyond ``sequences.pattern_builds`` are dropped."""
        key: tuple = ("sequence", masks_key(masks))
        if key not in self.builds:
            self.builds[key] = self.sequences.build(key[1])
            self.build_count += 1
            kept = [k for k in self.builds if k[0] == "sequence"]
            for old in kept[: max(0, len(kept) - self.sequences.pattern_builds)]:  # oldest first
                self._evicted_build_s += self.builds.pop(old).build_s
        return self.builds[key]

    def fallback_solver(self, key: tuple) -> ca.Function:
        """Ipopt (``config.ipopt``) on the NLP of build ``key``, built on first use; its build
        time counts in that build's ``build_s``."""
        if key not in self._fallbacks:
            t0 = time.perf_counter()
            opts = self._solver_options("ipopt")[1]
            self._fallbacks[key] = self._nlpsol("centroidal_ipopt", "ipopt", self._nlps[key], opts)
            self.builds[key].build_s += time.perf_counter() - t0
        return self._fallbacks[key]

    @property
    def build_time_s(self) -> float:
        """Total NLP build time so far [s], evicted sequence builds included."""
        return self._evicted_build_s + sum(b.build_s for b in self.builds.values())

    # ------------------------------------------------------------------------------ solving
    def solve_transition(
        self,
        stance: Stance,
        move: Move,
        com: Sequence[float],
        com_vel: Sequence[float],
        warm_start: TransitionResult | None = None,
    ) -> TransitionResult:
        """Solve one contact transition (2 phases of ``steps_per_phase`` intervals).

        Args:
            stance: stance before the move.
            move: (effector, new Contact) or (palm, None) to break it.
            com: initial CoM position, world [m].
            com_vel: initial CoM velocity, world [m/s] (initial angular momentum is zero).
            warm_start: a previous result whose solution initialises this solve.

        Returns:
            A TransitionResult; never raises: invalid input and solver failures come back
            infeasible with ``status`` and ``message``.
        """
        try:
            sched = transition_schedule(stance, move, self.robot, self.config)
        except Exception as exc:
            return TransitionResult.failed("invalid_input", f"{type(exc).__name__}: {exc}")
        return self.solve_schedule(sched, com, com_vel, warm_start)

    def solve_transitions(
        self, problems: Iterable[Mapping[str, Any] | Sequence[Any]], warm_start: bool = False
    ) -> list[TransitionResult]:
        """Solve many transitions; each problem is (stance, move, com, com_vel) or a mapping.

        Args:
            problems: arguments of :meth:`solve_transition` (positional tuple or keywords).
            warm_start: warm start each solve from the previous feasible result.
        """
        out: list[TransitionResult] = []
        prev: TransitionResult | None = None
        for prob in problems:
            kw = (
                dict(prob)
                if isinstance(prob, Mapping)
                else dict(zip(("stance", "move", "com", "com_vel"), prob, strict=True))
            )
            if warm_start and prev is not None:
                kw.setdefault("warm_start", prev)
            res = self.solve_transition(**kw)
            if res.feasible:
                prev = res
            out.append(res)
        return out

    def solve_sequence(
        self,
        stances: Sequence[Stance],
        com: Sequence[float],
        com_vel: Sequence[float],
        warm_start: TransitionResult | None = None,
    ) -> SequenceResult:
        """Solve a whole contact sequence as one NLP, ending at rest.

        Consecutive stances differ by one move; each transition takes ``2 * steps_per_phase``
        intervals and ``settle_steps`` intervals in the last stance are appended, after which the
        CoM velocity is zero. The CoM box binds at the end of every transition
        (``box_every_transition``) and at the last knot.
        """
        keep_freed_memory()  # a confirmation's factorisations reuse their pages (heap.py)
        try:
            sched = build_schedule(list(stances), self.robot, self.config, settle=True)
        except Exception as exc:
            return SequenceResult.failed("invalid_input", f"{type(exc).__name__}: {exc}")
        res = self.solve_schedule(sched, com, com_vel, warm_start)
        return SequenceResult(
            **{k: getattr(res, k) for k in TransitionResult.__dataclass_fields__},
            stances=list(stances),
            transition_starts=list(sched.transition_starts),
        )

    def solve_schedule(
        self,
        sched: Schedule,
        com: Sequence[float],
        com_vel: Sequence[float],
        warm_start: TransitionResult | None = None,
    ) -> TransitionResult:
        """Solve the NLP of an arbitrary schedule (see planner.optimizer.schedule)."""
        try:
            com_w = np.asarray(com, dtype=float).reshape(3)
            vel_w = np.asarray(com_vel, dtype=float).reshape(3)
        except Exception as exc:
            return TransitionResult.failed("invalid_input", f"com / com_vel: {exc}")
        if not (np.all(np.isfinite(com_w)) and np.all(np.isfinite(vel_w))):
            return TransitionResult.failed(
                "invalid_input", f"non-finite initial state com={com_w}, com_vel={vel_w}"
            )
        try:
            return self._solve(sched, com_w, vel_w, warm_start)
        except Exception as exc:
            return TransitionResult.failed("exception", f"{type(exc).__name__}: {exc}")

    def _solve(
        self,
        sched: Schedule,
        com_w: np.ndarray,
        vel_w: np.ndarray,
        warm_start: TransitionResult | None,
    ) -> TransitionResult:
        cfg = self.config
        t0 = time.perf_counter()
        if cfg.reach_certificate:
            cert = reach_certificate(
                sched, self.robot, cfg.final_com_lo, cfg.final_com_hi, cfg.feasibility_tol
            )
            if cert is not None:
                return certified("reach_certificate", cert.message(), t0)
        check_s = time.perf_counter() - t0  # solve times exclude the build and assemble
        fast = False
        if self.maps_sequence(sched):
            built = self.sequence_built(sched.masks())
            args = self.sequences.arguments(built, sched, com_w, vel_w)
        else:
            knots = [[e in c for e in EFFECTORS] for c in sched.knot_contacts]
            built = self.built(sched.n_intervals, sched.masks(), knots)
            args = assemble(built.layout, sched, self.robot, cfg, com_w, vel_w)
            fast = cfg.fallback == "ipopt" and built.key in self._nlps
        # most of fatrop's stalls start in motion: those go to Ipopt directly (docs/optimizer.md)
        direct = fast and cfg.ipopt_from_speed is not None
        direct = direct and float(np.linalg.norm(vel_w)) > cfg.ipopt_from_speed
        if cfg.momentum_certificate == "first" or (direct and cfg.momentum_certificate != "off"):
            t1 = time.perf_counter()
            mcert = self.momentum(sched, self.robot, com_w, vel_w, cfg)
            if mcert is not None:
                out = certified("momentum_certificate", mcert.message(), t1)
                out.solve_time_s += check_s
                return out
            check_s += time.perf_counter() - t1
        warm = False
        raw = getattr(warm_start, "raw", None)
        if raw is not None and raw.get("key") == built.key:
            args["x0"] = np.clip(raw["x"], args["lbx"], args["ubx"])
            args["lam_x0"], args["lam_g0"] = raw["lam_x"], raw["lam_g"]
            warm = True
        if direct:
            res = self._run(self.fallback_solver(built.key), built, sched, args, "ipopt_direct")
        else:
            res = self._run(
                built.solver, built, sched, args, built.plugin, resolved_on_failure=fast
            )
            if not res.feasible and fast:
                res = self._after_fast_failure(res, built, sched, args, com_w, vel_w)
        res.solve_time_s += check_s
        res.warm = warm
        return res

    def _run(
        self,
        solver: ca.Function,
        built: Built,
        sched: Schedule,
        args: dict,
        name: str,
        resolved_on_failure: bool = False,
    ) -> TransitionResult:
        """:func:`checked_solve` with this optimizer's robot and config."""
        return checked_solve(
            solver, built, sched, args, name, self.robot, self.config, resolved_on_failure
        )

    def _after_fast_failure(
        self,
        first: TransitionResult,
        built: Built,
        sched: Schedule,
        args: dict,
        com_w: np.ndarray,
        vel_w: np.ndarray,
    ) -> TransitionResult:
        """After a failed fatrop solve: the momentum certificate (``fallback``), else the Ipopt
        re-solve. fatrop stalls on some feasible transitions (inertia correction stuck at large
        regularisation, dual infeasibility near 1e-2), and its iterate at the cap is no verdict;
        most of the failed solves of infeasible transitions are proved so by the LP in a few ms,
        where Ipopt would run to its cap."""
        t1 = time.perf_counter()
        lp_s = 0.0
        if self.config.momentum_certificate == "fallback":
            mcert = self.momentum(sched, self.robot, com_w, vel_w, self.config)
            if mcert is not None:
                out = certified("momentum_certificate", mcert.message(), t1)
                out.solve_time_s += first.solve_time_s
                out.iterations = first.iterations
                return out
            lp_s = time.perf_counter() - t1
        res = self._run(self.fallback_solver(built.key), built, sched, args, "ipopt_fallback")
        res.solve_time_s += first.solve_time_s + lp_s
        res.iterations += first.iterations
        return res
