"""Faults inside a work unit: solves the optimizer could not label, and units that crashed.

A *solve fault* is an optimizer call that raised, that reported an internal failure (status
``exception`` or ``invalid_input``: no answer about the transition), or that claimed feasibility
with a non-finite objective, CoM or CoM velocity. Such a solve is no label: the unit keeps no row
of it, does not expand its child state, and walks on. A *unit crash* is an exception escaping the
unit's exploration (scene generator, transition model, row building): the unit keeps no row at
all and the run goes on with the next unit.

Both are recorded as :class:`UnitFault`: in the shard that holds the unit (Parquet metadata
``dyncontact.faults``, and the manifest's shard entry) and in the run's summary. Ordinary
infeasible solves (Ipopt did not converge, constraints violated) are labels, not faults.
"""

from __future__ import annotations

import traceback
from collections.abc import Iterable
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from planner.optimizer.result import TransitionResult

#: optimizer statuses that say nothing about the transition (planner.optimizer.solver)
FAULT_STATUSES = ("exception", "invalid_input")


@dataclass(frozen=True)
class UnitFault:
    """One fault of one work unit.

    Attributes:
        unit: the work unit.
        kind: ``solve`` (one optimizer call, see the module doc) or ``crash`` (the whole unit).
        error: what went wrong, e.g. ``raised RuntimeError: ...``.
        where: for a solve, the transition (stance effectors, moved effector, new pose [m, rad],
            initial CoM [m] and velocity [m/s], world frame, scene seed); for a crash, the scene
            seed and the innermost frame of the traceback.
    """

    unit: int
    kind: str
    error: str
    where: dict

    def to_json(self) -> dict:
        return asdict(self)

    def line(self) -> str:
        if self.kind == "solve":
            w = self.where
            what = f"solve of {w['move_effector']} from {'+'.join(w['stance_effectors'])}"
        else:
            what = f"crash at {self.where.get('frame', '?')}"
        return f"unit {self.unit}: {what}: {self.error}"


def checked_solve(opt, stance, move, com, com_vel) -> tuple[TransitionResult, str | None]:
    """``opt.solve_transition`` that never raises: (result, None), or (an infeasible result,
    the fault) when the call is a solve fault (see the module doc)."""
    try:
        res = opt.solve_transition(stance, move, com, com_vel)
    except Exception as exc:  # the optimizer's own guard failed: still no label
        err = f"raised {type(exc).__name__}: {exc}"
        return TransitionResult.failed("exception", err), err
    if res.status in FAULT_STATUSES:
        return res, f"status {res.status}: {res.message}"
    if res.feasible:
        labels = {"objective": res.objective, "com": res.com, "com_vel": res.com_vel}
        bad = [k for k, v in labels.items() if not np.all(np.isfinite(np.asarray(v, float)))]
        if bad:
            return res, f"feasible with non-finite {', '.join(bad)}"
    return res, None


def transition_of(stance, move, com0, com_vel0, scene_seed: int) -> dict[str, Any]:
    """The world-frame problem of a solve, as the fault record names it."""
    effector, new = move
    return {
        "stance_effectors": list(stance.effectors),
        "move_effector": effector,
        "new_pose_world": None if new is None else new.pose6().tolist(),
        "com0_world": np.asarray(com0, float).tolist(),
        "com_vel0_world": np.asarray(com_vel0, float).tolist(),
        "scene_seed": int(scene_seed),
    }


def crash_fault(unit: int, exc: BaseException, scene_seed: int | None) -> UnitFault:
    """The record of an exception that escaped a unit."""
    frames = traceback.extract_tb(exc.__traceback__)
    # the deepest frame of the project's code says more than one inside a library (Hydra's)
    ours = [f for f in frames if "site-packages" not in f.filename] or frames
    frame = f"{ours[-1].filename}:{ours[-1].lineno} in {ours[-1].name}" if ours else "?"
    error = " ".join(f"{type(exc).__name__}: {exc}".split())
    return UnitFault(unit, "crash", error, {"scene_seed": scene_seed, "frame": frame})


def fault_lines(faults: Iterable[UnitFault], units: int, show: int = 5) -> list[str]:
    """Summary lines: how many units had solve faults or crashed, and the first few faults."""
    faults = list(faults)
    if not faults:
        return [f"  faults: none in {units} units"]
    solve_units = {f.unit for f in faults if f.kind == "solve"}
    crashed = {f.unit for f in faults if f.kind == "crash"}
    n_solve = sum(f.kind == "solve" for f in faults)
    out = [
        f"  faults: {len(solve_units | crashed)} of {units} units: {len(solve_units)} with "
        f"{n_solve} optimizer faults (no row kept of them), {len(crashed)} crashed (no rows); "
        "recorded in the shards' dyncontact.faults and the manifest"
    ]
    out += [f"    {f.line()}" for f in faults[:show]]
    if len(faults) > show:
        out.append(f"    ... and {len(faults) - show} more")
    return out
