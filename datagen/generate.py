"""Generate labelled transitions into a dataset version: one category, or all (resumable).

A category's run holds its writer lock (datagen.lock), first undoes what a killed run left
(:meth:`datagen.shards.DatasetVersion.recover`), then goes on from the first work unit no shard
holds. Units that crashed or had optimizer faults (datagen.faults) are recorded in their shard
and the run goes on; it stops when ``max_crashed_units`` units in a row crash (a broken
config), or when an executor loses a unit (:class:`datagen.errors.UnitsLostError`).

With ``keep_steering`` a run also writes its steering solves as rows of their own categories;
a run of one category cannot count those toward its ``n`` and stay deterministic when runs of
several categories go in parallel. :func:`generate_all` can: it runs the categories one after
another in :data:`ORDER`, and category ``k``'s own target is ``n`` minus the rows the runs
before it left in its folder, the same on every re-run and resume of the same command (runs
after ``k`` may add more, so a category can end with more than ``n``).
"""

from __future__ import annotations

import itertools
import time
from collections.abc import Mapping

from datagen.errors import RunConfigError, TaskLostError, UnitsLostError
from datagen.executor import run_ordered
from datagen.shards import DatasetVersion
from datagen.summary import CategorySummary, VersionSummary
from datagen.unit import UnitResult, UnitTask, run_unit
from planner.errors import ConfigError
from planner.transitions import FEATURE_DIMS
from planner.transitions.categories import feature_names

#: palm-rich categories first: their steering solves (adding palms, moving feet with and without
#: palms) fill the categories that run after them
ORDER = (9, 8, 7, 6, 5, 4, 3, 2, 1, 0)


def generate(
    *,
    category: int,
    n: int,
    seed: int,
    version: str,
    out_dir: str,
    shard_size: int,
    generator: Mapping,
    executor: str = "local",
    workers: int | None = None,
    ray_address: str | None = None,
    ray_max_retries: int = 3,
    max_empty_units: int = 200,
    max_crashed_units: int = 10,
    progress: bool = True,
) -> CategorySummary:
    """Collect ``n`` rows of ``category`` into ``<out_dir>/<version>``, continuing a stopped run.

    Args:
        category: transition category 0..9 (Fig. 3).
        n: total rows wanted in this category of this version.
        seed: base seed; unit ``u`` uses a seed derived from (seed, category, u).
        version: dataset version folder name.
        out_dir: datasets root folder.
        shard_size: rows per shard: a shard closes at the first work-unit boundary at or past
            it, so shards hold whole units (the last one of a run ends at exactly n rows).
        generator: the resolved generator config (robot, optimizer, transitions, env, sampler)
            the version is bound to; work units rebuild their objects from it.
        executor, workers, ray_address: see :func:`datagen.executor.run_ordered`.
        ray_max_retries: its ``max_retries``.
        max_empty_units: give up after this many consecutive units yield no row.
        max_crashed_units: give up after this many consecutive units crash.
        progress: show a progress bar.

    Raises:
        LockHeldError: another live run writes this category of this version.
        UnitsLostError: a worker died with a unit; names the units no shard holds yet.
    """
    if not 0 <= int(category) <= 9:
        raise RunConfigError("category", category, "valid choices: 0..9 or all")
    if n < 0:  # 0 is a whole-version build's target for a category others filled
        raise RunConfigError("n", n, "rows wanted, > 0")
    if shard_size <= 0:
        raise RunConfigError("shard_size", shard_size, "rows per shard, > 0")
    store = DatasetVersion(out_dir, version)
    bound = {"seed": int(seed), **generator}
    store.check_config(bound)
    run_opts = {
        "executor": executor,
        "workers": workers,
        "ray_address": ray_address,
        "max_retries": ray_max_retries,
    }
    limits = (max_empty_units, max_crashed_units)
    with store.writer(category) as lock:
        summary = CategorySummary(category, str(store.dir), 0, lock_line=lock.line())
        summary.recovered = store.recover()
        return _collect(store, summary, n, shard_size, bound, run_opts, limits, progress)


def generate_all(*, n: int, version: str, out_dir: str, **run_kwargs) -> VersionSummary:
    """Generate every category of ``version`` up to ``n`` rows each, in :data:`ORDER`.

    Args:
        n, version, out_dir: as :func:`generate`.
        run_kwargs: the other arguments of :func:`generate` but ``category``.
    """
    store = DatasetVersion(out_dir, version)
    summary = VersionSummary(str(store.dir), int(n))
    t0 = time.perf_counter()
    for k in ORDER:
        others = sum(s.rows for s in store.shards(k) if s.source != k)
        summary.targets[k] = max(0, int(n) - others)
        summary.runs.append(
            generate(
                category=k, n=summary.targets[k], version=version, out_dir=out_dir, **run_kwargs
            )
        )
    summary.wall_s = time.perf_counter() - t0
    summary.rows = {k: sum(s.rows for s in store.shards(k)) for k in store.categories()}
    return summary


