format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '6.404'
  text_confidence: 1.0
  position: [33.857, 9.6918, 1.5068]
  normal: [0.1749, -0.9747, 0.1389]
  orientation: [0.653598, 0.058181, 0.066908, 0.751631]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 9.1
  last_seen: 9.1
  observations:
  - text: '6.404'
    confidence: 0.95
    position: [33.857, 9.6918, 1.5068]
    normal: [0.1749, -0.9747, 0.1389]
    stamp: 9.1
    reprojection_error_px: 0.255
- id: placard_1
  text: '6.405'
  text_confidence: 1.0
  position: [33.5147, 6.7858, 1.5059]
  normal: [-0.1928, 0.9765, 0.096]
  orientation: [-0.06542, 0.669118, 0.736758, -0.072034]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 19.9
  last_seen: 19.9
  observations:
  - text: '6.405'
    confidence: 0.96
    position: [33.5147, 6.7858, 1.5059]
    normal: [-0.1928, 0.9765, 0.096]
    stamp: 19.9
    reprojection_error_px: 1.373
- id: placard_2
  text: '6.405'
  text_confidence: 1.0
  position: [36.72, 7.3199, 1.5046]
  normal: [-0.1667, 0.9856, -0.0268]
  orientation: [-0.059946, 0.714011, 0.695118, -0.05836]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 34.1
  last_seen: 34.1
  observations:
  - text: '6.405'
    confidence: 0.47
    position: [36.72, 7.3199, 1.5046]
    normal: [-0.1667, 0.9856, -0.0268]
    stamp: 34.1
    reprojection_error_px: 1.092
- id: placard_3
  text: '6.402'
  text_confidence: 1.0
  position: [29.0831, 8.8402, 1.5059]
  normal: [0.1729, -0.9758, 0.1336]
  orientation: [0.655646, 0.057621, 0.065911, 0.749976]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 205.6
  last_seen: 205.6
  observations:
  - text: '6.402'
    confidence: 0.96
    position: [29.0831, 8.8402, 1.5059]
    normal: [0.1729, -0.9758, 0.1336]
    stamp: 205.6
    reprojection_error_px: 0.347
- id: placard_4
  text: '6.403'
  text_confidence: 1.0
  position: [26.8698, 5.6066, 1.506]
  normal: [-0.2039, 0.9746, 0.0926]
  orientation: [-0.069331, 0.669988, 0.735202, -0.07608]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 219.3
  last_seen: 300.9
  observations:
  - text: '6.403'
    confidence: 0.96
    position: [26.8701, 5.6057, 1.5064]
    normal: [-0.2047, 0.974, 0.0972]
    stamp: 219.3
    reprojection_error_px: 1.174
  - text: '6.403'
    confidence: 0.0
    position: [26.8627, 5.6255, 1.4983]
    normal: [-0.1869, 0.9824, 0.0042]
    stamp: 300.9
    reprojection_error_px: 0.154
- id: placard_5
  text: '6.403'
  text_confidence: 1.0
  position: [22.3851, 4.8185, 1.5067]
  normal: [-0.154, 0.9784, 0.138]
  orientation: [-0.051193, 0.654512, 0.752019, -0.05882]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 317.6
  last_seen: 317.6
  observations:
  - text: '6.403'
    confidence: 0.96
    position: [22.3851, 4.8185, 1.5067]
    normal: [-0.154, 0.9784, 0.138]
    stamp: 317.6
    reprojection_error_px: 0.228
- id: placard_6
  text: '6.201'
  text_confidence: 1.0
  position: [16.9855, 24.1763, 1.5018]
  normal: [0.7651, 0.3418, -0.5456]
  orientation: [0.478321, 0.737585, 0.399903, 0.259335]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 567.2
  last_seen: 567.2
  observations:
  - text: '6.201'
    confidence: 0.93
    position: [16.9855, 24.1763, 1.5018]
    normal: [0.7651, 0.3418, -0.5456]
    stamp: 567.2
    reprojection_error_px: 1.592
- id: placard_7
  text: '6.202'
  text_confidence: 1.0
  position: [19.3517, 26.4245, 1.5054]
  normal: [-0.9868, -0.1613, 0.0169]
  orientation: [0.534248, -0.454011, -0.461753, 0.543358]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 579.0
  last_seen: 579.0
  observations:
  - text: '6.202'
    confidence: 0.88
    position: [19.3517, 26.4245, 1.5054]
    normal: [-0.9868, -0.1613, 0.0169]
    stamp: 579.0
    reprojection_error_px: 1.475
