"""Models: numpy export parity, data handling, Lightning training against a real MLflow store,
registry round trip, the model resolver's registry step and the Fig. 9 report."""

from __future__ import annotations

import dataclasses
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch
from hydra import compose, initialize_config_dir

from models.data import (
    TransitionDataModule,
    duplicate_wrapped_angles,
    load_category,
    split_by_scene,
)
from models.metrics import (
    ThresholdRule,
    classifier_metrics,
    finite_or_none,
    regressor_metrics,
    roc_auc,
    row_abs_error,
)
from models.module import MODULE_KEYS
from models.nets import MLPSpec, export_ops
from planner.conf import defaults
from planner.errors import ConfigError, DyncontactError
from planner.forced import physics_spec
from planner.network import Network, encode_inputs
from planner.transitions.categories import CATEGORIES
from tests.conftest import CONF, ROOT
from tests.problems import write_bundle_json
from tests.thresholds import check_threshold

ARCHS = sorted(p.stem for p in (CONF / "arch").glob("*.yaml"))
#: TransitionNet's arguments as conf/train/default.yaml sets them
MODULE_ARGS = {k: v for k, v in defaults("train/default.yaml").items() if k in MODULE_KEYS}


@pytest.fixture(scope="session")
def tiny_data():
    """Real rows of the current dataset format: whole scenes, about 300 rows in each of the
    categories 0, 2, 3 and 4 (tests/data/v4)."""
    return ROOT / "tests" / "data" / "v4"


def mlflow_cfg(tmp_path, name, *overrides):
    with initialize_config_dir(config_dir=str(CONF), version_base="1.3"):
        return compose(
            name,
            overrides=[f"mlflow.tracking_uri=sqlite:///{tmp_path}/mlflow.db", *overrides]
            + ([f"mlflow.artifact_root={tmp_path}/mlartifacts"] if name != "report" else [])
            + ([f"train.checkpoint_root={tmp_path}/checkpoints"] if name == "train" else []),
        )


@pytest.mark.parametrize("arch", ARCHS)
def test_numpy_forward_matches_torch(arch):
    import yaml

    spec_d = yaml.safe_load((CONF / "arch" / f"{arch}.yaml").read_text())
    spec_d.pop("_target_")
    spec = MLPSpec(**spec_d)
    torch.manual_seed(0)
    rng = np.random.default_rng(0)
    x = rng.normal(size=(64, 30))
    angle_idx = [3, 4, 5, 9, 10, 11]
    inp = {"encoding": spec.encoding, "angle_idx": angle_idx}
    if spec.physics:  # category 2's features: 30 values, its held and final stances
        cat = CATEGORIES[2]
        inp["physics"] = physics_spec(cat.feature_names(), cat.held, cat.final)
    enc = encode_inputs(x, inp)
    plain = encode_inputs(x, {k: v for k, v in inp.items() if k != "physics"})
    assert enc.shape[1] == plain.shape[1] + 6 * spec.physics
    inp["mean"], inp["std"] = enc.mean(0).tolist(), enc.std(0).tolist()
    for kind, n_out in (("classifier", 1), ("regressor", 7)):
        net = spec.build(enc.shape[1], n_out).eval()
        ops, arrays = export_ops(net)
        out = {"offset": [0.0] * 7, "scale": [1.0] * 7}
        np_net = Network(kind, {"input": inp, "layers": ops, "output": out}, arrays)
        with torch.no_grad():
            ref = net(
                torch.as_tensor((enc - inp["mean"]) / np.asarray(inp["std"]), dtype=torch.float32)
            ).numpy()
        got = np_net.forward(x)
        assert np.max(np.abs(got - ref)) < 1e-5
        if kind == "regressor":
            assert np.all(np_net(x)[:, 0] >= 0.0)  # ReLU on the objective


