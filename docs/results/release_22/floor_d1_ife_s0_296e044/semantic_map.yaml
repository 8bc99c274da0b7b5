format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '6.405'
  text_confidence: 1.0
  position: [33.5153, 6.7854, 1.5058]
  normal: [-0.1905, 0.9807, 0.0443]
  orientation: [-0.066208, 0.6881, 0.719267, -0.069207]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 59.2
  last_seen: 59.2
  observations:
  - text: '6.405'
    confidence: 0.62
    position: [33.5153, 6.7854, 1.5058]
    normal: [-0.1905, 0.9807, 0.0443]
    stamp: 59.2
    reprojection_error_px: 1.625
- id: placard_1
  text: '6.405'
  text_confidence: 1.0
  position: [36.7205, 7.3193, 1.5063]
  normal: [-0.1764, 0.9784, 0.1081]
  orientation: [-0.059478, 0.665135, 0.741392, -0.066297]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 73.4
  last_seen: 73.4
  observations:
  - text: '6.405'
    confidence: 0.96
    position: [36.7205, 7.3193, 1.5063]
    normal: [-0.1764, 0.9784, 0.1081]
    stamp: 73.4
    reprojection_error_px: 0.211
- id: placard_2
  text: '6.402'
  text_confidence: 1.0
  position: [29.0846, 8.8402, 1.5039]
  normal: [0.2035, -0.9773, -0.0586]
  orientation: [0.723705, 0.074553, 0.070304, 0.682459]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 376.6
  last_seen: 376.6
  observations:
  - text: '6.402'
    confidence: 0.83
    position: [29.0846, 8.8402, 1.5039]
    normal: [0.2035, -0.9773, -0.0586]
    stamp: 376.6
    reprojection_error_px: 0.795
- id: placard_3
  text: '6.403'
  text_confidence: 1.0
  position: [26.866, 5.6158, 1.5019]
  normal: [-0.3548, 0.7497, -0.5587]
  orientation: [-0.193519, 0.861342, 0.458299, -0.102967]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 390.0
  last_seen: 390.0
  observations:
  - text: '6.403'
    confidence: 0.9
    position: [26.866, 5.6158, 1.5019]
    normal: [-0.3548, 0.7497, -0.5587]
    stamp: 390.0
    reprojection_error_px: 1.563
- id: placard_4
  text: '6.403'
  text_confidence: 1.0
  position: [22.3873, 4.8202, 1.5054]
  normal: [-0.1645, 0.9824, 0.0889]
  orientation: [-0.055925, 0.67262, 0.735334, -0.061139]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 485.1
  last_seen: 485.1
  observations:
  - text: '6.403'
    confidence: 0.96
    position: [22.3873, 4.8202, 1.5054]
    normal: [-0.1645, 0.9824, 0.0889]
    stamp: 485.1
    reprojection_error_px: 1.178
- id: placard_5
  text: '6.407'
  text_confidence: 1.0
  position: [43.5143, 8.5354, 1.5051]
  normal: [-0.1712, 0.9852, 0.0119]
  orientation: [-0.060405, 0.700288, 0.708668, -0.061128]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1096.7
  last_seen: 1096.7
  observations:
  - text: '6.407'
    confidence: 0.95
    position: [43.5143, 8.5354, 1.5051]
    normal: [-0.1712, 0.9852, 0.0119]
    stamp: 1096.7
    reprojection_error_px: 0.803
- id: placard_6
  text: 6.406B
  text_confidence: 1.0
  position: [43.5515, 11.4429, 1.5065]
  normal: [0.1674, -0.9765, 0.1357]
  orientation: [0.655014, 0.055729, 0.063882, 0.750846]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1106.5
  last_seen: 1106.5
  observations:
  - text: 6.406B
    confidence: 0.91
    position: [43.5515, 11.4429, 1.5065]
    normal: [0.1674, -0.9765, 0.1357]
    stamp: 1106.5
    reprojection_error_px: 0.21
