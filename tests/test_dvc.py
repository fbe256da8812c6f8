"""`dvc repro` of the datagen stages, made tiny, in a temporary copy of the project, then push and
pull; `make data` (datagen/fetch.py) with and without a remote; the stages' deps."""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from datagen.layout import MANIFEST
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
    spec["vars"][0].update(
        {
            "n_v4_first": 2,
            "n_v4_second": 2,
            "n_v4_third": 2,
            "n_v4": 2,
            "shard_size": 2,
            "seed": 0,
            "workers": 1,
        }
    )
    (dst / "dvc.yaml").write_text(yaml.safe_dump(spec, sort_keys=False))
    (dst / "conf" / "datagen" / "v4.yaml").write_text(
        (ROOT / "conf" / "datagen" / "v4.yaml")
        .read_text()
        .replace("rows_per_unit: 48", "rows_per_unit: 2")
        .replace("max_solves_per_unit: 200", "max_solves_per_unit: 16")
    )
    return dst


DVC = str(Path(sys.executable).parent / "dvc")
LABEL_STAGES = ("datagen_v4",)


def dvc_env(project: Path) -> dict:
    return {
        **os.environ,
        "DVC_NO_ANALYTICS": "1",
        "OMP_NUM_THREADS": "1",
        "PYTHONPATH": str(project),
        "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}",
    }


def init_dvc(p: Path, env: dict) -> None:
    sh("git", "init", "-q", cwd=p, env=env)
    sh(DVC, "init", "-q", cwd=p, env=env)
    sh(DVC, "config", "core.analytics", "false", cwd=p, env=env)


#: a real work unit of each kind (a foot move, palms added and broken), then the modules loaded
_LABEL_MODULES = """
import sys
from datagen.unit import UnitTask, run_unit
from datagen.run import generator_config
from tests.conftest import generate_config
for k in (0, 1):
    over = ("datagen.max_solves_per_unit=40", f"category={k}")
    cfg = generator_config(generate_config("/unused", *over))
    assert run_unit(UnitTask(k, 0, 0, cfg)).rows
for name, m in sorted(sys.modules.items()):
    if name.split(".")[0] in ("planner", "datagen") and getattr(m, "__file__", None):
        print(m.__file__)
"""


def covered(path: str, deps: list[str]) -> bool:
    return any(path == d or path.startswith(d.rstrip("/") + "/") for d in deps)


