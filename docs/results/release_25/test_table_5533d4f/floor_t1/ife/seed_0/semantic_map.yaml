format_version: 1
frame_id: map
placards:
- id: placard_0
  text: 4.509A
  text_confidence: 1.0
  position: [39.4541, 7.5801, 1.4993]
  normal: [-0.1411, 0.99, 0.0]
  orientation: [-0.050029, 0.705335, 0.705335, -0.050029]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 19.9
  last_seen: 19.9
  observations:
  - text: 4.509A
    confidence: 0.91
    position: [39.4541, 7.5801, 1.4993]
    normal: [-0.1411, 0.99, 0.0]
    stamp: 19.9
    reprojection_error_px: 1.484
- id: placard_1
  text: '4.508'
  text_confidence: 1.0
  position: [36.2079, 9.8509, 1.4986]
  normal: [0.1391, -0.9903, 0.0]
  orientation: [0.705387, 0.049283, 0.049283, 0.705387]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 60.1
  last_seen: 60.1
  observations:
  - text: '4.508'
    confidence: 0.96
    position: [36.2079, 9.8509, 1.4986]
    normal: [0.1391, -0.9903, 0.0]
    stamp: 60.1
    reprojection_error_px: 0.194
- id: placard_2
  text: '4.507'
  text_confidence: 1.0
  position: [38.0191, 7.3791, 1.4991]
  normal: [-0.1407, 0.9901, 0.0]
  orientation: [-0.04987, 0.705346, 0.705346, -0.04987]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 132.9
  last_seen: 132.9
  observations:
  - text: '4.507'
    confidence: 0.96
    position: [38.0191, 7.3791, 1.4991]
    normal: [-0.1407, 0.9901, 0.0]
    stamp: 132.9
    reprojection_error_px: 1.242
- id: placard_3
  text: '4.506'
  text_confidence: 1.0
  position: [31.1056, 9.1517, 1.4986]
  normal: [0.1402, -0.9901, 0.0]
  orientation: [0.705358, 0.049695, 0.049695, 0.705358]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 331.0
  last_seen: 331.0
  observations:
  - text: '4.506'
    confidence: 0.96
    position: [31.1056, 9.1517, 1.4986]
    normal: [0.1402, -0.9901, 0.0]
    stamp: 331.0
    reprojection_error_px: 0.613
- id: placard_4
  text: '4.506'
  text_confidence: 1.0
  position: [28.3349, 8.7536, 1.5003]
  normal: [0.1391, -0.9903, 0.0]
  orientation: [0.705387, 0.04929, 0.04929, 0.705387]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 343.7
  last_seen: 343.7
  observations:
  - text: '4.506'
    confidence: 0.96
    position: [28.3349, 8.7536, 1.5003]
    normal: [0.1391, -0.9903, 0.0]
    stamp: 343.7
    reprojection_error_px: 0.234
- id: placard_5
  text: '4.503'
  text_confidence: 1.0
  position: [26.9764, 5.8279, 1.4989]
  normal: [-0.1379, 0.9904, 0.0]
  orientation: [-0.048873, 0.705416, 0.705416, -0.048873]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 357.9
  last_seen: 357.9
  observations:
  - text: '4.503'
    confidence: 0.96
    position: [26.9764, 5.8279, 1.4989]
    normal: [-0.1379, 0.9904, 0.0]
    stamp: 357.9
    reprojection_error_px: 0.693
- id: placard_6
  text: '4.504'
  text_confidence: 1.0
  position: [23.3327, 8.0532, 1.4999]
  normal: [0.1384, -0.9904, 0.0]
  orientation: [0.705404, 0.049039, 0.049039, 0.705404]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 490.4
  last_seen: 490.4
  observations:
  - text: '4.504'
    confidence: 0.95
    position: [23.3327, 8.0532, 1.4999]
    normal: [0.1384, -0.9904, 0.0]
    stamp: 490.4
    reprojection_error_px: 1.02
- id: placard_7
  text: '4.501'
  text_confidence: 1.0
  position: [17.7185, 4.5265, 1.4981]
  normal: [-0.1404, 0.9901, 0.0]
  orientation: [-0.049754, 0.705354, 0.705354, -0.049754]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 538.0
  last_seen: 538.0
  observations:
  - text: '4.501'
    confidence: 0.69
    position: [17.7185, 4.5265, 1.4981]
    normal: [-0.1404, 0.9901, 0.0]
    stamp: 538.0
    reprojection_error_px: 0.217
