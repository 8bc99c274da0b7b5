format_version: 1
frame_id: map
placards:
- id: placard_0
  text: 4.509A
  text_confidence: 1.0
  position: [39.455, 7.5802, 1.4997]
  normal: [-0.1396, 0.9902, 0.0]
  orientation: [-0.049475, 0.705374, 0.705374, -0.049475]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 19.9
  last_seen: 7249.0
  observations:
  - text: 4.509A
    confidence: 0.88
    position: [39.454, 7.5801, 1.5001]
    normal: [-0.1391, 0.9903, 0.0]
    stamp: 19.9
    reprojection_error_px: 0.224
  - text: 4.509A
    confidence: 0.89
    position: [39.456, 7.5803, 1.4993]
    normal: [-0.1401, 0.9901, 0.0]
    stamp: 7249.0
    reprojection_error_px: 1.393
- id: placard_1
  text: '4.510'
  text_confidence: 1.0
  position: [45.1713, 11.1008, 1.5001]
  normal: [0.1378, -0.9905, 0.0]
  orientation: [0.705418, 0.048838, 0.048838, 0.705418]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 175.9
  last_seen: 7268.3
  observations:
  - text: '4.510'
    confidence: 0.94
    position: [45.1712, 11.1008, 1.5002]
    normal: [0.1375, -0.9905, 0.0]
    stamp: 175.9
    reprojection_error_px: 0.283
  - text: '4.510'
    confidence: 0.0
    position: [45.1743, 11.1015, 1.4988]
    normal: [0.1434, -0.9897, 0.0]
    stamp: 7268.3
    reprojection_error_px: 0.187
- id: placard_2
  text: '4.507'
  text_confidence: 1.0
  position: [38.0192, 7.3791, 1.4996]
  normal: [-0.1374, 0.9905, 0.0]
  orientation: [-0.048701, 0.705428, 0.705428, -0.048701]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 379.8
  last_seen: 379.8
  observations:
  - text: '4.507'
    confidence: 0.9
    position: [38.0192, 7.3791, 1.4996]
    normal: [-0.1374, 0.9905, 0.0]
    stamp: 379.8
    reprojection_error_px: 1.501
- id: placard_3
  text: '4.508'
  text_confidence: 1.0
  position: [36.2083, 9.8511, 1.4989]
  normal: [0.1393, -0.9903, 0.0]
  orientation: [0.705382, 0.049354, 0.049354, 0.705382]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 480.0
  last_seen: 7235.9
  observations:
  - text: '4.508'
    confidence: 0.91
    position: [36.2078, 9.851, 1.499]
    normal: [0.1386, -0.9903, 0.0]
    stamp: 480.0
    reprojection_error_px: 1.555
  - text: '4.508'
    confidence: 0.96
    position: [36.2089, 9.8511, 1.4987]
    normal: [0.1398, -0.9902, 0.0]
    stamp: 7235.9
    reprojection_error_px: 0.25
- id: placard_4
  text: '4.505'
  text_confidence: 1.0
  position: [33.013, 6.7135, 1.4991]
  normal: [-0.1363, 0.9907, 0.0]
  orientation: [-0.048301, 0.705455, 0.705455, -0.048301]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 663.9
  last_seen: 663.9
  observations:
  - text: '4.505'
    confidence: 0.82
    position: [33.013, 6.7135, 1.4991]
    normal: [-0.1363, 0.9907, 0.0]
    stamp: 663.9
    reprojection_error_px: 1.277
- id: placard_5
  text: '4.506'
  text_confidence: 1.0
  position: [31.1055, 9.1516, 1.4991]
  normal: [0.1379, -0.9904, 0.0]
  orientation: [0.705415, 0.048879, 0.048879, 0.705415]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 746.8
  last_seen: 7425.3
  observations:
  - text: '4.506'
    confidence: 0.95
    position: [31.1055, 9.1516, 1.4988]
    normal: [0.1384, -0.9904, 0.0]
    stamp: 746.8
    reprojection_error_px: 1.014
  - text: '4.506'
    confidence: 0.95
    position: [31.1056, 9.1516, 1.4995]
    normal: [0.1374, -0.9905, 0.0]
    stamp: 7425.3
    reprojection_error_px: 1.39
