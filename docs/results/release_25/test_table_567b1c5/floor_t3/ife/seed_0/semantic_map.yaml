format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '4.608'
  text_confidence: 1.0
  position: [11.1001, 49.3684, 1.4989]
  normal: [-0.9956, -0.0935, 0.0]
  orientation: [0.522841, -0.476064, -0.476064, 0.522841]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 94.8
  last_seen: 94.8
  observations:
  - text: '4.608'
    confidence: 0.86
    position: [11.1001, 49.3684, 1.4989]
    normal: [-0.9956, -0.0935, 0.0]
    stamp: 94.8
    reprojection_error_px: 1.262
- id: placard_1
  text: '4.606'
  text_confidence: 1.0
  position: [12.254, 37.8248, 1.4984]
  normal: [-0.9956, -0.0941, 0.0]
  orientation: [0.522999, -0.475891, -0.475891, 0.522999]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 258.7
  last_seen: 258.7
  observations:
  - text: '4.606'
    confidence: 0.96
    position: [12.254, 37.8248, 1.4984]
    normal: [-0.9956, -0.0941, 0.0]
    stamp: 258.7
    reprojection_error_px: 0.595
- id: placard_2
  text: 4.604B
  text_confidence: 1.0
  position: [12.4523, 35.6347, 1.5002]
  normal: [-0.9954, -0.0955, 0.0]
  orientation: [0.523333, -0.475523, -0.475523, 0.523333]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 403.1
  last_seen: 403.1
  observations:
  - text: 4.604B
    confidence: 0.9
    position: [12.4523, 35.6347, 1.5002]
    normal: [-0.9954, -0.0955, 0.0]
    stamp: 403.1
    reprojection_error_px: 0.24
- id: placard_3
  text: '4.603'
  text_confidence: 1.0
  position: [10.0714, 31.7413, 1.4993]
  normal: [0.9956, 0.0939, 0.0]
  orientation: [0.475958, 0.522938, 0.522938, 0.475958]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 734.7
  last_seen: 1494.0
  observations:
  - text: '4.603'
    confidence: 0.96
    position: [10.0714, 31.7417, 1.4992]
    normal: [0.9955, 0.095, 0.0]
    stamp: 734.7
    reprojection_error_px: 1.441
  - text: '4.603'
    confidence: 0.96
    position: [10.0714, 31.7408, 1.4994]
    normal: [0.9957, 0.0927, 0.0]
    stamp: 1494.0
    reprojection_error_px: 1.22
- id: placard_4
  text: '4.601'
  text_confidence: 1.0
  position: [12.2719, 9.1987, 1.5]
  normal: [0.9955, 0.0946, 0.0]
  orientation: [0.475751, 0.523126, 0.523126, 0.475751]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1153.2
  last_seen: 1153.2
  observations:
  - text: '4.601'
    confidence: 0.96
    position: [12.2719, 9.1987, 1.5]
    normal: [0.9955, 0.0946, 0.0]
    stamp: 1153.2
    reprojection_error_px: 0.701
- id: placard_5
  text: '4.602'
  text_confidence: 1.0
  position: [15.1531, 7.4127, 1.5003]
  normal: [-0.9955, -0.0948, 0.0]
  orientation: [0.523162, -0.475712, -0.475712, 0.523162]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1167.4
  last_seen: 1167.4
  observations:
  - text: '4.602'
    confidence: 0.94
    position: [15.1531, 7.4127, 1.5003]
    normal: [-0.9955, -0.0948, 0.0]
    stamp: 1167.4
    reprojection_error_px: 0.251
- id: placard_6
  text: '4.610'
  text_confidence: 1.0
  position: [10.5532, 55.695, 1.4995]
  normal: [-0.9955, -0.0947, 0.0]
  orientation: [0.523135, -0.475741, -0.475741, 0.523135]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 1665.7
  last_seen: 1690.3
  observations:
  - text: '4.610'
    confidence: 0.96
    position: [10.5532, 55.6949, 1.5003]
    normal: [-0.9955, -0.0949, 0.0]
    stamp: 1665.7
    reprojection_error_px: 0.245
  - text: '4.610'
    confidence: 0.96
    position: [10.5533, 55.6951, 1.4988]
    normal: [-0.9955, -0.0945, 0.0]
    stamp: 1690.3
    reprojection_error_px: 0.248
