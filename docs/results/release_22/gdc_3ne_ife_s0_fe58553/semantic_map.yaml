format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '3.422'
  text_confidence: 1.0
  position: [16.7265, 15.9695, 1.5066]
  normal: [-0.0127, -0.9923, 0.123]
  orientation: [0.662185, -0.004228, -0.004784, 0.749314]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 16.0
  last_seen: 16.0
  observations:
  - text: '3.422'
    confidence: 0.96
    position: [16.7265, 15.9695, 1.5066]
    normal: [-0.0127, -0.9923, 0.123]
    stamp: 16.0
    reprojection_error_px: 0.22
- id: placard_1
  text: '3.420'
  text_confidence: 1.0
  position: [14.2739, 15.969, 1.5065]
  normal: [0.0085, -0.9923, 0.1239]
  orientation: [0.66183, 0.002834, 0.00321, 0.749641]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 28.8
  last_seen: 28.8
  observations:
  - text: '3.420'
    confidence: 0.96
    position: [14.2739, 15.969, 1.5065]
    normal: [0.0085, -0.9923, 0.1239]
    stamp: 28.8
    reprojection_error_px: 0.221
- id: placard_2
  text: 3.414B
  text_confidence: 1.0
  position: [24.1743, 14.6297, 1.5062]
  normal: [0.0054, 0.9915, 0.1299]
  orientation: [0.001788, 0.659574, 0.751635, 0.002038]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 136.9
  last_seen: 136.9
  observations:
  - text: 3.414B
    confidence: 0.9
    position: [24.1743, 14.6297, 1.5062]
    normal: [0.0054, 0.9915, 0.1299]
    stamp: 136.9
    reprojection_error_px: 0.183
- id: placard_3
  text: '3.418'
  text_confidence: 1.0
  position: [8.9752, 15.9705, 1.5061]
  normal: [0.0072, -0.9928, 0.1199]
  orientation: [0.663345, 0.002399, 0.002706, 0.748305]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 243.9
  last_seen: 243.9
  observations:
  - text: '3.418'
    confidence: 0.96
    position: [8.9752, 15.9705, 1.5061]
    normal: [0.0072, -0.9928, 0.1199]
    stamp: 243.9
    reprojection_error_px: 0.347
- id: placard_4
  text: '3.416'
  text_confidence: 1.0
  position: [6.5236, 15.9692, 1.5065]
  normal: [0.0143, -0.9919, 0.1262]
  orientation: [0.660967, 0.004777, 0.005423, 0.75038]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 258.2
  last_seen: 258.2
  observations:
  - text: '3.416'
    confidence: 0.95
    position: [6.5236, 15.9692, 1.5065]
    normal: [0.0143, -0.9919, 0.1262]
    stamp: 258.2
    reprojection_error_px: 0.221
- id: placard_5
  text: '3.412'
  text_confidence: 1.0
  position: [4.3723, 14.6287, 1.5071]
  normal: [-0.0015, 0.9987, 0.0501]
  orientation: [-0.000524, 0.689175, 0.724595, -0.00055]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 269.9
  last_seen: 269.9
  observations:
  - text: '3.412'
    confidence: 0.96
    position: [4.3723, 14.6287, 1.5071]
    normal: [-0.0015, 0.9987, 0.0501]
    stamp: 269.9
    reprojection_error_px: 1.025
- id: placard_6
  text: 3.414A
  text_confidence: 1.0
  position: [7.6765, 14.6314, 1.5064]
  normal: [-0.0144, 0.992, 0.1257]
  orientation: [-0.00481, 0.661167, 0.750203, -0.005458]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 316.9
  last_seen: 316.9
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [7.6765, 14.6314, 1.5064]
    normal: [-0.0144, 0.992, 0.1257]
    stamp: 316.9
    reprojection_error_px: 0.225
- id: placard_7
  text: 3.414A
  text_confidence: 1.0
  position: [12.7803, 13.2757, 1.5066]
  normal: [0.9923, -0.0171, 0.1229]
  orientation: [0.472278, 0.464219, 0.525258, 0.534376]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 515.7
  last_seen: 515.7
  observations:
  - text: 3.414A
    confidence: 0.88
    position: [12.7803, 13.2757, 1.5066]
    normal: [0.9923, -0.0171, 0.1229]
    stamp: 515.7
    reprojection_error_px: 0.212
