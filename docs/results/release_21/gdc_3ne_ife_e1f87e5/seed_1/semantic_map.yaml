format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '3.508'
  text_confidence: 1.0
  position: [6.5248, 7.4429, 1.5024]
  normal: [-0.0104, 0.9993, 0.0345]
  orientation: [-0.003612, 0.694775, 0.719209, -0.003739]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 48.4
  last_seen: 48.4
  observations:
  - text: '3.508'
    confidence: 0.96
    position: [6.5248, 7.4429, 1.5024]
    normal: [-0.0104, 0.9993, 0.0345]
    stamp: 48.4
    reprojection_error_px: 0.154
- id: placard_1
  text: '3.510'
  text_confidence: 1.0
  position: [9.1258, 7.4446, 1.5018]
  normal: [-0.0005, 0.9993, 0.0378]
  orientation: [-0.000169, 0.693612, 0.720348, -0.000176]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 106.2
  last_seen: 106.2
  observations:
  - text: '3.510'
    confidence: 0.96
    position: [9.1258, 7.4446, 1.5018]
    normal: [-0.0005, 0.9993, 0.0378]
    stamp: 106.2
    reprojection_error_px: 0.192
- id: placard_2
  text: 3.414A
  text_confidence: 1.0
  position: [6.7767, 8.8076, 1.5026]
  normal: [-0.0066, -0.9996, 0.0274]
  orientation: [0.697334, -0.002306, -0.00237, 0.716739]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 157.4
  last_seen: 157.4
  observations:
  - text: 3.414A
    confidence: 0.9
    position: [6.7767, 8.8076, 1.5026]
    normal: [-0.0066, -0.9996, 0.0274]
    stamp: 157.4
    reprojection_error_px: 0.066
- id: placard_3
  text: '3.502'
  text_confidence: 1.0
  position: [-4.975, 7.443, 1.5024]
  normal: [-0.0013, 0.9994, 0.0337]
  orientation: [-0.000436, 0.695081, 0.718931, -0.000451]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 253.0
  last_seen: 253.0
  observations:
  - text: '3.502'
    confidence: 0.95
    position: [-4.975, 7.443, 1.5024]
    normal: [-0.0013, 0.9994, 0.0337]
    stamp: 253.0
    reprojection_error_px: 0.078
- id: placard_4
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3412, 15.9798, 1.5058]
  normal: [0.0175, -0.9998, 0.0044]
  orientation: [0.705516, 0.006166, 0.006193, 0.70864]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 346.8
  last_seen: 346.8
  observations:
  - text: '3.404'
    confidence: 0.96
    position: [-6.3412, 15.9798, 1.5058]
    normal: [0.0175, -0.9998, 0.0044]
    stamp: 346.8
    reprojection_error_px: 0.003
- id: placard_5
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7753, 15.9561, 1.5016]
  normal: [-0.0025, -0.9999, -0.0103]
  orientation: [0.710741, -0.000881, -0.000872, 0.703453]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 371.9
  last_seen: 371.9
  observations:
  - text: '3.402'
    confidence: 0.96
    position: [-8.7753, 15.9561, 1.5016]
    normal: [-0.0025, -0.9999, -0.0103]
    stamp: 371.9
    reprojection_error_px: 0.183
- id: placard_6
  text: '3.412'
  text_confidence: 1.0
  position: [4.3727, 14.6485, 1.5009]
  normal: [-0.0068, 0.9999, -0.0091]
  orientation: [-0.002399, 0.710319, 0.703872, -0.002377]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 554.6
  last_seen: 554.6
  observations:
  - text: '3.412'
    confidence: 0.96
    position: [4.3727, 14.6485, 1.5009]
    normal: [-0.0068, 0.9999, -0.0091]
    stamp: 554.6
    reprojection_error_px: 0.039
- id: placard_7
  text: '3.416'
  text_confidence: 1.0
  position: [6.5249, 15.9583, 1.5028]
  normal: [-0.005, -0.9995, 0.0297]
  orientation: [0.696543, -0.001729, -0.001782, 0.717511]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 575.7
  last_seen: 575.7
  observations:
  - text: '3.416'
    confidence: 0.96
    position: [6.5249, 15.9583, 1.5028]
    normal: [-0.005, -0.9995, 0.0297]
    stamp: 575.7
    reprojection_error_px: 0.065
