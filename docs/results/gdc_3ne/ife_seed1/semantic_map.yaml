format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '3.508'
  text_confidence: 1.0
  position: [6.5246, 7.4436, 1.5023]
  normal: [-0.0143, 0.999, 0.0426]
  orientation: [-0.00495, 0.691864, 0.721992, -0.005166]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 48.2
  last_seen: 48.2
  observations:
  - text: '3.508'
    confidence: 0.95
    position: [6.5246, 7.4436, 1.5023]
    normal: [-0.0143, 0.999, 0.0426]
    stamp: 48.2
    reprojection_error_px: 0.152
- id: placard_1
  text: '3.512'
  text_confidence: 1.0
  position: [14.1758, 7.4423, 1.5026]
  normal: [-0.0096, 0.9996, 0.0273]
  orientation: [-0.00334, 0.697382, 0.716684, -0.003433]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 138.8
  last_seen: 138.8
  observations:
  - text: '3.512'
    confidence: 0.96
    position: [14.1758, 7.4423, 1.5026]
    normal: [-0.0096, 0.9996, 0.0273]
    stamp: 138.8
    reprojection_error_px: 0.11
- id: placard_2
  text: 3.516A
  text_confidence: 1.0
  position: [19.4442, 3.6745, 1.5021]
  normal: [0.9993, -0.0003, 0.0377]
  orientation: [0.490555, 0.490395, 0.509264, 0.50943]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 242.8
  last_seen: 242.8
  observations:
  - text: 3.516A
    confidence: 0.92
    position: [19.4442, 3.6745, 1.5021]
    normal: [0.9993, -0.0003, 0.0377]
    stamp: 242.8
    reprojection_error_px: 0.116
- id: placard_3
  text: 3.414B
  text_confidence: 1.0
  position: [25.5756, 8.8033, 1.5013]
  normal: [-0.0006, -0.9985, 0.0539]
  orientation: [0.68778, -0.000214, -0.000226, 0.725919]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 313.6
  last_seen: 313.6
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [25.5756, 8.8033, 1.5013]
    normal: [-0.0006, -0.9985, 0.0539]
    stamp: 313.6
    reprojection_error_px: 0.087
- id: placard_4
  text: 3.414B
  text_confidence: 1.0
  position: [17.9574, 13.2749, 1.5026]
  normal: [-0.9991, -0.0043, 0.0418]
  orientation: [0.490485, -0.488384, -0.509249, 0.51144]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 405.0
  last_seen: 405.0
  observations:
  - text: 3.414B
    confidence: 0.9
    position: [17.9574, 13.2749, 1.5026]
    normal: [-0.9991, -0.0043, 0.0418]
    stamp: 405.0
    reprojection_error_px: 0.104
- id: placard_5
  text: 3.414A
  text_confidence: 1.0
  position: [12.7936, 13.2745, 1.5022]
  normal: [0.9988, -0.0003, 0.0485]
  orientation: [0.487809, 0.487656, 0.511893, 0.512054]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 419.7
  last_seen: 419.7
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [12.7936, 13.2745, 1.5022]
    normal: [0.9988, -0.0003, 0.0485]
    stamp: 419.7
    reprojection_error_px: 0.112
- id: placard_6
  text: '3.416'
  text_confidence: 1.0
  position: [6.5242, 15.9585, 1.5027]
  normal: [0.0019, -0.9993, 0.0371]
  orientation: [0.693865, 0.000673, 0.000698, 0.720105]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 472.7
  last_seen: 472.7
  observations:
  - text: '3.416'
    confidence: 0.96
    position: [6.5242, 15.9585, 1.5027]
    normal: [0.0019, -0.9993, 0.0371]
    stamp: 472.7
    reprojection_error_px: 0.104
- id: placard_7
  text: '3.418'
  text_confidence: 1.0
  position: [8.9755, 15.956, 1.502]
  normal: [-0.0038, -0.9996, 0.027]
  orientation: [0.697484, -0.001334, -0.00137, 0.716598]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 485.4
  last_seen: 485.4
  observations:
  - text: '3.418'
    confidence: 0.95
    position: [8.9755, 15.956, 1.502]
    normal: [-0.0038, -0.9996, 0.027]
    stamp: 485.4
    reprojection_error_px: 0.097
