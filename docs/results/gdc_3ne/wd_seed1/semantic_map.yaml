format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '3.508'
  text_confidence: 1.0
  position: [6.529, 7.4349, 1.5036]
  normal: [-0.0125, 0.9994, -0.0309]
  orientation: [-0.004507, 0.717929, 0.696088, -0.00437]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1750.9
  last_seen: 1750.9
  observations:
  - text: '3.508'
    confidence: 0.96
    position: [6.529, 7.4349, 1.5036]
    normal: [-0.0125, 0.9994, -0.0309]
    stamp: 1750.9
    reprojection_error_px: 0.107
- id: placard_1
  text: 3.414A
  text_confidence: 1.0
  position: [6.7701, 8.8188, 1.5043]
  normal: [0.0561, -0.9977, 0.0372]
  orientation: [0.693548, 0.019481, 0.020221, 0.719863]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1761.2
  last_seen: 1761.2
  observations:
  - text: 3.414A
    confidence: 0.9
    position: [6.7701, 8.8188, 1.5043]
    normal: [0.0561, -0.9977, 0.0372]
    stamp: 1761.2
    reprojection_error_px: 0.125
- id: placard_2
  text: '3.510'
  text_confidence: 1.0
  position: [9.1221, 7.4366, 1.5039]
  normal: [0.0285, 0.9991, 0.0302]
  orientation: [0.009919, 0.696259, 0.717649, 0.010223]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1786.9
  last_seen: 1786.9
  observations:
  - text: '3.510'
    confidence: 0.96
    position: [9.1221, 7.4366, 1.5039]
    normal: [0.0285, 0.9991, 0.0302]
    stamp: 1786.9
    reprojection_error_px: 0.052
- id: placard_3
  text: '3.512'
  text_confidence: 1.0
  position: [14.18, 7.4463, 1.5009]
  normal: [0.0149, 0.9962, 0.0856]
  orientation: [0.005069, 0.676151, 0.736725, 0.005524]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 1842.0
  last_seen: 1850.6
  observations:
  - text: '3.512'
    confidence: 0.95
    position: [14.181, 7.426, 1.5049]
    normal: [-0.0329, 0.9988, 0.037]
    stamp: 1842.0
    reprojection_error_px: 0.405
  - text: '3.512'
    confidence: 0.95
    position: [14.1791, 7.4666, 1.4969]
    normal: [0.0627, 0.989, 0.1338]
    stamp: 1850.6
    reprojection_error_px: 0.181
- id: placard_4
  text: 3.414B
  text_confidence: 1.0
  position: [25.5756, 8.8088, 1.5026]
  normal: [-0.01, -0.9985, 0.0542]
  orientation: [0.687654, -0.003447, -0.003639, 0.726022]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2021.0
  last_seen: 2021.0
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [25.5756, 8.8088, 1.5026]
    normal: [-0.01, -0.9985, 0.0542]
    stamp: 2021.0
    reprojection_error_px: 0.077
- id: placard_5
  text: 3.414B
  text_confidence: 1.0
  position: [24.1759, 14.6171, 1.5066]
  normal: [0.0184, 0.9998, 0.0039]
  orientation: [0.006506, 0.705686, 0.708465, 0.006532]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2200.7
  last_seen: 2200.7
  observations:
  - text: 3.414B
    confidence: 0.11
    position: [24.1759, 14.6171, 1.5066]
    normal: [0.0184, 0.9998, 0.0039]
    stamp: 2200.7
    reprojection_error_px: 0.328
- id: placard_6
  text: '3.428'
  text_confidence: 1.0
  position: [28.1738, 14.6406, 1.5028]
  normal: [0.0066, 0.999, 0.0435]
  orientation: [0.002284, 0.691538, 0.722333, 0.002386]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2355.5
  last_seen: 2355.5
  observations:
  - text: '3.428'
    confidence: 0.95
    position: [28.1738, 14.6406, 1.5028]
    normal: [0.0066, 0.999, 0.0435]
    stamp: 2355.5
    reprojection_error_px: 0.061