- id: placard_6
  text: '4.506'
  text_confidence: 1.0
  position: [28.335, 8.7536, 1.5003]
  normal: [0.1386, -0.9904, 0.0]
  orientation: [0.705399, 0.049112, 0.049112, 0.705399]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 759.6
  last_seen: 759.6
  observations:
  - text: '4.506'
    confidence: 0.96
    position: [28.335, 8.7536, 1.5003]
    normal: [0.1386, -0.9904, 0.0]
    stamp: 759.6
    reprojection_error_px: 0.229
- id: placard_7
  text: '4.503'
  text_confidence: 1.0
  position: [26.9765, 5.8279, 1.4992]
  normal: [-0.1406, 0.9901, 0.0]
  orientation: [-0.049829, 0.705349, 0.705349, -0.049829]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 773.7
  last_seen: 773.7
  observations:
  - text: '4.503'
    confidence: 0.66
    position: [26.9765, 5.8279, 1.4992]
    normal: [-0.1406, 0.9901, 0.0]
    stamp: 773.7
    reprojection_error_px: 1.637
- id: placard_8
  text: '4.504'
  text_confidence: 1.0
  position: [23.3324, 8.0532, 1.4995]
  normal: [0.1391, -0.9903, 0.0]
  orientation: [0.705386, 0.049295, 0.049295, 0.705386]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 904.2
  last_seen: 904.2
  observations:
  - text: '4.504'
    confidence: 0.96
    position: [23.3324, 8.0532, 1.4995]
    normal: [0.1391, -0.9903, 0.0]
    stamp: 904.2
    reprojection_error_px: 0.259
- id: placard_9
  text: '4.511'
  text_confidence: 1.0
  position: [50.1508, 9.0778, 1.4996]
  normal: [-0.1373, 0.9905, 0.0]
  orientation: [-0.048655, 0.705431, 0.705431, -0.048655]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1226.0
  last_seen: 1226.0
  observations:
  - text: '4.511'
    confidence: 0.94
    position: [50.1508, 9.0778, 1.4996]
    normal: [-0.1373, 0.9905, 0.0]
    stamp: 1226.0
    reprojection_error_px: 1.52
- id: placard_10
  text: '4.510'
  text_confidence: 1.0
  position: [50.4682, 11.8527, 1.4987]
  normal: [0.1382, -0.9904, 0.0]
  orientation: [0.705409, 0.048964, 0.048964, 0.705409]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1235.7
  last_seen: 1235.7
  observations:
  - text: '4.510'
    confidence: 0.96
    position: [50.4682, 11.8527, 1.4987]
    normal: [0.1382, -0.9904, 0.0]
    stamp: 1235.7
    reprojection_error_px: 0.069
- id: placard_11
  text: 4.513A
  text_confidence: 1.0
  position: [55.7933, 9.8778, 1.5004]
  normal: [-0.1387, 0.9903, 0.0]
  orientation: [-0.049174, 0.705395, 0.705395, -0.049174]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1275.6
  last_seen: 1275.6
  observations:
  - text: 4.513A
    confidence: 0.91
    position: [55.7933, 9.8778, 1.5004]
    normal: [-0.1387, 0.9903, 0.0]
    stamp: 1275.6
    reprojection_error_px: 0.236
- id: placard_12
  text: '4.515'
  text_confidence: 1.0
  position: [63.1771, 10.8765, 1.4987]
  normal: [-0.1381, 0.9904, 0.0]
  orientation: [-0.048942, 0.705411, 0.705411, -0.048942]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1451.6
  last_seen: 1451.6
  observations:
  - text: '4.515'
    confidence: 0.93
    position: [63.1771, 10.8765, 1.4987]
    normal: [-0.1381, 0.9904, 0.0]
    stamp: 1451.6
    reprojection_error_px: 0.15
