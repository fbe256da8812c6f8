# Wider: three hidden layers of 512 ReLU units (the zoo's wider MLP: 21.7 MB of float16 weights
# for the 20 networks, where mlp4x512's 32.2 MB would exceed an entry's 25 MB).
_target_: models.nets.MLPSpec
name: mlp3x512
hidden: [512, 512, 512]
residual: false
encoding: raw
# dropout after each hidden ReLU while training (an identity in the exported bundle)
dropout: 0.1
