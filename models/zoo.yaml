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
  version: 4
  description: 'Residual MLP (256-wide stem, 4 pre-LayerNorm residual blocks) per network, trained on
    dataset v4 (n = 12,000, at least 12,000 rows per category; the recipe of conf/train/default.yaml,
    L1 regressor loss since version 3); the default model: the best on v4 validation scenes (models/leaderboard.py)'
  dataset_version: v4
  bundled: models/zoo/cdyn-v4-resmlp
  metrics:
    mean_test_accuracy: 0.97858
    min_test_accuracy: 0.95956
    mean_test_balanced_accuracy: 0.80253
    min_test_balanced_accuracy: 0.49886
    mean_test_roc_auc: 0.92127
    min_test_roc_auc: 0.70585
    mean_test_mae_objective: 979.55348
    max_test_mae_objective: 2405.75244
    mean_test_mae_com_mm: 10.43324
    max_test_mae_com_mm: 16.99442
    mean_test_mae_com_vel_mm_s: 19.13319
    max_test_mae_com_vel_mm_s: 35.90231
  held_out:
    split: test
    data: datasets/v4-heldout
    categories:
      0:
        n: 7493
        base_rate: 0.543974
        accuracy: 0.968904
        balanced_accuracy: 0.966592
        roc_auc: 0.998269
        mae_com_mm: 4.953201
        mae_com_vel_mm_s: 13.980479
      1:
        n: 2201
        base_rate: 0.715129
        accuracy: 0.963653
        balanced_accuracy: 0.955875
        roc_auc: 0.993549
        mae_com_mm: 7.981483
        mae_com_vel_mm_s: 15.008895
      2:
        n: 3237
        base_rate: 0.856966
        accuracy: 0.95953
        balanced_accuracy: 0.924207
        roc_auc: 0.989305
        mae_com_mm: 11.017305
        mae_com_vel_mm_s: 35.902309
      3:
        n: 3620
        base_rate: 0.837845
        accuracy: 0.976243
        balanced_accuracy: 0.971397
        roc_auc: 0.997166
        mae_com_mm: 10.864535
        mae_com_vel_mm_s: 28.379602
      4:
        n: 1132
        base_rate: 0.930212
        accuracy: 0.968198
        balanced_accuracy: 0.918509
        roc_auc: 0.975441
        mae_com_mm: 11.126068
        mae_com_vel_mm_s: 14.209357
      5:
        n: 1020
        base_rate: 0.976471
        accuracy: 0.979412
        balanced_accuracy: 0.664157
        roc_auc: 0.820783
        mae_com_mm: 14.963037
        mae_com_vel_mm_s: 22.351847
      6:
        n: 861
        base_rate: 0.893148
        accuracy: 0.944251
        balanced_accuracy: 0.920945
        roc_auc: 0.988353
        mae_com_mm: 8.491237
        mae_com_vel_mm_s: 11.304013
      7:
        n: 1760
        base_rate: 0.993182
        accuracy: 0.990909
        balanced_accuracy: 0.498856
        roc_auc: 0.82275
        mae_com_mm: 8.496361
        mae_com_vel_mm_s: 10.498106
      8:
        n: 948
        base_rate: 0.991561
        accuracy: 0.991561
        balanced_accuracy: 0.5
        roc_auc: 0.705851
        mae_com_mm: 9.4448
        mae_com_vel_mm_s: 9.789602
      9:
        n: 1212
        base_rate: 1.0
        accuracy: 1.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 16.994416
        mae_com_vel_mm_s: 29.907689
  validation:
    split: val
    data: datasets/v4-heldout
    categories:
      0:
        n: 7323
        base_rate: 0.55906
        accuracy: 0.973508
        balanced_accuracy: 0.971039
        roc_auc: 0.998524
        mae_com_mm: 5.309628
        mae_com_vel_mm_s: 16.640032
      1:
        n: 2289
        base_rate: 0.776322
        accuracy: 0.975972
        balanced_accuracy: 0.967145
        roc_auc: 0.996207
        mae_com_mm: 5.703043
        mae_com_vel_mm_s: 6.405507
      2:
        n: 3757
        base_rate: 0.873037
        accuracy: 0.978973
        balanced_accuracy: 0.967354
        roc_auc: 0.99643
        mae_com_mm: 10.085794
        mae_com_vel_mm_s: 19.928213
      3:
        n: 3626
        base_rate: 0.871484
        accuracy: 0.983177
        balanced_accuracy: 0.969309
        roc_auc: 0.995801
        mae_com_mm: 10.078862
        mae_com_vel_mm_s: 19.360353
      4:
        n: 1308
        base_rate: 0.964067
        accuracy: 0.974006
        balanced_accuracy: 0.966035
        roc_auc: 0.995259
        mae_com_mm: 9.428439
        mae_com_vel_mm_s: 9.873157
      5:
        n: 1017
        base_rate: 0.99115
        accuracy: 1.0
        balanced_accuracy: 1.0
        roc_auc: 1.0
        mae_com_mm: 12.280619
        mae_com_vel_mm_s: 11.913545
      6:
        n: 1149
        base_rate: 0.94604
        accuracy: 0.951262
        balanced_accuracy: 0.951427
        roc_auc: 0.97758
        mae_com_mm: 6.881424
        mae_com_vel_mm_s: 7.201061
      7:
        n: 2881
        base_rate: 0.995835
        accuracy: 0.995488
        balanced_accuracy: 0.499826
        roc_auc: 0.950128
        mae_com_mm: 10.614312
        mae_com_vel_mm_s: 18.710479
      8:
        n: 1277
        base_rate: 0.997651
        accuracy: 0.997651
        balanced_accuracy: 0.5
        roc_auc: 0.85505
        mae_com_mm: 8.807965
        mae_com_vel_mm_s: 8.975476
      9:
        n: 1328
        base_rate: 0.996988
        accuracy: 0.996988
        balanced_accuracy: 0.5
        roc_auc: 0.185801
        mae_com_mm: 12.107495
        mae_com_vel_mm_s: 10.318663
  inference_us_per_sample:
    batch1: 539.097
    batch64: 50.043
  files:
  - name: bundle.json
    sha256: 9dd7e44c04fe3fbcebea87cd84ec1a905704dd7f9dcc217e624bde5ec7145dd9
  - name: cat0_classifier.npz
    sha256: 1e1cd17315fe3cf1cca13594e91f8f5885064cd0e5242499665cde53fa42e4b4
  - name: cat0_regressor.npz
    sha256: 351935ef6b53e52eaf5bb94c682f518d1af72ed586a97af2a24f49400849ba36
  - name: cat1_classifier.npz
    sha256: 7109719c84308fb603c212b5df9da6ecc86ed2c92ce97d892d9985c6affe27ff
  - name: cat1_regressor.npz
    sha256: 885058ffc8e995c2bf78e39500adc720e20a51a507a1bf33b7a38357f7f25918
  - name: cat2_classifier.npz
    sha256: 954520456d5a9060a2df2774211519b594b5a5a9b9e0bc6b8ae5079861b34848
  - name: cat2_regressor.npz
    sha256: 6518b1e91b73e63f54e38dab0764009697f53efbcd2c18f823e6eefafb5e716e
  - name: cat3_classifier.npz
    sha256: efc68b527bf56e62c76bbfda0046ee58abe3dfaf534f2271629ee7c935dadfbc
  - name: cat3_regressor.npz
    sha256: 75cae08ee3c9c060abd821e414e8e0d373944d38485097957d42db928903605f
  - name: cat4_classifier.npz
    sha256: 1c2675cb8edc769dbacc4d6320cde98ba3adeceaa74ffc7b882d96a8cccebfba
  - name: cat4_regressor.npz
    sha256: 1c968710967bdae93883175f83c97877d562325e0de4126ce3e2d496c605c9d6
  - name: cat5_classifier.npz
    sha256: c016c20536fc1888c29848970d9d6d1d29a77831a7fc6c9b859c1a4c4fe74ce8
  - name: cat5_regressor.npz
    sha256: 83acb089a1b02989fb9f19fac8a3c3609e2eec92d3f6aa0dfb351b77195a1fb3
  - name: cat6_classifier.npz
    sha256: 6dcd484939832e427d8d5132b0d55813486899c30191ba46105c8aeccd3a8170
  - name: cat6_regressor.npz
    sha256: 4c5a2ba30e399c8dd82ff00ceeae38d65f2316bb898f5197e395aba570f053f8
  - name: cat7_classifier.npz
    sha256: bc807bef6e555d00dca8607a9cbffe647b929fa0235e8170c259b8717a5a69f6
  - name: cat7_regressor.npz
    sha256: 7ec8305ef18feb0ca7478fe24cc56841aebefa14d919f4f04981a53d89e42c4b
  - name: cat8_classifier.npz
    sha256: b471c99ed97661f14400f80a1574cd23b0d5f8ea4a78041f7742547387289bf8
  - name: cat8_regressor.npz
    sha256: 7bec3ce3445383e85d8f46a9c76af77a41aab6398736124f98789e585b39ff26
  - name: cat9_classifier.npz
    sha256: 8495ed4e61f73f379a35a8e2a0cb7093348d327e3a172713147599ccdc77881e
  - name: cat9_regressor.npz
    sha256: bfccd8baa74d53b5db627e571765fa7f48529aaf60d13e8a04b4072fabe641c5
