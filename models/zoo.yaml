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
  version: 2
  description: 'Residual MLP (256-wide stem, 4 pre-LayerNorm residual blocks) per network, trained on
    dataset v4 (n = 6,000, at least 6,000 rows per category; the recipe of conf/train/default.yaml); the
    default model: the best on v4 validation scenes (models/leaderboard.py)'
  dataset_version: v4
  bundled: models/zoo/cdyn-v4-resmlp
  metrics:
    mean_test_accuracy: 0.97608
    min_test_accuracy: 0.95353
    mean_test_balanced_accuracy: 0.77264
    min_test_balanced_accuracy: 0.5
    mean_test_roc_auc: 0.94718
    min_test_roc_auc: 0.73862
    mean_test_mae_objective: 965.6536
    max_test_mae_objective: 2691.40939
    mean_test_mae_com_mm: 15.88809
    max_test_mae_com_mm: 26.22788
    mean_test_mae_com_vel_mm_s: 27.04398
    max_test_mae_com_vel_mm_s: 55.48683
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
        mae_com_mm: 8.383046
        mae_com_vel_mm_s: 21.289606
      1:
        n: 1175
        base_rate: 0.706383
        accuracy: 0.961702
        balanced_accuracy: 0.93817
        roc_auc: 0.985364
        mae_com_mm: 10.270494
        mae_com_vel_mm_s: 18.024618
      2:
        n: 1571
        base_rate: 0.897518
        accuracy: 0.947167
        balanced_accuracy: 0.934805
        roc_auc: 0.984503
        mae_com_mm: 17.323987
        mae_com_vel_mm_s: 46.937223
      3:
        n: 1574
        base_rate: 0.884371
        accuracy: 0.959975
        balanced_accuracy: 0.936774
        roc_auc: 0.981302
        mae_com_mm: 14.06605
        mae_com_vel_mm_s: 30.191991
      4:
        n: 671
        base_rate: 0.925484
        accuracy: 0.928465
        balanced_accuracy: 0.924573
        roc_auc: 0.984219
        mae_com_mm: 17.296475
        mae_com_vel_mm_s: 21.45858
      5:
        n: 396
        base_rate: 0.987374
        accuracy: 0.987374
        balanced_accuracy: 0.5
        roc_auc: 0.738619
        mae_com_mm: 23.320811
        mae_com_vel_mm_s: 30.412189
      6:
        n: 426
        base_rate: 0.880282
        accuracy: 0.960094
        balanced_accuracy: 0.909569
        roc_auc: 0.984157
        mae_com_mm: 11.911526
        mae_com_vel_mm_s: 12.415473
      7:
        n: 927
        base_rate: 0.996764
        accuracy: 0.996764
        balanced_accuracy: 0.5
        roc_auc: 0.99062
        mae_com_mm: 13.107698
        mae_com_vel_mm_s: 13.239847
      8:
        n: 476
        base_rate: 0.991597
        accuracy: 0.991597
        balanced_accuracy: 0.5
        roc_auc: 0.877648
        mae_com_mm: 16.972935
        mae_com_vel_mm_s: 20.98348
      9:
        n: 476
        base_rate: 1.0
        accuracy: 1.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 26.227884
        mae_com_vel_mm_s: 55.486832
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
        mae_com_mm: 9.046204
        mae_com_vel_mm_s: 25.824871
      1:
        n: 1245
        base_rate: 0.783133
        accuracy: 0.981526
        balanced_accuracy: 0.970798
        roc_auc: 0.997504
        mae_com_mm: 10.037059
        mae_com_vel_mm_s: 10.597982
      2:
        n: 1963
        base_rate: 0.900662
        accuracy: 0.952114
        balanced_accuracy: 0.952885
        roc_auc: 0.992221
        mae_com_mm: 15.449712
        mae_com_vel_mm_s: 26.134961
      3:
        n: 1994
        base_rate: 0.888164
        accuracy: 0.961384
        balanced_accuracy: 0.956703
        roc_auc: 0.99169
        mae_com_mm: 14.936606
        mae_com_vel_mm_s: 26.94912
      4:
        n: 721
        base_rate: 0.957004
        accuracy: 0.958391
        balanced_accuracy: 0.962856
        roc_auc: 0.990884
        mae_com_mm: 12.694383
        mae_com_vel_mm_s: 10.438319
      5:
        n: 729
        base_rate: 0.987654
        accuracy: 0.987654
        balanced_accuracy: 0.5
        roc_auc: 0.998611
        mae_com_mm: 16.242995
        mae_com_vel_mm_s: 16.944352
      6:
        n: 749
        base_rate: 0.946595
        accuracy: 0.982644
        balanced_accuracy: 0.967243
        roc_auc: 0.993054
        mae_com_mm: 12.540259
        mae_com_vel_mm_s: 11.148108
      7:
        n: 1941
        base_rate: 0.996394
        accuracy: 0.996394
        balanced_accuracy: 0.5
        roc_auc: 0.975329
        mae_com_mm: 16.027963
        mae_com_vel_mm_s: 22.296219
      8:
        n: 859
        base_rate: 0.996508
        accuracy: 0.996508
        balanced_accuracy: 0.5
        roc_auc: 0.884346
        mae_com_mm: 16.028894
        mae_com_vel_mm_s: 18.83418
      9:
        n: 736
        base_rate: 1.0
        accuracy: 1.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 19.315417
        mae_com_vel_mm_s: 18.246567
  inference_us_per_sample:
    batch1: 751.304
    batch64: 42.817
  files:
  - name: bundle.json
    sha256: 03d6c49943d3ebb75c31ec11b3c36be02ac3eca40d33abaf09e9253627edafbc
  - name: cat0_classifier.npz
    sha256: e2b350543fbc99a9e1738f54772f438f53ee2154c1cc6a419e95962a10640ce6
  - name: cat0_regressor.npz
    sha256: c20bbc8c54eddf81a064bc0aefe5367075a255148110e3bb1d08cbe6edf87679
  - name: cat1_classifier.npz
    sha256: f2cbeaac9159f6bd077f8590f492daac78d484896d2376d521bc80909c6a6a38
  - name: cat1_regressor.npz
    sha256: 15efce45c31521f1806107305411f85509e109a46a48ab91bca3f30c82afa9fe
  - name: cat2_classifier.npz
    sha256: 89320fed1b3746efd0a5722d5bc99949ecb11eacec8480200bd314007eb5a0a1
  - name: cat2_regressor.npz
    sha256: 02d14e811f95f3c90d68e355aa6ced674b51ad8c6ae267431ce48cec35a451eb
  - name: cat3_classifier.npz
    sha256: 29a8d882e6e2df818f343410ff75fd9a014da9bafba26975c8c7adf585f16657
  - name: cat3_regressor.npz
    sha256: 315efa86b78bdeed704dafbd395e40d05e9799f2e1c6d8a20a858f21c5d50ad5
  - name: cat4_classifier.npz
    sha256: aa556c2c64a65ecd19e5e3abc94345fbf6fa3014d91e34260e7af94cca2ffa44
  - name: cat4_regressor.npz
    sha256: 4fba76cd454c42ac5df577359c999a1b2a64cf4037f0f6053585b53ac8f94ea5
  - name: cat5_classifier.npz
    sha256: 6fa10b7216b01d3a27a627c225e890c25719cbea969fbeca7b2106a581e9ec51
  - name: cat5_regressor.npz
    sha256: 6541d6a66f6f8ec6dfba690cb765c39852de1316e94d2407b6726238642ccd6e
  - name: cat6_classifier.npz
    sha256: b67f7e064bcb71b0afcfca4a358f2f6219113b0b9519c14787cf010834060f95
  - name: cat6_regressor.npz
    sha256: e4e55fc4948006107fda7869a97c8a908e03b7f63af1f2e5c372d8f379763081
  - name: cat7_classifier.npz
    sha256: 97cc22475cc17c300dd8536afdf9335f8be9303b8c352c441a2b3fa43d55fc70
  - name: cat7_regressor.npz
    sha256: 01f572af974ced32bf95ba021625ef1e2247f983139fefb5aacb750740506f35
  - name: cat8_classifier.npz
    sha256: 446b0c85e5b88a82751371c98bbc8f6e723347e777f60f5e8cbee941e088d8c1
  - name: cat8_regressor.npz
    sha256: 3d53148738bed501ef6eeee084d27f8b3f2fb4296276f704b186cd4a1ac03a71
  - name: cat9_classifier.npz
    sha256: 744dade3cc101cdaef40b5673f8c6083e01dd892a9ae36ed3bf5ab101c49e282
  - name: cat9_regressor.npz
    sha256: c10aafa0f0128c3548b0386a8be78b5cd41cb950090c2cc2e9b72f6d4f7c54e0
