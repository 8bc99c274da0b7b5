format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '1.809'
  text_confidence: 1.0
  position: [8.3524, 41.333, 1.4988]
  normal: [0.9913, 0.1319, 0.0]
  orientation: [0.465869, 0.531945, 0.531945, 0.465869]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 14.6
  last_seen: 14.6
  observations:
  - text: '1.809'
    confidence: 0.96
    position: [8.3524, 41.333, 1.4988]
    normal: [0.9913, 0.1319, 0.0]
    stamp: 14.6
    reprojection_error_px: 0.13
- id: placard_1
  text: '1.804'
  text_confidence: 1.0
  position: [11.1771, 39.2876, 1.4996]
  normal: [-0.991, -0.1339, 0.0]
  orientation: [0.532414, -0.465334, -0.465334, 0.532414]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 61.6
  last_seen: 61.6
  observations:
  - text: '1.804'
    confidence: 0.96
    position: [11.1771, 39.2876, 1.4996]
    normal: [-0.991, -0.1339, 0.0]
    stamp: 61.6
    reprojection_error_px: 1.224
- id: placard_2
  text: '1.807'
  text_confidence: 1.0
  position: [8.8522, 37.363, 1.4989]
  normal: [0.9909, 0.1349, 0.0]
  orientation: [0.465058, 0.532655, 0.532655, 0.465058]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 72.0
  last_seen: 72.0
  observations:
  - text: '1.807'
    confidence: 0.96
    position: [8.8522, 37.363, 1.4989]
    normal: [0.9909, 0.1349, 0.0]
    stamp: 72.0
    reprojection_error_px: 1.043
- id: placard_3
  text: '1.805'
  text_confidence: 1.0
  position: [9.5519, 32.4625, 1.4986]
  normal: [0.9911, 0.1334, 0.0]
  orientation: [0.465446, 0.532316, 0.532316, 0.465446]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 156.7
  last_seen: 156.7
  observations:
  - text: '1.805'
    confidence: 0.95
    position: [9.5519, 32.4625, 1.4986]
    normal: [0.9911, 0.1334, 0.0]
    stamp: 156.7
    reprojection_error_px: 0.291
- id: placard_4
  text: '1.802'
  text_confidence: 1.0
  position: [13.9794, 18.3761, 1.4987]
  normal: [-0.9912, -0.1323, 0.0]
  orientation: [0.532037, -0.465764, -0.465764, 0.532037]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 340.5
  last_seen: 340.5
  observations:
  - text: '1.802'
    confidence: 0.96
    position: [13.9794, 18.3761, 1.4987]
    normal: [-0.9912, -0.1323, 0.0]
    stamp: 340.5
    reprojection_error_px: 0.086
- id: placard_5
  text: 1.803A
  text_confidence: 1.0
  position: [12.1031, 13.1302, 1.5002]
  normal: [0.9912, 0.1323, 0.0]
  orientation: [0.465742, 0.532057, 0.532057, 0.465742]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 778.1
  last_seen: 778.1
  observations:
  - text: 1.803A
    confidence: 0.92
    position: [12.1031, 13.1302, 1.5002]
    normal: [0.9912, 0.1323, 0.0]
    stamp: 778.1
    reprojection_error_px: 0.228
- id: placard_6
  text: '1.801'
  text_confidence: 1.0
  position: [12.6556, 8.9171, 1.4988]
  normal: [0.9913, 0.1317, 0.0]
  orientation: [0.465918, 0.531902, 0.531902, 0.465918]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 852.7
  last_seen: 852.7
  observations:
  - text: '1.801'
    confidence: 0.72
    position: [12.6556, 8.9171, 1.4988]
    normal: [0.9913, 0.1317, 0.0]
    stamp: 852.7
    reprojection_error_px: 1.243
- id: placard_7
  text: '1.808'
  text_confidence: 1.0
  position: [14.9626, 6.4405, 1.4987]
  normal: [-0.1332, 0.9911, 0.0]
  orientation: [-0.0472, 0.70553, 0.70553, -0.0472]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 864.1
  last_seen: 1467.3
  observations:
  - text: '1.808'
    confidence: 0.87
    position: [14.9637, 6.4407, 1.4991]
    normal: [-0.132, 0.9912, 0.0]
    stamp: 864.1
    reprojection_error_px: 1.722
  - text: '1.808'
    confidence: 0.96
    position: [14.9617, 6.4404, 1.4983]
    normal: [-0.1343, 0.9909, 0.0]
    stamp: 1467.3
    reprojection_error_px: 0.045
