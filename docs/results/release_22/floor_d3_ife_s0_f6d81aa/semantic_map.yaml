format_version: 1
frame_id: map
placards:
- id: placard_0
  text: 2.904A
  text_confidence: 1.0
  position: [19.6593, 32.1888, 1.5064]
  normal: [0.065, -0.9874, 0.1442]
  orientation: [0.653803, 0.021499, 0.024858, 0.755951]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 12.2
  last_seen: 12.2
  observations:
  - text: 2.904A
    confidence: 0.91
    position: [19.6593, 32.1888, 1.5064]
    normal: [0.065, -0.9874, 0.1442]
    stamp: 12.2
    reprojection_error_px: 0.234
- id: placard_1
  text: '2.903'
  text_confidence: 1.0
  position: [17.7036, 29.1174, 1.5046]
  normal: [-0.0642, 0.9979, 0.0049]
  orientation: [-0.022649, 0.704999, 0.708481, -0.02276]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 24.8
  last_seen: 24.8
  observations:
  - text: '2.903'
    confidence: 0.66
    position: [17.7036, 29.1174, 1.5046]
    normal: [-0.0642, 0.9979, 0.0049]
    stamp: 24.8
    reprojection_error_px: 1.299
- id: placard_2
  text: '2.902'
  text_confidence: 1.0
  position: [15.1671, 31.9411, 1.5046]
  normal: [0.0664, -0.9978, -0.0043]
  orientation: [0.708251, 0.023537, 0.023435, 0.705178]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 58.5
  last_seen: 58.5
  observations:
  - text: '2.902'
    confidence: 0.96
    position: [15.1671, 31.9411, 1.5046]
    normal: [0.0664, -0.9978, -0.0043]
    stamp: 58.5
    reprojection_error_px: 0.641
- id: placard_3
  text: '2.905'
  text_confidence: 1.0
  position: [27.1323, 29.7124, 1.5057]
  normal: [-0.0583, 0.9962, -0.0645]
  orientation: [-0.021304, 0.729256, 0.683617, -0.019971]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 295.6
  last_seen: 295.6
  observations:
  - text: '2.905'
    confidence: 0.96
    position: [27.1323, 29.7124, 1.5057]
    normal: [-0.0583, 0.9962, -0.0645]
    stamp: 295.6
    reprojection_error_px: 0.609
- id: placard_4
  text: '2.404'
  text_confidence: 1.0
  position: [40.8439, 53.606, 1.5064]
  normal: [-0.9975, -0.0699, 0.0134]
  orientation: [0.513711, -0.478979, -0.485421, 0.520621]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 776.2
  last_seen: 776.2
  observations:
  - text: '2.404'
    confidence: 0.96
    position: [40.8439, 53.606, 1.5064]
    normal: [-0.9975, -0.0699, 0.0134]
    stamp: 776.2
    reprojection_error_px: 1.283
- id: placard_5
  text: '2.401'
  text_confidence: 1.0
  position: [37.8201, 61.2779, 1.5046]
  normal: [0.9977, 0.067, 0.0116]
  orientation: [0.480151, 0.513458, 0.519466, 0.485769]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1082.9
  last_seen: 1082.9
  observations:
  - text: '2.401'
    confidence: 0.72
    position: [37.8201, 61.2779, 1.5046]
    normal: [0.9977, 0.067, 0.0116]
    stamp: 1082.9
    reprojection_error_px: 1.311
- id: placard_6
  text: '2.404'
  text_confidence: 1.0
  position: [40.5441, 58.7486, 1.5059]
  normal: [-0.9873, -0.0805, 0.1369]
  orientation: [0.483018, -0.44526, -0.511014, 0.554348]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1096.1
  last_seen: 1096.1
  observations:
  - text: '2.404'
    confidence: 0.95
    position: [40.5441, 58.7486, 1.5059]
    normal: [-0.9873, -0.0805, 0.1369]
    stamp: 1096.1
    reprojection_error_px: 0.186
- id: placard_7
  text: '2.402'
  text_confidence: 1.0
  position: [41.041, 50.6627, 1.5052]
  normal: [-0.9983, -0.0584, 0.0044]
  orientation: [0.513273, -0.484119, -0.486234, 0.515515]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1230.3
  last_seen: 1230.3
  observations:
  - text: '2.402'
    confidence: 0.96
    position: [41.041, 50.6627, 1.5052]
    normal: [-0.9983, -0.0584, 0.0044]
    stamp: 1230.3
    reprojection_error_px: 1.007
