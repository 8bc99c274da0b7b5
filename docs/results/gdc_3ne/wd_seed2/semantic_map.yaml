format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '3.432'
  text_confidence: 1.0
  position: [32.0924, 16.013, 1.5112]
  normal: [0.0555, -0.9973, 0.0472]
  orientation: [0.689939, 0.019189, 0.020118, 0.723334]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2171.5
  last_seen: 2171.5
  observations:
  - text: '3.432'
    confidence: 0.95
    position: [32.0924, 16.013, 1.5112]
    normal: [0.0555, -0.9973, 0.0472]
    stamp: 2171.5
    reprojection_error_px: 0.027
- id: placard_1
  text: '3.428'
  text_confidence: 1.0
  position: [28.1739, 14.6419, 1.5027]
  normal: [-0.0503, 0.9845, 0.1679]
  orientation: [-0.016471, 0.644805, 0.763921, -0.019514]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2225.4
  last_seen: 2225.4
  observations:
  - text: '3.428'
    confidence: 0.96
    position: [28.1739, 14.6419, 1.5027]
    normal: [-0.0503, 0.9845, 0.1679]
    stamp: 2225.4
    reprojection_error_px: 0.243
- id: placard_2
  text: 3.414B
  text_confidence: 1.0
  position: [24.1929, 14.5917, 1.5112]
  normal: [-0.0757, 0.995, 0.0649]
  orientation: [-0.02597, 0.683283, 0.729166, -0.027714]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2449.4
  last_seen: 2449.4
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [24.1929, 14.5917, 1.5112]
    normal: [-0.0757, 0.995, 0.0649]
    stamp: 2449.4
    reprojection_error_px: 0.108
- id: placard_3
  text: 3.414B
  text_confidence: 1.0
  position: [17.9979, 13.2842, 1.5085]
  normal: [-0.9935, -0.0729, 0.0878]
  orientation: [0.494697, -0.459728, -0.502056, 0.540245]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2827.6
  last_seen: 2827.6
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [17.9979, 13.2842, 1.5085]
    normal: [-0.9935, -0.0729, 0.0878]
    stamp: 2827.6
    reprojection_error_px: 0.107
- id: placard_4
  text: 3.414A
  text_confidence: 1.0
  position: [12.7673, 13.2772, 1.5064]
  normal: [0.9898, -0.0415, 0.1366]
  orientation: [0.474225, 0.454747, 0.521773, 0.544122]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2854.9
  last_seen: 2854.9
  observations:
  - text: 3.414A
    confidence: 0.92
    position: [12.7673, 13.2772, 1.5064]
    normal: [0.9898, -0.0415, 0.1366]
    stamp: 2854.9
    reprojection_error_px: 0.142
- id: placard_5
  text: '3.416'
  text_confidence: 0.7805
  position: [6.538, 15.9605, 1.5041]
  normal: [-0.0695, -0.9929, 0.0964]
  orientation: [0.671751, -0.023498, -0.025883, 0.739952]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 2924.9
  last_seen: 2953.5
  observations:
  - text: '3.816'
    confidence: 0.27
    position: [6.5695, 15.867, 1.494]
    normal: [-0.0879, -0.996, -0.0128]
    stamp: 2924.9
    reprojection_error_px: 0.002
  - text: '3.416'
    confidence: 0.96
    position: [6.5291, 15.9868, 1.507]
    normal: [-0.0642, -0.9898, 0.1269]
    stamp: 2953.5
    reprojection_error_px: 0.089
- id: placard_6
  text: '3.508'
  text_confidence: 1.0
  position: [6.5278, 7.4248, 1.5074]
  normal: [-0.0386, 0.9909, 0.1291]
  orientation: [-0.012838, 0.65975, 0.751233, -0.014618]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3246.7
  last_seen: 3246.7
  observations:
  - text: '3.508'
    confidence: 0.96
    position: [6.5278, 7.4248, 1.5074]
    normal: [-0.0386, 0.9909, 0.1291]
    stamp: 3246.7
    reprojection_error_px: 0.224
- id: placard_7
  text: 3.414A
  text_confidence: 1.0
  position: [6.7607, 8.849, 1.5116]
  normal: [0.0799, -0.9943, 0.0707]
  orientation: [0.681113, 0.02732, 0.029324, 0.731081]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3256.0
  last_seen: 3256.0
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [6.7607, 8.849, 1.5116]
    normal: [0.0799, -0.9943, 0.0707]
    stamp: 3256.0
    reprojection_error_px: 0.387
- id: placard_8
  text: '3.512'
  text_confidence: 1.0
  position: [14.2103, 7.3874, 1.5124]
  normal: [-0.0848, 0.9956, 0.0401]
  orientation: [-0.029426, 0.69215, 0.720502, -0.030631]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3327.6
  last_seen: 3327.6
  observations:
  - text: '3.512'
    confidence: 0.95
    position: [14.2103, 7.3874, 1.5124]
    normal: [-0.0848, 0.9956, 0.0401]
    stamp: 3327.6
    reprojection_error_px: 0.119
