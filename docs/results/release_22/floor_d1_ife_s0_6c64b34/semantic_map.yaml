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
  position: [90.2113, 19.7852, 1.5013]
  normal: [0.4391, -0.8435, -0.3094]
  orientation: [0.785941, 0.192326, 0.139676, 0.570787]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 4224.3
  last_seen: 4445.0
  observations:
  - text: '6.418'
    confidence: 0.96
    position: [90.2063, 19.7924, 1.5038]
    normal: [0.1581, -0.9869, -0.0322]
    stamp: 4224.3
    reprojection_error_px: 0.072
  - text: '6.418'
    confidence: 0.87
    position: [90.2169, 19.7772, 1.4985]
    normal: [0.6588, -0.5116, -0.5516]
    stamp: 4445.0
    reprojection_error_px: 0.992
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
  position: [78.6182, 30.2276, 1.5085]
  normal: [0.9666, 0.2221, 0.1281]
  orientation: [0.411289, 0.516516, 0.587525, 0.467832]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4679.1
  last_seen: 4679.1
  observations:
  - text: '6.901'
    confidence: 0.96
    position: [78.6182, 30.2276, 1.5085]
    normal: [0.9666, 0.2221, 0.1281]
    stamp: 4679.1
    reprojection_error_px: 0.257
- id: placard_26
  text: '6.901'
  text_confidence: 1.0
  position: [77.8874, 34.5704, 1.5048]
  normal: [0.9845, 0.1727, -0.0318]
  orientation: [0.461921, 0.550034, 0.532803, 0.447451]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4812.5
  last_seen: 4812.5
  observations:
  - text: '6.901'
    confidence: 0.96
    position: [77.8874, 34.5704, 1.5048]
    normal: [0.9845, 0.1727, -0.0318]
    stamp: 4812.5
    reprojection_error_px: 0.399
- id: placard_27
  text: 6.902A
  text_confidence: 1.0
  position: [78.7793, 39.9413, 1.5062]
  normal: [0.18, -0.9744, 0.1346]
  orientation: [0.655058, 0.060005, 0.068707, 0.750052]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4872.2
  last_seen: 4872.2
  observations:
  - text: 6.902A
    confidence: 0.91
    position: [78.7793, 39.9413, 1.5062]
    normal: [0.18, -0.9744, 0.1346]
    stamp: 4872.2
    reprojection_error_px: 0.214
- id: placard_28
  text: '6.304'
  text_confidence: 1.0
  position: [47.4911, 38.9309, 1.5039]
  normal: [-0.9792, -0.1859, -0.0808]
  orientation: [0.566207, -0.468827, -0.432369, 0.522176]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5307.3
  last_seen: 5307.3
  observations:
  - text: '6.304'
    confidence: 0.96
    position: [47.4911, 38.9309, 1.5039]
    normal: [-0.9792, -0.1859, -0.0808]
    stamp: 5307.3
    reprojection_error_px: 0.159
- id: placard_29
  text: '6.306'
  text_confidence: 1.0
  position: [46.3425, 42.3854, 1.501]
  normal: [0.1583, -0.9873, 0.0153]
  orientation: [0.699471, 0.055718, 0.056575, 0.710236]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5319.1
  last_seen: 5319.1
  observations:
  - text: '6.306'
    confidence: 0.96
    position: [46.3425, 42.3854, 1.501]
    normal: [0.1583, -0.9873, 0.0153]
    stamp: 5319.1
    reprojection_error_px: 0.15
- id: placard_30
  text: '6.303'
  text_confidence: 1.0
  position: [44.9859, 39.6003, 1.5061]
  normal: [0.9772, 0.1808, 0.1114]
  orientation: [0.42631, 0.512399, 0.573056, 0.476775]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5331.3
  last_seen: 5331.3
  observations:
  - text: '6.303'
    confidence: 0.96
    position: [44.9859, 39.6003, 1.5061]
    normal: [0.9772, 0.1808, 0.1114]
    stamp: 5331.3
    reprojection_error_px: 0.786
