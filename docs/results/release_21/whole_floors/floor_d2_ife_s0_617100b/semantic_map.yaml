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
  text: '1.404'
  text_confidence: 0.0
  position: [31.7972, 7.6538, 1.4946]
  normal: [0.7857, 0.4516, -0.4229]
  orientation: [0.42244, 0.730051, 0.464956, 0.269045]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2916.1
  last_seen: 2916.1
  observations:
  - text: '1.404'
    confidence: 0.0
    position: [31.7972, 7.6538, 1.4946]
    normal: [0.7857, 0.4516, -0.4229]
    stamp: 2916.1
    reprojection_error_px: 1.384
- id: placard_22
  text: '1.505'
  text_confidence: 1.0
  position: [10.0571, 32.9108, 1.5049]
  normal: [0.9846, 0.1724, -0.0277]
  orientation: [0.461114, 0.54886, 0.533836, 0.448493]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3321.6
  last_seen: 3321.6
  observations:
  - text: '1.505'
    confidence: 0.96
    position: [10.0571, 32.9108, 1.5049]
    normal: [0.9846, 0.1724, -0.0277]
    stamp: 3321.6
    reprojection_error_px: 0.231
- id: placard_23
  text: '1.504'
  text_confidence: 1.0
  position: [11.8831, 33.7359, 1.5044]
  normal: [-0.9815, -0.1859, 0.0458]
  orientation: [0.531918, -0.440617, -0.4613, 0.556886]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3550.4
  last_seen: 3550.4
  observations:
  - text: '1.504'
    confidence: 0.71
    position: [11.8831, 33.7359, 1.5044]
    normal: [-0.9815, -0.1859, 0.0458]
    stamp: 3550.4
    reprojection_error_px: 1.138
- id: placard_24
  text: '1.504'
  text_confidence: 1.0
  position: [10.8628, 38.9863, 1.5047]
  normal: [-0.9812, -0.193, -0.0028]
  orientation: [0.546878, -0.449781, -0.448542, 0.545372]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3586.5
  last_seen: 3586.5
  observations:
  - text: '1.504'
    confidence: 0.95
    position: [10.8628, 38.9863, 1.5047]
    normal: [-0.9812, -0.193, -0.0028]
    stamp: 3586.5
    reprojection_error_px: 0.849
- id: placard_25
  text: '1.507'
  text_confidence: 1.0
  position: [7.6586, 44.6724, 1.501]
  normal: [0.9844, 0.1745, 0.0208]
  orientation: [0.44952, 0.536233, 0.547489, 0.458957]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3896.8
  last_seen: 3896.8
  observations:
  - text: '1.507'
    confidence: 0.96
    position: [7.6586, 44.6724, 1.501]
    normal: [0.9844, 0.1745, 0.0208]
    stamp: 3896.8
    reprojection_error_px: 0.239
- id: placard_26
  text: '1.507'
  text_confidence: 1.0
  position: [6.1892, 51.976, 1.5049]
  normal: [0.9813, 0.1914, -0.0208]
  orientation: [0.454232, 0.551412, 0.540079, 0.444896]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4343.7
  last_seen: 4343.7
  observations:
  - text: '1.507'
    confidence: 0.95
    position: [6.1892, 51.976, 1.5049]
    normal: [0.9813, 0.1914, -0.0208]
    stamp: 4343.7
    reprojection_error_px: 0.297
- id: placard_27
  text: '1.511'
  text_confidence: 1.0
  position: [4.6986, 59.4784, 1.5058]
  normal: [0.9772, 0.2052, 0.0547]
  orientation: [0.433314, 0.533731, 0.563793, 0.457719]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4534.4
  last_seen: 4534.4
  observations:
  - text: '1.511'
    confidence: 0.95
    position: [4.6986, 59.4784, 1.5058]
    normal: [0.9772, 0.2052, 0.0547]
    stamp: 4534.4
    reprojection_error_px: 0.252
- id: placard_28
  text: '1.509'
  text_confidence: 1.0
  position: [5.4056, 55.9493, 1.506]
  normal: [0.9743, 0.2084, 0.0851]
  orientation: [0.425288, 0.525887, 0.572744, 0.463181]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4549.2
  last_seen: 4549.2
  observations:
  - text: '1.509'
    confidence: 0.96
    position: [5.4056, 55.9493, 1.506]
    normal: [0.9743, 0.2084, 0.0851]
    stamp: 4549.2
    reprojection_error_px: 1.234
- id: placard_29
  text: '1.506'
  text_confidence: 1.0
  position: [6.2264, 62.2265, 1.5042]
  normal: [-0.9786, -0.2047, -0.0196]
  orientation: [0.554142, -0.450225, -0.441507, 0.543411]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4570.0
  last_seen: 4570.0
  observations:
  - text: '1.506'
    confidence: 0.95
    position: [6.2264, 62.2265, 1.5042]
    normal: [-0.9786, -0.2047, -0.0196]
    stamp: 4570.0
    reprojection_error_px: 0.27
- id: placard_30
  text: '1.508'
  text_confidence: 1.0
  position: [5.3302, 64.8829, 1.5062]
  normal: [0.1994, -0.9746, 0.1021]
  orientation: [0.666639, 0.067493, 0.074773, 0.738543]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4579.1
  last_seen: 4579.1
  observations:
  - text: '1.508'
    confidence: 0.96
    position: [5.3302, 64.8829, 1.5062]
    normal: [0.1994, -0.9746, 0.1021]
    stamp: 4579.1
    reprojection_error_px: 0.42
