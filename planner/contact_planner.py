"""The anytime contact planner: transitions + heuristic + dynamics oracle + ANA* (section V).

Edge cost, eq. (6): d(s, s') + w_s + w_dyn d_dyn(s, s'), with d the XY distance travelled by the
contacts' mean position and d_dyn = dyn_scale x the oracle's objective. Heuristic, eq. (7):
h(s) = d_go(s) + w_s d_go(s) / Delta d_max, d_go from :mod:`planner.search.heuristic` queried at
the weighted mean contact position (feet weight 1, palms ``palm_weight``) and mean feet yaw. The
goal is reached when the mean feet position is inside the scene's goal region. After search, the
solutions are optimized as whole sequences (``solve_sequence``) from the latest to the first until
one is dynamically feasible (section VIII).
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from dataclasses import dataclass, fields
from pathlib import Path

import numpy as np

from planner.conf import build_scene, yaml_defaults
from planner.confirmation import PlanResult, cheapest_confirmed
from planner.contact import Stance
from planner.errors import ConfigError
from planner.oracles.base import DynamicsOracle, TransitionBatch
from planner.prechecks import check_problem
from planner.robot import FEET, Robot
from planner.search.ana_star import AnaStar, SearchContext, SearchResult, Solution
from planner.search.heuristic import make_heuristic
from planner.search.state import SearchState, StateGrid
from planner.terrain import Environment
from planner.transitions.model import TransitionModel


@dataclass(frozen=True)
@yaml_defaults("planner/search.yaml")
class PlannerParams:
    """Search parameters, each set and described in conf/planner/search.yaml: eq. (6)'s w_s [m],
    w_dyn and dyn_scale, epsilon, time_limit [s], max_expansions (None: the time limit alone),
    the heuristic and its options, palm_weight, the duplicate-detection grid (grid_position [m],
    grid_yaw_deg [deg]), max_sequences (None: every solution may be optimized),
    confirm_best_of (confirmed from the latest feasible one back; the cheapest is reported),
    greedy_weight and dear_ratio (the greedy phase's order and length; None: the paper's)."""

    w_s: float
    w_dyn: float
    dyn_scale: float
    epsilon: float
    time_limit: float
    max_expansions: int | None
    heuristic: str
    palm_weight: float
    grid_position: float
    grid_yaw_deg: float
    max_sequences: int | None
    confirm_best_of: int
    greedy_weight: float | None
    dear_ratio: float | None
    heuristic_options: Mapping

    @classmethod
    def from_config(cls, cfg: Mapping) -> PlannerParams:
        names = {f.name for f in fields(cls)}
        kw = {k: v for k, v in dict(cfg).items() if k in names}
        if "heuristic_options" in kw:
            kw["heuristic_options"] = dict(kw["heuristic_options"] or {})
        for k in ("w_s", "w_dyn", "dyn_scale"):
            if k in kw and kw[k] is not None and not float(kw[k]) >= 0:
                raise ConfigError(f"planner.{k} must be >= 0, got {kw[k]!r}")
        tl = kw.get("time_limit")
        if tl is not None and not float(tl) > 0:
            raise ConfigError(f"planner.time_limit (time_limit=) must be > 0 [s], got {tl!r}")
        m = kw.get("max_expansions")
        if m is not None and not (isinstance(m, int) and not isinstance(m, bool) and m > 0):
            raise ConfigError(
                f"planner.max_expansions must be a positive integer or null, got {m!r}"
            )
        b = kw.get("confirm_best_of")
        if b is not None and not (isinstance(b, int) and not isinstance(b, bool) and b >= 1):
            raise ConfigError(f"planner.confirm_best_of must be an integer >= 1, got {b!r}")
        return cls(**kw)


class ContactPlanner:
    """ANA* contact planner over a scene with a dynamics oracle evaluating each expansion's
    children; ``optimizer`` (a CentroidalOptimizer, None: skip it) runs the final sequence
    optimization, ``seed`` seeds the epsilon-greedy choice.

    Raises:
        TerrainError: before any search, from :func:`planner.prechecks.check_problem`.
    """

    def __init__(
        self,
        env: Environment,
        robot: Robot,
        transitions: TransitionModel,
        oracle: DynamicsOracle,
        params: PlannerParams | None = None,
        optimizer=None,
        seed: int = 0,
    ):
        check_problem(env, robot)
        self.env, self.robot, self.transitions, self.oracle = env, robot, transitions, oracle
        self.params = params or PlannerParams()
        self.optimizer, self.seed = optimizer, int(seed)
        p = self.params
        self.dyn_scale = float(p.dyn_scale)
        self.grid = StateGrid(p.grid_position, p.grid_yaw_deg)
        t0 = time.perf_counter()
        self.heuristic_fn = make_heuristic(p.heuristic, env, **dict(p.heuristic_options))
        self.heuristic_build_s = time.perf_counter() - t0
        self.dmax = max(transitions.max_travel, 1e-6)
        self.start_com = env.start_com(robot.com_height)
        self._h: dict[int, float] = {}

    @classmethod
    def from_config(
        cls, cfg, model: str | Path | None = None, env: Environment | None = None
    ) -> ContactPlanner:
        """The planner of a composed plan config (env, robot, optimizer, transitions, planner,
        seed); ``model``: the learned oracle's bundle folder (``planner=learned``), else None;
        ``env``: the scene instead of ``cfg.env``."""
        from hydra.utils import get_method
        from omegaconf import OmegaConf

        env, robot, optimizer = build_scene(cfg, env)
        transitions = TransitionModel.from_config(
            env, robot, OmegaConf.to_container(cfg.transitions, resolve=True)
        )
        oracle_cfg = OmegaConf.to_container(cfg.planner.oracle, resolve=True)
        # the oracle factory gets live objects (robot, optimizer): call _target_ ourselves
        factory = get_method(oracle_cfg.pop("_target_", "planner.oracles.make_oracle"))
        model = None if model is None else str(model)
        oracle = factory(robot=robot, optimizer=optimizer, model=model, **oracle_cfg)
        params = PlannerParams.from_config(OmegaConf.to_container(cfg.planner, resolve=True))
        return cls(env, robot, transitions, oracle, params, optimizer, seed=int(cfg.seed))

    # -- SearchProblem ---------------------------------------------------------------------------
    def weighted_xy(self, stance: Stance) -> np.ndarray:
        """Weighted mean contact position on the XY plane [m]."""
        palm = self.params.palm_weight
        w = np.array([1.0 if c.effector in FEET else palm for c in stance.contacts])
        p = np.array([c.position[:2] for c in stance.contacts])
        return w @ p / w.sum()

    def _h_of(self, d_go: np.ndarray) -> np.ndarray:
        return d_go + self.params.w_s * d_go / self.dmax

    def start(self) -> SearchState:
        s = self.env.start
        xy, yaw = self.weighted_xy(s), s.feet_yaw()
        st = SearchState(
            s, self.start_com.copy(), np.zeros(3), key=self.grid.key(s), xy=xy, yaw=yaw
        )
        self._h[id(st)] = float(self._h_of(self.heuristic_fn.distance(xy[None], yaw))[0])
        return st

    def key(self, state: SearchState):
        return state.key

    def heuristic(self, state: SearchState) -> float:
        return self._h.get(id(state), np.inf)

    def is_goal(self, state: SearchState) -> bool:
        return bool(self.env.goal.contains(state.stance.feet_mean()))

    def successors(self, state: SearchState, ctx: SearchContext):
        cands = self.transitions.candidates(state.stance)
        k = len(cands)
        if k == 0:
            return []
        p = self.params
        xy = np.array([self.weighted_xy(s) for s in cands.stances])
        yaw = np.array([s.feet_yaw() for s in cands.stances])
        keys = [self.grid.key(s) for s in cands.stances]
        # eq. (6): d is the XY travel of the contacts' plain mean position (the weighted mean is
        # the heuristic's query point, eq. 7)
        mean_xy = np.array([s.mean_position()[:2] for s in cands.stances])
        d = np.linalg.norm(mean_xy - state.stance.mean_position()[:2], axis=1)
        h = self._h_of(self.heuristic_fn.distance(xy, yaw))
        g_lb = state.g + d + p.w_s
        known = np.array([ctx.g_of(kk) for kk in keys])
        keep = np.flatnonzero((g_lb < known) & (g_lb + h < ctx.G) & np.isfinite(h))
        if len(keep) == 0:
            return []
        batch = TransitionBatch(
            state.stance,
            [cands.moves[i] for i in keep],
            [cands.stances[i] for i in keep],
            state.com,
            state.com_vel,
            ctx.deadline,
        )
        res = self.oracle.evaluate(batch)
        out = []
        for j, i in enumerate(keep):
            if not res.feasible[j]:
                continue
            cost = d[i] + p.w_s + p.w_dyn * self.dyn_scale * float(res.d_dyn[j])
            child = SearchState(
                cands.stances[i],
                res.com[j],
                res.com_vel[j],
                state,
                cands.moves[i],
                float(res.d_dyn[j]),
                state.g + cost,
                keys[i],
                xy[i],
                float(yaw[i]),
            )
            self._h[id(child)] = float(h[i])
            out.append((child, cost))
        return out

    # -- planning --------------------------------------------------------------------------------
    def search(self, time_limit: float | None = None) -> SearchResult:
        """Run ANA* for ``time_limit`` [s] (default: params.time_limit)."""
        self._h.clear()
        tl = self.params.time_limit if time_limit is None else time_limit
        return AnaStar(
            self,
            self.params.epsilon,
            self.seed,
            tl,
            max_expansions=self.params.max_expansions,
            greedy_weight=self.params.greedy_weight,
            dear_ratio=self.params.dear_ratio,
        ).run()

    def confirm(self, solution: Solution):
        """Whole-sequence optimization of one solution: (SequenceResult, wall [s])."""
        t0 = time.perf_counter()
        stances = [s.stance for s in solution.state.path()]
        res = self.optimizer.solve_sequence(stances, self.start_com, np.zeros(3))
        return res, time.perf_counter() - t0

    def optimize(self, search: SearchResult, cache: dict | None = None) -> PlanResult:
        """Whole-sequence optimization from the latest solution back; the cheapest confirmed wins.

        Solutions are confirmed from the latest back until one is feasible, then the next
        ``confirm_best_of - 1`` earlier ones too, and the feasible one with the least confirmed
        objective is reported: a late solution the regressor priced too cheap loses to an
        earlier one that confirms cheaper.

        Args:
            search: the ANA* result.
            cache: solution index -> :meth:`confirm`'s (result, wall [s]); entries found there
                are not solved again but their wall counts in ``dynamics_s``.
        """
        out = PlanResult(search)
        sols: list[Solution] = search.solutions
        if not sols:
            why = "open list exhausted" if search.exhausted else "time limit reached"
            out.message = f"no contact sequence reaches the goal ({why})"
            return out
        out.chosen = len(sols) - 1
        if self.optimizer is None:
            out.message = "contact sequence found; dynamics optimization skipped (no optimizer)"
            return out
        order = list(range(len(sols) - 1, -1, -1))
        if self.params.max_sequences is not None:
            order = order[: int(self.params.max_sequences)]
        cache = {} if cache is None else cache

        def outcome(i: int) -> tuple[bool, float]:
            if i not in cache:
                cache[i] = self.confirm(sols[i])
            res, wall = cache[i]
            out.tested_sequences += 1
            out.dynamics_s += wall
            return res.feasible, res.objective

        chosen, tried = cheapest_confirmed(order, outcome, int(self.params.confirm_best_of))
        out.chosen = tried[0] if chosen is None else chosen
        out.sequence = cache[out.chosen][0]
        if out.sequence.feasible:
            out.message = (
                f"dynamically feasible plan: solution {out.chosen + 1} of {len(sols)}, "
                f"the cheapest confirmed of {out.tested_sequences} sequence(s) optimized"
            )
        else:
            out.message = (
                f"{len(sols)} contact sequence(s) found but none is dynamically "
                f"feasible ({out.sequence.status}: {out.sequence.message})"
            )
            out.chosen = len(sols) - 1
        return out

    def plan(self, time_limit: float | None = None) -> PlanResult:
        """Search, then optimize the dynamics of the solutions."""
        return self.optimize(self.search(time_limit))
