# python models/train.py category=7 arch=mlp3x256 [data=datasets/v4 max_epochs=30]
# Sweep: python models/train.py -m category=0,1,2,3,4,5,6,7,8,9 arch=mlp3x256,resmlp
defaults:
  # the network architecture (conf/arch/)
  - arch: mlp3x256
  - train: default
  - hydra: dyncontact
  - _self_

category: 0
# a dataset version folder
data: datasets/v4
# the epoch budget (the cosine schedule ends at it)
max_epochs: 30
seed: 0
mlflow:
  # null: $MLFLOW_TRACKING_URI, else sqlite:///mlflow.db at the project root
  tracking_uri: null
  experiment: dyncontact
  # artifact folder of experiments created in a local SQLite store
  artifact_root: mlartifacts

hydra:
  sweep:
    subdir: ${arch.name}-cat${category}
