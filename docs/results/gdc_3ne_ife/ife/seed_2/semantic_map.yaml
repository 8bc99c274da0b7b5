format_version: 1
frame_id: map
placards:
- id: placard_0
  text: 3.436B
  text_confidence: 1.0
  position: [37.1164, 7.6634, 1.5114]
  normal: [0.9942, 0.0652, 0.0858]
  orientation: [0.462158, 0.493448, 0.537789, 0.503687]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 73.2
  last_seen: 73.2
  observations:
  - text: 3.436B
    confidence: 0.92
    position: [37.1164, 7.6634, 1.5114]
    normal: [0.9942, 0.0652, 0.0858]
    stamp: 73.2
    reprojection_error_px: 0.211
- id: placard_1
  text: 3.436A
  text_confidence: 1.0
  position: [34.7799, 14.8732, 1.5064]
  normal: [0.9918, 0.0191, 0.1262]
  orientation: [0.462874, 0.471874, 0.535689, 0.525471]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 119.4
  last_seen: 119.4
  observations:
  - text: 3.436A
    confidence: 0.92
    position: [34.7799, 14.8732, 1.5064]
    normal: [0.9918, 0.0191, 0.1262]
    stamp: 119.4
    reprojection_error_px: 0.214
- id: placard_2
  text: '3.432'
  text_confidence: 1.0
  position: [32.1018, 15.9912, 1.515]
  normal: [0.0636, -0.9967, 0.0499]
  orientation: [0.688902, 0.021952, 0.023075, 0.724154]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 134.1
  last_seen: 134.1
  observations:
  - text: '3.432'
    confidence: 0.94
    position: [32.1018, 15.9912, 1.515]
    normal: [0.0636, -0.9967, 0.0499]
    stamp: 134.1
    reprojection_error_px: 0.12
- id: placard_3
  text: '3.430'
  text_confidence: 1.0
  position: [29.4739, 15.9694, 1.5066]
  normal: [0.0049, -0.992, 0.1264]
  orientation: [0.660908, 0.001628, 0.001849, 0.750463]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 173.8
  last_seen: 173.8
  observations:
  - text: '3.430'
    confidence: 0.95
    position: [29.4739, 15.9694, 1.5066]
    normal: [0.0049, -0.992, 0.1264]
    stamp: 173.8
    reprojection_error_px: 0.223
- id: placard_4
  text: '3.428'
  text_confidence: 1.0
  position: [28.1751, 14.6305, 1.5067]
  normal: [-0.0134, 0.9921, 0.1246]
  orientation: [-0.004464, 0.661583, 0.749842, -0.005059]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 184.4
  last_seen: 184.4
  observations:
  - text: '3.428'
    confidence: 0.95
    position: [28.1751, 14.6305, 1.5067]
    normal: [-0.0134, 0.9921, 0.1246]
    stamp: 184.4
    reprojection_error_px: 0.226
- id: placard_5
  text: '3.426'
  text_confidence: 1.0
  position: [25.4727, 14.626, 1.508]
  normal: [0.0116, 0.9934, 0.1144]
  orientation: [0.00388, 0.665414, 0.746452, 0.004352]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 197.4
  last_seen: 197.4
  observations:
  - text: '3.426'
    confidence: 0.95
    position: [25.4727, 14.626, 1.508]
    normal: [0.0116, 0.9934, 0.1144]
    stamp: 197.4
    reprojection_error_px: 0.196
- id: placard_6
  text: 3.414B
  text_confidence: 1.0
  position: [24.1735, 14.6307, 1.5065]
  normal: [0.0154, 0.9912, 0.1313]
  orientation: [0.005132, 0.65902, 0.752085, 0.005856]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 207.3
  last_seen: 207.3
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [24.1735, 14.6307, 1.5065]
    normal: [0.0154, 0.9912, 0.1313]
    stamp: 207.3
    reprojection_error_px: 0.225
- id: placard_7
  text: '3.422'
  text_confidence: 1.0
  position: [16.725, 15.9692, 1.5067]
  normal: [0.0064, -0.9917, 0.1287]
  orientation: [0.660029, 0.002124, 0.002417, 0.751234]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 371.3
  last_seen: 371.3
  observations:
  - text: '3.422'
    confidence: 0.95
    position: [16.725, 15.9692, 1.5067]
    normal: [0.0064, -0.9917, 0.1287]
    stamp: 371.3
    reprojection_error_px: 0.228
