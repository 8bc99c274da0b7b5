format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '1.405'
  text_confidence: 1.0
  position: [36.047, 5.9393, 1.5047]
  normal: [-0.2094, 0.9777, -0.0175]
  orientation: [-0.075122, 0.709305, 0.696989, -0.073818]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 9.3
  last_seen: 9.3
  observations:
  - text: '1.405'
    confidence: 0.82
    position: [36.047, 5.9393, 1.5047]
    normal: [-0.2094, 0.9777, -0.0175]
    stamp: 9.3
    reprojection_error_px: 1.389
- id: placard_1
  text: '1.406'
  text_confidence: 1.0
  position: [34.1826, 8.1437, 1.5064]
  normal: [0.1839, -0.9768, 0.1097]
  orientation: [0.664314, 0.061982, 0.069199, 0.741658]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 23.0
  last_seen: 23.0
  observations:
  - text: '1.406'
    confidence: 0.96
    position: [34.1826, 8.1437, 1.5064]
    normal: [0.1839, -0.9768, 0.1097]
    stamp: 23.0
    reprojection_error_px: 0.962
- id: placard_2
  text: '1.404'
  text_confidence: 1.0
  position: [31.7773, 7.6747, 1.5064]
  normal: [0.2085, -0.9674, 0.1434]
  orientation: [0.650757, 0.069344, 0.080117, 0.751856]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 35.4
  last_seen: 35.4
  observations:
  - text: '1.404'
    confidence: 0.95
    position: [31.7773, 7.6747, 1.5064]
    normal: [0.2085, -0.9674, 0.1434]
    stamp: 35.4
    reprojection_error_px: 0.256
- id: placard_3
  text: '1.408'
  text_confidence: 1.0
  position: [40.3603, 9.3793, 1.5049]
  normal: [0.209, -0.9778, -0.0179]
  orientation: [0.709455, 0.074973, 0.073643, 0.696871]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 157.7
  last_seen: 157.7
  observations:
  - text: '1.408'
    confidence: 0.96
    position: [40.3603, 9.3793, 1.5049]
    normal: [0.209, -0.9778, -0.0179]
    stamp: 157.7
    reprojection_error_px: 0.916
- id: placard_4
  text: 1.407A
  text_confidence: 1.0
  position: [40.855, 6.8916, 1.5065]
  normal: [-0.2235, 0.9705, 0.0908]
  orientation: [-0.07615, 0.669923, 0.733789, -0.08341]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 184.6
  last_seen: 184.6
  observations:
  - text: 1.407A
    confidence: 0.9
    position: [40.855, 6.8916, 1.5065]
    normal: [-0.2235, 0.9705, 0.0908]
    stamp: 184.6
    reprojection_error_px: 1.166
- id: placard_5
  text: '1.409'
  text_confidence: 1.0
  position: [44.2353, 7.5696, 1.5062]
  normal: [-0.1686, 0.9823, 0.0813]
  orientation: [-0.057536, 0.675319, 0.732624, -0.062419]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 254.8
  last_seen: 254.8
  observations:
  - text: '1.409'
    confidence: 0.96
    position: [44.2353, 7.5696, 1.5062]
    normal: [-0.1686, 0.9823, 0.0813]
    stamp: 254.8
    reprojection_error_px: 1.34
- id: placard_6
  text: '1.410'
  text_confidence: 1.0
  position: [47.1398, 10.6729, 1.5041]
  normal: [0.2125, -0.9755, -0.0561]
  orientation: [0.722505, 0.077789, 0.073539, 0.683028]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 279.9
  last_seen: 279.9
  observations:
  - text: '1.410'
    confidence: 0.96
    position: [47.1398, 10.6729, 1.5041]
    normal: [0.2125, -0.9755, -0.0561]
    stamp: 279.9
    reprojection_error_px: 0.13
- id: placard_7
  text: '1.409'
  text_confidence: 1.0
  position: [50.7093, 8.8578, 1.5039]
  normal: [-0.2141, 0.9749, -0.0605]
  orientation: [-0.078542, 0.723942, 0.681377, -0.073924]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 496.7
  last_seen: 496.7
  observations:
  - text: '1.409'
    confidence: 0.37
    position: [50.7093, 8.8578, 1.5039]
    normal: [-0.2141, 0.9749, -0.0605]
    stamp: 496.7
    reprojection_error_px: 0.787
