"""What a work unit of data generation is given and gives back (datagen.collect runs one)."""

from __future__ import annotations

from dataclasses import dataclass, field

from datagen import blas
from datagen.faults import UnitFault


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
