format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '6.405'
  text_confidence: 1.0
  position: [33.5022, 6.8008, 1.4983]
  normal: [-0.1724, 0.985, 0.0101]
  orientation: [-0.060864, 0.700905, 0.707988, -0.061479]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 36.6
  last_seen: 4112.4
  observations:
  - text: '6.405'
    confidence: 0.66
    position: [33.5154, 6.7856, 1.5056]
    normal: [-0.1842, 0.9824, 0.0322]
    stamp: 36.6
    reprojection_error_px: 1.682
  - text: '6.405'
    confidence: 0.96
    position: [33.4931, 6.8112, 1.4933]
    normal: [-0.1641, 0.9864, -0.0052]
    stamp: 4112.4
    reprojection_error_px: 0.186
- id: placard_1
  text: '6.405'
  text_confidence: 1.0
  position: [36.7212, 7.3186, 1.5058]
  normal: [-0.1883, 0.9815, 0.0357]
  orientation: [-0.065708, 0.691259, 0.716385, -0.068096]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 50.6
  last_seen: 50.6
  observations:
  - text: '6.405'
    confidence: 0.96
    position: [36.7212, 7.3186, 1.5058]
    normal: [-0.1883, 0.9815, 0.0357]
    stamp: 50.6
    reprojection_error_px: 1.409
- id: placard_2
  text: '6.404'
  text_confidence: 1.0
  position: [33.8568, 9.6916, 1.5066]
  normal: [0.1783, -0.9739, 0.1402]
  orientation: [0.652971, 0.059287, 0.068276, 0.751965]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 66.2
  last_seen: 66.2
  observations:
  - text: '6.404'
    confidence: 0.96
    position: [33.8568, 9.6916, 1.5066]
    normal: [0.1783, -0.9739, 0.1402]
    stamp: 66.2
    reprojection_error_px: 0.234
- id: placard_3
  text: '6.402'
  text_confidence: 1.0
  position: [29.0841, 8.8389, 1.5034]
  normal: [0.1872, -0.9801, -0.0652]
  orientation: [0.72656, 0.068777, 0.064428, 0.680609]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 148.7
  last_seen: 148.7
  observations:
  - text: '6.402'
    confidence: 0.95
    position: [29.0841, 8.8389, 1.5034]
    normal: [0.1872, -0.9801, -0.0652]
    stamp: 148.7
    reprojection_error_px: 0.175
- id: placard_4
  text: '6.403'
  text_confidence: 1.0
  position: [26.8667, 5.6065, 1.5053]
  normal: [-0.1759, 0.9825, 0.0612]
  orientation: [-0.060603, 0.682451, 0.725559, -0.064431]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 269.8
  last_seen: 269.8
  observations:
  - text: '6.403'
    confidence: 0.96
    position: [26.8667, 5.6065, 1.5053]
    normal: [-0.1759, 0.9825, 0.0612]
    stamp: 269.8
    reprojection_error_px: 1.078
- id: placard_5
  text: '6.407'
  text_confidence: 1.0
  position: [43.5108, 8.5353, 1.5057]
  normal: [-0.1511, 0.9867, 0.0592]
  orientation: [-0.052056, 0.683863, 0.725652, -0.055237]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 810.6
  last_seen: 810.6
  observations:
  - text: '6.407'
    confidence: 0.96
    position: [43.5108, 8.5353, 1.5057]
    normal: [-0.1511, 0.9867, 0.0592]
    stamp: 810.6
    reprojection_error_px: 1.543
- id: placard_6
  text: 6.406B
  text_confidence: 1.0
  position: [43.5523, 11.4433, 1.5065]
  normal: [0.1629, -0.979, 0.1229]
  orientation: [0.659982, 0.054544, 0.061715, 0.746753]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 821.8
  last_seen: 821.8
  observations:
  - text: 6.406B
    confidence: 0.9
    position: [43.5523, 11.4433, 1.5065]
    normal: [0.1629, -0.979, 0.1229]
    stamp: 821.8
    reprojection_error_px: 0.37
