format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '1.809'
  text_confidence: 1.0
  position: [8.2964, 41.3164, 1.5183]
  normal: [0.9787, -0.1408, -0.1492]
  orientation: [0.572903, 0.496362, 0.427091, 0.492951]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 12.3
  last_seen: 12.3
  observations:
  - text: '1.809'
    confidence: 0.9
    position: [8.2964, 41.3164, 1.5183]
    normal: [0.9787, -0.1408, -0.1492]
    stamp: 12.3
    reprojection_error_px: 0.845
- id: placard_1
  text: '1.804'
  text_confidence: 1.0
  position: [11.1966, 39.2896, 1.5059]
  normal: [-0.9841, -0.1389, 0.1111]
  orientation: [0.503272, -0.437242, -0.488833, 0.562654]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 25.5
  last_seen: 25.5
  observations:
  - text: '1.804'
    confidence: 0.96
    position: [11.1966, 39.2896, 1.5059]
    normal: [-0.9841, -0.1389, 0.1111]
    stamp: 25.5
    reprojection_error_px: 0.521
- id: placard_2
  text: '1.807'
  text_confidence: 1.0
  position: [8.8319, 37.3598, 1.5067]
  normal: [0.9803, 0.1372, 0.1418]
  orientation: [0.429903, 0.494238, 0.570096, 0.495887]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 39.7
  last_seen: 39.7
  observations:
  - text: '1.807'
    confidence: 0.96
    position: [8.8319, 37.3598, 1.5067]
    normal: [0.9803, 0.1372, 0.1418]
    stamp: 39.7
    reprojection_error_px: 0.229
- id: placard_3
  text: '1.804'
  text_confidence: 1.0
  position: [10.2967, 46.1334, 1.5036]
  normal: [-0.9894, -0.1139, -0.0901]
  orientation: [0.551087, -0.491275, -0.448838, 0.503483]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 375.7
  last_seen: 375.7
  observations:
  - text: '1.804'
    confidence: 0.96
    position: [10.2967, 46.1334, 1.5036]
    normal: [-0.9894, -0.1139, -0.0901]
    stamp: 375.7
    reprojection_error_px: 0.288
- id: placard_4
  text: '1.809'
  text_confidence: 1.0
  position: [7.4313, 47.9176, 1.507]
  normal: [0.9775, 0.1545, 0.1433]
  orientation: [0.42514, 0.497597, 0.574839, 0.491134]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 388.4
  last_seen: 388.4
  observations:
  - text: '1.809'
    confidence: 0.96
    position: [7.4313, 47.9176, 1.507]
    normal: [0.9775, 0.1545, 0.1433]
    stamp: 388.4
    reprojection_error_px: 0.244
- id: placard_5
  text: '1.806'
  text_confidence: 1.0
  position: [9.7429, 50.344, 1.504]
  normal: [-0.7763, -0.2975, -0.5557]
  orientation: [0.72672, -0.499739, -0.267058, 0.388356]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 400.1
  last_seen: 400.1
  observations:
  - text: '1.806'
    confidence: 0.86
    position: [9.7429, 50.344, 1.504]
    normal: [-0.7763, -0.2975, -0.5557]
    stamp: 400.1
    reprojection_error_px: 1.625
- id: placard_6
  text: '1.811'
  text_confidence: 1.0
  position: [6.2792, 56.5955, 1.5081]
  normal: [0.9879, 0.0897, 0.1264]
  orientation: [0.44571, 0.487989, 0.554126, 0.506116]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 622.1
  last_seen: 622.1
  observations:
  - text: '1.811'
    confidence: 0.94
    position: [6.2792, 56.5955, 1.5081]
    normal: [0.9879, 0.0897, 0.1264]
    stamp: 622.1
    reprojection_error_px: 0.206
