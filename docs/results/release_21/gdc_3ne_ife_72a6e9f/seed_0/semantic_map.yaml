format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '3.422'
  text_confidence: 1.0
  position: [16.7265, 15.9691, 1.5065]
  normal: [-0.0144, -0.9923, 0.1231]
  orientation: [0.662148, -0.0048, -0.005432, 0.749338]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 16.1
  last_seen: 16.1
  observations:
  - text: '3.422'
    confidence: 0.96
    position: [16.7265, 15.9691, 1.5065]
    normal: [-0.0144, -0.9923, 0.1231]
    stamp: 16.1
    reprojection_error_px: 0.211
- id: placard_1
  text: '3.420'
  text_confidence: 1.0
  position: [14.2739, 15.9697, 1.5067]
  normal: [0.01, -0.9922, 0.1242]
  orientation: [0.661741, 0.003342, 0.003786, 0.749715]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 29.2
  last_seen: 29.2
  observations:
  - text: '3.420'
    confidence: 0.96
    position: [14.2739, 15.9697, 1.5067]
    normal: [0.01, -0.9922, 0.1242]
    stamp: 29.2
    reprojection_error_px: 0.214
- id: placard_2
  text: 3.414B
  text_confidence: 1.0
  position: [24.1746, 14.6319, 1.5062]
  normal: [0.0026, 0.992, 0.1263]
  orientation: [0.000868, 0.660949, 0.750429, 0.000985]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 134.0
  last_seen: 134.0
  observations:
  - text: 3.414B
    confidence: 0.9
    position: [24.1746, 14.6319, 1.5062]
    normal: [0.0026, 0.992, 0.1263]
    stamp: 134.0
    reprojection_error_px: 0.304
- id: placard_3
  text: '3.426'
  text_confidence: 1.0
  position: [25.476, 14.6465, 1.502]
  normal: [-0.0278, 0.9889, 0.1461]
  orientation: [-0.009186, 0.653342, 0.756933, -0.010642]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 167.3
  last_seen: 167.3
  observations:
  - text: '3.426'
    confidence: 0.96
    position: [25.476, 14.6465, 1.502]
    normal: [-0.0278, 0.9889, 0.1461]
    stamp: 167.3
    reprojection_error_px: 0.822
- id: placard_4
  text: '3.428'
  text_confidence: 1.0
  position: [28.1746, 14.6321, 1.5058]
  normal: [-0.0117, 0.9951, 0.0986]
  orientation: [-0.003944, 0.671315, 0.741149, -0.004355]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 180.8
  last_seen: 180.8
  observations:
  - text: '3.428'
    confidence: 0.96
    position: [28.1746, 14.6321, 1.5058]
    normal: [-0.0117, 0.9951, 0.0986]
    stamp: 180.8
    reprojection_error_px: 0.6
- id: placard_5
  text: '3.430'
  text_confidence: 1.0
  position: [29.4749, 15.9683, 1.5063]
  normal: [-0.0045, -0.9919, 0.1271]
  orientation: [0.660626, -0.001499, -0.001704, 0.750712]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 223.3
  last_seen: 223.3
  observations:
  - text: '3.430'
    confidence: 0.95
    position: [29.4749, 15.9683, 1.5063]
    normal: [-0.0045, -0.9919, 0.1271]
    stamp: 223.3
    reprojection_error_px: 0.269
- id: placard_6
  text: '3.432'
  text_confidence: 1.0
  position: [32.1261, 15.969, 1.5065]
  normal: [-0.0066, -0.9914, 0.1306]
  orientation: [0.659296, -0.002193, -0.002501, 0.751876]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 277.7
  last_seen: 277.7
  observations:
  - text: '3.432'
    confidence: 0.96
    position: [32.1261, 15.969, 1.5065]
    normal: [-0.0066, -0.9914, 0.1306]
    stamp: 277.7
    reprojection_error_px: 0.223
- id: placard_7
  text: 3.436A
  text_confidence: 1.0
  position: [34.7736, 14.869, 1.5084]
  normal: [0.9932, 0.0508, 0.1044]
  orientation: [0.460918, 0.485111, 0.538725, 0.511857]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 453.4
  last_seen: 453.4
  observations:
  - text: 3.436A
    confidence: 0.92
    position: [34.7736, 14.869, 1.5084]
    normal: [0.9932, 0.0508, 0.1044]
    stamp: 453.4
    reprojection_error_px: 0.177