- id: placard_8
  text: '4.502'
  text_confidence: 1.0
  position: [17.9348, 7.3024, 1.4995]
  normal: [0.1388, -0.9903, 0.0]
  orientation: [0.705394, 0.049181, 0.049181, 0.705394]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 546.9
  last_seen: 546.9
  observations:
  - text: '4.502'
    confidence: 0.96
    position: [17.9348, 7.3024, 1.4995]
    normal: [0.1388, -0.9903, 0.0]
    stamp: 546.9
    reprojection_error_px: 0.505
- id: placard_9
  text: '4.502'
  text_confidence: 1.0
  position: [13.3314, 6.6528, 1.4987]
  normal: [0.1395, -0.9902, 0.0]
  orientation: [0.705376, 0.049438, 0.049438, 0.705376]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 564.6
  last_seen: 564.6
  observations:
  - text: '4.502'
    confidence: 0.96
    position: [13.3314, 6.6528, 1.4987]
    normal: [0.1395, -0.9902, 0.0]
    stamp: 564.6
    reprojection_error_px: 0.782
- id: placard_10
  text: '4.505'
  text_confidence: 1.0
  position: [33.013, 6.7136, 1.4991]
  normal: [-0.1386, 0.9903, 0.0]
  orientation: [-0.049136, 0.705398, 0.705398, -0.049136]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1030.9
  last_seen: 1030.9
  observations:
  - text: '4.505'
    confidence: 0.59
    position: [33.013, 6.7136, 1.4991]
    normal: [-0.1386, 0.9903, 0.0]
    stamp: 1030.9
    reprojection_error_px: 1.638
- id: placard_11
  text: '4.524'
  text_confidence: 1.0
  position: [11.7148, 4.3513, 1.4987]
  normal: [0.9904, 0.138, 0.0]
  orientation: [0.464209, 0.533395, 0.533395, 0.464209]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1473.2
  last_seen: 1473.2
  observations:
  - text: '4.524'
    confidence: 0.96
    position: [11.7148, 4.3513, 1.4987]
    normal: [0.9904, 0.138, 0.0]
    stamp: 1473.2
    reprojection_error_px: 0.025
- id: placard_12
  text: '4.510'
  text_confidence: 1.0
  position: [45.1711, 11.1008, 1.5002]
  normal: [0.1394, -0.9902, 0.0]
  orientation: [0.70538, 0.049389, 0.049389, 0.70538]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1739.4
  last_seen: 1739.4
  observations:
  - text: '4.510'
    confidence: 0.94
    position: [45.1711, 11.1008, 1.5002]
    normal: [0.1394, -0.9902, 0.0]
    stamp: 1739.4
    reprojection_error_px: 0.295
- id: placard_13
  text: '4.511'
  text_confidence: 1.0
  position: [50.1511, 9.0777, 1.4993]
  normal: [-0.1423, 0.9898, 0.0]
  orientation: [-0.050447, 0.705305, 0.705305, -0.050447]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1860.0
  last_seen: 1860.0
  observations:
  - text: '4.511'
    confidence: 0.92
    position: [50.1511, 9.0777, 1.4993]
    normal: [-0.1423, 0.9898, 0.0]
    stamp: 1860.0
    reprojection_error_px: 0.301
- id: placard_14
  text: '4.510'
  text_confidence: 1.0
  position: [50.469, 11.8527, 1.4998]
  normal: [0.1391, -0.9903, 0.0]
  orientation: [0.705386, 0.049304, 0.049304, 0.705386]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1872.0
  last_seen: 1872.0
  observations:
  - text: '4.510'
    confidence: 0.96
    position: [50.469, 11.8527, 1.4998]
    normal: [0.1391, -0.9903, 0.0]
    stamp: 1872.0
    reprojection_error_px: 1.096
- id: placard_15
  text: 4.513A
  text_confidence: 1.0
  position: [55.7934, 9.8779, 1.5001]
  normal: [-0.1386, 0.9903, 0.0]
  orientation: [-0.049122, 0.705398, 0.705398, -0.049122]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1915.5
  last_seen: 1915.5
  observations:
  - text: 4.513A
    confidence: 0.87
    position: [55.7934, 9.8779, 1.5001]
    normal: [-0.1386, 0.9903, 0.0]
    stamp: 1915.5
    reprojection_error_px: 0.273
