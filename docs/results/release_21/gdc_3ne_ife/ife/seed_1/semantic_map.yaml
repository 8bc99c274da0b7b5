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
  position: [4.3704, 14.6384, 1.504]
  normal: [0.0126, 0.9998, 0.0154]
  orientation: [0.004431, 0.701636, 0.712508, 0.0045]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 554.5
  last_seen: 554.5
  observations:
  - text: '3.412'
    confidence: 0.94
    position: [4.3704, 14.6384, 1.504]
    normal: [0.0126, 0.9998, 0.0154]
    stamp: 554.5
    reprojection_error_px: 0.043
- id: placard_7
  text: '3.416'
  text_confidence: 1.0
  position: [6.5249, 15.9587, 1.5029]
  normal: [-0.0054, -0.9997, 0.0251]
  orientation: [0.698186, -0.001881, -0.001929, 0.715911]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 587.7
  last_seen: 587.7
  observations:
  - text: '3.416'
    confidence: 0.96
    position: [6.5249, 15.9587, 1.5029]
    normal: [-0.0054, -0.9997, 0.0251]
    stamp: 587.7
    reprojection_error_px: 0.125
- id: placard_8
  text: '3.418'
  text_confidence: 1.0
  position: [8.9726, 15.9592, 1.5034]
  normal: [0.0143, -0.9997, 0.019]
  orientation: [0.700333, 0.005013, 0.00511, 0.713781]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 611.9
  last_seen: 611.9
  observations:
  - text: '3.418'
    confidence: 0.95
    position: [8.9726, 15.9592, 1.5034]
    normal: [0.0143, -0.9997, 0.019]
    stamp: 611.9
    reprojection_error_px: 0.044
- id: placard_9
  text: 3.414A
  text_confidence: 1.0
  position: [7.676, 14.6436, 1.5022]
  normal: [-0.0088, 0.9992, 0.0402]
  orientation: [-0.003051, 0.692743, 0.721171, -0.003176]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 662.4
  last_seen: 662.4
  observations:
  - text: 3.414A
    confidence: 0.9
    position: [7.676, 14.6436, 1.5022]
    normal: [-0.0088, 0.9992, 0.0402]
    stamp: 662.4
    reprojection_error_px: 0.082
- id: placard_10
  text: '3.420'
  text_confidence: 1.0
  position: [14.2745, 15.9579, 1.5029]
  normal: [0.0192, -0.9985, 0.0512]
  orientation: [0.688733, 0.006622, 0.00697, 0.724951]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 883.8
  last_seen: 883.8
  observations:
  - text: '3.420'
    confidence: 0.96
    position: [14.2745, 15.9579, 1.5029]
    normal: [0.0192, -0.9985, 0.0512]
    stamp: 883.8
    reprojection_error_px: 0.252
- id: placard_11
  text: '3.422'
  text_confidence: 1.0
  position: [16.726, 15.9586, 1.5028]
  normal: [-0.0028, -0.9998, 0.0222]
  orientation: [0.699228, -0.000979, -0.001001, 0.714897]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 896.5
  last_seen: 896.5
  observations:
  - text: '3.422'
    confidence: 0.95
    position: [16.726, 15.9586, 1.5028]
    normal: [-0.0028, -0.9998, 0.0222]
    stamp: 896.5
    reprojection_error_px: 0.189
- id: placard_12
  text: '3.512'
  text_confidence: 1.0
  position: [14.1748, 7.4413, 1.5028]
  normal: [-0.0029, 0.9996, 0.0265]
  orientation: [-0.001016, 0.697665, 0.716423, -0.001043]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1069.0
  last_seen: 1069.0
  observations:
  - text: '3.512'
    confidence: 0.96
    position: [14.1748, 7.4413, 1.5028]
    normal: [-0.0029, 0.9996, 0.0265]
    stamp: 1069.0
    reprojection_error_px: 0.063
- id: placard_13
  text: 3.516A
  text_confidence: 1.0
  position: [19.4432, 3.6748, 1.5024]
  normal: [0.9993, -0.0077, 0.0375]
  orientation: [0.49243, 0.488647, 0.507315, 0.511242]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1173.8
  last_seen: 1173.8
  observations:
  - text: 3.516A
    confidence: 0.92
    position: [19.4432, 3.6748, 1.5024]
    normal: [0.9993, -0.0077, 0.0375]
    stamp: 1173.8
    reprojection_error_px: 0.115
- id: placard_14
  text: 3.516B
  text_confidence: 1.0
  position: [25.6746, 7.1081, 1.5026]
  normal: [-0.0078, -0.9996, 0.0289]
  orientation: [0.69681, -0.00273, -0.00281, 0.717245]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1217.8
  last_seen: 1217.8
  observations:
  - text: 3.516B
    confidence: 0.92
    position: [25.6746, 7.1081, 1.5026]
    normal: [-0.0078, -0.9996, 0.0289]
    stamp: 1217.8
    reprojection_error_px: 0.05
