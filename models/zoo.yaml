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
  version: 1
  description: 'Residual MLP (256-wide stem, 4 pre-LayerNorm residual blocks) per network, trained on
    dataset v4 (n = 2,000, at least 2,000 rows per category; the recipe of conf/train/default.yaml); the default model:
    the best on v4 validation scenes (models/leaderboard.py)'
  dataset_version: v4
  metrics:
    mean_test_accuracy: 0.9736
    min_test_accuracy: 0.91534
    mean_test_balanced_accuracy: 0.89039
    min_test_balanced_accuracy: 0.75
    mean_test_roc_auc: 0.98528
    min_test_roc_auc: 0.96473
    mean_test_mae_objective: 1458.77507
    max_test_mae_objective: 9035.80351
    mean_test_mae_com_mm: 21.46023
    max_test_mae_com_mm: 35.2575
    mean_test_mae_com_vel_mm_s: 32.03793
    max_test_mae_com_vel_mm_s: 44.77394
  held_out:
    split: test
    data: datasets/v4-heldout
    categories:
      0:
        n: 1066
        base_rate: 0.576923
        accuracy: 0.964353
        balanced_accuracy: 0.960532
        roc_auc: 0.997433
        mae_com_mm: 13.331204
        mae_com_vel_mm_s: 36.659802
      1:
        n: 378
        base_rate: 0.600529
        accuracy: 0.915344
        balanced_accuracy: 0.900691
        roc_auc: 0.967733
        mae_com_mm: 16.020034
        mae_com_vel_mm_s: 40.193164
      2:
        n: 548
        base_rate: 0.866788
        accuracy: 0.958029
        balanced_accuracy: 0.917823
        roc_auc: 0.96473
        mae_com_mm: 20.847648
        mae_com_vel_mm_s: 38.317634
      3:
        n: 548
        base_rate: 0.881387
        accuracy: 0.934307
        balanced_accuracy: 0.956076
        roc_auc: 0.99003
        mae_com_mm: 21.076744
        mae_com_vel_mm_s: 44.773939
      4:
        n: 178
        base_rate: 0.977528
        accuracy: 0.988764
        balanced_accuracy: 0.75
        roc_auc: 1.0
        mae_com_mm: 31.084705
        mae_com_vel_mm_s: 44.22975
      5:
        n: 107
        base_rate: 1.0
        accuracy: 1.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 21.027262
        mae_com_vel_mm_s: 28.276674
      6:
        n: 102
        base_rate: 0.77451
        accuracy: 0.960784
        balanced_accuracy: 0.959274
        roc_auc: 0.991745
        mae_com_mm: 14.600857
        mae_com_vel_mm_s: 15.744768
      7:
        n: 350
        base_rate: 1.0
        accuracy: 1.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 18.728189
        mae_com_vel_mm_s: 14.581849
      8:
        n: 92
        base_rate: 1.0
        accuracy: 1.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 22.628177
        mae_com_vel_mm_s: 36.717333
      9:
        n: 144
        base_rate: 1.0
        accuracy: 1.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 35.257503
        mae_com_vel_mm_s: 20.884413
  validation:
    split: val
    data: datasets/v4-heldout
    categories:
      0:
        n: 1176
        base_rate: 0.630102
        accuracy: 0.972789
        balanced_accuracy: 0.96844
        roc_auc: 0.997729
        mae_com_mm: 13.829766
        mae_com_vel_mm_s: 33.487831
      1:
        n: 410
        base_rate: 0.807317
        accuracy: 0.982927
        balanced_accuracy: 0.97497
        roc_auc: 0.99782
        mae_com_mm: 11.017382
        mae_com_vel_mm_s: 7.851462
      2:
        n: 615
        base_rate: 0.920325
        accuracy: 0.98374
        balanced_accuracy: 0.972525
        roc_auc: 0.996971
        mae_com_mm: 16.270798
        mae_com_vel_mm_s: 27.456531
      3:
        n: 715
        base_rate: 0.923077
        accuracy: 0.959441
        balanced_accuracy: 0.961364
        roc_auc: 0.990496
        mae_com_mm: 19.31539
        mae_com_vel_mm_s: 42.904763
      4:
        n: 246
        base_rate: 0.96748
        accuracy: 0.99187
        balanced_accuracy: 0.935399
        roc_auc: 0.990546
        mae_com_mm: 15.941178
        mae_com_vel_mm_s: 17.332548
      5:
        n: 249
        base_rate: 0.963855
        accuracy: 0.963855
        balanced_accuracy: 0.5
        roc_auc: 0.994444
        mae_com_mm: 28.806962
        mae_com_vel_mm_s: 38.198934
      6:
        n: 295
        base_rate: 0.891525
        accuracy: 0.938983
        balanced_accuracy: 0.952056
        roc_auc: 0.987167
        mae_com_mm: 19.748181
        mae_com_vel_mm_s: 15.125485
      7:
        n: 661
        base_rate: 0.98941
        accuracy: 0.98941
        balanced_accuracy: 0.5
        roc_auc: 0.936654
        mae_com_mm: 25.418515
        mae_com_vel_mm_s: 43.571845
      8:
        n: 279
        base_rate: 0.992832
        accuracy: 0.992832
        balanced_accuracy: 0.5
        roc_auc: 0.98556
        mae_com_mm: 22.561737
        mae_com_vel_mm_s: 42.748923
      9:
        n: 320
        base_rate: 1.0
        accuracy: 1.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 20.819922
        mae_com_vel_mm_s: 29.991951
  inference_us_per_sample:
    batch1: 454.377
    batch64: 47.107
  bundled: models/zoo/cdyn-v4-resmlp
  files:
  - name: bundle.json
    sha256: be409867abd18f1a3b16a4494837f2586d5d1f613533131703b567d5f65507aa
  - name: cat0_classifier.npz
    sha256: f451eef3604f5d826784a306e4c45cd9e8a9b3d79d35ac4f8b02de6b1029803f
  - name: cat0_regressor.npz
    sha256: 584a2734024ce0b0be26241dca2bb2aec2a3db00cd0b9da2fe6baf83ce38b434
  - name: cat1_classifier.npz
    sha256: 483af84e12f80ea41297796ce1797ee36d38f8f704abe9f454906a0504a07d36
  - name: cat1_regressor.npz
    sha256: 79a0830dc8522fee94b976b3df66e17450f627d42dde14aea72baec810a5b67c
  - name: cat2_classifier.npz
    sha256: 5ea7b8c3c30fbf93c96ec804359c7e2246e2795d505caf485c430fbf195f6b5a
  - name: cat2_regressor.npz
    sha256: 24c782b27c2392b61e42889560512122bf0a25e47aa635642984d1c7e5f364ac
  - name: cat3_classifier.npz
    sha256: 065514567343eef072b493438c037b3cdcdc978c04c41ca11f7eb6166785304d
  - name: cat3_regressor.npz
    sha256: dbc003401542407b5d419c58d4a54d77d5cc6df1c6071a216c0321d2f13c2d9f
  - name: cat4_classifier.npz
    sha256: ae405e6072153d6e032d6723ea190c433ff242851c0c444a990fa2c2451c108a
  - name: cat4_regressor.npz
    sha256: bf5e9dbb086d7de98188bec5999f2dd7e62e5c6928114f663072b849f27cec3a
  - name: cat5_classifier.npz
    sha256: e4e6f1f02b8b16a9dde42761fa104a6973568c735722daa7a86ee8c03ee5e455
  - name: cat5_regressor.npz
    sha256: 34d4c7686f737f57b05408de829cda472d4af3dca1412d39f288522590a20488
  - name: cat6_classifier.npz
    sha256: 31b518d77c68163b49556cad3bcc1d34319b232096748dc81fedb291e5df83e3
  - name: cat6_regressor.npz
    sha256: 72c393519053cd87528a3c3732988e95cca6255958bab9f91e2e50345144209a
  - name: cat7_classifier.npz
    sha256: 93550d45b576a7a283889df538eaaa674fede1ffce872860f75922fed346f2be
  - name: cat7_regressor.npz
    sha256: ff03f2e83fafddde1b26c74a857c3c69827699ea9c5b871299cbf882b4bcb93b
  - name: cat8_classifier.npz
    sha256: b2aaac6016059c5d403396e897f8605238494be0968200b1cc34e571b92973f9
  - name: cat8_regressor.npz
    sha256: c3fa10a77bd448acb1a5acca14294d3773f121ef970a3f9a625cc2119f666006
  - name: cat9_classifier.npz
    sha256: 7eaae8c06c291e73ffbbd8e77f0438fbdd9fe57b0b3b6cf9a4778d63e33d17c6
  - name: cat9_regressor.npz
    sha256: 449a6df3d7c1c1fe851809a5b78a5a79da403aeca8098d39d23d823c995eca8c
