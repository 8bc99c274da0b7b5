format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '3.422'
  text_confidence: 1.0
  position: [16.7265, 15.9689, 1.5065]
  normal: [-0.0195, -0.9916, 0.1277]
  orientation: [0.660384, -0.006476, -0.007363, 0.750864]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 16.0
  last_seen: 16.0
  observations:
  - text: '3.422'
    confidence: 0.96
    position: [16.7265, 15.9689, 1.5065]
    normal: [-0.0195, -0.9916, 0.1277]
    stamp: 16.0
    reprojection_error_px: 0.24
- id: placard_1
  text: '3.420'
  text_confidence: 1.0
  position: [14.274, 15.9686, 1.5063]
  normal: [0.0079, -0.992, 0.1258]
  orientation: [0.661122, 0.002638, 0.002994, 0.750268]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 28.9
  last_seen: 28.9
  observations:
  - text: '3.420'
    confidence: 0.95
    position: [14.274, 15.9686, 1.5063]
    normal: [0.0079, -0.992, 0.1258]
    stamp: 28.9
    reprojection_error_px: 0.216
- id: placard_2
  text: 3.414B
  text_confidence: 1.0
  position: [24.1742, 14.631, 1.5064]
  normal: [0.0087, 0.9927, 0.1201]
  orientation: [0.002903, 0.663276, 0.748362, 0.003275]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 134.0
  last_seen: 134.0
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [24.1742, 14.631, 1.5064]
    normal: [0.0087, 0.9927, 0.1201]
    stamp: 134.0
    reprojection_error_px: 0.241
- id: placard_3
  text: '3.428'
  text_confidence: 1.0
  position: [28.1749, 14.6318, 1.5062]
  normal: [-0.0014, 0.9919, 0.1272]
  orientation: [-0.00047, 0.660597, 0.75074, -0.000534]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 213.9
  last_seen: 213.9
  observations:
  - text: '3.428'
    confidence: 0.95
    position: [28.1749, 14.6318, 1.5062]
    normal: [-0.0014, 0.9919, 0.1272]
    stamp: 213.9
    reprojection_error_px: 0.223
- id: placard_4
  text: '3.432'
  text_confidence: 1.0
  position: [32.127, 15.9698, 1.5068]
  normal: [-0.0203, -0.9921, 0.1237]
  orientation: [0.661904, -0.006772, -0.007668, 0.749519]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 229.3
  last_seen: 229.3
  observations:
  - text: '3.432'
    confidence: 0.95
    position: [32.127, 15.9698, 1.5068]
    normal: [-0.0203, -0.9921, 0.1237]
    stamp: 229.3
    reprojection_error_px: 0.212
- id: placard_5
  text: '3.430'
  text_confidence: 1.0
  position: [29.4742, 15.9684, 1.5063]
  normal: [0.0031, -0.9915, 0.1303]
  orientation: [0.659419, 0.001033, 0.001178, 0.751774]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 271.8
  last_seen: 271.8
  observations:
  - text: '3.430'
    confidence: 0.96
    position: [29.4742, 15.9684, 1.5063]
    normal: [0.0031, -0.9915, 0.1303]
    stamp: 271.8
    reprojection_error_px: 0.239
- id: placard_6
  text: '3.426'
  text_confidence: 1.0
  position: [25.4729, 14.6257, 1.5082]
  normal: [0.0141, 0.9934, 0.1143]
  orientation: [0.004708, 0.665465, 0.746396, 0.005281]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 403.3
  last_seen: 403.3
  observations:
  - text: '3.426'
    confidence: 0.96
    position: [25.4729, 14.6257, 1.5082]
    normal: [0.0141, 0.9934, 0.1143]
    stamp: 403.3
    reprojection_error_px: 0.193
- id: placard_7
  text: 3.436A
  text_confidence: 1.0
  position: [34.7819, 14.875, 1.5061]
  normal: [0.9923, -0.011, 0.1235]
  orientation: [0.470685, 0.465494, 0.527039, 0.532917]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 648.3
  last_seen: 648.3
  observations:
  - text: 3.436A
    confidence: 0.92
    position: [34.7819, 14.875, 1.5061]
    normal: [0.9923, -0.011, 0.1235]
    stamp: 648.3
    reprojection_error_px: 0.212
