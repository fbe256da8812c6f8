# The dyncontact model zoo: published checkpoints (model bundles).
#   python models/zoo.py list
#   python models/zoo.py download NAME [--base-url URL]
# Each file is fetched from <base_url>/<name>/<version>/<file> (or its own `url`) and checked
# against its sha256. base_url: this file's, overridden by $DYNCONTACT_ZOO_URL or --base-url; a
# folder path works as a local mirror. `bundled` entries also ship inside the repository, which
# is where they come from when no base URL is set (offline).
# Regenerate an entry with: python models/zoo.py publish models/zoo/NAME NAME --version N
base_url: null
models:
- name: cdyn-mlp3x256
  version: 3
  description: The paper's architecture (3 x 256 ReLU MLP per network; dropout 0.1
    and weight decay 0.05 while training; the objective learned as log1p(J / median))
    trained on dataset v3 (the optimizer's objective in the paper's SI units); the
    default model
  dataset_version: v3
  metrics:
    mean_test_accuracy: 0.99507
    min_test_accuracy: 0.98545
    mean_test_roc_auc: 0.78586
    min_test_roc_auc: 0.15172
    mean_test_mae_objective: 2544.9307
    max_test_mae_objective: 23662.27958
    mean_test_mae_com_mm: 5.7826
    max_test_mae_com_mm: 10.60637
    mean_test_mae_com_vel_mm_s: 3.84086
    max_test_mae_com_vel_mm_s: 8.31244
  files:
  - name: bundle.json
    sha256: 68ba7ac0cd30070a57205aa3711dabf48b084e8528bb6243286b7ec7f13b9137
  - name: cat0_classifier.npz
    sha256: 9678ec5ea99644269e6be1d41858d32fff1867c98f686caf260d8821dba61ecd
  - name: cat0_regressor.npz
    sha256: 4fa08da2b29335217364dc468ddbc4f968782add39435ca4a8e9c590ee841966
  - name: cat1_classifier.npz
    sha256: 6f50bff6aceb0ced434a2adf2bd51934dc33f0a0e577f285016066cbdd724567
  - name: cat1_regressor.npz
    sha256: 082c1f08ccb34234782b93c9c1f640cdfe0b35863870504608544dbb3c513eca
  - name: cat2_classifier.npz
    sha256: 1739c1dd902b67b5c69386f002650fbe4e612be7c91fc3629507f6ccdc3b592f
  - name: cat2_regressor.npz
    sha256: 339c55d3e367eeb16cbf70bd5f9f84070c183c690f6bec7c32a832e6ac72c48b
  - name: cat3_classifier.npz
    sha256: 1532a8649e39c623fadc07c1047ce6c3ad5143cd1568b140b6ec8931cdf7d89e
  - name: cat3_regressor.npz
    sha256: 7afb8c3656ee684f9e0ce7a3031504a27fb63c1e11d7701f19a939b65d6064b9
  - name: cat4_classifier.npz
    sha256: 654f8e7e5741654c67202708e81c478ea916c705b470f9765fc923e01972fe1d
  - name: cat4_regressor.npz
    sha256: 9897c6d1e2ec9f64445d0574aab8404ec9530161a7db14af14ca5b3fdf03ef8a
  - name: cat5_classifier.npz
    sha256: 17e2a44a569796aecd92893aa622d498dd08db7208aaff81a16005aaab65c048
  - name: cat5_regressor.npz
    sha256: 9be8e895e39b770e1a942e708b7263b3f7ab1442fad444e35b2e20f35130f762
  - name: cat6_classifier.npz
    sha256: d708b6335b9b7d7a4fbde1bb0cfa9014938c1d3a8d0b2d75ccac29028f2fa38d
  - name: cat6_regressor.npz
    sha256: fce1f09b0a975c4be3583afd9f1846df9b31ee1662cbb028ab669284530d80a6
  - name: cat7_classifier.npz
    sha256: 94229de4cf33ab4e09e91454209c98ad1021c4758ff1d5c5e3cf1bab9a707508
  - name: cat7_regressor.npz
    sha256: 7a2bfa8ade874a0f2cfe65f93d5cf640b3c18a331a57f77aea8a7ef6dab52189
  - name: cat8_classifier.npz
    sha256: e97eee43d144a9229cf59aa3647496381581134439905cdc3a1d8c99e4aceec2
  - name: cat8_regressor.npz
    sha256: c982bdcecf5fe227a3fe680e762c2bbba141225f3b521a1c62b4fb6d9c954ad7
  - name: cat9_classifier.npz
    sha256: 28dba73240f00b92715762dea56b13c556d29e177fe14ec2ad71c3c73f915341
  - name: cat9_regressor.npz
    sha256: 7b1d2c429e9815100f09e07f7b6910b539cac49d5d83cc89f1e490aa8aa87c67
  bundled: models/zoo/cdyn-mlp3x256