- id: placard_7
  text: '6.408'
  text_confidence: 1.0
  position: [48.0873, 12.2033, 1.5016]
  normal: [-0.12, -0.8299, -0.5448]
  orientation: [0.876603, -0.063061, -0.034231, 0.475834]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1387.6
  last_seen: 1387.6
  observations:
  - text: '6.408'
    confidence: 0.81
    position: [48.0873, 12.2033, 1.5016]
    normal: [-0.12, -0.8299, -0.5448]
    stamp: 1387.6
    reprojection_error_px: 1.337
- id: placard_8
  text: '6.407'
  text_confidence: 1.0
  position: [48.7298, 9.4688, 1.5061]
  normal: [-0.1701, 0.9784, 0.1173]
  orientation: [-0.057098, 0.661886, 0.744661, -0.064238]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1398.3
  last_seen: 1398.3
  observations:
  - text: '6.407'
    confidence: 0.96
    position: [48.7298, 9.4688, 1.5061]
    normal: [-0.1701, 0.9784, 0.1173]
    stamp: 1398.3
    reprojection_error_px: 0.619
- id: placard_9
  text: '6.409'
  text_confidence: 1.0
  position: [53.2964, 10.3236, 1.5048]
  normal: [-0.1754, 0.9845, 0.0067]
  orientation: [-0.062061, 0.70199, 0.706721, -0.06248]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1437.7
  last_seen: 1437.7
  observations:
  - text: '6.409'
    confidence: 0.95
    position: [53.2964, 10.3236, 1.5048]
    normal: [-0.1754, 0.9845, 0.0067]
    stamp: 1437.7
    reprojection_error_px: 0.084
- id: placard_10
  text: '6.410'
  text_confidence: 1.0
  position: [55.6117, 13.5791, 1.5014]
  normal: [0.1982, -0.98, 0.0201]
  orientation: [0.696489, 0.069717, 0.071131, 0.710622]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1452.0
  last_seen: 1452.0
  observations:
  - text: '6.410'
    confidence: 0.96
    position: [55.6117, 13.5791, 1.5014]
    normal: [0.1982, -0.98, 0.0201]
    stamp: 1452.0
    reprojection_error_px: 0.06
- id: placard_11
  text: '6.409'
  text_confidence: 1.0
  position: [62.7561, 11.9853, 1.5064]
  normal: [-0.1804, 0.9743, 0.1346]
  orientation: [-0.060137, 0.655054, 0.750031, -0.068857]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1585.0
  last_seen: 1585.0
  observations:
  - text: '6.409'
    confidence: 0.96
    position: [62.7561, 11.9853, 1.5064]
    normal: [-0.1804, 0.9743, 0.1346]
    stamp: 1585.0
    reprojection_error_px: 0.349
- id: placard_12
  text: '6.411'
  text_confidence: 1.0
  position: [66.842, 12.7126, 1.5052]
  normal: [-0.1697, 0.9851, 0.0282]
  orientation: [-0.05937, 0.694545, 0.714391, -0.061066]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1601.1
  last_seen: 1601.1
  observations:
  - text: '6.411'
    confidence: 0.96
    position: [66.842, 12.7126, 1.5052]
    normal: [-0.1697, 0.9851, 0.0282]
    stamp: 1601.1
    reprojection_error_px: 0.567
- id: placard_13
  text: '6.411'
  text_confidence: 1.0
  position: [68.9063, 13.1023, 1.4982]
  normal: [-0.1751, 0.9845, -0.0053]
  orientation: [-0.062317, 0.70623, 0.702505, -0.061988]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1640.0
  last_seen: 1640.0
  observations:
  - text: '6.411'
    confidence: 0.96
    position: [68.9063, 13.1023, 1.4982]
    normal: [-0.1751, 0.9845, -0.0053]
    stamp: 1640.0
    reprojection_error_px: 0.17
- id: placard_14
  text: 6.412C
  text_confidence: 0.0
  position: [67.9311, 15.7011, 1.4927]
  normal: [0.2288, -0.952, 0.2035]
  orientation: [0.626687, 0.07424, 0.091257, 0.77034]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1680.4
  last_seen: 1680.4
  observations:
  - text: 6.412C
    confidence: 0.0
    position: [67.9311, 15.7011, 1.4927]
    normal: [0.2288, -0.952, 0.2035]
    stamp: 1680.4
    reprojection_error_px: 1.167
