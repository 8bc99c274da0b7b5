format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '1.809'
  text_confidence: 1.0
  position: [8.2986, 41.3255, 1.5149]
  normal: [0.9798, -0.0662, -0.1885]
  orientation: [0.563169, 0.526381, 0.434968, 0.465368]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 14.6
  last_seen: 14.6
  observations:
  - text: '1.809'
    confidence: 0.95
    position: [8.2986, 41.3255, 1.5149]
    normal: [0.9798, -0.0662, -0.1885]
    stamp: 14.6
    reprojection_error_px: 0.53
- id: placard_1
  text: '1.804'
  text_confidence: 1.0
  position: [11.2003, 39.2939, 1.5073]
  normal: [-0.9832, -0.1692, 0.0687]
  orientation: [0.521843, -0.439714, -0.471018, 0.558994]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 62.6
  last_seen: 62.6
  observations:
  - text: '1.804'
    confidence: 0.96
    position: [11.2003, 39.2939, 1.5073]
    normal: [-0.9832, -0.1692, 0.0687]
    stamp: 62.6
    reprojection_error_px: 1.167
- id: placard_2
  text: '1.807'
  text_confidence: 0.0
  position: [8.8821, 37.3697, 1.493]
  normal: [0.9714, 0.147, 0.1864]
  orientation: [0.415891, 0.483542, 0.583934, 0.502237]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 73.6
  last_seen: 73.6
  observations:
  - text: '1.807'
    confidence: 0.0
    position: [8.8821, 37.3697, 1.493]
    normal: [0.9714, 0.147, 0.1864]
    stamp: 73.6
    reprojection_error_px: 0.899
- id: placard_3
  text: '1.804'
  text_confidence: 1.0
  position: [10.298, 46.1293, 1.5049]
  normal: [-0.9909, -0.1339, -0.0158]
  orientation: [0.536601, -0.468972, -0.461642, 0.528214]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 222.7
  last_seen: 222.7
  observations:
  - text: '1.804'
    confidence: 0.96
    position: [10.298, 46.1293, 1.5049]
    normal: [-0.9909, -0.1339, -0.0158]
    stamp: 222.7
    reprojection_error_px: 0.678
- id: placard_4
  text: '1.805'
  text_confidence: 1.0
  position: [9.5484, 32.461, 1.4998]
  normal: [0.9921, 0.1218, 0.03]
  orientation: [0.46148, 0.521581, 0.537459, 0.475528]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 452.6
  last_seen: 452.6
  observations:
  - text: '1.805'
    confidence: 0.96
    position: [9.5484, 32.461, 1.4998]
    normal: [0.9921, 0.1218, 0.03]
    stamp: 452.6
    reprojection_error_px: 0.112
- id: placard_5
  text: '1.806'
  text_confidence: 1.0
  position: [9.7423, 50.3449, 1.5039]
  normal: [-0.8205, 0.1137, -0.5602]
  orientation: [-0.580076, 0.666028, 0.353633, -0.307997]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 888.1
  last_seen: 888.1
  observations:
  - text: '1.806'
    confidence: 0.75
    position: [9.7423, 50.3449, 1.5039]
    normal: [-0.8205, 0.1137, -0.5602]
    stamp: 888.1
    reprojection_error_px: 1.479
- id: placard_6
  text: '1.806'
  text_confidence: 1.0
  position: [9.2821, 53.9638, 1.5158]
  normal: [-0.9475, 0.1115, -0.2997]
  orientation: [-0.535671, 0.602434, 0.442192, -0.393187]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 902.9
  last_seen: 902.9
  observations:
  - text: '1.806'
    confidence: 0.94
    position: [9.2821, 53.9638, 1.5158]
    normal: [-0.9475, 0.1115, -0.2997]
    stamp: 902.9
    reprojection_error_px: 1.03
- id: placard_7
  text: '1.811'
  text_confidence: 1.0
  position: [6.2997, 56.5951, 1.5001]
  normal: [0.9894, 0.1437, 0.0202]
  orientation: [0.457959, 0.529298, 0.540119, 0.467321]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1012.8
  last_seen: 1012.8
  observations:
  - text: '1.811'
    confidence: 0.96
    position: [6.2997, 56.5951, 1.5001]
    normal: [0.9894, 0.1437, 0.0202]
    stamp: 1012.8
    reprojection_error_px: 0.038
- id: placard_8
  text: '1.809'
  text_confidence: 1.0
  position: [7.4438, 47.9195, 1.5013]
  normal: [0.8179, -0.1325, -0.5598]
  orientation: [0.672552, 0.57235, 0.304046, 0.357275]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1246.4
  last_seen: 1246.4
  observations:
  - text: '1.809'
    confidence: 0.55
    position: [7.4438, 47.9195, 1.5013]
    normal: [0.8179, -0.1325, -0.5598]
    stamp: 1246.4
    reprojection_error_px: 1.455
