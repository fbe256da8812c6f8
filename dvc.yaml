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
    # the version the published default model is trained on and reported against
    zoo_version: v3
    # v1 was generated before the sampler's dedupe, steer_patience, keep_steering and
    # walk_before_palms and the optimizer's lift_wrench existed
    sampler: datagen.dedupe=false datagen.steer_patience=null datagen.keep_steering=false
      datagen.walk_before_palms=0 optimizer.lift_wrench=false optimizer.objective_units=scaled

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

  # v3: the current sampler (dedupe, steer_patience, keep_steering, walk_before_palms), the
  # optimizer's lifted wrench sums and the objective in the paper's SI units
  # (optimizer.objective_units=si, docs/optimizer.md), built as one whole version: the
  # categories run one after another and each counts the steering rows the runs before it left
  # in its folder.
  datagen_v3:
    cmd: >-
      python datagen/run.py category=all n=${n} version=v3 seed=${seed}
      shard_size=${shard_size} workers=${workers} progress=false optimizer.objective_units=si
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
      - datasets/v3/category=0:
          persist: true
      - datasets/v3/category=1:
          persist: true
      - datasets/v3/category=2:
          persist: true
      - datasets/v3/category=3:
          persist: true
      - datasets/v3/category=4:
          persist: true
      - datasets/v3/category=5:
          persist: true
      - datasets/v3/category=6:
          persist: true
      - datasets/v3/category=7:
          persist: true
      - datasets/v3/category=8:
          persist: true
      - datasets/v3/category=9:
          persist: true

  # Train the published default on the version (both networks of all 10 categories, tracked in
  # MLflow), register it and write the bundle into the zoo's bundled entry (git-tracked, hence
  # cache: false). Republish with `python models/zoo.py publish models/zoo/cdyn-mlp3x256 ...`.
  train:
    cmd: >-
      python models/train.py -m category=0,1,2,3,4,5,6,7,8,9 model=mlp3x256
      data=datasets/${zoo_version}
      && python models/register.py name=cdyn-mlp3x256 model=mlp3x256 data=datasets/${zoo_version}
      out=models/zoo/cdyn-mlp3x256
    deps:
      - datasets/${zoo_version}/category=0
      - datasets/${zoo_version}/category=1
      - datasets/${zoo_version}/category=2
      - datasets/${zoo_version}/category=3
      - datasets/${zoo_version}/category=4
      - datasets/${zoo_version}/category=5
      - datasets/${zoo_version}/category=6
      - datasets/${zoo_version}/category=7
      - datasets/${zoo_version}/category=8
      - datasets/${zoo_version}/category=9
      - models/data.py
      - models/module.py
      - models/nets.py
      - models/training.py
      - models/train.py
      - models/metrics.py
      - models/plots.py
      - models/tracking.py
      - models/bundling.py
      - models/registry.py
      - models/register.py
      - planner/bundle.py
    params:
      - conf/train/default.yaml:
      - conf/model/mlp3x256.yaml:
    outs:
      - models/zoo/cdyn-mlp3x256:
          cache: false

  # The Fig. 9 table of that bundle on the version's held-out scenes.
  report:
    cmd: >-
      python models/report.py model=models/zoo/cdyn-mlp3x256 data=datasets/${zoo_version}
      out=reports/cdyn-mlp3x256
    deps:
      - models/zoo/cdyn-mlp3x256
      - datasets/${zoo_version}/category=0
      - datasets/${zoo_version}/category=1
      - datasets/${zoo_version}/category=2
      - datasets/${zoo_version}/category=3
      - datasets/${zoo_version}/category=4
      - datasets/${zoo_version}/category=5
      - datasets/${zoo_version}/category=6
      - datasets/${zoo_version}/category=7
      - datasets/${zoo_version}/category=8
      - datasets/${zoo_version}/category=9
      - models/reporting.py
    outs:
      - reports/cdyn-mlp3x256.md:
          cache: false
    plots:
      - reports/cdyn-mlp3x256.csv:
          cache: false
