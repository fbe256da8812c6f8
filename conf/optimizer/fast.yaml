# The commands' optimizer and OptimizerConfig's defaults (docs/optimizer.md#the-fast-path):
# fatrop on the declared stage structure, Ipopt re-solving the transitions fatrop stalls on, and
# certificates that prove transitions infeasible without a solve. Whole sequences are solved by
# Ipopt. Every other key as in ipopt.yaml.
defaults:
  - ipopt
  - _self_

solver: fatrop
solver_options:
  # the stages as built (planner.optimizer.fast.fatrop_structure); auto detects the same
  structure_detection: manual
  fatrop:
    # 1e-5 leaves the final barrier term at about 1e-3 of the smallest objectives (0.01)
    tol: 1.0e-6
    # converged solves of real planner transitions need at most about 25 iterations; those
    # that stall do so whatever the cap, and go to the fallback at it
    max_iter: 30
reach_certificate: true
# where a fatrop solve failed, an LP of the linear-momentum dynamics, friction pyramids, reach
# and CoM box (planner.optimizer.momentum) proves most infeasible transitions so in a few ms,
# before the Ipopt fallback would run to its cap; off | fallback | first (before any solve)
momentum_certificate: fallback
# transitions starting faster than this [m/s] go to Ipopt directly (after the certificate);
# null: never. It changes which solver labels a row, so a dataset version is bound to it
ipopt_from_speed: null
# every fatrop solve that ends infeasible is re-solved by Ipopt: only Ipopt or a certificate
# declares a transition infeasible
fallback: ipopt
# the fallback's (and whole sequences') Ipopt runs to 100 iterations rather than ipopt.yaml's
# 50, at which it gave up on feasible real transitions
ipopt:
  max_iter: 100
