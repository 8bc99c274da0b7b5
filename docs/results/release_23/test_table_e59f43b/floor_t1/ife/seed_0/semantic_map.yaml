format_version: 1
frame_id: map
placards:
- id: placard_0
  text: 4.509A
  text_confidence: 1.0
  position: [39.4562, 7.5555, 1.5076]
  normal: [-0.1416, 0.9846, 0.1028]
  orientation: [-0.047787, 0.668066, 0.740673, -0.052981]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 20.0
  last_seen: 20.0
  observations:
  - text: 4.509A
    confidence: 0.92
    position: [39.4562, 7.5555, 1.5076]
    normal: [-0.1416, 0.9846, 0.1028]
    stamp: 20.0
    reprojection_error_px: 0.922
- id: placard_1
  text: '4.508'
  text_confidence: 1.0
  position: [36.208, 9.8699, 1.5047]
  normal: [0.1397, -0.9902, -0.0023]
  orientation: [0.706193, 0.049568, 0.049453, 0.704549]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 60.3
  last_seen: 60.3
  observations:
  - text: '4.508'
    confidence: 0.96
    position: [36.208, 9.8699, 1.5047]
    normal: [0.1397, -0.9902, -0.0023]
    stamp: 60.3
    reprojection_error_px: 0.239
- id: placard_2
  text: '4.507'
  text_confidence: 1.0
  position: [38.0183, 7.3542, 1.5071]
  normal: [-0.1009, 0.9936, 0.0511]
  orientation: [-0.034839, 0.687933, 0.72401, -0.036666]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 132.7
  last_seen: 132.7
  observations:
  - text: '4.507'
    confidence: 0.96
    position: [38.0183, 7.3542, 1.5071]
    normal: [-0.1009, 0.9936, 0.0511]
    stamp: 132.7
    reprojection_error_px: 1.044
- id: placard_3
  text: '4.505'
  text_confidence: 1.0
  position: [33.0132, 6.7033, 1.5028]
  normal: [-0.1192, 0.9905, -0.068]
  orientation: [-0.043746, 0.729428, 0.681433, -0.040868]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 231.9
  last_seen: 7135.5
  observations:
  - text: '4.505'
    confidence: 0.95
    position: [33.0168, 6.6961, 1.5035]
    normal: [-0.1115, 0.9908, -0.0768]
    stamp: 231.9
    reprojection_error_px: 0.143
  - text: '4.505'
    confidence: 0.0
    position: [32.9458, 6.8405, 1.4894]
    normal: [-0.2632, 0.9594, 0.1016]
    stamp: 7135.5
    reprojection_error_px: 0.243
- id: placard_4
  text: '4.506'
  text_confidence: 1.0
  position: [31.1033, 9.1718, 1.5048]
  normal: [0.1409, -0.9899, -0.0173]
  orientation: [0.71142, 0.050362, 0.049497, 0.69921]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 307.8
  last_seen: 307.8
  observations:
  - text: '4.506'
    confidence: 0.96
    position: [31.1033, 9.1718, 1.5048]
    normal: [0.1409, -0.9899, -0.0173]
    stamp: 307.8
    reprojection_error_px: 0.888
- id: placard_5
  text: '4.506'
  text_confidence: 1.0
  position: [28.3318, 8.7731, 1.5054]
  normal: [0.1275, -0.9903, 0.0553]
  orientation: [0.685875, 0.043957, 0.046458, 0.724903]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 320.8
  last_seen: 320.8
  observations:
  - text: '4.506'
    confidence: 0.84
    position: [28.3318, 8.7731, 1.5054]
    normal: [0.1275, -0.9903, 0.0553]
    stamp: 320.8
    reprojection_error_px: 1.43
- id: placard_6
  text: '4.503'
  text_confidence: 1.0
  position: [26.9746, 5.7836, 1.5121]
  normal: [-0.3764, 0.866, -0.3291]
  orientation: [-0.165937, 0.798131, 0.567056, -0.117895]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 335.3
  last_seen: 335.3
  observations:
  - text: '4.503'
    confidence: 0.95
    position: [26.9746, 5.7836, 1.5121]
    normal: [-0.3764, 0.866, -0.3291]
    stamp: 335.3
    reprojection_error_px: 1.401
