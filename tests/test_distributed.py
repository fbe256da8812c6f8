"""The Ray executor on a real local Ray cluster (2 CPUs) gives the local executor's rows."""

from __future__ import annotations

import pyarrow.parquet as pq
import pytest

from datagen.run import run
from tests.conftest import generate_config as config


@pytest.fixture(scope="session")
def local_ray():
    import ray  # a broken Ray install must fail this test, not skip it

    ray.init(
        num_cpus=2,
        include_dashboard=False,
        log_to_driver=False,
        runtime_env={"env_vars": {"OMP_NUM_THREADS": "1"}},
    )
    yield ray
    ray.shutdown()


def test_ray_rows_equal_local_rows(tmp_path, local_ray):
    assert local_ray.cluster_resources().get("CPU") == 2
    local = run(config(tmp_path / "local", "category=4", "n=6", "shard_size=3", "workers=1"))
    dist = run(
        config(tmp_path / "ray", "category=4", "n=6", "shard_size=3", "executor=ray", "workers=2")
    )
    assert local.rows_total == dist.rows_total == 6
    a = pq.read_table(tmp_path / "local" / "v4" / "category=4").drop(["solve_ms"]).to_pylist()
    b = pq.read_table(tmp_path / "ray" / "v4" / "category=4").drop(["solve_ms"]).to_pylist()
    assert a == b
    assert dist.solves > 0 and dist.solve_s > 0


def ray_workers_running(name: str) -> list:
    """Ray worker processes whose title says they run the task ``name``."""
    import psutil

    out = []
    for p in psutil.process_iter(["cmdline"]):
        cmd = " ".join(p.info["cmdline"] or [])
        if cmd.startswith(f"ray::{name}"):
            out.append(p)
    return out


def run_killing_a_worker(out, *overrides):
    """A Ray run into ``out`` during which one worker running a unit is killed with SIGKILL;
    returns (the run's summary or exception, the killed pid)."""
    import signal
    import threading
    import time

    result: list = []

    def target():
        try:
            result.append(run(config(out, *overrides)))
        except Exception as exc:
            result.append(exc)

    t0 = time.monotonic()  # units an earlier run queued beyond its rows may still be running
    while ray_workers_running("run_unit") and time.monotonic() - t0 < 60:
        time.sleep(0.05)
    th = threading.Thread(target=target)
    th.start()
    killed = None
    while th.is_alive() and killed is None:
        running = ray_workers_running("run_unit")
        if running:
            running[0].send_signal(signal.SIGKILL)
            killed = running[0].pid
        time.sleep(0.01)
    th.join(timeout=300)
    assert killed is not None, "no Ray worker ran run_unit"
    return result[0], killed


# each scene takes a second to draw, so the worker killed while it runs run_unit is mid-unit
# (without it the kill could land as the unit returns, and nothing would be lost)
RAY_RUN = (
    "category=4",
    "n=6",
    "shard_size=3",
    "executor=ray",
    "workers=2",
    "env._target_=tests.faults.slow_scene",
    "+env.delay_s=1.0",
)


def test_a_killed_ray_worker_is_retried_or_the_run_names_the_lost_units(tmp_path, local_ray):
    """A worker killed mid-unit: Ray runs the unit again and the rows are the local run's; with
    no retries the run stops naming the lost units, and a re-run completes them."""
    from datagen.errors import UnitsLostError
    from datagen.verify import keyed_rows, verify_version

    run(config(tmp_path / "local", "category=4", "n=6", "shard_size=3", "workers=1"))
    want = keyed_rows(tmp_path / "local" / "v4")
    summary, pid = run_killing_a_worker(tmp_path / "retried", *RAY_RUN)
    assert summary.rows_total == 6 and keyed_rows(tmp_path / "retried" / "v4") == want
    print(f"\nkilled Ray worker pid {pid} running run_unit: retried, rows == local run's")
    out = tmp_path / "no_retries"
    err, pid = run_killing_a_worker(out, *RAY_RUN, "ray.max_retries=0")
    assert isinstance(err, UnitsLostError), err
    assert f"work unit {err.failed_unit} was lost" in str(err) and "Re-run" in str(err)
    assert verify_version(out / "v4") == []
    again = run(config(out, *RAY_RUN))
    assert keyed_rows(out / "v4") == want
    print(
        f"killed Ray worker pid {pid} with ray.max_retries=0: {str(err).splitlines()[0]}; "
        f"re-run added {again.rows_new} rows, the version == local run's"
    )