- id: placard_7
  text: '1.806'
  text_confidence: 1.0
  position: [9.2926, 53.965, 1.5194]
  normal: [-0.9476, 0.1019, -0.3029]
  orientation: [-0.539342, 0.600457, 0.439223, -0.394518]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 645.8
  last_seen: 645.8
  observations:
  - text: '1.806'
    confidence: 0.95
    position: [9.2926, 53.965, 1.5194]
    normal: [-0.9476, 0.1019, -0.3029]
    stamp: 645.8
    reprojection_error_px: 1.106
- id: placard_8
  text: '1.810'
  text_confidence: 0.0
  position: [7.6178, 61.2434, 1.5103]
  normal: [0.2011, -0.9788, 0.0379]
  orientation: [0.690011, 0.070135, 0.072847, 0.7167]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 824.7
  last_seen: 824.7
  observations:
  - text: '1.810'
    confidence: 0.0
    position: [7.6178, 61.2434, 1.5103]
    normal: [0.2011, -0.9788, 0.0379]
    stamp: 824.7
    reprojection_error_px: 0.333
- id: placard_9
  text: '1.201'
  text_confidence: 1.0
  position: [18.4937, 60.4679, 1.5055]
  normal: [-0.1166, 0.9925, 0.0369]
  orientation: [-0.040547, 0.692764, 0.718793, -0.042071]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1058.0
  last_seen: 1058.0
  observations:
  - text: '1.201'
    confidence: 0.87
    position: [18.4937, 60.4679, 1.5055]
    normal: [-0.1166, 0.9925, 0.0369]
    stamp: 1058.0
    reprojection_error_px: 1.616
- id: placard_10
  text: 1.202A
  text_confidence: 1.0
  position: [19.4834, 62.4839, 1.5042]
  normal: [0.114, -0.9923, -0.0478]
  orientation: [0.722631, 0.04137, 0.039437, 0.688867]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1127.7
  last_seen: 1127.7
  observations:
  - text: 1.202A
    confidence: 0.87
    position: [19.4834, 62.4839, 1.5042]
    normal: [0.114, -0.9923, -0.0478]
    stamp: 1127.7
    reprojection_error_px: 1.251
- id: placard_11
  text: '1.206'
  text_confidence: 0.5975
  position: [33.2659, 64.308, 1.5025]
  normal: [0.3699, -0.8864, -0.2785]
  orientation: [0.783963, 0.157, 0.117943, 0.588934]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 1399.2
  last_seen: 1399.2
  observations:
  - text: '1.204'
    confidence: 0.64
    position: [33.1225, 64.2701, 1.4996]
    normal: [0.6344, -0.5335, -0.5595]
    stamp: 1399.2
    reprojection_error_px: 1.287
  - text: '1.206'
    confidence: 0.95
    position: [33.3625, 64.3336, 1.5045]
    normal: [0.1355, -0.9897, -0.047]
    stamp: 1399.2
    reprojection_error_px: 0.173
- id: placard_12
  text: '1.203'
  text_confidence: 1.0
  position: [34.3036, 62.5706, 1.5041]
  normal: [-0.1451, 0.9878, -0.057]
  orientation: [-0.052976, 0.725061, 0.684818, -0.050036]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1460.3
  last_seen: 1460.3
  observations:
  - text: '1.203'
    confidence: 0.96
    position: [34.3036, 62.5706, 1.5041]
    normal: [-0.1451, 0.9878, -0.057]
    stamp: 1460.3
    reprojection_error_px: 0.105
- id: placard_13
  text: 1.912C
  text_confidence: 1.0
  position: [41.6424, 65.7843, 1.5061]
  normal: [0.1581, -0.9865, 0.0439]
  orientation: [0.689239, 0.054877, 0.05734, 0.720173]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1963.2
  last_seen: 1963.2
  observations:
  - text: 1.912C
    confidence: 0.79
    position: [41.6424, 65.7843, 1.5061]
    normal: [0.1581, -0.9865, 0.0439]
    stamp: 1963.2
    reprojection_error_px: 1.56