- name: cdyn-v4-mlp3x256
  version: 2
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
    mean_test_mae_objective: 1107.67344
    max_test_mae_objective: 2725.86738
    mean_test_mae_com_mm: 16.88182
    max_test_mae_com_mm: 25.45901
    mean_test_mae_com_vel_mm_s: 26.6214
    max_test_mae_com_vel_mm_s: 53.99604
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
        mae_com_mm: 11.695284
        mae_com_vel_mm_s: 26.134471
      1:
        n: 1175
        base_rate: 0.706383
        accuracy: 0.954894
        balanced_accuracy: 0.929116
        roc_auc: 0.991273
        mae_com_mm: 10.379629
        mae_com_vel_mm_s: 16.142214
      2:
        n: 1571
        base_rate: 0.897518
        accuracy: 0.958625
        balanced_accuracy: 0.91918
        roc_auc: 0.991185
        mae_com_mm: 20.297576
        mae_com_vel_mm_s: 47.176809
      3:
        n: 1574
        base_rate: 0.884371
        accuracy: 0.968869
        balanced_accuracy: 0.946579
        roc_auc: 0.991131
        mae_com_mm: 16.175275
        mae_com_vel_mm_s: 31.499387
      4:
        n: 671
        base_rate: 0.925484
        accuracy: 0.90611
        balanced_accuracy: 0.903301
        roc_auc: 0.970177
        mae_com_mm: 18.455613
        mae_com_vel_mm_s: 21.692411
      5:
        n: 396
        base_rate: 0.987374
        accuracy: 0.944444
        balanced_accuracy: 0.478261
        roc_auc: 0.500767
        mae_com_mm: 23.980231
        mae_com_vel_mm_s: 30.830855
      6:
        n: 426
        base_rate: 0.880282
        accuracy: 0.957746
        balanced_accuracy: 0.908235
        roc_auc: 0.967791
        mae_com_mm: 12.385221
        mae_com_vel_mm_s: 11.608582
      7:
        n: 927
        base_rate: 0.996764
        accuracy: 0.996764
        balanced_accuracy: 0.5
        roc_auc: 0.038961
        mae_com_mm: 14.050546
        mae_com_vel_mm_s: 11.782383
      8:
        n: 476
        base_rate: 0.991597
        accuracy: 0.991597
        balanced_accuracy: 0.5
        roc_auc: 0.009004
        mae_com_mm: 15.939855
        mae_com_vel_mm_s: 15.35084
      9:
        n: 476
        base_rate: 1.0
        accuracy: 1.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 25.45901
        mae_com_vel_mm_s: 53.99604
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
        mae_com_mm: 12.328809
        mae_com_vel_mm_s: 31.498439
      1:
        n: 1245
        base_rate: 0.783133
        accuracy: 0.972691
        balanced_accuracy: 0.965157
        roc_auc: 0.994651
        mae_com_mm: 9.970716
        mae_com_vel_mm_s: 9.038833
      2:
        n: 1963
        base_rate: 0.900662
        accuracy: 0.978604
        balanced_accuracy: 0.96759
        roc_auc: 0.994141
        mae_com_mm: 17.255207
        mae_com_vel_mm_s: 26.358088
      3:
        n: 1994
        base_rate: 0.888164
        accuracy: 0.978435
        balanced_accuracy: 0.966302
        roc_auc: 0.993065
        mae_com_mm: 16.105632
        mae_com_vel_mm_s: 26.729862
      4:
        n: 721
        base_rate: 0.957004
        accuracy: 0.909847
        balanced_accuracy: 0.937494
        roc_auc: 0.98892
        mae_com_mm: 13.849486
        mae_com_vel_mm_s: 9.511458
      5:
        n: 729
        base_rate: 0.987654
        accuracy: 0.990398
        balanced_accuracy: 0.885417
        roc_auc: 0.996914
        mae_com_mm: 19.244318
        mae_com_vel_mm_s: 16.293594
      6:
        n: 749
        base_rate: 0.946595
        accuracy: 0.982644
        balanced_accuracy: 0.967243
        roc_auc: 0.996721
        mae_com_mm: 13.037151
        mae_com_vel_mm_s: 9.279877
      7:
        n: 1941
        base_rate: 0.996394
        accuracy: 0.996394
        balanced_accuracy: 0.5
        roc_auc: 0.56057
        mae_com_mm: 17.117958
        mae_com_vel_mm_s: 20.533052
      8:
        n: 859
        base_rate: 0.996508
        accuracy: 0.996508
        balanced_accuracy: 0.5
        roc_auc: 0.669003
        mae_com_mm: 16.063038
        mae_com_vel_mm_s: 15.72096
      9:
        n: 736
        base_rate: 1.0
        accuracy: 1.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 18.759955
        mae_com_vel_mm_s: 15.108839
  inference_us_per_sample:
    batch1: 73.723
    batch64: 8.828
  files:
  - name: bundle.json
    sha256: 0f089aba673b10ea90b57d1748c7cd913b14201bba5e49f1c80fdb3c0b674768
  - name: cat0_classifier.npz
    sha256: 9598f5adaa8b7611e7052e586cc15116ac45d19d72a677f8d5346f3e721c99f8
  - name: cat0_regressor.npz
    sha256: aeb2483b53f4ca2416dfd58d1624c32a9cae019b5a5c6cf425e504b8cabc097f
  - name: cat1_classifier.npz
    sha256: 7f99b23dd01adb0896d7ae0637660992fe9bac58c042fc80f97f039c060a5912
  - name: cat1_regressor.npz
    sha256: c64a37e554e9e80fa7a2a4fe2fb4ae212eb9c89d23a31980304de8096e721275
  - name: cat2_classifier.npz
    sha256: 057bd8f2f3597fc9c885f279bfa3963d564b69cdb7359c97be67e24970c51f8a
  - name: cat2_regressor.npz
    sha256: 96f742aa8f63a820abedff55da4547eb9574892a320600d415c02a9ac792b920
  - name: cat3_classifier.npz
    sha256: e96c146baaa1de78a0c87b5867897f2c9e0d862afbc428aab336e3c5aef4ef5b
  - name: cat3_regressor.npz
    sha256: 3dbfca205a4c81f0d814f32d5677e4b99008c84b48c9f1222f8b89d2b0fa9fdb
  - name: cat4_classifier.npz
    sha256: 68f480e729f70212770ebd88bc12ce41fe345f45c089acafd94c80ed3268b80c
  - name: cat4_regressor.npz
    sha256: 670d5f14b15be8fd1ca810e5753532f12f9c4a141dc4dcbcd7a2603359190181
  - name: cat5_classifier.npz
    sha256: 1d6c6572805c35cf29f28d7a0143af2df3c353025f03d8a0393157bce605e418
  - name: cat5_regressor.npz
    sha256: c16792aba25ad67893cae6c74e1815a05221a2b1a3016af9c03865d63d0451f2
  - name: cat6_classifier.npz
    sha256: d55d8d44baf7779ae32ad936ae83f037cc20949b63716c66ca26f9e062213e60
  - name: cat6_regressor.npz
    sha256: 5828d051f95132fc139e4d822154bd5983a67217deb54e00b6c39d7b61fb4739
  - name: cat7_classifier.npz
    sha256: b6d58d92e0433a001e46a3548b5e092c7bd6d6c2767c387da9d9b3cf239365ac
  - name: cat7_regressor.npz
    sha256: b79b4847280af315671b5d318c203a3f8332c0222132092a4267199e4f9762b4
  - name: cat8_classifier.npz
    sha256: 688842bdd27205f72d4e415cf57305c607cebd570851e52f476db82f57555fd1
  - name: cat8_regressor.npz
    sha256: d8f5932a207a210c9098db6fcaa341a62012027f37710e9a72d97f8c95a23c64
  - name: cat9_classifier.npz
    sha256: 745e89960b192394635a26054bb656467e4a861258f309d425424698638a6582
  - name: cat9_regressor.npz
    sha256: 0199484cdf52a79b0465cdef50627b1e2b2cd0198cf178e40d37ad7bcfca1941
