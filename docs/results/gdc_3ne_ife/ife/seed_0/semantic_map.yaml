format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '3.422'
  text_confidence: 1.0
  position: [16.7265, 15.9676, 1.506]
  normal: [-0.0112, -0.9918, 0.1275]
  orientation: [0.6605, -0.00372, -0.004228, 0.750805]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 16.1
  last_seen: 16.1
  observations:
  - text: '3.422'
    confidence: 0.96
    position: [16.7265, 15.9676, 1.506]
    normal: [-0.0112, -0.9918, 0.1275]
    stamp: 16.1
    reprojection_error_px: 0.217
- id: placard_1
  text: '3.420'
  text_confidence: 1.0
  position: [14.2738, 15.9689, 1.5064]
  normal: [0.0099, -0.9922, 0.1244]
  orientation: [0.661654, 0.00331, 0.003751, 0.749792]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 29.2
  last_seen: 29.2
  observations:
  - text: '3.420'
    confidence: 0.95
    position: [14.2738, 15.9689, 1.5064]
    normal: [0.0099, -0.9922, 0.1244]
    stamp: 29.2
    reprojection_error_px: 0.215
- id: placard_2
  text: 3.414B
  text_confidence: 1.0
  position: [24.1741, 14.6314, 1.5062]
  normal: [0.0142, 0.9938, 0.1105]
  orientation: [0.004758, 0.666876, 0.745135, 0.005317]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 147.3
  last_seen: 147.3
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [24.1741, 14.6314, 1.5062]
    normal: [0.0142, 0.9938, 0.1105]
    stamp: 147.3
    reprojection_error_px: 0.289
- id: placard_3
  text: '3.418'
  text_confidence: 1.0
  position: [8.9744, 15.9702, 1.5061]
  normal: [0.0149, -0.9913, 0.1309]
  orientation: [0.659171, 0.004947, 0.005643, 0.751956]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 249.8
  last_seen: 249.8
  observations:
  - text: '3.418'
    confidence: 0.96
    position: [8.9744, 15.9702, 1.5061]
    normal: [0.0149, -0.9913, 0.1309]
    stamp: 249.8
    reprojection_error_px: 0.185
- id: placard_4
  text: '3.416'
  text_confidence: 1.0
  position: [6.524, 15.9687, 1.5063]
  normal: [0.0086, -0.9921, 0.1254]
  orientation: [0.661275, 0.002879, 0.003266, 0.750131]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 263.8
  last_seen: 263.8
  observations:
  - text: '3.416'
    confidence: 0.96
    position: [6.524, 15.9687, 1.5063]
    normal: [0.0086, -0.9921, 0.1254]
    stamp: 263.8
    reprojection_error_px: 0.213
- id: placard_5
  text: '3.412'
  text_confidence: 1.0
  position: [4.3727, 14.6269, 1.5078]
  normal: [0.0165, 0.9931, 0.1158]
  orientation: [0.005516, 0.664888, 0.746897, 0.006197]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 275.5
  last_seen: 275.5
  observations:
  - text: '3.412'
    confidence: 0.95
    position: [4.3727, 14.6269, 1.5078]
    normal: [0.0165, 0.9931, 0.1158]
    stamp: 275.5
    reprojection_error_px: 0.201
- id: placard_6
  text: 3.414A
  text_confidence: 1.0
  position: [7.6764, 14.6312, 1.5064]
  normal: [-0.0096, 0.9922, 0.1243]
  orientation: [-0.003195, 0.661685, 0.749766, -0.003621]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 316.8
  last_seen: 316.8
  observations:
  - text: 3.414A
    confidence: 0.89
    position: [7.6764, 14.6312, 1.5064]
    normal: [-0.0096, 0.9922, 0.1243]
    stamp: 316.8
    reprojection_error_px: 0.23
- id: placard_7
  text: '3.508'
  text_confidence: 1.0
  position: [6.5236, 7.4305, 1.5062]
  normal: [0.0226, 0.9964, 0.082]
  orientation: [0.007682, 0.67744, 0.73549, 0.00834]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 495.4
  last_seen: 495.4
  observations:
  - text: '3.508'
    confidence: 0.96
    position: [6.5236, 7.4305, 1.5062]
    normal: [0.0226, 0.9964, 0.082]
    stamp: 495.4
    reprojection_error_px: 0.947
