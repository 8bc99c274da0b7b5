format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '3.422'
  text_confidence: 1.0
  position: [16.7266, 15.9697, 1.5067]
  normal: [-0.014, -0.9922, 0.1242]
  orientation: [0.66173, -0.004662, -0.005282, 0.749709]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 29.0
  last_seen: 29.0
  observations:
  - text: '3.422'
    confidence: 0.96
    position: [16.7266, 15.9697, 1.5067]
    normal: [-0.014, -0.9922, 0.1242]
    stamp: 29.0
    reprojection_error_px: 0.213
- id: placard_1
  text: '3.420'
  text_confidence: 1.0
  position: [14.2739, 15.9688, 1.5064]
  normal: [0.0101, -0.9917, 0.1284]
  orientation: [0.660157, 0.003354, 0.003816, 0.751111]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 41.7
  last_seen: 41.7
  observations:
  - text: '3.420'
    confidence: 0.95
    position: [14.2739, 15.9688, 1.5064]
    normal: [0.0101, -0.9917, 0.1284]
    stamp: 41.7
    reprojection_error_px: 0.23
- id: placard_2
  text: 3.414B
  text_confidence: 1.0
  position: [24.177, 14.6577, 1.4981]
  normal: [0.0043, 0.9816, 0.1911]
  orientation: [0.001401, 0.63597, 0.77171, 0.0017]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 165.9
  last_seen: 165.9
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [24.177, 14.6577, 1.4981]
    normal: [0.0043, 0.9816, 0.1911]
    stamp: 165.9
    reprojection_error_px: 0.355
- id: placard_3
  text: '3.426'
  text_confidence: 1.0
  position: [25.4804, 14.6202, 1.5094]
  normal: [-0.0329, 0.999, 0.0294]
  orientation: [-0.011477, 0.696547, 0.717322, -0.011819]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 205.4
  last_seen: 205.4
  observations:
  - text: '3.426'
    confidence: 0.96
    position: [25.4804, 14.6202, 1.5094]
    normal: [-0.0329, 0.999, 0.0294]
    stamp: 205.4
    reprojection_error_px: 0.967
- id: placard_4
  text: '3.428'
  text_confidence: 1.0
  position: [28.1752, 14.6316, 1.5064]
  normal: [-0.0107, 0.992, 0.126]
  orientation: [-0.003573, 0.661042, 0.75033, -0.004055]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 218.3
  last_seen: 218.3
  observations:
  - text: '3.428'
    confidence: 0.96
    position: [28.1752, 14.6316, 1.5064]
    normal: [-0.0107, 0.992, 0.126]
    stamp: 218.3
    reprojection_error_px: 0.227
- id: placard_5
  text: '3.430'
  text_confidence: 1.0
  position: [29.4748, 15.9681, 1.5061]
  normal: [-0.0094, -0.9926, 0.1214]
  orientation: [0.66279, -0.003128, -0.003534, 0.74879]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 269.6
  last_seen: 269.6
  observations:
  - text: '3.430'
    confidence: 0.95
    position: [29.4748, 15.9681, 1.5061]
    normal: [-0.0094, -0.9926, 0.1214]
    stamp: 269.6
    reprojection_error_px: 0.217
- id: placard_6
  text: '3.432'
  text_confidence: 1.0
  position: [32.126, 15.9691, 1.5065]
  normal: [-0.0067, -0.9921, 0.1256]
  orientation: [0.661211, -0.002236, -0.002537, 0.750192]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 314.7
  last_seen: 314.7
  observations:
  - text: '3.432'
    confidence: 0.95
    position: [32.126, 15.9691, 1.5065]
    normal: [-0.0067, -0.9921, 0.1256]
    stamp: 314.7
    reprojection_error_px: 0.215
- id: placard_7
  text: 3.436A
  text_confidence: 1.0
  position: [34.7799, 14.8755, 1.5065]
  normal: [0.9928, -0.0146, 0.1188]
  orientation: [0.472785, 0.465901, 0.524979, 0.532736]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 502.5
  last_seen: 502.5
  observations:
  - text: 3.436A
    confidence: 0.91
    position: [34.7799, 14.8755, 1.5065]
    normal: [0.9928, -0.0146, 0.1188]
    stamp: 502.5
    reprojection_error_px: 0.193