- id: placard_14
  text: 1.911A
  text_confidence: 1.0
  position: [40.2546, 61.9603, 1.5095]
  normal: [0.9864, 0.1641, 0.0098]
  orientation: [0.45488, 0.536805, 0.542118, 0.459383]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1975.6
  last_seen: 1975.6
  observations:
  - text: 1.911A
    confidence: 0.9
    position: [40.2546, 61.9603, 1.5095]
    normal: [0.9864, 0.1641, 0.0098]
    stamp: 1975.6
    reprojection_error_px: 0.043
- id: placard_15
  text: '1.908'
  text_confidence: 1.0
  position: [43.0456, 60.039, 1.5043]
  normal: [-0.988, -0.138, -0.0691]
  orientation: [0.551591, -0.479901, -0.447804, 0.514698]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1988.4
  last_seen: 1988.4
  observations:
  - text: '1.908'
    confidence: 0.96
    position: [43.0456, 60.039, 1.5043]
    normal: [-0.988, -0.138, -0.0691]
    stamp: 1988.4
    reprojection_error_px: 0.343
- id: placard_16
  text: '1.909'
  text_confidence: 1.0
  position: [41.2474, 54.249, 1.5002]
  normal: [0.9918, 0.1244, 0.0302]
  orientation: [0.460734, 0.522119, 0.53815, 0.47488]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2043.9
  last_seen: 2043.9
  observations:
  - text: '1.909'
    confidence: 0.96
    position: [41.2474, 54.249, 1.5002]
    normal: [0.9918, 0.1244, 0.0302]
    stamp: 2043.9
    reprojection_error_px: 0.14
- id: placard_17
  text: '1.907'
  text_confidence: 1.0
  position: [41.6364, 51.2244, 1.5047]
  normal: [0.9917, 0.1262, -0.0257]
  orientation: [0.473358, 0.537399, 0.523745, 0.46133]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2057.6
  last_seen: 2057.6
  observations:
  - text: '1.907'
    confidence: 0.52
    position: [41.6364, 51.2244, 1.5047]
    normal: [0.9917, 0.1262, -0.0257]
    stamp: 2057.6
    reprojection_error_px: 1.018
- id: placard_18
  text: '1.906'
  text_confidence: 1.0
  position: [44.049, 52.555, 1.5044]
  normal: [-0.9908, -0.1343, -0.0156]
  orientation: [0.536666, -0.468824, -0.46156, 0.528352]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2154.9
  last_seen: 2154.9
  observations:
  - text: '1.906'
    confidence: 0.95
    position: [44.049, 52.555, 1.5044]
    normal: [-0.9908, -0.1343, -0.0156]
    stamp: 2154.9
    reprojection_error_px: 0.053
- id: placard_19
  text: 1.904C
  text_confidence: 1.0
  position: [44.6496, 47.8431, 1.5067]
  normal: [-0.9837, -0.1169, 0.1367]
  orientation: [0.491214, -0.436284, -0.500639, 0.563672]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2174.2
  last_seen: 2174.2
  observations:
  - text: 1.904C
    confidence: 0.81
    position: [44.6496, 47.8431, 1.5067]
    normal: [-0.9837, -0.1169, 0.1367]
    stamp: 2174.2
    reprojection_error_px: 0.228
- id: placard_20
  text: '1.907'
  text_confidence: 1.0
  position: [42.4343, 45.1764, 1.5052]
  normal: [0.9917, 0.1113, 0.0647]
  orientation: [0.455802, 0.509811, 0.543921, 0.486299]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2186.9
  last_seen: 2186.9
  observations:
  - text: '1.907'
    confidence: 0.78
    position: [42.4343, 45.1764, 1.5052]
    normal: [0.9917, 0.1113, 0.0647]
    stamp: 2186.9
    reprojection_error_px: 1.702
- id: placard_21
  text: 1.904C
  text_confidence: 1.0
  position: [45.2461, 43.4853, 1.5066]
  normal: [-0.9795, -0.1416, 0.143]
  orientation: [0.494881, -0.428475, -0.494834, 0.571525]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2227.7
  last_seen: 2227.7
  observations:
  - text: 1.904C
    confidence: 0.9
    position: [45.2461, 43.4853, 1.5066]
    normal: [-0.9795, -0.1416, 0.143]
    stamp: 2227.7
    reprojection_error_px: 0.237
