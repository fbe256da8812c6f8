# The paper's network with each angle input replaced by its sine and cosine (no +/-2 pi
# duplication needed: the encoding is continuous across +/-pi).
_target_: models.nets.MLPSpec
name: mlp3x256_sincos
hidden: [256, 256, 256]
residual: false
encoding: sincos
# dropout after each hidden ReLU while training (an identity in the exported bundle)
dropout: 0.1
