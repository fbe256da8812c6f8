# python planner/show.py env=<scene> [out=<stem>] : draw a scene to HTML (interactive) and PNG.
defaults:
  - env: rubble_corridor
  - robot: humanoid
  - hydra: dyncontact
  - _self_

seed: 0
# output path stem: writes <out>.html and <out>.png
out: outputs/scene_${env.name}