- id: placard_7
  text: '4.610'
  text_confidence: 1.0
  position: [10.1027, 60.2719, 1.4986]
  normal: [-0.9954, -0.0957, 0.0]
  orientation: [0.523385, -0.475466, -0.475466, 0.523385]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1844.2
  last_seen: 1844.2
  observations:
  - text: '4.610'
    confidence: 0.96
    position: [10.1027, 60.2719, 1.4986]
    normal: [-0.9954, -0.0957, 0.0]
    stamp: 1844.2
    reprojection_error_px: 0.189
- id: placard_8
  text: '4.614'
  text_confidence: 1.0
  position: [7.4539, 66.4137, 1.4983]
  normal: [0.0953, -0.9954, 0.0]
  orientation: [0.706301, 0.033748, 0.033748, 0.706301]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1873.3
  last_seen: 1873.3
  observations:
  - text: '4.614'
    confidence: 0.96
    position: [7.4539, 66.4137, 1.4983]
    normal: [0.0953, -0.9954, 0.0]
    stamp: 1873.3
    reprojection_error_px: 0.363
- id: placard_9
  text: '4.502'
  text_confidence: 1.0
  position: [27.4479, 67.9649, 1.4987]
  normal: [0.0954, -0.9954, 0.0]
  orientation: [0.7063, 0.033759, 0.033759, 0.7063]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2182.6
  last_seen: 2182.6
  observations:
  - text: '4.502'
    confidence: 0.96
    position: [27.4479, 67.9649, 1.4987]
    normal: [0.0954, -0.9954, 0.0]
    stamp: 2182.6
    reprojection_error_px: 0.815
- id: placard_10
  text: '4.504'
  text_confidence: 1.0
  position: [32.0262, 68.4106, 1.4991]
  normal: [0.0979, -0.9952, 0.0]
  orientation: [0.706257, 0.034659, 0.034659, 0.706257]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2586.2
  last_seen: 2586.2
  observations:
  - text: '4.504'
    confidence: 0.96
    position: [32.0262, 68.4106, 1.4991]
    normal: [0.0979, -0.9952, 0.0]
    stamp: 2586.2
    reprojection_error_px: 0.634
- id: placard_11
  text: '4.501'
  text_confidence: 1.0
  position: [38.1435, 66.9344, 1.4984]
  normal: [-0.0953, 0.9954, 0.0]
  orientation: [-0.033735, 0.706302, 0.706302, -0.033735]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2899.8
  last_seen: 2899.8
  observations:
  - text: '4.501'
    confidence: 0.88
    position: [38.1435, 66.9344, 1.4984]
    normal: [-0.0953, 0.9954, 0.0]
    stamp: 2899.8
    reprojection_error_px: 0.116
- id: placard_12
  text: '4.822'
  text_confidence: 1.0
  position: [47.8361, 70.1111, 1.4985]
  normal: [0.0978, -0.9952, 0.0]
  orientation: [0.706259, 0.034618, 0.034618, 0.706259]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3029.5
  last_seen: 3029.5
  observations:
  - text: '4.822'
    confidence: 0.96
    position: [47.8361, 70.1111, 1.4985]
    normal: [0.0978, -0.9952, 0.0]
    stamp: 3029.5
    reprojection_error_px: 0.075
- id: placard_13
  text: '4.813'
  text_confidence: 1.0
  position: [45.974, 66.2975, 1.4987]
  normal: [0.9955, 0.0951, 0.0]
  orientation: [0.475624, 0.523242, 0.523242, 0.475624]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 3092.6
  last_seen: 3529.1
  observations:
  - text: '4.813'
    confidence: 0.96
    position: [45.9739, 66.2983, 1.4987]
    normal: [0.9955, 0.0947, 0.0]
    stamp: 3092.6
    reprojection_error_px: 0.266
  - text: '4.813'
    confidence: 0.96
    position: [45.974, 66.2966, 1.4987]
    normal: [0.9954, 0.0956, 0.0]
    stamp: 3529.1
    reprojection_error_px: 0.263
