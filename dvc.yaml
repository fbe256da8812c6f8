# Data and model pipeline. `dvc repro` regenerates what changed; `dvc push` stores the shards in
# the remote the user configures (none ships: datasets/README.md shows an S3, an HTTP and a local
# one); `make data` pulls v4 from it, or rebuilds it without one (datagen/fetch.py).
# The datagen stage resumes into its category folders (persist: the shards are never deleted
# before a run; a version is bound to its generator config).
vars:
  # Dataset v4's n (rows per category, own plus the other runs' steering rows). The committed
  # build (datasets/v4/_manifest.json) is n = 6,000 grown in place to 12,000, 24,000 and 48,000
  # (1,036,912 rows). A run cuts its last unit at exactly n rows, so a grown build is not a fresh
  # n = 48,000 build: the stage replays the four steps, and a rebuild gives the committed shards.
  # The paper's size, 100,000 (about 2.2 M rows, 16 CPU hours), is one more step that grows it.
  - n_v4_first: 6000
    n_v4_second: 12000
    n_v4_third: 24000
    n_v4: 48000
    shard_size: 5000
    seed: 0
    workers: 2
    # the version the published default model is trained on and reported against
    zoo_version: v4
    # the version number the zoo's entries are published under (models/zoo.yaml)
    zoo_release: 8

