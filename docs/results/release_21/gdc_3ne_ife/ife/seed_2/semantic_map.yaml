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
  position: [29.4741, 15.9693, 1.5066]
  normal: [0.0045, -0.9914, 0.1305]
  orientation: [0.659345, 0.001512, 0.001724, 0.751837]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 130.9
  last_seen: 130.9
  observations:
  - text: '3.430'
    confidence: 0.95
    position: [29.4741, 15.9693, 1.5066]
    normal: [0.0045, -0.9914, 0.1305]
    stamp: 130.9
    reprojection_error_px: 0.261
- id: placard_3
  text: '3.428'
  text_confidence: 1.0
  position: [28.1735, 14.631, 1.5066]
  normal: [0.014, 0.992, 0.1257]
  orientation: [0.004676, 0.661138, 0.750231, 0.005306]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 141.4
  last_seen: 141.4
  observations:
  - text: '3.428'
    confidence: 0.95
    position: [28.1735, 14.631, 1.5066]
    normal: [0.014, 0.992, 0.1257]
    stamp: 141.4
    reprojection_error_px: 0.229
- id: placard_4
  text: '3.426'
  text_confidence: 1.0
  position: [25.473, 14.6264, 1.5079]
  normal: [0.0148, 0.9922, 0.1238]
  orientation: [0.004921, 0.661862, 0.749589, 0.005574]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 154.4
  last_seen: 154.4
  observations:
  - text: '3.426'
    confidence: 0.96
    position: [25.473, 14.6264, 1.5079]
    normal: [0.0148, 0.9922, 0.1238]
    stamp: 154.4
    reprojection_error_px: 0.214
- id: placard_5
  text: 3.414B
  text_confidence: 1.0
  position: [24.1737, 14.6311, 1.5064]
  normal: [0.012, 0.9919, 0.1264]
  orientation: [0.003981, 0.660888, 0.750461, 0.00452]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 164.5
  last_seen: 164.5
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [24.1737, 14.6311, 1.5064]
    normal: [0.012, 0.9919, 0.1264]
    stamp: 164.5
    reprojection_error_px: 0.221
- id: placard_6
  text: '3.422'
  text_confidence: 1.0
  position: [16.7247, 15.9694, 1.5066]
  normal: [0.0087, -0.9917, 0.128]
  orientation: [0.660297, 0.002901, 0.0033, 0.750991]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 219.6
  last_seen: 219.6
  observations:
  - text: '3.422'
    confidence: 0.95
    position: [16.7247, 15.9694, 1.5066]
    normal: [0.0087, -0.9917, 0.128]
    stamp: 219.6
    reprojection_error_px: 0.223
- id: placard_7
  text: '3.420'
  text_confidence: 1.0
  position: [14.2734, 15.9701, 1.5069]
  normal: [0.0155, -0.9917, 0.1275]
  orientation: [0.66048, 0.005147, 0.00585, 0.750803]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 234.8
  last_seen: 234.8
  observations:
  - text: '3.420'
    confidence: 0.95
    position: [14.2734, 15.9701, 1.5069]
    normal: [0.0155, -0.9917, 0.1275]
    stamp: 234.8
    reprojection_error_px: 0.225
- id: placard_8
  text: '3.418'
  text_confidence: 1.0
  position: [8.9653, 15.9824, 1.511]
  normal: [0.0656, -0.9936, 0.0916]
  orientation: [0.673593, 0.022199, 0.024333, 0.738368]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 292.8
  last_seen: 292.8
  observations:
  - text: '3.418'
    confidence: 0.95
    position: [8.9653, 15.9824, 1.511]
    normal: [0.0656, -0.9936, 0.0916]
    stamp: 292.8
    reprojection_error_px: 0.188
