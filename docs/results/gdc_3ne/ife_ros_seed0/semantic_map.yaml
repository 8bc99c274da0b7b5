format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '3.422'
  text_confidence: 1.0
  position: [16.7264, 15.9687, 1.5064]
  normal: [-0.0124, -0.9918, 0.1275]
  orientation: [0.660463, -0.004132, -0.004697, 0.750833]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 9.8
  last_seen: 9.8
  observations:
  - text: '3.422'
    confidence: 0.96
    position: [16.7264, 15.9687, 1.5064]
    normal: [-0.0124, -0.9918, 0.1275]
    stamp: 9.8
    reprojection_error_px: 0.0
- id: placard_1
  text: '3.420'
  text_confidence: 1.0
  position: [14.2737, 15.9686, 1.5063]
  normal: [0.0095, -0.992, 0.1258]
  orientation: [0.66112, 0.00315, 0.003575, 0.750265]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 29.2
  last_seen: 29.2
  observations:
  - text: '3.420'
    confidence: 0.95
    position: [14.2737, 15.9686, 1.5063]
    normal: [0.0095, -0.992, 0.1258]
    stamp: 29.2
    reprojection_error_px: 0.0
- id: placard_2
  text: 3.414B
  text_confidence: 1.0
  position: [24.175, 14.6309, 1.5065]
  normal: [-0.0075, 0.9921, 0.1252]
  orientation: [-0.002515, 0.661339, 0.750077, -0.002852]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 123.0
  last_seen: 123.0
  observations:
  - text: 3.414B
    confidence: 0.87
    position: [24.175, 14.6309, 1.5065]
    normal: [-0.0075, 0.9921, 0.1252]
    stamp: 123.0
    reprojection_error_px: 0.0
- id: placard_3
  text: '3.426'
  text_confidence: 1.0
  position: [25.4764, 14.6208, 1.5091]
  normal: [-0.0227, 0.9942, 0.1049]
  orientation: [-0.007644, 0.668965, 0.743206, -0.008493]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 162.8
  last_seen: 162.8
  observations:
  - text: '3.426'
    confidence: 0.96
    position: [25.4764, 14.6208, 1.5091]
    normal: [-0.0227, 0.9942, 0.1049]
    stamp: 162.8
    reprojection_error_px: 0.0
- id: placard_4
  text: '3.428'
  text_confidence: 1.0
  position: [28.1752, 14.6316, 1.5064]
  normal: [-0.0083, 0.9921, 0.1253]
  orientation: [-0.00277, 0.661317, 0.750095, -0.003142]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 174.6
  last_seen: 174.6
  observations:
  - text: '3.428'
    confidence: 0.96
    position: [28.1752, 14.6316, 1.5064]
    normal: [-0.0083, 0.9921, 0.1253]
    stamp: 174.6
    reprojection_error_px: 0.0
- id: placard_5
  text: '3.432'
  text_confidence: 1.0
  position: [32.1256, 15.968, 1.5062]
  normal: [0.0025, -0.9916, 0.1295]
  orientation: [0.659749, 0.000848, 0.000966, 0.751485]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 188.8
  last_seen: 188.8
  observations:
  - text: '3.432'
    confidence: 0.94
    position: [32.1256, 15.968, 1.5062]
    normal: [0.0025, -0.9916, 0.1295]
    stamp: 188.8
    reprojection_error_px: 0.0
- id: placard_6
  text: '3.430'
  text_confidence: 1.0
  position: [29.4736, 15.9682, 1.5062]
  normal: [0.0139, -0.9917, 0.128]
  orientation: [0.660272, 0.004623, 0.005259, 0.750994]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 201.0
  last_seen: 201.0
  observations:
  - text: '3.430'
    confidence: 0.96
    position: [29.4736, 15.9682, 1.5062]
    normal: [0.0139, -0.9917, 0.128]
    stamp: 201.0
    reprojection_error_px: 0.0
- id: placard_7
  text: 3.436A
  text_confidence: 1.0
  position: [34.7729, 14.8686, 1.5088]
  normal: [0.9934, 0.0506, 0.1031]
  orientation: [0.461312, 0.485411, 0.538344, 0.511617]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 393.8
  last_seen: 393.8
  observations:
  - text: 3.436A
    confidence: 0.85
    position: [34.7729, 14.8686, 1.5088]
    normal: [0.9934, 0.0506, 0.1031]
    stamp: 393.8
    reprojection_error_px: 0.0