- id: placard_9
  text: '1.810'
  text_confidence: 0.0
  position: [7.6571, 61.193, 1.4925]
  normal: [0.1247, -0.9844, 0.1239]
  orientation: [0.660552, 0.041684, 0.04721, 0.748134]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1415.7
  last_seen: 1415.7
  observations:
  - text: '1.810'
    confidence: 0.0
    position: [7.6571, 61.193, 1.4925]
    normal: [0.1247, -0.9844, 0.1239]
    stamp: 1415.7
    reprojection_error_px: 1.16
- id: placard_10
  text: '1.201'
  text_confidence: 1.0
  position: [18.4907, 60.4698, 1.5043]
  normal: [-0.1424, 0.9895, -0.0245]
  orientation: [-0.051092, 0.7139, 0.6966, -0.049853]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1503.2
  last_seen: 1503.2
  observations:
  - text: '1.201'
    confidence: 0.95
    position: [18.4907, 60.4698, 1.5043]
    normal: [-0.1424, 0.9895, -0.0245]
    stamp: 1503.2
    reprojection_error_px: 0.06
- id: placard_11
  text: 1.202A
  text_confidence: 1.0
  position: [19.484, 62.4868, 1.5068]
  normal: [0.144, -0.9801, 0.1369]
  orientation: [0.655175, 0.047884, 0.054957, 0.751953]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1514.1
  last_seen: 1514.1
  observations:
  - text: 1.202A
    confidence: 0.87
    position: [19.484, 62.4868, 1.5068]
    normal: [0.144, -0.9801, 0.1369]
    stamp: 1514.1
    reprojection_error_px: 0.296
- id: placard_12
  text: '1.206'
  text_confidence: 0.5079
  position: [33.2409, 64.3041, 1.5031]
  normal: [0.1184, -0.9929, 0.0096]
  orientation: [0.702471, 0.041717, 0.042119, 0.709239]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 1963.7
  last_seen: 1963.7
  observations:
  - text: '1.204'
    confidence: 0.93
    position: [33.1146, 64.2871, 1.5055]
    normal: [0.1345, -0.9908, -0.0129]
    stamp: 1963.7
    reprojection_error_px: 1.672
  - text: '1.206'
    confidence: 0.96
    position: [33.3633, 64.3206, 1.5008]
    normal: [0.1026, -0.9942, 0.0314]
    stamp: 1963.7
    reprojection_error_px: 1.049
- id: placard_13
  text: '1.203'
  text_confidence: 1.0
  position: [34.3057, 62.5705, 1.5044]
  normal: [-0.0984, 0.9931, -0.0634]
  orientation: [-0.035987, 0.728284, 0.683496, -0.033774]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1973.7
  last_seen: 1973.7
  observations:
  - text: '1.203'
    confidence: 0.79
    position: [34.3057, 62.5705, 1.5044]
    normal: [-0.0984, 0.9931, -0.0634]
    stamp: 1973.7
    reprojection_error_px: 1.34
- id: placard_14
  text: 1.912C
  text_confidence: 1.0
  position: [41.6427, 65.7839, 1.5058]
  normal: [0.156, -0.987, 0.0374]
  orientation: [0.69164, 0.054331, 0.0564, 0.717984]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2554.2
  last_seen: 2554.2
  observations:
  - text: 1.912C
    confidence: 0.88
    position: [41.6427, 65.7839, 1.5058]
    normal: [0.156, -0.987, 0.0374]
    stamp: 2554.2
    reprojection_error_px: 1.668
- id: placard_15
  text: 1.911A
  text_confidence: 1.0
  position: [40.2788, 61.9897, 1.5065]
  normal: [0.9827, 0.1298, 0.132]
  orientation: [0.434271, 0.495404, 0.565729, 0.495918]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2568.0
  last_seen: 2568.0
  observations:
  - text: 1.911A
    confidence: 0.87
    position: [40.2788, 61.9897, 1.5065]
    normal: [0.9827, 0.1298, 0.132]
    stamp: 2568.0
    reprojection_error_px: 0.225
- id: placard_16
  text: '1.908'
  text_confidence: 1.0
  position: [43.0454, 60.0389, 1.5056]
  normal: [-0.9849, -0.148, 0.0895]
  orientation: [0.511322, -0.440234, -0.481562, 0.559323]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2580.4
  last_seen: 2580.4
  observations:
  - text: '1.908'
    confidence: 0.96
    position: [43.0454, 60.0389, 1.5056]
    normal: [-0.9849, -0.148, 0.0895]
    stamp: 2580.4
    reprojection_error_px: 1.142
