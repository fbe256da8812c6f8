# Narrower: three hidden layers of 192 ReLU units, the zoo's fast MLP: 57 % of mlp3x256's
# multiply-adds per query, within the planner's latency budget (models/leaderboard.py) with room
# to spare where mlp3x256 sits at its edge at batch 64.
_target_: models.nets.MLPSpec
name: mlp3x192
hidden: [192, 192, 192]
residual: false
encoding: raw
# dropout after each hidden ReLU while training (an identity in the exported bundle)
dropout: 0.1