- id: placard_8
  text: 3.436B
  text_confidence: 1.0
  position: [37.1195, 7.6657, 1.5101]
  normal: [0.9941, 0.0598, 0.0904]
  orientation: [0.462336, 0.490988, 0.537548, 0.506179]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 540.5
  last_seen: 540.5
  observations:
  - text: 3.436B
    confidence: 0.9
    position: [37.1195, 7.6657, 1.5101]
    normal: [0.9941, 0.0598, 0.0904]
    stamp: 540.5
    reprojection_error_px: 0.17
- id: placard_9
  text: 3.414B
  text_confidence: 1.0
  position: [17.9822, 13.2359, 1.517]
  normal: [-0.999, 0.04, 0.0195]
  orientation: [-0.485101, 0.504908, 0.514847, -0.49465]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 754.3
  last_seen: 754.3
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [17.9822, 13.2359, 1.517]
    normal: [-0.999, 0.04, 0.0195]
    stamp: 754.3
    reprojection_error_px: 0.073
- id: placard_10
  text: 3.414A
  text_confidence: 0.0
  position: [12.822, 13.2709, 1.4941]
  normal: [0.9749, 0.0001, 0.2224]
  orientation: [0.440868, 0.440921, 0.552855, 0.552788]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 768.8
  last_seen: 768.8
  observations:
  - text: 3.414A
    confidence: 0.0
    position: [12.822, 13.2709, 1.4941]
    normal: [0.9749, 0.0001, 0.2224]
    stamp: 768.8
    reprojection_error_px: 0.376
- id: placard_11
  text: '3.418'
  text_confidence: 1.0
  position: [8.9761, 15.9689, 1.5066]
  normal: [-0.0143, -0.9925, 0.1214]
  orientation: [0.662791, -0.004771, -0.00539, 0.748769]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 861.0
  last_seen: 861.0
  observations:
  - text: '3.418'
    confidence: 0.95
    position: [8.9761, 15.9689, 1.5066]
    normal: [-0.0143, -0.9925, 0.1214]
    stamp: 861.0
    reprojection_error_px: 0.256
- id: placard_12
  text: '3.416'
  text_confidence: 1.0
  position: [6.5233, 15.9701, 1.5069]
  normal: [0.0169, -0.9924, 0.1219]
  orientation: [0.662574, 0.005657, 0.006394, 0.748947]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 873.3
  last_seen: 873.3
  observations:
  - text: '3.416'
    confidence: 0.96
    position: [6.5233, 15.9701, 1.5069]
    normal: [0.0169, -0.9924, 0.1219]
    stamp: 873.3
    reprojection_error_px: 0.212
- id: placard_13
  text: '3.412'
  text_confidence: 1.0
  position: [4.3724, 14.6267, 1.5085]
  normal: [0.0207, 0.9936, 0.1112]
  orientation: [0.006937, 0.666603, 0.74534, 0.007757]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 885.1
  last_seen: 885.1
  observations:
  - text: '3.412'
    confidence: 0.95
    position: [4.3724, 14.6267, 1.5085]
    normal: [0.0207, 0.9936, 0.1112]
    stamp: 885.1
    reprojection_error_px: 0.333
- id: placard_14
  text: 3.414A
  text_confidence: 1.0
  position: [7.6765, 14.6321, 1.5061]
  normal: [-0.0146, 0.9918, 0.1267]
  orientation: [-0.004866, 0.660763, 0.750558, -0.005528]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 924.7
  last_seen: 924.7
  observations:
  - text: 3.414A
    confidence: 0.89
    position: [7.6765, 14.6321, 1.5061]
    normal: [-0.0146, 0.9918, 0.1267]
    stamp: 924.7
    reprojection_error_px: 0.221
- id: placard_15
  text: '3.508'
  text_confidence: 1.0
  position: [6.5225, 7.4303, 1.5068]
  normal: [0.0272, 0.9921, 0.1221]
  orientation: [0.009088, 0.662462, 0.74897, 0.010275]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1164.8
  last_seen: 1164.8
  observations:
  - text: '3.508'
    confidence: 0.96
    position: [6.5225, 7.4303, 1.5068]
    normal: [0.0272, 0.9921, 0.1221]
    stamp: 1164.8
    reprojection_error_px: 0.216
- id: placard_16
  text: '3.510'
  text_confidence: 1.0
  position: [9.1262, 7.4309, 1.5065]
  normal: [-0.0093, 0.9918, 0.1277]
  orientation: [-0.003081, 0.660428, 0.750875, -0.003503]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1215.6
  last_seen: 1215.6
  observations:
  - text: '3.510'
    confidence: 0.95
    position: [9.1262, 7.4309, 1.5065]
    normal: [-0.0093, 0.9918, 0.1277]
    stamp: 1215.6
    reprojection_error_px: 0.22
