# Dedicated large-step foot transition model for the wide gap (paper section VIII-A).
#
# Crossing a 0.5 m gap with 0.22 m feet needs a 0.72 m stride between foot centres, so straight
# steps reach dx = 0.8 m; a few turning steps keep the robot able to correct its heading.
# 9 x 2 straight + 3 x 2 turning = 24 steps. Conventions as in paper60.yaml.
name: large_step
grids:
  - {dx: [0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8], dy: [0.15, 0.25], dyaw_deg: [0.0]}
  - {dx: [0.0, 0.2, 0.4], dy: [0.2], dyaw_deg: [-30.0, 30.0]}

palm:
  azimuth_deg: [45.0, 70.0, 90.0]
  elevation_deg: [-20.0, 0.0, 20.0]

kinematics:
  max_step_height: 0.35
  foot_margin: 0.0
  palm_margin: 0.0
  min_move: 0.025