def test_dropout_trains_but_exports_as_identity():
    spec = MLPSpec(name="mlp2x32", hidden=[32, 32], dropout=0.5)
    net = spec.build(6, 7)
    assert sum(isinstance(m, torch.nn.Dropout) for m in net) == 2
    x = torch.randn(16, 6)
    net.train()
    assert not torch.allclose(net(x), net(x))  # active while training
    net.eval()
    ops, arrays = export_ops(net)
    assert [o["op"] for o in ops] == ["linear", "relu", "linear", "relu", "linear"]
    w = {k: torch.as_tensor(v) for k, v in arrays.items()}
    h = torch.relu(x @ w["0.w"].T + w["0.b"])
    h = torch.relu(h @ w["3.w"].T + w["3.b"])
    with torch.no_grad():
        assert torch.allclose(h @ w["6.w"].T + w["6.b"], net(x), atol=1e-6)
    with pytest.raises(ValueError, match="plain MLPs"):
        MLPSpec(name="res", hidden=[32], residual=True, blocks=1, dropout=0.1)


def test_angle_duplication():
    x = np.array([[0.0, 3.1, 0.2], [0.0, -3.0, 0.2], [0.0, 0.1, 0.2]])
    extra, src = duplicate_wrapped_angles(x, np.array([1]), margin=0.35)
    assert sorted(src.tolist()) == [0, 1]
    assert np.allclose(np.sort(extra[:, 1]), np.sort([3.1 - 2 * np.pi, -3.0 + 2 * np.pi]))
    np.testing.assert_array_equal(encode_inputs(x, {"encoding": "raw", "angle_idx": [1]}), x)


def test_metrics_against_hand_computed_values():
    y = np.array([1, 1, 0, 0, 1], dtype=bool)
    p = np.array([0.9, 0.4, 0.2, 0.6, 0.8])
    m = classifier_metrics(y, p)
    assert m["accuracy"] == pytest.approx(3 / 5)
    assert m["precision"] == pytest.approx(2 / 3) and m["recall"] == pytest.approx(2 / 3)
    assert m["brier"] == pytest.approx(np.mean((p - y) ** 2))
    assert roc_auc(y, p) == pytest.approx(5 / 6)  # 5 of 6 positive-negative pairs ordered


def test_row_errors_and_mae_by_hand():
    """Per row the mean absolute error over axes [mm]; the Fig. 9 MAE is their mean."""
    y = np.array([[0.0, 0.0, 0.0], [1.0, 2.0, 3.0]])  # [m]
    pred = y + np.array([[0.001, -0.002, 0.003], [0.0, 0.0, -0.012]])
    assert row_abs_error(y, pred) == pytest.approx([2.0, 4.0])  # (1+2+3)/3, 12/3 [mm]
    cols = np.column_stack([np.ones(2), y, 2 * y])  # objective, CoM [m], velocity [m/s]
    m = regressor_metrics(cols, np.column_stack([np.ones(2), pred, 2 * pred]))
    assert m["mae_com_mm"] == pytest.approx(3.0) and m["mae_com_vel_mm_s"] == pytest.approx(6.0)
    assert m["mae_objective"] == 0.0


def test_finite_or_none_keeps_what_json_can_store():
    assert [finite_or_none(v) for v in (float("nan"), float("inf"), None)] == [None] * 3
    assert finite_or_none(0.25) == 0.25 and type(finite_or_none(np.int64(3))) is np.int64


def test_scene_bootstrap_resamples_scenes_not_rows():
    from models.bootstrap import scene_bootstrap

    rng = np.random.default_rng(0)
    scenes = np.repeat(np.arange(40), 25)
    assert scene_bootstrap(np.full(1000, 3.0), scenes) == (3.0, 3.0)  # no spread, no interval
    # every row of a scene shares its error: the rows are 25 copies of 40 samples, so the
    # interval is that of 40 scene means (a row bootstrap would be 5x too narrow)
    per_scene = rng.exponential(10.0, size=40)
    lo, hi = scene_bootstrap(per_scene[scenes], scenes, n_boot=4000)
    assert lo < per_scene.mean() < hi
    se = per_scene.std(ddof=1) / np.sqrt(40)
    assert (hi - lo) == pytest.approx(2 * 1.645 * se, rel=0.2)
    assert scene_bootstrap(per_scene[scenes], scenes, seed=1) != (lo, hi)  # resampled, seeded
    assert scene_bootstrap(per_scene[scenes], scenes) == scene_bootstrap(per_scene[scenes], scenes)
    with pytest.raises(ValueError, match="differ in shape"):
        scene_bootstrap(np.zeros(3), np.zeros(4))


