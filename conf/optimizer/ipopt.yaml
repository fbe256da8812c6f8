# Centroidal momentum optimizer (paper section IV), CasADi + Ipopt alone. Instantiate with the
# robot:
#   opt = hydra.utils.instantiate(cfg.optimizer, robot=hydra.utils.instantiate(cfg.robot))
# Every key below is a field of planner.optimizer.OptimizerConfig; its defaults are fast.yaml's,
# which is this file with the fast path's keys over it (see docs/optimizer.md).
_target_: planner.optimizer.CentroidalOptimizer
_convert_: all
# time step [s]; a transition = 2 phases of steps_per_phase intervals (1 s each)
dt: 0.2
steps_per_phase: 5
# whole sequences end with this many intervals in the last stance and zero CoM velocity
settle_steps: 5
# objective weights: momenta, rates and torques in SI units, forces in body weights (the paper's
# optimizer; planner.optimizer.OBJECTIVE_UNITS)
weights:
  lin_mom: 0.2
  lin_mom_rate: 0.01
  ang_mom: 1.0
  ang_mom_rate: 0.3
  force: 0.01
  torque: 1.0
  lateral_force: 10.0
  cop: 1.0
# final-CoM box [m] in the final feet's heading frame, relative to mean feet + [0, 0, com_height]
final_com_lo: [-0.25, -0.15, -0.10]
final_com_hi: [0.25, 0.15, 0.10]
# in sequences, also bound the CoM at the end of every transition
box_every_transition: true
# fraction of the support rectangle the CoP may use
cop_margin: 1.0
# |tau_n| <= torsion_factor * mu * min(length, width) / 2 * f_n
torsion_factor: 0.6
# largest recomputed constraint violation of a feasible result (planner.optimizer.check)
feasibility_tol: 1.0e-3
# auto: one NLP per contact structure up to per_structure_max_intervals (transitions), beyond
# that whole sequences are composed per contact pattern; shared (all contacts on every interval,
# inactive ones fixed at zero) | per_structure force one or the other
structure: auto
per_structure_max_intervals: 10
solver: ipopt
# Ipopt options; an override of some (optimizer.ipopt.tol=...) keeps the rest
ipopt:
  tol: 1.0e-4
  acceptable_tol: 1.0e-3
  acceptable_iter: 5
  constr_viol_tol: 1.0e-7
  acceptable_constr_viol_tol: 1.0e-7
  max_iter: 50
  mu_strategy: adaptive
  hessian_approximation: exact
  fixed_variable_treatment: make_parameter
  print_level: 0
  sb: "yes"
# compile the per-structure NLPs' functions with the system C compiler (gcc, or $CC) and keep the
# compiled solvers on disk: false | true ($DYNCONTACT_JIT_CACHE, else ~/.cache/dyncontact/
# casadi-jit) | a directory. Same answers bit for bit; each NLP compiles once per machine
# (8-20 s), later processes load it in about 30 ms (planner/optimizer/compiled.py)
jit: false
# the fast path's keys (fast.yaml), off: Ipopt alone labels every transition
solver_options: {}
reach_certificate: false
momentum_certificate: "off"
ipopt_from_speed: null
fallback: none