- id: placard_8
  text: 3.436B
  text_confidence: 0.0
  position: [37.1849, 7.6842, 1.4942]
  normal: [0.9643, 0.0813, 0.2522]
  orientation: [0.413815, 0.450188, 0.582541, 0.535475]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 582.1
  last_seen: 582.1
  observations:
  - text: 3.436B
    confidence: 0.0
    position: [37.1849, 7.6842, 1.4942]
    normal: [0.9643, 0.0813, 0.2522]
    stamp: 582.1
    reprojection_error_px: 0.144
- id: placard_9
  text: 3.414B
  text_confidence: 1.0
  position: [25.5766, 8.8196, 1.5067]
  normal: [-0.015, -0.9926, 0.1203]
  orientation: [0.663178, -0.005002, -0.005644, 0.748423]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 860.1
  last_seen: 860.1
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [25.5766, 8.8196, 1.5067]
    normal: [-0.015, -0.9926, 0.1203]
    stamp: 860.1
    reprojection_error_px: 0.213
- id: placard_10
  text: 3.516A
  text_confidence: 1.0
  position: [19.4257, 3.6782, 1.5077]
  normal: [0.9922, -0.0431, 0.1169]
  orientation: [0.479944, 0.459558, 0.516834, 0.539761]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 897.2
  last_seen: 897.2
  observations:
  - text: 3.516A
    confidence: 0.92
    position: [19.4257, 3.6782, 1.5077]
    normal: [0.9922, -0.0431, 0.1169]
    stamp: 897.2
    reprojection_error_px: 0.176
- id: placard_11
  text: 3.516B
  text_confidence: 1.0
  position: [25.6744, 7.1092, 1.5035]
  normal: [0.0514, -0.9879, 0.1461]
  orientation: [0.653195, 0.016984, 0.019676, 0.756743]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 941.3
  last_seen: 941.3
  observations:
  - text: 3.516B
    confidence: 0.92
    position: [25.6744, 7.1092, 1.5035]
    normal: [0.0514, -0.9879, 0.1461]
    stamp: 941.3
    reprojection_error_px: 0.272
- id: placard_12
  text: '3.512'
  text_confidence: 1.0
  position: [14.175, 7.4319, 1.5044]
  normal: [0.0068, 0.9994, -0.0342]
  orientation: [0.002459, 0.719099, 0.694899, 0.002376]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1051.6
  last_seen: 1051.6
  observations:
  - text: '3.512'
    confidence: 0.96
    position: [14.175, 7.4319, 1.5044]
    normal: [0.0068, 0.9994, -0.0342]
    stamp: 1051.6
    reprojection_error_px: 0.308
- id: placard_13
  text: '3.510'
  text_confidence: 1.0
  position: [9.1242, 7.4312, 1.5064]
  normal: [0.0182, 0.9918, 0.1265]
  orientation: [0.006051, 0.660829, 0.750481, 0.006872]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1113.0
  last_seen: 1113.0
  observations:
  - text: '3.510'
    confidence: 0.95
    position: [9.1242, 7.4312, 1.5064]
    normal: [0.0182, 0.9918, 0.1265]
    stamp: 1113.0
    reprojection_error_px: 0.217
- id: placard_14
  text: '3.508'
  text_confidence: 1.0
  position: [6.5237, 7.4308, 1.5066]
  normal: [0.012, 0.9918, 0.1274]
  orientation: [0.004003, 0.660511, 0.750792, 0.00455]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1125.9
  last_seen: 1125.9
  observations:
  - text: '3.508'
    confidence: 0.96
    position: [6.5237, 7.4308, 1.5066]
    normal: [0.012, 0.9918, 0.1274]
    stamp: 1125.9
    reprojection_error_px: 0.218
- id: placard_15
  text: 3.414A
  text_confidence: 1.0
  position: [6.7754, 8.8184, 1.5059]
  normal: [-0.0194, -0.9959, 0.088]
  orientation: [0.675249, -0.006561, -0.007167, 0.737526]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1417.4
  last_seen: 1417.4
  observations:
  - text: 3.414A
    confidence: 0.9
    position: [6.7754, 8.8184, 1.5059]
    normal: [-0.0194, -0.9959, 0.088]
    stamp: 1417.4
    reprojection_error_px: 0.739
- id: placard_16
  text: 3.414B
  text_confidence: 1.0
  position: [17.9681, 13.2755, 1.5063]
  normal: [-0.992, -0.0151, 0.125]
  orientation: [0.471266, -0.464142, -0.526267, 0.534344]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1668.6
  last_seen: 1668.6
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [17.9681, 13.2755, 1.5063]
    normal: [-0.992, -0.0151, 0.125]
    stamp: 1668.6
    reprojection_error_px: 0.222
