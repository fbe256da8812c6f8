"""`dvc repro` of the datagen stage, made tiny, in a temporary copy of the project, then push and
pull."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from tests.conftest import ROOT


def sh(*args, cwd, env):
    res = subprocess.run(args, cwd=cwd, env=env, capture_output=True, text=True, timeout=600)
    assert res.returncode == 0, f"{args}: {res.stdout}\n{res.stderr}"
    return res.stdout


@pytest.fixture
def project_copy(tmp_path) -> Path:
    dst = tmp_path / "proj"
    dst.mkdir()
    for name in ("datagen", "planner", "conf", "dvc.yaml", ".dvcignore"):
        src = ROOT / name
        if src.is_dir():
            shutil.copytree(src, dst / name, ignore=shutil.ignore_patterns("__pycache__"))
        else:
            shutil.copy(src, dst / name)
    spec = yaml.safe_load((dst / "dvc.yaml").read_text())
    spec["vars"][0].update({"n": 2, "shard_size": 2, "seed": 0, "workers": 1})
    (dst / "dvc.yaml").write_text(yaml.safe_dump(spec, sort_keys=False))
    (dst / "conf" / "datagen" / "default.yaml").write_text(
        (ROOT / "conf" / "datagen" / "default.yaml")
        .read_text()
        .replace("rows_per_unit: 48", "rows_per_unit: 2")
        .replace("max_solves_per_unit: 200", "max_solves_per_unit: 16")
    )
    return dst


def test_dvc_repro_push_pull(project_copy, tmp_path):
    env = {
        **os.environ,
        "DVC_NO_ANALYTICS": "1",
        "OMP_NUM_THREADS": "1",
        "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}",
    }
    dvc = str(Path(sys.executable).parent / "dvc")
    p = project_copy
    sh("git", "init", "-q", cwd=p, env=env)
    sh(dvc, "init", "-q", cwd=p, env=env)
    sh(dvc, "config", "core.analytics", "false", cwd=p, env=env)
    sh(dvc, "remote", "add", "-d", "local", str(tmp_path / "remote"), cwd=p, env=env)
    # datagen_v3 feeds train, which feeds report (those train on real data: not run here)
    md = sh(dvc, "dag", "--md", cwd=p, env=env)
    names = dict(re.findall(r'(node\d+)\["([^"]+)"\]', md))
    edges = {(names[a], names[b]) for a, b in re.findall(r"(node\d+)-->(node\d+)", md)}
    assert {("datagen_v3", "train"), ("train", "report")} <= edges, edges
    out = sh(dvc, "repro", "datagen_v3", cwd=p, env=env)
    assert "datagen_v3" in out
    shard = p / "datasets" / "v3" / "category=0" / "part-00000.parquet"
    assert shard.exists() and (p / "dvc.lock").exists()
    lock = yaml.safe_load((p / "dvc.lock").read_text())
    assert all(f"datasets/v3/category={k}" in str(lock) for k in range(10))
    assert "up to date" in sh(dvc, "status", "datagen_v3", cwd=p, env=env).lower()
    # nothing changed: repro does not rerun the stage
    again = sh(dvc, "repro", "datagen_v3", cwd=p, env=env)
    assert "didn't change, skipping" in again, again
    sh(dvc, "push", "datagen_v3", cwd=p, env=env)
    shutil.rmtree(p / "datasets" / "v3" / "category=0")
    sh(dvc, "pull", "datagen_v3", cwd=p, env=env)
    assert shard.exists()
    # a changed generator parameter makes the stage stale
    cfg = p / "conf" / "datagen" / "default.yaml"
    cfg.write_text(cfg.read_text().replace("targets_per_state: 4", "targets_per_state: 3"))
    assert "datagen_v3" in sh(dvc, "status", "datagen_v3", cwd=p, env=env)
