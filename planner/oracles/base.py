"""The dynamics oracle interface: one batched call per expansion (paper sections VI, VII)."""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass

import numpy as np

from planner.contact import Stance
from planner.transitions.categories import Move


@dataclass
class TransitionBatch:
    """K transitions from one search state.

    Attributes:
        stance: the stance before the moves.
        moves: K moves (effector, new Contact) or (palm, None).
        stances: the K stances after the moves.
        com: CoM position before the moves [m], world frame.
        com_vel: CoM velocity before the moves [m/s], world frame.
        deadline: ``time.perf_counter()`` value after which unevaluated transitions may be
            reported infeasible (keeps the planner's time limit) [s].
    """

    stance: Stance
    moves: list[Move]
    stances: list[Stance]
    com: np.ndarray
    com_vel: np.ndarray
    deadline: float = np.inf

    def __len__(self) -> int:
        return len(self.moves)


@dataclass
class OracleResult:
    """Per-transition answers, arrays of length K.

    Attributes:
        feasible: (K,) bool, the transition is dynamically (or statically) feasible.
        d_dyn: (K,) dynamics cost (optimizer objective; 0 for quasi-static).
        com: (K, 3) CoM position after the transition [m], world frame.
        com_vel: (K, 3) CoM velocity after the transition [m/s], world frame.
    """

    feasible: np.ndarray
    d_dyn: np.ndarray
    com: np.ndarray
    com_vel: np.ndarray

    @classmethod
    def empty(cls, k: int) -> OracleResult:
        return cls(
            np.zeros(k, dtype=bool),
            np.full(k, np.inf),
            np.full((k, 3), np.nan),
            np.full((k, 3), np.nan),
        )


class DynamicsOracle(ABC):
    """Evaluates the dynamics of contact transitions for the planner."""

    #: registry name (``optimizer``, ``quasi_static``, ``learned``)
    name: str = "oracle"
    #: number of transitions evaluated so far
    calls: int = 0
    #: time spent in evaluate [s]
    time_s: float = 0.0

    @abstractmethod
    def evaluate(self, batch: TransitionBatch) -> OracleResult:
        """Feasibility, dynamics cost and CoM state after each transition of ``batch``."""