- id: placard_7
  text: '4.504'
  text_confidence: 1.0
  position: [23.3291, 8.0736, 1.5067]
  normal: [0.1483, -0.9792, 0.1381]
  orientation: [0.654599, 0.049286, 0.056638, 0.752238]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 511.9
  last_seen: 511.9
  observations:
  - text: '4.504'
    confidence: 0.96
    position: [23.3291, 8.0736, 1.5067]
    normal: [0.1483, -0.9792, 0.1381]
    stamp: 511.9
    reprojection_error_px: 0.232
- id: placard_8
  text: '4.501'
  text_confidence: 1.0
  position: [17.7216, 4.5082, 1.5038]
  normal: [-0.1349, 0.9881, -0.0738]
  orientation: [-0.04967, 0.731066, 0.678931, -0.046128]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 560.2
  last_seen: 560.2
  observations:
  - text: '4.501'
    confidence: 0.95
    position: [17.7216, 4.5082, 1.5038]
    normal: [-0.1349, 0.9881, -0.0738]
    stamp: 560.2
    reprojection_error_px: 0.151
- id: placard_9
  text: '4.502'
  text_confidence: 1.0
  position: [17.9314, 7.3221, 1.5045]
  normal: [0.1392, -0.99, -0.0215]
  orientation: [0.712917, 0.049872, 0.048812, 0.697767]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 569.2
  last_seen: 569.2
  observations:
  - text: '4.502'
    confidence: 0.96
    position: [17.9314, 7.3221, 1.5045]
    normal: [0.1392, -0.99, -0.0215]
    stamp: 569.2
    reprojection_error_px: 0.062
- id: placard_10
  text: '4.524'
  text_confidence: 1.0
  position: [11.6952, 4.3489, 1.5062]
  normal: [0.9825, 0.1334, 0.1303]
  orientation: [0.433789, 0.496681, 0.566208, 0.494513]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 705.3
  last_seen: 705.3
  observations:
  - text: '4.524'
    confidence: 0.96
    position: [11.6952, 4.3489, 1.5062]
    normal: [0.9825, 0.1334, 0.1303]
    stamp: 705.3
    reprojection_error_px: 0.216
- id: placard_11
  text: '4.502'
  text_confidence: 1.0
  position: [13.3277, 6.6771, 1.5058]
  normal: [0.1049, -0.9916, -0.0757]
  orientation: [0.732354, 0.038627, 0.035807, 0.678884]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 743.3
  last_seen: 743.3
  observations:
  - text: '4.502'
    confidence: 0.72
    position: [13.3277, 6.6771, 1.5058]
    normal: [0.1049, -0.9916, -0.0757]
    stamp: 743.3
    reprojection_error_px: 1.178
- id: placard_12
  text: '4.510'
  text_confidence: 1.0
  position: [45.1647, 11.1418, 1.5131]
  normal: [0.1335, -0.9873, 0.086]
  orientation: [0.674474, 0.045408, 0.049499, 0.735236]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1579.3
  last_seen: 1579.3
  observations:
  - text: '4.510'
    confidence: 0.96
    position: [45.1647, 11.1418, 1.5131]
    normal: [0.1335, -0.9873, 0.086]
    stamp: 1579.3
    reprojection_error_px: 0.139
- id: placard_13
  text: '4.511'
  text_confidence: 1.0
  position: [50.1536, 9.0579, 1.5055]
  normal: [-0.1453, 0.9881, 0.0503]
  orientation: [-0.050251, 0.687262, 0.72274, -0.052845]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1638.1
  last_seen: 1638.1
  observations:
  - text: '4.511'
    confidence: 0.96
    position: [50.1536, 9.0579, 1.5055]
    normal: [-0.1453, 0.9881, 0.0503]
    stamp: 1638.1
    reprojection_error_px: 1.382
- id: placard_14
  text: 4.513A
  text_confidence: 1.0
  position: [55.7945, 9.856, 1.507]
  normal: [-0.1088, 0.9855, 0.1301]
  orientation: [-0.036244, 0.658507, 0.750565, -0.041311]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1994.4
  last_seen: 1994.4
  observations:
  - text: 4.513A
    confidence: 0.91
    position: [55.7945, 9.856, 1.507]
    normal: [-0.1088, 0.9855, 0.1301]
    stamp: 1994.4
    reprojection_error_px: 0.321
