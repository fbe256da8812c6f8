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
# rank`'s rule. Only it (and the v3 model that preceded it) ship in the repository; the other
# entries are fetched from a mirror (base_url, $DYNCONTACT_ZOO_URL or --base-url)
default: cdyn-v4-resmlp
models:
- name: cdyn-v4-resmlp
  version: 6
  description: 'Residual MLP (256-wide stem, 4 pre-LayerNorm residual blocks) per network, trained on
    dataset v4 (n = 48,000 since version 6: 1,036,912 rows, at least 48,000 per category; the recipe of
    conf/train/default.yaml, L1 regressor loss since version 3); the default model: the best on v4 validation
    scenes (models/leaderboard.py)'
  dataset_version: v4
  bundled: models/zoo/cdyn-v4-resmlp
  metrics:
    mean_test_accuracy: 0.8624
    min_test_accuracy: 0.07172
    mean_test_balanced_accuracy: 0.90728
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
    manifest_sha256: 615747610033de1e6fed6f1f7058923e98866b263c618fca7d033239e8faa508
    manifest_rows: 201324
    categories:
      0:
        n: 30684
        base_rate: 0.546148
        accuracy: 0.971418
        balanced_accuracy: 0.968579
        roc_auc: 0.999741
        mae_com_mm: 3.291664
        mae_com_vel_mm_s: 10.124947
      1:
        n: 8032
        base_rate: 0.723481
        accuracy: 0.971863
        balanced_accuracy: 0.953016
        roc_auc: 0.998079
        mae_com_mm: 4.801928
        mae_com_vel_mm_s: 8.456174
      2:
        n: 12901
        base_rate: 0.866444
        accuracy: 0.974266
        balanced_accuracy: 0.952503
        roc_auc: 0.994986
        mae_com_mm: 7.939796
        mae_com_vel_mm_s: 24.228103
      3:
        n: 13684
        base_rate: 0.861444
        accuracy: 0.976103
        balanced_accuracy: 0.963558
        roc_auc: 0.996544
        mae_com_mm: 8.219776
        mae_com_vel_mm_s: 21.72415
      4:
        n: 4151
        base_rate: 0.948205
        accuracy: 0.968441
        balanced_accuracy: 0.963572
        roc_auc: 0.991886
        mae_com_mm: 7.894208
        mae_com_vel_mm_s: 9.959043
      5:
        n: 4591
        base_rate: 0.992594
        accuracy: 0.771727
        balanced_accuracy: 0.885012
        roc_auc: 0.98573
        mae_com_mm: 9.159562
        mae_com_vel_mm_s: 14.060989
      6:
        n: 4387
        base_rate: 0.900388
        accuracy: 0.955095
        balanced_accuracy: 0.962852
        roc_auc: 0.994273
        mae_com_mm: 5.901302
        mae_com_vel_mm_s: 8.484357
      7:
        n: 9813
        base_rate: 0.99786
        accuracy: 0.968613
        balanced_accuracy: 0.984273
        roc_auc: 0.997087
        mae_com_mm: 6.704432
        mae_com_vel_mm_s: 10.595142
      8:
        n: 4799
        base_rate: 0.996874
        accuracy: 0.994791
        balanced_accuracy: 0.532184
        roc_auc: 0.897784
        mae_com_mm: 6.995405
        mae_com_vel_mm_s: 8.837117
      9:
        n: 4169
        base_rate: 1.0
        accuracy: 0.07172
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 8.199024
        mae_com_vel_mm_s: 14.949214
  validation:
    split: val
    data: datasets/v4-heldout
    manifest_sha256: 615747610033de1e6fed6f1f7058923e98866b263c618fca7d033239e8faa508
    manifest_rows: 201324
    categories:
      0:
        n: 30647
        base_rate: 0.561393
        accuracy: 0.977779
        balanced_accuracy: 0.974742
        roc_auc: 0.999769
        mae_com_mm: 3.647626
        mae_com_vel_mm_s: 11.548591
      1:
        n: 8960
        base_rate: 0.74029
        accuracy: 0.983147
        balanced_accuracy: 0.972437
        roc_auc: 0.998512
        mae_com_mm: 4.431005
        mae_com_vel_mm_s: 6.176045
      2:
        n: 15052
        base_rate: 0.878754
        accuracy: 0.984188
        balanced_accuracy: 0.969512
        roc_auc: 0.997945
        mae_com_mm: 7.042641
        mae_com_vel_mm_s: 16.329644
      3:
        n: 14921
        base_rate: 0.873467
        accuracy: 0.985122
        balanced_accuracy: 0.970195
        roc_auc: 0.998063
        mae_com_mm: 7.019424
        mae_com_vel_mm_s: 17.921578
      4:
        n: 4933
        base_rate: 0.961078
        accuracy: 0.962497
        balanced_accuracy: 0.958001
        roc_auc: 0.992131
        mae_com_mm: 7.881223
        mae_com_vel_mm_s: 11.353077
      5:
        n: 4204
        base_rate: 0.969791
        accuracy: 0.784967
        balanced_accuracy: 0.866248
        roc_auc: 0.963094
        mae_com_mm: 8.003674
        mae_com_vel_mm_s: 11.009933
      6:
        n: 4739
        base_rate: 0.924246
        accuracy: 0.944292
        balanced_accuracy: 0.948127
        roc_auc: 0.989122
        mae_com_mm: 5.743542
        mae_com_vel_mm_s: 8.073197
      7:
        n: 10220
        base_rate: 0.994521
        accuracy: 0.964481
        balanced_accuracy: 0.964384
        roc_auc: 0.992159
        mae_com_mm: 7.772504
        mae_com_vel_mm_s: 12.965653
      8:
        n: 5099
        base_rate: 0.99745
        accuracy: 0.997647
        balanced_accuracy: 0.615188
        roc_auc: 0.899876
        mae_com_mm: 7.484768
        mae_com_vel_mm_s: 8.379733
      9:
        n: 5338
        base_rate: 0.991383
        accuracy: 0.066504
        balanced_accuracy: 0.507645
        roc_auc: 0.286211
        mae_com_mm: 9.711482
        mae_com_vel_mm_s: 17.997459
  inference_us_per_sample:
    batch1: 524.322
    batch64: 72.966
  files:
  - name: bundle.json
    sha256: d75fc597642cc23e1c6e3a67085fe85e12fe09d47eb726e0de43a068bffcd90d
  - name: cat0_classifier.npz
    sha256: 8678d8eab5ddd2faaee44f5a4f27d5774d34e35d48440e41bcebdc4045af6a24
  - name: cat0_regressor.npz
    sha256: edf49a9a909c41560ef14603b998bc621993d6e9c42827e774278992a9eb327b
  - name: cat1_classifier.npz
    sha256: df380089eb4a59dd2e5feeba64f89c9c4e86ffefc00e0de7ed88e7b1d0e81265
  - name: cat1_regressor.npz
    sha256: 796fa3832ff1472c0d29a1d484a3aeb90749c27fb2d9dc0df037906194ab7b5d
  - name: cat2_classifier.npz
    sha256: 1d8ca5759404d2f72980829f96a1efea4efac41c244a8f368c51e61c6ef8c0c1
  - name: cat2_regressor.npz
    sha256: 033e1d7757b7240560b59db2f58daf1fbe22dafd5b6dded4ab7fa77cf26d8b19
  - name: cat3_classifier.npz
    sha256: c2568c7b582094127bb4fdb449c7697c868f25ad5394a04da29ffa42bab39b59
  - name: cat3_regressor.npz
    sha256: cc447ea1d817a4783cfca78b8e48c11f5a0b4a5729cb54fae75b2f188039d1bc
  - name: cat4_classifier.npz
    sha256: 1021de3bec69e4588b58850a9ea95af227d466375b01b16ae9751034247d23cb
  - name: cat4_regressor.npz
    sha256: 0a6d79c2284e0c661c50d93133422f90ab1df3b4d5b68a9032549c520003865c
  - name: cat5_classifier.npz
    sha256: dbdd4b0e5085d621be0e5771b9edf25a85a4d3a533bc0c757355ebc6f7fe8d63
  - name: cat5_regressor.npz
    sha256: 7242944bbd6a5f774f7ef7546aa9ad6ba436a1bd28f065641b70717491530213
  - name: cat6_classifier.npz
    sha256: 15ab0f28a628d14d2a1ba847a4187ed6e5edf2dc87f12935d0cfae524a2d16d8
  - name: cat6_regressor.npz
    sha256: 9f3c952f1bac602a6b0be042153c5884a3d3fd248708816e2b324384119ff6c1
  - name: cat7_classifier.npz
    sha256: 6554e3b46afa63475620e7c8c64ce7e44943b4aded3b6f4ada7b64a6b461c9b0
  - name: cat7_regressor.npz
    sha256: 1d41c73e38ccb53328c9c1ff0421e96849c204e93909300c740480e7615cd26a
  - name: cat8_classifier.npz
    sha256: b17984598097e11106b206d28459088d417de98312955161fa694320e895d21c
  - name: cat8_regressor.npz
    sha256: 1d88a0df9bf7527b999879618e39772d72472ac26d7be9ede7adb38fcea45484
  - name: cat9_classifier.npz
    sha256: 0bc934ec241e5dec4309e2068c5f54dfb3155d43ea10c3d28422b7f2e046d666
  - name: cat9_regressor.npz
    sha256: 1422ed662c0a1a8715acd862c7a2ab708979219e8b86b99b0aae5a6a05abf8d4
