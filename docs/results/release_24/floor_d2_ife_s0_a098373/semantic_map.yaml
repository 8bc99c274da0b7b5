format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '1.405'
  text_confidence: 1.0
  position: [36.0431, 5.9588, 1.499]
  normal: [-0.194, 0.981, 0.0]
  orientation: [-0.06891, 0.703741, 0.703741, -0.06891]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 20.2
  last_seen: 20.2
  observations:
  - text: '1.405'
    confidence: 0.72
    position: [36.0431, 5.9588, 1.499]
    normal: [-0.194, 0.981, 0.0]
    stamp: 20.2
    reprojection_error_px: 1.669
- id: placard_1
  text: '1.406'
  text_confidence: 1.0
  position: [34.1873, 8.123, 1.4996]
  normal: [0.1956, -0.9807, 0.0]
  orientation: [0.703683, 0.069495, 0.069495, 0.703683]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 93.4
  last_seen: 93.4
  observations:
  - text: '1.406'
    confidence: 0.96
    position: [34.1873, 8.123, 1.4996]
    normal: [0.1956, -0.9807, 0.0]
    stamp: 93.4
    reprojection_error_px: 1.172
- id: placard_2
  text: '1.404'
  text_confidence: 1.0
  position: [31.7821, 7.6556, 1.4994]
  normal: [0.1945, -0.9809, 0.0]
  orientation: [0.703722, 0.069102, 0.069102, 0.703722]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 105.7
  last_seen: 105.7
  observations:
  - text: '1.404'
    confidence: 0.69
    position: [31.7821, 7.6556, 1.4994]
    normal: [0.1945, -0.9809, 0.0]
    stamp: 105.7
    reprojection_error_px: 1.677
- id: placard_3
  text: 1.403B
  text_confidence: 1.0
  position: [27.0192, 4.1672, 1.5002]
  normal: [-0.1948, 0.9808, 0.0]
  orientation: [-0.06921, 0.703712, 0.703712, -0.06921]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 201.0
  last_seen: 201.0
  observations:
  - text: 1.403B
    confidence: 0.92
    position: [27.0192, 4.1672, 1.5002]
    normal: [-0.1948, 0.9808, 0.0]
    stamp: 201.0
    reprojection_error_px: 0.251
- id: placard_4
  text: '1.402'
  text_confidence: 1.0
  position: [27.8576, 6.8814, 1.4989]
  normal: [0.1951, -0.9808, 0.0]
  orientation: [0.703701, 0.069315, 0.069315, 0.703701]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 212.2
  last_seen: 212.2
  observations:
  - text: '1.402'
    confidence: 0.96
    position: [27.8576, 6.8814, 1.4989]
    normal: [0.1951, -0.9808, 0.0]
    stamp: 212.2
    reprojection_error_px: 0.82
- id: placard_5
  text: '1.402'
  text_confidence: 1.0
  position: [22.1677, 5.7568, 1.4987]
  normal: [0.195, -0.9808, 0.0]
  orientation: [0.703706, 0.069265, 0.069265, 0.703706]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 267.2
  last_seen: 267.2
  observations:
  - text: '1.402'
    confidence: 0.96
    position: [22.1677, 5.7568, 1.4987]
    normal: [0.195, -0.9808, 0.0]
    stamp: 267.2
    reprojection_error_px: 0.103
- id: placard_6
  text: 1.403B
  text_confidence: 1.0
  position: [22.2131, 3.2129, 1.4999]
  normal: [-0.1962, 0.9806, 0.0]
  orientation: [-0.069702, 0.703663, 0.703663, -0.069702]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 278.7
  last_seen: 278.7
  observations:
  - text: 1.403B
    confidence: 0.92
    position: [22.2131, 3.2129, 1.4999]
    normal: [-0.1962, 0.9806, 0.0]
    stamp: 278.7
    reprojection_error_px: 0.711
- id: placard_7
  text: 1.401B
  text_confidence: 1.0
  position: [18.6359, 2.4873, 1.5002]
  normal: [-0.1948, 0.9808, 0.0]
  orientation: [-0.069202, 0.703712, 0.703712, -0.069202]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 342.7
  last_seen: 342.7
  observations:
  - text: 1.401B
    confidence: 0.91
    position: [18.6359, 2.4873, 1.5002]
    normal: [-0.1948, 0.9808, 0.0]
    stamp: 342.7
    reprojection_error_px: 0.242
