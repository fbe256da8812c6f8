"""The Python API, from terrain to plan; ``planner/run.py`` plans through it too.

    from planner import api

    env = api.load_scene("examples/terrain.obj", start=[0, 0, 0], goal=[4.1, 0])
    plan = api.plan(env, planner="learned", model="default", time_limit=5)
    plan.save("outputs/terrain_plan.json")

:func:`load_scene` takes a scene name (``conf/env/``), an environment file, a mesh file or a
``trimesh.Trimesh``; :func:`load_model` resolves a model reference as ``model=`` does;
:func:`plan` composes conf/plan.yaml and returns a :class:`Plan`.
"""

from __future__ import annotations

import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

from planner.conf import CONF_DIR, instantiate
from planner.contact import Contact
from planner.errors import UnknownChoiceError
from planner.plan_file import plan_contacts, plan_to_dict, write_plan
from planner.robot import Robot
from planner.terrain import Environment
from planner.terrain.mesh import export_mesh

ENV_SUFFIXES = (".yaml", ".yml", ".json")
__all__ = ["Plan", "compose", "export_mesh", "load_model", "load_scene", "plan", "plan_config"]


def compose(config: str = "plan", overrides: Sequence[str] = ()):
    """The Hydra config ``conf/<config>.yaml`` with ``overrides`` (``["planner=optimizer"]``)."""
    from hydra import compose as hydra_compose
    from hydra import initialize_config_dir
    from hydra.core.global_hydra import GlobalHydra

    if GlobalHydra.instance().is_initialized():  # inside a Hydra command
        return hydra_compose(config, overrides=list(overrides))
    with initialize_config_dir(str(CONF_DIR), version_base="1.3"):
        return hydra_compose(config, overrides=list(overrides))


def _options(name: str, options: Mapping):
    """conf/env/<name>.yaml (composed in conf/plan.yaml, robot included) updated by ``options``."""
    from omegaconf import OmegaConf

    cfg = compose("plan", [f"env={name}"])
    OmegaConf.set_struct(cfg, False)
    cfg.env = OmegaConf.merge(cfg.env, dict(options))
    return cfg.env


def _scene_names() -> list[str]:
    """The named scenes: conf/env/'s options but ``file``."""
    return sorted(p.stem for p in (CONF_DIR / "env").glob("*.yaml") if p.stem != "file")


def load_scene(scene, **options) -> Environment:
    """An environment from a scene name, an environment file, a mesh file or a mesh.

    Args:
        scene: a name of ``conf/env/`` (``"rubble_field"``), a ``.yaml``/``.json`` environment
            file, a mesh file (any format trimesh reads) or a ``trimesh.Trimesh``; an
            Environment is returned as it is.
        **options: keys of the scene's config (``seed=3``; for meshes ``start=[x, y, yaw]``,
            ``goal=[x, y]``, ``goal_radius``, ``limits={...}``, conf/env/mesh.yaml).

    Raises:
        TerrainError: a bad file or mesh, naming it. UnknownChoiceError: an unknown name.
    """
    if isinstance(scene, Environment):
        return scene
    if not isinstance(scene, (str, Path)):  # a trimesh.Trimesh
        from omegaconf import OmegaConf

        from planner.scenes.mesh import mesh_scene

        cfg = OmegaConf.to_container(_options("mesh", options), resolve=True)
        kw = {k: v for k, v in cfg.items() if k not in ("_target_", "_convert_", "name", "path")}
        return mesh_scene(scene, **kw)
    text = str(scene)
    names = _scene_names()
    if text.endswith(ENV_SUFFIXES):
        return instantiate(_options("file", {"name": text, **options}))
    if text in names and not Path(text).is_file():
        return instantiate(_options(text, options))
    if Path(text).suffix:
        return instantiate(_options("mesh", {"path": text, **options}))
    raise UnknownChoiceError("scene", text, [*names, "<file>.yaml|.json", "<mesh file>"])


def load_model(ref: str | Path = "default", tracking_uri: str | None = None) -> Path:
    """The bundle folder a model reference names (a folder, a registered name or URI, a zoo
    name, ``default``), in the order of :func:`models.resolve.resolve_model`."""
    from models.resolve import resolve_model  # the one place the planner meets the registry

    return resolve_model(str(ref), tracking_uri)


