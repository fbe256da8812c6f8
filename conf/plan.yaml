# python planner/run.py env=<scene> planner=optimizer|quasi_static|learned [seed= time_limit= out=]
# Plans a contact sequence with ANA* (paper section V), optimizes its dynamics (section VIII) and
# writes the plan file and the viewer files next to it.
defaults:
  - env: rubble_field
  - robot: humanoid
  - optimizer: fast
  - planner: quasi_static
  - transitions: paper60
  - hydra: dyncontact
  - _self_

seed: 0
# search budget [s] (paper: 30 s)
time_limit: 30
# plan file; the viewer writes <out without .json>.html and .png
out: plan.json
# model for planner=learned (models.resolve.resolve_model, in this order): a bundle folder, a
# registered model (NAME = its champion, models:/NAME@ALIAS, models:/NAME/VERSION) or a zoo name
model: null
mlflow:
  # null: $MLFLOW_TRACKING_URI, else sqlite:///mlflow.db
  tracking_uri: null
# write the HTML/PNG viewer files
viewer: true
