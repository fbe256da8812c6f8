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
    dataset v4 (n = 24,000, at least 24,000 rows per category; the recipe of conf/train/default.yaml,
    L1 regressor loss since version 3); the default model: the best on v4 validation scenes (models/leaderboard.py)'
  dataset_version: v4
  bundled: models/zoo/cdyn-v4-resmlp
  metrics:
    mean_test_accuracy: 0.98765
    min_test_accuracy: 0.97427
    mean_test_balanced_accuracy: 0.87461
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
    batch1: 486.17
    batch64: 48.811
  files:
  - name: bundle.json
    sha256: 16f7ed131df9052d43e72ac8d7b8ddd72c2e4541873dc0522003c20c36cb56d2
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
  version: 5
  description: The paper's architecture (3 x 256 ReLU MLP per network) trained on dataset v4 (n = 24,000)
    with the same recipe
  dataset_version: v4
  metrics:
    mean_test_accuracy: 0.98352
    min_test_accuracy: 0.96558
    mean_test_balanced_accuracy: 0.85163
    min_test_balanced_accuracy: 0.5
    mean_test_roc_auc: 0.95469
    min_test_roc_auc: 0.71056
    mean_test_mae_objective: 899.62643
    max_test_mae_objective: 1739.27604
    mean_test_mae_com_mm: 10.99225
    max_test_mae_com_mm: 15.32399
    mean_test_mae_com_vel_mm_s: 17.81529
    max_test_mae_com_vel_mm_s: 29.41377
  held_out:
    split: test
    data: datasets/v4-heldout
    manifest_sha256: 615747610033de1e6fed6f1f7058923e98866b263c618fca7d033239e8faa508
    manifest_rows: 201324
    categories:
      0:
        n: 30684
        base_rate: 0.546148
        accuracy: 0.96213
        balanced_accuracy: 0.958486
        roc_auc: 0.999147
        mae_com_mm: 6.663923
        mae_com_vel_mm_s: 17.326553
      1:
        n: 8032
        base_rate: 0.723481
        accuracy: 0.968376
        balanced_accuracy: 0.952415
        roc_auc: 0.996074
        mae_com_mm: 6.945732
        mae_com_vel_mm_s: 9.47378
      2:
        n: 12901
        base_rate: 0.866444
        accuracy: 0.971088
        balanced_accuracy: 0.941342
        roc_auc: 0.993748
        mae_com_mm: 12.179788
        mae_com_vel_mm_s: 29.190535
      3:
        n: 13684
        base_rate: 0.861444
        accuracy: 0.975153
        balanced_accuracy: 0.958802
        roc_auc: 0.996165
        mae_com_mm: 12.087763
        mae_com_vel_mm_s: 27.281228
      4:
        n: 4151
        base_rate: 0.948205
        accuracy: 0.9788
        balanced_accuracy: 0.958041
        roc_auc: 0.988023
        mae_com_mm: 12.182294
        mae_com_vel_mm_s: 13.136396
      5:
        n: 4591
        base_rate: 0.992594
        accuracy: 0.985188
        balanced_accuracy: 0.744404
        roc_auc: 0.942855
        mae_com_mm: 14.03341
        mae_com_vel_mm_s: 16.006574
      6:
        n: 4387
        base_rate: 0.900388
        accuracy: 0.948256
        balanced_accuracy: 0.954985
        roc_auc: 0.989642
        mae_com_mm: 8.104703
        mae_com_vel_mm_s: 9.304948
      7:
        n: 9813
        base_rate: 0.99786
        accuracy: 0.998471
        balanced_accuracy: 0.785408
        roc_auc: 0.983626
        mae_com_mm: 9.420012
        mae_com_vel_mm_s: 12.645185
      8:
        n: 4799
        base_rate: 0.996874
        accuracy: 0.996874
        balanced_accuracy: 0.5
        roc_auc: 0.620109
        mae_com_mm: 10.491128
        mae_com_vel_mm_s: 10.682873
      9:
        n: 4169
        base_rate: 1.0
        accuracy: 1.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 13.789354
        mae_com_vel_mm_s: 19.488027
  validation:
    split: val
    data: datasets/v4-heldout
    manifest_sha256: 615747610033de1e6fed6f1f7058923e98866b263c618fca7d033239e8faa508
    manifest_rows: 201324
    categories:
      0:
        n: 30647
        base_rate: 0.561393
        accuracy: 0.969132
        balanced_accuracy: 0.965097
        roc_auc: 0.99922
        mae_com_mm: 6.89393
        mae_com_vel_mm_s: 18.873757
      1:
        n: 8960
        base_rate: 0.74029
        accuracy: 0.976451
        balanced_accuracy: 0.961916
        roc_auc: 0.996583
        mae_com_mm: 6.439795
        mae_com_vel_mm_s: 7.39701
      2:
        n: 15052
        base_rate: 0.878754
        accuracy: 0.98173
        balanced_accuracy: 0.962209
        roc_auc: 0.996719
        mae_com_mm: 11.212294
        mae_com_vel_mm_s: 21.316512
      3:
        n: 14921
        base_rate: 0.873467
        accuracy: 0.983513
        balanced_accuracy: 0.960669
        roc_auc: 0.996948
        mae_com_mm: 10.678208
        mae_com_vel_mm_s: 22.929311
      4:
        n: 4933
        base_rate: 0.961078
        accuracy: 0.969795
        balanced_accuracy: 0.939309
        roc_auc: 0.988105
        mae_com_mm: 12.220697
        mae_com_vel_mm_s: 14.866069
      5:
        n: 4204
        base_rate: 0.969791
        accuracy: 0.978116
        balanced_accuracy: 0.698825
        roc_auc: 0.933757
        mae_com_mm: 12.480663
        mae_com_vel_mm_s: 12.634809
      6:
        n: 4739
        base_rate: 0.924246
        accuracy: 0.94176
        balanced_accuracy: 0.935249
        roc_auc: 0.979539
        mae_com_mm: 8.032869
        mae_com_vel_mm_s: 8.381586
      7:
        n: 10220
        base_rate: 0.994521
        accuracy: 0.995303
        balanced_accuracy: 0.660222
        roc_auc: 0.868359
        mae_com_mm: 11.17972
        mae_com_vel_mm_s: 15.045485
      8:
        n: 5099
        base_rate: 0.99745
        accuracy: 0.99745
        balanced_accuracy: 0.5
        roc_auc: 0.851296
        mae_com_mm: 10.637654
        mae_com_vel_mm_s: 9.982397
      9:
        n: 5338
        base_rate: 0.991383
        accuracy: 0.991383
        balanced_accuracy: 0.5
        roc_auc: 0.047081
        mae_com_mm: 14.885827
        mae_com_vel_mm_s: 22.884351
  inference_us_per_sample:
    batch1: 164.006
    batch64: 10.657
  files:
  - name: bundle.json
    sha256: 9966cbabd937af00216c3cf6c6782a5595b48d9d2f9b2c2922028ddb35d97110
  - name: cat0_classifier.npz
    sha256: 9ee556c0aebba8c78df1ad47a489ddfdfa92f9a498e75afab09413f61b0a87de
  - name: cat0_regressor.npz
    sha256: dd94e9a70d842529cec764935985d0b17ee4b81769d6358e904329ea8d8931f8
  - name: cat1_classifier.npz
    sha256: f4af07a88a13979b530bec96bdcb990afd91ca11ee1de9d6b671434cc0836a01
  - name: cat1_regressor.npz
    sha256: 7222099306c2cb69cde78c5d6c5a5cd6e391dba79bcd2f79b88fbcf2669d4487
  - name: cat2_classifier.npz
    sha256: 3b54e4da8a7d655d97398c3fbc466be7375dd14eee0ef6fc5f00f8c540d6a821
  - name: cat2_regressor.npz
    sha256: 6c69994caf25dfc10e4b78b2d4fa31bf9cce20f001b8a71379cb420f65dad5d2
  - name: cat3_classifier.npz
    sha256: aef23326f0af65573e3beeb7acc2f595280878cf82ef644bc681adccb60018dc
  - name: cat3_regressor.npz
    sha256: 2cba04f6b901ddf460962da8d721353b173a20e1b030121de8af78c63168b653
  - name: cat4_classifier.npz
    sha256: 52cf9a83c546c00568ea28580581c312df68f2c886637d79253161de1b3fdcd6
  - name: cat4_regressor.npz
    sha256: efda4bf3559771903b22ad3ebfda8f2cc53e2701ad6d9841aaa01478a22f4126
  - name: cat5_classifier.npz
    sha256: a607ca635808244c54b66858b7c77bdd41aa5902f20d6c86ff4a2270224273de
  - name: cat5_regressor.npz
    sha256: f1f2fb72d3626d6203c276b9417aaf949a19a4a060c33fc4331aa90c5ef0ebea
  - name: cat6_classifier.npz
    sha256: 450f43c39d37dbb1477897207c2ad021d790c157a681f269d9361db7700ee747
  - name: cat6_regressor.npz
    sha256: c58f80b72a2aa262df10e31930ee1e6a7a1898bbdd20812a959bb7458c6e0ac7
  - name: cat7_classifier.npz
    sha256: 6507c0b3edd7289d146b1cc11f4ded6f896e1fed58948fedea957f0f4cb9c929
  - name: cat7_regressor.npz
    sha256: a76a86bcf97d08e82e46ced428326eff01072a77bf739cf0b7c3c5863f01384d
  - name: cat8_classifier.npz
    sha256: e5510e382a476a75a85668a8d69cdf8c10a0d87064726e1f23a9333cc21f0aec
  - name: cat8_regressor.npz
    sha256: ea6313897552dfb959b284643703ee5c10dbd968c5c03fed7fd8da197002fd15
  - name: cat9_classifier.npz
    sha256: 7bcb83527c2a6badfd3201cd3e889a32d2f48e671b32c6c0918819ed5efdd6cf
  - name: cat9_regressor.npz
    sha256: 18d6fe13eec9ad196ca7c922f06ba4137be12c8ca9a5f8051c2c88d09f9f1ec4