- id: placard_8
  text: '1.424'
  text_confidence: 1.0
  position: [15.5274, 3.8224, 1.5]
  normal: [0.9809, 0.1947, 0.0]
  orientation: [0.4487, 0.546505, 0.546505, 0.4487]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 439.2
  last_seen: 439.2
  observations:
  - text: '1.424'
    confidence: 0.93
    position: [15.5274, 3.8224, 1.5]
    normal: [0.9809, 0.1947, 0.0]
    stamp: 439.2
    reprojection_error_px: 0.418
- id: placard_9
  text: 1.501B
  text_confidence: 1.0
  position: [14.7791, 8.8227, 1.4983]
  normal: [0.9804, 0.1969, 0.0]
  orientation: [0.448073, 0.54702, 0.54702, 0.448073]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 462.9
  last_seen: 7646.2
  observations:
  - text: 1.501B
    confidence: 0.92
    position: [14.7791, 8.8225, 1.4983]
    normal: [0.9804, 0.1969, 0.0]
    stamp: 462.9
    reprojection_error_px: 0.108
  - text: 1.501B
    confidence: 0.0
    position: [14.7784, 8.8257, 1.4983]
    normal: [0.9804, 0.1972, 0.0]
    stamp: 7646.2
    reprojection_error_px: 1.029
- id: placard_10
  text: 1.502B
  text_confidence: 1.0
  position: [15.5955, 15.0011, 1.5003]
  normal: [-0.981, -0.1941, 0.0]
  orientation: [0.546372, -0.448862, -0.448862, 0.546372]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 548.5
  last_seen: 548.5
  observations:
  - text: 1.502B
    confidence: 0.91
    position: [15.5955, 15.0011, 1.5003]
    normal: [-0.981, -0.1941, 0.0]
    stamp: 548.5
    reprojection_error_px: 0.28
- id: placard_11
  text: 1.501B
  text_confidence: 1.0
  position: [13.7229, 14.424, 1.4984]
  normal: [0.9808, 0.1949, 0.0]
  orientation: [0.448642, 0.546553, 0.546553, 0.448642]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 666.4
  last_seen: 666.4
  observations:
  - text: 1.501B
    confidence: 0.89
    position: [13.7229, 14.424, 1.4984]
    normal: [0.9808, 0.1949, 0.0]
    stamp: 666.4
    reprojection_error_px: 0.227
- id: placard_12
  text: '1.503'
  text_confidence: 1.0
  position: [12.3207, 21.2291, 1.4982]
  normal: [0.981, 0.194, 0.0]
  orientation: [0.448884, 0.546354, 0.546354, 0.448884]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 906.1
  last_seen: 906.1
  observations:
  - text: '1.503'
    confidence: 0.96
    position: [12.3207, 21.2291, 1.4982]
    normal: [0.981, 0.194, 0.0]
    stamp: 906.1
    reprojection_error_px: 0.293
- id: placard_13
  text: '1.505'
  text_confidence: 1.0
  position: [10.0767, 32.9161, 1.4997]
  normal: [0.9807, 0.1957, 0.0]
  orientation: [0.448426, 0.546731, 0.546731, 0.448426]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1306.3
  last_seen: 1306.3
  observations:
  - text: '1.505'
    confidence: 0.96
    position: [10.0767, 32.9161, 1.4997]
    normal: [0.9807, 0.1957, 0.0]
    stamp: 1306.3
    reprojection_error_px: 0.757
- id: placard_14
  text: '1.504'
  text_confidence: 1.0
  position: [10.844, 38.9827, 1.4987]
  normal: [-0.9808, -0.1951, 0.0]
  orientation: [0.546595, -0.448591, -0.448591, 0.546595]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1524.7
  last_seen: 1524.7
  observations:
  - text: '1.504'
    confidence: 0.96
    position: [10.844, 38.9827, 1.4987]
    normal: [-0.9808, -0.1951, 0.0]
    stamp: 1524.7
    reprojection_error_px: 0.798
- id: placard_15
  text: '1.507'
  text_confidence: 1.0
  position: [7.6657, 44.6736, 1.4982]
  normal: [0.9813, 0.1927, 0.0]
  orientation: [0.449261, 0.546044, 0.546044, 0.449261]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1548.2
  last_seen: 1548.2
  observations:
  - text: '1.507'
    confidence: 0.96
    position: [7.6657, 44.6736, 1.4982]
    normal: [0.9813, 0.1927, 0.0]
    stamp: 1548.2
    reprojection_error_px: 0.319