- id: placard_7
  text: '6.408'
  text_confidence: 1.0
  position: [48.087, 12.2131, 1.5048]
  normal: [0.1697, -0.9854, -0.0127]
  orientation: [0.709013, 0.06061, 0.059842, 0.700033]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 840.3
  last_seen: 840.3
  observations:
  - text: '6.408'
    confidence: 0.96
    position: [48.087, 12.2131, 1.5048]
    normal: [0.1697, -0.9854, -0.0127]
    stamp: 840.3
    reprojection_error_px: 0.093
- id: placard_8
  text: '6.407'
  text_confidence: 1.0
  position: [48.7288, 9.469, 1.5056]
  normal: [-0.1562, 0.9847, 0.0777]
  orientation: [-0.053372, 0.676977, 0.731796, -0.057694]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 849.6
  last_seen: 849.6
  observations:
  - text: '6.407'
    confidence: 0.96
    position: [48.7288, 9.469, 1.5056]
    normal: [-0.1562, 0.9847, 0.0777]
    stamp: 849.6
    reprojection_error_px: 1.579
- id: placard_9
  text: '6.410'
  text_confidence: 1.0
  position: [55.6086, 13.5933, 1.5073]
  normal: [0.2099, -0.9707, 0.1172]
  orientation: [0.660614, 0.070602, 0.079424, 0.743166]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1068.8
  last_seen: 1068.8
  observations:
  - text: '6.410'
    confidence: 0.96
    position: [55.6086, 13.5933, 1.5073]
    normal: [0.2099, -0.9707, 0.1172]
    stamp: 1068.8
    reprojection_error_px: 0.595
- id: placard_10
  text: '6.409'
  text_confidence: 1.0
  position: [53.2983, 10.3297, 1.5031]
  normal: [-0.3515, 0.7259, -0.5912]
  orientation: [-0.199391, 0.869391, 0.440667, -0.101065]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1139.0
  last_seen: 1139.0
  observations:
  - text: '6.409'
    confidence: 0.88
    position: [53.2983, 10.3297, 1.5031]
    normal: [-0.3515, 0.7259, -0.5912]
    stamp: 1139.0
    reprojection_error_px: 1.557
- id: placard_11
  text: '6.409'
  text_confidence: 1.0
  position: [62.7544, 11.9866, 1.5051]
  normal: [-0.1597, 0.9862, 0.0438]
  orientation: [-0.055439, 0.68923, 0.720093, -0.057922]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1329.1
  last_seen: 1329.1
  observations:
  - text: '6.409'
    confidence: 0.96
    position: [62.7544, 11.9866, 1.5051]
    normal: [-0.1597, 0.9862, 0.0438]
    stamp: 1329.1
    reprojection_error_px: 1.245
- id: placard_12
  text: '6.411'
  text_confidence: 1.0
  position: [66.8472, 12.7067, 1.5075]
  normal: [-0.2011, 0.9784, 0.0472]
  orientation: [-0.069855, 0.68668, 0.71988, -0.073232]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 1424.5
  last_seen: 3599.2
  observations:
  - text: '6.411'
    confidence: 0.96
    position: [66.8426, 12.7127, 1.5048]
    normal: [-0.1655, 0.9859, -0.0255]
    stamp: 1424.5
    reprojection_error_px: 1.674
  - text: '6.411'
    confidence: 0.95
    position: [66.8518, 12.7007, 1.5102]
    normal: [-0.2358, 0.9643, 0.1203]
    stamp: 3599.2
    reprojection_error_px: 0.389
- id: placard_13
  text: '6.410'
  text_confidence: 1.0
  position: [61.3729, 14.6146, 1.5065]
  normal: [0.1476, -0.9873, 0.0587]
  orientation: [0.684138, 0.050843, 0.053923, 0.725577]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1675.2
  last_seen: 1675.2
  observations:
  - text: '6.410'
    confidence: 0.96
    position: [61.3729, 14.6146, 1.5065]
    normal: [0.1476, -0.9873, 0.0587]
    stamp: 1675.2
    reprojection_error_px: 1.443
- id: placard_14
  text: 6.412C
  text_confidence: 1.0
  position: [67.9236, 15.7443, 1.5053]
  normal: [0.1901, -0.981, 0.0374]
  orientation: [0.690596, 0.066301, 0.068826, 0.716899]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1830.1
  last_seen: 1830.1
  observations:
  - text: 6.412C
    confidence: 0.82
    position: [67.9236, 15.7443, 1.5053]
    normal: [0.1901, -0.981, 0.0374]
    stamp: 1830.1
    reprojection_error_px: 1.581
