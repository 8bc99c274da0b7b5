format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '3.508'
  text_confidence: 1.0
  position: [6.5248, 7.4429, 1.5024]
  normal: [-0.0104, 0.9993, 0.0345]
  orientation: [-0.003612, 0.694775, 0.719209, -0.003739]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 48.4
  last_seen: 48.4
  observations:
  - text: '3.508'
    confidence: 0.96
    position: [6.5248, 7.4429, 1.5024]
    normal: [-0.0104, 0.9993, 0.0345]
    stamp: 48.4
    reprojection_error_px: 0.154
- id: placard_1
  text: '3.510'
  text_confidence: 1.0
  position: [9.1258, 7.4446, 1.5018]
  normal: [-0.0005, 0.9993, 0.0378]
  orientation: [-0.000169, 0.693612, 0.720348, -0.000176]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 106.2
  last_seen: 106.2
  observations:
  - text: '3.510'
    confidence: 0.96
    position: [9.1258, 7.4446, 1.5018]
    normal: [-0.0005, 0.9993, 0.0378]
    stamp: 106.2
    reprojection_error_px: 0.192
- id: placard_2
  text: 3.414A
  text_confidence: 1.0
  position: [6.7767, 8.8076, 1.5026]
  normal: [-0.0066, -0.9996, 0.0274]
  orientation: [0.697334, -0.002306, -0.00237, 0.716739]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 157.4
  last_seen: 157.4
  observations:
  - text: 3.414A
    confidence: 0.9
    position: [6.7767, 8.8076, 1.5026]
    normal: [-0.0066, -0.9996, 0.0274]
    stamp: 157.4
    reprojection_error_px: 0.066
- id: placard_3
  text: '3.502'
  text_confidence: 1.0
  position: [-4.975, 7.443, 1.5024]
  normal: [-0.0013, 0.9994, 0.0337]
  orientation: [-0.000436, 0.695081, 0.718931, -0.000451]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 253.0
  last_seen: 253.0
  observations:
  - text: '3.502'
    confidence: 0.95
    position: [-4.975, 7.443, 1.5024]
    normal: [-0.0013, 0.9994, 0.0337]
    stamp: 253.0
    reprojection_error_px: 0.078
- id: placard_4
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3412, 15.9798, 1.5058]
  normal: [0.0175, -0.9998, 0.0044]
  orientation: [0.705516, 0.006166, 0.006193, 0.70864]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 346.8
  last_seen: 346.8
  observations:
  - text: '3.404'
    confidence: 0.96
    position: [-6.3412, 15.9798, 1.5058]
    normal: [0.0175, -0.9998, 0.0044]
    stamp: 346.8
    reprojection_error_px: 0.003
- id: placard_5
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7753, 15.9561, 1.5016]
  normal: [-0.0025, -0.9999, -0.0103]
  orientation: [0.710741, -0.000881, -0.000872, 0.703453]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 371.9
  last_seen: 371.9
  observations:
  - text: '3.402'
    confidence: 0.96
    position: [-8.7753, 15.9561, 1.5016]
    normal: [-0.0025, -0.9999, -0.0103]
    stamp: 371.9
    reprojection_error_px: 0.183
- id: placard_6
  text: '3.412'
  text_confidence: 1.0
  position: [4.3704, 14.6384, 1.504]
  normal: [0.0126, 0.9998, 0.0154]
  orientation: [0.004431, 0.701636, 0.712508, 0.0045]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 554.5
  last_seen: 554.5
  observations:
  - text: '3.412'
    confidence: 0.94
    position: [4.3704, 14.6384, 1.504]
    normal: [0.0126, 0.9998, 0.0154]
    stamp: 554.5
    reprojection_error_px: 0.043
- id: placard_7
  text: '3.416'
  text_confidence: 1.0
  position: [6.5249, 15.9585, 1.5028]
  normal: [-0.0029, -0.9996, 0.0279]
  orientation: [0.697174, -0.001019, -0.001048, 0.716901]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 597.1
  last_seen: 597.1
  observations:
  - text: '3.416'
    confidence: 0.96
    position: [6.5249, 15.9585, 1.5028]
    normal: [-0.0029, -0.9996, 0.0279]
    stamp: 597.1
    reprojection_error_px: 0.06
