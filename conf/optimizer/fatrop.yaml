# CasADi's fatrop (structure-exploiting interior point, stage-wise structure detection).
# Measured about 0.8x Ipopt's median time but a lower converged fraction; see docs/optimizer.md.
defaults:
  - ipopt
  - _self_

solver: fatrop
solver_options:
  fatrop:
    max_iter: 200
