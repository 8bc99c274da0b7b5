format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '3.508'
  text_confidence: 1.0
  position: [6.5247, 7.4449, 1.5018]
  normal: [-0.0111, 0.9992, 0.0379]
  orientation: [-0.003859, 0.69356, 0.720378, -0.004008]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 48.1
  last_seen: 48.1
  observations:
  - text: '3.508'
    confidence: 0.96
    position: [6.5247, 7.4449, 1.5018]
    normal: [-0.0111, 0.9992, 0.0379]
    stamp: 48.1
    reprojection_error_px: 0.095
- id: placard_1
  text: '3.510'
  text_confidence: 1.0
  position: [9.126, 7.4416, 1.5028]
  normal: [-0.0089, 0.9994, 0.0334]
  orientation: [-0.003087, 0.695183, 0.718819, -0.003192]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 87.5
  last_seen: 87.5
  observations:
  - text: '3.510'
    confidence: 0.96
    position: [9.126, 7.4416, 1.5028]
    normal: [-0.0089, 0.9994, 0.0334]
    stamp: 87.5
    reprojection_error_px: 0.061
- id: placard_2
  text: 3.414A
  text_confidence: 1.0
  position: [6.7746, 8.8097, 1.5032]
  normal: [0.0054, -0.9996, 0.0278]
  orientation: [0.697205, 0.001895, 0.001949, 0.716867]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 99.4
  last_seen: 99.4
  observations:
  - text: 3.414A
    confidence: 0.89
    position: [6.7746, 8.8097, 1.5032]
    normal: [0.0054, -0.9996, 0.0278]
    stamp: 99.4
    reprojection_error_px: 0.051
- id: placard_3
  text: '3.512'
  text_confidence: 1.0
  position: [14.175, 7.4419, 1.5029]
  normal: [0.0136, 0.9992, 0.0377]
  orientation: [0.004732, 0.693623, 0.720306, 0.004914]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 121.8
  last_seen: 121.8
  observations:
  - text: '3.512'
    confidence: 0.96
    position: [14.175, 7.4419, 1.5029]
    normal: [0.0136, 0.9992, 0.0377]
    stamp: 121.8
    reprojection_error_px: 0.29
- id: placard_4
  text: 3.516A
  text_confidence: 1.0
  position: [19.4446, 3.6746, 1.5018]
  normal: [0.999, -0.0051, 0.0435]
  orientation: [0.490254, 0.487736, 0.50945, 0.51208]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 217.2
  last_seen: 217.2
  observations:
  - text: 3.516A
    confidence: 0.89
    position: [19.4446, 3.6746, 1.5018]
    normal: [0.999, -0.0051, 0.0435]
    stamp: 217.2
    reprojection_error_px: 0.204
- id: placard_5
  text: 3.516B
  text_confidence: 1.0
  position: [25.6741, 7.1062, 1.502]
  normal: [0.0015, -0.9993, 0.0376]
  orientation: [0.693685, 0.000537, 0.000558, 0.720278]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 261.0
  last_seen: 261.0
  observations:
  - text: 3.516B
    confidence: 0.92
    position: [25.6741, 7.1062, 1.502]
    normal: [0.0015, -0.9993, 0.0376]
    stamp: 261.0
    reprojection_error_px: 0.108
- id: placard_6
  text: 3.414B
  text_confidence: 1.0
  position: [25.5678, 8.8119, 1.5042]
  normal: [0.0173, -0.9998, 0.0114]
  orientation: [0.703046, 0.006094, 0.006164, 0.711092]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 273.4
  last_seen: 273.4
  observations:
  - text: 3.414B
    confidence: 0.9
    position: [25.5678, 8.8119, 1.5042]
    normal: [0.0173, -0.9998, 0.0114]
    stamp: 273.4
    reprojection_error_px: 0.04
- id: placard_7
  text: '3.426'
  text_confidence: 1.0
  position: [25.4769, 14.6485, 1.501]
  normal: [-0.0103, 0.9999, 0.0041]
  orientation: [-0.003641, 0.705655, 0.708537, -0.003656]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 381.4
  last_seen: 381.4
  observations:
  - text: '3.426'
    confidence: 0.96
    position: [25.4769, 14.6485, 1.501]
    normal: [-0.0103, 0.9999, 0.0041]
    stamp: 381.4
    reprojection_error_px: 0.016