- id: placard_22
  text: '1.906'
  text_confidence: 1.0
  position: [43.4461, 56.7626, 1.504]
  normal: [-0.9882, -0.1441, -0.0511]
  orientation: [0.548361, -0.474185, -0.450541, 0.521019]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2684.2
  last_seen: 2684.2
  observations:
  - text: '1.906'
    confidence: 0.96
    position: [43.4461, 56.7626, 1.504]
    normal: [-0.9882, -0.1441, -0.0511]
    stamp: 2684.2
    reprojection_error_px: 0.222
- id: placard_23
  text: '1.908'
  text_confidence: 1.0
  position: [42.6967, 62.6152, 1.5047]
  normal: [-0.9911, -0.1302, -0.0275]
  orientation: [0.538822, -0.472665, -0.459848, 0.524211]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2735.3
  last_seen: 2735.3
  observations:
  - text: '1.908'
    confidence: 0.96
    position: [42.6967, 62.6152, 1.5047]
    normal: [-0.9911, -0.1302, -0.0275]
    stamp: 2735.3
    reprojection_error_px: 0.368
- id: placard_24
  text: '1.905'
  text_confidence: 1.0
  position: [45.2364, 24.3103, 1.5044]
  normal: [0.9922, 0.1247, -0.0085]
  orientation: [0.469784, 0.532512, 0.527988, 0.465793]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3950.9
  last_seen: 3950.9
  observations:
  - text: '1.905'
    confidence: 0.96
    position: [45.2364, 24.3103, 1.5044]
    normal: [0.9922, 0.1247, -0.0085]
    stamp: 3950.9
    reprojection_error_px: 0.286
- id: placard_25
  text: '1.903'
  text_confidence: 1.0
  position: [45.9353, 18.8439, 1.5207]
  normal: [0.9256, -0.2414, -0.2914]
  orientation: [0.635859, 0.491304, 0.363935, 0.471014]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4050.9
  last_seen: 4050.9
  observations:
  - text: '1.903'
    confidence: 0.95
    position: [45.9353, 18.8439, 1.5207]
    normal: [0.9256, -0.2414, -0.2914]
    stamp: 4050.9
    reprojection_error_px: 0.98
- id: placard_26
  text: '1.902'
  text_confidence: 1.0
  position: [48.8506, 16.578, 1.5065]
  normal: [-0.984, -0.1448, 0.1035]
  orientation: [0.506698, -0.437602, -0.485513, 0.562174]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4179.3
  last_seen: 4179.3
  observations:
  - text: '1.902'
    confidence: 0.96
    position: [48.8506, 16.578, 1.5065]
    normal: [-0.984, -0.1448, 0.1035]
    stamp: 4179.3
    reprojection_error_px: 1.058
- id: placard_27
  text: '1.910'
  text_confidence: 1.0
  position: [47.2783, 10.7161, 1.507]
  normal: [-0.0961, 0.9928, 0.0718]
  orientation: [-0.032865, 0.680449, 0.731205, -0.035317]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4279.2
  last_seen: 4279.2
  observations:
  - text: '1.910'
    confidence: 0.96
    position: [47.2783, 10.7161, 1.507]
    normal: [-0.0961, 0.9928, 0.0718]
    stamp: 4279.2
    reprojection_error_px: 1.046
- id: placard_28
  text: 1.405C
  text_confidence: 1.0
  position: [44.1163, 10.6217, 1.5056]
  normal: [-0.1478, 0.9851, 0.0878]
  orientation: [-0.050244, 0.673491, 0.735442, -0.054865]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4293.4
  last_seen: 4293.4
  observations:
  - text: 1.405C
    confidence: 0.88
    position: [44.1163, 10.6217, 1.5056]
    normal: [-0.1478, 0.9851, 0.0878]
    stamp: 4293.4
    reprojection_error_px: 1.477