- id: placard_15
  text: '6.410'
  text_confidence: 1.0
  position: [61.3725, 14.612, 1.5055]
  normal: [0.1589, -0.9859, 0.0525]
  orientation: [0.686091, 0.054941, 0.057906, 0.723123]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1818.9
  last_seen: 1818.9
  observations:
  - text: '6.410'
    confidence: 0.96
    position: [61.3725, 14.612, 1.5055]
    normal: [0.1589, -0.9859, 0.0525]
    stamp: 1818.9
    reprojection_error_px: 1.495
- id: placard_16
  text: 6.301C
  text_confidence: 1.0
  position: [45.6785, 35.7629, 1.5051]
  normal: [0.9852, 0.1684, 0.0324]
  orientation: [0.448487, 0.531679, 0.549168, 0.46324]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2804.5
  last_seen: 2804.5
  observations:
  - text: 6.301C
    confidence: 0.92
    position: [45.6785, 35.7629, 1.5051]
    normal: [0.9852, 0.1684, 0.0324]
    stamp: 2804.5
    reprojection_error_px: 1.296
- id: placard_17
  text: '6.302'
  text_confidence: 1.0
  position: [50.6016, 21.5058, 1.5046]
  normal: [-0.9844, -0.1761, -0.0055]
  orientation: [0.543732, -0.455073, -0.45259, 0.540765]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3207.2
  last_seen: 3207.2
  observations:
  - text: '6.302'
    confidence: 0.96
    position: [50.6016, 21.5058, 1.5046]
    normal: [-0.9844, -0.1761, -0.0055]
    stamp: 3207.2
    reprojection_error_px: 0.256
- id: placard_18
  text: '6.413'
  text_confidence: 1.0
  position: [73.9255, 14.0247, 1.5058]
  normal: [-0.1917, 0.9814, 0.0119]
  orientation: [-0.067679, 0.699628, 0.70799, -0.068488]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3432.6
  last_seen: 3432.6
  observations:
  - text: '6.413'
    confidence: 0.96
    position: [73.9255, 14.0247, 1.5058]
    normal: [-0.1917, 0.9814, 0.0119]
    stamp: 3432.6
    reprojection_error_px: 0.293
- id: placard_19
  text: '6.414'
  text_confidence: 1.0
  position: [74.5506, 16.9998, 1.5086]
  normal: [0.2186, -0.9751, 0.0367]
  orientation: [0.689799, 0.076363, 0.079218, 0.715591]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3500.9
  last_seen: 3500.9
  observations:
  - text: '6.414'
    confidence: 0.96
    position: [74.5506, 16.9998, 1.5086]
    normal: [0.2186, -0.9751, 0.0367]
    stamp: 3500.9
    reprojection_error_px: 1.157
- id: placard_20
  text: '6.416'
  text_confidence: 1.0
  position: [85.434, 18.9445, 1.5059]
  normal: [0.1756, -0.9779, 0.1132]
  orientation: [0.663256, 0.059084, 0.066198, 0.743114]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3845.5
  last_seen: 3845.5
  observations:
  - text: '6.416'
    confidence: 0.96
    position: [85.434, 18.9445, 1.5059]
    normal: [0.1756, -0.9779, 0.1132]
    stamp: 3845.5
    reprojection_error_px: 0.983
- id: placard_21
  text: '6.416'
  text_confidence: 1.0
  position: [88.4407, 19.4576, 1.5062]
  normal: [0.189, -0.9719, 0.14]
  orientation: [0.652705, 0.062874, 0.072393, 0.75152]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4155.5
  last_seen: 4155.5
  observations:
  - text: '6.416'
    confidence: 0.96
    position: [88.4407, 19.4576, 1.5062]
    normal: [0.189, -0.9719, 0.14]
    stamp: 4155.5
    reprojection_error_px: 0.303
- id: placard_22
  text: '6.415'
  text_confidence: 1.0
  position: [89.4376, 16.6837, 1.5289]
  normal: [-0.5123, 0.7968, -0.3203]
  orientation: [-0.228976, 0.77956, 0.559343, -0.164293]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4166.6
  last_seen: 4166.6
  observations:
  - text: '6.415'
    confidence: 0.94
    position: [89.4376, 16.6837, 1.5289]
    normal: [-0.5123, 0.7968, -0.3203]
    stamp: 4166.6
    reprojection_error_px: 0.426