- id: placard_8
  text: '6.202'
  text_confidence: 1.0
  position: [18.7913, 29.5773, 1.5048]
  normal: [-0.9864, -0.1644, 0.0028]
  orientation: [0.538769, -0.456418, -0.457708, 0.540291]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 621.4
  last_seen: 621.4
  observations:
  - text: '6.202'
    confidence: 0.95
    position: [18.7913, 29.5773, 1.5048]
    normal: [-0.9864, -0.1644, 0.0028]
    stamp: 621.4
    reprojection_error_px: 0.03
- id: placard_9
  text: 6.406B
  text_confidence: 1.0
  position: [43.5505, 11.4402, 1.5052]
  normal: [0.1684, -0.9831, 0.0722]
  orientation: [0.678648, 0.057717, 0.062046, 0.729559]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1274.1
  last_seen: 1274.1
  observations:
  - text: 6.406B
    confidence: 0.93
    position: [43.5505, 11.4402, 1.5052]
    normal: [0.1684, -0.9831, 0.0722]
    stamp: 1274.1
    reprojection_error_px: 1.448
- id: placard_10
  text: '6.407'
  text_confidence: 0.0
  position: [43.4886, 8.5606, 1.4931]
  normal: [-0.1866, 0.9824, 0.0018]
  orientation: [-0.066207, 0.703358, 0.704631, -0.066327]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1312.4
  last_seen: 1312.4
  observations:
  - text: '6.407'
    confidence: 0.0
    position: [43.4886, 8.5606, 1.4931]
    normal: [-0.1866, 0.9824, 0.0018]
    stamp: 1312.4
    reprojection_error_px: 0.033
- id: placard_11
  text: '6.407'
  text_confidence: 1.0
  position: [48.7279, 9.4693, 1.5057]
  normal: [-0.152, 0.9857, 0.0729]
  orientation: [-0.052026, 0.678871, 0.730271, -0.055965]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1417.0
  last_seen: 1417.0
  observations:
  - text: '6.407'
    confidence: 0.96
    position: [48.7279, 9.4693, 1.5057]
    normal: [-0.152, 0.9857, 0.0729]
    stamp: 1417.0
    reprojection_error_px: 1.448
- id: placard_12
  text: '6.408'
  text_confidence: 1.0
  position: [48.0874, 12.2134, 1.5049]
  normal: [0.1701, -0.9853, 0.014]
  orientation: [0.699586, 0.059948, 0.060791, 0.709429]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1426.3
  last_seen: 1426.3
  observations:
  - text: '6.408'
    confidence: 0.96
    position: [48.0874, 12.2134, 1.5049]
    normal: [0.1701, -0.9853, 0.014]
    stamp: 1426.3
    reprojection_error_px: 0.249
- id: placard_13
  text: '6.409'
  text_confidence: 1.0
  position: [53.3007, 10.3235, 1.5045]
  normal: [-0.1755, 0.9838, -0.0358]
  orientation: [-0.06343, 0.716849, 0.691635, -0.061199]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2057.8
  last_seen: 2057.8
  observations:
  - text: '6.409'
    confidence: 0.96
    position: [53.3007, 10.3235, 1.5045]
    normal: [-0.1755, 0.9838, -0.0358]
    stamp: 2057.8
    reprojection_error_px: 0.075
- id: placard_14
  text: '6.410'
  text_confidence: 1.0
  position: [55.6096, 13.5899, 1.5047]
  normal: [0.1703, -0.9853, -0.0097]
  orientation: [0.707937, 0.060718, 0.060131, 0.701087]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2104.6
  last_seen: 2104.6
  observations:
  - text: '6.410'
    confidence: 0.96
    position: [55.6096, 13.5899, 1.5047]
    normal: [0.1703, -0.9853, -0.0097]
    stamp: 2104.6
    reprojection_error_px: 0.164
