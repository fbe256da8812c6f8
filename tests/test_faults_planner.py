"""Planner faults: runs killed while writing plan or viewer files, config errors through
``planner/run.py``, and problems refused before any search (start off its surfaces, a goal no
surface reaches, an unbalanced start)."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml
from hydra import compose, initialize_config_dir

from planner.atomic import atomic_path
from planner.errors import ConfigError, TerrainError, UnknownChoiceError
from planner.plan_file import write_plan
from planner.run import run
from tests.conftest import CONF, ROOT
from tests.problems import flat_env

PNG_HEAD, PNG_TAIL = b"\x89PNG\r\n\x1a\n", b"IEND\xaeB`\x82"


def child_env() -> dict[str, str]:
    env = dict(os.environ, OMP_NUM_THREADS="1", MPLBACKEND="Agg")
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT), env.get("PYTHONPATH", "")]).rstrip(os.pathsep)
    return env


PLAN_WRITER = """
import sys
from planner.plan_file import write_plan
pad = [[float(i), i * 0.5] for i in range(60_000)]
for version in range(1, 10**6):
    write_plan({"schema": "dyncontact.plan/1", "version": version, "pad": pad}, sys.argv[1])
"""

VIEWER_WRITER = """
import sys
from planner.scenes import make_scene
from planner.viewer import render
env = make_scene("rubble_corridor")
while True:
    render(env, sys.argv[1])
