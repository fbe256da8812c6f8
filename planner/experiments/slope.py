"""The slope's friction: the lowest mu at which the learned planner descends ``steep_slope``.

The learned planner runs at the paper's mu (``mu_start``, 0.5) and then at each ``mu_step`` up
the grid until a trial confirms a plan (or ``mu_max``); the quasi-static planner then runs at
that mu. With every contact on one plane the total contact force stays in that plane's friction
cone, so a descent at bounded speed needs mu >= tan(angle) (0.577 at 30 deg): the table gives
that bound beside the measurement, and each trial's outcome with its reason.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from omegaconf import DictConfig

from planner.experiments.configs import seeds
from planner.experiments.trial import Trial
from planner.tables import write_table

COLUMNS = [
    ("mu", "mu", ".2f"),
    ("planner", "planner"),
    ("seed", "seed"),
    ("solutions", "solutions"),
    ("confirmed", "confirmed"),
    ("first_confirmed_s", "first confirmed [s]", ".3g"),
    ("contacts", "contacts"),
    ("actual_objective", "objective"),
    ("message", "outcome"),
]


def _grid(cfg: DictConfig) -> list[float]:
    """The mu grid from ``mu_start`` to ``mu_max`` in ``mu_step``s, rounded to the step."""
    n = round((cfg.mu_max - cfg.mu_start) / cfg.mu_step) + 1
    return [round(float(cfg.mu_start) + i * float(cfg.mu_step), 6) for i in range(n)]


def _at(cfg: DictConfig, planner: str, mu: float) -> list[Trial]:
    return [Trial(str(cfg.scene), s, planner, mu=mu) for s in seeds(cfg)]


def lowest_confirmed(records: list[dict]) -> float | None:
    """The lowest mu of a learned trial with a confirmed plan (None: none yet)."""
    mus = [r["mu"] for r in records if r["planner"] == "learned" and r["confirmed"]]
    return min(mus) if mus else None


def trials(cfg: DictConfig) -> list[Trial]:
    """The first round: the learned planner at ``mu_start``."""
    return _at(cfg, "learned", _grid(cfg)[0])


def more_trials(cfg: DictConfig, records: list[dict]) -> list[Trial]:
    """The next grid point while the learned planner has confirmed nothing, then the
    quasi-static planner at the lowest confirmed mu (the last grid point when none); empty when
    done."""
    found = lowest_confirmed(records)
    if found is None:
        tried = max(r["mu"] for r in records if r["planner"] == "learned")
        later = [m for m in _grid(cfg) if m > tried + 1e-9]
        if later:
            return _at(cfg, "learned", later[0])
        found = _grid(cfg)[-1]
    done = any(r["planner"] == "quasi_static" and r["mu"] == found for r in records)
    return [] if done else _at(cfg, "quasi_static", found)


def report(records: list[dict], cfg: DictConfig, out_dir: Path) -> tuple[str, list[str]]:
    """Write table.md/.csv: one row per trial, in mu order; returns (markdown, files)."""
    rows = [
        {**r, "solutions": len(r.get("solutions") or [])}
        for r in sorted(records, key=lambda r: (r["mu"], r["planner"], r["seed"]))
    ]
    found = lowest_confirmed(records)
    angle = float(cfg.get("angle_deg", 30.0))
    lowest = f"none up to {cfg.mu_max:g}" if found is None else f"{found:.2f}"
    note = (
        f"{cfg.scene}, {cfg.time_limit:g} s search per trial, mu on a {cfg.mu_step:g} grid from "
        f"{cfg.mu_start:g}. Bound: a descent at bounded speed on one {angle:g} deg plane needs "
        f"mu >= tan {angle:g} deg = {np.tan(np.deg2rad(angle)):.3f}. Lowest mu with a confirmed "
        f"learned plan: {lowest}."
    )
    md_path, csv_path, md = write_table(out_dir, "table", rows, COLUMNS, note)
    return md, [str(md_path), str(csv_path)]
