format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '3.422'
  text_confidence: 1.0
  position: [16.7265, 15.9691, 1.5065]
  normal: [-0.0144, -0.9923, 0.1231]
  orientation: [0.662148, -0.0048, -0.005432, 0.749338]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 16.1
  last_seen: 16.1
  observations:
  - text: '3.422'
    confidence: 0.96
    position: [16.7265, 15.9691, 1.5065]
    normal: [-0.0144, -0.9923, 0.1231]
    stamp: 16.1
    reprojection_error_px: 0.211
- id: placard_1
  text: '3.420'
  text_confidence: 1.0
  position: [14.2739, 15.9697, 1.5067]
  normal: [0.01, -0.9922, 0.1242]
  orientation: [0.661741, 0.003342, 0.003786, 0.749715]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 29.2
  last_seen: 29.2
  observations:
  - text: '3.420'
    confidence: 0.96
    position: [14.2739, 15.9697, 1.5067]
    normal: [0.01, -0.9922, 0.1242]
    stamp: 29.2
    reprojection_error_px: 0.214
- id: placard_2
  text: 3.414B
  text_confidence: 1.0
  position: [24.1753, 14.6304, 1.506]
  normal: [-0.0038, 0.9906, 0.1367]
  orientation: [-0.001248, 0.656983, 0.753903, -0.001432]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 146.5
  last_seen: 146.5
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [24.1753, 14.6304, 1.506]
    normal: [-0.0038, 0.9906, 0.1367]
    stamp: 146.5
    reprojection_error_px: 0.203
- id: placard_3
  text: '3.418'
  text_confidence: 1.0
  position: [8.9744, 15.9699, 1.5068]
  normal: [0.0157, -0.9923, 0.1232]
  orientation: [0.662107, 0.005231, 0.00592, 0.749368]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 281.1
  last_seen: 281.1
  observations:
  - text: '3.418'
    confidence: 0.96
    position: [8.9744, 15.9699, 1.5068]
    normal: [0.0157, -0.9923, 0.1232]
    stamp: 281.1
    reprojection_error_px: 0.211
- id: placard_4
  text: '3.416'
  text_confidence: 1.0
  position: [6.5235, 15.9689, 1.5066]
  normal: [0.0165, -0.9919, 0.1259]
  orientation: [0.661062, 0.00549, 0.006231, 0.750285]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 294.3
  last_seen: 294.3
  observations:
  - text: '3.416'
    confidence: 0.96
    position: [6.5235, 15.9689, 1.5066]
    normal: [0.0165, -0.9919, 0.1259]
    stamp: 294.3
    reprojection_error_px: 0.237
- id: placard_5
  text: '3.412'
  text_confidence: 1.0
  position: [4.3726, 14.6261, 1.508]
  normal: [0.0157, 0.9938, 0.1098]
  orientation: [0.005255, 0.667126, 0.744903, 0.005868]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 306.1
  last_seen: 306.1
  observations:
  - text: '3.412'
    confidence: 0.95
    position: [4.3726, 14.6261, 1.508]
    normal: [0.0157, 0.9938, 0.1098]
    stamp: 306.1
    reprojection_error_px: 0.187
- id: placard_6
  text: 3.414A
  text_confidence: 1.0
  position: [7.6761, 14.6312, 1.5064]
  normal: [-0.0074, 0.992, 0.1257]
  orientation: [-0.002463, 0.661177, 0.750221, -0.002795]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 320.7
  last_seen: 320.7
  observations:
  - text: 3.414A
    confidence: 0.86
    position: [7.6761, 14.6312, 1.5064]
    normal: [-0.0074, 0.992, 0.1257]
    stamp: 320.7
    reprojection_error_px: 0.216
- id: placard_7
  text: '3.508'
  text_confidence: 1.0
  position: [6.5241, 7.4314, 1.5057]
  normal: [0.0165, 0.9976, 0.0674]
  orientation: [0.005657, 0.682828, 0.730532, 0.006052]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 612.0
  last_seen: 612.0
  observations:
  - text: '3.508'
    confidence: 0.96
    position: [6.5241, 7.4314, 1.5057]
    normal: [0.0165, 0.9976, 0.0674]
    stamp: 612.0
    reprojection_error_px: 1.191
