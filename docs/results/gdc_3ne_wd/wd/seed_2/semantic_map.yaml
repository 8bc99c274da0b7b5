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
  position: [14.2812, 15.9754, 1.5072]
  normal: [-0.0865, -0.989, 0.1196]
  orientation: [0.662861, -0.028945, -0.03264, 0.747471]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3951.0
  last_seen: 3951.0
  observations:
  - text: '3.420'
    confidence: 0.96
    position: [14.2812, 15.9754, 1.5072]
    normal: [-0.0865, -0.989, 0.1196]
    stamp: 3951.0
    reprojection_error_px: 0.215
- id: placard_12
  text: '3.422'
  text_confidence: 1.0
  position: [16.7076, 15.9891, 1.5123]
  normal: [0.0987, -0.9916, 0.0839]
  orientation: [0.675947, 0.033552, 0.036497, 0.735281]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3991.7
  last_seen: 3991.7
  observations:
  - text: '3.422'
    confidence: 0.96
    position: [16.7076, 15.9891, 1.5123]
    normal: [0.0987, -0.9916, 0.0839]
    stamp: 3991.7
    reprojection_error_px: 0.176
- id: placard_13
  text: '3.418'
  text_confidence: 1.0
  position: [8.9732, 15.9728, 1.5072]
  normal: [0.0298, -0.9914, 0.1271]
  orientation: [0.660578, 0.009911, 0.011262, 0.750607]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4308.4
  last_seen: 4308.4
  observations:
  - text: '3.418'
    confidence: 0.94
    position: [8.9732, 15.9728, 1.5072]
    normal: [0.0298, -0.9914, 0.1271]
    stamp: 4308.4
    reprojection_error_px: 0.202
- id: placard_14
  text: 3.414A
  text_confidence: 1.0
  position: [7.6845, 14.61, 1.5104]
  normal: [-0.057, 0.9935, 0.0983]
  orientation: [-0.019227, 0.671186, 0.740736, -0.021219]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4329.8
  last_seen: 4329.8
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [7.6845, 14.61, 1.5104]
    normal: [-0.057, 0.9935, 0.0983]
    stamp: 4329.8
    reprojection_error_px: 0.11
- id: placard_15
  text: '3.502'
  text_confidence: 1.0
  position: [-4.9694, 7.4118, 1.5076]
  normal: [-0.0577, 0.9914, 0.1171]
  orientation: [-0.019308, 0.664145, 0.747039, -0.021718]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4569.6
  last_seen: 4569.6
  observations:
  - text: '3.502'
    confidence: 0.92
    position: [-4.9694, 7.4118, 1.5076]
    normal: [-0.0577, 0.9914, 0.1171]
    stamp: 4569.6
    reprojection_error_px: 0.109
- id: placard_16
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3259, 15.9828, 1.5058]
  normal: [0.0335, -0.9924, 0.1181]
  orientation: [0.663928, 0.011216, 0.01263, 0.747606]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4648.2
  last_seen: 4648.2
  observations:
  - text: '3.404'
    confidence: 0.95
    position: [-6.3259, 15.9828, 1.5058]
    normal: [0.0335, -0.9924, 0.1181]
    stamp: 4648.2
    reprojection_error_px: 0.095
- id: placard_17
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7752, 15.9611, 1.5038]
  normal: [-0.0616, -0.9858, 0.1565]
  orientation: [0.649106, -0.020268, -0.023733, 0.760057]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4759.1
  last_seen: 4759.1
  observations:
  - text: '3.402'
    confidence: 0.94
    position: [-8.7752, 15.9611, 1.5038]
    normal: [-0.0616, -0.9858, 0.1565]
    stamp: 4759.1
    reprojection_error_px: 0.261
- id: placard_18
  text: 3.436A
  text_confidence: 1.0
  position: [34.7513, 14.8619, 1.5093]
  normal: [0.9932, 0.0791, 0.0849]
  orientation: [0.458933, 0.496921, 0.541063, 0.4997]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5304.8
  last_seen: 5304.8
  observations:
  - text: 3.436A
    confidence: 0.9
    position: [34.7513, 14.8619, 1.5093]
    normal: [0.9932, 0.0791, 0.0849]
    stamp: 5304.8
    reprojection_error_px: 0.072
