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
  version: 1
  description: The paper's architecture (3 x 256 ReLU MLP per network) trained on dataset v1; the default
    model
  dataset_version: v1
  metrics:
    mean_test_accuracy: 0.9847
    min_test_accuracy: 0.96329
    mean_test_roc_auc: 0.93251
    min_test_roc_auc: 0.80425
    mean_test_mae_objective: 0.48555
    max_test_mae_objective: 1.70263
    mean_test_mae_com_mm: 15.26865
    max_test_mae_com_mm: 27.98944
    mean_test_mae_com_vel_mm_s: 41.14262
    max_test_mae_com_vel_mm_s: 82.29502
  files:
  - name: bundle.json
    sha256: 93f5acf91b31415889db000e96edd53d4713a0cbc10a8f613cac9e391c375ff6
  - name: cat0_classifier.npz
    sha256: a5c3a1b8bd9f1c52235991900a6961b040870bf84cfd8b85853cd6f2ab14a061
  - name: cat0_regressor.npz
    sha256: af3ebc68aa71372abd5c93bbea6cbfb59b5ee061267b6697a8ba34e4a7b0b25a
  - name: cat1_classifier.npz
    sha256: a74d304ce8c9247b2ba34db515b0eefb4642af0cd25108c5e429c05cb3126b91
  - name: cat1_regressor.npz
    sha256: f55ba8eb7ec0d4d16c082b39c3c1cd485e11406417b81cdf14d480f71b446bf6
  - name: cat2_classifier.npz
    sha256: 6a1e83bbb6deeb639b3355d36a7dfccc1876efba3b6838d4cbe80655b0dcbd6e
  - name: cat2_regressor.npz
    sha256: 3bb27128fde5cc315c23acd97e6e838092f5de7928dcc1306cff459aeb3c1c5b
  - name: cat3_classifier.npz
    sha256: ebcd88648c77ee1a84ada2cd249204d8452a7423ab12107f3e8dedffaee7eaea
  - name: cat3_regressor.npz
    sha256: 70162a8422dbe7e38769ce3786b88261b27b95591fefe463b89c7eecee428440
  - name: cat4_classifier.npz
    sha256: fd204455468efd82030a2d0bebb1cdf6dba1e03d3ca3893fc0097a5138b37f00
  - name: cat4_regressor.npz
    sha256: 35ff6a759c74dc9bad1f42817634fc67221d0eda9062700cb704e9d1d3cca18e
  - name: cat5_classifier.npz
    sha256: 69879f2690b5a677fd8ef033cdc46f9bac3bef0eab28626a406d0a1d0387c1b1
  - name: cat5_regressor.npz
    sha256: b9defa6b788a63ef1a43b176e444a76cb5ee7eaf4c1a273e0a085bdbfe1b3c37
  - name: cat6_classifier.npz
    sha256: c80b17c15c48c544fa61b41ea9e5146255416bdd3b693dc935c4339990046e83
  - name: cat6_regressor.npz
    sha256: 8fa930baf7973c60ca50b3ecfab03aad0c7d4f0a83d271bfeb8e8a26d9de57f4
  - name: cat7_classifier.npz
    sha256: f4b49190708e23c1131a14b97d5048a211e467f0b08f915cda229c838f96c0c0
  - name: cat7_regressor.npz
    sha256: 53a75c61baf9a7af3675000bc4db6835632ab74b0b8bdb238a438cc09de4a3df
  - name: cat8_classifier.npz
    sha256: 492d91c473de30a50c5dbf1dcfca90d0e5d115fb8fcf6634d6bdd4ea8f81b991
  - name: cat8_regressor.npz
    sha256: 80982bc055b185cbe97c702d1be372259753b738e5faf3951db9a50cfacbe341
  - name: cat9_classifier.npz
    sha256: 1eff2f9c21d019e588e42d3528e4a1b16e47dde74d8c09f55157914975eee3da
  - name: cat9_regressor.npz
    sha256: a4bc688a71d75bdf1f4b5b35ca512a72420983771b81f3642d67d8d5e599e8c4
  bundled: models/zoo/cdyn-mlp3x256
