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
  position: [34.7747, 14.87, 1.5083]
  normal: [0.9924, 0.0457, 0.1143]
  orientation: [0.459615, 0.481265, 0.539798, 0.515515]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 120.9
  last_seen: 120.9
  observations:
  - text: 3.436A
    confidence: 0.92
    position: [34.7747, 14.87, 1.5083]
    normal: [0.9924, 0.0457, 0.1143]
    stamp: 120.9
    reprojection_error_px: 0.207
- id: placard_2
  text: '3.432'
  text_confidence: 1.0
  position: [32.1263, 15.9686, 1.5056]
  normal: [0.0066, -0.9974, 0.072]
  orientation: [0.681168, 0.002241, 0.002409, 0.732119]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 137.4
  last_seen: 137.4
  observations:
  - text: '3.432'
    confidence: 0.96
    position: [32.1263, 15.9686, 1.5056]
    normal: [0.0066, -0.9974, 0.072]
    stamp: 137.4
    reprojection_error_px: 1.23
- id: placard_3
  text: '3.430'
  text_confidence: 1.0
  position: [29.4734, 15.97, 1.5068]
  normal: [0.0151, -0.9918, 0.1271]
  orientation: [0.660621, 0.00504, 0.005727, 0.750681]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 177.4
  last_seen: 177.4
  observations:
  - text: '3.430'
    confidence: 0.96
    position: [29.4734, 15.97, 1.5068]
    normal: [0.0151, -0.9918, 0.1271]
    stamp: 177.4
    reprojection_error_px: 0.216
- id: placard_4
  text: '3.428'
  text_confidence: 1.0
  position: [28.1753, 14.6302, 1.5067]
  normal: [-0.0097, 0.9915, 0.1298]
  orientation: [-0.003232, 0.659612, 0.751591, -0.003682]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 203.3
  last_seen: 203.3
  observations:
  - text: '3.428'
    confidence: 0.96
    position: [28.1753, 14.6302, 1.5067]
    normal: [-0.0097, 0.9915, 0.1298]
    stamp: 203.3
    reprojection_error_px: 0.222
- id: placard_5
  text: '3.426'
  text_confidence: 1.0
  position: [25.4753, 14.6266, 1.5077]
  normal: [-0.0167, 0.994, 0.1079]
  orientation: [-0.005596, 0.667839, 0.744259, -0.006237]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 253.6
  last_seen: 253.6
  observations:
  - text: '3.426'
    confidence: 0.95
    position: [25.4753, 14.6266, 1.5077]
    normal: [-0.0167, 0.994, 0.1079]
    stamp: 253.6
    reprojection_error_px: 0.193
- id: placard_6
  text: 3.414B
  text_confidence: 1.0
  position: [24.1734, 14.6308, 1.5066]
  normal: [0.0155, 0.9917, 0.1276]
  orientation: [0.005167, 0.66043, 0.750847, 0.005874]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 263.5
  last_seen: 263.5
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [24.1734, 14.6308, 1.5066]
    normal: [0.0155, 0.9917, 0.1276]
    stamp: 263.5
    reprojection_error_px: 0.22
- id: placard_7
  text: '3.422'
  text_confidence: 1.0
  position: [16.7237, 15.971, 1.5071]
  normal: [0.025, -0.9921, 0.1232]
  orientation: [0.662068, 0.008349, 0.009449, 0.749338]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 421.0
  last_seen: 421.0
  observations:
  - text: '3.422'
    confidence: 0.94
    position: [16.7237, 15.971, 1.5071]
    normal: [0.025, -0.9921, 0.1232]
    stamp: 421.0
    reprojection_error_px: 0.21
- id: placard_8
  text: 3.414B
  text_confidence: 1.0
  position: [25.5743, 8.8184, 1.5063]
  normal: [0.0161, -0.9913, 0.131]
  orientation: [0.659146, 0.005342, 0.006094, 0.751972]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 675.8
  last_seen: 675.8
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [25.5743, 8.8184, 1.5063]
    normal: [0.0161, -0.9913, 0.131]
    stamp: 675.8
    reprojection_error_px: 0.237
