# python models/report.py model=NAME [data=datasets/v3 split=test]
# python models/report.py compare=NAME1,NAME2
defaults:
  - override hydra/job_logging: stdout
  - _self_

# the model to report (given as model=...): a registered reference (NAME, models:/NAME@ALIAS,
# models:/NAME/VERSION) or a bundle folder
model_ref: cdyn-mlp3x256
data: datasets/v3
# test: the bundle's held-out scenes; val: its early-stopping scenes (choose recipes on these);
# unseen: rows of scenes it was not trained on (with compare:
# that none of the compared models was trained on, so all are scored on the same rows); all: all
split: test
# comma-separated model references to put side by side (overrides `model`)
compare: null
# output stem: writes <out>.md and <out>.csv
out: outputs/report
mlflow:
  tracking_uri: null

hydra:
  run:
    dir: .
  output_subdir: null
  job:
    chdir: false
