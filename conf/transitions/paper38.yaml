# Contact transition model used for training-data collection (paper Fig. 2 left: 38 steps).
#
# Same conventions as paper60.yaml. Our reconstruction: 6 x 3 straight steps (dx -0.1..0.4,
# dy 0.15..0.35) plus 5 x 2 positions with a 30 deg turn in or out: 18 + 20 = 38 steps. It covers
# a wider lateral and backward range than the experiment set, so the data spans more poses.
name: paper38
grids:
  - {dx: [-0.1, 0.0, 0.1, 0.2, 0.3, 0.4], dy: [0.15, 0.25, 0.35], dyaw_deg: [0.0]}
  - {dx: [0.0, 0.1, 0.2, 0.3, 0.4], dy: [0.2, 0.3], dyaw_deg: [-30.0, 30.0]}

palm:
  azimuth_deg: [45.0, 70.0, 90.0]
  elevation_deg: [-20.0, 0.0, 20.0]

kinematics:
  max_step_height: 0.35
  foot_margin: 0.0
  palm_margin: 0.0
  min_move: 0.025