- id: placard_15
  text: '6.411'
  text_confidence: 1.0
  position: [68.9085, 13.0818, 1.5053]
  normal: [-0.1736, 0.9843, 0.0303]
  orientation: [-0.060714, 0.693659, 0.715006, -0.062582]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1958.3
  last_seen: 1958.3
  observations:
  - text: '6.411'
    confidence: 0.96
    position: [68.9085, 13.0818, 1.5053]
    normal: [-0.1736, 0.9843, 0.0303]
    stamp: 1958.3
    reprojection_error_px: 0.494
- id: placard_16
  text: '6.413'
  text_confidence: 1.0
  position: [73.9207, 14.0307, 1.5033]
  normal: [-0.5202, 0.641, -0.5644]
  orientation: [-0.295631, 0.833536, 0.439866, -0.156008]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1975.6
  last_seen: 1975.6
  observations:
  - text: '6.413'
    confidence: 0.96
    position: [73.9207, 14.0307, 1.5033]
    normal: [-0.5202, 0.641, -0.5644]
    stamp: 1975.6
    reprojection_error_px: 1.112
- id: placard_17
  text: '6.414'
  text_confidence: 1.0
  position: [74.5565, 16.9931, 1.506]
  normal: [0.1775, -0.9789, 0.1014]
  orientation: [0.6676, 0.060032, 0.066463, 0.739114]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2037.2
  last_seen: 2037.2
  observations:
  - text: '6.414'
    confidence: 0.96
    position: [74.5565, 16.9931, 1.506]
    normal: [0.1775, -0.9789, 0.1014]
    stamp: 2037.2
    reprojection_error_px: 0.983
- id: placard_18
  text: '6.416'
  text_confidence: 1.0
  position: [85.434, 18.9447, 1.5056]
  normal: [0.1642, -0.983, 0.0826]
  orientation: [0.674939, 0.055976, 0.06081, 0.73323]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2417.3
  last_seen: 2417.3
  observations:
  - text: '6.416'
    confidence: 0.96
    position: [85.434, 18.9447, 1.5056]
    normal: [0.1642, -0.983, 0.0826]
    stamp: 2417.3
    reprojection_error_px: 1.435
- id: placard_19
  text: '6.901'
  text_confidence: 1.0
  position: [77.888, 34.5711, 1.5053]
  normal: [0.9842, 0.1601, 0.0752]
  orientation: [0.440528, 0.517996, 0.558548, 0.475015]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2651.0
  last_seen: 2651.0
  observations:
  - text: '6.901'
    confidence: 0.96
    position: [77.888, 34.5711, 1.5053]
    normal: [0.9842, 0.1601, 0.0752]
    stamp: 2651.0
    reprojection_error_px: 1.179
- id: placard_20
  text: '6.901'
  text_confidence: 1.0
  position: [78.6232, 30.2328, 1.5055]
  normal: [0.9851, 0.1595, 0.0648]
  orientation: [0.443193, 0.520745, 0.555663, 0.472911]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2666.8
  last_seen: 2666.8
  observations:
  - text: '6.901'
    confidence: 0.87
    position: [78.6232, 30.2328, 1.5055]
    normal: [0.9851, 0.1595, 0.0648]
    stamp: 2666.8
    reprojection_error_px: 1.617
- id: placard_21
  text: 6.902A
  text_confidence: 1.0
  position: [78.7852, 39.9227, 1.4987]
  normal: [0.1825, -0.9828, 0.0281]
  orientation: [0.694176, 0.063907, 0.065727, 0.713943]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2836.5
  last_seen: 2836.5
  observations:
  - text: 6.902A
    confidence: 0.9
    position: [78.7852, 39.9227, 1.4987]
    normal: [0.1825, -0.9828, 0.0281]
    stamp: 2836.5
    reprojection_error_px: 0.145
