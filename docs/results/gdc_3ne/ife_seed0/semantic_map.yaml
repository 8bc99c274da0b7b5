format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '3.422'
  text_confidence: 1.0
  position: [16.7264, 15.969, 1.5064]
  normal: [-0.0147, -0.9921, 0.1244]
  orientation: [0.661661, -0.0049, -0.005553, 0.749766]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 16.1
  last_seen: 16.1
  observations:
  - text: '3.422'
    confidence: 0.96
    position: [16.7264, 15.969, 1.5064]
    normal: [-0.0147, -0.9921, 0.1244]
    stamp: 16.1
    reprojection_error_px: 0.217
- id: placard_1
  text: '3.420'
  text_confidence: 1.0
  position: [14.2741, 15.9692, 1.5065]
  normal: [0.0056, -0.9924, 0.1232]
  orientation: [0.662106, 0.001872, 0.002119, 0.749405]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 29.2
  last_seen: 29.2
  observations:
  - text: '3.420'
    confidence: 0.96
    position: [14.2741, 15.9692, 1.5065]
    normal: [0.0056, -0.9924, 0.1232]
    stamp: 29.2
    reprojection_error_px: 0.226
- id: placard_2
  text: 3.414B
  text_confidence: 1.0
  position: [24.1751, 14.6312, 1.5064]
  normal: [-0.0088, 0.992, 0.1263]
  orientation: [-0.002916, 0.660931, 0.750433, -0.003311]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 147.1
  last_seen: 147.1
  observations:
  - text: 3.414B
    confidence: 0.89
    position: [24.1751, 14.6312, 1.5064]
    normal: [-0.0088, 0.992, 0.1263]
    stamp: 147.1
    reprojection_error_px: 0.215
- id: placard_3
  text: '3.426'
  text_confidence: 1.0
  position: [25.4622, 14.6129, 1.5122]
  normal: [0.0597, 0.9952, 0.078]
  orientation: [0.020336, 0.678673, 0.733829, 0.021989]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 177.9
  last_seen: 177.9
  observations:
  - text: '3.426'
    confidence: 0.96
    position: [25.4622, 14.6129, 1.5122]
    normal: [0.0597, 0.9952, 0.078]
    stamp: 177.9
    reprojection_error_px: 0.132
- id: placard_4
  text: '3.428'
  text_confidence: 1.0
  position: [28.1748, 14.6315, 1.5064]
  normal: [-0.0005, 0.9922, 0.1245]
  orientation: [-0.000154, 0.661622, 0.749838, -0.000174]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 223.1
  last_seen: 223.1
  observations:
  - text: '3.428'
    confidence: 0.96
    position: [28.1748, 14.6315, 1.5064]
    normal: [-0.0005, 0.9922, 0.1245]
    stamp: 223.1
    reprojection_error_px: 0.22
- id: placard_5
  text: '3.432'
  text_confidence: 1.0
  position: [32.1266, 15.9684, 1.5062]
  normal: [-0.0147, -0.9919, 0.1266]
  orientation: [0.660833, -0.004892, -0.005556, 0.750497]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 238.8
  last_seen: 238.8
  observations:
  - text: '3.432'
    confidence: 0.95
    position: [32.1266, 15.9684, 1.5062]
    normal: [-0.0147, -0.9919, 0.1266]
    stamp: 238.8
    reprojection_error_px: 0.227
- id: placard_6
  text: '3.430'
  text_confidence: 1.0
  position: [29.4739, 15.969, 1.5065]
  normal: [0.0086, -0.9919, 0.1271]
  orientation: [0.660635, 0.002862, 0.003252, 0.750695]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 280.6
  last_seen: 280.6
  observations:
  - text: '3.430'
    confidence: 0.95
    position: [29.4739, 15.969, 1.5065]
    normal: [0.0086, -0.9919, 0.1271]
    stamp: 280.6
    reprojection_error_px: 0.226
- id: placard_7
  text: 3.436A
  text_confidence: 1.0
  position: [34.7787, 14.8769, 1.5071]
  normal: [0.9925, -0.0295, 0.119]
  orientation: [0.476232, 0.462277, 0.520993, 0.536721]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 422.1
  last_seen: 422.1
  observations:
  - text: 3.436A
    confidence: 0.88
    position: [34.7787, 14.8769, 1.5071]
    normal: [0.9925, -0.0295, 0.119]
    stamp: 422.1
    reprojection_error_px: 0.22
