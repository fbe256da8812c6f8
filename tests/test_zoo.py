"""The model zoo and the model resolver: the default bundle served over HTTP on 127.0.0.1,
downloaded with checksums, registered in a temporary MLflow store, and planned with; checksum
failures; local mirrors; the bundled entry used in place; the resolver's order."""

from __future__ import annotations

import os
import shutil
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import pytest
import yaml
from hydra import compose, initialize_config_dir

from models.zoo_index import (
    INDEX,
    REPO,
    ZooChecksumError,
    ZooIndexError,
    download_and_register,
    fetch,
    load_index,
)
from tests.conftest import CONF

NAME = "cdyn-v4-resmlp"


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture
def served(tmp_path, monkeypatch):
    """The bundled default model under served/<name>/<version>/ and a zoo index pointing there."""
    entries, _ = load_index()
    entry = entries[NAME]
    root = tmp_path / "served"
    dst = root / NAME / str(entry.version)
    shutil.copytree(REPO / entry.bundled, dst)
    port = free_port()
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "http.server",
            str(port),
            "--bind",
            "127.0.0.1",
            "--directory",
            str(root),
        ],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    url = f"http://127.0.0.1:{port}"
    for _ in range(100):  # bounded wait for the server
        try:
            urllib.request.urlopen(url, timeout=1).close()
            break
        except OSError:
            time.sleep(0.05)
    index = yaml.safe_load(INDEX.read_text())
    index["base_url"] = url
    for e in index["models"]:
        e.pop("bundled", None)
    (tmp_path / "zoo.yaml").write_text(yaml.safe_dump(index))
    # registry copies and run artifacts (./mlartifacts) go to tmp_path, not the user's folders
    monkeypatch.setenv("DYNCONTACT_CACHE", str(tmp_path / "cache"))
    monkeypatch.chdir(tmp_path)
    yield {"url": url, "index": tmp_path / "zoo.yaml", "dir": dst, "root": root}
    proc.terminate()
    proc.wait(timeout=10)


def test_list_command():
    res = subprocess.run(
        [sys.executable, "models/zoo.py", "list"],
        cwd=REPO,
        capture_output=True,
        text=True,
        timeout=60,
    )
    index = yaml.safe_load((REPO / "models" / "zoo.yaml").read_text())["models"]
    entry = next(e for e in index if e["name"] == NAME)
    assert res.returncode == 0 and NAME in res.stdout
    assert f"dataset {entry['dataset_version']}" in res.stdout


def test_download_register_and_plan(served, tmp_path):
    from mlflow import MlflowClient

    from planner.run import run

    uri = f"sqlite:///{tmp_path}/mlflow.db"
    mv = download_and_register(
        NAME, tracking_uri=uri, index=served["index"], cache=tmp_path / "cache"
    )
    assert str(mv.version) == "1"
    client = MlflowClient(tracking_uri=uri)
    assert client.get_model_version_by_alias(NAME, "champion").tags["source"] == "zoo"
    with initialize_config_dir(config_dir=str(CONF), version_base="1.3"):
        cfg = compose(
            "plan",
            overrides=[
                "env=rubble_field",
                "+env.rows=3",
                "+env.goal_x=1.2",
                "planner=learned",
                f"model={NAME}",
                f"mlflow.tracking_uri={uri}",
                "time_limit=3",
                f"out={tmp_path}/plan.json",
                "viewer=false",
            ],
        )
    data = run(cfg)
    assert data["model"] == NAME and data["planner"] == "learned"
    assert data["solutions"], data["message"]
    assert data["success"] and data["dynamics"]["feasible"], data["message"]


def test_bad_checksum_deletes_and_registers_nothing(served, tmp_path):
    from mlflow import MlflowClient

    victim = next(p for p in sorted(served["dir"].iterdir()) if p.suffix == ".npz")
    victim.write_bytes(victim.read_bytes()[:-16] + b"0" * 16)
    uri = f"sqlite:///{tmp_path}/mlflow.db"
    with pytest.raises(ZooChecksumError) as err:
        download_and_register(
            NAME, tracking_uri=uri, index=served["index"], cache=tmp_path / "cache"
        )
    msg = str(err.value)
    expected = next(
        f.sha256 for f in load_index(served["index"])[0][NAME].files if f.name == victim.name
    )
    assert victim.name in msg and expected in msg and "got " in msg
    assert not (tmp_path / "cache" / NAME / "1" / victim.name).exists()
    assert MlflowClient(tracking_uri=uri).search_registered_models() == []