- name: cdyn-v4-mlp3x256
  version: 1
  description: The paper's architecture (3 x 256 ReLU MLP per network) trained on dataset v4 with the
    same recipe
  dataset_version: v4
  metrics:
    mean_test_accuracy: 0.96984
    min_test_accuracy: 0.90476
    mean_test_balanced_accuracy: 0.8492
    min_test_balanced_accuracy: 0.5
    mean_test_roc_auc: 0.96735
    min_test_roc_auc: 0.93103
    mean_test_mae_objective: 1886.60303
    max_test_mae_objective: 9804.45221
    mean_test_mae_com_mm: 22.77799
    max_test_mae_com_mm: 35.6933
    mean_test_mae_com_vel_mm_s: 31.93023
    max_test_mae_com_vel_mm_s: 47.2335
  held_out:
    split: test
    data: datasets/v4-heldout
    categories:
      0:
        n: 1066
        base_rate: 0.576923
        accuracy: 0.95591
        balanced_accuracy: 0.952919
        roc_auc: 0.995158
        mae_com_mm: 16.811561
        mae_com_vel_mm_s: 40.556803
      1:
        n: 378
        base_rate: 0.600529
        accuracy: 0.904762
        balanced_accuracy: 0.886338
        roc_auc: 0.962774
        mae_com_mm: 17.543734
        mae_com_vel_mm_s: 40.085077
      2:
        n: 548
        base_rate: 0.866788
        accuracy: 0.95438
        balanced_accuracy: 0.904124
        roc_auc: 0.956482
        mae_com_mm: 22.232222
        mae_com_vel_mm_s: 33.912489
      3:
        n: 548
        base_rate: 0.881387
        accuracy: 0.804745
        balanced_accuracy: 0.889234
        roc_auc: 0.986144
        mae_com_mm: 22.434317
        mae_com_vel_mm_s: 41.611532
      4:
        n: 178
        base_rate: 0.977528
        accuracy: 0.977528
        balanced_accuracy: 0.5
        roc_auc: 0.931034
        mae_com_mm: 32.495888
        mae_com_vel_mm_s: 47.233497
      5:
        n: 107
        base_rate: 1.0
        accuracy: 1.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 20.459757
        mae_com_vel_mm_s: 21.172781
      6:
        n: 102
        base_rate: 0.77451
        accuracy: 0.862745
        balanced_accuracy: 0.911392
        roc_auc: 0.972482
        mae_com_mm: 15.196922
        mae_com_vel_mm_s: 14.79935
      7:
        n: 350
        base_rate: 1.0
        accuracy: 1.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 19.392985
        mae_com_vel_mm_s: 11.91905
      8:
        n: 92
        base_rate: 1.0
        accuracy: 1.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 25.519234
        mae_com_vel_mm_s: 38.753321
      9:
        n: 144
        base_rate: 1.0
        accuracy: 1.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 35.693299
        mae_com_vel_mm_s: 29.258447
  validation:
    split: val
    data: datasets/v4-heldout
    categories:
      0:
        n: 1176
        base_rate: 0.630102
        accuracy: 0.962585
        balanced_accuracy: 0.960343
        roc_auc: 0.994242
        mae_com_mm: 18.281842
        mae_com_vel_mm_s: 41.076838
      1:
        n: 410
        base_rate: 0.807317
        accuracy: 0.985366
        balanced_accuracy: 0.976481
        roc_auc: 0.997552
        mae_com_mm: 13.001263
        mae_com_vel_mm_s: 7.505068
      2:
        n: 615
        base_rate: 0.920325
        accuracy: 0.986992
        balanced_accuracy: 0.974291
        roc_auc: 0.97833
        mae_com_mm: 19.312148
        mae_com_vel_mm_s: 25.666261
      3:
        n: 715
        base_rate: 0.923077
        accuracy: 0.811189
        balanced_accuracy: 0.881061
        roc_auc: 0.984848
        mae_com_mm: 20.226072
        mae_com_vel_mm_s: 43.47868
      4:
        n: 246
        base_rate: 0.96748
        accuracy: 0.99187
        balanced_accuracy: 0.875
        roc_auc: 1.0
        mae_com_mm: 17.619446
        mae_com_vel_mm_s: 17.280483
      5:
        n: 249
        base_rate: 0.963855
        accuracy: 0.963855
        balanced_accuracy: 0.5
        roc_auc: 0.934259
        mae_com_mm: 29.844458
        mae_com_vel_mm_s: 32.709963
      6:
        n: 295
        base_rate: 0.891525
        accuracy: 0.789831
        balanced_accuracy: 0.868405
        roc_auc: 0.941896
        mae_com_mm: 20.051646
        mae_com_vel_mm_s: 14.610392
      7:
        n: 661
        base_rate: 0.98941
        accuracy: 0.98941
        balanced_accuracy: 0.5
        roc_auc: 0.195282
        mae_com_mm: 26.288712
        mae_com_vel_mm_s: 41.89235
      8:
        n: 279
        base_rate: 0.992832
        accuracy: 0.992832
        balanced_accuracy: 0.5
        roc_auc: 1.0
        mae_com_mm: 21.757386
        mae_com_vel_mm_s: 39.488436
      9:
        n: 320
        base_rate: 1.0
        accuracy: 1.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 22.051912
        mae_com_vel_mm_s: 29.69131
  inference_us_per_sample:
    batch1: 148.629
    batch64: 9.544
  files:
  - name: bundle.json
    sha256: 435e0c548c391ce583989b125282565b3b93fc6ffa3ea8052017b740851acd96
  - name: cat0_classifier.npz
    sha256: e6d2764bbdcc2b47ef187900bf8031eef9bc49ba4724df33c5ef65a33c4cc524
  - name: cat0_regressor.npz
    sha256: 910bf9bc82ae9e7fcfe3dda9a997b77de039a5aa435d46733b6d842b941f0345
  - name: cat1_classifier.npz
    sha256: 9f4295796a2648064193874efdfe1d70206ca89712ceec49e6c0e33f53a8fb1c
  - name: cat1_regressor.npz
    sha256: e22fbc817ea6def4ce0f9b48d80a8a650a730e6bd6f05a165cf149bd5e762de4
  - name: cat2_classifier.npz
    sha256: 59a9df86df5a6be0e5696d2c61e47d8084ff757b8fcc6966a0f85ae1697ad54e
  - name: cat2_regressor.npz
    sha256: ca45e0217ff763d57a7d54a65dbdf045e54491df2b6cded31accfd04bd932a25
  - name: cat3_classifier.npz
    sha256: 56c0ba869aaf473d15915d10743a27471bd17407f1ced79e39ec27ca878842b9
  - name: cat3_regressor.npz
    sha256: fa524fecfa79ff3302570194d465fd7edef871646b30a23abf21c57b49176133
  - name: cat4_classifier.npz
    sha256: 62c8b90691ea78f69da9ef804e2fa12e2181b40663365ea5b691f84d16e1f2fd
  - name: cat4_regressor.npz
    sha256: 1ba0d4a64fbbe25d07383be149cb4163d6643ff60dece50e9e171d91e4ce5248
  - name: cat5_classifier.npz
    sha256: 693d199eef9a3586c049a13a141220b8459263e1d27c5147f708ca3b8c841e03
  - name: cat5_regressor.npz
    sha256: 94b04ff50fb4b310b4d73bb5f385fbadd02de441c7e4ef7677d53908404562d9
  - name: cat6_classifier.npz
    sha256: 5092e446e71960156a57beca6099ed0d8aceb32c030e6685b94a243a55be7487
  - name: cat6_regressor.npz
    sha256: 075046d6c5e62ba2d44c68860644c8be0e13b6e10e8e6e7513b5bd771e82b0b2
  - name: cat7_classifier.npz
    sha256: 2019e2569713580f4da6aed5b51ab3346b240a174a58cb26f5984430c92a37f3
  - name: cat7_regressor.npz
    sha256: 3fb43f4604d2784167fd7fd7e030d38c3f3e8d2c3346da6eabcbb4f4da5dde14
  - name: cat8_classifier.npz
    sha256: 22eb0be34c41f62594e284eb5d7092691c8f4cfa544185ecd12f8f7fa58463d1
  - name: cat8_regressor.npz
    sha256: ece0e6561b4a59df521c6e7890bccd4504b9ccbb64588cbdc786f152c8137296
  - name: cat9_classifier.npz
    sha256: 4e67fbe514cb66511de256245caebf325c7edf9b1bbed66a97c66f185864448f
  - name: cat9_regressor.npz
    sha256: 3528a35f3e2786e588d81e05f77fa55cfcb49ff470c8c57d4f828e251c1dea68
