format_version: 1
frame_id: map
placards:
- id: placard_0
  text: 3.414B
  text_confidence: 1.0
  position: [25.5618, 8.8608, 1.5088]
  normal: [0.0213, -0.9963, 0.0835]
  orientation: [0.676909, 0.007241, 0.007873, 0.735989]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 162.9
  last_seen: 1670.1
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [25.575, 8.8189, 1.5065]
    normal: [0.0105, -0.9914, 0.1306]
    stamp: 162.9
    reprojection_error_px: 0.223
  - text: 3.414B
    confidence: 0.94
    position: [25.5489, 8.9014, 1.511]
    normal: [0.0318, -0.9988, 0.0377]
    stamp: 1670.1
    reprojection_error_px: 0.114
- id: placard_1
  text: '3.512'
  text_confidence: 1.0
  position: [14.1711, 7.4269, 1.5077]
  normal: [0.035, 0.9915, 0.1252]
  orientation: [0.011684, 0.661263, 0.749946, 0.013251]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 252.5
  last_seen: 252.5
  observations:
  - text: '3.512'
    confidence: 0.75
    position: [14.1711, 7.4269, 1.5077]
    normal: [0.035, 0.9915, 0.1252]
    stamp: 252.5
    reprojection_error_px: 0.205
- id: placard_2
  text: '3.510'
  text_confidence: 1.0
  position: [9.1258, 7.4306, 1.5067]
  normal: [-0.0025, 0.9917, 0.1283]
  orientation: [-0.000818, 0.660173, 0.751112, -0.000931]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 364.7
  last_seen: 364.7
  observations:
  - text: '3.510'
    confidence: 0.96
    position: [9.1258, 7.4306, 1.5067]
    normal: [-0.0025, 0.9917, 0.1283]
    stamp: 364.7
    reprojection_error_px: 0.233
- id: placard_3
  text: '3.508'
  text_confidence: 1.0
  position: [6.5235, 7.4302, 1.5067]
  normal: [0.0109, 0.9921, 0.1252]
  orientation: [0.00362, 0.661364, 0.750045, 0.004105]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 377.5
  last_seen: 377.5
  observations:
  - text: '3.508'
    confidence: 0.96
    position: [6.5235, 7.4302, 1.5067]
    normal: [0.0109, 0.9921, 0.1252]
    stamp: 377.5
    reprojection_error_px: 0.217
- id: placard_4
  text: 3.414A
  text_confidence: 1.0
  position: [6.7716, 8.8246, 1.508]
  normal: [0.0428, -0.9922, 0.1168]
  orientation: [0.664394, 0.014307, 0.016088, 0.747073]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 429.9
  last_seen: 429.9
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [6.7716, 8.8246, 1.508]
    normal: [0.0428, -0.9922, 0.1168]
    stamp: 429.9
    reprojection_error_px: 0.209
- id: placard_5
  text: '3.412'
  text_confidence: 1.0
  position: [4.3731, 14.6271, 1.508]
  normal: [0.0122, 0.9934, 0.1144]
  orientation: [0.004097, 0.665425, 0.746439, 0.004596]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 531.1
  last_seen: 531.1
  observations:
  - text: '3.412'
    confidence: 0.96
    position: [4.3731, 14.6271, 1.508]
    normal: [0.0122, 0.9934, 0.1144]
    stamp: 531.1
    reprojection_error_px: 0.219
- id: placard_6
  text: '3.418'
  text_confidence: 1.0
  position: [8.9756, 15.9712, 1.5066]
  normal: [-0.0031, -0.9904, 0.1384]
  orientation: [0.656336, -0.001038, -0.001194, 0.754467]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 549.1
  last_seen: 549.1
  observations:
  - text: '3.418'
    confidence: 0.96
    position: [8.9756, 15.9712, 1.5066]
    normal: [-0.0031, -0.9904, 0.1384]
    stamp: 549.1
    reprojection_error_px: 0.208
- id: placard_7
  text: 3.414A
  text_confidence: 1.0
  position: [7.6745, 14.6307, 1.5068]
  normal: [0.0124, 0.9923, 0.1232]
  orientation: [0.004151, 0.662105, 0.749385, 0.004699]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 577.8
  last_seen: 577.8
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [7.6745, 14.6307, 1.5068]
    normal: [0.0124, 0.9923, 0.1232]
    stamp: 577.8
    reprojection_error_px: 0.226
- id: placard_8
  text: '3.422'
  text_confidence: 1.0
  position: [16.7282, 15.9719, 1.5075]
  normal: [-0.0338, -0.9918, 0.123]
  orientation: [0.662097, -0.011276, -0.01276, 0.749225]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 692.6
  last_seen: 692.6
  observations:
  - text: '3.422'
    confidence: 0.95
    position: [16.7282, 15.9719, 1.5075]
    normal: [-0.0338, -0.9918, 0.123]
    stamp: 692.6
    reprojection_error_px: 0.21
