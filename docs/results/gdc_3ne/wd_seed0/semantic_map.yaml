format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '3.512'
  text_confidence: 1.0
  position: [14.1734, 7.4199, 1.5061]
  normal: [0.0209, 0.9922, 0.1231]
  orientation: [0.006964, 0.662132, 0.749313, 0.007881]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1986.3
  last_seen: 1986.3
  observations:
  - text: '3.512'
    confidence: 0.96
    position: [14.1734, 7.4199, 1.5061]
    normal: [0.0209, 0.9922, 0.1231]
    stamp: 1986.3
    reprojection_error_px: 0.342
- id: placard_1
  text: 3.414B
  text_confidence: 1.0
  position: [25.5399, 8.8599, 1.5153]
  normal: [0.0633, -0.9974, 0.033]
  orientation: [0.694995, 0.022037, 0.022776, 0.718316]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2192.1
  last_seen: 2192.1
  observations:
  - text: 3.414B
    confidence: 0.9
    position: [25.5399, 8.8599, 1.5153]
    normal: [0.0633, -0.9974, 0.033]
    stamp: 2192.1
    reprojection_error_px: 0.033
- id: placard_2
  text: '3.422'
  text_confidence: 1.0
  position: [16.7209, 15.9766, 1.5083]
  normal: [0.0514, -0.9922, 0.1138]
  orientation: [0.665431, 0.017218, 0.019303, 0.746011]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2458.1
  last_seen: 2458.1
  observations:
  - text: '3.422'
    confidence: 0.95
    position: [16.7209, 15.9766, 1.5083]
    normal: [0.0514, -0.9922, 0.1138]
    stamp: 2458.1
    reprojection_error_px: 0.218
- id: placard_3
  text: 3.414B
  text_confidence: 1.0
  position: [24.1749, 14.6265, 1.5044]
  normal: [-0.0287, 0.988, 0.152]
  orientation: [-0.009471, 0.651095, 0.758857, -0.011038]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2603.2
  last_seen: 2603.2
  observations:
  - text: 3.414B
    confidence: 0.89
    position: [24.1749, 14.6265, 1.5044]
    normal: [-0.0287, 0.988, 0.152]
    stamp: 2603.2
    reprojection_error_px: 0.098
- id: placard_4
  text: '3.412'
  text_confidence: 1.0
  position: [4.3447, 14.6209, 1.5082]
  normal: [0.0461, 0.9989, 0.0122]
  orientation: [0.016212, 0.702608, 0.711203, 0.01641]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3084.4
  last_seen: 3084.4
  observations:
  - text: '3.412'
    confidence: 0.95
    position: [4.3447, 14.6209, 1.5082]
    normal: [0.0461, 0.9989, 0.0122]
    stamp: 3084.4
    reprojection_error_px: 0.042
- id: placard_5
  text: '3.416'
  text_confidence: 1.0
  position: [6.5823, 15.8289, 1.4895]
  normal: [-0.0694, -0.9975, -0.0088]
  orientation: [0.709794, -0.024668, -0.024451, 0.703552]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 3134.7
  last_seen: 3251.2
  observations:
  - text: '3.416'
    confidence: 0.0
    position: [6.5296, 15.9221, 1.4951]
    normal: [0.0516, -0.9701, 0.2371]
    stamp: 3134.7
    reprojection_error_px: 0.181
  - text: '3.416'
    confidence: 0.94
    position: [6.5851, 15.8239, 1.4892]
    normal: [-0.0757, -0.9969, -0.0219]
    stamp: 3251.2
    reprojection_error_px: 0.031
- id: placard_6
  text: 3.414A
  text_confidence: 1.0
  position: [6.7706, 8.8288, 1.5078]
  normal: [0.052, -0.9925, 0.1108]
  orientation: [0.666568, 0.017438, 0.019489, 0.744986]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3294.1
  last_seen: 3294.1
  observations:
  - text: 3.414A
    confidence: 0.9
    position: [6.7706, 8.8288, 1.5078]
    normal: [0.052, -0.9925, 0.1108]
    stamp: 3294.1
    reprojection_error_px: 0.129
