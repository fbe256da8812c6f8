"""Generate one category's labelled transitions into a dataset version (resumable)."""

from __future__ import annotations

import itertools
import time
from collections.abc import Mapping
from dataclasses import dataclass, field

from datagen.collect import UnitResult, UnitTask, collect_unit
from datagen.executor import run_ordered
from datagen.shards import DatasetVersion
from planner.errors import ConfigError
from planner.transitions import FEATURE_DIMS
from planner.transitions.categories import feature_names


@dataclass
class GenerateSummary:
    """What a run did: rows written now and in total, solves, time."""

    category: int
    version_dir: str
    rows_total: int
    rows_new: int = 0
    feasible_new: int = 0
    solves: int = 0
    solve_s: float = 0.0
    wall_s: float = 0.0
    shards_new: list[str] = field(default_factory=list)
    side_rows: dict[int, int] = field(default_factory=dict)  # rows added to other categories

    @property
    def rows_all(self) -> int:
        """Rows this run added to the version, its category's and other categories'."""
        return self.rows_new + sum(self.side_rows.values())

    @property
    def kept_fraction(self) -> float:
        """Fraction of optimizer solves that ended up as dataset rows (any category)."""
        return self.rows_all / self.solves if self.solves else float("nan")

    def lines(self) -> list[str]:
        ms = 1e3 * self.solve_s / self.solves if self.solves else float("nan")
        feas = self.feasible_new / self.rows_new if self.rows_new else float("nan")
        rate = self.rows_new / self.wall_s if self.wall_s else float("nan")
        return [
            f"category {self.category}: {self.rows_total} rows in {self.version_dir}",
            f"  this run: {self.rows_new} rows ({feas:.1%} feasible) in {len(self.shards_new)} "
            f"shards, {self.wall_s:.1f} s, {rate:.1f} rows/s"
            + (
                f"; {self.rows_all} rows with other categories', "
                f"{self.rows_all / self.wall_s:.1f} rows/s"
                if self.side_rows and self.wall_s
                else ""
            ),
            *(
                [
                    "  steering rows kept in other categories: "
                    + ", ".join(f"{k}: {v}" for k, v in sorted(self.side_rows.items()))
                ]
                if self.side_rows
                else []
            ),
            f"  optimizer: {self.solves} solves, {ms:.1f} ms per solve, "
            f"{self.kept_fraction:.1%} of solves kept as rows",
        ]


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
    max_empty_units: int = 200,
    progress: bool = True,
) -> GenerateSummary:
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
        max_empty_units: give up after this many consecutive units yield no row.
        progress: show a progress bar.
    """
    if not 0 <= int(category) <= 9:
        raise ConfigError(f"category must be in 0..9, got {category!r}")
    if n < 0 or shard_size <= 0:
        raise ConfigError(f"need n >= 0 and shard_size > 0, got n={n!r} shard_size={shard_size!r}")
    store = DatasetVersion(out_dir, version)
    bound = {"seed": int(seed), **generator}
    store.check_config(bound)
    run_opts = {"executor": executor, "workers": workers, "ray_address": ray_address}
    with store.writer(category):
        return _collect(store, category, n, shard_size, bound, run_opts, max_empty_units, progress)


def _collect(
    store: DatasetVersion,
    category: int,
    n: int,
    shard_size: int,
    bound: dict,
    run_opts: dict,
    max_empty_units: int,
    progress: bool,
) -> GenerateSummary:
    """The body of :func:`generate`, under the category's writer lock: go on from the first
    work unit that no shard of the category holds."""
    store.clean_temporaries(category)
    # rows other categories' runs left here (their steering solves) do not count toward n
    shards = [s for s in store.shards(category) if s.source == category]
    done = sum(s.rows for s in shards)
    next_unit = max((s.units[1] for s in shards), default=0)
    store.drop_unfinished_side_shards(category, next_unit)
    summary = GenerateSummary(category, str(store.dir), done)
    if done >= n:
        return summary
    cutter = _ShardCutter(store, summary, n, shard_size, bound, next_unit, max_empty_units)
    tasks = (UnitTask(category, bound["seed"], u, bound) for u in itertools.count(next_unit))
    bar = _bar(n, done, category) if progress else None
    t0 = time.perf_counter()
    try:
        for res in run_ordered(collect_unit, tasks, **run_opts):
            taken = cutter.add(res)
            if bar is not None:
                _show_progress(bar, taken, cutter, done)
            if cutter.full():
                cutter.flush(res.unit)
                if summary.rows_total >= n:
                    break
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
        summary: GenerateSummary,
        n: int,
        shard_size: int,
        bound: dict,
        first_unit: int,
        max_empty_units: int,
    ):
        self.store, self.summary, self.bound = store, summary, bound
        self.n, self.shard_size, self.max_empty_units = n, shard_size, max_empty_units
        self.first_unit = first_unit
        self.buffer: list[dict] = []
        self.side: dict[int, list[dict]] = {}  # steering rows of other categories
        self.empty = 0  # consecutive units without a row
        self.feasible_seen = self.side_seen = 0

    def add(self, res: UnitResult) -> int:
        """Take a unit's rows (up to ``n`` in all); returns how many of its own it took."""
        s = self.summary
        s.solves += res.solves
        s.solve_s += res.solve_s
        self.empty = 0 if res.rows else self.empty + 1
        if self.empty >= self.max_empty_units:
            raise ConfigError(
                f"category {s.category}: {self.empty} consecutive work units produced "
                "no row; check the generator config"
            )
        take = res.rows[: self.n - s.rows_total - len(self.buffer)]
        self.buffer.extend(take)
        for j, rows in res.side_rows.items():
            self.side.setdefault(j, []).extend(rows)
            self.side_seen += len(rows)
        self.feasible_seen += sum(r["feasible"] for r in take)
        return len(take)

    def full(self) -> bool:
        rows = self.summary.rows_total + len(self.buffer)
        return len(self.buffer) >= self.shard_size or rows >= self.n

    def flush(self, last_unit: int) -> None:
        """Write the buffered rows of units ``first_unit..last_unit``: other categories' first,
        so that a run stopped before its own shard lands drops them on resume
        (``drop_unfinished_side_shards``) and redoes those units."""
        s, category = self.summary, self.summary.category
        units = (self.first_unit, last_unit + 1)
        for j in sorted(self.side):
            self.store.write_shard(
                j,
                self.side[j],
                input_size=FEATURE_DIMS[j],
                feature_names=feature_names(j),
                config=self.bound,
                units=units,
                source=category,
                manifest=False,
            )
            s.side_rows[j] = s.side_rows.get(j, 0) + len(self.side[j])
        path = self.store.write_shard(
            category,
            self.buffer,
            input_size=FEATURE_DIMS[category],
            feature_names=feature_names(category),
            config=self.bound,
            units=units,
        )
        s.shards_new.append(str(path))
        s.rows_total += len(self.buffer)
        s.rows_new += len(self.buffer)
        s.feasible_new += sum(r["feasible"] for r in self.buffer)
        self.buffer, self.side, self.first_unit = [], {}, last_unit + 1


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
