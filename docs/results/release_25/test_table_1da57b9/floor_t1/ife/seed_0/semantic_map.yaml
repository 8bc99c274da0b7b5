format_version: 1
frame_id: map
placards:
- id: placard_0
  text: 4.509A
  text_confidence: 0.0
  position: [39.4584, 7.5807, 1.4983]
  normal: [-0.1404, 0.9901, 0.0]
  orientation: [-0.049749, 0.705355, 0.705355, -0.049749]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 19.9
  last_seen: 19.9
  observations:
  - text: 4.509A
    confidence: 0.0
    position: [39.4584, 7.5807, 1.4983]
    normal: [-0.1404, 0.9901, 0.0]
    stamp: 19.9
    reprojection_error_px: 0.31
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
    reprojection_error_px: 0.163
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
    reprojection_error_px: 1.24
- id: placard_3
  text: '4.506'
  text_confidence: 1.0
  position: [31.1056, 9.1517, 1.4986]
  normal: [0.1401, -0.9901, 0.0]
  orientation: [0.70536, 0.049672, 0.049672, 0.70536]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 331.0
  last_seen: 331.0
  observations:
  - text: '4.506'
    confidence: 0.96
    position: [31.1056, 9.1517, 1.4986]
    normal: [0.1401, -0.9901, 0.0]
    stamp: 331.0
    reprojection_error_px: 0.663
- id: placard_4
  text: '4.506'
  text_confidence: 1.0
  position: [28.3349, 8.7536, 1.4995]
  normal: [0.1384, -0.9904, 0.0]
  orientation: [0.705403, 0.049064, 0.049064, 0.705403]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 343.7
  last_seen: 343.7
  observations:
  - text: '4.506'
    confidence: 0.8
    position: [28.3349, 8.7536, 1.4995]
    normal: [0.1384, -0.9904, 0.0]
    stamp: 343.7
    reprojection_error_px: 1.549
- id: placard_5
  text: '4.503'
  text_confidence: 0.0
  position: [26.9793, 5.8284, 1.4989]
  normal: [-0.1381, 0.9904, 0.0]
  orientation: [-0.048931, 0.705412, 0.705412, -0.048931]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 357.9
  last_seen: 357.9
  observations:
  - text: '4.503'
    confidence: 0.0
    position: [26.9793, 5.8284, 1.4989]
    normal: [-0.1381, 0.9904, 0.0]
    stamp: 357.9
    reprojection_error_px: 0.738
- id: placard_6
  text: '4.504'
  text_confidence: 1.0
  position: [23.3327, 8.0532, 1.4999]
  normal: [0.1383, -0.9904, 0.0]
  orientation: [0.705405, 0.049024, 0.049024, 0.705405]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 490.4
  last_seen: 490.4
  observations:
  - text: '4.504'
    confidence: 0.92
    position: [23.3327, 8.0532, 1.4999]
    normal: [0.1383, -0.9904, 0.0]
    stamp: 490.4
    reprojection_error_px: 1.03
- id: placard_7
  text: '4.501'
  text_confidence: 1.0
  position: [17.7185, 4.5265, 1.4981]
  normal: [-0.1403, 0.9901, 0.0]
  orientation: [-0.049735, 0.705356, 0.705356, -0.049735]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 538.0
  last_seen: 538.0
  observations:
  - text: '4.501'
    confidence: 0.63
    position: [17.7185, 4.5265, 1.4981]
    normal: [-0.1403, 0.9901, 0.0]
    stamp: 538.0
    reprojection_error_px: 0.211
- id: placard_8
  text: '4.502'
  text_confidence: 1.0
  position: [17.9347, 7.3024, 1.4989]
  normal: [0.1393, -0.9903, 0.0]
  orientation: [0.705382, 0.04936, 0.04936, 0.705382]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 546.9
  last_seen: 546.9
  observations:
  - text: '4.502'
    confidence: 0.96
    position: [17.9347, 7.3024, 1.4989]
    normal: [0.1393, -0.9903, 0.0]
    stamp: 546.9
    reprojection_error_px: 0.122