- id: placard_9
  text: '3.416'
  text_confidence: 1.0
  position: [6.5209, 15.9736, 1.508]
  normal: [0.0407, -0.9923, 0.117]
  orientation: [0.66432, 0.01362, 0.015319, 0.747167]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 721.7
  last_seen: 721.7
  observations:
  - text: '3.416'
    confidence: 0.96
    position: [6.5209, 15.9736, 1.508]
    normal: [0.0407, -0.9923, 0.117]
    stamp: 721.7
    reprojection_error_px: 0.203
- id: placard_10
  text: '3.404'
  text_confidence: 1.0
  position: [-6.325, 15.9694, 1.5066]
  normal: [0.0086, -0.992, 0.1262]
  orientation: [0.660996, 0.002855, 0.003241, 0.750377]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 854.7
  last_seen: 854.7
  observations:
  - text: '3.404'
    confidence: 0.95
    position: [-6.325, 15.9694, 1.5066]
    normal: [0.0086, -0.992, 0.1262]
    stamp: 854.7
    reprojection_error_px: 0.22
- id: placard_11
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7757, 15.9693, 1.5065]
  normal: [0.0021, -0.9925, 0.1226]
  orientation: [0.662333, 0.000689, 0.000779, 0.749209]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 894.0
  last_seen: 894.0
  observations:
  - text: '3.402'
    confidence: 0.95
    position: [-8.7757, 15.9693, 1.5065]
    normal: [0.0021, -0.9925, 0.1226]
    stamp: 894.0
    reprojection_error_px: 0.264
- id: placard_12
  text: '3.502'
  text_confidence: 1.0
  position: [-4.9755, 7.4304, 1.5063]
  normal: [0.0079, 0.9905, 0.1374]
  orientation: [0.002607, 0.656718, 0.754126, 0.002994]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 989.2
  last_seen: 989.2
  observations:
  - text: '3.502'
    confidence: 0.95
    position: [-4.9755, 7.4304, 1.5063]
    normal: [0.0079, 0.9905, 0.1374]
    stamp: 989.2
    reprojection_error_px: 0.241
- id: placard_13
  text: 3.414A
  text_confidence: 1.0
  position: [12.7796, 13.2742, 1.5065]
  normal: [0.9909, 0.0111, 0.1342]
  orientation: [0.462643, 0.467848, 0.535455, 0.529497]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1158.7
  last_seen: 1158.7
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [12.7796, 13.2742, 1.5065]
    normal: [0.9909, 0.0111, 0.1342]
    stamp: 1158.7
    reprojection_error_px: 0.258
- id: placard_14
  text: 3.414B
  text_confidence: 1.0
  position: [24.1733, 14.6297, 1.5069]
  normal: [0.0231, 0.9918, 0.1256]
  orientation: [0.007705, 0.661154, 0.75016, 0.008742]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1257.0
  last_seen: 1257.0
  observations:
  - text: 3.414B
    confidence: 0.89
    position: [24.1733, 14.6297, 1.5069]
    normal: [0.0231, 0.9918, 0.1256]
    stamp: 1257.0
    reprojection_error_px: 0.236
- id: placard_15
  text: '3.428'
  text_confidence: 1.0
  position: [28.1755, 14.6315, 1.5064]
  normal: [-0.0149, 0.9908, 0.1347]
  orientation: [-0.004947, 0.657747, 0.753201, -0.005665]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1372.9
  last_seen: 1372.9
  observations:
  - text: '3.428'
    confidence: 0.96
    position: [28.1755, 14.6315, 1.5064]
    normal: [-0.0149, 0.9908, 0.1347]
    stamp: 1372.9
    reprojection_error_px: 0.231
- id: placard_16
  text: '3.432'
  text_confidence: 1.0
  position: [32.1261, 15.9696, 1.5067]
  normal: [-0.0093, -0.9915, 0.1298]
  orientation: [0.659632, -0.003082, -0.003511, 0.751574]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1388.4
  last_seen: 1388.4
  observations:
  - text: '3.432'
    confidence: 0.95
    position: [32.1261, 15.9696, 1.5067]
    normal: [-0.0093, -0.9915, 0.1298]
    stamp: 1388.4
    reprojection_error_px: 0.222
- id: placard_17
  text: '3.430'
  text_confidence: 1.0
  position: [29.4757, 15.97, 1.5069]
  normal: [-0.0164, -0.9919, 0.1259]
  orientation: [0.661064, -0.005448, -0.006183, 0.750285]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1534.0
  last_seen: 1534.0
  observations:
  - text: '3.430'
    confidence: 0.95
    position: [29.4757, 15.97, 1.5069]
    normal: [-0.0164, -0.9919, 0.1259]
    stamp: 1534.0
    reprojection_error_px: 0.218
- id: placard_18
  text: 3.516B
  text_confidence: 1.0
  position: [25.6397, 7.1435, 1.517]
  normal: [0.055, -0.998, 0.031]
  orientation: [0.695792, 0.019167, 0.019771, 0.717716]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1670.1
  last_seen: 1670.1
  observations:
  - text: 3.516B
    confidence: 0.91
    position: [25.6397, 7.1435, 1.517]
    normal: [0.055, -0.998, 0.031]
    stamp: 1670.1
    reprojection_error_px: 0.109
