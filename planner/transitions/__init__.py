"""Contact transition model (paper section V, Fig. 2) and transition categories (Fig. 3).

Step sets (:mod:`.steps`), foot candidates (:mod:`.foot`: projection, footprint, tilt,
kinematics), palm candidates by ray casts from the shoulder (:mod:`.palm`), every action of a
stance (:mod:`.model`) and the 10 categories with their canonical features (:mod:`.categories`).
"""

from planner.transitions.categories import (
    FEATURE_DIMS,
    classify,
    com_state_to_world,
    encode_batch,
    transition_features,
)
from planner.transitions.model import TransitionModel
from planner.transitions.steps import load_step_set

__all__ = [
    "FEATURE_DIMS",
    "TransitionModel",
    "classify",
    "com_state_to_world",
    "encode_batch",
    "load_step_set",
    "transition_features",
]