- id: placard_8
  text: 3.414B
  text_confidence: 1.0
  position: [17.9753, 13.2692, 1.5083]
  normal: [-0.9928, 0.0517, 0.1077]
  orientation: [0.45988, -0.484438, -0.53973, 0.512369]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 810.6
  last_seen: 810.6
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [17.9753, 13.2692, 1.5083]
    normal: [-0.9928, 0.0517, 0.1077]
    stamp: 810.6
    reprojection_error_px: 0.215
- id: placard_9
  text: 3.414A
  text_confidence: 1.0
  position: [12.7811, 13.274, 1.5061]
  normal: [0.9912, 0.0044, 0.1327]
  orientation: [0.464623, 0.466689, 0.53331, 0.530949]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 825.2
  last_seen: 825.2
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [12.7811, 13.274, 1.5061]
    normal: [0.9912, 0.0044, 0.1327]
    stamp: 825.2
    reprojection_error_px: 0.215
- id: placard_10
  text: '3.418'
  text_confidence: 1.0
  position: [8.9761, 15.9682, 1.5055]
  normal: [0.0099, -0.9971, 0.0752]
  orientation: [0.680004, 0.003367, 0.00363, 0.733192]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 922.8
  last_seen: 922.8
  observations:
  - text: '3.418'
    confidence: 0.96
    position: [8.9761, 15.9682, 1.5055]
    normal: [0.0099, -0.9971, 0.0752]
    stamp: 922.8
    reprojection_error_px: 1.12
- id: placard_11
  text: '3.416'
  text_confidence: 1.0
  position: [6.524, 15.9682, 1.5063]
  normal: [0.0091, -0.9922, 0.1244]
  orientation: [0.661647, 0.003049, 0.003455, 0.749801]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 935.8
  last_seen: 935.8
  observations:
  - text: '3.416'
    confidence: 0.96
    position: [6.524, 15.9682, 1.5063]
    normal: [0.0091, -0.9922, 0.1244]
    stamp: 935.8
    reprojection_error_px: 0.227
- id: placard_12
  text: 3.414A
  text_confidence: 1.0
  position: [7.676, 14.6306, 1.5066]
  normal: [-0.0077, 0.9927, 0.1203]
  orientation: [-0.002559, 0.663195, 0.748437, -0.002888]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 975.3
  last_seen: 975.3
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [7.676, 14.6306, 1.5066]
    normal: [-0.0077, 0.9927, 0.1203]
    stamp: 975.3
    reprojection_error_px: 0.211
- id: placard_13
  text: '3.412'
  text_confidence: 1.0
  position: [4.3733, 14.6273, 1.5076]
  normal: [0.0119, 0.993, 0.1179]
  orientation: [0.003975, 0.664113, 0.747609, 0.004474]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 989.9
  last_seen: 989.9
  observations:
  - text: '3.412'
    confidence: 0.96
    position: [4.3733, 14.6273, 1.5076]
    normal: [0.0119, 0.993, 0.1179]
    stamp: 989.9
    reprojection_error_px: 0.204
- id: placard_14
  text: 3.414A
  text_confidence: 1.0
  position: [6.7755, 8.8175, 1.5062]
  normal: [0.0023, -0.9921, 0.1254]
  orientation: [0.66129, 0.00078, 0.000885, 0.75013]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1075.5
  last_seen: 1075.5
  observations:
  - text: 3.414A
    confidence: 0.9
    position: [6.7755, 8.8175, 1.5062]
    normal: [0.0023, -0.9921, 0.1254]
    stamp: 1075.5
    reprojection_error_px: 0.234
- id: placard_15
  text: '3.510'
  text_confidence: 1.0
  position: [9.1264, 7.431, 1.5065]
  normal: [-0.0125, 0.9923, 0.1229]
  orientation: [-0.00417, 0.662203, 0.749298, -0.004718]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1087.4
  last_seen: 1087.4
  observations:
  - text: '3.510'
    confidence: 0.95
    position: [9.1264, 7.431, 1.5065]
    normal: [-0.0125, 0.9923, 0.1229]
    stamp: 1087.4
    reprojection_error_px: 0.217
