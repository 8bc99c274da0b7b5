format_version: 1
frame_id: map
placards:
- id: placard_0
  text: 3.414B
  text_confidence: 1.0
  position: [24.1872, 14.6154, 1.5069]
  normal: [-0.1279, 0.9835, 0.128]
  orientation: [-0.042673, 0.65893, 0.749423, -0.048533]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2379.9
  last_seen: 2379.9
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [24.1872, 14.6154, 1.5069]
    normal: [-0.1279, 0.9835, 0.128]
    stamp: 2379.9
    reprojection_error_px: 0.195
- id: placard_1
  text: '3.426'
  text_confidence: 0.0
  position: [25.4617, 14.6016, 1.5083]
  normal: [-0.4672, 0.8531, -0.2322]
  orientation: [-0.194573, 0.760411, 0.60027, -0.153597]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2390.6
  last_seen: 2390.6
  observations:
  - text: '3.426'
    confidence: 0.0
    position: [25.4617, 14.6016, 1.5083]
    normal: [-0.4672, 0.8531, -0.2322]
    stamp: 2390.6
    reprojection_error_px: 0.255
- id: placard_2
  text: '3.430'
  text_confidence: 1.0
  position: [29.4805, 15.9794, 1.509]
  normal: [-0.056, -0.9926, 0.1079]
  orientation: [0.667592, -0.018828, -0.020982, 0.743994]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2537.2
  last_seen: 2537.2
  observations:
  - text: '3.430'
    confidence: 0.95
    position: [29.4805, 15.9794, 1.509]
    normal: [-0.056, -0.9926, 0.1079]
    stamp: 2537.2
    reprojection_error_px: 0.196
- id: placard_3
  text: '3.428'
  text_confidence: 1.0
  position: [28.1981, 14.567, 1.5234]
  normal: [0.0908, 0.9944, -0.0539]
  orientation: [0.033024, 0.725162, 0.687074, 0.031289]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2553.2
  last_seen: 2553.2
  observations:
  - text: '3.428'
    confidence: 0.96
    position: [28.1981, 14.567, 1.5234]
    normal: [0.0908, 0.9944, -0.0539]
    stamp: 2553.2
    reprojection_error_px: 0.069
- id: placard_4
  text: 3.516B
  text_confidence: 1.0
  position: [25.6868, 7.1512, 1.5093]
  normal: [-0.0761, -0.9924, 0.0962]
  orientation: [0.671743, -0.025717, -0.028322, 0.739796]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2692.3
  last_seen: 2692.3
  observations:
  - text: 3.516B
    confidence: 0.91
    position: [25.6868, 7.1512, 1.5093]
    normal: [-0.0761, -0.9924, 0.0962]
    stamp: 2692.3
    reprojection_error_px: 0.091
- id: placard_5
  text: 3.414A
  text_confidence: 1.0
  position: [12.7288, 13.3006, 1.513]
  normal: [0.9955, -0.0826, 0.0457]
  orientation: [0.508243, 0.467821, 0.489695, 0.532007]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3261.4
  last_seen: 3261.4
  observations:
  - text: 3.414A
    confidence: 0.88
    position: [12.7288, 13.3006, 1.513]
    normal: [0.9955, -0.0826, 0.0457]
    stamp: 3261.4
    reprojection_error_px: 0.142
- id: placard_6
  text: '3.512'
  text_confidence: 0.0
  position: [14.1671, 7.4742, 1.4956]
  normal: [-0.078, 0.9676, 0.24]
  orientation: [-0.024775, 0.615962, 0.78675, -0.031645]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3408.1
  last_seen: 3408.1
  observations:
  - text: '3.512'
    confidence: 0.0
    position: [14.1671, 7.4742, 1.4956]
    normal: [-0.078, 0.9676, 0.24]
    stamp: 3408.1
    reprojection_error_px: 0.172
- id: placard_7
  text: '3.510'
  text_confidence: 1.0
  position: [9.1098, 7.4123, 1.5112]
  normal: [0.1025, 0.9908, 0.0881]
  orientation: [0.034792, 0.674349, 0.736613, 0.038004]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3459.1
  last_seen: 3459.1
  observations:
  - text: '3.510'
    confidence: 0.96
    position: [9.1098, 7.4123, 1.5112]
    normal: [0.1025, 0.9908, 0.0881]
    stamp: 3459.1
    reprojection_error_px: 0.223
- id: placard_8
  text: 3.414A
  text_confidence: 0.0
  position: [6.7818, 8.7968, 1.4996]
  normal: [0.1563, -0.9667, 0.2028]
  orientation: [0.629301, 0.050558, 0.062105, 0.773024]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3487.4
  last_seen: 3487.4
  observations:
  - text: 3.414A
    confidence: 0.0
    position: [6.7818, 8.7968, 1.4996]
    normal: [0.1563, -0.9667, 0.2028]
    stamp: 3487.4
    reprojection_error_px: 0.249
