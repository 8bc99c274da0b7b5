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
  position: [6.5251, 15.9557, 1.502]
  normal: [-0.0063, -0.9994, 0.0354]
  orientation: [0.694468, -0.002179, -0.002257, 0.719517]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 588.0
  last_seen: 588.0
  observations:
  - text: '3.416'
    confidence: 0.96
    position: [6.5251, 15.9557, 1.502]
    normal: [-0.0063, -0.9994, 0.0354]
    stamp: 588.0
    reprojection_error_px: 0.254
- id: placard_8
  text: 3.414A
  text_confidence: 1.0
  position: [7.6759, 14.6449, 1.5018]
  normal: [-0.0036, 0.999, 0.0455]
  orientation: [-0.001256, 0.690836, 0.72301, -0.001314]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 691.7
  last_seen: 691.7
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [7.6759, 14.6449, 1.5018]
    normal: [-0.0036, 0.999, 0.0455]
    stamp: 691.7
    reprojection_error_px: 0.174
- id: placard_9
  text: '3.418'
  text_confidence: 1.0
  position: [8.9761, 15.9583, 1.5029]
  normal: [-0.0062, -0.9995, 0.0316]
  orientation: [0.695853, -0.002169, -0.002239, 0.718178]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 736.9
  last_seen: 736.9
  observations:
  - text: '3.418'
    confidence: 0.96
    position: [8.9761, 15.9583, 1.5029]
    normal: [-0.0062, -0.9995, 0.0316]
    stamp: 736.9
    reprojection_error_px: 0.152
- id: placard_10
  text: '3.420'
  text_confidence: 1.0
  position: [14.2783, 15.9599, 1.5033]
  normal: [-0.0195, -0.9996, 0.0204]
  orientation: [0.699807, -0.006843, -0.006984, 0.714265]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 817.9
  last_seen: 817.9
  observations:
  - text: '3.420'
    confidence: 0.95
    position: [14.2783, 15.9599, 1.5033]
    normal: [-0.0195, -0.9996, 0.0204]
    stamp: 817.9
    reprojection_error_px: 0.06
- id: placard_11
  text: '3.422'
  text_confidence: 1.0
  position: [16.7257, 15.9585, 1.5028]
  normal: [-0.0031, -0.9995, 0.0321]
  orientation: [0.695651, -0.001088, -0.001123, 0.718378]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 830.9
  last_seen: 830.9
  observations:
  - text: '3.422'
    confidence: 0.94
    position: [16.7257, 15.9585, 1.5028]
    normal: [-0.0031, -0.9995, 0.0321]
    stamp: 830.9
    reprojection_error_px: 0.077
- id: placard_12
  text: 3.414B
  text_confidence: 1.0
  position: [24.1746, 14.6419, 1.5027]
  normal: [-0.0042, 0.9994, 0.0331]
  orientation: [-0.001458, 0.695314, 0.718703, -0.001507]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 931.0
  last_seen: 931.0
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [24.1746, 14.6419, 1.5027]
    normal: [-0.0042, 0.9994, 0.0331]
    stamp: 931.0
    reprojection_error_px: 0.167
- id: placard_13
  text: '3.426'
  text_confidence: 1.0
  position: [25.4741, 14.6394, 1.504]
  normal: [0.0029, 0.9995, 0.0312]
  orientation: [0.000997, 0.696002, 0.718039, 0.001029]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 972.3
  last_seen: 972.3
  observations:
  - text: '3.426'
    confidence: 0.96
    position: [25.4741, 14.6394, 1.504]
    normal: [0.0029, 0.9995, 0.0312]
    stamp: 972.3
    reprojection_error_px: 0.586
- id: placard_14
  text: '3.428'
  text_confidence: 1.0
  position: [28.1746, 14.6458, 1.5015]
  normal: [-0.0065, 0.9988, 0.0488]
  orientation: [-0.002257, 0.689637, 0.724148, -0.00237]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 985.8
  last_seen: 985.8
  observations:
  - text: '3.428'
    confidence: 0.95
    position: [28.1746, 14.6458, 1.5015]
    normal: [-0.0065, 0.9988, 0.0488]
    stamp: 985.8
    reprojection_error_px: 0.102
- id: placard_15
  text: '3.430'
  text_confidence: 1.0
  position: [29.4744, 15.9559, 1.502]
  normal: [-0.0062, -0.9993, 0.0362]
  orientation: [0.694172, -0.002139, -0.002217, 0.719802]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1037.3
  last_seen: 1037.3
  observations:
  - text: '3.430'
    confidence: 0.96
    position: [29.4744, 15.9559, 1.502]
    normal: [-0.0062, -0.9993, 0.0362]
    stamp: 1037.3
    reprojection_error_px: 0.095
