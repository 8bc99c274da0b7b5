format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '3.508'
  text_confidence: 1.0
  position: [6.525, 7.4419, 1.5028]
  normal: [-0.0039, 0.9994, 0.0348]
  orientation: [-0.001354, 0.694678, 0.719318, -0.001402]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 48.2
  last_seen: 48.2
  observations:
  - text: '3.508'
    confidence: 0.96
    position: [6.525, 7.4419, 1.5028]
    normal: [-0.0039, 0.9994, 0.0348]
    stamp: 48.2
    reprojection_error_px: 0.093
- id: placard_1
  text: '3.510'
  text_confidence: 1.0
  position: [9.1258, 7.4433, 1.5023]
  normal: [0.0001, 0.9993, 0.0363]
  orientation: [2.2e-05, 0.694144, 0.719837, 2.3e-05]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 87.4
  last_seen: 87.4
  observations:
  - text: '3.510'
    confidence: 0.96
    position: [9.1258, 7.4433, 1.5023]
    normal: [0.0001, 0.9993, 0.0363]
    stamp: 87.4
    reprojection_error_px: 0.364
- id: placard_2
  text: 3.414A
  text_confidence: 1.0
  position: [6.7749, 8.8088, 1.5029]
  normal: [0.0039, -0.9995, 0.0301]
  orientation: [0.696379, 0.001345, 0.001387, 0.717672]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 99.4
  last_seen: 99.4
  observations:
  - text: 3.414A
    confidence: 0.9
    position: [6.7749, 8.8088, 1.5029]
    normal: [0.0039, -0.9995, 0.0301]
    stamp: 99.4
    reprojection_error_px: 0.06
- id: placard_3
  text: '3.512'
  text_confidence: 1.0
  position: [14.1751, 7.4433, 1.5024]
  normal: [-0.0058, 0.9992, 0.0394]
  orientation: [-0.002015, 0.693041, 0.720892, -0.002095]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 121.8
  last_seen: 121.8
  observations:
  - text: '3.512'
    confidence: 0.96
    position: [14.1751, 7.4433, 1.5024]
    normal: [-0.0058, 0.9992, 0.0394]
    stamp: 121.8
    reprojection_error_px: 0.106
- id: placard_4
  text: 3.516A
  text_confidence: 1.0
  position: [19.4414, 3.6742, 1.503]
  normal: [0.9996, 0.0036, 0.0265]
  orientation: [0.492439, 0.494232, 0.507496, 0.505655]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 226.1
  last_seen: 226.1
  observations:
  - text: 3.516A
    confidence: 0.91
    position: [19.4414, 3.6742, 1.503]
    normal: [0.9996, 0.0036, 0.0265]
    stamp: 226.1
    reprojection_error_px: 0.121
- id: placard_5
  text: 3.516B
  text_confidence: 1.0
  position: [25.6741, 7.1087, 1.5029]
  normal: [-0.0028, -0.9982, 0.0606]
  orientation: [0.685339, -0.000959, -0.001019, 0.728223]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 263.0
  last_seen: 263.0
  observations:
  - text: 3.516B
    confidence: 0.92
    position: [25.6741, 7.1087, 1.5029]
    normal: [-0.0028, -0.9982, 0.0606]
    stamp: 263.0
    reprojection_error_px: 0.097
- id: placard_6
  text: 3.414B
  text_confidence: 1.0
  position: [25.5675, 8.8123, 1.5044]
  normal: [0.0203, -0.9997, 0.0119]
  orientation: [0.70284, 0.007144, 0.00723, 0.711275]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 275.7
  last_seen: 275.7
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [25.5675, 8.8123, 1.5044]
    normal: [0.0203, -0.9997, 0.0119]
    stamp: 275.7
    reprojection_error_px: 0.045
- id: placard_7
  text: '3.428'
  text_confidence: 1.0
  position: [28.1752, 14.6438, 1.5022]
  normal: [-0.0023, 0.9992, 0.0391]
  orientation: [-0.000781, 0.693147, 0.720795, -0.000812]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 355.9
  last_seen: 355.9
  observations:
  - text: '3.428'
    confidence: 0.96
    position: [28.1752, 14.6438, 1.5022]
    normal: [-0.0023, 0.9992, 0.0391]
    stamp: 355.9
    reprojection_error_px: 0.124