"""


def temp_files(folder: Path, name: str) -> set[Path]:
    return set(folder.glob(f".{name}.*.tmp"))


def kill_during_write(code: str, out: str, folder: Path, watch: str, seen: set) -> bool:
    """Start ``code`` writing ``out``; SIGKILL it the moment a new temporary file of ``watch``
    appears (mid-write). Returns whether the kill left that temporary file behind."""
    proc = subprocess.Popen([sys.executable, "-c", code, out], cwd=ROOT, env=child_env())
    try:
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and proc.poll() is None:
            new = temp_files(folder, watch) - seen
            if new:
                proc.send_signal(signal.SIGKILL)
                break
        proc.wait(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == -signal.SIGKILL, "the writer was not killed mid-write"
    left = temp_files(folder, watch) - seen
    seen |= left
    return bool(left)


def test_plan_file_killed_mid_write_is_previous_or_absent(tmp_path):
    out = tmp_path / "plan.json"
    seen: set[Path] = set()
    versions, mid = [], 0
    for _ in range(5):
        before = json.loads(out.read_text())["version"] if out.exists() else None
        mid += kill_during_write(PLAN_WRITER, str(out), tmp_path, "plan.json", seen)
        if out.exists():
            data = json.loads(out.read_text())  # whole, strict JSON
            assert data["schema"] == "dyncontact.plan/1" and len(data["pad"]) == 60_000
            assert before is None or data["version"] >= before
            versions.append(data["version"])
        else:
            assert before is None
            versions.append(None)
    assert mid >= 3
    print(
        f"\nplan writer SIGKILLed 5 times while a temporary file was open ({mid} left it "
        f"behind mid-write): plan.json afterwards held versions {versions} (None: no file "
        "yet), each whole JSON"
    )


def test_viewer_files_killed_mid_write_are_previous_or_absent(tmp_path):
    from planner.scenes import make_scene
    from planner.viewer import render

    stem = tmp_path / "scene"
    seen: set[Path] = set()
    report = [("first run completes", "html, png")]
    render(make_scene("rubble_corridor"), stem)  # the previous files the killed runs replace
    for watch in ("scene.html", "scene.png", "scene.html"):
        kill_during_write(VIEWER_WRITER, str(stem), tmp_path, watch, seen)
        html, png = stem.with_suffix(".html"), stem.with_suffix(".png")
        state = {}
        if html.exists():
            text = html.read_text()
            assert text.lstrip().lower().startswith("<!doctype html>") and text.rstrip().endswith(
                "</html>"
            )
            state["html"] = f"{len(text) // 1024} KiB whole"
        if png.exists():
            data = png.read_bytes()
            assert data.startswith(PNG_HEAD) and data.endswith(PNG_TAIL)
            state["png"] = f"{len(data) // 1024} KiB whole"
        report.append((watch, state or "no files yet"))
    print(f"\nviewer SIGKILLed during each write: {report}")


def test_interrupted_writer_leaves_the_previous_file(tmp_path):
    out = tmp_path / "plan.json"
    write_plan({"version": 1}, out)
    with pytest.raises(TypeError):  # not serialisable: fails inside the writer
        write_plan({"version": 2, "bad": object()}, out)
    with pytest.raises(KeyboardInterrupt), atomic_path(out) as tmp:
        tmp.write_text('{"version": 3, "half')
        raise KeyboardInterrupt
    assert json.loads(out.read_text()) == {"version": 1}
    assert sorted(p.name for p in tmp_path.iterdir()) == ["plan.json"]  # no temporary left
    print("\nwriter interrupted twice (an exception, Ctrl-C): plan.json still version 1, no temp")


def cfg_of(*overrides):
    with initialize_config_dir(config_dir=str(CONF), version_base="1.3"):
        return compose("plan", overrides=list(overrides))


QUICK = ["viewer=false", "+planner.max_expansions=5"]


@pytest.mark.parametrize(
    ("overrides", "error", "message"),
    [
        (
            ["planner=learned", "model=cdyn-nope", "mlflow.tracking_uri=sqlite:///{tmp}/none.db"],
            UnknownChoiceError,
            r"unknown model 'cdyn-nope'; valid choices: .*cdyn-v4-mlp3x256 \(zoo\)",
        ),
        (
            ["env.name=moon_base"],
            UnknownChoiceError,
            r"unknown scene 'moon_base'; valid choices: mesh, rubble_corridor, rubble_field, "
            r"rubble_gaps, steep_slope, stepping_stones, tilted_random, wide_gap",
        ),
        (["env=file", "env.name={tmp}/none.yaml"], TerrainError, r"none\.yaml: cannot read"),
        (
            ["time_limit=0"],
            ConfigError,
            r"planner\.time_limit \(time_limit=\) must be > 0 \[s\], got 0",
        ),
        (["time_limit=-3"], ConfigError, r"planner\.time_limit .* got -3"),
        (
            ["optimizer.solver=snopt"],
            ConfigError,
            r"optimizer\.solver must be 'ipopt' or 'fatrop', got 'snopt'",
        ),
    ],
    ids=["model", "env", "env-file", "time-limit-0", "time-limit-neg", "solver"],
)
def test_config_errors_name_field_and_value(tmp_path, overrides, error, message):
    overrides = [o.format(tmp=tmp_path) for o in overrides]
    with pytest.raises(error, match=message) as err:
        run(cfg_of(*overrides, *QUICK, f"out={tmp_path}/plan.json"))
    assert not (tmp_path / "plan.json").exists()
    print(f"\n{' '.join(overrides)}: {type(err.value).__name__}: {err.value}")


def test_unknown_env_group_and_cli_errors_list_the_choices(tmp_path):
    from hydra.errors import MissingConfigException

    with pytest.raises(MissingConfigException, match=r"(?s)env/moon.*rubble_field.*wide_gap"):
        cfg_of("env=moon")
    res = subprocess.run(
        [sys.executable, "planner/run.py", "optimizer.solver=snopt", f"out={tmp_path}/p.json"],
        cwd=ROOT,
        env=child_env(),
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert res.returncode == 1 and "Traceback" not in res.stderr
    assert "error: optimizer.solver must be 'ipopt' or 'fatrop', got 'snopt'" in res.stderr
    print(f"\nenv=moon: Hydra lists the env choices; CLI: {res.stderr.strip()}")


def _env_file(tmp_path, edit) -> Path:
    d = flat_env(goal_x=0.8).to_dict()
    edit(d)
    path = tmp_path / "scene.yaml"
    path.write_text(yaml.safe_dump(d))
    return path


def _lift_foot(d):
    d["start"][0]["position"][2] += 0.2


def _foot_off_edge(d):
    d["start"][1]["position"][1] += 30.0


def _far_goal(d):
    d["goal"] = {"center": [40.0, 0.0], "radius": 0.3}


def _slippery_slope(d):
    rpy = [0.0, -0.6, 0.0]  # both feet pitched 34 deg on a surface of mu 0.05
    for c in d["start"]:
        c["rpy"] = rpy
        c["mu"] = 0.05


@pytest.mark.parametrize(
    ("edit", "message"),
    [
        (_lift_foot, r"start contact left_foot: position .* is not on surface"),
        (_foot_off_edge, r"start contact right_foot: position .* is not on surface"),
        (_far_goal, r"no ground surface reaches the goal region \(center \[40.0, 0.0\]"),
        (_slippery_slope, r"start stance .* is not statically balanced"),
    ],
    ids=["foot-in-the-air", "foot-off-the-edge", "goal-unreachable", "unbalanced"],
)
def test_bad_problems_are_refused_before_searching(tmp_path, edit, message):
    path = _env_file(tmp_path, edit)
    t0 = time.perf_counter()
    with pytest.raises(TerrainError, match=message) as err:
        run(cfg_of("env=file", f"env.name={path}", *QUICK, f"out={tmp_path}/plan.json"))
    assert str(path) in str(err.value) and not (tmp_path / "plan.json").exists()
    print(f"\n{edit.__name__.strip('_')}: refused in {time.perf_counter() - t0:.2f} s: {err.value}")


def test_the_paper_scenes_pass_the_checks():
    from planner.prechecks import check_problem
    from planner.robot import Robot
    from planner.scenes import make_scene

    for name, kw in [
        ("wide_gap", {}),
        ("steep_slope", {}),
        *[("rubble_field", {"seed": s}) for s in range(5)],
        ("rubble_corridor", {}),
        ("tilted_random", {}),
    ]:
        check_problem(make_scene(name, **kw), Robot())
    assert np.isfinite(Robot().mass)
