format_version: 1
frame_id: map
placards:
- id: placard_0
  text: 3.436A
  text_confidence: 1.0
  position: [34.7707, 14.8673, 1.5097]
  normal: [0.9932, 0.0579, 0.1006]
  orientation: [0.460202, 0.487789, 0.539572, 0.509057]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 64.5
  last_seen: 64.5
  observations:
  - text: 3.436A
    confidence: 0.9
    position: [34.7707, 14.8673, 1.5097]
    normal: [0.9932, 0.0579, 0.1006]
    stamp: 64.5
    reprojection_error_px: 0.206
- id: placard_1
  text: '3.432'
  text_confidence: 1.0
  position: [32.1251, 15.9685, 1.5064]
  normal: [0.0061, -0.9917, 0.1287]
  orientation: [0.660025, 0.002046, 0.002329, 0.751238]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 80.5
  last_seen: 80.5
  observations:
  - text: '3.432'
    confidence: 0.82
    position: [32.1251, 15.9685, 1.5064]
    normal: [0.0061, -0.9917, 0.1287]
    stamp: 80.5
    reprojection_error_px: 0.232
- id: placard_2
  text: '3.430'
  text_confidence: 1.0
  position: [29.4739, 15.9695, 1.5066]
  normal: [0.0089, -0.9914, 0.1308]
  orientation: [0.65925, 0.00296, 0.003376, 0.75191]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 120.7
  last_seen: 120.7
  observations:
  - text: '3.430'
    confidence: 0.95
    position: [29.4739, 15.9695, 1.5066]
    normal: [0.0089, -0.9914, 0.1308]
    stamp: 120.7
    reprojection_error_px: 0.225
- id: placard_3
  text: '3.428'
  text_confidence: 1.0
  position: [28.1735, 14.6306, 1.5068]
  normal: [0.0152, 0.9919, 0.1259]
  orientation: [0.005054, 0.661078, 0.750278, 0.005736]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 131.3
  last_seen: 131.3
  observations:
  - text: '3.428'
    confidence: 0.96
    position: [28.1735, 14.6306, 1.5068]
    normal: [0.0152, 0.9919, 0.1259]
    stamp: 131.3
    reprojection_error_px: 0.25
- id: placard_4
  text: '3.426'
  text_confidence: 1.0
  position: [25.4734, 14.6296, 1.5062]
  normal: [-0.0011, 1.0, 0.0001]
  orientation: [-0.000381, 0.707068, 0.707146, -0.000381]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 144.1
  last_seen: 144.1
  observations:
  - text: '3.426'
    confidence: 0.96
    position: [25.4734, 14.6296, 1.5062]
    normal: [-0.0011, 1.0, 0.0001]
    stamp: 144.1
    reprojection_error_px: 0.081
- id: placard_5
  text: 3.414B
  text_confidence: 1.0
  position: [24.1734, 14.6306, 1.5066]
  normal: [0.0159, 0.9918, 0.1269]
  orientation: [0.005309, 0.660684, 0.750621, 0.006031]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 154.0
  last_seen: 154.0
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [24.1734, 14.6306, 1.5066]
    normal: [0.0159, 0.9918, 0.1269]
    stamp: 154.0
    reprojection_error_px: 0.222
- id: placard_6
  text: '3.422'
  text_confidence: 1.0
  position: [16.724, 15.9698, 1.5068]
  normal: [0.0205, -0.9918, 0.1265]
  orientation: [0.66085, 0.006843, 0.007771, 0.750446]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 210.1
  last_seen: 210.1
  observations:
  - text: '3.422'
    confidence: 0.93
    position: [16.724, 15.9698, 1.5068]
    normal: [0.0205, -0.9918, 0.1265]
    stamp: 210.1
    reprojection_error_px: 0.227
- id: placard_7
  text: '3.420'
  text_confidence: 1.0
  position: [14.2736, 15.9689, 1.5065]
  normal: [0.012, -0.9912, 0.1322]
  orientation: [0.658697, 0.003972, 0.004537, 0.752384]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 223.2
  last_seen: 223.2
  observations:
  - text: '3.420'
    confidence: 0.95
    position: [14.2736, 15.9689, 1.5065]
    normal: [0.012, -0.9912, 0.1322]
    stamp: 223.2
    reprojection_error_px: 0.236