- id: placard_8
  text: 3.414B
  text_confidence: 1.0
  position: [24.1712, 14.6377, 1.504]
  normal: [0.0136, 0.9997, 0.0198]
  orientation: [0.004755, 0.700049, 0.714063, 0.004851]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 419.4
  last_seen: 419.4
  observations:
  - text: 3.414B
    confidence: 0.9
    position: [24.1712, 14.6377, 1.504]
    normal: [0.0136, 0.9997, 0.0198]
    stamp: 419.4
    reprojection_error_px: 0.034
- id: placard_9
  text: '3.428'
  text_confidence: 1.0
  position: [28.1754, 14.6453, 1.5016]
  normal: [0.0015, 0.9999, 0.0101]
  orientation: [0.000535, 0.703524, 0.710671, 0.000541]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 435.4
  last_seen: 1223.0
  observations:
  - text: '3.428'
    confidence: 0.95
    position: [28.1745, 14.6407, 1.503]
    normal: [0.0001, 0.9998, 0.0216]
    stamp: 435.4
    reprojection_error_px: 0.198
  - text: '3.428'
    confidence: 0.96
    position: [28.1762, 14.6498, 1.5002]
    normal: [0.0029, 1.0, -0.0012]
    stamp: 1223.0
    reprojection_error_px: 0.016
- id: placard_10
  text: '3.432'
  text_confidence: 1.0
  position: [32.1258, 15.9565, 1.5022]
  normal: [0.0033, -0.9995, 0.0312]
  orientation: [0.696005, 0.001148, 0.001185, 0.718035]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 450.8
  last_seen: 450.8
  observations:
  - text: '3.432'
    confidence: 0.96
    position: [32.1258, 15.9565, 1.5022]
    normal: [0.0033, -0.9995, 0.0312]
    stamp: 450.8
    reprojection_error_px: 0.357
- id: placard_11
  text: '3.430'
  text_confidence: 1.0
  position: [29.4743, 15.9563, 1.5022]
  normal: [0.0008, -0.9993, 0.0384]
  orientation: [0.693389, 0.000276, 0.000287, 0.720563]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 493.0
  last_seen: 493.0
  observations:
  - text: '3.430'
    confidence: 0.95
    position: [29.4743, 15.9563, 1.5022]
    normal: [0.0008, -0.9993, 0.0384]
    stamp: 493.0
    reprojection_error_px: 0.432
- id: placard_12
  text: 3.436A
  text_confidence: 1.0
  position: [34.7911, 14.876, 1.5029]
  normal: [0.9995, -0.0117, 0.0297]
  orientation: [0.495372, 0.489626, 0.504414, 0.510334]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 629.6
  last_seen: 629.6
  observations:
  - text: 3.436A
    confidence: 0.91
    position: [34.7911, 14.876, 1.5029]
    normal: [0.9995, -0.0117, 0.0297]
    stamp: 629.6
    reprojection_error_px: 0.09
- id: placard_13
  text: 3.436B
  text_confidence: 1.0
  position: [37.1324, 7.6705, 1.5045]
  normal: [0.9989, 0.0314, 0.0345]
  orientation: [0.483542, 0.498958, 0.516456, 0.5005]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 668.7
  last_seen: 668.7
  observations:
  - text: 3.436B
    confidence: 0.9
    position: [37.1324, 7.6705, 1.5045]
    normal: [0.9989, 0.0314, 0.0345]
    stamp: 668.7
    reprojection_error_px: 0.038
- id: placard_14
  text: '3.422'
  text_confidence: 1.0
  position: [16.7252, 15.9562, 1.5021]
  normal: [0.0068, -0.9995, 0.0293]
  orientation: [0.696658, 0.002368, 0.002439, 0.717395]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1002.6
  last_seen: 1002.6
  observations:
  - text: '3.422'
    confidence: 0.94
    position: [16.7252, 15.9562, 1.5021]
    normal: [0.0068, -0.9995, 0.0293]
    stamp: 1002.6
    reprojection_error_px: 0.151
- id: placard_15
  text: 3.414B
  text_confidence: 1.0
  position: [17.9563, 13.2744, 1.5023]
  normal: [-0.9995, 0.0068, 0.0324]
  orientation: [0.490174, -0.493501, -0.509744, 0.506308]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1055.5
  last_seen: 1055.5
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [17.9563, 13.2744, 1.5023]
    normal: [-0.9995, 0.0068, 0.0324]
    stamp: 1055.5
    reprojection_error_px: 0.152
