"""The Python API: README's example as written, scenes of every kind, and the plan the Hydra
command makes, through the same functions."""

from __future__ import annotations

import re
import shutil
import subprocess
import sys

import numpy as np
import pytest
import trimesh
from hydra import compose, initialize_config_dir

from planner import api
from planner.errors import UnknownChoiceError
from planner.plan_file import SCHEMA, read_plan
from planner.robot import Robot
from planner.run import run
from planner.scenes import make_scene
from tests.conftest import CONF, ROOT, subprocess_env
from tests.physics import FLAT, check_plan_physics


def readme_example() -> str:
    """The Python block of README.md's section "Your own terrain"."""
    section = (ROOT / "README.md").read_text().split("## Your own terrain", 1)[1]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


def test_readme_example_runs_as_written(tmp_path):
    code = readme_example()
    assert len(code.strip().splitlines()) <= 10
    (tmp_path / "examples").mkdir()
    shutil.copy(ROOT / "examples" / "terrain.obj", tmp_path / "examples")
    (tmp_path / "example.py").write_text(code)
    res = subprocess.run(
        [sys.executable, "example.py"],
        cwd=tmp_path,
        env=subprocess_env(),
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert res.returncode == 0, res.stderr[-3000:]
    assert res.stdout.startswith("True ")  # a confirmed plan
    data = read_plan(tmp_path / "outputs" / "terrain_plan.json")
    assert data["schema"] == SCHEMA and data["success"] and data["env"] == "terrain"
    assert (tmp_path / "outputs" / "terrain_plan.png").is_file()
    check_plan_physics(data, Robot())  # forces, cones, CoP, footprints, dynamics recomputed
    mesh = trimesh.load(ROOT / "examples" / "terrain.obj")
    points = np.array([c["position"] for c in data["contacts"]])
    assert trimesh.proximity.closest_point(mesh, points)[1].max() < 1e-6  # on the mesh itself


def test_load_scene_takes_names_files_and_meshes(tmp_path):
    a, b = api.load_scene("rubble_field", seed=3), make_scene("rubble_field", seed=3)
    assert [s.to_dict() for s in a.surfaces] == [s.to_dict() for s in b.surfaces]
    step = api.load_scene(str(ROOT / "examples" / "step_up.yaml"))
    assert step.name == "step_up" and len(step.surfaces) == 3
    mesh = api.load_scene(str(ROOT / "examples" / "terrain.obj"), goal=[3.0, 0.5])
    assert mesh.goal.center == (3.0, 0.5) and mesh.source.endswith("terrain.obj")
    tm = trimesh.load(ROOT / "examples" / "terrain.obj")
    same = api.load_scene(tm, limits={"min_area": 0.01})
    assert [s.to_dict() for s in same.surfaces] == [s.to_dict() for s in mesh.surfaces]
    with pytest.raises(UnknownChoiceError, match=r"unknown scene 'rubble'; valid choices: .*mesh"):
        api.load_scene("rubble")
    with pytest.raises(UnknownChoiceError, match="unknown planner 'fast'"):
        api.plan("wide_gap", planner="fast")


def test_api_plan_is_the_plan_of_the_command(tmp_path):
    small = [*FLAT, "planner.max_expansions=25"]
    plan = api.plan("rubble_field", "learned", "default", time_limit=60, seed=2, overrides=small)
    args = ["planner=learned", "model=default", "seed=2", "time_limit=60", "viewer=false"]
    with initialize_config_dir(config_dir=str(CONF), version_base="1.3"):
        cfg = compose("plan", [*small, *args, f"out={tmp_path / 'p.json'}"])
    data = run(cfg)
    assert plan.success and data["success"]
    assert [c["position"] for c in data["contacts"]] == [c.position.tolist() for c in plan.contacts]
    assert plan.to_dict()["contacts"] == read_plan(tmp_path / "p.json")["contacts"]
    assert set(plan.timings) >= {"first_solution_s", "planning_s", "dynamics_s", "setup_s"}
    assert plan.dynamics.feasible and np.isfinite(plan.dynamics.objective)
    saved = read_plan(plan.save(tmp_path / "api.json"))
    assert saved["model"] == "default" and saved["seed"] == 2 and saved["planner"] == "learned"
