"""Results of the centroidal optimizer: trajectories in physical units, world frame."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from planner.contact import Stance
from planner.robot import EFFECTORS


@dataclass(frozen=True)
class ContactWrench:
    """One contact during one interval.

    Attributes:
        effector: end-effector name.
        position: contact frame origin in the world [m].
        rpy: contact frame orientation [rad].
        force_world: contact force in the world frame [N].
        cop_contact: centre of pressure in the contact frame (x, y) [m].
        torque_n: torque about the contact normal [N m].
        mu: friction coefficient.
    """

    effector: str
    position: np.ndarray
    rpy: np.ndarray
    force_world: np.ndarray
    cop_contact: np.ndarray
    torque_n: float
    mu: float


@dataclass
class Trajectory:
    """Centroidal trajectory over N intervals (knots 0..N), indexed [knot or interval, effector].

    Per-interval effector arrays use ``EFFECTORS`` order and hold NaN where the contact is inactive.

    Attributes:
        times: (N+1,) knot times [s].
        com: (N+1, 3) CoM position, world [m].
        lin_mom: (N+1, 3) linear momentum l, world [kg m/s].
        ang_mom: (N+1, 3) angular momentum k about the CoM, world [kg m^2/s].
        active: (N, 4) bool, contact active on the interval.
        position: (N, 4, 3) contact positions, world [m].
        rpy: (N, 4, 3) contact orientations [rad].
        mu: (N, 4) friction coefficients.
        force: (N, 4, 3) contact forces, world [N].
        cop: (N, 4, 2) CoPs, contact frame [m].
        torque_n: (N, 4) torques about the contact normals [N m].
        knot_position: (N+1, 4, 3) contacts bounding the CoM reach at each knot, world [m] (NaN
            where none; includes the new contact at a transition end).
        heading: (N+1,) mean-feet yaw orienting shoulders and the CoM box [rad].
        box_center: (N+1, 3) CoM box centres, world [m] (NaN where unbounded).
        box_lo: CoM box lower corner, heading frame, relative to the centre [m].
        box_hi: CoM box upper corner [m].
        final_rest: the CoM velocity is constrained to zero at the last knot.
        cop_margin: fraction of the support rectangle the CoP was allowed to use.
        torsion_factor: torsion bound factor (|tau| <= factor * mu * min(l_x, l_y) / 2 * f_n).
        integration: time integration scheme name.
    """

    times: np.ndarray
    com: np.ndarray
    lin_mom: np.ndarray
    ang_mom: np.ndarray
    active: np.ndarray
    position: np.ndarray
    rpy: np.ndarray
    mu: np.ndarray
    force: np.ndarray
    cop: np.ndarray
    torque_n: np.ndarray
    knot_position: np.ndarray
    heading: np.ndarray
    box_center: np.ndarray
    box_lo: tuple[float, float, float]
    box_hi: tuple[float, float, float]
    final_rest: bool
    cop_margin: float
    torsion_factor: float
    integration: str

    @property
    def n_intervals(self) -> int:
        return len(self.times) - 1

    @property
    def dt(self) -> np.ndarray:
        """(N,) interval durations [s]."""
        return np.diff(self.times)

    def contacts(self, interval: int) -> dict[str, ContactWrench]:
        """Active contacts of one interval, effector -> ContactWrench (inactive ones absent)."""
        out = {}
        for j, e in enumerate(EFFECTORS):
            if self.active[interval, j]:
                out[e] = ContactWrench(
                    e,
                    self.position[interval, j],
                    self.rpy[interval, j],
                    self.force[interval, j],
                    self.cop[interval, j],
                    float(self.torque_n[interval, j]),
                    float(self.mu[interval, j]),
                )
        return out

    def to_dict(self) -> dict[str, Any]:
        """Plain lists (JSON-ready); per-interval contacts list only the active ones."""
        steps = []
        for n in range(self.n_intervals):
            steps.append(
                {
                    e: {
                        "position": w.position.tolist(),
                        "rpy": w.rpy.tolist(),
                        "force": w.force_world.tolist(),
                        "cop": w.cop_contact.tolist(),
                        "torque_n": w.torque_n,
                    }
                    for e, w in self.contacts(n).items()
                }
            )
        return {
            "integration": self.integration,
            "times": self.times.tolist(),
            "com": self.com.tolist(),
            "lin_mom": self.lin_mom.tolist(),
            "ang_mom": self.ang_mom.tolist(),
            "contacts": steps,
        }


@dataclass
class TransitionResult:
    """Outcome of one contact transition (or, as SequenceResult, a whole sequence).

    Attributes:
        feasible: solver success and recomputed max violation below the feasibility tolerance.
        objective: optimal objective (``OBJECTIVE_UNITS``, see docs/optimizer.md);
            inf when failed.
        com: final CoM position, world [m].
        com_vel: final CoM velocity, world [m/s].
        status: solver return status (or "invalid_input" / "exception").
        message: human-readable explanation (empty when feasible).
        iterations: solver iterations.
        solve_time_s: wall time of the solver call [s].
        trajectory: the solution (None when no solution vector came back).
        max_violation: largest recomputed constraint violation (scaled), inf when unknown.
        violations: per constraint family, from planner.optimizer.check.
        integration: time integration scheme name.
        warm: the solve was warm started.
        solver: what gave the verdict: the nlpsol plugin ("ipopt", "fatrop"),
            "ipopt_fallback" (fatrop stalled, Ipopt re-solved) or "reach_certificate"
            (proved infeasible before any solve); empty for invalid input.
    """

    feasible: bool
    objective: float
    com: np.ndarray
    com_vel: np.ndarray
    status: str
    message: str
    iterations: int
    solve_time_s: float
    trajectory: Trajectory | None
    max_violation: float
    violations: dict[str, float] = field(default_factory=dict)
    integration: str = "semi_implicit_euler"
    warm: bool = False
    raw: dict[str, Any] | None = field(default=None, repr=False)
    solver: str = ""

    @classmethod
    def failed(cls, status: str, message: str, n_dims: int = 3) -> TransitionResult:
        nan = np.full(n_dims, np.nan)
        return cls(False, float("inf"), nan, nan.copy(), status, message, 0, 0.0, None, np.inf)


@dataclass
class SequenceResult(TransitionResult):
    """Outcome of a whole contact sequence solved as one NLP.

    Attributes:
        stances: the stances of the sequence.
        transition_starts: first knot of each transition (and of the final settle phase).
    """

    stances: list[Stance] = field(default_factory=list)
    transition_starts: list[int] = field(default_factory=list)