- id: placard_8
  text: '3.418'
  text_confidence: 1.0
  position: [8.9755, 15.969, 1.5066]
  normal: [-0.0021, -0.9918, 0.1278]
  orientation: [0.660378, -0.00071, -0.000808, 0.750933]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 337.9
  last_seen: 337.9
  observations:
  - text: '3.418'
    confidence: 0.95
    position: [8.9755, 15.969, 1.5066]
    normal: [-0.0021, -0.9918, 0.1278]
    stamp: 337.9
    reprojection_error_px: 0.228
- id: placard_9
  text: '3.416'
  text_confidence: 1.0
  position: [6.5238, 15.9693, 1.5066]
  normal: [0.0103, -0.9915, 0.1299]
  orientation: [0.659589, 0.003426, 0.003903, 0.751608]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 350.4
  last_seen: 350.4
  observations:
  - text: '3.416'
    confidence: 0.96
    position: [6.5238, 15.9693, 1.5066]
    normal: [0.0103, -0.9915, 0.1299]
    stamp: 350.4
    reprojection_error_px: 0.226
- id: placard_10
  text: '3.412'
  text_confidence: 1.0
  position: [4.3728, 14.6275, 1.5084]
  normal: [0.0146, 0.9923, 0.1231]
  orientation: [0.004887, 0.662131, 0.749352, 0.005531]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 362.1
  last_seen: 362.1
  observations:
  - text: '3.412'
    confidence: 0.77
    position: [4.3728, 14.6275, 1.5084]
    normal: [0.0146, 0.9923, 0.1231]
    stamp: 362.1
    reprojection_error_px: 0.21
- id: placard_11
  text: 3.414A
  text_confidence: 1.0
  position: [7.6765, 14.6302, 1.5068]
  normal: [-0.0136, 0.9918, 0.1273]
  orientation: [-0.004541, 0.660564, 0.750738, -0.005161]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 408.3
  last_seen: 408.3
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [7.6765, 14.6302, 1.5068]
    normal: [-0.0136, 0.9918, 0.1273]
    stamp: 408.3
    reprojection_error_px: 0.218
- id: placard_12
  text: 3.436B
  text_confidence: 1.0
  position: [37.1172, 7.6638, 1.5111]
  normal: [0.9939, 0.0651, 0.0894]
  orientation: [0.461283, 0.49248, 0.538644, 0.504523]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 914.6
  last_seen: 914.6
  observations:
  - text: 3.436B
    confidence: 0.9
    position: [37.1172, 7.6638, 1.5111]
    normal: [0.9939, 0.0651, 0.0894]
    stamp: 914.6
    reprojection_error_px: 0.178
- id: placard_13
  text: 3.414B
  text_confidence: 1.0
  position: [25.5747, 8.8194, 1.5066]
  normal: [0.009, -0.9919, 0.1265]
  orientation: [0.660873, 0.002992, 0.003398, 0.750484]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1038.6
  last_seen: 1038.6
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [25.5747, 8.8194, 1.5066]
    normal: [0.009, -0.9919, 0.1265]
    stamp: 1038.6
    reprojection_error_px: 0.219
- id: placard_14
  text: 3.516B
  text_confidence: 1.0
  position: [25.6687, 7.1274, 1.509]
  normal: [0.0508, -0.9929, 0.1078]
  orientation: [0.667699, 0.017069, 0.01902, 0.743992]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1084.4
  last_seen: 1084.4
  observations:
  - text: 3.516B
    confidence: 0.92
    position: [25.6687, 7.1274, 1.509]
    normal: [0.0508, -0.9929, 0.1078]
    stamp: 1084.4
    reprojection_error_px: 0.195
- id: placard_15
  text: 3.516A
  text_confidence: 1.0
  position: [19.4292, 3.6733, 1.507]
  normal: [0.9892, 0.0159, 0.1455]
  orientation: [0.458465, 0.465914, 0.539427, 0.530804]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1124.5
  last_seen: 1124.5
  observations:
  - text: 3.516A
    confidence: 0.92
    position: [19.4292, 3.6733, 1.507]
    normal: [0.9892, 0.0159, 0.1455]
    stamp: 1124.5
    reprojection_error_px: 0.318