- id: placard_8
  text: 3.436B
  text_confidence: 1.0
  position: [37.1198, 7.6665, 1.5097]
  normal: [0.9939, 0.0587, 0.0938]
  orientation: [0.461731, 0.489814, 0.538117, 0.507265]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 507.4
  last_seen: 507.4
  observations:
  - text: 3.436B
    confidence: 0.92
    position: [37.1198, 7.6665, 1.5097]
    normal: [0.9939, 0.0587, 0.0938]
    stamp: 507.4
    reprojection_error_px: 0.167
- id: placard_9
  text: 3.516B
  text_confidence: 1.0
  position: [25.6726, 7.1212, 1.5069]
  normal: [0.0168, -0.9926, 0.1205]
  orientation: [0.663114, 0.005597, 0.006318, 0.748471]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 863.3
  last_seen: 863.3
  observations:
  - text: 3.516B
    confidence: 0.91
    position: [25.6726, 7.1212, 1.5069]
    normal: [0.0168, -0.9926, 0.1205]
    stamp: 863.3
    reprojection_error_px: 0.195
- id: placard_10
  text: 3.414B
  text_confidence: 1.0
  position: [25.5748, 8.8191, 1.5065]
  normal: [0.0107, -0.9922, 0.1244]
  orientation: [0.661659, 0.003559, 0.004033, 0.749786]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 911.3
  last_seen: 911.3
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [25.5748, 8.8191, 1.5065]
    normal: [0.0107, -0.9922, 0.1244]
    stamp: 911.3
    reprojection_error_px: 0.22
- id: placard_11
  text: '3.512'
  text_confidence: 1.0
  position: [14.1737, 7.4307, 1.5065]
  normal: [0.0085, 0.9924, 0.1224]
  orientation: [0.002831, 0.662396, 0.749142, 0.003201]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 948.2
  last_seen: 948.2
  observations:
  - text: '3.512'
    confidence: 0.96
    position: [14.1737, 7.4307, 1.5065]
    normal: [0.0085, 0.9924, 0.1224]
    stamp: 948.2
    reprojection_error_px: 0.224
- id: placard_12
  text: 3.414A
  text_confidence: 1.0
  position: [12.78, 13.2745, 1.5064]
  normal: [0.992, 0.0017, 0.1261]
  orientation: [0.467008, 0.467818, 0.531049, 0.530129]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1211.0
  last_seen: 1211.0
  observations:
  - text: 3.414A
    confidence: 0.88
    position: [12.78, 13.2745, 1.5064]
    normal: [0.992, 0.0017, 0.1261]
    stamp: 1211.0
    reprojection_error_px: 0.194
- id: placard_13
  text: 3.414B
  text_confidence: 1.0
  position: [17.9702, 13.2728, 1.5063]
  normal: [-0.9923, 0.0239, 0.1214]
  orientation: [0.462998, -0.474276, -0.535811, 0.523069]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1225.3
  last_seen: 1225.3
  observations:
  - text: 3.414B
    confidence: 0.88
    position: [17.9702, 13.2728, 1.5063]
    normal: [-0.9923, 0.0239, 0.1214]
    stamp: 1225.3
    reprojection_error_px: 0.185
- id: placard_14
  text: '3.418'
  text_confidence: 1.0
  position: [8.9743, 15.9698, 1.5068]
  normal: [0.0172, -0.9925, 0.1211]
  orientation: [0.662901, 0.005756, 0.0065, 0.748657]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1314.8
  last_seen: 1314.8
  observations:
  - text: '3.418'
    confidence: 0.96
    position: [8.9743, 15.9698, 1.5068]
    normal: [0.0172, -0.9925, 0.1211]
    stamp: 1314.8
    reprojection_error_px: 0.231
- id: placard_15
  text: '3.510'
  text_confidence: 1.0
  position: [9.1246, 7.4317, 1.5063]
  normal: [0.0137, 0.9916, 0.1285]
  orientation: [0.004558, 0.660087, 0.751157, 0.005186]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1501.0
  last_seen: 1501.0
  observations:
  - text: '3.510'
    confidence: 0.96
    position: [9.1246, 7.4317, 1.5063]
    normal: [0.0137, 0.9916, 0.1285]
    stamp: 1501.0
    reprojection_error_px: 0.223
