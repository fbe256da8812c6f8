# python planner/evaluate.py experiment=<fig8|fig7|fig10|smoke> [workers=N seeds=N time_limit=S]
# Runs one of the paper's experiments (planner/experiments/): one JSON record per trial under
# <out_root>/<name>/trials/ (a rerun resumes), the table (markdown, CSV) and PNG plots beside them.
defaults:
  - hydra: dyncontact
  - _self_
  - experiment: ???

# the experiment's folder under out_root, and the module that runs it (fig8, fig7, fig10)
name: ???
kind: ???
out_root: results
# parallel trial processes (1: this process); each runs with OMP_NUM_THREADS=1
workers: 1
# seeds 0..N-1, or a list of seeds
seeds: 1
scenes: [rubble_field]
planners: [quasi_static, learned]
# search budget per trial [s] (paper: 30 s); a failure counts as this in medians
time_limit: 30
# stop each search after this many expansions (null: the time limit alone); a machine-independent
# budget for reproducible runs and tests
max_expansions: null
# each trial's plan config: conf/plan.yaml with these choices and overrides
plan:
  optimizer: fast
  transitions: paper60
  # the paper's section VIII settings: w_s 3, w_dyn 0.1, epsilon 0.1
  overrides: [planner.w_s=3.0, planner.w_dyn=0.1, planner.epsilon=0.1]
# learned planner's model (models.resolve.resolve_model): bundle folder, registered or zoo name
# `default`: models/zoo.yaml's `default:` entry
model: default
mlflow:
  # null: $MLFLOW_TRACKING_URI, else sqlite:///mlflow.db
  tracking_uri: null