- id: placard_7
  text: '3.508'
  text_confidence: 1.0
  position: [6.523, 7.428, 1.5066]
  normal: [0.0188, 0.9911, 0.132]
  orientation: [0.006252, 0.658753, 0.752299, 0.00714]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3302.3
  last_seen: 3302.3
  observations:
  - text: '3.508'
    confidence: 0.96
    position: [6.523, 7.428, 1.5066]
    normal: [0.0188, 0.9911, 0.132]
    stamp: 3302.3
    reprojection_error_px: 0.201
- id: placard_8
  text: '3.510'
  text_confidence: 1.0
  position: [9.123, 7.4259, 1.5069]
  normal: [0.0334, 0.9912, 0.1278]
  orientation: [0.011114, 0.660302, 0.750812, 0.012637]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3663.6
  last_seen: 3663.6
  observations:
  - text: '3.510'
    confidence: 0.95
    position: [9.123, 7.4259, 1.5069]
    normal: [0.0334, 0.9912, 0.1278]
    stamp: 3663.6
    reprojection_error_px: 0.169
- id: placard_9
  text: '3.432'
  text_confidence: 1.0
  position: [32.0919, 16.0076, 1.5169]
  normal: [0.0509, -0.9983, 0.03]
  orientation: [0.696196, 0.017739, 0.018279, 0.7174]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4228.9
  last_seen: 4228.9
  observations:
  - text: '3.432'
    confidence: 0.96
    position: [32.0919, 16.0076, 1.5169]
    normal: [0.0509, -0.9983, 0.03]
    stamp: 4228.9
    reprojection_error_px: 0.054
- id: placard_10
  text: '3.430'
  text_confidence: 1.0
  position: [29.4867, 15.9893, 1.5107]
  normal: [-0.0998, -0.9899, 0.1008]
  orientation: [0.66969, -0.033669, -0.037252, 0.740941]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4266.5
  last_seen: 4266.5
  observations:
  - text: '3.430'
    confidence: 0.96
    position: [29.4867, 15.9893, 1.5107]
    normal: [-0.0998, -0.9899, 0.1008]
    stamp: 4266.5
    reprojection_error_px: 0.201
- id: placard_11
  text: '3.428'
  text_confidence: 1.0
  position: [28.1779, 14.6309, 1.5059]
  normal: [-0.0874, 0.9868, 0.1361]
  orientation: [-0.029006, 0.656574, 0.752969, -0.033265]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4282.2
  last_seen: 4282.2
  observations:
  - text: '3.428'
    confidence: 0.96
    position: [28.1779, 14.6309, 1.5059]
    normal: [-0.0874, 0.9868, 0.1361]
    stamp: 4282.2
    reprojection_error_px: 0.209
- id: placard_12
  text: 3.436A
  text_confidence: 1.0
  position: [34.7606, 14.8824, 1.507]
  normal: [0.9836, -0.1139, 0.1399]
  orientation: [0.489656, 0.43622, 0.502185, 0.563702]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4723.1
  last_seen: 4723.1
  observations:
  - text: 3.436A
    confidence: 0.87
    position: [34.7606, 14.8824, 1.507]
    normal: [0.9836, -0.1139, 0.1399]
    stamp: 4723.1
    reprojection_error_px: 0.075
- id: placard_13
  text: '3.502'
  text_confidence: 1.0
  position: [-4.9641, 7.3997, 1.5097]
  normal: [-0.0779, 0.9932, 0.0864]
  orientation: [-0.026454, 0.675363, 0.736446, -0.028847]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5121.8
  last_seen: 5121.8
  observations:
  - text: '3.502'
    confidence: 0.96
    position: [-4.9641, 7.3997, 1.5097]
    normal: [-0.0779, 0.9932, 0.0864]
    stamp: 5121.8
    reprojection_error_px: 0.173
