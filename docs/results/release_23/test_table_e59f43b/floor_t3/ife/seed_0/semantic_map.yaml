format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '4.608'
  text_confidence: 1.0
  position: [11.1091, 49.3701, 1.5016]
  normal: [-0.8045, 0.2092, -0.5559]
  orientation: [-0.539535, 0.697752, 0.372772, -0.288245]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 34.7
  last_seen: 34.7
  observations:
  - text: '4.608'
    confidence: 0.85
    position: [11.1091, 49.3701, 1.5016]
    normal: [-0.8045, 0.2092, -0.5559]
    stamp: 34.7
    reprojection_error_px: 1.408
- id: placard_1
  text: '4.606'
  text_confidence: 1.0
  position: [12.2743, 37.8278, 1.5048]
  normal: [-0.9957, -0.09, -0.0208]
  orientation: [0.52743, -0.481885, -0.471969, 0.516576]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 361.3
  last_seen: 361.3
  observations:
  - text: '4.606'
    confidence: 0.96
    position: [12.2743, 37.8278, 1.5048]
    normal: [-0.9957, -0.09, -0.0208]
    stamp: 361.3
    reprojection_error_px: 0.033
- id: placard_2
  text: 4.604B
  text_confidence: 1.0
  position: [12.4721, 35.6367, 1.5065]
  normal: [-0.986, -0.0952, 0.1368]
  orientation: [0.486347, -0.441661, -0.506848, 0.558129]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 413.2
  last_seen: 413.2
  observations:
  - text: 4.604B
    confidence: 0.89
    position: [12.4721, 35.6367, 1.5065]
    normal: [-0.986, -0.0952, 0.1368]
    stamp: 413.2
    reprojection_error_px: 0.23
- id: placard_3
  text: '4.603'
  text_confidence: 1.0
  position: [10.0528, 31.7421, 1.5044]
  normal: [0.9947, 0.1019, -0.0165]
  orientation: [0.477727, 0.529177, 0.520515, 0.469907]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 924.4
  last_seen: 924.4
  observations:
  - text: '4.603'
    confidence: 0.96
    position: [10.0528, 31.7421, 1.5044]
    normal: [0.9947, 0.1019, -0.0165]
    stamp: 924.4
    reprojection_error_px: 0.095
- id: placard_4
  text: '4.601'
  text_confidence: 1.0
  position: [12.2523, 9.1963, 1.5047]
  normal: [0.9952, 0.0935, -0.029]
  orientation: [0.482884, 0.530385, 0.515236, 0.469092]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1428.9
  last_seen: 1428.9
  observations:
  - text: '4.601'
    confidence: 0.96
    position: [12.2523, 9.1963, 1.5047]
    normal: [0.9952, 0.0935, -0.029]
    stamp: 1428.9
    reprojection_error_px: 0.604