- name: cdyn-v4-mlp3x256
  version: 6
  description: 'The paper''s architecture (3 x 256 ReLU MLP per network) trained on dataset v4 (n = 48,000
    since version 6: 1,036,912 rows) with the same recipe'
  dataset_version: v4
  metrics:
    mean_test_accuracy: 0.86252
    min_test_accuracy: 0.0
    mean_test_balanced_accuracy: 0.90145
    min_test_balanced_accuracy: 0.49948
    mean_test_roc_auc: 0.97474
    min_test_roc_auc: 0.85524
    mean_test_mae_objective: 742.42232
    max_test_mae_objective: 1347.65858
    mean_test_mae_com_mm: 9.10081
    max_test_mae_com_mm: 11.61911
    mean_test_mae_com_vel_mm_s: 14.55273
    max_test_mae_com_vel_mm_s: 26.71081
  held_out:
    split: test
    data: datasets/v4-heldout
    manifest_sha256: 615747610033de1e6fed6f1f7058923e98866b263c618fca7d033239e8faa508
    manifest_rows: 201324
    categories:
      0:
        n: 30684
        base_rate: 0.546148
        accuracy: 0.968062
        balanced_accuracy: 0.964954
        roc_auc: 0.999562
        mae_com_mm: 5.649707
        mae_com_vel_mm_s: 15.391265
      1:
        n: 8032
        base_rate: 0.723481
        accuracy: 0.978586
        balanced_accuracy: 0.967537
        roc_auc: 0.99835
        mae_com_mm: 6.225769
        mae_com_vel_mm_s: 8.878023
      2:
        n: 12901
        base_rate: 0.866444
        accuracy: 0.974033
        balanced_accuracy: 0.956787
        roc_auc: 0.995589
        mae_com_mm: 10.882614
        mae_com_vel_mm_s: 26.710807
      3:
        n: 13684
        base_rate: 0.861444
        accuracy: 0.978004
        balanced_accuracy: 0.96621
        roc_auc: 0.996732
        mae_com_mm: 10.573467
        mae_com_vel_mm_s: 24.016027
      4:
        n: 4151
        base_rate: 0.948205
        accuracy: 0.974464
        balanced_accuracy: 0.968946
        roc_auc: 0.993065
        mae_com_mm: 10.493913
        mae_com_vel_mm_s: 10.835322
      5:
        n: 4591
        base_rate: 0.992594
        accuracy: 0.841211
        balanced_accuracy: 0.847032
        roc_auc: 0.944591
        mae_com_mm: 11.619111
        mae_com_vel_mm_s: 13.456775
      6:
        n: 4387
        base_rate: 0.900388
        accuracy: 0.942786
        balanced_accuracy: 0.956017
        roc_auc: 0.99328
        mae_com_mm: 7.228144
        mae_com_vel_mm_s: 9.015565
      7:
        n: 9813
        base_rate: 0.99786
        accuracy: 0.97218
        balanced_accuracy: 0.98606
        roc_auc: 0.996255
        mae_com_mm: 8.208938
        mae_com_vel_mm_s: 10.895248
      8:
        n: 4799
        base_rate: 0.996874
        accuracy: 0.995832
        balanced_accuracy: 0.499477
        roc_auc: 0.85524
        mae_com_mm: 9.198388
        mae_com_vel_mm_s: 9.655392
      9:
        n: 4169
        base_rate: 1.0
        accuracy: 0.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 10.928038
        mae_com_vel_mm_s: 16.672833
  validation:
    split: val
    data: datasets/v4-heldout
    manifest_sha256: 615747610033de1e6fed6f1f7058923e98866b263c618fca7d033239e8faa508
    manifest_rows: 201324
    categories:
      0:
        n: 30647
        base_rate: 0.561393
        accuracy: 0.977192
        balanced_accuracy: 0.974219
        roc_auc: 0.999623
        mae_com_mm: 5.937891
        mae_com_vel_mm_s: 16.848569
      1:
        n: 8960
        base_rate: 0.74029
        accuracy: 0.981808
        balanced_accuracy: 0.971532
        roc_auc: 0.998305
        mae_com_mm: 5.772557
        mae_com_vel_mm_s: 6.656825
      2:
        n: 15052
        base_rate: 0.878754
        accuracy: 0.982859
        balanced_accuracy: 0.968756
        roc_auc: 0.997493
        mae_com_mm: 9.935939
        mae_com_vel_mm_s: 18.740635
      3:
        n: 14921
        base_rate: 0.873467
        accuracy: 0.985055
        balanced_accuracy: 0.970157
        roc_auc: 0.997998
        mae_com_mm: 9.113582
        mae_com_vel_mm_s: 19.912359
      4:
        n: 4933
        base_rate: 0.961078
        accuracy: 0.96716
        balanced_accuracy: 0.960427
        roc_auc: 0.991428
        mae_com_mm: 10.474148
        mae_com_vel_mm_s: 12.385246
      5:
        n: 4204
        base_rate: 0.969791
        accuracy: 0.874405
        balanced_accuracy: 0.91236
        roc_auc: 0.969607
        mae_com_mm: 10.46349
        mae_com_vel_mm_s: 11.692881
      6:
        n: 4739
        base_rate: 0.924246
        accuracy: 0.941338
        balanced_accuracy: 0.946529
        roc_auc: 0.986886
        mae_com_mm: 7.098414
        mae_com_vel_mm_s: 8.020775
      7:
        n: 10220
        base_rate: 0.994521
        accuracy: 0.970646
        balanced_accuracy: 0.967483
        roc_auc: 0.993644
        mae_com_mm: 9.650758
        mae_com_vel_mm_s: 13.83395
      8:
        n: 5099
        base_rate: 0.99745
        accuracy: 0.997254
        balanced_accuracy: 0.499902
        roc_auc: 0.908799
        mae_com_mm: 9.407928
        mae_com_vel_mm_s: 9.057254
      9:
        n: 5338
        base_rate: 0.991383
        accuracy: 0.010491
        balanced_accuracy: 0.479395
        roc_auc: 0.156528
        mae_com_mm: 12.444776
        mae_com_vel_mm_s: 19.406371
  inference_us_per_sample:
    batch1: 78.0
    batch64: 13.073
  files:
  - name: bundle.json
    sha256: 0b140ba7901f494ceaf4448ca7282baab5fcf182126ab1f7f482c63a1003c361
  - name: cat0_classifier.npz
    sha256: 8f5c6843a22a2397eb7fdda79aa6fb171a57f6fbc91c03ff86604994a74c4f76
  - name: cat0_regressor.npz
    sha256: 3df4118086f69e78dadd4325638c5a3cb7336019c858256afb3b8483029a69b1
  - name: cat1_classifier.npz
    sha256: 024ed46aa9efd2fda1b9876542c616db899fca3f70fd81966d7571dddc0db0e2
  - name: cat1_regressor.npz
    sha256: 9743db81d0cdd531ed25d4c81ff4198ae869adb8ea8c0e89346a3b28ad37754c
  - name: cat2_classifier.npz
    sha256: ba85e701440670a99acebb84e1fd38d6083f57e785bdf64ad820ea794f6237c6
  - name: cat2_regressor.npz
    sha256: 73c8c5473b59445f9241799d66176377c3316c199e4bc30b57da9480d6ed1130
  - name: cat3_classifier.npz
    sha256: a9ed49c322430aeb6f11ce0a4db578c79f097030ecc1906f175da14fd1404e27
  - name: cat3_regressor.npz
    sha256: 58c8044a216a651f2ffb878de71276010e32276e21ac7cd20939361b0bc46a19
  - name: cat4_classifier.npz
    sha256: c1bd5956e9cf95d32af07141472dcd223af9c56d5e2594f5fba51c2855a3f301
  - name: cat4_regressor.npz
    sha256: 0ca868c3fe893d86171e42262e3da279541cdd6338094e5ac1168d406892dc98
  - name: cat5_classifier.npz
    sha256: 05216dac09e1965bf134a0eb30e86f4c7b5c26c4cb8748b7cfe3dccf781de4eb
  - name: cat5_regressor.npz
    sha256: 0c9d1ea67a5f737be7ec6c529ac87ee186d3143db8a98d2bdaa9b00c3d29c442
  - name: cat6_classifier.npz
    sha256: 17367dd30176b7463966c00e3bfeb30f8f66394c6b4664d325bc6bd82177fe3f
  - name: cat6_regressor.npz
    sha256: 8821e1691e6677c04055790d9ce0fc8125dbcf1ea554216f50d49e57bbcc4784
  - name: cat7_classifier.npz
    sha256: 540e7a9a30e31ae045663ff22d31f385120e68e526f9ac29418db7f462ae66da
  - name: cat7_regressor.npz
    sha256: c02aed09430b7151d84181e437879d7313db0662cb562583c25a6c88facab636
  - name: cat8_classifier.npz
    sha256: b5a0f1304cb047f86eb2b94833779b028c70e9213bd14e53c2d17381d4a17d4c
  - name: cat8_regressor.npz
    sha256: 35ced3301b88c2b6cc9e72fb59b18514f9422d2e432ff7d170fdec5f7e5f1a82
  - name: cat9_classifier.npz
    sha256: 63596cc276abb945502c1d773ca4c554879add3c196b9bf12e18182ea80bf935
  - name: cat9_regressor.npz
    sha256: 2b81bf1ce613bba79174108dd61378e89309db1a7907c540b04672128d3c32f5
