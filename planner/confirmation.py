"""The plan's confirmation: which of the search's solutions the whole-sequence optimizer confirms,
and which one is reported (:meth:`planner.contact_planner.ContactPlanner.optimize`).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass

import numpy as np

from planner.search.ana_star import SearchResult
from planner.search.state import SearchState


@dataclass
class PlanResult:
    """Everything the plan file reports.

    Attributes:
        search: the ANA* result (improving solutions with their times).
        sequence: the SequenceResult of the chosen solution (None when none was optimized).
        chosen: index in ``search.solutions`` of the chosen solution (None without solutions).
        tested_sequences: number of whole-sequence optimizations run (Fig. 8 column 3).
        dynamics_s: wall time of those optimizations, builds included [s].
        message: human-readable outcome.
    """

    search: SearchResult
    sequence: object | None = None
    chosen: int | None = None
    tested_sequences: int = 0
    dynamics_s: float = 0.0
    message: str = ""

    @property
    def planning_success(self) -> bool:
        return bool(self.search.solutions)

    @property
    def dynamics_feasible(self) -> bool:
        return bool(self.sequence is not None and self.sequence.feasible)

    @property
    def success(self) -> bool:
        return self.planning_success and self.dynamics_feasible

    def path(self) -> list[SearchState]:
        if self.chosen is None:
            return []
        return self.search.solutions[self.chosen].state.path()


def cheapest_confirmed(
    order: Iterable[int], outcome: Callable[[int], tuple[bool, float] | None], best_of: int
) -> tuple[int | None, list[int]]:
    """The reported plan's choice: solutions confirmed in ``order`` (latest first) until one is
    feasible and ``best_of - 1`` more; the feasible one of least objective wins.

    Args:
        order: solution indices in the order they are confirmed.
        outcome: index -> (feasible, objective), or None to stop before that index.
        best_of: confirmations from the first feasible one on, itself included.

    Returns:
        (the chosen index, None when none is feasible; the indices confirmed, in order).
    """
    chosen, best, left, tried = None, np.inf, None, []
    for i in order:
        got = outcome(i)
        if got is None:
            break
        tried.append(i)
        feasible, objective = got
        if feasible and objective < best:
            chosen, best = i, objective
        if feasible and left is None:
            left = best_of
        if left is not None:
            left -= 1
            if left <= 0:
                break
    return chosen, tried
