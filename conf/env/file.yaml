# An environment file (YAML or JSON, format in docs/planner.md "Scenes and environment files"):
#   python planner/run.py env=file env.name=path/to/scene.yaml
_target_: planner.scenes.make_scene
name: examples/step_up.yaml