- name: cdyn-v4-mlp4x512
  version: 5
  description: 4 x 512 ReLU MLP per network (wider and deeper) trained on dataset v4 (n = 24,000) with
    the same recipe
  dataset_version: v4
  metrics:
    mean_test_accuracy: 0.97533
    min_test_accuracy: 0.95471
    mean_test_balanced_accuracy: 0.82999
    min_test_balanced_accuracy: 0.49774
    mean_test_roc_auc: 0.94207
    min_test_roc_auc: 0.71512
    mean_test_mae_objective: 852.67803
    max_test_mae_objective: 1608.49955
    mean_test_mae_com_mm: 10.837
    max_test_mae_com_mm: 15.55962
    mean_test_mae_com_vel_mm_s: 17.81561
    max_test_mae_com_vel_mm_s: 30.35053
  held_out:
    split: test
    data: datasets/v4-heldout
    manifest_sha256: 615747610033de1e6fed6f1f7058923e98866b263c618fca7d033239e8faa508
    manifest_rows: 201324
    categories:
      0:
        n: 30684
        base_rate: 0.546148
        accuracy: 0.960012
        balanced_accuracy: 0.95614
        roc_auc: 0.999038
        mae_com_mm: 5.927608
        mae_com_vel_mm_s: 15.872253
      1:
        n: 8032
        base_rate: 0.723481
        accuracy: 0.963645
        balanced_accuracy: 0.944695
        roc_auc: 0.995147
        mae_com_mm: 7.010976
        mae_com_vel_mm_s: 9.546982
      2:
        n: 12901
        base_rate: 0.866444
        accuracy: 0.974886
        balanced_accuracy: 0.942797
        roc_auc: 0.995636
        mae_com_mm: 11.822207
        mae_com_vel_mm_s: 30.017381
      3:
        n: 13684
        base_rate: 0.861444
        accuracy: 0.971573
        balanced_accuracy: 0.956502
        roc_auc: 0.995679
        mae_com_mm: 11.501655
        mae_com_vel_mm_s: 26.590968
      4:
        n: 4151
        base_rate: 0.948205
        accuracy: 0.96796
        balanced_accuracy: 0.958921
        roc_auc: 0.984363
        mae_com_mm: 11.610983
        mae_com_vel_mm_s: 12.598463
      5:
        n: 4591
        base_rate: 0.992594
        accuracy: 0.988891
        balanced_accuracy: 0.541923
        roc_auc: 0.855929
        mae_com_mm: 14.155883
        mae_com_vel_mm_s: 16.363017
      6:
        n: 4387
        base_rate: 0.900388
        accuracy: 0.95897
        balanced_accuracy: 0.94974
        roc_auc: 0.989488
        mae_com_mm: 8.104113
        mae_com_vel_mm_s: 9.080064
      7:
        n: 9813
        base_rate: 0.99786
        accuracy: 0.99786
        balanced_accuracy: 0.737585
        roc_auc: 0.962885
        mae_com_mm: 9.456545
        mae_com_vel_mm_s: 12.508158
      8:
        n: 4799
        base_rate: 0.996874
        accuracy: 0.996874
        balanced_accuracy: 0.5
        roc_auc: 0.629536
        mae_com_mm: 10.714697
        mae_com_vel_mm_s: 10.824722
      9:
        n: 4169
        base_rate: 1.0
        accuracy: 1.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 13.864626
        mae_com_vel_mm_s: 20.085272
  validation:
    split: val
    data: datasets/v4-heldout
    manifest_sha256: 615747610033de1e6fed6f1f7058923e98866b263c618fca7d033239e8faa508
    manifest_rows: 201324
    categories:
      0:
        n: 30647
        base_rate: 0.561393
        accuracy: 0.971123
        balanced_accuracy: 0.967333
        roc_auc: 0.999258
        mae_com_mm: 6.253474
        mae_com_vel_mm_s: 17.408655
      1:
        n: 8960
        base_rate: 0.74029
        accuracy: 0.977232
        balanced_accuracy: 0.963839
        roc_auc: 0.996081
        mae_com_mm: 6.429889
        mae_com_vel_mm_s: 7.188072
      2:
        n: 15052
        base_rate: 0.878754
        accuracy: 0.98359
        balanced_accuracy: 0.960669
        roc_auc: 0.997393
        mae_com_mm: 10.86525
        mae_com_vel_mm_s: 21.307647
      3:
        n: 14921
        base_rate: 0.873467
        accuracy: 0.982843
        balanced_accuracy: 0.964815
        roc_auc: 0.99594
        mae_com_mm: 10.109319
        mae_com_vel_mm_s: 22.653204
      4:
        n: 4933
        base_rate: 0.961078
        accuracy: 0.961484
        balanced_accuracy: 0.939983
        roc_auc: 0.983242
        mae_com_mm: 11.673527
        mae_com_vel_mm_s: 14.302358
      5:
        n: 4204
        base_rate: 0.969791
        accuracy: 0.976927
        balanced_accuracy: 0.61811
        roc_auc: 0.889181
        mae_com_mm: 13.239852
        mae_com_vel_mm_s: 12.881995
      6:
        n: 4739
        base_rate: 0.924246
        accuracy: 0.955054
        balanced_accuracy: 0.936048
        roc_auc: 0.983019
        mae_com_mm: 8.351688
        mae_com_vel_mm_s: 8.278157
      7:
        n: 10220
        base_rate: 0.994521
        accuracy: 0.994423
        balanced_accuracy: 0.588745
        roc_auc: 0.876592
        mae_com_mm: 11.045514
        mae_com_vel_mm_s: 15.263773
      8:
        n: 5099
        base_rate: 0.99745
        accuracy: 0.997254
        balanced_accuracy: 0.499902
        roc_auc: 0.837503
        mae_com_mm: 11.137955
        mae_com_vel_mm_s: 10.555197
      9:
        n: 5338
        base_rate: 0.991383
        accuracy: 0.991383
        balanced_accuracy: 0.5
        roc_auc: 0.046025
        mae_com_mm: 14.834122
        mae_com_vel_mm_s: 22.636169
  inference_us_per_sample:
    batch1: 392.82
    batch64: 60.089
  files:
  - name: bundle.json
    sha256: 6f4e8b4967bc06098a21951c4a1d805a69236c74c9e178e0954142a8fffe86ae
  - name: cat0_classifier.npz
    sha256: 5dcdfd01c9ae056f73baf6aa760acc3656df8c3e47d8af3ea0bba16d56118a43
  - name: cat0_regressor.npz
    sha256: 4811632b3bcbf429c47da8d0c89129fa2ea8cb25cc5dbae4efefe608556eed99
  - name: cat1_classifier.npz
    sha256: e40f4e30dc8f8e0503493e3e50d890225ab33f6baa533d399564040c91d7b435
  - name: cat1_regressor.npz
    sha256: 7671d3dc68068aaf953af05062d1264a4586f1d4111208ad3cb71918ba19d499
  - name: cat2_classifier.npz
    sha256: b6d1a8bf7306212048a6ad059fd3a6d0e7346e4ab25d02311962cbec1c18d3e5
  - name: cat2_regressor.npz
    sha256: fe249bcad8c67cdddc94a37deec2f1affa450ed8c8574db3a42e77276fc8ba4a
  - name: cat3_classifier.npz
    sha256: b0c642fcda2e722f810cfde3cbb978d702eee24ac8083be4a40a9d5c03713ea7
  - name: cat3_regressor.npz
    sha256: e56c3b5a879bef83e9b3decc28dcbafdc991373413585602656a40ac9425984b
  - name: cat4_classifier.npz
    sha256: df3d6599262b86111bce276eb25745575c89aafe0b4ed3e76b8c0bd71139e80a
  - name: cat4_regressor.npz
    sha256: dec95b8c27faefaf49adfc877be0457968114313c000dacda359dbd2a2143a69
  - name: cat5_classifier.npz
    sha256: 6469a4b6fca3b72b32e6d97d6f795ba95950555fc694da09e554a6032c897da5
  - name: cat5_regressor.npz
    sha256: b0931c9e46c285e9029f90a8dc6d8ad4b1f35352d6e2faeb9aa5f237b7f64c2e
  - name: cat6_classifier.npz
    sha256: a7e3e1777e88b37d7d697cdcacce29c660e78b2aaae210ce46fcc32e602e3a27
  - name: cat6_regressor.npz
    sha256: d23bb1410dfb0857449a389b95d741d9ff4ce3b4cd45d602584fcdc858539b3c
  - name: cat7_classifier.npz
    sha256: 05d1db477f60c7c3d76379509446dde9da07a79002cab48361b6484c5eb67fe3
  - name: cat7_regressor.npz
    sha256: 385d1dddecc5fad5af06c6401cb1ad3f83ab5248328ca092d26a9b3156c1d6cd
  - name: cat8_classifier.npz
    sha256: 52823de3659d061ff56df8b34f63bc81b581cbf40ffc0d93864313da2375d495
  - name: cat8_regressor.npz
    sha256: 49d0b014e35a060cb79cb67662444754d128eda9fed4fb221ee77d67c1854c2e
  - name: cat9_classifier.npz
    sha256: 357a2e372101cb849eda4168b444212d6ab4ade56bc6d5d0b074075b29b80ce6
  - name: cat9_regressor.npz
    sha256: df06590e9a940c741e2ca80e25375d5e5e33e35a099e2e8e91de71374dd25e64