- id: placard_8
  text: '3.510'
  text_confidence: 1.0
  position: [9.1273, 7.4305, 1.5067]
  normal: [-0.027, 0.9916, 0.1264]
  orientation: [-0.009009, 0.660838, 0.750405, -0.01023]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 601.0
  last_seen: 601.0
  observations:
  - text: '3.510'
    confidence: 0.96
    position: [9.1273, 7.4305, 1.5067]
    normal: [-0.027, 0.9916, 0.1264]
    stamp: 601.0
    reprojection_error_px: 0.214
- id: placard_9
  text: 3.414A
  text_confidence: 1.0
  position: [6.7774, 8.8202, 1.5068]
  normal: [-0.0285, -0.9927, 0.117]
  orientation: [0.664373, -0.009537, -0.010726, 0.747264]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 613.1
  last_seen: 613.1
  observations:
  - text: 3.414A
    confidence: 0.89
    position: [6.7774, 8.8202, 1.5068]
    normal: [-0.0285, -0.9927, 0.117]
    stamp: 613.1
    reprojection_error_px: 0.229
- id: placard_10
  text: '3.512'
  text_confidence: 1.0
  position: [14.181, 7.4206, 1.5091]
  normal: [-0.0541, 0.9933, 0.1023]
  orientation: [-0.018208, 0.669704, 0.74213, -0.020177]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 681.7
  last_seen: 681.7
  observations:
  - text: '3.512'
    confidence: 0.96
    position: [14.181, 7.4206, 1.5091]
    normal: [-0.0541, 0.9933, 0.1023]
    stamp: 681.7
    reprojection_error_px: 0.18
- id: placard_11
  text: 3.516A
  text_confidence: 1.0
  position: [19.4321, 3.6747, 1.5059]
  normal: [0.9919, -0.0028, 0.1266]
  orientation: [0.467941, 0.466616, 0.529955, 0.53146]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 805.5
  last_seen: 805.5
  observations:
  - text: 3.516A
    confidence: 0.92
    position: [19.4321, 3.6747, 1.5059]
    normal: [0.9919, -0.0028, 0.1266]
    stamp: 805.5
    reprojection_error_px: 0.215
- id: placard_12
  text: 3.516B
  text_confidence: 1.0
  position: [25.6749, 7.1195, 1.5063]
  normal: [-0.0051, -0.9915, 0.1301]
  orientation: [0.659517, -0.00168, -0.001914, 0.751685]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 832.4
  last_seen: 832.4
  observations:
  - text: 3.516B
    confidence: 0.91
    position: [25.6749, 7.1195, 1.5063]
    normal: [-0.0051, -0.9915, 0.1301]
    stamp: 832.4
    reprojection_error_px: 0.199
- id: placard_13
  text: 3.414B
  text_confidence: 1.0
  position: [25.5509, 8.8417, 1.5147]
  normal: [0.0623, -0.997, 0.045]
  orientation: [0.690685, 0.021573, 0.022566, 0.722482]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 845.2
  last_seen: 845.2
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [25.5509, 8.8417, 1.5147]
    normal: [0.0623, -0.997, 0.045]
    stamp: 845.2
    reprojection_error_px: 0.115
- id: placard_14
  text: 3.436B
  text_confidence: 1.0
  position: [37.1182, 7.6643, 1.5109]
  normal: [0.9945, 0.062, 0.0845]
  orientation: [0.463287, 0.493077, 0.536651, 0.504228]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 994.9
  last_seen: 994.9
  observations:
  - text: 3.436B
    confidence: 0.9
    position: [37.1182, 7.6643, 1.5109]
    normal: [0.9945, 0.062, 0.0845]
    stamp: 994.9
    reprojection_error_px: 0.162
- id: placard_15
  text: 3.436A
  text_confidence: 1.0
  position: [34.7813, 14.874, 1.5064]
  normal: [0.9919, 0.0103, 0.1265]
  orientation: [0.464873, 0.469711, 0.533431, 0.527936]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1111.8
  last_seen: 1111.8
  observations:
  - text: 3.436A
    confidence: 0.92
    position: [34.7813, 14.874, 1.5064]
    normal: [0.9919, 0.0103, 0.1265]
    stamp: 1111.8
    reprojection_error_px: 0.237
- id: placard_16
  text: '3.432'
  text_confidence: 1.0
  position: [32.1244, 15.9693, 1.5066]
  normal: [0.0161, -0.9923, 0.1232]
  orientation: [0.662101, 0.005365, 0.006072, 0.749371]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1128.5
  last_seen: 1128.5
  observations:
  - text: '3.432'
    confidence: 0.96
    position: [32.1244, 15.9693, 1.5066]
    normal: [0.0161, -0.9923, 0.1232]
    stamp: 1128.5
    reprojection_error_px: 0.218