- id: placard_15
  text: '6.410'
  text_confidence: 1.0
  position: [61.372, 14.613, 1.5068]
  normal: [0.1622, -0.9766, 0.1415]
  orientation: [0.652944, 0.053851, 0.062098, 0.752933]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2153.9
  last_seen: 2153.9
  observations:
  - text: '6.410'
    confidence: 0.96
    position: [61.372, 14.613, 1.5068]
    normal: [0.1622, -0.9766, 0.1415]
    stamp: 2153.9
    reprojection_error_px: 0.237
- id: placard_16
  text: 6.301C
  text_confidence: 0.0
  position: [45.8724, 35.8002, 1.4721]
  normal: [0.7228, 0.1249, -0.6797]
  orientation: [0.590279, 0.701, 0.306135, 0.257781]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2790.2
  last_seen: 2790.2
  observations:
  - text: 6.301C
    confidence: 0.0
    position: [45.8724, 35.8002, 1.4721]
    normal: [0.7228, 0.1249, -0.6797]
    stamp: 2790.2
    reprojection_error_px: 0.451
- id: placard_17
  text: '6.302'
  text_confidence: 1.0
  position: [50.6016, 21.5079, 1.5044]
  normal: [-0.9802, -0.1869, -0.0657]
  orientation: [0.56243, -0.465312, -0.435689, 0.526624]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3031.3
  last_seen: 3031.3
  observations:
  - text: '6.302'
    confidence: 0.95
    position: [50.6016, 21.5079, 1.5044]
    normal: [-0.9802, -0.1869, -0.0657]
    stamp: 3031.3
    reprojection_error_px: 0.529
- id: placard_18
  text: '6.304'
  text_confidence: 1.0
  position: [47.4915, 38.9311, 1.5059]
  normal: [-0.9785, -0.1765, 0.1065]
  orientation: [0.512876, -0.428641, -0.47698, 0.570715]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3322.3
  last_seen: 3322.3
  observations:
  - text: '6.304'
    confidence: 0.96
    position: [47.4915, 38.9311, 1.5059]
    normal: [-0.9785, -0.1765, 0.1065]
    stamp: 3322.3
    reprojection_error_px: 0.424
- id: placard_19
  text: '6.303'
  text_confidence: 1.0
  position: [44.9861, 39.6026, 1.5047]
  normal: [0.9835, 0.1803, -0.0134]
  orientation: [0.455711, 0.546839, 0.539554, 0.44964]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3332.3
  last_seen: 3332.3
  observations:
  - text: '6.303'
    confidence: 0.96
    position: [44.9861, 39.6026, 1.5047]
    normal: [0.9835, 0.1803, -0.0134]
    stamp: 3332.3
    reprojection_error_px: 0.078
- id: placard_20
  text: '6.306'
  text_confidence: 1.0
  position: [46.3404, 42.3967, 1.5044]
  normal: [0.182, -0.9833, -0.0071]
  orientation: [0.706651, 0.064854, 0.064393, 0.701635]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3492.1
  last_seen: 3492.1
  observations:
  - text: '6.306'
    confidence: 0.95
    position: [46.3404, 42.3967, 1.5044]
    normal: [0.182, -0.9833, -0.0071]
    stamp: 3492.1
    reprojection_error_px: 0.775
- id: placard_21
  text: 6.412C
  text_confidence: 1.0
  position: [67.9232, 15.7465, 1.5063]
  normal: [0.1886, -0.9731, 0.1325]
  orientation: [0.655578, 0.062962, 0.071939, 0.749051]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3947.7
  last_seen: 3947.7
  observations:
  - text: 6.412C
    confidence: 0.92
    position: [67.9232, 15.7465, 1.5063]
    normal: [0.1886, -0.9731, 0.1325]
    stamp: 3947.7
    reprojection_error_px: 0.181
- id: placard_22
  text: '6.411'
  text_confidence: 1.0
  position: [68.9075, 13.0806, 1.5068]
  normal: [-0.1617, 0.9764, 0.1433]
  orientation: [-0.053638, 0.652267, 0.753546, -0.061967]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3956.3
  last_seen: 3956.3
  observations:
  - text: '6.411'
    confidence: 0.96
    position: [68.9075, 13.0806, 1.5068]
    normal: [-0.1617, 0.9764, 0.1433]
    stamp: 3956.3
    reprojection_error_px: 0.229