- id: placard_7
  text: '3.430'
  text_confidence: 1.0
  position: [29.4755, 15.9609, 1.5033]
  normal: [-0.0091, -0.9993, 0.0352]
  orientation: [0.69453, -0.003178, -0.003292, 0.71945]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2371.6
  last_seen: 2371.6
  observations:
  - text: '3.430'
    confidence: 0.96
    position: [29.4755, 15.9609, 1.5033]
    normal: [-0.0091, -0.9993, 0.0352]
    stamp: 2371.6
    reprojection_error_px: 0.064
- id: placard_8
  text: '3.432'
  text_confidence: 1.0
  position: [32.127, 15.9594, 1.5029]
  normal: [-0.0163, -0.9996, 0.0225]
  orientation: [0.699088, -0.005702, -0.005831, 0.714989]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2411.9
  last_seen: 2411.9
  observations:
  - text: '3.432'
    confidence: 0.96
    position: [32.127, 15.9594, 1.5029]
    normal: [-0.0163, -0.9996, 0.0225]
    stamp: 2411.9
    reprojection_error_px: 0.16
- id: placard_9
  text: 3.414B
  text_confidence: 0.0
  position: [17.9793, 13.2848, 1.5049]
  normal: [-0.5277, -0.7874, -0.3185]
  orientation: [0.776825, -0.236228, -0.16983, 0.558477]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3317.4
  last_seen: 3317.4
  observations:
  - text: 3.414B
    confidence: 0.0
    position: [17.9793, 13.2848, 1.5049]
    normal: [-0.5277, -0.7874, -0.3185]
    stamp: 3317.4
    reprojection_error_px: 0.156
- id: placard_10
  text: 3.414A
  text_confidence: 1.0
  position: [12.7869, 13.2756, 1.5025]
  normal: [0.9924, -0.0995, 0.0727]
  orientation: [0.504928, 0.456833, 0.491347, 0.543075]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3348.1
  last_seen: 3348.1
  observations:
  - text: 3.414A
    confidence: 0.88
    position: [12.7869, 13.2756, 1.5025]
    normal: [0.9924, -0.0995, 0.0727]
    stamp: 3348.1
    reprojection_error_px: 0.124
- id: placard_11
  text: '3.418'
  text_confidence: 1.0
  position: [8.972, 15.9595, 1.5029]
  normal: [0.0224, -0.9994, 0.0249]
  orientation: [0.698213, 0.007807, 0.008004, 0.715802]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3507.6
  last_seen: 3507.6
  observations:
  - text: '3.418'
    confidence: 0.96
    position: [8.972, 15.9595, 1.5029]
    normal: [0.0224, -0.9994, 0.0249]
    stamp: 3507.6
    reprojection_error_px: 0.11
- id: placard_12
  text: '3.404'
  text_confidence: 0.0
  position: [-6.3389, 15.9705, 1.504]
  normal: [0.1103, -0.9928, 0.0476]
  orientation: [0.689004, 0.038174, 0.040038, 0.722643]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3902.7
  last_seen: 3902.7
  observations:
  - text: '3.404'
    confidence: 0.0
    position: [-6.3389, 15.9705, 1.504]
    normal: [0.1103, -0.9928, 0.0476]
    stamp: 3902.7
    reprojection_error_px: 0.378
- id: placard_13
  text: '3.502'
  text_confidence: 1.0
  position: [-4.9729, 7.4354, 1.5024]
  normal: [-0.4815, 0.8008, -0.3562]
  orientation: [-0.220191, 0.793474, 0.546715, -0.151715]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3968.7
  last_seen: 3968.7
  observations:
  - text: '3.502'
    confidence: 0.96
    position: [-4.9729, 7.4354, 1.5024]
    normal: [-0.4815, 0.8008, -0.3562]
    stamp: 3968.7
    reprojection_error_px: 0.226
- id: placard_14
  text: '3.422'
  text_confidence: 1.0
  position: [16.722, 15.9619, 1.5036]
  normal: [0.0153, -0.9996, 0.0232]
  orientation: [0.698827, 0.00535, 0.005475, 0.715249]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4456.5
  last_seen: 4456.5
  observations:
  - text: '3.422'
    confidence: 0.95
    position: [16.722, 15.9619, 1.5036]
    normal: [0.0153, -0.9996, 0.0232]
    stamp: 4456.5
    reprojection_error_px: 0.061
