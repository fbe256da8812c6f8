# Residual MLP: a 256-wide stem, 4 pre-LayerNorm residual blocks, LayerNorm + ReLU, linear head.
_target_: models.nets.MLPSpec
name: resmlp
hidden: [256]
residual: true
blocks: 4
encoding: raw
