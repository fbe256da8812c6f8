"""One work unit of data generation: explore a random scene with the optimizer in the loop.

How states are sampled (paper section VII): a unit builds one ``tilted_random`` scene from its own
seed and runs the planner's expansion from the start stance, every edge evaluated by the
centroidal optimizer. A frontier holds the dynamically feasible states reached so far, each with
the CoM position and velocity the optimizer returned for the transition into it, so the initial
CoM states of the rows are those the planner really meets. Each step picks a frontier state (the
newest, or a random one with probability ``random_expand``), generates every transition of it
with the planner's transition model, and

- solves up to ``targets_per_state`` random, not yet solved candidates of the requested
  category: each solve is a row, and each feasible one adds its child state to the frontier (so
  the walk goes on through target transitions and wastes no solve);
- when the state offers no unsolved target transition, solves one steering transition toward a
  stance that does: adding a palm when the category needs more palms in contact, breaking one
  when it needs fewer, else moving a foot.

No transition is solved twice from the same state, so the rows of a unit are distinct. With
``dedupe`` (on since dataset v2) a unit also never keeps two equal states (same stance, CoM within
1 mm and 1 mm/s: walks that come back to a stance, such as adding and breaking a palm at rest) and
never solves two candidates with equal canonical features: such pairs carry the same label and
only repeat information (in v1, 22 % of category 1's rows had a twin closer than 0.01 standard
deviations).

With ``steer_patience`` (since v2) a unit that has made that many steering solves in a row
without reaching a target transition draws a new scene (next seed of the unit's own sequence) and
walks on from its start: some scenes have walls that one palm cannot reach, and a walk there
wastes its solves. A unit's rows may therefore come from several scenes; each row carries its
``scene_seed``.

With ``walk_before_palms`` N (since v2) a unit of a palm category (1-9) first walks a random
0..N foot steps in each scene before it solves targets or steers toward palms, so that palm
transitions start from moving states, as in the planner: without it the walk adds its palm at
the start, and v1's palm categories start at a median CoM speed of 0.03-0.09 m/s where the
learned planner queries them at 0.3-0.8 m/s (benchmarks/planner_states.py).

Without ``keep_steering`` (v1) steering solves are the only ones not kept as rows; with it they
are rows of their own categories (``UnitResult.side_rows``). ``UnitResult.solves`` counts all
solves so that a run reports the fraction that ended in the dataset.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from planner.robot import FEET
from planner.transitions import FEATURE_DIMS, TransitionModel, encode_batch
from planner.transitions.categories import poses_to_canonical, vectors_to_canonical

#: palms in contact before a transition of each category (Fig. 3)
PALMS_BEFORE = (0, 0, 1, 1, 1, 1, 1, 2, 2, 2)


@dataclass(frozen=True)
class SamplerConfig:
    """Exploration parameters of a work unit (conf/datagen/default.yaml)."""

    rows_per_unit: int = 24
    max_solves_per_unit: int = 120
    targets_per_state: int = 4
    random_expand: float = 0.3
    max_com_speed: float = 1.5
    scene_tries: int = 20
    # added with dataset v2; these defaults reproduce v1 (see LEGACY_DEFAULTS)
    dedupe: bool = False
    steer_patience: int | None = None
    keep_steering: bool = False
    walk_before_palms: int = 0


#: generator keys added after v1 and the values that reproduce the versions bound without them
LEGACY_DEFAULTS = {
    "datagen.dedupe": False,
    "datagen.steer_patience": None,
    "datagen.keep_steering": False,
    "optimizer.lift_wrench": False,
    "optimizer.objective_units": "scaled",
    "datagen.walk_before_palms": 0,
}


@dataclass(frozen=True)
class UnitTask:
    category: int
    seed: int
    unit: int
    config: dict  # the version's bound generator config (plain JSON types)


@dataclass
class UnitResult:
    unit: int
    rows: list[dict]
    solves: int
    solve_s: float
    input_size: int
    feature_names: list[str] = field(default_factory=list)
    scenes: int = 1  # scenes drawn (steer_patience redraws)
    side_rows: dict[int, list[dict]] = field(default_factory=dict)  # keep_steering rows


@dataclass
class _State:
    stance: Any
    com: np.ndarray
    com_vel: np.ndarray
    depth: int = 0  # transitions from the scene's start
    cands: Any = None  # the transition model's candidates, computed on first expansion
    enc: Any = None  # their categories, mirroring and features
    used: set = field(default_factory=set)  # candidate indices already solved from here


_PROCESS_CACHE: dict[str, tuple] = {}


def _robot_and_optimizer(cfg: dict):
    """Per-process robot and optimizer: the NLP is built once per worker, not per unit."""
    from hydra.utils import instantiate

    key = json.dumps([cfg["robot"], cfg["optimizer"]], sort_keys=True)
    if key not in _PROCESS_CACHE:
        robot = instantiate(cfg["robot"])
        _PROCESS_CACHE[key] = (robot, instantiate(cfg["optimizer"], robot=robot))
    return _PROCESS_CACHE[key]


def collect_unit(task: UnitTask) -> UnitResult:
    """Run one unit; deterministic in ``(task.seed, task.category, task.unit)``."""
    from hydra.utils import instantiate

    from datagen.schema import feature_names

    cfg = task.config
    sampler = SamplerConfig(**{k: v for k, v in cfg["datagen"].items() if k != "_target_"})
    rng = np.random.default_rng(np.random.SeedSequence([task.seed, task.category, task.unit]))
    robot, opt = _robot_and_optimizer(cfg)
    k = task.category
    need_palms = PALMS_BEFORE[k]
    # palm categories need walls: redraw (deterministically) scenes with too few of them
    need_walls = max(need_palms, 1 if k in (1, 6) else 0) + (1 if k == 6 else 0)
    model = frontier = None
    scene_seed, scenes, seen_states, seen_x = -1, 0, set(), set()
    walk = 0  # foot steps the current scene walks before steering toward palms
    side: dict[int, list[dict]] = {}
    seen_side: set = set()

    def new_scene():
        nonlocal model, frontier, scene_seed, scenes, walk
        scenes += 1
        for _ in range(sampler.scene_tries):
            scene_seed = int(rng.integers(2**31 - 1))
            env = instantiate(cfg["env"], seed=scene_seed)
            if len(env.walls) >= need_walls:
                break
        model = TransitionModel.from_config(env, robot, cfg["transitions"])
        frontier = [_State(env.start, env.start_com(robot.com_height), np.zeros(3))]
        if sampler.walk_before_palms and k:  # drawn after the scene: v1 draws unchanged
            walk = int(rng.integers(sampler.walk_before_palms + 1))

    def extend(res, child_stance, parent: _State) -> None:
        if not (res.feasible and float(np.linalg.norm(res.com_vel)) <= sampler.max_com_speed):
            return
        child = _State(child_stance, np.asarray(res.com), np.asarray(res.com_vel), parent.depth + 1)
        if sampler.dedupe:
            key = _state_key(child)
            if key in seen_states:
                return
            seen_states.add(key)
        frontier.append(child)

    new_scene()
    rows: list[dict] = []
    solves, solve_s, steering = 0, 0.0, 0
    while len(rows) < sampler.rows_per_unit and solves < sampler.max_solves_per_unit:
        if not frontier or (sampler.steer_patience and steering >= sampler.steer_patience):
            if not sampler.steer_patience:
                break
            new_scene()
            steering = 0
        if rng.uniform() >= sampler.random_expand:
            i = len(frontier) - 1
        else:  # once the walk is done, random expansions do not start it again
            done = [j for j, st in enumerate(frontier) if st.depth >= walk] if walk else []
            i = int(done[rng.integers(len(done))]) if done else int(rng.integers(len(frontier)))
        state = frontier[i]
        if state.cands is None:  # candidates and features once per state
            state.cands = model.candidates(state.stance)
            if len(state.cands):
                state.enc = encode_batch(state.stance, state.cands.moves, state.com, state.com_vel)
        cands = state.cands
        if len(cands) == 0:
            frontier.pop(i)
            continue
        cat_of, mirrored, groups = state.enc
        # palm categories: walk on with foot steps first (transitions of category 0 only)
        walking = state.depth < walk
        if k in groups and not walking:
            idx, X = groups[k]
            fresh = [j for j, c in enumerate(idx) if int(c) not in state.used]
            if sampler.dedupe:  # an equal canonical input was solved already: same label
                for j in fresh:
                    if _x_key(X[j]) in seen_x:
                        state.used.add(int(idx[j]))
                fresh = [j for j in fresh if int(idx[j]) not in state.used]
            if fresh:
                steering = 0
                size = min(sampler.targets_per_state, len(fresh))
                for j in rng.choice(fresh, size=size, replace=False):
                    c = int(idx[j])
                    state.used.add(c)  # no (state, transition) pair is ever solved twice
                    if sampler.dedupe:
                        seen_x.add(_x_key(X[j]))
                    res = opt.solve_transition(
                        state.stance, cands.moves[c], state.com, state.com_vel
                    )
                    solves += 1
                    solve_s += res.solve_time_s
                    rows.append(
                        _row(
                            state,
                            cands.moves[c],
                            bool(mirrored[c]),
                            X[j],
                            res,
                            scene_seed,
                            task.unit,
                        )
                    )
                    extend(res, cands.stances[c], state)
                    if len(rows) >= sampler.rows_per_unit:
                        break
                continue
        # steer toward a stance where the category is available (or, once this state's targets
        # are used up, toward another such stance)
        n_palms = len(state.stance.palms)
        if walking:
            want = []  # walk on first, so palm transitions start from moving states
        elif n_palms < need_palms:
            want = [
                c
                for c, mv in enumerate(cands.moves)
                if mv[0] not in FEET and mv[1] is not None and mv[0] not in state.stance
            ]
        elif n_palms > need_palms:
            want = [c for c, mv in enumerate(cands.moves) if mv[1] is None]
        else:
            want = []
        want = [c for c in want if c not in state.used]
        if not want:  # walk on: other stances may reach the walls, or offer the category
            want = [c for c, mv in enumerate(cands.moves) if mv[0] in FEET and c not in state.used]
        if not want:
            frontier.pop(i)
            continue
        c = int(rng.choice(want))
        state.used.add(c)
        res = opt.solve_transition(state.stance, cands.moves[c], state.com, state.com_vel)
        solves += 1
        steering += 0 if walking else 1
        solve_s += res.solve_time_s
        extend(res, cands.stances[c], state)
        if sampler.keep_steering:
            # a real label of another category (steering never picks an unsolved candidate of
            # this one: those are solved as targets first): keep it as a row there
            j = int(cat_of[c])
            jdx, jX = groups[j]
            x = jX[int(np.flatnonzero(jdx == c)[0])]
            key = (j, _x_key(x))
            if not (sampler.dedupe and key in seen_side):
                seen_side.add(key)
                row = _row(state, cands.moves[c], bool(mirrored[c]), x, res, scene_seed, task.unit)
                side.setdefault(j, []).append(row)
    return UnitResult(
        task.unit, rows, solves, solve_s, FEATURE_DIMS[k], feature_names(k), scenes, side
    )


def _state_key(state: _State) -> tuple:
    """Equal stances (1 mm, 1 mrad) with equal CoM states (1 mm, 1 mm/s) share a key."""
    poses = tuple(
        (c.effector, *np.round(c.pose6() * 1e3).astype(int).tolist()) for c in state.stance.contacts
    )
    com = np.round(np.concatenate([state.com, state.com_vel]) * 1e3).astype(int)
    return poses, tuple(com.tolist())


def _x_key(x: np.ndarray) -> tuple:
    """Canonical features rounded to 1e-3 (1 mm, 1 mrad, 1 mm/s)."""
    return tuple(np.round(np.asarray(x, dtype=float) * 1e3).astype(int).tolist())


def _row(state: _State, move, mirrored: bool, x: np.ndarray, res, scene_seed: int, unit: int):
    origin, yaw = state.stance.feet_mean(), state.stance.feet_yaw()
    feasible = bool(res.feasible)
    if feasible:
        com_c = poses_to_canonical(np.asarray(res.com), np.zeros(3), origin, yaw, mirrored)[0, :3]
        vel_c = vectors_to_canonical(np.asarray(res.com_vel), yaw, mirrored)[0]
    eff, new = move
    return {
        "x": np.asarray(x, dtype=np.float32),
        "feasible": feasible,
        "objective": float(res.objective) if feasible else None,
        "com": com_c if feasible else None,
        "com_vel": vel_c if feasible else None,
        "mirrored": mirrored,
        "stance_effectors": list(state.stance.effectors),
        "stance_world": [c.pose6().tolist() for c in state.stance.contacts],
        "move_effector": eff,
        "new_pose_world": None if new is None else new.pose6().tolist(),
        "com0_world": state.com.tolist(),
        "com_vel0_world": state.com_vel.tolist(),
        "com_world": np.asarray(res.com).tolist() if feasible else None,
        "com_vel_world": np.asarray(res.com_vel).tolist() if feasible else None,
        "scene_seed": scene_seed,
        "unit": unit,
        "status": str(res.status),
        "iterations": int(res.iterations),
        "solve_ms": float(1e3 * res.solve_time_s),
    }