def _collect(
    store: DatasetVersion,
    summary: CategorySummary,
    n: int,
    shard_size: int,
    bound: dict,
    run_opts: dict,
    limits: tuple[int, int],
    progress: bool,
) -> CategorySummary:
    """The body of :func:`generate`, under the category's writer lock: go on from the first
    work unit that no shard of the category holds."""
    category = summary.category
    # rows other categories' runs left here (their steering solves) do not count toward n
    shards = [s for s in store.shards(category) if s.source == category]
    done = summary.rows_total = sum(s.rows for s in shards)
    next_unit = max((s.units[1] for s in shards), default=0)
    store.drop_unfinished_side_shards(category, next_unit)
    if done >= n:
        return summary
    cutter = _ShardCutter(store, summary, n, shard_size, bound, next_unit, limits)
    tasks = (UnitTask(category, bound["seed"], u, bound) for u in itertools.count(next_unit))
    bar = _bar(n, done, category) if progress else None
    t0 = time.perf_counter()
    try:
        for res in run_ordered(run_unit, tasks, **run_opts):
            taken = cutter.add(res)
            if bar is not None:
                _show_progress(bar, taken, cutter, done)
            if cutter.full():
                cutter.flush(res.unit)
                if summary.rows_total >= n:
                    break
    except TaskLostError as exc:
        raise UnitsLostError(category, exc.task.unit, cutter.first_unit, exc.cause) from exc
    finally:
        if bar is not None:
            bar.close()
        summary.wall_s = time.perf_counter() - t0
    return summary


class _ShardCutter:
    """Cuts a run's stream of work-unit results into the category's shards.

    Shards hold whole work units; only the run's last unit is cut, at exactly ``n`` rows. The
    steering rows of other categories are written with the category's own shard of the same
    units, just before it.
    """

    def __init__(
        self,
        store: DatasetVersion,
        summary: CategorySummary,
        n: int,
        shard_size: int,
        bound: dict,
        first_unit: int,
        limits: tuple[int, int],
    ):
        self.store, self.summary, self.bound = store, summary, bound
        self.n, self.shard_size = n, shard_size
        self.max_empty_units, self.max_crashed_units = limits
        self.first_unit = first_unit
        self.buffer: list[dict] = []
        self.side: dict[int, list[dict]] = {}  # steering rows of other categories
        self.faults: list[dict] = []  # of the units since first_unit
        self.kernels: set[str] = set()  # BLAS kernels of those units (datagen.blas)
        self.empty = self.crashed = 0  # consecutive units without a row, that crashed
        self.feasible_seen = self.side_seen = 0

    def add(self, res: UnitResult) -> int:
        """Take a unit's rows (up to ``n`` in all); returns how many of its own it took."""
        s = self.summary
        s.solves += res.solves
        s.solve_s += res.solve_s
        s.units += 1
        s.faults += res.faults
        self.faults += [f.to_json() for f in res.faults]
        self.kernels.add(res.blas_kernel)
        self._check_progress(res)
        take = res.rows[: self.n - s.rows_total - len(self.buffer)]
        self.buffer.extend(take)
        for j, rows in res.side_rows.items():
            self.side.setdefault(j, []).extend(rows)
            self.side_seen += len(rows)
        self.feasible_seen += sum(r["feasible"] for r in take)
        return len(take)

    def _check_progress(self, res: UnitResult) -> None:
        """Stop a run that only crashes or yields no row: its config is broken."""
        crash = [f for f in res.faults if f.kind == "crash"]
        self.crashed = self.crashed + 1 if crash else 0
        if self.crashed >= self.max_crashed_units:
            raise ConfigError(
                f"category {self.summary.category}: {self.crashed} consecutive work units "
                f"crashed, the last with {crash[0].line()}; check the generator config"
            )
        self.empty = 0 if res.rows else self.empty + 1
        if self.empty >= self.max_empty_units:
            raise ConfigError(
                f"category {self.summary.category}: {self.empty} consecutive work units produced "
                "no row; check the generator config"
            )

    def full(self) -> bool:
        rows = self.summary.rows_total + len(self.buffer)
        return len(self.buffer) >= self.shard_size or rows >= self.n

    def flush(self, last_unit: int) -> None:
        """Write the buffered rows of units ``first_unit..last_unit``: other categories' first,
        so that a run stopped before its own shard lands drops them on resume
        (``drop_unfinished_side_shards``) and redoes those units."""
        s, category = self.summary, self.summary.category
        units = (self.first_unit, last_unit + 1)
        kernels = ",".join(sorted(self.kernels)) or None
        for j in sorted(self.side):
            self.store.write_shard(
                j,
                self.side[j],
                input_size=FEATURE_DIMS[j],
                feature_names=feature_names(j),
                config=self.bound,
                units=units,
                source=category,
                blas_kernel=kernels,
            )
            s.side_rows[j] = s.side_rows.get(j, 0) + len(self.side[j])
        path = self.store.write_shard(
            category,
            self.buffer,
            input_size=FEATURE_DIMS[category],
            feature_names=feature_names(category),
            config=self.bound,
            units=units,
            faults=self.faults,
            blas_kernel=kernels,
        )
        s.shards_new.append(str(path))
        s.rows_total += len(self.buffer)
        s.rows_new += len(self.buffer)
        s.feasible_new += sum(r["feasible"] for r in self.buffer)
        self.buffer, self.side, self.faults, self.first_unit = [], {}, [], last_unit + 1
        self.kernels = set()


def _show_progress(bar, taken: int, cutter: _ShardCutter, done: int) -> None:
    s = cutter.summary
    bar.update(taken)
    bar.set_postfix(
        feasible=f"{cutter.feasible_seen / max(1, bar.n - done):.0%}",
        kept=f"{(bar.n - done + cutter.side_seen) / max(1, s.solves):.0%}",
        ms_per_solve=f"{1e3 * s.solve_s / max(1, s.solves):.1f}",
        refresh=False,
    )


def _bar(n: int, done: int, category: int):
    from tqdm import tqdm

    return tqdm(
        total=n,
        initial=done,
        unit="row",
        desc=f"category {category}",
        smoothing=0.05,
        dynamic_ncols=True,
    )
