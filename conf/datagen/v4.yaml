# Dataset v4's exploration: v3's (conf/datagen/default.yaml) with the start state in motion, so
# that the first transitions of a scene start at the speeds the planner meets (datasets/README.md).
defaults:
  - default
  - _self_

# (lo, hi) speed [m/s] of each scene's start state, in a uniform horizontal direction
start_com_speed: [0.0, 0.9]
# palm-move categories (4, 5, 6, 8, 9): foot steps, a random 0..N, with the category's palms
# held before the targets, so that the feet reach stances only the palms make feasible
walk_with_palms: 8
# probability that a state's targets are solved with its CoM velocity redrawn as the start's
# (start_com_speed): palm categories otherwise start near rest, where every walk's transition ends
target_motion: 0.5
