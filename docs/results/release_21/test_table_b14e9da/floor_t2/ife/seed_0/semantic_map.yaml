format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '4.303'
  text_confidence: 1.0
  position: [11.5199, 20.0797, 1.505]
  normal: [0.9973, 0.0731, 0.0026]
  orientation: [0.480762, 0.517265, 0.518617, 0.482019]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5.6
  last_seen: 5.6
  observations:
  - text: '4.303'
    confidence: 0.96
    position: [11.5199, 20.0797, 1.505]
    normal: [0.9973, 0.0731, 0.0026]
    stamp: 5.6
    reprojection_error_px: 0.259
- id: placard_1
  text: '4.304'
  text_confidence: 1.0
  position: [14.241, 21.3405, 1.5045]
  normal: [-0.9968, -0.0745, -0.0273]
  orientation: [0.525335, -0.487527, -0.474385, 0.511174]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 18.5
  last_seen: 18.5
  observations:
  - text: '4.304'
    confidence: 0.96
    position: [14.241, 21.3405, 1.5045]
    normal: [-0.9968, -0.0745, -0.0273]
    stamp: 18.5
    reprojection_error_px: 0.09
- id: placard_2
  text: 4.306A
  text_confidence: 0.0
  position: [14.0558, 23.5337, 1.4964]
  normal: [-0.9735, -0.0895, 0.2105]
  orientation: [0.464181, -0.423451, -0.524309, 0.574739]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 29.7
  last_seen: 29.7
  observations:
  - text: 4.306A
    confidence: 0.0
    position: [14.0558, 23.5337, 1.4964]
    normal: [-0.9735, -0.0895, 0.2105]
    stamp: 29.7
    reprojection_error_px: 0.372
- id: placard_3
  text: '4.303'
  text_confidence: 1.0
  position: [11.1198, 25.1637, 1.5046]
  normal: [0.9936, 0.0977, 0.0572]
  orientation: [0.461112, 0.508684, 0.53868, 0.488303]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 42.1
  last_seen: 42.1
  observations:
  - text: '4.303'
    confidence: 0.57
    position: [11.1198, 25.1637, 1.5046]
    normal: [0.9936, 0.0977, 0.0572]
    stamp: 42.1
    reprojection_error_px: 1.431
- id: placard_4
  text: '4.308'
  text_confidence: 1.0
  position: [12.7507, 40.4287, 1.5058]
  normal: [-0.9923, -0.0182, 0.1226]
  orientation: [0.472628, -0.464043, -0.52488, 0.534591]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 544.1
  last_seen: 544.1
  observations:
  - text: '4.308'
    confidence: 0.96
    position: [12.7507, 40.4287, 1.5058]
    normal: [-0.9923, -0.0182, 0.1226]
    stamp: 544.1
    reprojection_error_px: 0.184
- id: placard_5
  text: 4.602A
  text_confidence: 1.0
  position: [30.9732, 33.6479, 1.5048]
  normal: [0.0676, -0.9975, 0.0218]
  orientation: [0.69896, 0.023662, 0.024183, 0.71436]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 969.9
  last_seen: 969.9
  observations:
  - text: 4.602A
    confidence: 0.88
    position: [30.9732, 33.6479, 1.5048]
    normal: [0.0676, -0.9975, 0.0218]
    stamp: 969.9
    reprojection_error_px: 1.514
- id: placard_6
  text: '4.806'
  text_confidence: 1.0
  position: [49.5283, 31.4051, 1.5005]
  normal: [-0.9958, -0.0879, 0.0253]
  orientation: [0.514881, -0.471452, -0.483516, 0.528056]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1319.1
  last_seen: 1319.1
  observations:
  - text: '4.806'
    confidence: 0.96
    position: [49.5283, 31.4051, 1.5005]
    normal: [-0.9958, -0.0879, 0.0253]
    stamp: 1319.1
    reprojection_error_px: 0.204
- id: placard_7
  text: '4.803'
  text_confidence: 1.0
  position: [47.9172, 27.3719, 1.5044]
  normal: [0.9967, 0.0783, -0.0217]
  orientation: [0.485207, 0.524797, 0.513542, 0.474802]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1342.7
  last_seen: 1342.7
  observations:
  - text: '4.803'
    confidence: 0.96
    position: [47.9172, 27.3719, 1.5044]
    normal: [0.9967, 0.0783, -0.0217]
    stamp: 1342.7
    reprojection_error_px: 0.805