- id: placard_23
  text: '6.411'
  text_confidence: 1.0
  position: [66.8416, 12.713, 1.5067]
  normal: [-0.1714, 0.9747, 0.1434]
  orientation: [-0.056901, 0.651975, 0.753239, -0.065738]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4114.6
  last_seen: 4114.6
  observations:
  - text: '6.411'
    confidence: 0.96
    position: [66.8416, 12.713, 1.5067]
    normal: [-0.1714, 0.9747, 0.1434]
    stamp: 4114.6
    reprojection_error_px: 0.268
- id: placard_24
  text: '6.413'
  text_confidence: 1.0
  position: [73.9124, 14.0686, 1.4953]
  normal: [-0.1665, 0.9539, 0.2497]
  orientation: [-0.052844, 0.610213, 0.787526, -0.068199]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4314.2
  last_seen: 4314.2
  observations:
  - text: '6.413'
    confidence: 0.96
    position: [73.9124, 14.0686, 1.4953]
    normal: [-0.1665, 0.9539, 0.2497]
    stamp: 4314.2
    reprojection_error_px: 0.214
- id: placard_25
  text: '6.414'
  text_confidence: 1.0
  position: [74.5593, 16.9923, 1.505]
  normal: [0.1851, -0.9812, 0.055]
  orientation: [0.684387, 0.063986, 0.067611, 0.723152]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4324.3
  last_seen: 4324.3
  observations:
  - text: '6.414'
    confidence: 0.94
    position: [74.5593, 16.9923, 1.505]
    normal: [0.1851, -0.9812, 0.055]
    stamp: 4324.3
    reprojection_error_px: 1.401
- id: placard_26
  text: '6.901'
  text_confidence: 1.0
  position: [78.6375, 30.236, 1.5006]
  normal: [0.9785, 0.2022, 0.0419]
  orientation: [0.437112, 0.536655, 0.559615, 0.455813]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4671.9
  last_seen: 4671.9
  observations:
  - text: '6.901'
    confidence: 0.96
    position: [78.6375, 30.236, 1.5006]
    normal: [0.9785, 0.2022, 0.0419]
    stamp: 4671.9
    reprojection_error_px: 0.161
- id: placard_27
  text: '6.901'
  text_confidence: 1.0
  position: [77.8843, 34.5677, 1.5067]
  normal: [0.9793, 0.2004, 0.0286]
  orientation: [0.440644, 0.539941, 0.555607, 0.453429]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4714.5
  last_seen: 4714.5
  observations:
  - text: '6.901'
    confidence: 0.96
    position: [77.8843, 34.5677, 1.5067]
    normal: [0.9793, 0.2004, 0.0286]
    stamp: 4714.5
    reprojection_error_px: 1.355
- id: placard_28
  text: 6.902A
  text_confidence: 1.0
  position: [78.7787, 39.9416, 1.5044]
  normal: [0.169, -0.9845, -0.0463]
  orientation: [0.720673, 0.061413, 0.058634, 0.688056]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4925.0
  last_seen: 4925.0
  observations:
  - text: 6.902A
    confidence: 0.91
    position: [78.7787, 39.9416, 1.5044]
    normal: [0.169, -0.9845, -0.0463]
    stamp: 4925.0
    reprojection_error_px: 0.195
- id: placard_29
  text: '6.416'
  text_confidence: 1.0
  position: [85.4347, 18.9454, 1.505]
  normal: [0.1726, -0.9849, 0.0113]
  orientation: [0.700458, 0.060925, 0.061617, 0.708414]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5222.6
  last_seen: 5222.6
  observations:
  - text: '6.416'
    confidence: 0.94
    position: [85.4347, 18.9454, 1.505]
    normal: [0.1726, -0.9849, 0.0113]
    stamp: 5222.6
    reprojection_error_px: 1.759
- id: placard_30
  text: '6.415'
  text_confidence: 1.0
  position: [89.4484, 16.7224, 1.5186]
  normal: [-0.0217, 0.9921, -0.1236]
  orientation: [-0.008199, 0.749488, 0.661928, -0.007241]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5281.5
  last_seen: 5281.5
  observations:
  - text: '6.415'
    confidence: 0.6
    position: [89.4484, 16.7224, 1.5186]
    normal: [-0.0217, 0.9921, -0.1236]
    stamp: 5281.5
    reprojection_error_px: 0.861
