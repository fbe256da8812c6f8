# Terrain from a triangle mesh, any format trimesh reads ([m], z up, normals by winding):
#   python planner/run.py env=mesh env.path=examples/terrain.obj env.start=[0,0,0] env.goal=[4.1,0]
_target_: planner.scenes.make_scene
_convert_: all
name: mesh
path: examples/terrain.obj
# start [x, y, yaw] ([m], [m], [rad]): the feet on the surface below, at the stance width
start: [0.0, 0.0, 0.0]
# goal disc centre [x, y] [m] and radius [m]
goal: [4.1, 0.0]
goal_radius: 0.3
# friction coefficient of every surface
mu: 0.5
# pieces too small for the foot (ground) or palm (wall) are dropped
foot_size: ${oc.select:robot.foot_size,null}
palm_size: ${oc.select:robot.palm_size,null}
limits:
  # a mesh with more faces is refused
  max_faces: 20000
  # faces joined into one planar region: normals within this angle of its first face's [deg]
  angle_tol_deg: 2.0
  # ground: normal within this angle of +z [deg]; wall: within wall_tol_deg of horizontal [deg]
  ground_max_tilt_deg: 45.0
  wall_tol_deg: 35.0
  # smallest convex piece kept [m^2]
  min_area: 0.01