- id: placard_17
  text: '3.430'
  text_confidence: 1.0
  position: [29.4743, 15.969, 1.5065]
  normal: [-0.0016, -0.9924, 0.1233]
  orientation: [0.662084, -0.000533, -0.000603, 0.749429]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1160.9
  last_seen: 1160.9
  observations:
  - text: '3.430'
    confidence: 0.96
    position: [29.4743, 15.969, 1.5065]
    normal: [-0.0016, -0.9924, 0.1233]
    stamp: 1160.9
    reprojection_error_px: 0.212
- id: placard_18
  text: '3.426'
  text_confidence: 1.0
  position: [25.4763, 14.6255, 1.5082]
  normal: [-0.0204, 0.9939, 0.1083]
  orientation: [-0.006839, 0.667674, 0.744383, -0.007625]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1176.6
  last_seen: 1176.6
  observations:
  - text: '3.426'
    confidence: 0.96
    position: [25.4763, 14.6255, 1.5082]
    normal: [-0.0204, 0.9939, 0.1083]
    stamp: 1176.6
    reprojection_error_px: 0.184
- id: placard_19
  text: '3.428'
  text_confidence: 1.0
  position: [28.1751, 14.6308, 1.5065]
  normal: [-0.0061, 0.9922, 0.1244]
  orientation: [-0.002046, 0.661677, 0.749782, -0.002319]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1190.1
  last_seen: 1190.1
  observations:
  - text: '3.428'
    confidence: 0.95
    position: [28.1751, 14.6308, 1.5065]
    normal: [-0.0061, 0.9922, 0.1244]
    stamp: 1190.1
    reprojection_error_px: 0.216
- id: placard_20
  text: 3.414A
  text_confidence: 1.0
  position: [12.7797, 13.2726, 1.5065]
  normal: [0.9919, 0.0263, 0.1243]
  orientation: [0.461645, 0.474065, 0.537153, 0.52308]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1408.1
  last_seen: 1408.1
  observations:
  - text: 3.414A
    confidence: 0.88
    position: [12.7797, 13.2726, 1.5065]
    normal: [0.9919, 0.0263, 0.1243]
    stamp: 1408.1
    reprojection_error_px: 0.191
- id: placard_21
  text: 3.414B
  text_confidence: 1.0
  position: [17.97, 13.2754, 1.5064]
  normal: [-0.9916, -0.015, 0.1287]
  orientation: [0.470248, -0.463167, -0.527153, 0.535213]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1421.8
  last_seen: 1421.8
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [17.97, 13.2754, 1.5064]
    normal: [-0.9916, -0.015, 0.1287]
    stamp: 1421.8
    reprojection_error_px: 0.198
- id: placard_22
  text: '3.502'
  text_confidence: 1.0
  position: [-4.9764, 7.4316, 1.5064]
  normal: [0.0154, 0.992, 0.125]
  orientation: [0.00513, 0.661416, 0.749979, 0.005817]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1614.6
  last_seen: 1614.6
  observations:
  - text: '3.502'
    confidence: 0.95
    position: [-4.9764, 7.4316, 1.5064]
    normal: [0.0154, 0.992, 0.125]
    stamp: 1614.6
    reprojection_error_px: 0.22
- id: placard_23
  text: '3.404'
  text_confidence: 1.0
  position: [-6.324, 15.9694, 1.5063]
  normal: [-0.012, -0.9912, 0.1317]
  orientation: [0.658888, -0.00399, -0.004555, 0.752217]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1656.5
  last_seen: 1656.5
  observations:
  - text: '3.404'
    confidence: 0.96
    position: [-6.324, 15.9694, 1.5063]
    normal: [-0.012, -0.9912, 0.1317]
    stamp: 1656.5
    reprojection_error_px: 0.205
- id: placard_24
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7853, 15.9812, 1.5107]
  normal: [0.0596, -0.9945, 0.0865]
  orientation: [0.675537, 0.020216, 0.022047, 0.736719]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1668.1
  last_seen: 1668.1
  observations:
  - text: '3.402'
    confidence: 0.96
    position: [-8.7853, 15.9812, 1.5107]
    normal: [0.0596, -0.9945, 0.0865]
    stamp: 1668.1
    reprojection_error_px: 0.191