- id: placard_8
  text: '3.420'
  text_confidence: 1.0
  position: [14.2735, 15.9699, 1.5068]
  normal: [0.0136, -0.9917, 0.1276]
  orientation: [0.660428, 0.004519, 0.005138, 0.750858]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 386.2
  last_seen: 386.2
  observations:
  - text: '3.420'
    confidence: 0.95
    position: [14.2735, 15.9699, 1.5068]
    normal: [0.0136, -0.9917, 0.1276]
    stamp: 386.2
    reprojection_error_px: 0.225
- id: placard_9
  text: '3.418'
  text_confidence: 1.0
  position: [8.9746, 15.9686, 1.5065]
  normal: [0.0125, -0.9916, 0.1288]
  orientation: [0.659999, 0.004162, 0.004738, 0.75124]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 435.6
  last_seen: 435.6
  observations:
  - text: '3.418'
    confidence: 0.95
    position: [8.9746, 15.9686, 1.5065]
    normal: [0.0125, -0.9916, 0.1288]
    stamp: 435.6
    reprojection_error_px: 0.229
- id: placard_10
  text: '3.416'
  text_confidence: 1.0
  position: [6.5236, 15.9691, 1.5066]
  normal: [0.0131, -0.9915, 0.1292]
  orientation: [0.659852, 0.004367, 0.004972, 0.751366]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 448.6
  last_seen: 448.6
  observations:
  - text: '3.416'
    confidence: 0.95
    position: [6.5236, 15.9691, 1.5066]
    normal: [0.0131, -0.9915, 0.1292]
    stamp: 448.6
    reprojection_error_px: 0.24
- id: placard_11
  text: '3.412'
  text_confidence: 1.0
  position: [4.3731, 14.6267, 1.5079]
  normal: [0.013, 0.9929, 0.1181]
  orientation: [0.004359, 0.664023, 0.747683, 0.004908]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 460.3
  last_seen: 460.3
  observations:
  - text: '3.412'
    confidence: 0.95
    position: [4.3731, 14.6267, 1.5079]
    normal: [0.013, 0.9929, 0.1181]
    stamp: 460.3
    reprojection_error_px: 0.205
- id: placard_12
  text: 3.414A
  text_confidence: 1.0
  position: [7.6766, 14.6301, 1.5068]
  normal: [-0.0157, 0.9917, 0.1274]
  orientation: [-0.005214, 0.660519, 0.750768, -0.005926]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 500.7
  last_seen: 500.7
  observations:
  - text: 3.414A
    confidence: 0.9
    position: [7.6766, 14.6301, 1.5068]
    normal: [-0.0157, 0.9917, 0.1274]
    stamp: 500.7
    reprojection_error_px: 0.217
- id: placard_13
  text: '3.508'
  text_confidence: 1.0
  position: [6.5253, 7.4318, 1.5063]
  normal: [-0.0117, 0.9917, 0.1281]
  orientation: [-0.003891, 0.660249, 0.751024, -0.004426]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 666.1
  last_seen: 666.1
  observations:
  - text: '3.508'
    confidence: 0.92
    position: [6.5253, 7.4318, 1.5063]
    normal: [-0.0117, 0.9917, 0.1281]
    stamp: 666.1
    reprojection_error_px: 0.225
- id: placard_14
  text: '3.510'
  text_confidence: 1.0
  position: [9.1252, 7.4306, 1.5066]
  normal: [0.0074, 0.9918, 0.1276]
  orientation: [0.002457, 0.660459, 0.750853, 0.002793]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 790.4
  last_seen: 790.4
  observations:
  - text: '3.510'
    confidence: 0.96
    position: [9.1252, 7.4306, 1.5066]
    normal: [0.0074, 0.9918, 0.1276]
    stamp: 790.4
    reprojection_error_px: 0.272
- id: placard_15
  text: 3.414A
  text_confidence: 1.0
  position: [6.7751, 8.8186, 1.5063]
  normal: [0.0057, -0.9918, 0.1278]
  orientation: [0.660381, 0.001913, 0.002175, 0.750925]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 802.5
  last_seen: 802.5
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [6.7751, 8.8186, 1.5063]
    normal: [0.0057, -0.9918, 0.1278]
    stamp: 802.5
    reprojection_error_px: 0.22
