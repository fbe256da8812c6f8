"""The transitions the learned planner itself asks its oracle about, on held-out scenes.

A scene is the name of an environment config, ``conf/env/<name>.yaml`` (``tilted_random_v4``:
dataset v4's generator, tiles tilted up to the foot's 35 deg limit; ``steep_slope``: the paper's
30 deg slope at friction coefficient 0.5; ``rubble_field``...), built as a plan config builds it
(``env=<name>`` composed, the scene seed set). Scene seeds are held out from the scored models'
data: the data generator draws each scene seed uniformly in [0, 2**31 - 1) from a seed sequence
of (seed, category, unit) (``draw_scene`` in datagen/walk.py), so a small range of seeds from
an offset meets a dataset's scenes only by chance (about n_scenes / 2**31 per seed); the seeds of
the training and validation scenes stored in each scored bundle's split are skipped besides, so
for those models no planner scene is one they were trained or validated on. Scenes without a
seed (``steep_slope``) are fixed; their seed is the planner's (its epsilon-greedy choice).

Labelled queries are saved as an ``.npz`` of plain arrays per category ``k`` (see
:func:`label_queries`); :func:`load_queries` reads them back and checks their fields.
"""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path
from typing import NamedTuple

import numpy as np

from planner.conf import CONF_DIR
from planner.errors import ConfigError, TerrainError, UnknownChoiceError
from planner.oracles.learned import LearnedOracle
from planner.terrain import Environment
from planner.transitions import TransitionModel, encode_batch
from planner.transitions.categories import poses_to_canonical, vectors_to_canonical


class Query(NamedTuple):
    """One transition the oracle evaluated: its category, the state and move (world frame), the
    canonical features ``x`` and mirror flag of :func:`encode_batch`, and where it came from."""

    category: int
    stance: object
    move: object
    com: np.ndarray  # [m]
    com_vel: np.ndarray  # [m/s]
    x: np.ndarray
    mirrored: bool
    scene: str
    seed: int


class RecordingOracle(LearnedOracle):
    """The learned oracle, keeping every batch it evaluates."""

    def __init__(self, bundle, threshold: float | None = None):
        super().__init__(bundle, threshold)
        self.batches = []

    def evaluate(self, batch):
        self.batches.append(batch)
        return super().evaluate(batch)


def env_names() -> list[str]:
    """The scene names: the files of ``conf/env``."""
    return sorted(p.stem for p in (CONF_DIR / "env").glob("*.yaml"))


def env_config(name: str) -> dict:
    """``conf/env/<name>.yaml`` composed (its defaults list merged), interpolations unresolved."""
    from omegaconf import OmegaConf

    from planner.experiments.configs import compose

    if name not in env_names():
        raise UnknownChoiceError("scene (a conf/env config)", name, env_names())
    return OmegaConf.to_container(compose(None, [f"+env={name}"]).env, resolve=False)


def build_env(node: dict, seed: int) -> Environment:
    """The scene of an :func:`env_config` node with scene seed ``seed`` (ignored by a scene
    without one)."""
    from hydra.utils import instantiate
    from omegaconf import OmegaConf

    return instantiate(OmegaConf.create({"seed": int(seed), "env": node}).env)


def scene_mu(env: Environment) -> str:
    """The scene's friction coefficients, as printed: one value, or the range over surfaces."""
    mu = sorted({round(float(s.mu), 4) for s in env.surfaces})
    return f"{mu[0]:g}" if len(mu) == 1 else f"{mu[0]:g}-{mu[-1]:g}"


def trained_scenes(bundles: Iterable) -> set[int]:
    """Scene seeds of the training and validation split stored in any of ``bundles`` (every
    category's ``split``); bundles without a stored split add none."""
    out: set[int] = set()
    for b in bundles:
        for entry in getattr(b, "meta", {}).get("categories", {}).values():
            split = entry.get("split") or {}
            for part in ("train_scenes", "val_scenes"):
                out.update(int(s) for s in split.get(part, ()))
    return out


