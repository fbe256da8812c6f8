# The humanoid's centroidal model. The paper (section VIII) uses a 30-DOF humanoid in the SL
# simulator but states neither mass nor link lengths; the values below are those of a
# representative adult-size humanoid and are the project's documented assumptions.
_target_: planner.robot.Robot
name: humanoid
# total mass M [kg] (assumed, adult-size humanoid)
mass: 63.0
# gravity vector in the world frame [m/s^2]
gravity: [0.0, 0.0, -9.81]
# foot support rectangle (length along the foot, width) [m]. The paper's code used 0.25 x 0.135;
# its 0.72 m stride over a 0.5 m gap "including the length of the robot feet" implies 0.22 m.
foot_size: [0.22, 0.135]
# palm support rectangle [m] (assumed: a flat hand of 10 x 10 cm)
palm_size: [0.10, 0.10]
# nominal CoM height above the mean feet position [m] (assumed, ~53 % of a 1.6 m stature)
com_height: 0.85
# (min, max) CoM-to-foot distance [m]: max from leg length + hip height, min keeps knees unbent
leg_reach: [0.55, 1.05]
# (min, max) shoulder-to-palm distance [m] (assumed arm length 0.75 m)
arm_reach: [0.20, 0.75]
# left hip position in the mean-feet frame (x forward, y left, z up) [m]; right hip mirrored
hip_offset: [0.0, 0.1, 0.85]
# left shoulder position in the mean-feet frame [m] (the "approximated shoulder" of Fig. 2 right)
shoulder_offset: [0.0, 0.22, 1.35]
# steepest surface a foot may be placed on [rad] (35 deg)
max_foot_tilt: 0.6108652381980153
