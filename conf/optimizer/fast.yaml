# The fast transition path (issue 14; docs/optimizer.md#the-fast-path): fatrop on the declared
# stage structure, Ipopt (ipopt.yaml's options) re-solving the few transitions fatrop stalls on,
# and a reach certificate that rejects transitions no CoM can reach before any solve. Sequences
# (shared builds) are solved by Ipopt. Every other key as in ipopt.yaml.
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
    # converged solves of real planner transitions: median 16 iterations, 95 % within 25;
    # 15 % stall whatever the cap (to 200) and go to the fallback at it
    max_iter: 30
reach_certificate: true
# where a fatrop solve failed, an LP of the linear-momentum dynamics, friction pyramids, reach
# and CoM box (planner.optimizer.momentum) proves most infeasible transitions so in about 4 ms,
# before the Ipopt fallback would run to its cap; off | fallback | first (before any solve)
momentum_certificate: fallback
# transitions starting faster than this [m/s] go to Ipopt directly (after the certificate).
# null: on the planner's real transitions fatrop stalls on most moving starts (0.2 cut the mean
# by 11-14 %), on the synthetic set of benchmarks/optimizer.py it does not (0.2 doubled the
# median), and it changes which solver labels a row, so a dataset version is bound to it
# (docs/optimizer.md)
ipopt_from_speed: null
# every fatrop solve that ends infeasible is re-solved by Ipopt: only Ipopt or the reach
# certificate declares a transition infeasible
fallback: ipopt
# the fallback's (and whole sequences') Ipopt runs to 100 iterations rather than ipopt.yaml's
# 50: at 50 it gave up on 2 of 400 real transitions that the reference solves (feasibility
# agreement 0.995); at 100 on none (1.000), at about 35 ms more per truly infeasible row
ipopt:
  max_iter: 100
