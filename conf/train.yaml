# python models/train.py category=7 model=mlp3x256 [data=datasets/v3 max_epochs=100]
# Sweep: python models/train.py -m category=0,1,2,3,4,5,6,7,8,9 model=mlp3x256,resmlp
defaults:
  - model: mlp3x256
  - train: default
  - override hydra/job_logging: stdout
  - _self_

category: 0
# a dataset version folder
data: datasets/v3
max_epochs: 100
seed: 0
mlflow:
  # null: $MLFLOW_TRACKING_URI, else sqlite:///mlflow.db at the project root
  tracking_uri: null
  experiment: dyncontact
  # artifact folder of experiments created in a local SQLite store
  artifact_root: mlartifacts

hydra:
  run:
    dir: .
  sweep:
    dir: multirun/train
    subdir: ${model.name}-cat${category}
  output_subdir: null
  job:
    chdir: false