- id: placard_8
  text: '3.426'
  text_confidence: 1.0
  position: [25.473, 14.6362, 1.5045]
  normal: [0.0006, 0.9999, 0.0117]
  orientation: [0.000223, 0.702954, 0.711235, 0.000226]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 368.6
  last_seen: 368.6
  observations:
  - text: '3.426'
    confidence: 0.95
    position: [25.473, 14.6362, 1.5045]
    normal: [0.0006, 0.9999, 0.0117]
    stamp: 368.6
    reprojection_error_px: 0.037
- id: placard_9
  text: '3.430'
  text_confidence: 1.0
  position: [29.4746, 15.9575, 1.5024]
  normal: [0.0015, -0.9998, 0.0173]
  orientation: [0.700961, 0.000527, 0.000536, 0.713199]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 415.4
  last_seen: 415.4
  observations:
  - text: '3.430'
    confidence: 0.96
    position: [29.4746, 15.9575, 1.5024]
    normal: [0.0015, -0.9998, 0.0173]
    stamp: 415.4
    reprojection_error_px: 0.114
- id: placard_10
  text: '3.432'
  text_confidence: 1.0
  position: [32.1256, 15.9595, 1.5031]
  normal: [-0.0019, -0.9998, 0.0177]
  orientation: [0.700806, -0.000683, -0.000695, 0.713352]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 467.9
  last_seen: 467.9
  observations:
  - text: '3.432'
    confidence: 0.96
    position: [32.1256, 15.9595, 1.5031]
    normal: [-0.0019, -0.9998, 0.0177]
    stamp: 467.9
    reprojection_error_px: 0.317
- id: placard_11
  text: 3.436A
  text_confidence: 1.0
  position: [34.7935, 14.8753, 1.5023]
  normal: [0.999, -0.0045, 0.0435]
  orientation: [0.490091, 0.487905, 0.509621, 0.511904]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 629.9
  last_seen: 629.9
  observations:
  - text: 3.436A
    confidence: 0.83
    position: [34.7935, 14.8753, 1.5023]
    normal: [0.999, -0.0045, 0.0435]
    stamp: 629.9
    reprojection_error_px: 0.372
- id: placard_12
  text: 3.436B
  text_confidence: 1.0
  position: [37.1362, 7.6705, 1.5038]
  normal: [0.9986, 0.036, 0.0386]
  orientation: [0.481337, 0.498992, 0.518662, 0.500312]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 663.2
  last_seen: 663.2
  observations:
  - text: 3.436B
    confidence: 0.88
    position: [37.1362, 7.6705, 1.5038]
    normal: [0.9986, 0.036, 0.0386]
    stamp: 663.2
    reprojection_error_px: 0.07
- id: placard_13
  text: 3.414B
  text_confidence: 1.0
  position: [24.1741, 14.6412, 1.5029]
  normal: [-0.0002, 0.9997, 0.0247]
  orientation: [-5.8e-05, 0.698326, 0.71578, -6.0e-05]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 847.7
  last_seen: 847.7
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [24.1741, 14.6412, 1.5029]
    normal: [-0.0002, 0.9997, 0.0247]
    stamp: 847.7
    reprojection_error_px: 0.118
- id: placard_14
  text: '3.422'
  text_confidence: 1.0
  position: [16.7255, 15.9562, 1.5021]
  normal: [0.0015, -0.9994, 0.0355]
  orientation: [0.694448, 0.000529, 0.000549, 0.719542]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 892.0
  last_seen: 892.0
  observations:
  - text: '3.422'
    confidence: 0.96
    position: [16.7255, 15.9562, 1.5021]
    normal: [0.0015, -0.9994, 0.0355]
    stamp: 892.0
    reprojection_error_px: 0.27
- id: placard_15
  text: 3.414A
  text_confidence: 1.0
  position: [12.7897, 13.2743, 1.5034]
  normal: [0.9992, -0.0063, 0.0405]
  orientation: [0.4913, 0.488222, 0.508426, 0.511631]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 952.0
  last_seen: 952.0
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [12.7897, 13.2743, 1.5034]
    normal: [0.9992, -0.0063, 0.0405]
    stamp: 952.0
    reprojection_error_px: 0.076
- id: placard_16
  text: 3.414B
  text_confidence: 1.0
  position: [17.9561, 13.2741, 1.502]
  normal: [-0.9989, 0.0066, 0.0457]
  orientation: [0.486808, -0.490056, -0.513001, 0.5096]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 965.8
  last_seen: 965.8
  observations:
  - text: 3.414B
    confidence: 0.9
    position: [17.9561, 13.2741, 1.502]
    normal: [-0.9989, 0.0066, 0.0457]
    stamp: 965.8
    reprojection_error_px: 0.08
