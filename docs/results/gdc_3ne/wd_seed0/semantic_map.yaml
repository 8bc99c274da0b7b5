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
  text: '3.412'
  text_confidence: 1.0
  position: [4.3391, 14.6189, 1.5087]
  normal: [0.0067, 1.0, 0.0013]
  orientation: [0.002372, 0.706628, 0.707577, 0.002375]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3087.9
  last_seen: 3087.9
  observations:
  - text: '3.412'
    confidence: 0.95
    position: [4.3391, 14.6189, 1.5087]
    normal: [0.0067, 1.0, 0.0013]
    stamp: 3087.9
    reprojection_error_px: 0.014
- id: placard_7
  text: '5.410'
  text_confidence: 0.0
  position: [6.5284, 15.9134, 1.4854]
  normal: [0.0673, -0.7157, 0.6951]
  orientation: [0.389993, 0.018308, 0.043172, 0.919623]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3136.7
  last_seen: 3136.7
  observations:
  - text: '5.410'
    confidence: 0.0
    position: [6.5284, 15.9134, 1.4854]
    normal: [0.0673, -0.7157, 0.6951]
    stamp: 3136.7
    reprojection_error_px: 0.852
- id: placard_8
  text: 3.414A
  text_confidence: 1.0
  position: [6.7706, 8.8288, 1.5078]
  normal: [0.0515, -0.9925, 0.1109]
  orientation: [0.666528, 0.017296, 0.019333, 0.745029]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3294.5
  last_seen: 3294.5
  observations:
  - text: 3.414A
    confidence: 0.87
    position: [6.7706, 8.8288, 1.5078]
    normal: [0.0515, -0.9925, 0.1109]
    stamp: 3294.5
    reprojection_error_px: 0.129
- id: placard_9
  text: '3.508'
  text_confidence: 1.0
  position: [6.523, 7.4279, 1.5067]
  normal: [0.0189, 0.9912, 0.1311]
  orientation: [0.006281, 0.659098, 0.751997, 0.007166]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3302.7
  last_seen: 3302.7
  observations:
  - text: '3.508'
    confidence: 0.96
    position: [6.523, 7.4279, 1.5067]
    normal: [0.0189, 0.9912, 0.1311]
    stamp: 3302.7
    reprojection_error_px: 0.202
- id: placard_10
  text: '3.510'
  text_confidence: 1.0
  position: [9.123, 7.4263, 1.507]
  normal: [0.0365, 0.9907, 0.1309]
  orientation: [0.01215, 0.659077, 0.751849, 0.01386]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3662.3
  last_seen: 3662.3
  observations:
  - text: '3.510'
    confidence: 0.96
    position: [9.123, 7.4263, 1.507]
    normal: [0.0365, 0.9907, 0.1309]
    stamp: 3662.3
    reprojection_error_px: 0.192
- id: placard_11
  text: 3.516A
  text_confidence: 1.0
  position: [19.4073, 3.6823, 1.5079]
  normal: [0.9915, -0.0675, 0.1114]
  orientation: [0.487078, 0.45504, 0.508892, 0.544722]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3920.9
  last_seen: 3920.9
  observations:
  - text: 3.516A
    confidence: 0.9
    position: [19.4073, 3.6823, 1.5079]
    normal: [0.9915, -0.0675, 0.1114]
    stamp: 3920.9
    reprojection_error_px: 0.076
- id: placard_12
  text: '3.432'
  text_confidence: 1.0
  position: [32.0919, 16.0076, 1.5169]
  normal: [0.0509, -0.9983, 0.0293]
  orientation: [0.69645, 0.017753, 0.018281, 0.717153]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4229.6
  last_seen: 4229.6
  observations:
  - text: '3.432'
    confidence: 0.96
    position: [32.0919, 16.0076, 1.5169]
    normal: [0.0509, -0.9983, 0.0293]
    stamp: 4229.6
    reprojection_error_px: 0.054
- id: placard_13
  text: '3.430'
  text_confidence: 1.0
  position: [29.4959, 16.0117, 1.5165]
  normal: [-0.0439, -0.9984, 0.0369]
  orientation: [0.693758, -0.015233, -0.015807, 0.719874]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4267.1
  last_seen: 4267.1
  observations:
  - text: '3.430'
    confidence: 0.96
    position: [29.4959, 16.0117, 1.5165]
    normal: [-0.0439, -0.9984, 0.0369]
    stamp: 4267.1
    reprojection_error_px: 0.043
- id: placard_14
  text: '3.428'
  text_confidence: 1.0
  position: [28.184, 14.615, 1.5103]
  normal: [-0.0683, 0.9929, 0.0971]
  orientation: [-0.023058, 0.671488, 0.74022, -0.025418]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4282.7
  last_seen: 4282.7
  observations:
  - text: '3.428'
    confidence: 0.95
    position: [28.184, 14.615, 1.5103]
    normal: [-0.0683, 0.9929, 0.0971]
    stamp: 4282.7
    reprojection_error_px: 0.148
- id: placard_15
  text: '3.436'
  text_confidence: 1.0
  position: [37.1148, 7.6007, 1.5123]
  normal: [0.9938, -0.1099, -0.0192]
  orientation: [0.531796, 0.476217, 0.46717, 0.521693]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4538.6
  last_seen: 4538.6
  observations:
  - text: '3.436'
    confidence: 0.95
    position: [37.1148, 7.6007, 1.5123]
    normal: [0.9938, -0.1099, -0.0192]
    stamp: 4538.6
    reprojection_error_px: 0.135
- id: placard_16
  text: 3.436A
  text_confidence: 1.0
  position: [34.7535, 14.8837, 1.5082]
  normal: [0.9864, -0.1106, 0.1215]
  orientation: [0.494062, 0.441774, 0.499136, 0.558213]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4726.1
  last_seen: 4726.1
  observations:
  - text: 3.436A
    confidence: 0.91
    position: [34.7535, 14.8837, 1.5082]
    normal: [0.9864, -0.1106, 0.1215]
    stamp: 4726.1
    reprojection_error_px: 0.065
- id: placard_17
  text: '3.404'
  text_confidence: 0.0
  position: [-6.3511, 16.0493, 1.5178]
  normal: [-0.149, -0.9881, -0.0378]
  orientation: [0.718344, -0.05385, -0.05185, 0.69166]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4948.1
  last_seen: 4948.1
  observations:
  - text: '3.404'
    confidence: 0.0
    position: [-6.3511, 16.0493, 1.5178]
    normal: [-0.149, -0.9881, -0.0378]
    stamp: 4948.1
    reprojection_error_px: 0.127
- id: placard_18
  text: '3.502'
  text_confidence: 1.0
  position: [-4.9658, 7.4065, 1.5083]
  normal: [-0.0861, 0.9913, 0.0999]
  orientation: [-0.029061, 0.670219, 0.740898, -0.032126]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5131.5
  last_seen: 5131.5
  observations:
  - text: '3.502'
    confidence: 0.95
    position: [-4.9658, 7.4065, 1.5083]
    normal: [-0.0861, 0.9913, 0.0999]
    stamp: 5131.5
    reprojection_error_px: 0.217
