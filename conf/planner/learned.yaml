# Learned dynamics (paper section VII): networks predict feasibility, objective and CoM state
# per transition category. Needs model=<bundle folder, registered name or zoo name>.
defaults:
  - search
  - _self_

name: learned
oracle:
  _target_: planner.oracles.make_oracle
  kind: learned
  # classifier probability above which a transition is feasible
  threshold: 0.5