- id: placard_8
  text: '1.403'
  text_confidence: 1.0
  position: [25.1772, 8.1424, 1.4986]
  normal: [-0.1351, 0.9908, 0.0]
  orientation: [-0.047885, 0.705484, 0.705484, -0.047885]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1038.5
  last_seen: 1038.5
  observations:
  - text: '1.403'
    confidence: 0.95
    position: [25.1772, 8.1424, 1.4986]
    normal: [-0.1351, 0.9908, 0.0]
    stamp: 1038.5
    reprojection_error_px: 0.455
- id: placard_9
  text: 1.402C
  text_confidence: 1.0
  position: [30.1305, 10.7148, 1.5002]
  normal: [0.1332, -0.9911, 0.0]
  orientation: [0.70553, 0.047188, 0.047188, 0.70553]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1135.7
  last_seen: 1135.7
  observations:
  - text: 1.402C
    confidence: 0.89
    position: [30.1305, 10.7148, 1.5002]
    normal: [0.1332, -0.9911, 0.0]
    stamp: 1135.7
    reprojection_error_px: 0.231
- id: placard_10
  text: 1.401C
  text_confidence: 1.0
  position: [21.3604, 7.638, 1.5001]
  normal: [-0.1319, 0.9913, 0.0]
  orientation: [-0.046725, 0.705561, 0.705561, -0.046725]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1248.7
  last_seen: 1248.7
  observations:
  - text: 1.401C
    confidence: 0.89
    position: [21.3604, 7.638, 1.5001]
    normal: [-0.1319, 0.9913, 0.0]
    stamp: 1248.7
    reprojection_error_px: 0.246
- id: placard_11
  text: 1.405C
  text_confidence: 1.0
  position: [44.1142, 10.6408, 1.499]
  normal: [-0.1331, 0.9911, 0.0]
  orientation: [-0.047172, 0.705532, 0.705532, -0.047172]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2008.1
  last_seen: 2008.1
  observations:
  - text: 1.405C
    confidence: 0.79
    position: [44.1142, 10.6408, 1.499]
    normal: [-0.1331, 0.9911, 0.0]
    stamp: 2008.1
    reprojection_error_px: 0.849
- id: placard_12
  text: '1.910'
  text_confidence: 1.0
  position: [47.2778, 10.7405, 1.4989]
  normal: [-0.1321, 0.9912, 0.0]
  orientation: [-0.046793, 0.705557, 0.705557, -0.046793]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2106.3
  last_seen: 2106.3
  observations:
  - text: '1.910'
    confidence: 0.6
    position: [47.2778, 10.7405, 1.4989]
    normal: [-0.1321, 0.9912, 0.0]
    stamp: 2106.3
    reprojection_error_px: 1.131
- id: placard_13
  text: '1.902'
  text_confidence: 1.0
  position: [48.8297, 16.5722, 1.4988]
  normal: [-0.9909, -0.1344, 0.0]
  orientation: [0.532533, -0.465198, -0.465198, 0.532533]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2239.0
  last_seen: 2239.0
  observations:
  - text: '1.902'
    confidence: 0.96
    position: [48.8297, 16.5722, 1.4988]
    normal: [-0.9909, -0.1344, 0.0]
    stamp: 2239.0
    reprojection_error_px: 0.968
- id: placard_14
  text: '1.905'
  text_confidence: 1.0
  position: [45.2543, 24.3161, 1.5002]
  normal: [0.9912, 0.1321, 0.0]
  orientation: [0.465804, 0.532002, 0.532002, 0.465804]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2435.9
  last_seen: 2435.9
  observations:
  - text: '1.905'
    confidence: 0.96
    position: [45.2543, 24.3161, 1.5002]
    normal: [0.9912, 0.1321, 0.0]
    stamp: 2435.9
    reprojection_error_px: 0.282
