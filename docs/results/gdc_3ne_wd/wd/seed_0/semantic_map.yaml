format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '3.512'
  text_confidence: 1.0
  position: [14.1734, 7.4199, 1.5061]
  normal: [0.0209, 0.9922, 0.1231]
  orientation: [0.006964, 0.662132, 0.749313, 0.007881]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1986.3
  last_seen: 1986.3
  observations:
  - text: '3.512'
    confidence: 0.96
    position: [14.1734, 7.4199, 1.5061]
    normal: [0.0209, 0.9922, 0.1231]
    stamp: 1986.3
    reprojection_error_px: 0.342
- id: placard_1
  text: 3.414B
  text_confidence: 1.0
  position: [25.5399, 8.8599, 1.5153]
  normal: [0.0633, -0.9974, 0.033]
  orientation: [0.694995, 0.022037, 0.022776, 0.718316]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2192.1
  last_seen: 2192.1
  observations:
  - text: 3.414B
    confidence: 0.9
    position: [25.5399, 8.8599, 1.5153]
    normal: [0.0633, -0.9974, 0.033]
    stamp: 2192.1
    reprojection_error_px: 0.033
- id: placard_2
  text: 3.414A
  text_confidence: 1.0
  position: [12.7357, 13.2975, 1.512]
  normal: [0.9924, -0.1098, 0.0554]
  orientation: [0.511962, 0.458443, 0.484609, 0.541183]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2367.8
  last_seen: 2367.8
  observations:
  - text: 3.414A
    confidence: 0.89
    position: [12.7357, 13.2975, 1.512]
    normal: [0.9924, -0.1098, 0.0554]
    stamp: 2367.8
    reprojection_error_px: 0.05
- id: placard_3
  text: '3.422'
  text_confidence: 1.0
  position: [16.7253, 15.961, 1.5037]
  normal: [0.0609, -0.9867, 0.1507]
  orientation: [0.651334, 0.020091, 0.023386, 0.758164]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2458.8
  last_seen: 2458.8
  observations:
  - text: '3.422'
    confidence: 0.95
    position: [16.7253, 15.961, 1.5037]
    normal: [0.0609, -0.9867, 0.1507]
    stamp: 2458.8
    reprojection_error_px: 0.304
- id: placard_4
  text: '3.426'
  text_confidence: 0.0
  position: [25.4664, 14.6078, 1.5071]
  normal: [-0.2252, 0.9121, -0.3425]
  orientation: [-0.098899, 0.813312, 0.569169, -0.069211]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2596.1
  last_seen: 2596.1
  observations:
  - text: '3.426'
    confidence: 0.0
    position: [25.4664, 14.6078, 1.5071]
    normal: [-0.2252, 0.9121, -0.3425]
    stamp: 2596.1
    reprojection_error_px: 0.28
- id: placard_5
  text: 3.414B
  text_confidence: 1.0
  position: [24.1748, 14.627, 1.5043]
  normal: [-0.0292, 0.9883, 0.15]
  orientation: [-0.009631, 0.651839, 0.758213, -0.011203]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2605.9
  last_seen: 2605.9
  observations:
  - text: 3.414B
    confidence: 0.89
    position: [24.1748, 14.627, 1.5043]
    normal: [-0.0292, 0.9883, 0.15]
    stamp: 2605.9
    reprojection_error_px: 0.125
- id: placard_6
  text: 3.414A
  text_confidence: 0.0
  position: [7.65, 14.6151, 1.509]
  normal: [0.1603, 0.9811, 0.1082]
  orientation: [0.054015, 0.665565, 0.741943, 0.060214]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2915.4
  last_seen: 2915.4
  observations:
  - text: 3.414A
    confidence: 0.0
    position: [7.65, 14.6151, 1.509]
    normal: [0.1603, 0.9811, 0.1082]
    stamp: 2915.4
    reprojection_error_px: 0.158
- id: placard_7
  text: '3.412'
  text_confidence: 1.0
  position: [4.3428, 14.6203, 1.5084]
  normal: [0.0269, 0.9996, 0.0055]
  orientation: [0.009502, 0.705098, 0.708982, 0.009554]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3091.1
  last_seen: 3091.1
  observations:
  - text: '3.412'
    confidence: 0.95
    position: [4.3428, 14.6203, 1.5084]
    normal: [0.0269, 0.9996, 0.0055]
    stamp: 3091.1
    reprojection_error_px: 0.011
- id: placard_8
  text: '3.416'
  text_confidence: 0.0
  position: [6.529, 15.929, 1.4964]
  normal: [0.0539, -0.9752, 0.2145]
  orientation: [0.62645, 0.017289, 0.021499, 0.778973]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3139.7
  last_seen: 3139.7
  observations:
  - text: '3.416'
    confidence: 0.0
    position: [6.529, 15.929, 1.4964]
    normal: [0.0539, -0.9752, 0.2145]
    stamp: 3139.7
    reprojection_error_px: 0.135
