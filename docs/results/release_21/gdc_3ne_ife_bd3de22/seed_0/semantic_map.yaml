format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '3.422'
  text_confidence: 1.0
  position: [16.7265, 15.9691, 1.5065]
  normal: [-0.0144, -0.9923, 0.1231]
  orientation: [0.662148, -0.0048, -0.005432, 0.749338]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 16.1
  last_seen: 16.1
  observations:
  - text: '3.422'
    confidence: 0.96
    position: [16.7265, 15.9691, 1.5065]
    normal: [-0.0144, -0.9923, 0.1231]
    stamp: 16.1
    reprojection_error_px: 0.211
- id: placard_1
  text: '3.420'
  text_confidence: 1.0
  position: [14.2739, 15.9697, 1.5067]
  normal: [0.01, -0.9922, 0.1242]
  orientation: [0.661741, 0.003342, 0.003786, 0.749715]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 29.2
  last_seen: 29.2
  observations:
  - text: '3.420'
    confidence: 0.96
    position: [14.2739, 15.9697, 1.5067]
    normal: [0.01, -0.9922, 0.1242]
    stamp: 29.2
    reprojection_error_px: 0.214
- id: placard_2
  text: 3.414B
  text_confidence: 1.0
  position: [24.1744, 14.631, 1.5064]
  normal: [0.011, 0.9931, 0.1167]
  orientation: [0.003675, 0.664553, 0.747221, 0.004133]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 143.0
  last_seen: 143.0
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [24.1744, 14.631, 1.5064]
    normal: [0.011, 0.9931, 0.1167]
    stamp: 143.0
    reprojection_error_px: 0.228
- id: placard_3
  text: '3.426'
  text_confidence: 1.0
  position: [25.4759, 14.6518, 1.5007]
  normal: [-0.0029, 0.9832, 0.1823]
  orientation: [-0.000928, 0.639396, 0.768876, -0.001116]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 183.6
  last_seen: 183.6
  observations:
  - text: '3.426'
    confidence: 0.96
    position: [25.4759, 14.6518, 1.5007]
    normal: [-0.0029, 0.9832, 0.1823]
    stamp: 183.6
    reprojection_error_px: 0.289
- id: placard_4
  text: '3.430'
  text_confidence: 1.0
  position: [29.4756, 15.9697, 1.5067]
  normal: [-0.0153, -0.9924, 0.1224]
  orientation: [0.662384, -0.0051, -0.005768, 0.749125]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 228.0
  last_seen: 228.0
  observations:
  - text: '3.430'
    confidence: 0.95
    position: [29.4756, 15.9697, 1.5067]
    normal: [-0.0153, -0.9924, 0.1224]
    stamp: 228.0
    reprojection_error_px: 0.215
- id: placard_5
  text: '3.428'
  text_confidence: 1.0
  position: [28.1735, 14.6323, 1.5062]
  normal: [0.0156, 0.9923, 0.1229]
  orientation: [0.005203, 0.662206, 0.749281, 0.005887]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 238.8
  last_seen: 238.8
  observations:
  - text: '3.428'
    confidence: 0.95
    position: [28.1735, 14.6323, 1.5062]
    normal: [0.0156, 0.9923, 0.1229]
    stamp: 238.8
    reprojection_error_px: 0.228
- id: placard_6
  text: '3.432'
  text_confidence: 1.0
  position: [32.1262, 15.9692, 1.5065]
  normal: [-0.0104, -0.9921, 0.1249]
  orientation: [0.661483, -0.003465, -0.003928, 0.749942]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 294.1
  last_seen: 294.1
  observations:
  - text: '3.432'
    confidence: 0.95
    position: [32.1262, 15.9692, 1.5065]
    normal: [-0.0104, -0.9921, 0.1249]
    stamp: 294.1
    reprojection_error_px: 0.214
- id: placard_7
  text: 3.436B
  text_confidence: 1.0
  position: [37.1184, 7.6654, 1.5101]
  normal: [0.9939, 0.0621, 0.0911]
  orientation: [0.461588, 0.491306, 0.538307, 0.505746]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 589.8
  last_seen: 589.8
  observations:
  - text: 3.436B
    confidence: 0.92
    position: [37.1184, 7.6654, 1.5101]
    normal: [0.9939, 0.0621, 0.0911]
    stamp: 589.8
    reprojection_error_px: 0.148
