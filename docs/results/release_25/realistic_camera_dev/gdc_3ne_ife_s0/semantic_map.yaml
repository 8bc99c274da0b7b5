format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '3.422'
  text_confidence: 1.0
  position: [16.7254, 15.949, 1.5002]
  normal: [0.0004, -1.0, 0.0]
  orientation: [0.707107, 0.000129, 0.000129, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 55.4
  last_seen: 55.4
  observations:
  - text: '3.422'
    confidence: 0.96
    position: [16.7254, 15.949, 1.5002]
    normal: [0.0004, -1.0, 0.0]
    stamp: 55.4
    reprojection_error_px: 0.226
- id: placard_1
  text: '3.420'
  text_confidence: 1.0
  position: [14.2745, 15.949, 1.5002]
  normal: [-0.0005, -1.0, 0.0]
  orientation: [0.707107, -0.000176, -0.000176, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 68.3
  last_seen: 68.3
  observations:
  - text: '3.420'
    confidence: 0.96
    position: [14.2745, 15.949, 1.5002]
    normal: [-0.0005, -1.0, 0.0]
    stamp: 68.3
    reprojection_error_px: 0.223
- id: placard_2
  text: 3.414B
  text_confidence: 1.0
  position: [24.1744, 14.651, 1.5001]
  normal: [0.0005, 1.0, 0.0]
  orientation: [0.000188, 0.707107, 0.707107, 0.000188]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 190.3
  last_seen: 190.3
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [24.1744, 14.651, 1.5001]
    normal: [0.0005, 1.0, 0.0]
    stamp: 190.3
    reprojection_error_px: 0.219
- id: placard_3
  text: '3.426'
  text_confidence: 1.0
  position: [25.4717, 14.653, 1.4997]
  normal: [-0.0014, 1.0, 0.0]
  orientation: [-0.000481, 0.707107, 0.707107, -0.000481]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 200.3
  last_seen: 2515.0
  observations:
  - text: '3.426'
    confidence: 0.96
    position: [25.4692, 14.653, 1.5002]
    normal: [-0.0005, 1.0, 0.0]
    stamp: 200.3
    reprojection_error_px: 0.095
  - text: '3.426'
    confidence: 0.96
    position: [25.4741, 14.6529, 1.4992]
    normal: [-0.0022, 1.0, 0.0]
    stamp: 2515.0
    reprojection_error_px: 1.247
- id: placard_4
  text: '3.428'
  text_confidence: 1.0
  position: [28.1746, 14.651, 1.5001]
  normal: [-0.0008, 1.0, 0.0]
  orientation: [-0.000266, 0.707107, 0.707107, -0.000266]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 213.7
  last_seen: 213.7
  observations:
  - text: '3.428'
    confidence: 0.96
    position: [28.1746, 14.651, 1.5001]
    normal: [-0.0008, 1.0, 0.0]
    stamp: 213.7
    reprojection_error_px: 0.245
- id: placard_5
  text: '3.430'
  text_confidence: 1.0
  position: [29.4746, 15.949, 1.5002]
  normal: [-0.0008, -1.0, 0.0]
  orientation: [0.707107, -0.000277, -0.000277, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 277.1
  last_seen: 277.1
  observations:
  - text: '3.430'
    confidence: 0.96
    position: [29.4746, 15.949, 1.5002]
    normal: [-0.0008, -1.0, 0.0]
    stamp: 277.1
    reprojection_error_px: 0.221
- id: placard_6
  text: '3.432'
  text_confidence: 1.0
  position: [32.1255, 15.949, 1.5001]
  normal: [0.0007, -1.0, 0.0]
  orientation: [0.707107, 0.000235, 0.000235, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 290.3
  last_seen: 290.3
  observations:
  - text: '3.432'
    confidence: 0.95
    position: [32.1255, 15.949, 1.5001]
    normal: [0.0007, -1.0, 0.0]
    stamp: 290.3
    reprojection_error_px: 0.215
- id: placard_7
  text: 3.436A
  text_confidence: 1.0
  position: [34.801, 14.8745, 1.5002]
  normal: [1.0, -0.0, 0.0]
  orientation: [0.500005, 0.499995, 0.499995, 0.500005]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 469.0
  last_seen: 469.0
  observations:
  - text: 3.436A
    confidence: 0.92
    position: [34.801, 14.8745, 1.5002]
    normal: [1.0, -0.0, 0.0]
    stamp: 469.0
    reprojection_error_px: 0.197
- id: placard_8
  text: 3.436B
  text_confidence: 1.0
  position: [37.151, 7.6742, 1.5]
  normal: [1.0, -0.0018, 0.0]
  orientation: [0.500449, 0.499551, 0.499551, 0.500449]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 502.0
  last_seen: 502.0
  observations:
  - text: 3.436B
    confidence: 0.8
    position: [37.151, 7.6742, 1.5]
    normal: [1.0, -0.0018, 0.0]
    stamp: 502.0
    reprojection_error_px: 0.126
- id: placard_9
  text: 3.414B
  text_confidence: 1.0
  position: [25.5755, 8.799, 1.5001]
  normal: [-0.0008, -1.0, 0.0]
  orientation: [0.707107, -0.000296, -0.000296, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 619.9
  last_seen: 619.9
  observations:
  - text: 3.414B
    confidence: 0.89
    position: [25.5755, 8.799, 1.5001]
    normal: [-0.0008, -1.0, 0.0]
    stamp: 619.9
    reprojection_error_px: 0.286
- id: placard_10
  text: 3.516B
  text_confidence: 1.0
  position: [25.6745, 7.099, 1.5001]
  normal: [0.0008, -1.0, 0.0]
  orientation: [0.707107, 0.000299, 0.000299, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 902.3
  last_seen: 902.3
  observations:
  - text: 3.516B
    confidence: 0.92
    position: [25.6745, 7.099, 1.5001]
    normal: [0.0008, -1.0, 0.0]
    stamp: 902.3
    reprojection_error_px: 0.243
- id: placard_11
  text: 3.516A
  text_confidence: 1.0
  position: [19.4511, 3.6746, 1.5]
  normal: [1.0, 0.0012, 0.0]
  orientation: [0.499708, 0.500292, 0.500292, 0.499708]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 938.0
  last_seen: 938.0
  observations:
  - text: 3.516A
    confidence: 0.92
    position: [19.4511, 3.6746, 1.5]
    normal: [1.0, 0.0012, 0.0]
    stamp: 938.0
    reprojection_error_px: 0.195
- id: placard_12
  text: '3.512'
  text_confidence: 1.0
  position: [14.1745, 7.451, 1.5002]
  normal: [-0.0008, 1.0, 0.0]
  orientation: [-0.00029, 0.707107, 0.707107, -0.00029]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1001.7
  last_seen: 1001.7
  observations:
  - text: '3.512'
    confidence: 0.96
    position: [14.1745, 7.451, 1.5002]
    normal: [-0.0008, 1.0, 0.0]
    stamp: 1001.7
    reprojection_error_px: 0.221
- id: placard_13
  text: '3.510'
  text_confidence: 1.0
  position: [9.1255, 7.451, 1.5]
  normal: [0.0002, 1.0, 0.0]
  orientation: [8.7e-05, 0.707107, 0.707107, 8.7e-05]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1056.4
  last_seen: 1056.4
  observations:
  - text: '3.510'
    confidence: 0.96
    position: [9.1255, 7.451, 1.5]
    normal: [0.0002, 1.0, 0.0]
    stamp: 1056.4
    reprojection_error_px: 0.205
- id: placard_14
  text: '3.508'
  text_confidence: 1.0
  position: [6.5246, 7.451, 1.5001]
  normal: [-0.0004, 1.0, 0.0]
  orientation: [-0.000159, 0.707107, 0.707107, -0.000159]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1069.1
  last_seen: 1069.1
  observations:
  - text: '3.508'
    confidence: 0.96
    position: [6.5246, 7.451, 1.5001]
    normal: [-0.0004, 1.0, 0.0]
    stamp: 1069.1
    reprojection_error_px: 0.212
- id: placard_15
  text: '3.416'
  text_confidence: 1.0
  position: [6.5245, 15.949, 1.5001]
  normal: [-0.0004, -1.0, 0.0]
  orientation: [0.707107, -0.000144, -0.000144, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1138.4
  last_seen: 1138.4
  observations:
  - text: '3.416'
    confidence: 0.95
    position: [6.5245, 15.949, 1.5001]
    normal: [-0.0004, -1.0, 0.0]
    stamp: 1138.4
    reprojection_error_px: 0.207
- id: placard_16
  text: '3.418'
  text_confidence: 1.0
  position: [8.9755, 15.949, 1.5002]
  normal: [0.0014, -1.0, 0.0]
  orientation: [0.707107, 0.000494, 0.000494, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1165.4
  last_seen: 1165.4
  observations:
  - text: '3.418'
    confidence: 0.96
    position: [8.9755, 15.949, 1.5002]
    normal: [0.0014, -1.0, 0.0]
    stamp: 1165.4
    reprojection_error_px: 0.21
- id: placard_17
  text: 3.414A
  text_confidence: 1.0
  position: [7.6755, 14.651, 1.5001]
  normal: [0.0002, 1.0, 0.0]
  orientation: [7.1e-05, 0.707107, 0.707107, 7.1e-05]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1205.8
  last_seen: 1205.8
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [7.6755, 14.651, 1.5001]
    normal: [0.0002, 1.0, 0.0]
    stamp: 1205.8
    reprojection_error_px: 0.234
- id: placard_18
  text: '3.412'
  text_confidence: 1.0
  position: [4.3741, 14.653, 1.5001]
  normal: [0.0003, 1.0, 0.0]
  orientation: [0.000118, 0.707107, 0.707107, 0.000118]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1220.4
  last_seen: 1220.4
  observations:
  - text: '3.412'
    confidence: 0.96
    position: [4.3741, 14.653, 1.5001]
    normal: [0.0003, 1.0, 0.0]
    stamp: 1220.4
    reprojection_error_px: 0.257
- id: placard_19
  text: 3.414B
  text_confidence: 1.0
  position: [17.949, 13.2745, 1.5001]
  normal: [-1.0, -0.0016, 0.0]
  orientation: [0.500408, -0.499592, -0.499592, 0.500408]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1426.7
  last_seen: 1426.7
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [17.949, 13.2745, 1.5001]
    normal: [-1.0, -0.0016, 0.0]
    stamp: 1426.7
    reprojection_error_px: 0.198
- id: placard_20
  text: 3.414A
  text_confidence: 1.0
  position: [12.8009, 13.2745, 1.5001]
  normal: [1.0, 0.0009, 0.0]
  orientation: [0.499768, 0.500232, 0.500232, 0.499768]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1571.9
  last_seen: 1571.9
  observations:
  - text: 3.414A
    confidence: 0.88
    position: [12.8009, 13.2745, 1.5001]
    normal: [1.0, 0.0009, 0.0]
    stamp: 1571.9
    reprojection_error_px: 0.228
- id: placard_21
  text: '3.502'
  text_confidence: 1.0
  position: [-4.9756, 7.451, 1.5002]
  normal: [-0.0005, 1.0, 0.0]
  orientation: [-0.000166, 0.707107, 0.707107, -0.000166]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1839.2
  last_seen: 1839.2
  observations:
  - text: '3.502'
    confidence: 0.96
    position: [-4.9756, 7.451, 1.5002]
    normal: [-0.0005, 1.0, 0.0]
    stamp: 1839.2
    reprojection_error_px: 0.22
- id: placard_22
  text: 3.414A
  text_confidence: 1.0
  position: [6.7756, 8.7989, 1.5002]
  normal: [0.0011, -1.0, 0.0]
  orientation: [0.707107, 0.000394, 0.000394, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1988.6
  last_seen: 1988.6
  observations:
  - text: 3.414A
    confidence: 0.89
    position: [6.7756, 8.7989, 1.5002]
    normal: [0.0011, -1.0, 0.0]
    stamp: 1988.6
    reprojection_error_px: 0.313
- id: placard_23
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3245, 15.949, 1.5001]
  normal: [0.0011, -1.0, 0.0]
  orientation: [0.707107, 0.000393, 0.000393, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2143.2
  last_seen: 2143.2
  observations:
  - text: '3.404'
    confidence: 0.96
    position: [-6.3245, 15.949, 1.5001]
    normal: [0.0011, -1.0, 0.0]
    stamp: 2143.2
    reprojection_error_px: 0.237
- id: placard_24
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7755, 15.9491, 1.5002]
  normal: [-0.0014, -1.0, 0.0]
  orientation: [0.707107, -0.00051, -0.00051, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2155.7
  last_seen: 2155.7
  observations:
  - text: '3.402'
    confidence: 0.95
    position: [-8.7755, 15.9491, 1.5002]
    normal: [-0.0014, -1.0, 0.0]
    stamp: 2155.7
    reprojection_error_px: 0.234
