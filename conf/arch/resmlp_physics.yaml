# resmlp with physics inputs: the forced CoM accelerations of the held and of the final stance
# (planner.forced: the smallest acceleration the contacts' friction pyramids allow, zero where
# the stance can stand still) appended to the raw features.
_target_: models.nets.MLPSpec
name: resmlp_physics
hidden: [256]
residual: true
blocks: 4
encoding: raw
physics: true
