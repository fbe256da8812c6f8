# Wider and deeper: four hidden layers of 512 ReLU units.
_target_: models.nets.MLPSpec
name: mlp4x512
hidden: [512, 512, 512, 512]
residual: false
encoding: raw
# dropout after each hidden ReLU while training (an identity in the exported bundle)
dropout: 0.1