@dataclass
class Plan:
    """A planning run's result.

    Attributes:
        result: the :class:`planner.confirmation.PlanResult` (search and sequences).
        env, robot: the scene and the robot it was planned for.
        planner: the oracle's name (``learned``, ``optimizer``, ``quasi_static``).
        seed: the search seed; model: the model reference (None without one).
        timings: ``first_solution_s``, ``planning_s``, ``dynamics_s``, ``setup_s``,
            ``heuristic_s``, ``oracle_s`` [s].
        dt: the optimizer's knot interval [s].
    """

    result: object
    env: Environment
    robot: Robot
    planner: str
    seed: int
    model: str | None
    timings: dict
    dt: float = 0.2

    @property
    def success(self) -> bool:
        """A contact sequence reached the goal and its dynamics were confirmed feasible."""
        return self.result.success

    @property
    def contacts(self) -> list[Contact]:
        """The plan's contacts: the start stance's, then each move's new contact."""
        return plan_contacts(self.result.path())

    @property
    def dynamics(self):
        """The whole-sequence optimization of the chosen solution (a SequenceResult with
        ``feasible``, ``objective`` and the ``trajectory``), None when none was run."""
        return self.result.sequence

    def to_dict(self) -> dict:
        """The plan file's dictionary (schema ``dyncontact.plan/1``)."""
        return plan_to_dict(
            self.result,
            self.env,
            self.robot,
            planner=self.planner,
            seed=self.seed,
            model=self.model,
            timings=self.timings,
            dt=self.dt,
        )

    def save(self, path: str | Path) -> Path:
        """Write the plan file (strict JSON) to ``path``."""
        return write_plan(self.to_dict(), path)

    def show(self, out_stem: str | Path) -> tuple[Path, Path]:
        """Write the viewer's ``<out_stem>.html`` and ``.png``; returns their paths."""
        from planner.viewer import render_plan

        return render_plan(self.env, self.robot, self.result, out_stem)


def plan_config(cfg, bundle: str | Path | None = None, env: Environment | None = None) -> Plan:
    """Plan with a composed plan config (what ``planner/run.py`` runs).

    Args:
        cfg: conf/plan.yaml composed (env, robot, optimizer, transitions, planner, seed).
        bundle: the learned oracle's bundle folder (:func:`load_model`), else None.
        env: the scene; None: ``cfg.env`` instantiated.
    """
    from planner.contact_planner import ContactPlanner

    t0 = time.perf_counter()
    planner = ContactPlanner.from_config(cfg, bundle, env=env)
    setup_s = time.perf_counter() - t0
    result = planner.plan()
    sols = result.search.solutions
    timings = {
        "first_solution_s": sols[0].found_at_s if sols else None,
        "planning_s": result.search.elapsed_s,
        "dynamics_s": result.dynamics_s,
        "setup_s": setup_s,
        "heuristic_s": planner.heuristic_build_s,
        "oracle_s": planner.oracle.time_s,
    }
    opt = planner.optimizer
    model = cfg.get("model")
    return Plan(
        result,
        planner.env,
        planner.robot,
        str(cfg.planner.name),
        int(cfg.seed),
        None if model is None else str(model),
        timings,
        float(opt.config.dt) if opt is not None else 0.2,
    )


def plan(
    scene,
    planner: str = "learned",
    model: str | Path | None = None,
    time_limit: float = 30.0,
    seed: int = 0,
    overrides: Sequence[str] = (),
) -> Plan:
    """Plan on a scene (anything :func:`load_scene` takes) with a time limit [s].

    Args:
        planner: ``learned`` (needs ``model``), ``optimizer`` or ``quasi_static``.
        model: a model reference (:func:`load_model`) or bundle folder.
        overrides: further Hydra overrides of conf/plan.yaml (``["transitions=large_step"]``).
    """
    from omegaconf import OmegaConf

    kinds = sorted(p.stem for p in (CONF_DIR / "planner").glob("*.yaml") if p.stem != "search")
    if planner not in kinds:
        raise UnknownChoiceError("planner", planner, kinds)
    named = isinstance(scene, str) and scene in _scene_names() and not Path(scene).is_file()
    args = [f"planner={planner}", f"time_limit={time_limit}", f"seed={seed}", *overrides]
    cfg = compose("plan", [*args, f"env={scene}"] if named else args)
    OmegaConf.update(cfg, "model", None if model is None else str(model))
    bundle = None
    if planner == "learned" and model is not None:
        bundle = load_model(model, cfg.mlflow.tracking_uri)
    return plan_config(cfg, bundle, None if named else load_scene(scene))
