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
# `python models/zoo.py list` prints the leaderboard; `python models/zoo.py rank` ranks the
# entries on their validation scores (models/leaderboard.py states the rule).
base_url: null
# the default model (`model=default`): the best on dataset v4's validation scenes by `zoo.py
# rank`'s rule. Only it (and the v3 model that preceded it) ship in the repository; the other
# entries are fetched from a mirror (base_url, $DYNCONTACT_ZOO_URL or --base-url)
default: cdyn-v4-resmlp
models:
- name: cdyn-v4-resmlp
  version: 3
  description: 'Residual MLP (256-wide stem, 4 pre-LayerNorm residual blocks) per network, trained on
    dataset v4 (n = 6,000, at least 6,000 rows per category; the recipe of conf/train/default.yaml, L1
    regressor loss since version 3); the default model: the best on v4 validation scenes (models/leaderboard.py)'
  dataset_version: v4
  bundled: models/zoo/cdyn-v4-resmlp
  metrics:
    mean_test_accuracy: 0.97608
    min_test_accuracy: 0.95353
    mean_test_balanced_accuracy: 0.77264
    min_test_balanced_accuracy: 0.5
    mean_test_roc_auc: 0.94718
    min_test_roc_auc: 0.73862
    mean_test_mae_objective: 879.20968
    max_test_mae_objective: 2547.23478
    mean_test_mae_com_mm: 12.48324
    max_test_mae_com_mm: 21.57653
    mean_test_mae_com_vel_mm_s: 22.44065
    max_test_mae_com_vel_mm_s: 48.44461
  held_out:
    split: test
    data: datasets/v4-heldout
    categories:
      0:
        n: 3556
        base_rate: 0.552587
        accuracy: 0.956693
        balanced_accuracy: 0.952141
        roc_auc: 0.998214
        mae_com_mm: 6.373687
        mae_com_vel_mm_s: 16.620532
      1:
        n: 1175
        base_rate: 0.706383
        accuracy: 0.961702
        balanced_accuracy: 0.93817
        roc_auc: 0.985364
        mae_com_mm: 6.632409
        mae_com_vel_mm_s: 14.834581
      2:
        n: 1571
        base_rate: 0.897518
        accuracy: 0.947167
        balanced_accuracy: 0.934805
        roc_auc: 0.984503
        mae_com_mm: 14.769561
        mae_com_vel_mm_s: 42.22096
      3:
        n: 1574
        base_rate: 0.884371
        accuracy: 0.959975
        balanced_accuracy: 0.936774
        roc_auc: 0.981302
        mae_com_mm: 11.647195
        mae_com_vel_mm_s: 27.153358
      4:
        n: 671
        base_rate: 0.925484
        accuracy: 0.928465
        balanced_accuracy: 0.924573
        roc_auc: 0.984219
        mae_com_mm: 14.256939
        mae_com_vel_mm_s: 16.931555
      5:
        n: 396
        base_rate: 0.987374
        accuracy: 0.987374
        balanced_accuracy: 0.5
        roc_auc: 0.738619
        mae_com_mm: 21.576525
        mae_com_vel_mm_s: 26.114299
      6:
        n: 426
        base_rate: 0.880282
        accuracy: 0.960094
        balanced_accuracy: 0.909569
        roc_auc: 0.984157
        mae_com_mm: 8.101694
        mae_com_vel_mm_s: 9.690485
      7:
        n: 927
        base_rate: 0.996764
        accuracy: 0.996764
        balanced_accuracy: 0.5
        roc_auc: 0.99062
        mae_com_mm: 9.202592
        mae_com_vel_mm_s: 9.854311
      8:
        n: 476
        base_rate: 0.991597
        accuracy: 0.991597
        balanced_accuracy: 0.5
        roc_auc: 0.877648
        mae_com_mm: 11.975971
        mae_com_vel_mm_s: 12.541795
      9:
        n: 476
        base_rate: 1.0
        accuracy: 1.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 20.29586
        mae_com_vel_mm_s: 48.444608
  validation:
    split: val
    data: datasets/v4-heldout
    categories:
      0:
        n: 3991
        base_rate: 0.56452
        accuracy: 0.972438
        balanced_accuracy: 0.969933
        roc_auc: 0.997715
        mae_com_mm: 6.959179
        mae_com_vel_mm_s: 21.825019
      1:
        n: 1245
        base_rate: 0.783133
        accuracy: 0.981526
        balanced_accuracy: 0.970798
        roc_auc: 0.997504
        mae_com_mm: 6.276691
        mae_com_vel_mm_s: 7.940073
      2:
        n: 1963
        base_rate: 0.900662
        accuracy: 0.952114
        balanced_accuracy: 0.952885
        roc_auc: 0.992221
        mae_com_mm: 11.712988
        mae_com_vel_mm_s: 20.541783
      3:
        n: 1994
        base_rate: 0.888164
        accuracy: 0.961384
        balanced_accuracy: 0.956703
        roc_auc: 0.99169
        mae_com_mm: 10.744629
        mae_com_vel_mm_s: 21.151197
      4:
        n: 721
        base_rate: 0.957004
        accuracy: 0.958391
        balanced_accuracy: 0.962856
        roc_auc: 0.990884
        mae_com_mm: 9.821028
        mae_com_vel_mm_s: 7.123787
      5:
        n: 729
        base_rate: 0.987654
        accuracy: 0.987654
        balanced_accuracy: 0.5
        roc_auc: 0.998611
        mae_com_mm: 15.318074
        mae_com_vel_mm_s: 13.151786
      6:
        n: 749
        base_rate: 0.946595
        accuracy: 0.982644
        balanced_accuracy: 0.967243
        roc_auc: 0.993054
        mae_com_mm: 8.570856
        mae_com_vel_mm_s: 7.427126
      7:
        n: 1941
        base_rate: 0.996394
        accuracy: 0.996394
        balanced_accuracy: 0.5
        roc_auc: 0.975329
        mae_com_mm: 11.952678
        mae_com_vel_mm_s: 19.039133
      8:
        n: 859
        base_rate: 0.996508
        accuracy: 0.996508
        balanced_accuracy: 0.5
        roc_auc: 0.884346
        mae_com_mm: 10.927764
        mae_com_vel_mm_s: 11.824512
      9:
        n: 736
        base_rate: 1.0
        accuracy: 1.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 13.148827
        mae_com_vel_mm_s: 13.119437
  inference_us_per_sample:
    batch1: 473.997
    batch64: 62.863
  files:
  - name: bundle.json
    sha256: 759e6e40327c7bcdf65deeee7d800c0161781e9e15a0922846dd17b4babef963
  - name: cat0_classifier.npz
    sha256: e2b350543fbc99a9e1738f54772f438f53ee2154c1cc6a419e95962a10640ce6
  - name: cat0_regressor.npz
    sha256: 64e0ce44557c7cf86ee8aee6e31a0c100a5b8a93cfcf09a172be06c00b082f50
  - name: cat1_classifier.npz
    sha256: f2cbeaac9159f6bd077f8590f492daac78d484896d2376d521bc80909c6a6a38
  - name: cat1_regressor.npz
    sha256: 1e94855129a5aa2d0a89337f50bbcf20c331b32104d411de0db88d75367c0afd
  - name: cat2_classifier.npz
    sha256: 89320fed1b3746efd0a5722d5bc99949ecb11eacec8480200bd314007eb5a0a1
  - name: cat2_regressor.npz
    sha256: 202bf3e13e6843788f5504b8ddf2b813e624067b286bd987aa01b8c09c7b7d21
  - name: cat3_classifier.npz
    sha256: 29a8d882e6e2df818f343410ff75fd9a014da9bafba26975c8c7adf585f16657
  - name: cat3_regressor.npz
    sha256: 47ea6f8b3815ccc03dc5a8e67fb6cc765d10c9873251601ad55b76daa5e115d0
  - name: cat4_classifier.npz
    sha256: aa556c2c64a65ecd19e5e3abc94345fbf6fa3014d91e34260e7af94cca2ffa44
  - name: cat4_regressor.npz
    sha256: df65e0292656cd00eaba8270f1f9e508d44e64d421988e2c9c06f2be1d84c29f
  - name: cat5_classifier.npz
    sha256: 6fa10b7216b01d3a27a627c225e890c25719cbea969fbeca7b2106a581e9ec51
  - name: cat5_regressor.npz
    sha256: 96f6bdf06c6e25eb87342e7002adcd2b1a9f8c43beb35ddd4db21d3204a6931d
  - name: cat6_classifier.npz
    sha256: b67f7e064bcb71b0afcfca4a358f2f6219113b0b9519c14787cf010834060f95
  - name: cat6_regressor.npz
    sha256: 83c9fd2a423ad9edf83809092b27ef9e0f08c3a8a03b2116c0071f67b85e3644
  - name: cat7_classifier.npz
    sha256: 97cc22475cc17c300dd8536afdf9335f8be9303b8c352c441a2b3fa43d55fc70
  - name: cat7_regressor.npz
    sha256: e7326691f62baf700e77e47c41ed0ba1973eb23c84d1ccb4d138172340876534
  - name: cat8_classifier.npz
    sha256: 446b0c85e5b88a82751371c98bbc8f6e723347e777f60f5e8cbee941e088d8c1
  - name: cat8_regressor.npz
    sha256: 98c1a12e4f674b1c9ac55dacacbff4796858c5f8c84e83124bea526f5b4de185
  - name: cat9_classifier.npz
    sha256: 744dade3cc101cdaef40b5673f8c6083e01dd892a9ae36ed3bf5ab101c49e282
  - name: cat9_regressor.npz
    sha256: 3f434e402622ec5768d7ab210957baed62b9227c83f5e028c13111e88337e322
