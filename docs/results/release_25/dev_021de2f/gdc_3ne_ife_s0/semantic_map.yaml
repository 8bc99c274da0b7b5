format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '3.422'
  text_confidence: 1.0
  position: [16.7254, 15.949, 1.5001]
  normal: [0.0005, -1.0, 0.0]
  orientation: [0.707107, 0.00017, 0.00017, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 30.1
  last_seen: 30.1
  observations:
  - text: '3.422'
    confidence: 0.96
    position: [16.7254, 15.949, 1.5001]
    normal: [0.0005, -1.0, 0.0]
    stamp: 30.1
    reprojection_error_px: 0.214
- id: placard_1
  text: '3.420'
  text_confidence: 1.0
  position: [14.2744, 15.949, 1.5001]
  normal: [0.0011, -1.0, 0.0]
  orientation: [0.707107, 0.000381, 0.000381, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 66.1
  last_seen: 66.1
  observations:
  - text: '3.420'
    confidence: 0.95
    position: [14.2744, 15.949, 1.5001]
    normal: [0.0011, -1.0, 0.0]
    stamp: 66.1
    reprojection_error_px: 0.215
- id: placard_2
  text: 3.414B
  text_confidence: 1.0
  position: [24.1744, 14.651, 1.5001]
  normal: [0.0013, 1.0, 0.0]
  orientation: [0.000475, 0.707107, 0.707107, 0.000475]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 193.2
  last_seen: 193.2
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [24.1744, 14.651, 1.5001]
    normal: [0.0013, 1.0, 0.0]
    stamp: 193.2
    reprojection_error_px: 0.25
- id: placard_3
  text: '3.426'
  text_confidence: 1.0
  position: [25.4741, 14.653, 1.4996]
  normal: [-0.0004, 1.0, 0.0]
  orientation: [-0.000133, 0.707107, 0.707107, -0.000133]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 251.3
  last_seen: 251.3
  observations:
  - text: '3.426'
    confidence: 0.96
    position: [25.4741, 14.653, 1.4996]
    normal: [-0.0004, 1.0, 0.0]
    stamp: 251.3
    reprojection_error_px: 1.055
- id: placard_4
  text: '3.430'
  text_confidence: 1.0
  position: [29.4746, 15.949, 1.5001]
  normal: [0.0001, -1.0, 0.0]
  orientation: [0.707107, 5.1e-05, 5.1e-05, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 296.5
  last_seen: 296.5
  observations:
  - text: '3.430'
    confidence: 0.96
    position: [29.4746, 15.949, 1.5001]
    normal: [0.0001, -1.0, 0.0]
    stamp: 296.5
    reprojection_error_px: 0.231
- id: placard_5
  text: '3.428'
  text_confidence: 1.0
  position: [28.1744, 14.651, 1.5001]
  normal: [-0.0005, 1.0, 0.0]
  orientation: [-0.000179, 0.707107, 0.707107, -0.000179]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 307.3
  last_seen: 307.3
  observations:
  - text: '3.428'
    confidence: 0.96
    position: [28.1744, 14.651, 1.5001]
    normal: [-0.0005, 1.0, 0.0]
    stamp: 307.3
    reprojection_error_px: 0.214
- id: placard_6
  text: '3.432'
  text_confidence: 1.0
  position: [32.1256, 15.949, 1.5001]
  normal: [0.0007, -1.0, 0.0]
  orientation: [0.707107, 0.000264, 0.000264, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 362.6
  last_seen: 362.6
  observations:
  - text: '3.432'
    confidence: 0.96
    position: [32.1256, 15.949, 1.5001]
    normal: [0.0007, -1.0, 0.0]
    stamp: 362.6
    reprojection_error_px: 0.196
- id: placard_7
  text: 3.436B
  text_confidence: 1.0
  position: [37.1511, 7.6747, 1.5]
  normal: [1.0, 0.0007, 0.0]
  orientation: [0.499828, 0.500172, 0.500172, 0.499828]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 578.9
  last_seen: 578.9
  observations:
  - text: 3.436B
    confidence: 0.92
    position: [37.1511, 7.6747, 1.5]
    normal: [1.0, 0.0007, 0.0]
    stamp: 578.9
    reprojection_error_px: 0.116
- id: placard_8
  text: 3.414B
  text_confidence: 1.0
  position: [25.5755, 8.799, 1.5001]
  normal: [0.0009, -1.0, 0.0]
  orientation: [0.707107, 0.000317, 0.000317, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 662.8
  last_seen: 662.8
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [25.5755, 8.799, 1.5001]
    normal: [0.0009, -1.0, 0.0]
    stamp: 662.8
    reprojection_error_px: 0.209
- id: placard_9
  text: 3.414B
  text_confidence: 1.0
  position: [17.9491, 13.2745, 1.5001]
  normal: [-1.0, 0.0005, 0.0]
  orientation: [-0.499868, 0.500132, 0.500132, -0.499868]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 923.5
  last_seen: 923.5
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [17.9491, 13.2745, 1.5001]
    normal: [-1.0, 0.0005, 0.0]
    stamp: 923.5
    reprojection_error_px: 0.238
- id: placard_10
  text: 3.414A
  text_confidence: 1.0
  position: [12.801, 13.2745, 1.4999]
  normal: [1.0, 0.001, 0.0]
  orientation: [0.499762, 0.500238, 0.500238, 0.499762]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 938.0
  last_seen: 938.0
  observations:
  - text: 3.414A
    confidence: 0.88
    position: [12.801, 13.2745, 1.4999]
    normal: [1.0, 0.001, 0.0]
    stamp: 938.0
    reprojection_error_px: 0.178
- id: placard_11
  text: '3.418'
  text_confidence: 1.0
  position: [8.9756, 15.949, 1.5001]
  normal: [0.0004, -1.0, 0.0]
  orientation: [0.707107, 0.000156, 0.000156, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1031.3
  last_seen: 1031.3
  observations:
  - text: '3.418'
    confidence: 0.96
    position: [8.9756, 15.949, 1.5001]
    normal: [0.0004, -1.0, 0.0]
    stamp: 1031.3
    reprojection_error_px: 0.222
- id: placard_12
  text: '3.416'
  text_confidence: 1.0
  position: [6.5246, 15.9489, 1.4999]
  normal: [0.012, -0.9999, 0.0]
  orientation: [0.707094, 0.004226, 0.004226, 0.707094]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 1044.1
  last_seen: 2570.1
  observations:
  - text: '3.416'
    confidence: 0.96
    position: [6.5246, 15.949, 1.4998]
    normal: [0.0001, -1.0, 0.0]
    stamp: 1044.1
    reprojection_error_px: 0.598
  - text: '3.416'
    confidence: 0.94
    position: [6.5246, 15.9489, 1.5]
    normal: [0.024, -0.9997, 0.0]
    stamp: 2570.1
    reprojection_error_px: 0.083
- id: placard_13
  text: 3.414A
  text_confidence: 1.0
  position: [7.6756, 14.651, 1.5001]
  normal: [-0.0012, 1.0, 0.0]
  orientation: [-0.000433, 0.707107, 0.707107, -0.000433]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1054.8
  last_seen: 1054.8
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [7.6756, 14.651, 1.5001]
    normal: [-0.0012, 1.0, 0.0]
    stamp: 1054.8
    reprojection_error_px: 0.224
- id: placard_14
  text: '3.412'
  text_confidence: 1.0
  position: [4.3742, 14.653, 1.5001]
  normal: [-0.0004, 1.0, 0.0]
  orientation: [-0.000136, 0.707107, 0.707107, -0.000136]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1079.7
  last_seen: 1079.7
  observations:
  - text: '3.412'
    confidence: 0.96
    position: [4.3742, 14.653, 1.5001]
    normal: [-0.0004, 1.0, 0.0]
    stamp: 1079.7
    reprojection_error_px: 0.243
- id: placard_15
  text: '3.508'
  text_confidence: 1.0
  position: [6.5246, 7.451, 1.4999]
  normal: [0.0007, 1.0, 0.0]
  orientation: [0.00024, 0.707107, 0.707107, 0.00024]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1175.0
  last_seen: 1175.0
  observations:
  - text: '3.508'
    confidence: 0.96
    position: [6.5246, 7.451, 1.4999]
    normal: [0.0007, 1.0, 0.0]
    stamp: 1175.0
    reprojection_error_px: 0.394
- id: placard_16
  text: '3.510'
  text_confidence: 1.0
  position: [9.1255, 7.451, 1.5001]
  normal: [0.0004, 1.0, 0.0]
  orientation: [0.000126, 0.707107, 0.707107, 0.000126]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1187.4
  last_seen: 1187.4
  observations:
  - text: '3.510'
    confidence: 0.95
    position: [9.1255, 7.451, 1.5001]
    normal: [0.0004, 1.0, 0.0]
    stamp: 1187.4
    reprojection_error_px: 0.236
- id: placard_17
  text: 3.414A
  text_confidence: 1.0
  position: [6.7754, 8.799, 1.5]
  normal: [-0.0, -1.0, 0.0]
  orientation: [0.707107, -9.0e-06, -9.0e-06, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1246.3
  last_seen: 1246.3
  observations:
  - text: 3.414A
    confidence: 0.89
    position: [6.7754, 8.799, 1.5]
    normal: [-0.0, -1.0, 0.0]
    stamp: 1246.3
    reprojection_error_px: 0.226
- id: placard_18
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3244, 15.949, 1.5001]
  normal: [0.0009, -1.0, 0.0]
  orientation: [0.707107, 0.000308, 0.000308, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1492.4
  last_seen: 1492.4
  observations:
  - text: '3.404'
    confidence: 0.96
    position: [-6.3244, 15.949, 1.5001]
    normal: [0.0009, -1.0, 0.0]
    stamp: 1492.4
    reprojection_error_px: 0.224
- id: placard_19
  text: '3.502'
  text_confidence: 1.0
  position: [-4.9755, 7.451, 1.5001]
  normal: [0.0006, 1.0, 0.0]
  orientation: [0.000223, 0.707107, 0.707107, 0.000223]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1553.8
  last_seen: 1553.8
  observations:
  - text: '3.502'
    confidence: 0.95
    position: [-4.9755, 7.451, 1.5001]
    normal: [0.0006, 1.0, 0.0]
    stamp: 1553.8
    reprojection_error_px: 0.224
- id: placard_20
  text: '3.512'
  text_confidence: 1.0
  position: [14.1745, 7.451, 1.5001]
  normal: [0.0012, 1.0, 0.0]
  orientation: [0.000423, 0.707107, 0.707107, 0.000423]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1763.0
  last_seen: 1763.0
  observations:
  - text: '3.512'
    confidence: 0.96
    position: [14.1745, 7.451, 1.5001]
    normal: [0.0012, 1.0, 0.0]
    stamp: 1763.0
    reprojection_error_px: 0.213
- id: placard_21
  text: 3.516A
  text_confidence: 1.0
  position: [19.451, 3.6746, 1.5001]
  normal: [1.0, -0.0004, 0.0]
  orientation: [0.500088, 0.499912, 0.499912, 0.500088]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1868.4
  last_seen: 1868.4
  observations:
  - text: 3.516A
    confidence: 0.9
    position: [19.451, 3.6746, 1.5001]
    normal: [1.0, -0.0004, 0.0]
    stamp: 1868.4
    reprojection_error_px: 0.212
- id: placard_22
  text: 3.516B
  text_confidence: 1.0
  position: [25.6745, 7.099, 1.5001]
  normal: [0.0, -1.0, 0.0]
  orientation: [0.707107, 1.4e-05, 1.4e-05, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1898.2
  last_seen: 1898.2
  observations:
  - text: 3.516B
    confidence: 0.92
    position: [25.6745, 7.099, 1.5001]
    normal: [0.0, -1.0, 0.0]
    stamp: 1898.2
    reprojection_error_px: 0.193
- id: placard_23
  text: 3.436A
  text_confidence: 1.0
  position: [34.801, 14.8745, 1.5]
  normal: [1.0, -0.0003, 0.0]
  orientation: [0.500076, 0.499924, 0.499924, 0.500076]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2020.2
  last_seen: 2020.2
  observations:
  - text: 3.436A
    confidence: 0.91
    position: [34.801, 14.8745, 1.5]
    normal: [1.0, -0.0003, 0.0]
    stamp: 2020.2
    reprojection_error_px: 0.226
- id: placard_24
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7754, 15.949, 1.5001]
  normal: [-0.001, -1.0, 0.0]
  orientation: [0.707107, -0.000367, -0.000367, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2421.9
  last_seen: 2421.9
  observations:
  - text: '3.402'
    confidence: 0.95
    position: [-8.7754, 15.949, 1.5001]
    normal: [-0.001, -1.0, 0.0]
    stamp: 2421.9
    reprojection_error_px: 0.239