def test_label_stages_depend_on_the_label_code_only():
    """Every module a labelling run imports is a dep of the datagen stage, and the search, the
    oracles, the planner's front end and the docs are not: changing them leaves a dataset
    valid."""
    res = subprocess.run(
        [sys.executable, "-c", _LABEL_MODULES],
        cwd=ROOT,
        env={**os.environ, "PYTHONPATH": str(ROOT)},
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert res.returncode == 0, res.stderr
    used = sorted(str(Path(f).resolve().relative_to(ROOT)) for f in res.stdout.split())
    assert "planner/optimizer/fast.py" in used and "planner/scenes/tilted_random.py" in used
    stages = yaml.safe_load((ROOT / "dvc.yaml").read_text())["stages"]
    for name in LABEL_STAGES:
        deps = stages[name]["deps"]
        assert [f for f in used if not covered(f, deps)] == [], name
        for other in (
            "planner/search/ana_star.py",
            "planner/oracles/learned.py",
            "docs/planner.md",
            "planner/contact_planner.py",
            "planner/viewer.py",
            "datagen/stats.py",
        ):
            assert not covered(other, deps), (name, other)


def test_a_fresh_clone_hashes_the_held_out_rows_as_committed():
    """The writers' lock files are git-ignored, so a clone has none: DVC must leave them out of
    a folder's hash, or a fresh clone reports its committed held-out rows modified (it did,
    326 files recorded against the 325 that git holds)."""
    lock = yaml.safe_load((ROOT / "dvc.lock").read_text())
    out = lock["stages"]["heldout_v4"]["outs"][0]
    assert out["path"] == "datasets/v4-heldout"
    tracked = subprocess.run(
        ["git", "ls-files", "datasets/v4-heldout"], cwd=ROOT, capture_output=True, text=True
    ).stdout.split()
    if not tracked:
        pytest.skip("not a git checkout")
    assert out["nfiles"] == len(tracked)
    names = ["datasets/v4-heldout/.lock", "datasets/v4-heldout/.writer-category=0.lock"]
    res = subprocess.run([DVC, "check-ignore", *names], cwd=ROOT, capture_output=True, text=True)
    assert res.returncode == 0 and res.stdout.split() == names, res.stdout + res.stderr


def test_dvc_repro_push_pull(project_copy, tmp_path):
    env = dvc_env(project_copy)
    dvc = DVC
    p = project_copy
    init_dvc(p, env)
    sh(dvc, "remote", "add", "-d", "local", str(tmp_path / "remote"), cwd=p, env=env)
    # datagen_v4 feeds each architecture's train stage (the zoo) and the held-out rows, which feed
    # the publishing of each and the report (those train on real data: not run here)
    md = sh(dvc, "dag", "--md", cwd=p, env=env)
    names = dict(re.findall(r'(node\d+)\["([^"]+)"\]', md))
    edges = {(names[a], names[b]) for a, b in re.findall(r"(node\d+)-->(node\d+)", md)}
    want = {("datagen_v4", "train@resmlp"), ("train@mlp3x256", "report"), ("heldout_v4", "report")}
    want |= {("heldout_v4", f"train@{a}") for a in ("mlp3x256", "mlp3x192", "resmlp_physics")}
    assert want <= edges, edges
    out = sh(dvc, "repro", "datagen_v4", cwd=p, env=env)
    assert "datagen_v4" in out
    shard = p / "datasets" / "v4" / "category=0" / "part-00000.parquet"
    assert shard.exists() and (p / "dvc.lock").exists()
    lock = yaml.safe_load((p / "dvc.lock").read_text())
    assert all(f"datasets/v4/category={k}" in str(lock) for k in range(10))
    assert "up to date" in sh(dvc, "status", "datagen_v4", cwd=p, env=env).lower()
    # nothing changed: repro does not rerun the stage
    again = sh(dvc, "repro", "datagen_v4", cwd=p, env=env)
    assert "didn't change, skipping" in again, again
    sh(dvc, "push", "datagen_v4", cwd=p, env=env)
    shutil.rmtree(p / "datasets" / "v4" / "category=0")
    sh(dvc, "pull", "datagen_v4", cwd=p, env=env)
    assert shard.exists()
    # a changed generator parameter makes the stage stale
    # the search and the docs are not label code: the stage stays up to date
    (p / "planner" / "search" / "ana_star.py").write_text("# another search\n")
    assert "up to date" in sh(dvc, "status", "datagen_v4", cwd=p, env=env).lower()
    cfg = p / "conf" / "datagen" / "v4.yaml"
    cfg.write_text(cfg.read_text().replace("targets_per_state: 4", "targets_per_state: 3"))
    assert "datagen_v4" in sh(dvc, "status", "datagen_v4", cwd=p, env=env)


def test_make_data_rebuilds_without_a_remote_and_pulls_with_one(project_copy, tmp_path):
    """`make data` (datagen/fetch.py): no remote, one line and a rebuild; a rebuild again gives
    the committed labels; a local remote's pull gives the committed files; a shard that differs
    from the committed manifest fails, named."""
    from datagen.fetch import NO_REMOTE

    p, env = project_copy, dvc_env(project_copy)
    init_dvc(p, env)
    fetch = [sys.executable, "datagen/fetch.py", "--every", "0.2"]

    def make_data(code: int = 0):
        res = subprocess.run(fetch, cwd=p, env=env, capture_output=True, text=True, timeout=600)
        assert res.returncode == code, f"{res.stdout}\n{res.stderr}"
        assert "Traceback" not in res.stdout + res.stderr
        return res

    first = make_data()
    assert first.stdout.splitlines()[0] == NO_REMOTE
    assert "rebuilding: " in first.stdout  # progress lines while dvc repro runs
    v4 = p / "datasets" / "v4"
    assert (v4 / "category=9").is_dir() and (v4 / MANIFEST).exists()
    parts = [v4 / f"category={k}" for k in range(10)]
    for d in parts:
        shutil.rmtree(d)
    again = make_data()  # against the committed manifest, by the labels (solve times differ)
    assert "labels_sha256, rows" in again.stdout.splitlines()[-1]
    sh(DVC, "remote", "add", "-d", "store", str(tmp_path / "remote"), cwd=p, env=env)
    sh(DVC, "push", "datagen_v4", cwd=p, env=env)
    for d in parts:
        shutil.rmtree(d)
    pulled = make_data()
    assert "pulled datagen_v4" in pulled.stdout and "(sha256, rows)" in pulled.stdout
    manifest = json.loads((v4 / MANIFEST).read_text())
    shard = manifest["categories"]["9"]["shards"][0]
    shard["sha256"] = "0" * 64
    (v4 / MANIFEST).write_text(json.dumps(manifest))
    bad = make_data(code=1)
    assert f"BAD {v4}/{shard['file']}" in bad.stderr


def test_a_rebuilds_progress_line_says_how_far_and_how_long():
    from datagen.fetch import progress_line

    line = progress_line(25_000, 100_000, 600.0, 20_000)
    assert line == (
        "rebuilding: 25,000 rows of the committed 100,000 (25%), 10 min, 33.3 rows/s, "
        "about 38 min left at this rate"
    )
    assert progress_line(10, None, 1.0, 0) == "rebuilding: 10 rows, 0 min, 0.0 rows/s"
