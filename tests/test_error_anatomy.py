"""studies/error_anatomy.py: the moving rows' summary, checked against what it must be by
construction (its forced acceleration is planner.forced's, tests/test_forced.py)."""

from __future__ import annotations

import numpy as np
import pytest

from studies import error_anatomy as ea


def test_moving_rows_summary_by_construction():
    """Rows ending below MOVING m/s are left out; a prediction at half the true velocity has
    relative error 0.5 and cosine 1, one at right angles cosine 0."""
    rng = np.random.default_rng(0)
    still = rng.normal(scale=0.01, size=(6, 3))
    still *= (0.5 * ea.MOVING / np.linalg.norm(still, axis=1))[:, None]
    moving = rng.normal(size=(4, 3))
    moving *= (1.0 / np.linalg.norm(moving, axis=1))[:, None]  # 1 m/s each
    true = np.vstack([still, moving])
    pred = np.vstack([still, 0.5 * moving])
    err = 1e3 * np.abs(true - pred).mean(axis=1)
    out = ea.moving_rows(true, pred, err)
    assert out["rows"] == pytest.approx(0.4)
    assert out["share"] == pytest.approx(1.0)  # the still rows are predicted exactly
    assert out["mae"] == pytest.approx(err[6:].mean())
    assert out["median_relative_error"] == pytest.approx(0.5)
    assert out["median_cosine"] == pytest.approx(1.0)

    side = np.cross(moving, [0.0, 0.0, 1.0])
    out = ea.moving_rows(moving, side, 1e3 * np.abs(moving - side).mean(axis=1))
    assert out["median_cosine"] == pytest.approx(0.0, abs=1e-12)
    assert ea.moving_rows(still, still, np.zeros(len(still))) is None
    exact = ea.moving_rows(moving, moving, np.zeros(len(moving)))  # no error at all
    assert np.isnan(exact["share"]) and exact["mae"] == 0.0
    assert exact["median_relative_error"] == 0.0