- id: placard_16
  text: '3.508'
  text_confidence: 1.0
  position: [6.5237, 7.4307, 1.5065]
  normal: [0.0099, 0.9921, 0.1251]
  orientation: [0.003316, 0.661373, 0.75004, 0.003761]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1100.4
  last_seen: 1100.4
  observations:
  - text: '3.508'
    confidence: 0.96
    position: [6.5237, 7.4307, 1.5065]
    normal: [0.0099, 0.9921, 0.1251]
    stamp: 1100.4
    reprojection_error_px: 0.218
- id: placard_17
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3242, 15.968, 1.5061]
  normal: [-0.0042, -0.993, 0.1183]
  orientation: [0.663955, -0.001395, -0.001571, 0.74777]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1305.4
  last_seen: 1305.4
  observations:
  - text: '3.404'
    confidence: 0.96
    position: [-6.3242, 15.968, 1.5061]
    normal: [-0.0042, -0.993, 0.1183]
    stamp: 1305.4
    reprojection_error_px: 0.216
- id: placard_18
  text: '3.502'
  text_confidence: 1.0
  position: [-4.9758, 7.4302, 1.5061]
  normal: [0.0131, 0.9937, 0.1114]
  orientation: [0.004382, 0.666527, 0.745452, 0.004901]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1342.7
  last_seen: 1342.7
  observations:
  - text: '3.502'
    confidence: 0.96
    position: [-4.9758, 7.4302, 1.5061]
    normal: [0.0131, 0.9937, 0.1114]
    stamp: 1342.7
    reprojection_error_px: 0.439
- id: placard_19
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7763, 15.9684, 1.5063]
  normal: [0.0102, -0.9917, 0.1281]
  orientation: [0.660269, 0.003396, 0.003863, 0.751011]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1438.8
  last_seen: 1438.8
  observations:
  - text: '3.402'
    confidence: 0.96
    position: [-8.7763, 15.9684, 1.5063]
    normal: [0.0102, -0.9917, 0.1281]
    stamp: 1438.8
    reprojection_error_px: 0.23
- id: placard_20
  text: '3.512'
  text_confidence: 1.0
  position: [14.1751, 7.431, 1.5065]
  normal: [-0.009, 0.9922, 0.1243]
  orientation: [-0.002987, 0.661689, 0.749765, -0.003385]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1579.4
  last_seen: 1579.4
  observations:
  - text: '3.512'
    confidence: 0.95
    position: [14.1751, 7.431, 1.5065]
    normal: [-0.009, 0.9922, 0.1243]
    stamp: 1579.4
    reprojection_error_px: 0.214
- id: placard_21
  text: 3.516A
  text_confidence: 1.0
  position: [19.4125, 3.7019, 1.5157]
  normal: [0.998, -0.0527, 0.0349]
  orientation: [0.50398, 0.478072, 0.49506, 0.521888]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1712.1
  last_seen: 1712.1
  observations:
  - text: 3.516A
    confidence: 0.91
    position: [19.4125, 3.7019, 1.5157]
    normal: [0.998, -0.0527, 0.0349]
    stamp: 1712.1
    reprojection_error_px: 0.123
- id: placard_22
  text: 3.516B
  text_confidence: 0.0
  position: [25.6781, 7.0822, 1.4953]
  normal: [0.0037, -0.977, 0.2134]
  orientation: [0.627131, 0.001187, 0.001475, 0.778912]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1739.8
  last_seen: 1739.8
  observations:
  - text: 3.516B
    confidence: 0.0
    position: [25.6781, 7.0822, 1.4953]
    normal: [0.0037, -0.977, 0.2134]
    stamp: 1739.8
    reprojection_error_px: 0.407
- id: placard_23
  text: 3.414B
  text_confidence: 1.0
  position: [25.5812, 8.8262, 1.509]
  normal: [-0.0484, -0.9937, 0.1012]
  orientation: [0.670176, -0.016318, -0.018063, 0.741803]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1812.9
  last_seen: 1812.9
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [25.5812, 8.8262, 1.509]
    normal: [-0.0484, -0.9937, 0.1012]
    stamp: 1812.9
    reprojection_error_px: 0.198
