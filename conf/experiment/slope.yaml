# @package _global_
# The slope's friction: steep_slope with the learned planner at the paper's mu 0.5, then up a
# 0.05 grid until a plan is confirmed; the quasi-static planner at that mu. 30 s search.
name: slope
kind: slope
scene: steep_slope
# the scene's slope [deg] (conf/env/steep_slope.yaml), for the friction bound tan(angle)
angle_deg: 30.0
planners: [learned, quasi_static]
mu_start: 0.5
mu_step: 0.05
mu_max: 1.0
seeds: [0]
time_limit: 30