- id: placard_22
  text: '6.416'
  text_confidence: 1.0
  position: [88.4405, 19.4579, 1.5058]
  normal: [0.1732, -0.9798, 0.0999]
  orientation: [0.6683, 0.058603, 0.064781, 0.738745]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3115.1
  last_seen: 3115.1
  observations:
  - text: '6.416'
    confidence: 0.96
    position: [88.4405, 19.4579, 1.5058]
    normal: [0.1732, -0.9798, 0.0999]
    stamp: 3115.1
    reprojection_error_px: 0.786
- id: placard_23
  text: '6.418'
  text_confidence: 1.0
  position: [90.2094, 19.7947, 1.5055]
  normal: [0.189, -0.9787, 0.0803]
  orientation: [0.675045, 0.064575, 0.069986, 0.731606]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3125.2
  last_seen: 3125.2
  observations:
  - text: '6.418'
    confidence: 0.96
    position: [90.2094, 19.7947, 1.5055]
    normal: [0.189, -0.9787, 0.0803]
    stamp: 3125.2
    reprojection_error_px: 1.413
- id: placard_24
  text: '6.415'
  text_confidence: 1.0
  position: [89.4235, 16.7011, 1.5236]
  normal: [-0.4685, 0.841, -0.2707]
  orientation: [-0.20037, 0.771482, 0.584486, -0.151803]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3152.2
  last_seen: 3152.2
  observations:
  - text: '6.415'
    confidence: 0.6
    position: [89.4235, 16.7011, 1.5236]
    normal: [-0.4685, 0.841, -0.2707]
    stamp: 3152.2
    reprojection_error_px: 0.927
- id: placard_25
  text: '6.403'
  text_confidence: 1.0
  position: [22.387, 4.8201, 1.5047]
  normal: [-0.1624, 0.9867, -0.0121]
  orientation: [-0.057956, 0.708996, 0.70049, -0.05726]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4174.4
  last_seen: 4174.4
  observations:
  - text: '6.403'
    confidence: 0.95
    position: [22.387, 4.8201, 1.5047]
    normal: [-0.1624, 0.9867, -0.0121]
    stamp: 4174.4
    reprojection_error_px: 0.193
- id: placard_26
  text: '6.201'
  text_confidence: 1.0
  position: [16.999, 24.184, 1.4965]
  normal: [0.9841, 0.1775, 0.003]
  orientation: [0.452786, 0.541754, 0.543368, 0.454135]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4478.1
  last_seen: 4478.1
  observations:
  - text: '6.201'
    confidence: 0.96
    position: [16.999, 24.184, 1.4965]
    normal: [0.9841, 0.1775, 0.003]
    stamp: 4478.1
    reprojection_error_px: 0.045
- id: placard_27
  text: '6.202'
  text_confidence: 1.0
  position: [19.35, 26.4272, 1.5053]
  normal: [-0.9841, -0.1653, 0.0645]
  orientation: [0.522134, -0.441741, -0.471206, 0.556962]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4491.4
  last_seen: 4491.4
  observations:
  - text: '6.202'
    confidence: 0.9
    position: [19.35, 26.4272, 1.5053]
    normal: [-0.9841, -0.1653, 0.0645]
    stamp: 4491.4
    reprojection_error_px: 1.567
- id: placard_28
  text: '6.202'
  text_confidence: 1.0
  position: [18.7908, 29.5781, 1.5045]
  normal: [-0.9863, -0.1641, -0.0134]
  orientation: [0.543086, -0.460182, -0.454047, 0.535846]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4504.5
  last_seen: 4504.5
  observations:
  - text: '6.202'
    confidence: 0.96
    position: [18.7908, 29.5781, 1.5045]
    normal: [-0.9863, -0.1641, -0.0134]
    stamp: 4504.5
    reprojection_error_px: 0.35
- id: placard_29
  text: '6.203'
  text_confidence: 1.0
  position: [15.8756, 30.326, 1.5047]
  normal: [0.9838, 0.1786, -0.0181]
  orientation: [0.457234, 0.547699, 0.537887, 0.449043]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4527.0
  last_seen: 4527.0
  observations:
  - text: '6.203'
    confidence: 0.96
    position: [15.8756, 30.326, 1.5047]
    normal: [0.9838, 0.1786, -0.0181]
    stamp: 4527.0
    reprojection_error_px: 0.057