- id: placard_17
  text: '3.420'
  text_confidence: 1.0
  position: [14.2741, 15.9595, 1.503]
  normal: [-0.0018, -1.0, 0.0089]
  orientation: [0.703947, -0.000642, -0.000648, 0.710252]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1030.4
  last_seen: 1030.4
  observations:
  - text: '3.420'
    confidence: 0.96
    position: [14.2741, 15.9595, 1.503]
    normal: [-0.0018, -1.0, 0.0089]
    stamp: 1030.4
    reprojection_error_px: 0.075
- id: placard_18
  text: '3.418'
  text_confidence: 1.0
  position: [8.9721, 15.9612, 1.5038]
  normal: [0.0125, -0.9998, 0.0163]
  orientation: [0.701321, 0.004374, 0.004445, 0.712818]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1078.0
  last_seen: 1078.0
  observations:
  - text: '3.418'
    confidence: 0.96
    position: [8.9721, 15.9612, 1.5038]
    normal: [0.0125, -0.9998, 0.0163]
    stamp: 1078.0
    reprojection_error_px: 0.038
- id: placard_19
  text: '3.416'
  text_confidence: 1.0
  position: [6.524, 15.9583, 1.5028]
  normal: [0.0047, -0.9995, 0.0298]
  orientation: [0.696473, 0.001624, 0.001673, 0.717579]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1091.0
  last_seen: 1091.0
  observations:
  - text: '3.416'
    confidence: 0.96
    position: [6.524, 15.9583, 1.5028]
    normal: [0.0047, -0.9995, 0.0298]
    stamp: 1091.0
    reprojection_error_px: 0.066
- id: placard_20
  text: '3.412'
  text_confidence: 1.0
  position: [4.3729, 14.6375, 1.5041]
  normal: [0.0022, 0.9999, 0.0149]
  orientation: [0.000778, 0.701834, 0.71234, 0.000789]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1102.9
  last_seen: 1102.9
  observations:
  - text: '3.412'
    confidence: 0.95
    position: [4.3729, 14.6375, 1.5041]
    normal: [0.0022, 0.9999, 0.0149]
    stamp: 1102.9
    reprojection_error_px: 0.108
- id: placard_21
  text: 3.414A
  text_confidence: 1.0
  position: [7.676, 14.644, 1.5021]
  normal: [-0.0057, 0.9992, 0.0403]
  orientation: [-0.001963, 0.692715, 0.721206, -0.002043]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1144.6
  last_seen: 1144.6
  observations:
  - text: 3.414A
    confidence: 0.88
    position: [7.676, 14.644, 1.5021]
    normal: [-0.0057, 0.9992, 0.0403]
    stamp: 1144.6
    reprojection_error_px: 0.147
- id: placard_22
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3315, 15.9614, 1.5041]
  normal: [0.0171, -0.9998, 0.01]
  orientation: [0.703539, 0.006013, 0.006073, 0.710605]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1287.9
  last_seen: 1287.9
  observations:
  - text: '3.404'
    confidence: 0.96
    position: [-6.3315, 15.9614, 1.5041]
    normal: [0.0171, -0.9998, 0.01]
    stamp: 1287.9
    reprojection_error_px: 0.017
- id: placard_23
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7762, 15.9577, 1.5027]
  normal: [0.0125, -0.9992, 0.0387]
  orientation: [0.693274, 0.004347, 0.004518, 0.720647]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1300.8
  last_seen: 1300.8
  observations:
  - text: '3.402'
    confidence: 0.96
    position: [-8.7762, 15.9577, 1.5027]
    normal: [0.0125, -0.9992, 0.0387]
    stamp: 1300.8
    reprojection_error_px: 0.068
- id: placard_24
  text: '3.502'
  text_confidence: 1.0
  position: [-4.976, 7.4425, 1.5025]
  normal: [0.0036, 0.9985, 0.0541]
  orientation: [0.001235, 0.687722, 0.725972, 0.001304]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1381.2
  last_seen: 1381.2
  observations:
  - text: '3.502'
    confidence: 0.95
    position: [-4.976, 7.4425, 1.5025]
    normal: [0.0036, 0.9985, 0.0541]
    stamp: 1381.2
    reprojection_error_px: 0.157
