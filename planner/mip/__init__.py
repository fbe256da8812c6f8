"""Mixed-integer contact planner (paper section VIII-C, Fig. 7's baseline) solved with SCIP.

Feet only, convex surfaces as integer assignments, point contacts at the whole-sequence
optimizer's fixed timing, the number of contacts given (docs/mip.md). pyscipopt is imported on
the first solve, not here.

Public API:
    plan_mip(env, robot, n_contacts, time_limit_s, seed=0, options=None) -> MipResult;
    confirm(res, optimizer, start_com) -> Confirmation; check_footsteps(env, stances, ...);
    plan_and_confirm(env, robot, optimizer, n_contacts, cap_s, seed, options) -> MipAttempt
    (one trial's solve: Fig. 7's MIP arm, planner/experiments/mip_arm.py);
    MipOptions (conf/mip/default.yaml).
"""

from .attempt import MipAttempt, plan_and_confirm
from .check import Confirmation, FootstepReport, check_footsteps, confirm
from .layout import StepLimits
from .options import MipOptions
from .solve import MipResult, plan_mip, step_limits

__all__ = [
    "Confirmation",
    "FootstepReport",
    "MipAttempt",
    "MipOptions",
    "MipResult",
    "StepLimits",
    "check_footsteps",
    "confirm",
    "plan_and_confirm",
    "plan_mip",
    "step_limits",
]
