"""How a work unit explores: a random scene walked with the optimizer in the loop.

A unit builds one ``tilted_random`` scene from its own seed and runs the planner's expansion from
the start stance, every edge solved by the centroidal optimizer (paper section VII). A frontier
holds the feasible states reached so far, each with the CoM position and velocity the optimizer
returned for the transition into it, so the rows start from the CoM states the planner meets.
Each step picks a frontier state (the newest, or a random one with probability
``random_expand``), generates its transitions with the planner's transition model, and

- solves up to ``targets_per_state`` unsolved candidates of the requested category: each solve
  is a row, and each feasible one adds its child state to the frontier;
- when the state offers no unsolved target, solves one steering transition toward a stance that
  does: adding a palm when the category needs more palms in contact, breaking one when it needs
  fewer, else moving a foot.

No transition is solved twice from one state. What each parameter of :class:`WalkConfig` adds
(dedupe, scene redraws, walks before and with palms, starts in motion, kept steering rows) is
said beside its key in conf/datagen/v4.yaml.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from datagen.faults import UnitFault, checked_solve, transition_of
from datagen.objects import build_scene, robot_and_optimizer
from datagen.rows import feature_key, solve_row, state_key
from planner.conf import yaml_defaults
from planner.robot import FEET, PALMS
from planner.transitions import TransitionModel, encode_batch
from planner.transitions.categories import CATEGORIES


@dataclass(frozen=True)
@yaml_defaults("datagen/v4.yaml")
class WalkConfig:
    """A work unit's exploration parameters; each key, its default and what it does are in
    conf/datagen/v4.yaml."""

    rows_per_unit: int
    max_solves_per_unit: int
    targets_per_state: int
    random_expand: float
    max_com_speed: float  # [m/s]
    scene_tries: int
    dedupe: bool
    steer_patience: int | None
    keep_steering: bool
    walk_before_palms: int
    start_com_speed: tuple[float, float]  # (lo, hi) [m/s]
    walk_with_palms: int
    target_motion: float


@dataclass
class _State:
    stance: Any
    com: np.ndarray
    com_vel: np.ndarray
    depth: int = 0  # transitions from the scene's start
    held: int = -1  # transitions made since the category's palms were reached (-1: not there)
    cands: Any = None  # the transition model's candidates, computed on first expansion
    enc: Any = None  # their categories, mirroring and features
    used: set = field(default_factory=set)  # candidate indices already solved from here


class Walk:
    """One work unit's exploration: the current scene, its frontier and what has been solved.

    The steps draw from one random generator in a fixed order, which is what makes a unit's rows
    a function of ``(seed, category, unit)`` alone.

    Args:
        category: the transition category whose rows the unit collects.
        seed: the version's base seed.
        unit: the work unit's number.
        config: the version's bound generator config (plain JSON types).
    """

    def __init__(self, category: int, seed: int, unit: int, config: dict):
        self.unit = unit
        self.cfg = config
        self.k = category
        self.params = WalkConfig(
            **{k: v for k, v in self.cfg["datagen"].items() if k != "_target_"}
        )
        self.rng = np.random.default_rng(np.random.SeedSequence([seed, category, unit]))
        self.robot, self.opt = robot_and_optimizer(self.cfg)
        self.need_palms = CATEGORIES[self.k].palms_before
        self.need_walls = CATEGORIES[self.k].walls_needed
        self.model: TransitionModel | None = None
        self.frontier: list[_State] = []
        self.scene_seed, self.scenes = -1, 0
        self.walk_steps = 0  # foot steps the current scene walks before steering toward palms
        self.held_steps = 0  # foot steps it then makes with the category's palms held
        moves_palm = CATEGORIES[self.k].moved in PALMS
        self.walks_held = bool(self.params.walk_with_palms and self.need_palms and moves_palm)
        self.seen_states: set = set()
        self.seen_x: set = set()
        self.seen_side: set = set()
        self.rows: list[dict] = []
        self.side: dict[int, list[dict]] = {}
        self.solves, self.solve_s, self.steering = 0, 0.0, 0
        self.faults: list[UnitFault] = []

    def run(self) -> None:
        """Expand frontier states until the unit has its rows or has spent its solves."""
        s = self.params
        self.draw_scene()
        while len(self.rows) < s.rows_per_unit and self.solves < s.max_solves_per_unit:
            if not self.frontier or (s.steer_patience and self.steering >= s.steer_patience):
                if not s.steer_patience:
                    break
                self.draw_scene()
            i = self.pick()
            state = self.expand(i)
            if state is None:
                continue
            walking = state.depth < self.walk_steps or 0 <= state.held < self.held_steps
            if not walking and self.solve_targets(self.in_motion(state)):
                continue
            if not self.steer(state, walking):
                self.frontier.pop(i)

    def draw_scene(self) -> None:
        """A new scene from the unit's seed sequence (redrawn while it has too few walls for the
        category's palms), its start state as the only frontier state."""
        self.scenes += 1
        self.steering = 0
        for _ in range(self.params.scene_tries):
            self.scene_seed = int(self.rng.integers(2**31 - 1))
            env = build_scene(self.cfg["env"], self.scene_seed)
            if len(env.walls) >= self.need_walls:
                break
        self.model = TransitionModel.from_config(env, self.robot, self.cfg["transitions"])
        com = env.start_com(self.robot.com_height)
        self.frontier = [_State(env.start, com, self.start_com_vel())]
        if self.params.walk_before_palms and self.k:
            self.walk_steps = int(self.rng.integers(self.params.walk_before_palms + 1))
        if self.walks_held:
            self.held_steps = int(self.rng.integers(self.params.walk_with_palms + 1))

    def start_com_vel(self) -> np.ndarray:
        """The start state's CoM velocity [m/s], world frame: at rest, drawing nothing, unless
        ``start_com_speed`` asks for motion."""
        lo, hi = (float(v) for v in self.params.start_com_speed)
        if hi <= 0.0:
            return np.zeros(3)
        speed, heading = self.rng.uniform(lo, hi), self.rng.uniform(-np.pi, np.pi)
        return np.array([speed * np.cos(heading), speed * np.sin(heading), 0.0])

    def in_motion(self, state: _State) -> _State:
        """``state``, or with probability ``target_motion`` the same stance and CoM position
        moving at a velocity drawn as the start's; it shares the candidates solved."""
        p = self.params.target_motion
        if p <= 0.0 or self.rng.uniform() >= p:
            return state
        vel = self.start_com_vel()
        enc = encode_batch(state.stance, state.cands.moves, state.com, vel)
        return _State(
            state.stance, state.com, vel, state.depth, state.held, state.cands, enc, state.used
        )

    def pick(self) -> int:
        """Index of the frontier state to expand: the newest, or with probability
        ``random_expand`` a random one (one whose walk is done, once there is one)."""
        if self.rng.uniform() >= self.params.random_expand:
            return len(self.frontier) - 1
        walk = self.walk_steps
        done = [j for j, st in enumerate(self.frontier) if st.depth >= walk] if walk else []
        if done:
            return int(done[self.rng.integers(len(done))])
        return int(self.rng.integers(len(self.frontier)))

    def expand(self, i: int) -> _State | None:
        """Frontier state ``i`` with its candidates and features (computed once per state), or
        None after dropping it when it has no transition."""
        state = self.frontier[i]
        if state.cands is None:
            state.cands = self.model.candidates(state.stance)
            if len(state.cands):
                state.enc = encode_batch(state.stance, state.cands.moves, state.com, state.com_vel)
        if len(state.cands) == 0:
            self.frontier.pop(i)
            return None
        return state

    def solve_targets(self, state: _State) -> bool:
        """Solve up to ``targets_per_state`` unsolved candidates of the category from ``state``
        as rows; False when it has none."""
        _, mirrored, groups = state.enc
        if self.k not in groups:
            return False
        idx, X = groups[self.k]
        fresh = [j for j, c in enumerate(idx) if int(c) not in state.used]
        if self.params.dedupe:  # an equal canonical input was solved already: same label
            for j in fresh:
                if feature_key(X[j]) in self.seen_x:
                    state.used.add(int(idx[j]))
            fresh = [j for j in fresh if int(idx[j]) not in state.used]
        if not fresh:
            return False
        self.steering = 0
        size = min(self.params.targets_per_state, len(fresh))
        for j in self.rng.choice(fresh, size=size, replace=False):
            c = int(idx[j])
            if self.params.dedupe:
                self.seen_x.add(feature_key(X[j]))
            res = self.solve(state, c)
            if res is not None:
                self.rows.append(self.row(state, c, bool(mirrored[c]), X[j], res))
            if len(self.rows) >= self.params.rows_per_unit:
                break
        return True

    def steer(self, state: _State, walking: bool) -> bool:
        """Solve one transition toward a stance where the category is available (a palm added
        or broken as it needs, else a foot step); False when ``state`` has none left."""
        cands = state.cands
        n_palms = len(state.stance.palms)
        if walking or n_palms == self.need_palms:  # walking: foot steps, so palms start in motion
            want = []
        elif n_palms < self.need_palms:
            want = [
                c
                for c, mv in enumerate(cands.moves)
                if mv[0] not in FEET and mv[1] is not None and mv[0] not in state.stance
            ]
        else:
            want = [c for c, mv in enumerate(cands.moves) if mv[1] is None]
        want = [c for c in want if c not in state.used]
        if not want:  # walk on: other stances may reach the walls, or offer the category
            want = [c for c, mv in enumerate(cands.moves) if mv[0] in FEET and c not in state.used]
        if not want:
            return False
        c = int(self.rng.choice(want))
        res = self.solve(state, c)
        self.steering += 0 if walking else 1
        if self.params.keep_steering and res is not None:
            self.keep_side_row(state, c, res)
        return True

    def solve(self, state: _State, c: int):
        """Solve candidate ``c`` of ``state`` (never again from this state) and add the child
        state to the frontier when it is feasible, slow enough and (with dedupe) new; None after
        recording a solve fault (datagen.faults), which is no label."""
        state.used.add(c)
        cands = state.cands
        args = (state.stance, cands.moves[c], state.com, state.com_vel)
        res, fault = checked_solve(self.opt, *args)
        self.solves += 1
        self.solve_s += res.solve_time_s
        if fault is not None:
            where = transition_of(*args, self.scene_seed)
            self.faults.append(UnitFault(self.unit, "solve", fault, where))
            return None
        if not (res.feasible and float(np.linalg.norm(res.com_vel)) <= self.params.max_com_speed):
            return res
        stance = cands.stances[c]
        held = (
            -1 if len(stance.palms) != self.need_palms else state.held + 1 if state.held >= 0 else 0
        )
        child = _State(stance, np.asarray(res.com), np.asarray(res.com_vel), state.depth + 1, held)
        if self.params.dedupe:
            key = state_key(child.stance, child.com, child.com_vel)
            if key in self.seen_states:
                return res
            self.seen_states.add(key)
        self.frontier.append(child)
        return res

    def keep_side_row(self, state: _State, c: int, res) -> None:
        """A steering solve is a real label of another category (steering never picks an
        unsolved candidate of this one: those are solved as targets first): keep it there."""
        cat_of, mirrored, groups = state.enc
        j = int(cat_of[c])
        jdx, jX = groups[j]
        x = jX[int(np.flatnonzero(jdx == c)[0])]
        key = (j, feature_key(x))
        if self.params.dedupe and key in self.seen_side:
            return
        self.seen_side.add(key)
        self.side.setdefault(j, []).append(self.row(state, c, bool(mirrored[c]), x, res))

    def row(self, state: _State, c: int, mirrored: bool, x: np.ndarray, res) -> dict:
        """The shard row of the solve of candidate ``c`` of ``state``."""
        move, unit = state.cands.moves[c], self.unit
        args = (state.stance, state.com, state.com_vel, move, mirrored, x, res)
        return solve_row(*args, scene_seed=self.scene_seed, unit=unit)