def test_scene_draws_pick_every_scene_count_seeded_and_chunk_free():
    """The one scene multinomial (models.bootstrap.scene_draws) behind both bootstraps."""
    from models.bootstrap import scene_draws, scene_weights

    d = np.concatenate(list(scene_draws(7, draws=600, seed=3, chunk=250)))
    assert d.shape == (600, 7) and (d.sum(axis=1) == 7).all()  # each draw picks 7 scenes
    assert (d == np.concatenate(list(scene_draws(7, 600, seed=3, chunk=600)))).all()
    assert not (d == np.concatenate(list(scene_draws(7, 600, seed=4)))).all()
    scenes = np.array([5, 5, 9, 2, 9, 9])  # row weights are their scene's count in the draw
    (w,) = scene_weights(scenes, draws=50, seed=3, chunk=50)
    (c,) = scene_draws(3, draws=50, seed=3, chunk=50)
    assert (w == c[:, [1, 1, 2, 0, 2, 2]]).all()


def test_first_scenes_keeps_whole_scenes_in_shard_order():
    from models.data import first_scenes

    scene = np.array([5, 5, 3, 3, 3, 9, 9, 1])
    assert first_scenes(scene, 5).tolist() == [0, 1, 2, 3, 4]  # scenes 5 and 3: exactly 5 rows
    assert first_scenes(scene, 4).tolist() == [0, 1]  # scene 3 would cross 4 rows
    assert first_scenes(scene, 1).tolist() == [0, 1]  # the first scene is always whole
    assert first_scenes(scene, 100).tolist() == list(range(8))
    with pytest.raises(DyncontactError, match=r"train\.max_rows: must be positive, got 0"):
        first_scenes(scene, 0)


def test_a_retired_dataset_format_is_refused(tiny_data, tmp_path):
    import pyarrow.parquet as pq

    shard = tiny_data / "category=0" / "part-00000.parquet"
    table = pq.read_table(shard)
    meta = {k.decode(): v.decode() for k, v in table.schema.metadata.items()}
    config = json.loads(meta["dyncontact.generator_config"])
    del config["optimizer"]["objective_units"]  # what v1 and v2 record
    meta["dyncontact.generator_config"] = json.dumps(config)
    meta["dyncontact.version"] = "v1"
    (tmp_path / "category=0").mkdir()
    old = tmp_path / "category=0" / "part-00000.parquet"
    pq.write_table(table.replace_schema_metadata(meta), old)
    with pytest.raises(DyncontactError, match=r"part-00000.parquet: dataset 'v1' .*make data"):
        load_category(tmp_path, 0)


def test_scene_split_and_datamodule(tiny_data):
    data = load_category(tiny_data, 0)
    assert data.x.shape[1] == 24 and len(data.feature_names) == 24
    assert data.version == "v4"
    tr, va, te = split_by_scene(data.scene, (0.7, 0.15, 0.15), seed=0)
    s = [set(data.scene[i]) for i in (tr, va, te)]
    assert not (s[0] & s[1]) and not (s[0] & s[2]) and not (s[1] & s[2])
    assert len(tr) + len(va) + len(te) == len(data.x)
    dm = TransitionDataModule(data, (tr, va, te), "regressor", "raw", 0.35, 64)
    xb, yb = next(iter(dm.train_dataloader()))
    assert xb.shape[1] == 24 and yb.shape[1] == 7
    assert np.all(data.feasible[dm.rows(2)])  # the regressor sees feasible rows only
    assert dm.output_spec["offset"][0] == 0.0  # objective scaled, not centred
    # batches fetched whole are the row-by-row fetch's, in the same order
    loader = dm.train_dataloader()
    rowwise = torch.utils.data.DataLoader(
        torch.utils.data.TensorDataset(*loader.dataset.tensors),
        batch_size=64,
        shuffle=True,
        generator=torch.Generator().manual_seed(0),
    )
    pairs = list(zip(loader, rowwise, strict=True))
    assert len(pairs) > 1
    assert all(torch.equal(a, b) for p, q in pairs for a, b in zip(p, q, strict=True))