- id: placard_15
  text: 1.904C
  text_confidence: 1.0
  position: [45.2264, 43.482, 1.4994]
  normal: [-0.9912, -0.1322, 0.0]
  orientation: [0.532029, -0.465774, -0.465774, 0.532029]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2655.6
  last_seen: 2655.6
  observations:
  - text: 1.904C
    confidence: 0.9
    position: [45.2264, 43.482, 1.4994]
    normal: [-0.9912, -0.1322, 0.0]
    stamp: 2655.6
    reprojection_error_px: 0.282
- id: placard_16
  text: '1.907'
  text_confidence: 1.0
  position: [42.4533, 45.1789, 1.4992]
  normal: [0.991, 0.1336, 0.0]
  orientation: [0.465406, 0.53235, 0.53235, 0.465406]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 2667.4
  last_seen: 3968.7
  observations:
  - text: '1.907'
    confidence: 0.96
    position: [42.4534, 45.1789, 1.5003]
    normal: [0.9912, 0.1327, 0.0]
    stamp: 2667.4
    reprojection_error_px: 0.232
  - text: '1.907'
    confidence: 0.96
    position: [42.4533, 45.1788, 1.4982]
    normal: [0.9909, 0.1344, 0.0]
    stamp: 3968.7
    reprojection_error_px: 0.291
- id: placard_17
  text: 1.904C
  text_confidence: 1.0
  position: [44.6292, 47.8413, 1.5003]
  normal: [-0.9911, -0.1329, 0.0]
  orientation: [0.532192, -0.465587, -0.465587, 0.532192]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2682.0
  last_seen: 2682.0
  observations:
  - text: 1.904C
    confidence: 0.85
    position: [44.6292, 47.8413, 1.5003]
    normal: [-0.9911, -0.1329, 0.0]
    stamp: 2682.0
    reprojection_error_px: 0.256
- id: placard_18
  text: '1.907'
  text_confidence: 1.0
  position: [41.6559, 51.2267, 1.4998]
  normal: [0.9911, 0.1333, 0.0]
  orientation: [0.465494, 0.532274, 0.532274, 0.465494]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 2771.4
  last_seen: 3479.1
  observations:
  - text: '1.907'
    confidence: 0.96
    position: [41.6558, 51.2276, 1.5002]
    normal: [0.9914, 0.1312, 0.0]
    stamp: 2771.4
    reprojection_error_px: 0.257
  - text: '1.907'
    confidence: 0.91
    position: [41.6559, 51.2257, 1.4993]
    normal: [0.9908, 0.1354, 0.0]
    stamp: 3479.1
    reprojection_error_px: 0.798
- id: placard_19
  text: '1.906'
  text_confidence: 1.0
  position: [44.0302, 52.5538, 1.4996]
  normal: [-0.9912, -0.1322, 0.0]
  orientation: [0.532029, -0.465773, -0.465773, 0.532029]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3299.3
  last_seen: 3299.3
  observations:
  - text: '1.906'
    confidence: 0.95
    position: [44.0302, 52.5538, 1.4996]
    normal: [-0.9912, -0.1322, 0.0]
    stamp: 3299.3
    reprojection_error_px: 1.443
- id: placard_20
  text: '1.909'
  text_confidence: 1.0
  position: [41.2522, 54.2508, 1.5002]
  normal: [0.9911, 0.1328, 0.0]
  orientation: [0.465626, 0.532159, 0.532159, 0.465626]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3464.4
  last_seen: 3464.4
  observations:
  - text: '1.909'
    confidence: 0.96
    position: [41.2522, 54.2508, 1.5002]
    normal: [0.9911, 0.1328, 0.0]
    stamp: 3464.4
    reprojection_error_px: 0.232
- id: placard_21
  text: '1.906'
  text_confidence: 1.0
  position: [43.4281, 56.761, 1.4997]
  normal: [-0.9912, -0.1322, 0.0]
  orientation: [0.53203, -0.465773, -0.465773, 0.53203]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 3670.9
  last_seen: 4819.3
  observations:
  - text: '1.906'
    confidence: 0.48
    position: [43.4282, 56.7608, 1.4986]
    normal: [-0.9912, -0.1323, 0.0]
    stamp: 3670.9
    reprojection_error_px: 0.869
  - text: '1.906'
    confidence: 0.96
    position: [43.4281, 56.7611, 1.5002]
    normal: [-0.9912, -0.1322, 0.0]
    stamp: 4819.3
    reprojection_error_px: 0.297