- name: cdyn-mlp3x256
  version: 4
  description: The paper's architecture (3 x 256 ReLU MLP per network; dropout 0.1 and weight decay 0.05
    while training; the objective learned as log1p(J / median), weight 0.5 in the regressor loss, bounded
    by the largest objective trained on) trained on dataset v3 (the optimizer's objective in the paper's
    SI units); the default until zoo v4 models were ranked (issue 15)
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
- name: cdyn-v4-resmlp-physics
  version: 2
  description: 'resmlp (256-wide stem, 4 pre-LayerNorm residual blocks) with physics inputs: the forced
    CoM accelerations of the held and of the final stance (planner.forced: the smallest acceleration the
    contacts'' friction pyramids allow, zero where the stance can stand still) appended to the raw features;
    trained on dataset v4 (n = 48,000 since version 2: 1,036,912 rows) with zoo version 5''s recipe (conf/train/default.yaml)'
  dataset_version: v4
  metrics:
    mean_test_accuracy: 0.90488
    min_test_accuracy: 0.34493
    mean_test_balanced_accuracy: 0.90277
    min_test_balanced_accuracy: 0.5
    mean_test_roc_auc: 0.97834
    min_test_roc_auc: 0.88951
    mean_test_mae_objective: 698.55202
    max_test_mae_objective: 1205.72821
    mean_test_mae_com_mm: 6.81569
    max_test_mae_com_mm: 8.6611
    mean_test_mae_com_vel_mm_s: 12.48872
    max_test_mae_com_vel_mm_s: 24.10685
  held_out:
    split: test
    data: datasets/v4-heldout
    manifest_sha256: 615747610033de1e6fed6f1f7058923e98866b263c618fca7d033239e8faa508
    manifest_rows: 201324
    categories:
      0:
        n: 30684
        base_rate: 0.546148
        accuracy: 0.971679
        balanced_accuracy: 0.968824
        roc_auc: 0.999764
        mae_com_mm: 3.174059
        mae_com_vel_mm_s: 9.651009
      1:
        n: 8032
        base_rate: 0.723481
        accuracy: 0.973855
        balanced_accuracy: 0.95328
        roc_auc: 0.998803
        mae_com_mm: 4.685835
        mae_com_vel_mm_s: 8.493324
      2:
        n: 12901
        base_rate: 0.866444
        accuracy: 0.980932
        balanced_accuracy: 0.960523
        roc_auc: 0.997035
        mae_com_mm: 7.840973
        mae_com_vel_mm_s: 24.106847
      3:
        n: 13684
        base_rate: 0.861444
        accuracy: 0.983484
        balanced_accuracy: 0.972932
        roc_auc: 0.998047
        mae_com_mm: 8.145532
        mae_com_vel_mm_s: 21.428172
      4:
        n: 4151
        base_rate: 0.948205
        accuracy: 0.96266
        balanced_accuracy: 0.94953
        roc_auc: 0.989195
        mae_com_mm: 7.720105
        mae_com_vel_mm_s: 9.128906
      5:
        n: 4591
        base_rate: 0.992594
        accuracy: 0.875626
        balanced_accuracy: 0.864368
        roc_auc: 0.937297
        mae_com_mm: 8.661098
        mae_com_vel_mm_s: 11.059955
      6:
        n: 4387
        base_rate: 0.900388
        accuracy: 0.973102
        balanced_accuracy: 0.962676
        roc_auc: 0.996252
        mae_com_mm: 5.995184
        mae_com_vel_mm_s: 8.421206
      7:
        n: 9813
        base_rate: 0.99786
        accuracy: 0.985631
        balanced_accuracy: 0.9928
        roc_auc: 0.999154
        mae_com_mm: 6.473296
        mae_com_vel_mm_s: 10.370073
      8:
        n: 4799
        base_rate: 0.996874
        accuracy: 0.996874
        balanced_accuracy: 0.5
        roc_auc: 0.889507
        mae_com_mm: 6.859247
        mae_com_vel_mm_s: 8.035243
      9:
        n: 4169
        base_rate: 1.0
        accuracy: 0.344927
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 8.601621
        mae_com_vel_mm_s: 14.192436
  validation:
    split: val
    data: datasets/v4-heldout
    manifest_sha256: 615747610033de1e6fed6f1f7058923e98866b263c618fca7d033239e8faa508
    manifest_rows: 201324
    categories:
      0:
        n: 30647
        base_rate: 0.561393
        accuracy: 0.97804
        balanced_accuracy: 0.974975
        roc_auc: 0.999811
        mae_com_mm: 3.449828
        mae_com_vel_mm_s: 11.08966
      1:
        n: 8960
        base_rate: 0.74029
        accuracy: 0.986719
        balanced_accuracy: 0.974849
        roc_auc: 0.998499
        mae_com_mm: 4.21777
        mae_com_vel_mm_s: 6.209117
      2:
        n: 15052
        base_rate: 0.878754
        accuracy: 0.986978
        balanced_accuracy: 0.971099
        roc_auc: 0.998519
        mae_com_mm: 7.020539
        mae_com_vel_mm_s: 16.626159
      3:
        n: 14921
        base_rate: 0.873467
        accuracy: 0.98425
        balanced_accuracy: 0.969697
        roc_auc: 0.998395
        mae_com_mm: 6.966385
        mae_com_vel_mm_s: 17.720908
      4:
        n: 4933
        base_rate: 0.961078
        accuracy: 0.960876
        balanced_accuracy: 0.957157
        roc_auc: 0.99352
        mae_com_mm: 7.871727
        mae_com_vel_mm_s: 10.465172
      5:
        n: 4204
        base_rate: 0.969791
        accuracy: 0.837774
        balanced_accuracy: 0.893474
        roc_auc: 0.978097
        mae_com_mm: 7.606435
        mae_com_vel_mm_s: 10.025841
      6:
        n: 4739
        base_rate: 0.924246
        accuracy: 0.976366
        balanced_accuracy: 0.965478
        roc_auc: 0.985789
        mae_com_mm: 5.984126
        mae_com_vel_mm_s: 7.955949
      7:
        n: 10220
        base_rate: 0.994521
        accuracy: 0.985323
        balanced_accuracy: 0.974862
        roc_auc: 0.994527
        mae_com_mm: 7.562734
        mae_com_vel_mm_s: 12.009651
      8:
        n: 5099
        base_rate: 0.99745
        accuracy: 0.99745
        balanced_accuracy: 0.5
        roc_auc: 0.886566
        mae_com_mm: 7.321713
        mae_com_vel_mm_s: 7.972696
      9:
        n: 5338
        base_rate: 0.991383
        accuracy: 0.278381
        balanced_accuracy: 0.614504
        roc_auc: 0.737454
        mae_com_mm: 9.248253
        mae_com_vel_mm_s: 15.72296
  inference_us_per_sample:
    batch1: 1081.777
    batch64: 170.562
  files:
  - name: bundle.json
    sha256: de1fa3560993b9085b096965ea7c96f7fba149ab486ba03a5ef546325126aa86
  - name: cat0_classifier.npz
    sha256: 6d40c61236ed13846cad4749fd047f02884c9f30da80c66ea3ca71d799f4a2c8
  - name: cat0_regressor.npz
    sha256: 78217442ad1f93417e8e81ff9ffafacdb740c13f903734ae23e2451303511d33
  - name: cat1_classifier.npz
    sha256: d81bfb4013e8449d488649596f5e7168ad7c2901d72fb309a1be96f0fa00a6f3
  - name: cat1_regressor.npz
    sha256: 1bca06923f0a3ed6c00babbccff7dafd1787ba2bf59a21ceada85965f67a6a6c
  - name: cat2_classifier.npz
    sha256: 4ac5cbd7d25dad37affdd4d42ea7d0c3d5c0e84f02e03780c46693bbd72c74d7
  - name: cat2_regressor.npz
    sha256: 3f39dd44e94443315ff5a352ad7575ea8f02928a8d9602f1df3c3bc8d8bdb7d3
  - name: cat3_classifier.npz
    sha256: 58cb152414f720f714ee34a7ac674199e3195aa6769759db1eec52ac1934ab14
  - name: cat3_regressor.npz
    sha256: 92882f1badc1a31aab17c14642280933123c7891b91216345ca80eeb0079590c
  - name: cat4_classifier.npz
    sha256: 36d9dceb2d0477cebf0dbba65e638a680ef6c944298315d2c5b4d39862cc78f5
  - name: cat4_regressor.npz
    sha256: 9b2c7122d2899a5225ef295d6ee1794ca29ef1a2dc5a7bf7f8b8de2144f21ba5
  - name: cat5_classifier.npz
    sha256: ad52d1672021bc0f9863aa1b4f36d4e03353f07cc417dcf66c31d1923d011c1a
  - name: cat5_regressor.npz
    sha256: 1835101fca100bcb3bab6d826e94faf4cc5459408b878fed9b0ad99ec8a6011f
  - name: cat6_classifier.npz
    sha256: 04fe79030161382a886a7cd6be5a139d274061a422dd3847b2aae207366b9a78
  - name: cat6_regressor.npz
    sha256: b0e6f35a4b0918c6b08b1a714c632e590e9ce5b4dc60e7acb5badde78bc149b4
  - name: cat7_classifier.npz
    sha256: 51d191bafb886b3d35b1d0f51652ff357f2ab2ee336ac1b07f3a52558bae1d86
  - name: cat7_regressor.npz
    sha256: 4ada0280d5b57e3c5bd0b343eb1f0674d37db9dd0320acd499f656c7d78ef66f
  - name: cat8_classifier.npz
    sha256: 9f713ef61caad3457381c88fac6232a062314bd6cb7fb5de7a19d953ad30cc28
  - name: cat8_regressor.npz
    sha256: 71f021a43d93df933578236d4d27af8bd038b223e04badfc414ff8821e2ab8b2
  - name: cat9_classifier.npz
    sha256: bfe80e0b7d87f72f7db1601d537ce018ef37bed2ad404a00ebacb189cf8145a1
  - name: cat9_regressor.npz
    sha256: ebc0bdad82610da8a0c4fad1f63653edbc09612866febbc9f833d30f12e49284
