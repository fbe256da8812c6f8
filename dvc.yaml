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

  # Train the zoo on the version: three architectures with the same recipe (both networks of
  # all 10 categories, tracked in MLflow), register them and write their bundles into models/zoo/.
  # The default (cdyn-v4-resmlp, the best on validation scenes) is git-tracked (cache: false);
  # the others are DVC outputs (`dvc push` publishes them). Republish the index entries with
  # `python models/zoo.py publish models/zoo/NAME NAME --version N --data datasets/v4-heldout`.
  train:
    cmd: >-
      python models/train.py -m category=0,1,2,3,4,5,6,7,8,9
      arch=mlp3x256,resmlp,mlp4x512,resmlp_physics data=datasets/${zoo_version} train.threads=1
      && python models/register.py name=cdyn-v4-resmlp arch=resmlp data=datasets/${zoo_version}
      out=models/zoo/cdyn-v4-resmlp
      && python models/register.py name=cdyn-v4-mlp3x256 arch=mlp3x256
      data=datasets/${zoo_version} out=models/zoo/cdyn-v4-mlp3x256
      && python models/register.py name=cdyn-v4-mlp4x512 arch=mlp4x512
      data=datasets/${zoo_version} out=models/zoo/cdyn-v4-mlp4x512
      && python models/register.py name=cdyn-v4-resmlp-physics arch=resmlp_physics
      data=datasets/${zoo_version} out=models/zoo/cdyn-v4-resmlp-physics
      && python models/ensemble.py name=cdyn-v4-ensemble
      members=[models/zoo/cdyn-v4-resmlp,models/zoo/cdyn-v4-resmlp-physics]
      data=datasets/${zoo_version} out=models/zoo/cdyn-v4-ensemble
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
      - models/fit.py
      - models/train.py
      - models/metrics.py
      - models/plots.py
      - models/tracking.py
      - models/export.py
      - models/provenance.py
      - models/tracking.py
      - models/register.py
      - models/ensemble.py
      - models/ensemble.py
      - planner/bundle.py
      - planner/network.py
      - planner/forced.py
      - planner/transitions/categories.py
      - datagen/split.py
    params:
      - conf/train/default.yaml:
      - conf/arch/mlp3x256.yaml:
      - conf/arch/resmlp.yaml:
      - conf/arch/mlp4x512.yaml:
      - conf/arch/resmlp_physics.yaml:
      - conf/register.yaml:
          - threshold
      - conf/ensemble.yaml:
          - threshold
    outs:
      - models/zoo/cdyn-v4-resmlp:
          cache: false
      - models/zoo/cdyn-v4-mlp3x256
      - models/zoo/cdyn-v4-mlp4x512
      - models/zoo/cdyn-v4-resmlp-physics
      - models/zoo/cdyn-v4-ensemble

  # The Fig. 9 table of the default bundle on v4's held-out (test) scenes, from the committed
  # held-out rows, so it reproduces on a fresh clone.
  report:
    cmd: >-
      python models/report.py model=models/zoo/cdyn-v4-resmlp data=datasets/v4-heldout
      out=reports/cdyn-v4-resmlp
    deps:
      - models/zoo/cdyn-v4-resmlp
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
      - reports/cdyn-v4-resmlp.md:
          cache: false
      - reports/cdyn-v4-resmlp.calibration.png:
          cache: false
    plots:
      - reports/cdyn-v4-resmlp.csv:
          cache: false
