"""Publishing a zoo entry: compact float16 storage where it changes nothing measurable on the
held-out rows (recomputed against the full-precision weights), and the model card."""

from __future__ import annotations

import json
import shutil

import numpy as np
import pytest

from models import publishing
from models.data import load_category
from planner.bundle import load_bundle
from planner.errors import UnknownChoiceError
from tests.conftest import ROOT

DEFAULT = ROOT / "models" / "zoo" / "cdyn-v4-resmlp"
HELDOUT = ROOT / "datasets" / "v4-heldout"
K = 8  # the category with the fewest held-out rows


def full_precision_copy(tmp_path):
    """The default bundle reduced to category K, its weights written back as float32 with a
    relative jitter of 1e-3, so that they are not float16 numbers (the published ones are)."""
    rng = np.random.default_rng(0)
    out = tmp_path / "b"
    shutil.copytree(DEFAULT, out)
    meta = json.loads((out / "bundle.json").read_text())
    meta["categories"] = {str(K): meta["categories"][str(K)]}
    meta.pop("storage", None)
    (out / "bundle.json").write_text(json.dumps(meta))
    for task in ("classifier", "regressor"):
        f = out / f"cat{K}_{task}.npz"
        with np.load(f) as z:
            w = {n: z[n].astype(np.float32) for n in z.files}
        np.savez(
            f,
            **{
                n: (a * (1 + 1e-3 * rng.standard_normal(a.shape))).astype(np.float32)
                for n, a in w.items()
            },
        )
    return out


def test_float16_weights_agree_with_float32_on_the_heldout_rows(tmp_path):
    folder = full_precision_copy(tmp_path)
    ref = load_bundle(folder)
    before = sum(p.stat().st_size for p in folder.glob(f"cat{K}_*.npz"))
    record = publishing.compact(folder, HELDOUT)
    after = sum(p.stat().st_size for p in folder.glob(f"cat{K}_*.npz"))
    c = record["categories"][str(K)]
    assert c["dtype"] == "float16" and after < 0.55 * before
    for f in folder.glob(f"cat{K}_*.npz"):
        with np.load(f) as z:
            assert all(z[n].dtype == np.float16 for n in z.files)
    # the agreement recomputed: verdicts at the threshold and the regression MAEs
    got = load_bundle(folder)
    data = load_category(HELDOUT, K)
    t = ref.threshold(K)
    (p, obj, com, vel), (p2, obj2, com2, vel2) = ref.predict(K, data.x), got.predict(K, data.x)
    assert c["mae_objective"] == pytest.approx(
        [np.mean(np.abs(o[data.feasible] - data.y[data.feasible, 0])) for o in (obj, obj2)]
    )
    flips = np.mean((p >= t) != (p2 >= t))
    assert c["verdict_flips"] == pytest.approx(flips, abs=0) and c["rows"] == len(data.x)
    assert flips <= publishing.FLOAT16_TOLERANCE["verdict_flips"]
    f = data.feasible
    for name, a, b, y in (
        ("com", com, com2, data.y[:, 1:4]),
        ("com_vel", vel, vel2, data.y[:, 4:7]),
    ):
        mae = [np.mean(np.abs(a[f] - y[f])), np.mean(np.abs(b[f] - y[f]))]
        assert c[f"mae_{name}"] == pytest.approx(mae, rel=1e-6)
        assert abs(mae[1] - mae[0]) <= 0.01 * mae[0]
    assert json.loads((folder / "bundle.json").read_text())["storage"] == json.loads(
        json.dumps(record)
    )
    # published again: the record against full precision stays (not float16 against itself)
    assert publishing.compact(folder, HELDOUT) == json.loads(json.dumps(record))


def test_a_category_that_would_lose_keeps_float32(tmp_path, monkeypatch):
    folder = full_precision_copy(tmp_path)
    monkeypatch.setattr(
        publishing, "FLOAT16_TOLERANCE", {"verdict_flips": 0.0, "mae_relative_change": 0.0}
    )
    record = publishing.compact(folder, HELDOUT)
    assert record["categories"][str(K)]["dtype"] == "float32"
    with np.load(folder / f"cat{K}_regressor.npz") as z:
        assert all(z[n].dtype == np.float32 for n in z.files)
    with pytest.raises(UnknownChoiceError, match="float16"):
        publishing.compact(folder, HELDOUT, "int8")


def test_every_entry_has_a_model_card_that_matches_its_scores():
    """Each bundled zoo entry's README.md is the card of its published scores, listed (with its
    checksum) among the entry's files."""
    import yaml

    from models.card import CARD_FILE, card_text

    index = yaml.safe_load((ROOT / "models" / "zoo.yaml").read_text())
    for entry in index["models"]:
        folder = ROOT / entry["bundled"]
        meta = json.loads((folder / "bundle.json").read_text())
        text = (folder / CARD_FILE).read_text()
        assert text == card_text(meta, entry)
        assert CARD_FILE in {f["name"] for f in entry["files"]}
        for k, s in entry["held_out"]["categories"].items():
            row = next(ln for ln in text.splitlines() if ln.startswith(f"| {k} | {s['n']} |"))
            assert f"| {s['mae_com_mm']:.1f} | {s['mae_com_vel_mm_s']:.1f} |" in row


def test_rank_names_the_best_entry_within_the_latency_budget(tmp_path):
    """The best-scoring entry is too slow: rank names the best one within the budget and what
    the faster choice costs in score."""
    import yaml

    from models.leaderboard import LATENCY_BUDGET_US, within_budget
    from models.zoo import rank_text

    index = yaml.safe_load((ROOT / "models" / "zoo.yaml").read_text())
    base = next(e for e in index["models"] if e.get("validation"))
    slow, fast = (yaml.safe_load(yaml.safe_dump(base)) for _ in range(2))
    slow.update(name="slow", inference_us_per_sample={"batch1": 500.0, "batch64": 50.0})
    fast.update(name="fast", inference_us_per_sample={"batch1": 80.0, "batch64": 8.0})
    for c in fast["validation"]["categories"].values():  # worse by 0.01 everywhere
        c["balanced_accuracy"] = (
            None if c["balanced_accuracy"] is None else c["balanced_accuracy"] - 0.01
        )
    index.update(models=[slow, fast], default="fast")
    (tmp_path / "zoo.yaml").write_text(yaml.safe_dump(index))
    text = rank_text(tmp_path / "zoo.yaml")
    assert "1. slow" in text and "2. fast" in text and "best on validation: slow" in text
    assert "best within the latency budget (100 us at batch1, 10 us at batch64): fast" in text
    assert "the faster choice costs: min bal. acc. -0.010" in text
    assert text.endswith("index default: fast")
    assert within_budget(LATENCY_BUDGET_US) and not within_budget({"batch1": 101.0, "batch64": 1})
    assert not within_budget({"batch1": 50.0})  # no batch-64 time: not known to be fast
