"""models/provenance.py: which build of a dataset each category trained on, and the refusal to
bundle categories trained on different builds."""

from __future__ import annotations

import hashlib
import json
import shutil

import pytest

from models.provenance import MixedBuildsError, check_same_build, common_build, data_provenance
from planner.errors import DyncontactError
from tests.conftest import ROOT

FIXTURE = ROOT / "tests" / "data" / "v4"


def test_provenance_names_the_build_and_the_category_rows(tmp_path):
    rec = data_provenance(FIXTURE, 0)
    manifest = json.loads((FIXTURE / "_manifest.json").read_text())
    canonical = json.dumps(manifest, sort_keys=True, separators=(",", ":")).encode()
    assert rec["manifest_sha256"] == hashlib.sha256(canonical).hexdigest()
    assert rec["manifest_rows"] == manifest["rows"]
    assert rec["category_rows"] == manifest["categories"]["0"]["rows"]
    # another category of the same build: same manifest, another entry
    other = data_provenance(FIXTURE, 2)
    assert other["manifest_sha256"] == rec["manifest_sha256"]
    assert other["category_sha256"] != rec["category_sha256"]
    # a grown build (one more shard listed) is another build, and category 0's entry changes
    grown = tmp_path / "v4"
    shutil.copytree(FIXTURE, grown)
    manifest["categories"]["0"]["shards"].append({"file": "category=0/part-99999.parquet"})
    (grown / "_manifest.json").write_text(json.dumps(manifest))
    g = data_provenance(grown, 0)
    assert g["manifest_sha256"] != rec["manifest_sha256"]
    assert g["category_sha256"] != rec["category_sha256"]
    assert data_provenance(grown, 2)["category_sha256"] == other["category_sha256"]
    # the same manifest re-indented is the same build
    (grown / "_manifest.json").write_text(json.dumps(manifest, indent=4))
    assert data_provenance(grown, 0) == g
    # a category the manifest does not list: the build is named, the category's fields not
    missing = data_provenance(grown, 7)
    assert missing["manifest_sha256"] == g["manifest_sha256"]
    assert missing["category_sha256"] is None and missing["category_rows"] is None
    # no manifest: nothing recorded, no error; a corrupt one: an error naming the file
    (grown / "_manifest.json").unlink()
    assert set(data_provenance(grown, 0).values()) == {None}
    (grown / "_manifest.json").write_text("{not json")
    with pytest.raises(DyncontactError, match=r"_manifest.json: not a JSON manifest"):
        data_provenance(grown, 0)
    for bad in ("[1, 2]", '{"categories": null}'):
        (grown / "_manifest.json").write_text(bad)
        with pytest.raises(DyncontactError, match=r"_manifest.json: a manifest is a JSON object"):
            data_provenance(grown, 0)


def test_common_build_refuses_two_builds_and_lists_them(tmp_path):
    a = {"manifest_sha256": "a" * 64, "manifest_rows": 100}
    b = {"manifest_sha256": "b" * 64, "manifest_rows": None}
    assert common_build({0: a, 4: a}) == {
        "manifest_sha256": "a" * 64,
        "manifest_rows": 100,
        "unrecorded": [],
    }
    # runs that all predate the record: the bundle says nothing about its build
    assert common_build({0: None, 4: None}) == {
        "manifest_sha256": None,
        "manifest_rows": None,
        "unrecorded": [0, 4],
    }
    with pytest.raises(MixedBuildsError) as err:
        common_build({0: a, 2: b, 4: a})
    msg = str(err.value)
    assert "categories 0, 4: manifest aaaaaaaaaaaa (100 rows)" in msg
    assert "categories 2: manifest bbbbbbbbbbbb (rows unknown)" in msg
    assert "python models/train.py" in msg
    # recorded and unrecorded runs cannot be told apart as one build: refused too
    with pytest.raises(MixedBuildsError, match=r"categories 4: no build recorded"):
        common_build({0: a, 4: None})
    # thresholds are chosen on the build the runs trained on, or not at all
    build = common_build({0: data_provenance(FIXTURE, 0)})
    check_same_build(build, FIXTURE, "choosing the thresholds")
    check_same_build(build, tmp_path, "choosing the thresholds")  # no manifest: nothing to say
    check_same_build(common_build({0: None}), FIXTURE, "choosing the thresholds")
    with pytest.raises(MixedBuildsError, match=r"choosing the thresholds must use the build"):
        check_same_build(common_build({0: a}), FIXTURE, "choosing the thresholds")


def test_a_killed_run_resumes_only_on_the_build_it_started_on(tmp_path, monkeypatch):
    """The run's data.manifest_sha256 tag (written when it started) against the build loaded
    when it resumes: the same build passes, another one is refused with the folder to remove."""
    import mlflow

    from models.provenance import check_resumed_build

    uri = f"sqlite:///{tmp_path}/mlflow.db"
    monkeypatch.setenv("MLFLOW_TRACKING_URI", uri)
    previous = mlflow.get_tracking_uri()  # another test's, set globally
    mlflow.set_tracking_uri(uri)
    try:
        with mlflow.start_run() as run:
            mlflow.set_tags({"data.manifest_sha256": "a" * 64})
        rid, ck = run.info.run_id, tmp_path / "ck"
        check_resumed_build(rid, {"manifest_sha256": "a" * 64}, "datasets/v4", ck)
        check_resumed_build(rid, {"manifest_sha256": None}, "datasets/v4", ck)
        with pytest.raises(MixedBuildsError, match=r"data changed under a killed run; remove "):
            check_resumed_build(rid, {"manifest_sha256": "b" * 64}, "datasets/v4", ck)
    finally:
        mlflow.set_tracking_uri(previous)