- id: placard_8
  text: 1.412A
  text_confidence: 1.0
  position: [56.4421, 12.5794, 1.5071]
  normal: [0.217, -0.967, 0.1333]
  orientation: [0.654279, 0.072507, 0.082914, 0.748189]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 660.5
  last_seen: 660.5
  observations:
  - text: 1.412A
    confidence: 0.92
    position: [56.4421, 12.5794, 1.5071]
    normal: [0.217, -0.967, 0.1333]
    stamp: 660.5
    reprojection_error_px: 0.226
- id: placard_9
  text: 1.412A
  text_confidence: 1.0
  position: [61.6059, 13.5464, 1.5055]
  normal: [0.2051, -0.975, 0.085]
  orientation: [0.672765, 0.069999, 0.076223, 0.732582]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 678.1
  last_seen: 678.1
  observations:
  - text: 1.412A
    confidence: 0.91
    position: [61.6059, 13.5464, 1.5055]
    normal: [0.2051, -0.975, 0.085]
    stamp: 678.1
    reprojection_error_px: 1.368
- id: placard_10
  text: '1.411'
  text_confidence: 1.0
  position: [52.3178, 9.2371, 1.5007]
  normal: [-0.1629, 0.9814, 0.1019]
  orientation: [-0.055043, 0.667856, 0.739744, -0.060968]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 730.5
  last_seen: 730.5
  observations:
  - text: '1.411'
    confidence: 0.8
    position: [52.3178, 9.2371, 1.5007]
    normal: [-0.1629, 0.9814, 0.1019]
    stamp: 730.5
    reprojection_error_px: 1.717
- id: placard_11
  text: '1.402'
  text_confidence: 1.0
  position: [27.8556, 6.8994, 1.5037]
  normal: [0.2049, -0.9777, -0.0467]
  orientation: [0.719574, 0.074577, 0.071172, 0.686722]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1339.6
  last_seen: 1339.6
  observations:
  - text: '1.402'
    confidence: 0.96
    position: [27.8556, 6.8994, 1.5037]
    normal: [0.2049, -0.9777, -0.0467]
    stamp: 1339.6
    reprojection_error_px: 0.494
- id: placard_12
  text: 1.403B
  text_confidence: 1.0
  position: [27.023, 4.148, 1.5056]
  normal: [-0.2097, 0.9729, 0.097]
  orientation: [-0.071192, 0.668167, 0.736429, -0.078465]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1350.5
  last_seen: 1350.5
  observations:
  - text: 1.403B
    confidence: 0.92
    position: [27.023, 4.148, 1.5056]
    normal: [-0.2097, 0.9729, 0.097]
    stamp: 1350.5
    reprojection_error_px: 1.141
- id: placard_13
  text: '1.402'
  text_confidence: 1.0
  position: [22.1661, 5.7761, 1.5046]
  normal: [0.2011, -0.9794, -0.0178]
  orientation: [0.709734, 0.072099, 0.070824, 0.697183]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1518.7
  last_seen: 1518.7
  observations:
  - text: '1.402'
    confidence: 0.96
    position: [22.1661, 5.7761, 1.5046]
    normal: [0.2011, -0.9794, -0.0178]
    stamp: 1518.7
    reprojection_error_px: 0.062
- id: placard_14
  text: 1.401B
  text_confidence: 1.0
  position: [18.6406, 2.4673, 1.5061]
  normal: [-0.2245, 0.9702, 0.0909]
  orientation: [-0.076487, 0.669834, 0.733792, -0.08379]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1534.7
  last_seen: 1534.7
  observations:
  - text: 1.401B
    confidence: 0.87
    position: [18.6406, 2.4673, 1.5061]
    normal: [-0.2245, 0.9702, 0.0909]
    stamp: 1534.7
    reprojection_error_px: 1.364
- id: placard_15
  text: '1.424'
  text_confidence: 1.0
  position: [15.5173, 3.8212, 1.5013]
  normal: [0.7609, 0.4018, -0.5094]
  orientation: [0.448484, 0.744028, 0.424163, 0.255677]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1546.3
  last_seen: 1546.3
  observations:
  - text: '1.424'
    confidence: 0.65
    position: [15.5173, 3.8212, 1.5013]
    normal: [0.7609, 0.4018, -0.5094]
    stamp: 1546.3
    reprojection_error_px: 1.177