- id: placard_9
  text: '4.502'
  text_confidence: 1.0
  position: [13.3289, 6.6525, 1.4987]
  normal: [0.1395, -0.9902, 0.0]
  orientation: [0.705376, 0.049437, 0.049437, 0.705376]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 564.6
  last_seen: 564.6
  observations:
  - text: '4.502'
    confidence: 0.96
    position: [13.3289, 6.6525, 1.4987]
    normal: [0.1395, -0.9902, 0.0]
    stamp: 564.6
    reprojection_error_px: 0.784
- id: placard_10
  text: '4.505'
  text_confidence: 1.0
  position: [33.013, 6.7136, 1.499]
  normal: [-0.1386, 0.9903, 0.0]
  orientation: [-0.049136, 0.705398, 0.705398, -0.049136]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1030.9
  last_seen: 1030.9
  observations:
  - text: '4.505'
    confidence: 0.53
    position: [33.013, 6.7136, 1.499]
    normal: [-0.1386, 0.9903, 0.0]
    stamp: 1030.9
    reprojection_error_px: 1.565
- id: placard_11
  text: '4.524'
  text_confidence: 1.0
  position: [11.7148, 4.3513, 1.4989]
  normal: [0.9904, 0.138, 0.0]
  orientation: [0.464209, 0.533395, 0.533395, 0.464209]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1473.2
  last_seen: 1473.2
  observations:
  - text: '4.524'
    confidence: 0.93
    position: [11.7148, 4.3513, 1.4989]
    normal: [0.9904, 0.138, 0.0]
    stamp: 1473.2
    reprojection_error_px: 0.027
- id: placard_12
  text: '4.510'
  text_confidence: 0.0
  position: [45.1759, 11.1017, 1.4993]
  normal: [0.1442, -0.9895, 0.0]
  orientation: [0.705256, 0.051126, 0.051126, 0.705256]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1739.4
  last_seen: 1739.4
  observations:
  - text: '4.510'
    confidence: 0.0
    position: [45.1759, 11.1017, 1.4993]
    normal: [0.1442, -0.9895, 0.0]
    stamp: 1739.4
    reprojection_error_px: 1.429
- id: placard_13
  text: '4.511'
  text_confidence: 1.0
  position: [50.1498, 9.0774, 1.499]
  normal: [-0.1448, 0.9895, 0.0]
  orientation: [-0.051333, 0.705241, 0.705241, -0.051333]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1860.0
  last_seen: 1860.0
  observations:
  - text: '4.511'
    confidence: 0.76
    position: [50.1498, 9.0774, 1.499]
    normal: [-0.1448, 0.9895, 0.0]
    stamp: 1860.0
    reprojection_error_px: 0.473
- id: placard_14
  text: '4.510'
  text_confidence: 0.0
  position: [50.4658, 11.8522, 1.4997]
  normal: [0.1392, -0.9903, 0.0]
  orientation: [0.705384, 0.049323, 0.049323, 0.705384]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1872.0
  last_seen: 1872.0
  observations:
  - text: '4.510'
    confidence: 0.0
    position: [50.4658, 11.8522, 1.4997]
    normal: [0.1392, -0.9903, 0.0]
    stamp: 1872.0
    reprojection_error_px: 1.32
- id: placard_15
  text: 4.513A
  text_confidence: 1.0
  position: [55.7934, 9.8779, 1.5001]
  normal: [-0.1387, 0.9903, 0.0]
  orientation: [-0.049141, 0.705397, 0.705397, -0.049141]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1915.5
  last_seen: 1915.5
  observations:
  - text: 4.513A
    confidence: 0.88
    position: [55.7934, 9.8779, 1.5001]
    normal: [-0.1387, 0.9903, 0.0]
    stamp: 1915.5
    reprojection_error_px: 0.288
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
    confidence: 0.96
    position: [63.1771, 10.8765, 1.5002]
    normal: [-0.1395, 0.9902, 0.0]
    stamp: 2217.6
    reprojection_error_px: 0.216
