"""Contact transition model (paper section V, Fig. 2) and transition categories (Fig. 3).

Public API:
    StepSet, load_step_set: foot step sets of conf/transitions/.
    FootTransitions: batched foot candidates (projection, footprint, tilt, kinematics).
    PalmTransitions: palm candidates by ray casts from the approximated shoulder.
    TransitionModel: every action of a stance (move a foot, add/move/break a palm).
    categories: the 10 categories of Fig. 3 and their canonical feature vectors.
"""

from planner.transitions.categories import (
    CATEGORIES,
    FEATURE_DIMS,
    classify,
    com_state_to_world,
    encode_batch,
    transition_features,
)
from planner.transitions.foot import FootTransitions, KinematicLimits
from planner.transitions.model import Candidates, TransitionModel
from planner.transitions.palm import PalmDirections, PalmTransitions
from planner.transitions.steps import StepSet, load_step_set

__all__ = [
    "CATEGORIES",
    "FEATURE_DIMS",
    "Candidates",
    "FootTransitions",
    "KinematicLimits",
    "PalmDirections",
    "PalmTransitions",
    "StepSet",
    "TransitionModel",
    "classify",
    "com_state_to_world",
    "encode_batch",
    "load_step_set",
    "transition_features",
]
