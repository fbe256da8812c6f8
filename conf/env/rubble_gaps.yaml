_target_: planner.scenes.make_scene
name: rubble_gaps
# scene seed: the top-level seed unless overridden (env.seed=...)
seed: ${oc.select:seed,0}
# rows of two tiles; (lo, hi) ranges drawn per row (length, gap) and per tile (width) [m]
rows: 9
length: [0.36, 0.44]
width: [0.46, 0.50]
gap: [0.10, 0.15]
# each tile is tilted about x and y within +/- this angle [deg] (as rubble_field)
max_tilt_deg: 20.0
goal_x: 3.7