- name: cdyn-v4-mlp4x512
  version: 5
  description: 4 x 512 ReLU MLP per network (wider and deeper) trained on dataset v4 (n = 24,000) with
    the same recipe
  dataset_version: v4
  metrics:
    mean_test_accuracy: 0.98349
    min_test_accuracy: 0.96558
    mean_test_balanced_accuracy: 0.82251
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
    batch1: 439.713
    batch64: 56.888
  files:
  - name: bundle.json
    sha256: f5d382926bfe2b01f62358e3a2cf6d9545282e3cae6ed491ad40129af14986a8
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
  version: 1
  description: 'resmlp (256-wide stem, 4 pre-LayerNorm residual blocks) with physics inputs: the forced
    CoM accelerations of the held and of the final stance (planner.forced: the smallest acceleration the
    contacts'' friction pyramids allow, zero where the stance can stand still) appended to the raw features;
    trained on dataset v4 (n = 24,000) with zoo version 5''s recipe (conf/train/default.yaml)'
  dataset_version: v4
  metrics:
    mean_test_accuracy: 0.9864
    min_test_accuracy: 0.96594
    mean_test_balanced_accuracy: 0.855
    min_test_balanced_accuracy: 0.5
    mean_test_roc_auc: 0.9367
    min_test_roc_auc: 0.5313
    mean_test_mae_objective: 777.0561
    max_test_mae_objective: 1636.18462
    mean_test_mae_com_mm: 8.37999
    max_test_mae_com_mm: 12.41637
    mean_test_mae_com_vel_mm_s: 15.31319
    max_test_mae_com_vel_mm_s: 28.51395
  held_out:
    split: test
    data: datasets/v4-heldout
    manifest_sha256: 615747610033de1e6fed6f1f7058923e98866b263c618fca7d033239e8faa508
    manifest_rows: 201324
    categories:
      0:
        n: 30684
        base_rate: 0.546148
        accuracy: 0.965063
        balanced_accuracy: 0.961608
        roc_auc: 0.999415
        mae_com_mm: 4.01093
        mae_com_vel_mm_s: 11.660528
      1:
        n: 8032
        base_rate: 0.723481
        accuracy: 0.974353
        balanced_accuracy: 0.956962
        roc_auc: 0.998178
        mae_com_mm: 5.467487
        mae_com_vel_mm_s: 9.385107
      2:
        n: 12901
        base_rate: 0.866444
        accuracy: 0.971243
        balanced_accuracy: 0.933576
        roc_auc: 0.995111
        mae_com_mm: 9.10547
        mae_com_vel_mm_s: 27.945455
      3:
        n: 13684
        base_rate: 0.861444
        accuracy: 0.979538
        balanced_accuracy: 0.965109
        roc_auc: 0.997329
        mae_com_mm: 9.501648
        mae_com_vel_mm_s: 24.356434
      4:
        n: 4151
        base_rate: 0.948205
        accuracy: 0.970609
        balanced_accuracy: 0.949325
        roc_auc: 0.983449
        mae_com_mm: 8.925838
        mae_com_vel_mm_s: 10.304374
      5:
        n: 4591
        base_rate: 0.992594
        accuracy: 0.994119
        balanced_accuracy: 0.632133
        roc_auc: 0.963069
        mae_com_mm: 10.077239
        mae_com_vel_mm_s: 12.447253
      6:
        n: 4387
        base_rate: 0.900388
        accuracy: 0.960565
        balanced_accuracy: 0.959785
        roc_auc: 0.995498
        mae_com_mm: 6.535536
        mae_com_vel_mm_s: 9.199004
      7:
        n: 9813
        base_rate: 0.99786
        accuracy: 0.999287
        balanced_accuracy: 0.88085
        roc_auc: 0.998877
        mae_com_mm: 7.621652
        mae_com_vel_mm_s: 11.983333
      8:
        n: 4799
        base_rate: 0.996874
        accuracy: 0.996874
        balanced_accuracy: 0.5
        roc_auc: 0.591304
        mae_com_mm: 7.833354
        mae_com_vel_mm_s: 8.725766
      9:
        n: 4169
        base_rate: 1.0
        accuracy: 1.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 10.412012
        mae_com_vel_mm_s: 14.461728
  validation:
    split: val
    data: datasets/v4-heldout
    manifest_sha256: 615747610033de1e6fed6f1f7058923e98866b263c618fca7d033239e8faa508
    manifest_rows: 201324
    categories:
      0:
        n: 30647
        base_rate: 0.561393
        accuracy: 0.973081
        balanced_accuracy: 0.969443
        roc_auc: 0.999501
        mae_com_mm: 4.169214
        mae_com_vel_mm_s: 13.186025
      1:
        n: 8960
        base_rate: 0.74029
        accuracy: 0.98471
        balanced_accuracy: 0.973353
        roc_auc: 0.998906
        mae_com_mm: 4.887878
        mae_com_vel_mm_s: 6.927933
      2:
        n: 15052
        base_rate: 0.878754
        accuracy: 0.981929
        balanced_accuracy: 0.958307
        roc_auc: 0.997868
        mae_com_mm: 8.131257
        mae_com_vel_mm_s: 19.317966
      3:
        n: 14921
        base_rate: 0.873467
        accuracy: 0.985189
        balanced_accuracy: 0.969101
        roc_auc: 0.998145
        mae_com_mm: 8.250211
        mae_com_vel_mm_s: 20.326858
      4:
        n: 4933
        base_rate: 0.961078
        accuracy: 0.969998
        balanced_accuracy: 0.94941
        roc_auc: 0.991376
        mae_com_mm: 9.184519
        mae_com_vel_mm_s: 12.030397
      5:
        n: 4204
        base_rate: 0.969791
        accuracy: 0.992626
        balanced_accuracy: 0.877953
        roc_auc: 0.98762
        mae_com_mm: 9.3844
        mae_com_vel_mm_s: 11.575454
      6:
        n: 4739
        base_rate: 0.924246
        accuracy: 0.969403
        balanced_accuracy: 0.965547
        roc_auc: 0.991606
        mae_com_mm: 6.385822
        mae_com_vel_mm_s: 8.289561
      7:
        n: 10220
        base_rate: 0.994521
        accuracy: 0.995401
        balanced_accuracy: 0.642513
        roc_auc: 0.938159
        mae_com_mm: 9.021579
        mae_com_vel_mm_s: 13.561374
      8:
        n: 5099
        base_rate: 0.99745
        accuracy: 0.997647
        balanced_accuracy: 0.538462
        roc_auc: 0.79889
        mae_com_mm: 8.252188
        mae_com_vel_mm_s: 8.478141
      9:
        n: 5338
        base_rate: 0.991383
        accuracy: 0.991383
        balanced_accuracy: 0.5
        roc_auc: 0.788881
        mae_com_mm: 10.964607
        mae_com_vel_mm_s: 17.654531
  inference_us_per_sample:
    batch1: 1220.023
    batch64: 131.26
  files:
  - name: bundle.json
    sha256: faa905dab583d322e0b5b87693efc2a4baabe6076865e2f9920ae11dd4c7f33e
  - name: cat0_classifier.npz
    sha256: 38af180f851c8c36da3cd769d5dde8198e5452ea44857b4361aff2a905684e92
  - name: cat0_regressor.npz
    sha256: 636c0e9d753d35cc34ac874ad48891e78c4fa8159f7dc4e0d59485523f747a9e
  - name: cat1_classifier.npz
    sha256: 3f669917b3df84b6775603bd97e9131308544ae6849dba2bb84441e5fb0a945d
  - name: cat1_regressor.npz
    sha256: 218e65212938315866f5a5fb7ee6e90fc02bcb887fa5051fcc4f659e42feb38c
  - name: cat2_classifier.npz
    sha256: 6c0e089d91070c44d878f7c76192e0783367347e6d4dfaea9255942df81cb132
  - name: cat2_regressor.npz
    sha256: ab26beb63ec27f34e77bffd4e20aa2f167281d3da68bf91c2acd4239390e678f
  - name: cat3_classifier.npz
    sha256: 492a9767d0bb8235784f5d837e382a2f070a4f0f92ac2eeef48b7dd9d0fe370d
  - name: cat3_regressor.npz
    sha256: a3af2a5b14c4797cdd530a0f2360d69cf69d790dce18b50ec4eeac8ad59f8902
  - name: cat4_classifier.npz
    sha256: be5f667f0b1cb7d7ff4732f726c1cc0a2107f5ed515156675cdeceaf075d928d
  - name: cat4_regressor.npz
    sha256: 2913956aff6afc6d1e95edabeb0f2b068c13c99267144fa48d3445c16193ff43
  - name: cat5_classifier.npz
    sha256: 4cfe783c98e0abc0d4fa069e00f12bb48c3b51a736e9f24b5a66044c5104fec6
  - name: cat5_regressor.npz
    sha256: de613dfcd1241c7e8d4f1bd59325039682f02454ebeec5b814b5895e606c0ddc
  - name: cat6_classifier.npz
    sha256: 0e594f68f9712cc128498aaae76721c2a0ff87cd6e6c111c3e83113d56ffdb50
  - name: cat6_regressor.npz
    sha256: 7f39568052a298bbe774c1dcf54f10272c71a2f71f17dc3bbc7fedce40eb611a
  - name: cat7_classifier.npz
    sha256: 9839f3789fce74e5b0350cf52d0ad73c0acb672be9f3ff958726295043e5c942
  - name: cat7_regressor.npz
    sha256: 4b09d7e05767c098aa066c149c90f35618a88811f7bfeb99a31e4a6200ff9cb5
  - name: cat8_classifier.npz
    sha256: d97ae0d7a37a02c05fc74f43def85e1ac3b5ada87562c66fc6fe6333e6a7a02f
  - name: cat8_regressor.npz
    sha256: 038cdaa7bca4d30bcad791fc2b8dab5eacff41ecd61676a6e9536263ed395c17
  - name: cat9_classifier.npz
    sha256: 911bbfdbb0dcb2d1ff3e8ab5197b37db0b5b5ca451756a67e2f35203a31d47d5
  - name: cat9_regressor.npz
    sha256: 25a8702f7d18d0046c556db173d38a7429eb3691112ad161e33b5cdc28975753
