_target_: planner.scenes.make_scene
name: rubble_field
# scene seed: the top-level seed unless overridden (env.seed=...)
seed: ${oc.select:seed,0}
# each tile is tilted about x and y within +/- this angle [deg] (paper: 20)
max_tilt_deg: 20.0
