format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '3.512'
  text_confidence: 1.0
  position: [14.1734, 7.4199, 1.5061]
  normal: [0.0209, 0.9922, 0.1231]
  orientation: [0.006964, 0.662132, 0.749313, 0.007881]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1986.3
  last_seen: 1986.3
  observations:
  - text: '3.512'
    confidence: 0.96
    position: [14.1734, 7.4199, 1.5061]
    normal: [0.0209, 0.9922, 0.1231]
    stamp: 1986.3
    reprojection_error_px: 0.342
- id: placard_1
  text: 3.414B
  text_confidence: 1.0
  position: [25.5399, 8.8599, 1.5153]
  normal: [0.0633, -0.9974, 0.033]
  orientation: [0.694995, 0.022037, 0.022776, 0.718316]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2192.1
  last_seen: 2192.1
  observations:
  - text: 3.414B
    confidence: 0.9
    position: [25.5399, 8.8599, 1.5153]
    normal: [0.0633, -0.9974, 0.033]
    stamp: 2192.1
    reprojection_error_px: 0.033
- id: placard_2
  text: 3.414A
  text_confidence: 1.0
  position: [12.7357, 13.2975, 1.512]
  normal: [0.9924, -0.1098, 0.0554]
  orientation: [0.511962, 0.458443, 0.484609, 0.541183]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2367.8
  last_seen: 2367.8
  observations:
  - text: 3.414A
    confidence: 0.89
    position: [12.7357, 13.2975, 1.512]
    normal: [0.9924, -0.1098, 0.0554]
    stamp: 2367.8
    reprojection_error_px: 0.05
- id: placard_3
  text: '3.422'
  text_confidence: 1.0
  position: [16.7253, 15.961, 1.5037]
  normal: [0.0609, -0.9867, 0.1507]
  orientation: [0.651334, 0.020091, 0.023386, 0.758164]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2458.8
  last_seen: 2458.8
  observations:
  - text: '3.422'
    confidence: 0.95
    position: [16.7253, 15.961, 1.5037]
    normal: [0.0609, -0.9867, 0.1507]
    stamp: 2458.8
    reprojection_error_px: 0.304
- id: placard_4
  text: '3.426'
  text_confidence: 0.0
  position: [25.4664, 14.6078, 1.5071]
  normal: [-0.2252, 0.9121, -0.3425]
  orientation: [-0.098899, 0.813312, 0.569169, -0.069211]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2596.1
  last_seen: 2596.1
  observations:
  - text: '3.426'
    confidence: 0.0
    position: [25.4664, 14.6078, 1.5071]
    normal: [-0.2252, 0.9121, -0.3425]
    stamp: 2596.1
    reprojection_error_px: 0.28
- id: placard_5
  text: 3.414B
  text_confidence: 1.0
  position: [24.1748, 14.627, 1.5043]
  normal: [-0.0292, 0.9883, 0.15]
  orientation: [-0.009631, 0.651839, 0.758213, -0.011203]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2605.9
  last_seen: 2605.9
  observations:
  - text: 3.414B
    confidence: 0.89
    position: [24.1748, 14.627, 1.5043]
    normal: [-0.0292, 0.9883, 0.15]
    stamp: 2605.9
    reprojection_error_px: 0.125
- id: placard_6
  text: 3.414A
  text_confidence: 0.0
  position: [7.6499, 14.615, 1.509]
  normal: [0.1604, 0.9811, 0.1084]
  orientation: [0.054052, 0.665502, 0.741993, 0.060264]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2913.3
  last_seen: 2913.3
  observations:
  - text: 3.414A
    confidence: 0.0
    position: [7.6499, 14.615, 1.509]
    normal: [0.1604, 0.9811, 0.1084]
    stamp: 2913.3
    reprojection_error_px: 0.16
- id: placard_7
  text: '3.412'
  text_confidence: 1.0
  position: [4.34, 14.6195, 1.5086]
  normal: [0.0308, 0.9995, 0.0073]
  orientation: [0.010865, 0.704423, 0.709613, 0.010945]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3089.5
  last_seen: 3089.5
  observations:
  - text: '3.412'
    confidence: 0.96
    position: [4.34, 14.6195, 1.5086]
    normal: [0.0308, 0.9995, 0.0073]
    stamp: 3089.5
    reprojection_error_px: 0.017
- id: placard_8
  text: '3.416'
  text_confidence: 0.0
  position: [6.5328, 15.894, 1.4903]
  normal: [0.0526, -0.9613, 0.2705]
  orientation: [0.603717, 0.016501, 0.021777, 0.796731]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3139.8
  last_seen: 3139.8
  observations:
  - text: '3.416'
    confidence: 0.0
    position: [6.5328, 15.894, 1.4903]
    normal: [0.0526, -0.9613, 0.2705]
    stamp: 3139.8
    reprojection_error_px: 0.212
- id: placard_9
  text: 3.414A
  text_confidence: 1.0
  position: [6.7707, 8.8285, 1.5077]
  normal: [0.0496, -0.9925, 0.1118]
  orientation: [0.666197, 0.016644, 0.018622, 0.745358]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3298.9
  last_seen: 3298.9
  observations:
  - text: 3.414A
    confidence: 0.9
    position: [6.7707, 8.8285, 1.5077]
    normal: [0.0496, -0.9925, 0.1118]
    stamp: 3298.9
    reprojection_error_px: 0.144