- id: placard_16
  text: '1.507'
  text_confidence: 1.0
  position: [6.2098, 51.98, 1.4986]
  normal: [0.981, 0.1941, 0.0]
  orientation: [0.448869, 0.546367, 0.546367, 0.448869]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1864.6
  last_seen: 1864.6
  observations:
  - text: '1.507'
    confidence: 0.96
    position: [6.2098, 51.98, 1.4986]
    normal: [0.981, 0.1941, 0.0]
    stamp: 1864.6
    reprojection_error_px: 0.569
- id: placard_17
  text: '1.509'
  text_confidence: 1.0
  position: [5.4258, 55.9533, 1.4982]
  normal: [0.9808, 0.1951, 0.0]
  orientation: [0.448582, 0.546603, 0.546603, 0.448582]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1905.3
  last_seen: 1905.3
  observations:
  - text: '1.509'
    confidence: 0.95
    position: [5.4258, 55.9533, 1.4982]
    normal: [0.9808, 0.1951, 0.0]
    stamp: 1905.3
    reprojection_error_px: 0.125
- id: placard_18
  text: '1.511'
  text_confidence: 1.0
  position: [4.7199, 59.4835, 1.4986]
  normal: [0.9809, 0.1947, 0.0]
  orientation: [0.4487, 0.546505, 0.546505, 0.4487]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1993.1
  last_seen: 1993.1
  observations:
  - text: '1.511'
    confidence: 0.94
    position: [4.7199, 59.4835, 1.4986]
    normal: [0.9809, 0.1947, 0.0]
    stamp: 1993.1
    reprojection_error_px: 0.527
- id: placard_19
  text: '1.506'
  text_confidence: 1.0
  position: [6.2087, 62.2249, 1.4987]
  normal: [-0.9808, -0.1951, 0.0]
  orientation: [0.546605, -0.448579, -0.448579, 0.546605]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2159.0
  last_seen: 2159.0
  observations:
  - text: '1.506'
    confidence: 0.95
    position: [6.2087, 62.2249, 1.4987]
    normal: [-0.9808, -0.1951, 0.0]
    stamp: 2159.0
    reprojection_error_px: 0.069
- id: placard_20
  text: '1.508'
  text_confidence: 0.0
  position: [5.3379, 64.856, 1.4995]
  normal: [0.2002, -0.9797, 0.0]
  orientation: [0.703517, 0.07116, 0.07116, 0.703517]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2166.7
  last_seen: 2166.7
  observations:
  - text: '1.508'
    confidence: 0.0
    position: [5.3379, 64.856, 1.4995]
    normal: [0.2002, -0.9797, 0.0]
    stamp: 2166.7
    reprojection_error_px: 0.495
- id: placard_21
  text: '1.511'
  text_confidence: 1.0
  position: [4.17, 62.2279, 1.499]
  normal: [0.9806, 0.196, 0.0]
  orientation: [0.44832, 0.546817, 0.546817, 0.44832]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2215.1
  last_seen: 2215.1
  observations:
  - text: '1.511'
    confidence: 0.95
    position: [4.17, 62.2279, 1.499]
    normal: [0.9806, 0.196, 0.0]
    stamp: 2215.1
    reprojection_error_px: 0.666
- id: placard_22
  text: '1.504'
  text_confidence: 1.0
  position: [11.8664, 33.7311, 1.4982]
  normal: [-0.981, -0.1939, 0.0]
  orientation: [0.546326, -0.448918, -0.448918, 0.546326]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2603.8
  last_seen: 2603.8
  observations:
  - text: '1.504'
    confidence: 0.95
    position: [11.8664, 33.7311, 1.4982]
    normal: [-0.981, -0.1939, 0.0]
    stamp: 2603.8
    reprojection_error_px: 0.132
- id: placard_23
  text: '1.408'
  text_confidence: 1.0
  position: [40.3645, 9.3597, 1.4985]
  normal: [0.1947, -0.9809, 0.0]
  orientation: [0.703716, 0.069164, 0.069164, 0.703716]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3747.0
  last_seen: 3747.0
  observations:
  - text: '1.408'
    confidence: 0.95
    position: [40.3645, 9.3597, 1.4985]
    normal: [0.1947, -0.9809, 0.0]
    stamp: 3747.0
    reprojection_error_px: 0.339