- id: placard_8
  text: '3.418'
  text_confidence: 1.0
  position: [8.9755, 15.9538, 1.5015]
  normal: [-0.0114, -0.9987, 0.05]
  orientation: [0.689182, -0.00395, -0.004152, 0.724566]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 609.8
  last_seen: 609.8
  observations:
  - text: '3.418'
    confidence: 0.96
    position: [8.9755, 15.9538, 1.5015]
    normal: [-0.0114, -0.9987, 0.05]
    stamp: 609.8
    reprojection_error_px: 0.092
- id: placard_9
  text: 3.414A
  text_confidence: 1.0
  position: [7.675, 14.6421, 1.5028]
  normal: [0.0047, 0.9995, 0.0311]
  orientation: [0.001636, 0.69601, 0.718028, 0.001687]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 657.6
  last_seen: 657.6
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [7.675, 14.6421, 1.5028]
    normal: [0.0047, 0.9995, 0.0311]
    stamp: 657.6
    reprojection_error_px: 0.119
- id: placard_10
  text: '3.420'
  text_confidence: 1.0
  position: [14.2743, 15.9558, 1.5021]
  normal: [-0.0066, -0.9981, 0.0616]
  orientation: [0.684967, -0.002264, -0.002408, 0.728566]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 757.5
  last_seen: 757.5
  observations:
  - text: '3.420'
    confidence: 0.96
    position: [14.2743, 15.9558, 1.5021]
    normal: [-0.0066, -0.9981, 0.0616]
    stamp: 757.5
    reprojection_error_px: 0.11
- id: placard_11
  text: '3.422'
  text_confidence: 1.0
  position: [16.7258, 15.9568, 1.5023]
  normal: [-0.0049, -0.9995, 0.0319]
  orientation: [0.695738, -0.001705, -0.00176, 0.718292]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 770.2
  last_seen: 770.2
  observations:
  - text: '3.422'
    confidence: 0.96
    position: [16.7258, 15.9568, 1.5023]
    normal: [-0.0049, -0.9995, 0.0319]
    stamp: 770.2
    reprojection_error_px: 0.201
- id: placard_12
  text: 3.414B
  text_confidence: 1.0
  position: [24.1741, 14.644, 1.502]
  normal: [-0.0144, 0.9995, 0.0272]
  orientation: [-0.005018, 0.697423, 0.716623, -0.005156]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 902.5
  last_seen: 902.5
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [24.1741, 14.644, 1.502]
    normal: [-0.0144, 0.9995, 0.0272]
    stamp: 902.5
    reprojection_error_px: 0.473
- id: placard_13
  text: '3.426'
  text_confidence: 1.0
  position: [25.4744, 14.6368, 1.5039]
  normal: [-0.0192, 0.9998, 0.0019]
  orientation: [-0.006777, 0.706409, 0.707739, -0.00679]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 943.5
  last_seen: 943.5
  observations:
  - text: '3.426'
    confidence: 0.96
    position: [25.4744, 14.6368, 1.5039]
    normal: [-0.0192, 0.9998, 0.0019]
    stamp: 943.5
    reprojection_error_px: 0.108
- id: placard_14
  text: '3.428'
  text_confidence: 1.0
  position: [28.1746, 14.6455, 1.5016]
  normal: [-0.0063, 0.9988, 0.0485]
  orientation: [-0.002173, 0.689733, 0.724057, -0.002281]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 957.0
  last_seen: 957.0
  observations:
  - text: '3.428'
    confidence: 0.95
    position: [28.1746, 14.6455, 1.5016]
    normal: [-0.0063, 0.9988, 0.0485]
    stamp: 957.0
    reprojection_error_px: 0.109
- id: placard_15
  text: '3.430'
  text_confidence: 1.0
  position: [29.4748, 15.959, 1.5029]
  normal: [0.0001, -0.9999, 0.0147]
  orientation: [0.70189, 5.0e-05, 5.1e-05, 0.712286]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1008.6
  last_seen: 1008.6
  observations:
  - text: '3.430'
    confidence: 0.96
    position: [29.4748, 15.959, 1.5029]
    normal: [0.0001, -0.9999, 0.0147]
    stamp: 1008.6
    reprojection_error_px: 0.184
