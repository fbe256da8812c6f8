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
  version: 2
  description: The paper's architecture (3 x 256 ReLU MLP per network; dropout 0.1
    and weight decay 0.05 while training) trained on dataset v1; the default model
  dataset_version: v1
  metrics:
    mean_test_accuracy: 0.98534
    min_test_accuracy: 0.96478
    mean_test_roc_auc: 0.93261
    min_test_roc_auc: 0.80254
    mean_test_mae_objective: 0.49584
    max_test_mae_objective: 1.91739
    mean_test_mae_com_mm: 14.2992
    max_test_mae_com_mm: 25.71327
    mean_test_mae_com_vel_mm_s: 39.03221
    max_test_mae_com_vel_mm_s: 75.39232
  files:
  - name: bundle.json
    sha256: 28846466566fcc5da4ba03d692f44211ac4fbc8816860885f7974b14f662e9c2
  - name: cat0_classifier.npz
    sha256: f8d781872803104bab8a1d9f4b18887bf0f4e8dbed3f7f071825df43923a6215
  - name: cat0_regressor.npz
    sha256: 5d24f47ee662df59533c15dc4f7d1888068e3b501e5a1cc98c0ee50126303047
  - name: cat1_classifier.npz
    sha256: 64fe4d404d564cc2f86a94d78407425b0879d5e622d639e85d68362950356563
  - name: cat1_regressor.npz
    sha256: 1158606e54023367d5e5595d3a294414ad621738593983ceb705fb0c3270d2cc
  - name: cat2_classifier.npz
    sha256: 7fd7ed90d86d4039b9e2891ecb26df20adf7ac0a85375217a8299cab58ea7ad5
  - name: cat2_regressor.npz
    sha256: 608e996d3972f7c29b188dd340e5f7c7339b2ba2cf75bb604aeb9c8ea0b0cd72
  - name: cat3_classifier.npz
    sha256: a5f950791b156f492750b06657195e8913ece253b80d6786e64b2f420382d320
  - name: cat3_regressor.npz
    sha256: 867b3898a6d994cbff6acd1bd932ece6e6c34a37d4232dd6eb04b5a015f8fcfe
  - name: cat4_classifier.npz
    sha256: a4fa613ddd24738e671969dea02404f89d8f80dff71508b9ff20458f62d1b38f
  - name: cat4_regressor.npz
    sha256: bec8126cdcc303f64eb7420e64370ec9e87bb4ae6204bf6b9bd23161a62578ec
  - name: cat5_classifier.npz
    sha256: 157f53f4621b9296cdbe39fd6358fa2ae598ebb18e15243f0f04a7d0bb82d23e
  - name: cat5_regressor.npz
    sha256: e0d2cfd8d66384ede0653126c3424f1e7a0eac0c00f315e27c9aca625903ad99
  - name: cat6_classifier.npz
    sha256: 86759a269e82ea8034a0d6be823437617cf76e2b2a696a13490da44c13377db0
  - name: cat6_regressor.npz
    sha256: 5906b56d450593a68537ae6e845565c0c80373af374f1a026434b5842e97b583
  - name: cat7_classifier.npz
    sha256: fd84bbe040529d76641da123e0d21e394596caa927acc8a01700253e0e2dc0dc
  - name: cat7_regressor.npz
    sha256: c921dd8e7c7524ce5f2562fcee1d84b41024357a2cea8a22d611b3617e12ba6e
  - name: cat8_classifier.npz
    sha256: b94ad7747bc27c92f7d795ede242f209f6f502192e10191cc96eefaacf0ea5f6
  - name: cat8_regressor.npz
    sha256: f14e8350d73f7d492897bc99da34228739bada7f4254cf81b114cb90a13538f2
  - name: cat9_classifier.npz
    sha256: fcfa42c023b82507be5568122185775d3d24be9a81a9ff977e204ba641b09d77
  - name: cat9_regressor.npz
    sha256: f79b331a75a7d19b93f0b09328860a430d154d1af3c93f42f737c6cdecba11cc
  bundled: models/zoo/cdyn-mlp3x256
