"""What a run did, one category's or a whole version's, as the lines ``python datagen/run.py``
prints."""

from __future__ import annotations

from dataclasses import dataclass, field

from datagen.faults import UnitFault, fault_lines


@dataclass
class CategorySummary:
    """What a run of one category did: rows written now and in total, solves, time, faults and
    recovery."""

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
    units: int = 0  # work units this run collected
    faults: list[UnitFault] = field(default_factory=list)  # of the units this run collected
    recovered: list[str] = field(default_factory=list)  # what a killed run left, undone
    lock_line: str | None = None  # a stale writer lock taken over (datagen.lock)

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
            *fault_lines(self.faults, self.units),
            *([self.lock_line] if self.lock_line else []),
            *[f"  recovered: {r}" for r in self.recovered],
        ]


@dataclass
class VersionSummary:
    """What a whole-version run (``category=all``) did."""

    version_dir: str
    n: int
    runs: list[CategorySummary] = field(default_factory=list)
    targets: dict[int, int] = field(default_factory=dict)  # own rows asked of each category
    rows: dict[int, int] = field(default_factory=dict)  # rows per category at the end
    wall_s: float = 0.0

    @property
    def rows_new(self) -> int:
        """Rows this run wrote, in all categories."""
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
