# CasADi's fatrop (structure-exploiting interior point, stage-wise structure detection).
# fatrop alone at tol 1e-4: its labels miss the agreement gate on small objectives and it stalls
# on some transitions; fast.yaml is the form that keeps Ipopt's labels (docs/optimizer.md).
defaults:
  - ipopt
  - _self_

solver: fatrop
solver_options:
  fatrop:
    max_iter: 200
