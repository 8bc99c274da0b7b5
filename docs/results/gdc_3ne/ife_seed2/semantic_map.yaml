format_version: 1
frame_id: map
placards:
- id: placard_0
  text: 3.414B
  text_confidence: 1.0
  position: [25.5734, 8.8205, 1.507]
  normal: [0.0275, -0.9916, 0.1266]
  orientation: [0.660755, 0.009161, 0.010405, 0.750473]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 162.7
  last_seen: 162.7
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [25.5734, 8.8205, 1.507]
    normal: [0.0275, -0.9916, 0.1266]
    stamp: 162.7
    reprojection_error_px: 0.229
- id: placard_1
  text: 3.516B
  text_confidence: 1.0
  position: [25.6742, 7.1196, 1.5065]
  normal: [0.0083, -0.9876, 0.157]
  orientation: [0.649219, 0.002743, 0.003213, 0.76059]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 296.5
  last_seen: 296.5
  observations:
  - text: 3.516B
    confidence: 0.92
    position: [25.6742, 7.1196, 1.5065]
    normal: [0.0083, -0.9876, 0.157]
    stamp: 296.5
    reprojection_error_px: 0.309
- id: placard_2
  text: 3.516A
  text_confidence: 1.0
  position: [19.4306, 3.6743, 1.5063]
  normal: [0.9912, 0.0073, 0.1325]
  orientation: [0.463998, 0.467409, 0.534033, 0.530135]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 401.7
  last_seen: 401.7
  observations:
  - text: 3.516A
    confidence: 0.92
    position: [19.4306, 3.6743, 1.5063]
    normal: [0.9912, 0.0073, 0.1325]
    stamp: 401.7
    reprojection_error_px: 0.203
- id: placard_3
  text: '3.512'
  text_confidence: 1.0
  position: [14.1734, 7.4302, 1.5067]
  normal: [0.0139, 0.992, 0.1255]
  orientation: [0.00462, 0.66122, 0.75016, 0.005241]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 438.3
  last_seen: 438.3
  observations:
  - text: '3.512'
    confidence: 0.95
    position: [14.1734, 7.4302, 1.5067]
    normal: [0.0139, 0.992, 0.1255]
    stamp: 438.3
    reprojection_error_px: 0.219
- id: placard_4
  text: 3.414A
  text_confidence: 1.0
  position: [6.7734, 8.8213, 1.5072]
  normal: [0.0264, -0.992, 0.1231]
  orientation: [0.662114, 0.008813, 0.009974, 0.749285]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 460.6
  last_seen: 460.6
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [6.7734, 8.8213, 1.5072]
    normal: [0.0264, -0.992, 0.1231]
    stamp: 460.6
    reprojection_error_px: 0.209
- id: placard_5
  text: '3.416'
  text_confidence: 1.0
  position: [6.5248, 15.9697, 1.5063]
  normal: [-0.0028, -0.9914, 0.131]
  orientation: [0.659171, -0.00094, -0.001073, 0.751991]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 550.3
  last_seen: 550.3
  observations:
  - text: '3.416'
    confidence: 0.95
    position: [6.5248, 15.9697, 1.5063]
    normal: [-0.0028, -0.9914, 0.131]
    stamp: 550.3
    reprojection_error_px: 0.217
- id: placard_6
  text: '3.418'
  text_confidence: 1.0
  position: [8.9767, 15.969, 1.5066]
  normal: [-0.0147, -0.9917, 0.1276]
  orientation: [0.660445, -0.004903, -0.005574, 0.750837]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 564.6
  last_seen: 564.6
  observations:
  - text: '3.418'
    confidence: 0.94
    position: [8.9767, 15.969, 1.5066]
    normal: [-0.0147, -0.9917, 0.1276]
    stamp: 564.6
    reprojection_error_px: 0.219
- id: placard_7
  text: 3.414A
  text_confidence: 1.0
  position: [7.6755, 14.6312, 1.5067]
  normal: [-0.002, 0.9925, 0.1224]
  orientation: [-0.000667, 0.662405, 0.749146, -0.000754]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 576.7
  last_seen: 576.7
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [7.6755, 14.6312, 1.5067]
    normal: [-0.002, 0.9925, 0.1224]
    stamp: 576.7
    reprojection_error_px: 0.238
- id: placard_8
  text: '3.412'
  text_confidence: 1.0
  position: [4.3716, 14.6255, 1.5082]
  normal: [0.0265, 0.9933, 0.1126]
  orientation: [0.008871, 0.666043, 0.745795, 0.009933]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 634.8
  last_seen: 634.8
  observations:
  - text: '3.412'
    confidence: 0.93
    position: [4.3716, 14.6255, 1.5082]
    normal: [0.0265, 0.9933, 0.1126]
    stamp: 634.8
    reprojection_error_px: 0.215
- id: placard_9
  text: '3.420'
  text_confidence: 1.0
  position: [14.2757, 15.9691, 1.5066]
  normal: [-0.0158, -0.9916, 0.128]
  orientation: [0.660269, -0.005263, -0.005986, 0.750987]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 836.4
  last_seen: 836.4
  observations:
  - text: '3.420'
    confidence: 0.95
    position: [14.2757, 15.9691, 1.5066]
    normal: [-0.0158, -0.9916, 0.128]
    stamp: 836.4
    reprojection_error_px: 0.239