- id: placard_29
  text: '1.901'
  text_confidence: 1.0
  position: [46.3049, 16.7909, 1.4978]
  normal: [0.9932, 0.1162, -0.008]
  orientation: [0.471936, 0.53036, 0.526129, 0.46817]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4722.8
  last_seen: 4722.8
  observations:
  - text: '1.901'
    confidence: 0.96
    position: [46.3049, 16.7909, 1.4978]
    normal: [0.9932, 0.1162, -0.008]
    stamp: 4722.8
    reprojection_error_px: 0.067
- id: placard_30
  text: 1.402C
  text_confidence: 1.0
  position: [30.1284, 10.7229, 1.5012]
  normal: [-0.1287, -0.8174, -0.5616]
  orientation: [0.880925, -0.068907, -0.036513, 0.466787]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5031.5
  last_seen: 5031.5
  observations:
  - text: 1.402C
    confidence: 0.54
    position: [30.1284, 10.7229, 1.5012]
    normal: [-0.1287, -0.8174, -0.5616]
    stamp: 5031.5
    reprojection_error_px: 1.468
- id: placard_31
  text: '1.403'
  text_confidence: 1.0
  position: [25.1794, 8.1223, 1.506]
  normal: [-0.1336, 0.9863, 0.0968]
  orientation: [-0.045212, 0.67049, 0.738861, -0.049823]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5112.6
  last_seen: 5112.6
  observations:
  - text: '1.403'
    confidence: 0.95
    position: [25.1794, 8.1223, 1.506]
    normal: [-0.1336, 0.9863, 0.0968]
    stamp: 5112.6
    reprojection_error_px: 0.625
- id: placard_32
  text: 1.401C
  text_confidence: 1.0
  position: [21.3631, 7.6177, 1.5067]
  normal: [-0.1289, 0.9812, 0.1439]
  orientation: [-0.042708, 0.652847, 0.754672, -0.049369]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5225.3
  last_seen: 5225.3
  observations:
  - text: 1.401C
    confidence: 0.88
    position: [21.3631, 7.6177, 1.5067]
    normal: [-0.1289, 0.9812, 0.1439]
    stamp: 5225.3
    reprojection_error_px: 0.237
- id: placard_33
  text: '1.808'
  text_confidence: 1.0
  position: [14.961, 6.4318, 1.5013]
  normal: [-0.1381, 0.9903, -0.0155]
  orientation: [-0.049336, 0.710854, 0.699923, -0.048577]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5523.6
  last_seen: 5523.6
  observations:
  - text: '1.808'
    confidence: 0.95
    position: [14.961, 6.4318, 1.5013]
    normal: [-0.1381, 0.9903, -0.0155]
    stamp: 5523.6
    reprojection_error_px: 0.412
- id: placard_34
  text: '1.801'
  text_confidence: 1.0
  position: [12.646, 8.9163, 1.502]
  normal: [0.9936, 0.1033, 0.0456]
  orientation: [0.46252, 0.513096, 0.53706, 0.484122]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5535.3
  last_seen: 5535.3
  observations:
  - text: '1.801'
    confidence: 0.96
    position: [12.646, 8.9163, 1.502]
    normal: [0.9936, 0.1033, 0.0456]
    stamp: 5535.3
    reprojection_error_px: 0.415
- id: placard_35
  text: '1.803'
  text_confidence: 1.0
  position: [12.0588, 13.1102, 1.5127]
  normal: [0.9375, -0.2398, -0.2522]
  orientation: [0.624984, 0.485258, 0.375014, 0.482995]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5708.5
  last_seen: 5708.5
  observations:
  - text: '1.803'
    confidence: 0.45
    position: [12.0588, 13.1102, 1.5127]
    normal: [0.9375, -0.2398, -0.2522]
    stamp: 5708.5
    reprojection_error_px: 0.415