- id: placard_24
  text: 1.407A
  text_confidence: 1.0
  position: [40.8493, 6.9132, 1.4986]
  normal: [-0.1945, 0.9809, 0.0]
  orientation: [-0.069086, 0.703724, 0.703724, -0.069086]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3787.0
  last_seen: 3787.0
  observations:
  - text: 1.407A
    confidence: 0.9
    position: [40.8493, 6.9132, 1.4986]
    normal: [-0.1945, 0.9809, 0.0]
    stamp: 3787.0
    reprojection_error_px: 0.272
- id: placard_25
  text: '1.410'
  text_confidence: 1.0
  position: [47.142, 10.6546, 1.499]
  normal: [0.1961, -0.9806, 0.0]
  orientation: [0.703666, 0.069676, 0.069676, 0.703666]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3878.4
  last_seen: 3878.4
  observations:
  - text: '1.410'
    confidence: 0.96
    position: [47.142, 10.6546, 1.499]
    normal: [0.1961, -0.9806, 0.0]
    stamp: 3878.4
    reprojection_error_px: 1.11
- id: placard_26
  text: '1.409'
  text_confidence: 1.0
  position: [44.2324, 7.59, 1.4986]
  normal: [-0.1956, 0.9807, 0.0]
  orientation: [-0.069479, 0.703685, 0.703685, -0.069479]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4061.9
  last_seen: 4061.9
  observations:
  - text: '1.409'
    confidence: 0.96
    position: [44.2324, 7.59, 1.4986]
    normal: [-0.1956, 0.9807, 0.0]
    stamp: 4061.9
    reprojection_error_px: 0.096
- id: placard_27
  text: '1.411'
  text_confidence: 1.0
  position: [52.3181, 9.2414, 1.4996]
  normal: [-0.1941, 0.981, 0.0]
  orientation: [-0.068965, 0.703736, 0.703736, -0.068965]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4177.9
  last_seen: 4177.9
  observations:
  - text: '1.411'
    confidence: 0.96
    position: [52.3181, 9.2414, 1.4996]
    normal: [-0.1941, 0.981, 0.0]
    stamp: 4177.9
    reprojection_error_px: 1.512
- id: placard_28
  text: 1.412A
  text_confidence: 1.0
  position: [56.4484, 12.5583, 1.5002]
  normal: [0.1957, -0.9807, 0.0]
  orientation: [0.703681, 0.069524, 0.069524, 0.703681]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4267.5
  last_seen: 4267.5
  observations:
  - text: 1.412A
    confidence: 0.91
    position: [56.4484, 12.5583, 1.5002]
    normal: [0.1957, -0.9807, 0.0]
    stamp: 4267.5
    reprojection_error_px: 0.19
- id: placard_29
  text: 1.412A
  text_confidence: 1.0
  position: [61.6098, 13.5271, 1.5001]
  normal: [0.1953, -0.9807, 0.0]
  orientation: [0.703694, 0.069391, 0.069391, 0.703694]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4288.9
  last_seen: 4288.9
  observations:
  - text: 1.412A
    confidence: 0.91
    position: [61.6098, 13.5271, 1.5001]
    normal: [0.1953, -0.9807, 0.0]
    stamp: 4288.9
    reprojection_error_px: 0.291
- id: placard_30
  text: 1.414C
  text_confidence: 1.0
  position: [66.4727, 14.4519, 1.5001]
  normal: [0.1947, -0.9809, 0.0]
  orientation: [0.703717, 0.069159, 0.069159, 0.703717]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4416.5
  last_seen: 4416.5
  observations:
  - text: 1.414C
    confidence: 0.81
    position: [66.4727, 14.4519, 1.5001]
    normal: [0.1947, -0.9809, 0.0]
    stamp: 4416.5
    reprojection_error_px: 0.249
- id: placard_31
  text: '1.416'
  text_confidence: 1.0
  position: [75.281, 16.3028, 1.5003]
  normal: [0.1943, -0.9809, 0.0]
  orientation: [0.70373, 0.069022, 0.069022, 0.70373]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4553.1
  last_seen: 4553.1
  observations:
  - text: '1.416'
    confidence: 0.95
    position: [75.281, 16.3028, 1.5003]
    normal: [0.1943, -0.9809, 0.0]
    stamp: 4553.1
    reprojection_error_px: 0.248
- id: placard_32
  text: 1.413B
  text_confidence: 1.0
  position: [75.5243, 13.788, 1.4992]
  normal: [-0.1969, 0.9804, 0.0]
  orientation: [-0.069945, 0.703639, 0.703639, -0.069945]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4615.8
  last_seen: 4615.8
  observations:
  - text: 1.413B
    confidence: 0.9
    position: [75.5243, 13.788, 1.4992]
    normal: [-0.1969, 0.9804, 0.0]
    stamp: 4615.8
    reprojection_error_px: 1.515
