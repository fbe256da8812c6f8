# Data and model pipeline. `dvc repro` regenerates what changed; `dvc push` stores the shards in
# the default remote (a local directory, see .dvc/config; S3 in datasets/README.md).
# Each datagen stage resumes into its category folder (persist: the shards are never deleted
# before a run; a version is bound to its generator config).
vars:
  - version: v1
    n: 20000
    shard_size: 5000
    seed: 0
    workers: 2
    # v1 was generated before the sampler's dedupe and steer_patience existed (both off)
    sampler: datagen.dedupe=false datagen.steer_patience=null

stages:
  datagen:
    foreach: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
    do:
      cmd: >-
        python datagen/run.py category=${item} n=${n} version=${version} seed=${seed}
        shard_size=${shard_size} workers=${workers} progress=false ${sampler}
      deps:
        - datagen
        - planner
      params:
        - conf/generate.yaml:
            - seed
        - conf/datagen/default.yaml:
        - conf/optimizer/ipopt.yaml:
        - conf/robot/humanoid.yaml:
        - conf/transitions/paper38.yaml:
        - conf/env/tilted_random.yaml:
      outs:
        - datasets/${version}/category=${item}:
            persist: true