- id: placard_8
  text: 3.414B
  text_confidence: 1.0
  position: [17.9698, 13.2738, 1.5064]
  normal: [-0.9915, 0.0096, 0.13]
  orientation: [0.464113, -0.468615, -0.534066, 0.528935]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 810.9
  last_seen: 810.9
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [17.9698, 13.2738, 1.5064]
    normal: [-0.9915, 0.0096, 0.13]
    stamp: 810.9
    reprojection_error_px: 0.38
- id: placard_9
  text: 3.414A
  text_confidence: 1.0
  position: [12.7799, 13.2739, 1.5065]
  normal: [0.9916, 0.0094, 0.1289]
  orientation: [0.464456, 0.468871, 0.533751, 0.528725]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 824.8
  last_seen: 824.8
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [12.7799, 13.2739, 1.5065]
    normal: [0.9916, 0.0094, 0.1289]
    stamp: 824.8
    reprojection_error_px: 0.209
- id: placard_10
  text: '3.418'
  text_confidence: 1.0
  position: [8.9751, 15.968, 1.5062]
  normal: [0.0076, -0.9916, 0.1293]
  orientation: [0.659808, 0.002536, 0.002888, 0.751424]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 919.3
  last_seen: 919.3
  observations:
  - text: '3.418'
    confidence: 0.95
    position: [8.9751, 15.968, 1.5062]
    normal: [0.0076, -0.9916, 0.1293]
    stamp: 919.3
    reprojection_error_px: 0.222
- id: placard_11
  text: '3.416'
  text_confidence: 1.0
  position: [6.524, 15.9692, 1.5066]
  normal: [0.0075, -0.9922, 0.1246]
  orientation: [0.661581, 0.002503, 0.002837, 0.749864]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 931.9
  last_seen: 931.9
  observations:
  - text: '3.416'
    confidence: 0.96
    position: [6.524, 15.9692, 1.5066]
    normal: [0.0075, -0.9922, 0.1246]
    stamp: 931.9
    reprojection_error_px: 0.219
- id: placard_12
  text: 3.414A
  text_confidence: 1.0
  position: [7.6765, 14.6318, 1.5064]
  normal: [-0.0176, 0.992, 0.1247]
  orientation: [-0.005869, 0.661542, 0.749855, -0.006653]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 942.0
  last_seen: 942.0
  observations:
  - text: 3.414A
    confidence: 0.81
    position: [7.6765, 14.6318, 1.5064]
    normal: [-0.0176, 0.992, 0.1247]
    stamp: 942.0
    reprojection_error_px: 0.224
- id: placard_13
  text: '3.412'
  text_confidence: 1.0
  position: [4.3733, 14.6293, 1.5061]
  normal: [-0.011, 0.9992, -0.0378]
  orientation: [-0.003952, 0.720328, 0.693612, -0.003805]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 956.6
  last_seen: 956.6
  observations:
  - text: '3.412'
    confidence: 0.67
    position: [4.3733, 14.6293, 1.5061]
    normal: [-0.011, 0.9992, -0.0378]
    stamp: 956.6
    reprojection_error_px: 1.446
- id: placard_14
  text: '3.508'
  text_confidence: 1.0
  position: [6.5345, 7.4161, 1.5108]
  normal: [-0.0638, 0.9941, 0.0882]
  orientation: [-0.021628, 0.674859, 0.737251, -0.023627]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1043.4
  last_seen: 1043.4
  observations:
  - text: '3.508'
    confidence: 0.95
    position: [6.5345, 7.4161, 1.5108]
    normal: [-0.0638, 0.9941, 0.0882]
    stamp: 1043.4
    reprojection_error_px: 0.189
- id: placard_15
  text: '3.510'
  text_confidence: 1.0
  position: [9.1265, 7.4307, 1.5066]
  normal: [-0.0131, 0.9923, 0.1236]
  orientation: [-0.004385, 0.66197, 0.749501, -0.004965]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1058.3
  last_seen: 1058.3
  observations:
  - text: '3.510'
    confidence: 0.96
    position: [9.1265, 7.4307, 1.5066]
    normal: [-0.0131, 0.9923, 0.1236]
    stamp: 1058.3
    reprojection_error_px: 0.216
- id: placard_16
  text: 3.414A
  text_confidence: 1.0
  position: [6.7902, 8.8354, 1.5126]
  normal: [-0.0648, -0.9955, 0.0687]
  orientation: [0.682023, -0.022159, -0.023737, 0.73061]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1133.2
  last_seen: 1133.2
  observations:
  - text: 3.414A
    confidence: 0.88
    position: [6.7902, 8.8354, 1.5126]
    normal: [-0.0648, -0.9955, 0.0687]
    stamp: 1133.2
    reprojection_error_px: 0.166
