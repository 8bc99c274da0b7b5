format_version: 1
frame_id: map
placards:
- id: placard_0
  text: 3.436B
  text_confidence: 1.0
  position: [37.1164, 7.6639, 1.5114]
  normal: [0.9941, 0.0643, 0.0876]
  orientation: [0.46194, 0.492773, 0.537993, 0.504331]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 73.3
  last_seen: 73.3
  observations:
  - text: 3.436B
    confidence: 0.91
    position: [37.1164, 7.6639, 1.5114]
    normal: [0.9941, 0.0643, 0.0876]
    stamp: 73.3
    reprojection_error_px: 0.187
- id: placard_1
  text: 3.436A
  text_confidence: 1.0
  position: [34.7759, 14.8778, 1.5079]
  normal: [0.9924, -0.0356, 0.1182]
  orientation: [0.477879, 0.461036, 0.519146, 0.538112]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 119.1
  last_seen: 119.1
  observations:
  - text: 3.436A
    confidence: 0.9
    position: [34.7759, 14.8778, 1.5079]
    normal: [0.9924, -0.0356, 0.1182]
    stamp: 119.1
    reprojection_error_px: 0.199
- id: placard_2
  text: '3.432'
  text_confidence: 1.0
  position: [32.1247, 15.9689, 1.5065]
  normal: [0.0147, -0.9915, 0.129]
  orientation: [0.65992, 0.004905, 0.005584, 0.751299]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 135.9
  last_seen: 135.9
  observations:
  - text: '3.432'
    confidence: 0.96
    position: [32.1247, 15.9689, 1.5065]
    normal: [0.0147, -0.9915, 0.129]
    stamp: 135.9
    reprojection_error_px: 0.224
- id: placard_3
  text: '3.430'
  text_confidence: 1.0
  position: [29.4736, 15.9694, 1.5066]
  normal: [0.0155, -0.9915, 0.1292]
  orientation: [0.65981, 0.005172, 0.00589, 0.751391]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 176.8
  last_seen: 176.8
  observations:
  - text: '3.430'
    confidence: 0.96
    position: [29.4736, 15.9694, 1.5066]
    normal: [0.0155, -0.9915, 0.1292]
    stamp: 176.8
    reprojection_error_px: 0.223
- id: placard_4
  text: '3.428'
  text_confidence: 1.0
  position: [28.1737, 14.6306, 1.5068]
  normal: [0.0093, 0.9921, 0.1251]
  orientation: [0.003085, 0.661392, 0.750026, 0.003498]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 187.3
  last_seen: 187.3
  observations:
  - text: '3.428'
    confidence: 0.95
    position: [28.1737, 14.6306, 1.5068]
    normal: [0.0093, 0.9921, 0.1251]
    stamp: 187.3
    reprojection_error_px: 0.225
- id: placard_5
  text: '3.426'
  text_confidence: 1.0
  position: [25.4728, 14.6272, 1.5076]
  normal: [0.0163, 0.9925, 0.1214]
  orientation: [0.005426, 0.662775, 0.748774, 0.00613]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 200.4
  last_seen: 200.4
  observations:
  - text: '3.426'
    confidence: 0.96
    position: [25.4728, 14.6272, 1.5076]
    normal: [0.0163, 0.9925, 0.1214]
    stamp: 200.4
    reprojection_error_px: 0.205
- id: placard_6
  text: 3.414B
  text_confidence: 1.0
  position: [24.1734, 14.6299, 1.5067]
  normal: [0.0155, 0.9916, 0.1283]
  orientation: [0.005161, 0.66018, 0.751067, 0.005871]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 210.3
  last_seen: 210.3
  observations:
  - text: 3.414B
    confidence: 0.89
    position: [24.1734, 14.6299, 1.5067]
    normal: [0.0155, 0.9916, 0.1283]
    stamp: 210.3
    reprojection_error_px: 0.221
- id: placard_7
  text: '3.422'
  text_confidence: 1.0
  position: [16.7262, 15.9675, 1.5057]
  normal: [0.0011, -0.9938, 0.1116]
  orientation: [0.666489, 0.000367, 0.00041, 0.745515]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 307.2
  last_seen: 307.2
  observations:
  - text: '3.422'
    confidence: 0.94
    position: [16.7262, 15.9675, 1.5057]
    normal: [0.0011, -0.9938, 0.1116]
    stamp: 307.2
    reprojection_error_px: 0.782
