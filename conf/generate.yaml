# python datagen/run.py category=7 n=100000 [seed= workers= shard_size= version= out_dir= executor=local|ray]
# Collects labelled transitions of one category by running the planner's expansion with the
# optimizer in the loop on random tilted_random scenes (paper section VII, Fig. 3).
# The defaults build dataset v4 (its scenes and walk: env=tilted_random_v4 datagen=v4).
# A new version may add optimizer.ipopt_from_speed=0.2 (moving starts to Ipopt: 1.7-2x the rows
# per second on v4's scenes; it changes which solver labels a row, so v4 cannot take it).
defaults:
  - env: tilted_random_v4
  - robot: humanoid
  - optimizer: fast
  - transitions: paper38
  - datagen: v4
  - hydra: dyncontact
  - _self_

# transition category 0..9 (Fig. 3), or all: every category, in datagen.generate.ORDER,
# counting the steering rows of earlier categories' runs toward later ones
category: 0
# total rows wanted for this category in this version
n: 1000
# base seed: work unit u of category k explores scene seed derived from (seed, k, u)
seed: 0
# dataset version folder under out_dir; a version is bound to its generator config
version: v4
out_dir: datasets
# rows per Parquet shard (the last one may hold fewer)
shard_size: 5000
# local: a process pool of `workers` processes (null: all cores); ray: Ray tasks
executor: local
workers: null
ray:
  # null starts a local Ray with `workers` CPUs; "auto" joins a running cluster
  address: null
  # runs of a task again after its worker died (rows are the same: a unit is a function of
  # its seed); when they are spent the run stops naming the units, and a re-run completes them
  max_retries: 3
progress: true

hydra:
  sweep:
    subdir: category=${category}