- id: placard_8
  text: 3.436B
  text_confidence: 0.0
  position: [37.2717, 7.6839, 1.4797]
  normal: [0.93, 0.0558, 0.3633]
  orientation: [0.386853, 0.410751, 0.601015, 0.566047]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 493.0
  last_seen: 493.0
  observations:
  - text: 3.436B
    confidence: 0.0
    position: [37.2717, 7.6839, 1.4797]
    normal: [0.93, 0.0558, 0.3633]
    stamp: 493.0
    reprojection_error_px: 0.0
- id: placard_9
  text: 3.414B
  text_confidence: 1.0
  position: [25.5738, 8.8195, 1.5066]
  normal: [0.023, -0.9925, 0.1197]
  orientation: [0.663412, 0.0077, 0.008684, 0.748165]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 709.6
  last_seen: 709.6
  observations:
  - text: 3.414B
    confidence: 0.9
    position: [25.5738, 8.8195, 1.5066]
    normal: [0.023, -0.9925, 0.1197]
    stamp: 709.6
    reprojection_error_px: 0.0
- id: placard_10
  text: '3.512'
  text_confidence: 1.0
  position: [14.175, 7.4325, 1.5054]
  normal: [0.013, 0.9972, 0.0733]
  orientation: [0.004448, 0.68069, 0.732542, 0.004787]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 800.6
  last_seen: 800.6
  observations:
  - text: '3.512'
    confidence: 0.95
    position: [14.175, 7.4325, 1.5054]
    normal: [0.013, 0.9972, 0.0733]
    stamp: 800.6
    reprojection_error_px: 0.0
- id: placard_11
  text: 3.516B
  text_confidence: 1.0
  position: [25.7028, 7.1531, 1.5135]
  normal: [-0.072, -0.9963, 0.0463]
  orientation: [0.690102, -0.024919, -0.0261, 0.722812]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 929.2
  last_seen: 929.2
  observations:
  - text: 3.516B
    confidence: 0.91
    position: [25.7028, 7.1531, 1.5135]
    normal: [-0.072, -0.9963, 0.0463]
    stamp: 929.2
    reprojection_error_px: 0.0
- id: placard_12
  text: 3.516A
  text_confidence: 1.0
  position: [19.43, 3.6735, 1.5064]
  normal: [0.9918, 0.0153, 0.1266]
  orientation: [0.463654, 0.470875, 0.534793, 0.526592]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1032.4
  last_seen: 1032.4
  observations:
  - text: 3.516A
    confidence: 0.91
    position: [19.43, 3.6735, 1.5064]
    normal: [0.9918, 0.0153, 0.1266]
    stamp: 1032.4
    reprojection_error_px: 0.0
- id: placard_13
  text: 3.414A
  text_confidence: 1.0
  position: [12.7734, 13.2703, 1.5084]
  normal: [0.9929, 0.0403, 0.1115]
  orientation: [0.46165, 0.480778, 0.537718, 0.516325]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1107.6
  last_seen: 1107.6
  observations:
  - text: 3.414A
    confidence: 0.88
    position: [12.7734, 13.2703, 1.5084]
    normal: [0.9929, 0.0403, 0.1115]
    stamp: 1107.6
    reprojection_error_px: 0.0
- id: placard_14
  text: 3.414B
  text_confidence: 1.0
  position: [17.972, 13.2768, 1.5069]
  normal: [-0.992, -0.0287, 0.1232]
  orientation: [0.474921, -0.461367, -0.522175, 0.537516]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1120.6
  last_seen: 1120.6
  observations:
  - text: 3.414B
    confidence: 0.9
    position: [17.972, 13.2768, 1.5069]
    normal: [-0.992, -0.0287, 0.1232]
    stamp: 1120.6
    reprojection_error_px: 0.0
- id: placard_15
  text: '3.418'
  text_confidence: 1.0
  position: [8.9749, 15.9685, 1.5063]
  normal: [0.0114, -0.9923, 0.1236]
  orientation: [0.661939, 0.003786, 0.004287, 0.749536]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1208.8
  last_seen: 1208.8
  observations:
  - text: '3.418'
    confidence: 0.95
    position: [8.9749, 15.9685, 1.5063]
    normal: [0.0114, -0.9923, 0.1236]
    stamp: 1208.8
    reprojection_error_px: 0.0
- id: placard_16
  text: '3.416'
  text_confidence: 1.0
  position: [6.5245, 15.9692, 1.5062]
  normal: [0.0013, -0.9913, 0.1313]
  orientation: [0.659047, 0.00043, 0.00049, 0.752102]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1344.02
  last_seen: 1344.02
  observations:
  - text: '3.416'
    confidence: 0.96
    position: [6.5245, 15.9692, 1.5062]
    normal: [0.0013, -0.9913, 0.1313]
    stamp: 1344.02
    reprojection_error_px: 0.0
