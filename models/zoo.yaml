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
#   and --write to put it here in place of the entry of its name (its `bundled` folder kept)
# `python models/zoo.py list` prints the leaderboard; `python models/zoo.py rank` ranks the
# entries on their validation scores (models/leaderboard.py states the rule).
base_url: null
# the default model (`model=default`): the best on dataset v4's validation scenes by `zoo.py
# rank`'s rule. Every entry ships in the repository (`bundled`, weights stored compactly); a
# mirror (base_url, $DYNCONTACT_ZOO_URL or --base-url) serves the same files to `zoo.py download`
default: cdyn-v4-resmlp
models:
- name: cdyn-v4-resmlp
  version: 7
  description: Residual MLP (256-wide stem, 4 pre-LayerNorm residual blocks) per network, trained on dataset
    v4 at n = 48,000 (1,036,912 rows) with conf/train/default.yaml's recipe; float16 weights; thresholds
    at the planner's operating point (conf/threshold/default.yaml)
  dataset_version: v4
  bundled: models/zoo/cdyn-v4-resmlp
  metrics:
    mean_test_accuracy: 0.96474
    min_test_accuracy: 0.92202
    mean_test_balanced_accuracy: 0.9236
    min_test_balanced_accuracy: 0.53218
    mean_test_roc_auc: 0.98401
    min_test_roc_auc: 0.89778
    mean_test_mae_objective: 696.97897
    max_test_mae_objective: 1235.3557
    mean_test_mae_com_mm: 6.91071
    max_test_mae_com_mm: 9.15956
    mean_test_mae_com_vel_mm_s: 13.14192
    max_test_mae_com_vel_mm_s: 24.2281
  held_out:
    split: test
    data: datasets/v4-heldout
    manifest_sha256: 111313cc518c60ba575b4bf6610815966422914716f4514dd26c1b841b89a124
    manifest_rows: 201324
    categories:
      0:
        n: 30684
        base_rate: 0.546148
        accuracy: 0.991559
        balanced_accuracy: 0.991332
        roc_auc: 0.999741
        mae_com_mm: 3.292302
        mae_com_vel_mm_s: 10.125418
        mae_objective: 844.433702
        median_ae_objective: 0.496591
        median_re_objective: 0.063195
        spearman_objective: 0.996535
      1:
        n: 8032
        base_rate: 0.723481
        accuracy: 0.980204
        balanced_accuracy: 0.979782
        roc_auc: 0.998079
        mae_com_mm: 4.803046
        mae_com_vel_mm_s: 8.456212
        mae_objective: 1141.7456
        median_ae_objective: 0.161089
        median_re_objective: 0.140175
        spearman_objective: 0.981403
      2:
        n: 12901
        base_rate: 0.866444
        accuracy: 0.964034
        balanced_accuracy: 0.966726
        roc_auc: 0.994987
        mae_com_mm: 7.940232
        mae_com_vel_mm_s: 24.229083
        mae_objective: 1236.231112
        median_ae_objective: 0.262829
        median_re_objective: 0.128591
        spearman_objective: 0.991285
      3:
        n: 13684
        base_rate: 0.861444
        accuracy: 0.972303
        balanced_accuracy: 0.975294
        roc_auc: 0.996544
        mae_com_mm: 8.220094
        mae_com_vel_mm_s: 21.724028
        mae_objective: 1085.594728
        median_ae_objective: 0.238285
        median_re_objective: 0.10967
        spearman_objective: 0.991212
      4:
        n: 4151
        base_rate: 0.948205
        accuracy: 0.961937
        balanced_accuracy: 0.96234
        roc_auc: 0.991882
        mae_com_mm: 7.894252
        mae_com_vel_mm_s: 9.959179
        mae_objective: 562.926737
        median_ae_objective: 0.732049
        median_re_objective: 0.160367
        spearman_objective: 0.985382
      5:
        n: 4591
        base_rate: 0.992594
        accuracy: 0.922021
        balanced_accuracy: 0.96072
        roc_auc: 0.98573
        mae_com_mm: 9.159149
        mae_com_vel_mm_s: 14.062469
        mae_objective: 474.477911
        median_ae_objective: 0.951568
        median_re_objective: 0.260529
        spearman_objective: 0.97006
      6:
        n: 4387
        base_rate: 0.900388
        accuracy: 0.950308
        balanced_accuracy: 0.961212
        roc_auc: 0.994272
        mae_com_mm: 5.902316
        mae_com_vel_mm_s: 8.484084
        mae_objective: 530.173182
        median_ae_objective: 0.285866
        median_re_objective: 0.210193
        spearman_objective: 0.963749
      7:
        n: 9813
        base_rate: 0.99786
        accuracy: 0.965454
        balanced_accuracy: 0.98269
        roc_auc: 0.997092
        mae_com_mm: 6.703457
        mae_com_vel_mm_s: 10.595143
        mae_objective: 247.051807
        median_ae_objective: 0.275779
        median_re_objective: 0.191596
        spearman_objective: 0.962976
      8:
        n: 4799
        base_rate: 0.996874
        accuracy: 0.994791
        balanced_accuracy: 0.532184
        roc_auc: 0.897784
        mae_com_mm: 6.99644
        mae_com_vel_mm_s: 8.836584
        mae_objective: 448.779661
        median_ae_objective: 0.559452
        median_re_objective: 0.149642
        spearman_objective: 0.978217
      9:
        n: 4169
        base_rate: 1.0
        accuracy: 0.944591
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 8.198849
        mae_com_vel_mm_s: 14.948261
        mae_objective: 398.905352
        median_ae_objective: 0.790177
        median_re_objective: 0.205221
        spearman_objective: 0.967613
  validation:
    split: val
    data: datasets/v4-heldout
    manifest_sha256: 111313cc518c60ba575b4bf6610815966422914716f4514dd26c1b841b89a124
    manifest_rows: 201324
    categories:
      0:
        n: 30647
        base_rate: 0.561393
        accuracy: 0.99243
        balanced_accuracy: 0.992485
        roc_auc: 0.999769
        mae_com_mm: 3.648414
        mae_com_vel_mm_s: 11.549184
        mae_objective: 1210.865313
        median_ae_objective: 0.557201
        median_re_objective: 0.065376
        spearman_objective: 0.996721
      1:
        n: 8960
        base_rate: 0.74029
        accuracy: 0.981696
        balanced_accuracy: 0.982895
        roc_auc: 0.998512
        mae_com_mm: 4.432075
        mae_com_vel_mm_s: 6.176256
        mae_objective: 934.830704
        median_ae_objective: 0.151357
        median_re_objective: 0.139594
        spearman_objective: 0.980196
      2:
        n: 15052
        base_rate: 0.878754
        accuracy: 0.979139
        balanced_accuracy: 0.982698
        roc_auc: 0.997945
        mae_com_mm: 7.042728
        mae_com_vel_mm_s: 16.330449
        mae_objective: 703.879753
        median_ae_objective: 0.256347
        median_re_objective: 0.123036
        spearman_objective: 0.989201
      3:
        n: 14921
        base_rate: 0.873467
        accuracy: 0.983379
        balanced_accuracy: 0.98573
        roc_auc: 0.998063
        mae_com_mm: 7.020123
        mae_com_vel_mm_s: 17.921674
        mae_objective: 880.154937
        median_ae_objective: 0.223338
        median_re_objective: 0.102847
        spearman_objective: 0.991468
      4:
        n: 4933
        base_rate: 0.961078
        accuracy: 0.957632
        balanced_accuracy: 0.962966
        roc_auc: 0.99213
        mae_com_mm: 7.88175
        mae_com_vel_mm_s: 11.353378
        mae_objective: 591.433993
        median_ae_objective: 0.751669
        median_re_objective: 0.158228
        spearman_objective: 0.985391
      5:
        n: 4204
        base_rate: 0.969791
        accuracy: 0.921503
        balanced_accuracy: 0.883242
        roc_auc: 0.963092
        mae_com_mm: 8.002755
        mae_com_vel_mm_s: 11.008436
        mae_objective: 1127.231362
        median_ae_objective: 0.75497
        median_re_objective: 0.241627
        spearman_objective: 0.967081
      6:
        n: 4739
        base_rate: 0.924246
        accuracy: 0.939228
        balanced_accuracy: 0.95178
        roc_auc: 0.989126
        mae_com_mm: 5.744796
        mae_com_vel_mm_s: 8.07347
        mae_objective: 485.731237
        median_ae_objective: 0.271959
        median_re_objective: 0.198173
        spearman_objective: 0.960599
      7:
        n: 10220
        base_rate: 0.994521
        accuracy: 0.961742
        balanced_accuracy: 0.980765
        roc_auc: 0.992161
        mae_com_mm: 7.771657
        mae_com_vel_mm_s: 12.965471
        mae_objective: 548.886168
        median_ae_objective: 0.273891
        median_re_objective: 0.178978
        spearman_objective: 0.967693
      8:
        n: 5099
        base_rate: 0.99745
        accuracy: 0.997647
        balanced_accuracy: 0.615188
        roc_auc: 0.899876
        mae_com_mm: 7.485977
        mae_com_vel_mm_s: 8.37934
        mae_objective: 447.578467
        median_ae_objective: 0.600841
        median_re_objective: 0.148908
        spearman_objective: 0.976924
      9:
        n: 5338
        base_rate: 0.991383
        accuracy: 0.947171
        balanced_accuracy: 0.520803
        roc_auc: 0.286232
        mae_com_mm: 9.711708
        mae_com_vel_mm_s: 17.996739
        mae_objective: 895.609753
        median_ae_objective: 0.965817
        median_re_objective: 0.198423
        spearman_objective: 0.955762
  inference_us_per_sample:
    batch1: 724.495
    batch64: 53.716
  files:
  - name: README.md
    sha256: 11b56d5ed7a72d663fd522a3e51f5207e923166deb3fbe1edf5569bfec775733
  - name: bundle.json
    sha256: f3651519c241b649f5e7615f4a81c38afe0083a7b79ba431df1695756c1f77fd
  - name: cat0_classifier.npz
    sha256: 7f5794d63c68513a262a50c56663699d83922e29dd370dd030335e43879c6a1d
  - name: cat0_regressor.npz
    sha256: 6ed8baf7d11afca00002c2793033e5e652d00531fe9907a7c0300aa768fa5d22
  - name: cat1_classifier.npz
    sha256: c10582bf0679e466e1e3d5a13241334d8f478bd30c398dfb9d5da33a4a206bb7
  - name: cat1_regressor.npz
    sha256: ce9325e428378c3177a85debcd02e2bdef4e9ac76af8e63bfb57792f0ab7e65b
  - name: cat2_classifier.npz
    sha256: dad04b87c8319bc7ddecf1ddbd7e8ecdb5ab58ea3026860e92e4d315fb3efbcf
  - name: cat2_regressor.npz
    sha256: 89375a8de77c4f3dab11d52a3c57b197ebfab81734168a3eaed7ab4bf608d12b
  - name: cat3_classifier.npz
    sha256: 6ef7d8c9997198a345ea03a7b9a2991202cb3d460e2f3c144bca29bd1758ca84
  - name: cat3_regressor.npz
    sha256: d18d97e9e31af9ed6577ef75a1e6bbd780a995ed4fb2fe40ca737fb4e06c1b33
  - name: cat4_classifier.npz
    sha256: b01065c0e7d41e426857f5ee3c8bb8b2aed70a3eadeabb6d78c0120fc3cce509
  - name: cat4_regressor.npz
    sha256: b658e4d4a9e511f102ce6845ef4f05e16a31f76277f474700bba116b3d6b3564
  - name: cat5_classifier.npz
    sha256: 15b8e04267a1b19254bdb3aac26bbdf37580a923abfc841757df656b2483c0c5
  - name: cat5_regressor.npz
    sha256: ec0fa38cc1b26813637043e1e52dd92d06474862512a720966a5171df9d558aa
  - name: cat6_classifier.npz
    sha256: 10090f22e0f9bdbee41ffb82e9e9eac1a602550d86b1b3891b9d0ffff547001e
  - name: cat6_regressor.npz
    sha256: 46aebc9c51680d31329cf9e88892c74660701de9322bc79067adf442f7ebb1fd
  - name: cat7_classifier.npz
    sha256: 3496ac42e32d553872f7226d1ace320348e9e32b6e7b6c450caed665768a6530
  - name: cat7_regressor.npz
    sha256: 131e1ac6d5c0a373139a344155883e3a1e9b5551db0018d4ca6a835c8706e5de
  - name: cat8_classifier.npz
    sha256: 980ae7df9e8e4dbaf74a7224e10d518276c7c6a8d9f448b450dfaf92adbd44bd
  - name: cat8_regressor.npz
    sha256: 411263bd794640c6d46d97f2c51a92042d96fb71a3dbf75f2fd3d20b151329bf
  - name: cat9_classifier.npz
    sha256: b4b590df6424ca08fe33b1e9a185f2a24dba5bb329663e5291561482832c4ede
  - name: cat9_regressor.npz
    sha256: cd4425ad9a48237da81196ddde781a62bd84b83bad4d34916398dceea0b76d65
