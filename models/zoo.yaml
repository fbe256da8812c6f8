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
  version: 5
  description: 'Residual MLP (256-wide stem, 4 pre-LayerNorm residual blocks) per network, trained on
    dataset v4 (n = 24,000, at least 24,000 rows per category; the recipe of conf/train/default.yaml,
    L1 regressor loss since version 3); the default model: the best on v4 validation scenes (models/leaderboard.py)'
  dataset_version: v4
  bundled: models/zoo/cdyn-v4-resmlp
  metrics:
    mean_test_accuracy: 0.98322
    min_test_accuracy: 0.97032
    mean_test_balanced_accuracy: 0.82191
    min_test_balanced_accuracy: 0.49978
    mean_test_roc_auc: 0.9547
    min_test_roc_auc: 0.69426
    mean_test_mae_objective: 794.29661
    max_test_mae_objective: 1861.84558
    mean_test_mae_com_mm: 8.57718
    max_test_mae_com_mm: 12.85086
    mean_test_mae_com_vel_mm_s: 16.45812
    max_test_mae_com_vel_mm_s: 28.44656
  held_out:
    split: test
    data: datasets/v4-heldout
    categories:
      0:
        n: 15390
        base_rate: 0.55575
        accuracy: 0.959324
        balanced_accuracy: 0.954337
        roc_auc: 0.999439
        mae_com_mm: 4.299428
        mae_com_vel_mm_s: 12.360185
      1:
        n: 4009
        base_rate: 0.721876
        accuracy: 0.959591
        balanced_accuracy: 0.933419
        roc_auc: 0.996181
        mae_com_mm: 6.260212
        mae_com_vel_mm_s: 11.850977
      2:
        n: 6695
        base_rate: 0.87991
        accuracy: 0.971322
        balanced_accuracy: 0.92141
        roc_auc: 0.993875
        mae_com_mm: 8.860539
        mae_com_vel_mm_s: 28.44656
      3:
        n: 6749
        base_rate: 0.860424
        accuracy: 0.970514
        balanced_accuracy: 0.946846
        roc_auc: 0.994974
        mae_com_mm: 9.621067
        mae_com_vel_mm_s: 25.543792
      4:
        n: 2040
        base_rate: 0.94951
        accuracy: 0.965686
        balanced_accuracy: 0.908391
        roc_auc: 0.973751
        mae_com_mm: 10.219328
        mae_com_vel_mm_s: 13.383991
      5:
        n: 2233
        base_rate: 0.989252
        accuracy: 0.982087
        balanced_accuracy: 0.558199
        roc_auc: 0.950788
        mae_com_mm: 11.609823
        mae_com_vel_mm_s: 15.999249
      6:
        n: 2082
        base_rate: 0.89049
        accuracy: 0.946206
        balanced_accuracy: 0.954409
        roc_auc: 0.990866
        mae_com_mm: 6.506772
        mae_com_vel_mm_s: 9.126558
      7:
        n: 4701
        base_rate: 0.996384
        accuracy: 0.996809
        balanced_accuracy: 0.734654
        roc_auc: 0.998129
        mae_com_mm: 7.12265
        mae_com_vel_mm_s: 9.987555
      8:
        n: 2259
        base_rate: 0.994245
        accuracy: 0.993803
        balanced_accuracy: 0.499777
        roc_auc: 0.69426
        mae_com_mm: 8.421157
        mae_com_vel_mm_s: 10.488213
      9:
        n: 2320
        base_rate: 1.0
        accuracy: 1.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 12.850857
        mae_com_vel_mm_s: 27.394133
  validation:
    split: val
    data: datasets/v4-heldout
    categories:
      0:
        n: 16008
        base_rate: 0.539105
        accuracy: 0.976137
        balanced_accuracy: 0.97425
        roc_auc: 0.999519
        mae_com_mm: 4.036716
        mae_com_vel_mm_s: 13.193972
      1:
        n: 4407
        base_rate: 0.778761
        accuracy: 0.984343
        balanced_accuracy: 0.972325
        roc_auc: 0.997608
        mae_com_mm: 4.634788
        mae_com_vel_mm_s: 7.18068
      2:
        n: 7875
        base_rate: 0.872889
        accuracy: 0.985397
        balanced_accuracy: 0.970297
        roc_auc: 0.998302
        mae_com_mm: 8.105208
        mae_com_vel_mm_s: 19.362668
      3:
        n: 7723
        base_rate: 0.873106
        accuracy: 0.983038
        balanced_accuracy: 0.96892
        roc_auc: 0.997631
        mae_com_mm: 7.912498
        mae_com_vel_mm_s: 20.789683
      4:
        n: 2474
        base_rate: 0.962813
        accuracy: 0.974131
        balanced_accuracy: 0.965666
        roc_auc: 0.996391
        mae_com_mm: 7.827474
        mae_com_vel_mm_s: 9.486973
      5:
        n: 2119
        base_rate: 0.992449
        accuracy: 0.996225
        balanced_accuracy: 0.781012
        roc_auc: 0.986686
        mae_com_mm: 11.511179
        mae_com_vel_mm_s: 14.81821
      6:
        n: 2379
        base_rate: 0.923497
        accuracy: 0.950399
        balanced_accuracy: 0.950468
        roc_auc: 0.984499
        mae_com_mm: 6.248912
        mae_com_vel_mm_s: 5.986883
      7:
        n: 5250
        base_rate: 0.997143
        accuracy: 0.996571
        balanced_accuracy: 0.532951
        roc_auc: 0.964928
        mae_com_mm: 8.931653
        mae_com_vel_mm_s: 15.5386
      8:
        n: 2539
        base_rate: 0.997243
        accuracy: 0.997637
        balanced_accuracy: 0.64266
        roc_auc: 0.953114
        mae_com_mm: 8.362414
        mae_com_vel_mm_s: 9.933334
      9:
        n: 2761
        base_rate: 0.995292
        accuracy: 0.995292
        balanced_accuracy: 0.5
        roc_auc: 0.55271
        mae_com_mm: 11.898211
        mae_com_vel_mm_s: 15.152018
  inference_us_per_sample:
    batch1: 404.33
    batch64: 50.919
  files:
  - name: bundle.json
    sha256: c8433437864aa1d61fbd581c4a0c32b205c6d7adb58ed437af6048f02162b3ee
  - name: cat0_classifier.npz
    sha256: ca655fb88c9bee7966effaceee1127e41b24af1df91b92caa66755fa2130cd4f
  - name: cat0_regressor.npz
    sha256: 652b2610661bdf22f6580d367f6f052e8004dc99142c2ffd11cccf5436612bbe
  - name: cat1_classifier.npz
    sha256: 938788715c24f0a9d07e30a515778f91efacfb4a07cbccf1cb9817f6c7362b96
  - name: cat1_regressor.npz
    sha256: a9467c8a884d944d91265012de1abbba7d2e82c514ecb6f7169fcb0940c20f79
  - name: cat2_classifier.npz
    sha256: de13b723a7a8b8e96f4f0e250d6b64bca195ebc45b8bb217b71b44e2ff2fec60
  - name: cat2_regressor.npz
    sha256: 29509b990c5cbc7ad482b0078c5f93655949253d269d316757ffd437e9027d25
  - name: cat3_classifier.npz
    sha256: a3fe394d632be9d0cf93c38a2809328004e14c96269bba562590bbe89a582c30
  - name: cat3_regressor.npz
    sha256: 10db3c9849ab6f539fc9aee27a904c60ce0086bc5f45f298d9ada773c333bc86
  - name: cat4_classifier.npz
    sha256: a58030e677fda91c12825f86d15b2ff79627607ed02887013fa1e6274595d3d1
  - name: cat4_regressor.npz
    sha256: 6435a055deaeb4d9a738461542568625449851f4da64832437d44b474e1e54ed
  - name: cat5_classifier.npz
    sha256: 62f087665c9cc03d780955bdc4f20763a9de64ea8872ea8ca45c39f6273a302d
  - name: cat5_regressor.npz
    sha256: fdacefc7b3da83734d34762835b7f1bb7a9dbdbf1d5e7c14e19b9231e7e4f23b
  - name: cat6_classifier.npz
    sha256: b91eb6e8435cf38680ea59d90e1d70e637cd83a8e437ced6a860eda66ea1495e
  - name: cat6_regressor.npz
    sha256: 2d3aa2e3ba8628d76d1c403f65ade06977583b167dea614eb3761bcc91c0126e
  - name: cat7_classifier.npz
    sha256: 84c0bed4d29a03280692f35dfbf5044eeb9b995ae81a0f4d508acc68230040c5
  - name: cat7_regressor.npz
    sha256: 5eedeb84d4711561a84e4290b1d3b0e13f52e455afde93902fc270f9edf1eae3
  - name: cat8_classifier.npz
    sha256: 2d554b00d74f1bb8e986515cf86c0e8fdc0af0c187b1055fba57ac7236a0f4b9
  - name: cat8_regressor.npz
    sha256: 7858873995608a91a374e2c8a1ccc0077a67d4d495fa314995c1379d6ffc851e
  - name: cat9_classifier.npz
    sha256: 87c5d8be60e5a3eccf6dc083bf7a0e9b5a70c8bfa73bf349fbb2ac5c86642dce
  - name: cat9_regressor.npz
    sha256: 33e29dad3077b83f7527a963d0d53c0bbaa628b62a42d0758f9a42762a6e41f3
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
    categories:
      0:
        n: 15390
        base_rate: 0.55575
        accuracy: 0.959064
        balanced_accuracy: 0.954221
        roc_auc: 0.999154
        mae_com_mm: 6.979355
        mae_com_vel_mm_s: 17.303787
      1:
        n: 4009
        base_rate: 0.721876
        accuracy: 0.965827
        balanced_accuracy: 0.948213
        roc_auc: 0.995855
        mae_com_mm: 7.936191
        mae_com_vel_mm_s: 11.897755
      2:
        n: 6695
        base_rate: 0.87991
        accuracy: 0.96699
        balanced_accuracy: 0.92056
        roc_auc: 0.992681
        mae_com_mm: 11.852472
        mae_com_vel_mm_s: 29.41377
      3:
        n: 6749
        base_rate: 0.860424
        accuracy: 0.9757
        balanced_accuracy: 0.958753
        roc_auc: 0.996392
        mae_com_mm: 12.257921
        mae_com_vel_mm_s: 27.678046
      4:
        n: 2040
        base_rate: 0.94951
        accuracy: 0.975
        balanced_accuracy: 0.940873
        roc_auc: 0.984562
        mae_com_mm: 12.78769
        mae_com_vel_mm_s: 14.955299
      5:
        n: 2233
        base_rate: 0.989252
        accuracy: 0.982983
        balanced_accuracy: 0.702901
        roc_auc: 0.917534
        mae_com_mm: 15.323988
        mae_com_vel_mm_s: 17.480617
      6:
        n: 2082
        base_rate: 0.89049
        accuracy: 0.945725
        balanced_accuracy: 0.965679
        roc_auc: 0.996205
        mae_com_mm: 7.956107
        mae_com_vel_mm_s: 9.202071
      7:
        n: 4701
        base_rate: 0.996384
        accuracy: 0.998086
        balanced_accuracy: 0.852514
        roc_auc: 0.999259
        mae_com_mm: 9.140671
        mae_com_vel_mm_s: 10.782631
      8:
        n: 2259
        base_rate: 0.994245
        accuracy: 0.994245
        balanced_accuracy: 0.5
        roc_auc: 0.710562
        mae_com_mm: 10.542395
        mae_com_vel_mm_s: 11.120794
      9:
        n: 2320
        base_rate: 1.0
        accuracy: 1.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 15.145696
        mae_com_vel_mm_s: 28.318097
  validation:
    split: val
    data: datasets/v4-heldout
    categories:
      0:
        n: 16008
        base_rate: 0.539105
        accuracy: 0.976074
        balanced_accuracy: 0.974192
        roc_auc: 0.999496
        mae_com_mm: 6.694178
        mae_com_vel_mm_s: 18.740383
      1:
        n: 4407
        base_rate: 0.778761
        accuracy: 0.982528
        balanced_accuracy: 0.97116
        roc_auc: 0.996748
        mae_com_mm: 6.032334
        mae_com_vel_mm_s: 6.950943
      2:
        n: 7875
        base_rate: 0.872889
        accuracy: 0.981841
        balanced_accuracy: 0.96826
        roc_auc: 0.996897
        mae_com_mm: 10.767856
        mae_com_vel_mm_s: 21.10023
      3:
        n: 7723
        base_rate: 0.873106
        accuracy: 0.98498
        balanced_accuracy: 0.970032
        roc_auc: 0.997465
        mae_com_mm: 10.444115
        mae_com_vel_mm_s: 22.402668
      4:
        n: 2474
        base_rate: 0.962813
        accuracy: 0.975344
        balanced_accuracy: 0.966296
        roc_auc: 0.990878
        mae_com_mm: 10.506355
        mae_com_vel_mm_s: 10.491482
      5:
        n: 2119
        base_rate: 0.992449
        accuracy: 0.996697
        balanced_accuracy: 0.78125
        roc_auc: 0.974828
        mae_com_mm: 13.693496
        mae_com_vel_mm_s: 14.847031
      6:
        n: 2379
        base_rate: 0.923497
        accuracy: 0.960908
        balanced_accuracy: 0.956158
        roc_auc: 0.97924
        mae_com_mm: 8.022602
        mae_com_vel_mm_s: 5.734273
      7:
        n: 5250
        base_rate: 0.997143
        accuracy: 0.99619
        balanced_accuracy: 0.599236
        roc_auc: 0.847221
        mae_com_mm: 11.180294
        mae_com_vel_mm_s: 16.011515
      8:
        n: 2539
        base_rate: 0.997243
        accuracy: 0.997243
        balanced_accuracy: 0.5
        roc_auc: 0.871304
        mae_com_mm: 10.447587
        mae_com_vel_mm_s: 9.906008
      9:
        n: 2761
        base_rate: 0.995292
        accuracy: 0.995292
        balanced_accuracy: 0.5
        roc_auc: 0.041401
        mae_com_mm: 14.589213
        mae_com_vel_mm_s: 16.511616
  inference_us_per_sample:
    batch1: 64.716
    batch64: 8.255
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
    categories:
      0:
        n: 15390
        base_rate: 0.55575
        accuracy: 0.954711
        balanced_accuracy: 0.949247
        roc_auc: 0.998953
        mae_com_mm: 6.262593
        mae_com_vel_mm_s: 16.025937
      1:
        n: 4009
        base_rate: 0.721876
        accuracy: 0.960838
        balanced_accuracy: 0.939796
        roc_auc: 0.994847
        mae_com_mm: 7.815679
        mae_com_vel_mm_s: 12.061205
      2:
        n: 6695
        base_rate: 0.87991
        accuracy: 0.971322
        balanced_accuracy: 0.923021
        roc_auc: 0.994316
        mae_com_mm: 11.446664
        mae_com_vel_mm_s: 30.350525
      3:
        n: 6749
        base_rate: 0.860424
        accuracy: 0.972144
        balanced_accuracy: 0.961579
        roc_auc: 0.995719
        mae_com_mm: 11.631404
        mae_com_vel_mm_s: 27.392345
      4:
        n: 2040
        base_rate: 0.94951
        accuracy: 0.961765
        balanced_accuracy: 0.943096
        roc_auc: 0.981515
        mae_com_mm: 12.27032
        mae_com_vel_mm_s: 14.322522
      5:
        n: 2233
        base_rate: 0.989252
        accuracy: 0.984774
        balanced_accuracy: 0.497737
        roc_auc: 0.804172
        mae_com_mm: 15.559618
        mae_com_vel_mm_s: 17.971501
      6:
        n: 2082
        base_rate: 0.89049
        accuracy: 0.955812
        balanced_accuracy: 0.961726
        roc_auc: 0.995515
        mae_com_mm: 7.907455
        mae_com_vel_mm_s: 9.245452
      7:
        n: 4701
        base_rate: 0.996384
        accuracy: 0.99766
        balanced_accuracy: 0.793691
        roc_auc: 0.99848
        mae_com_mm: 9.106435
        mae_com_vel_mm_s: 10.731313
      8:
        n: 2259
        base_rate: 0.994245
        accuracy: 0.994245
        balanced_accuracy: 0.5
        roc_auc: 0.715117
        mae_com_mm: 10.859017
        mae_com_vel_mm_s: 11.469836
      9:
        n: 2320
        base_rate: 1.0
        accuracy: 1.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 15.510784
        mae_com_vel_mm_s: 28.585462
  validation:
    split: val
    data: datasets/v4-heldout
    categories:
      0:
        n: 16008
        base_rate: 0.539105
        accuracy: 0.976262
        balanced_accuracy: 0.974366
        roc_auc: 0.999432
        mae_com_mm: 6.013639
        mae_com_vel_mm_s: 17.127945
      1:
        n: 4407
        base_rate: 0.778761
        accuracy: 0.981393
        balanced_accuracy: 0.970431
        roc_auc: 0.996863
        mae_com_mm: 5.954899
        mae_com_vel_mm_s: 6.857663
      2:
        n: 7875
        base_rate: 0.872889
        accuracy: 0.981714
        balanced_accuracy: 0.968188
        roc_auc: 0.997526
        mae_com_mm: 10.288924
        mae_com_vel_mm_s: 20.757239
      3:
        n: 7723
        base_rate: 0.873106
        accuracy: 0.982779
        balanced_accuracy: 0.968771
        roc_auc: 0.996399
        mae_com_mm: 9.953863
        mae_com_vel_mm_s: 22.052175
      4:
        n: 2474
        base_rate: 0.962813
        accuracy: 0.969281
        balanced_accuracy: 0.963148
        roc_auc: 0.986748
        mae_com_mm: 10.020816
        mae_com_vel_mm_s: 9.988875
      5:
        n: 2119
        base_rate: 0.992449
        accuracy: 0.996697
        balanced_accuracy: 0.78125
        roc_auc: 0.985556
        mae_com_mm: 14.352484
        mae_com_vel_mm_s: 14.554859
      6:
        n: 2379
        base_rate: 0.923497
        accuracy: 0.970156
        balanced_accuracy: 0.961165
        roc_auc: 0.985035
        mae_com_mm: 8.26547
        mae_com_vel_mm_s: 5.987945
      7:
        n: 5250
        base_rate: 0.997143
        accuracy: 0.99581
        balanced_accuracy: 0.599045
        roc_auc: 0.890035
        mae_com_mm: 10.956563
        mae_com_vel_mm_s: 16.120623
      8:
        n: 2539
        base_rate: 0.997243
        accuracy: 0.996849
        balanced_accuracy: 0.499803
        roc_auc: 0.861318
        mae_com_mm: 10.953248
        mae_com_vel_mm_s: 10.403096
      9:
        n: 2761
        base_rate: 0.995292
        accuracy: 0.995292
        balanced_accuracy: 0.5
        roc_auc: 0.049015
        mae_com_mm: 14.37871
        mae_com_vel_mm_s: 16.685087
  inference_us_per_sample:
    batch1: 371.644
    batch64: 41.065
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
    categories:
      0:
        n: 15390
        base_rate: 0.55575
        accuracy: 0.961079
        balanced_accuracy: 0.956297
        roc_auc: 0.999434
        mae_com_mm: 4.328955
        mae_com_vel_mm_s: 11.90427
      1:
        n: 4009
        base_rate: 0.721876
        accuracy: 0.974807
        balanced_accuracy: 0.957465
        roc_auc: 0.99806
        mae_com_mm: 6.242833
        mae_com_vel_mm_s: 11.714164
      2:
        n: 6695
        base_rate: 0.87991
        accuracy: 0.96475
        balanced_accuracy: 0.908009
        roc_auc: 0.992717
        mae_com_mm: 8.620279
        mae_com_vel_mm_s: 28.513951
      3:
        n: 6749
        base_rate: 0.860424
        accuracy: 0.981479
        balanced_accuracy: 0.96478
        roc_auc: 0.997356
        mae_com_mm: 9.619501
        mae_com_vel_mm_s: 24.527426
      4:
        n: 2040
        base_rate: 0.94951
        accuracy: 0.968137
        balanced_accuracy: 0.941855
        roc_auc: 0.978147
        mae_com_mm: 9.792753
        mae_com_vel_mm_s: 12.044306
      5:
        n: 2233
        base_rate: 0.989252
        accuracy: 0.990148
        balanced_accuracy: 0.582881
        roc_auc: 0.937076
        mae_com_mm: 11.019645
        mae_com_vel_mm_s: 13.877708
      6:
        n: 2082
        base_rate: 0.89049
        accuracy: 0.954371
        balanced_accuracy: 0.958993
        roc_auc: 0.996291
        mae_com_mm: 6.541572
        mae_com_vel_mm_s: 9.227283
      7:
        n: 4701
        base_rate: 0.996384
        accuracy: 0.999362
        balanced_accuracy: 0.94107
        roc_auc: 0.999887
        mae_com_mm: 7.349907
        mae_com_vel_mm_s: 9.8557
      8:
        n: 2259
        base_rate: 0.994245
        accuracy: 0.994245
        balanced_accuracy: 0.5
        roc_auc: 0.531304
        mae_com_mm: 7.868044
        mae_com_vel_mm_s: 8.977598
      9:
        n: 2320
        base_rate: 1.0
        accuracy: 1.0
        balanced_accuracy: null
        roc_auc: null
        mae_com_mm: 12.416369
        mae_com_vel_mm_s: 22.489477
  validation:
    split: val
    data: datasets/v4-heldout
    categories:
      0:
        n: 16008
        base_rate: 0.539105
        accuracy: 0.976574
        balanced_accuracy: 0.974655
        roc_auc: 0.999592
        mae_com_mm: 3.949237
        mae_com_vel_mm_s: 12.762123
      1:
        n: 4407
        base_rate: 0.778761
        accuracy: 0.986839
        balanced_accuracy: 0.973928
        roc_auc: 0.998845
        mae_com_mm: 4.593225
        mae_com_vel_mm_s: 6.446296
      2:
        n: 7875
        base_rate: 0.872889
        accuracy: 0.983111
        balanced_accuracy: 0.968988
        roc_auc: 0.998293
        mae_com_mm: 7.890818
        mae_com_vel_mm_s: 19.237399
      3:
        n: 7723
        base_rate: 0.873106
        accuracy: 0.983944
        balanced_accuracy: 0.969439
        roc_auc: 0.998249
        mae_com_mm: 7.965015
        mae_com_vel_mm_s: 19.258644
      4:
        n: 2474
        base_rate: 0.962813
        accuracy: 0.974535
        balanced_accuracy: 0.965876
        roc_auc: 0.996181
        mae_com_mm: 7.797904
        mae_com_vel_mm_s: 8.523247
      5:
        n: 2119
        base_rate: 0.992449
        accuracy: 0.996697
        balanced_accuracy: 0.78125
        roc_auc: 0.962791
        mae_com_mm: 10.325321
        mae_com_vel_mm_s: 12.841725
      6:
        n: 2379
        base_rate: 0.923497
        accuracy: 0.985288
        balanced_accuracy: 0.969358
        roc_auc: 0.987758
        mae_com_mm: 6.189398
        mae_com_vel_mm_s: 6.109719
      7:
        n: 5250
        base_rate: 0.997143
        accuracy: 0.996381
        balanced_accuracy: 0.566094
        roc_auc: 0.994371
        mae_com_mm: 8.834641
        mae_com_vel_mm_s: 14.822418
      8:
        n: 2539
        base_rate: 0.997243
        accuracy: 0.997637
        balanced_accuracy: 0.571429
        roc_auc: 0.955992
        mae_com_mm: 7.927346
        mae_com_vel_mm_s: 8.108329
      9:
        n: 2761
        base_rate: 0.995292
        accuracy: 0.995292
        balanced_accuracy: 0.5
        roc_auc: 0.511645
        mae_com_mm: 11.127092
        mae_com_vel_mm_s: 13.392571
  inference_us_per_sample:
    batch1: 636.532
    batch64: 77.887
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
