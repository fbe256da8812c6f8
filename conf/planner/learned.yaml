# Learned dynamics (paper section VII): networks predict feasibility, objective and CoM state
# per transition category. Needs model=<bundle folder, registered name or zoo name>.
defaults:
  - search
  - _self_

name: learned
oracle:
  _target_: planner.oracles.make_oracle
  kind: learned
  # classifier probability at or above which a transition is feasible. null: each category's
  # threshold stored in the bundle (chosen on validation scenes, models/export.py), 0.5 where
  # the bundle has none; a number overrides them all (with a warning naming the stored ones)
  threshold: null
# the paper's first solution; after one dearer than 30 h(start), h + g / 20 until a cheaper one
# (conf/planner/search.yaml): the regressor prices a step over a tile steeper than the friction
# angle at 10^3-10^4, and a cost-blind first route over one can leave no time to improve on it
# (docs/results.md). planner.dear_ratio=null planner.greedy_weight=null: the paper's search
greedy_weight: 20
dear_ratio: 30