- id: placard_31
  text: '6.201'
  text_confidence: 1.0
  position: [16.9862, 24.1768, 1.5019]
  normal: [0.9892, 0.1435, 0.0312]
  orientation: [0.455438, 0.526303, 0.542968, 0.469859]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6078.5
  last_seen: 6078.5
  observations:
  - text: '6.201'
    confidence: 0.96
    position: [16.9862, 24.1768, 1.5019]
    normal: [0.9892, 0.1435, 0.0312]
    stamp: 6078.5
    reprojection_error_px: 0.279
- id: placard_32
  text: '6.202'
  text_confidence: 1.0
  position: [19.3388, 26.4234, 1.5012]
  normal: [-0.9871, -0.1595, 0.0168]
  orientation: [0.533842, -0.454525, -0.462245, 0.542908]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6090.9
  last_seen: 6090.9
  observations:
  - text: '6.202'
    confidence: 0.96
    position: [19.3388, 26.4234, 1.5012]
    normal: [-0.9871, -0.1595, 0.0168]
    stamp: 6090.9
    reprojection_error_px: 0.115
- id: placard_33
  text: '6.202'
  text_confidence: 1.0
  position: [18.7909, 29.5768, 1.5044]
  normal: [-0.9833, -0.181, -0.0168]
  orientation: [0.547911, -0.456272, -0.448678, 0.538792]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6123.1
  last_seen: 6123.1
  observations:
  - text: '6.202'
    confidence: 0.82
    position: [18.7909, 29.5768, 1.5044]
    normal: [-0.9833, -0.181, -0.0168]
    stamp: 6123.1
    reprojection_error_px: 1.293
- id: placard_34
  text: '6.203'
  text_confidence: 1.0
  position: [15.876, 30.3251, 1.5052]
  normal: [0.9862, 0.1625, 0.0327]
  orientation: [0.450006, 0.530219, 0.547864, 0.464982]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6177.7
  last_seen: 6177.7
  observations:
  - text: '6.203'
    confidence: 0.95
    position: [15.876, 30.3251, 1.5052]
    normal: [0.9862, 0.1625, 0.0327]
    stamp: 6177.7
    reprojection_error_px: 1.715
- id: placard_35
  text: '6.204'
  text_confidence: 1.0
  position: [15.8721, 34.1042, 1.5049]
  normal: [0.1743, -0.9846, -0.0124]
  orientation: [0.708739, 0.062246, 0.061481, 0.700025]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6265.2
  last_seen: 6265.2
  observations:
  - text: '6.204'
    confidence: 0.96
    position: [15.8721, 34.1042, 1.5049]
    normal: [0.1743, -0.9846, -0.0124]
    stamp: 6265.2
    reprojection_error_px: 0.084
- id: placard_36
  text: '6.401'
  text_confidence: 1.0
  position: [13.2932, 3.1209, 1.5048]
  normal: [-0.1802, 0.9835, 0.0184]
  orientation: [-0.063405, 0.697713, 0.710637, -0.064579]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6963.0
  last_seen: 6963.0
  observations:
  - text: '6.401'
    confidence: 0.95
    position: [13.2932, 3.1209, 1.5048]
    normal: [-0.1802, 0.9835, 0.0184]
    stamp: 6963.0
    reprojection_error_px: 0.918
- id: placard_37
  text: '6.420'
  text_confidence: 1.0
  position: [11.0316, 4.8219, 1.5067]
  normal: [0.973, 0.1941, 0.1245]
  orientation: [0.41959, 0.511554, 0.579761, 0.475535]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 7005.3
  last_seen: 7005.3
  observations:
  - text: '6.420'
    confidence: 0.96
    position: [11.0316, 4.8219, 1.5067]
    normal: [0.973, 0.1941, 0.1245]
    stamp: 7005.3
    reprojection_error_px: 0.195
