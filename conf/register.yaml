# python models/register.py name=cdyn-v4-resmlp arch=resmlp [data=datasets/v4 alias=champion]
# Bundles the classifier and regressor of every category from training runs into one registered
# model version. runs: {category: run_id} picks runs by hand; otherwise the newest finished run of
# `arch` trained on `data` is taken for each category.
defaults:
  # the architecture whose runs are bundled (conf/arch/: arch=resmlp, ...)
  - arch: mlp3x256
  # feasibility thresholds chosen on validation scenes (~threshold on the command line: none)
  - threshold: default
  - hydra: dyncontact
  - _self_

name: cdyn-v4-${arch.name}
data: datasets/v4
runs: null
alias: champion
description: "${arch.name} per network (conf/arch/${arch.name}.yaml), trained on ${data} with
  conf/train/default.yaml's recipe; thresholds at the planner's operating point
  (conf/threshold/default.yaml)"
# also keep the bundle folder here (the zoo's bundled entry lives in models/zoo/)
out: null
mlflow:
  tracking_uri: null
  experiment: dyncontact
  artifact_root: mlartifacts