def train_and_register(tmp_path, tiny_data) -> dict[int, str]:
    """Train categories 0 and 4 for 2 epochs; register them as cdyn-test. Returns the runs."""
    from models.fit import train_category
    from models.register import register

    runs = {}
    for k in (0, 4):
        cfg = mlflow_cfg(
            tmp_path,
            "train",
            f"category={k}",
            f"data={tiny_data}",
            "max_epochs=2",
            "train.batch_size=64",
        )
        runs[k] = train_category(cfg)["run_id"]
    res = register(mlflow_cfg(tmp_path, "register", "name=cdyn-test", f"data={tiny_data}"))
    assert str(res["version"]) == "1" and set(res["runs"]) == {0, 4}
    return runs


def test_train_register_resolve_report(tiny_data, tmp_path, monkeypatch):
    import mlflow
    from mlflow import MlflowClient

    from models.comparison import paired_difference
    from models.report import report
    from models.resolve import resolve_model
    from models.scores import evaluate
    from models.tracking import register_bundle
    from planner.bundle import load_bundle
    from planner.errors import UnknownChoiceError

    monkeypatch.setenv("DYNCONTACT_CACHE", str(tmp_path / "cache"))
    runs = train_and_register(tmp_path, tiny_data)
    uri = f"sqlite:///{tmp_path}/mlflow.db"
    client = MlflowClient(tracking_uri=uri)
    run = client.get_run(runs[0])
    assert run.data.tags["model"] == "mlp3x256" and run.data.tags["dataset_version"] == "v4"
    assert run.data.params["arch.hidden"] == "[256, 256, 256]"
    for m in ("test_accuracy", "test_brier", "test_mae_com_mm", "test_mae_com_vel_mm_s"):
        assert m in run.data.metrics
    hist = client.get_metric_history(runs[0], "clf_train_loss")
    assert len(hist) == 2  # one value per epoch
    files = {f.path for f in client.list_artifacts(runs[0])}
    assert {
        "bundle_part",
        "checkpoints",
        "config.yaml",
        "confusion_matrix.png",
        "objective_pred_vs_actual.png",
    } <= files
    mv = client.get_model_version_by_alias("cdyn-test", "champion")
    assert str(mv.version) == "1" and "mean_test_accuracy" in mv.tags
    # the resolver's registry step: every spelling of the version, one local copy in the cache
    paths = {
        ref: resolve_model(ref, uri)
        for ref in ("cdyn-test", "models:/cdyn-test@champion", "models:/cdyn-test/1")
    }
    assert len(set(paths.values())) == 1
    assert paths["cdyn-test"].is_relative_to(tmp_path / "cache" / "registry")
    bundle = load_bundle(paths["cdyn-test"])
    assert bundle.categories == (0, 4) and bundle.meta["objective_units"] == "si"
    # the build trained on, recorded per category and once for the bundle (models/provenance.py)
    from models.provenance import data_provenance

    build = bundle.meta["dataset_build"]
    assert build["manifest_sha256"] == data_provenance(tiny_data, 0)["manifest_sha256"]
    assert build["unrecorded"] == [] and build["manifest_sha256"] is not None
    for k in (0, 4):
        assert bundle.meta["categories"][str(k)]["build"] == data_provenance(tiny_data, k)
    assert run.data.tags["data.manifest_sha256"] == build["manifest_sha256"]
    # a registered name comes before the zoo's entry of that name
    register_bundle(paths["cdyn-test"], "cdyn-v4-resmlp", tracking_uri=uri)
    assert load_bundle(resolve_model("cdyn-v4-resmlp", uri)).categories == (0, 4)
    with pytest.raises(UnknownChoiceError) as err:
        resolve_model("cdyn-nope", uri)
    assert "cdyn-test (registered in" in str(err.value) and "cdyn-v4-resmlp (zoo)" in str(err.value)
    data = load_category(tiny_data, 4)
    p, obj, com, vel = bundle.predict(4, data.x[:5])
    assert vel.shape == (5, 3)
    assert p.shape == (5,) and com.shape == (5, 3) and np.all((p >= 0) & (p <= 1))
    assert np.all(obj >= 0)
    check_export_matches_checkpoints(bundle, runs[4], data, tmp_path)
    mlflow.set_tracking_uri(uri)
    out = report(
        # at training's threshold, 0.5 (the bundle's are chosen on validation scenes later)
        mlflow_cfg(
            tmp_path,
            "report",
            "model=cdyn-test",
            f"data={tiny_data}",
            f"out={tmp_path}/f9",
            "fixed_threshold=0.5",
        )
    )
    assert (tmp_path / "f9.md").exists() and (tmp_path / "f9.csv").exists()
    assert [r["category"] for r in out["rows"]] == [0, 4]
    assert "(90.3%)" in out["text"]  # the paper's value beside ours
    for r in out["rows"]:  # the report recomputes what training logged on the same test scenes
        logged = client.get_run(runs[r["category"]]).data.metrics
        assert r["accuracy"] == pytest.approx(logged["test_accuracy"], abs=1e-9)
        assert r["mae_com_mm"] == pytest.approx(logged["test_mae_com_mm"], rel=1e-6)
        assert r["mae_com_vel_mm_s"] == pytest.approx(logged["test_mae_com_vel_mm_s"], rel=1e-6)
        for q in ("mae_com_mm", "mae_com_vel_mm_s"):  # the scene-bootstrap interval brackets it
            assert r[q + "_lo"] - 1e-9 <= r[q] <= r[q + "_hi"] + 1e-9  # (summation order)
        assert r["_errors"]["vel"].mean() == pytest.approx(r["mae_com_vel_mm_s"], rel=1e-9)
    with open(tmp_path / "f9.csv") as f:
        header = f.readline().strip().split(",")
    assert header[-5:] == [
        "test_scenes",
        "mae_com_mm_lo",
        "mae_com_mm_hi",
        "mae_com_vel_mm_s_lo",
        "mae_com_vel_mm_s_hi",
    ]
    with pytest.raises(UnknownChoiceError, match="valid choices: all, test, unseen, val"):
        report(mlflow_cfg(tmp_path, "report", "model=cdyn-test", f"data={tiny_data}", "split=tset"))
    # split=val scores the early-stopping scenes: as many rows as they hold, none of test's
    for r in evaluate(bundle, tiny_data, "val"):
        sp = bundle.meta["categories"][str(r["category"])]["split"]
        scene = load_category(tiny_data, r["category"]).scene
        assert r["test_rows"] == np.isin(scene, sp["val_scenes"]).sum() > 0
        assert r["test_scenes"] == len(sp["val_scenes"])
        assert not set(sp["val_scenes"]) & set(sp["test_scenes"])
    # a model against itself: the paired difference and its interval are exactly zero
    for q in ("vel", "com"):
        assert paired_difference(out["rows"][0], out["rows"][0], q) == (0.0, 0.0, 0.0)
    check_thresholds(bundle, tiny_data)
    # compare: the user's comma spelling and Hydra's list name the same models
    from models.report import compare_as_list, model_refs

    argv = compare_as_list(["models/report.py", "compare=cdyn-test,models:/cdyn-test/1"])
    assert argv[1] == "compare=[cdyn-test,models:/cdyn-test/1]"
    cmp = mlflow_cfg(tmp_path, "report", argv[1], f"data={tiny_data}", f"out={tmp_path}/c")
    assert model_refs(cmp) == ["cdyn-test", "models:/cdyn-test/1"]
    text = report(cmp)["text"]
    assert "Paired differences: model minus cdyn-test" in text
    paired = text.split("Paired differences")[1].splitlines()
    diff_row = next(ln for ln in paired if ln.startswith("| 0 | models:/cdyn-test/1 |"))
    assert "+0.0 (+0.0 to +0.0)" in diff_row  # itself: zero, interval zero
    check_one_build_per_bundle(tmp_path, tiny_data, runs, client)


