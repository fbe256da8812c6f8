# Baseline quasi-static planner (paper section VIII): static balance of every stance by an LP with
# the contact wrench cones; no dynamics cost, CoM state ignored.
name: quasi_static
oracle:
  _target_: planner.oracles.make_oracle
  kind: quasi_static
  # edges of each linearised (inner) friction pyramid
  n_edges: 4
  # largest LP slack [body weights] of a balanced stance
  tol: 1.0e-7
# eq. (6): edge cost = d + w_s + w_dyn * d_dyn (d in [m], d_dyn = dyn_scale x objective)
w_s: 3.0
w_dyn: 0.1
# d_dyn = dyn_scale x objective. null: by the oracle's objective units (planner.contact_planner
# DYN_SCALE): 300 for the scaled objective (~300x smaller than the paper's, Fig. 9 mean actual
# objective vs dataset v1), SI_DYN_SCALE for the SI one (models trained on v3); keeps the
# paper's w_s : w_dyn balance
dyn_scale: null
# probability of expanding a random open state (epsilon-greedy ANA*)
epsilon: 0.1
# search budget [s]
time_limit: ${oc.select:time_limit,30}
# stop after this many expansions (null: the time limit alone); machine-independent budget
max_expansions: null
# eq. (7) distance to go: dijkstra (floating box on an SE(2) grid) or euclidean
heuristic: dijkstra
heuristic_options: {resolution: 0.1, yaw_bins: 12}
# weight of a palm in the weighted mean contact position (feet: 1)
palm_weight: 0.5
# duplicate detection grid (paper's code: 0.05 m, 30 deg)
grid_position: 0.05
grid_yaw_deg: 30.0
# most solutions given to the final whole-sequence optimization (null: all, latest first)
max_sequences: null
