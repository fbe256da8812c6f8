# Optimizer in the loop (paper section VI): the centroidal optimizer on every edge; ground truth
# and the planner the data collection runs. Slow: ~tens of ms per edge.
defaults:
  - search
  - _self_

name: optimizer
oracle:
  _target_: planner.oracles.make_oracle
  kind: optimizer