def check_one_build_per_bundle(tmp_path, tiny_data, runs, client) -> None:
    """A category retrained on a grown build of the same dataset cannot be bundled with one
    trained on the old build: registration refuses, names both builds' categories, and
    registers nothing."""
    import json
    import shutil

    from models.fit import train_category
    from models.provenance import MixedBuildsError
    from models.register import register

    grown = tmp_path / "grown" / "v4"
    shutil.copytree(tiny_data, grown)
    manifest = json.loads((grown / "_manifest.json").read_text())
    manifest["rows"] += 1  # another build: the same rows suffice to train on
    (grown / "_manifest.json").write_text(json.dumps(manifest))
    overrides = ("category=0", f"data={grown}", "max_epochs=1", "train.batch_size=64")
    new0 = train_category(mlflow_cfg(tmp_path, "train", *overrides))["run_id"]
    before = len(client.search_model_versions("name='cdyn-test'"))
    cfg = mlflow_cfg(tmp_path, "register", "name=cdyn-test", f"data={tiny_data}")
    cfg.runs = {0: new0, 4: runs[4]}
    with pytest.raises(MixedBuildsError, match=r"different builds .*categories 0: .*categories 4:"):
        register(cfg)
    assert len(client.search_model_versions("name='cdyn-test'")) == before


