"""Data generation under faults: real runs killed with SIGKILL, concurrent and stale writer locks,
an optimizer that raises or returns NaN, crashing work units, a killed pool worker, corrupt and
invalid shards, bad run configs. Each test prints what it checked (``pytest -s``).

The kill tests run ``datagen/run.py`` as a subprocess, with the worktree's code (PYTHONPATH is
the repository root of this file), on a tiny run: category 0, 48 rows, one 4-row unit per shard.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from datagen.errors import LockHeldError, RunConfigError, ShardError, UnitsLostError, VerifyError
from datagen.layout import MANIFEST, TEMPORARY_GLOBS
from datagen.lock import process_exists
from datagen.run import run
from datagen.shards import DatasetVersion
from datagen.verify import keyed_rows, sha256, verify_version
from tests.conftest import DATAGEN_SMALL, ROOT
from tests.conftest import generate_config as config

V = "v4"  # the default version of conf/generate.yaml
TINY = ("category=0", "n=48", "shard_size=4", "workers=1")
ENV = {**os.environ, "PYTHONPATH": str(ROOT), "OMP_NUM_THREADS": "1"}


def run_cmd(out_dir: Path, *overrides: str) -> list[str]:
    """``python datagen/run.py`` of the tiny run into ``out_dir``."""
    return [
        sys.executable,
        "datagen/run.py",
        f"out_dir={out_dir}",
        *TINY,
        *DATAGEN_SMALL,
        f"hydra.run.dir={out_dir}/hydra",
        *overrides,
    ]


def start(out_dir: Path) -> subprocess.Popen:
    return subprocess.Popen(
        run_cmd(out_dir), cwd=ROOT, env=ENV, stdout=subprocess.PIPE, stderr=subprocess.PIPE
    )


def lock_file(out_dir: Path) -> Path:
    return out_dir / V / ".writer-category=0.lock"


def wait_for_lock(proc: subprocess.Popen, out_dir: Path, timeout: float = 60.0) -> bool:
    """Wait until ``proc`` holds the writer lock; False if it ended first."""
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        if proc.poll() is not None:
            return False
        try:
            if lock_file(out_dir).read_text().split(" ")[0] == str(proc.pid):
                return True
        except (FileNotFoundError, IndexError):
            pass
        time.sleep(0.005)
    raise AssertionError(f"run {proc.pid} did not take the writer lock in {timeout} s")


def temporaries(version_dir: Path) -> list[Path]:
    return [p for pattern in TEMPORARY_GLOBS for p in version_dir.glob(pattern)]


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """The uninterrupted tiny run: its rows by key and its timing [s from its start]: when it
    took the lock, wrote its first shard, ended."""
    out = tmp_path_factory.mktemp("reference")
    t0 = time.monotonic()
    proc = start(out)
    assert wait_for_lock(proc, out)
    lock_s = time.monotonic() - t0
    first = out / V / "category=0" / "part-00000.parquet"
    while proc.poll() is None and not first.exists():
        time.sleep(0.005)
    first_s = time.monotonic() - t0
    _, stderr = proc.communicate(timeout=300)
    total_s = time.monotonic() - t0
    assert proc.returncode == 0, stderr.decode()[-2000:]
    rows = keyed_rows(out / V)
    assert len(rows) == 48 and verify_version(out / V) == []
    return {"dir": out, "rows": rows, "lock_s": lock_s, "first_s": first_s, "total_s": total_s}


def test_sigkill_at_random_moments_then_resume_gives_the_uninterrupted_rows(tmp_path, reference):
    """Six SIGKILLs, one during start-up and five while solving and writing shards, at moments
    drawn from a seeded generator within the uninterrupted run's duration; a last run completes
    the version."""
    rng = np.random.default_rng(17)
    # the time one shard takes (its unit's solves, the write, the manifest): a kill comes within
    # one shard's time after the run wrote its first new one, so five kills cannot complete it
    shard_s = (reference["total_s"] - reference["first_s"]) / 12
    out, v = tmp_path / "killed", tmp_path / "killed" / V
    at, shards, temps, stale = [], [], [], []
    for i in range(6):
        t0 = time.monotonic()
        proc = start(out)
        if i == 0:  # during start-up: before the lock
            time.sleep(rng.uniform(0, reference["lock_s"]))
        else:  # while solving and writing shards
            assert wait_for_lock(proc, out), proc.communicate()[1].decode()[-2000:]
            before = len(list(v.glob("category=0/part-*.parquet")))
            while proc.poll() is None and len(list(v.glob("category=0/part-*.parquet"))) == before:
                time.sleep(0.002)
            time.sleep(rng.uniform(0, shard_s))
        assert proc.poll() is None, "the run ended before its kill"
        proc.send_signal(signal.SIGKILL)
        proc.wait()
        at.append(time.monotonic() - t0)
        shards.append(len(list(v.glob("category=0/part-*.parquet"))))
        temps.append(len(temporaries(v)))
        stale.append(int(bool(shards[-1] and verify_version(v))))
    assert lock_file(out).read_text().startswith(str(proc.pid))  # the last kill's pid
    res = subprocess.run(run_cmd(out), cwd=ROOT, env=ENV, capture_output=True, text=True)
    assert res.returncode == 0, res.stderr[-2000:]
    assert f"took over {lock_file(out)} from pid {proc.pid}" in res.stdout
    rows = keyed_rows(v)
    assert rows == reference["rows"]
    assert temporaries(v) == [] and verify_version(v) == []
    assert lock_file(out).read_text() == ""  # released by the run that completed
    print(
        f"\nSIGKILL x6 at {', '.join(f'{t:.2f}' for t in at)} s (uninterrupted run "
        f"{reference['total_s']:.2f} s, lock at {reference['lock_s']:.2f} s, first shard at "
        f"{reference['first_s']:.2f} s); shards on disk at "
        f"the kills {shards}, temporaries left {temps}, manifest disagreeing {stale}; resumed: "
        f"{len(rows)} rows == the uninterrupted run's by (category, source, unit, index), "
        "manifest agrees, no temporary file, lock released"
    )


def test_a_second_run_fails_at_once_and_a_stale_lock_is_taken_over(tmp_path, reference):
    out = tmp_path / "locked"
    proc = start(out)
    try:
        assert wait_for_lock(proc, out)
        t0 = time.monotonic()
        with pytest.raises(LockHeldError) as err:
            run(config(out, *TINY))
        refused_s = time.monotonic() - t0
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait()
    msg = str(err.value)
    assert str(lock_file(out)) in msg and f"pid {proc.pid}" in msg and refused_s < 5
    assert lock_file(out).read_text().startswith(f"{proc.pid} ")
    assert not process_exists(proc.pid)
    s = run(config(out, *TINY))
    assert f"from pid {proc.pid}" in s.lock_line and "process is gone" in s.lock_line
    assert keyed_rows(out / V) == reference["rows"]
    print(
        f"\nsecond run refused in {refused_s * 1e3:.0f} ms: {msg.splitlines()[0][:120]}...; "
        f"after SIGKILL of pid {proc.pid}:{s.lock_line.split(':', 1)[1]}; {s.rows_new} rows "
        f"added, {s.rows_total} in all == the uninterrupted run's"
    )


def corrupt(version_dir: Path, how: str) -> str:
    """Damage the tiny version as ``how`` says; returns the file at fault."""
    d = version_dir / "category=0"
    if how == "truncated":
        p = d / "part-00003.parquet"
        p.write_bytes(p.read_bytes()[: p.stat().st_size // 2])
    elif how == "altered":  # a valid shard with one label changed
        p = d / "part-00005.parquet"
        t = pq.read_table(p)
        obj = t.column("objective").to_pylist()
        obj[0] = obj[0] * 2 if obj[0] is not None else 1.0
        t = t.set_column(t.column_names.index("objective"), "objective", pa.array(obj))
        pq.write_table(t, p)
    else:  # a copy the manifest does not list
        p = d / "part-00099.parquet"
        shutil.copy(d / "part-00001.parquet", p)
    return str(p.relative_to(version_dir))


def test_truncated_altered_or_extra_shards_are_named_by_verify_and_the_loaders(tmp_path, reference):
    from models.data import load_category

    src = reference["dir"] / V
    named = {}
    for how in ("truncated", "altered", "extra"):
        v = tmp_path / how / V
        shutil.copytree(src, v)
        bad = corrupt(v, how)
        for loader in ("datagen", "models"):
            with pytest.raises((ShardError, VerifyError)) as err:
                if loader == "datagen":
                    DatasetVersion(v.parent, V).shards(0, current=True)
                else:
                    load_category(v, 0)
            assert bad in str(err.value)
        named[how] = next(x for x in str(err.value).splitlines() if bad in x).strip()[:110]
    v = tmp_path / "all" / V
    shutil.copytree(src, v)
    bad = [corrupt(v, how) for how in ("truncated", "altered", "extra")]
    res = subprocess.run(
        [sys.executable, "datagen/stats.py", "--verify", str(v)],
        cwd=ROOT,
        env=ENV,
        capture_output=True,
        text=True,
    )
    assert res.returncode == 1 and all(str(v / b) in res.stderr for b in bad), res.stderr
    from datagen.stats import main

    assert main(["--verify", str(src)]) == 0
    # recovery (datasets/README.md): remove the extra file, the first bad shard and the later
    # ones of its run, then re-run the same command
    (v / bad[2]).unlink()
    for p in sorted(v.glob("category=0/part-*.parquet"))[3:]:
        p.unlink()
    s = run(config(v.parent, *TINY))
    assert keyed_rows(v) == reference["rows"] and verify_version(v) == []
    print("\nthe loaders named: " + "; ".join(f"{k}: {m}" for k, m in named.items()))
    print(f"stats.py --verify: exit 1, stderr:\n{res.stderr.strip()}")
    print(f"recovered: {'; '.join(s.recovered)}; {s.rows_new} rows regenerated == reference")


def test_a_killed_pool_worker_stops_the_run_naming_the_units_and_a_rerun_completes(
    tmp_path, reference
):
    import psutil

    out = tmp_path / "pool"
    caught: list[BaseException] = []

    def target():
        try:
            run(config(out, *TINY[:3], "workers=2"))
        except BaseException as exc:
            caught.append(exc)

    th = threading.Thread(target=target)
    th.start()
    first = out / V / "category=0" / "part-00000.parquet"
    while th.is_alive() and not first.exists():
        time.sleep(0.005)
    workers = [
        p
        for p in psutil.Process().children(recursive=True)
        if "spawn_main" in " ".join(p.cmdline())
    ]
    assert workers, "no pool worker found"
    workers[0].send_signal(signal.SIGKILL)
    th.join(timeout=120)
    assert len(caught) == 1 and isinstance(caught[0], UnitsLostError), caught
    err = caught[0]
    v = out / V
    assert f"work unit {err.failed_unit} was lost" in str(err) and f"{err.first_missing}.." in str(
        err
    )
    have = {k[2] for k in keyed_rows(v)}
    assert have == {k[2] for k in reference["rows"] if k[2] < err.first_missing}
    assert verify_version(v) == []
    s = run(config(out, *TINY))
    assert keyed_rows(v) == reference["rows"]
    print(
        f"\nkilled pool worker pid {workers[0].pid}: {str(err).splitlines()[0]}; shards "
        f"hold units 0..{err.first_missing - 1}, manifest agrees; re-run added {s.rows_new} "
        "rows == the uninterrupted run's"
    )


FAULTS = (
    "optimizer._target_=tests.faults.FaultyOptimizer",
    "+optimizer.fault_period=6",
    "env._target_=tests.faults.crashing_scene",
    "+env.crash_period=4",
)


def test_optimizer_faults_and_crashed_units_are_recorded_and_the_run_goes_on(tmp_path):
    s = run(config(tmp_path, "category=0", "n=24", "shard_size=4", "workers=1", *FAULTS))
    assert s.rows_total == 24
    kinds = {f.kind for f in s.faults}
    errors = {f.error.split(":")[0] for f in s.faults if f.kind == "solve"}
    assert kinds == {"solve", "crash"}
    assert errors == {"raised RuntimeError", "feasible with non-finite objective, com, com_vel"}
    line = next(x for x in s.lines() if x.startswith("  faults:"))
    crashed = {f.unit for f in s.faults if f.kind == "crash"}
    assert f"{len(crashed)} crashed" in line
    v = DatasetVersion(tmp_path, V)
    t = pq.read_table(v.category_dir(0))
    rows = t.to_pylist()
    assert not crashed & {r["unit"] for r in rows}  # a crashed unit left no row

    def problem(r: dict) -> str:  # the world-frame transition of a row or a fault
        return json.dumps([r[k] for k in ("move_effector", "new_pose_world", "com0_world")])

    solved = {problem(r) for r in rows}
    faulted = [problem(f.where) for f in s.faults if f.kind == "solve"]
    assert faulted and not solved & set(faulted)  # which transition: none of them is a row
    assert "exception" not in t.column("status").to_pylist()
    v.shards(0, current=True)  # every label is finite: the loaders accept the version
    manifest = json.loads(v.manifest_path.read_text())
    recorded = [f for sh in manifest["categories"]["0"]["shards"] for f in sh.get("faults", [])]
    assert recorded == [f.to_json() for f in s.faults]
    print(f"\n{len(s.faults)} faults in {s.units} units recorded in the manifest and shards:")
    print("\n".join(s.lines()[3:]))


def reseal(version_dir: Path, file: str) -> None:
    """Update the manifest entry of ``file`` to its new sha256 and rows (a consistent version
    with bad content, as another program could write)."""
    path = version_dir / MANIFEST
    m = json.loads(path.read_text())
    for cat in m["categories"].values():
        for sh in cat["shards"]:
            if sh["file"] == file:
                sh["sha256"] = sha256(version_dir / file)
                sh["rows"] = pq.ParquetFile(version_dir / file).metadata.num_rows
    path.write_text(json.dumps(m))


def _bad_table(t: pa.Table, case: str) -> pa.Table:
    meta = dict(t.schema.metadata)
    if case == "schema version":
        meta[b"dyncontact.schema"] = b"dyncontact.shard/0"
        return t.replace_schema_metadata(meta)
    if case == "input size":
        x = np.stack(t.column("x").to_numpy(zero_copy_only=False))
        x = np.concatenate([x, np.zeros((len(x), 1), np.float32)], axis=1)
        col = pa.FixedSizeListArray.from_arrays(pa.array(x.ravel()), x.shape[1])
        return t.set_column(0, "x", col).replace_schema_metadata(meta)
    if case == "missing column":
        return t.drop(["com_vel"])
    feas = t.column("feasible").to_pylist().index(True)
    name = {"NaN label": "objective", "inf label": "com", "NaN input": "x"}[case]
    vals = t.column(name).to_pylist()
    if name == "objective":
        vals[feas] = float("nan")
    else:
        vals[feas] = [float("inf"), *vals[feas][1:]]
    col = pa.array(vals, type=t.schema.field(name).type)
    return t.set_column(t.column_names.index(name), name, col).replace_schema_metadata(meta)


BAD = {
    "schema version": "dyncontact.schema",
    "input size": "x",
    "missing column": "columns",
    "NaN label": "objective",
    "inf label": "com",
    "NaN input": "x",
}


@pytest.mark.parametrize("case", list(BAD))
def test_an_invalid_shard_is_refused_at_load_naming_it(tmp_path, case):
    from models.data import load_category

    v = tmp_path / V
    shutil.copytree(ROOT / "tests" / "data" / "v4", v)  # the fixture
    file = "category=4/part-00000.parquet"
    pq.write_table(_bad_table(pq.read_table(v / file), case), v / file)
    reseal(v, file)
    msgs = []
    for loader in ("datagen", "models"):
        with pytest.raises(ShardError) as err:
            if loader == "datagen":
                DatasetVersion(tmp_path, V).shards(4, current=True)
            else:
                load_category(v, 4)
        assert err.value.path == v / file and err.value.field == BAD[case]
        msgs.append(str(err.value))
    assert msgs[0] == msgs[1]
    assert verify_version(v) and verify_version(v)[0][0] == file
    print(f"\n{case}: refused by both loaders: {msgs[0]}")


@pytest.mark.parametrize(
    "override, named",
    [
        ("category=seven", "category='seven' is invalid; valid choices: 0..9 or all"),
        ("category=12", "category=12 is invalid; valid choices: 0..9 or all"),
        ("n=0", "n=0 is invalid; rows wanted per category, an integer > 0"),
        ("n=-5", "n=-5 is invalid; rows wanted per category, an integer > 0"),
        ("shard_size=0", "shard_size=0 is invalid"),
        ("executor=spark", "executor='spark' is invalid; valid choices: local, ray"),
        ("workers=0", "workers=0 is invalid"),
    ],
)
def test_a_bad_run_config_names_the_field_value_and_choices(tmp_path, override, named):
    with pytest.raises(RunConfigError) as err:
        run(config(tmp_path, override))
    assert named in str(err.value) and "conf/generate.yaml" in str(err.value)
    assert not (tmp_path / V).exists()  # refused before anything is written
    print(f"\n{override}: {err.value}")


def test_the_command_line_reports_a_bad_config_without_a_traceback(tmp_path):
    res = subprocess.run(
        [sys.executable, "datagen/run.py", f"out_dir={tmp_path}", "n=0"],
        cwd=ROOT,
        env=ENV,
        capture_output=True,
        text=True,
    )
    assert res.returncode == 1 and "Traceback" not in res.stderr
    assert "error: conf/generate.yaml: n=0 is invalid" in res.stderr
    print(f"\npython datagen/run.py n=0: exit 1, {res.stderr.strip()}")