- id: placard_17
  text: '4.515'
  text_confidence: 1.0
  position: [65.9989, 11.2765, 1.4984]
  normal: [-0.1414, 0.99, 0.0]
  orientation: [-0.050107, 0.705329, 0.705329, -0.050107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2230.9
  last_seen: 2230.9
  observations:
  - text: '4.515'
    confidence: 0.9
    position: [65.9989, 11.2765, 1.4984]
    normal: [-0.1414, 0.99, 0.0]
    stamp: 2230.9
    reprojection_error_px: 0.122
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
    confidence: 0.94
    position: [67.4067, 14.2041, 1.4997]
    normal: [0.1395, -0.9902, 0.0]
    stamp: 2543.8
    reprojection_error_px: 0.831
- id: placard_19
  text: '4.601'
  text_confidence: 1.0
  position: [68.8124, 23.9593, 1.4987]
  normal: [0.9903, 0.1386, 0.0]
  orientation: [0.464045, 0.533537, 0.533537, 0.464045]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2686.7
  last_seen: 2686.7
  observations:
  - text: '4.601'
    confidence: 0.96
    position: [68.8124, 23.9593, 1.4987]
    normal: [0.9903, 0.1386, 0.0]
    stamp: 2686.7
    reprojection_error_px: 0.201
- id: placard_20
  text: '4.601'
  text_confidence: 1.0
  position: [68.4632, 26.3812, 1.4991]
  normal: [0.99, 0.1408, 0.0]
  orientation: [0.463461, 0.534045, 0.534045, 0.463461]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 2698.9
  last_seen: 6678.2
  observations:
  - text: '4.601'
    confidence: 0.0
    position: [68.4621, 26.3888, 1.499]
    normal: [0.99, 0.141, 0.0]
    stamp: 2698.9
    reprojection_error_px: 0.41
  - text: '4.601'
    confidence: 0.96
    position: [68.4632, 26.3808, 1.4991]
    normal: [0.99, 0.1408, 0.0]
    stamp: 6678.2
    reprojection_error_px: 1.275
- id: placard_21
  text: 4.603B
  text_confidence: 1.0
  position: [67.8628, 30.7421, 1.5001]
  normal: [0.9902, 0.14, 0.0]
  orientation: [0.46368, 0.533854, 0.533854, 0.46368]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2895.0
  last_seen: 2895.0
  observations:
  - text: 4.603B
    confidence: 0.9
    position: [67.8628, 30.7421, 1.5001]
    normal: [0.9902, 0.14, 0.0]
    stamp: 2895.0
    reprojection_error_px: 0.256
- id: placard_22
  text: '4.602'
  text_confidence: 1.0
  position: [71.1876, 26.9662, 1.4994]
  normal: [-0.9901, -0.1404, 0.0]
  orientation: [0.533955, -0.463565, -0.463565, 0.533955]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2956.9
  last_seen: 2956.9
  observations:
  - text: '4.602'
    confidence: 0.96
    position: [71.1876, 26.9662, 1.4994]
    normal: [-0.9901, -0.1404, 0.0]
    stamp: 2956.9
    reprojection_error_px: 1.432
- id: placard_23
  text: '4.605'
  text_confidence: 1.0
  position: [66.6655, 39.2567, 1.4986]
  normal: [0.9904, 0.1382, 0.0]
  orientation: [0.464159, 0.533438, 0.533438, 0.464159]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 3253.8
  last_seen: 4360.5
  observations:
  - text: '4.605'
    confidence: 0.32
    position: [66.6655, 39.2566, 1.4984]
    normal: [0.9903, 0.1392, 0.0]
    stamp: 3253.8
    reprojection_error_px: 0.14
  - text: '4.605'
    confidence: 0.15
    position: [66.6654, 39.2568, 1.499]
    normal: [0.9907, 0.1362, 0.0]
    stamp: 4360.5
    reprojection_error_px: 0.388
- id: placard_24
  text: '4.604'
  text_confidence: 1.0
  position: [66.7868, 58.3597, 1.5002]
  normal: [-0.9903, -0.1392, 0.0]
  orientation: [0.533664, -0.4639, -0.4639, 0.533664]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3897.9
  last_seen: 3897.9
  observations:
  - text: '4.604'
    confidence: 0.96
    position: [66.7868, 58.3597, 1.5002]
    normal: [-0.9903, -0.1392, 0.0]
    stamp: 3897.9
    reprojection_error_px: 0.228
- id: placard_25
  text: '4.607'
  text_confidence: 1.0
  position: [63.6145, 61.0469, 1.5]
  normal: [0.9903, 0.139, 0.0]
  orientation: [0.463943, 0.533626, 0.533626, 0.463943]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4167.4
  last_seen: 4167.4
  observations:
  - text: '4.607'
    confidence: 0.96
    position: [63.6145, 61.0469, 1.5]
    normal: [0.9903, 0.139, 0.0]
    stamp: 4167.4
    reprojection_error_px: 0.659
- id: placard_26
  text: 4.606B
  text_confidence: 1.0
  position: [65.516, 62.3218, 1.5002]
  normal: [0.1386, -0.9903, 0.0]
  orientation: [0.705398, 0.049132, 0.049132, 0.705398]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4216.9
  last_seen: 4216.9
  observations:
  - text: 4.606B
    confidence: 0.91
    position: [65.516, 62.3218, 1.5002]
    normal: [0.1386, -0.9903, 0.0]
    stamp: 4216.9
    reprojection_error_px: 0.24
- id: placard_27
  text: '4.517'
  text_confidence: 0.0
  position: [78.1694, 12.9756, 1.4992]
  normal: [-0.1411, 0.99, 0.0]
  orientation: [-0.05001, 0.705336, 0.705336, -0.05001]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4431.7
  last_seen: 4431.7
  observations:
  - text: '4.517'
    confidence: 0.0
    position: [78.1694, 12.9756, 1.4992]
    normal: [-0.1411, 0.99, 0.0]
    stamp: 4431.7
    reprojection_error_px: 1.442
- id: placard_28
  text: '4.519'
  text_confidence: 1.0
  position: [86.2509, 14.133, 1.4986]
  normal: [-0.048, 0.9988, 0.0]
  orientation: [-0.016972, 0.706903, 0.706903, -0.016972]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4623.1
  last_seen: 4623.1
  observations:
  - text: '4.519'
    confidence: 0.92
    position: [86.2509, 14.133, 1.4986]
    normal: [-0.048, 0.9988, 0.0]
    stamp: 4623.1
    reprojection_error_px: 0.073
- id: placard_29
  text: '4.514'
  text_confidence: 1.0
  position: [89.684, 17.3538, 1.4983]
  normal: [0.1385, -0.9904, 0.0]
  orientation: [0.705402, 0.049075, 0.049075, 0.705402]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4808.4
  last_seen: 4808.4
  observations:
  - text: '4.514'
    confidence: 0.85
    position: [89.684, 17.3538, 1.4983]
    normal: [0.1385, -0.9904, 0.0]
    stamp: 4808.4
    reprojection_error_px: 0.128
- id: placard_30
  text: '4.521'
  text_confidence: 1.0
  position: [89.568, 14.5766, 1.4987]
  normal: [-0.1387, 0.9903, 0.0]
  orientation: [-0.049153, 0.705396, 0.705396, -0.049153]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4842.1
  last_seen: 4842.1
  observations:
  - text: '4.521'
    confidence: 0.96
    position: [89.568, 14.5766, 1.4987]
    normal: [-0.1387, 0.9903, 0.0]
    stamp: 4842.1
    reprojection_error_px: 0.141
- id: placard_31
  text: '4.516'
  text_confidence: 1.0
  position: [92.8525, 17.8024, 1.4989]
  normal: [0.141, -0.99, 0.0]
  orientation: [0.705339, 0.049966, 0.049966, 0.705339]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4920.3
  last_seen: 4920.3
  observations:
  - text: '4.516'
    confidence: 0.96
    position: [92.8525, 17.8024, 1.4989]
    normal: [0.141, -0.99, 0.0]
    stamp: 4920.3
    reprojection_error_px: 1.179
- id: placard_32
  text: 4.523C
  text_confidence: 1.0
  position: [95.6094, 15.4276, 1.5]
  normal: [-0.1388, 0.9903, 0.0]
  orientation: [-0.049193, 0.705394, 0.705394, -0.049193]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4985.2
  last_seen: 4985.2
  observations:
  - text: 4.523C
    confidence: 0.84
    position: [95.6094, 15.4276, 1.5]
    normal: [-0.1388, 0.9903, 0.0]
    stamp: 4985.2
    reprojection_error_px: 0.603
- id: placard_33
  text: '4.520'
  text_confidence: 1.0
  position: [100.033, 18.8026, 1.499]
  normal: [0.1375, -0.9905, 0.0]
  orientation: [0.705425, 0.048746, 0.048746, 0.705425]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5146.5
  last_seen: 5146.5
  observations:
  - text: '4.520'
    confidence: 0.95
    position: [100.033, 18.8026, 1.499]
    normal: [0.1375, -0.9905, 0.0]
    stamp: 5146.5
    reprojection_error_px: 0.172
- id: placard_34
  text: '4.518'
  text_confidence: 1.0
  position: [97.559, 18.4513, 1.4986]
  normal: [0.1393, -0.9903, 0.0]
  orientation: [0.705382, 0.049363, 0.049363, 0.705382]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5158.9
  last_seen: 5158.9
  observations:
  - text: '4.518'
    confidence: 0.96
    position: [97.559, 18.4513, 1.4986]
    normal: [0.1393, -0.9903, 0.0]
    stamp: 5158.9
    reprojection_error_px: 0.349
- id: placard_35
  text: 4.523C
  text_confidence: 1.0
  position: [102.0387, 16.3782, 1.499]
  normal: [-0.1417, 0.9899, 0.0]
  orientation: [-0.050232, 0.70532, 0.70532, -0.050232]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5258.7
  last_seen: 5258.7
  observations:
  - text: 4.523C
    confidence: 0.86
    position: [102.0387, 16.3782, 1.499]
    normal: [-0.1417, 0.9899, 0.0]
    stamp: 5258.7
    reprojection_error_px: 1.404
- id: placard_36
  text: 4.525C
  text_confidence: 1.0
  position: [104.8172, 16.7269, 1.4994]
  normal: [-0.14, 0.9901, 0.0]
  orientation: [-0.049628, 0.705363, 0.705363, -0.049628]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5272.0
  last_seen: 5272.0
  observations:
  - text: 4.525C
    confidence: 0.83
    position: [104.8172, 16.7269, 1.4994]
    normal: [-0.14, 0.9901, 0.0]
    stamp: 5272.0
    reprojection_error_px: 1.716
- id: placard_37
  text: '4.520'
  text_confidence: 1.0
  position: [106.0744, 19.6536, 1.4986]
  normal: [0.1385, -0.9904, 0.0]
  orientation: [0.7054, 0.049102, 0.049102, 0.7054]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5421.3
  last_seen: 5421.3
  observations:
  - text: '4.520'
    confidence: 0.96
    position: [106.0744, 19.6536, 1.4986]
    normal: [0.1385, -0.9904, 0.0]
    stamp: 5421.3
    reprojection_error_px: 0.177
- id: placard_38
  text: '4.526'
  text_confidence: 0.0
  position: [110.5869, 19.9144, 1.4996]
  normal: [-0.9927, -0.1203, 0.0]
  orientation: [0.529218, -0.468965, -0.468965, 0.529218]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5641.8
  last_seen: 5641.8
  observations:
  - text: '4.526'
    confidence: 0.0
    position: [110.5869, 19.9144, 1.4996]
    normal: [-0.9927, -0.1203, 0.0]
    stamp: 5641.8
    reprojection_error_px: 0.278
- id: placard_39
  text: '4.522'
  text_confidence: 1.0
  position: [107.9573, 19.9021, 1.4988]
  normal: [0.1382, -0.9904, 0.0]
  orientation: [0.705408, 0.04899, 0.04899, 0.705408]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5655.2
  last_seen: 5655.2
  observations:
  - text: '4.522'
    confidence: 0.79
    position: [107.9573, 19.9021, 1.4988]
    normal: [0.1382, -0.9904, 0.0]
    stamp: 5655.2
    reprojection_error_px: 1.406
