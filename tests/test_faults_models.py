"""Faults on the models side: training killed mid-fit and resumed, bundles that do not match the
planner, NaN queries, pickle payloads refused unexecuted, and no unsafe ``torch.load``."""

from __future__ import annotations

import ast
import json
import pickle
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from planner.bundle import BundleError, QueryError, load_bundle
from planner.oracles.learned import LearnedOracle
from tests.conftest import ROOT, subprocess_env

ZOO = ROOT / "models" / "zoo" / "cdyn-v4-resmlp"
TINY = ROOT / "tests" / "data" / "v4"


@pytest.mark.parametrize("sig", [signal.SIGKILL, signal.SIGTERM], ids=["SIGKILL", "SIGTERM"])
def test_train_killed_mid_fit_resumes_the_same_run(tmp_path, sig):
    """SIGKILL leaves the MLflow run RUNNING, SIGTERM has it marked FAILED: both continue in the
    same run. Started once more, the finished configuration is reported, not trained again
    (after SIGKILL); ``train.retrain=true`` trains it again in a new run (after SIGTERM)."""
    import torch
    from mlflow import MlflowClient

    epochs = 20  # a fit long enough that the kill lands inside it, even on an idle machine
    uri = f"sqlite:///{tmp_path}/mlflow.db"
    cmd = [
        sys.executable,
        str(ROOT / "models" / "train.py"),
        "category=4",
        f"data={TINY}",
        f"max_epochs={epochs}",
        "train.batch_size=32",
        "train.patience=100",
        f"mlflow.tracking_uri={uri}",
        f"mlflow.artifact_root={tmp_path}/mlartifacts",
        f"train.checkpoint_root={tmp_path}/ck",
    ]
    proc = subprocess.Popen(
        cmd, cwd=tmp_path, env=subprocess_env(), stdout=subprocess.PIPE, stderr=subprocess.STDOUT
    )
    deadline = time.monotonic() + 120
    last = None
    while time.monotonic() < deadline and proc.poll() is None:
        found = list((tmp_path / "ck").glob("*/classifier/last.ckpt"))
        if found:
            last = found[0]
            break
        time.sleep(0.05)
    assert last is not None, proc.communicate()[0].decode()[-2000:]
    time.sleep(0.3)  # kill during a later epoch, not right at the first checkpoint
    proc.send_signal(sig)
    out = proc.communicate(timeout=60)[0].decode()
    # SIGTERM: Lightning stops the fit; train.py exits 143 (128 + 15), not 0 (dvc, sweeps)
    assert proc.returncode == (-signal.SIGKILL if sig == signal.SIGKILL else 143), out[-2000:]
    state = json.loads((last.parents[1] / "state.json").read_text())
    done_at_kill = torch.load(last, map_location="cpu", weights_only=True)["epoch"] + 1
    assert "classifier" not in state["done"] and done_at_kill < epochs  # killed mid-fit
    client = MlflowClient(tracking_uri=uri)
    exp_id = client.get_experiment_by_name("dyncontact").experiment_id
    killed = client.get_run(state["run_id"]).info.status
    assert killed == ("RUNNING" if sig == signal.SIGKILL else "FAILED")
    res = subprocess.run(
        cmd, cwd=tmp_path, env=subprocess_env(), capture_output=True, text=True, timeout=240
    )
    assert res.returncode == 0, res.stdout[-3000:] + res.stderr[-3000:]
    assert "resuming the classifier" in res.stdout
    runs = client.search_runs([exp_id])
    assert len(runs) == 1  # the same run, continued
    run = runs[0]
    tags, metrics = run.data.tags, run.data.metrics
    assert run.info.run_id == state["run_id"] and run.info.status == "FINISHED"
    assert tags["resumed"] == "true" and tags["resumed_task"] == "classifier"
    assert tags["resumed_from"] == str(last.resolve())
    resumed_at = int(tags["resumed_epoch"])
    assert 1 <= resumed_at < epochs
    assert metrics["test_classifier_epochs"] == epochs == metrics["test_regressor_epochs"]
    steps = sorted({m.step for m in client.get_metric_history(run.info.run_id, "clf_val_loss")})
    assert len(steps) >= epochs  # every epoch logged into the one run
    assert not (tmp_path / "ck" / last.parts[-3]).exists()  # training ended: folder removed
    again = cmd if sig == signal.SIGKILL else [*cmd, "train.retrain=true"]
    res = subprocess.run(
        again, cwd=tmp_path, env=subprocess_env(), capture_output=True, text=True, timeout=240
    )
    assert res.returncode == 0, res.stdout[-3000:] + res.stderr[-3000:]
    runs = client.search_runs([exp_id], order_by=["attributes.start_time DESC"])
    if sig == signal.SIGKILL:
        assert f"already trained on this build of {TINY} in run {run.info.run_id}" in res.stdout
        assert [r.info.run_id for r in runs] == [run.info.run_id]  # nothing trained again
        assert "test_mae_com_mm" in metrics and f"{metrics['test_mae_com_mm']:.1f} mm" in res.stdout
    else:
        assert len(runs) == 2 and runs[0].info.status == "FINISHED"
        assert runs[0].data.tags["config_key"] == tags["config_key"]
    print(
        f"\ntrain.py killed ({sig.name}) during the classifier's fit after {done_at_kill} of "
        f"{epochs} epochs (MLflow status {killed}); the re-run continued run {run.info.run_id} "
        f"(still one run) from {tags['resumed_from']} at epoch {resumed_at}, finished both "
        f"networks ({epochs} epochs each), tagged resumed=true resumed_epoch={resumed_at}, and "
        "removed its checkpoint folder; "
        + (
            "a third start reported the finished run and trained nothing"
            if sig == signal.SIGKILL
            else "train.retrain=true trained it again in a second run"
        )
    )