- id: placard_8
  text: '3.510'
  text_confidence: 1.0
  position: [9.1261, 7.4308, 1.5065]
  normal: [-0.0079, 0.9919, 0.127]
  orientation: [-0.002626, 0.660664, 0.750671, -0.002984]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 624.5
  last_seen: 624.5
  observations:
  - text: '3.510'
    confidence: 0.95
    position: [9.1261, 7.4308, 1.5065]
    normal: [-0.0079, 0.9919, 0.127]
    stamp: 624.5
    reprojection_error_px: 0.217
- id: placard_9
  text: 3.414A
  text_confidence: 1.0
  position: [6.7749, 8.8186, 1.5064]
  normal: [0.0078, -0.9921, 0.1251]
  orientation: [0.661393, 0.002608, 0.002958, 0.750029]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 654.5
  last_seen: 654.5
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [6.7749, 8.8186, 1.5064]
    normal: [0.0078, -0.9921, 0.1251]
    stamp: 654.5
    reprojection_error_px: 0.233
- id: placard_10
  text: '3.512'
  text_confidence: 1.0
  position: [14.1816, 7.4216, 1.5096]
  normal: [-0.0558, 0.9935, 0.0988]
  orientation: [-0.018834, 0.670991, 0.740935, -0.020797]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 734.7
  last_seen: 734.7
  observations:
  - text: '3.512'
    confidence: 0.96
    position: [14.1816, 7.4216, 1.5096]
    normal: [-0.0558, 0.9935, 0.0988]
    stamp: 734.7
    reprojection_error_px: 0.192
- id: placard_11
  text: 3.516A
  text_confidence: 1.0
  position: [19.4306, 3.6758, 1.5066]
  normal: [0.992, -0.019, 0.1248]
  orientation: [0.472226, 0.463277, 0.525175, 0.53532]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 842.0
  last_seen: 842.0
  observations:
  - text: 3.516A
    confidence: 0.92
    position: [19.4306, 3.6758, 1.5066]
    normal: [0.992, -0.019, 0.1248]
    stamp: 842.0
    reprojection_error_px: 0.217
- id: placard_12
  text: 3.516B
  text_confidence: 1.0
  position: [25.6712, 7.1233, 1.5076]
  normal: [0.04, -0.9924, 0.1164]
  orientation: [0.664559, 0.013386, 0.015046, 0.746964]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 883.6
  last_seen: 883.6
  observations:
  - text: 3.516B
    confidence: 0.91
    position: [25.6712, 7.1233, 1.5076]
    normal: [0.04, -0.9924, 0.1164]
    stamp: 883.6
    reprojection_error_px: 0.204
- id: placard_13
  text: 3.414B
  text_confidence: 1.0
  position: [25.5508, 8.8419, 1.5147]
  normal: [0.0632, -0.9969, 0.046]
  orientation: [0.690292, 0.021844, 0.022873, 0.722839]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 896.0
  last_seen: 896.0
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [25.5508, 8.8419, 1.5147]
    normal: [0.0632, -0.9969, 0.046]
    stamp: 896.0
    reprojection_error_px: 0.108
- id: placard_14
  text: 3.436B
  text_confidence: 1.0
  position: [37.1249, 7.6689, 1.5091]
  normal: [0.9942, 0.0472, 0.0968]
  orientation: [0.46378, 0.48634, 0.535914, 0.511055]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 999.2
  last_seen: 999.2
  observations:
  - text: 3.436B
    confidence: 0.92
    position: [37.1249, 7.6689, 1.5091]
    normal: [0.9942, 0.0472, 0.0968]
    stamp: 999.2
    reprojection_error_px: 0.212
- id: placard_15
  text: '3.432'
  text_confidence: 1.0
  position: [32.1068, 15.9894, 1.5138]
  normal: [0.0662, -0.996, 0.0594]
  orientation: [0.685418, 0.02275, 0.024143, 0.727394]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1073.7
  last_seen: 1073.7
  observations:
  - text: '3.432'
    confidence: 0.96
    position: [32.1068, 15.9894, 1.5138]
    normal: [0.0662, -0.996, 0.0594]
    stamp: 1073.7
    reprojection_error_px: 0.146
- id: placard_16
  text: '3.430'
  text_confidence: 1.0
  position: [29.474, 15.9692, 1.5066]
  normal: [0.0081, -0.9917, 0.1284]
  orientation: [0.66015, 0.002681, 0.00305, 0.751123]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1086.7
  last_seen: 1086.7
  observations:
  - text: '3.430'
    confidence: 0.96
    position: [29.474, 15.9692, 1.5066]
    normal: [0.0081, -0.9917, 0.1284]
    stamp: 1086.7
    reprojection_error_px: 0.24