- id: placard_17
  text: '3.512'
  text_confidence: 1.0
  position: [14.1831, 7.4194, 1.5104]
  normal: [-0.0588, 0.9941, 0.0915]
  orientation: [-0.019915, 0.673678, 0.738434, -0.021829]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1351.9
  last_seen: 1351.9
  observations:
  - text: '3.512'
    confidence: 0.95
    position: [14.1831, 7.4194, 1.5104]
    normal: [-0.0588, 0.9941, 0.0915]
    stamp: 1351.9
    reprojection_error_px: 0.207
- id: placard_18
  text: 3.516B
  text_confidence: 1.0
  position: [25.6739, 7.1195, 1.5063]
  normal: [0.0094, -0.9922, 0.1246]
  orientation: [0.661567, 0.003144, 0.003563, 0.749871]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1466.1
  last_seen: 1466.1
  observations:
  - text: 3.516B
    confidence: 0.92
    position: [25.6739, 7.1195, 1.5063]
    normal: [0.0094, -0.9922, 0.1246]
    stamp: 1466.1
    reprojection_error_px: 0.215
- id: placard_19
  text: 3.414B
  text_confidence: 1.0
  position: [25.5742, 8.8199, 1.5067]
  normal: [0.0166, -0.9921, 0.1239]
  orientation: [0.661811, 0.005545, 0.006281, 0.749624]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1480.6
  last_seen: 1480.6
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [25.5742, 8.8199, 1.5067]
    normal: [0.0166, -0.9921, 0.1239]
    stamp: 1480.6
    reprojection_error_px: 0.212
- id: placard_20
  text: 3.516A
  text_confidence: 1.0
  position: [19.4319, 3.675, 1.5055]
  normal: [0.9968, 0.011, 0.0789]
  orientation: [0.477225, 0.482507, 0.522198, 0.516482]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1673.1
  last_seen: 1673.1
  observations:
  - text: 3.516A
    confidence: 0.92
    position: [19.4319, 3.675, 1.5055]
    normal: [0.9968, 0.011, 0.0789]
    stamp: 1673.1
    reprojection_error_px: 1.057
- id: placard_21
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3255, 15.9687, 1.5064]
  normal: [0.0125, -0.992, 0.126]
  orientation: [0.66106, 0.004148, 0.004708, 0.750307]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2028.3
  last_seen: 2028.3
  observations:
  - text: '3.404'
    confidence: 0.96
    position: [-6.3255, 15.9687, 1.5064]
    normal: [0.0125, -0.992, 0.126]
    stamp: 2028.3
    reprojection_error_px: 0.218
- id: placard_22
  text: '3.502'
  text_confidence: 1.0
  position: [-4.9775, 7.4296, 1.5066]
  normal: [0.0296, 0.9917, 0.1251]
  orientation: [0.009853, 0.661318, 0.749958, 0.011174]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2069.3
  last_seen: 2069.3
  observations:
  - text: '3.502'
    confidence: 0.94
    position: [-4.9775, 7.4296, 1.5066]
    normal: [0.0296, 0.9917, 0.1251]
    stamp: 2069.3
    reprojection_error_px: 0.226
- id: placard_23
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7768, 15.9685, 1.5059]
  normal: [0.0043, -0.9951, 0.0988]
  orientation: [0.671274, 0.001448, 0.001599, 0.741206]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2168.6
  last_seen: 2168.6
  observations:
  - text: '3.402'
    confidence: 0.96
    position: [-8.7768, 15.9685, 1.5059]
    normal: [0.0043, -0.9951, 0.0988]
    stamp: 2168.6
    reprojection_error_px: 0.759
- id: placard_24
  text: 3.436A
  text_confidence: 1.0
  position: [34.7677, 14.8636, 1.5113]
  normal: [0.995, 0.0602, 0.0794]
  orientation: [0.465034, 0.493997, 0.53492, 0.503558]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2381.3
  last_seen: 2381.3
  observations:
  - text: 3.436A
    confidence: 0.91
    position: [34.7677, 14.8636, 1.5113]
    normal: [0.995, 0.0602, 0.0794]
    stamp: 2381.3
    reprojection_error_px: 0.184
