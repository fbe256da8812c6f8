"""Generate one category's labelled transitions into a dataset version (resumable)."""

from __future__ import annotations

import itertools
import time
from collections.abc import Mapping
from dataclasses import dataclass, field

from datagen.collect import UnitResult, UnitTask, collect_unit
from datagen.executor import run_ordered
from datagen.schema import feature_names
from datagen.shards import DatasetVersion
from planner.errors import ConfigError
from planner.transitions import FEATURE_DIMS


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
    """The body of :func:`generate`, under the category's writer lock."""
    store.clean_temporaries(category)
    # rows other categories' runs left here (their steering solves) do not count toward n
    shards = [s for s in store.shards(category) if s.source == category]
    done = sum(s.rows for s in shards)
    next_unit = max((s.units[1] for s in shards), default=0)
    store.drop_unfinished_side_shards(category, next_unit)
    summary = GenerateSummary(category, str(store.dir), done)
    if done >= n:
        return summary
    tasks = (UnitTask(category, bound["seed"], u, bound) for u in itertools.count(next_unit))
    bar = _bar(n, done, category) if progress else None
    t0 = time.perf_counter()
    buffer: list = []
    side: dict[int, list] = {}  # steering rows of other categories, flushed with our shard
    first_unit, empty = next_unit, 0
    feas_seen = side_seen = 0
    try:
        for res in run_ordered(collect_unit, tasks, **run_opts):
            res: UnitResult
            summary.solves += res.solves
            summary.solve_s += res.solve_s
            empty = 0 if res.rows else empty + 1
            if empty >= max_empty_units:
                raise ConfigError(
                    f"category {category}: {empty} consecutive work units produced "
                    "no row; check the generator config"
                )
            # shards hold whole work units; only the run's last unit is cut, at exactly n rows
            need = n - summary.rows_total - len(buffer)
            take = res.rows[:need]
            buffer.extend(take)
            for j, rows in res.side_rows.items():
                side.setdefault(j, []).extend(rows)
                side_seen += len(rows)
            feas_seen += sum(r["feasible"] for r in take)
            if bar is not None:
                bar.update(len(take))
                bar.set_postfix(
                    feasible=f"{feas_seen / max(1, bar.n - done):.0%}",
                    kept=f"{(bar.n - done + side_seen) / max(1, summary.solves):.0%}",
                    ms_per_solve=f"{1e3 * summary.solve_s / max(1, summary.solves):.1f}",
                    refresh=False,
                )
            if len(buffer) >= shard_size or summary.rows_total + len(buffer) >= n:
                units = (first_unit, res.unit + 1)
                # other categories first: a run stopped before its own shard lands drops them
                # on resume (drop_unfinished_side_shards) and redoes those units
                for j in sorted(side):
                    store.write_shard(
                        j,
                        side[j],
                        input_size=FEATURE_DIMS[j],
                        feature_names=feature_names(j),
                        config=bound,
                        units=units,
                        source=category,
                        manifest=False,
                    )
                    summary.side_rows[j] = summary.side_rows.get(j, 0) + len(side[j])
                side = {}
                path = store.write_shard(
                    category,
                    buffer,
                    input_size=res.input_size,
                    feature_names=res.feature_names,
                    config=bound,
                    units=units,
                )
                summary.shards_new.append(str(path))
                summary.rows_total += len(buffer)
                summary.rows_new += len(buffer)
                summary.feasible_new += sum(r["feasible"] for r in buffer)
                buffer, first_unit = [], res.unit + 1
                if summary.rows_total >= n:
                    break
    finally:
        if bar is not None:
            bar.close()
        summary.wall_s = time.perf_counter() - t0
    return summary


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
