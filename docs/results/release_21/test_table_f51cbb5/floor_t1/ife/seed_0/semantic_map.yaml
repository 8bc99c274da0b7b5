format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '4.508'
  text_confidence: 1.0
  position: [36.2049, 9.8708, 1.5052]
  normal: [0.1504, -0.9874, 0.0484]
  orientation: [0.687816, 0.052065, 0.054649, 0.72195]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4.9
  last_seen: 4.9
  observations:
  - text: '4.508'
    confidence: 0.96
    position: [36.2049, 9.8708, 1.5052]
    normal: [0.1504, -0.9874, 0.0484]
    stamp: 4.9
    reprojection_error_px: 0.764
- id: placard_1
  text: '4.507'
  text_confidence: 1.0
  position: [38.0223, 7.3588, 1.5062]
  normal: [-0.1352, 0.9854, 0.1033]
  orientation: [-0.045618, 0.668031, 0.741008, -0.050602]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 18.5
  last_seen: 18.5
  observations:
  - text: '4.507'
    confidence: 0.96
    position: [38.0223, 7.3588, 1.5062]
    normal: [-0.1352, 0.9854, 0.1033]
    stamp: 18.5
    reprojection_error_px: 0.462
- id: placard_2
  text: 4.509A
  text_confidence: 1.0
  position: [39.459, 7.5549, 1.5073]
  normal: [-0.1542, 0.9879, 0.0146]
  orientation: [-0.05427, 0.69981, 0.710133, -0.05507]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 28.7
  last_seen: 28.7
  observations:
  - text: 4.509A
    confidence: 0.87
    position: [39.459, 7.5549, 1.5073]
    normal: [-0.1542, 0.9879, 0.0146]
    stamp: 28.7
    reprojection_error_px: 1.71
- id: placard_3
  text: '4.510'
  text_confidence: 1.0
  position: [45.1568, 11.1365, 1.5099]
  normal: [-0.0964, -0.9638, -0.2485]
  orientation: [0.789106, -0.039363, -0.03054, 0.612234]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 242.7
  last_seen: 242.7
  observations:
  - text: '4.510'
    confidence: 0.96
    position: [45.1568, 11.1365, 1.5099]
    normal: [-0.0964, -0.9638, -0.2485]
    stamp: 242.7
    reprojection_error_px: 0.781
- id: placard_4
  text: '4.505'
  text_confidence: 1.0
  position: [33.018, 6.6961, 1.5042]
  normal: [-0.1268, 0.9918, -0.0159]
  orientation: [-0.045287, 0.711277, 0.700034, -0.044571]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 631.6
  last_seen: 631.6
  observations:
  - text: '4.505'
    confidence: 0.93
    position: [33.018, 6.6961, 1.5042]
    normal: [-0.1268, 0.9918, -0.0159]
    stamp: 631.6
    reprojection_error_px: 0.051
- id: placard_5
  text: '4.506'
  text_confidence: 1.0
  position: [31.1028, 9.1713, 1.505]
  normal: [0.1287, -0.9914, 0.0251]
  orientation: [0.696723, 0.04502, 0.046164, 0.714436]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 706.1
  last_seen: 706.1
  observations:
  - text: '4.506'
    confidence: 0.9
    position: [31.1028, 9.1713, 1.505]
    normal: [0.1287, -0.9914, 0.0251]
    stamp: 706.1
    reprojection_error_px: 1.584
- id: placard_6
  text: '4.506'
  text_confidence: 1.0
  position: [28.3317, 8.7735, 1.5038]
  normal: [0.1051, -0.99, -0.0937]
  orientation: [0.738463, 0.039069, 0.035565, 0.672221]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 719.1
  last_seen: 719.1
  observations:
  - text: '4.506'
    confidence: 0.95
    position: [28.3317, 8.7735, 1.5038]
    normal: [0.1051, -0.99, -0.0937]
    stamp: 719.1
    reprojection_error_px: 0.3
- id: placard_7
  text: '4.503'
  text_confidence: 1.0
  position: [26.9788, 5.8039, 1.5066]
  normal: [-0.1514, 0.9875, 0.0432]
  orientation: [-0.052544, 0.689652, 0.720145, -0.054867]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 733.1
  last_seen: 733.1
  observations:
  - text: '4.503'
    confidence: 0.59
    position: [26.9788, 5.8039, 1.5066]
    normal: [-0.1514, 0.9875, 0.0432]
    stamp: 733.1
    reprojection_error_px: 1.545
- id: placard_8
  text: '4.504'
  text_confidence: 1.0
  position: [23.3336, 8.0766, 1.5066]
  normal: [0.1128, -0.9935, 0.013]
  orientation: [0.701363, 0.039673, 0.040194, 0.710563]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 831.8
  last_seen: 831.8
  observations:
  - text: '4.504'
    confidence: 0.96
    position: [23.3336, 8.0766, 1.5066]
    normal: [0.1128, -0.9935, 0.013]
    stamp: 831.8
    reprojection_error_px: 1.43
- id: placard_9
  text: '4.501'
  text_confidence: 1.0
  position: [17.721, 4.507, 1.5053]
  normal: [-0.1574, 0.9855, 0.0634]
  orientation: [-0.054135, 0.682168, 0.726903, -0.057685]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 888.2
  last_seen: 888.2
  observations:
  - text: '4.501'
    confidence: 0.95
    position: [17.721, 4.507, 1.5053]
    normal: [-0.1574, 0.9855, 0.0634]
    stamp: 888.2
    reprojection_error_px: 1.639
- id: placard_10
  text: '4.502'
  text_confidence: 1.0
  position: [17.9308, 7.3224, 1.5045]
  normal: [0.1328, -0.9908, -0.0268]
  orientation: [0.714914, 0.047685, 0.046426, 0.696038]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 897.1
  last_seen: 897.1
  observations:
  - text: '4.502'
    confidence: 0.96
    position: [17.9308, 7.3224, 1.5045]
    normal: [0.1328, -0.9908, -0.0268]
    stamp: 897.1
    reprojection_error_px: 0.22
- id: placard_11
  text: '4.502'
  text_confidence: 1.0
  position: [13.3323, 6.7091, 1.5164]
  normal: [0.2793, -0.9339, -0.2231]
  orientation: [0.773767, 0.113208, 0.090229, 0.616706]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 914.9
  last_seen: 914.9
  observations:
  - text: '4.502'
    confidence: 0.95
    position: [13.3323, 6.7091, 1.5164]
    normal: [0.2793, -0.9339, -0.2231]
    stamp: 914.9
    reprojection_error_px: 0.948
