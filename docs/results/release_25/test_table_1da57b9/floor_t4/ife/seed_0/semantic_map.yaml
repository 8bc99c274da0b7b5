format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '1.809'
  text_confidence: 1.0
  position: [8.3523, 41.3332, 1.4986]
  normal: [0.9912, 0.1324, 0.0]
  orientation: [0.465719, 0.532077, 0.532077, 0.465719]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 14.6
  last_seen: 14.6
  observations:
  - text: '1.809'
    confidence: 0.96
    position: [8.3523, 41.3332, 1.4986]
    normal: [0.9912, 0.1324, 0.0]
    stamp: 14.6
    reprojection_error_px: 0.275
- id: placard_1
  text: '1.804'
  text_confidence: 1.0
  position: [11.1771, 39.2876, 1.4998]
  normal: [-0.9911, -0.1329, 0.0]
  orientation: [0.532192, -0.465587, -0.465587, 0.532192]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 62.6
  last_seen: 62.6
  observations:
  - text: '1.804'
    confidence: 0.96
    position: [11.1771, 39.2876, 1.4998]
    normal: [-0.9911, -0.1329, 0.0]
    stamp: 62.6
    reprojection_error_px: 1.167
- id: placard_2
  text: '1.807'
  text_confidence: 0.0
  position: [8.8518, 37.3665, 1.4991]
  normal: [0.9908, 0.135, 0.0]
  orientation: [0.465018, 0.53269, 0.53269, 0.465018]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 73.6
  last_seen: 73.6
  observations:
  - text: '1.807'
    confidence: 0.0
    position: [8.8518, 37.3665, 1.4991]
    normal: [0.9908, 0.135, 0.0]
    stamp: 73.6
    reprojection_error_px: 0.899
- id: placard_3
  text: '1.804'
  text_confidence: 1.0
  position: [10.2785, 46.1299, 1.4989]
  normal: [-0.9913, -0.1318, 0.0]
  orientation: [0.531941, -0.465874, -0.465874, 0.531941]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 222.7
  last_seen: 222.7
  observations:
  - text: '1.804'
    confidence: 0.96
    position: [10.2785, 46.1299, 1.4989]
    normal: [-0.9913, -0.1318, 0.0]
    stamp: 222.7
    reprojection_error_px: 0.678
- id: placard_4
  text: '1.805'
  text_confidence: 1.0
  position: [9.5521, 32.4611, 1.4986]
  normal: [0.9912, 0.1324, 0.0]
  orientation: [0.465714, 0.532081, 0.532081, 0.465714]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 452.6
  last_seen: 452.6
  observations:
  - text: '1.805'
    confidence: 0.96
    position: [9.5521, 32.4611, 1.4986]
    normal: [0.9912, 0.1324, 0.0]
    stamp: 452.6
    reprojection_error_px: 0.112
- id: placard_5
  text: '1.806'
  text_confidence: 0.0
  position: [9.7256, 50.3457, 1.4993]
  normal: [-0.9909, -0.1343, 0.0]
  orientation: [0.532507, -0.465227, -0.465227, 0.532507]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 888.1
  last_seen: 888.1
  observations:
  - text: '1.806'
    confidence: 0.0
    position: [9.7256, 50.3457, 1.4993]
    normal: [-0.9909, -0.1343, 0.0]
    stamp: 888.1
    reprojection_error_px: 1.268
- id: placard_6
  text: '1.806'
  text_confidence: 1.0
  position: [9.228, 53.9608, 1.4984]
  normal: [-0.9908, -0.1355, 0.0]
  orientation: [0.532801, -0.464891, -0.464891, 0.532801]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 902.7
  last_seen: 902.7
  observations:
  - text: '1.806'
    confidence: 0.75
    position: [9.228, 53.9608, 1.4984]
    normal: [-0.9908, -0.1355, 0.0]
    stamp: 902.7
    reprojection_error_px: 1.219
- id: placard_7
  text: '1.811'
  text_confidence: 1.0
  position: [6.3045, 56.595, 1.4992]
  normal: [0.9912, 0.1322, 0.0]
  orientation: [0.465767, 0.532035, 0.532035, 0.465767]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 974.2
  last_seen: 974.2
  observations:
  - text: '1.811'
    confidence: 0.96
    position: [6.3045, 56.595, 1.4992]
    normal: [0.9912, 0.1322, 0.0]
    stamp: 974.2
    reprojection_error_px: 1.308
