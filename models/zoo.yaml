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
# the default model (`model=default`): the best on dataset v4's validation scenes, by `zoo.py
# rank`'s rule, of those within its latency budget. Every entry ships in the repository
# (`bundled`, weights stored compactly); a mirror (base_url, $DYNCONTACT_ZOO_URL or --base-url)
# serves the same files to `zoo.py download`
default: cdyn-v4-mlp3x256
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
- name: cdyn-v4-mlp3x256
  version: 8
  description: mlp3x256 per network (conf/arch/mlp3x256.yaml), trained on datasets/v4 with conf/train/default.yaml's
    recipe; thresholds at the planner's operating point (conf/threshold/default.yaml)
  dataset_version: v4
  bundled: models/zoo/cdyn-v4-mlp3x256
  metrics:
    mean_test_accuracy: 0.96746
    min_test_accuracy: 0.91549
    mean_test_balanced_accuracy: 0.90829
    min_test_balanced_accuracy: 0.5
    mean_test_roc_auc: 0.96463
    min_test_roc_auc: 0.82571
    mean_test_mae_objective: 848.94422
    max_test_mae_objective: 1473.32991
    mean_test_mae_com_mm: 9.8951
    max_test_mae_com_mm: 12.57061
    mean_test_mae_com_vel_mm_s: 15.92681
    max_test_mae_com_vel_mm_s: 30.11794
  held_out:
    split: test
    data: datasets/v4-heldout
    manifest_sha256: 111313cc518c60ba575b4bf6610815966422914716f4514dd26c1b841b89a124
    manifest_rows: 201324
    categories:
      0:
        n: 30684
        base_rate: 0.546148
        accuracy: 0.991298
        balanced_accuracy: 0.991275
        roc_auc: 0.999654
        mae_com_mm: 6.941071
        mae_com_vel_mm_s: 18.178815
        mae_objective: 1473.459967
        median_ae_objective: 2.046071
        median_re_objective: 0.372919
        spearman_objective: 0.967137
      1:
        n: 8032
        base_rate: 0.723481
        accuracy: 0.981698
        balanced_accuracy: 0.977755
        roc_auc: 0.998373
        mae_com_mm: 6.683671
        mae_com_vel_mm_s: 9.211839
        mae_objective: 1200.780983
        median_ae_objective: 0.29342
        median_re_objective: 0.246529
        spearman_objective: 0.956944
      2:
        n: 12901
        base_rate: 0.866444
        accuracy: 0.965352
        balanced_accuracy: 0.974605
        roc_auc: 0.996504
        mae_com_mm: 12.570626
        mae_com_vel_mm_s: 30.117626
        mae_objective: 1363.853137
        median_ae_objective: 0.519043
        median_re_objective: 0.25276
        spearman_objective: 0.976322
      3:
        n: 13684
        base_rate: 0.861444
        accuracy: 0.964192
        balanced_accuracy: 0.972356
        roc_auc: 0.995811
        mae_com_mm: 11.803755
        mae_com_vel_mm_s: 26.655825
        mae_objective: 1181.610411
        median_ae_objective: 0.449735
        median_re_objective: 0.199797
        spearman_objective: 0.980719
      4:
        n: 4151
        base_rate: 0.948205
        accuracy: 0.960491
        balanced_accuracy: 0.961578
        roc_auc: 0.99225
        mae_com_mm: 11.813156
        mae_com_vel_mm_s: 12.385449
        mae_objective: 666.128734
        median_ae_objective: 1.60025
        median_re_objective: 0.409626
        spearman_objective: 0.958084
      5:
        n: 4591
        base_rate: 0.992594
        accuracy: 0.915487
        balanced_accuracy: 0.869851
        roc_auc: 0.884373
        mae_com_mm: 12.040531
        mae_com_vel_mm_s: 13.942157
        mae_objective: 579.617749
        median_ae_objective: 2.006346
        median_re_objective: 0.516384
        spearman_objective: 0.936497
      6:
        n: 4387
        base_rate: 0.900388
        accuracy: 0.962389
        balanced_accuracy: 0.958762
        roc_auc: 0.994232
        mae_com_mm: 7.400372
        mae_com_vel_mm_s: 9.743265
        mae_objective: 859.445517
        median_ae_objective: 0.4151
        median_re_objective: 0.293342
        spearman_objective: 0.928847
      7:
        n: 9813
        base_rate: 0.99786
        accuracy: 0.936513
        balanced_accuracy: 0.968188
        roc_auc: 0.994704
        mae_com_mm: 8.709454
        mae_com_vel_mm_s: 11.658114
        mae_objective: 236.678002
        median_ae_objective: 0.398677
        median_re_objective: 0.270785
        spearman_objective: 0.932329
      8:
        n: 4799
        base_rate: 0.996874
        accuracy: 0.996874
        balanced_accuracy: 0.5
        roc_auc: 0.825711
        mae_com_mm: 9.885869
        mae_com_vel_mm_s: 10.185957
        mae_objective: 579.126951
        median_ae_objective: 1.009503
        median_re_objective: 0.264926
        spearman_objective: 0.956441
      9:
        n: 4169
        base_rate: 1.0
        accuracy: 1.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 11.151413
        mae_com_vel_mm_s: 17.268293
        mae_objective: 354.339742
        median_ae_objective: 1.306164
        median_re_objective: 0.305669
        spearman_objective: 0.940074
  validation:
    split: val
    data: datasets/v4-heldout
    manifest_sha256: 111313cc518c60ba575b4bf6610815966422914716f4514dd26c1b841b89a124
    manifest_rows: 201324
    categories:
      0:
        n: 30647
        base_rate: 0.561393
        accuracy: 0.990929
        balanced_accuracy: 0.991238
        roc_auc: 0.999655
        mae_com_mm: 7.213036
        mae_com_vel_mm_s: 19.728256
        mae_objective: 1846.385195
        median_ae_objective: 2.144143
        median_re_objective: 0.383733
        spearman_objective: 0.970009
      1:
        n: 8960
        base_rate: 0.74029
        accuracy: 0.983929
        balanced_accuracy: 0.980915
        roc_auc: 0.998164
        mae_com_mm: 6.1448
        mae_com_vel_mm_s: 6.996423
        mae_objective: 845.850376
        median_ae_objective: 0.266463
        median_re_objective: 0.235738
        spearman_objective: 0.954201
      2:
        n: 15052
        base_rate: 0.878754
        accuracy: 0.975153
        balanced_accuracy: 0.980666
        roc_auc: 0.997755
        mae_com_mm: 11.523816
        mae_com_vel_mm_s: 21.536365
        mae_objective: 824.758667
        median_ae_objective: 0.513069
        median_re_objective: 0.246881
        spearman_objective: 0.968226
      3:
        n: 14921
        base_rate: 0.873467
        accuracy: 0.978889
        balanced_accuracy: 0.983386
        roc_auc: 0.998192
        mae_com_mm: 10.287301
        mae_com_vel_mm_s: 22.31033
        mae_objective: 967.790012
        median_ae_objective: 0.439115
        median_re_objective: 0.195611
        spearman_objective: 0.980894
      4:
        n: 4933
        base_rate: 0.961078
        accuracy: 0.956213
        balanced_accuracy: 0.962228
        roc_auc: 0.992094
        mae_com_mm: 11.919976
        mae_com_vel_mm_s: 14.178551
        mae_objective: 881.13908
        median_ae_objective: 1.801757
        median_re_objective: 0.431368
        spearman_objective: 0.960072
      5:
        n: 4204
        base_rate: 0.969791
        accuracy: 0.921265
        balanced_accuracy: 0.87549
        roc_auc: 0.964593
        mae_com_mm: 10.484272
        mae_com_vel_mm_s: 11.541856
        mae_objective: 1300.391074
        median_ae_objective: 1.710437
        median_re_objective: 0.480912
        spearman_objective: 0.925052
      6:
        n: 4739
        base_rate: 0.924246
        accuracy: 0.961384
        balanced_accuracy: 0.94203
        roc_auc: 0.983911
        mae_com_mm: 7.315664
        mae_com_vel_mm_s: 8.047299
        mae_objective: 520.10913
        median_ae_objective: 0.397412
        median_re_objective: 0.286267
        spearman_objective: 0.935909
      7:
        n: 10220
        base_rate: 0.994521
        accuracy: 0.939824
        balanced_accuracy: 0.951987
        roc_auc: 0.987679
        mae_com_mm: 10.322417
        mae_com_vel_mm_s: 14.312346
        mae_objective: 586.185711
        median_ae_objective: 0.431075
        median_re_objective: 0.279543
        spearman_objective: 0.932434
      8:
        n: 5099
        base_rate: 0.99745
        accuracy: 0.99745
        balanced_accuracy: 0.5
        roc_auc: 0.908845
        mae_com_mm: 10.328926
        mae_com_vel_mm_s: 9.952127
        mae_objective: 450.121465
        median_ae_objective: 1.041643
        median_re_objective: 0.27165
        spearman_objective: 0.961821
      9:
        n: 5338
        base_rate: 0.991383
        accuracy: 0.991383
        balanced_accuracy: 0.5
        roc_auc: 0.141115
        mae_com_mm: 12.388166
        mae_com_vel_mm_s: 20.26598
        mae_objective: 957.91113
        median_ae_objective: 1.779212
        median_re_objective: 0.321322
        spearman_objective: 0.928816
  inference_us_per_sample:
    batch1: 92.564
    batch64: 9.514
  files:
  - name: README.md
    sha256: 80c76eda1cc90cc9a70fe15e9a0a13a71de0260d955ffe29acf9c0a4a0c8440e
  - name: bundle.json
    sha256: 378efd8ea1735808abfb997ac2bf3cad75bb56b996d018284385850a297ff26e
  - name: cat0_classifier.npz
    sha256: 0d6bc64cdeba31dbb5aad66ca5b07351eb7fe4b7ab9d7aa5f2aa4c5ceafbba19
  - name: cat0_regressor.npz
    sha256: 09ee78d311f26146e0f2e318a1aa441a3c2116750f10862a7a4a222fa127c6e1
  - name: cat1_classifier.npz
    sha256: c2104b05ff4fa152a1b8ed7eaef537c8ac1d99254c16549ebf62c658e3a0c2b2
  - name: cat1_regressor.npz
    sha256: 487d9c7d942bae424485073e9d96b19692752ed47cf4a20b870bbe30e2f5ebdc
  - name: cat2_classifier.npz
    sha256: aeda846c6c5eacb5814c9b70547492d694633a98e1819972db840bb7824637fa
  - name: cat2_regressor.npz
    sha256: 56a1a37853e04212809326dc2b86cb3feba0e60ee77c691d0825995a8fd40725
  - name: cat3_classifier.npz
    sha256: 29ea8d379295aababc490af67f56f6703e9193b211775966b98d7d4e9324a5cb
  - name: cat3_regressor.npz
    sha256: 4d6ad984f7e71eb84f1b4f856e891aaa1fc6e25e194b9e9013b683f1d7838ccf
  - name: cat4_classifier.npz
    sha256: 0d979429cef86d0b3abac8e4d0f3057b7362e6fdccd275bdbb30d2bde56a35e7
  - name: cat4_regressor.npz
    sha256: 194eab7ceb969057fd5a0345fd302da1c56df5f708e2b408993ca5050d001615
  - name: cat5_classifier.npz
    sha256: 9b9df5e8ed351eeb9b97ec238a28fb1a6092dff89b51d7fc1150e6e113861b73
  - name: cat5_regressor.npz
    sha256: 5fe58bb354954d73d530a17ff9eeba6dce5393a6d810e487c7d215a2b2a128ad
  - name: cat6_classifier.npz
    sha256: 7ead01033d1147dcac26d7bfb0a113d0be6a4d15c914892931d4fc4849bbab30
  - name: cat6_regressor.npz
    sha256: 2acf841a3ccaab78047481b219e1bc45c549dffa006e7a5100aa03b5f84fea7b
  - name: cat7_classifier.npz
    sha256: 4830eb3572ef0da83dd2408c05f66148ae1fab3b100c9b43b96181a997c89c08
  - name: cat7_regressor.npz
    sha256: 87c5c484616be78acbdfd223451db77760a3f81418f4ecbdff031e2db94e9751
  - name: cat8_classifier.npz
    sha256: 037abed7b3eaaf7df33e574bfdc920da9a5a8d8fec79ddc2dd84334b31643041
  - name: cat8_regressor.npz
    sha256: bb30b197ddcc628b3e0a8a98836ff5431389a75472f435006712dbcb5f061538
  - name: cat9_classifier.npz
    sha256: 941ba001fd0cd48667f2c8ed15f96bf3d400a406eba7052b6f97c9a2a963cb8b
  - name: cat9_regressor.npz
    sha256: e86651f2108bb8e50a7d70f5b50a47fdc2fabeee83bd23426086c4efcd91f572
