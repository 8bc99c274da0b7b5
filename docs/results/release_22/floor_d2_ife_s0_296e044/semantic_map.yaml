format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '1.405'
  text_confidence: 1.0
  position: [36.0468, 5.9389, 1.5057]
  normal: [-0.2, 0.9771, 0.0724]
  orientation: [-0.068633, 0.677578, 0.728514, -0.073792]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 12.3
  last_seen: 12.3
  observations:
  - text: '1.405'
    confidence: 0.96
    position: [36.0468, 5.9389, 1.5057]
    normal: [-0.2, 0.9771, 0.0724]
    stamp: 12.3
    reprojection_error_px: 0.885
- id: placard_1
  text: '1.406'
  text_confidence: 1.0
  position: [34.1826, 8.1443, 1.5055]
  normal: [0.1923, -0.9813, -0.0113]
  orientation: [0.707781, 0.068698, 0.067923, 0.699795]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 26.1
  last_seen: 26.1
  observations:
  - text: '1.406'
    confidence: 0.55
    position: [34.1826, 8.1443, 1.5055]
    normal: [0.1923, -0.9813, -0.0113]
    stamp: 26.1
    reprojection_error_px: 1.563
- id: placard_2
  text: '1.404'
  text_confidence: 1.0
  position: [31.7779, 7.6744, 1.5057]
  normal: [0.1825, -0.978, 0.1013]
  orientation: [0.667486, 0.061759, 0.068366, 0.7389]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 38.1
  last_seen: 38.1
  observations:
  - text: '1.404'
    confidence: 0.95
    position: [31.7779, 7.6744, 1.5057]
    normal: [0.1825, -0.978, 0.1013]
    stamp: 38.1
    reprojection_error_px: 1.136
- id: placard_3
  text: '1.402'
  text_confidence: 1.0
  position: [27.8537, 6.9018, 1.5064]
  normal: [0.1904, -0.9732, 0.1287]
  orientation: [0.656974, 0.063648, 0.072439, 0.747721]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 87.8
  last_seen: 87.8
  observations:
  - text: '1.402'
    confidence: 0.95
    position: [27.8537, 6.9018, 1.5064]
    normal: [0.1904, -0.9732, 0.1287]
    stamp: 87.8
    reprojection_error_px: 0.213
- id: placard_4
  text: 1.403B
  text_confidence: 1.0
  position: [27.0227, 4.1472, 1.5063]
  normal: [-0.1886, 0.9706, 0.1496]
  orientation: [-0.062483, 0.649068, 0.754671, -0.072649]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 229.1
  last_seen: 229.1
  observations:
  - text: 1.403B
    confidence: 0.91
    position: [27.0227, 4.1472, 1.5063]
    normal: [-0.1886, 0.9706, 0.1496]
    stamp: 229.1
    reprojection_error_px: 0.233
- id: placard_5
  text: '1.402'
  text_confidence: 1.0
  position: [22.1601, 5.7789, 1.5062]
  normal: [0.2137, -0.9763, 0.0338]
  orientation: [0.691033, 0.074761, 0.07733, 0.714776]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 346.6
  last_seen: 346.6
  observations:
  - text: '1.402'
    confidence: 0.58
    position: [22.1601, 5.7789, 1.5062]
    normal: [0.2137, -0.9763, 0.0338]
    stamp: 346.6
    reprojection_error_px: 0.406
- id: placard_6
  text: 1.401B
  text_confidence: 1.0
  position: [18.6415, 2.4669, 1.506]
  normal: [-0.2179, 0.9748, 0.0473]
  orientation: [-0.075742, 0.686022, 0.719257, -0.079411]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 364.7
  last_seen: 364.7
  observations:
  - text: 1.401B
    confidence: 0.91
    position: [18.6415, 2.4669, 1.506]
    normal: [-0.2179, 0.9748, 0.0473]
    stamp: 364.7
    reprojection_error_px: 1.592
- id: placard_7
  text: '1.424'
  text_confidence: 1.0
  position: [15.5085, 3.8181, 1.504]
  normal: [0.981, 0.1806, -0.0707]
  orientation: [0.468191, 0.562252, 0.523833, 0.436199]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 376.0
  last_seen: 376.0
  observations:
  - text: '1.424'
    confidence: 0.96
    position: [15.5085, 3.8181, 1.504]
    normal: [0.981, 0.1806, -0.0707]
    stamp: 376.0
    reprojection_error_px: 0.315