- id: placard_16
  text: 1.501B
  text_confidence: 1.0
  position: [14.7588, 8.8189, 1.5068]
  normal: [0.9722, 0.1883, 0.139]
  orientation: [0.417527, 0.506144, 0.582137, 0.480215]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1564.6
  last_seen: 1564.6
  observations:
  - text: 1.501B
    confidence: 0.92
    position: [14.7588, 8.8189, 1.5068]
    normal: [0.9722, 0.1883, 0.139]
    stamp: 1564.6
    reprojection_error_px: 0.233
- id: placard_17
  text: 1.501B
  text_confidence: 1.0
  position: [13.7027, 14.4204, 1.5062]
  normal: [0.9805, 0.1762, 0.0864]
  orientation: [0.433577, 0.518458, 0.565381, 0.472818]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1698.1
  last_seen: 1698.1
  observations:
  - text: 1.501B
    confidence: 0.91
    position: [13.7027, 14.4204, 1.5062]
    normal: [0.9805, 0.1762, 0.0864]
    stamp: 1698.1
    reprojection_error_px: 1.21
- id: placard_18
  text: '1.503'
  text_confidence: 1.0
  position: [12.3155, 21.2302, 1.5003]
  normal: [0.9771, 0.2087, 0.0403]
  orientation: [0.435668, 0.538556, 0.560716, 0.453595]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1804.9
  last_seen: 1804.9
  observations:
  - text: '1.503'
    confidence: 0.96
    position: [12.3155, 21.2302, 1.5003]
    normal: [0.9771, 0.2087, 0.0403]
    stamp: 1804.9
    reprojection_error_px: 0.109
- id: placard_19
  text: 1.502B
  text_confidence: 1.0
  position: [15.6196, 15.0082, 1.508]
  normal: [-0.9628, -0.239, 0.1261]
  orientation: [0.52068, -0.407232, -0.462278, 0.591061]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1945.4
  last_seen: 1945.4
  observations:
  - text: 1.502B
    confidence: 0.9
    position: [15.6196, 15.0082, 1.508]
    normal: [-0.9628, -0.239, 0.1261]
    stamp: 1945.4
    reprojection_error_px: 0.315
- id: placard_20
  text: 1.403B
  text_confidence: 1.0
  position: [22.2163, 3.1928, 1.5066]
  normal: [-0.1789, 0.9737, 0.1413]
  orientation: [-0.059447, 0.652528, 0.752314, -0.068538]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2398.5
  last_seen: 2398.5
  observations:
  - text: 1.403B
    confidence: 0.92
    position: [22.2163, 3.1928, 1.5066]
    normal: [-0.1789, 0.9737, 0.1413]
    stamp: 2398.5
    reprojection_error_px: 0.233
- id: placard_21
  text: '1.505'
  text_confidence: 1.0
  position: [10.0529, 32.9107, 1.5062]
  normal: [0.9839, 0.1724, -0.0472]
  orientation: [0.465429, 0.55406, 0.52849, 0.44395]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3281.7
  last_seen: 3281.7
  observations:
  - text: '1.505'
    confidence: 0.96
    position: [10.0529, 32.9107, 1.5062]
    normal: [0.9839, 0.1724, -0.0472]
    stamp: 3281.7
    reprojection_error_px: 0.192
- id: placard_22
  text: '1.504'
  text_confidence: 1.0
  position: [11.8865, 33.7344, 1.5056]
  normal: [-0.9836, -0.1706, 0.0587]
  orientation: [0.524917, -0.441727, -0.468455, 0.556678]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3290.5
  last_seen: 3290.5
  observations:
  - text: '1.504'
    confidence: 0.61
    position: [11.8865, 33.7344, 1.5056]
    normal: [-0.9836, -0.1706, 0.0587]
    stamp: 3290.5
    reprojection_error_px: 1.504
- id: placard_23
  text: '1.504'
  text_confidence: 1.0
  position: [10.8639, 38.9866, 1.5059]
  normal: [-0.9786, -0.1841, 0.0917]
  orientation: [0.518709, -0.430247, -0.471667, 0.568646]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3346.7
  last_seen: 3346.7
  observations:
  - text: '1.504'
    confidence: 0.93
    position: [10.8639, 38.9866, 1.5059]
    normal: [-0.9786, -0.1841, 0.0917]
    stamp: 3346.7
    reprojection_error_px: 0.931
- id: placard_24
  text: '1.507'
  text_confidence: 1.0
  position: [7.6458, 44.6701, 1.505]
  normal: [0.9803, 0.1975, -0.0092]
  orientation: [0.449967, 0.549678, 0.544627, 0.445832]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3790.2
  last_seen: 3790.2
  observations:
  - text: '1.507'
    confidence: 0.82
    position: [7.6458, 44.6701, 1.505]
    normal: [0.9803, 0.1975, -0.0092]
    stamp: 3790.2
    reprojection_error_px: 1.438