- id: placard_15
  text: 3.414B
  text_confidence: 1.0
  position: [25.5672, 8.8132, 1.5047]
  normal: [0.0112, -0.9999, 0.0072]
  orientation: [0.704542, 0.003945, 0.003974, 0.70964]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1230.3
  last_seen: 1230.3
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [25.5672, 8.8132, 1.5047]
    normal: [0.0112, -0.9999, 0.0072]
    stamp: 1230.3
    reprojection_error_px: 0.028
- id: placard_16
  text: 3.436B
  text_confidence: 1.0
  position: [37.1401, 7.6722, 1.5033]
  normal: [0.9993, 0.0225, 0.0305]
  orientation: [0.486764, 0.497826, 0.513228, 0.501824]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1320.3
  last_seen: 1320.3
  observations:
  - text: 3.436B
    confidence: 0.91
    position: [37.1401, 7.6722, 1.5033]
    normal: [0.9993, 0.0225, 0.0305]
    stamp: 1320.3
    reprojection_error_px: 0.057
- id: placard_17
  text: '3.432'
  text_confidence: 1.0
  position: [32.1221, 15.9596, 1.5033]
  normal: [0.017, -0.9997, 0.0175]
  orientation: [0.700862, 0.005956, 0.006062, 0.713246]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1511.9
  last_seen: 1511.9
  observations:
  - text: '3.432'
    confidence: 0.96
    position: [32.1221, 15.9596, 1.5033]
    normal: [0.017, -0.9997, 0.0175]
    stamp: 1511.9
    reprojection_error_px: 0.046
- id: placard_18
  text: '3.430'
  text_confidence: 1.0
  position: [29.4743, 15.9583, 1.5027]
  normal: [0.0023, -0.9994, 0.0338]
  orientation: [0.695038, 0.000798, 0.000826, 0.718972]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1525.5
  last_seen: 1525.5
  observations:
  - text: '3.430'
    confidence: 0.95
    position: [29.4743, 15.9583, 1.5027]
    normal: [0.0023, -0.9994, 0.0338]
    stamp: 1525.5
    reprojection_error_px: 0.092
- id: placard_19
  text: '3.428'
  text_confidence: 1.0
  position: [28.1738, 14.6426, 1.5026]
  normal: [0.0075, 0.9995, 0.0299]
  orientation: [0.002604, 0.696441, 0.717604, 0.002683]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1536.1
  last_seen: 1536.1
  observations:
  - text: '3.428'
    confidence: 0.95
    position: [28.1738, 14.6426, 1.5026]
    normal: [0.0075, 0.9995, 0.0299]
    stamp: 1536.1
    reprojection_error_px: 0.096
- id: placard_20
  text: '3.426'
  text_confidence: 1.0
  position: [25.4731, 14.6355, 1.5047]
  normal: [0.0058, 0.9999, 0.0139]
  orientation: [0.002022, 0.702164, 0.712009, 0.002051]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1549.3
  last_seen: 1549.3
  observations:
  - text: '3.426'
    confidence: 0.96
    position: [25.4731, 14.6355, 1.5047]
    normal: [0.0058, 0.9999, 0.0139]
    stamp: 1549.3
    reprojection_error_px: 0.045
- id: placard_21
  text: 3.414B
  text_confidence: 1.0
  position: [24.1743, 14.6466, 1.5013]
  normal: [0.0091, 0.9988, 0.0491]
  orientation: [0.003147, 0.689535, 0.724238, 0.003305]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1559.2
  last_seen: 1559.2
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [24.1743, 14.6466, 1.5013]
    normal: [0.0091, 0.9988, 0.0491]
    stamp: 1559.2
    reprojection_error_px: 0.096
- id: placard_22
  text: 3.414B
  text_confidence: 1.0
  position: [17.9585, 13.2741, 1.5027]
  normal: [-0.9993, 0.0117, 0.0346]
  orientation: [0.488383, -0.494143, -0.511552, 0.505589]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1710.3
  last_seen: 1710.3
  observations:
  - text: 3.414B
    confidence: 0.9
    position: [17.9585, 13.2741, 1.5027]
    normal: [-0.9993, 0.0117, 0.0346]
    stamp: 1710.3
    reprojection_error_px: 0.116
- id: placard_23
  text: 3.414A
  text_confidence: 1.0
  position: [12.7928, 13.2747, 1.5024]
  normal: [0.9989, 0.0051, 0.0456]
  orientation: [0.487227, 0.489721, 0.512568, 0.509958]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1729.2
  last_seen: 1729.2
  observations:
  - text: 3.414A
    confidence: 0.9
    position: [12.7928, 13.2747, 1.5024]
    normal: [0.9989, 0.0051, 0.0456]
    stamp: 1729.2
    reprojection_error_px: 0.126
