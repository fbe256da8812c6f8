# Search parameters shared by every planner= choice (each includes this file first); the one
# source of planner.contact_planner.PlannerParams' defaults. Not a planner= choice itself.
# eq. (6): edge cost = d + w_s + w_dyn * d_dyn (d in [m], d_dyn = dyn_scale x objective)
w_s: 3.0
w_dyn: 0.1
# d_dyn = dyn_scale x objective: brings the optimizer's SI objective to the paper's magnitude
# (Fig. 9's mean actual objectives), which keeps the paper's balance between w_s and w_dyn d_dyn
dyn_scale: 2.0
# probability of expanding a random open state (epsilon-greedy ANA*)
epsilon: 0.1
# search budget [s]
time_limit: ${oc.select:time_limit,30}
# ANA*'s greedy phase (e(s) infinite for every state) expands the least h + g / greedy_weight
# (null: least h, the paper's greedy search, blind to edge costs until a solution exists)
greedy_weight: null
# null: the greedy phase ends at the first solution, ordered by greedy_weight from the start.
# R: it is the paper's (least h) until the first solution, and goes on ordered by greedy_weight,
# pruned at G, while every solution found costs more than R h(start) (h: a lower bound)
dear_ratio: null
# stop after this many expansions (null: the time limit alone); machine-independent budget
max_expansions: null
# eq. (7) distance to go: dijkstra (floating box on an SE(2) grid) or euclidean
heuristic: dijkstra
heuristic_options: {resolution: 0.1, yaw_bins: 12, interpolate: false}
# weight of a palm in the weighted mean contact position (feet: 1)
palm_weight: 0.5
# duplicate detection grid (paper's code: 0.05 m, 30 deg)
grid_position: 0.05
grid_yaw_deg: 30.0
# most solutions given to the final whole-sequence optimization (null: all, latest first)
max_sequences: null
# once a solution confirms (latest first), confirm this many in all from it back and report the
# cheapest feasible: a late solution the regressor priced too cheap loses to an earlier one
confirm_best_of: 3