- id: placard_9
  text: 3.414A
  text_confidence: 1.0
  position: [7.657, 14.5668, 1.5106]
  normal: [0.2314, 0.9724, -0.0315]
  orientation: [0.083697, 0.713247, 0.691155, 0.081105]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 4157.3
  last_seen: 6148.5
  observations:
  - text: 3.414A
    confidence: 0.72
    position: [7.6211, 14.5143, 1.5114]
    normal: [0.5711, 0.7984, -0.1908]
    stamp: 4157.3
    reprojection_error_px: 0.054
  - text: 3.414A
    confidence: 0.9
    position: [7.6857, 14.6088, 1.5099]
    normal: [-0.0686, 0.9926, 0.0999]
    stamp: 6148.5
    reprojection_error_px: 0.151
- id: placard_10
  text: '3.404'
  text_confidence: 0.0
  position: [-6.3211, 15.9171, 1.4943]
  normal: [-0.0004, -0.9714, 0.2376]
  orientation: [0.617396, -0.000117, -0.000149, 0.786653]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4534.1
  last_seen: 4534.1
  observations:
  - text: '3.404'
    confidence: 0.0
    position: [-6.3211, 15.9171, 1.4943]
    normal: [-0.0004, -0.9714, 0.2376]
    stamp: 4534.1
    reprojection_error_px: 0.179
- id: placard_11
  text: '3.502'
  text_confidence: 0.0
  position: [-4.9726, 7.4487, 1.5005]
  normal: [-0.1508, 0.9717, 0.182]
  orientation: [-0.049176, 0.637634, 0.766493, -0.059114]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 4836.5
  last_seen: 4845.0
  observations:
  - text: '3.502'
    confidence: 0.0
    position: [-4.9616, 7.4275, 1.5044]
    normal: [-0.2003, 0.9706, 0.1336]
    stamp: 4836.5
    reprojection_error_px: 0.089
  - text: '3.502'
    confidence: 0.0
    position: [-4.9837, 7.47, 1.4967]
    normal: [-0.1005, 0.9681, 0.2296]
    stamp: 4845.0
    reprojection_error_px: 0.328
- id: placard_12
  text: '3.808'
  text_confidence: 1.0
  position: [6.5229, 7.5161, 1.4956]
  normal: [0.3794, 0.9219, -0.079]
  orientation: [0.142461, 0.720557, 0.665717, 0.131618]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5141.2
  last_seen: 5141.2
  observations:
  - text: '3.808'
    confidence: 0.54
    position: [6.5229, 7.5161, 1.4956]
    normal: [0.3794, 0.9219, -0.079]
    stamp: 5141.2
    reprojection_error_px: 0.028
- id: placard_13
  text: 3.516A
  text_confidence: 1.0
  position: [19.4758, 3.6755, 1.4957]
  normal: [0.9685, 0.0468, 0.2444]
  orientation: [0.42399, 0.444983, 0.571082, 0.54414]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 5387.4
  last_seen: 5395.7
  observations:
  - text: 3.516A
    confidence: 0.91
    position: [19.4779, 3.6756, 1.4953]
    normal: [0.9671, 0.0584, 0.2477]
    stamp: 5387.4
    reprojection_error_px: 0.252
  - text: 3.516A
    confidence: 0.0
    position: [19.4386, 3.6735, 1.5024]
    normal: [0.9702, -0.1643, 0.1781]
    stamp: 5395.7
    reprojection_error_px: 0.133
- id: placard_14
  text: '3.432'
  text_confidence: 0.0
  position: [32.111, 15.9905, 1.5072]
  normal: [0.6928, -0.6033, -0.3952]
  orientation: [0.760161, 0.34602, 0.227832, 0.500517]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5632.0
  last_seen: 5632.0
  observations:
  - text: '3.432'
    confidence: 0.0
    position: [32.111, 15.9905, 1.5072]
    normal: [0.6928, -0.6033, -0.3952]
    stamp: 5632.0
    reprojection_error_px: 0.199
- id: placard_15
  text: 3.436A
  text_confidence: 0.0
  position: [34.8647, 14.8741, 1.4893]
  normal: [0.9544, -0.0589, 0.2925]
  orientation: [0.433315, 0.407388, 0.550658, 0.585703]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6003.2
  last_seen: 6003.2
  observations:
  - text: 3.436A
    confidence: 0.0
    position: [34.8647, 14.8741, 1.4893]
    normal: [0.9544, -0.0589, 0.2925]
    stamp: 6003.2
    reprojection_error_px: 0.197