- id: placard_16
  text: '4.515'
  text_confidence: 1.0
  position: [63.1771, 10.8765, 1.5002]
  normal: [-0.1395, 0.9902, 0.0]
  orientation: [-0.049427, 0.705377, 0.705377, -0.049427]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2217.6
  last_seen: 2217.6
  observations:
  - text: '4.515'
    confidence: 0.93
    position: [63.1771, 10.8765, 1.5002]
    normal: [-0.1395, 0.9902, 0.0]
    stamp: 2217.6
    reprojection_error_px: 0.303
- id: placard_17
  text: '4.515'
  text_confidence: 1.0
  position: [65.9989, 11.2766, 1.4992]
  normal: [-0.1399, 0.9902, 0.0]
  orientation: [-0.049571, 0.705367, 0.705367, -0.049571]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2230.9
  last_seen: 2230.9
  observations:
  - text: '4.515'
    confidence: 0.86
    position: [65.9989, 11.2766, 1.4992]
    normal: [-0.1399, 0.9902, 0.0]
    stamp: 2230.9
    reprojection_error_px: 1.581
- id: placard_18
  text: '4.512'
  text_confidence: 1.0
  position: [67.4067, 14.2041, 1.4997]
  normal: [0.1395, -0.9902, 0.0]
  orientation: [0.705375, 0.049457, 0.049457, 0.705375]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2543.8
  last_seen: 2543.8
  observations:
  - text: '4.512'
    confidence: 0.96
    position: [67.4067, 14.2041, 1.4997]
    normal: [0.1395, -0.9902, 0.0]
    stamp: 2543.8
    reprojection_error_px: 0.809
- id: placard_19
  text: '4.601'
  text_confidence: 1.0
  position: [68.8124, 23.9594, 1.4987]
  normal: [0.9903, 0.1386, 0.0]
  orientation: [0.464045, 0.533537, 0.533537, 0.464045]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2686.7
  last_seen: 2686.7
  observations:
  - text: '4.601'
    confidence: 0.95
    position: [68.8124, 23.9594, 1.4987]
    normal: [0.9903, 0.1386, 0.0]
    stamp: 2686.7
    reprojection_error_px: 0.221
- id: placard_20
  text: '4.601'
  text_confidence: 1.0
  position: [68.463, 26.3832, 1.4994]
  normal: [0.9903, 0.1389, 0.0]
  orientation: [0.463976, 0.533597, 0.533597, 0.463976]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2698.9
  last_seen: 2698.9
  observations:
  - text: '4.601'
    confidence: 0.96
    position: [68.463, 26.3832, 1.4994]
    normal: [0.9903, 0.1389, 0.0]
    stamp: 2698.9
    reprojection_error_px: 0.609
- id: placard_21
  text: 4.603B
  text_confidence: 1.0
  position: [67.8628, 30.7421, 1.5002]
  normal: [0.9902, 0.14, 0.0]
  orientation: [0.463685, 0.533851, 0.533851, 0.463685]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2895.0
  last_seen: 2895.0
  observations:
  - text: 4.603B
    confidence: 0.9
    position: [67.8628, 30.7421, 1.5002]
    normal: [0.9902, 0.14, 0.0]
    stamp: 2895.0
    reprojection_error_px: 0.206
- id: placard_22
  text: '4.602'
  text_confidence: 1.0
  position: [71.1875, 26.9662, 1.5003]
  normal: [-0.9904, -0.1385, 0.0]
  orientation: [0.533501, -0.464086, -0.464086, 0.533501]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2956.9
  last_seen: 2956.9
  observations:
  - text: '4.602'
    confidence: 0.96
    position: [71.1875, 26.9662, 1.5003]
    normal: [-0.9904, -0.1385, 0.0]
    stamp: 2956.9
    reprojection_error_px: 0.235