def test_local_mirror_folder_and_env_var(served, tmp_path, monkeypatch):
    monkeypatch.setenv("DYNCONTACT_ZOO_URL", str(served["root"]))
    index = yaml.safe_load(served["index"].read_text())
    index.pop("base_url")
    (tmp_path / "noindexurl.yaml").write_text(yaml.safe_dump(index))
    folder = fetch(NAME, index=tmp_path / "noindexurl.yaml", cache=tmp_path / "c2")
    assert (folder / "bundle.json").is_file()
    from planner.bundle import load_bundle

    assert load_bundle(folder).categories == tuple(range(10))


def test_zoo_name_is_the_bundled_folder_without_mlflow_or_download(tmp_path):
    """No store, no URI: the bundled entry comes from the repository, nothing is imported,
    downloaded, cached or created."""
    code = (
        "import sys; from models.resolve import resolve_model; "
        f"print(resolve_model('{NAME}')); "
        "print([m for m in ('mlflow', 'pooch', 'torch') if m in sys.modules])"
    )
    env = {k: v for k, v in os.environ.items() if k != "MLFLOW_TRACKING_URI"}
    env["DYNCONTACT_CACHE"] = str(tmp_path / "cache")
    res = subprocess.run(
        [sys.executable, "-c", code],
        cwd=tmp_path,
        env=env,
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert res.returncode == 0, res.stderr
    folder, imported = res.stdout.splitlines()
    assert Path(folder) == REPO / load_index()[0][NAME].bundled
    assert imported == "[]"
    assert "Downloading" not in res.stdout + res.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == []  # no cache, no mlflow.db


def test_a_bundle_folder_comes_first(tmp_path, monkeypatch):
    from models.resolve import resolve_model

    monkeypatch.chdir(tmp_path)
    (tmp_path / NAME).mkdir()
    shutil.copy(REPO / load_index()[0][NAME].bundled / "bundle.json", tmp_path / NAME)
    assert resolve_model(NAME) == Path(NAME)  # the folder, not the zoo's entry of that name


def test_bundled_file_with_another_checksum_is_refused(tmp_path):
    entry = load_index()[0][NAME]
    copy = tmp_path / NAME
    shutil.copytree(REPO / entry.bundled, copy)
    victim = copy / "cat3_regressor.npz"
    victim.write_bytes(victim.read_bytes()[:-16] + b"0" * 16)
    index = yaml.safe_load(INDEX.read_text())
    for e in index["models"]:
        e["bundled"] = str(copy)  # an absolute path: the checks are the repository folder's
    (tmp_path / "zoo.yaml").write_text(yaml.safe_dump(index))
    with pytest.raises(ZooChecksumError, match=r"cat3_regressor.npz of zoo model .* got [0-9a-f]"):
        fetch(NAME, index=tmp_path / "zoo.yaml", cache=tmp_path / "cache")
    assert not (tmp_path / "cache").exists()


def test_default_names_the_index_default(tmp_path, monkeypatch):
    """``model=default`` is the zoo index's ``default:`` entry, the one source of that name."""
    from models.resolve import resolve_model
    from models.zoo_index import zoo_default

    monkeypatch.chdir(tmp_path)  # no mlflow.db here: the zoo answers
    monkeypatch.delenv("MLFLOW_TRACKING_URI", raising=False)
    name = zoo_default()
    assert name in load_index()[0]
    assert resolve_model("default") == resolve_model(name)
    for conf in ("evaluate.yaml", "report.yaml"):
        assert yaml.safe_load((CONF / conf).read_text())["model"] == "default"


def test_index_default_is_the_best_on_validation_and_shipped():
    """The committed index's default is the entry `zoo.py rank` puts first (validation scores
    only) among those within the latency budget, it ships in the repository, and every scored
    entry was scored on the same split."""
    from models.leaderboard import rank, within_budget
    from models.zoo_index import zoo_default

    entries = load_index()[0]
    scored = {
        n: e.validation["categories"]
        for n, e in entries.items()
        if e.validation and within_budget(e.inference_us)
    }
    assert scored and rank(scored)[0] == zoo_default()
    assert entries[zoo_default()].bundled
    assert {e.validation["split"] for e in entries.values() if e.validation} == {"val"}
    assert {e.held_out["split"] for e in entries.values() if e.held_out} == {"test"}
    assert len({e.validation["data"] for e in entries.values() if e.validation}) == 1
    # every ranked entry was scored on the committed held-out rows (their manifest's sha256)
    from models.provenance import data_provenance

    rows = data_provenance(REPO / "datasets" / "v4-heldout", 0)["manifest_sha256"]
    assert {entries[n].validation.get("manifest_sha256") for n in scored} == {rows}


def test_default_scores_reproduce_from_the_committed_heldout_rows():
    """A fresh clone has v4's held-out rows: the default's published held-out and validation
    scores come out of them again (the same rows, the same scenes, the same numbers)."""
    from models.leaderboard import table_scores
    from models.scores import evaluate
    from models.zoo_index import zoo_default
    from planner.bundle import load_bundle

    entry = load_index()[0][zoo_default()]
    bundle = load_bundle(REPO / entry.bundled)
    for published, split in ((entry.held_out, "test"), (entry.validation, "val")):
        again = table_scores(evaluate(bundle, REPO / published["data"], split))
        assert sorted(again) == sorted(published["categories"])
        for k, scores in published["categories"].items():
            for key, value in scores.items():
                if value is None:  # a score the rows cannot define (one class only)
                    assert again[k][key] is None, (split, k, key)
                else:
                    # stored rounded to 6 decimals: one unit of the last either way; the
                    # objective's relative error divides by objectives near 0, so float32
                    # inference over other batches moves it in the 5th digit
                    rel = 1e-4 if key == "median_re_objective" else 1e-5
                    want = pytest.approx(value, rel=rel, abs=2e-6)
                    assert again[k][key] == want, (split, k, key)


def test_publish_write_replaces_the_entry_of_its_name_and_keeps_the_rest(tmp_path):
    """`zoo.py publish ... --write` (models.publishing.write_entry): the entry of that name is
    replaced, its bundled folder kept, every other line of the index kept as written; an entry
    of a new name is added; the result is an index the zoo reads."""
    import yaml

    from models.publishing import write_entry

    index = tmp_path / "zoo.yaml"
    original = (REPO / "models" / "zoo.yaml").read_text()
    first = yaml.safe_load(original)["models"][0]  # and a second entry after it, renamed
    original += yaml.safe_dump([{**first, "name": "cdyn-test-second"}], sort_keys=False)
    index.write_text(original)
    models = yaml.safe_load(original)["models"]
    name = models[0]["name"]
    new = {k: v for k, v in models[0].items() if k != "bundled"}  # what publishing produces
    new["version"] = 99
    new["description"] = ""  # `publish --write` without --description keeps the published one
    assert write_entry(index, new) == "replaced"
    after = yaml.safe_load(index.read_text())
    assert [m["name"] for m in after["models"]] == [m["name"] for m in models]
    assert after["models"][0]["version"] == 99
    assert after["models"][0]["description"] == models[0]["description"]
    assert after["models"][0].get("bundled") == models[0].get("bundled")
    assert (
        after["models"][1:] == models[1:]
        and after["default"] == yaml.safe_load(original)["default"]
    )
    # the header comments and the other entries' text are untouched
    second = f"- name: {models[1]['name']}\n"
    assert index.read_text().split(second, 1)[1] == original.split(second, 1)[1]
    assert index.read_text().split("models:\n", 1)[0] == original.split("models:\n", 1)[0]
    from models.zoo_index import zoo_default

    assert load_index(index)[0][name].version == 99 and zoo_default(index) == after["default"]

    extra = {**new, "name": "cdyn-test-extra", "version": 1}
    extra.pop("bundled", None)
    assert write_entry(index, extra) == "added"
    assert [m["name"] for m in yaml.safe_load(index.read_text())["models"]][-1] == extra["name"]
    assert "cdyn-test-extra" in load_index(index)[0]

    bad = tmp_path / "bad.yaml"
    bad.write_text("base_url: null\n")
    with pytest.raises(ZooIndexError, match=r"bad\.yaml: no top-level 'models:' list"):
        write_entry(bad, extra)
    assert bad.read_text() == "base_url: null\n"  # nothing written


def test_a_bundle_published_from_models_zoo_ships_bundled(tmp_path):
    """An entry published from a folder under models/zoo/ names it as its bundled folder, so a
    fresh clone uses it without a mirror; a folder elsewhere is served by a mirror."""
    from models.publishing import index_entry

    folder = REPO / load_index()[0][NAME].bundled
    assert index_entry(folder, NAME, 1, "")["bundled"] == f"models/zoo/{folder.name}"
    shutil.copytree(folder, tmp_path / NAME)
    assert "bundled" not in index_entry(tmp_path / NAME, NAME, 1, "")


def test_rank_compares_only_entries_scored_on_the_same_rows(tmp_path):
    """An entry scored on other held-out rows (another manifest) is listed, not ranked, even
    where its scores would put it first; the rows most entries share decide."""
    from models.zoo import list_text, rank_text

    index = yaml.safe_load((REPO / "models" / "zoo.yaml").read_text())
    scored = [e for e in index["models"] if e.get("validation")]
    while len(scored) < 3:  # copies of the published entries, renamed
        copy = {**yaml.safe_load(yaml.safe_dump(scored[0])), "name": f"copy-{len(scored)}"}
        index["models"].append(copy)
        scored.append(copy)
    rows = {e["validation"].get("manifest_sha256") for e in scored}
    assert len(rows) == 1  # the committed zoo is comparable
    odd = scored[-1]
    for part in ("validation", "held_out"):
        odd[part]["manifest_sha256"] = "f" * 64
        for c in odd[part]["categories"].values():  # perfect, on other rows
            c.update(balanced_accuracy=1.0, roc_auc=1.0, mae_com_mm=0.1)
    (tmp_path / "zoo.yaml").write_text(yaml.safe_dump(index))
    text = rank_text(tmp_path / "zoo.yaml")
    assert f"-  {odd['name']}: not ranked, scored on other rows (manifest ffffffffffff" in text
    assert f"best on validation: {odd['name']}" not in text
    assert f"1. {odd['name']}" not in text
    assert f"(scored on other held-out rows): {odd['name']}." in list_text(tmp_path / "zoo.yaml")


def test_the_ranking_leaves_out_classification_scores_few_infeasible_rows_cannot_resolve():
    """A category with fewer than MIN_INFEASIBLE infeasible rows counts for the errors, not for
    the worst balanced accuracy or ROC-AUC (the zoo's floors count the same categories)."""
    from models.leaderboard import MIN_INFEASIBLE, rank, summary

    few = 1.0 - (MIN_INFEASIBLE - 1) / 1000  # 19 of 1,000 rows infeasible
    cats = {
        0: {"n": 1000, "base_rate": 0.5, "balanced_accuracy": 0.95, "roc_auc": 0.99},
        9: {"n": 1000, "base_rate": few, "balanced_accuracy": 0.5, "roc_auc": 0.2},
    }
    cats[0]["mae_com_mm"], cats[9]["mae_com_mm"] = 4.0, 9.0
    s = summary(cats)
    assert s["min_balanced_accuracy"] == 0.95 and s["min_roc_auc"] == 0.99
    assert s["max_mae_com_mm"] == 9.0
    resolved = {**cats, 9: {**cats[9], "base_rate": 1.0 - MIN_INFEASIBLE / 1000}}
    assert summary(resolved)["min_roc_auc"] == 0.2
    assert rank({"resolved": resolved, "few": cats}) == ["few", "resolved"]
