# Tighter Ipopt tolerances and a higher iteration cap (about 1.5x slower; for reference
# solutions and final plans). Everything else as in ipopt.yaml.
defaults:
  - ipopt
  - _self_

ipopt:
  tol: 1.0e-6
  acceptable_tol: 1.0e-5
  constr_viol_tol: 1.0e-9
  acceptable_constr_viol_tol: 1.0e-8
  max_iter: 150
feasibility_tol: 1.0e-4