- id: placard_13
  text: '4.502'
  text_confidence: 1.0
  position: [17.9347, 7.3024, 1.4998]
  normal: [0.14, -0.9902, 0.0]
  orientation: [0.705364, 0.049614, 0.049614, 0.705364]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 1932.2
  last_seen: 2495.0
  observations:
  - text: '4.502'
    confidence: 0.96
    position: [17.9347, 7.3024, 1.5002]
    normal: [0.1396, -0.9902, 0.0]
    stamp: 1932.2
    reprojection_error_px: 0.239
  - text: '4.502'
    confidence: 0.7
    position: [17.9347, 7.3025, 1.4992]
    normal: [0.1405, -0.9901, 0.0]
    stamp: 2495.0
    reprojection_error_px: 1.42
- id: placard_14
  text: '4.524'
  text_confidence: 1.0
  position: [11.7147, 4.3514, 1.4987]
  normal: [0.9903, 0.1386, 0.0]
  orientation: [0.464059, 0.533526, 0.533526, 0.464059]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2103.0
  last_seen: 2103.0
  observations:
  - text: '4.524'
    confidence: 0.7
    position: [11.7147, 4.3514, 1.4987]
    normal: [0.9903, 0.1386, 0.0]
    stamp: 2103.0
    reprojection_error_px: 0.057
- id: placard_15
  text: '4.502'
  text_confidence: 1.0
  position: [13.3313, 6.6529, 1.4996]
  normal: [0.1392, -0.9903, 0.0]
  orientation: [0.705383, 0.049346, 0.049346, 0.705383]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2128.9
  last_seen: 2128.9
  observations:
  - text: '4.502'
    confidence: 0.96
    position: [13.3313, 6.6529, 1.4996]
    normal: [0.1392, -0.9903, 0.0]
    stamp: 2128.9
    reprojection_error_px: 1.353
- id: placard_16
  text: '4.501'
  text_confidence: 1.0
  position: [17.7185, 4.5266, 1.5001]
  normal: [-0.1393, 0.9903, 0.0]
  orientation: [-0.04936, 0.705382, 0.705382, -0.04936]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2255.1
  last_seen: 2255.1
  observations:
  - text: '4.501'
    confidence: 0.96
    position: [17.7185, 4.5266, 1.5001]
    normal: [-0.1393, 0.9903, 0.0]
    stamp: 2255.1
    reprojection_error_px: 0.532
- id: placard_17
  text: '4.515'
  text_confidence: 1.0
  position: [65.999, 11.2766, 1.4989]
  normal: [-0.139, 0.9903, 0.0]
  orientation: [-0.049264, 0.705389, 0.705389, -0.049264]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2763.7
  last_seen: 2763.7
  observations:
  - text: '4.515'
    confidence: 0.84
    position: [65.999, 11.2766, 1.4989]
    normal: [-0.139, 0.9903, 0.0]
    stamp: 2763.7
    reprojection_error_px: 1.27
- id: placard_18
  text: '4.512'
  text_confidence: 1.0
  position: [67.4066, 14.2041, 1.4991]
  normal: [0.1389, -0.9903, 0.0]
  orientation: [0.70539, 0.04924, 0.04924, 0.70539]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2778.2
  last_seen: 2778.2
  observations:
  - text: '4.512'
    confidence: 0.96
    position: [67.4066, 14.2041, 1.4991]
    normal: [0.1389, -0.9903, 0.0]
    stamp: 2778.2
    reprojection_error_px: 0.563
- id: placard_19
  text: '4.517'
  text_confidence: 1.0
  position: [78.1808, 12.9772, 1.5001]
  normal: [-0.1387, 0.9903, 0.0]
  orientation: [-0.049173, 0.705395, 0.705395, -0.049173]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2865.3
  last_seen: 2865.3
  observations:
  - text: '4.517'
    confidence: 0.96
    position: [78.1808, 12.9772, 1.5001]
    normal: [-0.1387, 0.9903, 0.0]
    stamp: 2865.3
    reprojection_error_px: 0.735