- id: placard_9
  text: '3.416'
  text_confidence: 1.0
  position: [6.5237, 15.9695, 1.5067]
  normal: [0.0127, -0.992, 0.1255]
  orientation: [0.661231, 0.004224, 0.004793, 0.750155]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 305.7
  last_seen: 305.7
  observations:
  - text: '3.416'
    confidence: 0.95
    position: [6.5237, 15.9695, 1.5067]
    normal: [0.0127, -0.992, 0.1255]
    stamp: 305.7
    reprojection_error_px: 0.22
- id: placard_10
  text: '3.412'
  text_confidence: 1.0
  position: [4.3732, 14.6278, 1.5076]
  normal: [0.0106, 0.9926, 0.1207]
  orientation: [0.003544, 0.663034, 0.74857, 0.004001]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 317.5
  last_seen: 317.5
  observations:
  - text: '3.412'
    confidence: 0.95
    position: [4.3732, 14.6278, 1.5076]
    normal: [0.0106, 0.9926, 0.1207]
    stamp: 317.5
    reprojection_error_px: 0.208
- id: placard_11
  text: 3.414A
  text_confidence: 1.0
  position: [7.6765, 14.631, 1.5065]
  normal: [-0.0147, 0.9915, 0.1295]
  orientation: [-0.004905, 0.659733, 0.751463, -0.005587]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 356.5
  last_seen: 356.5
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [7.6765, 14.631, 1.5065]
    normal: [-0.0147, 0.9915, 0.1295]
    stamp: 356.5
    reprojection_error_px: 0.222
- id: placard_12
  text: '3.508'
  text_confidence: 1.0
  position: [6.5252, 7.4303, 1.5063]
  normal: [-0.0177, 0.9951, 0.0971]
  orientation: [-0.005967, 0.67186, 0.740625, -0.006577]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 585.3
  last_seen: 585.3
  observations:
  - text: '3.508'
    confidence: 0.96
    position: [6.5252, 7.4303, 1.5063]
    normal: [-0.0177, 0.9951, 0.0971]
    stamp: 585.3
    reprojection_error_px: 0.832
- id: placard_13
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3254, 15.9698, 1.5067]
  normal: [0.0097, -0.9919, 0.1265]
  orientation: [0.660846, 0.003225, 0.003663, 0.750506]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 682.5
  last_seen: 682.5
  observations:
  - text: '3.404'
    confidence: 0.96
    position: [-6.3254, 15.9698, 1.5067]
    normal: [0.0097, -0.9919, 0.1265]
    stamp: 682.5
    reprojection_error_px: 0.229
- id: placard_14
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7765, 15.97, 1.5068]
  normal: [0.0159, -0.9913, 0.1303]
  orientation: [0.659411, 0.005284, 0.006024, 0.75174]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 695.1
  last_seen: 695.1
  observations:
  - text: '3.402'
    confidence: 0.95
    position: [-8.7765, 15.97, 1.5068]
    normal: [0.0159, -0.9913, 0.1303]
    stamp: 695.1
    reprojection_error_px: 0.242