- id: placard_31
  text: '6.418'
  text_confidence: 1.0
  position: [90.209, 19.7941, 1.5039]
  normal: [0.1937, -0.9794, -0.0575]
  orientation: [0.723673, 0.070891, 0.066928, 0.683222]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5292.4
  last_seen: 5292.4
  observations:
  - text: '6.418'
    confidence: 0.96
    position: [90.209, 19.7941, 1.5039]
    normal: [0.1937, -0.9794, -0.0575]
    stamp: 5292.4
    reprojection_error_px: 0.239
- id: placard_32
  text: '6.416'
  text_confidence: 1.0
  position: [88.4402, 19.4577, 1.5045]
  normal: [0.1762, -0.9839, -0.0291]
  orientation: [0.714496, 0.063454, 0.061636, 0.694024]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5303.5
  last_seen: 5303.5
  observations:
  - text: '6.416'
    confidence: 0.96
    position: [88.4402, 19.4577, 1.5045]
    normal: [0.1762, -0.9839, -0.0291]
    stamp: 5303.5
    reprojection_error_px: 0.235
- id: placard_33
  text: '6.422'
  text_confidence: 1.0
  position: [93.4939, 18.2141, 1.5062]
  normal: [-0.9769, -0.1674, 0.1331]
  orientation: [0.50332, -0.424414, -0.485213, 0.575422]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5351.1
  last_seen: 5351.1
  observations:
  - text: '6.422'
    confidence: 0.95
    position: [93.4939, 18.2141, 1.5062]
    normal: [-0.9769, -0.1674, 0.1331]
    stamp: 5351.1
    reprojection_error_px: 0.531
- id: placard_34
  text: '6.409'
  text_confidence: 1.0
  position: [62.7554, 11.9859, 1.5058]
  normal: [-0.1998, 0.9773, 0.07]
  orientation: [-0.068654, 0.678454, 0.727712, -0.073638]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6227.6
  last_seen: 6227.6
  observations:
  - text: '6.409'
    confidence: 0.96
    position: [62.7554, 11.9859, 1.5058]
    normal: [-0.1998, 0.9773, 0.07]
    stamp: 6227.6
    reprojection_error_px: 1.107
- id: placard_35
  text: '6.401'
  text_confidence: 1.0
  position: [13.2932, 3.1207, 1.5059]
  normal: [-0.1613, 0.9818, 0.1005]
  orientation: [-0.054529, 0.668407, 0.739338, -0.060316]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6562.8
  last_seen: 6562.8
  observations:
  - text: '6.401'
    confidence: 0.96
    position: [13.2932, 3.1207, 1.5059]
    normal: [-0.1613, 0.9818, 0.1005]
    stamp: 6562.8
    reprojection_error_px: 1.201
- id: placard_36
  text: '6.420'
  text_confidence: 1.0
  position: [11.0351, 4.8218, 1.5041]
  normal: [0.9864, 0.1581, -0.0445]
  orientation: [0.46882, 0.549972, 0.526007, 0.448392]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6612.4
  last_seen: 6612.4
  observations:
  - text: '6.420'
    confidence: 0.96
    position: [11.0351, 4.8218, 1.5041]
    normal: [0.9864, 0.1581, -0.0445]
    stamp: 6612.4
    reprojection_error_px: 0.207
- id: placard_37
  text: '6.203'
  text_confidence: 1.0
  position: [15.8761, 30.3255, 1.5045]
  normal: [0.9841, 0.1746, -0.0313]
  orientation: [0.461285, 0.550349, 0.533366, 0.44705]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 7005.4
  last_seen: 7005.4
  observations:
  - text: '6.203'
    confidence: 0.95
    position: [15.8761, 30.3255, 1.5045]
    normal: [0.9841, 0.1746, -0.0313]
    stamp: 7005.4
    reprojection_error_px: 0.587
- id: placard_38
  text: '6.204'
  text_confidence: 1.0
  position: [15.873, 34.1044, 1.5052]
  normal: [0.1838, -0.9825, 0.029]
  orientation: [0.6938, 0.064329, 0.066222, 0.714225]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 7291.9
  last_seen: 7291.9
  observations:
  - text: '6.204'
    confidence: 0.96
    position: [15.873, 34.1044, 1.5052]
    normal: [0.1838, -0.9825, 0.029]
    stamp: 7291.9
    reprojection_error_px: 0.152