- id: placard_16
  text: '3.512'
  text_confidence: 1.0
  position: [14.1838, 7.4185, 1.5107]
  normal: [-0.0625, 0.9938, 0.0924]
  orientation: [-0.021144, 0.673301, 0.738702, -0.023198]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 870.4
  last_seen: 870.4
  observations:
  - text: '3.512'
    confidence: 0.83
    position: [14.1838, 7.4185, 1.5107]
    normal: [-0.0625, 0.9938, 0.0924]
    stamp: 870.4
    reprojection_error_px: 0.188
- id: placard_17
  text: 3.516A
  text_confidence: 1.0
  position: [19.4313, 3.6742, 1.5067]
  normal: [0.9922, 0.0065, 0.1245]
  orientation: [0.466294, 0.469376, 0.531959, 0.528465]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 977.7
  last_seen: 977.7
  observations:
  - text: 3.516A
    confidence: 0.9
    position: [19.4313, 3.6742, 1.5067]
    normal: [0.9922, 0.0065, 0.1245]
    stamp: 977.7
    reprojection_error_px: 0.244
- id: placard_18
  text: 3.516B
  text_confidence: 1.0
  position: [25.6728, 7.1208, 1.5067]
  normal: [0.0255, -0.9913, 0.1288]
  orientation: [0.659932, 0.008479, 0.009651, 0.751215]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1002.6
  last_seen: 1002.6
  observations:
  - text: 3.516B
    confidence: 0.92
    position: [25.6728, 7.1208, 1.5067]
    normal: [0.0255, -0.9913, 0.1288]
    stamp: 1002.6
    reprojection_error_px: 0.242
- id: placard_19
  text: 3.414B
  text_confidence: 1.0
  position: [25.547, 8.8452, 1.5158]
  normal: [0.0622, -0.9972, 0.0419]
  orientation: [0.691782, 0.021546, 0.022469, 0.721435]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1014.2
  last_seen: 1014.2
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [25.547, 8.8452, 1.5158]
    normal: [0.0622, -0.9972, 0.0419]
    stamp: 1014.2
    reprojection_error_px: 0.101
- id: placard_20
  text: 3.414B
  text_confidence: 1.0
  position: [17.9703, 13.2746, 1.5065]
  normal: [-0.991, 0.0025, 0.1339]
  orientation: [0.464745, -0.465907, -0.533085, 0.531755]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1242.2
  last_seen: 1242.2
  observations:
  - text: 3.414B
    confidence: 0.9
    position: [17.9703, 13.2746, 1.5065]
    normal: [-0.991, 0.0025, 0.1339]
    stamp: 1242.2
    reprojection_error_px: 0.274
- id: placard_21
  text: 3.414A
  text_confidence: 1.0
  position: [12.7799, 13.2753, 1.5064]
  normal: [0.9911, -0.012, 0.1326]
  orientation: [0.468463, 0.462847, 0.528907, 0.535325]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1256.4
  last_seen: 1256.4
  observations:
  - text: 3.414A
    confidence: 0.92
    position: [12.7799, 13.2753, 1.5064]
    normal: [0.9911, -0.012, 0.1326]
    stamp: 1256.4
    reprojection_error_px: 0.204
- id: placard_22
  text: '3.502'
  text_confidence: 1.0
  position: [-4.976, 7.4308, 1.5067]
  normal: [0.004, 0.9921, 0.1252]
  orientation: [0.001345, 0.661374, 0.750053, 0.001525]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1349.3
  last_seen: 1349.3
  observations:
  - text: '3.502'
    confidence: 0.94
    position: [-4.976, 7.4308, 1.5067]
    normal: [0.004, 0.9921, 0.1252]
    stamp: 1349.3
    reprojection_error_px: 0.223
- id: placard_23
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3236, 15.9714, 1.5067]
  normal: [-0.0155, -0.993, 0.1168]
  orientation: [0.664511, -0.005191, -0.005837, 0.747237]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1391.0
  last_seen: 1391.0
  observations:
  - text: '3.404'
    confidence: 0.95
    position: [-6.3236, 15.9714, 1.5067]
    normal: [-0.0155, -0.993, 0.1168]
    stamp: 1391.0
    reprojection_error_px: 0.181
- id: placard_24
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7799, 15.9694, 1.5069]
  normal: [0.08, -0.9888, 0.1259]
  orientation: [0.660544, 0.026672, 0.030273, 0.749703]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1402.5
  last_seen: 1402.5
  observations:
  - text: '3.402'
    confidence: 0.95
    position: [-8.7799, 15.9694, 1.5069]
    normal: [0.08, -0.9888, 0.1259]
    stamp: 1402.5
    reprojection_error_px: 0.271
