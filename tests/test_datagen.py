"""Data generation: real optimizer labels, Parquet shards, resume, determinism, version binding."""

from __future__ import annotations

import json

import numpy as np
import pyarrow.compute as pc
import pyarrow.parquet as pq
import pytest

from datagen.errors import ConfigMismatchError, DatasetError
from datagen.layout import MANIFEST
from datagen.run import generator_config, run
from datagen.schema import read_metadata
from datagen.shards import DatasetVersion, config_differences, flatten, sha256
from planner.contact import Contact, Stance
from planner.optimizer import OBJECTIVE_UNITS
from planner.transitions import FEATURE_DIMS
from planner.transitions.categories import feature_names
from tests.conftest import CONF, DATAGEN_SMALL, ROOT
from tests.conftest import generate_config as config

V = "v4"  # the default version of conf/generate.yaml


def test_shards_are_self_describing_and_labels_real(tmp_path):
    s = run(config(tmp_path, "category=0", "n=10", "shard_size=6", "workers=1"))
    assert s.rows_total == 10 and len(s.shards_new) == 2
    v = tmp_path / V
    f0 = pq.ParquetFile(v / "category=0" / "part-00000.parquet")
    meta = {k.decode(): v_.decode() for k, v_ in f0.schema_arrow.metadata.items()}
    assert meta["dyncontact.schema"] == "dyncontact.shard/1" and meta["dyncontact.version"] == V
    assert json.loads(meta["dyncontact.feature_names"]) == feature_names(0)
    assert json.loads(meta["dyncontact.generator_config"])["optimizer"]["dt"] == 0.2
    t = pq.read_table(v / "category=0")
    assert t.num_rows == 10
    assert t.schema.field("x").type.list_size == FEATURE_DIMS[0] == 24
    x = np.stack(t.column("x").to_numpy(zero_copy_only=False))
    assert np.all(np.abs(x[:, [3, 4, 5, 9, 10, 11, 15, 16, 17]]) <= np.pi)  # wrapped angles
    # canonical frame: the initial mean feet is the origin, its yaw zero
    feet_mean = 0.5 * (x[:, 0:3] + x[:, 6:9])
    assert np.allclose(feet_mean[:, :2], 0.0, atol=1e-5)
    assert len(np.unique(x, axis=0)) == len(x)  # no transition is labelled twice
    manifest = json.loads((v / MANIFEST).read_text())
    shards = manifest["categories"]["0"]["shards"]
    assert manifest["categories"]["0"]["rows"] == 10
    assert all(sha256(v / sh["file"]) == sh["sha256"] for sh in shards)
    # a label recomputed by solving the world-frame problem again from the provenance columns
    from hydra.utils import instantiate

    cfg = config(tmp_path)
    robot = instantiate(cfg.robot)
    opt = instantiate(cfg.optimizer, robot=robot)
    row = t.slice(3, 1).to_pylist()[0]
    stance = Stance(
        tuple(
            Contact(e, p[:3], p[3:])
            for e, p in zip(row["stance_effectors"], row["stance_world"], strict=True)
        )
    )
    new = Contact(row["move_effector"], row["new_pose_world"][:3], row["new_pose_world"][3:])
    res = opt.solve_transition(
        stance,
        (row["move_effector"], new),
        np.array(row["com0_world"]),
        np.array(row["com_vel0_world"]),
    )
    assert res.feasible == row["feasible"]
    if res.feasible:
        assert res.objective == pytest.approx(row["objective"], rel=1e-3, abs=1e-3)
        assert np.allclose(res.com, row["com_world"], atol=1e-3)
    bound = json.loads(meta["dyncontact.generator_config"])
    assert bound["optimizer"]["objective_units"] == OBJECTIVE_UNITS == "si"
    # datagen/stats.py: its figures recomputed from the rows
    from datagen.stats import format_table, summarize

    (st,) = summarize(v)
    feas = np.array(t.column("feasible").to_pylist())
    speed = np.linalg.norm(np.array([r for r in t.column("com_vel").to_pylist() if r]), axis=1)
    assert st["rows"] == 10 and st["feasible_fraction"] == pytest.approx(feas.mean())
    assert st["final_speed_median"] == pytest.approx(np.median(speed))
    assert st["objective_mean"] == pytest.approx(np.mean(np.array(t.column("objective"))[feas]))
    assert "spd med" in format_table([st])


