"""models/provenance.py: which build of a dataset each category trained on, and the refusal to
bundle categories trained on different builds."""

from __future__ import annotations

import hashlib
import json
import shutil

import pytest

from models.provenance import common_build, data_provenance
from planner.errors import DyncontactError
from tests.conftest import ROOT

FIXTURE = ROOT / "tests" / "data" / "v3"


def test_provenance_names_the_build_and_the_category_rows(tmp_path):
    rec = data_provenance(FIXTURE, 0)
    manifest = json.loads((FIXTURE / "manifest.json").read_text())
    assert (
        rec["manifest_sha256"]
        == hashlib.sha256((FIXTURE / "manifest.json").read_bytes()).hexdigest()
    )
    assert rec["manifest_rows"] == manifest["rows"]
    assert rec["category_rows"] == manifest["categories"]["0"]["rows"]
    # another category of the same build: same manifest, another entry
    other = data_provenance(FIXTURE, 2)
    assert other["manifest_sha256"] == rec["manifest_sha256"]
    assert other["category_sha256"] != rec["category_sha256"]
    # a grown build (one more shard listed) is another build, and category 0's entry changes
    grown = tmp_path / "v3"
    shutil.copytree(FIXTURE, grown)
    manifest["categories"]["0"]["shards"].append({"file": "category=0/part-99999.parquet"})
    (grown / "manifest.json").write_text(json.dumps(manifest))
    g = data_provenance(grown, 0)
    assert g["manifest_sha256"] != rec["manifest_sha256"]
    assert g["category_sha256"] != rec["category_sha256"]
    assert data_provenance(grown, 2)["category_sha256"] == other["category_sha256"]
    # no manifest: nothing recorded, no error; a corrupt one: an error naming the file
    (grown / "manifest.json").unlink()
    assert set(data_provenance(grown, 0).values()) == {None}
    (grown / "manifest.json").write_text("{not json")
    with pytest.raises(DyncontactError, match=r"manifest.json: not a JSON manifest"):
        data_provenance(grown, 0)


def test_common_build_refuses_two_builds_and_lists_them():
    a = {"manifest_sha256": "a" * 64, "manifest_rows": 100}
    b = {"manifest_sha256": "b" * 64, "manifest_rows": 200}
    assert common_build({0: a, 4: a}) == {
        "manifest_sha256": "a" * 64,
        "manifest_rows": 100,
        "unrecorded": [],
    }
    # runs from before the record are said, not guessed
    assert common_build({0: a, 4: None})["unrecorded"] == [4]
    assert common_build({0: None})["manifest_sha256"] is None
    with pytest.raises(DyncontactError) as err:
        common_build({0: a, 2: b, 4: a})
    msg = str(err.value)
    assert "categories 0, 4: manifest aaaaaaaaaaaa (100 rows)" in msg
    assert "categories 2: manifest bbbbbbbbbbbb (200 rows)" in msg
    assert "python models/train.py" in msg
