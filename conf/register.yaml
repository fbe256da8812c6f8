# python models/register.py name=cdyn-v4-resmlp arch=resmlp [data=datasets/v4 alias=champion]
# Bundles the classifier and regressor of every category from training runs into one registered
# model version. runs: {category: run_id} picks runs by hand; otherwise the newest finished run of
# `arch` trained on `data` is taken for each category.
defaults:
  # the architecture whose runs are bundled (conf/arch/: arch=resmlp, ...)
  - arch: mlp3x256
  - hydra: dyncontact
  - _self_

name: cdyn-v4-${arch.name}
data: datasets/v4
runs: null
alias: champion
description: "${arch.name} trained on ${data}"
# each category's feasibility threshold, chosen on its validation scenes and stored in
# bundle.json: the lowest threshold that passes at most this share of the infeasible validation
# transitions as feasible (null: store none, the planner then uses 0.5)
threshold:
  max_infeasible_passed: 0.05
  # optional guard: keep 0.5 where the threshold meeting that rate would pass fewer than this
  # share of the feasible validation transitions (null: no guard; see models/metrics.py)
  min_feasible_passed: null
# also keep the bundle folder here (the zoo's bundled entry lives in models/zoo/)
out: null
mlflow:
  tracking_uri: null
  experiment: dyncontact
  artifact_root: mlartifacts