- id: placard_14
  text: '4.818'
  text_confidence: 1.0
  position: [48.2021, 68.368, 1.499]
  normal: [-0.9956, -0.094, 0.0]
  orientation: [0.522976, -0.475916, -0.475916, 0.522976]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 3113.8
  last_seen: 3577.1
  observations:
  - text: '4.818'
    confidence: 0.95
    position: [48.2021, 68.3679, 1.499]
    normal: [-0.9956, -0.0941, 0.0]
    stamp: 3113.8
    reprojection_error_px: 0.802
  - text: '4.818'
    confidence: 0.0
    position: [48.2023, 68.3701, 1.4997]
    normal: [-0.9957, -0.0928, 0.0]
    stamp: 3577.1
    reprojection_error_px: 0.089
- id: placard_15
  text: '4.813'
  text_confidence: 1.0
  position: [46.3118, 63.0658, 1.5002]
  normal: [0.9955, 0.0948, 0.0]
  orientation: [0.475721, 0.523153, 0.523153, 0.475721]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3133.2
  last_seen: 3133.2
  observations:
  - text: '4.813'
    confidence: 0.96
    position: [46.3118, 63.0658, 1.5002]
    normal: [0.9955, 0.0948, 0.0]
    stamp: 3133.2
    reprojection_error_px: 0.241
- id: placard_16
  text: '4.816'
  text_confidence: 1.0
  position: [48.8525, 61.8507, 1.499]
  normal: [-0.9953, -0.0967, 0.0]
  orientation: [0.523612, -0.475216, -0.475216, 0.523612]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 3682.5
  last_seen: 6101.5
  observations:
  - text: '4.816'
    confidence: 0.75
    position: [48.8524, 61.8508, 1.499]
    normal: [-0.9953, -0.0967, 0.0]
    stamp: 3682.5
    reprojection_error_px: 1.547
  - text: '4.816'
    confidence: 0.0
    position: [48.8528, 61.8482, 1.4986]
    normal: [-0.9953, -0.0969, 0.0]
    stamp: 6101.5
    reprojection_error_px: 0.819
- id: placard_17
  text: 4.811A
  text_confidence: 1.0
  position: [46.8222, 57.4379, 1.4993]
  normal: [0.9955, 0.0949, 0.0]
  orientation: [0.475681, 0.52319, 0.52319, 0.475681]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3698.8
  last_seen: 3698.8
  observations:
  - text: 4.811A
    confidence: 0.91
    position: [46.8222, 57.4379, 1.4993]
    normal: [0.9955, 0.0949, 0.0]
    stamp: 3698.8
    reprojection_error_px: 0.87
- id: placard_18
  text: '4.814'
  text_confidence: 1.0
  position: [49.4528, 55.2774, 1.4993]
  normal: [-0.9955, -0.0948, 0.0]
  orientation: [0.523153, -0.475721, -0.475721, 0.523153]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3752.3
  last_seen: 3752.3
  observations:
  - text: '4.814'
    confidence: 0.68
    position: [49.4528, 55.2774, 1.4993]
    normal: [-0.9955, -0.0948, 0.0]
    stamp: 3752.3
    reprojection_error_px: 1.471
- id: placard_19
  text: '4.809'
  text_confidence: 1.0
  position: [47.5707, 49.5734, 1.5]
  normal: [0.9955, 0.0951, 0.0]
  orientation: [0.475627, 0.523239, 0.523239, 0.475627]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3826.2
  last_seen: 3826.2
  observations:
  - text: '4.809'
    confidence: 0.91
    position: [47.5707, 49.5734, 1.5]
    normal: [0.9955, 0.0951, 0.0]
    stamp: 3826.2
    reprojection_error_px: 0.207
- id: placard_20
  text: '4.812'
  text_confidence: 1.0
  position: [50.4526, 44.8763, 1.5002]
  normal: [-0.9955, -0.0945, 0.0]
  orientation: [0.523089, -0.475792, -0.475792, 0.523089]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3926.6
  last_seen: 3926.6
  observations:
  - text: '4.812'
    confidence: 0.96
    position: [50.4526, 44.8763, 1.5002]
    normal: [-0.9955, -0.0945, 0.0]
    stamp: 3926.6
    reprojection_error_px: 0.267