- id: placard_17
  text: '1.908'
  text_confidence: 1.0
  position: [42.6967, 62.6151, 1.5047]
  normal: [-0.991, -0.1303, -0.032]
  orientation: [0.540031, -0.473669, -0.45875, 0.523022]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2665.0
  last_seen: 2665.0
  observations:
  - text: '1.908'
    confidence: 0.96
    position: [42.6967, 62.6151, 1.5047]
    normal: [-0.991, -0.1303, -0.032]
    stamp: 2665.0
    reprojection_error_px: 0.369
- id: placard_18
  text: '1.909'
  text_confidence: 1.0
  position: [41.2311, 54.2486, 1.5066]
  normal: [0.987, 0.108, 0.1187]
  orientation: [0.443124, 0.49424, 0.556863, 0.499271]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2825.6
  last_seen: 2825.6
  observations:
  - text: '1.909'
    confidence: 0.96
    position: [41.2311, 54.2486, 1.5066]
    normal: [0.987, 0.108, 0.1187]
    stamp: 2825.6
    reprojection_error_px: 0.652
- id: placard_19
  text: '1.906'
  text_confidence: 1.0
  position: [43.4484, 56.7646, 1.5065]
  normal: [-0.9823, -0.1406, 0.1242]
  orientation: [0.499967, -0.433512, -0.491157, 0.566449]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2837.8
  last_seen: 2837.8
  observations:
  - text: '1.906'
    confidence: 0.95
    position: [43.4484, 56.7646, 1.5065]
    normal: [-0.9823, -0.1406, 0.1242]
    stamp: 2837.8
    reprojection_error_px: 0.34
- id: placard_20
  text: '1.907'
  text_confidence: 1.0
  position: [41.6368, 51.2258, 1.504]
  normal: [0.9863, 0.1447, -0.079]
  orientation: [0.480206, 0.555802, 0.513485, 0.443644]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3190.6
  last_seen: 3190.6
  observations:
  - text: '1.907'
    confidence: 0.95
    position: [41.6368, 51.2258, 1.504]
    normal: [0.9863, 0.1447, -0.079]
    stamp: 3190.6
    reprojection_error_px: 0.143
- id: placard_21
  text: '1.906'
  text_confidence: 1.0
  position: [44.0499, 52.5546, 1.5051]
  normal: [-0.9912, -0.1291, 0.0295]
  orientation: [0.523401, -0.459665, -0.47344, 0.539086]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3346.3
  last_seen: 3346.3
  observations:
  - text: '1.906'
    confidence: 0.95
    position: [44.0499, 52.5546, 1.5051]
    normal: [-0.9912, -0.1291, 0.0295]
    stamp: 3346.3
    reprojection_error_px: 0.446
- id: placard_22
  text: '1.907'
  text_confidence: 1.0
  position: [42.4335, 45.1768, 1.5046]
  normal: [0.9899, 0.139, -0.0267]
  orientation: [0.470091, 0.540726, 0.526455, 0.457684]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3634.3
  last_seen: 3634.3
  observations:
  - text: '1.907'
    confidence: 0.96
    position: [42.4335, 45.1768, 1.5046]
    normal: [0.9899, 0.139, -0.0267]
    stamp: 3634.3
    reprojection_error_px: 0.805
- id: placard_23
  text: 1.904C
  text_confidence: 1.0
  position: [45.2487, 43.4908, 1.5079]
  normal: [-0.9672, -0.2196, 0.1273]
  orientation: [0.516222, -0.412141, -0.468422, 0.586716]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3647.1
  last_seen: 3647.1
  observations:
  - text: 1.904C
    confidence: 0.92
    position: [45.2487, 43.4908, 1.5079]
    normal: [-0.9672, -0.2196, 0.1273]
    stamp: 3647.1
    reprojection_error_px: 0.266
- id: placard_24
  text: '1.905'
  text_confidence: 1.0
  position: [45.2467, 24.3151, 1.5012]
  normal: [0.9875, 0.1508, 0.0458]
  orientation: [0.450041, 0.523979, 0.548563, 0.471156]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4290.8
  last_seen: 4290.8
  observations:
  - text: '1.905'
    confidence: 0.96
    position: [45.2467, 24.3151, 1.5012]
    normal: [0.9875, 0.1508, 0.0458]
    stamp: 4290.8
    reprojection_error_px: 0.282
- id: placard_25
  text: '1.903'
  text_confidence: 1.0
  position: [45.9445, 18.8577, 1.5183]
  normal: [0.9916, 0.124, 0.036]
  orientation: [0.459469, 0.520484, 0.539554, 0.476305]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4355.2
  last_seen: 4355.2
  observations:
  - text: '1.903'
    confidence: 0.96
    position: [45.9445, 18.8577, 1.5183]
    normal: [0.9916, 0.124, 0.036]
    stamp: 4355.2
    reprojection_error_px: 0.119
