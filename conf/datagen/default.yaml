# How a work unit explores a tilted_random scene (see datagen/walk.py and datasets/README.md).
_target_: datagen.collect.SamplerConfig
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
# never keep two equal states or solve two equal canonical inputs in a unit
dedupe: true
# steering solves in a row before the unit draws a new scene (null: never)
steer_patience: 12
# keep each steering solve as a row of its own category: every solve is a row
keep_steering: true
# palm categories: each scene first walks a random 0..N foot steps before steering toward palms,
# so palm transitions start from moving states as in the planner (0: steer at once)
walk_before_palms: 8