- id: placard_8
  text: 1.501B
  text_confidence: 1.0
  position: [14.7607, 8.8184, 1.5043]
  normal: [0.9801, 0.1929, -0.0473]
  orientation: [0.459646, 0.558925, 0.533061, 0.438376]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 539.8
  last_seen: 539.8
  observations:
  - text: 1.501B
    confidence: 0.91
    position: [14.7607, 8.8184, 1.5043]
    normal: [0.9801, 0.1929, -0.0473]
    stamp: 539.8
    reprojection_error_px: 0.086
- id: placard_9
  text: 1.501B
  text_confidence: 1.0
  position: [13.7045, 14.4207, 1.5041]
  normal: [0.9779, 0.2008, -0.0579]
  orientation: [0.459643, 0.563617, 0.53189, 0.43377]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 696.5
  last_seen: 696.5
  observations:
  - text: 1.501B
    confidence: 0.89
    position: [13.7045, 14.4207, 1.5041]
    normal: [0.9779, 0.2008, -0.0579]
    stamp: 696.5
    reprojection_error_px: 0.232
- id: placard_10
  text: 1.502B
  text_confidence: 1.0
  position: [15.6157, 15.004, 1.505]
  normal: [-0.9805, -0.1954, 0.0192]
  orientation: [0.541405, -0.444159, -0.452774, 0.551906]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 704.3
  last_seen: 704.3
  observations:
  - text: 1.502B
    confidence: 0.92
    position: [15.6157, 15.004, 1.505]
    normal: [-0.9805, -0.1954, 0.0192]
    stamp: 704.3
    reprojection_error_px: 0.56
- id: placard_11
  text: 1.403B
  text_confidence: 1.0
  position: [22.216, 3.1916, 1.5069]
  normal: [-0.169, 0.9764, 0.1345]
  orientation: [-0.056292, 0.655435, 0.750388, -0.064447]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 899.6
  last_seen: 899.6
  observations:
  - text: 1.403B
    confidence: 0.92
    position: [22.216, 3.1916, 1.5069]
    normal: [-0.169, 0.9764, 0.1345]
    stamp: 899.6
    reprojection_error_px: 0.267
- id: placard_12
  text: '1.408'
  text_confidence: 1.0
  position: [40.3743, 9.4039, 1.5085]
  normal: [0.1403, -0.9898, 0.0258]
  orientation: [0.6962, 0.049107, 0.05039, 0.714392]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1356.6
  last_seen: 1356.6
  observations:
  - text: '1.408'
    confidence: 0.96
    position: [40.3743, 9.4039, 1.5085]
    normal: [0.1403, -0.9898, 0.0258]
    stamp: 1356.6
    reprojection_error_px: 0.018
- id: placard_13
  text: 1.407A
  text_confidence: 1.0
  position: [40.8522, 6.8923, 1.5067]
  normal: [-0.1801, 0.9719, 0.1515]
  orientation: [-0.059572, 0.648597, 0.755617, -0.069402]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1765.3
  last_seen: 1765.3
  observations:
  - text: 1.407A
    confidence: 0.9
    position: [40.8522, 6.8923, 1.5067]
    normal: [-0.1801, 0.9719, 0.1515]
    stamp: 1765.3
    reprojection_error_px: 0.251
- id: placard_14
  text: '1.410'
  text_confidence: 1.0
  position: [47.1381, 10.6743, 1.5057]
  normal: [0.1803, -0.9817, 0.0606]
  orientation: [0.682512, 0.06217, 0.066061, 0.725223]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1791.2
  last_seen: 1791.2
  observations:
  - text: '1.410'
    confidence: 0.96
    position: [47.1381, 10.6743, 1.5057]
    normal: [0.1803, -0.9817, 0.0606]
    stamp: 1791.2
    reprojection_error_px: 1.184
- id: placard_15
  text: '1.409'
  text_confidence: 1.0
  position: [50.7087, 8.8573, 1.5042]
  normal: [-0.2064, 0.978, -0.0291]
  orientation: [-0.074465, 0.713451, 0.692973, -0.072327]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1914.9
  last_seen: 1914.9
  observations:
  - text: '1.409'
    confidence: 0.95
    position: [50.7087, 8.8573, 1.5042]
    normal: [-0.2064, 0.978, -0.0291]
    stamp: 1914.9
    reprojection_error_px: 0.054