- id: placard_22
  text: '1.901'
  text_confidence: 1.0
  position: [46.3046, 16.79, 1.5002]
  normal: [0.9912, 0.1326, 0.0]
  orientation: [0.46566, 0.532129, 0.532129, 0.46566]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4180.5
  last_seen: 4180.5
  observations:
  - text: '1.901'
    confidence: 0.96
    position: [46.3046, 16.79, 1.5002]
    normal: [0.9912, 0.1326, 0.0]
    stamp: 4180.5
    reprojection_error_px: 0.266
- id: placard_23
  text: '1.908'
  text_confidence: 1.0
  position: [43.026, 60.0364, 1.5003]
  normal: [-0.9913, -0.1314, 0.0]
  orientation: [0.531841, -0.465988, -0.465988, 0.531841]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4834.3
  last_seen: 4834.3
  observations:
  - text: '1.908'
    confidence: 0.95
    position: [43.026, 60.0364, 1.5003]
    normal: [-0.9913, -0.1314, 0.0]
    stamp: 4834.3
    reprojection_error_px: 0.234
- id: placard_24
  text: '1.908'
  text_confidence: 1.0
  position: [42.6771, 62.6119, 1.5001]
  normal: [-0.9912, -0.1326, 0.0]
  orientation: [0.532129, -0.465659, -0.465659, 0.532129]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4846.4
  last_seen: 4846.4
  observations:
  - text: '1.908'
    confidence: 0.93
    position: [42.6771, 62.6119, 1.5001]
    normal: [-0.9912, -0.1326, 0.0]
    stamp: 4846.4
    reprojection_error_px: 0.311
- id: placard_25
  text: 1.912C
  text_confidence: 1.0
  position: [41.6469, 65.7635, 1.4984]
  normal: [0.136, -0.9907, 0.0]
  orientation: [0.705463, 0.048186, 0.048186, 0.705463]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4856.7
  last_seen: 4856.7
  observations:
  - text: 1.912C
    confidence: 0.71
    position: [41.6469, 65.7635, 1.4984]
    normal: [0.136, -0.9907, 0.0]
    stamp: 4856.7
    reprojection_error_px: 0.614
- id: placard_26
  text: 1.911A
  text_confidence: 1.0
  position: [40.2991, 61.9927, 1.5003]
  normal: [0.9912, 0.1324, 0.0]
  orientation: [0.465731, 0.532066, 0.532066, 0.465731]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4870.8
  last_seen: 4870.8
  observations:
  - text: 1.911A
    confidence: 0.91
    position: [40.2991, 61.9927, 1.5003]
    normal: [0.9912, 0.1324, 0.0]
    stamp: 4870.8
    reprojection_error_px: 0.242
- id: placard_27
  text: '1.203'
  text_confidence: 1.0
  position: [34.3025, 62.5893, 1.4992]
  normal: [-0.1327, 0.9912, 0.0]
  orientation: [-0.047015, 0.705542, 0.705542, -0.047015]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4932.6
  last_seen: 4932.6
  observations:
  - text: '1.203'
    confidence: 0.82
    position: [34.3025, 62.5893, 1.4992]
    normal: [-0.1327, 0.9912, 0.0]
    stamp: 4932.6
    reprojection_error_px: 1.761
- id: placard_28
  text: '1.206'
  text_confidence: 0.5
  position: [33.2423, 64.2906, 1.4985]
  normal: [0.1326, -0.9912, 0.0]
  orientation: [0.705544, 0.046978, 0.046978, 0.705544]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 5273.8
  last_seen: 5273.8
  observations:
  - text: '1.206'
    confidence: 0.95
    position: [33.3647, 64.3145, 1.4985]
    normal: [0.1326, -0.9912, 0.0]
    stamp: 5273.8
    reprojection_error_px: 0.443
  - text: '1.204'
    confidence: 0.95
    position: [33.1199, 64.2667, 1.4985]
    normal: [0.1325, -0.9912, 0.0]
    stamp: 5273.8
    reprojection_error_px: 0.355