- id: placard_20
  text: '4.519'
  text_confidence: 1.0
  position: [86.2516, 14.1274, 1.4991]
  normal: [-0.1392, 0.9903, 0.0]
  orientation: [-0.049352, 0.705382, 0.705382, -0.049352]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3024.1
  last_seen: 3024.1
  observations:
  - text: '4.519'
    confidence: 0.63
    position: [86.2516, 14.1274, 1.4991]
    normal: [-0.1392, 0.9903, 0.0]
    stamp: 3024.1
    reprojection_error_px: 0.056
- id: placard_21
  text: '4.514'
  text_confidence: 1.0
  position: [89.6841, 17.3536, 1.4987]
  normal: [0.1384, -0.9904, 0.0]
  orientation: [0.705404, 0.049047, 0.049047, 0.705404]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3039.8
  last_seen: 3039.8
  observations:
  - text: '4.514'
    confidence: 0.94
    position: [89.6841, 17.3536, 1.4987]
    normal: [0.1384, -0.9904, 0.0]
    stamp: 3039.8
    reprojection_error_px: 0.769
- id: placard_22
  text: '4.521'
  text_confidence: 1.0
  position: [89.5681, 14.5767, 1.4994]
  normal: [-0.1385, 0.9904, 0.0]
  orientation: [-0.049086, 0.705401, 0.705401, -0.049086]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3138.5
  last_seen: 3138.5
  observations:
  - text: '4.521'
    confidence: 0.95
    position: [89.5681, 14.5767, 1.4994]
    normal: [-0.1385, 0.9904, 0.0]
    stamp: 3138.5
    reprojection_error_px: 1.331
- id: placard_23
  text: '4.516'
  text_confidence: 1.0
  position: [92.8525, 17.8024, 1.499]
  normal: [0.14, -0.9902, 0.0]
  orientation: [0.705364, 0.049617, 0.049617, 0.705364]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 3205.1
  last_seen: 5835.1
  observations:
  - text: '4.516'
    confidence: 0.92
    position: [92.8525, 17.8023, 1.4995]
    normal: [0.1394, -0.9902, 0.0]
    stamp: 3205.1
    reprojection_error_px: 1.305
  - text: '4.516'
    confidence: 0.96
    position: [92.8525, 17.8024, 1.4985]
    normal: [0.1405, -0.9901, 0.0]
    stamp: 5835.1
    reprojection_error_px: 0.24
- id: placard_24
  text: 4.523C
  text_confidence: 0.0
  position: [95.6121, 15.4278, 1.4992]
  normal: [-0.1372, 0.9905, 0.0]
  orientation: [-0.048609, 0.705434, 0.705434, -0.048609]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3291.8
  last_seen: 3291.8
  observations:
  - text: 4.523C
    confidence: 0.0
    position: [95.6121, 15.4278, 1.4992]
    normal: [-0.1372, 0.9905, 0.0]
    stamp: 3291.8
    reprojection_error_px: 0.185
- id: placard_25
  text: '4.518'
  text_confidence: 1.0
  position: [97.559, 18.4512, 1.4987]
  normal: [0.14, -0.9901, 0.0]
  orientation: [0.705363, 0.049634, 0.049634, 0.705363]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3304.1
  last_seen: 3304.1
  observations:
  - text: '4.518'
    confidence: 0.96
    position: [97.559, 18.4512, 1.4987]
    normal: [0.14, -0.9901, 0.0]
    stamp: 3304.1
    reprojection_error_px: 0.446
- id: placard_26
  text: '4.601'
  text_confidence: 1.0
  position: [68.8125, 23.9593, 1.4994]
  normal: [0.9904, 0.1385, 0.0]
  orientation: [0.464073, 0.533513, 0.533513, 0.464073]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4082.6
  last_seen: 4082.6
  observations:
  - text: '4.601'
    confidence: 0.95
    position: [68.8125, 23.9593, 1.4994]
    normal: [0.9904, 0.1385, 0.0]
    stamp: 4082.6
    reprojection_error_px: 1.512