- id: placard_16
  text: '1.411'
  text_confidence: 1.0
  position: [52.3189, 9.2445, 1.4971]
  normal: [-0.1901, 0.9818, 0.0032]
  orientation: [-0.067425, 0.702755, 0.704992, -0.06764]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2100.4
  last_seen: 2100.4
  observations:
  - text: '1.411'
    confidence: 0.95
    position: [52.3189, 9.2445, 1.4971]
    normal: [-0.1901, 0.9818, 0.0032]
    stamp: 2100.4
    reprojection_error_px: 0.023
- id: placard_17
  text: 1.412A
  text_confidence: 1.0
  position: [56.4419, 12.5801, 1.5073]
  normal: [0.227, -0.968, 0.1066]
  orientation: [0.663918, 0.076816, 0.085494, 0.73892]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 2138.8
  last_seen: 4315.0
  observations:
  - text: 1.412A
    confidence: 0.91
    position: [56.4386, 12.5844, 1.5089]
    normal: [0.2396, -0.9631, 0.1228]
    stamp: 2138.8
    reprojection_error_px: 0.196
  - text: 1.412A
    confidence: 0.88
    position: [56.4453, 12.5756, 1.5056]
    normal: [0.2139, -0.9727, 0.0898]
    stamp: 4315.0
    reprojection_error_px: 1.567
- id: placard_18
  text: 1.412A
  text_confidence: 1.0
  position: [61.6093, 13.5442, 1.5054]
  normal: [0.1348, -0.9828, 0.1264]
  orientation: [0.659358, 0.044995, 0.051095, 0.748741]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2156.8
  last_seen: 2156.8
  observations:
  - text: 1.412A
    confidence: 0.91
    position: [61.6093, 13.5442, 1.5054]
    normal: [0.1348, -0.9828, 0.1264]
    stamp: 2156.8
    reprojection_error_px: 0.555
- id: placard_19
  text: '1.416'
  text_confidence: 1.0
  position: [75.2752, 16.322, 1.505]
  normal: [0.192, -0.9813, -0.0147]
  orientation: [0.708961, 0.06872, 0.067718, 0.698618]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2983.9
  last_seen: 2983.9
  observations:
  - text: '1.416'
    confidence: 0.96
    position: [75.2752, 16.322, 1.505]
    normal: [0.192, -0.9813, -0.0147]
    stamp: 2983.9
    reprojection_error_px: 0.252
- id: placard_20
  text: 1.413B
  text_confidence: 1.0
  position: [75.5275, 13.7695, 1.5061]
  normal: [-0.2048, 0.9741, 0.0955]
  orientation: [-0.069562, 0.668879, 0.736139, -0.076557]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3032.2
  last_seen: 3032.2
  observations:
  - text: 1.413B
    confidence: 0.89
    position: [75.5275, 13.7695, 1.5061]
    normal: [-0.2048, 0.9741, 0.0955]
    stamp: 3032.2
    reprojection_error_px: 1.32
- id: placard_21
  text: '1.418'
  text_confidence: 1.0
  position: [79.3963, 17.1349, 1.505]
  normal: [0.1998, -0.9798, 0.0005]
  orientation: [0.703362, 0.070976, 0.071011, 0.703706]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3149.5
  last_seen: 3149.5
  observations:
  - text: '1.418'
    confidence: 0.77
    position: [79.3963, 17.1349, 1.505]
    normal: [0.1998, -0.9798, 0.0005]
    stamp: 3149.5
    reprojection_error_px: 1.499
- id: placard_22
  text: '1.418'
  text_confidence: 1.0
  position: [86.4724, 18.4784, 1.5016]
  normal: [0.3279, -0.7546, -0.5685]
  orientation: [0.867034, 0.180224, 0.094534, 0.454791]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3258.3
  last_seen: 3258.3
  observations:
  - text: '1.418'
    confidence: 0.88
    position: [86.4724, 18.4784, 1.5016]
    normal: [0.3279, -0.7546, -0.5685]
    stamp: 3258.3
    reprojection_error_px: 1.735
- id: placard_23
  text: '1.420'
  text_confidence: 1.0
  position: [90.1866, 19.2736, 1.5068]
  normal: [0.216, -0.9667, 0.1373]
  orientation: [0.652801, 0.07206, 0.082739, 0.749542]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3302.1
  last_seen: 3302.1
  observations:
  - text: '1.420'
    confidence: 0.89
    position: [90.1866, 19.2736, 1.5068]
    normal: [0.216, -0.9667, 0.1373]
    stamp: 3302.1
    reprojection_error_px: 0.242