def copy_bundle(tmp_path) -> Path:
    dst = tmp_path / "bundle"
    shutil.copytree(ZOO, dst)
    return dst


def edit_meta(folder: Path, edit) -> None:
    meta = json.loads((folder / "bundle.json").read_text())
    edit(meta)
    (folder / "bundle.json").write_text(json.dumps(meta))


def _drop_feature(meta):
    meta["categories"]["3"]["feature_names"] = meta["categories"]["3"]["feature_names"][:-1]


def _rename_feature(meta):
    meta["categories"]["5"]["feature_names"][2] = "left_foot.w"


def _units(meta):
    meta["objective_units"] = "scaled"


def _v3(meta):
    meta["dataset_version"] = "v3"


def _missing(meta):
    del meta["categories"]["7"]


def _input_stats(meta):
    spec = meta["categories"]["2"]["regressor"]["input"]
    spec["mean"], spec["std"] = spec["mean"][:-2], spec["std"][:-2]


def _escape(meta):
    meta["categories"]["1"]["classifier"]["file"] = "../../secret.npz"


@pytest.mark.parametrize(
    ("edit", "message"),
    [
        (_drop_feature, r"category 3: \d+ input features, the planner's category 3 has"),
        (
            _rename_feature,
            r"category 5: feature 2 is 'left_foot.w', the planner's is 'left_foot.z'",
        ),
        (_units, r"objective_units 'scaled'.*the planner's optimizer uses 'si'"),
        (
            _v3,
            r"trained on dataset 'v3', which is retired: the current models are trained on "
            r"dataset v4 \(`python models/zoo.py list` lists them, `model=default` plans",
        ),
        (_missing, r"lacks categories \[7\]; the learned planner needs all of 0..9"),
        (_input_stats, r"category 2 regressor: input size \{'input mean': \d+\}"),
        (_escape, r"file '../../secret.npz' is not a plain file name inside the bundle"),
    ],
    ids=[
        "input-size",
        "feature-name",
        "objective-units",
        "dataset-v3",
        "missing-category",
        "stats",
        "path",
    ],
)
def test_mismatched_bundle_is_refused_before_planning(tmp_path, edit, message):
    folder = copy_bundle(tmp_path)
    edit_meta(folder, edit)
    with pytest.raises(BundleError, match=message) as err:
        LearnedOracle(load_bundle(folder))
    assert str(folder) in str(err.value)
    print(f"\n{edit.__name__.strip('_')}: refused: {err.value}")


def test_nan_inputs_at_query_time_name_the_feature():
    bundle = load_bundle(ZOO)
    from planner.transitions.categories import FEATURE_DIMS, feature_names

    X = np.zeros((4, FEATURE_DIMS[0]))
    X[2, 1] = np.nan
    X[3, -1] = np.inf
    with pytest.raises(QueryError) as err:
        bundle.predict(0, X)
    msg = str(err.value)
    names = feature_names(0)
    assert f"'{names[1]}'" in msg and f"'{names[-1]}'" in msg and "2 of 4 rows" in msg
    print(f"\nNaN/inf query refused: {msg}")


class Payload:
    """Unpickling this creates ``marker``: proof that a loader ran code from the file."""

    def __init__(self, marker: Path):
        self.marker = marker

    def __reduce__(self):
        return (Path.touch, (self.marker,))