- id: placard_8
  text: 3.414B
  text_confidence: 1.0
  position: [17.9689, 13.2752, 1.506]
  normal: [-0.9913, -0.011, 0.1314]
  orientation: [0.46856, -0.4634, -0.528889, 0.534778]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 537.0
  last_seen: 537.0
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [17.9689, 13.2752, 1.506]
    normal: [-0.9913, -0.011, 0.1314]
    stamp: 537.0
    reprojection_error_px: 0.207
- id: placard_9
  text: '3.428'
  text_confidence: 1.0
  position: [28.1747, 14.632, 1.5062]
  normal: [-0.0042, 0.9911, 0.133]
  orientation: [-0.001387, 0.658413, 0.752654, -0.001585]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 602.0
  last_seen: 602.0
  observations:
  - text: '3.428'
    confidence: 0.95
    position: [28.1747, 14.632, 1.5062]
    normal: [-0.0042, 0.9911, 0.133]
    stamp: 602.0
    reprojection_error_px: 0.239
- id: placard_10
  text: '3.430'
  text_confidence: 1.0
  position: [29.4758, 15.9701, 1.5069]
  normal: [-0.0168, -0.9927, 0.1191]
  orientation: [0.663648, -0.005615, -0.006329, 0.747997]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 642.1
  last_seen: 642.1
  observations:
  - text: '3.430'
    confidence: 0.96
    position: [29.4758, 15.9701, 1.5069]
    normal: [-0.0168, -0.9927, 0.1191]
    stamp: 642.1
    reprojection_error_px: 0.208
- id: placard_11
  text: '3.426'
  text_confidence: 1.0
  position: [25.4754, 14.6318, 1.5056]
  normal: [-0.004, 0.9999, 0.0097]
  orientation: [-0.001398, 0.703659, 0.710535, -0.001411]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 658.5
  last_seen: 658.5
  observations:
  - text: '3.426'
    confidence: 0.96
    position: [25.4754, 14.6318, 1.5056]
    normal: [-0.004, 0.9999, 0.0097]
    stamp: 658.5
    reprojection_error_px: 0.247
- id: placard_12
  text: '3.432'
  text_confidence: 1.0
  position: [32.126, 15.9683, 1.5063]
  normal: [-0.0097, -0.9919, 0.127]
  orientation: [0.660666, -0.003215, -0.003653, 0.750664]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 705.4
  last_seen: 705.4
  observations:
  - text: '3.432'
    confidence: 0.95
    position: [32.126, 15.9683, 1.5063]
    normal: [-0.0097, -0.9919, 0.127]
    stamp: 705.4
    reprojection_error_px: 0.218
- id: placard_13
  text: 3.436A
  text_confidence: 1.0
  position: [34.7809, 14.8735, 1.5051]
  normal: [0.9993, -0.0056, 0.0371]
  orientation: [0.492024, 0.489272, 0.507749, 0.510604]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 879.8
  last_seen: 879.8
  observations:
  - text: 3.436A
    confidence: 0.92
    position: [34.7809, 14.8735, 1.5051]
    normal: [0.9993, -0.0056, 0.0371]
    stamp: 879.8
    reprojection_error_px: 0.989
- id: placard_14
  text: 3.436B
  text_confidence: 1.0
  position: [37.1182, 7.6656, 1.5103]
  normal: [0.9941, 0.0592, 0.0906]
  orientation: [0.462421, 0.490759, 0.537456, 0.506422]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1053.8
  last_seen: 1053.8
  observations:
  - text: 3.436B
    confidence: 0.91
    position: [37.1182, 7.6656, 1.5103]
    normal: [0.9941, 0.0592, 0.0906]
    stamp: 1053.8
    reprojection_error_px: 0.17
- id: placard_15
  text: 3.414B
  text_confidence: 1.0
  position: [25.5755, 8.8183, 1.5061]
  normal: [-0.002, -0.9928, 0.1194]
  orientation: [0.663567, -0.000679, -0.000765, 0.748117]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1297.6
  last_seen: 1297.6
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [25.5755, 8.8183, 1.5061]
    normal: [-0.002, -0.9928, 0.1194]
    stamp: 1297.6
    reprojection_error_px: 0.206
- id: placard_16
  text: '3.512'
  text_confidence: 1.0
  position: [14.174, 7.4311, 1.5063]
  normal: [0.0093, 0.992, 0.1263]
  orientation: [0.003093, 0.660949, 0.750416, 0.003512]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1347.7
  last_seen: 1347.7
  observations:
  - text: '3.512'
    confidence: 0.96
    position: [14.174, 7.4311, 1.5063]
    normal: [0.0093, 0.992, 0.1263]
    stamp: 1347.7
    reprojection_error_px: 0.227