- id: placard_21
  text: '4.807'
  text_confidence: 1.0
  position: [48.3214, 42.2115, 1.4985]
  normal: [0.9954, 0.096, 0.0]
  orientation: [0.47539, 0.523455, 0.523455, 0.47539]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3968.1
  last_seen: 3968.1
  observations:
  - text: '4.807'
    confidence: 0.6
    position: [48.3214, 42.2115, 1.4985]
    normal: [0.9954, 0.096, 0.0]
    stamp: 3968.1
    reprojection_error_px: 0.813
- id: placard_22
  text: '4.810'
  text_confidence: 1.0
  position: [50.851, 40.7958, 1.4988]
  normal: [-0.9956, -0.0942, 0.0]
  orientation: [0.523026, -0.475861, -0.475861, 0.523026]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4027.6
  last_seen: 4027.6
  observations:
  - text: '4.810'
    confidence: 0.85
    position: [50.851, 40.7958, 1.4988]
    normal: [-0.9956, -0.0942, 0.0]
    stamp: 4027.6
    reprojection_error_px: 1.377
- id: placard_23
  text: '4.805'
  text_confidence: 1.0
  position: [48.4224, 40.4642, 1.4989]
  normal: [0.9955, 0.0947, 0.0]
  orientation: [0.475724, 0.523151, 0.523151, 0.475724]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4059.2
  last_seen: 4059.2
  observations:
  - text: '4.805'
    confidence: 0.96
    position: [48.4224, 40.4642, 1.4989]
    normal: [0.9955, 0.0947, 0.0]
    stamp: 4059.2
    reprojection_error_px: 0.106
- id: placard_24
  text: '4.810'
  text_confidence: 1.0
  position: [51.3528, 35.4181, 1.4988]
  normal: [-0.9957, -0.0923, 0.0]
  orientation: [0.522571, -0.476361, -0.476361, 0.522571]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4213.4
  last_seen: 4213.4
  observations:
  - text: '4.810'
    confidence: 0.92
    position: [51.3528, 35.4181, 1.4988]
    normal: [-0.9957, -0.0923, 0.0]
    stamp: 4213.4
    reprojection_error_px: 1.609
- id: placard_25
  text: 4.808C
  text_confidence: 1.0
  position: [51.7509, 31.2871, 1.5002]
  normal: [-0.9956, -0.0937, 0.0]
  orientation: [0.522898, -0.476002, -0.476002, 0.522898]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4254.7
  last_seen: 4254.7
  observations:
  - text: 4.808C
    confidence: 0.92
    position: [51.7509, 31.2871, 1.5002]
    normal: [-0.9956, -0.0937, 0.0]
    stamp: 4254.7
    reprojection_error_px: 0.203
- id: placard_26
  text: '4.806'
  text_confidence: 1.0
  position: [52.3526, 25.0171, 1.5]
  normal: [-0.9955, -0.0952, 0.0]
  orientation: [0.523251, -0.475613, -0.475613, 0.523251]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4555.3
  last_seen: 4555.3
  observations:
  - text: '4.806'
    confidence: 0.96
    position: [52.3526, 25.0171, 1.5]
    normal: [-0.9955, -0.0952, 0.0]
    stamp: 4555.3
    reprojection_error_px: 0.692
- id: placard_27
  text: '4.804'
  text_confidence: 1.0
  position: [52.7, 20.6805, 1.4996]
  normal: [-0.9954, -0.0953, 0.0]
  orientation: [0.523287, -0.475574, -0.475574, 0.523287]
  width: 0.151
  height: 0.051
  n_observations: 3
  first_seen: 4730.0
  last_seen: 5601.4
  observations:
  - text: '4.804'
    confidence: 0.95
    position: [52.7001, 20.6804, 1.4989]
    normal: [-0.9954, -0.096, 0.0]
    stamp: 4730.0
    reprojection_error_px: 0.182
  - text: '4.804'
    confidence: 0.95
    position: [52.7, 20.6805, 1.5003]
    normal: [-0.9955, -0.0951, 0.0]
    stamp: 4930.2
    reprojection_error_px: 0.272
  - text: '4.804'
    confidence: 0.96
    position: [52.7001, 20.6805, 1.4997]
    normal: [-0.9955, -0.0948, 0.0]
    stamp: 5601.4
    reprojection_error_px: 0.815