- id: placard_24
  text: '1.415'
  text_confidence: 0.0
  position: [91.0739, 16.8957, 1.496]
  normal: [-0.1878, 0.9822, 0.0038]
  orientation: [-0.066586, 0.702629, 0.705274, -0.066836]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3385.8
  last_seen: 3385.8
  observations:
  - text: '1.415'
    confidence: 0.0
    position: [91.0739, 16.8957, 1.496]
    normal: [-0.1878, 0.9822, 0.0038]
    stamp: 3385.8
    reprojection_error_px: 0.008
- id: placard_25
  text: '1.422'
  text_confidence: 1.0
  position: [92.7004, 19.7517, 1.4951]
  normal: [0.1898, -0.9818, -0.0032]
  orientation: [0.705001, 0.067507, 0.067293, 0.702772]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3462.0
  last_seen: 3462.0
  observations:
  - text: '1.422'
    confidence: 0.95
    position: [92.7004, 19.7517, 1.4951]
    normal: [0.1898, -0.9818, -0.0032]
    stamp: 3462.0
    reprojection_error_px: 0.057
- id: placard_26
  text: '1.426'
  text_confidence: 0.0
  position: [97.2862, 18.6805, 1.4849]
  normal: [-0.957, -0.2119, 0.1982]
  orientation: [0.493741, -0.396362, -0.484551, 0.603596]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3505.8
  last_seen: 3505.8
  observations:
  - text: '1.426'
    confidence: 0.0
    position: [97.2862, 18.6805, 1.4849]
    normal: [-0.957, -0.2119, 0.1982]
    stamp: 3505.8
    reprojection_error_px: 0.273
- id: placard_27
  text: 1.414C
  text_confidence: 1.0
  position: [66.4693, 14.4713, 1.5054]
  normal: [0.1749, -0.9838, 0.0386]
  orientation: [0.690653, 0.060913, 0.06331, 0.71783]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4126.1
  last_seen: 4126.1
  observations:
  - text: 1.414C
    confidence: 0.68
    position: [66.4693, 14.4713, 1.5054]
    normal: [0.1749, -0.9838, 0.0386]
    stamp: 4126.1
    reprojection_error_px: 1.451
- id: placard_28
  text: '1.409'
  text_confidence: 1.0
  position: [44.2369, 7.5693, 1.5066]
  normal: [-0.203, 0.9719, 0.119]
  orientation: [-0.06821, 0.660205, 0.744021, -0.07687]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4383.1
  last_seen: 4383.1
  observations:
  - text: '1.409'
    confidence: 0.94
    position: [44.2369, 7.5693, 1.5066]
    normal: [-0.203, 0.9719, 0.119]
    stamp: 4383.1
    reprojection_error_px: 0.459
- id: placard_29
  text: '1.503'
  text_confidence: 1.0
  position: [12.3128, 21.2299, 1.5006]
  normal: [0.7515, 0.3933, -0.5297]
  orientation: [0.452895, 0.748148, 0.414845, 0.251128]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4536.3
  last_seen: 4536.3
  observations:
  - text: '1.503'
    confidence: 0.86
    position: [12.3128, 21.2299, 1.5006]
    normal: [0.7515, 0.3933, -0.5297]
    stamp: 4536.3
    reprojection_error_px: 1.411
- id: placard_30
  text: '1.505'
  text_confidence: 1.0
  position: [10.0119, 32.9005, 1.5204]
  normal: [0.9765, -0.0764, -0.2017]
  orientation: [0.569082, 0.526318, 0.428963, 0.463816]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4862.7
  last_seen: 4862.7
  observations:
  - text: '1.505'
    confidence: 0.89
    position: [10.0119, 32.9005, 1.5204]
    normal: [0.9765, -0.0764, -0.2017]
    stamp: 4862.7
    reprojection_error_px: 0.834
- id: placard_31
  text: '1.504'
  text_confidence: 1.0
  position: [11.8841, 33.7358, 1.5042]
  normal: [-0.9835, -0.1788, -0.0271]
  orientation: [0.550176, -0.459191, -0.446911, 0.535463]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4873.0
  last_seen: 4873.0
  observations:
  - text: '1.504'
    confidence: 0.96
    position: [11.8841, 33.7358, 1.5042]
    normal: [-0.9835, -0.1788, -0.0271]
    stamp: 4873.0
    reprojection_error_px: 0.154
