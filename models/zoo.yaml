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
  version: 8
  description: resmlp per network (conf/arch/resmlp.yaml), trained on datasets/v4 with conf/train/default.yaml's
    recipe; thresholds at the planner's operating point (conf/threshold/default.yaml)
  dataset_version: v4
  bundled: models/zoo/cdyn-v4-resmlp
  metrics:
    mean_test_accuracy: 0.96319
    min_test_accuracy: 0.91527
    mean_test_balanced_accuracy: 0.91719
    min_test_balanced_accuracy: 0.49979
    mean_test_roc_auc: 0.98148
    min_test_roc_auc: 0.87671
    mean_test_mae_objective: 655.93377
    max_test_mae_objective: 1038.05959
    mean_test_mae_com_mm: 7.38408
    max_test_mae_com_mm: 9.90491
    mean_test_mae_com_vel_mm_s: 13.30296
    max_test_mae_com_vel_mm_s: 24.25895
  held_out:
    split: test
    data: datasets/v4-heldout
    manifest_sha256: 111313cc518c60ba575b4bf6610815966422914716f4514dd26c1b841b89a124
    manifest_rows: 201324
    categories:
      0:
        n: 30684
        base_rate: 0.546148
        accuracy: 0.990581
        balanced_accuracy: 0.990273
        roc_auc: 0.999716
        mae_com_mm: 3.736125
        mae_com_vel_mm_s: 11.442831
        mae_objective: 840.211787
        median_ae_objective: 0.678307
        median_re_objective: 0.091044
        spearman_objective: 0.993318
      1:
        n: 8032
        base_rate: 0.723481
        accuracy: 0.976718
        balanced_accuracy: 0.97487
        roc_auc: 0.99743
        mae_com_mm: 5.016109
        mae_com_vel_mm_s: 8.731788
        mae_objective: 1037.9635
        median_ae_objective: 0.179297
        median_re_objective: 0.153056
        spearman_objective: 0.978768
      2:
        n: 12901
        base_rate: 0.866444
        accuracy: 0.967444
        balanced_accuracy: 0.969676
        roc_auc: 0.996383
        mae_com_mm: 8.29112
        mae_com_vel_mm_s: 24.258364
        mae_objective: 993.819967
        median_ae_objective: 0.30487
        median_re_objective: 0.145108
        spearman_objective: 0.989405
      3:
        n: 13684
        base_rate: 0.861444
        accuracy: 0.969819
        balanced_accuracy: 0.977614
        roc_auc: 0.996816
        mae_com_mm: 8.574126
        mae_com_vel_mm_s: 21.682805
        mae_objective: 974.767734
        median_ae_objective: 0.264703
        median_re_objective: 0.119365
        spearman_objective: 0.989973
      4:
        n: 4151
        base_rate: 0.948205
        accuracy: 0.9735
        balanced_accuracy: 0.964041
        roc_auc: 0.992079
        mae_com_mm: 8.924634
        mae_com_vel_mm_s: 10.123545
        mae_objective: 559.478164
        median_ae_objective: 0.847203
        median_re_objective: 0.188311
        spearman_objective: 0.98197
      5:
        n: 4591
        base_rate: 0.992594
        accuracy: 0.915269
        balanced_accuracy: 0.957318
        roc_auc: 0.981741
        mae_com_mm: 9.90493
        mae_com_vel_mm_s: 13.803748
        mae_objective: 478.557148
        median_ae_objective: 1.29126
        median_re_objective: 0.299958
        spearman_objective: 0.963888
      6:
        n: 4387
        base_rate: 0.900388
        accuracy: 0.949852
        balanced_accuracy: 0.952818
        roc_auc: 0.994294
        mae_com_mm: 5.95004
        mae_com_vel_mm_s: 8.565571
        mae_objective: 595.022895
        median_ae_objective: 0.319842
        median_re_objective: 0.246885
        spearman_objective: 0.953801
      7:
        n: 9813
        base_rate: 0.99786
        accuracy: 0.936411
        balanced_accuracy: 0.968137
        roc_auc: 0.998099
        mae_com_mm: 6.87338
        mae_com_vel_mm_s: 10.43379
        mae_objective: 235.981334
        median_ae_objective: 0.299397
        median_re_objective: 0.208587
        spearman_objective: 0.959929
      8:
        n: 4799
        base_rate: 0.996874
        accuracy: 0.996458
        balanced_accuracy: 0.499791
        roc_auc: 0.876714
        mae_com_mm: 7.931518
        mae_com_vel_mm_s: 9.45219
        mae_objective: 451.074508
        median_ae_objective: 0.619737
        median_re_objective: 0.162417
        spearman_objective: 0.973386
      9:
        n: 4169
        base_rate: 1.0
        accuracy: 0.955625
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 8.684216
        mae_com_vel_mm_s: 14.600615
        mae_objective: 395.871701
        median_ae_objective: 0.916043
        median_re_objective: 0.226463
        spearman_objective: 0.963018
  validation:
    split: val
    data: datasets/v4-heldout
    manifest_sha256: 111313cc518c60ba575b4bf6610815966422914716f4514dd26c1b841b89a124
    manifest_rows: 201324
    categories:
      0:
        n: 30647
        base_rate: 0.561393
        accuracy: 0.991125
        balanced_accuracy: 0.991054
        roc_auc: 0.999715
        mae_com_mm: 4.023943
        mae_com_vel_mm_s: 12.937123
        mae_objective: 1207.514841
        median_ae_objective: 0.726393
        median_re_objective: 0.092983
        spearman_objective: 0.993927
      1:
        n: 8960
        base_rate: 0.74029
        accuracy: 0.983371
        balanced_accuracy: 0.985281
        roc_auc: 0.998754
        mae_com_mm: 4.538534
        mae_com_vel_mm_s: 6.330668
        mae_objective: 826.320078
        median_ae_objective: 0.166613
        median_re_objective: 0.155734
        spearman_objective: 0.978466
      2:
        n: 15052
        base_rate: 0.878754
        accuracy: 0.979471
        balanced_accuracy: 0.977928
        roc_auc: 0.997166
        mae_com_mm: 7.536597
        mae_com_vel_mm_s: 16.740642
        mae_objective: 800.713337
        median_ae_objective: 0.282657
        median_re_objective: 0.137436
        spearman_objective: 0.987525
      3:
        n: 14921
        base_rate: 0.873467
        accuracy: 0.981436
        balanced_accuracy: 0.984164
        roc_auc: 0.998676
        mae_com_mm: 7.231448
        mae_com_vel_mm_s: 18.504048
        mae_objective: 793.731417
        median_ae_objective: 0.250208
        median_re_objective: 0.114597
        spearman_objective: 0.990793
      4:
        n: 4933
        base_rate: 0.961078
        accuracy: 0.96939
        balanced_accuracy: 0.976579
        roc_auc: 0.994204
        mae_com_mm: 8.915289
        mae_com_vel_mm_s: 11.908659
        mae_objective: 725.493997
        median_ae_objective: 0.845963
        median_re_objective: 0.182354
        spearman_objective: 0.982711
      5:
        n: 4204
        base_rate: 0.969791
        accuracy: 0.921741
        balanced_accuracy: 0.917694
        roc_auc: 0.978458
        mae_com_mm: 8.534607
        mae_com_vel_mm_s: 11.148081
        mae_objective: 1097.855317
        median_ae_objective: 0.957057
        median_re_objective: 0.255788
        spearman_objective: 0.968238
      6:
        n: 4739
        base_rate: 0.924246
        accuracy: 0.95421
        balanced_accuracy: 0.958606
        roc_auc: 0.989933
        mae_com_mm: 5.850174
        mae_com_vel_mm_s: 7.925343
        mae_objective: 479.570653
        median_ae_objective: 0.313163
        median_re_objective: 0.227359
        spearman_objective: 0.957293
      7:
        n: 10220
        base_rate: 0.994521
        accuracy: 0.934051
        balanced_accuracy: 0.940206
        roc_auc: 0.98135
        mae_com_mm: 8.215121
        mae_com_vel_mm_s: 12.555831
        mae_objective: 555.379254
        median_ae_objective: 0.324731
        median_re_objective: 0.208525
        spearman_objective: 0.961756
      8:
        n: 5099
        base_rate: 0.99745
        accuracy: 0.997058
        balanced_accuracy: 0.614893
        roc_auc: 0.957183
        mae_com_mm: 8.077295
        mae_com_vel_mm_s: 8.606537
        mae_objective: 451.182319
        median_ae_objective: 0.676423
        median_re_objective: 0.173319
        spearman_objective: 0.974618
      9:
        n: 5338
        base_rate: 0.991383
        accuracy: 0.917947
        balanced_accuracy: 0.678465
        roc_auc: 0.873517
        mae_com_mm: 10.441761
        mae_com_vel_mm_s: 18.816483
        mae_objective: 911.970978
        median_ae_objective: 1.268293
        median_re_objective: 0.243423
        spearman_objective: 0.941902
  inference_us_per_sample:
    batch1: 520.826
    batch64: 48.017
  files:
  - name: README.md
    sha256: 3a67fe0bed620c3763a18353a2b6b1d89ee3db6059c0020e15000f5ce9145f4c
  - name: bundle.json
    sha256: f929f0efc02c6d1f7bbee7f3a0099bc5dac468a6d86bd8ead7995773e65ea652
  - name: cat0_classifier.npz
    sha256: 05b06092f670b23b9b9350a8ac2a7d3c999454f36a11a27f5d73200e4229ff87
  - name: cat0_regressor.npz
    sha256: 2711e469f96026bd289b17e5c8f98e2f12dffced9fc6adbb66a9a9d29fe1a428
  - name: cat1_classifier.npz
    sha256: 34e5005562cf716fce0c66ef403c1d51cdc5475ab4fe3541eb4ac49724a274b2
  - name: cat1_regressor.npz
    sha256: dfe1681b71b66b8be384bca9cd0a8d44df89c95ec1f485af80410a081a7a7b34
  - name: cat2_classifier.npz
    sha256: 6ea273218b193fdfd43a41b0e5bbf45b78223c707916ea12ca2be89a2025277b
  - name: cat2_regressor.npz
    sha256: 89d12c802810288a6e100f37cad01d76d4319fef86e949622a79d109e70f9e37
  - name: cat3_classifier.npz
    sha256: 80797f9aea37c700de4c777ecf6ae69fdfc1a25cb59734bd2f83ed64c6412550
  - name: cat3_regressor.npz
    sha256: bf922275336e1d3c29eb4aaa9f00874a4bdf8bdef7e145473a7954a31ec765d4
  - name: cat4_classifier.npz
    sha256: 325f4524f680a79903941bfdb5440d6b4106f842dfd5bd04f46daadd42a7b783
  - name: cat4_regressor.npz
    sha256: 44ff1a75c12f63d40bdb7fce9551ddc3345f1e2662a779414ed505fb565f4c40
  - name: cat5_classifier.npz
    sha256: 31e314fc94f62f4137ed1d7acfd7bd7c2ebae4752938d58f1ec9084afe7795c3
  - name: cat5_regressor.npz
    sha256: a4c43a6d6cdf160b3f6019bcd5b57e3ef086e120395b20471cc731800955d879
  - name: cat6_classifier.npz
    sha256: e5424dd59f93ebef65aa3d3a09e71f254750cfd1a8197b0b01a3f19a3fb324bb
  - name: cat6_regressor.npz
    sha256: a751b628d665af897db21977dd76e00237d3585bf62b2179a6db97e04f574869
  - name: cat7_classifier.npz
    sha256: e2d7d74d1a4ef0c4ee650f4cfbe315be16e988ec0ca6807179ffc01d36b60a8b
  - name: cat7_regressor.npz
    sha256: 5129122553c4d04934b150365922d2d0d27626bd01718afa7b61272ad6b21537
  - name: cat8_classifier.npz
    sha256: e922ba1f96d8990fb9217ff1974488203007b6a4bf7aff6870d04db824fcaca7
  - name: cat8_regressor.npz
    sha256: 14dc399effc8eb39c70939133d7a6fc679bdf2655d68a812696efc9e90e2b648
  - name: cat9_classifier.npz
    sha256: ac2f669c992cc7e4f5f35346dba89974b3477f36ea0e7c251f81825f3e27ae78
  - name: cat9_regressor.npz
    sha256: a7fb7950ce3cd26f745f32709a939f965fc3a54a2234399b915a91766dd8dc73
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
- name: cdyn-v4-resmlp-physics
  version: 8
  description: resmlp_physics per network (conf/arch/resmlp_physics.yaml), trained on datasets/v4 with
    conf/train/default.yaml's recipe; thresholds at the planner's operating point (conf/threshold/default.yaml)
  dataset_version: v4
  bundled: models/zoo/cdyn-v4-resmlp-physics
  metrics:
    mean_test_accuracy: 0.96552
    min_test_accuracy: 0.93524
    mean_test_balanced_accuracy: 0.91195
    min_test_balanced_accuracy: 0.5
    mean_test_roc_auc: 0.99017
    min_test_roc_auc: 0.95874
    mean_test_mae_objective: 676.59615
    max_test_mae_objective: 1091.8937
    mean_test_mae_com_mm: 7.2707
    max_test_mae_com_mm: 9.71697
    mean_test_mae_com_vel_mm_s: 12.54867
    max_test_mae_com_vel_mm_s: 23.38656
  held_out:
    split: test
    data: datasets/v4-heldout
    manifest_sha256: 111313cc518c60ba575b4bf6610815966422914716f4514dd26c1b841b89a124
    manifest_rows: 201324
    categories:
      0:
        n: 30684
        base_rate: 0.546148
        accuracy: 0.992602
        balanced_accuracy: 0.992548
        roc_auc: 0.999711
        mae_com_mm: 3.56664
        mae_com_vel_mm_s: 10.840295
        mae_objective: 909.679685
        median_ae_objective: 0.593042
        median_re_objective: 0.084902
        spearman_objective: 0.993798
      1:
        n: 8032
        base_rate: 0.723481
        accuracy: 0.978088
        balanced_accuracy: 0.977485
        roc_auc: 0.997847
        mae_com_mm: 4.981678
        mae_com_vel_mm_s: 8.566047
        mae_objective: 1092.085386
        median_ae_objective: 0.188723
        median_re_objective: 0.160167
        spearman_objective: 0.979022
      2:
        n: 12901
        base_rate: 0.866444
        accuracy: 0.968375
        balanced_accuracy: 0.971195
        roc_auc: 0.997298
        mae_com_mm: 8.2293
        mae_com_vel_mm_s: 23.386172
        mae_objective: 1020.219945
        median_ae_objective: 0.312683
        median_re_objective: 0.147038
        spearman_objective: 0.989545
      3:
        n: 13684
        base_rate: 0.861444
        accuracy: 0.959442
        balanced_accuracy: 0.971369
        roc_auc: 0.996927
        mae_com_mm: 8.438799
        mae_com_vel_mm_s: 21.635858
        mae_objective: 982.295828
        median_ae_objective: 0.245162
        median_re_objective: 0.110799
        spearman_objective: 0.990759
      4:
        n: 4151
        base_rate: 0.948205
        accuracy: 0.947483
        balanced_accuracy: 0.965711
        roc_auc: 0.99631
        mae_com_mm: 8.543395
        mae_com_vel_mm_s: 9.244769
        mae_objective: 538.161666
        median_ae_objective: 0.717662
        median_re_objective: 0.176803
        spearman_objective: 0.98201
      5:
        n: 4591
        base_rate: 0.992594
        accuracy: 0.941843
        balanced_accuracy: 0.868531
        roc_auc: 0.967445
        mae_com_mm: 9.716714
        mae_com_vel_mm_s: 10.726741
        mae_objective: 586.112265
        median_ae_objective: 1.09905
        median_re_objective: 0.270024
        spearman_objective: 0.967534
      6:
        n: 4387
        base_rate: 0.900388
        accuracy: 0.948028
        balanced_accuracy: 0.967069
        roc_auc: 0.99749
        mae_com_mm: 6.02013
        mae_com_vel_mm_s: 8.525232
        mae_objective: 603.845606
        median_ae_objective: 0.306796
        median_re_objective: 0.239022
        spearman_objective: 0.955941
      7:
        n: 9813
        base_rate: 0.99786
        accuracy: 0.98716
        balanced_accuracy: 0.993566
        roc_auc: 0.999781
        mae_com_mm: 6.762987
        mae_com_vel_mm_s: 10.144838
        mae_objective: 203.854065
        median_ae_objective: 0.286356
        median_re_objective: 0.200132
        spearman_objective: 0.959389
      8:
        n: 4799
        base_rate: 0.996874
        accuracy: 0.996874
        balanced_accuracy: 0.5
        roc_auc: 0.958751
        mae_com_mm: 7.54619
        mae_com_vel_mm_s: 8.177676
        mae_objective: 435.893003
        median_ae_objective: 0.571638
        median_re_objective: 0.154217
        spearman_objective: 0.977272
      9:
        n: 4169
        base_rate: 1.0
        accuracy: 0.935236
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 8.944452
        mae_com_vel_mm_s: 14.298804
        mae_objective: 397.660373
        median_ae_objective: 0.810055
        median_re_objective: 0.204161
        spearman_objective: 0.970271
  validation:
    split: val
    data: datasets/v4-heldout
    manifest_sha256: 111313cc518c60ba575b4bf6610815966422914716f4514dd26c1b841b89a124
    manifest_rows: 201324
    categories:
      0:
        n: 30647
        base_rate: 0.561393
        accuracy: 0.992397
        balanced_accuracy: 0.992619
        roc_auc: 0.999769
        mae_com_mm: 3.822489
        mae_com_vel_mm_s: 12.297027
        mae_objective: 1273.7645
        median_ae_objective: 0.642234
        median_re_objective: 0.086796
        spearman_objective: 0.994049
      1:
        n: 8960
        base_rate: 0.74029
        accuracy: 0.986272
        balanced_accuracy: 0.987241
        roc_auc: 0.999142
        mae_com_mm: 4.393214
        mae_com_vel_mm_s: 6.290261
        mae_objective: 900.700911
        median_ae_objective: 0.177048
        median_re_objective: 0.166253
        spearman_objective: 0.977481
      2:
        n: 15052
        base_rate: 0.878754
        accuracy: 0.978342
        balanced_accuracy: 0.980828
        roc_auc: 0.997961
        mae_com_mm: 7.36946
        mae_com_vel_mm_s: 16.512517
        mae_objective: 685.224539
        median_ae_objective: 0.289564
        median_re_objective: 0.141623
        spearman_objective: 0.986852
      3:
        n: 14921
        base_rate: 0.873467
        accuracy: 0.972991
        balanced_accuracy: 0.980689
        roc_auc: 0.998004
        mae_com_mm: 7.247295
        mae_com_vel_mm_s: 17.922112
        mae_objective: 792.279562
        median_ae_objective: 0.230174
        median_re_objective: 0.106678
        spearman_objective: 0.991026
      4:
        n: 4933
        base_rate: 0.961078
        accuracy: 0.944456
        balanced_accuracy: 0.961108
        roc_auc: 0.992315
        mae_com_mm: 8.411943
        mae_com_vel_mm_s: 10.91612
        mae_objective: 700.809035
        median_ae_objective: 0.761289
        median_re_objective: 0.176879
        spearman_objective: 0.983256
      5:
        n: 4204
        base_rate: 0.969791
        accuracy: 0.933397
        balanced_accuracy: 0.958032
        roc_auc: 0.991999
        mae_com_mm: 8.454511
        mae_com_vel_mm_s: 9.946988
        mae_objective: 1137.598832
        median_ae_objective: 0.877943
        median_re_objective: 0.231226
        spearman_objective: 0.969036
      6:
        n: 4739
        base_rate: 0.924246
        accuracy: 0.950622
        balanced_accuracy: 0.966895
        roc_auc: 0.993525
        mae_com_mm: 5.987426
        mae_com_vel_mm_s: 8.065539
        mae_objective: 453.275304
        median_ae_objective: 0.306137
        median_re_objective: 0.230785
        spearman_objective: 0.955599
      7:
        n: 10220
        base_rate: 0.994521
        accuracy: 0.981115
        balanced_accuracy: 0.981626
        roc_auc: 0.995634
        mae_com_mm: 7.9582
        mae_com_vel_mm_s: 11.766958
        mae_objective: 513.878066
        median_ae_objective: 0.308893
        median_re_objective: 0.202817
        spearman_objective: 0.961213
      8:
        n: 5099
        base_rate: 0.99745
        accuracy: 0.99745
        balanced_accuracy: 0.5
        roc_auc: 0.955942
        mae_com_mm: 7.989497
        mae_com_vel_mm_s: 7.998974
        mae_objective: 452.918893
        median_ae_objective: 0.607105
        median_re_objective: 0.153315
        spearman_objective: 0.976955
      9:
        n: 5338
        base_rate: 0.991383
        accuracy: 0.920195
        balanced_accuracy: 0.83045
        roc_auc: 0.949411
        mae_com_mm: 9.84348
        mae_com_vel_mm_s: 16.215349
        mae_objective: 902.919406
        median_ae_objective: 1.019162
        median_re_objective: 0.21726
        spearman_objective: 0.952483
  inference_us_per_sample:
    batch1: 1032.687
    batch64: 139.401
  files:
  - name: README.md
    sha256: 811062112ca2b7fff1fe208d32f57a9c98b12f06091eba90c3dfc1286b39a11b
  - name: bundle.json
    sha256: 751fd37f08bc4a4801de260647ebb7fc1761173417cefadef65174638224e6e7
  - name: cat0_classifier.npz
    sha256: 2cf1b79849e71b5f167ed5d22dc796a60f3f82721614af5067a98c69bed01282
  - name: cat0_regressor.npz
    sha256: 47a03aa83032e4a7bfb516b0ed1e37f7a0590ef339d0e594cc4366d2f7111604
  - name: cat1_classifier.npz
    sha256: 5824cb9ebf6668fa4ec897efe0e69f189de2259daf62c2332f28dd2504d8a9f9
  - name: cat1_regressor.npz
    sha256: ef3aee6a2c45d99316e21d7a2a75630ccce4c614de004686a86c8f0536ad0ebf
  - name: cat2_classifier.npz
    sha256: ffc843a5e7bb6b52b9b92d8626e722181df458fc2d2a1b21fdd89a52a45aedfd
  - name: cat2_regressor.npz
    sha256: ffe66ccfe945f07b5c5c8120eb49b05539e30dedda89b5bbea78063ed33b6533
  - name: cat3_classifier.npz
    sha256: 28aa1957ae96b5e446d3f22d0cd7c03036a126f3be5ef5ce24ac05b4fdf8e792
  - name: cat3_regressor.npz
    sha256: 4db6662384aabde28904ff7b220a2e57ae0fe3893e4397054893c9c086b8852d
  - name: cat4_classifier.npz
    sha256: 48086832f102ea7b9bc0e994c85baf1d6a8a45d4f82801a3a61c996b960785ea
  - name: cat4_regressor.npz
    sha256: 416a1faf22586689f5a07d9494223a5fadc0dee02a1fdcf3e2f9d34ba5fbfe18
  - name: cat5_classifier.npz
    sha256: 53be5d42c69c979582f4576f61c689cd0ad434542415537a7b690bad6e17a64b
  - name: cat5_regressor.npz
    sha256: f0c904434fad5f40903c1cc5d1e1b794825ad43a54aba336008a7993f845bdee
  - name: cat6_classifier.npz
    sha256: fd63f77dda9ef205759f81bbf458f50d742c1a02fbb53c7ce5db5264b8f5c491
  - name: cat6_regressor.npz
    sha256: f24e5be087ad22ea1f514f4ab3fe6790250fc52f4196a619b9829bade6a5c079
  - name: cat7_classifier.npz
    sha256: 7d5098048f86279119c14a14e8686ec80a9cff88b475f8f9649cca7083ebc5c6
  - name: cat7_regressor.npz
    sha256: 1211eaae72481da50717089298a3a7d9670dd31d593b731b617863cd27e386c2
  - name: cat8_classifier.npz
    sha256: b01ec039eff7c4a13dc89016e3420308c5b0799e68b17e6158188af69a012ff1
  - name: cat8_regressor.npz
    sha256: a02100c31219fd73a576969b836d7903082c656b5e0dc1e44f4f70d233512c3c
  - name: cat9_classifier.npz
    sha256: 0e4a9002804d596940c82efd6fe13b82954940973a7bfe46076d4fdc01430936
  - name: cat9_regressor.npz
    sha256: 407e677e70d9c6a0119f3f8feff7925fa1dfd09168ac587e9bd2a84a5dc53d2e
