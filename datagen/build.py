"""``python datagen/run.py category=all n=N``: a whole version, category after category.

With ``keep_steering`` every run also writes its steering solves as rows of their own categories.
A per-category run cannot count those rows toward its ``n`` and stay deterministic when runs of
several categories go in parallel. A whole-version build can, because it runs the categories one
after another in a fixed order (:data:`BUILD_ORDER`). Category ``k``'s own target is ``n`` minus
the rows that the runs before it left in its folder. Those runs are complete by then, so the
target, and hence the rows, are the same on every re-run and resume of the same command. Runs
after ``k`` may add more rows to its folder, so a category can end with more than ``n``.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

from datagen.generate import GenerateSummary, generate
from datagen.shards import DatasetVersion

#: palm-rich categories first: their steering solves (adding palms, moving feet with and without
#: palms) fill the categories that run after them
BUILD_ORDER = (9, 8, 7, 6, 5, 4, 3, 2, 1, 0)


@dataclass
class BuildSummary:
    """What a whole-version build did."""

    version_dir: str
    n: int
    runs: list[GenerateSummary] = field(default_factory=list)
    targets: dict[int, int] = field(default_factory=dict)  # own rows asked of each category
    rows: dict[int, int] = field(default_factory=dict)  # rows per category at the end
    wall_s: float = 0.0

    @property
    def rows_new(self) -> int:
        """Rows this build wrote, in all categories."""
        return sum(r.rows_all for r in self.runs)

    @property
    def solves(self) -> int:
        return sum(r.solves for r in self.runs)

    def lines(self) -> list[str]:
        rate = self.rows_new / self.wall_s if self.wall_s else float("nan")
        out = [
            f"all categories: {sum(self.rows.values())} rows in {self.version_dir} "
            f"(at least {self.n} per category)",
            f"  this build: {self.rows_new} rows, {self.solves} solves, {self.wall_s:.1f} s, "
            f"{rate:.1f} rows/s",
            "  cat   own target   rows",
        ]
        out += [
            f"  {k:>3} {self.targets.get(k, 0):>12} {self.rows.get(k, 0):>6}" for k in range(10)
        ]
        return out


def build_all(*, n: int, version: str, out_dir: str, **run_kwargs) -> BuildSummary:
    """Generate every category of ``version`` up to ``n`` rows each, in :data:`BUILD_ORDER`.

    Args:
        n, version, out_dir: as :func:`datagen.generate.generate`.
        run_kwargs: the other arguments of :func:`datagen.generate.generate` but ``category``
            (seed, shard_size, generator, executor, workers, ray_address, progress).
    """
    store = DatasetVersion(out_dir, version)
    summary = BuildSummary(str(store.dir), int(n))
    t0 = time.perf_counter()
    for k in BUILD_ORDER:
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