- id: placard_8
  text: '1.201'
  text_confidence: 1.0
  position: [18.4914, 60.4881, 1.4986]
  normal: [-0.1335, 0.9911, 0.0]
  orientation: [-0.047294, 0.705523, 0.705523, -0.047294]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1118.0
  last_seen: 1118.0
  observations:
  - text: '1.201'
    confidence: 0.91
    position: [18.4914, 60.4881, 1.4986]
    normal: [-0.1335, 0.9911, 0.0]
    stamp: 1118.0
    reprojection_error_px: 0.129
- id: placard_9
  text: 1.202A
  text_confidence: 1.0
  position: [19.4873, 62.4665, 1.5]
  normal: [0.1327, -0.9912, 0.0]
  orientation: [0.705541, 0.047033, 0.047033, 0.705541]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1128.7
  last_seen: 1128.7
  observations:
  - text: 1.202A
    confidence: 0.91
    position: [19.4873, 62.4665, 1.5]
    normal: [0.1327, -0.9912, 0.0]
    stamp: 1128.7
    reprojection_error_px: 0.723
- id: placard_10
  text: '1.810'
  text_confidence: 1.0
  position: [7.6481, 61.2136, 1.4985]
  normal: [0.1331, -0.9911, 0.0]
  orientation: [0.705531, 0.047174, 0.047174, 0.705531]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1294.5
  last_seen: 1294.5
  observations:
  - text: '1.810'
    confidence: 0.96
    position: [7.6481, 61.2136, 1.4985]
    normal: [0.1331, -0.9911, 0.0]
    stamp: 1294.5
    reprojection_error_px: 0.09
- id: placard_11
  text: '1.204'
  text_confidence: 0.5026
  position: [33.2418, 64.2905, 1.4985]
  normal: [0.1334, -0.9911, 0.0]
  orientation: [0.705526, 0.047261, 0.047261, 0.705526]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 1879.8
  last_seen: 1879.8
  observations:
  - text: '1.204'
    confidence: 0.96
    position: [33.12, 64.2667, 1.4983]
    normal: [0.1328, -0.9911, 0.0]
    stamp: 1879.8
    reprojection_error_px: 0.075
  - text: '1.206'
    confidence: 0.95
    position: [33.3648, 64.3145, 1.4986]
    normal: [0.134, -0.991, 0.0]
    stamp: 1879.8
    reprojection_error_px: 0.251
- id: placard_12
  text: '1.203'
  text_confidence: 1.0
  position: [34.3024, 62.5892, 1.4984]
  normal: [-0.1323, 0.9912, 0.0]
  orientation: [-0.046878, 0.705551, 0.705551, -0.046878]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1889.1
  last_seen: 1889.1
  observations:
  - text: '1.203'
    confidence: 0.96
    position: [34.3024, 62.5892, 1.4984]
    normal: [-0.1323, 0.9912, 0.0]
    stamp: 1889.1
    reprojection_error_px: 0.18
- id: placard_13
  text: 1.912C
  text_confidence: 1.0
  position: [41.6469, 65.7634, 1.4986]
  normal: [0.1328, -0.9911, 0.0]
  orientation: [0.705539, 0.047056, 0.047056, 0.705539]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2387.7
  last_seen: 2387.7
  observations:
  - text: 1.912C
    confidence: 0.9
    position: [41.6469, 65.7634, 1.4986]
    normal: [0.1328, -0.9911, 0.0]
    stamp: 2387.7
    reprojection_error_px: 0.323
- id: placard_14
  text: '1.908'
  text_confidence: 1.0
  position: [42.6772, 62.6119, 1.4987]
  normal: [-0.9912, -0.1322, 0.0]
  orientation: [0.532023, -0.465781, -0.465781, 0.532023]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2402.0
  last_seen: 2402.0
  observations:
  - text: '1.908'
    confidence: 0.96
    position: [42.6772, 62.6119, 1.4987]
    normal: [-0.9912, -0.1322, 0.0]
    stamp: 2402.0
    reprojection_error_px: 0.442
