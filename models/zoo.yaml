# The dyncontact model zoo: published checkpoints (model bundles).
#   python models/zoo.py list
#   python models/zoo.py download NAME [--base-url URL]
# Each file is fetched from <base_url>/<name>/<version>/<file> (or its own `url`) and checked
# against its sha256. base_url: this file's, overridden by $DYNCONTACT_ZOO_URL or --base-url; a
# folder path works as a local mirror. A `bundled` entry ships inside the repository and is used
# from that folder (its files checked against these sha256), never downloaded.
# Regenerate an entry with: python models/zoo.py publish models/zoo/NAME NAME --version N
#   --data datasets/vN (adds held_out and validation: per-category scores on the bundle's test
#   and validation scenes, and inference_us_per_sample: {batch1, batch64} measured on publishing)
# `python models/zoo.py list` prints the leaderboard; `python models/zoo.py rank` ranks the
# entries on their validation scores (models/leaderboard.py states the rule).
base_url: null
# the default model: the best on validation scenes by `zoo.py rank`'s rule once entries publish
# validation scores; cdyn-mlp3x256 (the paper's architecture) until then
default: cdyn-mlp3x256
models:
- name: cdyn-mlp3x256
  version: 4
  description: The paper's architecture (3 x 256 ReLU MLP per network; dropout 0.1 and weight
    decay 0.05 while training; the objective learned as log1p(J / median), weight 0.5 in the
    regressor loss, bounded by the largest objective trained on) trained on dataset v3 (the
    optimizer's objective in the paper's SI units); the default model
  dataset_version: v3
  metrics:
    mean_test_accuracy: 0.99507
    min_test_accuracy: 0.98545
    mean_test_roc_auc: 0.78586
    min_test_roc_auc: 0.15172
    mean_test_mae_objective: 223.95003
    max_test_mae_objective: 1503.91919
    mean_test_mae_com_mm: 5.7028
    max_test_mae_com_mm: 9.91918
    mean_test_mae_com_vel_mm_s: 3.80738
    max_test_mae_com_vel_mm_s: 8.70021
  files:
  - name: bundle.json
    sha256: 0e0f58ea600c4d6afee3c4eec951ef490c49814b4a6407fc20d8cd196eb3d6e5
  - name: cat0_classifier.npz
    sha256: 9678ec5ea99644269e6be1d41858d32fff1867c98f686caf260d8821dba61ecd
  - name: cat0_regressor.npz
    sha256: b65bf28ea81fcf829854234b5e840b2d7a0f1d33a2c41c619c81340bbd7eb307
  - name: cat1_classifier.npz
    sha256: 6f50bff6aceb0ced434a2adf2bd51934dc33f0a0e577f285016066cbdd724567
  - name: cat1_regressor.npz
    sha256: 778b208e7948499e3b682657012f2bac48254f06fdf2a041e7fc3a1a094c07f1
  - name: cat2_classifier.npz
    sha256: 1739c1dd902b67b5c69386f002650fbe4e612be7c91fc3629507f6ccdc3b592f
  - name: cat2_regressor.npz
    sha256: 923334ba7329948ee434589fa6d8cd431416dbbba8fbcfb5fe8f8f3b06286a24
  - name: cat3_classifier.npz
    sha256: 1532a8649e39c623fadc07c1047ce6c3ad5143cd1568b140b6ec8931cdf7d89e
  - name: cat3_regressor.npz
    sha256: 8d353045e59370825dcf5729b9e19333b3fedb15e2d06fa7744d12c3661bdc65
  - name: cat4_classifier.npz
    sha256: 654f8e7e5741654c67202708e81c478ea916c705b470f9765fc923e01972fe1d
  - name: cat4_regressor.npz
    sha256: 2ef8695a5d41dfb6d00c2fc8c614a18c235fef24a5d1bb27fe0e2bb2b484f716
  - name: cat5_classifier.npz
    sha256: 17e2a44a569796aecd92893aa622d498dd08db7208aaff81a16005aaab65c048
  - name: cat5_regressor.npz
    sha256: ec7a020eec49977a009e27d592c65478ceb3ec04404b8cf51d4546f92c7fe4fa
  - name: cat6_classifier.npz
    sha256: d708b6335b9b7d7a4fbde1bb0cfa9014938c1d3a8d0b2d75ccac29028f2fa38d
  - name: cat6_regressor.npz
    sha256: 0228880eae01ab24112cc77a43e401325063a762eaf93b9a61ac683bfb32e970
  - name: cat7_classifier.npz
    sha256: 94229de4cf33ab4e09e91454209c98ad1021c4758ff1d5c5e3cf1bab9a707508
  - name: cat7_regressor.npz
    sha256: dbe11c9660b1559294ff29260f546600a3f410e5436f390a63229218a8e3194c
  - name: cat8_classifier.npz
    sha256: e97eee43d144a9229cf59aa3647496381581134439905cdc3a1d8c99e4aceec2
  - name: cat8_regressor.npz
    sha256: d4f5c7c6367fc9dcba8b54ca2b0e7c27e163237979701712a8cbe178cfb80fb3
  - name: cat9_classifier.npz
    sha256: 28dba73240f00b92715762dea56b13c556d29e177fe14ec2ad71c3c73f915341
  - name: cat9_regressor.npz
    sha256: 8ec476fa480aab13ed591f0ec1143ac90626b79ad50ba6a1ff36fd4d0ef1c2f8
  bundled: models/zoo/cdyn-mlp3x256
