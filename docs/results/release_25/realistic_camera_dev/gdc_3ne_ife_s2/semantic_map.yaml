format_version: 1
frame_id: map
placards:
- id: placard_0
  text: 3.436A
  text_confidence: 1.0
  position: [34.801, 14.8746, 1.5]
  normal: [1.0, 0.0008, 0.0]
  orientation: [0.499791, 0.500209, 0.500209, 0.499791]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 100.9
  last_seen: 100.9
  observations:
  - text: 3.436A
    confidence: 0.88
    position: [34.801, 14.8746, 1.5]
    normal: [1.0, 0.0008, 0.0]
    stamp: 100.9
    reprojection_error_px: 0.174
- id: placard_1
  text: '3.432'
  text_confidence: 1.0
  position: [32.1257, 15.949, 1.5]
  normal: [0.0004, -1.0, 0.0]
  orientation: [0.707107, 0.000135, 0.000135, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 150.3
  last_seen: 385.7
  observations:
  - text: '3.432'
    confidence: 0.94
    position: [32.1256, 15.949, 1.5]
    normal: [0.0006, -1.0, 0.0]
    stamp: 150.3
    reprojection_error_px: 0.261
  - text: '3.432'
    confidence: 0.95
    position: [32.1258, 15.949, 1.5]
    normal: [0.0002, -1.0, 0.0]
    stamp: 385.7
    reprojection_error_px: 0.154
- id: placard_2
  text: '3.430'
  text_confidence: 1.0
  position: [29.4745, 15.949, 1.5001]
  normal: [-0.0013, -1.0, 0.0]
  orientation: [0.707107, -0.000457, -0.000457, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 163.7
  last_seen: 163.7
  observations:
  - text: '3.430'
    confidence: 0.96
    position: [29.4745, 15.949, 1.5001]
    normal: [-0.0013, -1.0, 0.0]
    stamp: 163.7
    reprojection_error_px: 0.255
- id: placard_3
  text: '3.426'
  text_confidence: 1.0
  position: [25.4748, 14.653, 1.4993]
  normal: [0.0011, 1.0, 0.0]
  orientation: [0.000376, 0.707107, 0.707107, 0.000376]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 179.6
  last_seen: 253.5
  observations:
  - text: '3.426'
    confidence: 0.96
    position: [25.4759, 14.6529, 1.4988]
    normal: [0.0004, 1.0, 0.0]
    stamp: 179.6
    reprojection_error_px: 0.216
  - text: '3.426'
    confidence: 0.95
    position: [25.4737, 14.653, 1.4998]
    normal: [0.0017, 1.0, 0.0]
    stamp: 253.5
    reprojection_error_px: 0.718
- id: placard_4
  text: 3.414B
  text_confidence: 1.0
  position: [24.1746, 14.6509, 1.5]
  normal: [-0.0006, 1.0, 0.0]
  orientation: [-0.000205, 0.707107, 0.707107, -0.000205]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 189.5
  last_seen: 189.5
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [24.1746, 14.6509, 1.5]
    normal: [-0.0006, 1.0, 0.0]
    stamp: 189.5
    reprojection_error_px: 0.229
- id: placard_5
  text: '3.428'
  text_confidence: 1.0
  position: [28.1745, 14.651, 1.5]
  normal: [-0.0003, 1.0, 0.0]
  orientation: [-9.4e-05, 0.707107, 0.707107, -9.4e-05]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 266.9
  last_seen: 266.9
  observations:
  - text: '3.428'
    confidence: 0.95
    position: [28.1745, 14.651, 1.5]
    normal: [-0.0003, 1.0, 0.0]
    stamp: 266.9
    reprojection_error_px: 0.255
- id: placard_6
  text: '3.422'
  text_confidence: 1.0
  position: [16.7256, 15.949, 1.5]
  normal: [-0.0009, -1.0, 0.0]
  orientation: [0.707107, -0.00032, -0.00032, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 560.6
  last_seen: 560.6
  observations:
  - text: '3.422'
    confidence: 0.95
    position: [16.7256, 15.949, 1.5]
    normal: [-0.0009, -1.0, 0.0]
    stamp: 560.6
    reprojection_error_px: 0.239
- id: placard_7
  text: '3.420'
  text_confidence: 1.0
  position: [14.2745, 15.949, 1.5]
  normal: [-0.0003, -1.0, 0.0]
  orientation: [0.707107, -9.2e-05, -9.2e-05, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 573.5
  last_seen: 573.5
  observations:
  - text: '3.420'
    confidence: 0.96
    position: [14.2745, 15.949, 1.5]
    normal: [-0.0003, -1.0, 0.0]
    stamp: 573.5
    reprojection_error_px: 0.276
- id: placard_8
  text: '3.418'
  text_confidence: 1.0
  position: [8.9756, 15.9489, 1.5]
  normal: [0.0005, -1.0, 0.0]
  orientation: [0.707107, 0.000175, 0.000175, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 685.0
  last_seen: 685.0
  observations:
  - text: '3.418'
    confidence: 0.96
    position: [8.9756, 15.9489, 1.5]
    normal: [0.0005, -1.0, 0.0]
    stamp: 685.0
    reprojection_error_px: 0.17
- id: placard_9
  text: '3.416'
  text_confidence: 1.0
  position: [6.5245, 15.949, 1.5]
  normal: [0.0005, -1.0, 0.0]
  orientation: [0.707107, 0.000181, 0.000181, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 697.7
  last_seen: 697.7
  observations:
  - text: '3.416'
    confidence: 0.96
    position: [6.5245, 15.949, 1.5]
    normal: [0.0005, -1.0, 0.0]
    stamp: 697.7
    reprojection_error_px: 0.24
- id: placard_10
  text: '3.412'
  text_confidence: 1.0
  position: [4.3741, 14.653, 1.4999]
  normal: [0.0016, 1.0, 0.0]
  orientation: [0.000564, 0.707107, 0.707107, 0.000564]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 709.5
  last_seen: 709.5
  observations:
  - text: '3.412'
    confidence: 0.95
    position: [4.3741, 14.653, 1.4999]
    normal: [0.0016, 1.0, 0.0]
    stamp: 709.5
    reprojection_error_px: 0.45
- id: placard_11
  text: 3.414A
  text_confidence: 1.0
  position: [7.6755, 14.651, 1.5]
  normal: [-0.0007, 1.0, 0.0]
  orientation: [-0.000241, 0.707107, 0.707107, -0.000241]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 787.8
  last_seen: 787.8
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [7.6755, 14.651, 1.5]
    normal: [-0.0007, 1.0, 0.0]
    stamp: 787.8
    reprojection_error_px: 0.259
- id: placard_12
  text: 3.414B
  text_confidence: 1.0
  position: [17.949, 13.2745, 1.5001]
  normal: [-1.0, -0.0001, 0.0]
  orientation: [0.500024, -0.499976, -0.499976, 0.500024]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1074.4
  last_seen: 1074.4
  observations:
  - text: 3.414B
    confidence: 0.9
    position: [17.949, 13.2745, 1.5001]
    normal: [-1.0, -0.0001, 0.0]
    stamp: 1074.4
    reprojection_error_px: 0.251
- id: placard_13
  text: 3.414A
  text_confidence: 1.0
  position: [12.801, 13.2745, 1.5]
  normal: [1.0, -0.0001, 0.0]
  orientation: [0.500035, 0.499965, 0.499965, 0.500035]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1088.7
  last_seen: 1088.7
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [12.801, 13.2745, 1.5]
    normal: [1.0, -0.0001, 0.0]
    stamp: 1088.7
    reprojection_error_px: 0.195
- id: placard_14
  text: '3.510'
  text_confidence: 1.0
  position: [9.1258, 7.451, 1.5]
  normal: [0.0003, 1.0, 0.0]
  orientation: [0.000119, 0.707107, 0.707107, 0.000119]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1206.0
  last_seen: 1206.0
  observations:
  - text: '3.510'
    confidence: 0.96
    position: [9.1258, 7.451, 1.5]
    normal: [0.0003, 1.0, 0.0]
    stamp: 1206.0
    reprojection_error_px: 0.124
- id: placard_15
  text: '3.508'
  text_confidence: 1.0
  position: [6.5246, 7.451, 1.5]
  normal: [-0.0009, 1.0, 0.0]
  orientation: [-0.00031, 0.707107, 0.707107, -0.00031]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1218.5
  last_seen: 1218.5
  observations:
  - text: '3.508'
    confidence: 0.96
    position: [6.5246, 7.451, 1.5]
    normal: [-0.0009, 1.0, 0.0]
    stamp: 1218.5
    reprojection_error_px: 0.256
- id: placard_16
  text: 3.414A
  text_confidence: 1.0
  position: [6.7755, 8.799, 1.5]
  normal: [0.001, -1.0, 0.0]
  orientation: [0.707107, 0.000361, 0.000361, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1269.4
  last_seen: 1269.4
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [6.7755, 8.799, 1.5]
    normal: [0.001, -1.0, 0.0]
    stamp: 1269.4
    reprojection_error_px: 0.216
- id: placard_17
  text: '3.502'
  text_confidence: 1.0
  position: [-4.9755, 7.451, 1.4999]
  normal: [-0.0005, 1.0, 0.0]
  orientation: [-0.000184, 0.707107, 0.707107, -0.000184]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1401.9
  last_seen: 1401.9
  observations:
  - text: '3.502'
    confidence: 0.96
    position: [-4.9755, 7.451, 1.4999]
    normal: [-0.0005, 1.0, 0.0]
    stamp: 1401.9
    reprojection_error_px: 0.212
- id: placard_18
  text: '3.512'
  text_confidence: 1.0
  position: [14.1745, 7.451, 1.5001]
  normal: [-0.0008, 1.0, 0.0]
  orientation: [-0.000269, 0.707107, 0.707107, -0.000269]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1604.1
  last_seen: 1604.1
  observations:
  - text: '3.512'
    confidence: 0.93
    position: [14.1745, 7.451, 1.5001]
    normal: [-0.0008, 1.0, 0.0]
    stamp: 1604.1
    reprojection_error_px: 0.263
- id: placard_19
  text: 3.516A
  text_confidence: 1.0
  position: [19.451, 3.6745, 1.5001]
  normal: [1.0, 0.0007, 0.0]
  orientation: [0.499832, 0.500168, 0.500168, 0.499832]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1723.2
  last_seen: 1723.2
  observations:
  - text: 3.516A
    confidence: 0.91
    position: [19.451, 3.6745, 1.5001]
    normal: [1.0, 0.0007, 0.0]
    stamp: 1723.2
    reprojection_error_px: 0.25
- id: placard_20
  text: 3.516B
  text_confidence: 1.0
  position: [25.6745, 7.099, 1.5]
  normal: [0.0008, -1.0, 0.0]
  orientation: [0.707107, 0.000279, 0.000279, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1747.5
  last_seen: 1747.5
  observations:
  - text: 3.516B
    confidence: 0.9
    position: [25.6745, 7.099, 1.5]
    normal: [0.0008, -1.0, 0.0]
    stamp: 1747.5
    reprojection_error_px: 0.191
- id: placard_21
  text: 3.414B
  text_confidence: 1.0
  position: [25.5756, 8.799, 1.5001]
  normal: [-0.0012, -1.0, 0.0]
  orientation: [0.707107, -0.000441, -0.000441, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1771.1
  last_seen: 1771.1
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [25.5756, 8.799, 1.5001]
    normal: [-0.0012, -1.0, 0.0]
    stamp: 1771.1
    reprojection_error_px: 0.128
- id: placard_22
  text: 3.436B
  text_confidence: 1.0
  position: [37.151, 7.6745, 1.5]
  normal: [1.0, -0.0002, 0.0]
  orientation: [0.500048, 0.499952, 0.499952, 0.500048]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2021.6
  last_seen: 2021.6
  observations:
  - text: 3.436B
    confidence: 0.91
    position: [37.151, 7.6745, 1.5]
    normal: [1.0, -0.0002, 0.0]
    stamp: 2021.6
    reprojection_error_px: 0.161
- id: placard_23
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3244, 15.949, 1.5]
  normal: [-0.0, -1.0, 0.0]
  orientation: [0.707107, -9.0e-06, -9.0e-06, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2275.4
  last_seen: 2275.4
  observations:
  - text: '3.404'
    confidence: 0.95
    position: [-6.3244, 15.949, 1.5]
    normal: [-0.0, -1.0, 0.0]
    stamp: 2275.4
    reprojection_error_px: 0.289
- id: placard_24
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7757, 15.949, 1.5001]
  normal: [0.0016, -1.0, 0.0]
  orientation: [0.707107, 0.00058, 0.00058, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2306.5
  last_seen: 2306.5
  observations:
  - text: '3.402'
    confidence: 0.96
    position: [-8.7757, 15.949, 1.5001]
    normal: [0.0016, -1.0, 0.0]
    stamp: 2306.5
    reprojection_error_px: 0.258