def held_out_seeds(n: int, offset: int, exclude: set[int]) -> tuple[list[int], list[int]]:
    """(the first ``n`` seeds from ``offset`` not in ``exclude``, the seeds skipped)."""
    seeds, skipped, s = [], [], int(offset)
    while len(seeds) < n:
        (skipped if s in exclude else seeds).append(s)
        s += 1
    return seeds, skipped


def planner_queries(
    bundle, scene: str, seeds: list[int], search_s: float, robot, opt, threshold=None
) -> tuple[list[Query], str, dict[int, str]]:
    """(every transition the learned planner's oracle evaluates, searching ``search_s`` [s] on
    each seed of ``scene``; the scene's friction coefficient; {seed: why} of the seeds whose
    problem the planner refuses, e.g. a start stance that is not statically balanced)."""
    from planner.contact_planner import ContactPlanner, PlannerParams

    node, out, mu, refused = env_config(scene), [], "?", {}
    for seed in seeds:
        env = build_env(node, seed)
        mu = scene_mu(env)
        tm = TransitionModel.from_config(env, robot, "paper60")
        oracle = RecordingOracle(bundle, threshold)
        try:
            planner = ContactPlanner(env, robot, tm, oracle, PlannerParams(), opt, seed=seed)
        except TerrainError as exc:  # no search to record: say so, keep the other seeds
            refused[int(seed)] = str(exc)
            print(f"{scene} (mu {mu}) seed {seed}: not planned: {exc}", flush=True)
            continue
        res = planner.search(search_s)
        print(
            f"{scene} (mu {mu}) seed {seed}: {res.expansions} expansions, {oracle.calls} "
            f"queries, {len(res.solutions)} solutions",
            flush=True,
        )
        for b in oracle.batches:
            out += batch_queries(b, scene, seed)
    return out, mu, refused


def batch_queries(b, scene: str, seed: int) -> list[Query]:
    """The queries of one evaluated batch, each with its category's canonical features."""
    _, mirrored, groups = encode_batch(b.stance, b.moves, b.com, b.com_vel)
    out = []
    for cat, (rows, X) in groups.items():
        for r, x in zip(rows, X, strict=True):
            move, m = b.moves[int(r)], bool(mirrored[r])
            out.append(Query(int(cat), b.stance, move, b.com, b.com_vel, x, m, scene, int(seed)))
    return out


def _label(q: Query, opt) -> tuple[bool, np.ndarray]:
    """(optimizer-feasible, final CoM and velocity in the canonical frame of ``q.x``, NaN where
    infeasible): the label as the data generator writes it (datagen/walk.py)."""
    res = opt.solve_transition(q.stance, q.move, q.com, q.com_vel)
    if not res.feasible:
        return False, np.full(6, np.nan)
    origin, yaw, m = q.stance.feet_mean(), q.stance.feet_yaw(), bool(q.mirrored)
    com_c = poses_to_canonical(np.asarray(res.com), np.zeros(3), origin, yaw, m)
    return True, np.concatenate(
        [com_c[0, :3], vectors_to_canonical(np.asarray(res.com_vel), yaw, m)[0]]
    )


