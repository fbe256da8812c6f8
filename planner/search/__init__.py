"""Anytime search (paper section V): states, ANA* with epsilon-greedy, heuristics.

Public API:
    SearchState, StateGrid: search state and its duplicate-detection discretisation.
    AnaStar, SearchProblem, Solution, SearchResult: the anytime search.
    DijkstraHeuristic, EuclideanHeuristic, make_heuristic: eq. (7) heuristics.
"""

from planner.search.ana_star import AnaStar, SearchContext, SearchProblem, SearchResult, Solution
from planner.search.heuristic import DijkstraHeuristic, EuclideanHeuristic, make_heuristic
from planner.search.state import SearchState, StateGrid

__all__ = [
    "AnaStar",
    "DijkstraHeuristic",
    "EuclideanHeuristic",
    "SearchContext",
    "SearchProblem",
    "SearchResult",
    "SearchState",
    "Solution",
    "StateGrid",
    "make_heuristic",
]