- id: placard_17
  text: 3.414A
  text_confidence: 1.0
  position: [7.6757, 14.6319, 1.5061]
  normal: [-0.005, 0.9928, 0.1201]
  orientation: [-0.00167, 0.663289, 0.748359, -0.001884]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1371.82
  last_seen: 1371.82
  observations:
  - text: 3.414A
    confidence: 0.92
    position: [7.6757, 14.6319, 1.5061]
    normal: [-0.005, 0.9928, 0.1201]
    stamp: 1371.82
    reprojection_error_px: 0.0
- id: placard_18
  text: '3.412'
  text_confidence: 1.0
  position: [4.3751, 14.6274, 1.508]
  normal: [-0.0093, 0.9935, 0.1133]
  orientation: [-0.003124, 0.665841, 0.746079, -0.0035]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1385.82
  last_seen: 1385.82
  observations:
  - text: '3.412'
    confidence: 0.96
    position: [4.3751, 14.6274, 1.508]
    normal: [-0.0093, 0.9935, 0.1133]
    stamp: 1385.82
    reprojection_error_px: 0.0
- id: placard_19
  text: '3.508'
  text_confidence: 1.0
  position: [6.5236, 7.4308, 1.5062]
  normal: [0.0195, 0.9959, 0.0888]
  orientation: [0.006609, 0.674938, 0.737809, 0.007225]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1446.62
  last_seen: 1446.62
  observations:
  - text: '3.508'
    confidence: 0.96
    position: [6.5236, 7.4308, 1.5062]
    normal: [0.0195, 0.9959, 0.0888]
    stamp: 1446.62
    reprojection_error_px: 0.0
- id: placard_20
  text: '3.510'
  text_confidence: 1.0
  position: [9.1268, 7.4303, 1.5067]
  normal: [-0.0196, 0.992, 0.1249]
  orientation: [-0.006541, 0.66143, 0.749942, -0.007416]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1457.82
  last_seen: 1457.82
  observations:
  - text: '3.510'
    confidence: 0.95
    position: [9.1268, 7.4303, 1.5067]
    normal: [-0.0196, 0.992, 0.1249]
    stamp: 1457.82
    reprojection_error_px: 0.0
- id: placard_21
  text: 3.414A
  text_confidence: 1.0
  position: [6.7748, 8.8178, 1.5061]
  normal: [0.0076, -0.992, 0.1262]
  orientation: [0.660971, 0.002538, 0.002881, 0.750401]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1469.62
  last_seen: 1469.62
  observations:
  - text: 3.414A
    confidence: 0.9
    position: [6.7748, 8.8178, 1.5061]
    normal: [0.0076, -0.992, 0.1262]
    stamp: 1469.62
    reprojection_error_px: 0.0
- id: placard_22
  text: '3.502'
  text_confidence: 1.0
  position: [-4.9749, 7.4312, 1.5064]
  normal: [-0.0093, 0.9928, 0.1193]
  orientation: [-0.003111, 0.663589, 0.748083, -0.003508]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1577.62
  last_seen: 1577.62
  observations:
  - text: '3.502'
    confidence: 0.96
    position: [-4.9749, 7.4312, 1.5064]
    normal: [-0.0093, 0.9928, 0.1193]
    stamp: 1577.62
    reprojection_error_px: 0.0
- id: placard_23
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3249, 15.9681, 1.5062]
  normal: [0.002, -0.9919, 0.1274]
  orientation: [0.660538, 0.000651, 0.00074, 0.750792]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1821.02
  last_seen: 1821.02
  observations:
  - text: '3.404'
    confidence: 0.95
    position: [-6.3249, 15.9681, 1.5062]
    normal: [0.002, -0.9919, 0.1274]
    stamp: 1821.02
    reprojection_error_px: 0.0
- id: placard_24
  text: '3.402'
  text_confidence: 1.0
  position: [-8.776, 15.9689, 1.5064]
  normal: [0.0046, -0.9922, 0.1243]
  orientation: [0.661687, 0.001525, 0.001728, 0.749776]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1832.02
  last_seen: 1832.02
  observations:
  - text: '3.402'
    confidence: 0.96
    position: [-8.776, 15.9689, 1.5064]
    normal: [0.0046, -0.9922, 0.1243]
    stamp: 1832.02
    reprojection_error_px: 0.0