stages:
  # Dataset v4, built as one whole version (category=all): the categories run one after another
  # and each counts the steering rows the runs before it left in its folder. Its scenes reach the
  # feasibility boundary (conf/env/tilted_random_v4.yaml, conf/datagen/v4.yaml); the fast solve
  # path (the default) labels it.
  datagen_v4:
    cmd: >-
      python datagen/run.py category=all n=${n_v4_first} version=v4 seed=${seed}
      shard_size=${shard_size} workers=${workers} progress=false
      && python datagen/run.py category=all n=${n_v4_second} version=v4 seed=${seed}
      shard_size=${shard_size} workers=${workers} progress=false
      && python datagen/run.py category=all n=${n_v4_third} version=v4 seed=${seed}
      shard_size=${shard_size} workers=${workers} progress=false
      && python datagen/run.py category=all n=${n_v4} version=v4 seed=${seed}
      shard_size=${shard_size} workers=${workers} progress=false
    # labelled with the momentum certificate (fast.yaml's default): it writes the same rows and
    # labels as without it (datagen.shards.NON_BINDING) but its own status and iterations
    # columns of the infeasible rows it proves, which the manifest's labels_sha256 covers
    # what decides the labels: the label code's import graph (tests/test_dvc.py checks it), not
    # the search, the oracles or the docs, whose changes leave a dataset as it is
    deps: &label_code
      - datagen/__init__.py
      - datagen/blas.py
      - datagen/errors.py
      - datagen/executor.py
      - datagen/faults.py
      - datagen/generate.py
      - datagen/layout.py
      - datagen/lock.py
      - datagen/objects.py
      - datagen/rows.py
      - datagen/run.py
      - datagen/schema.py
      - datagen/shards.py
      - datagen/summary.py
      - datagen/unit.py
      - datagen/validate.py
      - datagen/verify.py
      - datagen/walk.py
      - planner/__init__.py
      - planner/atomic.py
      - planner/cli.py
      - planner/conf.py
      - planner/contact.py
      - planner/errors.py
      - planner/geometry.py
      - planner/robot.py
      - planner/optimizer
      - planner/scenes
      - planner/terrain
      - planner/transitions
    params:
      - conf/generate.yaml:
          - seed
      - conf/datagen/v4.yaml:
      - conf/optimizer/ipopt.yaml:
      - conf/optimizer/fast.yaml:
      - conf/robot/humanoid.yaml:
      - conf/transitions/paper38.yaml:
      - conf/env/tilted_random.yaml:
      - conf/env/tilted_random_v4.yaml:
    outs:
      - datasets/v4/category=0:
          persist: true
      - datasets/v4/category=1:
          persist: true
      - datasets/v4/category=2:
          persist: true
      - datasets/v4/category=3:
          persist: true
      - datasets/v4/category=4:
          persist: true
      - datasets/v4/category=5:
          persist: true
      - datasets/v4/category=6:
          persist: true
      - datasets/v4/category=7:
          persist: true
      - datasets/v4/category=8:
          persist: true
      - datasets/v4/category=9:
          persist: true

  # v4's validation and test rows (datagen.split.scene_parts), one folder per split, committed in
  # git (cache: false) so that the reports run on a fresh clone without the training rows.
  heldout_v4:
    cmd: python datagen/heldout.py datasets/v4 datasets/v4-heldout
    deps:
      - datasets/v4/category=0
      - datasets/v4/category=1
      - datasets/v4/category=2
      - datasets/v4/category=3
      - datasets/v4/category=4
      - datasets/v4/category=5
      - datasets/v4/category=6
      - datasets/v4/category=7
      - datasets/v4/category=8
      - datasets/v4/category=9
      - datagen/heldout.py
      - datagen/layout.py
      - datagen/schema.py
      - datagen/split.py
    params:
      - conf/train/default.yaml:
          - split
          - split_seed
    outs:
      - datasets/v4-heldout:
          cache: false

  # Train the zoo on the version, one stage per architecture with the same recipe (both networks
  # of all 10 categories, two at a time, tracked in MLflow), then register and publish the entry:
  # its bundle folder in models/zoo/ (in git, float16 where that loses nothing measurable, its
  # model card and checksums) and its models/zoo.yaml entry scored on the committed held-out
  # rows. `dvc repro train@<arch>` makes one; `make train` makes all, each published as soon as
  # it is trained, so a lost machine loses at most the one in training.
  train:
    foreach:
      mlp3x256: cdyn-v4-mlp3x256
      resmlp: cdyn-v4-resmlp
      mlp3x192: cdyn-v4-mlp3x192
      resmlp_physics: cdyn-v4-resmlp-physics
    do:
      cmd: >-
        python models/train.py -m category=0,1,2,3,4,5,6,7,8,9 arch=${key}
        data=datasets/${zoo_version} train.threads=1 hydra/launcher=joblib
        hydra.launcher.n_jobs=2
        && python models/register.py name=${item} arch=${key} data=datasets/${zoo_version}
        out=models/zoo/${item}
        && python models/zoo.py publish models/zoo/${item} ${item} --version ${zoo_release}
        --data datasets/${zoo_version}-heldout --write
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
        - datasets/${zoo_version}-heldout
        - models/data.py
        - models/module.py
        - models/nets.py
        - models/fit.py
        - models/train.py
        - models/metrics.py
        - models/plots.py
        - models/tracking.py
        - models/export.py
        - models/provenance.py
        - models/register.py
        - models/publishing.py
        - planner/bundle.py
        - planner/network.py
        - planner/forced.py
        - planner/transitions/categories.py
        - datagen/split.py
      params:
        - conf/train/default.yaml:
        - conf/arch/${key}.yaml:
        - conf/register.yaml:
        - conf/threshold/default.yaml:
      outs:
        - models/zoo/${item}:
            cache: false

  # The Fig. 9 table of the default bundle on v4's held-out (test) scenes, from the committed
  # held-out rows, so it reproduces on a fresh clone.
  report:
    cmd: >-
      python models/report.py model=models/zoo/cdyn-v4-mlp3x256 data=datasets/v4-heldout
      out=reports/cdyn-v4-mlp3x256
    deps:
      - models/zoo/cdyn-v4-mlp3x256
      - datasets/v4-heldout
      - models/scores.py
      - models/report.py
      - models/metrics.py
      - models/bootstrap.py
      - models/plots.py
      - models/data.py
      - planner/bundle.py
      - planner/network.py
      - planner/forced.py
    params:
      - conf/report.yaml:
    outs:
      - reports/cdyn-v4-mlp3x256.md:
          cache: false
      - reports/cdyn-v4-mlp3x256.calibration.png:
          cache: false
    plots:
      - reports/cdyn-v4-mlp3x256.csv:
          cache: false