- id: placard_16
  text: '3.432'
  text_confidence: 1.0
  position: [32.1256, 15.9554, 1.5018]
  normal: [-0.0022, -0.9996, 0.0297]
  orientation: [0.696523, -0.000752, -0.000774, 0.717534]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1055.0
  last_seen: 1055.0
  observations:
  - text: '3.432'
    confidence: 0.96
    position: [32.1256, 15.9554, 1.5018]
    normal: [-0.0022, -0.9996, 0.0297]
    stamp: 1055.0
    reprojection_error_px: 0.184
- id: placard_17
  text: 3.436B
  text_confidence: 1.0
  position: [37.1373, 7.6699, 1.5042]
  normal: [0.9996, 0.0204, 0.0209]
  orientation: [0.489669, 0.499773, 0.51033, 0.500013]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1159.5
  last_seen: 1159.5
  observations:
  - text: 3.436B
    confidence: 0.9
    position: [37.1373, 7.6699, 1.5042]
    normal: [0.9996, 0.0204, 0.0209]
    stamp: 1159.5
    reprojection_error_px: 0.032
- id: placard_18
  text: 3.414B
  text_confidence: 1.0
  position: [25.576, 8.8072, 1.5025]
  normal: [-0.0069, -0.9991, 0.0422]
  orientation: [0.692032, -0.002379, -0.002481, 0.721858]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1394.6
  last_seen: 1394.6
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [25.576, 8.8072, 1.5025]
    normal: [-0.0069, -0.9991, 0.0422]
    stamp: 1394.6
    reprojection_error_px: 0.092
- id: placard_19
  text: 3.516B
  text_confidence: 1.0
  position: [25.6729, 7.1086, 1.5028]
  normal: [0.0143, -0.9993, 0.0345]
  orientation: [0.694779, 0.004956, 0.00513, 0.719187]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1442.1
  last_seen: 1442.1
  observations:
  - text: 3.516B
    confidence: 0.93
    position: [25.6729, 7.1086, 1.5028]
    normal: [0.0143, -0.9993, 0.0345]
    stamp: 1442.1
    reprojection_error_px: 0.059
- id: placard_20
  text: '3.512'
  text_confidence: 1.0
  position: [14.1753, 7.4407, 1.5028]
  normal: [-0.0176, 0.9993, 0.0334]
  orientation: [-0.006132, 0.69517, 0.718791, -0.00634]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1544.6
  last_seen: 1544.6
  observations:
  - text: '3.512'
    confidence: 0.96
    position: [14.1753, 7.4407, 1.5028]
    normal: [-0.0176, 0.9993, 0.0334]
    stamp: 1544.6
    reprojection_error_px: 0.218
- id: placard_21
  text: 3.414B
  text_confidence: 1.0
  position: [17.9569, 13.2748, 1.5023]
  normal: [-0.9992, -0.0057, 0.0386]
  orientation: [0.49166, -0.488847, -0.508094, 0.511018]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1720.7
  last_seen: 1720.7
  observations:
  - text: 3.414B
    confidence: 0.9
    position: [17.9569, 13.2748, 1.5023]
    normal: [-0.9992, -0.0057, 0.0386]
    stamp: 1720.7
    reprojection_error_px: 0.174
- id: placard_22
  text: 3.414A
  text_confidence: 1.0
  position: [12.7911, 13.2734, 1.5027]
  normal: [0.9999, -0.0111, 0.0114]
  orientation: [0.499885, 0.494376, 0.500051, 0.505624]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1735.5
  last_seen: 1735.5
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [12.7911, 13.2734, 1.5027]
    normal: [0.9999, -0.0111, 0.0114]
    stamp: 1735.5
    reprojection_error_px: 0.324
- id: placard_23
  text: 3.436A
  text_confidence: 1.0
  position: [34.7946, 14.8745, 1.5019]
  normal: [0.9989, -0.0003, 0.0467]
  orientation: [0.48825, 0.488107, 0.511473, 0.511623]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2194.9
  last_seen: 2194.9
  observations:
  - text: 3.436A
    confidence: 0.91
    position: [34.7946, 14.8745, 1.5019]
    normal: [0.9989, -0.0003, 0.0467]
    stamp: 2194.9
    reprojection_error_px: 0.093
