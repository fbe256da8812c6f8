# Dataset v4's training scenes: tilted_random widened to the transition model's limits so that
# every category meets its feasibility boundary (pilots in datasets/README.md).
defaults:
  - tilted_random
  - _self_

# tiles tilted about x and y within +/- this angle [deg]: up to the foot's tilt limit
# (conf/robot/humanoid.yaml max_foot_tilt, 35 deg)
max_tilt_deg: 35.0
# tiles past the first row raised by up to this height [m]: the step set's edge
# (conf/transitions/paper38.yaml kinematics.max_step_height)
max_step_height: 0.35
# wall distance from the centre line [m]: from arm-reach minimum to past its maximum
wall_distance: [0.35, 1.05]
wall_yaw_deg: 45.0
# walls tilted about their normal and leaned within +/- this angle [deg]
wall_tilt_deg: 35.0
# a scene-wide roll and pitch within +/- this angle [deg] added to the tiles past the first row:
# both feet on tiles tilted the same way, which independent tilts seldom give
slope_deg: 15.0
