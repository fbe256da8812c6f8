"""studies/label_sensitivity.py: perturbations of the stated size that keep contacts on their
surfaces, and a zero perturbation that changes no label (real solves of real rows)."""

from __future__ import annotations

import numpy as np
import pyarrow.parquet as pq
import pytest

from datagen.rows import row_problem
from studies import label_sensitivity as ls
from tests.conftest import ROOT

ROWS = ROOT / "tests" / "data" / "v4" / "category=2"


def _rows(n: int) -> list[dict]:
    return [r for r in pq.read_table(ROWS).to_pylist() if r["feasible"]][:n]


def test_perturbations_have_their_size_and_keep_contacts_on_their_planes():
    row = _rows(1)[0]
    stance, (eff, new), com0, vel0 = row_problem(row)
    probs = ls.perturbed(row, 0.01, 0.05, np.random.default_rng(0))
    assert set(probs) == {"base", *ls.KINDS}
    moved = probs["new"][1][1]
    step = moved.position - new.position
    assert np.linalg.norm(step) == pytest.approx(0.01)
    assert np.dot(step, new.rotation[:, 2]) == pytest.approx(0.0, abs=1e-12)  # in its plane
    np.testing.assert_array_equal(moved.rpy, new.rpy)
    before = {c.effector: c for c in stance.contacts}
    after = {c.effector: c for c in probs["held"][0].contacts}
    shifted = [e for e in after if not np.allclose(after[e].position, before[e].position)]
    assert len(shifted) == 1 and shifted[0] != eff
    d = after[shifted[0]].position - before[shifted[0]].position
    assert np.linalg.norm(d) == pytest.approx(0.01)
    assert np.dot(d, before[shifted[0]].rotation[:, 2]) == pytest.approx(0.0, abs=1e-12)
    assert np.linalg.norm(probs["com0"][2] - com0) == pytest.approx(0.01)
    dv = probs["vel0"][3] - vel0
    assert np.linalg.norm(dv) == pytest.approx(0.05) and dv[2] == 0.0


def test_a_zero_perturbation_changes_no_label():
    out = ls.sensitivity(_rows(2), 0.0, 0.0)
    for kind in ls.KINDS:
        assert out[kind]["n"] == 2 and out[kind]["failed"] == 0.0, kind
        assert out[kind]["mean"] == pytest.approx(0.0, abs=1e-6), kind
    assert out["repro"]["n"] == 2