- id: placard_8
  text: '2.909'
  text_confidence: 1.0
  position: [45.4463, 30.9172, 1.5051]
  normal: [-0.0688, 0.9971, 0.031]
  orientation: [-0.02398, 0.695642, 0.717562, -0.024736]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1553.8
  last_seen: 1553.8
  observations:
  - text: '2.909'
    confidence: 0.96
    position: [45.4463, 30.9172, 1.5051]
    normal: [-0.0688, 0.9971, 0.031]
    stamp: 1553.8
    reprojection_error_px: 0.59
- id: placard_9
  text: '2.906'
  text_confidence: 1.0
  position: [56.2792, 34.588, 1.5046]
  normal: [0.0603, -0.9981, -0.0108]
  orientation: [0.7106, 0.021441, 0.021211, 0.70295]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1790.1
  last_seen: 1790.1
  observations:
  - text: '2.906'
    confidence: 0.96
    position: [56.2792, 34.588, 1.5046]
    normal: [0.0603, -0.9981, -0.0108]
    stamp: 1790.1
    reprojection_error_px: 0.233
- id: placard_10
  text: '2.906'
  text_confidence: 1.0
  position: [59.7711, 34.8383, 1.505]
  normal: [0.0582, -0.9974, 0.042]
  orientation: [0.691798, 0.02018, 0.021047, 0.721502]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2045.2
  last_seen: 2045.2
  observations:
  - text: '2.906'
    confidence: 0.66
    position: [59.7711, 34.8383, 1.505]
    normal: [0.0582, -0.9974, 0.042]
    stamp: 2045.2
    reprojection_error_px: 1.408
- id: placard_11
  text: '2.911'
  text_confidence: 1.0
  position: [70.2424, 32.5178, 1.5049]
  normal: [-0.0466, 0.9981, 0.0405]
  orientation: [-0.016166, 0.692439, 0.721099, -0.016835]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2075.8
  last_seen: 2075.8
  observations:
  - text: '2.911'
    confidence: 0.94
    position: [70.2424, 32.5178, 1.5049]
    normal: [-0.0466, 0.9981, 0.0405]
    stamp: 2075.8
    reprojection_error_px: 1.843
- id: placard_12
  text: '2.913'
  text_confidence: 1.0
  position: [75.3811, 32.8643, 1.5052]
  normal: [-0.0469, 0.9978, 0.0465]
  orientation: [-0.016208, 0.690288, 0.723153, -0.01698]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2217.9
  last_seen: 2217.9
  observations:
  - text: '2.913'
    confidence: 0.92
    position: [75.3811, 32.8643, 1.5052]
    normal: [-0.0469, 0.9978, 0.0465]
    stamp: 2217.9
    reprojection_error_px: 1.763
- id: placard_13
  text: '2.102'
  text_confidence: 1.0
  position: [72.2102, 55.4059, 1.5101]
  normal: [-0.9887, -0.1413, 0.0502]
  orientation: [0.520639, -0.451503, -0.474748, 0.547444]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2601.6
  last_seen: 2601.6
  observations:
  - text: '2.102'
    confidence: 0.95
    position: [72.2102, 55.4059, 1.5101]
    normal: [-0.9887, -0.1413, 0.0502]
    stamp: 2601.6
    reprojection_error_px: 0.118
- id: placard_14
  text: 2.101C
  text_confidence: 1.0
  position: [69.4653, 58.1112, 1.5047]
  normal: [0.9979, 0.065, 0.0077]
  orientation: [0.481613, 0.513997, 0.517976, 0.485342]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2615.2
  last_seen: 2615.2
  observations:
  - text: 2.101C
    confidence: 0.9
    position: [69.4653, 58.1112, 1.5047]
    normal: [0.9979, 0.065, 0.0077]
    stamp: 2615.2
    reprojection_error_px: 0.241