- name: cdyn-v4-mlp3x256
  version: 4
  description: The paper's architecture (3 x 256 ReLU MLP per network) trained on dataset v4 (n = 12,000)
    with the same recipe
  dataset_version: v4
  metrics:
    mean_test_accuracy: 0.97702
    min_test_accuracy: 0.95984
    mean_test_balanced_accuracy: 0.79103
    min_test_balanced_accuracy: 0.5
    mean_test_roc_auc: 0.82884
    min_test_roc_auc: 0.25543
    mean_test_mae_objective: 1123.77389
    max_test_mae_objective: 2052.61667
    mean_test_mae_com_mm: 12.81129
    max_test_mae_com_mm: 17.44531
    mean_test_mae_com_vel_mm_s: 21.01348
    max_test_mae_com_vel_mm_s: 40.39775
  held_out:
    split: test
    data: datasets/v4-heldout
    categories:
      0:
        n: 7493
        base_rate: 0.543974
        accuracy: 0.965568
        balanced_accuracy: 0.962697
        roc_auc: 0.998481
        mae_com_mm: 8.450841
        mae_com_vel_mm_s: 19.926614
      1:
        n: 2201
        base_rate: 0.715129
        accuracy: 0.970014
        balanced_accuracy: 0.956484
        roc_auc: 0.994382
        mae_com_mm: 9.019988
        mae_com_vel_mm_s: 15.073497
      2:
        n: 3237
        base_rate: 0.856966
        accuracy: 0.95953
        balanced_accuracy: 0.918809
        roc_auc: 0.991033
        mae_com_mm: 15.078714
        mae_com_vel_mm_s: 40.397754
      3:
        n: 3620
        base_rate: 0.837845
        accuracy: 0.96326
        balanced_accuracy: 0.953345
        roc_auc: 0.994756
        mae_com_mm: 14.264799
        mae_com_vel_mm_s: 32.11393
      4:
        n: 1132
        base_rate: 0.930212
        accuracy: 0.963781
        balanced_accuracy: 0.91028
        roc_auc: 0.97389
        mae_com_mm: 13.911107
        mae_com_vel_mm_s: 15.691962
      5:
        n: 1020
        base_rate: 0.976471
        accuracy: 0.979412
        balanced_accuracy: 0.623494
        roc_auc: 0.807354
        mae_com_mm: 16.938889
        mae_com_vel_mm_s: 22.289565
      6:
        n: 861
        base_rate: 0.893148
        accuracy: 0.888502
        balanced_accuracy: 0.889735
        roc_auc: 0.967462
        mae_com_mm: 10.367596
        mae_com_vel_mm_s: 12.476819
      7:
        n: 1760
        base_rate: 0.993182
        accuracy: 0.993182
        balanced_accuracy: 0.5
        roc_auc: 0.255435
        mae_com_mm: 10.70034
        mae_com_vel_mm_s: 11.090312
      8:
        n: 948
        base_rate: 0.991561
        accuracy: 0.991561
        balanced_accuracy: 0.5
        roc_auc: 0.476729
        mae_com_mm: 11.935276
        mae_com_vel_mm_s: 10.761733
      9:
        n: 1212
        base_rate: 1.0
        accuracy: 1.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 17.445305
        mae_com_vel_mm_s: 30.312583
  validation:
    split: val
    data: datasets/v4-heldout
    categories:
      0:
        n: 7323
        base_rate: 0.55906
        accuracy: 0.974054
        balanced_accuracy: 0.971528
        roc_auc: 0.998695
        mae_com_mm: 8.727588
        mae_com_vel_mm_s: 23.472113
      1:
        n: 2289
        base_rate: 0.776322
        accuracy: 0.974225
        balanced_accuracy: 0.966019
        roc_auc: 0.994699
        mae_com_mm: 6.759024
        mae_com_vel_mm_s: 6.984628
      2:
        n: 3757
        base_rate: 0.873037
        accuracy: 0.981102
        balanced_accuracy: 0.968574
        roc_auc: 0.995493
        mae_com_mm: 13.173368
        mae_com_vel_mm_s: 22.237924
      3:
        n: 3626
        base_rate: 0.871484
        accuracy: 0.977661
        balanced_accuracy: 0.966145
        roc_auc: 0.995714
        mae_com_mm: 12.662564
        mae_com_vel_mm_s: 21.755643
      4:
        n: 1308
        base_rate: 0.964067
        accuracy: 0.979358
        balanced_accuracy: 0.968811
        roc_auc: 0.985084
        mae_com_mm: 11.731394
        mae_com_vel_mm_s: 11.107934
      5:
        n: 1017
        base_rate: 0.99115
        accuracy: 1.0
        balanced_accuracy: 1.0
        roc_auc: 1.0
        mae_com_mm: 14.002836
        mae_com_vel_mm_s: 12.963208
      6:
        n: 1149
        base_rate: 0.94604
        accuracy: 0.906005
        balanced_accuracy: 0.927508
        roc_auc: 0.972594
        mae_com_mm: 9.125781
        mae_com_vel_mm_s: 6.464351
      7:
        n: 2881
        base_rate: 0.995835
        accuracy: 0.995835
        balanced_accuracy: 0.5
        roc_auc: 0.396247
        mae_com_mm: 12.614583
        mae_com_vel_mm_s: 18.488862
      8:
        n: 1277
        base_rate: 0.997651
        accuracy: 0.997651
        balanced_accuracy: 0.5
        roc_auc: 0.761381
        mae_com_mm: 10.517387
        mae_com_vel_mm_s: 9.199109
      9:
        n: 1328
        base_rate: 0.996988
        accuracy: 0.996988
        balanced_accuracy: 0.5
        roc_auc: 0.129532
        mae_com_mm: 14.023289
        mae_com_vel_mm_s: 9.447402
  inference_us_per_sample:
    batch1: 218.612
    batch64: 17.009
  files:
  - name: bundle.json
    sha256: 01c684c6a2f87103904c2089bf4bf590424c451035e1eefc16a45139c1491b2f
  - name: cat0_classifier.npz
    sha256: 02b2c089370a40e7be869f79878719c948966e48d9c037f11dea20a5321efa4d
  - name: cat0_regressor.npz
    sha256: bf9f5e332241b3de2d0799e2393565f2a560ad76374f57bd8a9ef907915ff2fd
  - name: cat1_classifier.npz
    sha256: 2228d3dcaf4630e7d04d27d31eef7bf7fa4e9966b4d1a44980ee978248604c11
  - name: cat1_regressor.npz
    sha256: d635585774158288a1b74414295861b2538b1e20f8157d9c6ae1814823e5b4e8
  - name: cat2_classifier.npz
    sha256: 34c343c718d9a8886568aa277eb4e7908bf59dc049521160638359b84058dca1
  - name: cat2_regressor.npz
    sha256: d7624b46e49f1bea89d22ccbc0f5a27842c2d656f3e064391abb88037adaeb47
  - name: cat3_classifier.npz
    sha256: 9f39ab87632a2e83912533298e23263fa6c150b5222e9ed6063ad2073312412e
  - name: cat3_regressor.npz
    sha256: 9b37c0728e6ae378c6664c414ddbf1dfd5764ab112bff5d65fa75887d175ae4e
  - name: cat4_classifier.npz
    sha256: c457972d6ec8721b27ba0cabd91d32edd66d70af939f73d01c8079b87bdf6658
  - name: cat4_regressor.npz
    sha256: f4c255f30b64d758668d9814b5b13f4dc454db12759bfca032666d08791f9c1e
  - name: cat5_classifier.npz
    sha256: 2a0bca2de55d95449d0e6de2ec0ed2f05af2b5dc7e014a7cdc318aaf86a627a6
  - name: cat5_regressor.npz
    sha256: 653f310b4eb693953ae6b4abbf4f41cfd256cdfea26ae722480c00617bf3a0f1
  - name: cat6_classifier.npz
    sha256: 8707d3d3fa9807e02e8648183d4d9e01fde1c29e630628539ccc2053f8badda9
  - name: cat6_regressor.npz
    sha256: 98aefc442983dfb7e66d9691cd101072b388211230c364f9354e8e8dda8595f0
  - name: cat7_classifier.npz
    sha256: f4a823768102d214fb4cb90ad19c5784f526a648e68804e34423868b9c18dca0
  - name: cat7_regressor.npz
    sha256: 9f54a8714d0f0666930126f8861c011f7828a118731de251c9c5a54cababec6b
  - name: cat8_classifier.npz
    sha256: 4eeec5a7822a5a06bcc9397ded94ec256fe068536d2156ed162ff0b0c2411a04
  - name: cat8_regressor.npz
    sha256: a351c8d18e0a12d3d85358447fd3fc6446643382b7925ec39b9185c671519577
  - name: cat9_classifier.npz
    sha256: 357e75fa654297b7633e53d52b404e93806d61ddc90a61a846fc0e84a4e35e5d
  - name: cat9_regressor.npz
    sha256: 6882ab598ecf4861827c2243a19ab5e356dfe27bf8e1b27a70363b33b2911e5e
