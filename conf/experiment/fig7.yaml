# @package _global_
# Fig. 7: time to a dynamically feasible contact sequence on rubble_field for the learned, the
# quasi-static and a mixed-integer contact planner given 12, 18 and 24 contacts (planner.mip),
# each solution confirmed by the whole-sequence optimizer, capped at time_limit per trial.
name: fig7
kind: fig7
scene: rubble_field
arms: [learned, quasi_static, mip]
mip_contacts: [12, 18, 24]
# planner.mip.plan_mip's options (null: its defaults)
mip: null
seeds: 20
time_limit: 30
# the learned and quasi-static arms search as in fig8 (conf/evaluate.yaml's plan.overrides)
# Lin et al. ICRA 2019, Fig. 7 (/work/shared/paper.txt): mean, std [s] over rubble-field trials
paper:
  learned: [0.098, 0.037]
  mip_12: [85.93, 56.41]
  mip_18: [33.93, 18.54]
  mip_24: [46.40, 20.30]
