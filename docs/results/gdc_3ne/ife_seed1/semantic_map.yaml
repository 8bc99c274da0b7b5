format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '3.508'
  text_confidence: 1.0
  position: [6.5249, 7.4449, 1.5018]
  normal: [-0.0045, 0.9992, 0.0395]
  orientation: [-0.001564, 0.693006, 0.720928, -0.001627]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 48.3
  last_seen: 48.3
  observations:
  - text: '3.508'
    confidence: 0.96
    position: [6.5249, 7.4449, 1.5018]
    normal: [-0.0045, 0.9992, 0.0395]
    stamp: 48.3
    reprojection_error_px: 0.129
- id: placard_1
  text: '3.510'
  text_confidence: 1.0
  position: [9.1261, 7.4415, 1.5028]
  normal: [-0.0011, 0.9998, 0.0213]
  orientation: [-0.000399, 0.699541, 0.714593, -0.000408]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 87.4
  last_seen: 87.4
  observations:
  - text: '3.510'
    confidence: 0.96
    position: [9.1261, 7.4415, 1.5028]
    normal: [-0.0011, 0.9998, 0.0213]
    stamp: 87.4
    reprojection_error_px: 0.039
- id: placard_2
  text: 3.414A
  text_confidence: 1.0
  position: [6.7751, 8.8096, 1.5032]
  normal: [0.0041, -0.9996, 0.0292]
  orientation: [0.696698, 0.001421, 0.001463, 0.717362]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 99.5
  last_seen: 99.5
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [6.7751, 8.8096, 1.5032]
    normal: [0.0041, -0.9996, 0.0292]
    stamp: 99.5
    reprojection_error_px: 0.09
- id: placard_3
  text: '3.512'
  text_confidence: 1.0
  position: [14.1772, 7.4394, 1.5036]
  normal: [-0.0124, 0.9998, 0.0168]
  orientation: [-0.004358, 0.701119, 0.713017, -0.004432]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 120.7
  last_seen: 120.7
  observations:
  - text: '3.512'
    confidence: 0.96
    position: [14.1772, 7.4394, 1.5036]
    normal: [-0.0124, 0.9998, 0.0168]
    stamp: 120.7
    reprojection_error_px: 0.037
- id: placard_4
  text: 3.516A
  text_confidence: 1.0
  position: [19.442, 3.675, 1.5028]
  normal: [0.9995, -0.0036, 0.0313]
  orientation: [0.492999, 0.491205, 0.506848, 0.5087]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 227.1
  last_seen: 227.1
  observations:
  - text: 3.516A
    confidence: 0.91
    position: [19.442, 3.675, 1.5028]
    normal: [0.9995, -0.0036, 0.0313]
    stamp: 227.1
    reprojection_error_px: 0.061
- id: placard_5
  text: 3.516B
  text_confidence: 1.0
  position: [25.6726, 7.1074, 1.5025]
  normal: [0.0203, -0.9992, 0.0358]
  orientation: [0.694313, 0.007046, 0.007302, 0.719602]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 251.9
  last_seen: 251.9
  observations:
  - text: 3.516B
    confidence: 0.92
    position: [25.6726, 7.1074, 1.5025]
    normal: [0.0203, -0.9992, 0.0358]
    stamp: 251.9
    reprojection_error_px: 0.065
- id: placard_6
  text: 3.414B
  text_confidence: 1.0
  position: [25.5687, 8.8109, 1.5038]
  normal: [0.0281, -0.9994, 0.0188]
  orientation: [0.700351, 0.009849, 0.010037, 0.713661]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 264.5
  last_seen: 264.5
  observations:
  - text: 3.414B
    confidence: 0.88
    position: [25.5687, 8.8109, 1.5038]
    normal: [0.0281, -0.9994, 0.0188]
    stamp: 264.5
    reprojection_error_px: 0.091
- id: placard_7
  text: 3.436A
  text_confidence: 1.0
  position: [34.792, 14.8751, 1.5024]
  normal: [0.9997, 0.0242, -0.0053]
  orientation: [0.495224, 0.507336, 0.504667, 0.492619]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 474.0
  last_seen: 474.0
  observations:
  - text: 3.436A
    confidence: 0.91
    position: [34.792, 14.8751, 1.5024]
    normal: [0.9997, 0.0242, -0.0053]
    stamp: 474.0
    reprojection_error_px: 0.433
