_target_: planner.scenes.make_scene
name: steep_slope
# slope angle [deg] and length along the surface [m] (paper section VIII-B: 30 deg, 3 m)
angle_deg: 30.0
length: 3.0
# friction coefficient of every surface (paper section VIII: 0.5)
mu: 0.5