def label_queries(
    queries: list[Query],
    opt,
    per_category: int,
    rng,
    mu: dict[str, str] | None = None,
    scenes: list[str] | None = None,
) -> dict[str, np.ndarray]:
    """Optimizer labels of up to ``per_category`` queries per scene and category.

    Returns arrays: ``scenes`` (scene names: ``scenes``, default those of the queries in order
    of appearance), ``scene_mu`` (their friction
    coefficients, :func:`scene_mu`) and per category ``k``: ``x{k}`` (features),
    ``feasible{k}``, ``com{k}`` and ``com_vel{k}`` (final CoM state [m], [m/s] in the canonical
    frame of ``x``, NaN where infeasible), ``scene{k}`` and ``seed{k}`` (the scene name and seed
    each query came from), ``queries{k}`` (how many the planner asked in all) and
    ``scene_queries{k}`` (how many per scene, aligned with ``scenes``).
    """
    scenes = list(scenes or dict.fromkeys(q.scene for q in queries))
    pools: dict[tuple[int, str], list[Query]] = {}
    for q in queries:
        pools.setdefault((q.category, q.scene), []).append(q)
    out: dict[str, np.ndarray] = {"scenes": np.array(scenes, dtype=str)}
    out["scene_mu"] = np.array([(mu or {}).get(s, "?") for s in scenes], dtype=str)
    for cat in sorted({q.category for q in queries}):
        picked = []
        for s in scenes:
            pool = pools.get((cat, s), [])
            take = rng.choice(len(pool), size=min(per_category, len(pool)), replace=False)
            picked += [pool[int(i)] for i in take]
        labels = [_label(q, opt) for q in picked]
        lab = np.array([v for _, v in labels]).reshape(-1, 6)
        out[f"x{cat}"] = np.array([q.x for q in picked])
        out[f"feasible{cat}"] = np.array([f for f, _ in labels], dtype=bool)
        out.update({f"com{cat}": lab[:, :3], f"com_vel{cat}": lab[:, 3:]})
        out[f"scene{cat}"] = np.array([q.scene for q in picked], dtype=str)
        out[f"seed{cat}"] = np.array([q.seed for q in picked], dtype=int)
        out[f"queries{cat}"] = np.array(sum(len(pools.get((cat, s), [])) for s in scenes))
        out[f"scene_queries{cat}"] = np.array([len(pools.get((cat, s), [])) for s in scenes])
    return out


def categories(labelled: dict[str, np.ndarray]) -> list[int]:
    """The categories of a labelled-query dictionary."""
    return sorted(int(k[1:]) for k in labelled if k.startswith("x") and k[1:].isdigit())


def load_queries(path: str | Path, scenes: list[str]) -> dict[str, np.ndarray]:
    """Labelled queries saved from :func:`label_queries`, checked field by field.

    A file without scene names (no ``scene{k}``) is read as planned on the one scene of
    ``scenes``; with several, which one is unknown and it is an error.
    """
    path = Path(path)
    try:
        with np.load(path, allow_pickle=False) as z:
            out = {k: z[k] for k in z.files}
    except (OSError, ValueError) as exc:
        raise ConfigError(f"{path}: not a labelled-query .npz ({exc})") from exc
    cats = categories(out)
    if not cats:
        raise ConfigError(f"{path}: no field x0, x1, ...: not a labelled-query file")
    for k in cats:
        n = len(out[f"x{k}"])
        for f in ("feasible", "com", "com_vel", "queries"):
            if f"{f}{k}" not in out:
                raise ConfigError(f"{path}: field {f}{k} missing (category {k})")
        if len(out[f"feasible{k}"]) != n:
            raise ConfigError(f"{path}: field feasible{k} has {len(out[f'feasible{k}'])} rows")
        if f"scene{k}" not in out:
            _old_file_scene(out, path, k, scenes)
        elif len(out[f"scene{k}"]) != n:
            raise ConfigError(f"{path}: field scene{k} has {len(out[f'scene{k}'])} rows, x{k} {n}")
    named = np.concatenate([out[f"scene{k}"] for k in cats])
    out.setdefault("scenes", np.array(list(dict.fromkeys(named.tolist())), dtype=str))
    out.setdefault("scene_mu", np.full(len(out["scenes"]), "?"))
    return out


def _old_file_scene(out: dict, path: Path, k: int, scenes: list[str]) -> None:
    """Fill category ``k``'s scene fields of a file without scene names from the one
    ``--scene`` it was planned on."""
    if len(scenes) != 1:
        raise ConfigError(
            f"{path}: field scene{k} missing (saved before queries kept their scene name); "
            f"pass the one scene it was planned on (--scene NAME), not {','.join(scenes)}"
        )
    n = len(out[f"x{k}"])
    out[f"scene{k}"] = np.full(n, scenes[0])
    out[f"scene_queries{k}"] = np.array([int(out[f"queries{k}"])])
    out["scenes"] = np.array(scenes)