- id: placard_17
  text: 3.414A
  text_confidence: 1.0
  position: [12.7797, 13.2735, 1.5065]
  normal: [0.9905, 0.0155, 0.137]
  orientation: [0.460839, 0.468125, 0.537309, 0.528947]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1683.4
  last_seen: 1683.4
  observations:
  - text: 3.414A
    confidence: 0.87
    position: [12.7797, 13.2735, 1.5065]
    normal: [0.9905, 0.0155, 0.137]
    stamp: 1683.4
    reprojection_error_px: 0.21
- id: placard_18
  text: '3.418'
  text_confidence: 1.0
  position: [8.9747, 15.9688, 1.5064]
  normal: [0.0087, -0.9923, 0.1233]
  orientation: [0.662087, 0.002901, 0.003284, 0.749414]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1777.0
  last_seen: 1777.0
  observations:
  - text: '3.418'
    confidence: 0.95
    position: [8.9747, 15.9688, 1.5064]
    normal: [0.0087, -0.9923, 0.1233]
    stamp: 1777.0
    reprojection_error_px: 0.216
- id: placard_19
  text: '3.416'
  text_confidence: 1.0
  position: [6.5236, 15.9689, 1.5065]
  normal: [0.0144, -0.9924, 0.1219]
  orientation: [0.662579, 0.004819, 0.005447, 0.748957]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1789.6
  last_seen: 1789.6
  observations:
  - text: '3.416'
    confidence: 0.95
    position: [6.5236, 15.9689, 1.5065]
    normal: [0.0144, -0.9924, 0.1219]
    stamp: 1789.6
    reprojection_error_px: 0.218
- id: placard_20
  text: '3.412'
  text_confidence: 1.0
  position: [4.3728, 14.628, 1.5075]
  normal: [0.0111, 0.9981, 0.0614]
  orientation: [0.00382, 0.685052, 0.728473, 0.004062]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1801.5
  last_seen: 1801.5
  observations:
  - text: '3.412'
    confidence: 0.96
    position: [4.3728, 14.628, 1.5075]
    normal: [0.0111, 0.9981, 0.0614]
    stamp: 1801.5
    reprojection_error_px: 0.106
- id: placard_21
  text: 3.414A
  text_confidence: 1.0
  position: [7.6765, 14.6306, 1.5066]
  normal: [-0.0135, 0.9924, 0.1224]
  orientation: [-0.004492, 0.662409, 0.749112, -0.00508]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1844.3
  last_seen: 1844.3
  observations:
  - text: 3.414A
    confidence: 0.88
    position: [7.6765, 14.6306, 1.5066]
    normal: [-0.0135, 0.9924, 0.1224]
    stamp: 1844.3
    reprojection_error_px: 0.211
- id: placard_22
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3254, 15.9688, 1.5064]
  normal: [0.0142, -0.9917, 0.1277]
  orientation: [0.660403, 0.004719, 0.005366, 0.750877]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2098.1
  last_seen: 2098.1
  observations:
  - text: '3.404'
    confidence: 0.96
    position: [-6.3254, 15.9688, 1.5064]
    normal: [0.0142, -0.9917, 0.1277]
    stamp: 2098.1
    reprojection_error_px: 0.216
- id: placard_23
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7764, 15.969, 1.5064]
  normal: [0.0121, -0.9922, 0.1243]
  orientation: [0.661675, 0.004025, 0.004561, 0.749766]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2113.3
  last_seen: 2113.3
  observations:
  - text: '3.402'
    confidence: 0.96
    position: [-8.7764, 15.969, 1.5064]
    normal: [0.0121, -0.9922, 0.1243]
    stamp: 2113.3
    reprojection_error_px: 0.216
- id: placard_24
  text: '3.502'
  text_confidence: 1.0
  position: [-4.9764, 7.4316, 1.5064]
  normal: [0.0102, 0.9919, 0.127]
  orientation: [0.003409, 0.660681, 0.750649, 0.003873]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2445.7
  last_seen: 2445.7
  observations:
  - text: '3.502'
    confidence: 0.96
    position: [-4.9764, 7.4316, 1.5064]
    normal: [0.0102, 0.9919, 0.127]
    stamp: 2445.7
    reprojection_error_px: 0.223