- id: placard_17
  text: '3.428'
  text_confidence: 1.0
  position: [28.1733, 14.6311, 1.5066]
  normal: [0.0146, 0.9924, 0.1225]
  orientation: [0.004863, 0.662357, 0.749152, 0.0055]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1097.2
  last_seen: 1097.2
  observations:
  - text: '3.428'
    confidence: 0.96
    position: [28.1733, 14.6311, 1.5066]
    normal: [0.0146, 0.9924, 0.1225]
    stamp: 1097.2
    reprojection_error_px: 0.219
- id: placard_18
  text: '3.426'
  text_confidence: 1.0
  position: [25.4724, 14.6251, 1.5083]
  normal: [0.0154, 0.994, 0.108]
  orientation: [0.005169, 0.667815, 0.744287, 0.005761]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1110.7
  last_seen: 1110.7
  observations:
  - text: '3.426'
    confidence: 0.96
    position: [25.4724, 14.6251, 1.5083]
    normal: [0.0154, 0.994, 0.108]
    stamp: 1110.7
    reprojection_error_px: 0.189
- id: placard_19
  text: 3.436A
  text_confidence: 1.0
  position: [34.7766, 14.878, 1.5077]
  normal: [0.9929, -0.0381, 0.1127]
  orientation: [0.479932, 0.461872, 0.517209, 0.537433]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1361.8
  last_seen: 1361.8
  observations:
  - text: 3.436A
    confidence: 0.91
    position: [34.7766, 14.878, 1.5077]
    normal: [0.9929, -0.0381, 0.1127]
    stamp: 1361.8
    reprojection_error_px: 0.188
- id: placard_20
  text: 3.414A
  text_confidence: 1.0
  position: [12.7818, 13.2754, 1.5063]
  normal: [0.9922, -0.0107, 0.1244]
  orientation: [0.470397, 0.465339, 0.527309, 0.533041]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1581.6
  last_seen: 1581.6
  observations:
  - text: 3.414A
    confidence: 0.9
    position: [12.7818, 13.2754, 1.5063]
    normal: [0.9922, -0.0107, 0.1244]
    stamp: 1581.6
    reprojection_error_px: 0.221
- id: placard_21
  text: 3.414B
  text_confidence: 1.0
  position: [17.9779, 13.2808, 1.5089]
  normal: [-0.9929, -0.0534, 0.1059]
  orientation: [0.48532, -0.459899, -0.511486, 0.539758]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1646.6
  last_seen: 1646.6
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [17.9779, 13.2808, 1.5089]
    normal: [-0.9929, -0.0534, 0.1059]
    stamp: 1646.6
    reprojection_error_px: 0.167
- id: placard_22
  text: '3.502'
  text_confidence: 1.0
  position: [-4.9763, 7.4305, 1.5068]
  normal: [0.0084, 0.9927, 0.12]
  orientation: [0.002805, 0.663306, 0.748337, 0.003165]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1904.0
  last_seen: 1904.0
  observations:
  - text: '3.502'
    confidence: 0.96
    position: [-4.9763, 7.4305, 1.5068]
    normal: [0.0084, 0.9927, 0.12]
    stamp: 1904.0
    reprojection_error_px: 0.236
- id: placard_23
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3236, 15.9697, 1.5054]
  normal: [-0.0196, -0.9985, 0.0506]
  orientation: [0.688962, -0.006753, -0.007104, 0.724731]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1983.5
  last_seen: 1983.5
  observations:
  - text: '3.404'
    confidence: 0.96
    position: [-6.3236, 15.9697, 1.5054]
    normal: [-0.0196, -0.9985, 0.0506]
    stamp: 1983.5
    reprojection_error_px: 1.144
- id: placard_24
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7765, 15.9683, 1.5064]
  normal: [0.0151, -0.9921, 0.1247]
  orientation: [0.661514, 0.005036, 0.005708, 0.749894]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1995.8
  last_seen: 1995.8
  observations:
  - text: '3.402'
    confidence: 0.96
    position: [-8.7765, 15.9683, 1.5064]
    normal: [0.0151, -0.9921, 0.1247]
    stamp: 1995.8
    reprojection_error_px: 0.227