- id: placard_23
  text: '4.605'
  text_confidence: 1.0
  position: [66.6652, 39.259, 1.4991]
  normal: [0.9902, 0.1395, 0.0]
  orientation: [0.463803, 0.533748, 0.533748, 0.463803]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 3253.8
  last_seen: 4360.5
  observations:
  - text: '4.605'
    confidence: 0.96
    position: [66.6652, 39.2593, 1.4987]
    normal: [0.9902, 0.14, 0.0]
    stamp: 3253.8
    reprojection_error_px: 0.792
  - text: '4.605'
    confidence: 0.96
    position: [66.6653, 39.2587, 1.4994]
    normal: [0.9903, 0.1391, 0.0]
    stamp: 4360.5
    reprojection_error_px: 0.685
- id: placard_24
  text: '4.604'
  text_confidence: 1.0
  position: [66.7868, 58.3597, 1.5001]
  normal: [-0.9903, -0.1392, 0.0]
  orientation: [0.533664, -0.4639, -0.4639, 0.533664]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3897.9
  last_seen: 3897.9
  observations:
  - text: '4.604'
    confidence: 0.95
    position: [66.7868, 58.3597, 1.5001]
    normal: [-0.9903, -0.1392, 0.0]
    stamp: 3897.9
    reprojection_error_px: 0.221
- id: placard_25
  text: '4.607'
  text_confidence: 1.0
  position: [63.6145, 61.0469, 1.4998]
  normal: [0.9903, 0.1387, 0.0]
  orientation: [0.464023, 0.533556, 0.533556, 0.464023]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4167.4
  last_seen: 4167.4
  observations:
  - text: '4.607'
    confidence: 0.95
    position: [63.6145, 61.0469, 1.4998]
    normal: [0.9903, 0.1387, 0.0]
    stamp: 4167.4
    reprojection_error_px: 1.19
- id: placard_26
  text: 4.606B
  text_confidence: 1.0
  position: [65.516, 62.3218, 1.5002]
  normal: [0.1387, -0.9903, 0.0]
  orientation: [0.705396, 0.049156, 0.049156, 0.705396]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4216.9
  last_seen: 4216.9
  observations:
  - text: 4.606B
    confidence: 0.9
    position: [65.516, 62.3218, 1.5002]
    normal: [0.1387, -0.9903, 0.0]
    stamp: 4216.9
    reprojection_error_px: 0.237
- id: placard_27
  text: '4.517'
  text_confidence: 1.0
  position: [78.1808, 12.9772, 1.4996]
  normal: [-0.1391, 0.9903, 0.0]
  orientation: [-0.049297, 0.705386, 0.705386, -0.049297]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4431.7
  last_seen: 4431.7
  observations:
  - text: '4.517'
    confidence: 0.96
    position: [78.1808, 12.9772, 1.4996]
    normal: [-0.1391, 0.9903, 0.0]
    stamp: 4431.7
    reprojection_error_px: 1.339
- id: placard_28
  text: '4.514'
  text_confidence: 1.0
  position: [89.6841, 17.3536, 1.4988]
  normal: [0.1383, -0.9904, 0.0]
  orientation: [0.705406, 0.049012, 0.049012, 0.705406]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4807.8
  last_seen: 4807.8
  observations:
  - text: '4.514'
    confidence: 0.96
    position: [89.6841, 17.3536, 1.4988]
    normal: [0.1383, -0.9904, 0.0]
    stamp: 4807.8
    reprojection_error_px: 0.013
- id: placard_29
  text: '4.521'
  text_confidence: 1.0
  position: [89.568, 14.5766, 1.499]
  normal: [-0.1406, 0.9901, 0.0]
  orientation: [-0.049817, 0.70535, 0.70535, -0.049817]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4819.6
  last_seen: 4819.6
  observations:
  - text: '4.521'
    confidence: 0.95
    position: [89.568, 14.5766, 1.499]
    normal: [-0.1406, 0.9901, 0.0]
    stamp: 4819.6
    reprojection_error_px: 1.385
- id: placard_30
  text: '4.516'
  text_confidence: 1.0
  position: [92.8524, 17.8023, 1.4992]
  normal: [0.1384, -0.9904, 0.0]
  orientation: [0.705404, 0.049042, 0.049042, 0.705404]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4930.7
  last_seen: 4930.7
  observations:
  - text: '4.516'
    confidence: 0.87
    position: [92.8524, 17.8023, 1.4992]
    normal: [0.1384, -0.9904, 0.0]
    stamp: 4930.7
    reprojection_error_px: 1.44
