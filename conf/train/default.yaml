# Optimisation and data handling for models/train.py.
lr: 2.0e-3
weight_decay: 5.0e-2
# AdamW's fused implementation: the same update rule as its per-tensor loop, its optimizer step
# 2.2-3.1x faster on CPU and a training step 1.03-1.09x at batch 512 (benchmarks/training.py);
# not bit for bit the loop's (rounding: runs differ as runs with other seeds do). Zoo versions up
# to 6 were trained with the loop: train.fused_adam=false reproduces them
fused_adam: true
# halve the learning rate after this many epochs without validation improvement
lr_patience: 5
# learning-rate schedule: plateau (halve after lr_patience epochs without validation
# improvement) | cosine (linear warm-up over the first 10 % of the steps, a half cosine to zero
# by max_epochs: a fixed budget that ends converged). With lr 2e-3, batch 512 and 30 epochs it
# matches plateau at lr 1e-3, batch 128 and up to 100 epochs (zoo versions up to 7) in about
# 0.4x the time (docs/results.md, "The recipe's budget")
schedule: cosine
batch_size: 512
# regressor loss on standardised targets: huber (delta in standard deviations) | l1 | mse;
# l1 (the MAE the floors are stated in) scored 17-32 % lower CoM and velocity errors than huber
# with delta 1 on dataset v4's validation scenes (benchmarks/regression_recipes.py, zoo version 3)
loss: l1
huber_delta: 1.0
# weight of the objective output in the regressor loss (the 6 CoM outputs weigh 1 each); 0.5
# scored better than 1.0 on dataset v3's validation scenes
objective_weight: 0.5
# std of Gaussian noise on the standardised inputs of each training batch (0: off)
input_noise: 0.0
# early stopping patience [epochs] on the validation loss
patience: 15
# -1: no step limit (tests set a few steps)
max_steps: -1
# use only the first whole scenes of the category (in shard order) up to this many rows
# (null: all rows); for comparisons at equal size and learning curves
max_rows: null
# train / validation / test fractions of the scenes (split by scene_seed)
split: [0.8, 0.1, 0.1]
split_seed: 0
# the paper's +/-2 pi duplication band around +/-pi [rad] (raw encoding only)
angle_margin: 0.35
# torch CPU threads
threads: 2
progress: false
# resumable training (models/resume.py): one folder per configuration with its last
# checkpoints, found again when a killed run is started again; deleted when training ends
checkpoint_root: checkpoints
# train a configuration again although it already finished on this build of the data
retrain: false