- id: placard_9
  text: '3.512'
  text_confidence: 1.0
  position: [14.1727, 7.4293, 1.5069]
  normal: [0.0252, 0.9915, 0.1274]
  orientation: [0.008378, 0.660485, 0.750732, 0.009523]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 759.5
  last_seen: 759.5
  observations:
  - text: '3.512'
    confidence: 0.96
    position: [14.1727, 7.4293, 1.5069]
    normal: [0.0252, 0.9915, 0.1274]
    stamp: 759.5
    reprojection_error_px: 0.24
- id: placard_10
  text: 3.516A
  text_confidence: 1.0
  position: [19.4296, 3.6754, 1.5067]
  normal: [0.9916, -0.0131, 0.1287]
  orientation: [0.469806, 0.463621, 0.527664, 0.534703]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 818.6
  last_seen: 818.6
  observations:
  - text: 3.516A
    confidence: 0.92
    position: [19.4296, 3.6754, 1.5067]
    normal: [0.9916, -0.0131, 0.1287]
    stamp: 818.6
    reprojection_error_px: 0.222
- id: placard_11
  text: 3.516B
  text_confidence: 1.0
  position: [25.6722, 7.1218, 1.5071]
  normal: [0.032, -0.9916, 0.1255]
  orientation: [0.661158, 0.010655, 0.012088, 0.750074]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 846.5
  last_seen: 846.5
  observations:
  - text: 3.516B
    confidence: 0.91
    position: [25.6722, 7.1218, 1.5071]
    normal: [0.032, -0.9916, 0.1255]
    stamp: 846.5
    reprojection_error_px: 0.202
- id: placard_12
  text: 3.414B
  text_confidence: 1.0
  position: [17.9704, 13.2737, 1.5066]
  normal: [-0.9912, 0.014, 0.1317]
  orientation: [0.462609, -0.469179, -0.53565, 0.52815]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 938.5
  last_seen: 938.5
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [17.9704, 13.2737, 1.5066]
    normal: [-0.9912, 0.014, 0.1317]
    stamp: 938.5
    reprojection_error_px: 0.24
- id: placard_13
  text: 3.414A
  text_confidence: 1.0
  position: [12.7766, 13.2775, 1.5075]
  normal: [0.9915, -0.0367, 0.1248]
  orientation: [0.476332, 0.459029, 0.520385, 0.54]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 953.1
  last_seen: 953.1
  observations:
  - text: 3.414A
    confidence: 0.9
    position: [12.7766, 13.2775, 1.5075]
    normal: [0.9915, -0.0367, 0.1248]
    stamp: 953.1
    reprojection_error_px: 0.212
- id: placard_14
  text: '3.420'
  text_confidence: 1.0
  position: [14.2737, 15.9696, 1.5067]
  normal: [0.0104, -0.9917, 0.1279]
  orientation: [0.660337, 0.003474, 0.00395, 0.750951]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1013.0
  last_seen: 1013.0
  observations:
  - text: '3.420'
    confidence: 0.94
    position: [14.2737, 15.9696, 1.5067]
    normal: [0.0104, -0.9917, 0.1279]
    stamp: 1013.0
    reprojection_error_px: 0.233
- id: placard_15
  text: '3.418'
  text_confidence: 1.0
  position: [8.9735, 15.971, 1.5071]
  normal: [0.0274, -0.992, 0.123]
  orientation: [0.662146, 0.009151, 0.010355, 0.749248]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1061.3
  last_seen: 1061.3
  observations:
  - text: '3.418'
    confidence: 0.94
    position: [8.9735, 15.971, 1.5071]
    normal: [0.0274, -0.992, 0.123]
    stamp: 1061.3
    reprojection_error_px: 0.222
- id: placard_16
  text: '3.416'
  text_confidence: 1.0
  position: [6.5233, 15.9689, 1.5066]
  normal: [0.018, -0.9915, 0.1289]
  orientation: [0.659927, 0.005994, 0.006824, 0.751275]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1074.3
  last_seen: 1074.3
  observations:
  - text: '3.416'
    confidence: 0.96
    position: [6.5233, 15.9689, 1.5066]
    normal: [0.018, -0.9915, 0.1289]
    stamp: 1074.3
    reprojection_error_px: 0.251