- id: placard_9
  text: 3.414A
  text_confidence: 1.0
  position: [6.7706, 8.8288, 1.5078]
  normal: [0.0515, -0.9924, 0.1114]
  orientation: [0.666344, 0.017264, 0.019307, 0.745194]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3299.2
  last_seen: 3299.2
  observations:
  - text: 3.414A
    confidence: 0.9
    position: [6.7706, 8.8288, 1.5078]
    normal: [0.0515, -0.9924, 0.1114]
    stamp: 3299.2
    reprojection_error_px: 0.132
- id: placard_10
  text: '3.508'
  text_confidence: 1.0
  position: [6.523, 7.4282, 1.5066]
  normal: [0.0178, 0.9915, 0.1293]
  orientation: [0.00592, 0.659797, 0.751391, 0.006742]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3307.4
  last_seen: 3307.4
  observations:
  - text: '3.508'
    confidence: 0.96
    position: [6.523, 7.4282, 1.5066]
    normal: [0.0178, 0.9915, 0.1293]
    stamp: 3307.4
    reprojection_error_px: 0.194
- id: placard_11
  text: '3.510'
  text_confidence: 1.0
  position: [9.123, 7.4259, 1.5069]
  normal: [0.0342, 0.9913, 0.1272]
  orientation: [0.011386, 0.660513, 0.750617, 0.01294]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3668.9
  last_seen: 3668.9
  observations:
  - text: '3.510'
    confidence: 0.96
    position: [9.123, 7.4259, 1.5069]
    normal: [0.0342, 0.9913, 0.1272]
    stamp: 3668.9
    reprojection_error_px: 0.168
- id: placard_12
  text: 3.516A
  text_confidence: 1.0
  position: [19.4074, 3.6822, 1.5078]
  normal: [0.9914, -0.0677, 0.1116]
  orientation: [0.487068, 0.454948, 0.508886, 0.544814]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3927.6
  last_seen: 3927.6
  observations:
  - text: 3.516A
    confidence: 0.91
    position: [19.4074, 3.6822, 1.5078]
    normal: [0.9914, -0.0677, 0.1116]
    stamp: 3927.6
    reprojection_error_px: 0.081
- id: placard_13
  text: '3.432'
  text_confidence: 1.0
  position: [32.0971, 16.0019, 1.5153]
  normal: [0.0786, -0.9958, 0.0478]
  orientation: [0.689468, 0.027154, 0.028484, 0.723246]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4236.2
  last_seen: 4236.2
  observations:
  - text: '3.432'
    confidence: 0.96
    position: [32.0971, 16.0019, 1.5153]
    normal: [0.0786, -0.9958, 0.0478]
    stamp: 4236.2
    reprojection_error_px: 0.094
- id: placard_14
  text: '3.430'
  text_confidence: 1.0
  position: [29.4957, 16.0111, 1.5164]
  normal: [-0.0419, -0.9984, 0.0374]
  orientation: [0.693612, -0.014533, -0.015086, 0.720044]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4273.7
  last_seen: 4273.7
  observations:
  - text: '3.430'
    confidence: 0.96
    position: [29.4957, 16.0111, 1.5164]
    normal: [-0.0419, -0.9984, 0.0374]
    stamp: 4273.7
    reprojection_error_px: 0.047
- id: placard_15
  text: '3.428'
  text_confidence: 1.0
  position: [28.1841, 14.6147, 1.5104]
  normal: [-0.0695, 0.9928, 0.098]
  orientation: [-0.023456, 0.671155, 0.740494, -0.025879]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4289.3
  last_seen: 4289.3
  observations:
  - text: '3.428'
    confidence: 0.94
    position: [28.1841, 14.6147, 1.5104]
    normal: [-0.0695, 0.9928, 0.098]
    stamp: 4289.3
    reprojection_error_px: 0.15
- id: placard_16
  text: 3.436A
  text_confidence: 1.0
  position: [34.7612, 14.8823, 1.5069]
  normal: [0.9833, -0.1151, 0.1407]
  orientation: [0.489692, 0.435735, 0.502023, 0.564189]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4732.1
  last_seen: 4732.1
  observations:
  - text: 3.436A
    confidence: 0.91
    position: [34.7612, 14.8823, 1.5069]
    normal: [0.9833, -0.1151, 0.1407]
    stamp: 4732.1
    reprojection_error_px: 0.077
- id: placard_17
  text: '3.404'
  text_confidence: 0.0
  position: [-6.3506, 16.0478, 1.5175]
  normal: [-0.151, -0.9878, -0.0369]
  orientation: [0.717975, -0.054563, -0.052584, 0.691932]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4956.1
  last_seen: 4956.1
  observations:
  - text: '3.404'
    confidence: 0.0
    position: [-6.3506, 16.0478, 1.5175]
    normal: [-0.151, -0.9878, -0.0369]
    stamp: 4956.1
    reprojection_error_px: 0.108
- id: placard_18
  text: '3.502'
  text_confidence: 0.0
  position: [-4.9763, 7.4692, 1.4966]
  normal: [-0.1214, 0.9648, 0.2333]
  orientation: [-0.038713, 0.61793, 0.783743, -0.049102]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5141.2
  last_seen: 5141.2
  observations:
  - text: '3.502'
    confidence: 0.0
    position: [-4.9763, 7.4692, 1.4966]
    normal: [-0.1214, 0.9648, 0.2333]
    stamp: 5141.2
    reprojection_error_px: 0.176