- id: placard_16
  text: '3.508'
  text_confidence: 1.0
  position: [6.5229, 7.43, 1.5068]
  normal: [0.0208, 0.9922, 0.1229]
  orientation: [0.006932, 0.662206, 0.749248, 0.007844]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1513.9
  last_seen: 1513.9
  observations:
  - text: '3.508'
    confidence: 0.96
    position: [6.5229, 7.43, 1.5068]
    normal: [0.0208, 0.9922, 0.1229]
    stamp: 1513.9
    reprojection_error_px: 0.208
- id: placard_17
  text: 3.414A
  text_confidence: 1.0
  position: [6.7744, 8.818, 1.5057]
  normal: [-0.0005, -0.995, 0.1003]
  orientation: [0.670722, -0.000164, -0.000181, 0.741709]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1551.2
  last_seen: 1551.2
  observations:
  - text: 3.414A
    confidence: 0.9
    position: [6.7744, 8.818, 1.5057]
    normal: [-0.0005, -0.995, 0.1003]
    stamp: 1551.2
    reprojection_error_px: 0.747
- id: placard_18
  text: '3.502'
  text_confidence: 1.0
  position: [-4.9736, 7.4299, 1.507]
  normal: [-0.0232, 0.9924, 0.1205]
  orientation: [-0.007742, 0.663077, 0.74846, -0.008739]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1657.7
  last_seen: 1657.7
  observations:
  - text: '3.502'
    confidence: 0.96
    position: [-4.9736, 7.4299, 1.507]
    normal: [-0.0232, 0.9924, 0.1205]
    stamp: 1657.7
    reprojection_error_px: 0.217
- id: placard_19
  text: '3.416'
  text_confidence: 1.0
  position: [6.5261, 15.9706, 1.5065]
  normal: [-0.0216, -0.992, 0.1244]
  orientation: [0.661634, -0.007191, -0.008149, 0.749748]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1807.2
  last_seen: 1807.2
  observations:
  - text: '3.416'
    confidence: 0.96
    position: [6.5261, 15.9706, 1.5065]
    normal: [-0.0216, -0.992, 0.1244]
    stamp: 1807.2
    reprojection_error_px: 0.191
- id: placard_20
  text: '3.412'
  text_confidence: 1.0
  position: [4.3704, 14.6059, 1.5146]
  normal: [0.0058, 0.9985, 0.0543]
  orientation: [0.001981, 0.687625, 0.72606, 0.002092]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1818.6
  last_seen: 1818.6
  observations:
  - text: '3.412'
    confidence: 0.96
    position: [4.3704, 14.6059, 1.5146]
    normal: [0.0058, 0.9985, 0.0543]
    stamp: 1818.6
    reprojection_error_px: 0.092
- id: placard_21
  text: 3.414A
  text_confidence: 1.0
  position: [7.6765, 14.6307, 1.5065]
  normal: [-0.0118, 0.9924, 0.1224]
  orientation: [-0.003929, 0.662415, 0.749114, -0.004443]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1862.0
  last_seen: 1862.0
  observations:
  - text: 3.414A
    confidence: 0.9
    position: [7.6765, 14.6307, 1.5065]
    normal: [-0.0118, 0.9924, 0.1224]
    stamp: 1862.0
    reprojection_error_px: 0.21
- id: placard_22
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3248, 15.9686, 1.5064]
  normal: [0.0075, -0.9917, 0.1286]
  orientation: [0.660063, 0.002508, 0.002854, 0.7512]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1982.4
  last_seen: 1982.4
  observations:
  - text: '3.404'
    confidence: 0.96
    position: [-6.3248, 15.9686, 1.5064]
    normal: [0.0075, -0.9917, 0.1286]
    stamp: 1982.4
    reprojection_error_px: 0.229
- id: placard_23
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7758, 15.9681, 1.5061]
  normal: [0.0081, -0.992, 0.1257]
  orientation: [0.661165, 0.002705, 0.00307, 0.750229]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1997.6
  last_seen: 1997.6
  observations:
  - text: '3.402'
    confidence: 0.96
    position: [-8.7758, 15.9681, 1.5061]
    normal: [0.0081, -0.992, 0.1257]
    stamp: 1997.6
    reprojection_error_px: 0.219
