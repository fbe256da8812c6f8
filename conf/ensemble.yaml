# python models/ensemble.py name=resmlp-pair members=[models/zoo/cdyn-v4-resmlp,models/zoo/cdyn-v4-resmlp-physics] out=ensembles/resmlp-pair
# An ensemble bundle: every category's classifier and regressor the average of the members'
# (bundles trained on the same build with the same scene split); its spread is its uncertainty.
defaults:
  - hydra: dyncontact
  # the thresholds' rule, as models/register.py's (~threshold on the command line: none)
  - threshold: default
  - _self_

name: ???
# member bundle folders (at least two)
members: ???
out: ???
# the build the members trained on: thresholds on its validation scenes, metrics on its test ones
data: datasets/v4
description: "ensemble of ${members}"
# register the bundle in MLflow (as models/register.py does)
register: true
alias: champion
mlflow:
  tracking_uri: null
  experiment: dyncontact
  artifact_root: mlartifacts