- id: placard_15
  text: '1.906'
  text_confidence: 1.0
  position: [43.4281, 56.7609, 1.4989]
  normal: [-0.9911, -0.1329, 0.0]
  orientation: [0.532178, -0.465603, -0.465603, 0.532178]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2461.3
  last_seen: 2461.3
  observations:
  - text: '1.906'
    confidence: 0.96
    position: [43.4281, 56.7609, 1.4989]
    normal: [-0.9911, -0.1329, 0.0]
    stamp: 2461.3
    reprojection_error_px: 0.102
- id: placard_16
  text: '1.908'
  text_confidence: 1.0
  position: [43.026, 60.0364, 1.4986]
  normal: [-0.9912, -0.1321, 0.0]
  orientation: [0.532012, -0.465793, -0.465793, 0.532012]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2476.3
  last_seen: 2476.3
  observations:
  - text: '1.908'
    confidence: 0.41
    position: [43.026, 60.0364, 1.4986]
    normal: [-0.9912, -0.1321, 0.0]
    stamp: 2476.3
    reprojection_error_px: 0.868
- id: placard_17
  text: 1.911A
  text_confidence: 1.0
  position: [40.2991, 61.9927, 1.5002]
  normal: [0.9912, 0.1326, 0.0]
  orientation: [0.465661, 0.532127, 0.532127, 0.465661]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2488.7
  last_seen: 2488.7
  observations:
  - text: 1.911A
    confidence: 0.92
    position: [40.2991, 61.9927, 1.5002]
    normal: [0.9912, 0.1326, 0.0]
    stamp: 2488.7
    reprojection_error_px: 0.232
- id: placard_18
  text: '1.909'
  text_confidence: 1.0
  position: [41.2521, 54.2507, 1.4985]
  normal: [0.9911, 0.1329, 0.0]
  orientation: [0.465597, 0.532184, 0.532184, 0.465597]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2707.6
  last_seen: 2707.6
  observations:
  - text: '1.909'
    confidence: 0.96
    position: [41.2521, 54.2507, 1.4985]
    normal: [0.9911, 0.1329, 0.0]
    stamp: 2707.6
    reprojection_error_px: 0.142
- id: placard_19
  text: '1.907'
  text_confidence: 1.0
  position: [41.6557, 51.2276, 1.4987]
  normal: [0.9908, 0.1353, 0.0]
  orientation: [0.464943, 0.532755, 0.532755, 0.464943]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2721.2
  last_seen: 2721.2
  observations:
  - text: '1.907'
    confidence: 0.96
    position: [41.6557, 51.2276, 1.4987]
    normal: [0.9908, 0.1353, 0.0]
    stamp: 2721.2
    reprojection_error_px: 0.795
- id: placard_20
  text: '1.906'
  text_confidence: 1.0
  position: [44.0302, 52.5535, 1.499]
  normal: [-0.9912, -0.132, 0.0]
  orientation: [0.531979, -0.465831, -0.465831, 0.531979]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2731.4
  last_seen: 2731.4
  observations:
  - text: '1.906'
    confidence: 0.96
    position: [44.0302, 52.5535, 1.499]
    normal: [-0.9912, -0.132, 0.0]
    stamp: 2731.4
    reprojection_error_px: 0.547
- id: placard_21
  text: 1.904C
  text_confidence: 1.0
  position: [44.6292, 47.8412, 1.5003]
  normal: [-0.9913, -0.1319, 0.0]
  orientation: [0.531962, -0.46585, -0.46585, 0.531962]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3219.8
  last_seen: 3219.8
  observations:
  - text: 1.904C
    confidence: 0.77
    position: [44.6292, 47.8412, 1.5003]
    normal: [-0.9913, -0.1319, 0.0]
    stamp: 3219.8
    reprojection_error_px: 0.251
- id: placard_22
  text: '1.907'
  text_confidence: 1.0
  position: [42.4533, 45.1789, 1.4988]
  normal: [0.9908, 0.1356, 0.0]
  orientation: [0.464873, 0.532816, 0.532816, 0.464873]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3232.4
  last_seen: 3232.4
  observations:
  - text: '1.907'
    confidence: 0.7
    position: [42.4533, 45.1789, 1.4988]
    normal: [0.9908, 0.1356, 0.0]
    stamp: 3232.4
    reprojection_error_px: 1.534