- id: placard_31
  text: 4.523C
  text_confidence: 1.0
  position: [95.6094, 15.4275, 1.499]
  normal: [-0.1383, 0.9904, 0.0]
  orientation: [-0.049025, 0.705405, 0.705405, -0.049025]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5421.6
  last_seen: 5421.6
  observations:
  - text: 4.523C
    confidence: 0.81
    position: [95.6094, 15.4275, 1.499]
    normal: [-0.1383, 0.9904, 0.0]
    stamp: 5421.6
    reprojection_error_px: 1.538
- id: placard_32
  text: '4.518'
  text_confidence: 1.0
  position: [97.5595, 18.4513, 1.4983]
  normal: [0.1376, -0.9905, 0.0]
  orientation: [0.705423, 0.048775, 0.048775, 0.705423]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5436.4
  last_seen: 5436.4
  observations:
  - text: '4.518'
    confidence: 0.95
    position: [97.5595, 18.4513, 1.4983]
    normal: [0.1376, -0.9905, 0.0]
    stamp: 5436.4
    reprojection_error_px: 0.137
- id: placard_33
  text: '4.520'
  text_confidence: 1.0
  position: [100.0332, 18.8026, 1.5003]
  normal: [0.1386, -0.9903, 0.0]
  orientation: [0.705398, 0.04913, 0.04913, 0.705398]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5571.5
  last_seen: 5571.5
  observations:
  - text: '4.520'
    confidence: 0.96
    position: [100.0332, 18.8026, 1.5003]
    normal: [0.1386, -0.9903, 0.0]
    stamp: 5571.5
    reprojection_error_px: 0.249
- id: placard_34
  text: 4.523C
  text_confidence: 1.0
  position: [102.0386, 16.3782, 1.4991]
  normal: [-0.1406, 0.9901, 0.0]
  orientation: [-0.049837, 0.705348, 0.705348, -0.049837]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5634.2
  last_seen: 5634.2
  observations:
  - text: 4.523C
    confidence: 0.88
    position: [102.0386, 16.3782, 1.4991]
    normal: [-0.1406, 0.9901, 0.0]
    stamp: 5634.2
    reprojection_error_px: 1.551
- id: placard_35
  text: 4.525C
  text_confidence: 0.0
  position: [104.8119, 16.7263, 1.4999]
  normal: [-0.1406, 0.9901, 0.0]
  orientation: [-0.049826, 0.705349, 0.705349, -0.049826]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5648.2
  last_seen: 5648.2
  observations:
  - text: 4.525C
    confidence: 0.0
    position: [104.8119, 16.7263, 1.4999]
    normal: [-0.1406, 0.9901, 0.0]
    stamp: 5648.2
    reprojection_error_px: 0.171
- id: placard_36
  text: '4.520'
  text_confidence: 1.0
  position: [106.0745, 19.6536, 1.4994]
  normal: [0.138, -0.9904, 0.0]
  orientation: [0.705413, 0.048919, 0.048919, 0.705413]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5658.7
  last_seen: 5658.7
  observations:
  - text: '4.520'
    confidence: 0.95
    position: [106.0745, 19.6536, 1.4994]
    normal: [0.138, -0.9904, 0.0]
    stamp: 5658.7
    reprojection_error_px: 1.471
- id: placard_37
  text: '4.526'
  text_confidence: 1.0
  position: [110.5862, 19.9126, 1.4997]
  normal: [-0.9909, -0.1344, 0.0]
  orientation: [0.532538, -0.465192, -0.465192, 0.532538]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5760.8
  last_seen: 5760.8
  observations:
  - text: '4.526'
    confidence: 0.96
    position: [110.5862, 19.9126, 1.4997]
    normal: [-0.9909, -0.1344, 0.0]
    stamp: 5760.8
    reprojection_error_px: 0.04
- id: placard_38
  text: '4.522'
  text_confidence: 1.0
  position: [107.9571, 19.9022, 1.4985]
  normal: [0.1398, -0.9902, 0.0]
  orientation: [0.705368, 0.049554, 0.049554, 0.705368]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5773.1
  last_seen: 5773.1
  observations:
  - text: '4.522'
    confidence: 0.96
    position: [107.9571, 19.9022, 1.4985]
    normal: [0.1398, -0.9902, 0.0]
    stamp: 5773.1
    reprojection_error_px: 0.122
