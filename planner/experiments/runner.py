"""Run an experiment's trials: resume from the records store, parallel workers, progress.

Trials that already have a finished record are skipped. The others run in ``workers`` spawned
processes (one thread each: ``OMP_NUM_THREADS=1``, as Ipopt oversubscribed on a small machine is
1.5-2x slower) or in this process when ``workers`` is 1; each record is written as soon as its
trial ends, so an interrupted run loses only the trials in flight.
"""

from __future__ import annotations

import os
import sys
import time
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from multiprocessing import get_context
from pathlib import Path

from planner.errors import ConfigError
from planner.experiments.records import read_record, record_path, write_record
from planner.experiments.trial import run_job


def _clock(s: float) -> str:
    s = round(s)
    if s >= 3600:
        return f"{s // 3600}:{s // 60 % 60:02d}:{s % 60:02d}"
    return f"{s // 60}:{s % 60:02d}"


class Progress:
    """One line per finished trial: done/total, elapsed, ETA (from this run's mean trial rate)."""

    def __init__(self, total: int, skipped: int, out: Callable[[str], None] | None = None):
        self.total, self.done, self.ran = total, skipped, 0
        self.t0 = time.perf_counter()
        self.out = out or (lambda line: print(line, file=sys.stderr, flush=True))
        if skipped:
            self.out(f"resuming: {skipped}/{total} trials already recorded")

    def __call__(self, rec: dict) -> None:
        self.done += 1
        self.ran += 1
        el = time.perf_counter() - self.t0
        eta = el / self.ran * (self.total - self.done)
        t = rec.get("first_confirmed_s")
        what = "confirmed at " + (f"{t:.2f} s" if t is not None else "- (failure)")
        self.out(
            f"[{self.done}/{self.total}] {rec['name']}: {what}; elapsed {_clock(el)}, "
            f"ETA {_clock(eta)}"
        )


def pending(jobs: Sequence[dict], out_dir: str | Path) -> list[dict]:
    """The jobs without a finished record under ``out_dir``."""
    return [j for j in jobs if read_record(record_path(out_dir, j["name"])) is None]


def run_jobs(
    jobs: Sequence[dict],
    out_dir: str | Path,
    workers: int = 1,
    progress: Callable[[str], None] | None = None,
) -> dict:
    """Run the jobs that have no record yet and write their records.

    Args:
        jobs: trial jobs (:func:`planner.experiments.trial.run_job`), each with a ``name``.
        out_dir: the experiment's folder (records under ``trials/``).
        workers: processes (1: this process).
        progress: a line printer (default: stderr).

    Returns:
        ``{"ran": n, "skipped": m}``.
    """
    if not (isinstance(workers, int) and workers >= 1):
        raise ConfigError(f"workers must be a positive integer, got {workers!r}")
    todo = pending(jobs, out_dir)
    prog = Progress(len(jobs), len(jobs) - len(todo), progress)

    def done(rec: dict) -> None:
        write_record(record_path(out_dir, rec["name"]), rec)
        prog(rec)

    if workers == 1 or len(todo) <= 1:
        for job in todo:
            done(run_job(job))
    else:
        _run_pool(todo, workers, done)
    return {"ran": len(todo), "skipped": len(jobs) - len(todo)}


def _run_pool(todo: Sequence[dict], workers: int, done: Callable[[dict], None]) -> None:
    # spawned children inherit the environment at their start: one BLAS/OpenMP thread each
    saved = os.environ.get("OMP_NUM_THREADS")
    os.environ["OMP_NUM_THREADS"] = "1"
    try:
        with ProcessPoolExecutor(min(workers, len(todo)), mp_context=get_context("spawn")) as ex:
            futures = [ex.submit(run_job, job) for job in todo]
            try:
                for fut in as_completed(futures):
                    done(fut.result())
            except BaseException:  # a failing trial or ^C: start no more, keep what is written
                for fut in futures:
                    fut.cancel()
                raise
    finally:
        if saved is None:
            os.environ.pop("OMP_NUM_THREADS", None)
        else:
            os.environ["OMP_NUM_THREADS"] = saved