- id: placard_17
  text: '3.412'
  text_confidence: 1.0
  position: [4.3733, 14.627, 1.5078]
  normal: [0.0111, 0.9928, 0.1195]
  orientation: [0.003696, 0.663496, 0.748159, 0.004167]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1086.2
  last_seen: 1086.2
  observations:
  - text: '3.412'
    confidence: 0.94
    position: [4.3733, 14.627, 1.5078]
    normal: [0.0111, 0.9928, 0.1195]
    stamp: 1086.2
    reprojection_error_px: 0.222
- id: placard_18
  text: 3.414A
  text_confidence: 1.0
  position: [7.6761, 14.6312, 1.5064]
  normal: [-0.0094, 0.9915, 0.1297]
  orientation: [-0.003116, 0.659653, 0.751555, -0.003551]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1126.9
  last_seen: 1126.9
  observations:
  - text: 3.414A
    confidence: 0.89
    position: [7.6761, 14.6312, 1.5064]
    normal: [-0.0094, 0.9915, 0.1297]
    stamp: 1126.9
    reprojection_error_px: 0.233
- id: placard_19
  text: '3.510'
  text_confidence: 1.0
  position: [9.1247, 7.4288, 1.5066]
  normal: [0.0088, 0.9907, 0.1358]
  orientation: [0.002911, 0.657348, 0.753574, 0.003338]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1325.1
  last_seen: 1325.1
  observations:
  - text: '3.510'
    confidence: 0.96
    position: [9.1247, 7.4288, 1.5066]
    normal: [0.0088, 0.9907, 0.1358]
    stamp: 1325.1
    reprojection_error_px: 0.258
- id: placard_20
  text: '3.508'
  text_confidence: 1.0
  position: [6.5238, 7.4318, 1.5062]
  normal: [0.0116, 0.9912, 0.1317]
  orientation: [0.003847, 0.658899, 0.752208, 0.004392]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1337.9
  last_seen: 1337.9
  observations:
  - text: '3.508'
    confidence: 0.96
    position: [6.5238, 7.4318, 1.5062]
    normal: [0.0116, 0.9912, 0.1317]
    stamp: 1337.9
    reprojection_error_px: 0.227
- id: placard_21
  text: '3.502'
  text_confidence: 1.0
  position: [-4.9751, 7.4322, 1.5061]
  normal: [-0.0098, 0.9919, 0.1269]
  orientation: [-0.003272, 0.66071, 0.750625, -0.003718]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1487.5
  last_seen: 1487.5
  observations:
  - text: '3.502'
    confidence: 0.96
    position: [-4.9751, 7.4322, 1.5061]
    normal: [-0.0098, 0.9919, 0.1269]
    stamp: 1487.5
    reprojection_error_px: 0.225
- id: placard_22
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3241, 15.97, 1.5064]
  normal: [-0.0055, -0.9913, 0.1319]
  orientation: [0.658839, -0.001817, -0.002075, 0.752279]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1530.6
  last_seen: 1530.6
  observations:
  - text: '3.404'
    confidence: 0.96
    position: [-6.3241, 15.97, 1.5064]
    normal: [-0.0055, -0.9913, 0.1319]
    stamp: 1530.6
    reprojection_error_px: 0.207
- id: placard_23
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7764, 15.9694, 1.5067]
  normal: [0.0152, -0.9916, 0.1282]
  orientation: [0.660209, 0.005075, 0.005773, 0.751043]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1543.1
  last_seen: 1543.1
  observations:
  - text: '3.402'
    confidence: 0.95
    position: [-8.7764, 15.9694, 1.5067]
    normal: [0.0152, -0.9916, 0.1282]
    stamp: 1543.1
    reprojection_error_px: 0.243
- id: placard_24
  text: 3.414A
  text_confidence: 1.0
  position: [6.7764, 8.8198, 1.5067]
  normal: [-0.0129, -0.9917, 0.1277]
  orientation: [0.66042, -0.004309, -0.004899, 0.750868]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1819.5
  last_seen: 1819.5
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [6.7764, 8.8198, 1.5067]
    normal: [-0.0129, -0.9917, 0.1277]
    stamp: 1819.5
    reprojection_error_px: 0.216
