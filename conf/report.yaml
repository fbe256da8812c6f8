# python models/report.py model=NAME [data=datasets/v4-heldout split=test]
# python models/report.py compare=NAME1,NAME2
defaults:
  - hydra: dyncontact
  - _self_

# the model to report: a bundle folder, a registered model (NAME: its champion,
# models:/NAME@ALIAS, models:/NAME/VERSION) or a zoo name, looked up in that order
# `default`: models/zoo.yaml's `default:` entry
model: default
data: datasets/v4-heldout
# test: the bundle's held-out scenes; val: its early-stopping scenes (choose recipes on these);
# unseen: rows of scenes it was not trained on (with compare:
# that none of the compared models was trained on, so all are scored on the same rows); all: all
split: test
# models to put side by side (overrides `model`): compare=NAME1,NAME2 or compare=[NAME1,NAME2]
compare: null
# the compared models are paired against: first (the first named) or best_val (the best of them
# on their validation scenes: min-over-categories balanced accuracy, then ROC-AUC, then CoM MAE)
reference: first
# the paired scene bootstrap of compare: draws (scene resamples) and seed
bootstrap:
  draws: 1000
  seed: 0
# feasibility threshold of the classifier scores: null: each bundle's per category (0.5 where
# it stores none), a number: that one for every category (not `threshold`: the name of the
# thresholds' config group, conf/threshold/, which a command-line override would select)
fixed_threshold: null
# output stem: writes <out>.md, <out>.csv and <out>.calibration.png
out: outputs/report
mlflow:
  tracking_uri: null
