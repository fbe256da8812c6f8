"""studies/regression.py: recipes and seed ensembles scored on the zoo's split.

Real training (a few optimizer steps) on the tiny committed v4 rows; the figures the script
reports are recomputed from the networks it returns."""

from __future__ import annotations

import numpy as np
import pytest
from hydra import compose, initialize_config_dir

from models.metrics import regressor_metrics
from studies import regression as rr
from tests.conftest import ROOT


def _cfg(*overrides: str):
    with initialize_config_dir(config_dir=str(ROOT / "conf"), version_base="1.3"):
        return compose(
            "train",
            overrides=[
                f"data={ROOT / 'tests' / 'data' / 'v4'}",
                "category=0",
                "max_epochs=1",
                "train.threads=1",
                *overrides,
            ],
        )


def test_seeds_differ_and_the_ensemble_is_their_mean():
    cfg = _cfg()
    a, data, dm, _ = rr.fit_seed(cfg, 0)
    b, _, _, _ = rr.fit_seed(cfg, 1)
    again, _, _, _ = rr.fit_seed(cfg, 0)
    rows = dm.rows(1)
    pa, pb = a(data.x[rows]), b(data.x[rows])
    assert np.array_equal(pa, again(data.x[rows]))  # a seed is reproducible
    assert not np.allclose(pa, pb)  # and another seed is another network
    r = rr.score_recipe(cfg, 2)
    val = r["val"]
    assert val["rows"] == len(rows)
    assert val["single_com_mm"][0] == regressor_metrics(data.y[rows], pa)["mae_com_mm"]
    ens = regressor_metrics(data.y[rows], 0.5 * (pa + pb))
    assert val["ensemble_com_mm"] == ens["mae_com_mm"]
    assert val["ensemble_vel_mm_s"] == ens["mae_com_vel_mm_s"]
    # the MAE is convex in the prediction: the mean of two networks is never worse than their
    # mean error
    assert val["ensemble_com_mm"] <= val["mean_single_com_mm"] + 1e-9
    assert -1.0 <= val["spread_error_spearman"] <= 1.0


def test_a_recipe_override_reaches_the_training():
    l1 = rr.score_recipe(_cfg("train.loss=l1"), 1)
    mse = rr.score_recipe(_cfg("train.loss=mse"), 1)
    assert l1["val"]["single_com_mm"] != mse["val"]["single_com_mm"]


def test_recipe_specs_parse_and_bad_ones_are_named():
    assert rr.parse_recipes(["base:", "l1:train.loss=l1 train.lr=3e-4"]) == [
        ("base", []),
        ("l1", ["train.loss=l1", "train.lr=3e-4"]),
    ]
    for bad, why in (("l1", "expected 'name:"), (":train.loss=l1", "expected 'name:")):
        with pytest.raises(SystemExit, match=why) as err:
            rr.parse_recipes([bad])
        assert repr(bad) in str(err.value)
    with pytest.raises(SystemExit, match="given twice"):
        rr.parse_recipes(["a:", "a:train.loss=l1"])