- name: cdyn-v4-ensemble
  version: 1
  description: 'Ensemble of cdyn-v4-resmlp version 6 and cdyn-v4-resmlp-physics version 2 (both trained
    on dataset v4 at n = 48,000): each category''s classifier probability and regressor outputs the members''
    mean, its thresholds chosen on the averaged probability (validation scenes), the members'' spread
    reported as its uncertainty (ModelBundle.spread)'
  dataset_version: v4
  metrics:
    mean_test_accuracy: 0.8783
    min_test_accuracy: 0.11082
    mean_test_balanced_accuracy: 0.91012
    min_test_balanced_accuracy: 0.5
    mean_test_roc_auc: 0.98717
    min_test_roc_auc: 0.91678
    mean_test_mae_objective: 646.96724
    max_test_mae_objective: 1111.01027
    mean_test_mae_com_mm: 6.38256
    max_test_mae_com_mm: 8.27701
    mean_test_mae_com_vel_mm_s: 12.06607
    max_test_mae_com_vel_mm_s: 22.68954
  held_out:
    split: test
    data: datasets/v4-heldout
    manifest_sha256: 615747610033de1e6fed6f1f7058923e98866b263c618fca7d033239e8faa508
    manifest_rows: 201324
    categories:
      0:
        n: 30684
        base_rate: 0.546148
        accuracy: 0.971907
        balanced_accuracy: 0.969087
        roc_auc: 0.999812
        mae_com_mm: 2.937907
        mae_com_vel_mm_s: 9.091587
      1:
        n: 8032
        base_rate: 0.723481
        accuracy: 0.972734
        balanced_accuracy: 0.951532
        roc_auc: 0.999254
        mae_com_mm: 4.483157
        mae_com_vel_mm_s: 8.245569
      2:
        n: 12901
        base_rate: 0.866444
        accuracy: 0.979924
        balanced_accuracy: 0.957732
        roc_auc: 0.997378
        mae_com_mm: 7.280692
        mae_com_vel_mm_s: 22.68954
      3:
        n: 13684
        base_rate: 0.861444
        accuracy: 0.983119
        balanced_accuracy: 0.969621
        roc_auc: 0.998118
        mae_com_mm: 7.663525
        mae_com_vel_mm_s: 20.320061
      4:
        n: 4151
        base_rate: 0.948205
        accuracy: 0.976873
        balanced_accuracy: 0.963621
        roc_auc: 0.992552
        mae_com_mm: 7.217702
        mae_com_vel_mm_s: 8.891044
      5:
        n: 4591
        base_rate: 0.992594
        accuracy: 0.821607
        balanced_accuracy: 0.910138
        roc_auc: 0.983942
        mae_com_mm: 8.277009
        mae_com_vel_mm_s: 11.821946
      6:
        n: 4387
        base_rate: 0.900388
        accuracy: 0.982904
        balanced_accuracy: 0.97626
        roc_auc: 0.997775
        mae_com_mm: 5.633112
        mae_com_vel_mm_s: 8.200565
      7:
        n: 9813
        base_rate: 0.99786
        accuracy: 0.986243
        balanced_accuracy: 0.993107
        roc_auc: 0.998935
        mae_com_mm: 6.114718
        mae_com_vel_mm_s: 9.94104
      8:
        n: 4799
        base_rate: 0.996874
        accuracy: 0.996874
        balanced_accuracy: 0.5
        roc_auc: 0.916778
        mae_com_mm: 6.407134
        mae_com_vel_mm_s: 7.837611
      9:
        n: 4169
        base_rate: 1.0
        accuracy: 0.110818
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 7.810688
        mae_com_vel_mm_s: 13.621737
  validation:
    split: val
    data: datasets/v4-heldout
    manifest_sha256: 615747610033de1e6fed6f1f7058923e98866b263c618fca7d033239e8faa508
    manifest_rows: 201324
    categories:
      0:
        n: 30647
        base_rate: 0.561393
        accuracy: 0.97791
        balanced_accuracy: 0.974858
        roc_auc: 0.999857
        mae_com_mm: 3.238284
        mae_com_vel_mm_s: 10.388706
      1:
        n: 8960
        base_rate: 0.74029
        accuracy: 0.986384
        balanced_accuracy: 0.974623
        roc_auc: 0.999447
        mae_com_mm: 4.046875
        mae_com_vel_mm_s: 5.966335
      2:
        n: 15052
        base_rate: 0.878754
        accuracy: 0.987909
        balanced_accuracy: 0.971629
        roc_auc: 0.998888
        mae_com_mm: 6.410254
        mae_com_vel_mm_s: 15.298903
      3:
        n: 14921
        base_rate: 0.873467
        accuracy: 0.986797
        balanced_accuracy: 0.971154
        roc_auc: 0.998755
        mae_com_mm: 6.519215
        mae_com_vel_mm_s: 16.54581
      4:
        n: 4933
        base_rate: 0.961078
        accuracy: 0.97466
        balanced_accuracy: 0.964329
        roc_auc: 0.995071
        mae_com_mm: 7.299507
        mae_com_vel_mm_s: 10.26702
      5:
        n: 4204
        base_rate: 0.969791
        accuracy: 0.800428
        balanced_accuracy: 0.87422
        roc_auc: 0.975901
        mae_com_mm: 7.2999
        mae_com_vel_mm_s: 9.871956
      6:
        n: 4739
        base_rate: 0.924246
        accuracy: 0.979743
        balanced_accuracy: 0.967305
        roc_auc: 0.99386
        mae_com_mm: 5.46803
        mae_com_vel_mm_s: 7.685306
      7:
        n: 10220
        base_rate: 0.994521
        accuracy: 0.98728
        balanced_accuracy: 0.975846
        roc_auc: 0.995725
        mae_com_mm: 7.160669
        mae_com_vel_mm_s: 11.749701
      8:
        n: 5099
        base_rate: 0.99745
        accuracy: 0.99745
        balanced_accuracy: 0.5
        roc_auc: 0.915847
        mae_com_mm: 6.865355
        mae_com_vel_mm_s: 7.630619
      9:
        n: 5338
        base_rate: 0.991383
        accuracy: 0.095916
        balanced_accuracy: 0.522479
        roc_auc: 0.580043
        mae_com_mm: 8.813727
        mae_com_vel_mm_s: 16.074743
  inference_us_per_sample:
    batch1: 1069.38
    batch64: 144.102
  files:
  - name: bundle.json
    sha256: 924d760356f3339affb23eb07c74d9c81bb291b4d0c7fd2cfebdf7e6acd23032
  - name: m0_cat0_classifier.npz
    sha256: 8678d8eab5ddd2faaee44f5a4f27d5774d34e35d48440e41bcebdc4045af6a24
  - name: m0_cat0_regressor.npz
    sha256: edf49a9a909c41560ef14603b998bc621993d6e9c42827e774278992a9eb327b
  - name: m0_cat1_classifier.npz
    sha256: df380089eb4a59dd2e5feeba64f89c9c4e86ffefc00e0de7ed88e7b1d0e81265
  - name: m0_cat1_regressor.npz
    sha256: 796fa3832ff1472c0d29a1d484a3aeb90749c27fb2d9dc0df037906194ab7b5d
  - name: m0_cat2_classifier.npz
    sha256: 1d8ca5759404d2f72980829f96a1efea4efac41c244a8f368c51e61c6ef8c0c1
  - name: m0_cat2_regressor.npz
    sha256: 033e1d7757b7240560b59db2f58daf1fbe22dafd5b6dded4ab7fa77cf26d8b19
  - name: m0_cat3_classifier.npz
    sha256: c2568c7b582094127bb4fdb449c7697c868f25ad5394a04da29ffa42bab39b59
  - name: m0_cat3_regressor.npz
    sha256: cc447ea1d817a4783cfca78b8e48c11f5a0b4a5729cb54fae75b2f188039d1bc
  - name: m0_cat4_classifier.npz
    sha256: 1021de3bec69e4588b58850a9ea95af227d466375b01b16ae9751034247d23cb
  - name: m0_cat4_regressor.npz
    sha256: 0a6d79c2284e0c661c50d93133422f90ab1df3b4d5b68a9032549c520003865c
  - name: m0_cat5_classifier.npz
    sha256: dbdd4b0e5085d621be0e5771b9edf25a85a4d3a533bc0c757355ebc6f7fe8d63
  - name: m0_cat5_regressor.npz
    sha256: 7242944bbd6a5f774f7ef7546aa9ad6ba436a1bd28f065641b70717491530213
  - name: m0_cat6_classifier.npz
    sha256: 15ab0f28a628d14d2a1ba847a4187ed6e5edf2dc87f12935d0cfae524a2d16d8
  - name: m0_cat6_regressor.npz
    sha256: 9f3c952f1bac602a6b0be042153c5884a3d3fd248708816e2b324384119ff6c1
  - name: m0_cat7_classifier.npz
    sha256: 6554e3b46afa63475620e7c8c64ce7e44943b4aded3b6f4ada7b64a6b461c9b0
  - name: m0_cat7_regressor.npz
    sha256: 1d41c73e38ccb53328c9c1ff0421e96849c204e93909300c740480e7615cd26a
  - name: m0_cat8_classifier.npz
    sha256: b17984598097e11106b206d28459088d417de98312955161fa694320e895d21c
  - name: m0_cat8_regressor.npz
    sha256: 1d88a0df9bf7527b999879618e39772d72472ac26d7be9ede7adb38fcea45484
  - name: m0_cat9_classifier.npz
    sha256: 0bc934ec241e5dec4309e2068c5f54dfb3155d43ea10c3d28422b7f2e046d666
  - name: m0_cat9_regressor.npz
    sha256: 1422ed662c0a1a8715acd862c7a2ab708979219e8b86b99b0aae5a6a05abf8d4
  - name: m1_cat0_classifier.npz
    sha256: 6d40c61236ed13846cad4749fd047f02884c9f30da80c66ea3ca71d799f4a2c8
  - name: m1_cat0_regressor.npz
    sha256: 78217442ad1f93417e8e81ff9ffafacdb740c13f903734ae23e2451303511d33
  - name: m1_cat1_classifier.npz
    sha256: d81bfb4013e8449d488649596f5e7168ad7c2901d72fb309a1be96f0fa00a6f3
  - name: m1_cat1_regressor.npz
    sha256: 1bca06923f0a3ed6c00babbccff7dafd1787ba2bf59a21ceada85965f67a6a6c
  - name: m1_cat2_classifier.npz
    sha256: 4ac5cbd7d25dad37affdd4d42ea7d0c3d5c0e84f02e03780c46693bbd72c74d7
  - name: m1_cat2_regressor.npz
    sha256: 3f39dd44e94443315ff5a352ad7575ea8f02928a8d9602f1df3c3bc8d8bdb7d3
  - name: m1_cat3_classifier.npz
    sha256: 58cb152414f720f714ee34a7ac674199e3195aa6769759db1eec52ac1934ab14
  - name: m1_cat3_regressor.npz
    sha256: 92882f1badc1a31aab17c14642280933123c7891b91216345ca80eeb0079590c
  - name: m1_cat4_classifier.npz
    sha256: 36d9dceb2d0477cebf0dbba65e638a680ef6c944298315d2c5b4d39862cc78f5
  - name: m1_cat4_regressor.npz
    sha256: 9b2c7122d2899a5225ef295d6ee1794ca29ef1a2dc5a7bf7f8b8de2144f21ba5
  - name: m1_cat5_classifier.npz
    sha256: ad52d1672021bc0f9863aa1b4f36d4e03353f07cc417dcf66c31d1923d011c1a
  - name: m1_cat5_regressor.npz
    sha256: 1835101fca100bcb3bab6d826e94faf4cc5459408b878fed9b0ad99ec8a6011f
  - name: m1_cat6_classifier.npz
    sha256: 04fe79030161382a886a7cd6be5a139d274061a422dd3847b2aae207366b9a78
  - name: m1_cat6_regressor.npz
    sha256: b0e6f35a4b0918c6b08b1a714c632e590e9ce5b4dc60e7acb5badde78bc149b4
  - name: m1_cat7_classifier.npz
    sha256: 51d191bafb886b3d35b1d0f51652ff357f2ab2ee336ac1b07f3a52558bae1d86
  - name: m1_cat7_regressor.npz
    sha256: 4ada0280d5b57e3c5bd0b343eb1f0674d37db9dd0320acd499f656c7d78ef66f
  - name: m1_cat8_classifier.npz
    sha256: 9f713ef61caad3457381c88fac6232a062314bd6cb7fb5de7a19d953ad30cc28
  - name: m1_cat8_regressor.npz
    sha256: 71f021a43d93df933578236d4d27af8bd038b223e04badfc414ff8821e2ab8b2
  - name: m1_cat9_classifier.npz
    sha256: bfe80e0b7d87f72f7db1601d537ce018ef37bed2ad404a00ebacb189cf8145a1
  - name: m1_cat9_regressor.npz
    sha256: ebc0bdad82610da8a0c4fad1f63653edbc09612866febbc9f833d30f12e49284