def check_thresholds(bundle, data_dir) -> None:
    """Registration chose each category's threshold on its validation scenes by the rule of
    conf/threshold/default.yaml: recomputed here by brute force."""
    rule = ThresholdRule()
    for k in bundle.categories:
        th = bundle.meta["categories"][str(k)]["threshold"]
        assert th["split"] == "val" and th["rule"] == dataclasses.asdict(rule)
        data = load_category(data_dir, k)
        val = np.isin(data.scene, bundle.meta["categories"][str(k)]["split"]["val_scenes"])
        assert bundle.threshold(k) == th["value"]
        check_threshold(th, data.feasible[val], bundle.predict(k, data.x[val])[0], rule)


def check_export_matches_checkpoints(bundle, run_id: str, data, tmp_path) -> None:
    """The exported bundle reproduces the trained torch networks (checkpoints from MLflow), and
    far outside the training inputs the objective stays within the largest one trained on."""
    import mlflow

    from models.module import TransitionNet

    ck = Path(
        mlflow.artifacts.download_artifacts(
            run_id=run_id, artifact_path="checkpoints", dst_path=str(tmp_path / "ck")
        )
    )
    x4 = data.x[:32]
    for kind, got in (
        ("classifier", bundle.predict(4, x4)[0]),
        ("regressor", np.column_stack(bundle.predict(4, x4)[1:])),
    ):
        net = TransitionNet.load_from_checkpoint(
            next((ck / kind).glob("*.ckpt")), weights_only=True
        ).eval()
        spec = bundle.net(4, kind).spec
        h = (encode_inputs(x4, spec["input"]) - np.asarray(spec["input"]["mean"])) / np.asarray(
            spec["input"]["std"]
        )
        with torch.no_grad():
            out = net(torch.as_tensor(h, dtype=torch.float32)).double().numpy()
        if kind == "classifier":
            want = 1 / (1 + np.exp(-out[:, 0]))
        else:
            o = spec["output"]
            want = out * np.asarray(o["scale"]) + np.asarray(o["offset"])
            want[:, 0] = o["objective_log1p"] * np.expm1(  # learned as log1p(J / med)
                np.minimum(want[:, 0], o["objective_log1p_max"])
            )
            a = o["com_anchor"]
            want[:, 1:4] += 0.5 * (x4[:, a["left"]] + x4[:, a["right"]])
            assert np.all(got[:, 0] >= 0)  # the ReLU contract survives the transform
        np.testing.assert_allclose(got, want, rtol=1e-5, atol=1e-5, err_msg=kind)
    o = bundle.net(4, "regressor").spec["output"]
    j_max = o["objective_log1p"] * np.expm1(o["objective_log1p_max"])
    feas = data.y[data.feasible, 0]
    assert np.isclose(feas, j_max, rtol=1e-9).any() and j_max > np.median(feas)  # a trained J
    far = bundle.predict(4, 50.0 * x4)[1]
    assert np.all(far <= j_max * (1 + 1e-6)) and np.all(far >= 0)


def test_planner_import_chain_is_free_of_ml_frameworks():
    code = (
        "import sys, planner, planner.bundle, planner.cli, planner.scenes, planner.viewer; "
        "import planner.optimizer, planner.transitions; "
        "bad = [m for m in ('torch', 'lightning', 'mlflow') if m in sys.modules]; "
        "print(bad); sys.exit(1 if bad else 0)"
    )
    res = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True)
    assert res.returncode == 0, res.stdout + res.stderr


def test_bundle_loading_never_unpickles(tmp_path):
    from planner.bundle import BundleError, ModelBundle

    spec = MLPSpec(name="mlp3x256", hidden=[256, 256, 256])
    ops, arrays = export_ops(spec.build(24, 1))
    arrays["evil"] = np.array([object()], dtype=object)  # would need pickle to load
    np.savez(tmp_path / "c.npz", **arrays)
    np.savez(tmp_path / "r.npz", **arrays)
    write_bundle_json(tmp_path, ops, 24, "evil", ("c.npz", "r.npz"))
    with pytest.raises(BundleError, match=r"c\.npz: refused as a weight file .*allow_pickle"):
        ModelBundle(tmp_path)