- id: placard_8
  text: '4.804'
  text_confidence: 1.0
  position: [49.9395, 26.0709, 1.5054]
  normal: [-0.9963, -0.0689, 0.0523]
  orientation: [0.50327, -0.469672, -0.49489, 0.530293]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1409.7
  last_seen: 1409.7
  observations:
  - text: '4.804'
    confidence: 0.95
    position: [49.9395, 26.0709, 1.5054]
    normal: [-0.9963, -0.0689, 0.0523]
    stamp: 1409.7
    reprojection_error_px: 1.341
- id: placard_9
  text: '4.803'
  text_confidence: 1.0
  position: [48.3257, 21.1898, 1.5192]
  normal: [0.9921, 0.1044, -0.069]
  orientation: [0.489163, 0.543334, 0.507061, 0.456506]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1527.5
  last_seen: 1527.5
  observations:
  - text: '4.803'
    confidence: 0.96
    position: [48.3257, 21.1898, 1.5192]
    normal: [0.9921, 0.1044, -0.069]
    stamp: 1527.5
    reprojection_error_px: 0.946
- id: placard_10
  text: '4.804'
  text_confidence: 1.0
  position: [50.491, 18.6412, 1.5047]
  normal: [-0.9959, -0.0898, 0.0081]
  orientation: [0.519835, -0.47509, -0.478965, 0.524074]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1587.2
  last_seen: 1587.2
  observations:
  - text: '4.804'
    confidence: 0.95
    position: [50.491, 18.6412, 1.5047]
    normal: [-0.9959, -0.0898, 0.0081]
    stamp: 1587.2
    reprojection_error_px: 1.464
- id: placard_11
  text: '4.801'
  text_confidence: 1.0
  position: [49.2215, 11.0188, 1.5046]
  normal: [0.9973, 0.0724, -0.0083]
  orientation: [0.483563, 0.519928, 0.515622, 0.479558]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1841.4
  last_seen: 1841.4
  observations:
  - text: '4.801'
    confidence: 0.96
    position: [49.2215, 11.0188, 1.5046]
    normal: [0.9973, 0.0724, -0.0083]
    stamp: 1841.4
    reprojection_error_px: 0.056
- id: placard_12
  text: '4.802'
  text_confidence: 1.0
  position: [51.189, 9.5193, 1.5066]
  normal: [-0.9871, -0.0798, 0.1388]
  orientation: [0.482329, -0.444911, -0.51163, 0.554659]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2006.9
  last_seen: 2006.9
  observations:
  - text: '4.802'
    confidence: 0.96
    position: [51.189, 9.5193, 1.5066]
    normal: [-0.9871, -0.0798, 0.1388]
    stamp: 2006.9
    reprojection_error_px: 0.232
- id: placard_13
  text: '4.816'
  text_confidence: 1.0
  position: [51.0603, 7.6816, 1.5021]
  normal: [0.1438, 0.8441, -0.5165]
  orientation: [0.073385, 0.867689, 0.489911, 0.041434]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2078.5
  last_seen: 2078.5
  observations:
  - text: '4.816'
    confidence: 0.96
    position: [51.0603, 7.6816, 1.5021]
    normal: [0.1438, 0.8441, -0.5165]
    stamp: 2078.5
    reprojection_error_px: 1.384
- id: placard_14
  text: '4.808'
  text_confidence: 1.0
  position: [49.1424, 36.6461, 1.5053]
  normal: [-0.9962, -0.0828, 0.0261]
  orientation: [0.513441, -0.472554, -0.485074, 0.527043]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2458.4
  last_seen: 2458.4
  observations:
  - text: '4.808'
    confidence: 0.96
    position: [49.1424, 36.6461, 1.5053]
    normal: [-0.9962, -0.0828, 0.0261]
    stamp: 2458.4
    reprojection_error_px: 0.489
