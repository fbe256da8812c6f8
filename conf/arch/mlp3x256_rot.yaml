# The paper's network with each contact orientation given as its frame's x axis and surface
# normal (6 values instead of roll, pitch, yaw): continuous across +/-pi, and the normal that sets
# the friction cone is an input.
_target_: models.nets.MLPSpec
name: mlp3x256_rot
hidden: [256, 256, 256]
residual: false
encoding: rotation
# dropout after each hidden ReLU while training (an identity in the exported bundle)
dropout: 0.1