- id: placard_25
  text: '1.507'
  text_confidence: 1.0
  position: [6.1915, 51.9775, 1.5039]
  normal: [0.9723, 0.2234, -0.0687]
  orientation: [0.455352, 0.57184, 0.53382, 0.425077]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4031.5
  last_seen: 4031.5
  observations:
  - text: '1.507'
    confidence: 0.96
    position: [6.1915, 51.9775, 1.5039]
    normal: [0.9723, 0.2234, -0.0687]
    stamp: 4031.5
    reprojection_error_px: 0.137
- id: placard_26
  text: '1.509'
  text_confidence: 1.0
  position: [5.4058, 55.9492, 1.5066]
  normal: [0.9721, 0.1947, 0.1309]
  orientation: [0.417849, 0.509834, 0.581601, 0.476668]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4392.4
  last_seen: 4392.4
  observations:
  - text: '1.509'
    confidence: 0.96
    position: [5.4058, 55.9492, 1.5066]
    normal: [0.9721, 0.1947, 0.1309]
    stamp: 4392.4
    reprojection_error_px: 0.216
- id: placard_27
  text: '1.511'
  text_confidence: 1.0
  position: [4.6996, 59.4791, 1.5055]
  normal: [0.9809, 0.1867, 0.0544]
  orientation: [0.438404, 0.529697, 0.559367, 0.46296]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4552.2
  last_seen: 4552.2
  observations:
  - text: '1.511'
    confidence: 0.95
    position: [4.6996, 59.4791, 1.5055]
    normal: [0.9809, 0.1867, 0.0544]
    stamp: 4552.2
    reprojection_error_px: 1.099
- id: placard_28
  text: '1.506'
  text_confidence: 1.0
  position: [6.2261, 62.2301, 1.5044]
  normal: [-0.9822, -0.1873, -0.0148]
  orientation: [0.548854, -0.454071, -0.447381, 0.540767]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4701.3
  last_seen: 4701.3
  observations:
  - text: '1.506'
    confidence: 0.48
    position: [6.2261, 62.2301, 1.5044]
    normal: [-0.9822, -0.1873, -0.0148]
    stamp: 4701.3
    reprojection_error_px: 1.144
- id: placard_29
  text: '1.508'
  text_confidence: 1.0
  position: [5.3355, 64.8745, 1.5045]
  normal: [0.2012, -0.9795, -0.0088]
  orientation: [0.706584, 0.07183, 0.071198, 0.700364]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4710.9
  last_seen: 4710.9
  observations:
  - text: '1.508'
    confidence: 0.96
    position: [5.3355, 64.8745, 1.5045]
    normal: [0.2012, -0.9795, -0.0088]
    stamp: 4710.9
    reprojection_error_px: 0.032
- id: placard_30
  text: '1.511'
  text_confidence: 1.0
  position: [4.151, 62.223, 1.5048]
  normal: [0.9812, 0.1931, 0.0018]
  orientation: [0.448727, 0.545644, 0.546645, 0.44955]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4727.4
  last_seen: 4727.4
  observations:
  - text: '1.511'
    confidence: 0.96
    position: [4.151, 62.223, 1.5048]
    normal: [0.9812, 0.1931, 0.0018]
    stamp: 4727.4
    reprojection_error_px: 0.153
- id: placard_31
  text: '1.416'
  text_confidence: 1.0
  position: [75.2803, 16.3088, 1.5005]
  normal: [0.1767, -0.9843, 0.0048]
  orientation: [0.702644, 0.062559, 0.062858, 0.705993]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5700.7
  last_seen: 5700.7
  observations:
  - text: '1.416'
    confidence: 0.95
    position: [75.2803, 16.3088, 1.5005]
    normal: [0.1767, -0.9843, 0.0048]
    stamp: 5700.7
    reprojection_error_px: 0.362
- id: placard_32
  text: 1.413B
  text_confidence: 1.0
  position: [75.5159, 13.7747, 1.5032]
  normal: [-0.1846, 0.9827, 0.0124]
  orientation: [-0.065133, 0.699692, 0.708407, -0.065944]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5810.7
  last_seen: 5810.7
  observations:
  - text: 1.413B
    confidence: 0.9
    position: [75.5159, 13.7747, 1.5032]
    normal: [-0.1846, 0.9827, 0.0124]
    stamp: 5810.7
    reprojection_error_px: 0.495