- id: placard_23
  text: '6.418'
  text_confidence: 1.0
  position: [90.2063, 19.7924, 1.5038]
  normal: [0.1581, -0.9869, -0.0322]
  orientation: [0.716138, 0.056994, 0.055187, 0.693436]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4224.3
  last_seen: 4224.3
  observations:
  - text: '6.418'
    confidence: 0.96
    position: [90.2063, 19.7924, 1.5038]
    normal: [0.1581, -0.9869, -0.0322]
    stamp: 4224.3
    reprojection_error_px: 0.072
- id: placard_24
  text: '6.422'
  text_confidence: 1.0
  position: [93.5091, 18.2241, 1.5083]
  normal: [-0.9652, -0.2332, 0.118]
  orientation: [0.521815, -0.410751, -0.462444, 0.587485]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4308.2
  last_seen: 4308.2
  observations:
  - text: '6.422'
    confidence: 0.95
    position: [93.5091, 18.2241, 1.5083]
    normal: [-0.9652, -0.2332, 0.118]
    stamp: 4308.2
    reprojection_error_px: 0.234
- id: placard_25
  text: '6.901'
  text_confidence: 1.0
  position: [78.6416, 30.2352, 1.499]
  normal: [0.9864, 0.1644, -0.0031]
  orientation: [0.457765, 0.540374, 0.538698, 0.456345]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4730.0
  last_seen: 4730.0
  observations:
  - text: '6.901'
    confidence: 0.96
    position: [78.6416, 30.2352, 1.499]
    normal: [0.9864, 0.1644, -0.0031]
    stamp: 4730.0
    reprojection_error_px: 0.1
- id: placard_26
  text: '6.901'
  text_confidence: 1.0
  position: [77.8888, 34.5734, 1.5043]
  normal: [0.9811, 0.1896, -0.0377]
  orientation: [0.458495, 0.555557, 0.534981, 0.441514]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4839.9
  last_seen: 4839.9
  observations:
  - text: '6.901'
    confidence: 0.96
    position: [77.8888, 34.5734, 1.5043]
    normal: [0.9811, 0.1896, -0.0377]
    stamp: 4839.9
    reprojection_error_px: 0.122
- id: placard_27
  text: 6.902A
  text_confidence: 1.0
  position: [78.7793, 39.9415, 1.5051]
  normal: [0.1704, -0.9848, 0.0347]
  orientation: [0.692185, 0.059457, 0.061557, 0.716628]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4855.1
  last_seen: 4855.1
  observations:
  - text: 6.902A
    confidence: 0.92
    position: [78.7793, 39.9415, 1.5051]
    normal: [0.1704, -0.9848, 0.0347]
    stamp: 4855.1
    reprojection_error_px: 1.255
- id: placard_28
  text: '6.304'
  text_confidence: 1.0
  position: [47.4927, 38.9321, 1.5057]
  normal: [-0.9796, -0.193, 0.0561]
  orientation: [0.530645, -0.436294, -0.46151, 0.561313]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5279.8
  last_seen: 5279.8
  observations:
  - text: '6.304'
    confidence: 0.96
    position: [47.4927, 38.9321, 1.5057]
    normal: [-0.9796, -0.193, 0.0561]
    stamp: 5279.8
    reprojection_error_px: 1.36
- id: placard_29
  text: '6.303'
  text_confidence: 1.0
  position: [44.9857, 39.6031, 1.5046]
  normal: [0.9818, 0.1881, -0.0275]
  orientation: [0.456678, 0.552452, 0.537454, 0.44428]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5289.6
  last_seen: 5289.6
  observations:
  - text: '6.303'
    confidence: 0.96
    position: [44.9857, 39.6031, 1.5046]
    normal: [0.9818, 0.1881, -0.0275]
    stamp: 5289.6
    reprojection_error_px: 0.263