- id: placard_27
  text: '4.601'
  text_confidence: 1.0
  position: [68.4629, 26.3832, 1.4988]
  normal: [0.9902, 0.1395, 0.0]
  orientation: [0.463816, 0.533736, 0.533736, 0.463816]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4094.5
  last_seen: 4094.5
  observations:
  - text: '4.601'
    confidence: 0.95
    position: [68.4629, 26.3832, 1.4988]
    normal: [0.9902, 0.1395, 0.0]
    stamp: 4094.5
    reprojection_error_px: 0.472
- id: placard_28
  text: 4.603B
  text_confidence: 1.0
  position: [67.8628, 30.742, 1.5002]
  normal: [0.9904, 0.1381, 0.0]
  orientation: [0.464203, 0.5334, 0.5334, 0.464203]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 4210.6
  last_seen: 4915.3
  observations:
  - text: 4.603B
    confidence: 0.91
    position: [67.8628, 30.7421, 1.5001]
    normal: [0.9904, 0.1385, 0.0]
    stamp: 4210.6
    reprojection_error_px: 0.27
  - text: 4.603B
    confidence: 0.89
    position: [67.8629, 30.7419, 1.5002]
    normal: [0.9905, 0.1376, 0.0]
    stamp: 4915.3
    reprojection_error_px: 0.152
- id: placard_29
  text: '4.602'
  text_confidence: 1.0
  position: [71.1902, 26.9633, 1.499]
  normal: [-0.9877, -0.1562, 0.0]
  orientation: [0.537632, -0.459295, -0.459295, 0.537632]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 4263.0
  last_seen: 6988.0
  observations:
  - text: '4.602'
    confidence: 0.96
    position: [71.1876, 26.9665, 1.4982]
    normal: [-0.99, -0.1409, 0.0]
    stamp: 4263.0
    reprojection_error_px: 0.284
  - text: '4.602'
    confidence: 0.95
    position: [71.1929, 26.9601, 1.4998]
    normal: [-0.9852, -0.1716, 0.0]
    stamp: 6988.0
    reprojection_error_px: 0.031
- id: placard_30
  text: '4.605'
  text_confidence: 1.0
  position: [66.6652, 39.2593, 1.5001]
  normal: [0.9902, 0.1394, 0.0]
  orientation: [0.463838, 0.533718, 0.533718, 0.463838]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4569.0
  last_seen: 4569.0
  observations:
  - text: '4.605'
    confidence: 0.96
    position: [66.6652, 39.2593, 1.5001]
    normal: [0.9902, 0.1394, 0.0]
    stamp: 4569.0
    reprojection_error_px: 0.273
- id: placard_31
  text: '4.520'
  text_confidence: 1.0
  position: [100.0331, 18.8027, 1.4982]
  normal: [0.1407, -0.9901, 0.0]
  orientation: [0.705346, 0.049867, 0.049867, 0.705346]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5323.3
  last_seen: 5323.3
  observations:
  - text: '4.520'
    confidence: 0.96
    position: [100.0331, 18.8027, 1.4982]
    normal: [0.1407, -0.9901, 0.0]
    stamp: 5323.3
    reprojection_error_px: 0.144
- id: placard_32
  text: '4.392'
  text_confidence: 1.0
  position: [102.0377, 16.3743, 1.4992]
  normal: [-0.9201, 0.3917, 0.0]
  orientation: [-0.389983, 0.589842, 0.589842, -0.389983]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5395.0
  last_seen: 5395.0
  observations:
  - text: '4.392'
    confidence: 0.3
    position: [102.0377, 16.3743, 1.4992]
    normal: [-0.9201, 0.3917, 0.0]
    stamp: 5395.0
    reprojection_error_px: 0.095