- name: cdyn-v4-mlp3x256
  version: 3
  description: The paper's architecture (3 x 256 ReLU MLP per network) trained on dataset v4 (n = 6,000)
    with the same recipe
  dataset_version: v4
  metrics:
    mean_test_accuracy: 0.97197
    min_test_accuracy: 0.94043
    mean_test_balanced_accuracy: 0.77065
    min_test_balanced_accuracy: 0.47826
    mean_test_roc_auc: 0.71763
    min_test_roc_auc: 0.009
    mean_test_mae_objective: 1287.58127
    max_test_mae_objective: 3281.58557
    mean_test_mae_com_mm: 14.38249
    max_test_mae_com_mm: 22.65194
    mean_test_mae_com_vel_mm_s: 23.88136
    max_test_mae_com_vel_mm_s: 47.11716
  held_out:
    split: test
    data: datasets/v4-heldout
    categories:
      0:
        n: 3556
        base_rate: 0.552587
        accuracy: 0.955849
        balanced_accuracy: 0.951198
        roc_auc: 0.998399
        mae_com_mm: 9.892796
        mae_com_vel_mm_s: 22.943734
      1:
        n: 1175
        base_rate: 0.706383
        accuracy: 0.954894
        balanced_accuracy: 0.929116
        roc_auc: 0.991273
        mae_com_mm: 8.130285
        mae_com_vel_mm_s: 15.118643
      2:
        n: 1571
        base_rate: 0.897518
        accuracy: 0.958625
        balanced_accuracy: 0.91918
        roc_auc: 0.991185
        mae_com_mm: 17.01387
        mae_com_vel_mm_s: 42.692325
      3:
        n: 1574
        base_rate: 0.884371
        accuracy: 0.968869
        balanced_accuracy: 0.946579
        roc_auc: 0.991131
        mae_com_mm: 13.780032
        mae_com_vel_mm_s: 27.761052
      4:
        n: 671
        base_rate: 0.925484
        accuracy: 0.90611
        balanced_accuracy: 0.903301
        roc_auc: 0.970177
        mae_com_mm: 16.543157
        mae_com_vel_mm_s: 20.737659
      5:
        n: 396
        base_rate: 0.987374
        accuracy: 0.944444
        balanced_accuracy: 0.478261
        roc_auc: 0.500767
        mae_com_mm: 22.651936
        mae_com_vel_mm_s: 29.325172
      6:
        n: 426
        base_rate: 0.880282
        accuracy: 0.957746
        balanced_accuracy: 0.908235
        roc_auc: 0.967791
        mae_com_mm: 10.044191
        mae_com_vel_mm_s: 9.841922
      7:
        n: 927
        base_rate: 0.996764
        accuracy: 0.996764
        balanced_accuracy: 0.5
        roc_auc: 0.038961
        mae_com_mm: 10.932356
        mae_com_vel_mm_s: 9.495808
      8:
        n: 476
        base_rate: 0.991597
        accuracy: 0.991597
        balanced_accuracy: 0.5
        roc_auc: 0.009004
        mae_com_mm: 14.020669
        mae_com_vel_mm_s: 13.780134
      9:
        n: 476
        base_rate: 1.0
        accuracy: 1.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 20.815642
        mae_com_vel_mm_s: 47.117156
  validation:
    split: val
    data: datasets/v4-heldout
    categories:
      0:
        n: 3991
        base_rate: 0.56452
        accuracy: 0.974442
        balanced_accuracy: 0.971708
        roc_auc: 0.998331
        mae_com_mm: 10.360299
        mae_com_vel_mm_s: 27.686798
      1:
        n: 1245
        base_rate: 0.783133
        accuracy: 0.972691
        balanced_accuracy: 0.965157
        roc_auc: 0.994651
        mae_com_mm: 7.999337
        mae_com_vel_mm_s: 7.907435
      2:
        n: 1963
        base_rate: 0.900662
        accuracy: 0.978604
        balanced_accuracy: 0.96759
        roc_auc: 0.994141
        mae_com_mm: 14.4392
        mae_com_vel_mm_s: 22.451658
      3:
        n: 1994
        base_rate: 0.888164
        accuracy: 0.978435
        balanced_accuracy: 0.966302
        roc_auc: 0.993065
        mae_com_mm: 13.498249
        mae_com_vel_mm_s: 21.940173
      4:
        n: 721
        base_rate: 0.957004
        accuracy: 0.909847
        balanced_accuracy: 0.937494
        roc_auc: 0.98892
        mae_com_mm: 11.266207
        mae_com_vel_mm_s: 7.245178
      5:
        n: 729
        base_rate: 0.987654
        accuracy: 0.990398
        balanced_accuracy: 0.885417
        roc_auc: 0.996914
        mae_com_mm: 17.05617
        mae_com_vel_mm_s: 13.269377
      6:
        n: 749
        base_rate: 0.946595
        accuracy: 0.982644
        balanced_accuracy: 0.967243
        roc_auc: 0.996721
        mae_com_mm: 10.948771
        mae_com_vel_mm_s: 6.841607
      7:
        n: 1941
        base_rate: 0.996394
        accuracy: 0.996394
        balanced_accuracy: 0.5
        roc_auc: 0.56057
        mae_com_mm: 13.922008
        mae_com_vel_mm_s: 17.985492
      8:
        n: 859
        base_rate: 0.996508
        accuracy: 0.996508
        balanced_accuracy: 0.5
        roc_auc: 0.669003
        mae_com_mm: 12.735725
        mae_com_vel_mm_s: 11.735003
      9:
        n: 736
        base_rate: 1.0
        accuracy: 1.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 14.464135
        mae_com_vel_mm_s: 11.978744
  inference_us_per_sample:
    batch1: 64.759
    batch64: 11.809
  files:
  - name: bundle.json
    sha256: 872ee7d69dd97a356bcbc7427d001ab88d7fd22ef15dcc8cfd4d01a093e7eb07
  - name: cat0_classifier.npz
    sha256: 9598f5adaa8b7611e7052e586cc15116ac45d19d72a677f8d5346f3e721c99f8
  - name: cat0_regressor.npz
    sha256: 0af2de02c6593439204d90104f7b5582319a7c1a3783f8e0b6d51f550cdbfe0e
  - name: cat1_classifier.npz
    sha256: 7f99b23dd01adb0896d7ae0637660992fe9bac58c042fc80f97f039c060a5912
  - name: cat1_regressor.npz
    sha256: 0b3320d10d744086f85e1c97713bc28adab1c83e44da42161bbf5ff66f9ca4cf
  - name: cat2_classifier.npz
    sha256: 057bd8f2f3597fc9c885f279bfa3963d564b69cdb7359c97be67e24970c51f8a
  - name: cat2_regressor.npz
    sha256: 5ffebfb594f7b42c7e1c4061cd0038a6dccd18a02395fc9f01221c7301ceb1a7
  - name: cat3_classifier.npz
    sha256: e96c146baaa1de78a0c87b5867897f2c9e0d862afbc428aab336e3c5aef4ef5b
  - name: cat3_regressor.npz
    sha256: 32f2030ff55be780e59ce4ac83c0a97e14a6af14966a32d82b828e1ba83f9ddf
  - name: cat4_classifier.npz
    sha256: 68f480e729f70212770ebd88bc12ce41fe345f45c089acafd94c80ed3268b80c
  - name: cat4_regressor.npz
    sha256: 25ed82d1cd6a80a61897a1acc2e0796a5c21660c12e7ae1612fb500fe2f75e40
  - name: cat5_classifier.npz
    sha256: 1d6c6572805c35cf29f28d7a0143af2df3c353025f03d8a0393157bce605e418
  - name: cat5_regressor.npz
    sha256: 19ffc8e5b3737ec7b9a7194a8a871f9f75f1896119739c7269e3aa7b253e0c2a
  - name: cat6_classifier.npz
    sha256: d55d8d44baf7779ae32ad936ae83f037cc20949b63716c66ca26f9e062213e60
  - name: cat6_regressor.npz
    sha256: da70e8c4943e1437521f8acc52f8516030d8630c5f2e1d082f18aace3564c45d
  - name: cat7_classifier.npz
    sha256: b6d58d92e0433a001e46a3548b5e092c7bd6d6c2767c387da9d9b3cf239365ac
  - name: cat7_regressor.npz
    sha256: 7b65f69c4f30a0c27cbc23b33eb7261fc6006c5934afca42bde89b37e1f1110b
  - name: cat8_classifier.npz
    sha256: 688842bdd27205f72d4e415cf57305c607cebd570851e52f476db82f57555fd1
  - name: cat8_regressor.npz
    sha256: 1f59d27ac5fee9853d822352de063c6cd0fe74d9f8a6f15ea3b2fc4052a9a038
  - name: cat9_classifier.npz
    sha256: 745e89960b192394635a26054bb656467e4a861258f309d425424698638a6582
  - name: cat9_regressor.npz
    sha256: 769b20e70e7f920bf40d3146537598111628f4f7ba297aab8da698b6daf75be2
