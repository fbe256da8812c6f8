# python models/report.py model=NAME [data=datasets/v3 split=test]
# python models/report.py compare=NAME1,NAME2
defaults:
  - hydra: dyncontact
  - _self_

# the model to report: a bundle folder, a registered model (NAME: its champion,
# models:/NAME@ALIAS, models:/NAME/VERSION) or a zoo name, looked up in that order
model: cdyn-mlp3x256
data: datasets/v3
# test: the bundle's held-out scenes; val: its early-stopping scenes (choose recipes on these);
# unseen: rows of scenes it was not trained on (with compare:
# that none of the compared models was trained on, so all are scored on the same rows); all: all
split: test
# models to put side by side (overrides `model`): compare=NAME1,NAME2 or compare=[NAME1,NAME2]
compare: null
# output stem: writes <out>.md and <out>.csv
out: outputs/report
mlflow:
  tracking_uri: null
