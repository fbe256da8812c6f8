# The paper's network (Fig. 4): three hidden layers of 256 ReLU units, raw angle inputs.
_target_: models.nets.MLPSpec
name: mlp3x256
hidden: [256, 256, 256]
residual: false
encoding: raw
# dropout after each hidden ReLU while training (an identity in the exported bundle)
dropout: 0.1