- id: placard_30
  text: '6.204'
  text_confidence: 1.0
  position: [15.8756, 34.1041, 1.5047]
  normal: [0.1893, -0.9813, -0.0345]
  orientation: [0.715933, 0.068426, 0.066106, 0.691656]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4601.4
  last_seen: 4601.4
  observations:
  - text: '6.204'
    confidence: 0.73
    position: [15.8756, 34.1041, 1.5047]
    normal: [0.1893, -0.9813, -0.0345]
    stamp: 4601.4
    reprojection_error_px: 1.397
- id: placard_31
  text: '6.401'
  text_confidence: 1.0
  position: [13.2931, 3.1206, 1.5053]
  normal: [-0.1937, 0.9793, 0.0581]
  orientation: [-0.066895, 0.682981, 0.723902, -0.070903]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5358.5
  last_seen: 5358.5
  observations:
  - text: '6.401'
    confidence: 0.9
    position: [13.2931, 3.1206, 1.5053]
    normal: [-0.1937, 0.9793, 0.0581]
    stamp: 5358.5
    reprojection_error_px: 1.759
- id: placard_32
  text: '6.420'
  text_confidence: 1.0
  position: [11.0467, 4.8263, 1.5006]
  normal: [0.9815, 0.1902, 0.022]
  orientation: [0.444954, 0.539464, 0.55146, 0.454848]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5384.0
  last_seen: 5384.0
  observations:
  - text: '6.420'
    confidence: 0.96
    position: [11.0467, 4.8263, 1.5006]
    normal: [0.9815, 0.1902, 0.022]
    stamp: 5384.0
    reprojection_error_px: 0.04
- id: placard_33
  text: '6.302'
  text_confidence: 1.0
  position: [50.6013, 21.5053, 1.5046]
  normal: [-0.9831, -0.1816, -0.0246]
  orientation: [0.550158, -0.457831, -0.446718, 0.536805]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5834.5
  last_seen: 5834.5
  observations:
  - text: '6.302'
    confidence: 0.96
    position: [50.6013, 21.5053, 1.5046]
    normal: [-0.9831, -0.1816, -0.0246]
    stamp: 5834.5
    reprojection_error_px: 0.071
- id: placard_34
  text: 6.301C
  text_confidence: 1.0
  position: [45.6773, 35.7637, 1.5063]
  normal: [0.9779, 0.1632, 0.1309]
  orientation: [0.426028, 0.503021, 0.573827, 0.485997]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6236.6
  last_seen: 6236.6
  observations:
  - text: 6.301C
    confidence: 0.9
    position: [45.6773, 35.7637, 1.5063]
    normal: [0.9779, 0.1632, 0.1309]
    stamp: 6236.6
    reprojection_error_px: 0.198
- id: placard_35
  text: '6.303'
  text_confidence: 1.0
  position: [44.9864, 39.6015, 1.5056]
  normal: [0.9852, 0.1532, 0.0772]
  orientation: [0.441861, 0.515901, 0.557398, 0.477402]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6250.8
  last_seen: 6250.8
  observations:
  - text: '6.303'
    confidence: 0.96
    position: [44.9864, 39.6015, 1.5056]
    normal: [0.9852, 0.1532, 0.0772]
    stamp: 6250.8
    reprojection_error_px: 1.298
- id: placard_36
  text: '6.304'
  text_confidence: 1.0
  position: [47.4921, 38.9311, 1.5046]
  normal: [-0.9841, -0.1765, -0.0211]
  orientation: [0.548032, -0.458481, -0.448912, 0.536594]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6261.0
  last_seen: 6261.0
  observations:
  - text: '6.304'
    confidence: 0.96
    position: [47.4921, 38.9311, 1.5046]
    normal: [-0.9841, -0.1765, -0.0211]
    stamp: 6261.0
    reprojection_error_px: 0.676
- id: placard_37
  text: '6.306'
  text_confidence: 1.0
  position: [46.3382, 42.3988, 1.5056]
  normal: [0.1945, -0.9805, 0.026]
  orientation: [0.694518, 0.068232, 0.070028, 0.712801]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6311.7
  last_seen: 6311.7
  observations:
  - text: '6.306'
    confidence: 0.96
    position: [46.3382, 42.3988, 1.5056]
    normal: [0.1945, -0.9805, 0.026]
    stamp: 6311.7
    reprojection_error_px: 1.185