def version_rows(root) -> dict[int, list[dict]]:
    """Every category's rows of a version folder (timing dropped: the only column that may
    differ), in a canonical order."""
    out = {}
    for d in sorted((root / V).glob("category=*")):
        rows = pq.read_table(d).drop(["solve_ms"]).to_pylist()
        out[int(d.name.split("=")[1])] = sorted(rows, key=lambda r: json.dumps(r, default=str))
    return out


def test_resume_after_a_crash_gives_the_same_rows(tmp_path, monkeypatch):
    full = run(config(tmp_path / "a", "category=1", "n=9", "shard_size=4", "workers=1"))
    assert full.rows_total == 9 and full.side_rows  # steering rows landed in category 0
    calls = {"side": 0}
    original = DatasetVersion.write_shard

    def crash_before_own_shard(self, category, *args, **kwargs):
        if kwargs.get("source") is not None:
            calls["side"] += 1  # a steering shard for another category
        elif calls["side"]:  # stop after steering shards landed, before the run's own shard
            self.category_dir(1).mkdir(parents=True, exist_ok=True)
            (self.category_dir(1) / ".part-00001.parquet.999.tmp").write_bytes(b"partial")
            raise KeyboardInterrupt
        return original(self, category, *args, **kwargs)

    monkeypatch.setattr(DatasetVersion, "write_shard", crash_before_own_shard)
    with pytest.raises(KeyboardInterrupt):
        run(config(tmp_path / "b", "category=1", "n=9", "shard_size=4", "workers=1"))
    monkeypatch.setattr(DatasetVersion, "write_shard", original)
    stopped = DatasetVersion(tmp_path / "b", V)
    orphans = [x for k in stopped.categories() if k != 1 for x in stopped.shards(k)]
    assert orphans and all(x.source == 1 for x in orphans)
    assert sum(x.rows for x in stopped.shards(1)) < 9
    resumed = run(config(tmp_path / "b", "category=1", "n=9", "shard_size=4", "workers=1"))
    assert resumed.rows_total == 9
    assert not list((tmp_path / "b" / V / "category=1").glob(".*tmp"))
    # the stopped run's steering shard was dropped and redone: no row twice, none missing
    assert version_rows(tmp_path / "a") == version_rows(tmp_path / "b")
    again = run(config(tmp_path / "b", "category=1", "n=9", "shard_size=4", "workers=1"))
    assert again.rows_new == 0 and again.solves == 0  # nothing duplicated


def test_steering_solves_are_rows_of_their_own_categories(tmp_path):
    s = run(config(tmp_path, "category=7", "n=6", "shard_size=6", "workers=1"))
    v = DatasetVersion(tmp_path, V)
    manifest = json.loads(v.manifest_path.read_text())
    assert s.side_rows and s.kept_fraction > s.rows_new / s.solves
    for j, n_side in s.side_rows.items():
        assert j != 7 and manifest["categories"][str(j)]["rows_from_other_runs"] == n_side
        t = pq.read_table(v.category_dir(j))
        meta = read_metadata(t.schema)
        assert meta["source"] == 7 and meta["feature_names"] == feature_names(j)
        assert t.schema.field("x").type.list_size == FEATURE_DIMS[j] and len(t) == n_side
    # rows other runs left in a category do not count toward that category's own n
    j = min(s.side_rows)
    own = run(config(tmp_path, f"category={j}", "n=2", "shard_size=2", "workers=1"))
    assert own.rows_total == 2 and own.rows_new == 2
    shards = v.shards(j)
    assert sum(x.rows for x in shards if x.source == j) == 2
    assert sum(x.rows for x in shards if x.source == 7) == s.side_rows[j]


def test_whole_version_build_counts_earlier_steering_rows(tmp_path):
    """category=all: categories run one after another, and the steering rows that earlier runs
    left in a folder count toward its n; deterministic, idempotent, whatever the workers."""
    a = run(config(tmp_path / "a", "category=all", "n=3", "shard_size=3", "workers=1"))
    rows = version_rows(tmp_path / "a")
    assert sorted(rows) == list(range(10)) and all(len(r) >= 3 for r in rows.values())
    assert min(a.targets.values()) < 3  # some category was (partly) filled by others' rows
    again = run(config(tmp_path / "a", "category=all", "n=3", "shard_size=3", "workers=1"))
    assert again.solves == 0 and again.rows_new == 0
    run(config(tmp_path / "b", "category=all", "n=3", "shard_size=3", "workers=2"))
    assert version_rows(tmp_path / "b") == rows


def test_category_must_be_a_number_or_all(tmp_path):
    from planner.errors import ConfigError

    with pytest.raises(ConfigError, match=r"0\.\.9 or all"):
        run(config(tmp_path, "category=seven", "n=1"))