- id: placard_8
  text: '3.432'
  text_confidence: 1.0
  position: [32.1251, 15.9574, 1.5026]
  normal: [0.0035, -0.9993, 0.0368]
  orientation: [0.693988, 0.00121, 0.001256, 0.719984]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 490.0
  last_seen: 490.0
  observations:
  - text: '3.432'
    confidence: 0.96
    position: [32.1251, 15.9574, 1.5026]
    normal: [0.0035, -0.9993, 0.0368]
    stamp: 490.0
    reprojection_error_px: 0.116
- id: placard_9
  text: '3.430'
  text_confidence: 1.0
  position: [29.4851, 15.9766, 1.5041]
  normal: [0.0335, -0.9994, 0.0051]
  orientation: [0.705212, 0.011826, 0.011886, 0.708798]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 532.4
  last_seen: 720.1
  observations:
  - text: '3.430'
    confidence: 0.96
    position: [29.4741, 15.9555, 1.5018]
    normal: [-0.0002, -0.9997, 0.0258]
    stamp: 532.4
    reprojection_error_px: 0.112
  - text: '3.430'
    confidence: 0.96
    position: [29.496, 15.9976, 1.5063]
    normal: [0.0672, -0.9976, -0.0157]
    stamp: 720.1
    reprojection_error_px: 0.042
- id: placard_10
  text: '3.426'
  text_confidence: 1.0
  position: [25.4734, 14.6397, 1.5034]
  normal: [-0.0051, 0.9998, 0.0185]
  orientation: [-0.001796, 0.700522, 0.713626, -0.00183]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 548.1
  last_seen: 548.1
  observations:
  - text: '3.426'
    confidence: 0.95
    position: [25.4734, 14.6397, 1.5034]
    normal: [-0.0051, 0.9998, 0.0185]
    stamp: 548.1
    reprojection_error_px: 0.179
- id: placard_11
  text: 3.414B
  text_confidence: 1.0
  position: [24.1744, 14.6435, 1.5023]
  normal: [0.005, 0.9991, 0.041]
  orientation: [0.001739, 0.692442, 0.721469, 0.001812]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 558.1
  last_seen: 558.1
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [24.1744, 14.6435, 1.5023]
    normal: [0.005, 0.9991, 0.041]
    stamp: 558.1
    reprojection_error_px: 0.122
- id: placard_12
  text: '3.428'
  text_confidence: 1.0
  position: [28.175, 14.6442, 1.502]
  normal: [-0.0034, 0.9991, 0.0426]
  orientation: [-0.001161, 0.691898, 0.721993, -0.001211]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 618.8
  last_seen: 618.8
  observations:
  - text: '3.428'
    confidence: 0.96
    position: [28.175, 14.6442, 1.502]
    normal: [-0.0034, 0.9991, 0.0426]
    stamp: 618.8
    reprojection_error_px: 0.127
- id: placard_13
  text: '3.422'
  text_confidence: 1.0
  position: [16.7252, 15.9554, 1.5018]
  normal: [0.0115, -0.9992, 0.0375]
  orientation: [0.6937, 0.003989, 0.004142, 0.720242]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 939.9
  last_seen: 939.9
  observations:
  - text: '3.422'
    confidence: 0.95
    position: [16.7252, 15.9554, 1.5018]
    normal: [0.0115, -0.9992, 0.0375]
    stamp: 939.9
    reprojection_error_px: 0.204
- id: placard_14
  text: '3.420'
  text_confidence: 1.0
  position: [14.2733, 15.9575, 1.5025]
  normal: [0.0146, -0.9996, 0.0261]
  orientation: [0.697805, 0.005091, 0.005226, 0.71625]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 973.3
  last_seen: 973.3
  observations:
  - text: '3.420'
    confidence: 0.95
    position: [14.2733, 15.9575, 1.5025]
    normal: [0.0146, -0.9996, 0.0261]
    stamp: 973.3
    reprojection_error_px: 0.098
- id: placard_15
  text: '3.418'
  text_confidence: 1.0
  position: [8.973, 15.9594, 1.5032]
  normal: [0.0155, -0.9996, 0.0221]
  orientation: [0.699211, 0.005413, 0.005534, 0.714873]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1021.3
  last_seen: 1021.3
  observations:
  - text: '3.418'
    confidence: 0.96
    position: [8.973, 15.9594, 1.5032]
    normal: [0.0155, -0.9996, 0.0221]
    stamp: 1021.3
    reprojection_error_px: 0.064
