"""A work unit of data generation: what it is given, what it gives back, and the crash-safe call
that the executors run (:func:`run_unit`); how it explores is :mod:`datagen.walk`."""

from __future__ import annotations

from dataclasses import dataclass, field

from datagen import blas
from datagen.faults import UnitFault, crash_fault
from datagen.walk import Walk


@dataclass(frozen=True)
class UnitTask:
    """One unit's orders: rows of ``category`` from the unit's own seed sequence
    ``(seed, category, unit)``, under the version's generator ``config``."""

    category: int
    seed: int
    unit: int
    config: dict  # the version's bound generator config (plain JSON types)


@dataclass
class UnitResult:
    """What a unit gives back: its rows, every solve counted and the solves' time [s]."""

    unit: int
    rows: list[dict]  # of the task's category
    solves: int
    solve_s: float
    scenes: int = 1  # scenes drawn (steer_patience redraws)
    side_rows: dict[int, list[dict]] = field(default_factory=dict)  # keep_steering rows
    faults: list[UnitFault] = field(default_factory=list)  # solve faults, or the unit's crash
    # the BLAS kernels of the process that computed the rows (datagen.blas), set where it runs
    blas_kernel: str = field(default_factory=lambda: blas.kernel())


def run_unit(task: UnitTask) -> UnitResult:
    """Run one unit; deterministic in ``(task.seed, task.category, task.unit)``.

    Never raises an ``Exception``: a unit that crashes comes back without rows, its crash in
    ``faults`` (datagen.faults), so that one bad unit does not stop a run.
    """
    walk = None
    try:
        walk = Walk(task.category, task.seed, task.unit, task.config)
        walk.run()
        return UnitResult(
            task.unit, walk.rows, walk.solves, walk.solve_s, walk.scenes, walk.side, walk.faults
        )
    except Exception as exc:
        fault = crash_fault(task.unit, exc, walk.scene_seed if walk else None)
        solves, solve_s = (walk.solves, walk.solve_s) if walk else (0, 0.0)
        return UnitResult(task.unit, [], solves, solve_s, faults=[fault])