def test_same_rows_whatever_the_number_of_workers(tmp_path):
    run(config(tmp_path / "one", "category=0", "n=8", "shard_size=8", "workers=1"))
    run(config(tmp_path / "two", "category=0", "n=8", "shard_size=8", "workers=2"))
    a = pq.read_table(tmp_path / "one" / V / "category=0").drop(["solve_ms"]).to_pylist()
    b = pq.read_table(tmp_path / "two" / V / "category=0").drop(["solve_ms"]).to_pylist()
    assert a == b and len(a) == 8
    assert version_rows(tmp_path / "one") == version_rows(tmp_path / "two")  # steering rows too


def test_appending_with_another_config_is_refused(tmp_path):
    run(config(tmp_path, "category=0", "n=4", "shard_size=4", "workers=1"))
    before = sorted(p.name for p in (tmp_path / V / "category=0").iterdir())
    with pytest.raises(ConfigMismatchError) as err:
        run(
            config(
                tmp_path,
                "category=0",
                "n=8",
                "shard_size=4",
                "workers=1",
                "datagen.targets_per_state=2",
                "optimizer.weights.cop=2.0",
            )
        )
    msg = str(err.value)
    assert "datagen.targets_per_state" in msg and "optimizer.weights.cop" in msg
    assert str(tmp_path / V) in msg
    assert sorted(p.name for p in (tmp_path / V / "category=0").iterdir()) == before


def test_a_second_concurrent_run_of_a_category_is_refused(tmp_path):
    """One writer per category and version: a concurrent second run fails at once, names the
    folder, and leaves the first run's files (temporaries included) alone."""
    from datagen.errors import DatasetError

    store = DatasetVersion(tmp_path, V)
    with store.writer(0):
        store.category_dir(0).mkdir(parents=True)
        tmp = store.category_dir(0) / ".part-00000.parquet.999.tmp"
        tmp.write_bytes(b"a live writer's partial shard")
        with pytest.raises(DatasetError) as err:
            run(config(tmp_path, "category=0", "n=4", "shard_size=4", "workers=1"))
        assert "another run" in str(err.value) and str(store.category_dir(0)) in str(err.value)
        assert tmp.exists()
    s = run(config(tmp_path, "category=0", "n=4", "shard_size=4", "workers=1"))
    assert s.rows_total == 4 and not tmp.exists()  # a dead run's temporary is cleaned


def _bound_and_current(version: str, overrides: list[str]) -> tuple[dict, dict]:
    from hydra import compose, initialize_config_dir

    with initialize_config_dir(config_dir=str(CONF), version_base="1.3"):
        cfg = compose("generate", overrides=overrides)
    assert cfg.version == version
    bound = json.loads((ROOT / "datasets" / version / MANIFEST).read_text())["config"]
    return bound, json.loads(json.dumps({"seed": int(cfg.seed), **generator_config(cfg)}))


@pytest.mark.parametrize("stage,version", [("datagen_v4", "v4")])
def test_the_datagen_stages_resume_their_versions(stage, version):
    """`make data` (dvc repro datagen_v4) goes on with the published version: the generator
    config of every run of the stage's command (built, then grown in place) is the one the
    version is bound to."""
    import yaml

    spec = yaml.safe_load((ROOT / "dvc.yaml").read_text())
    cmd = spec["stages"][stage]["cmd"]
    for key, value in spec["vars"][0].items():
        cmd = cmd.replace("${" + key + "}", str(value))
    runs = [part.split("datagen/run.py", 1)[1].split() for part in cmd.split("&&")]
    for overrides in runs:
        bound, current = _bound_and_current(version, overrides)
        assert config_differences(bound, current) == {}, overrides
    if stage == "datagen_v4":  # the last run's n is the version's n
        manifest = json.loads((ROOT / "datasets" / version / MANIFEST).read_text())
        n = int(next(o for o in runs[-1] if o.startswith("n=")).split("=")[1])
        assert min(c["rows"] for c in manifest["categories"].values()) == n