- name: cdyn-v4-mlp3x192
  version: 8
  description: mlp3x192 per network (conf/arch/mlp3x192.yaml), trained on datasets/v4 with conf/train/default.yaml's
    recipe; thresholds at the planner's operating point (conf/threshold/default.yaml)
  dataset_version: v4
  bundled: models/zoo/cdyn-v4-mlp3x192
  metrics:
    mean_test_accuracy: 0.97042
    min_test_accuracy: 0.91832
    mean_test_balanced_accuracy: 0.90462
    min_test_balanced_accuracy: 0.5
    mean_test_roc_auc: 0.96415
    min_test_roc_auc: 0.85081
    mean_test_mae_objective: 1020.24925
    max_test_mae_objective: 2415.99037
    mean_test_mae_com_mm: 10.25957
    max_test_mae_com_mm: 12.85521
    mean_test_mae_com_vel_mm_s: 16.48273
    max_test_mae_com_vel_mm_s: 30.68241
  held_out:
    split: test
    data: datasets/v4-heldout
    manifest_sha256: 111313cc518c60ba575b4bf6610815966422914716f4514dd26c1b841b89a124
    manifest_rows: 201324
    categories:
      0:
        n: 30684
        base_rate: 0.546148
        accuracy: 0.990907
        balanced_accuracy: 0.990948
        roc_auc: 0.9997
        mae_com_mm: 7.554639
        mae_com_vel_mm_s: 19.262298
        mae_objective: 1675.277801
        median_ae_objective: 2.254905
        median_re_objective: 0.461133
        spearman_objective: 0.960846
      1:
        n: 8032
        base_rate: 0.723481
        accuracy: 0.976469
        balanced_accuracy: 0.975532
        roc_auc: 0.997815
        mae_com_mm: 7.011969
        mae_com_vel_mm_s: 9.470844
        mae_objective: 1139.746917
        median_ae_objective: 0.34526
        median_re_objective: 0.27808
        spearman_objective: 0.946601
      2:
        n: 12901
        base_rate: 0.866444
        accuracy: 0.972638
        balanced_accuracy: 0.975373
        roc_auc: 0.99714
        mae_com_mm: 12.855418
        mae_com_vel_mm_s: 30.679569
        mae_objective: 1429.808127
        median_ae_objective: 0.568194
        median_re_objective: 0.279378
        spearman_objective: 0.970972
      3:
        n: 13684
        base_rate: 0.861444
        accuracy: 0.962876
        balanced_accuracy: 0.976461
        roc_auc: 0.997604
        mae_com_mm: 12.254257
        mae_com_vel_mm_s: 27.652816
        mae_objective: 1172.839326
        median_ae_objective: 0.47781
        median_re_objective: 0.224571
        spearman_objective: 0.97938
      4:
        n: 4151
        base_rate: 0.948205
        accuracy: 0.960491
        balanced_accuracy: 0.965975
        roc_auc: 0.994895
        mae_com_mm: 12.209095
        mae_com_vel_mm_s: 13.082494
        mae_objective: 724.704891
        median_ae_objective: 1.846115
        median_re_objective: 0.475625
        spearman_objective: 0.947536
      5:
        n: 4591
        base_rate: 0.992594
        accuracy: 0.918318
        balanced_accuracy: 0.842085
        roc_auc: 0.852141
        mae_com_mm: 12.266108
        mae_com_vel_mm_s: 14.304573
        mae_objective: 481.71142
        median_ae_objective: 2.123234
        median_re_objective: 0.482962
        spearman_objective: 0.943619
      6:
        n: 4387
        base_rate: 0.900388
        accuracy: 0.950308
        balanced_accuracy: 0.951036
        roc_auc: 0.993101
        mae_com_mm: 7.631045
        mae_com_vel_mm_s: 9.695841
        mae_objective: 2414.222886
        median_ae_objective: 0.450954
        median_re_objective: 0.329343
        spearman_objective: 0.921453
      7:
        n: 9813
        base_rate: 0.99786
        accuracy: 0.974931
        balanced_accuracy: 0.96368
        roc_auc: 0.99413
        mae_com_mm: 9.113851
        mae_com_vel_mm_s: 11.962193
        mae_objective: 293.247009
        median_ae_objective: 0.408681
        median_re_objective: 0.286335
        spearman_objective: 0.925769
      8:
        n: 4799
        base_rate: 0.996874
        accuracy: 0.996874
        balanced_accuracy: 0.5
        roc_auc: 0.850808
        mae_com_mm: 10.445142
        mae_com_vel_mm_s: 10.739404
        mae_objective: 475.364854
        median_ae_objective: 1.122742
        median_re_objective: 0.292043
        spearman_objective: 0.951952
      9:
        n: 4169
        base_rate: 1.0
        accuracy: 1.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 11.308861
        mae_com_vel_mm_s: 18.06027
        mae_objective: 398.471184
        median_ae_objective: 1.39191
        median_re_objective: 0.332332
        spearman_objective: 0.934741
  validation:
    split: val
    data: datasets/v4-heldout
    manifest_sha256: 111313cc518c60ba575b4bf6610815966422914716f4514dd26c1b841b89a124
    manifest_rows: 201324
    categories:
      0:
        n: 30647
        base_rate: 0.561393
        accuracy: 0.990994
        balanced_accuracy: 0.991393
        roc_auc: 0.999678
        mae_com_mm: 7.812158
        mae_com_vel_mm_s: 20.760464
        mae_objective: 2003.99144
        median_ae_objective: 2.383959
        median_re_objective: 0.454762
        spearman_objective: 0.963418
      1:
        n: 8960
        base_rate: 0.74029
        accuracy: 0.981362
        balanced_accuracy: 0.981274
        roc_auc: 0.998309
        mae_com_mm: 6.421118
        mae_com_vel_mm_s: 7.266168
        mae_objective: 964.248118
        median_ae_objective: 0.308697
        median_re_objective: 0.267686
        spearman_objective: 0.942107
      2:
        n: 15052
        base_rate: 0.878754
        accuracy: 0.97967
        balanced_accuracy: 0.97875
        roc_auc: 0.9981
        mae_com_mm: 11.814402
        mae_com_vel_mm_s: 21.994889
        mae_objective: 892.528633
        median_ae_objective: 0.560068
        median_re_objective: 0.267606
        spearman_objective: 0.964006
      3:
        n: 14921
        base_rate: 0.873467
        accuracy: 0.972924
        balanced_accuracy: 0.981783
        roc_auc: 0.998451
        mae_com_mm: 10.798892
        mae_com_vel_mm_s: 22.868117
        mae_objective: 1303.071487
        median_ae_objective: 0.47365
        median_re_objective: 0.218423
        spearman_objective: 0.978907
      4:
        n: 4933
        base_rate: 0.961078
        accuracy: 0.955402
        balanced_accuracy: 0.959307
        roc_auc: 0.991185
        mae_com_mm: 12.263932
        mae_com_vel_mm_s: 15.015235
        mae_objective: 1023.226241
        median_ae_objective: 1.852126
        median_re_objective: 0.461815
        spearman_objective: 0.954273
      5:
        n: 4204
        base_rate: 0.969791
        accuracy: 0.922693
        balanced_accuracy: 0.876226
        roc_auc: 0.959639
        mae_com_mm: 10.742914
        mae_com_vel_mm_s: 11.401847
        mae_objective: 1205.00716
        median_ae_objective: 1.769699
        median_re_objective: 0.467523
        spearman_objective: 0.916858
      6:
        n: 4739
        base_rate: 0.924246
        accuracy: 0.95632
        balanced_accuracy: 0.943126
        roc_auc: 0.984217
        mae_com_mm: 7.486738
        mae_com_vel_mm_s: 7.98473
        mae_objective: 390.626868
        median_ae_objective: 0.451158
        median_re_objective: 0.312782
        spearman_objective: 0.924223
      7:
        n: 10220
        base_rate: 0.994521
        accuracy: 0.969276
        balanced_accuracy: 0.975674
        roc_auc: 0.992828
        mae_com_mm: 10.766476
        mae_com_vel_mm_s: 14.630284
        mae_objective: 602.881547
        median_ae_objective: 0.447274
        median_re_objective: 0.288168
        spearman_objective: 0.925704
      8:
        n: 5099
        base_rate: 0.99745
        accuracy: 0.99745
        balanced_accuracy: 0.5
        roc_auc: 0.915863
        mae_com_mm: 10.803358
        mae_com_vel_mm_s: 10.238444
        mae_objective: 470.349525
        median_ae_objective: 1.139549
        median_re_objective: 0.288572
        spearman_objective: 0.956589
      9:
        n: 5338
        base_rate: 0.991383
        accuracy: 0.991383
        balanced_accuracy: 0.5
        roc_auc: 0.119656
        mae_com_mm: 12.658631
        mae_com_vel_mm_s: 20.444283
        mae_objective: 981.098913
        median_ae_objective: 1.678409
        median_re_objective: 0.352482
        spearman_objective: 0.923794
  inference_us_per_sample:
    batch1: 82.436
    batch64: 6.361
  files:
  - name: README.md
    sha256: 4deaaaab06bf034a6d7b61af4c54a23cf1e8a640e072fb73fc28e6c70c146c7d
  - name: bundle.json
    sha256: c3314cabff71b2c398109b6ce3134c6e328e9ff471d57ca50fee904f4e4886ef
  - name: cat0_classifier.npz
    sha256: 6aeb1da31543cd5a3b07daf8faddd662e3bacfd8386e9dc0c779f9ae8200fbb5
  - name: cat0_regressor.npz
    sha256: c4a7905441f5ded91ebafbaa9b3bee9440486e3c3e0ba287dfb00ef034bdf32c
  - name: cat1_classifier.npz
    sha256: 5939158423e3dfd06c1baf33363c82ebf31bd9ccd1a117f366b7fb761adcc3d8
  - name: cat1_regressor.npz
    sha256: 162585f60705399bca576d6334a34f9baa9971a11c3bbee60be619b39afcd859
  - name: cat2_classifier.npz
    sha256: 2426d6456ba23042c238338b64e0db646cdfb8542305e7a03c48bdec961cf55e
  - name: cat2_regressor.npz
    sha256: f29324cd52afa34af2d50ece840d47a392d8bf52dc3f8ff1130070cc14c92ba5
  - name: cat3_classifier.npz
    sha256: 19155ab6da9c221a3f885dda5f6d2051aec0ec5d5444fb76aec6d67be755b956
  - name: cat3_regressor.npz
    sha256: c9cc2fd34af78d0fecdc7bd5adb8a7de4852b1397e2a418b17e652acde5a9d29
  - name: cat4_classifier.npz
    sha256: 65ced8ef0f153e38d99eac4cfa3f37a42654fa6bb3eb4f07583e64b5edf0ee32
  - name: cat4_regressor.npz
    sha256: ceda08316c8544f36dcf3e8506bee5c7af088a31e2e0bd30ca636c81bf1bcd2a
  - name: cat5_classifier.npz
    sha256: c6f8ffa248fbb5ec4b212371793f16f43cfe35d57c0aefe7f7a2946084103d8a
  - name: cat5_regressor.npz
    sha256: df028c20a10e446241c2a822973df64686b8f351ceba65c356649408eb95d83e
  - name: cat6_classifier.npz
    sha256: fd105bef01b9d26a51cf9565bfe80c947afe3fb49f24ea1dae0e2df01b406a65
  - name: cat6_regressor.npz
    sha256: d9bd8b4fd75456e89d46bb982c711831fcf52bf0cf09523cc6565e99a8247ddc
  - name: cat7_classifier.npz
    sha256: 72b8dd3f19a4503aded092055c1735db162144bef28a7bc6aa12f59499898393
  - name: cat7_regressor.npz
    sha256: ba9a7dd84305873e77d69643cff5f1bbd6405b2d4bd71b5182e06d24f737e2f6
  - name: cat8_classifier.npz
    sha256: 79b829ed549769536d889c4db3627fb81f43bebdaf4c3e3dd97738de267adaf1
  - name: cat8_regressor.npz
    sha256: a307d037283382ae986f78b9971863bf0919f0ea76a5212b50d3a9c155136fb8
  - name: cat9_classifier.npz
    sha256: b3f237304e4dd26a7e62b63e85af466802b514bcf9bc5d1d789d03980aa4c991
  - name: cat9_regressor.npz
    sha256: 805d7ab0a48280a13b091cca086f8862e43b71c21bca27c5cd7433dd335eb2d2
