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
  position: [25.6698, 7.1338, 1.5063]
  normal: [0.041, -0.9948, 0.0929]
  orientation: [0.673318, 0.013861, 0.015215, 0.739066]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2003.3
  last_seen: 2003.3
  observations:
  - text: 3.516B
    confidence: 0.91
    position: [25.6698, 7.1338, 1.5063]
    normal: [0.041, -0.9948, 0.0929]
    stamp: 2003.3
    reprojection_error_px: 0.073
- id: placard_5
  text: 3.414B
  text_confidence: 1.0
  position: [25.5758, 8.8091, 1.5026]
  normal: [-0.0114, -0.9986, 0.0525]
  orientation: [0.688273, -0.003942, -0.004155, 0.725429]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2026.0
  last_seen: 2026.0
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [25.5758, 8.8091, 1.5026]
    normal: [-0.0114, -0.9986, 0.0525]
    stamp: 2026.0
    reprojection_error_px: 0.102
- id: placard_6
  text: 3.414B
  text_confidence: 1.0
  position: [24.1758, 14.6173, 1.5066]
  normal: [0.0189, 0.9998, 0.0037]
  orientation: [0.006685, 0.705782, 0.708366, 0.006709]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2205.7
  last_seen: 2205.7
  observations:
  - text: 3.414B
    confidence: 0.1
    position: [24.1758, 14.6173, 1.5066]
    normal: [0.0189, 0.9998, 0.0037]
    stamp: 2205.7
    reprojection_error_px: 0.33
- id: placard_7
  text: '3.426'
  text_confidence: 1.0
  position: [25.468, 14.607, 1.5079]
  normal: [0.2253, 0.9651, -0.1336]
  orientation: [0.086134, 0.747931, 0.653843, 0.075299]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2336.9
  last_seen: 2336.9
  observations:
  - text: '3.426'
    confidence: 0.52
    position: [25.468, 14.607, 1.5079]
    normal: [0.2253, 0.9651, -0.1336]
    stamp: 2336.9
    reprojection_error_px: 0.329
- id: placard_8
  text: '3.428'
  text_confidence: 1.0
  position: [28.1743, 14.642, 1.5024]
  normal: [0.0059, 0.9988, 0.0479]
  orientation: [0.002035, 0.689952, 0.723849, 0.002135]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2362.6
  last_seen: 2362.6
  observations:
  - text: '3.428'
    confidence: 0.95
    position: [28.1743, 14.642, 1.5024]
    normal: [0.0059, 0.9988, 0.0479]
    stamp: 2362.6
    reprojection_error_px: 0.067
- id: placard_9
  text: '3.430'
  text_confidence: 1.0
  position: [29.4753, 15.9602, 1.5031]
  normal: [-0.006, -0.9993, 0.0374]
  orientation: [0.693749, -0.002097, -0.002177, 0.72021]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2378.6
  last_seen: 2378.6
  observations:
  - text: '3.430'
    confidence: 0.96
    position: [29.4753, 15.9602, 1.5031]
    normal: [-0.006, -0.9993, 0.0374]
    stamp: 2378.6
    reprojection_error_px: 0.107
- id: placard_10
  text: '3.432'
  text_confidence: 1.0
  position: [32.127, 15.9587, 1.5027]
  normal: [-0.013, -0.9993, 0.0362]
  orientation: [0.69418, -0.004501, -0.004667, 0.719773]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2418.4
  last_seen: 2418.4
  observations:
  - text: '3.432'
    confidence: 0.96
    position: [32.127, 15.9587, 1.5027]
    normal: [-0.013, -0.9993, 0.0362]
    stamp: 2418.4
    reprojection_error_px: 0.072
- id: placard_11
  text: 3.436A
  text_confidence: 1.0
  position: [34.7661, 14.8851, 1.5061]
  normal: [0.9987, -0.0222, 0.0453]
  orientation: [0.493936, 0.483086, 0.505494, 0.516847]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2687.0
  last_seen: 2687.0
  observations:
  - text: 3.436A
    confidence: 0.87
    position: [34.7661, 14.8851, 1.5061]
    normal: [0.9987, -0.0222, 0.0453]
    stamp: 2687.0
    reprojection_error_px: 0.277
- id: placard_12
  text: 3.516A
  text_confidence: 1.0
  position: [19.4298, 3.6762, 1.5037]
  normal: [0.8769, -0.2731, -0.3956]
  orientation: [0.672783, 0.495143, 0.325843, 0.442744]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3185.2
  last_seen: 3185.2
  observations:
  - text: 3.516A
    confidence: 0.91
    position: [19.4298, 3.6762, 1.5037]
    normal: [0.8769, -0.2731, -0.3956]
    stamp: 3185.2
    reprojection_error_px: 0.298