- id: placard_33
  text: '1.418'
  text_confidence: 1.0
  position: [79.4041, 17.1425, 1.5072]
  normal: [0.1229, -0.9903, 0.0656]
  orientation: [0.682229, 0.042164, 0.045026, 0.728532]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5855.5
  last_seen: 5855.5
  observations:
  - text: '1.418'
    confidence: 0.95
    position: [79.4041, 17.1425, 1.5072]
    normal: [0.1229, -0.9903, 0.0656]
    stamp: 5855.5
    reprojection_error_px: 0.386
- id: placard_34
  text: '1.418'
  text_confidence: 1.0
  position: [86.4666, 18.4936, 1.5047]
  normal: [0.1928, -0.9812, -0.0121]
  orientation: [0.708032, 0.06892, 0.06809, 0.699503]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5997.4
  last_seen: 5997.4
  observations:
  - text: '1.418'
    confidence: 0.87
    position: [86.4666, 18.4936, 1.5047]
    normal: [0.1928, -0.9812, -0.0121]
    stamp: 5997.4
    reprojection_error_px: 1.076
- id: placard_35
  text: '1.420'
  text_confidence: 1.0
  position: [90.1868, 19.2729, 1.5062]
  normal: [0.2053, -0.9723, 0.112]
  orientation: [0.662737, 0.069207, 0.077444, 0.741615]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6115.0
  last_seen: 6115.0
  observations:
  - text: '1.420'
    confidence: 0.95
    position: [90.1868, 19.2729, 1.5062]
    normal: [0.2053, -0.9723, 0.112]
    stamp: 6115.0
    reprojection_error_px: 0.209
- id: placard_36
  text: '1.415'
  text_confidence: 0.0
  position: [91.0626, 16.8801, 1.5017]
  normal: [-0.1717, 0.9851, 0.0066]
  orientation: [-0.060718, 0.70215, 0.706798, -0.06112]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6196.0
  last_seen: 6196.0
  observations:
  - text: '1.415'
    confidence: 0.0
    position: [91.0626, 16.8801, 1.5017]
    normal: [-0.1717, 0.9851, 0.0066]
    stamp: 6196.0
    reprojection_error_px: 0.083
- id: placard_37
  text: '1.422'
  text_confidence: 1.0
  position: [92.6868, 19.7745, 1.5044]
  normal: [0.1911, -0.9792, -0.0685]
  orientation: [0.727533, 0.070331, 0.065668, 0.679292]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6298.5
  last_seen: 6298.5
  observations:
  - text: '1.422'
    confidence: 0.96
    position: [92.6868, 19.7745, 1.5044]
    normal: [0.1911, -0.9792, -0.0685]
    stamp: 6298.5
    reprojection_error_px: 0.272
- id: placard_38
  text: '1.417'
  text_confidence: 1.0
  position: [96.3751, 17.9189, 1.5047]
  normal: [-0.1905, 0.9816, -0.0094]
  orientation: [-0.067974, 0.707148, 0.700562, -0.067341]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6425.2
  last_seen: 6425.2
  observations:
  - text: '1.417'
    confidence: 0.96
    position: [96.3751, 17.9189, 1.5047]
    normal: [-0.1905, 0.9816, -0.0094]
    stamp: 6425.2
    reprojection_error_px: 0.142
- id: placard_39
  text: '1.426'
  text_confidence: 1.0
  position: [97.3588, 18.6916, 1.4999]
  normal: [-0.9701, -0.1815, 0.1611]
  orientation: [0.498311, -0.413711, -0.486696, 0.586222]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6448.4
  last_seen: 6448.4
  observations:
  - text: '1.426'
    confidence: 0.95
    position: [97.3588, 18.6916, 1.4999]
    normal: [-0.9701, -0.1815, 0.1611]
    stamp: 6448.4
    reprojection_error_px: 0.186
- id: placard_40
  text: 1.414C
  text_confidence: 1.0
  position: [66.4691, 14.4712, 1.5063]
  normal: [0.1892, -0.9741, 0.1238]
  orientation: [0.658851, 0.063408, 0.07181, 0.746149]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6878.3
  last_seen: 6878.3
  observations:
  - text: 1.414C
    confidence: 0.76
    position: [66.4691, 14.4712, 1.5063]
    normal: [0.1892, -0.9741, 0.1238]
    stamp: 6878.3
    reprojection_error_px: 0.223