- id: placard_33
  text: 4.525C
  text_confidence: 1.0
  position: [104.8172, 16.727, 1.4994]
  normal: [-0.1384, 0.9904, 0.0]
  orientation: [-0.049043, 0.705404, 0.705404, -0.049043]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5452.1
  last_seen: 5452.1
  observations:
  - text: 4.525C
    confidence: 0.9
    position: [104.8172, 16.727, 1.4994]
    normal: [-0.1384, 0.9904, 0.0]
    stamp: 5452.1
    reprojection_error_px: 1.005
- id: placard_34
  text: '4.520'
  text_confidence: 1.0
  position: [106.0745, 19.6537, 1.4991]
  normal: [0.1418, -0.9899, 0.0]
  orientation: [0.705318, 0.050269, 0.050269, 0.705318]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5463.7
  last_seen: 5463.7
  observations:
  - text: '4.520'
    confidence: 0.57
    position: [106.0745, 19.6537, 1.4991]
    normal: [0.1418, -0.9899, 0.0]
    stamp: 5463.7
    reprojection_error_px: 1.577
- id: placard_35
  text: '4.522'
  text_confidence: 1.0
  position: [107.9572, 19.9022, 1.499]
  normal: [0.1393, -0.9903, 0.0]
  orientation: [0.705382, 0.049353, 0.049353, 0.705382]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 5650.0
  last_seen: 5789.2
  observations:
  - text: '4.522'
    confidence: 0.96
    position: [107.9572, 19.9022, 1.4984]
    normal: [0.1404, -0.9901, 0.0]
    stamp: 5650.0
    reprojection_error_px: 0.203
  - text: '4.522'
    confidence: 0.96
    position: [107.9572, 19.9021, 1.4996]
    normal: [0.1381, -0.9904, 0.0]
    stamp: 5789.2
    reprojection_error_px: 1.435
- id: placard_36
  text: '4.526'
  text_confidence: 1.0
  position: [110.5861, 19.9124, 1.4998]
  normal: [-0.9904, -0.1384, 0.0]
  orientation: [0.533476, -0.464116, -0.464116, 0.533476]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5658.4
  last_seen: 5658.4
  observations:
  - text: '4.526'
    confidence: 0.96
    position: [110.5861, 19.9124, 1.4998]
    normal: [-0.9904, -0.1384, 0.0]
    stamp: 5658.4
    reprojection_error_px: 0.145
- id: placard_37
  text: '4.604'
  text_confidence: 1.0
  position: [66.7868, 58.3597, 1.4996]
  normal: [-0.9904, -0.1382, 0.0]
  orientation: [0.533441, -0.464156, -0.464156, 0.533441]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6242.3
  last_seen: 6242.3
  observations:
  - text: '4.604'
    confidence: 0.94
    position: [66.7868, 58.3597, 1.4996]
    normal: [-0.9904, -0.1382, 0.0]
    stamp: 6242.3
    reprojection_error_px: 1.235
- id: placard_38
  text: '4.607'
  text_confidence: 1.0
  position: [63.6145, 61.0468, 1.4989]
  normal: [0.9904, 0.1379, 0.0]
  orientation: [0.464237, 0.53337, 0.53337, 0.464237]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6592.1
  last_seen: 6592.1
  observations:
  - text: '4.607'
    confidence: 0.9
    position: [63.6145, 61.0468, 1.4989]
    normal: [0.9904, 0.1379, 0.0]
    stamp: 6592.1
    reprojection_error_px: 1.453
- id: placard_39
  text: 4.606B
  text_confidence: 1.0
  position: [65.5161, 62.3219, 1.4991]
  normal: [0.1368, -0.9906, 0.0]
  orientation: [0.705442, 0.048493, 0.048493, 0.705442]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6616.1
  last_seen: 6616.1
  observations:
  - text: 4.606B
    confidence: 0.89
    position: [65.5161, 62.3219, 1.4991]
    normal: [0.1368, -0.9906, 0.0]
    stamp: 6616.1
    reprojection_error_px: 1.587