- id: placard_23
  text: '1.809'
  text_confidence: 1.0
  position: [7.4524, 47.9216, 1.4984]
  normal: [0.9911, 0.1332, 0.0]
  orientation: [0.465501, 0.532267, 0.532267, 0.465501]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4024.6
  last_seen: 4024.6
  observations:
  - text: '1.809'
    confidence: 0.96
    position: [7.4524, 47.9216, 1.4984]
    normal: [0.9911, 0.1332, 0.0]
    stamp: 4024.6
    reprojection_error_px: 0.164
- id: placard_24
  text: '1.802'
  text_confidence: 1.0
  position: [13.9796, 18.3746, 1.4984]
  normal: [-0.9911, -0.1332, 0.0]
  orientation: [0.53226, -0.46551, -0.46551, 0.53226]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4287.1
  last_seen: 4287.1
  observations:
  - text: '1.802'
    confidence: 0.94
    position: [13.9796, 18.3746, 1.4984]
    normal: [-0.9911, -0.1332, 0.0]
    stamp: 4287.1
    reprojection_error_px: 0.089
- id: placard_25
  text: 1.803A
  text_confidence: 0.0
  position: [12.1021, 13.1368, 1.5003]
  normal: [0.991, 0.1339, 0.0]
  orientation: [0.465312, 0.532433, 0.532433, 0.465312]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4331.3
  last_seen: 4331.3
  observations:
  - text: 1.803A
    confidence: 0.0
    position: [12.1021, 13.1368, 1.5003]
    normal: [0.991, 0.1339, 0.0]
    stamp: 4331.3
    reprojection_error_px: 0.565
- id: placard_26
  text: '1.801'
  text_confidence: 1.0
  position: [12.656, 8.9144, 1.4996]
  normal: [0.9913, 0.1313, 0.0]
  orientation: [0.466017, 0.531816, 0.531816, 0.466017]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4453.1
  last_seen: 4453.1
  observations:
  - text: '1.801'
    confidence: 0.95
    position: [12.656, 8.9144, 1.4996]
    normal: [0.9913, 0.1313, 0.0]
    stamp: 4453.1
    reprojection_error_px: 1.051
- id: placard_27
  text: '1.808'
  text_confidence: 1.0
  position: [14.9636, 6.4408, 1.4988]
  normal: [-0.1322, 0.9912, 0.0]
  orientation: [-0.046852, 0.705553, 0.705553, -0.046852]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4464.4
  last_seen: 4464.4
  observations:
  - text: '1.808'
    confidence: 0.94
    position: [14.9636, 6.4408, 1.4988]
    normal: [-0.1322, 0.9912, 0.0]
    stamp: 4464.4
    reprojection_error_px: 0.314
- id: placard_28
  text: '1.403'
  text_confidence: 1.0
  position: [25.1789, 8.1428, 1.4987]
  normal: [-0.1309, 0.9914, 0.0]
  orientation: [-0.046376, 0.705584, 0.705584, -0.046376]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4633.2
  last_seen: 4633.2
  observations:
  - text: '1.403'
    confidence: 0.95
    position: [25.1789, 8.1428, 1.4987]
    normal: [-0.1309, 0.9914, 0.0]
    stamp: 4633.2
    reprojection_error_px: 0.103
- id: placard_29
  text: 1.402C
  text_confidence: 1.0
  position: [30.1304, 10.7148, 1.5002]
  normal: [0.1324, -0.9912, 0.0]
  orientation: [0.70555, 0.046897, 0.046897, 0.70555]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 4693.3
  last_seen: 8098.6
  observations:
  - text: 1.402C
    confidence: 0.92
    position: [30.1305, 10.7147, 1.5002]
    normal: [0.1324, -0.9912, 0.0]
    stamp: 4693.3
    reprojection_error_px: 0.254
  - text: 1.402C
    confidence: 0.91
    position: [30.1304, 10.7148, 1.5001]
    normal: [0.1323, -0.9912, 0.0]
    stamp: 8098.6
    reprojection_error_px: 0.418
