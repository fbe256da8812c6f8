# Baseline quasi-static planner (paper section VIII): static balance of every stance by an LP with
# the contact wrench cones; no dynamics cost, CoM state ignored.
defaults:
  - search
  - _self_

name: quasi_static
oracle:
  _target_: planner.oracles.make_oracle
  kind: quasi_static
  # edges of each linearised (inner) friction pyramid
  n_edges: 4
  # largest LP slack [body weights] of a balanced stance
  tol: 1.0e-7