- id: placard_28
  text: '4.803'
  text_confidence: 1.0
  position: [50.7207, 16.473, 1.5]
  normal: [0.9955, 0.095, 0.0]
  orientation: [0.475651, 0.523217, 0.523217, 0.475651]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4756.7
  last_seen: 4756.7
  observations:
  - text: '4.803'
    confidence: 0.96
    position: [50.7207, 16.473, 1.5]
    normal: [0.9955, 0.095, 0.0]
    stamp: 4756.7
    reprojection_error_px: 0.613
- id: placard_29
  text: '4.801'
  text_confidence: 1.0
  position: [50.9715, 13.836, 1.4986]
  normal: [0.9954, 0.096, 0.0]
  orientation: [0.475403, 0.523442, 0.523442, 0.475403]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4768.7
  last_seen: 4768.7
  observations:
  - text: '4.801'
    confidence: 0.96
    position: [50.9715, 13.836, 1.4986]
    normal: [0.9954, 0.096, 0.0]
    stamp: 4768.7
    reprojection_error_px: 0.083
- id: placard_30
  text: '4.802'
  text_confidence: 1.0
  position: [53.2522, 15.4584, 1.5003]
  normal: [-0.9955, -0.0946, 0.0]
  orientation: [0.523122, -0.475755, -0.475755, 0.523122]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4873.9
  last_seen: 4873.9
  observations:
  - text: '4.802'
    confidence: 0.96
    position: [53.2522, 15.4584, 1.5003]
    normal: [-0.9955, -0.0946, 0.0]
    stamp: 4873.9
    reprojection_error_px: 0.252
- id: placard_31
  text: '4.820'
  text_confidence: 1.0
  position: [53.3363, 10.1834, 1.4995]
  normal: [-0.0984, 0.9951, 0.0]
  orientation: [-0.034823, 0.706249, 0.706249, -0.034823]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5483.6
  last_seen: 5483.6
  observations:
  - text: '4.820'
    confidence: 0.96
    position: [53.3363, 10.1834, 1.4995]
    normal: [-0.0984, 0.9951, 0.0]
    stamp: 5483.6
    reprojection_error_px: 0.156
- id: placard_32
  text: '4.809'
  text_confidence: 1.0
  position: [47.0728, 54.6994, 1.4999]
  normal: [0.9956, 0.0933, 0.0]
  orientation: [0.476103, 0.522806, 0.522806, 0.476103]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5805.6
  last_seen: 5805.6
  observations:
  - text: '4.809'
    confidence: 0.96
    position: [47.0728, 54.6994, 1.4999]
    normal: [0.9956, 0.0933, 0.0]
    stamp: 5805.6
    reprojection_error_px: 0.992
- id: placard_33
  text: '4.605'
  text_confidence: 1.0
  position: [7.8217, 55.4341, 1.5002]
  normal: [0.9955, 0.0947, 0.0]
  orientation: [0.475723, 0.523151, 0.523151, 0.475723]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6239.0
  last_seen: 6239.0
  observations:
  - text: '4.605'
    confidence: 0.96
    position: [7.8217, 55.4341, 1.5002]
    normal: [0.9955, 0.0947, 0.0]
    stamp: 6239.0
    reprojection_error_px: 0.293
- id: placard_34
  text: '4.612'
  text_confidence: 1.0
  position: [14.5283, 6.3345, 1.4988]
  normal: [-0.0976, 0.9952, 0.0]
  orientation: [-0.034531, 0.706263, 0.706263, -0.034531]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 6848.7
  last_seen: 7869.1
  observations:
  - text: '4.612'
    confidence: 0.9
    position: [14.5284, 6.3345, 1.4994]
    normal: [-0.0986, 0.9951, 0.0]
    stamp: 6848.7
    reprojection_error_px: 1.566
  - text: '4.612'
    confidence: 0.96
    position: [14.5283, 6.3345, 1.4982]
    normal: [-0.0966, 0.9953, 0.0]
    stamp: 7869.1
    reprojection_error_px: 0.146
