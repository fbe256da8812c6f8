"""One work unit of data generation, crash-safe: the walk of :mod:`datagen.walk` on a task.

How a unit samples its states is :mod:`datagen.walk`'s docstring; the task and result types are
:mod:`datagen.unit`'s. This module keeps the public names of both (``datagen.collect.UnitTask``,
``UnitResult``, ``collect_unit``; ``SamplerConfig``, the ``_target_`` v3's config names).
"""

from __future__ import annotations

from datagen.faults import crash_fault
from datagen.sampler import SamplerConfig
from datagen.unit import UnitResult, UnitTask
from datagen.walk import UnitCollector

__all__ = ["SamplerConfig", "UnitCollector", "UnitResult", "UnitTask", "collect_unit"]


def collect_unit(task: UnitTask) -> UnitResult:
    """Run one unit; deterministic in ``(task.seed, task.category, task.unit)``.

    Never raises an ``Exception``: a unit that crashes comes back without rows, its crash in
    ``faults`` (datagen.faults), so that one bad unit does not stop a run.
    """
    collector = None
    try:
        collector = UnitCollector(task)
        return collector.run()
    except Exception as exc:
        c = collector
        fault = crash_fault(task.unit, exc, c.scene_seed if c else None)
        solves, solve_s = (c.solves, c.solve_s) if c else (0, 0.0)
        return UnitResult(task.unit, [], solves, solve_s, faults=[fault])