- id: placard_15
  text: 4.805E
  text_confidence: 1.0
  position: [46.8316, 40.2139, 1.5337]
  normal: [0.9572, -0.1415, -0.2523]
  orientation: [0.59905, 0.51702, 0.399483, 0.462864]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2474.3
  last_seen: 2474.3
  observations:
  - text: 4.805E
    confidence: 0.92
    position: [46.8316, 40.2139, 1.5337]
    normal: [0.9572, -0.1415, -0.2523]
    stamp: 2474.3
    reprojection_error_px: 0.481
- id: placard_16
  text: '4.810'
  text_confidence: 1.0
  position: [48.5398, 44.468, 1.5052]
  normal: [-0.9961, -0.0868, 0.0179]
  orientation: [0.516568, -0.473529, -0.482061, 0.525876]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2528.1
  last_seen: 2528.1
  observations:
  - text: '4.810'
    confidence: 0.96
    position: [48.5398, 44.468, 1.5052]
    normal: [-0.9961, -0.0868, 0.0179]
    stamp: 2528.1
    reprojection_error_px: 1.593
- id: placard_17
  text: 4.805B
  text_confidence: 1.0
  position: [47.2183, 36.6451, 1.5068]
  normal: [0.989, 0.0655, 0.1328]
  orientation: [0.449971, 0.480759, 0.549467, 0.514279]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2737.2
  last_seen: 2737.2
  observations:
  - text: 4.805B
    confidence: 0.92
    position: [47.2183, 36.6451, 1.5068]
    normal: [0.989, 0.0655, 0.1328]
    stamp: 2737.2
    reprojection_error_px: 0.25
- id: placard_18
  text: 4.807C
  text_confidence: 1.0
  position: [45.4704, 59.3284, 1.5062]
  normal: [0.9937, 0.0598, 0.0952]
  orientation: [0.461113, 0.48968, 0.538732, 0.507303]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3248.4
  last_seen: 3248.4
  observations:
  - text: 4.807C
    confidence: 0.92
    position: [45.4704, 59.3284, 1.5062]
    normal: [0.9937, 0.0598, 0.0952]
    stamp: 3248.4
    reprojection_error_px: 1.177
- id: placard_19
  text: '4.812'
  text_confidence: 1.0
  position: [47.288, 60.7197, 1.5041]
  normal: [-0.996, -0.0623, -0.0645]
  orientation: [0.531732, -0.499516, -0.468267, 0.498468]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3275.4
  last_seen: 3275.4
  observations:
  - text: '4.812'
    confidence: 0.83
    position: [47.288, 60.7197, 1.5041]
    normal: [-0.996, -0.0623, -0.0645]
    stamp: 3275.4
    reprojection_error_px: 0.819
- id: placard_20
  text: '4.809'
  text_confidence: 1.0
  position: [45.2688, 61.8706, 1.5048]
  normal: [0.9934, 0.0902, 0.0704]
  orientation: [0.459767, 0.503408, 0.540182, 0.493354]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3312.1
  last_seen: 3312.1
  observations:
  - text: '4.809'
    confidence: 0.66
    position: [45.2688, 61.8706, 1.5048]
    normal: [0.9934, 0.0902, 0.0704]
    stamp: 3312.1
    reprojection_error_px: 1.488
- id: placard_21
  text: 4.811B
  text_confidence: 1.0
  position: [45.0695, 64.8624, 1.506]
  normal: [0.9869, 0.0784, 0.1411]
  orientation: [0.444659, 0.481366, 0.554854, 0.512544]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3676.5
  last_seen: 3676.5
  observations:
  - text: 4.811B
    confidence: 0.91
    position: [45.0695, 64.8624, 1.506]
    normal: [0.9869, 0.0784, 0.1411]
    stamp: 3676.5
    reprojection_error_px: 0.253
- id: placard_22
  text: '4.818'
  text_confidence: 1.0
  position: [46.4288, 68.3475, 1.5043]
  normal: [0.0013, -0.9943, 0.1062]
  orientation: [0.668489, 0.000422, 0.00047, 0.743722]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3775.3
  last_seen: 3775.3
  observations:
  - text: '4.818'
    confidence: 0.95
    position: [46.4288, 68.3475, 1.5043]
    normal: [0.0013, -0.9943, 0.1062]
    stamp: 3775.3
    reprojection_error_px: 0.64