- id: placard_16
  text: 3.414B
  text_confidence: 1.0
  position: [17.9585, 13.2745, 1.5027]
  normal: [-0.9991, -0.0004, 0.0418]
  orientation: [0.489544, -0.489331, -0.510233, 0.510455]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1212.1
  last_seen: 1212.1
  observations:
  - text: 3.414B
    confidence: 0.88
    position: [17.9585, 13.2745, 1.5027]
    normal: [-0.9991, -0.0004, 0.0418]
    stamp: 1212.1
    reprojection_error_px: 0.088
- id: placard_17
  text: 3.414A
  text_confidence: 1.0
  position: [12.7898, 13.2756, 1.5033]
  normal: [0.9992, -0.0194, 0.0337]
  orientation: [0.496271, 0.486709, 0.503376, 0.513266]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1226.5
  last_seen: 1226.5
  observations:
  - text: 3.414A
    confidence: 0.9
    position: [12.7898, 13.2756, 1.5033]
    normal: [0.9992, -0.0194, 0.0337]
    stamp: 1226.5
    reprojection_error_px: 0.055
- id: placard_18
  text: '3.512'
  text_confidence: 1.0
  position: [14.1745, 7.4459, 1.5013]
  normal: [0.0065, 0.9986, 0.0517]
  orientation: [0.002248, 0.688564, 0.725168, 0.002367]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1299.8
  last_seen: 1299.8
  observations:
  - text: '3.512'
    confidence: 0.95
    position: [14.1745, 7.4459, 1.5013]
    normal: [0.0065, 0.9986, 0.0517]
    stamp: 1299.8
    reprojection_error_px: 0.302
- id: placard_19
  text: 3.516A
  text_confidence: 1.0
  position: [19.4471, 3.6747, 1.5011]
  normal: [0.9989, -0.006, 0.0471]
  orientation: [0.489547, 0.486601, 0.5101, 0.513188]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1400.6
  last_seen: 1400.6
  observations:
  - text: 3.516A
    confidence: 0.9
    position: [19.4471, 3.6747, 1.5011]
    normal: [0.9989, -0.006, 0.0471]
    stamp: 1400.6
    reprojection_error_px: 0.153
- id: placard_20
  text: 3.516B
  text_confidence: 1.0
  position: [25.6733, 7.11, 1.5033]
  normal: [0.0157, -0.9993, 0.0338]
  orientation: [0.695034, 0.005471, 0.005659, 0.718934]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1426.8
  last_seen: 1426.8
  observations:
  - text: 3.516B
    confidence: 0.92
    position: [25.6733, 7.11, 1.5033]
    normal: [0.0157, -0.9993, 0.0338]
    stamp: 1426.8
    reprojection_error_px: 0.069
- id: placard_21
  text: 3.414B
  text_confidence: 1.0
  position: [25.5675, 8.8129, 1.5046]
  normal: [0.0174, -0.9998, 0.0089]
  orientation: [0.703933, 0.006123, 0.006178, 0.710213]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1439.7
  last_seen: 1439.7
  observations:
  - text: 3.414B
    confidence: 0.9
    position: [25.5675, 8.8129, 1.5046]
    normal: [0.0174, -0.9998, 0.0089]
    stamp: 1439.7
    reprojection_error_px: 0.023
- id: placard_22
  text: 3.436B
  text_confidence: 1.0
  position: [37.1379, 7.6707, 1.5039]
  normal: [0.9995, 0.02, 0.0245]
  orientation: [0.488859, 0.498756, 0.511138, 0.500996]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1660.3
  last_seen: 1660.3
  observations:
  - text: 3.436B
    confidence: 0.9
    position: [37.1379, 7.6707, 1.5039]
    normal: [0.9995, 0.02, 0.0245]
    stamp: 1660.3
    reprojection_error_px: 0.04
- id: placard_23
  text: '3.432'
  text_confidence: 1.0
  position: [32.1258, 15.9571, 1.5024]
  normal: [0.0015, -0.9996, 0.0278]
  orientation: [0.69722, 0.000517, 0.000532, 0.716856]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1851.3
  last_seen: 1851.3
  observations:
  - text: '3.432'
    confidence: 0.95
    position: [32.1258, 15.9571, 1.5024]
    normal: [0.0015, -0.9996, 0.0278]
    stamp: 1851.3
    reprojection_error_px: 0.106
- id: placard_24
  text: 3.436A
  text_confidence: 1.0
  position: [34.7932, 14.8744, 1.5024]
  normal: [0.999, -0.0115, 0.0426]
  orientation: [0.492046, 0.4864, 0.507587, 0.513479]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2401.7
  last_seen: 2401.7
  observations:
  - text: 3.436A
    confidence: 0.89
    position: [34.7932, 14.8744, 1.5024]
    normal: [0.999, -0.0115, 0.0426]
    stamp: 2401.7
    reprojection_error_px: 0.344