- id: placard_8
  text: 3.414A
  text_confidence: 1.0
  position: [7.676, 14.6426, 1.5025]
  normal: [-0.0017, 0.9994, 0.0347]
  orientation: [-0.00058, 0.69472, 0.71928, -0.000601]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 679.6
  last_seen: 679.6
  observations:
  - text: 3.414A
    confidence: 0.89
    position: [7.676, 14.6426, 1.5025]
    normal: [-0.0017, 0.9994, 0.0347]
    stamp: 679.6
    reprojection_error_px: 0.064
- id: placard_9
  text: '3.418'
  text_confidence: 1.0
  position: [8.9759, 15.9586, 1.503]
  normal: [-0.0043, -0.9995, 0.0316]
  orientation: [0.69585, -0.001484, -0.001532, 0.718184]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 724.5
  last_seen: 724.5
  observations:
  - text: '3.418'
    confidence: 0.96
    position: [8.9759, 15.9586, 1.503]
    normal: [-0.0043, -0.9995, 0.0316]
    stamp: 724.5
    reprojection_error_px: 0.082
- id: placard_10
  text: '3.420'
  text_confidence: 1.0
  position: [14.2751, 15.9583, 1.5028]
  normal: [-0.0077, -0.9994, 0.0343]
  orientation: [0.694873, -0.002688, -0.002781, 0.719122]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 791.9
  last_seen: 791.9
  observations:
  - text: '3.420'
    confidence: 0.96
    position: [14.2751, 15.9583, 1.5028]
    normal: [-0.0077, -0.9994, 0.0343]
    stamp: 791.9
    reprojection_error_px: 0.098
- id: placard_11
  text: '3.422'
  text_confidence: 1.0
  position: [16.726, 15.959, 1.5029]
  normal: [0.0005, -0.9998, 0.0188]
  orientation: [0.700442, 0.000173, 0.000176, 0.713709]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 804.7
  last_seen: 804.7
  observations:
  - text: '3.422'
    confidence: 0.95
    position: [16.726, 15.959, 1.5029]
    normal: [0.0005, -0.9998, 0.0188]
    stamp: 804.7
    reprojection_error_px: 0.199
- id: placard_12
  text: 3.414B
  text_confidence: 1.0
  position: [17.9554, 13.2744, 1.5022]
  normal: [-0.9984, 0.0057, 0.0562]
  orientation: [0.48436, -0.487146, -0.515322, 0.512374]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 991.3
  last_seen: 991.3
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [17.9554, 13.2744, 1.5022]
    normal: [-0.9984, 0.0057, 0.0562]
    stamp: 991.3
    reprojection_error_px: 0.09
- id: placard_13
  text: 3.414A
  text_confidence: 1.0
  position: [12.7903, 13.2753, 1.5031]
  normal: [0.9994, -0.0059, 0.0348]
  orientation: [0.492684, 0.489767, 0.507109, 0.510129]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1005.3
  last_seen: 1005.3
  observations:
  - text: 3.414A
    confidence: 0.9
    position: [12.7903, 13.2753, 1.5031]
    normal: [0.9994, -0.0059, 0.0348]
    stamp: 1005.3
    reprojection_error_px: 0.055
- id: placard_14
  text: '3.512'
  text_confidence: 1.0
  position: [14.1748, 7.4453, 1.5016]
  normal: [0.0051, 0.9993, 0.0362]
  orientation: [0.001759, 0.694199, 0.719779, 0.001824]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1053.8
  last_seen: 1053.8
  observations:
  - text: '3.512'
    confidence: 0.96
    position: [14.1748, 7.4453, 1.5016]
    normal: [0.0051, 0.9993, 0.0362]
    stamp: 1053.8
    reprojection_error_px: 0.197
- id: placard_15
  text: 3.516A
  text_confidence: 1.0
  position: [19.4413, 3.6745, 1.5031]
  normal: [0.9997, 0.0001, 0.026]
  orientation: [0.493442, 0.493476, 0.506474, 0.506439]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1158.2
  last_seen: 1158.2
  observations:
  - text: 3.516A
    confidence: 0.92
    position: [19.4413, 3.6745, 1.5031]
    normal: [0.9997, 0.0001, 0.026]
    stamp: 1158.2
    reprojection_error_px: 0.054
- id: placard_16
  text: 3.516B
  text_confidence: 1.0
  position: [25.6736, 7.1069, 1.5022]
  normal: [0.0127, -0.9993, 0.0358]
  orientation: [0.694319, 0.004412, 0.004573, 0.719639]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1183.4
  last_seen: 1183.4
  observations:
  - text: 3.516B
    confidence: 0.91
    position: [25.6736, 7.1069, 1.5022]
    normal: [0.0127, -0.9993, 0.0358]
    stamp: 1183.4
    reprojection_error_px: 0.165