- name: cdyn-v4-mlp4x512
  version: 4
  description: 4 x 512 ReLU MLP per network (wider and deeper) trained on dataset v4 (n = 12,000) with
    the same recipe
  dataset_version: v4
  metrics:
    mean_test_accuracy: 0.97331
    min_test_accuracy: 0.94366
    mean_test_balanced_accuracy: 0.79363
    min_test_balanced_accuracy: 0.5
    mean_test_roc_auc: 0.87244
    min_test_roc_auc: 0.50053
    mean_test_mae_objective: 1047.28881
    max_test_mae_objective: 2240.01095
    mean_test_mae_com_mm: 12.5155
    max_test_mae_com_mm: 17.95228
    mean_test_mae_com_vel_mm_s: 20.74825
    max_test_mae_com_vel_mm_s: 39.51303
  held_out:
    split: test
    data: datasets/v4-heldout
    categories:
      0:
        n: 7493
        base_rate: 0.543974
        accuracy: 0.965701
        balanced_accuracy: 0.963056
        roc_auc: 0.998371
        mae_com_mm: 7.079541
        mae_com_vel_mm_s: 17.606542
      1:
        n: 2201
        base_rate: 0.715129
        accuracy: 0.946388
        balanced_accuracy: 0.943324
        roc_auc: 0.990021
        mae_com_mm: 8.776556
        mae_com_vel_mm_s: 14.808431
      2:
        n: 3237
        base_rate: 0.856966
        accuracy: 0.951807
        balanced_accuracy: 0.913403
        roc_auc: 0.985096
        mae_com_mm: 14.143746
        mae_com_vel_mm_s: 39.51303
      3:
        n: 3620
        base_rate: 0.837845
        accuracy: 0.966575
        balanced_accuracy: 0.953262
        roc_auc: 0.994768
        mae_com_mm: 13.467953
        mae_com_vel_mm_s: 31.739606
      4:
        n: 1132
        base_rate: 0.930212
        accuracy: 0.967314
        balanced_accuracy: 0.900471
        roc_auc: 0.966257
        mae_com_mm: 13.491145
        mae_com_vel_mm_s: 15.693278
      5:
        n: 1020
        base_rate: 0.976471
        accuracy: 0.978431
        balanced_accuracy: 0.663655
        roc_auc: 0.759538
        mae_com_mm: 17.62034
        mae_com_vel_mm_s: 22.062707
      6:
        n: 861
        base_rate: 0.893148
        accuracy: 0.932636
        balanced_accuracy: 0.914443
        roc_auc: 0.97149
        mae_com_mm: 10.418209
        mae_com_vel_mm_s: 12.977065
      7:
        n: 1760
        base_rate: 0.993182
        accuracy: 0.993182
        balanced_accuracy: 0.5
        roc_auc: 0.685927
        mae_com_mm: 10.448135
        mae_com_vel_mm_s: 10.771642
      8:
        n: 948
        base_rate: 0.991561
        accuracy: 0.991561
        balanced_accuracy: 0.5
        roc_auc: 0.500532
        mae_com_mm: 11.75712
        mae_com_vel_mm_s: 11.552458
      9:
        n: 1212
        base_rate: 1.0
        accuracy: 1.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 17.952284
        mae_com_vel_mm_s: 30.757726
  validation:
    split: val
    data: datasets/v4-heldout
    categories:
      0:
        n: 7323
        base_rate: 0.55906
        accuracy: 0.973098
        balanced_accuracy: 0.970673
        roc_auc: 0.998596
        mae_com_mm: 7.333844
        mae_com_vel_mm_s: 20.713927
      1:
        n: 2289
        base_rate: 0.776322
        accuracy: 0.958497
        balanced_accuracy: 0.95589
        roc_auc: 0.990498
        mae_com_mm: 6.84957
        mae_com_vel_mm_s: 7.426779
      2:
        n: 3757
        base_rate: 0.873037
        accuracy: 0.980836
        balanced_accuracy: 0.968421
        roc_auc: 0.994275
        mae_com_mm: 12.795555
        mae_com_vel_mm_s: 21.961777
      3:
        n: 3626
        base_rate: 0.871484
        accuracy: 0.982625
        balanced_accuracy: 0.968993
        roc_auc: 0.997219
        mae_com_mm: 12.45182
        mae_com_vel_mm_s: 21.875927
      4:
        n: 1308
        base_rate: 0.964067
        accuracy: 0.980887
        balanced_accuracy: 0.969604
        roc_auc: 0.992981
        mae_com_mm: 11.546529
        mae_com_vel_mm_s: 10.819603
      5:
        n: 1017
        base_rate: 0.99115
        accuracy: 1.0
        balanced_accuracy: 1.0
        roc_auc: 1.0
        mae_com_mm: 15.30134
        mae_com_vel_mm_s: 12.724326
      6:
        n: 1149
        base_rate: 0.94604
        accuracy: 0.960836
        balanced_accuracy: 0.956487
        roc_auc: 0.976051
        mae_com_mm: 9.204585
        mae_com_vel_mm_s: 6.732055
      7:
        n: 2881
        base_rate: 0.995835
        accuracy: 0.995835
        balanced_accuracy: 0.5
        roc_auc: 0.389944
        mae_com_mm: 12.434386
        mae_com_vel_mm_s: 19.204791
      8:
        n: 1277
        base_rate: 0.997651
        accuracy: 0.997651
        balanced_accuracy: 0.5
        roc_auc: 0.601256
        mae_com_mm: 10.619758
        mae_com_vel_mm_s: 9.56179
      9:
        n: 1328
        base_rate: 0.996988
        accuracy: 0.996988
        balanced_accuracy: 0.5
        roc_auc: 0.147281
        mae_com_mm: 13.626844
        mae_com_vel_mm_s: 9.506876
  inference_us_per_sample:
    batch1: 428.735
    batch64: 58.28
  files:
  - name: bundle.json
    sha256: 503d0e52e8b3230d95ea7c2168aa7d47ef17fb547ae0aaa9567c54e28464db6d
  - name: cat0_classifier.npz
    sha256: 49d0c3454e3c416665e06124629e59ab71360b9f46b883a13e8a148f41d19cad
  - name: cat0_regressor.npz
    sha256: ae3f574d0e66c48f4b0c7c1fe87ff1dd9d90efcf9df27f979fe348d508adb776
  - name: cat1_classifier.npz
    sha256: aefea6a7e661a4fd250913c5ed4dfb0302bed1e480312cbd07e9cad5b6b1c2df
  - name: cat1_regressor.npz
    sha256: 31f3954fa1870eee9154ed83ad3e4746441aeed68c6f2d0b276a844e4b4627e6
  - name: cat2_classifier.npz
    sha256: 9c907c1d53c662e3faf20856149fb363cd4d85ac21bebc43472346309d00b55f
  - name: cat2_regressor.npz
    sha256: 9e60a69ecd183ed44f88267b47c1dbf8b49d3307706227ad4a3d5ee33fe073ed
  - name: cat3_classifier.npz
    sha256: 7d524149570a57cf21c128251ed67bcac9e8930854a90601be29c47f07b13a0a
  - name: cat3_regressor.npz
    sha256: c7bbd9beccec0192d1a894a18bedeeee699b5c6f56c3e38f42a74ddd734d487d
  - name: cat4_classifier.npz
    sha256: 0885c94473b12e4b1a3c287b23b976f07e690a45376caeb38542038e36eb7e94
  - name: cat4_regressor.npz
    sha256: db7437163039170405855ad9aaea4ea3f8e785eceba367d5bc342fbf67c16348
  - name: cat5_classifier.npz
    sha256: df887a5f0dd14e1680383c682bdbdc9140380cd6cf4743af9e4bc2c4a5a521bd
  - name: cat5_regressor.npz
    sha256: fe940b568053424e3bc86f5b55c52e24b0a2a6d5efc08f59ae5d66e2caeb30f9
  - name: cat6_classifier.npz
    sha256: 27c28fa0523d390e543aa4453a65e4c9021260dcc80558aac30e53cf5e2d1959
  - name: cat6_regressor.npz
    sha256: 6a710e4cdc55785bc35b8ee915e23d44b2020dc738b36099bcf99e8ef7d66dc2
  - name: cat7_classifier.npz
    sha256: bbf5ce7774fe6c809e128fff6fff0890f593fbff710df599088b47ff794d7a15
  - name: cat7_regressor.npz
    sha256: 375b2d83e6d95562db8874e1a37f6e28c78081f01f08e469fc6011f04e0f1942
  - name: cat8_classifier.npz
    sha256: 7e83e48504345156195d0723cbf701c1a564343a4b476602f1924c5960192b3d
  - name: cat8_regressor.npz
    sha256: 30ca8070b77dd8f43959081ed62a4b1eaed70adfe9c245f682ceb10260aa3f36
  - name: cat9_classifier.npz
    sha256: 459818fa3645ce1dcd23f45629020fd8c33145264c8688cee5730d09dabae678
  - name: cat9_regressor.npz
    sha256: 8490d9c7de5f56836b91f7d425d66a73712facfed10fcd5c39c7b351bceb103d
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