- id: placard_32
  text: '1.504'
  text_confidence: 1.0
  position: [10.8638, 38.9853, 1.5054]
  normal: [-0.9831, -0.1785, 0.0398]
  orientation: [0.531901, -0.444037, -0.462088, 0.553523]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4921.3
  last_seen: 4921.3
  observations:
  - text: '1.504'
    confidence: 0.96
    position: [10.8638, 38.9853, 1.5054]
    normal: [-0.9831, -0.1785, 0.0398]
    stamp: 4921.3
    reprojection_error_px: 1.279
- id: placard_33
  text: '1.507'
  text_confidence: 1.0
  position: [7.6475, 44.6736, 1.5041]
  normal: [0.9776, 0.209, -0.0266]
  orientation: [0.450562, 0.557062, 0.54241, 0.438711]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5394.9
  last_seen: 5394.9
  observations:
  - text: '1.507'
    confidence: 0.96
    position: [7.6475, 44.6736, 1.5041]
    normal: [0.9776, 0.209, -0.0266]
    stamp: 5394.9
    reprojection_error_px: 0.05
- id: placard_34
  text: '1.507'
  text_confidence: 1.0
  position: [6.1897, 51.9766, 1.5048]
  normal: [0.9805, 0.1961, 0.0097]
  orientation: [0.446124, 0.544158, 0.54948, 0.450487]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5640.1
  last_seen: 5640.1
  observations:
  - text: '1.507'
    confidence: 0.36
    position: [6.1897, 51.9766, 1.5048]
    normal: [0.9805, 0.1961, 0.0097]
    stamp: 5640.1
    reprojection_error_px: 1.188
- id: placard_35
  text: '1.509'
  text_confidence: 1.0
  position: [5.4059, 55.9492, 1.5051]
  normal: [0.9786, 0.2055, 0.0067]
  orientation: [0.444162, 0.547129, 0.550829, 0.447166]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5942.0
  last_seen: 5942.0
  observations:
  - text: '1.509'
    confidence: 0.37
    position: [5.4059, 55.9492, 1.5051]
    normal: [0.9786, 0.2055, 0.0067]
    stamp: 5942.0
    reprojection_error_px: 1.381
- id: placard_36
  text: '1.511'
  text_confidence: 1.0
  position: [4.701, 59.48, 1.504]
  normal: [0.9753, 0.2063, -0.0794]
  orientation: [0.462614, 0.57068, 0.527045, 0.427242]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6012.0
  last_seen: 6012.0
  observations:
  - text: '1.511'
    confidence: 0.95
    position: [4.701, 59.48, 1.504]
    normal: [0.9753, 0.2063, -0.0794]
    stamp: 6012.0
    reprojection_error_px: 0.321
- id: placard_37
  text: '1.506'
  text_confidence: 1.0
  position: [6.2265, 62.2291, 1.504]
  normal: [-0.981, -0.1877, -0.0489]
  orientation: [0.55811, -0.46147, -0.439437, 0.531464]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6115.1
  last_seen: 6115.1
  observations:
  - text: '1.506'
    confidence: 0.95
    position: [6.2265, 62.2291, 1.504]
    normal: [-0.981, -0.1877, -0.0489]
    stamp: 6115.1
    reprojection_error_px: 0.089
- id: placard_38
  text: '1.508'
  text_confidence: 1.0
  position: [5.3306, 64.881, 1.5052]
  normal: [0.189, -0.9815, 0.0316]
  orientation: [0.692697, 0.066085, 0.068208, 0.714948]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6124.4
  last_seen: 6124.4
  observations:
  - text: '1.508'
    confidence: 0.96
    position: [5.3306, 64.881, 1.5052]
    normal: [0.189, -0.9815, 0.0316]
    stamp: 6124.4
    reprojection_error_px: 0.151
- id: placard_39
  text: '1.417'
  text_confidence: 1.0
  position: [96.3703, 17.9173, 1.5061]
  normal: [-0.2062, 0.9724, 0.1092]
  orientation: [-0.069611, 0.663725, 0.740668, -0.077681]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6876.0
  last_seen: 6876.0
  observations:
  - text: '1.417'
    confidence: 0.94
    position: [96.3703, 17.9173, 1.5061]
    normal: [-0.2062, 0.9724, 0.1092]
    stamp: 6876.0
    reprojection_error_px: 1.032