- id: placard_17
  text: 3.414A
  text_confidence: 0.0
  position: [6.771, 8.7619, 1.4886]
  normal: [0.0111, -0.9676, 0.2524]
  orientation: [0.611384, 0.003502, 0.004533, 0.791313]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1273.6
  last_seen: 1273.6
  observations:
  - text: 3.414A
    confidence: 0.0
    position: [6.771, 8.7619, 1.4886]
    normal: [0.0111, -0.9676, 0.2524]
    stamp: 1273.6
    reprojection_error_px: 0.528
- id: placard_18
  text: '3.512'
  text_confidence: 1.0
  position: [14.1751, 7.4311, 1.5064]
  normal: [-0.0088, 0.993, 0.1177]
  orientation: [-0.002939, 0.664172, 0.747566, -0.003309]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1361.7
  last_seen: 1361.7
  observations:
  - text: '3.512'
    confidence: 0.96
    position: [14.1751, 7.4311, 1.5064]
    normal: [-0.0088, 0.993, 0.1177]
    stamp: 1361.7
    reprojection_error_px: 0.202
- id: placard_19
  text: 3.516A
  text_confidence: 1.0
  position: [19.4308, 3.6758, 1.5065]
  normal: [0.9921, -0.0206, 0.1234]
  orientation: [0.472986, 0.463249, 0.524406, 0.535428]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1465.7
  last_seen: 1465.7
  observations:
  - text: 3.516A
    confidence: 0.91
    position: [19.4308, 3.6758, 1.5065]
    normal: [0.9921, -0.0206, 0.1234]
    stamp: 1465.7
    reprojection_error_px: 0.214
- id: placard_20
  text: 3.516B
  text_confidence: 1.0
  position: [25.6727, 7.1209, 1.507]
  normal: [0.0233, -0.9924, 0.1206]
  orientation: [0.663035, 0.007789, 0.008793, 0.748496]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1797.3
  last_seen: 1797.3
  observations:
  - text: 3.516B
    confidence: 0.92
    position: [25.6727, 7.1209, 1.507]
    normal: [0.0233, -0.9924, 0.1206]
    stamp: 1797.3
    reprojection_error_px: 0.212
- id: placard_21
  text: 3.414B
  text_confidence: 1.0
  position: [25.5761, 8.8189, 1.5063]
  normal: [-0.0074, -0.9921, 0.125]
  orientation: [0.661419, -0.00245, -0.002778, 0.750008]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1860.0
  last_seen: 1860.0
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [25.5761, 8.8189, 1.5063]
    normal: [-0.0074, -0.9921, 0.125]
    stamp: 1860.0
    reprojection_error_px: 0.215
- id: placard_22
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3254, 15.9696, 1.5066]
  normal: [0.0129, -0.9921, 0.1248]
  orientation: [0.661483, 0.004295, 0.004869, 0.749932]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2068.1
  last_seen: 2068.1
  observations:
  - text: '3.404'
    confidence: 0.96
    position: [-6.3254, 15.9696, 1.5066]
    normal: [0.0129, -0.9921, 0.1248]
    stamp: 2068.1
    reprojection_error_px: 0.214
- id: placard_23
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7759, 15.9682, 1.5062]
  normal: [0.0068, -0.9918, 0.1277]
  orientation: [0.660415, 0.002262, 0.002572, 0.750893]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2080.6
  last_seen: 2080.6
  observations:
  - text: '3.402'
    confidence: 0.96
    position: [-8.7759, 15.9682, 1.5062]
    normal: [0.0068, -0.9918, 0.1277]
    stamp: 2080.6
    reprojection_error_px: 0.222
- id: placard_24
  text: '3.502'
  text_confidence: 1.0
  position: [-4.9764, 7.4309, 1.5054]
  normal: [-0.0096, 0.9969, 0.078]
  orientation: [-0.003255, 0.678958, 0.734162, -0.00352]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2255.6
  last_seen: 2255.6
  observations:
  - text: '3.502'
    confidence: 0.96
    position: [-4.9764, 7.4309, 1.5054]
    normal: [-0.0096, 0.9969, 0.078]
    stamp: 2255.6
    reprojection_error_px: 1.08