- name: cdyn-v4-mlp4x512
  version: 3
  description: 4 x 512 ReLU MLP per network (wider and deeper) trained on dataset v4 (n = 6,000) with
    the same recipe
  dataset_version: v4
  metrics:
    mean_test_accuracy: 0.97482
    min_test_accuracy: 0.94638
    mean_test_balanced_accuracy: 0.77055
    min_test_balanced_accuracy: 0.49233
    mean_test_roc_auc: 0.8002
    min_test_roc_auc: 0.01695
    mean_test_mae_objective: 1139.36759
    max_test_mae_objective: 3218.27549
    mean_test_mae_com_mm: 14.5463
    max_test_mae_com_mm: 22.64503
    mean_test_mae_com_vel_mm_s: 24.06387
    max_test_mae_com_vel_mm_s: 49.87829
  held_out:
    split: test
    data: datasets/v4-heldout
    categories:
      0:
        n: 3556
        base_rate: 0.552587
        accuracy: 0.949663
        balanced_accuracy: 0.944583
        roc_auc: 0.997438
        mae_com_mm: 9.452165
        mae_com_vel_mm_s: 22.636257
      1:
        n: 1175
        base_rate: 0.706383
        accuracy: 0.941277
        balanced_accuracy: 0.906775
        roc_auc: 0.991008
        mae_com_mm: 8.028648
        mae_com_vel_mm_s: 14.907184
      2:
        n: 1571
        base_rate: 0.897518
        accuracy: 0.960535
        balanced_accuracy: 0.9395
        roc_auc: 0.990899
        mae_com_mm: 17.622754
        mae_com_vel_mm_s: 45.126221
      3:
        n: 1574
        base_rate: 0.884371
        accuracy: 0.97014
        balanced_accuracy: 0.937745
        roc_auc: 0.992252
        mae_com_mm: 14.015181
        mae_com_vel_mm_s: 28.120979
      4:
        n: 671
        base_rate: 0.925484
        accuracy: 0.874814
        balanced_accuracy: 0.895588
        roc_auc: 0.972625
        mae_com_mm: 16.364824
        mae_com_vel_mm_s: 19.834397
      5:
        n: 396
        base_rate: 0.987374
        accuracy: 0.972222
        balanced_accuracy: 0.492327
        roc_auc: 0.493095
        mae_com_mm: 22.645034
        mae_com_vel_mm_s: 28.291075
      6:
        n: 426
        base_rate: 0.880282
        accuracy: 0.960094
        balanced_accuracy: 0.901098
        roc_auc: 0.953516
        mae_com_mm: 9.975191
        mae_com_vel_mm_s: 9.484288
      7:
        n: 927
        base_rate: 0.996764
        accuracy: 0.996764
        balanced_accuracy: 0.5
        roc_auc: 0.794012
        mae_com_mm: 11.251137
        mae_com_vel_mm_s: 9.46192
      8:
        n: 476
        base_rate: 0.991597
        accuracy: 0.991597
        balanced_accuracy: 0.5
        roc_auc: 0.016949
        mae_com_mm: 14.343474
        mae_com_vel_mm_s: 12.898118
      9:
        n: 476
        base_rate: 1.0
        accuracy: 1.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 21.764541
        mae_com_vel_mm_s: 49.878294
  validation:
    split: val
    data: datasets/v4-heldout
    categories:
      0:
        n: 3991
        base_rate: 0.56452
        accuracy: 0.972438
        balanced_accuracy: 0.969933
        roc_auc: 0.997651
        mae_com_mm: 9.478822
        mae_com_vel_mm_s: 27.352785
      1:
        n: 1245
        base_rate: 0.783133
        accuracy: 0.971888
        balanced_accuracy: 0.964644
        roc_auc: 0.996137
        mae_com_mm: 7.987646
        mae_com_vel_mm_s: 8.297566
      2:
        n: 1963
        base_rate: 0.900662
        accuracy: 0.977585
        balanced_accuracy: 0.967025
        roc_auc: 0.989514
        mae_com_mm: 14.842314
        mae_com_vel_mm_s: 22.585094
      3:
        n: 1994
        base_rate: 0.888164
        accuracy: 0.980943
        balanced_accuracy: 0.967714
        roc_auc: 0.992741
        mae_com_mm: 13.508573
        mae_com_vel_mm_s: 23.392827
      4:
        n: 721
        base_rate: 0.957004
        accuracy: 0.877947
        balanced_accuracy: 0.920827
        roc_auc: 0.986396
        mae_com_mm: 11.632754
        mae_com_vel_mm_s: 8.005654
      5:
        n: 729
        base_rate: 0.987654
        accuracy: 0.99177
        balanced_accuracy: 0.776389
        roc_auc: 0.998302
        mae_com_mm: 16.859759
        mae_com_vel_mm_s: 12.476057
      6:
        n: 749
        base_rate: 0.946595
        accuracy: 0.978638
        balanced_accuracy: 0.965127
        roc_auc: 0.994076
        mae_com_mm: 10.777646
        mae_com_vel_mm_s: 7.104786
      7:
        n: 1941
        base_rate: 0.996394
        accuracy: 0.996394
        balanced_accuracy: 0.5
        roc_auc: 0.566406
        mae_com_mm: 14.200668
        mae_com_vel_mm_s: 18.917783
      8:
        n: 859
        base_rate: 0.996508
        accuracy: 0.996508
        balanced_accuracy: 0.5
        roc_auc: 0.676791
        mae_com_mm: 13.480897
        mae_com_vel_mm_s: 11.837384
      9:
        n: 736
        base_rate: 1.0
        accuracy: 1.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 15.942842
        mae_com_vel_mm_s: 12.163569
  inference_us_per_sample:
    batch1: 356.067
    batch64: 50.97
  files:
  - name: bundle.json
    sha256: 8b7763f76c429254e8275672170324e9c6f20e53b9dd71578de7e19166d6d28d
  - name: cat0_classifier.npz
    sha256: 9967a280b4a8e57770d711c5408fb258b0199e2f2f353c2ec8f37b7a0bbb0135
  - name: cat0_regressor.npz
    sha256: d30f432f4e4f05cff33bff3fa516d4101845ef14c268b2fc0922fcafe7629055
  - name: cat1_classifier.npz
    sha256: 610f781ddafdec84a53202ff2214916b11a2ddb2d2f7095c4b45a630d9dd9338
  - name: cat1_regressor.npz
    sha256: 5171d8a8ea47adefc261454923ad8fd4a3736849719ca220179f500fff489ffd
  - name: cat2_classifier.npz
    sha256: 5cda2fd1c6dbf874e4d386a31253042ca46a2a8b4abeed2796a5b9546bb7f57b
  - name: cat2_regressor.npz
    sha256: ab048ceb11eb42936cd348bf9555ce672b17d4b77ace7c06bf5f6810e9fa4c35
  - name: cat3_classifier.npz
    sha256: 3de16af4cc22a0c7194471063c00d9a7d417b57a624df5e66eff852a197ad12f
  - name: cat3_regressor.npz
    sha256: a70e2e086194371109a8e9de529eebbb226fd8bd5b1c30ca73c0b540d92eadf6
  - name: cat4_classifier.npz
    sha256: 231f79a19a1c95e11133d91243437f465e3c0824872f1f1fc1134875e0680a08
  - name: cat4_regressor.npz
    sha256: dcbd3354c0887c864fbc7213076353ca149a64b4ef1ebfd2c5ede90a5c2e734e
  - name: cat5_classifier.npz
    sha256: 83b8eff136b39703435e4600ad64e2af95fd6ac5d3d7c1ff574e9dacfdddb3bb
  - name: cat5_regressor.npz
    sha256: 07b2c9330eb24152ab7f3740af0315eba7c76d72b3254424ba14b021f935c071
  - name: cat6_classifier.npz
    sha256: 12f959caa0df4e26c260cdcf47deb17c704af7491f145b3c923d0c4f90680ca8
  - name: cat6_regressor.npz
    sha256: 921b55e3727dfd79649dad771d475bbbe5cbc81056f88bd347a77f674b4c6a7e
  - name: cat7_classifier.npz
    sha256: d3b0f08a7442b9424a665f85572961a3c20b97fa369123706be478a5f32029f7
  - name: cat7_regressor.npz
    sha256: 763784795ed8836da429ac7a81535f848a950679356f83104df0df16427726a4
  - name: cat8_classifier.npz
    sha256: 2d521ea73a4dbfa5ba24086f68c3f3ffa15aca6fd4a686af5b4e29f9cee8264e
  - name: cat8_regressor.npz
    sha256: 39366da4c3569795cbc2d086f5aca8fb12ec7ad6b7350ddee06309034c6d2459
  - name: cat9_classifier.npz
    sha256: b5c09bbffa5d2dc2df52b5956367db49e793943327a09652bf11ae73b1ee85fb
  - name: cat9_regressor.npz
    sha256: 8f245c378ecd4fb3b91dd985b2ae3c4c04483ad70a6aa47b920df53819b44954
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