- id: placard_15
  text: '2.104'
  text_confidence: 1.0
  position: [69.8944, 60.3412, 1.5044]
  normal: [0.0554, -0.9975, -0.045]
  orientation: [0.722547, 0.020043, 0.019162, 0.690766]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2623.6
  last_seen: 2623.6
  observations:
  - text: '2.104'
    confidence: 0.96
    position: [69.8944, 60.3412, 1.5044]
    normal: [0.0554, -0.9975, -0.045]
    stamp: 2623.6
    reprojection_error_px: 0.073
- id: placard_16
  text: '2.908'
  text_confidence: 1.0
  position: [76.392, 35.8374, 1.5042]
  normal: [0.0698, -0.9971, -0.0311]
  orientation: [0.717586, 0.025087, 0.024318, 0.695593]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3209.4
  last_seen: 3209.4
  observations:
  - text: '2.908'
    confidence: 0.95
    position: [76.392, 35.8374, 1.5042]
    normal: [0.0698, -0.9971, -0.0311]
    stamp: 3209.4
    reprojection_error_px: 0.282
- id: placard_17
  text: '2.913'
  text_confidence: 1.0
  position: [80.0129, 33.2266, 1.5009]
  normal: [-0.0965, 0.9949, -0.0301]
  orientation: [-0.034686, 0.716814, 0.695587, -0.033659]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3358.0
  last_seen: 3358.0
  observations:
  - text: '2.913'
    confidence: 0.96
    position: [80.0129, 33.2266, 1.5009]
    normal: [-0.0965, 0.9949, -0.0301]
    stamp: 3358.0
    reprojection_error_px: 0.307
- id: placard_18
  text: '2.912'
  text_confidence: 1.0
  position: [84.5254, 34.0851, 1.4998]
  normal: [-0.997, -0.0736, 0.0231]
  orientation: [0.512081, -0.475653, -0.486748, 0.524026]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3392.5
  last_seen: 3392.5
  observations:
  - text: '2.912'
    confidence: 0.95
    position: [84.5254, 34.0851, 1.4998]
    normal: [-0.997, -0.0736, 0.0231]
    stamp: 3392.5
    reprojection_error_px: 0.721
- id: placard_19
  text: '2.101'
  text_confidence: 0.0
  position: [69.6471, 54.5601, 1.5105]
  normal: [0.8051, 0.524, -0.2778]
  orientation: [0.381033, 0.702643, 0.528248, 0.286461]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3617.9
  last_seen: 3617.9
  observations:
  - text: '2.101'
    confidence: 0.0
    position: [69.6471, 54.5601, 1.5105]
    normal: [0.8051, 0.524, -0.2778]
    stamp: 3617.9
    reprojection_error_px: 0.653
- id: placard_20
  text: '2.406'
  text_confidence: 1.0
  position: [39.6148, 63.7444, 1.5057]
  normal: [0.0492, -0.9979, 0.0413]
  orientation: [0.692153, 0.017045, 0.017764, 0.721331]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4133.6
  last_seen: 4133.6
  observations:
  - text: '2.406'
    confidence: 0.96
    position: [39.6148, 63.7444, 1.5057]
    normal: [0.0492, -0.9979, 0.0413]
    stamp: 4133.6
    reprojection_error_px: 0.665
- id: placard_21
  text: 2.907B
  text_confidence: 1.0
  position: [36.9217, 30.3163, 1.521]
  normal: [0.0424, 0.989, -0.1414]
  orientation: [0.016192, 0.755259, 0.655076, 0.014044]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4312.2
  last_seen: 4312.2
  observations:
  - text: 2.907B
    confidence: 0.91
    position: [36.9217, 30.3163, 1.521]
    normal: [0.0424, 0.989, -0.1414]
    stamp: 4312.2
    reprojection_error_px: 0.691
- id: placard_22
  text: '2.305'
  text_confidence: 1.0
  position: [19.3689, 24.255, 1.504]
  normal: [0.9985, 0.0524, -0.0175]
  orientation: [0.490957, 0.517392, 0.508432, 0.482455]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4778.0
  last_seen: 4778.0
  observations:
  - text: '2.305'
    confidence: 0.96
    position: [19.3689, 24.255, 1.504]
    normal: [0.9985, 0.0524, -0.0175]
    stamp: 4778.0
    reprojection_error_px: 0.043