- id: placard_13
  text: 3.414B
  text_confidence: 1.0
  position: [17.9854, 13.2924, 1.5061]
  normal: [-0.48, -0.8336, -0.2734]
  orientation: [0.770863, -0.206089, -0.155675, 0.582292]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3328.0
  last_seen: 3328.0
  observations:
  - text: 3.414B
    confidence: 0.9
    position: [17.9854, 13.2924, 1.5061]
    normal: [-0.48, -0.8336, -0.2734]
    stamp: 3328.0
    reprojection_error_px: 0.135
- id: placard_14
  text: 3.414A
  text_confidence: 1.0
  position: [12.787, 13.2756, 1.5025]
  normal: [0.9926, -0.0978, 0.0721]
  orientation: [0.504712, 0.45741, 0.491661, 0.542504]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3358.7
  last_seen: 3358.7
  observations:
  - text: 3.414A
    confidence: 0.89
    position: [12.787, 13.2756, 1.5025]
    normal: [0.9926, -0.0978, 0.0721]
    stamp: 3358.7
    reprojection_error_px: 0.127
- id: placard_15
  text: '3.418'
  text_confidence: 1.0
  position: [8.972, 15.9595, 1.5029]
  normal: [0.0227, -0.9994, 0.0249]
  orientation: [0.698218, 0.007911, 0.00811, 0.715795]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3517.5
  last_seen: 3517.5
  observations:
  - text: '3.418'
    confidence: 0.96
    position: [8.972, 15.9595, 1.5029]
    normal: [0.0227, -0.9994, 0.0249]
    stamp: 3517.5
    reprojection_error_px: 0.125
- id: placard_16
  text: 3.414A
  text_confidence: 1.0
  position: [7.6833, 14.609, 1.5075]
  normal: [-0.5037, 0.7973, -0.3326]
  orientation: [-0.226944, 0.784079, 0.554906, -0.160612]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3542.4
  last_seen: 3542.4
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [7.6833, 14.609, 1.5075]
    normal: [-0.5037, 0.7973, -0.3326]
    stamp: 3542.4
    reprojection_error_px: 0.199
- id: placard_17
  text: '3.416'
  text_confidence: 1.0
  position: [6.5395, 15.9817, 1.5077]
  normal: [0.078, -0.9968, -0.0199]
  orientation: [0.713565, 0.027867, 0.027318, 0.699501]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3592.0
  last_seen: 3592.0
  observations:
  - text: '3.416'
    confidence: 0.96
    position: [6.5395, 15.9817, 1.5077]
    normal: [0.078, -0.9968, -0.0199]
    stamp: 3592.0
    reprojection_error_px: 0.086
- id: placard_18
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3423, 15.9806, 1.5059]
  normal: [0.0472, -0.9987, 0.0197]
  orientation: [0.699898, 0.016518, 0.016847, 0.713853]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3917.3
  last_seen: 3917.3
  observations:
  - text: '3.404'
    confidence: 0.96
    position: [-6.3423, 15.9806, 1.5059]
    normal: [0.0472, -0.9987, 0.0197]
    stamp: 3917.3
    reprojection_error_px: 0.307
- id: placard_19
  text: '3.502'
  text_confidence: 1.0
  position: [-4.9729, 7.4352, 1.5025]
  normal: [-0.4812, 0.801, -0.356]
  orientation: [-0.220026, 0.793476, 0.546804, -0.151626]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3983.3
  last_seen: 3983.3
  observations:
  - text: '3.502'
    confidence: 0.96
    position: [-4.9729, 7.4352, 1.5025]
    normal: [-0.4812, 0.801, -0.356]
    stamp: 3983.3
    reprojection_error_px: 0.222
- id: placard_20
  text: '3.422'
  text_confidence: 1.0
  position: [16.7221, 15.9618, 1.5036]
  normal: [0.0157, -0.9995, 0.0257]
  orientation: [0.697926, 0.005479, 0.005621, 0.716127]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4471.4
  last_seen: 4471.4
  observations:
  - text: '3.422'
    confidence: 0.96
    position: [16.7221, 15.9618, 1.5036]
    normal: [0.0157, -0.9995, 0.0257]
    stamp: 4471.4
    reprojection_error_px: 0.07