- id: placard_8
  text: 3.414B
  text_confidence: 1.0
  position: [25.5751, 8.8178, 1.5064]
  normal: [0.0074, -0.992, 0.126]
  orientation: [0.661062, 0.002479, 0.002814, 0.750322]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 549.1
  last_seen: 549.1
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [25.5751, 8.8178, 1.5064]
    normal: [0.0074, -0.992, 0.126]
    stamp: 549.1
    reprojection_error_px: 0.24
- id: placard_9
  text: 3.516B
  text_confidence: 1.0
  position: [25.6724, 7.1221, 1.5071]
  normal: [0.0305, -0.9916, 0.1258]
  orientation: [0.661054, 0.010178, 0.011551, 0.750181]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 596.8
  last_seen: 596.8
  observations:
  - text: 3.516B
    confidence: 0.92
    position: [25.6724, 7.1221, 1.5071]
    normal: [0.0305, -0.9916, 0.1258]
    stamp: 596.8
    reprojection_error_px: 0.212
- id: placard_10
  text: 3.516A
  text_confidence: 1.0
  position: [19.4309, 3.6749, 1.5063]
  normal: [0.9915, -0.0011, 0.1302]
  orientation: [0.466589, 0.46606, 0.531245, 0.531848]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 690.0
  last_seen: 690.0
  observations:
  - text: 3.516A
    confidence: 0.91
    position: [19.4309, 3.6749, 1.5063]
    normal: [0.9915, -0.0011, 0.1302]
    stamp: 690.0
    reprojection_error_px: 0.267
- id: placard_11
  text: 3.414B
  text_confidence: 1.0
  position: [17.9698, 13.2754, 1.5065]
  normal: [-0.9915, -0.0135, 0.1294]
  orientation: [0.469692, -0.46332, -0.527737, 0.534994]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 803.8
  last_seen: 803.8
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [17.9698, 13.2754, 1.5065]
    normal: [-0.9915, -0.0135, 0.1294]
    stamp: 803.8
    reprojection_error_px: 0.226
- id: placard_12
  text: 3.414A
  text_confidence: 1.0
  position: [12.7782, 13.2763, 1.5069]
  normal: [0.9916, -0.0228, 0.1277]
  orientation: [0.472325, 0.461585, 0.524824, 0.537036]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 817.7
  last_seen: 817.7
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [12.7782, 13.2763, 1.5069]
    normal: [0.9916, -0.0228, 0.1277]
    stamp: 817.7
    reprojection_error_px: 0.193
- id: placard_13
  text: '3.420'
  text_confidence: 1.0
  position: [14.2722, 15.9708, 1.5071]
  normal: [0.0332, -0.9913, 0.127]
  orientation: [0.660594, 0.011057, 0.012563, 0.750557]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 877.4
  last_seen: 877.4
  observations:
  - text: '3.420'
    confidence: 0.95
    position: [14.2722, 15.9708, 1.5071]
    normal: [0.0332, -0.9913, 0.127]
    stamp: 877.4
    reprojection_error_px: 0.228
- id: placard_14
  text: '3.512'
  text_confidence: 1.0
  position: [14.1711, 7.432, 1.5063]
  normal: [0.0785, 0.9882, 0.1317]
  orientation: [0.026102, 0.65839, 0.751634, 0.029798]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1096.1
  last_seen: 1096.1
  observations:
  - text: '3.512'
    confidence: 0.81
    position: [14.1711, 7.432, 1.5063]
    normal: [0.0785, 0.9882, 0.1317]
    stamp: 1096.1
    reprojection_error_px: 0.271
- id: placard_15
  text: '3.510'
  text_confidence: 1.0
  position: [9.1237, 7.4306, 1.5067]
  normal: [0.0279, 0.9916, 0.1259]
  orientation: [0.009298, 0.661022, 0.750235, 0.010553]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1113.7
  last_seen: 1113.7
  observations:
  - text: '3.510'
    confidence: 0.95
    position: [9.1237, 7.4306, 1.5067]
    normal: [0.0279, 0.9916, 0.1259]
    stamp: 1113.7
    reprojection_error_px: 0.22
