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
