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
  text: 3.516B
  text_confidence: 1.0
  position: [25.6698, 7.134, 1.5064]
  normal: [0.042, -0.9947, 0.0939]
  orientation: [0.672952, 0.014209, 0.015612, 0.739385]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2001.2
  last_seen: 2001.2
  observations:
  - text: 3.516B
    confidence: 0.92
    position: [25.6698, 7.134, 1.5064]
    normal: [0.042, -0.9947, 0.0939]
    stamp: 2001.2
    reprojection_error_px: 0.069
- id: placard_5
  text: 3.414B
  text_confidence: 1.0
  position: [25.5756, 8.8087, 1.5025]
  normal: [-0.0101, -0.9984, 0.0548]
  orientation: [0.687434, -0.003467, -0.003662, 0.726229]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2023.1
  last_seen: 2023.1
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [25.5756, 8.8087, 1.5025]
    normal: [-0.0101, -0.9984, 0.0548]
    stamp: 2023.1
    reprojection_error_px: 0.079
- id: placard_6
  text: 3.414B
  text_confidence: 1.0
  position: [24.176, 14.6309, 1.504]
  normal: [0.0004, 0.9967, 0.0806]
  orientation: [0.000129, 0.678023, 0.73504, 0.000139]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2202.7
  last_seen: 2202.7
  observations:
  - text: 3.414B
    confidence: 0.9
    position: [24.176, 14.6309, 1.504]
    normal: [0.0004, 0.9967, 0.0806]
    stamp: 2202.7
    reprojection_error_px: 0.058
- id: placard_7
  text: '3.426'
  text_confidence: 1.0
  position: [25.4681, 14.6074, 1.5079]
  normal: [0.2191, 0.9667, -0.1324]
  orientation: [0.083678, 0.747796, 0.654549, 0.073243]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2333.8
  last_seen: 2333.8
  observations:
  - text: '3.426'
    confidence: 0.64
    position: [25.4681, 14.6074, 1.5079]
    normal: [0.2191, 0.9667, -0.1324]
    stamp: 2333.8
    reprojection_error_px: 0.339
- id: placard_8
  text: '3.428'
  text_confidence: 1.0
  position: [28.1738, 14.6406, 1.5028]
  normal: [0.0063, 0.999, 0.044]
  orientation: [0.002177, 0.691388, 0.722477, 0.002274]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2359.5
  last_seen: 2359.5
  observations:
  - text: '3.428'
    confidence: 0.96
    position: [28.1738, 14.6406, 1.5028]
    normal: [0.0063, 0.999, 0.044]
    stamp: 2359.5
    reprojection_error_px: 0.061
- id: placard_9
  text: '3.430'
  text_confidence: 1.0
  position: [29.4752, 15.9567, 1.5022]
  normal: [-0.0106, -0.9987, 0.0489]
  orientation: [0.68959, -0.003658, -0.003841, 0.724181]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2375.4
  last_seen: 2375.4
  observations:
  - text: '3.430'
    confidence: 0.96
    position: [29.4752, 15.9567, 1.5022]
    normal: [-0.0106, -0.9987, 0.0489]
    stamp: 2375.4
    reprojection_error_px: 0.104
- id: placard_10
  text: '3.432'
  text_confidence: 1.0
  position: [32.1268, 15.9583, 1.5027]
  normal: [-0.0172, -0.9991, 0.0398]
  orientation: [0.692866, -0.00595, -0.006192, 0.721015]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2415.6
  last_seen: 2415.6
  observations:
  - text: '3.432'
    confidence: 0.95
    position: [32.1268, 15.9583, 1.5027]
    normal: [-0.0172, -0.9991, 0.0398]
    stamp: 2415.6
    reprojection_error_px: 0.112
- id: placard_11
  text: 3.436A
  text_confidence: 1.0
  position: [34.7654, 14.8854, 1.5063]
  normal: [0.9986, -0.0238, 0.0464]
  orientation: [0.494049, 0.482404, 0.505333, 0.517533]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2683.9
  last_seen: 2683.9
  observations:
  - text: 3.436A
    confidence: 0.86
    position: [34.7654, 14.8854, 1.5063]
    normal: [0.9986, -0.0238, 0.0464]
    stamp: 2683.9
    reprojection_error_px: 0.282
- id: placard_12
  text: 3.516A
  text_confidence: 1.0
  position: [19.4265, 3.6778, 1.5045]
  normal: [0.9965, -0.0428, 0.0723]
  orientation: [0.491794, 0.471147, 0.506546, 0.528744]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3183.8
  last_seen: 3183.8
  observations:
  - text: 3.516A
    confidence: 0.9
    position: [19.4265, 3.6778, 1.5045]
    normal: [0.9965, -0.0428, 0.0723]
    stamp: 3183.8
    reprojection_error_px: 0.204