def test_the_default_generator_extends_v4():
    """`python datagen/run.py category=7 n=100000` on a fresh clone goes on with v4: the
    defaults are v4's bound config; the momentum certificate and compiling the solvers bind no
    version (a build without them, or one from before their keys, goes on too); a solver
    change would."""
    import copy

    bound, current = _bound_and_current("v4", ["category=7"])
    assert flatten(current)["optimizer.momentum_certificate"] == "fallback"
    assert config_differences(bound, current) == {}
    for older in ("off", None):  # built with it off, or before the key existed
        other = copy.deepcopy(bound)
        if older is None:
            other["optimizer"].pop("momentum_certificate", None)
        else:
            other["optimizer"]["momentum_certificate"] = older
        assert config_differences(other, current) == {}, older
    # compiled solvers solve bit for bit as v4's uncompiled ones (tests/test_compiled.py)
    _, compiled = _bound_and_current("v4", ["category=7", "optimizer.jit=true"])
    assert flatten(compiled)["optimizer.jit"] is True
    assert config_differences(bound, compiled) == {}
    _, routed = _bound_and_current("v4", ["category=7", "optimizer.ipopt_from_speed=0.2"])
    assert config_differences(bound, routed) == {"optimizer.ipopt_from_speed": (None, 0.2)}


@pytest.mark.parametrize("units", ["scaled", None])
def test_a_shard_of_a_retired_format_is_refused_where_it_is_read(tmp_path, units):
    """Rows labelled with another objective (or not saying which) are refused by the readers,
    naming the shard and the command that builds the current version."""
    from datagen.stats import summarize

    run(config(tmp_path, "category=0", "n=2", "shard_size=2", "workers=1"))
    path = tmp_path / V / "category=0" / "part-00000.parquet"
    t = pq.read_table(path)
    meta = dict(t.schema.metadata)
    bound = json.loads(meta[b"dyncontact.generator_config"])
    if units is None:
        del bound["optimizer"]["objective_units"]
    else:
        bound["optimizer"]["objective_units"] = units
    meta[b"dyncontact.generator_config"] = json.dumps(bound).encode()
    pq.write_table(t.replace_schema_metadata(meta), path)
    with pytest.raises(DatasetError) as err:
        summarize(tmp_path / V)
    assert str(path) in str(err.value) and "make data" in str(err.value)
    assert repr(units) in str(err.value)


def test_a_v3_shard_is_refused_naming_v4_and_make_data(tmp_path):
    """Dataset v3 is retired: its walk predates the moving starts and the held palms walk, and
    its shards are refused where they are read, naming v4 and the command that gets it."""
    from datagen.stats import summarize
    from models.data import load_category

    run(config(tmp_path, "category=0", "n=2", "shard_size=2", "workers=1"))
    path = tmp_path / V / "category=0" / "part-00000.parquet"
    t = pq.read_table(path)
    meta = dict(t.schema.metadata)
    bound = json.loads(meta[b"dyncontact.generator_config"])
    for key in ("start_com_speed", "walk_with_palms", "target_motion"):
        del bound["datagen"][key]
    meta[b"dyncontact.generator_config"] = json.dumps(bound).encode()
    meta[b"dyncontact.version"] = b"v3"
    pq.write_table(t.replace_schema_metadata(meta), path)
    for read in (summarize, lambda d: load_category(d, 0)):
        with pytest.raises(DatasetError) as err:
            read(tmp_path / V)
        msg = str(err.value)
        assert msg.startswith(f"{path}: dataset 'v3' is a retired format")
        assert "start_com_speed" in msg and "the current dataset is v4" in msg
        assert "`make data`" in msg


#: the mechanics below: walks that start at rest, solve at rest and steer at once, on the
#: ground-tilt scenes (tests/test_datagen_v4.py: the moving starts and the held palms walk)
AT_REST = (
    "env=tilted_random",
    "datagen.start_com_speed=[0.0,0.0]",
    "datagen.walk_with_palms=0",
    "datagen.target_motion=0.0",
)


def _unit(category: int, *overrides: str):
    from datagen.unit import UnitTask, run_unit

    cfg = generator_config(config("/unused", f"category={category}", *AT_REST, *overrides))
    return run_unit(UnitTask(category, 0, 0, cfg))


def test_dedupe_keeps_no_two_equal_inputs_in_a_unit():
    """Walks come back to the start stance at rest (add a palm, break it): without dedupe a
    unit solves the same canonical transition again, with it never."""
    from datagen.rows import feature_key

    over = ["datagen.rows_per_unit=24", "datagen.max_solves_per_unit=60"]
    off = _unit(1, *over, "datagen.walk_before_palms=0", "datagen.dedupe=false")
    on = _unit(1, *over, "datagen.walk_before_palms=0")
    keys_on = [feature_key(r["x"]) for r in on.rows]
    assert len(set(keys_on)) == len(keys_on) == 24
    keys_off = [feature_key(r["x"]) for r in off.rows]
    assert len(set(keys_off)) < len(keys_off)  # the duplicates dedupe removes do occur


