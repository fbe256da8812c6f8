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
    a = pq.read_table(tmp_path / "local" / "v3" / "category=4").drop(["solve_ms"]).to_pylist()
    b = pq.read_table(tmp_path / "ray" / "v3" / "category=4").drop(["solve_ms"]).to_pylist()
    assert a == b
    assert dist.solves > 0 and dist.solve_s > 0