- id: placard_16
  text: 3.414A
  text_confidence: 1.0
  position: [7.6762, 14.644, 1.5022]
  normal: [-0.0085, 0.9991, 0.0405]
  orientation: [-0.002962, 0.692637, 0.721274, -0.003084]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1084.9
  last_seen: 1084.9
  observations:
  - text: 3.414A
    confidence: 0.9
    position: [7.6762, 14.644, 1.5022]
    normal: [-0.0085, 0.9991, 0.0405]
    stamp: 1084.9
    reprojection_error_px: 0.212
- id: placard_17
  text: '3.412'
  text_confidence: 1.0
  position: [4.3733, 14.6397, 1.5034]
  normal: [0.0005, 0.9999, 0.0156]
  orientation: [0.000167, 0.701575, 0.712596, 0.000169]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1098.9
  last_seen: 1098.9
  observations:
  - text: '3.412'
    confidence: 0.95
    position: [4.3733, 14.6397, 1.5034]
    normal: [0.0005, 0.9999, 0.0156]
    stamp: 1098.9
    reprojection_error_px: 0.487
- id: placard_18
  text: '3.416'
  text_confidence: 1.0
  position: [6.5244, 15.9552, 1.5019]
  normal: [0.0045, -0.9994, 0.0354]
  orientation: [0.694491, 0.001564, 0.00162, 0.719498]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1138.8
  last_seen: 1138.8
  observations:
  - text: '3.416'
    confidence: 0.96
    position: [6.5244, 15.9552, 1.5019]
    normal: [0.0045, -0.9994, 0.0354]
    stamp: 1138.8
    reprojection_error_px: 0.187
- id: placard_19
  text: 3.414B
  text_confidence: 1.0
  position: [17.9538, 13.2746, 1.5013]
  normal: [-0.9984, -0.0055, 0.0555]
  orientation: [0.487247, -0.484578, -0.512287, 0.515108]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1338.1
  last_seen: 1338.1
  observations:
  - text: 3.414B
    confidence: 0.89
    position: [17.9538, 13.2746, 1.5013]
    normal: [-0.9984, -0.0055, 0.0555]
    stamp: 1338.1
    reprojection_error_px: 0.099
- id: placard_20
  text: 3.414A
  text_confidence: 1.0
  position: [12.7895, 13.2701, 1.5037]
  normal: [0.9995, 0.0249, 0.0198]
  orientation: [0.488822, 0.501149, 0.511175, 0.498601]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1400.0
  last_seen: 1400.0
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [12.7895, 13.2701, 1.5037]
    normal: [0.9995, 0.0249, 0.0198]
    stamp: 1400.0
    reprojection_error_px: 0.064
- id: placard_21
  text: '3.502'
  text_confidence: 1.0
  position: [-4.975, 7.4425, 1.5024]
  normal: [-0.0012, 0.9997, 0.0242]
  orientation: [-0.000406, 0.698493, 0.715617, -0.000416]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1501.1
  last_seen: 1501.1
  observations:
  - text: '3.502'
    confidence: 0.96
    position: [-4.975, 7.4425, 1.5024]
    normal: [-0.0012, 0.9997, 0.0242]
    stamp: 1501.1
    reprojection_error_px: 0.217
- id: placard_22
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7758, 15.9582, 1.5028]
  normal: [0.0051, -0.9996, 0.0271]
  orientation: [0.697452, 0.001788, 0.001837, 0.716627]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1553.3
  last_seen: 1553.3
  observations:
  - text: '3.402'
    confidence: 0.96
    position: [-8.7758, 15.9582, 1.5028]
    normal: [0.0051, -0.9996, 0.0271]
    stamp: 1553.3
    reprojection_error_px: 0.096
- id: placard_23
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3241, 15.9574, 1.5026]
  normal: [-0.0026, -0.9992, 0.0389]
  orientation: [0.693203, -0.000886, -0.000922, 0.720741]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1566.0
  last_seen: 1566.0
  observations:
  - text: '3.404'
    confidence: 0.95
    position: [-6.3241, 15.9574, 1.5026]
    normal: [-0.0026, -0.9992, 0.0389]
    stamp: 1566.0
    reprojection_error_px: 0.113