- id: placard_31
  text: '1.511'
  text_confidence: 1.0
  position: [4.1476, 62.2263, 1.5063]
  normal: [0.9849, 0.1705, 0.0293]
  orientation: [0.448634, 0.532973, 0.548843, 0.461993]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4591.6
  last_seen: 4591.6
  observations:
  - text: '1.511'
    confidence: 0.95
    position: [4.1476, 62.2263, 1.5063]
    normal: [0.9849, 0.1705, 0.0293]
    stamp: 4591.6
    reprojection_error_px: 1.108
- id: placard_32
  text: '1.416'
  text_confidence: 1.0
  position: [75.2758, 16.3203, 1.5042]
  normal: [0.1852, -0.9824, -0.0224]
  orientation: [0.711895, 0.066524, 0.065048, 0.696095]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5874.6
  last_seen: 5874.6
  observations:
  - text: '1.416'
    confidence: 0.95
    position: [75.2758, 16.3203, 1.5042]
    normal: [0.1852, -0.9824, -0.0224]
    stamp: 5874.6
    reprojection_error_px: 0.197
- id: placard_33
  text: 1.413B
  text_confidence: 1.0
  position: [75.5217, 13.7898, 1.4998]
  normal: [-0.2046, 0.9587, 0.1977]
  orientation: [-0.066461, 0.629877, 0.769574, -0.081201]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5883.1
  last_seen: 5883.1
  observations:
  - text: 1.413B
    confidence: 0.9
    position: [75.5217, 13.7898, 1.4998]
    normal: [-0.2046, 0.9587, 0.1977]
    stamp: 5883.1
    reprojection_error_px: 0.319
- id: placard_34
  text: '1.418'
  text_confidence: 1.0
  position: [79.3978, 17.1337, 1.5039]
  normal: [0.195, -0.9798, -0.0449]
  orientation: [0.719316, 0.070896, 0.067783, 0.687724]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6106.4
  last_seen: 6106.4
  observations:
  - text: '1.418'
    confidence: 0.95
    position: [79.3978, 17.1337, 1.5039]
    normal: [0.195, -0.9798, -0.0449]
    stamp: 6106.4
    reprojection_error_px: 0.089
- id: placard_35
  text: '1.418'
  text_confidence: 1.0
  position: [86.4711, 18.4926, 1.5073]
  normal: [0.1607, -0.9777, 0.1353]
  orientation: [0.655347, 0.053497, 0.0613, 0.750933]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6259.0
  last_seen: 6259.0
  observations:
  - text: '1.418'
    confidence: 0.96
    position: [86.4711, 18.4926, 1.5073]
    normal: [0.1607, -0.9777, 0.1353]
    stamp: 6259.0
    reprojection_error_px: 0.202
- id: placard_36
  text: '1.415'
  text_confidence: 1.0
  position: [91.0689, 16.8829, 1.5008]
  normal: [-0.1778, 0.984, 0.0126]
  orientation: [-0.06272, 0.699841, 0.708699, -0.063513]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6319.3
  last_seen: 6319.3
  observations:
  - text: '1.415'
    confidence: 0.96
    position: [91.0689, 16.8829, 1.5008]
    normal: [-0.1778, 0.984, 0.0126]
    stamp: 6319.3
    reprojection_error_px: 0.282
- id: placard_37
  text: '1.420'
  text_confidence: 1.0
  position: [90.1879, 19.2729, 1.5045]
  normal: [0.195, -0.9804, -0.0273]
  orientation: [0.713247, 0.070239, 0.068346, 0.694027]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6328.2
  last_seen: 6328.2
  observations:
  - text: '1.420'
    confidence: 0.95
    position: [90.1879, 19.2729, 1.5045]
    normal: [0.195, -0.9804, -0.0273]
    stamp: 6328.2
    reprojection_error_px: 0.082
- id: placard_38
  text: '1.422'
  text_confidence: 1.0
  position: [92.6882, 19.7742, 1.5052]
  normal: [0.1962, -0.9795, 0.0444]
  orientation: [0.687849, 0.068223, 0.071323, 0.719112]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6344.9
  last_seen: 6344.9
  observations:
  - text: '1.422'
    confidence: 0.96
    position: [92.6882, 19.7742, 1.5052]
    normal: [0.1962, -0.9795, 0.0444]
    stamp: 6344.9
    reprojection_error_px: 0.996
- id: placard_39
  text: '1.417'
  text_confidence: 1.0
  position: [96.3698, 17.9211, 1.5042]
  normal: [-0.1701, 0.9843, 0.0469]
  orientation: [-0.058976, 0.687789, 0.720866, -0.061813]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6391.7
  last_seen: 6391.7
  observations:
  - text: '1.417'
    confidence: 0.94
    position: [96.3698, 17.9211, 1.5042]
    normal: [-0.1701, 0.9843, 0.0469]
    stamp: 6391.7
    reprojection_error_px: 1.599
- id: placard_40
  text: '1.426'
  text_confidence: 1.0
  position: [97.3768, 18.6963, 1.5046]
  normal: [-0.979, -0.2032, -0.014]
  orientation: [0.552289, -0.449419, -0.44317, 0.544609]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6547.5
  last_seen: 6547.5
  observations:
  - text: '1.426'
    confidence: 0.96
    position: [97.3768, 18.6963, 1.5046]
    normal: [-0.979, -0.2032, -0.014]
    stamp: 6547.5
    reprojection_error_px: 0.126
- id: placard_41
  text: 1.414C
  text_confidence: 1.0
  position: [66.4702, 14.4713, 1.5046]
  normal: [0.1988, -0.9795, -0.0314]
  orientation: [0.714514, 0.071793, 0.069575, 0.692441]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 7046.5
  last_seen: 7046.5
  observations:
  - text: 1.414C
    confidence: 0.85
    position: [66.4702, 14.4713, 1.5046]
    normal: [0.1988, -0.9795, -0.0314]
    stamp: 7046.5
    reprojection_error_px: 0.404