- id: placard_16
  text: '3.508'
  text_confidence: 1.0
  position: [6.5239, 7.432, 1.5062]
  normal: [0.008, 0.991, 0.1334]
  orientation: [0.002647, 0.658243, 0.752795, 0.003027]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1126.3
  last_seen: 1126.3
  observations:
  - text: '3.508'
    confidence: 0.95
    position: [6.5239, 7.432, 1.5062]
    normal: [0.008, 0.991, 0.1334]
    stamp: 1126.3
    reprojection_error_px: 0.231
- id: placard_17
  text: 3.414A
  text_confidence: 1.0
  position: [6.7743, 8.8197, 1.5066]
  normal: [0.0199, -0.9913, 0.1299]
  orientation: [0.659547, 0.006617, 0.007541, 0.751596]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1180.2
  last_seen: 1180.2
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [6.7743, 8.8197, 1.5066]
    normal: [0.0199, -0.9913, 0.1299]
    stamp: 1180.2
    reprojection_error_px: 0.223
- id: placard_18
  text: '3.416'
  text_confidence: 1.0
  position: [6.5243, 15.9705, 1.5065]
  normal: [0.0059, -0.991, 0.134]
  orientation: [0.658043, 0.00197, 0.002254, 0.752974]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1282.5
  last_seen: 1282.5
  observations:
  - text: '3.416'
    confidence: 0.96
    position: [6.5243, 15.9705, 1.5065]
    normal: [0.0059, -0.991, 0.134]
    stamp: 1282.5
    reprojection_error_px: 0.237
- id: placard_19
  text: '3.418'
  text_confidence: 1.0
  position: [8.9703, 15.9755, 1.5087]
  normal: [0.0483, -0.9926, 0.1113]
  orientation: [0.666417, 0.016195, 0.01811, 0.745183]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1321.9
  last_seen: 1321.9
  observations:
  - text: '3.418'
    confidence: 0.95
    position: [8.9703, 15.9755, 1.5087]
    normal: [0.0483, -0.9926, 0.1113]
    stamp: 1321.9
    reprojection_error_px: 0.21
- id: placard_20
  text: '3.412'
  text_confidence: 1.0
  position: [4.3729, 14.6267, 1.5079]
  normal: [0.0165, 0.9932, 0.1156]
  orientation: [0.005513, 0.664957, 0.746836, 0.006191]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1338.5
  last_seen: 1338.5
  observations:
  - text: '3.412'
    confidence: 0.95
    position: [4.3729, 14.6267, 1.5079]
    normal: [0.0165, 0.9932, 0.1156]
    stamp: 1338.5
    reprojection_error_px: 0.202
- id: placard_21
  text: 3.414A
  text_confidence: 1.0
  position: [7.6768, 14.6306, 1.5066]
  normal: [-0.0166, 0.9915, 0.1291]
  orientation: [-0.005508, 0.659881, 0.751324, -0.006271]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1434.1
  last_seen: 1434.1
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [7.6768, 14.6306, 1.5066]
    normal: [-0.0166, 0.9915, 0.1291]
    stamp: 1434.1
    reprojection_error_px: 0.22
- id: placard_22
  text: '3.502'
  text_confidence: 1.0
  position: [-4.975, 7.4308, 1.5066]
  normal: [-0.0073, 0.9923, 0.1239]
  orientation: [-0.002421, 0.661868, 0.749612, -0.002742]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1540.7
  last_seen: 1540.7
  observations:
  - text: '3.502'
    confidence: 0.96
    position: [-4.975, 7.4308, 1.5066]
    normal: [-0.0073, 0.9923, 0.1239]
    stamp: 1540.7
    reprojection_error_px: 0.221
- id: placard_23
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3252, 15.97, 1.5064]
  normal: [0.01, -0.9907, 0.1354]
  orientation: [0.657492, 0.003326, 0.003812, 0.753445]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1591.9
  last_seen: 1591.9
  observations:
  - text: '3.404'
    confidence: 0.9
    position: [-6.3252, 15.97, 1.5064]
    normal: [0.01, -0.9907, 0.1354]
    stamp: 1591.9
    reprojection_error_px: 0.207
- id: placard_24
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7766, 15.9697, 1.5068]
  normal: [0.0135, -0.9918, 0.1274]
  orientation: [0.660513, 0.004497, 0.005112, 0.750784]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1604.3
  last_seen: 1604.3
  observations:
  - text: '3.402'
    confidence: 0.95
    position: [-8.7766, 15.9697, 1.5068]
    normal: [0.0135, -0.9918, 0.1274]
    stamp: 1604.3
    reprojection_error_px: 0.223
