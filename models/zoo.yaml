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
    mean_test_accuracy: 0.97136
    min_test_accuracy: 0.92063
    mean_test_roc_auc: 0.81633
    max_test_roc_auc: 0.98574
    mean_test_mae_objective: 0.63321
    max_test_mae_objective: 2.50438
    mean_test_mae_com_mm: 19.61612
    max_test_mae_com_mm: 29.91218
    mean_test_mae_com_vel_mm_s: 50.39254
    max_test_mae_com_vel_mm_s: 90.10163
  files:
  - name: bundle.json
    sha256: b86eda473d99e221c078106740859b6b9dc1ad2f03d0e987a963e2111a094f97
  - name: cat0_classifier.npz
    sha256: 9b6041a27a033a02240a8528f91abd1acfe11ff1363193f56953ef358f6b0230
  - name: cat0_regressor.npz
    sha256: 87367bf823db70adc3ffd028ac4197c1b5f60d5575ed43855c3b0d092a95a9ac
  - name: cat1_classifier.npz
    sha256: 756a07d383e60582bfe5e59be1149b19fdc94eabbad35b2d787f4b14d299f1fc
  - name: cat1_regressor.npz
    sha256: d4e8262be3ccc419a77c49173c148f379d7937dd49d344de72e1aa8f7ef86089
  - name: cat2_classifier.npz
    sha256: ecd43dc1a5983b1b7681053f6ab98599204008db538f48c4d280eb7021c42d43
  - name: cat2_regressor.npz
    sha256: 6a3422e911c4d3b380a9c42eb34f4f832795ab1bd941ab6a50b8fdebe253815b
  - name: cat3_classifier.npz
    sha256: 35a8fec20f9c2b86346cdb9eda2111850f9c970229738f68e06d652e0e112ade
  - name: cat3_regressor.npz
    sha256: cf5648d8ac38a53d4fbd2e4a67807ba3ed1831f06ed28b460eca81304b14b401
  - name: cat4_classifier.npz
    sha256: 9b987427e8aa2362c5d4c3c6a0088ad486120afd408cc734eaf6d38b4ce502b6
  - name: cat4_regressor.npz
    sha256: e6691ac7e3e24bbe766567890a704b1e468beaa2b465b707a21ccffdd2015678
  - name: cat5_classifier.npz
    sha256: 3adc4f27e88c03c91f938132324b364b102fe0a3e397df23b46111991c6a0edc
  - name: cat5_regressor.npz
    sha256: 6b80b4809f092ec8898696014a4c3b7369f283a802660e21a5031f1f7c4ee0cb
  - name: cat6_classifier.npz
    sha256: 8866c66357c81ca5f7b7d86974468a6aa7a88acc92132853259ce5f653075d05
  - name: cat6_regressor.npz
    sha256: c188f7c8a7ef7b012699d1e789b491caf46cb88916daad26f94aa0f320dac7c9
  - name: cat7_classifier.npz
    sha256: 583f1c6b0c5b2461df510e3f1c5b4a4c6635a47a1fe2760eb20f3ac99f3fc24a
  - name: cat7_regressor.npz
    sha256: 643bc7fa89edb48d90e065194199c3c3176b765fe75d436ec965cb5a110d2bb4
  - name: cat8_classifier.npz
    sha256: 6e326c4b2bc3f7b3205912844085b32da569a63905fc7b382ccadcfb9b6d6e0b
  - name: cat8_regressor.npz
    sha256: 41a3aea49af089e2ffadfac6aba0ca2cc13d834858ccdd99b8d802ce87979027
  - name: cat9_classifier.npz
    sha256: b217fe7c92aa4bd5830a942bf9ef1d72c0b7f0d2f23751e55bac0342defea9e2
  - name: cat9_regressor.npz
    sha256: b4aa79316296c440b5008cdfd163199fff4d1485b705639325cd5546098d6b24
  bundled: models/zoo/cdyn-mlp3x256