- id: placard_13
  text: 3.414B
  text_confidence: 0.0
  position: [17.9796, 13.2851, 1.505]
  normal: [-0.5279, -0.7872, -0.3189]
  orientation: [0.776889, -0.236371, -0.169869, 0.558316]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3326.1
  last_seen: 3326.1
  observations:
  - text: 3.414B
    confidence: 0.0
    position: [17.9796, 13.2851, 1.505]
    normal: [-0.5279, -0.7872, -0.3189]
    stamp: 3326.1
    reprojection_error_px: 0.157
- id: placard_14
  text: 3.414A
  text_confidence: 1.0
  position: [12.787, 13.2756, 1.5025]
  normal: [0.9926, -0.0986, 0.0714]
  orientation: [0.505079, 0.457396, 0.491292, 0.542509]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3356.8
  last_seen: 3356.8
  observations:
  - text: 3.414A
    confidence: 0.87
    position: [12.787, 13.2756, 1.5025]
    normal: [0.9926, -0.0986, 0.0714]
    stamp: 3356.8
    reprojection_error_px: 0.118
- id: placard_15
  text: '3.418'
  text_confidence: 1.0
  position: [8.972, 15.9596, 1.503]
  normal: [0.0225, -0.9994, 0.025]
  orientation: [0.69818, 0.007871, 0.00807, 0.715833]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3513.2
  last_seen: 3513.2
  observations:
  - text: '3.418'
    confidence: 0.96
    position: [8.972, 15.9596, 1.503]
    normal: [0.0225, -0.9994, 0.025]
    stamp: 3513.2
    reprojection_error_px: 0.108
- id: placard_16
  text: 3.414A
  text_confidence: 1.0
  position: [7.6626, 14.6194, 1.5032]
  normal: [-0.0316, 0.9987, 0.0397]
  orientation: [-0.010973, 0.692834, 0.720923, -0.011418]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 3538.1
  last_seen: 4721.5
  observations:
  - text: 3.414A
    confidence: 0.88
    position: [7.6769, 14.6386, 1.5021]
    normal: [-0.0744, 0.994, 0.0805]
    stamp: 3538.1
    reprojection_error_px: 0.075
  - text: 3.414A
    confidence: 0.73
    position: [7.6454, 14.5962, 1.5045]
    normal: [0.02, 0.9998, -0.0096]
    stamp: 4721.5
    reprojection_error_px: 0.04
- id: placard_17
  text: '3.416'
  text_confidence: 1.0
  position: [6.538, 15.9784, 1.5069]
  normal: [0.0623, -0.9979, -0.0198]
  orientation: [0.713714, 0.022262, 0.021826, 0.699743]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3587.3
  last_seen: 3587.3
  observations:
  - text: '3.416'
    confidence: 0.95
    position: [6.538, 15.9784, 1.5069]
    normal: [0.0623, -0.9979, -0.0198]
    stamp: 3587.3
    reprojection_error_px: 0.125
- id: placard_18
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3408, 15.979, 1.5056]
  normal: [0.0447, -0.9989, 0.0157]
  orientation: [0.701364, 0.015676, 0.015924, 0.712453]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3912.5
  last_seen: 3912.5
  observations:
  - text: '3.404'
    confidence: 0.96
    position: [-6.3408, 15.979, 1.5056]
    normal: [0.0447, -0.9989, 0.0157]
    stamp: 3912.5
    reprojection_error_px: 0.293
- id: placard_19
  text: '3.502'
  text_confidence: 1.0
  position: [-4.973, 7.4357, 1.5024]
  normal: [-0.4819, 0.8003, -0.3567]
  orientation: [-0.220471, 0.793553, 0.546459, -0.151821]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3978.5
  last_seen: 3978.5
  observations:
  - text: '3.502'
    confidence: 0.95
    position: [-4.973, 7.4357, 1.5024]
    normal: [-0.4819, 0.8003, -0.3567]
    stamp: 3978.5
    reprojection_error_px: 0.227
- id: placard_20
  text: '3.422'
  text_confidence: 1.0
  position: [16.7218, 15.9618, 1.5036]
  normal: [0.0164, -0.9995, 0.0269]
  orientation: [0.697511, 0.005721, 0.005877, 0.716527]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4466.4
  last_seen: 4466.4
  observations:
  - text: '3.422'
    confidence: 0.95
    position: [16.7218, 15.9618, 1.5036]
    normal: [0.0164, -0.9995, 0.0269]
    stamp: 4466.4
    reprojection_error_px: 0.082