- id: placard_16
  text: 3.414A
  text_confidence: 1.0
  position: [12.7918, 13.2744, 1.5027]
  normal: [0.9988, 0.001, 0.0494]
  orientation: [0.487249, 0.487733, 0.512458, 0.511949]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1069.6
  last_seen: 1069.6
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [12.7918, 13.2744, 1.5027]
    normal: [0.9988, 0.001, 0.0494]
    stamp: 1069.6
    reprojection_error_px: 0.078
- id: placard_17
  text: '3.420'
  text_confidence: 1.0
  position: [14.2732, 15.9588, 1.5029]
  normal: [0.0069, -0.9996, 0.0271]
  orientation: [0.697452, 0.002405, 0.002471, 0.716623]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1129.9
  last_seen: 1129.9
  observations:
  - text: '3.420'
    confidence: 0.96
    position: [14.2732, 15.9588, 1.5029]
    normal: [0.0069, -0.9996, 0.0271]
    stamp: 1129.9
    reprojection_error_px: 0.062
- id: placard_18
  text: '3.418'
  text_confidence: 1.0
  position: [8.9754, 15.9552, 1.5022]
  normal: [0.0013, -0.9988, 0.0493]
  orientation: [0.689455, 0.000439, 0.000461, 0.724328]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1179.4
  last_seen: 1179.4
  observations:
  - text: '3.418'
    confidence: 0.96
    position: [8.9754, 15.9552, 1.5022]
    normal: [0.0013, -0.9988, 0.0493]
    stamp: 1179.4
    reprojection_error_px: 0.127
- id: placard_19
  text: '3.416'
  text_confidence: 1.0
  position: [6.5248, 15.9553, 1.5017]
  normal: [-0.0008, -0.9991, 0.0429]
  orientation: [0.691778, -0.000279, -0.000292, 0.72211]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1327.4
  last_seen: 1327.4
  observations:
  - text: '3.416'
    confidence: 0.96
    position: [6.5248, 15.9553, 1.5017]
    normal: [-0.0008, -0.9991, 0.0429]
    stamp: 1327.4
    reprojection_error_px: 0.074
- id: placard_20
  text: '3.412'
  text_confidence: 1.0
  position: [4.3741, 14.6385, 1.5038]
  normal: [0.0067, 0.9998, 0.0191]
  orientation: [0.002348, 0.700315, 0.713826, 0.002393]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1339.0
  last_seen: 1339.0
  observations:
  - text: '3.412'
    confidence: 0.96
    position: [4.3741, 14.6385, 1.5038]
    normal: [0.0067, 0.9998, 0.0191]
    stamp: 1339.0
    reprojection_error_px: 0.102
- id: placard_21
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3252, 15.9572, 1.5025]
  normal: [0.0106, -0.9991, 0.0407]
  orientation: [0.692549, 0.003673, 0.003826, 0.721351]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1403.1
  last_seen: 1403.1
  observations:
  - text: '3.404'
    confidence: 0.96
    position: [-6.3252, 15.9572, 1.5025]
    normal: [0.0106, -0.9991, 0.0407]
    stamp: 1403.1
    reprojection_error_px: 0.073
- id: placard_22
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7764, 15.9583, 1.5028]
  normal: [0.0061, -0.9996, 0.0278]
  orientation: [0.697202, 0.002138, 0.002198, 0.716868]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1472.3
  last_seen: 1472.3
  observations:
  - text: '3.402'
    confidence: 0.96
    position: [-8.7764, 15.9583, 1.5028]
    normal: [0.0061, -0.9996, 0.0278]
    stamp: 1472.3
    reprojection_error_px: 0.052
- id: placard_23
  text: 3.414A
  text_confidence: 1.0
  position: [7.6758, 14.6412, 1.5029]
  normal: [-0.0057, 0.9994, 0.0346]
  orientation: [-0.001991, 0.694749, 0.719246, -0.002062]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1629.5
  last_seen: 1629.5
  observations:
  - text: 3.414A
    confidence: 0.9
    position: [7.6758, 14.6412, 1.5029]
    normal: [-0.0057, 0.9994, 0.0346]
    stamp: 1629.5
    reprojection_error_px: 0.208