- id: placard_23
  text: '4.814'
  text_confidence: 1.0
  position: [46.9971, 64.4097, 1.5052]
  normal: [-0.9962, -0.0855, 0.0188]
  orientation: [0.516016, -0.473626, -0.482621, 0.525817]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4063.4
  last_seen: 4063.4
  observations:
  - text: '4.814'
    confidence: 0.94
    position: [46.9971, 64.4097, 1.5052]
    normal: [-0.9962, -0.0855, 0.0188]
    stamp: 4063.4
    reprojection_error_px: 0.854
- id: placard_24
  text: '4.305'
  text_confidence: 1.0
  position: [8.1724, 63.8985, 1.5039]
  normal: [0.9974, 0.0681, -0.0221]
  orientation: [0.487958, 0.522423, 0.511024, 0.477311]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5010.4
  last_seen: 5010.4
  observations:
  - text: '4.305'
    confidence: 0.96
    position: [8.1724, 63.8985, 1.5039]
    normal: [0.9974, 0.0681, -0.0221]
    stamp: 5010.4
    reprojection_error_px: 0.116
- id: placard_25
  text: '4.314'
  text_confidence: 1.0
  position: [8.7455, 65.9952, 1.5048]
  normal: [0.0777, -0.997, -0.0038]
  orientation: [0.707912, 0.027535, 0.027431, 0.70523]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5030.0
  last_seen: 5030.0
  observations:
  - text: '4.314'
    confidence: 0.96
    position: [8.7455, 65.9952, 1.5048]
    normal: [0.0777, -0.997, -0.0038]
    stamp: 5030.0
    reprojection_error_px: 0.088
- id: placard_26
  text: '4.305'
  text_confidence: 1.0
  position: [8.475, 59.9661, 1.5032]
  normal: [0.9946, 0.0982, -0.0338]
  orientation: [0.482744, 0.532762, 0.515072, 0.466715]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5620.9
  last_seen: 5620.9
  observations:
  - text: '4.305'
    confidence: 0.95
    position: [8.475, 59.9661, 1.5032]
    normal: [0.9946, 0.0982, -0.0338]
    stamp: 5620.9
    reprojection_error_px: 0.237
- id: placard_27
  text: 4.301C
  text_confidence: 1.0
  position: [12.3271, 9.709, 1.5016]
  normal: [0.8313, -0.196, -0.5201]
  orientation: [0.683548, 0.541119, 0.304044, 0.384072]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5861.8
  last_seen: 5861.8
  observations:
  - text: 4.301C
    confidence: 0.87
    position: [12.3271, 9.709, 1.5016]
    normal: [0.8313, -0.196, -0.5201]
    stamp: 5861.8
    reprojection_error_px: 1.22
- id: placard_28
  text: '4.302'
  text_confidence: 1.0
  position: [15.1781, 9.1761, 1.5011]
  normal: [-0.9953, -0.0938, 0.0258]
  orientation: [0.516149, -0.469773, -0.482057, 0.529646]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6109.9
  last_seen: 6109.9
  observations:
  - text: '4.302'
    confidence: 0.96
    position: [15.1781, 9.1761, 1.5011]
    normal: [-0.9953, -0.0938, 0.0258]
    stamp: 6109.9
    reprojection_error_px: 0.217
- id: placard_29
  text: '4.312'
  text_confidence: 1.0
  position: [14.7036, 4.3835, 1.5189]
  normal: [-0.0656, 0.9967, 0.0479]
  orientation: [-0.02266, 0.689587, 0.723457, -0.023773]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6342.3
  last_seen: 6342.3
  observations:
  - text: '4.312'
    confidence: 0.96
    position: [14.7036, 4.3835, 1.5189]
    normal: [-0.0656, 0.9967, 0.0479]
    stamp: 6342.3
    reprojection_error_px: 0.069
- id: placard_30
  text: '4.310'
  text_confidence: 1.0
  position: [11.9722, 50.8552, 1.4982]
  normal: [-0.9977, -0.0678, -0.0028]
  orientation: [0.51738, -0.483423, -0.482091, 0.515954]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6873.2
  last_seen: 6873.2
  observations:
  - text: '4.310'
    confidence: 0.95
    position: [11.9722, 50.8552, 1.4982]
    normal: [-0.9977, -0.0678, -0.0028]
    stamp: 6873.2
    reprojection_error_px: 0.426