- id: placard_5
  text: '4.612'
  text_confidence: 1.0
  position: [14.5346, 6.3166, 1.5042]
  normal: [-0.0858, 0.9962, -0.0171]
  orientation: [-0.030627, 0.712472, 0.700385, -0.030107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1455.0
  last_seen: 1455.0
  observations:
  - text: '4.612'
    confidence: 0.96
    position: [14.5346, 6.3166, 1.5042]
    normal: [-0.0858, 0.9962, -0.0171]
    stamp: 1455.0
    reprojection_error_px: 0.164
- id: placard_6
  text: '4.602'
  text_confidence: 1.0
  position: [15.1731, 7.4156, 1.5057]
  normal: [-0.9921, -0.1163, 0.0474]
  orientation: [0.515618, -0.458714, -0.481017, 0.540687]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1463.1
  last_seen: 1463.1
  observations:
  - text: '4.602'
    confidence: 0.69
    position: [15.1731, 7.4156, 1.5057]
    normal: [-0.9921, -0.1163, 0.0474]
    stamp: 1463.1
    reprojection_error_px: 1.717
- id: placard_7
  text: '4.610'
  text_confidence: 1.0
  position: [10.5709, 55.6948, 1.5041]
  normal: [-0.9945, -0.1043, -0.0128]
  orientation: [0.528764, -0.476231, -0.470186, 0.522052]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1891.4
  last_seen: 1891.4
  observations:
  - text: '4.610'
    confidence: 0.96
    position: [10.5709, 55.6948, 1.5041]
    normal: [-0.9945, -0.1043, -0.0128]
    stamp: 1891.4
    reprojection_error_px: 0.414
- id: placard_8
  text: '4.610'
  text_confidence: 1.0
  position: [10.1239, 60.2724, 1.507]
  normal: [-0.9878, -0.074, 0.1366]
  orientation: [0.481633, -0.446884, -0.51276, 0.552631]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1960.4
  last_seen: 1960.4
  observations:
  - text: '4.610'
    confidence: 0.96
    position: [10.1239, 60.2724, 1.507]
    normal: [-0.9878, -0.074, 0.1366]
    stamp: 1960.4
    reprojection_error_px: 0.247
- id: placard_9
  text: '4.605'
  text_confidence: 1.0
  position: [7.802, 55.4307, 1.505]
  normal: [0.9948, 0.1015, 0.0008]
  orientation: [0.473776, 0.524552, 0.524952, 0.474138]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2249.0
  last_seen: 2249.0
  observations:
  - text: '4.605'
    confidence: 0.47
    position: [7.802, 55.4307, 1.505]
    normal: [0.9948, 0.1015, 0.0008]
    stamp: 2249.0
    reprojection_error_px: 1.468
- id: placard_10
  text: '4.614'
  text_confidence: 1.0
  position: [7.4509, 66.4321, 1.5044]
  normal: [0.0918, -0.9958, 0.0018]
  orientation: [0.705737, 0.032464, 0.032521, 0.706982]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2557.5
  last_seen: 2557.5
  observations:
  - text: '4.614'
    confidence: 0.96
    position: [7.4509, 66.4321, 1.5044]
    normal: [0.0918, -0.9958, 0.0018]
    stamp: 2557.5
    reprojection_error_px: 0.072
- id: placard_11
  text: '4.502'
  text_confidence: 1.0
  position: [27.4446, 68.035, 1.5197]
  normal: [0.076, -0.9833, -0.1656]
  orientation: [0.76286, 0.029426, 0.024896, 0.645414]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2993.5
  last_seen: 2993.5
  observations:
  - text: '4.502'
    confidence: 0.96
    position: [27.4446, 68.035, 1.5197]
    normal: [0.076, -0.9833, -0.1656]
    stamp: 2993.5
    reprojection_error_px: 0.271
- id: placard_12
  text: '4.504'
  text_confidence: 1.0
  position: [32.0222, 68.4296, 1.5057]
  normal: [0.0933, -0.9908, 0.098]
  orientation: [0.670815, 0.031531, 0.034789, 0.740137]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3353.4
  last_seen: 3353.4
  observations:
  - text: '4.504'
    confidence: 0.96
    position: [32.0222, 68.4296, 1.5057]
    normal: [0.0933, -0.9908, 0.098]
    stamp: 3353.4
    reprojection_error_px: 1.298
- id: placard_13
  text: '4.822'
  text_confidence: 1.0
  position: [47.8336, 70.1358, 1.5062]
  normal: [0.1084, -0.9851, 0.1335]
  orientation: [0.657222, 0.036053, 0.041236, 0.751704]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3754.7
  last_seen: 3754.7
  observations:
  - text: '4.822'
    confidence: 0.96
    position: [47.8336, 70.1358, 1.5062]
    normal: [0.1084, -0.9851, 0.1335]
    stamp: 3754.7
    reprojection_error_px: 0.159
- id: placard_14
  text: '4.813'
  text_confidence: 1.0
  position: [45.9746, 66.2961, 1.4982]
  normal: [0.9962, 0.0868, 0.0028]
  orientation: [0.477144, 0.52051, 0.521973, 0.478484]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3790.1
  last_seen: 3790.1
  observations:
  - text: '4.813'
    confidence: 0.95
    position: [45.9746, 66.2961, 1.4982]
    normal: [0.9962, 0.0868, 0.0028]
    stamp: 3790.1
    reprojection_error_px: 0.138
- id: placard_15
  text: '4.818'
  text_confidence: 1.0
  position: [48.2217, 68.3699, 1.5065]
  normal: [-0.9846, -0.0941, 0.1471]
  orientation: [0.483223, -0.439242, -0.509408, 0.560415]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3802.2
  last_seen: 3802.2
  observations:
  - text: '4.818'
    confidence: 0.96
    position: [48.2217, 68.3699, 1.5065]
    normal: [-0.9846, -0.0941, 0.1471]
    stamp: 3802.2
    reprojection_error_px: 0.242
- id: placard_16
  text: '4.813'
  text_confidence: 1.0
  position: [46.2873, 63.0673, 1.5079]
  normal: [0.9903, 0.0504, 0.1299]
  orientation: [0.454406, 0.478101, 0.544805, 0.517805]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3877.4
  last_seen: 3877.4
  observations:
  - text: '4.813'
    confidence: 0.96
    position: [46.2873, 63.0673, 1.5079]
    normal: [0.9903, 0.0504, 0.1299]
    stamp: 3877.4
    reprojection_error_px: 0.223
- id: placard_17
  text: '4.816'
  text_confidence: 1.0
  position: [48.9, 61.8564, 1.5131]
  normal: [-0.9594, -0.201, -0.1979]
  orientation: [0.600738, -0.487904, -0.399256, 0.491588]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3887.7
  last_seen: 3887.7
  observations:
  - text: '4.816'
    confidence: 0.94
    position: [48.9, 61.8564, 1.5131]
    normal: [-0.9594, -0.201, -0.1979]
    stamp: 3887.7
    reprojection_error_px: 0.606
- id: placard_18
  text: 4.811A
  text_confidence: 1.0
  position: [46.8026, 57.4369, 1.5065]
  normal: [0.9872, 0.0753, 0.1404]
  orientation: [0.445601, 0.480879, 0.553875, 0.513243]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4092.0
  last_seen: 4092.0
  observations:
  - text: 4.811A
    confidence: 0.9
    position: [46.8026, 57.4369, 1.5065]
    normal: [0.9872, 0.0753, 0.1404]
    stamp: 4092.0
    reprojection_error_px: 0.254
- id: placard_19
  text: '4.814'
  text_confidence: 1.0
  position: [49.4728, 55.2796, 1.5064]
  normal: [-0.9872, -0.0983, 0.1255]
  orientation: [0.4902, -0.443815, -0.503476, 0.556097]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4157.3
  last_seen: 4157.3
  observations:
  - text: '4.814'
    confidence: 0.96
    position: [49.4728, 55.2796, 1.5064]
    normal: [-0.9872, -0.0983, 0.1255]
    stamp: 4157.3
    reprojection_error_px: 0.21
- id: placard_20
  text: '4.809'
  text_confidence: 1.0
  position: [47.5517, 49.571, 1.5041]
  normal: [0.9947, 0.0891, -0.0503]
  orientation: [0.489018, 0.534804, 0.508543, 0.465006]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4228.4
  last_seen: 4228.4
  observations:
  - text: '4.809'
    confidence: 0.95
    position: [47.5517, 49.571, 1.5041]
    normal: [0.9947, 0.0891, -0.0503]
    stamp: 4228.4
    reprojection_error_px: 0.166
- id: placard_21
  text: '4.812'
  text_confidence: 1.0
  position: [50.4645, 44.8781, 1.5034]
  normal: [-0.9839, -0.1578, 0.084]
  orientation: [0.515033, -0.439034, -0.477591, 0.560264]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4255.8
  last_seen: 4255.8
  observations:
  - text: '4.812'
    confidence: 0.95
    position: [50.4645, 44.8781, 1.5034]
    normal: [-0.9839, -0.1578, 0.084]
    stamp: 4255.8
    reprojection_error_px: 1.328
- id: placard_22
  text: '4.807'
  text_confidence: 1.0
  position: [48.3025, 42.2086, 1.5043]
  normal: [0.9957, 0.0756, -0.0531]
  orientation: [0.493283, 0.53217, 0.50464, 0.467765]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4283.5
  last_seen: 4283.5
  observations:
  - text: '4.807'
    confidence: 0.95
    position: [48.3025, 42.2086, 1.5043]
    normal: [0.9957, 0.0756, -0.0531]
    stamp: 4283.5
    reprojection_error_px: 0.284
- id: placard_23
  text: '4.810'
  text_confidence: 1.0
  position: [50.8685, 40.7994, 1.5042]
  normal: [-0.9963, -0.0847, -0.0142]
  orientation: [0.524439, -0.481739, -0.474938, 0.517035]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4329.3
  last_seen: 4329.3
  observations:
  - text: '4.810'
    confidence: 0.96
    position: [50.8685, 40.7994, 1.5042]
    normal: [-0.9963, -0.0847, -0.0142]
    stamp: 4329.3
    reprojection_error_px: 0.371
- id: placard_24
  text: '4.805'
  text_confidence: 1.0
  position: [48.4036, 40.4639, 1.5059]
  normal: [0.9904, 0.0985, 0.0967]
  orientation: [0.451068, 0.498166, 0.548932, 0.497034]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4385.3
  last_seen: 4385.3
  observations:
  - text: '4.805'
    confidence: 0.96
    position: [48.4036, 40.4639, 1.5059]
    normal: [0.9904, 0.0985, 0.0967]
    stamp: 4385.3
    reprojection_error_px: 1.385
- id: placard_25
  text: '4.810'
  text_confidence: 1.0
  position: [51.3744, 35.4219, 1.5053]
  normal: [-0.9956, -0.0777, -0.0517]
  orientation: [0.532323, -0.492405, -0.467591, 0.505497]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4530.6
  last_seen: 4530.6
  observations:
  - text: '4.810'
    confidence: 0.95
    position: [51.3744, 35.4219, 1.5053]
    normal: [-0.9956, -0.0777, -0.0517]
    stamp: 4530.6
    reprojection_error_px: 0.257
- id: placard_26
  text: 4.808C
  text_confidence: 1.0
  position: [51.7694, 31.289, 1.506]
  normal: [-0.9856, -0.0986, 0.1376]
  orientation: [0.486882, -0.440598, -0.506058, 0.559218]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4631.9
  last_seen: 4631.9
  observations:
  - text: 4.808C
    confidence: 0.9
    position: [51.7694, 31.289, 1.506]
    normal: [-0.9856, -0.0986, 0.1376]
    stamp: 4631.9
    reprojection_error_px: 0.273
- id: placard_27
  text: '4.804'
  text_confidence: 1.0
  position: [52.7201, 20.6814, 1.5065]
  normal: [-0.9875, -0.0775, 0.1375]
  orientation: [0.482185, -0.44583, -0.511977, 0.553727]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4927.9
  last_seen: 4927.9
  observations:
  - text: '4.804'
    confidence: 0.96
    position: [52.7201, 20.6814, 1.5065]
    normal: [-0.9875, -0.0775, 0.1375]
    stamp: 4927.9
    reprojection_error_px: 0.233
- id: placard_28
  text: '4.806'
  text_confidence: 1.0
  position: [52.3768, 25.0163, 1.5078]
  normal: [-0.9897, -0.0569, 0.1316]
  orientation: [0.479135, -0.452357, -0.516382, 0.54695]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4973.2
  last_seen: 4973.2
  observations:
  - text: '4.806'
    confidence: 0.96
    position: [52.3768, 25.0163, 1.5078]
    normal: [-0.9897, -0.0569, 0.1316]
    stamp: 4973.2
    reprojection_error_px: 0.216
- id: placard_29
  text: '4.803'
  text_confidence: 1.0
  position: [50.7007, 16.4729, 1.5056]
  normal: [0.9931, 0.0914, 0.0732]
  orientation: [0.458753, 0.502936, 0.541204, 0.493659]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5092.2
  last_seen: 5092.2
  observations:
  - text: '4.803'
    confidence: 0.96
    position: [50.7007, 16.4729, 1.5056]
    normal: [0.9931, 0.0914, 0.0732]
    stamp: 5092.2
    reprojection_error_px: 1.036
- id: placard_30
  text: '4.801'
  text_confidence: 1.0
  position: [50.9124, 13.8322, 1.5163]
  normal: [0.9783, -0.0441, -0.2024]
  orientation: [0.560455, 0.535787, 0.436396, 0.456487]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5104.3
  last_seen: 5104.3
  observations:
  - text: '4.801'
    confidence: 0.96
    position: [50.9124, 13.8322, 1.5163]
    normal: [0.9783, -0.0441, -0.2024]
    stamp: 5104.3
    reprojection_error_px: 0.465
- id: placard_31
  text: '4.802'
  text_confidence: 1.0
  position: [53.2717, 15.4605, 1.5052]
  normal: [-0.996, -0.0776, 0.0451]
  orientation: [0.507229, -0.469239, -0.490885, 0.530627]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5114.9
  last_seen: 5114.9
  observations:
  - text: '4.802'
    confidence: 0.86
    position: [53.2717, 15.4605, 1.5052]
    normal: [-0.996, -0.0776, 0.0451]
    stamp: 5114.9
    reprojection_error_px: 1.318
- id: placard_32
  text: '4.820'
  text_confidence: 1.0
  position: [53.3462, 10.1474, 1.5057]
  normal: [-0.124, 0.9886, 0.0857]
  orientation: [-0.042147, 0.674798, 0.735365, -0.04593]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5253.4
  last_seen: 5253.4
  observations:
  - text: '4.820'
    confidence: 0.96
    position: [53.3462, 10.1474, 1.5057]
    normal: [-0.124, 0.9886, 0.0857]
    stamp: 5253.4
    reprojection_error_px: 0.046
- id: placard_33
  text: '4.809'
  text_confidence: 1.0
  position: [47.05, 54.6946, 1.5068]
  normal: [0.9893, 0.1314, 0.0639]
  orientation: [0.45078, 0.51461, 0.548641, 0.48059]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6278.5
  last_seen: 6278.5
  observations:
  - text: '4.809'
    confidence: 0.96
    position: [47.05, 54.6946, 1.5068]
    normal: [0.9893, 0.1314, 0.0639]
    stamp: 6278.5
    reprojection_error_px: 1.411
- id: placard_34
  text: '4.501'
  text_confidence: 1.0
  position: [38.1433, 66.9292, 1.5003]
  normal: [-0.1103, 0.9938, 0.0153]
  orientation: [-0.038746, 0.700608, 0.711407, -0.039343]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6859.9
  last_seen: 6859.9
  observations:
  - text: '4.501'
    confidence: 0.96
    position: [38.1433, 66.9292, 1.5003]
    normal: [-0.1103, 0.9938, 0.0153]
    stamp: 6859.9
    reprojection_error_px: 0.47
