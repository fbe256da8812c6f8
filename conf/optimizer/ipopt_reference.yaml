# The reference of the fast path's agreement gate (benchmarks/optimizer.py): Ipopt at tol 1e-8,
# every other option as in ipopt.yaml; a reference, not a labeller.
defaults:
  - ipopt
  - _self_

ipopt:
  tol: 1.0e-8
  acceptable_tol: 1.0e-8
  constr_viol_tol: 1.0e-9
  acceptable_constr_viol_tol: 1.0e-9
  max_iter: 300
