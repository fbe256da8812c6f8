"""Centroidal momentum dynamics optimizer (paper section IV): CasADi + Ipopt, fixed timing.

Public API:
    CentroidalOptimizer(robot, config=None, **overrides): solve_transition, solve_transitions,
        solve_sequence; OptimizerConfig, Weights; TransitionResult, SequenceResult, Trajectory;
    check_trajectory / dynamics_residuals: independent physics check of a trajectory.
"""

from .check import CheckReport, check_trajectory, dynamics_residuals
from .config import INTEGRATION, OBJECTIVE_UNITS, OptimizerConfig, Weights
from .result import ContactWrench, SequenceResult, Trajectory, TransitionResult
from .schedule import Move, OptimizerError, Schedule, apply_move, move_between
from .solver import CentroidalOptimizer
from .trajectory import make_trajectory

__all__ = [
    "INTEGRATION",
    "OBJECTIVE_UNITS",
    "CentroidalOptimizer",
    "CheckReport",
    "ContactWrench",
    "Move",
    "OptimizerConfig",
    "OptimizerError",
    "Schedule",
    "SequenceResult",
    "Trajectory",
    "TransitionResult",
    "Weights",
    "apply_move",
    "check_trajectory",
    "dynamics_residuals",
    "make_trajectory",
    "move_between",
]