- id: placard_29
  text: 1.202A
  text_confidence: 1.0
  position: [19.4873, 62.4664, 1.5002]
  normal: [0.1334, -0.9911, 0.0]
  orientation: [0.705525, 0.047276, 0.047276, 0.705525]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5592.5
  last_seen: 5592.5
  observations:
  - text: 1.202A
    confidence: 0.91
    position: [19.4873, 62.4664, 1.5002]
    normal: [0.1334, -0.9911, 0.0]
    stamp: 5592.5
    reprojection_error_px: 0.227
- id: placard_30
  text: '1.201'
  text_confidence: 1.0
  position: [18.4914, 60.4882, 1.5003]
  normal: [-0.1317, 0.9913, 0.0]
  orientation: [-0.046655, 0.705566, 0.705566, -0.046655]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6047.5
  last_seen: 6047.5
  observations:
  - text: '1.201'
    confidence: 0.96
    position: [18.4914, 60.4882, 1.5003]
    normal: [-0.1317, 0.9913, 0.0]
    stamp: 6047.5
    reprojection_error_px: 0.239
- id: placard_31
  text: '1.810'
  text_confidence: 1.0
  position: [7.6503, 61.2139, 1.4986]
  normal: [0.1335, -0.991, 0.0]
  orientation: [0.705522, 0.047313, 0.047313, 0.705522]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 6318.7
  last_seen: 6509.2
  observations:
  - text: '1.810'
    confidence: 0.95
    position: [7.6499, 61.2138, 1.4987]
    normal: [0.1335, -0.991, 0.0]
    stamp: 6318.7
    reprojection_error_px: 0.218
  - text: '1.810'
    confidence: 0.96
    position: [7.6508, 61.2139, 1.4985]
    normal: [0.1336, -0.991, 0.0]
    stamp: 6509.2
    reprojection_error_px: 1.531
- id: placard_32
  text: '1.811'
  text_confidence: 1.0
  position: [6.3045, 56.595, 1.5003]
  normal: [0.9912, 0.1323, 0.0]
  orientation: [0.465761, 0.53204, 0.53204, 0.465761]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6471.2
  last_seen: 6471.2
  observations:
  - text: '1.811'
    confidence: 0.94
    position: [6.3045, 56.595, 1.5003]
    normal: [0.9912, 0.1323, 0.0]
    stamp: 6471.2
    reprojection_error_px: 0.236
- id: placard_33
  text: '1.806'
  text_confidence: 1.0
  position: [9.2281, 53.9583, 1.4986]
  normal: [-0.9912, -0.1321, 0.0]
  orientation: [0.532004, -0.465802, -0.465802, 0.532004]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6651.2
  last_seen: 6651.2
  observations:
  - text: '1.806'
    confidence: 0.96
    position: [9.2281, 53.9583, 1.4986]
    normal: [-0.9912, -0.1321, 0.0]
    stamp: 6651.2
    reprojection_error_px: 0.63
- id: placard_34
  text: '1.806'
  text_confidence: 1.0
  position: [9.726, 50.3428, 1.4991]
  normal: [-0.9914, -0.1307, 0.0]
  orientation: [0.531683, -0.466169, -0.466169, 0.531683]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6667.4
  last_seen: 6667.4
  observations:
  - text: '1.806'
    confidence: 0.96
    position: [9.726, 50.3428, 1.4991]
    normal: [-0.9914, -0.1307, 0.0]
    stamp: 6667.4
    reprojection_error_px: 1.049
- id: placard_35
  text: '1.809'
  text_confidence: 1.0
  position: [7.4525, 47.9216, 1.5003]
  normal: [0.9911, 0.133, 0.0]
  orientation: [0.46556, 0.532216, 0.532216, 0.46556]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6850.7
  last_seen: 6850.7
  observations:
  - text: '1.809'
    confidence: 0.95
    position: [7.4525, 47.9216, 1.5003]
    normal: [0.9911, 0.133, 0.0]
    stamp: 6850.7
    reprojection_error_px: 0.254
- id: placard_36
  text: '1.804'
  text_confidence: 1.0
  position: [10.2786, 46.13, 1.4981]
  normal: [-0.9911, -0.1333, 0.0]
  orientation: [0.532274, -0.465493, -0.465493, 0.532274]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6862.5
  last_seen: 6862.5
  observations:
  - text: '1.804'
    confidence: 0.95
    position: [10.2786, 46.13, 1.4981]
    normal: [-0.9911, -0.1333, 0.0]
    stamp: 6862.5
    reprojection_error_px: 0.32
