"""Run work units locally (a process pool) or on Ray, yielding results in unit order.

Ordered results are what make a dataset independent of the number of workers and of the
executor: shards are cut from the unit stream in unit order, whatever finished first.

A worker that dies (killed, out of memory, a segfault in a native library) loses its task. Ray
runs the task again on another worker, up to ``max_retries`` times, and the rows are the same,
since a unit is a function of its seed. The local pool cannot retry: it stops with
:class:`datagen.errors.TaskLostError` naming the task, instead of waiting forever for a result
that will not come; every result yielded before stays valid, so a re-run resumes after them.
"""

from __future__ import annotations

import multiprocessing as mp
import os
from collections import deque
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from typing import Any

from datagen.errors import TaskLostError
from planner.errors import UnknownChoiceError

EXECUTORS = ("local", "ray")
#: Ray's default: a task whose worker died runs again up to this many times
RAY_MAX_RETRIES = 3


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
    max_retries: int = RAY_MAX_RETRIES,
) -> Iterator[Any]:
    """Apply ``fn`` to every task and yield the results in task order.

    Args:
        fn: a picklable top-level function.
        tasks: picklable task descriptions (consumed lazily, a bounded window ahead).
        executor: ``local`` (process pool; in-process when workers == 1) or ``ray``.
        workers: processes or Ray tasks in flight (default: all cores).
        ray_address: Ray cluster address (``auto`` for an existing cluster); None starts a local
            Ray with ``workers`` CPUs.
        max_retries: Ray only: runs of a task again after its worker died.

    Raises:
        TaskLostError: a worker died with its task (Ray: on every try); names the task.
    """
    workers = workers or os.cpu_count() or 1
    if executor not in EXECUTORS:
        raise UnknownChoiceError("executor", executor, EXECUTORS)
    if executor == "ray":
        yield from _ray(fn, tasks, workers, ray_address, max_retries)
    elif workers == 1:
        _init_worker()
        for t in tasks:
            yield fn(t)
    else:
        yield from _pool(fn, tasks, workers)


def _pool(fn, tasks, workers: int):
    os.environ["OMP_NUM_THREADS"] = "1"
    ctx = mp.get_context("spawn")
    pool = ProcessPoolExecutor(workers, mp_context=ctx, initializer=_init_worker)
    window: deque = deque()
    task = None
    try:
        for task in tasks:
            window.append((task, pool.submit(fn, task)))
            if len(window) >= 2 * workers:
                yield window[0][1].result()
                window.popleft()
        while window:
            yield window[0][1].result()
            window.popleft()
    except BrokenProcessPool as exc:  # from a result or from submitting to the broken pool
        lost = window[0][0] if window else task
        raise TaskLostError(lost, f"a local worker process died ({exc})") from exc
    finally:
        # a run that has its rows stops here: drop the units queued beyond them
        pool.shutdown(wait=True, cancel_futures=True)


def _ray(fn, tasks, workers: int, address: str | None, max_retries: int):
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
    # fn never raises on purpose (a crashed unit is a result): only lost workers are retried
    remote = ray.remote(num_cpus=1, max_retries=int(max_retries), retry_exceptions=False)(fn)
    window: deque = deque()
    try:
        for t in tasks:
            window.append((t, remote.remote(t)))
            if len(window) >= 2 * workers:
                yield _ray_result(ray, *window.popleft(), max_retries)
        while window:
            yield _ray_result(ray, *window.popleft(), max_retries)
    finally:
        for _, ref in window:
            ray.cancel(ref)  # queued units beyond the rows needed; running ones finish
        if started:
            ray.shutdown()


def _ray_result(ray, task, ref, max_retries: int):
    try:
        return ray.get(ref)
    except ray.exceptions.RayError as exc:
        cause = f"Ray: {type(exc).__name__} after {max_retries} retries ({str(exc)[:300]})"
        raise TaskLostError(task, cause) from exc