- id: placard_30
  text: 1.405C
  text_confidence: 1.0
  position: [44.1143, 10.6409, 1.4996]
  normal: [-0.133, 0.9911, 0.0]
  orientation: [-0.047111, 0.705536, 0.705536, -0.047111]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5033.5
  last_seen: 5033.5
  observations:
  - text: 1.405C
    confidence: 0.88
    position: [44.1143, 10.6409, 1.4996]
    normal: [-0.133, 0.9911, 0.0]
    stamp: 5033.5
    reprojection_error_px: 1.268
- id: placard_31
  text: '1.910'
  text_confidence: 1.0
  position: [47.2777, 10.7404, 1.4987]
  normal: [-0.1331, 0.9911, 0.0]
  orientation: [-0.047174, 0.705531, 0.705531, -0.047174]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5108.7
  last_seen: 5108.7
  observations:
  - text: '1.910'
    confidence: 0.96
    position: [47.2777, 10.7404, 1.4987]
    normal: [-0.1331, 0.9911, 0.0]
    stamp: 5108.7
    reprojection_error_px: 0.123
- id: placard_32
  text: '1.902'
  text_confidence: 1.0
  position: [48.8297, 16.5722, 1.4984]
  normal: [-0.991, -0.1342, 0.0]
  orientation: [0.532489, -0.465247, -0.465247, 0.532489]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5228.9
  last_seen: 5228.9
  observations:
  - text: '1.902'
    confidence: 0.88
    position: [48.8297, 16.5722, 1.4984]
    normal: [-0.991, -0.1342, 0.0]
    stamp: 5228.9
    reprojection_error_px: 0.114
- id: placard_33
  text: '1.905'
  text_confidence: 1.0
  position: [45.2544, 24.3145, 1.4988]
  normal: [0.9911, 0.1331, 0.0]
  orientation: [0.465529, 0.532243, 0.532243, 0.465529]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5544.1
  last_seen: 5544.1
  observations:
  - text: '1.905'
    confidence: 0.96
    position: [45.2544, 24.3145, 1.4988]
    normal: [0.9911, 0.1331, 0.0]
    stamp: 5544.1
    reprojection_error_px: 0.13
- id: placard_34
  text: 1.904C
  text_confidence: 1.0
  position: [45.2264, 43.482, 1.5002]
  normal: [-0.9911, -0.133, 0.0]
  orientation: [0.53221, -0.465567, -0.465567, 0.53221]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6098.9
  last_seen: 6098.9
  observations:
  - text: 1.904C
    confidence: 0.84
    position: [45.2264, 43.482, 1.5002]
    normal: [-0.9911, -0.133, 0.0]
    stamp: 6098.9
    reprojection_error_px: 0.232
- id: placard_35
  text: '1.903'
  text_confidence: 1.0
  position: [46.0025, 18.8629, 1.4984]
  normal: [0.9909, 0.1344, 0.0]
  orientation: [0.465201, 0.53253, 0.53253, 0.465201]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6471.8
  last_seen: 6471.8
  observations:
  - text: '1.903'
    confidence: 0.96
    position: [46.0025, 18.8629, 1.4984]
    normal: [0.9909, 0.1344, 0.0]
    stamp: 6471.8
    reprojection_error_px: 0.427
- id: placard_36
  text: '1.901'
  text_confidence: 1.0
  position: [46.3045, 16.7898, 1.4987]
  normal: [0.9912, 0.1322, 0.0]
  orientation: [0.465792, 0.532013, 0.532013, 0.465792]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6483.5
  last_seen: 6483.5
  observations:
  - text: '1.901'
    confidence: 0.94
    position: [46.3045, 16.7898, 1.4987]
    normal: [0.9912, 0.1322, 0.0]
    stamp: 6483.5
    reprojection_error_px: 0.038
- id: placard_37
  text: 1.401C
  text_confidence: 1.0
  position: [21.3604, 7.638, 1.5001]
  normal: [-0.1326, 0.9912, 0.0]
  orientation: [-0.046969, 0.705545, 0.705545, -0.046969]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6939.1
  last_seen: 6939.1
  observations:
  - text: 1.401C
    confidence: 0.89
    position: [21.3604, 7.638, 1.5001]
    normal: [-0.1326, 0.9912, 0.0]
    stamp: 6939.1
    reprojection_error_px: 0.262
