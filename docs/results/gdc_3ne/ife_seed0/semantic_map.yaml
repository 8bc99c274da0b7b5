format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '3.422'
  text_confidence: 1.0
  position: [16.7265, 15.9701, 1.5068]
  normal: [-0.0152, -0.9925, 0.121]
  orientation: [0.662936, -0.005086, -0.005744, 0.748637]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 16.1
  last_seen: 16.1
  observations:
  - text: '3.422'
    confidence: 0.96
    position: [16.7265, 15.9701, 1.5068]
    normal: [-0.0152, -0.9925, 0.121]
    stamp: 16.1
    reprojection_error_px: 0.206
- id: placard_1
  text: 3.414B
  text_confidence: 1.0
  position: [24.1741, 14.6311, 1.5064]
  normal: [0.0072, 0.9923, 0.1238]
  orientation: [0.002411, 0.661898, 0.749585, 0.00273]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 86.6
  last_seen: 86.6
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [24.1741, 14.6311, 1.5064]
    normal: [0.0072, 0.9923, 0.1238]
    stamp: 86.6
    reprojection_error_px: 0.245
- id: placard_2
  text: '3.426'
  text_confidence: 1.0
  position: [25.4736, 14.6268, 1.5066]
  normal: [0.0057, 0.9999, 0.0135]
  orientation: [0.002002, 0.702321, 0.711855, 0.002029]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 169.3
  last_seen: 169.3
  observations:
  - text: '3.426'
    confidence: 0.96
    position: [25.4736, 14.6268, 1.5066]
    normal: [0.0057, 0.9999, 0.0135]
    stamp: 169.3
    reprojection_error_px: 1.212
- id: placard_3
  text: '3.430'
  text_confidence: 1.0
  position: [29.4754, 15.9695, 1.5067]
  normal: [-0.014, -0.9919, 0.126]
  orientation: [0.66104, -0.004671, -0.005302, 0.750318]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 217.2
  last_seen: 217.2
  observations:
  - text: '3.430'
    confidence: 0.94
    position: [29.4754, 15.9695, 1.5067]
    normal: [-0.014, -0.9919, 0.126]
    stamp: 217.2
    reprojection_error_px: 0.23
- id: placard_4
  text: '3.432'
  text_confidence: 1.0
  position: [32.1263, 15.9692, 1.5065]
  normal: [-0.0099, -0.992, 0.1261]
  orientation: [0.661008, -0.003304, -0.003751, 0.750362]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 230.7
  last_seen: 230.7
  observations:
  - text: '3.432'
    confidence: 0.96
    position: [32.1263, 15.9692, 1.5065]
    normal: [-0.0099, -0.992, 0.1261]
    stamp: 230.7
    reprojection_error_px: 0.22
- id: placard_5
  text: 3.436A
  text_confidence: 1.0
  position: [34.7588, 14.8539, 1.5141]
  normal: [0.9966, 0.0628, 0.0532]
  orientation: [0.470973, 0.501603, 0.529015, 0.496712]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 323.3
  last_seen: 323.3
  observations:
  - text: 3.436A
    confidence: 0.92
    position: [34.7588, 14.8539, 1.5141]
    normal: [0.9966, 0.0628, 0.0532]
    stamp: 323.3
    reprojection_error_px: 0.119
- id: placard_6
  text: 3.436B
  text_confidence: 1.0
  position: [37.1217, 7.6683, 1.509]
  normal: [0.9936, 0.0514, 0.1008]
  orientation: [0.461697, 0.486222, 0.537999, 0.510863]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 419.2
  last_seen: 419.2
  observations:
  - text: 3.436B
    confidence: 0.92
    position: [37.1217, 7.6683, 1.509]
    normal: [0.9936, 0.0514, 0.1008]
    stamp: 419.2
    reprojection_error_px: 0.174
- id: placard_7
  text: '3.428'
  text_confidence: 1.0
  position: [28.1739, 14.631, 1.5065]
  normal: [0.0084, 0.9921, 0.1253]
  orientation: [0.002794, 0.661319, 0.750093, 0.003169]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 573.8
  last_seen: 573.8
  observations:
  - text: '3.428'
    confidence: 0.95
    position: [28.1739, 14.631, 1.5065]
    normal: [0.0084, 0.9921, 0.1253]
    stamp: 573.8
    reprojection_error_px: 0.222