- id: placard_33
  text: '1.418'
  text_confidence: 1.0
  position: [79.4014, 17.116, 1.4984]
  normal: [0.1946, -0.9809, 0.0]
  orientation: [0.703721, 0.069119, 0.069119, 0.703721]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5038.5
  last_seen: 5038.5
  observations:
  - text: '1.418'
    confidence: 0.95
    position: [79.4014, 17.116, 1.4984]
    normal: [0.1946, -0.9809, 0.0]
    stamp: 5038.5
    reprojection_error_px: 0.137
- id: placard_34
  text: '1.418'
  text_confidence: 1.0
  position: [86.4733, 18.4692, 1.4986]
  normal: [0.1943, -0.9809, 0.0]
  orientation: [0.70373, 0.069027, 0.069027, 0.70373]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5416.3
  last_seen: 5416.3
  observations:
  - text: '1.418'
    confidence: 0.96
    position: [86.4733, 18.4692, 1.4986]
    normal: [0.1943, -0.9809, 0.0]
    stamp: 5416.3
    reprojection_error_px: 0.364
- id: placard_35
  text: '1.420'
  text_confidence: 1.0
  position: [90.1917, 19.2533, 1.4988]
  normal: [0.1944, -0.9809, 0.0]
  orientation: [0.703725, 0.069071, 0.069071, 0.703725]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5465.6
  last_seen: 5465.6
  observations:
  - text: '1.420'
    confidence: 0.63
    position: [90.1917, 19.2533, 1.4988]
    normal: [0.1944, -0.9809, 0.0]
    stamp: 5465.6
    reprojection_error_px: 1.14
- id: placard_36
  text: '1.415'
  text_confidence: 1.0
  position: [91.0679, 16.8897, 1.5]
  normal: [-0.195, 0.9808, 0.0]
  orientation: [-0.069281, 0.703705, 0.703705, -0.069281]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5475.5
  last_seen: 5475.5
  observations:
  - text: '1.415'
    confidence: 0.95
    position: [91.0679, 16.8897, 1.5]
    normal: [-0.195, 0.9808, 0.0]
    stamp: 5475.5
    reprojection_error_px: 0.699
- id: placard_37
  text: '1.422'
  text_confidence: 0.0
  position: [92.6942, 19.7556, 1.4981]
  normal: [0.2009, -0.9796, 0.0]
  orientation: [0.703492, 0.071404, 0.071404, 0.703492]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5569.3
  last_seen: 5569.3
  observations:
  - text: '1.422'
    confidence: 0.0
    position: [92.6942, 19.7556, 1.4981]
    normal: [0.2009, -0.9796, 0.0]
    stamp: 5569.3
    reprojection_error_px: 0.028
- id: placard_38
  text: '1.417'
  text_confidence: 1.0
  position: [96.3664, 17.9367, 1.4992]
  normal: [-0.1951, 0.9808, 0.0]
  orientation: [-0.06932, 0.703701, 0.703701, -0.06932]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5785.5
  last_seen: 5785.5
  observations:
  - text: '1.417'
    confidence: 0.85
    position: [96.3664, 17.9367, 1.4992]
    normal: [-0.1951, 0.9808, 0.0]
    stamp: 5785.5
    reprojection_error_px: 1.54
- id: placard_39
  text: '1.409'
  text_confidence: 1.0
  position: [50.7069, 8.8756, 1.4995]
  normal: [-0.1956, 0.9807, 0.0]
  orientation: [-0.0695, 0.703683, 0.703683, -0.0695]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6354.7
  last_seen: 6354.7
  observations:
  - text: '1.409'
    confidence: 0.62
    position: [50.7069, 8.8756, 1.4995]
    normal: [-0.1956, 0.9807, 0.0]
    stamp: 6354.7
    reprojection_error_px: 1.613
- id: placard_40
  text: '1.426'
  text_confidence: 1.0
  position: [97.3573, 18.6932, 1.4984]
  normal: [-0.9811, -0.1933, 0.0]
  orientation: [0.546192, -0.449082, -0.449082, 0.546192]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 7294.1
  last_seen: 7294.1
  observations:
  - text: '1.426'
    confidence: 0.95
    position: [97.3573, 18.6932, 1.4984]
    normal: [-0.9811, -0.1933, 0.0]
    stamp: 7294.1
    reprojection_error_px: 0.2
