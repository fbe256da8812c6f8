# Contact transition model used in the experiments (paper section V, Fig. 2 middle: 60 steps).
#
# Foot steps are (dx [m], dy [m], dyaw [deg]) of the LEFT foot in the frame of the RIGHT (stance)
# foot (x forward, y left); right-foot steps are mirrored (dy -> -dy, dyaw -> -dyaw). Fig. 2 is a
# drawing without numbers: this is our reconstruction of its layout, a 5 x 4 grid of landing
# positions ahead of and beside the stance foot, each with three headings (turn in, straight,
# turn out by one 30 deg yaw cell of the paper's code): 5 x 4 x 3 = 60 steps.
name: paper60
grids:
  - {dx: [0.0, 0.1, 0.2, 0.3, 0.4], dy: [0.15, 0.2, 0.25, 0.3], dyaw_deg: [-30.0, 0.0, 30.0]}

# Palm transitions (Fig. 2 right): rays from the approximated shoulder (robot.shoulder_offset in
# the mean-feet frame) towards the palm's side; azimuth from the feet heading towards that side,
# elevation above the horizontal [deg]. A hit on a wall within robot.arm_reach is a candidate.
palm:
  azimuth_deg: [45.0, 70.0, 90.0]
  elevation_deg: [-20.0, 0.0, 20.0]

# Kinematic feasibility against the other contacts (besides the robot's leg and arm reach).
kinematics:
  # largest height difference between the two feet [m]
  max_step_height: 0.35
  # clearance of a support rectangle from its polygon's edges [m]
  foot_margin: 0.0
  palm_margin: 0.0
  # a candidate closer than this to the effector's current pose [m] (and within 1 deg) is a no-op
  min_move: 0.025
  # a foot step that overhangs its surface moves to the nearest fitting pose within it, at most
  # this far [m] and turned by 0 or +/- adjust_yaw_deg [deg] (planner/transitions/adjust.py);
  # 0.03 m and no turn: 0.06 m and 15 deg tripled the candidates on rubble (stones: 0.03 is enough)
  adjust_radius: 0.03
  adjust_yaw_deg: 0.0