- id: placard_15
  text: '4.515'
  text_confidence: 1.0
  position: [63.1797, 10.8568, 1.5045]
  normal: [-0.1431, 0.9894, -0.0234]
  orientation: [-0.051311, 0.713493, 0.696981, -0.050123]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2171.8
  last_seen: 2171.8
  observations:
  - text: '4.515'
    confidence: 0.96
    position: [63.1797, 10.8568, 1.5045]
    normal: [-0.1431, 0.9894, -0.0234]
    stamp: 2171.8
    reprojection_error_px: 0.314
- id: placard_16
  text: '4.515'
  text_confidence: 1.0
  position: [66.0008, 11.2479, 1.5068]
  normal: [-0.1562, 0.983, -0.0969]
  orientation: [-0.05829, 0.738275, 0.669891, -0.052891]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2213.6
  last_seen: 2213.6
  observations:
  - text: '4.515'
    confidence: 0.96
    position: [66.0008, 11.2479, 1.5068]
    normal: [-0.1562, 0.983, -0.0969]
    stamp: 2213.6
    reprojection_error_px: 0.168
- id: placard_17
  text: '4.512'
  text_confidence: 1.0
  position: [67.4039, 14.2286, 1.5057]
  normal: [0.1362, -0.9872, 0.0832]
  orientation: [0.675468, 0.046378, 0.050411, 0.734201]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2228.4
  last_seen: 2228.4
  observations:
  - text: '4.512'
    confidence: 0.96
    position: [67.4039, 14.2286, 1.5057]
    normal: [0.1362, -0.9872, 0.0832]
    stamp: 2228.4
    reprojection_error_px: 0.289
- id: placard_18
  text: '4.601'
  text_confidence: 1.0
  position: [68.7921, 23.9548, 1.5043]
  normal: [0.9903, 0.1273, -0.056]
  orientation: [0.479937, 0.545566, 0.515843, 0.453789]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3010.3
  last_seen: 3010.3
  observations:
  - text: '4.601'
    confidence: 0.96
    position: [68.7921, 23.9548, 1.5043]
    normal: [0.9903, 0.1273, -0.056]
    stamp: 3010.3
    reprojection_error_px: 0.085
- id: placard_19
  text: '4.602'
  text_confidence: 1.0
  position: [71.2455, 26.9603, 1.5159]
  normal: [-0.912, -0.337, -0.2337]
  orientation: [0.644468, -0.448916, -0.353791, 0.507905]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3051.7
  last_seen: 3051.7
  observations:
  - text: '4.602'
    confidence: 0.96
    position: [71.2455, 26.9603, 1.5159]
    normal: [-0.912, -0.337, -0.2337]
    stamp: 3051.7
    reprojection_error_px: 0.965
- id: placard_20
  text: 4.603B
  text_confidence: 1.0
  position: [67.8421, 30.7378, 1.5065]
  normal: [0.9812, 0.1673, 0.0965]
  orientation: [0.433481, 0.513637, 0.565868, 0.477561]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3068.6
  last_seen: 3068.6
  observations:
  - text: 4.603B
    confidence: 0.92
    position: [67.8421, 30.7378, 1.5065]
    normal: [0.9812, 0.1673, 0.0965]
    stamp: 3068.6
    reprojection_error_px: 1.058
- id: placard_21
  text: '4.601'
  text_confidence: 1.0
  position: [68.3747, 26.3705, 1.5278]
  normal: [0.9848, 0.1574, -0.0729]
  orientation: [0.475282, 0.557288, 0.518027, 0.441798]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3186.0
  last_seen: 3186.0
  observations:
  - text: '4.601'
    confidence: 0.96
    position: [68.3747, 26.3705, 1.5278]
    normal: [0.9848, 0.1574, -0.0729]
    stamp: 3186.0
    reprojection_error_px: 0.158
- id: placard_22
  text: '4.605'
  text_confidence: 1.0
  position: [66.6373, 39.2542, 1.5077]
  normal: [0.9833, 0.1655, 0.0754]
  orientation: [0.439076, 0.51916, 0.559882, 0.473516]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3520.5
  last_seen: 3520.5
  observations:
  - text: '4.605'
    confidence: 0.96
    position: [66.6373, 39.2542, 1.5077]
    normal: [0.9833, 0.1655, 0.0754]
    stamp: 3520.5
    reprojection_error_px: 0.995