- name: cdyn-v4-mlp4x512
  version: 2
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
    mean_test_mae_objective: 1157.66648
    max_test_mae_objective: 3084.16918
    mean_test_mae_com_mm: 16.90522
    max_test_mae_com_mm: 27.77722
    mean_test_mae_com_vel_mm_s: 25.49483
    max_test_mae_com_vel_mm_s: 51.35176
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
        mae_com_mm: 10.462767
        mae_com_vel_mm_s: 24.142664
      1:
        n: 1175
        base_rate: 0.706383
        accuracy: 0.941277
        balanced_accuracy: 0.906775
        roc_auc: 0.991008
        mae_com_mm: 10.991374
        mae_com_vel_mm_s: 16.272077
      2:
        n: 1571
        base_rate: 0.897518
        accuracy: 0.960535
        balanced_accuracy: 0.9395
        roc_auc: 0.990899
        mae_com_mm: 19.473818
        mae_com_vel_mm_s: 45.564936
      3:
        n: 1574
        base_rate: 0.884371
        accuracy: 0.97014
        balanced_accuracy: 0.937745
        roc_auc: 0.992252
        mae_com_mm: 16.110843
        mae_com_vel_mm_s: 30.419456
      4:
        n: 671
        base_rate: 0.925484
        accuracy: 0.874814
        balanced_accuracy: 0.895588
        roc_auc: 0.972625
        mae_com_mm: 18.990099
        mae_com_vel_mm_s: 21.066142
      5:
        n: 396
        base_rate: 0.987374
        accuracy: 0.972222
        balanced_accuracy: 0.492327
        roc_auc: 0.493095
        mae_com_mm: 24.92227
        mae_com_vel_mm_s: 29.966771
      6:
        n: 426
        base_rate: 0.880282
        accuracy: 0.960094
        balanced_accuracy: 0.901098
        roc_auc: 0.953516
        mae_com_mm: 11.000796
        mae_com_vel_mm_s: 10.297811
      7:
        n: 927
        base_rate: 0.996764
        accuracy: 0.996764
        balanced_accuracy: 0.5
        roc_auc: 0.794012
        mae_com_mm: 13.751832
        mae_com_vel_mm_s: 11.427441
      8:
        n: 476
        base_rate: 0.991597
        accuracy: 0.991597
        balanced_accuracy: 0.5
        roc_auc: 0.016949
        mae_com_mm: 15.571208
        mae_com_vel_mm_s: 14.439221
      9:
        n: 476
        base_rate: 1.0
        accuracy: 1.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 27.777222
        mae_com_vel_mm_s: 51.351755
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
        mae_com_mm: 10.795675
        mae_com_vel_mm_s: 29.129463
      1:
        n: 1245
        base_rate: 0.783133
        accuracy: 0.971888
        balanced_accuracy: 0.964644
        roc_auc: 0.996137
        mae_com_mm: 10.670396
        mae_com_vel_mm_s: 9.049592
      2:
        n: 1963
        base_rate: 0.900662
        accuracy: 0.977585
        balanced_accuracy: 0.967025
        roc_auc: 0.989514
        mae_com_mm: 17.125868
        mae_com_vel_mm_s: 25.465397
      3:
        n: 1994
        base_rate: 0.888164
        accuracy: 0.980943
        balanced_accuracy: 0.967714
        roc_auc: 0.992741
        mae_com_mm: 16.23458
        mae_com_vel_mm_s: 26.167604
      4:
        n: 721
        base_rate: 0.957004
        accuracy: 0.877947
        balanced_accuracy: 0.920827
        roc_auc: 0.986396
        mae_com_mm: 14.448381
        mae_com_vel_mm_s: 9.484278
      5:
        n: 729
        base_rate: 0.987654
        accuracy: 0.99177
        balanced_accuracy: 0.776389
        roc_auc: 0.998302
        mae_com_mm: 21.21504
        mae_com_vel_mm_s: 14.20031
      6:
        n: 749
        base_rate: 0.946595
        accuracy: 0.978638
        balanced_accuracy: 0.965127
        roc_auc: 0.994076
        mae_com_mm: 12.573104
        mae_com_vel_mm_s: 8.966153
      7:
        n: 1941
        base_rate: 0.996394
        accuracy: 0.996394
        balanced_accuracy: 0.5
        roc_auc: 0.566406
        mae_com_mm: 16.661839
        mae_com_vel_mm_s: 20.868159
      8:
        n: 859
        base_rate: 0.996508
        accuracy: 0.996508
        balanced_accuracy: 0.5
        roc_auc: 0.676791
        mae_com_mm: 15.804822
        mae_com_vel_mm_s: 15.87819
      9:
        n: 736
        base_rate: 1.0
        accuracy: 1.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 18.709824
        mae_com_vel_mm_s: 16.076026
  inference_us_per_sample:
    batch1: 786.736
    batch64: 50.912
  files:
  - name: bundle.json
    sha256: c642670eb9801111070118c31c46d867d76d576d1c0f0c5924882beb5f61ca7d
  - name: cat0_classifier.npz
    sha256: 9967a280b4a8e57770d711c5408fb258b0199e2f2f353c2ec8f37b7a0bbb0135
  - name: cat0_regressor.npz
    sha256: a32829b4d363de4eaf92310ef066009e2e1d3b7b11d5ea1c02838d1614d4004d
  - name: cat1_classifier.npz
    sha256: 610f781ddafdec84a53202ff2214916b11a2ddb2d2f7095c4b45a630d9dd9338
  - name: cat1_regressor.npz
    sha256: bc15c1613b9b988a613d0b0c2f2e7ebac0690e25fbcaa4edbc77affaa674693c
  - name: cat2_classifier.npz
    sha256: 5cda2fd1c6dbf874e4d386a31253042ca46a2a8b4abeed2796a5b9546bb7f57b
  - name: cat2_regressor.npz
    sha256: 4988ab9680cccad28ca48ba6ebedd1f5465661e37c7f2b3d9d175265c2e2dcc2
  - name: cat3_classifier.npz
    sha256: 3de16af4cc22a0c7194471063c00d9a7d417b57a624df5e66eff852a197ad12f
  - name: cat3_regressor.npz
    sha256: 8bffca560850851977256dbb7938ba52e2f512dbe1b9920a5f5e410263f33797
  - name: cat4_classifier.npz
    sha256: 231f79a19a1c95e11133d91243437f465e3c0824872f1f1fc1134875e0680a08
  - name: cat4_regressor.npz
    sha256: a747f2e44f787535f873855b9f971bf7d442b9b9c74cedca4719002f4c216984
  - name: cat5_classifier.npz
    sha256: 83b8eff136b39703435e4600ad64e2af95fd6ac5d3d7c1ff574e9dacfdddb3bb
  - name: cat5_regressor.npz
    sha256: 18cdddac8dc7a90ca9d522f2812cdf787e9df5e333931b113343b21d3b5bc178
  - name: cat6_classifier.npz
    sha256: 12f959caa0df4e26c260cdcf47deb17c704af7491f145b3c923d0c4f90680ca8
  - name: cat6_regressor.npz
    sha256: a9a5332fe2fbeb43e62b960e23c1d540d52c44e58cc8381d1ee5eb140b4d79c2
  - name: cat7_classifier.npz
    sha256: d3b0f08a7442b9424a665f85572961a3c20b97fa369123706be478a5f32029f7
  - name: cat7_regressor.npz
    sha256: afbde780096ad1e7f663eadd32d9d53955e481f59e6a2275dd5f1121b81ee5cd
  - name: cat8_classifier.npz
    sha256: 2d521ea73a4dbfa5ba24086f68c3f3ffa15aca6fd4a686af5b4e29f9cee8264e
  - name: cat8_regressor.npz
    sha256: 1d2d0058629ab010597653bae83288c8e071cc0cae8b2630f7d801f078711a12
  - name: cat9_classifier.npz
    sha256: b5c09bbffa5d2dc2df52b5956367db49e793943327a09652bf11ae73b1ee85fb
  - name: cat9_regressor.npz
    sha256: 8e88aba345a07eac0b21289783c39855702336dc8b03b6ccef354470026f22c9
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