- id: placard_23
  text: '2.902'
  text_confidence: 1.0
  position: [10.2805, 31.5903, 1.5042]
  normal: [0.0791, -0.996, -0.0414]
  orientation: [0.721019, 0.028584, 0.027425, 0.691782]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4970.0
  last_seen: 4970.0
  observations:
  - text: '2.902'
    confidence: 0.95
    position: [10.2805, 31.5903, 1.5042]
    normal: [0.0791, -0.996, -0.0414]
    stamp: 4970.0
    reprojection_error_px: 0.386
- id: placard_24
  text: '2.910'
  text_confidence: 1.0
  position: [8.0673, 30.993, 1.5045]
  normal: [0.9976, 0.0638, -0.0254]
  orientation: [0.489893, 0.522205, 0.509112, 0.47761]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4977.9
  last_seen: 4977.9
  observations:
  - text: '2.910'
    confidence: 0.95
    position: [8.0673, 30.993, 1.5045]
    normal: [0.9976, 0.0638, -0.0254]
    stamp: 4977.9
    reprojection_error_px: 0.262
- id: placard_25
  text: '2.901'
  text_confidence: 1.0
  position: [8.5205, 28.5497, 1.4979]
  normal: [-0.0454, 0.9772, 0.2074]
  orientation: [-0.014615, 0.629349, 0.776776, -0.018039]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4987.6
  last_seen: 4987.6
  observations:
  - text: '2.901'
    confidence: 0.96
    position: [8.5205, 28.5497, 1.4979]
    normal: [-0.0454, 0.9772, 0.2074]
    stamp: 4987.6
    reprojection_error_px: 0.164
- id: placard_26
  text: '2.303'
  text_confidence: 1.0
  position: [19.8166, 17.6743, 1.5047]
  normal: [0.9965, 0.0647, -0.0523]
  orientation: [0.496035, 0.529262, 0.50225, 0.470719]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5594.1
  last_seen: 5594.1
  observations:
  - text: '2.303'
    confidence: 0.62
    position: [19.8166, 17.6743, 1.5047]
    normal: [0.9965, 0.0647, -0.0523]
    stamp: 5594.1
    reprojection_error_px: 0.817
- id: placard_27
  text: 2.304A
  text_confidence: 1.0
  position: [21.8875, 16.0032, 1.5041]
  normal: [-0.9919, -0.0918, -0.0881]
  orientation: [0.545067, -0.496947, -0.454931, 0.498983]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5751.9
  last_seen: 5751.9
  observations:
  - text: 2.304A
    confidence: 0.92
    position: [21.8875, 16.0032, 1.5041]
    normal: [-0.9919, -0.0918, -0.0881]
    stamp: 5751.9
    reprojection_error_px: 0.422
- id: placard_28
  text: '2.302'
  text_confidence: 1.0
  position: [22.4251, 8.6356, 1.5159]
  normal: [-0.9749, 0.087, -0.2048]
  orientation: [-0.523871, 0.572675, 0.465256, -0.425606]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5903.9
  last_seen: 5903.9
  observations:
  - text: '2.302'
    confidence: 0.96
    position: [22.4251, 8.6356, 1.5159]
    normal: [-0.9749, 0.087, -0.2048]
    stamp: 5903.9
    reprojection_error_px: 1.182
- id: placard_29
  text: '2.306'
  text_confidence: 1.0
  position: [20.8909, 5.3206, 1.5039]
  normal: [-0.0762, 0.9969, -0.0219]
  orientation: [-0.027243, 0.714288, 0.698813, -0.026653]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5914.4
  last_seen: 5914.4
  observations:
  - text: '2.306'
    confidence: 0.96
    position: [20.8909, 5.3206, 1.5039]
    normal: [-0.0762, 0.9969, -0.0219]
    stamp: 5914.4
    reprojection_error_px: 0.249
- id: placard_30
  text: '2.301'
  text_confidence: 1.0
  position: [20.417, 8.0899, 1.5058]
  normal: [0.9934, 0.0779, 0.0842]
  orientation: [0.459414, 0.496832, 0.540582, 0.499869]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5948.3
  last_seen: 5948.3
  observations:
  - text: '2.301'
    confidence: 0.96
    position: [20.417, 8.0899, 1.5058]
    normal: [0.9934, 0.0779, 0.0842]
    stamp: 5948.3
    reprojection_error_px: 1.263