- id: placard_16
  text: 3.414A
  text_confidence: 1.0
  position: [12.7815, 13.2752, 1.506]
  normal: [0.9898, -0.0099, 0.142]
  orientation: [0.465457, 0.460835, 0.53164, 0.536972]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1230.7
  last_seen: 1230.7
  observations:
  - text: 3.414A
    confidence: 0.92
    position: [12.7815, 13.2752, 1.506]
    normal: [0.9898, -0.0099, 0.142]
    stamp: 1230.7
    reprojection_error_px: 0.222
- id: placard_17
  text: 3.414B
  text_confidence: 1.0
  position: [17.9701, 13.275, 1.5064]
  normal: [-0.991, -0.0118, 0.1331]
  orientation: [0.468319, -0.462762, -0.52904, 0.535393]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1281.6
  last_seen: 1281.6
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [17.9701, 13.275, 1.5064]
    normal: [-0.991, -0.0118, 0.1331]
    stamp: 1281.6
    reprojection_error_px: 0.32
- id: placard_18
  text: '3.512'
  text_confidence: 1.0
  position: [14.1744, 7.4248, 1.5041]
  normal: [0.0169, 0.9925, 0.1213]
  orientation: [0.005654, 0.662798, 0.74875, 0.006387]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1333.8
  last_seen: 1333.8
  observations:
  - text: '3.512'
    confidence: 0.96
    position: [14.1744, 7.4248, 1.5041]
    normal: [0.0169, 0.9925, 0.1213]
    stamp: 1333.8
    reprojection_error_px: 0.134
- id: placard_19
  text: '3.510'
  text_confidence: 1.0
  position: [9.1174, 7.4201, 1.5102]
  normal: [0.0596, 0.9932, 0.0997]
  orientation: [0.020087, 0.67065, 0.74117, 0.022199]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1391.3
  last_seen: 1391.3
  observations:
  - text: '3.510'
    confidence: 0.96
    position: [9.1174, 7.4201, 1.5102]
    normal: [0.0596, 0.9932, 0.0997]
    stamp: 1391.3
    reprojection_error_px: 0.213
- id: placard_20
  text: '3.508'
  text_confidence: 1.0
  position: [6.5236, 7.4306, 1.5066]
  normal: [0.011, 0.9917, 0.1278]
  orientation: [0.003651, 0.660371, 0.750919, 0.004151]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1404.0
  last_seen: 1404.0
  observations:
  - text: '3.508'
    confidence: 0.96
    position: [6.5236, 7.4306, 1.5066]
    normal: [0.011, 0.9917, 0.1278]
    stamp: 1404.0
    reprojection_error_px: 0.255
- id: placard_21
  text: 3.414A
  text_confidence: 1.0
  position: [6.7748, 8.8198, 1.5069]
  normal: [0.0103, -0.99, 0.1407]
  orientation: [0.655473, 0.003413, 0.003932, 0.755201]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1430.8
  last_seen: 1430.8
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [6.7748, 8.8198, 1.5069]
    normal: [0.0103, -0.99, 0.1407]
    stamp: 1430.8
    reprojection_error_px: 0.388
- id: placard_22
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3256, 15.9697, 1.5067]
  normal: [0.0154, -0.9918, 0.127]
  orientation: [0.660653, 0.005119, 0.005816, 0.750651]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1629.1
  last_seen: 1629.1
  observations:
  - text: '3.404'
    confidence: 0.85
    position: [-6.3256, 15.9697, 1.5067]
    normal: [0.0154, -0.9918, 0.127]
    stamp: 1629.1
    reprojection_error_px: 0.219
- id: placard_23
  text: '3.502'
  text_confidence: 1.0
  position: [-4.9801, 7.4242, 1.5084]
  normal: [0.0489, 0.9918, 0.1179]
  orientation: [0.016341, 0.663896, 0.74742, 0.018397]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1654.3
  last_seen: 1654.3
  observations:
  - text: '3.502'
    confidence: 0.95
    position: [-4.9801, 7.4242, 1.5084]
    normal: [0.0489, 0.9918, 0.1179]
    stamp: 1654.3
    reprojection_error_px: 0.213
- id: placard_24
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7764, 15.9699, 1.5068]
  normal: [0.0125, -0.9917, 0.1279]
  orientation: [0.660333, 0.004155, 0.004726, 0.750947]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1757.2
  last_seen: 1757.2
  observations:
  - text: '3.402'
    confidence: 0.96
    position: [-8.7764, 15.9699, 1.5068]
    normal: [0.0125, -0.9917, 0.1279]
    stamp: 1757.2
    reprojection_error_px: 0.226