def test_steer_patience_draws_a_new_scene():
    # walk_before_palms=0: the walk's foot steps do not count as steering
    over = [
        "datagen.rows_per_unit=6",
        "datagen.max_solves_per_unit=30",
        "datagen.walk_before_palms=0",
    ]
    # category 7 needs two palms, i.e. two steering solves: patience 1 redraws after each one
    eager = _unit(7, *over, "datagen.steer_patience=1")
    assert eager.rows == [] and eager.scenes == eager.solves == 30
    patient = _unit(7, *over, "datagen.steer_patience=3")
    assert len(patient.rows) == 6 and all(len(r["stance_effectors"]) == 4 for r in patient.rows)
    assert 1 <= len({r["scene_seed"] for r in patient.rows}) <= patient.scenes


def test_palm_category_reaches_its_stance(tmp_path):
    s = run(
        config(
            tmp_path,
            "category=7",
            "n=4",
            "shard_size=4",
            "workers=1",
            "datagen.max_solves_per_unit=40",
        )
    )
    t = pq.read_table(tmp_path / V / "category=7")
    assert s.rows_total == 4 and t.schema.field("x").type.list_size == 36
    assert all(len(e) == 4 for e in t.column("stance_effectors").to_pylist())
    assert s.solves >= s.rows_new  # steering solves are counted


def test_multirun_sweep_with_the_joblib_launcher(tmp_path):
    """`python datagen/run.py -m category=0,4 hydra/launcher=joblib`: one version, two folders."""
    import subprocess
    import sys

    res = subprocess.run(
        [
            sys.executable,
            "datagen/run.py",
            "-m",
            "category=0,4",
            "hydra/launcher=joblib",
            "hydra.launcher.n_jobs=2",
            f"out_dir={tmp_path}",
            "n=3",
            "shard_size=3",
            "workers=1",
            f"hydra.sweep.dir={tmp_path}/multirun",
            *DATAGEN_SMALL,
        ],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert res.returncode == 0, res.stderr[-2000:]
    manifest = json.loads((tmp_path / V / MANIFEST).read_text())
    own = {k: v["rows"] - v["rows_from_other_runs"] for k, v in manifest["categories"].items()}
    assert {k: n for k, n in own.items() if n} == {"0": 3, "4": 3}
    # two concurrent runs added steering rows to shared folders without clashing
    v = DatasetVersion(tmp_path, V)
    assert sum(x.rows for k in v.categories() for x in v.shards(k)) == manifest["rows"]


def test_fixture_rows_regenerate_exactly_from_their_bound_config():
    """The first work unit of category 3 of the fixture (tests/data/v4), collected again from
    the generator config its shard carries, gives the same rows."""
    from datagen.unit import UnitTask, run_unit

    fixture = DatasetVersion(ROOT / "tests" / "data", "v4")
    shard = next(s for s in fixture.shards(3) if s.source == 3)
    t = pq.read_table(shard.path)
    cfg = read_metadata(t.schema)["config"]
    unit = shard.units[0]
    stored = t.filter(pc.equal(t.column("unit"), unit))
    res = run_unit(UnitTask(3, int(cfg["seed"]), unit, cfg))
    assert len(res.rows) == stored.num_rows == cfg["datagen"]["rows_per_unit"]
    np.testing.assert_array_equal(
        np.array([r["x"] for r in res.rows]), np.array(stored.column("x").to_pylist())
    )

    def labels(values):  # an infeasible row's label is null: NaN here
        return np.array([[np.nan] * 3 if v is None else v for v in values], dtype=float)

    for col in ("com", "com_vel"):
        np.testing.assert_allclose(
            labels([r[col] for r in res.rows]),
            labels(stored.column(col).to_pylist()),
            rtol=0,
            atol=1e-12,
        )
    assert [r["feasible"] for r in res.rows] == stored.column("feasible").to_pylist()


def test_walk_before_palms_starts_palm_transitions_in_motion():
    """Without the walk a palm category's rows start at rest at the scene's start; with it, the
    unit first walks, so its rows start from the moving states the walk reached (as the planner
    meets them)."""
    speeds = {}
    for walk in (0, 8):
        u = _unit(
            1,
            "datagen.rows_per_unit=12",
            "datagen.max_solves_per_unit=60",
            f"datagen.walk_before_palms={walk}",
        )
        assert u.rows and all(r["move_effector"].endswith("palm") for r in u.rows)
        speeds[walk] = [np.linalg.norm(r["com_vel0_world"]) for r in u.rows]
        if walk:  # the walk's foot steps are kept as category-0 rows
            assert len(u.side_rows.get(0, [])) >= 1
    assert max(speeds[0]) < 1e-3 < min(speeds[8])