@pytest.mark.parametrize("how", ["object-array-in-npz", "pickle-renamed-npz"])
def test_pickle_payload_is_refused_without_running_it(tmp_path, how):
    folder = copy_bundle(tmp_path)
    marker = tmp_path / "payload-ran"
    victim = folder / "cat0_classifier.npz"
    if how == "object-array-in-npz":
        with np.load(victim) as z:
            arrays = {k: z[k] for k in z.files}
        arrays["evil"] = np.array([Payload(marker)], dtype=object)
        np.savez(victim, **arrays)
    else:
        victim.write_bytes(pickle.dumps({"weights": Payload(marker)}))
    with pytest.raises(BundleError) as err:
        load_bundle(folder)
    assert str(victim) in str(err.value) and "pickle" in str(err.value)
    assert not marker.exists()
    # the payload was live: a loader that unpickles runs it
    if how == "pickle-renamed-npz":
        pickle.loads(victim.read_bytes())
    else:
        with np.load(victim, allow_pickle=True) as z:
            z["evil"]
    assert marker.exists()
    print(f"\n{how}: refused, payload not run: {err.value}")


TORCH_LOADERS = {"load", "load_from_checkpoint"}


def unsafe_loads(path: Path) -> list[str]:
    """Calls of torch.load / X.load_from_checkpoint / Trainer.fit(ckpt_path=) in a file that
    lack ``weights_only=True``."""
    tree = ast.parse(path.read_text())
    bad = []
    for node in ast.walk(tree):
        if not isinstance(node, ast.Call) or not isinstance(node.func, ast.Attribute):
            continue
        f = node.func
        torch_load = f.attr == "load" and isinstance(f.value, ast.Name) and f.value.id == "torch"
        lightning = f.attr == "load_from_checkpoint" or (
            f.attr == "fit" and any(k.arg == "ckpt_path" for k in node.keywords)
        )
        if not (torch_load or lightning):
            continue
        safe = any(
            k.arg == "weights_only" and isinstance(k.value, ast.Constant) and k.value.value is True
            for k in node.keywords
        )
        if not safe:
            bad.append(f"{path.relative_to(ROOT)}:{node.lineno} {ast.unparse(node)[:80]}")
    return bad


def test_no_torch_load_without_weights_only():
    files = [
        p
        for folder in ("planner", "models", "datagen", "benchmarks", "tests")
        for p in sorted((ROOT / folder).rglob("*.py"))
    ]
    imports = [  # from torch import load: a bare load() the scan below would not see
        str(p)
        for p in files
        for n in ast.walk(ast.parse(p.read_text()))
        if isinstance(n, ast.ImportFrom)
        and n.module == "torch"
        and any(a.name == "load" for a in n.names)
    ]
    bad = [b for p in files for b in unsafe_loads(p)]
    assert imports == [] and bad == [], bad
    n = sum(len([c for c in ast.walk(ast.parse(p.read_text())) if _is_loader(c)]) for p in files)
    print(
        f"\n{len(files)} files scanned: all {n} torch.load / load_from_checkpoint / "
        "fit(ckpt_path=) calls pass weights_only=True"
    )


def _is_loader(node) -> bool:
    return (
        isinstance(node, ast.Call)
        and isinstance(node.func, ast.Attribute)
        and (
            (
                node.func.attr in TORCH_LOADERS
                and not (node.func.attr == "load" and getattr(node.func.value, "id", "") != "torch")
            )
            or (node.func.attr == "fit" and any(k.arg == "ckpt_path" for k in node.keywords))
        )
    )


def _setup_after(barrier, uri: str, root: str, locked: bool) -> str:
    """One process of the race below: wait for the other, then create the store and experiment."""
    import contextlib

    from models import tracking

    if not locked:
        tracking.store_lock = lambda uri: contextlib.nullcontext()
    barrier.wait()
    return tracking.setup(uri, "race", artifact_root=root)


def test_two_processes_creating_one_sqlite_store_do_not_race(tmp_path):
    """Two sweeps started together on a fresh clone both create ``mlflow.db``: MLflow's
    migrations must run once (they failed with "duplicate column name: step" before the lock)."""
    import multiprocessing as mp

    ctx = mp.get_context("spawn")
    uri = f"sqlite:///{tmp_path / 'mlflow.db'}"
    with ctx.Manager() as manager, ctx.Pool(2) as pool:
        barrier = manager.Barrier(2)
        jobs = [
            pool.apply_async(_setup_after, (barrier, uri, str(tmp_path / "art"), True))
            for _ in range(2)
        ]
        ids = [j.get(timeout=120) for j in jobs]
    assert ids[0] == ids[1]
    import sqlite3

    with sqlite3.connect(tmp_path / "mlflow.db") as db:
        names = [r[0] for r in db.execute("SELECT name FROM experiments")]
    assert names.count("race") == 1, names
    assert (tmp_path / "mlflow.db.lock").exists()