- id: placard_8
  text: '3.412'
  text_confidence: 1.0
  position: [4.3732, 14.641, 1.5029]
  normal: [0.0099, 0.9997, 0.0242]
  orientation: [0.003464, 0.698498, 0.715595, 0.003549]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 502.6
  last_seen: 502.6
  observations:
  - text: '3.412'
    confidence: 0.96
    position: [4.3732, 14.641, 1.5029]
    normal: [0.0099, 0.9997, 0.0242]
    stamp: 502.6
    reprojection_error_px: 0.651
- id: placard_9
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3248, 15.9537, 1.5016]
  normal: [-0.004, -0.9983, 0.0579]
  orientation: [0.686341, -0.001382, -0.001464, 0.727277]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 634.9
  last_seen: 634.9
  observations:
  - text: '3.404'
    confidence: 0.96
    position: [-6.3248, 15.9537, 1.5016]
    normal: [-0.004, -0.9983, 0.0579]
    stamp: 634.9
    reprojection_error_px: 0.203
- id: placard_10
  text: '3.422'
  text_confidence: 1.0
  position: [16.7254, 15.9555, 1.5018]
  normal: [-0.0021, -0.9996, 0.0279]
  orientation: [0.697167, -0.000729, -0.00075, 0.716908]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 943.4
  last_seen: 943.4
  observations:
  - text: '3.422'
    confidence: 0.94
    position: [16.7254, 15.9555, 1.5018]
    normal: [-0.0021, -0.9996, 0.0279]
    stamp: 943.4
    reprojection_error_px: 0.16
- id: placard_11
  text: 3.414B
  text_confidence: 1.0
  position: [24.1752, 14.6443, 1.5019]
  normal: [-0.0114, 0.9993, 0.0361]
  orientation: [-0.003958, 0.694201, 0.719759, -0.004104]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1039.6
  last_seen: 1039.6
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [24.1752, 14.6443, 1.5019]
    normal: [-0.0114, 0.9993, 0.0361]
    stamp: 1039.6
    reprojection_error_px: 0.122
- id: placard_12
  text: '3.428'
  text_confidence: 1.0
  position: [28.1732, 14.6413, 1.503]
  normal: [0.0119, 0.9996, 0.0251]
  orientation: [0.004151, 0.698179, 0.715899, 0.004257]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1117.0
  last_seen: 1117.0
  observations:
  - text: '3.428'
    confidence: 0.96
    position: [28.1732, 14.6413, 1.503]
    normal: [0.0119, 0.9996, 0.0251]
    stamp: 1117.0
    reprojection_error_px: 0.073
- id: placard_13
  text: '3.432'
  text_confidence: 1.0
  position: [32.1248, 15.957, 1.502]
  normal: [0.0001, -0.9999, 0.0139]
  orientation: [0.702182, 2.3e-05, 2.4e-05, 0.711998]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1132.3
  last_seen: 1132.3
  observations:
  - text: '3.432'
    confidence: 0.96
    position: [32.1248, 15.957, 1.502]
    normal: [0.0001, -0.9999, 0.0139]
    stamp: 1132.3
    reprojection_error_px: 0.423
- id: placard_14
  text: '3.430'
  text_confidence: 1.0
  position: [29.4744, 15.9554, 1.5018]
  normal: [-0.0052, -0.9995, 0.0299]
  orientation: [0.696446, -0.001819, -0.001874, 0.717604]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1443.5
  last_seen: 1443.5
  observations:
  - text: '3.430'
    confidence: 0.95
    position: [29.4744, 15.9554, 1.5018]
    normal: [-0.0052, -0.9995, 0.0299]
    stamp: 1443.5
    reprojection_error_px: 0.129
- id: placard_15
  text: 3.414A
  text_confidence: 1.0
  position: [7.6748, 14.6436, 1.5023]
  normal: [0.0093, 0.9992, 0.0385]
  orientation: [0.003235, 0.693367, 0.720569, 0.003362]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1716.5
  last_seen: 1716.5
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [7.6748, 14.6436, 1.5023]
    normal: [0.0093, 0.9992, 0.0385]
    stamp: 1716.5
    reprojection_error_px: 0.09
