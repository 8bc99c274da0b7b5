format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '6.404'
  text_confidence: 1.0
  position: [33.857, 9.6918, 1.5068]
  normal: [0.1749, -0.9747, 0.1389]
  orientation: [0.653598, 0.058181, 0.066908, 0.751631]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 9.1
  last_seen: 9.1
  observations:
  - text: '6.404'
    confidence: 0.95
    position: [33.857, 9.6918, 1.5068]
    normal: [0.1749, -0.9747, 0.1389]
    stamp: 9.1
    reprojection_error_px: 0.255
- id: placard_1
  text: '6.405'
  text_confidence: 1.0
  position: [33.5147, 6.7858, 1.5059]
  normal: [-0.1928, 0.9765, 0.096]
  orientation: [-0.06542, 0.669118, 0.736758, -0.072034]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 19.9
  last_seen: 19.9
  observations:
  - text: '6.405'
    confidence: 0.96
    position: [33.5147, 6.7858, 1.5059]
    normal: [-0.1928, 0.9765, 0.096]
    stamp: 19.9
    reprojection_error_px: 1.373
- id: placard_2
  text: '6.405'
  text_confidence: 1.0
  position: [36.72, 7.3199, 1.5046]
  normal: [-0.1667, 0.9856, -0.0268]
  orientation: [-0.059946, 0.714011, 0.695118, -0.05836]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 34.1
  last_seen: 34.1
  observations:
  - text: '6.405'
    confidence: 0.47
    position: [36.72, 7.3199, 1.5046]
    normal: [-0.1667, 0.9856, -0.0268]
    stamp: 34.1
    reprojection_error_px: 1.092
- id: placard_3
  text: '6.402'
  text_confidence: 1.0
  position: [29.0831, 8.8402, 1.5059]
  normal: [0.1729, -0.9758, 0.1336]
  orientation: [0.655646, 0.057621, 0.065911, 0.749976]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 205.6
  last_seen: 205.6
  observations:
  - text: '6.402'
    confidence: 0.96
    position: [29.0831, 8.8402, 1.5059]
    normal: [0.1729, -0.9758, 0.1336]
    stamp: 205.6
    reprojection_error_px: 0.347
- id: placard_4
  text: '6.403'
  text_confidence: 1.0
  position: [26.8698, 5.6066, 1.506]
  normal: [-0.2039, 0.9746, 0.0926]
  orientation: [-0.069331, 0.669988, 0.735202, -0.07608]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 219.3
  last_seen: 300.9
  observations:
  - text: '6.403'
    confidence: 0.96
    position: [26.8701, 5.6057, 1.5064]
    normal: [-0.2047, 0.974, 0.0972]
    stamp: 219.3
    reprojection_error_px: 1.174
  - text: '6.403'
    confidence: 0.0
    position: [26.8627, 5.6255, 1.4983]
    normal: [-0.1869, 0.9824, 0.0042]
    stamp: 300.9
    reprojection_error_px: 0.154
- id: placard_5
  text: '6.403'
  text_confidence: 1.0
  position: [22.3851, 4.8185, 1.5067]
  normal: [-0.154, 0.9784, 0.138]
  orientation: [-0.051193, 0.654512, 0.752019, -0.05882]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 317.6
  last_seen: 317.6
  observations:
  - text: '6.403'
    confidence: 0.96
    position: [22.3851, 4.8185, 1.5067]
    normal: [-0.154, 0.9784, 0.138]
    stamp: 317.6
    reprojection_error_px: 0.228
- id: placard_6
  text: '6.201'
  text_confidence: 1.0
  position: [16.9855, 24.1763, 1.5018]
  normal: [0.7651, 0.3418, -0.5456]
  orientation: [0.478321, 0.737585, 0.399903, 0.259335]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 567.2
  last_seen: 567.2
  observations:
  - text: '6.201'
    confidence: 0.93
    position: [16.9855, 24.1763, 1.5018]
    normal: [0.7651, 0.3418, -0.5456]
    stamp: 567.2
    reprojection_error_px: 1.592
- id: placard_7
  text: '6.202'
  text_confidence: 1.0
  position: [19.3517, 26.4245, 1.5054]
  normal: [-0.9868, -0.1613, 0.0169]
  orientation: [0.534248, -0.454011, -0.461753, 0.543358]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 579.0
  last_seen: 579.0
  observations:
  - text: '6.202'
    confidence: 0.88
    position: [19.3517, 26.4245, 1.5054]
    normal: [-0.9868, -0.1613, 0.0169]
    stamp: 579.0
    reprojection_error_px: 1.475
- id: placard_8
  text: '6.202'
  text_confidence: 1.0
  position: [18.7913, 29.5773, 1.5048]
  normal: [-0.9864, -0.1644, 0.0028]
  orientation: [0.538769, -0.456418, -0.457708, 0.540291]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 621.4
  last_seen: 621.4
  observations:
  - text: '6.202'
    confidence: 0.95
    position: [18.7913, 29.5773, 1.5048]
    normal: [-0.9864, -0.1644, 0.0028]
    stamp: 621.4
    reprojection_error_px: 0.03
- id: placard_9
  text: '6.203'
  text_confidence: 1.0
  position: [15.874, 30.3239, 1.5065]
  normal: [0.973, 0.1894, 0.1319]
  orientation: [0.419004, 0.508409, 0.580547, 0.478457]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 733.8
  last_seen: 733.8
  observations:
  - text: '6.203'
    confidence: 0.96
    position: [15.874, 30.3239, 1.5065]
    normal: [0.973, 0.1894, 0.1319]
    stamp: 733.8
    reprojection_error_px: 0.249
- id: placard_10
  text: '6.204'
  text_confidence: 1.0
  position: [15.8702, 34.1126, 1.5059]
  normal: [0.2103, -0.9765, 0.048]
  orientation: [0.686035, 0.073033, 0.07663, 0.719826]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 782.5
  last_seen: 782.5
  observations:
  - text: '6.204'
    confidence: 0.96
    position: [15.8702, 34.1126, 1.5059]
    normal: [0.2103, -0.9765, 0.048]
    stamp: 782.5
    reprojection_error_px: 1.013
- id: placard_11
  text: 6.406B
  text_confidence: 1.0
  position: [43.5513, 11.4415, 1.5063]
  normal: [0.1752, -0.975, 0.137]
  orientation: [0.654283, 0.058311, 0.066933, 0.751022]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2058.4
  last_seen: 2058.4
  observations:
  - text: 6.406B
    confidence: 0.91
    position: [43.5513, 11.4415, 1.5063]
    normal: [0.1752, -0.975, 0.137]
    stamp: 2058.4
    reprojection_error_px: 0.226
- id: placard_12
  text: '6.407'
  text_confidence: 1.0
  position: [43.5115, 8.5343, 1.5066]
  normal: [-0.1672, 0.9754, 0.1435]
  orientation: [-0.055489, 0.652053, 0.753417, -0.064115]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2086.4
  last_seen: 2086.4
  observations:
  - text: '6.407'
    confidence: 0.96
    position: [43.5115, 8.5343, 1.5066]
    normal: [-0.1672, 0.9754, 0.1435]
    stamp: 2086.4
    reprojection_error_px: 0.269