- id: placard_8
  text: 3.414B
  text_confidence: 1.0
  position: [25.5757, 8.8195, 1.5066]
  normal: [-0.0022, -0.9925, 0.1223]
  orientation: [0.662453, -0.000724, -0.000819, 0.749103]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 765.9
  last_seen: 765.9
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [25.5757, 8.8195, 1.5066]
    normal: [-0.0022, -0.9925, 0.1223]
    stamp: 765.9
    reprojection_error_px: 0.21
- id: placard_9
  text: 3.516B
  text_confidence: 1.0
  position: [25.6722, 7.1216, 1.5071]
  normal: [0.0306, -0.992, 0.1221]
  orientation: [0.662451, 0.010228, 0.011563, 0.748946]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 812.3
  last_seen: 812.3
  observations:
  - text: 3.516B
    confidence: 0.92
    position: [25.6722, 7.1216, 1.5071]
    normal: [0.0306, -0.992, 0.1221]
    stamp: 812.3
    reprojection_error_px: 0.193
- id: placard_10
  text: 3.516A
  text_confidence: 1.0
  position: [19.4115, 3.6471, 1.5159]
  normal: [0.9978, 0.0553, 0.0365]
  orientation: [0.477004, 0.504191, 0.522951, 0.494753]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 893.2
  last_seen: 893.2
  observations:
  - text: 3.516A
    confidence: 0.91
    position: [19.4115, 3.6471, 1.5159]
    normal: [0.9978, 0.0553, 0.0365]
    stamp: 893.2
    reprojection_error_px: 0.141
- id: placard_11
  text: '3.512'
  text_confidence: 1.0
  position: [14.1636, 7.4154, 1.5112]
  normal: [0.0689, 0.9938, 0.0871]
  orientation: [0.023367, 0.675222, 0.736803, 0.025498]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 929.2
  last_seen: 929.2
  observations:
  - text: '3.512'
    confidence: 0.96
    position: [14.1636, 7.4154, 1.5112]
    normal: [0.0689, 0.9938, 0.0871]
    stamp: 929.2
    reprojection_error_px: 0.15
- id: placard_12
  text: '3.510'
  text_confidence: 1.0
  position: [9.1139, 7.4201, 1.5102]
  normal: [0.0908, 0.9915, 0.093]
  orientation: [0.030724, 0.672729, 0.738481, 0.033727]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 993.7
  last_seen: 993.7
  observations:
  - text: '3.510'
    confidence: 0.96
    position: [9.1139, 7.4201, 1.5102]
    normal: [0.0908, 0.9915, 0.093]
    stamp: 993.7
    reprojection_error_px: 0.214
- id: placard_13
  text: '3.508'
  text_confidence: 1.0
  position: [6.5005, 7.4037, 1.5149]
  normal: [0.0696, 0.9961, 0.0541]
  orientation: [0.023995, 0.687285, 0.72555, 0.02533]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1006.0
  last_seen: 1006.0
  observations:
  - text: '3.508'
    confidence: 0.96
    position: [6.5005, 7.4037, 1.5149]
    normal: [0.0696, 0.9961, 0.0541]
    stamp: 1006.0
    reprojection_error_px: 0.085
- id: placard_14
  text: 3.414A
  text_confidence: 1.0
  position: [6.7777, 8.8204, 1.507]
  normal: [-0.025, -0.9925, 0.1197]
  orientation: [0.663367, -0.008345, -0.009412, 0.748189]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1073.1
  last_seen: 1073.1
  observations:
  - text: 3.414A
    confidence: 0.9
    position: [6.7777, 8.8204, 1.507]
    normal: [-0.025, -0.9925, 0.1197]
    stamp: 1073.1
    reprojection_error_px: 0.208
- id: placard_15
  text: '3.416'
  text_confidence: 1.0
  position: [6.5255, 15.97, 1.5061]
  normal: [-0.0007, -0.9948, 0.1016]
  orientation: [0.670235, -0.000219, -0.000243, 0.742149]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1185.5
  last_seen: 1185.5
  observations:
  - text: '3.416'
    confidence: 0.95
    position: [6.5255, 15.97, 1.5061]
    normal: [-0.0007, -0.9948, 0.1016]
    stamp: 1185.5
    reprojection_error_px: 0.513