- id: placard_10
  text: '3.508'
  text_confidence: 1.0
  position: [6.523, 7.428, 1.5066]
  normal: [0.0186, 0.9912, 0.131]
  orientation: [0.006169, 0.659148, 0.751955, 0.007038]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3307.1
  last_seen: 3307.1
  observations:
  - text: '3.508'
    confidence: 0.96
    position: [6.523, 7.428, 1.5066]
    normal: [0.0186, 0.9912, 0.131]
    stamp: 3307.1
    reprojection_error_px: 0.2
- id: placard_11
  text: '3.510'
  text_confidence: 1.0
  position: [9.123, 7.426, 1.5069]
  normal: [0.0333, 0.9913, 0.1271]
  orientation: [0.011085, 0.660546, 0.750598, 0.012597]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3668.3
  last_seen: 3668.3
  observations:
  - text: '3.510'
    confidence: 0.95
    position: [9.123, 7.426, 1.5069]
    normal: [0.0333, 0.9913, 0.1271]
    stamp: 3668.3
    reprojection_error_px: 0.167
- id: placard_12
  text: 3.516A
  text_confidence: 1.0
  position: [19.3993, 3.6833, 1.5093]
  normal: [0.9941, -0.0598, 0.0907]
  orientation: [0.490902, 0.462239, 0.506251, 0.537644]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3927.4
  last_seen: 3927.4
  observations:
  - text: 3.516A
    confidence: 0.91
    position: [19.3993, 3.6833, 1.5093]
    normal: [0.9941, -0.0598, 0.0907]
    stamp: 3927.4
    reprojection_error_px: 0.068
- id: placard_13
  text: '3.432'
  text_confidence: 1.0
  position: [32.0918, 16.0076, 1.5169]
  normal: [0.0511, -0.9983, 0.0291]
  orientation: [0.696524, 0.017818, 0.018344, 0.717078]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4235.9
  last_seen: 4235.9
  observations:
  - text: '3.432'
    confidence: 0.95
    position: [32.0918, 16.0076, 1.5169]
    normal: [0.0511, -0.9983, 0.0291]
    stamp: 4235.9
    reprojection_error_px: 0.04
- id: placard_14
  text: '3.430'
  text_confidence: 1.0
  position: [29.4867, 15.9892, 1.5107]
  normal: [-0.0995, -0.9899, 0.1011]
  orientation: [0.669574, -0.033578, -0.037162, 0.741055]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4273.5
  last_seen: 4273.5
  observations:
  - text: '3.430'
    confidence: 0.96
    position: [29.4867, 15.9892, 1.5107]
    normal: [-0.0995, -0.9899, 0.1011]
    stamp: 4273.5
    reprojection_error_px: 0.2
- id: placard_15
  text: '3.428'
  text_confidence: 1.0
  position: [28.1841, 14.6146, 1.5105]
  normal: [-0.0698, 0.9925, 0.1008]
  orientation: [-0.02353, 0.670102, 0.741439, -0.026035]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4289.2
  last_seen: 4289.2
  observations:
  - text: '3.428'
    confidence: 0.96
    position: [28.1841, 14.6146, 1.5105]
    normal: [-0.0698, 0.9925, 0.1008]
    stamp: 4289.2
    reprojection_error_px: 0.231
- id: placard_16
  text: 3.436A
  text_confidence: 1.0
  position: [34.7571, 14.8838, 1.5076]
  normal: [0.9845, -0.111, 0.1356]
  orientation: [0.490207, 0.438051, 0.502096, 0.561878]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4730.3
  last_seen: 4730.3
  observations:
  - text: 3.436A
    confidence: 0.92
    position: [34.7571, 14.8838, 1.5076]
    normal: [0.9845, -0.111, 0.1356]
    stamp: 4730.3
    reprojection_error_px: 0.087
- id: placard_17
  text: '3.404'
  text_confidence: 0.0
  position: [-6.3507, 16.0483, 1.5176]
  normal: [-0.1503, -0.9879, -0.0375]
  orientation: [0.718193, -0.054335, -0.052334, 0.691743]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4954.9
  last_seen: 4954.9
  observations:
  - text: '3.404'
    confidence: 0.0
    position: [-6.3507, 16.0483, 1.5176]
    normal: [-0.1503, -0.9879, -0.0375]
    stamp: 4954.9
    reprojection_error_px: 0.112
- id: placard_18
  text: '3.502'
  text_confidence: 1.0
  position: [-4.9657, 7.4057, 1.5085]
  normal: [-0.0862, 0.991, 0.1019]
  orientation: [-0.029073, 0.669481, 0.741561, -0.032204]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5138.0
  last_seen: 5138.0
  observations:
  - text: '3.502'
    confidence: 0.96
    position: [-4.9657, 7.4057, 1.5085]
    normal: [-0.0862, 0.991, 0.1019]
    stamp: 5138.0
    reprojection_error_px: 0.179
