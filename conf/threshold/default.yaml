# @package threshold
# each category's feasibility threshold, the planner's operating point, chosen on its
# validation scenes and stored in bundle.json (models/metrics.py ThresholdRule): the threshold
# minimising (1 - feasible passed) + cost_ratio x infeasible passed among those that pass at
# least min_feasible_passed of the feasible validation transitions; a category with fewer than
# min_infeasible infeasible validation rows takes the default (~threshold on the command
# line: store none; the planner then uses 0.5)
min_feasible_passed: 0.92
min_infeasible: 20
cost_ratio: 1.0
default: 0.5
