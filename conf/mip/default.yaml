# Mixed-integer contact planner (Fig. 7's baseline; docs/mip.md): feet only, point
# contacts at the whole-sequence optimizer's fixed timing, solved with SCIP (pyscipopt).
# Every key is a field of planner.mip.MipOptions; plan_mip(..., options={...}) overrides them
# (a composed node may be passed as is, or instantiated: hydra.utils.instantiate(cfg.mip)).
_target_: planner.mip.MipOptions

# foot that makes the first step (the feet then alternate)
first_foot: left_foot
# transition model whose step set bounds consecutive feet (conf/transitions/<name>.yaml): the
# MIP keeps the step set's bounding box (dx, dy) at zero relative yaw, and its kinematics
# (max_step_height, foot_margin, min_move)
transitions: paper60
# keep the whole foot rectangle inside its polygon (exact at fixed yaw, linear); false: the
# point contact (foot centre) only, as the paper's simplified model
footprint: false
# largest force component of one contact [body weights]; also sizes the friction big-M
force_max: 2.5
# sides of the regular polygon inscribed in the goal disc (the MIP's goal region is linear)
goal_sides: 8
# cost: sum of squared foot displacements [m^2] and of squared linear momentum rates
# [(body weights)^2 s]; "quadratic" (convex MIQP) or "l1" (the same terms as absolute values:
# a MILP)
cost: l1
step_weight: 1.0
rate_weight: 0.1
# CoM reach bound |c - p| <= leg_reach max at the knots: "quadratic" (a convex second-order
# constraint, exact) or "box" (an inscribed box; a MILP with cost l1)
reach: quadratic
# SCIP: relative gap at which the search stops (0: prove optimality), and a cap on the number
# of improving solutions (0: none; 1: stop at the first solution)
gap: 0.05
solutions: 0
# SCIP emphasis: default | feasibility | optimality | easycip ...
emphasis: default
# one thread (the machine has 2 cores shared by several jobs); SCIP is single-threaded anyway
threads: 1
# print SCIP's log
verbose: false