- id: placard_9
  text: 3.516B
  text_confidence: 1.0
  position: [25.7126, 7.1771, 1.5137]
  normal: [-0.0672, -0.9974, 0.026]
  orientation: [0.697452, -0.023456, -0.024075, 0.715843]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3500.5
  last_seen: 3500.5
  observations:
  - text: 3.516B
    confidence: 0.92
    position: [25.7126, 7.1771, 1.5137]
    normal: [-0.0672, -0.9974, 0.026]
    stamp: 3500.5
    reprojection_error_px: 0.024
- id: placard_10
  text: 3.516A
  text_confidence: 1.0
  position: [19.4012, 3.6857, 1.5091]
  normal: [0.9945, -0.0665, 0.0806]
  orientation: [0.495152, 0.463154, 0.502131, 0.536821]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3590.4
  last_seen: 3590.4
  observations:
  - text: 3.516A
    confidence: 0.9
    position: [19.4012, 3.6857, 1.5091]
    normal: [0.9945, -0.0665, 0.0806]
    stamp: 3590.4
    reprojection_error_px: 0.117
- id: placard_11
  text: '3.420'
  text_confidence: 1.0
  position: [14.2885, 15.9919, 1.5119]
  normal: [-0.0721, -0.9942, 0.0801]
  orientation: [0.677768, -0.024547, -0.026598, 0.734384]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3948.7
  last_seen: 3948.7
  observations:
  - text: '3.420'
    confidence: 0.95
    position: [14.2885, 15.9919, 1.5119]
    normal: [-0.0721, -0.9942, 0.0801]
    stamp: 3948.7
    reprojection_error_px: 0.131
- id: placard_12
  text: '3.422'
  text_confidence: 1.0
  position: [16.7012, 15.9983, 1.5151]
  normal: [0.0723, -0.9958, 0.0567]
  orientation: [0.686335, 0.024874, 0.026325, 0.726383]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3989.0
  last_seen: 3989.0
  observations:
  - text: '3.422'
    confidence: 0.95
    position: [16.7012, 15.9983, 1.5151]
    normal: [0.0723, -0.9958, 0.0567]
    stamp: 3989.0
    reprojection_error_px: 0.15
- id: placard_13
  text: '3.418'
  text_confidence: 1.0
  position: [8.9732, 15.973, 1.5073]
  normal: [0.0324, -0.9909, 0.1303]
  orientation: [0.659347, 0.010779, 0.012288, 0.751661]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4300.8
  last_seen: 4300.8
  observations:
  - text: '3.418'
    confidence: 0.96
    position: [8.9732, 15.973, 1.5073]
    normal: [0.0324, -0.9909, 0.1303]
    stamp: 4300.8
    reprojection_error_px: 0.203
- id: placard_14
  text: 3.414A
  text_confidence: 1.0
  position: [7.6828, 14.615, 1.5092]
  normal: [-0.0625, 0.9915, 0.1139]
  orientation: [-0.020936, 0.665293, 0.745919, -0.023474]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4322.1
  last_seen: 4322.1
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [7.6828, 14.615, 1.5092]
    normal: [-0.0625, 0.9915, 0.1139]
    stamp: 4322.1
    reprojection_error_px: 0.128
- id: placard_15
  text: '3.502'
  text_confidence: 1.0
  position: [-4.9693, 7.4111, 1.5076]
  normal: [-0.0679, 0.9902, 0.1224]
  orientation: [-0.02266, 0.662048, 0.74868, -0.025625]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4563.4
  last_seen: 4563.4
  observations:
  - text: '3.502'
    confidence: 0.93
    position: [-4.9693, 7.4111, 1.5076]
    normal: [-0.0679, 0.9902, 0.1224]
    stamp: 4563.4
    reprojection_error_px: 0.181
- id: placard_16
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3254, 15.9781, 1.505]
  normal: [0.033, -0.991, 0.1295]
  orientation: [0.659627, 0.010979, 0.012507, 0.751409]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4642.0
  last_seen: 4642.0
  observations:
  - text: '3.404'
    confidence: 0.96
    position: [-6.3254, 15.9781, 1.505]
    normal: [0.033, -0.991, 0.1295]
    stamp: 4642.0
    reprojection_error_px: 0.1
- id: placard_17
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7701, 15.9784, 1.5089]
  normal: [-0.055, -0.9919, 0.1148]
  orientation: [0.665041, -0.018428, -0.020679, 0.746293]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4754.1
  last_seen: 4754.1
  observations:
  - text: '3.402'
    confidence: 0.96
    position: [-8.7701, 15.9784, 1.5089]
    normal: [-0.055, -0.9919, 0.1148]
    stamp: 4754.1
    reprojection_error_px: 0.225
- id: placard_18
  text: 3.436A
  text_confidence: 1.0
  position: [34.7513, 14.8619, 1.5093]
  normal: [0.9933, 0.079, 0.0849]
  orientation: [0.45895, 0.496911, 0.541046, 0.499714]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5299.3
  last_seen: 5299.3
  observations:
  - text: 3.436A
    confidence: 0.9
    position: [34.7513, 14.8619, 1.5093]
    normal: [0.9933, 0.079, 0.0849]
    stamp: 5299.3
    reprojection_error_px: 0.075