- id: placard_17
  text: '3.510'
  text_confidence: 1.0
  position: [9.1259, 7.4321, 1.5062]
  normal: [-0.0012, 0.9925, 0.1222]
  orientation: [-0.000385, 0.662493, 0.749068, -0.000436]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1460.1
  last_seen: 1460.1
  observations:
  - text: '3.510'
    confidence: 0.95
    position: [9.1259, 7.4321, 1.5062]
    normal: [-0.0012, 0.9925, 0.1222]
    stamp: 1460.1
    reprojection_error_px: 0.221
- id: placard_18
  text: '3.508'
  text_confidence: 0.522
  position: [6.5207, 7.4385, 1.5039]
  normal: [0.0014, 0.998, 0.063]
  orientation: [0.000474, 0.684477, 0.729035, 0.000505]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 1472.9
  last_seen: 2207.6
  observations:
  - text: '3.508'
    confidence: 0.95
    position: [6.5236, 7.4309, 1.5065]
    normal: [0.0102, 0.9924, 0.1227]
    stamp: 1472.9
    reprojection_error_px: 0.227
  - text: '3.506'
    confidence: 0.87
    position: [6.5175, 7.4469, 1.501]
    normal: [-0.0082, 1.0, -0.0025]
    stamp: 2207.6
    reprojection_error_px: 0.056
- id: placard_19
  text: 3.414A
  text_confidence: 1.0
  position: [6.7738, 8.8203, 1.5068]
  normal: [0.0217, -0.9922, 0.1229]
  orientation: [0.662205, 0.007241, 0.008193, 0.749243]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1498.4
  last_seen: 1498.4
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [6.7738, 8.8203, 1.5068]
    normal: [0.0217, -0.9922, 0.1229]
    stamp: 1498.4
    reprojection_error_px: 0.216
- id: placard_20
  text: '3.502'
  text_confidence: 1.0
  position: [-4.9764, 7.4241, 1.5067]
  normal: [0.0094, 0.9908, 0.1352]
  orientation: [0.003118, 0.657578, 0.753372, 0.003572]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1710.8
  last_seen: 1710.8
  observations:
  - text: '3.502'
    confidence: 0.96
    position: [-4.9764, 7.4241, 1.5067]
    normal: [0.0094, 0.9908, 0.1352]
    stamp: 1710.8
    reprojection_error_px: 0.141
- id: placard_21
  text: '3.404'
  text_confidence: 1.0
  position: [-6.325, 15.969, 1.5061]
  normal: [0.0072, -0.9914, 0.1306]
  orientation: [0.659295, 0.002383, 0.002718, 0.751876]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1789.5
  last_seen: 1789.5
  observations:
  - text: '3.404'
    confidence: 0.96
    position: [-6.325, 15.969, 1.5061]
    normal: [0.0072, -0.9914, 0.1306]
    stamp: 1789.5
    reprojection_error_px: 0.201
- id: placard_22
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7993, 15.9898, 1.5147]
  normal: [0.0686, -0.9964, 0.0497]
  orientation: [0.68889, 0.0237, 0.02491, 0.72405]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1800.5
  last_seen: 1800.5
  observations:
  - text: '3.402'
    confidence: 0.95
    position: [-8.7993, 15.9898, 1.5147]
    normal: [0.0686, -0.9964, 0.0497]
    stamp: 1800.5
    reprojection_error_px: 0.142
- id: placard_23
  text: 3.516A
  text_confidence: 1.0
  position: [19.4307, 3.6756, 1.5066]
  normal: [0.9924, -0.0157, 0.1222]
  orientation: [0.472166, 0.464735, 0.525443, 0.533845]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2278.5
  last_seen: 2278.5
  observations:
  - text: 3.516A
    confidence: 0.91
    position: [19.4307, 3.6756, 1.5066]
    normal: [0.9924, -0.0157, 0.1222]
    stamp: 2278.5
    reprojection_error_px: 0.216
- id: placard_24
  text: 3.516B
  text_confidence: 1.0
  position: [25.6741, 7.1202, 1.5064]
  normal: [0.007, -0.9917, 0.1286]
  orientation: [0.660057, 0.002334, 0.002657, 0.751207]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2321.9
  last_seen: 2321.9
  observations:
  - text: 3.516B
    confidence: 0.9
    position: [25.6741, 7.1202, 1.5064]
    normal: [0.007, -0.9917, 0.1286]
    stamp: 2321.9
    reprojection_error_px: 0.24