- id: placard_23
  text: '4.604'
  text_confidence: 1.0
  position: [66.7958, 58.3613, 1.5019]
  normal: [-0.9839, -0.1726, 0.0454]
  orientation: [0.529046, -0.444301, -0.464958, 0.553643]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4165.2
  last_seen: 4165.2
  observations:
  - text: '4.604'
    confidence: 0.95
    position: [66.7958, 58.3613, 1.5019]
    normal: [-0.9839, -0.1726, 0.0454]
    stamp: 4165.2
    reprojection_error_px: 0.511
- id: placard_24
  text: '4.607'
  text_confidence: 1.0
  position: [63.5938, 61.0443, 1.5064]
  normal: [0.9878, 0.1183, 0.1012]
  orientation: [0.444948, 0.501434, 0.555012, 0.492491]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4571.8
  last_seen: 4571.8
  observations:
  - text: '4.607'
    confidence: 0.96
    position: [63.5938, 61.0443, 1.5064]
    normal: [0.9878, 0.1183, 0.1012]
    stamp: 4571.8
    reprojection_error_px: 0.89
- id: placard_25
  text: 4.606B
  text_confidence: 1.0
  position: [65.5101, 62.3447, 1.5075]
  normal: [0.1718, -0.9767, 0.1284]
  orientation: [0.657634, 0.057396, 0.065309, 0.748303]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4630.1
  last_seen: 4630.1
  observations:
  - text: 4.606B
    confidence: 0.9
    position: [65.5101, 62.3447, 1.5075]
    normal: [0.1718, -0.9767, 0.1284]
    stamp: 4630.1
    reprojection_error_px: 0.247
- id: placard_26
  text: '4.517'
  text_confidence: 1.0
  position: [78.1898, 12.9454, 1.5077]
  normal: [0.0504, 0.973, -0.2251]
  orientation: [0.020257, 0.782409, 0.622227, 0.01611]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4948.0
  last_seen: 4948.0
  observations:
  - text: '4.517'
    confidence: 0.96
    position: [78.1898, 12.9454, 1.5077]
    normal: [0.0504, 0.973, -0.2251]
    stamp: 4948.0
    reprojection_error_px: 0.359
- id: placard_27
  text: '4.519'
  text_confidence: 1.0
  position: [86.2532, 14.0945, 1.5106]
  normal: [-0.1238, 0.9864, 0.1082]
  orientation: [-0.041645, 0.666454, 0.742933, -0.046424]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5319.1
  last_seen: 5319.1
  observations:
  - text: '4.519'
    confidence: 0.95
    position: [86.2532, 14.0945, 1.5106]
    normal: [-0.1238, 0.9864, 0.1082]
    stamp: 5319.1
    reprojection_error_px: 0.199
- id: placard_28
  text: '4.514'
  text_confidence: 1.0
  position: [89.6792, 17.3724, 1.5047]
  normal: [0.13, -0.9914, -0.0177]
  orientation: [0.711829, 0.046481, 0.045664, 0.699324]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5516.0
  last_seen: 5516.0
  observations:
  - text: '4.514'
    confidence: 0.95
    position: [89.6792, 17.3724, 1.5047]
    normal: [0.13, -0.9914, -0.0177]
    stamp: 5516.0
    reprojection_error_px: 0.125
- id: placard_29
  text: '4.521'
  text_confidence: 1.0
  position: [89.6161, 14.7402, 1.4874]
  normal: [0.7098, 0.6954, -0.1125]
  orientation: [0.288944, 0.687562, 0.614134, 0.258086]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5584.3
  last_seen: 5584.3
  observations:
  - text: '4.521'
    confidence: 0.67
    position: [89.6161, 14.7402, 1.4874]
    normal: [0.7098, 0.6954, -0.1125]
    stamp: 5584.3
    reprojection_error_px: 0.205
- id: placard_30
  text: 4.523C
  text_confidence: 0.0
  position: [95.6125, 15.4329, 1.4978]
  normal: [-0.0865, 0.9913, 0.0993]
  orientation: [-0.029207, 0.670436, 0.74069, -0.032267]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5606.0
  last_seen: 5606.0
  observations:
  - text: 4.523C
    confidence: 0.0
    position: [95.6125, 15.4329, 1.4978]
    normal: [-0.0865, 0.9913, 0.0993]
    stamp: 5606.0
    reprojection_error_px: 0.986
