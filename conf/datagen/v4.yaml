# How a work unit of dataset v4 walks a scene (datagen/walk.py): the keys of datagen.walk.WalkConfig.
_target_: datagen.walk.WalkConfig
# rows a unit keeps for the requested category before it stops
rows_per_unit: 48
# hard cap on optimizer solves per unit (target rows plus steering transitions)
max_solves_per_unit: 200
# target-category candidates solved per expanded state
targets_per_state: 4
# probability of expanding a uniformly random frontier state instead of the newest one
random_expand: 0.3
# keep only rows whose initial CoM speed is below this [m/s] (rejects runaway states)
max_com_speed: 1.5
# scenes drawn per unit until one has the walls a palm category needs
scene_tries: 20
# never keep two equal states (1 mm, 1 mm/s) nor solve two equal canonical inputs in a unit: they
# carry the same label (without it 22 % of category 1's rows had a near twin)
dedupe: true
# steering solves in a row before the unit draws a new scene, e.g. where one palm cannot reach
# the walls (null: never); a unit's rows may come from several scenes, each row names its own
steer_patience: 12
# keep each steering solve as a row of its own category: every solve is a row
keep_steering: true
# palm categories: each scene first walks a random 0..N foot steps before steering toward palms,
# so palm transitions start from moving states as in the planner (0: steer at once)
walk_before_palms: 8
# (lo, hi) speed [m/s] of each scene's start state, in a uniform horizontal direction
start_com_speed: [0.0, 0.9]
# palm-move categories (4, 5, 6, 8, 9): foot steps, a random 0..N, with the category's palms
# held before the targets, so that the feet reach stances only the palms make feasible
walk_with_palms: 8
# probability that a state's targets are solved with its CoM velocity redrawn as the start's
# (start_com_speed): palm categories otherwise start near rest, where every walk's transition ends
target_motion: 0.5