- id: placard_16
  text: '3.412'
  text_confidence: 1.0
  position: [4.3737, 14.627, 1.5078]
  normal: [0.0049, 0.9932, 0.1167]
  orientation: [0.001647, 0.664578, 0.747215, 0.001851]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1197.2
  last_seen: 1197.2
  observations:
  - text: '3.412'
    confidence: 0.96
    position: [4.3737, 14.627, 1.5078]
    normal: [0.0049, 0.9932, 0.1167]
    stamp: 1197.2
    reprojection_error_px: 0.222
- id: placard_17
  text: 3.414A
  text_confidence: 1.0
  position: [7.676, 14.6313, 1.5063]
  normal: [-0.0077, 0.9922, 0.1244]
  orientation: [-0.002582, 0.661665, 0.749789, -0.002926]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1260.5
  last_seen: 1260.5
  observations:
  - text: 3.414A
    confidence: 0.9
    position: [7.676, 14.6313, 1.5063]
    normal: [-0.0077, 0.9922, 0.1244]
    stamp: 1260.5
    reprojection_error_px: 0.212
- id: placard_18
  text: '3.502'
  text_confidence: 1.0
  position: [-4.9758, 7.4315, 1.5064]
  normal: [0.0042, 0.9923, 0.124]
  orientation: [0.001388, 0.661802, 0.749675, 0.001572]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1475.5
  last_seen: 1475.5
  observations:
  - text: '3.502'
    confidence: 0.96
    position: [-4.9758, 7.4315, 1.5064]
    normal: [0.0042, 0.9923, 0.124]
    stamp: 1475.5
    reprojection_error_px: 0.222
- id: placard_19
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3251, 15.9701, 1.5063]
  normal: [0.0082, -0.9918, 0.1273]
  orientation: [0.66058, 0.002742, 0.003117, 0.750744]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1571.0
  last_seen: 1571.0
  observations:
  - text: '3.404'
    confidence: 0.96
    position: [-6.3251, 15.9701, 1.5063]
    normal: [0.0082, -0.9918, 0.1273]
    stamp: 1571.0
    reprojection_error_px: 0.194
- id: placard_20
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7767, 15.9693, 1.5067]
  normal: [0.0135, -0.9926, 0.1205]
  orientation: [0.663113, 0.004504, 0.005084, 0.748488]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1583.5
  last_seen: 1583.5
  observations:
  - text: '3.402'
    confidence: 0.96
    position: [-8.7767, 15.9693, 1.5067]
    normal: [0.0135, -0.9926, 0.1205]
    stamp: 1583.5
    reprojection_error_px: 0.213
- id: placard_21
  text: '3.418'
  text_confidence: 1.0
  position: [8.9768, 15.9695, 1.5066]
  normal: [-0.0167, -0.9924, 0.1223]
  orientation: [0.662451, -0.005584, -0.006314, 0.749058]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1762.7
  last_seen: 1762.7
  observations:
  - text: '3.418'
    confidence: 0.96
    position: [8.9768, 15.9695, 1.5066]
    normal: [-0.0167, -0.9924, 0.1223]
    stamp: 1762.7
    reprojection_error_px: 0.222
- id: placard_22
  text: 3.414B
  text_confidence: 1.0
  position: [17.9709, 13.2756, 1.5067]
  normal: [-0.9911, -0.0173, 0.132]
  orientation: [0.469898, -0.461748, -0.527297, 0.536603]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1803.7
  last_seen: 1803.7
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [17.9709, 13.2756, 1.5067]
    normal: [-0.9911, -0.0173, 0.132]
    stamp: 1803.7
    reprojection_error_px: 0.233
- id: placard_23
  text: 3.414A
  text_confidence: 1.0
  position: [12.78, 13.2738, 1.5063]
  normal: [0.9919, 0.0099, 0.1263]
  orientation: [0.465015, 0.469701, 0.533286, 0.527966]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1872.0
  last_seen: 1872.0
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [12.78, 13.2738, 1.5063]
    normal: [0.9919, 0.0099, 0.1263]
    stamp: 1872.0
    reprojection_error_px: 0.196
- id: placard_24
  text: '3.420'
  text_confidence: 1.0
  position: [14.2752, 15.9692, 1.5065]
  normal: [-0.011, -0.9929, 0.1181]
  orientation: [0.664044, -0.003668, -0.00413, 0.747673]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1920.5
  last_seen: 1920.5
  observations:
  - text: '3.420'
    confidence: 0.96
    position: [14.2752, 15.9692, 1.5065]
    normal: [-0.011, -0.9929, 0.1181]
    stamp: 1920.5
    reprojection_error_px: 0.213
