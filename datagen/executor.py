"""Run work units locally (a process pool) or on Ray, yielding results in unit order.

Ordered results are what make a dataset independent of the number of workers and of the
executor: shards are cut from the unit stream in unit order, whatever finished first.
"""

from __future__ import annotations

import multiprocessing as mp
import os
from collections import deque
from collections.abc import Callable, Iterable, Iterator
from typing import Any

from planner.errors import UnknownChoiceError

EXECUTORS = ("local", "ray")


def _init_worker() -> None:
    # One BLAS/OpenMP thread per solver process: oversubscription made Ipopt 1.5-2x slower.
    os.environ["OMP_NUM_THREADS"] = "1"


def run_ordered(
    fn: Callable[[Any], Any],
    tasks: Iterable[Any],
    *,
    executor: str = "local",
    workers: int | None = None,
    ray_address: str | None = None,
) -> Iterator[Any]:
    """Apply ``fn`` to every task and yield the results in task order.

    Args:
        fn: a picklable top-level function.
        tasks: picklable task descriptions (consumed lazily, a bounded window ahead).
        executor: ``local`` (process pool; in-process when workers == 1) or ``ray``.
        workers: processes or Ray tasks in flight (default: all cores).
        ray_address: Ray cluster address (``auto`` for an existing cluster); None starts a local
            Ray with ``workers`` CPUs.
    """
    workers = workers or os.cpu_count() or 1
    if executor not in EXECUTORS:
        raise UnknownChoiceError("executor", executor, EXECUTORS)
    if executor == "ray":
        yield from _ray(fn, tasks, workers, ray_address)
    elif workers == 1:
        _init_worker()
        for t in tasks:
            yield fn(t)
    else:
        os.environ["OMP_NUM_THREADS"] = "1"
        ctx = mp.get_context("spawn")
        with ctx.Pool(workers, initializer=_init_worker) as pool:
            yield from pool.imap(fn, tasks, chunksize=1)


def _ray(fn, tasks, workers: int, address: str | None):
    import ray

    started = False
    if not ray.is_initialized():
        kwargs = {
            "include_dashboard": False,
            "log_to_driver": False,
            "runtime_env": {"env_vars": {"OMP_NUM_THREADS": "1"}},
        }
        if address:
            ray.init(address=address, **kwargs)
        else:
            ray.init(num_cpus=workers, **kwargs)
        started = True
    try:
        remote = ray.remote(num_cpus=1)(fn)
        window: deque = deque()
        for t in tasks:
            window.append(remote.remote(t))
            if len(window) >= 2 * workers:
                yield ray.get(window.popleft())
        while window:
            yield ray.get(window.popleft())
    finally:
        if started:
            ray.shutdown()