- id: placard_15
  text: '3.502'
  text_confidence: 1.0
  position: [-4.9758, 7.43, 1.5064]
  normal: [0.0028, 0.9905, 0.1374]
  orientation: [0.000932, 0.656745, 0.754111, 0.00107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 886.0
  last_seen: 886.0
  observations:
  - text: '3.502'
    confidence: 0.93
    position: [-4.9758, 7.43, 1.5064]
    normal: [0.0028, 0.9905, 0.1374]
    stamp: 886.0
    reprojection_error_px: 0.229
- id: placard_16
  text: 3.414A
  text_confidence: 1.0
  position: [6.7756, 8.8192, 1.5066]
  normal: [0.0, -0.9919, 0.1268]
  orientation: [0.660745, 7.0e-06, 8.0e-06, 0.75061]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 978.5
  last_seen: 978.5
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [6.7756, 8.8192, 1.5066]
    normal: [0.0, -0.9919, 0.1268]
    stamp: 978.5
    reprojection_error_px: 0.238
- id: placard_17
  text: '3.510'
  text_confidence: 1.0
  position: [9.1268, 7.4305, 1.5067]
  normal: [-0.0201, 0.9913, 0.1303]
  orientation: [-0.006678, 0.659399, 0.751725, -0.007613]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 990.6
  last_seen: 990.6
  observations:
  - text: '3.510'
    confidence: 0.96
    position: [9.1268, 7.4305, 1.5067]
    normal: [-0.0201, 0.9913, 0.1303]
    stamp: 990.6
    reprojection_error_px: 0.224
- id: placard_18
  text: '3.512'
  text_confidence: 1.0
  position: [14.1744, 7.4307, 1.5062]
  normal: [0.0157, 0.9946, 0.1029]
  orientation: [0.005285, 0.669704, 0.742586, 0.005861]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1049.9
  last_seen: 1049.9
  observations:
  - text: '3.512'
    confidence: 0.96
    position: [14.1744, 7.4307, 1.5062]
    normal: [0.0157, 0.9946, 0.1029]
    stamp: 1049.9
    reprojection_error_px: 0.566
- id: placard_19
  text: 3.516A
  text_confidence: 1.0
  position: [19.432, 3.6747, 1.5064]
  normal: [0.9918, -0.0044, 0.1275]
  orientation: [0.468071, 0.466012, 0.529744, 0.532085]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1153.4
  last_seen: 1153.4
  observations:
  - text: 3.516A
    confidence: 0.92
    position: [19.432, 3.6747, 1.5064]
    normal: [0.9918, -0.0044, 0.1275]
    stamp: 1153.4
    reprojection_error_px: 0.239
- id: placard_20
  text: 3.516B
  text_confidence: 1.0
  position: [25.6728, 7.1219, 1.5071]
  normal: [0.0234, -0.9913, 0.1295]
  orientation: [0.659679, 0.00777, 0.008851, 0.751455]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1198.5
  last_seen: 1198.5
  observations:
  - text: 3.516B
    confidence: 0.91
    position: [25.6728, 7.1219, 1.5071]
    normal: [0.0234, -0.9913, 0.1295]
    stamp: 1198.5
    reprojection_error_px: 0.297
- id: placard_21
  text: 3.414B
  text_confidence: 1.0
  position: [25.547, 8.8489, 1.5154]
  normal: [0.0655, -0.9969, 0.0426]
  orientation: [0.691509, 0.022699, 0.023688, 0.721622]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1210.1
  last_seen: 1210.1
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [25.547, 8.8489, 1.5154]
    normal: [0.0655, -0.9969, 0.0426]
    stamp: 1210.1
    reprojection_error_px: 0.094
- id: placard_22
  text: 3.436B
  text_confidence: 1.0
  position: [37.1142, 7.6629, 1.512]
  normal: [0.9948, 0.0604, 0.0816]
  orientation: [0.464425, 0.493465, 0.535519, 0.504004]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1319.1
  last_seen: 1319.1
  observations:
  - text: 3.436B
    confidence: 0.92
    position: [37.1142, 7.6629, 1.512]
    normal: [0.9948, 0.0604, 0.0816]
    stamp: 1319.1
    reprojection_error_px: 0.164
- id: placard_23
  text: 3.414A
  text_confidence: 1.0
  position: [12.7789, 13.2733, 1.5067]
  normal: [0.9903, 0.0176, 0.1381]
  orientation: [0.460056, 0.468289, 0.53812, 0.528659]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1612.6
  last_seen: 1612.6
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [12.7789, 13.2733, 1.5067]
    normal: [0.9903, 0.0176, 0.1381]
    stamp: 1612.6
    reprojection_error_px: 0.212
- id: placard_24
  text: 3.414B
  text_confidence: 1.0
  position: [17.973, 13.2718, 1.5072]
  normal: [-0.9928, 0.027, 0.1166]
  orientation: [0.463513, -0.476286, -0.535481, 0.521121]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1664.6
  last_seen: 1664.6
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [17.973, 13.2718, 1.5072]
    normal: [-0.9928, 0.027, 0.1166]
    stamp: 1664.6
    reprojection_error_px: 0.188