- id: placard_17
  text: 3.414B
  text_confidence: 1.0
  position: [25.568, 8.8125, 1.5045]
  normal: [0.0173, -0.9998, 0.0109]
  orientation: [0.703232, 0.006074, 0.00614, 0.710908]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1196.5
  last_seen: 1196.5
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [25.568, 8.8125, 1.5045]
    normal: [0.0173, -0.9998, 0.0109]
    stamp: 1196.5
    reprojection_error_px: 0.044
- id: placard_18
  text: '3.428'
  text_confidence: 1.0
  position: [28.1745, 14.6435, 1.5023]
  normal: [-0.0038, 0.9991, 0.0419]
  orientation: [-0.001331, 0.692143, 0.721758, -0.001388]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1278.2
  last_seen: 1278.2
  observations:
  - text: '3.428'
    confidence: 0.96
    position: [28.1745, 14.6435, 1.5023]
    normal: [-0.0038, 0.9991, 0.0419]
    stamp: 1278.2
    reprojection_error_px: 0.102
- id: placard_19
  text: '3.426'
  text_confidence: 1.0
  position: [25.4731, 14.638, 1.5039]
  normal: [-0.0061, 0.998, -0.0629]
  orientation: [-0.002242, 0.72902, 0.684486, -0.002105]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1291.1
  last_seen: 1291.1
  observations:
  - text: '3.426'
    confidence: 0.96
    position: [25.4731, 14.638, 1.5039]
    normal: [-0.0061, 0.998, -0.0629]
    stamp: 1291.1
    reprojection_error_px: 0.165
- id: placard_20
  text: '3.430'
  text_confidence: 1.0
  position: [29.4748, 15.9572, 1.5025]
  normal: [-0.0031, -0.9993, 0.0378]
  orientation: [0.693628, -0.001085, -0.001127, 0.720332]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1338.5
  last_seen: 1338.5
  observations:
  - text: '3.430'
    confidence: 0.96
    position: [29.4748, 15.9572, 1.5025]
    normal: [-0.0031, -0.9993, 0.0378]
    stamp: 1338.5
    reprojection_error_px: 0.086
- id: placard_21
  text: '3.432'
  text_confidence: 1.0
  position: [32.1256, 15.9562, 1.502]
  normal: [-0.0005, -0.9997, 0.0226]
  orientation: [0.699066, -0.000187, -0.000191, 0.715057]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1393.0
  last_seen: 1393.0
  observations:
  - text: '3.432'
    confidence: 0.96
    position: [32.1256, 15.9562, 1.502]
    normal: [-0.0005, -0.9997, 0.0226]
    stamp: 1393.0
    reprojection_error_px: 0.14
- id: placard_22
  text: 3.414B
  text_confidence: 1.0
  position: [24.1746, 14.6436, 1.5022]
  normal: [-0.0054, 0.9993, 0.0381]
  orientation: [-0.001883, 0.693488, 0.720463, -0.001956]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1494.3
  last_seen: 1494.3
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [24.1746, 14.6436, 1.5022]
    normal: [-0.0054, 0.9993, 0.0381]
    stamp: 1494.3
    reprojection_error_px: 0.343
- id: placard_23
  text: 3.436A
  text_confidence: 1.0
  position: [34.7899, 14.8729, 1.5032]
  normal: [0.9995, 0.0124, 0.0299]
  orientation: [0.489415, 0.495509, 0.510547, 0.504268]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1676.9
  last_seen: 1676.9
  observations:
  - text: 3.436A
    confidence: 0.9
    position: [34.7899, 14.8729, 1.5032]
    normal: [0.9995, 0.0124, 0.0299]
    stamp: 1676.9
    reprojection_error_px: 0.049
- id: placard_24
  text: 3.436B
  text_confidence: 1.0
  position: [37.1385, 7.6708, 1.5038]
  normal: [0.9994, 0.0243, 0.0255]
  orientation: [0.487531, 0.499554, 0.512469, 0.500136]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1789.2
  last_seen: 1789.2
  observations:
  - text: 3.436B
    confidence: 0.88
    position: [37.1385, 7.6708, 1.5038]
    normal: [0.9994, 0.0243, 0.0255]
    stamp: 1789.2
    reprojection_error_px: 0.062