- name: cdyn-v4-mlp4x512
  version: 1
  description: 4 x 512 ReLU MLP per network (wider and deeper) trained on dataset v4 with the same recipe
  dataset_version: v4
  metrics:
    mean_test_accuracy: 0.96786
    min_test_accuracy: 0.87037
    mean_test_balanced_accuracy: 0.84627
    min_test_balanced_accuracy: 0.5
    mean_test_roc_auc: 0.9698
    min_test_roc_auc: 0.94298
    mean_test_mae_objective: 1948.38131
    max_test_mae_objective: 10937.65714
    mean_test_mae_com_mm: 23.39291
    max_test_mae_com_mm: 37.158
    mean_test_mae_com_vel_mm_s: 32.86487
    max_test_mae_com_vel_mm_s: 46.69517
  held_out:
    split: test
    data: datasets/v4-heldout
    categories:
      0:
        n: 1066
        base_rate: 0.576923
        accuracy: 0.967167
        balanced_accuracy: 0.964449
        roc_auc: 0.996438
        mae_com_mm: 16.268748
        mae_com_vel_mm_s: 41.080537
      1:
        n: 378
        base_rate: 0.600529
        accuracy: 0.875661
        balanced_accuracy: 0.862109
        roc_auc: 0.947924
        mae_com_mm: 17.723457
        mae_com_vel_mm_s: 39.392024
      2:
        n: 548
        base_rate: 0.866788
        accuracy: 0.934307
        balanced_accuracy: 0.886748
        roc_auc: 0.942985
        mae_com_mm: 23.409025
        mae_com_vel_mm_s: 35.324163
      3:
        n: 548
        base_rate: 0.881387
        accuracy: 0.841241
        balanced_accuracy: 0.909938
        roc_auc: 0.992228
        mae_com_mm: 23.844402
        mae_com_vel_mm_s: 46.695168
      4:
        n: 178
        base_rate: 0.977528
        accuracy: 0.977528
        balanced_accuracy: 0.5
        roc_auc: 0.975575
        mae_com_mm: 32.848108
        mae_com_vel_mm_s: 45.13101
      5:
        n: 107
        base_rate: 1.0
        accuracy: 1.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 22.952669
        mae_com_vel_mm_s: 18.315692
      6:
        n: 102
        base_rate: 0.77451
        accuracy: 0.862745
        balanced_accuracy: 0.911392
        roc_auc: 0.963676
        mae_com_mm: 14.611276
        mae_com_vel_mm_s: 13.456389
      7:
        n: 350
        base_rate: 1.0
        accuracy: 1.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 18.242118
        mae_com_vel_mm_s: 11.75504
      8:
        n: 92
        base_rate: 1.0
        accuracy: 1.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 26.871263
        mae_com_vel_mm_s: 40.478838
      9:
        n: 144
        base_rate: 1.0
        accuracy: 1.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 37.158002
        mae_com_vel_mm_s: 37.01981
  validation:
    split: val
    data: datasets/v4-heldout
    categories:
      0:
        n: 1176
        base_rate: 0.630102
        accuracy: 0.97449
        balanced_accuracy: 0.969789
        roc_auc: 0.997782
        mae_com_mm: 17.306581
        mae_com_vel_mm_s: 40.659984
      1:
        n: 410
        base_rate: 0.807317
        accuracy: 0.970732
        balanced_accuracy: 0.967417
        roc_auc: 0.993843
        mae_com_mm: 11.929396
        mae_com_vel_mm_s: 6.886438
      2:
        n: 615
        base_rate: 0.920325
        accuracy: 0.985366
        balanced_accuracy: 0.973408
        roc_auc: 0.992464
        mae_com_mm: 19.572005
        mae_com_vel_mm_s: 26.52557
      3:
        n: 715
        base_rate: 0.923077
        accuracy: 0.830769
        balanced_accuracy: 0.891667
        roc_auc: 0.985868
        mae_com_mm: 20.707761
        mae_com_vel_mm_s: 41.329273
      4:
        n: 246
        base_rate: 0.96748
        accuracy: 0.99187
        balanced_accuracy: 0.935399
        roc_auc: 0.995798
        mae_com_mm: 17.206414
        mae_com_vel_mm_s: 14.65248
      5:
        n: 249
        base_rate: 0.963855
        accuracy: 0.963855
        balanced_accuracy: 0.5
        roc_auc: 0.635648
        mae_com_mm: 32.830656
        mae_com_vel_mm_s: 29.765497
      6:
        n: 295
        base_rate: 0.891525
        accuracy: 0.786441
        balanced_accuracy: 0.866504
        roc_auc: 0.94962
        mae_com_mm: 20.833843
        mae_com_vel_mm_s: 14.399228
      7:
        n: 661
        base_rate: 0.98941
        accuracy: 0.98941
        balanced_accuracy: 0.5
        roc_auc: 0.082132
        mae_com_mm: 25.648993
        mae_com_vel_mm_s: 43.083875
      8:
        n: 279
        base_rate: 0.992832
        accuracy: 0.992832
        balanced_accuracy: 0.5
        roc_auc: 1.0
        mae_com_mm: 22.998703
        mae_com_vel_mm_s: 38.939809
      9:
        n: 320
        base_rate: 1.0
        accuracy: 1.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 25.178415
        mae_com_vel_mm_s: 24.862744
  inference_us_per_sample:
    batch1: 356.287
    batch64: 42.336
  files:
  - name: bundle.json
    sha256: 51d17489bcb59fe246f9b32bf573b33cb54415bd6e5ce1b6192545a623063c7b
  - name: cat0_classifier.npz
    sha256: 89f9ca0ba7db40b65be5269efb3834d09fe035864691639b214b04f1dc3176ae
  - name: cat0_regressor.npz
    sha256: 1a93fb1af4ae49a4e16e9737d53d03f348165f2b3be39e2e9970e931574c9a89
  - name: cat1_classifier.npz
    sha256: 79970893f2cbc5a05342688d59e6762b7f6097790a9e7ba5977016d8d39f06a1
  - name: cat1_regressor.npz
    sha256: e0d0aa445746c40306cc887084927385230a60fbc469f7d9286ac03f47291c2b
  - name: cat2_classifier.npz
    sha256: 45a4491109c098e78bb2eb012c617f21f095c9e92d767e3910850dc13a005c39
  - name: cat2_regressor.npz
    sha256: 8eeedb49de298d6cb77937b50b099ee6acce724e0abdac1c303f02953d7aed5b
  - name: cat3_classifier.npz
    sha256: a2e8aa26286055fb3e7ba09bb312cc2794542497dc680a90c251af66396fdb48
  - name: cat3_regressor.npz
    sha256: 35b910d8dcfe07e05b90e203fa86550935639b1d61940b4f0e9be196282f23dd
  - name: cat4_classifier.npz
    sha256: bc051d3cd2200dfb9c3c404c9a68565ede98df25c59aff966139172853934fe0
  - name: cat4_regressor.npz
    sha256: 546647f6b212eb3f9a279279e01a32fa123b6d6eb21a82cbf64853854ce8ad30
  - name: cat5_classifier.npz
    sha256: fb554673221a6010aa811b8ec55de2dd05deb1ff0ca6fd8b455d047633d60876
  - name: cat5_regressor.npz
    sha256: 7f7bccc84e922ce9c1c27c1b3b17c86015dea5ec68f8088bcc8c6ebf6a1b8c38
  - name: cat6_classifier.npz
    sha256: e95146ba8a8503602fa6892c6be08a82f00d664cef7ca4a90412919394a2e092
  - name: cat6_regressor.npz
    sha256: e7abae7ac4d50e9de63e5de01627aacff0e8fefab9cf36d8ed216f02dc7f2766
  - name: cat7_classifier.npz
    sha256: 976354454970fbca84800a32593961527ccf59be0068dd8bf592db463ea25f1d
  - name: cat7_regressor.npz
    sha256: 89d48929c49f5e5f8bce40d303e802162d03c807ae08058c1276a32b265ece6c
  - name: cat8_classifier.npz
    sha256: bbee34d5d99749e14e401f849539f4f113ee7a97ad5a78a3a9da872c59c6a2b6
  - name: cat8_regressor.npz
    sha256: 4cc78ffaf4c0d72446aca81f574cdeba5c16f435862370ef9b5ef498cea54502
  - name: cat9_classifier.npz
    sha256: ab509024a1536acbd84a20a9b304b54f594bc4def27f7ac7d0b1a591e679dd85
  - name: cat9_regressor.npz
    sha256: 2f3061a8eb25e0f857d463baae6bbda1371f38a2331365d1f672f86cf5051302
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
