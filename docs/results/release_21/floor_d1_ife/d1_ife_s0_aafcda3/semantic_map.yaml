format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '6.404'
  text_confidence: 1.0
  position: [33.8568, 9.6931, 1.5063]
  normal: [0.1816, -0.9768, 0.1138]
  orientation: [0.662849, 0.061096, 0.068493, 0.743106]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 8.9
  last_seen: 8.9
  observations:
  - text: '6.404'
    confidence: 0.95
    position: [33.8568, 9.6931, 1.5063]
    normal: [0.1816, -0.9768, 0.1138]
    stamp: 8.9
    reprojection_error_px: 0.531
- id: placard_1
  text: '6.405'
  text_confidence: 1.0
  position: [33.5147, 6.7853, 1.5059]
  normal: [-0.1755, 0.9742, 0.1422]
  orientation: [-0.05828, 0.652291, 0.752726, -0.067254]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 19.6
  last_seen: 19.6
  observations:
  - text: '6.405'
    confidence: 0.96
    position: [33.5147, 6.7853, 1.5059]
    normal: [-0.1755, 0.9742, 0.1422]
    stamp: 19.6
    reprojection_error_px: 0.298
- id: placard_2
  text: '6.402'
  text_confidence: 1.0
  position: [29.0848, 8.8421, 1.5041]
  normal: [0.1959, -0.9792, -0.0533]
  orientation: [0.722186, 0.071522, 0.067804, 0.684642]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 258.5
  last_seen: 258.5
  observations:
  - text: '6.402'
    confidence: 0.81
    position: [29.0848, 8.8421, 1.5041]
    normal: [0.1959, -0.9792, -0.0533]
    stamp: 258.5
    reprojection_error_px: 1.145
- id: placard_3
  text: '6.403'
  text_confidence: 1.0
  position: [26.8695, 5.6051, 1.5044]
  normal: [-0.164, 0.9854, -0.0451]
  orientation: [-0.059554, 0.720418, 0.68863, -0.056926]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 272.1
  last_seen: 272.1
  observations:
  - text: '6.403'
    confidence: 0.95
    position: [26.8695, 5.6051, 1.5044]
    normal: [-0.164, 0.9854, -0.0451]
    stamp: 272.1
    reprojection_error_px: 0.392
- id: placard_4
  text: '6.903'
  text_confidence: 1.0
  position: [22.3865, 4.8189, 1.5047]
  normal: [-0.1854, 0.9823, 0.0274]
  orientation: [-0.06496, 0.694303, 0.713628, -0.066768]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 409.7
  last_seen: 409.7
  observations:
  - text: '6.903'
    confidence: 0.4
    position: [22.3865, 4.8189, 1.5047]
    normal: [-0.1854, 0.9823, 0.0274]
    stamp: 409.7
    reprojection_error_px: 1.778
- id: placard_5
  text: '6.401'
  text_confidence: 1.0
  position: [13.2927, 3.1229, 1.5053]
  normal: [-0.1652, 0.9859, 0.0272]
  orientation: [-0.057812, 0.695018, 0.714198, -0.059407]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 773.8
  last_seen: 773.8
  observations:
  - text: '6.401'
    confidence: 0.87
    position: [13.2927, 3.1229, 1.5053]
    normal: [-0.1652, 0.9859, 0.0272]
    stamp: 773.8
    reprojection_error_px: 1.261
- id: placard_6
  text: '6.420'
  text_confidence: 0.0
  position: [11.0416, 4.8153, 1.5022]
  normal: [0.984, 0.1777, 0.0131]
  orientation: [0.450405, 0.539051, 0.54617, 0.456353]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 848.2
  last_seen: 848.2
  observations:
  - text: '6.420'
    confidence: 0.0
    position: [11.0416, 4.8153, 1.5022]
    normal: [0.984, 0.1777, 0.0131]
    stamp: 848.2
    reprojection_error_px: 0.367
- id: placard_7
  text: '6.401'
  text_confidence: 1.0
  position: [16.9687, 24.1722, 1.506]
  normal: [0.9791, 0.1876, 0.0783]
  orientation: [0.432497, 0.523234, 0.565966, 0.467819]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1142.6
  last_seen: 1142.6
  observations:
  - text: '6.401'
    confidence: 0.86
    position: [16.9687, 24.1722, 1.506]
    normal: [0.9791, 0.1876, 0.0783]
    stamp: 1142.6
    reprojection_error_px: 1.115
- id: placard_8
  text: '6.202'
  text_confidence: 1.0
  position: [19.3538, 26.4261, 1.5053]
  normal: [-0.9858, -0.1675, 0.011]
  orientation: [0.537291, -0.453689, -0.458694, 0.543218]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1154.3
  last_seen: 1154.3
  observations:
  - text: '6.202'
    confidence: 0.89
    position: [19.3538, 26.4261, 1.5053]
    normal: [-0.9858, -0.1675, 0.011]
    stamp: 1154.3
    reprojection_error_px: 1.508
- id: placard_9
  text: '6.202'
  text_confidence: 1.0
  position: [18.7923, 29.5774, 1.5043]
  normal: [-0.9838, -0.1736, -0.0444]
  orientation: [0.553604, -0.464475, -0.444278, 0.529531]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1204.3
  last_seen: 1204.3
  observations:
  - text: '6.202'
    confidence: 0.96
    position: [18.7923, 29.5774, 1.5043]
    normal: [-0.9838, -0.1736, -0.0444]
    stamp: 1204.3
    reprojection_error_px: 0.15
- id: placard_10
  text: '6.303'
  text_confidence: 1.0
  position: [15.8698, 30.3236, 1.5045]
  normal: [0.9842, 0.1754, -0.0245]
  orientation: [0.459536, 0.548686, 0.535426, 0.44843]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1296.0
  last_seen: 1296.0
  observations:
  - text: '6.303'
    confidence: 0.29
    position: [15.8698, 30.3236, 1.5045]
    normal: [0.9842, 0.1754, -0.0245]
    stamp: 1296.0
    reprojection_error_px: 0.047
- id: placard_11
  text: '6.394'
  text_confidence: 1.0
  position: [15.8747, 34.1049, 1.504]
  normal: [0.1152, -0.9915, 0.0605]
  orientation: [0.684222, 0.039628, 0.042104, 0.726978]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1339.2
  last_seen: 1339.2
  observations:
  - text: '6.394'
    confidence: 0.5
    position: [15.8747, 34.1049, 1.504]
    normal: [0.1152, -0.9915, 0.0605]
    stamp: 1339.2
    reprojection_error_px: 1.406