- id: placard_31
  text: '4.516'
  text_confidence: 1.0
  position: [92.8492, 17.822, 1.5054]
  normal: [0.1326, -0.9898, 0.0523]
  orientation: [0.686844, 0.045789, 0.04825, 0.723754]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5681.5
  last_seen: 5681.5
  observations:
  - text: '4.516'
    confidence: 0.96
    position: [92.8492, 17.822, 1.5054]
    normal: [0.1326, -0.9898, 0.0523]
    stamp: 5681.5
    reprojection_error_px: 0.82
- id: placard_32
  text: '4.518'
  text_confidence: 1.0
  position: [97.5552, 18.4697, 1.504]
  normal: [0.1304, -0.9903, -0.0485]
  orientation: [0.722485, 0.047368, 0.045125, 0.688284]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5799.9
  last_seen: 5799.9
  observations:
  - text: '4.518'
    confidence: 0.96
    position: [97.5552, 18.4697, 1.504]
    normal: [0.1304, -0.9903, -0.0485]
    stamp: 5799.9
    reprojection_error_px: 0.202
- id: placard_33
  text: '4.520'
  text_confidence: 1.0
  position: [100.0299, 18.821, 1.5044]
  normal: [0.1295, -0.9913, -0.022]
  orientation: [0.713336, 0.046381, 0.045372, 0.697812]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5871.2
  last_seen: 5871.2
  observations:
  - text: '4.520'
    confidence: 0.96
    position: [100.0299, 18.821, 1.5044]
    normal: [0.1295, -0.9913, -0.022]
    stamp: 5871.2
    reprojection_error_px: 0.721
- id: placard_34
  text: 4.525C
  text_confidence: 1.0
  position: [104.8211, 16.7109, 1.5031]
  normal: [-0.1165, 0.9899, -0.081]
  orientation: [-0.043033, 0.733941, 0.676686, -0.039676]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6062.9
  last_seen: 6062.9
  observations:
  - text: 4.525C
    confidence: 0.88
    position: [104.8211, 16.7109, 1.5031]
    normal: [-0.1165, 0.9899, -0.081]
    stamp: 6062.9
    reprojection_error_px: 0.268
- id: placard_35
  text: '4.520'
  text_confidence: 1.0
  position: [106.0724, 19.6732, 1.5047]
  normal: [0.1387, -0.9903, -0.0053]
  orientation: [0.707251, 0.049273, 0.049014, 0.703538]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6074.2
  last_seen: 6074.2
  observations:
  - text: '4.520'
    confidence: 0.96
    position: [106.0724, 19.6732, 1.5047]
    normal: [0.1387, -0.9903, -0.0053]
    stamp: 6074.2
    reprojection_error_px: 0.283
- id: placard_36
  text: 4.523C
  text_confidence: 1.0
  position: [102.0426, 16.3597, 1.5045]
  normal: [-0.1113, 0.993, -0.0389]
  orientation: [-0.040185, 0.719604, 0.692143, -0.038651]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6093.2
  last_seen: 6093.2
  observations:
  - text: 4.523C
    confidence: 0.87
    position: [102.0426, 16.3597, 1.5045]
    normal: [-0.1113, 0.993, -0.0389]
    stamp: 6093.2
    reprojection_error_px: 1.229
- id: placard_37
  text: '4.522'
  text_confidence: 1.0
  position: [107.96, 19.9011, 1.4976]
  normal: [0.1378, -0.9905, -0.0014]
  orientation: [0.705916, 0.048862, 0.048793, 0.704921]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6786.4
  last_seen: 6786.4
  observations:
  - text: '4.522'
    confidence: 0.95
    position: [107.96, 19.9011, 1.4976]
    normal: [0.1378, -0.9905, -0.0014]
    stamp: 6786.4
    reprojection_error_px: 0.003
- id: placard_38
  text: '4.526'
  text_confidence: 0.0
  position: [110.5172, 19.8958, 1.4884]
  normal: [-0.9426, -0.1634, 0.2913]
  orientation: [0.455451, -0.383289, -0.517383, 0.614791]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6812.1
  last_seen: 6812.1
  observations:
  - text: '4.526'
    confidence: 0.0
    position: [110.5172, 19.8958, 1.4884]
    normal: [-0.9426, -0.1634, 0.2913]
    stamp: 6812.1
    reprojection_error_px: 0.2