- id: placard_26
  text: '1.901'
  text_confidence: 1.0
  position: [46.2868, 16.788, 1.505]
  normal: [0.9866, 0.1442, 0.076]
  orientation: [0.444519, 0.514221, 0.554884, 0.479671]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4575.8
  last_seen: 4575.8
  observations:
  - text: '1.901'
    confidence: 0.96
    position: [46.2868, 16.788, 1.505]
    normal: [0.9866, 0.1442, 0.076]
    stamp: 4575.8
    reprojection_error_px: 1.36
- id: placard_27
  text: '1.910'
  text_confidence: 1.0
  position: [47.279, 10.7216, 1.5044]
  normal: [-0.1309, 0.9914, -0.0039]
  orientation: [-0.046457, 0.706973, 0.704194, -0.046275]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4819.9
  last_seen: 4819.9
  observations:
  - text: '1.910'
    confidence: 0.96
    position: [47.279, 10.7216, 1.5044]
    normal: [-0.1309, 0.9914, -0.0039]
    stamp: 4819.9
    reprojection_error_px: 0.213
- id: placard_28
  text: 1.405C
  text_confidence: 1.0
  position: [44.1157, 10.621, 1.5065]
  normal: [-0.1159, 0.9834, 0.1399]
  orientation: [-0.038449, 0.654651, 0.753654, -0.044264]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4833.8
  last_seen: 4833.8
  observations:
  - text: 1.405C
    confidence: 0.86
    position: [44.1157, 10.621, 1.5065]
    normal: [-0.1159, 0.9834, 0.1399]
    stamp: 4833.8
    reprojection_error_px: 0.233
- id: placard_29
  text: 1.402C
  text_confidence: 1.0
  position: [30.1283, 10.7242, 1.5014]
  normal: [-0.1343, -0.8309, -0.5399]
  orientation: [0.874667, -0.070227, -0.038384, 0.478071]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5146.3
  last_seen: 5146.3
  observations:
  - text: 1.402C
    confidence: 0.75
    position: [30.1283, 10.7242, 1.5014]
    normal: [-0.1343, -0.8309, -0.5399]
    stamp: 5146.3
    reprojection_error_px: 1.34
- id: placard_30
  text: '1.403'
  text_confidence: 1.0
  position: [25.1798, 8.1233, 1.5056]
  normal: [-0.1144, 0.9896, 0.0867]
  orientation: [-0.038862, 0.674639, 0.735904, -0.042391]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5228.5
  last_seen: 5228.5
  observations:
  - text: '1.403'
    confidence: 0.96
    position: [25.1798, 8.1233, 1.5056]
    normal: [-0.1144, 0.9896, 0.0867]
    stamp: 5228.5
    reprojection_error_px: 1.276
- id: placard_31
  text: 1.401C
  text_confidence: 1.0
  position: [21.3626, 7.6183, 1.5065]
  normal: [-0.1278, 0.9815, 0.1428]
  orientation: [-0.042361, 0.653293, 0.754335, -0.048913]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5339.5
  last_seen: 5339.5
  observations:
  - text: 1.401C
    confidence: 0.9
    position: [21.3626, 7.6183, 1.5065]
    normal: [-0.1278, 0.9815, 0.1428]
    stamp: 5339.5
    reprojection_error_px: 0.237
- id: placard_32
  text: '1.808'
  text_confidence: 1.0
  position: [14.9695, 6.4231, 1.5043]
  normal: [-0.1232, 0.9924, -0.0009]
  orientation: [-0.043672, 0.706074, 0.705443, -0.043633]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5896.2
  last_seen: 5896.2
  observations:
  - text: '1.808'
    confidence: 0.96
    position: [14.9695, 6.4231, 1.5043]
    normal: [-0.1232, 0.9924, -0.0009]
    stamp: 5896.2
    reprojection_error_px: 0.264
- id: placard_33
  text: '1.801'
  text_confidence: 1.0
  position: [12.6304, 8.9147, 1.5065]
  normal: [0.9909, 0.1338, -0.0163]
  orientation: [0.469115, 0.536732, 0.528054, 0.461529]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5908.7
  last_seen: 5908.7
  observations:
  - text: '1.801'
    confidence: 0.95
    position: [12.6304, 8.9147, 1.5065]
    normal: [0.9909, 0.1338, -0.0163]
    stamp: 5908.7
    reprojection_error_px: 0.085
- id: placard_34
  text: 1.803A
  text_confidence: 1.0
  position: [12.0391, 13.1178, 1.5205]
  normal: [0.9911, 0.1314, 0.0198]
  orientation: [0.461341, 0.526541, 0.537092, 0.470586]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6147.6
  last_seen: 6147.6
  observations:
  - text: 1.803A
    confidence: 0.9
    position: [12.0391, 13.1178, 1.5205]
    normal: [0.9911, 0.1314, 0.0198]
    stamp: 6147.6
    reprojection_error_px: 0.035