- id: placard_30
  text: '6.306'
  text_confidence: 1.0
  position: [46.3418, 42.3977, 1.5046]
  normal: [0.1826, -0.9832, -0.0055]
  orientation: [0.706068, 0.064995, 0.064638, 0.702186]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5541.6
  last_seen: 5541.6
  observations:
  - text: '6.306'
    confidence: 0.96
    position: [46.3418, 42.3977, 1.5046]
    normal: [0.1826, -0.9832, -0.0055]
    stamp: 5541.6
    reprojection_error_px: 0.181
- id: placard_31
  text: '6.201'
  text_confidence: 1.0
  position: [16.984, 24.1757, 1.5027]
  normal: [0.7148, 0.3711, -0.5928]
  orientation: [0.463387, 0.762659, 0.385643, 0.234314]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6074.8
  last_seen: 6074.8
  observations:
  - text: '6.201'
    confidence: 0.54
    position: [16.984, 24.1757, 1.5027]
    normal: [0.7148, 0.3711, -0.5928]
    stamp: 6074.8
    reprojection_error_px: 1.56
- id: placard_32
  text: '6.202'
  text_confidence: 1.0
  position: [19.3474, 26.424, 1.503]
  normal: [-0.9742, -0.2132, -0.0746]
  orientation: [0.571029, -0.459572, -0.426493, 0.529927]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6086.4
  last_seen: 6086.4
  observations:
  - text: '6.202'
    confidence: 0.95
    position: [19.3474, 26.424, 1.503]
    normal: [-0.9742, -0.2132, -0.0746]
    stamp: 6086.4
    reprojection_error_px: 0.237
- id: placard_33
  text: '6.203'
  text_confidence: 1.0
  position: [15.8756, 30.3231, 1.5048]
  normal: [0.9839, 0.1781, 0.0152]
  orientation: [0.449827, 0.538587, 0.546814, 0.456699]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6166.6
  last_seen: 6166.6
  observations:
  - text: '6.203'
    confidence: 0.96
    position: [15.8756, 30.3231, 1.5048]
    normal: [0.9839, 0.1781, 0.0152]
    stamp: 6166.6
    reprojection_error_px: 0.459
- id: placard_34
  text: '6.202'
  text_confidence: 1.0
  position: [18.7907, 29.576, 1.5043]
  normal: [-0.9824, -0.1835, -0.0354]
  orientation: [0.553496, -0.459701, -0.443721, 0.534256]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6188.0
  last_seen: 6188.0
  observations:
  - text: '6.202'
    confidence: 0.96
    position: [18.7907, 29.576, 1.5043]
    normal: [-0.9824, -0.1835, -0.0354]
    stamp: 6188.0
    reprojection_error_px: 0.245
- id: placard_35
  text: '6.204'
  text_confidence: 1.0
  position: [15.8705, 34.104, 1.5053]
  normal: [0.1848, -0.9818, 0.043]
  orientation: [0.688757, 0.064243, 0.067066, 0.719019]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6506.5
  last_seen: 6506.5
  observations:
  - text: '6.204'
    confidence: 0.96
    position: [15.8705, 34.104, 1.5053]
    normal: [0.1848, -0.9818, 0.043]
    stamp: 6506.5
    reprojection_error_px: 0.545
- id: placard_36
  text: '6.401'
  text_confidence: 1.0
  position: [13.2931, 3.1203, 1.5056]
  normal: [-0.1937, 0.9783, 0.0731]
  orientation: [-0.066434, 0.677538, 0.728985, -0.071478]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6979.2
  last_seen: 6979.2
  observations:
  - text: '6.401'
    confidence: 0.96
    position: [13.2931, 3.1203, 1.5056]
    normal: [-0.1937, 0.9783, 0.0731]
    stamp: 6979.2
    reprojection_error_px: 1.305
- id: placard_37
  text: '6.420'
  text_confidence: 1.0
  position: [11.0342, 4.8246, 1.5044]
  normal: [0.9831, 0.1821, -0.0205]
  orientation: [0.456789, 0.549172, 0.538031, 0.447523]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6990.3
  last_seen: 6990.3
  observations:
  - text: '6.420'
    confidence: 0.96
    position: [11.0342, 4.8246, 1.5044]
    normal: [0.9831, 0.1821, -0.0205]
    stamp: 6990.3
    reprojection_error_px: 0.121
