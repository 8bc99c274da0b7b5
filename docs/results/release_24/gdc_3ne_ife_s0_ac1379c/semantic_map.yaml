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
    confidence: 0.95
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
    confidence: 0.96
    position: [14.2744, 15.949, 1.5001]
    normal: [0.0011, -1.0, 0.0]
    stamp: 66.1
    reprojection_error_px: 0.234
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
    confidence: 0.91
    position: [24.1744, 14.651, 1.5001]
    normal: [0.0013, 1.0, 0.0]
    stamp: 193.2
    reprojection_error_px: 0.281
- id: placard_3
  text: '3.426'
  text_confidence: 0.0
  position: [25.2825, 14.5684, 1.5612]
  normal: [-0.2227, 0.9749, 0.0]
  orientation: [-0.079238, 0.702653, 0.702653, -0.079238]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 242.1
  last_seen: 242.1
  observations:
  - text: '3.426'
    confidence: 0.0
    position: [25.2825, 14.5684, 1.5612]
    normal: [-0.2227, 0.9749, 0.0]
    stamp: 242.1
    reprojection_error_px: 0.221
- id: placard_4
  text: '3.430'
  text_confidence: 1.0
  position: [29.4745, 15.949, 1.5001]
  normal: [0.0005, -1.0, 0.0]
  orientation: [0.707107, 0.000163, 0.000163, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 285.0
  last_seen: 285.0
  observations:
  - text: '3.430'
    confidence: 0.95
    position: [29.4745, 15.949, 1.5001]
    normal: [0.0005, -1.0, 0.0]
    stamp: 285.0
    reprojection_error_px: 0.239
- id: placard_5
  text: '3.428'
  text_confidence: 1.0
  position: [28.1746, 14.651, 1.5001]
  normal: [-0.0009, 1.0, 0.0]
  orientation: [-0.000314, 0.707107, 0.707107, -0.000314]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 295.7
  last_seen: 295.7
  observations:
  - text: '3.428'
    confidence: 0.94
    position: [28.1746, 14.651, 1.5001]
    normal: [-0.0009, 1.0, 0.0]
    stamp: 295.7
    reprojection_error_px: 0.225
- id: placard_6
  text: '3.432'
  text_confidence: 1.0
  position: [32.1256, 15.949, 1.5001]
  normal: [-0.0001, -1.0, 0.0]
  orientation: [0.707107, -4.8e-05, -4.8e-05, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 349.4
  last_seen: 349.4
  observations:
  - text: '3.432'
    confidence: 0.94
    position: [32.1256, 15.949, 1.5001]
    normal: [-0.0001, -1.0, 0.0]
    stamp: 349.4
    reprojection_error_px: 0.225
- id: placard_7
  text: 3.436B
  text_confidence: 1.0
  position: [37.151, 7.6747, 1.5001]
  normal: [1.0, 0.0001, 0.0]
  orientation: [0.499967, 0.500033, 0.500033, 0.499967]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 483.5
  last_seen: 483.5
  observations:
  - text: 3.436B
    confidence: 0.92
    position: [37.151, 7.6747, 1.5001]
    normal: [1.0, 0.0001, 0.0]
    stamp: 483.5
    reprojection_error_px: 0.185
- id: placard_8
  text: 3.436A
  text_confidence: 1.0
  position: [34.801, 14.8745, 1.5]
  normal: [1.0, -0.0013, 0.0]
  orientation: [0.50032, 0.499679, 0.499679, 0.50032]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 694.6
  last_seen: 694.6
  observations:
  - text: 3.436A
    confidence: 0.91
    position: [34.801, 14.8745, 1.5]
    normal: [1.0, -0.0013, 0.0]
    stamp: 694.6
    reprojection_error_px: 0.21
- id: placard_9
  text: 3.414B
  text_confidence: 1.0
  position: [25.5755, 8.799, 1.5001]
  normal: [-0.0006, -1.0, 0.0]
  orientation: [0.707107, -0.000213, -0.000213, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 850.2
  last_seen: 850.2
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [25.5755, 8.799, 1.5001]
    normal: [-0.0006, -1.0, 0.0]
    stamp: 850.2
    reprojection_error_px: 0.163
- id: placard_10
  text: 3.516B
  text_confidence: 1.0
  position: [25.6745, 7.099, 1.5001]
  normal: [-0.0004, -1.0, 0.0]
  orientation: [0.707107, -0.000144, -0.000144, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 897.1
  last_seen: 897.1
  observations:
  - text: 3.516B
    confidence: 0.92
    position: [25.6745, 7.099, 1.5001]
    normal: [-0.0004, -1.0, 0.0]
    stamp: 897.1
    reprojection_error_px: 0.232
- id: placard_11
  text: 3.414A
  text_confidence: 1.0
  position: [12.8009, 13.2747, 1.5001]
  normal: [1.0, 0.0003, 0.0]
  orientation: [0.499914, 0.500086, 0.500086, 0.499914]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1032.3
  last_seen: 1032.3
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [12.8009, 13.2747, 1.5001]
    normal: [1.0, 0.0003, 0.0]
    stamp: 1032.3
    reprojection_error_px: 0.237
- id: placard_12
  text: 3.414B
  text_confidence: 1.0
  position: [17.949, 13.2745, 1.5001]
  normal: [-1.0, 0.0003, 0.0]
  orientation: [-0.499927, 0.500073, 0.500073, -0.499927]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1046.1
  last_seen: 1046.1
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [17.949, 13.2745, 1.5001]
    normal: [-1.0, 0.0003, 0.0]
    stamp: 1046.1
    reprojection_error_px: 0.186
- id: placard_13
  text: '3.418'
  text_confidence: 1.0
  position: [8.9755, 15.949, 1.5001]
  normal: [-0.0003, -1.0, 0.0]
  orientation: [0.707107, -0.00011, -0.00011, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1142.9
  last_seen: 1142.9
  observations:
  - text: '3.418'
    confidence: 0.96
    position: [8.9755, 15.949, 1.5001]
    normal: [-0.0003, -1.0, 0.0]
    stamp: 1142.9
    reprojection_error_px: 0.23
- id: placard_14
  text: '3.416'
  text_confidence: 1.0
  position: [6.5245, 15.949, 1.5001]
  normal: [-0.0004, -1.0, 0.0]
  orientation: [0.707107, -0.000136, -0.000136, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1256.1
  last_seen: 1256.1
  observations:
  - text: '3.416'
    confidence: 0.95
    position: [6.5245, 15.949, 1.5001]
    normal: [-0.0004, -1.0, 0.0]
    stamp: 1256.1
    reprojection_error_px: 0.227
- id: placard_15
  text: 3.414A
  text_confidence: 1.0
  position: [7.6755, 14.651, 1.5001]
  normal: [-0.0006, 1.0, 0.0]
  orientation: [-0.000205, 0.707107, 0.707107, -0.000205]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1302.6
  last_seen: 1302.6
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [7.6755, 14.651, 1.5001]
    normal: [-0.0006, 1.0, 0.0]
    stamp: 1302.6
    reprojection_error_px: 0.21
- id: placard_16
  text: '3.512'
  text_confidence: 1.0
  position: [14.1743, 7.4509, 1.5001]
  normal: [-0.0005, 1.0, 0.0]
  orientation: [-0.000161, 0.707107, 0.707107, -0.000161]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1509.7
  last_seen: 1509.7
  observations:
  - text: '3.512'
    confidence: 0.95
    position: [14.1743, 7.4509, 1.5001]
    normal: [-0.0005, 1.0, 0.0]
    stamp: 1509.7
    reprojection_error_px: 0.194
- id: placard_17
  text: '3.508'
  text_confidence: 1.0
  position: [6.5245, 7.451, 1.5001]
  normal: [0.0, 1.0, 0.0]
  orientation: [2.0e-06, 0.707107, 0.707107, 2.0e-06]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1702.4
  last_seen: 1702.4
  observations:
  - text: '3.508'
    confidence: 0.96
    position: [6.5245, 7.451, 1.5001]
    normal: [0.0, 1.0, 0.0]
    stamp: 1702.4
    reprojection_error_px: 0.179
- id: placard_18
  text: '3.510'
  text_confidence: 1.0
  position: [9.1255, 7.451, 1.5001]
  normal: [-0.0008, 1.0, 0.0]
  orientation: [-0.000284, 0.707107, 0.707107, -0.000284]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1716.1
  last_seen: 1716.1
  observations:
  - text: '3.510'
    confidence: 0.96
    position: [9.1255, 7.451, 1.5001]
    normal: [-0.0008, 1.0, 0.0]
    stamp: 1716.1
    reprojection_error_px: 0.216
- id: placard_19
  text: 3.414A
  text_confidence: 1.0
  position: [6.7755, 8.799, 1.5001]
  normal: [0.0003, -1.0, 0.0]
  orientation: [0.707107, 0.000114, 0.000114, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1771.0
  last_seen: 1771.0
  observations:
  - text: 3.414A
    confidence: 0.89
    position: [6.7755, 8.799, 1.5001]
    normal: [0.0003, -1.0, 0.0]
    stamp: 1771.0
    reprojection_error_px: 0.23
- id: placard_20
  text: '3.502'
  text_confidence: 1.0
  position: [-4.9755, 7.451, 1.5001]
  normal: [0.0004, 1.0, 0.0]
  orientation: [0.000151, 0.707107, 0.707107, 0.000151]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1976.0
  last_seen: 1976.0
  observations:
  - text: '3.502'
    confidence: 0.96
    position: [-4.9755, 7.451, 1.5001]
    normal: [0.0004, 1.0, 0.0]
    stamp: 1976.0
    reprojection_error_px: 0.156
- id: placard_21
  text: 3.516A
  text_confidence: 1.0
  position: [19.451, 3.6745, 1.5001]
  normal: [1.0, -0.0002, 0.0]
  orientation: [0.500062, 0.499938, 0.499938, 0.500062]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2191.2
  last_seen: 2191.2
  observations:
  - text: 3.516A
    confidence: 0.91
    position: [19.451, 3.6745, 1.5001]
    normal: [1.0, -0.0002, 0.0]
    stamp: 2191.2
    reprojection_error_px: 0.202
- id: placard_22
  text: '3.412'
  text_confidence: 1.0
  position: [4.3758, 14.6529, 1.4989]
  normal: [-0.0007, 1.0, 0.0]
  orientation: [-0.000254, 0.707107, 0.707107, -0.000254]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2314.1
  last_seen: 2314.1
  observations:
  - text: '3.412'
    confidence: 0.95
    position: [4.3758, 14.6529, 1.4989]
    normal: [-0.0007, 1.0, 0.0]
    stamp: 2314.1
    reprojection_error_px: 0.391
- id: placard_23
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3245, 15.949, 1.5001]
  normal: [-0.0005, -1.0, 0.0]
  orientation: [0.707107, -0.000182, -0.000182, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2462.2
  last_seen: 2462.2
  observations:
  - text: '3.404'
    confidence: 0.96
    position: [-6.3245, 15.949, 1.5001]
    normal: [-0.0005, -1.0, 0.0]
    stamp: 2462.2
    reprojection_error_px: 0.244
- id: placard_24
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7756, 15.949, 1.5001]
  normal: [0.0002, -1.0, 0.0]
  orientation: [0.707107, 8.2e-05, 8.2e-05, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2505.8
  last_seen: 2505.8
  observations:
  - text: '3.402'
    confidence: 0.96
    position: [-8.7756, 15.949, 1.5001]
    normal: [0.0002, -1.0, 0.0]
    stamp: 2505.8
    reprojection_error_px: 0.225