- id: placard_10
  text: '3.422'
  text_confidence: 1.0
  position: [16.7269, 15.9696, 1.5067]
  normal: [-0.0206, -0.9914, 0.1291]
  orientation: [0.659849, -0.006847, -0.007796, 0.751327]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 849.0
  last_seen: 849.0
  observations:
  - text: '3.422'
    confidence: 0.92
    position: [16.7269, 15.9696, 1.5067]
    normal: [-0.0206, -0.9914, 0.1291]
    stamp: 849.0
    reprojection_error_px: 0.228
- id: placard_11
  text: 3.414A
  text_confidence: 1.0
  position: [12.7797, 13.2752, 1.5067]
  normal: [0.9916, -0.0076, 0.129]
  orientation: [0.468426, 0.464867, 0.529231, 0.533282]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 943.2
  last_seen: 943.2
  observations:
  - text: 3.414A
    confidence: 0.92
    position: [12.7797, 13.2752, 1.5067]
    normal: [0.9916, -0.0076, 0.129]
    stamp: 943.2
    reprojection_error_px: 0.211
- id: placard_12
  text: '3.508'
  text_confidence: 1.0
  position: [6.5256, 7.4313, 1.5063]
  normal: [-0.0177, 0.9908, 0.1338]
  orientation: [-0.005883, 0.658075, 0.752899, -0.006731]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 987.7
  last_seen: 987.7
  observations:
  - text: '3.508'
    confidence: 0.94
    position: [6.5256, 7.4313, 1.5063]
    normal: [-0.0177, 0.9908, 0.1338]
    stamp: 987.7
    reprojection_error_px: 0.262
- id: placard_13
  text: '3.502'
  text_confidence: 1.0
  position: [-4.976, 7.4309, 1.5067]
  normal: [0.0029, 0.9914, 0.1307]
  orientation: [0.000971, 0.659296, 0.751882, 0.001108]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1093.5
  last_seen: 1093.5
  observations:
  - text: '3.502'
    confidence: 0.94
    position: [-4.976, 7.4309, 1.5067]
    normal: [0.0029, 0.9914, 0.1307]
    stamp: 1093.5
    reprojection_error_px: 0.216
- id: placard_14
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7744, 15.9701, 1.5068]
  normal: [-0.0137, -0.9914, 0.1303]
  orientation: [0.659406, -0.004571, -0.005211, 0.751755]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1230.1
  last_seen: 1230.1
  observations:
  - text: '3.402'
    confidence: 0.95
    position: [-8.7744, 15.9701, 1.5068]
    normal: [-0.0137, -0.9914, 0.1303]
    stamp: 1230.1
    reprojection_error_px: 0.224
- id: placard_15
  text: '3.428'
  text_confidence: 1.0
  position: [28.1755, 14.6302, 1.5068]
  normal: [-0.0139, 0.992, 0.1252]
  orientation: [-0.004622, 0.661349, 0.750046, -0.005241]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1440.4
  last_seen: 1440.4
  observations:
  - text: '3.428'
    confidence: 0.94
    position: [28.1755, 14.6302, 1.5068]
    normal: [-0.0139, 0.992, 0.1252]
    stamp: 1440.4
    reprojection_error_px: 0.222
- id: placard_16
  text: 3.414B
  text_confidence: 1.0
  position: [24.1743, 14.6315, 1.5063]
  normal: [0.0032, 0.9914, 0.1305]
  orientation: [0.001069, 0.65935, 0.751834, 0.001219]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1456.2
  last_seen: 1456.2
  observations:
  - text: 3.414B
    confidence: 0.89
    position: [24.1743, 14.6315, 1.5063]
    normal: [0.0032, 0.9914, 0.1305]
    stamp: 1456.2
    reprojection_error_px: 0.228
- id: placard_17
  text: '3.426'
  text_confidence: 1.0
  position: [25.4755, 14.626, 1.5082]
  normal: [-0.0111, 0.9935, 0.1137]
  orientation: [-0.003719, 0.665685, 0.746212, -0.004169]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1514.8
  last_seen: 1514.8
  observations:
  - text: '3.426'
    confidence: 0.94
    position: [25.4755, 14.626, 1.5082]
    normal: [-0.0111, 0.9935, 0.1137]
    stamp: 1514.8
    reprojection_error_px: 0.187
- id: placard_18
  text: '3.430'
  text_confidence: 1.0
  position: [29.4757, 15.9696, 1.5067]
  normal: [-0.0191, -0.9917, 0.1268]
  orientation: [0.660722, -0.00637, -0.007236, 0.750569]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1589.0
  last_seen: 1589.0
  observations:
  - text: '3.430'
    confidence: 0.94
    position: [29.4757, 15.9696, 1.5067]
    normal: [-0.0191, -0.9917, 0.1268]
    stamp: 1589.0
    reprojection_error_px: 0.237
- id: placard_19
  text: '3.432'
  text_confidence: 1.0
  position: [32.1261, 15.9697, 1.5067]
  normal: [-0.008, -0.9913, 0.1313]
  orientation: [0.659047, -0.002649, -0.003022, 0.752091]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1602.3
  last_seen: 1602.3
  observations:
  - text: '3.432'
    confidence: 0.92
    position: [32.1261, 15.9697, 1.5067]
    normal: [-0.008, -0.9913, 0.1313]
    stamp: 1602.3
    reprojection_error_px: 0.227
