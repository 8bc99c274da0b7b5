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
  text: '3.416'
  text_confidence: 1.0
  position: [6.5296, 15.9917, 1.5078]
  normal: [-0.0627, -0.9911, 0.1176]
  orientation: [0.663904, -0.02099, -0.023622, 0.74715]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2949.1
  last_seen: 2949.1
  observations:
  - text: '3.416'
    confidence: 0.95
    position: [6.5296, 15.9917, 1.5078]
    normal: [-0.0627, -0.9911, 0.1176]
    stamp: 2949.1
    reprojection_error_px: 0.082
- id: placard_5
  text: '3.508'
  text_confidence: 1.0
  position: [6.5237, 7.4432, 1.5023]
  normal: [-0.0461, 0.9843, 0.1703]
  orientation: [-0.015065, 0.643904, 0.764749, -0.017892]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3242.1
  last_seen: 3242.1
  observations:
  - text: '3.508'
    confidence: 0.95
    position: [6.5237, 7.4432, 1.5023]
    normal: [-0.0461, 0.9843, 0.1703]
    stamp: 3242.1
    reprojection_error_px: 0.263
- id: placard_6
  text: 3.414A
  text_confidence: 1.0
  position: [6.7606, 8.8492, 1.5116]
  normal: [0.0781, -0.9947, 0.0673]
  orientation: [0.682386, 0.026766, 0.028631, 0.72994]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3251.4
  last_seen: 3251.4
  observations:
  - text: 3.414A
    confidence: 0.92
    position: [6.7606, 8.8492, 1.5116]
    normal: [0.0781, -0.9947, 0.0673]
    stamp: 3251.4
    reprojection_error_px: 0.399
- id: placard_7
  text: '3.512'
  text_confidence: 1.0
  position: [14.2104, 7.3871, 1.5125]
  normal: [-0.0849, 0.9956, 0.0405]
  orientation: [-0.029449, 0.692018, 0.720627, -0.030667]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3323.0
  last_seen: 3323.0
  observations:
  - text: '3.512'
    confidence: 0.95
    position: [14.2104, 7.3871, 1.5125]
    normal: [-0.0849, 0.9956, 0.0405]
    stamp: 3323.0
    reprojection_error_px: 0.11
- id: placard_8
  text: '3.420'
  text_confidence: 1.0
  position: [14.2813, 15.9759, 1.5074]
  normal: [-0.0885, -0.9887, 0.1207]
  orientation: [0.66241, -0.029593, -0.033408, 0.747811]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3941.4
  last_seen: 3941.4
  observations:
  - text: '3.420'
    confidence: 0.95
    position: [14.2813, 15.9759, 1.5074]
    normal: [-0.0885, -0.9887, 0.1207]
    stamp: 3941.4
    reprojection_error_px: 0.175
- id: placard_9
  text: '3.422'
  text_confidence: 1.0
  position: [16.7008, 15.9993, 1.5153]
  normal: [0.0736, -0.9956, 0.0579]
  orientation: [0.685872, 0.025325, 0.026836, 0.726786]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3982.1
  last_seen: 3982.1
  observations:
  - text: '3.422'
    confidence: 0.94
    position: [16.7008, 15.9993, 1.5153]
    normal: [0.0736, -0.9956, 0.0579]
    stamp: 3982.1
    reprojection_error_px: 0.094
- id: placard_10
  text: '3.418'
  text_confidence: 1.0
  position: [8.9732, 15.9728, 1.5072]
  normal: [0.0293, -0.9912, 0.1291]
  orientation: [0.659826, 0.009757, 0.011109, 0.751273]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4295.0
  last_seen: 4295.0
  observations:
  - text: '3.418'
    confidence: 0.95
    position: [8.9732, 15.9728, 1.5072]
    normal: [0.0293, -0.9912, 0.1291]
    stamp: 4295.0
    reprojection_error_px: 0.201
- id: placard_11
  text: 3.414A
  text_confidence: 1.0
  position: [7.6845, 14.6098, 1.5104]
  normal: [-0.0575, 0.9935, 0.0983]
  orientation: [-0.019394, 0.67118, 0.740731, -0.021404]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4316.4
  last_seen: 4316.4
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [7.6845, 14.6098, 1.5104]
    normal: [-0.0575, 0.9935, 0.0983]
    stamp: 4316.4
    reprojection_error_px: 0.111
- id: placard_12
  text: '3.502'
  text_confidence: 1.0
  position: [-4.9685, 7.4073, 1.5084]
  normal: [-0.0641, 0.991, 0.1179]
  orientation: [-0.021454, 0.663769, 0.74724, -0.024152]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4557.3
  last_seen: 4557.3
  observations:
  - text: '3.502'
    confidence: 0.96
    position: [-4.9685, 7.4073, 1.5084]
    normal: [-0.0641, 0.991, 0.1179]
    stamp: 4557.3
    reprojection_error_px: 0.152
- id: placard_13
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3258, 15.9812, 1.5055]
  normal: [0.0338, -0.992, 0.1215]
  orientation: [0.662645, 0.011292, 0.012759, 0.748739]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4634.0
  last_seen: 4634.0
  observations:
  - text: '3.404'
    confidence: 0.95
    position: [-6.3258, 15.9812, 1.5055]
    normal: [0.0338, -0.992, 0.1215]
    stamp: 4634.0
    reprojection_error_px: 0.082
- id: placard_14
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7703, 15.978, 1.5088]
  normal: [-0.0521, -0.9921, 0.1144]
  orientation: [0.665191, -0.017441, -0.019566, 0.746213]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4744.2
  last_seen: 4744.2
  observations:
  - text: '3.402'
    confidence: 0.95
    position: [-8.7703, 15.978, 1.5088]
    normal: [-0.0521, -0.9921, 0.1144]
    stamp: 4744.2
    reprojection_error_px: 0.18
- id: placard_15
  text: 3.436A
  text_confidence: 1.0
  position: [34.7514, 14.8619, 1.5093]
  normal: [0.9932, 0.0792, 0.0859]
  orientation: [0.458668, 0.496685, 0.541327, 0.499893]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5289.2
  last_seen: 5289.2
  observations:
  - text: 3.436A
    confidence: 0.88
    position: [34.7514, 14.8619, 1.5093]
    normal: [0.9932, 0.0792, 0.0859]
    stamp: 5289.2
    reprojection_error_px: 0.073
