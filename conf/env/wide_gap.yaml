_target_: planner.scenes.make_scene
name: wide_gap
# gap width along the path [m] (paper section VIII-A: 0.5 m)
gap: 0.5