@pytest.mark.parametrize("encoding", ["sincos", "rotation"])
def test_bundle_with_a_removed_input_encoding_is_refused(tmp_path, encoding):
    from planner.bundle import BundleError, ModelBundle
    from planner.errors import UnknownChoiceError

    spec = MLPSpec(name="mlp3x256", hidden=[256, 256, 256])
    ops, arrays = export_ops(spec.build(24, 1))
    np.savez(tmp_path / "c.npz", **arrays)
    np.savez(tmp_path / "r.npz", **arrays)
    write_bundle_json(tmp_path, ops, 24, "old", ("c.npz", "r.npz"), encoding=encoding)
    with pytest.raises(BundleError, match=rf"input encoding '{encoding}'.*valid: raw"):
        ModelBundle(tmp_path)
    with pytest.raises(UnknownChoiceError, match="valid choices: raw"):
        MLPSpec(name="old", hidden=[8], encoding=encoding)


def test_regressor_loss_choices_and_input_noise():
    from models.module import REGRESSION_LOSSES, TransitionNet
    from planner.errors import UnknownChoiceError

    spec = {"name": "mlp16", "hidden": [16], "dropout": 0.0}
    torch.manual_seed(0)
    x, y = torch.randn(32, 5), torch.randn(32, 7)
    losses = {}
    for loss in REGRESSION_LOSSES:
        args = {**MODULE_ARGS, "loss": loss, "huber_delta": 0.5, "objective_weight": 1.0}
        net = TransitionNet(spec, 5, "regressor", **args)
        with torch.no_grad():
            r = net(x) - y
        losses[loss] = float(net.criterion(net(x), y).detach())
        expected = {
            "l1": r.abs().mean(),
            "mse": (r**2).mean(),
            "huber": torch.where(r.abs() < 0.5, 0.5 * r**2, 0.5 * (r.abs() - 0.25)).mean(),
        }[loss]
        assert losses[loss] == pytest.approx(float(expected), rel=1e-5)
    with pytest.raises(UnknownChoiceError, match="huber, l1, mse"):
        TransitionNet(spec, 5, "regressor", **{**MODULE_ARGS, "loss": "hinge"})
    # input noise perturbs the training step only: same weights, same batch, different loss
    net = TransitionNet(spec, 5, "regressor", **{**MODULE_ARGS, "input_noise": 0.5})
    net.log = lambda *a, **k: None
    clean = float(net.criterion(net(x), y).detach())
    noisy = float(net.training_step((x, y), 0).detach())
    assert noisy != pytest.approx(clean)
    assert float(net.validation_step((x, y), 0).detach()) == pytest.approx(clean)
    # the epoch's training loss is the row-weighted mean of its steps' losses
    net = TransitionNet(spec, 5, "regressor", **MODULE_ARGS)
    logged = {}
    net.log = lambda name, value, **k: logged.update({name: float(value)})
    net.on_train_epoch_start()
    steps = [float(net.training_step((x[:a], y[:a]), 0).detach()) for a in (32, 8)]
    net.on_train_epoch_end()
    assert logged["reg_train_loss"] == pytest.approx((32 * steps[0] + 8 * steps[1]) / 40)
    # the objective weight re-weighs output 0 against the six CoM outputs
    torch.manual_seed(0)
    light = TransitionNet(spec, 5, "regressor", **{**MODULE_ARGS, "objective_weight": 0.25})
    with torch.no_grad():
        e = (light(x) - y) ** 2
    light.loss_fn = torch.nn.MSELoss(reduction="none")
    want = ((0.25 * e[:, 0] + e[:, 1:].sum(dim=1)) / 6.25).mean()
    assert float(light.criterion(light(x), y).detach()) == pytest.approx(float(want), rel=1e-5)
    with pytest.raises(ConfigError, match=r"train\.objective_weight must be > 0, got 0"):
        TransitionNet(spec, 5, "regressor", **{**MODULE_ARGS, "objective_weight": 0})
