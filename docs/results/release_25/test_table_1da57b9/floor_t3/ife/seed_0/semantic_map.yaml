format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '4.608'
  text_confidence: 1.0
  position: [11.1002, 49.3684, 1.4993]
  normal: [-0.9952, -0.0976, 0.0]
  orientation: [0.523833, -0.474972, -0.474972, 0.523833]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 34.7
  last_seen: 34.7
  observations:
  - text: '4.608'
    confidence: 0.85
    position: [11.1002, 49.3684, 1.4993]
    normal: [-0.9952, -0.0976, 0.0]
    stamp: 34.7
    reprojection_error_px: 1.408
- id: placard_1
  text: '4.606'
  text_confidence: 1.0
  position: [12.254, 37.8248, 1.4987]
  normal: [-0.9956, -0.0936, 0.0]
  orientation: [0.522872, -0.476031, -0.476031, 0.522872]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 361.3
  last_seen: 361.3
  observations:
  - text: '4.606'
    confidence: 0.96
    position: [12.254, 37.8248, 1.4987]
    normal: [-0.9956, -0.0936, 0.0]
    stamp: 361.3
    reprojection_error_px: 0.033
- id: placard_2
  text: 4.604B
  text_confidence: 1.0
  position: [12.4523, 35.6347, 1.5002]
  normal: [-0.9955, -0.0945, 0.0]
  orientation: [0.523085, -0.475797, -0.475797, 0.523085]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 413.2
  last_seen: 413.2
  observations:
  - text: 4.604B
    confidence: 0.89
    position: [12.4523, 35.6347, 1.5002]
    normal: [-0.9955, -0.0945, 0.0]
    stamp: 413.2
    reprojection_error_px: 0.23
- id: placard_3
  text: '4.603'
  text_confidence: 1.0
  position: [10.0713, 31.7417, 1.4987]
  normal: [0.9954, 0.0956, 0.0]
  orientation: [0.475499, 0.523355, 0.523355, 0.475499]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 924.4
  last_seen: 924.4
  observations:
  - text: '4.603'
    confidence: 0.96
    position: [10.0713, 31.7417, 1.4987]
    normal: [0.9954, 0.0956, 0.0]
    stamp: 924.4
    reprojection_error_px: 0.095
- id: placard_4
  text: '4.601'
  text_confidence: 1.0
  position: [12.2719, 9.1987, 1.4986]
  normal: [0.9955, 0.095, 0.0]
  orientation: [0.475654, 0.523215, 0.523215, 0.475654]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1428.9
  last_seen: 1428.9
  observations:
  - text: '4.601'
    confidence: 0.96
    position: [12.2719, 9.1987, 1.4986]
    normal: [0.9955, 0.095, 0.0]
    stamp: 1428.9
    reprojection_error_px: 0.604
- id: placard_5
  text: '4.612'
  text_confidence: 1.0
  position: [14.5283, 6.3346, 1.5001]
  normal: [-0.0961, 0.9954, 0.0]
  orientation: [-0.034021, 0.706288, 0.706288, -0.034021]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1455.9
  last_seen: 1455.9
  observations:
  - text: '4.612'
    confidence: 0.96
    position: [14.5283, 6.3346, 1.5001]
    normal: [-0.0961, 0.9954, 0.0]
    stamp: 1455.9
    reprojection_error_px: 0.276
- id: placard_6
  text: '4.602'
  text_confidence: 1.0
  position: [15.1532, 7.4125, 1.499]
  normal: [-0.9953, -0.0964, 0.0]
  orientation: [0.523541, -0.475294, -0.475294, 0.523541]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1685.3
  last_seen: 1685.3
  observations:
  - text: '4.602'
    confidence: 0.96
    position: [15.1532, 7.4125, 1.499]
    normal: [-0.9953, -0.0964, 0.0]
    stamp: 1685.3
    reprojection_error_px: 1.044
- id: placard_7
  text: '4.605'
  text_confidence: 1.0
  position: [7.8216, 55.4341, 1.4988]
  normal: [0.9953, 0.0969, 0.0]
  orientation: [0.475161, 0.523662, 0.523662, 0.475161]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1938.7
  last_seen: 1938.7
  observations:
  - text: '4.605'
    confidence: 0.5
    position: [7.8216, 55.4341, 1.4988]
    normal: [0.9953, 0.0969, 0.0]
    stamp: 1938.7
    reprojection_error_px: 1.242
- id: placard_8
  text: '4.610'
  text_confidence: 1.0
  position: [10.1027, 60.2719, 1.4987]
  normal: [-0.9955, -0.0953, 0.0]
  orientation: [0.523279, -0.475583, -0.475583, 0.523279]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1957.4
  last_seen: 1957.4
  observations:
  - text: '4.610'
    confidence: 0.96
    position: [10.1027, 60.2719, 1.4987]
    normal: [-0.9955, -0.0953, 0.0]
    stamp: 1957.4
    reprojection_error_px: 0.226
- id: placard_9
  text: '4.610'
  text_confidence: 1.0
  position: [10.5533, 55.695, 1.4985]
  normal: [-0.9955, -0.0943, 0.0]
  orientation: [0.523049, -0.475836, -0.475836, 0.523049]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2234.6
  last_seen: 2234.6
  observations:
  - text: '4.610'
    confidence: 0.96
    position: [10.5533, 55.695, 1.4985]
    normal: [-0.9955, -0.0943, 0.0]
    stamp: 2234.6
    reprojection_error_px: 0.074
- id: placard_10
  text: '4.614'
  text_confidence: 1.0
  position: [7.4538, 66.4136, 1.5]
  normal: [0.0966, -0.9953, 0.0]
  orientation: [0.70628, 0.034187, 0.034187, 0.70628]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2550.9
  last_seen: 2550.9
  observations:
  - text: '4.614'
    confidence: 0.96
    position: [7.4538, 66.4136, 1.5]
    normal: [0.0966, -0.9953, 0.0]
    stamp: 2550.9
    reprojection_error_px: 0.629
- id: placard_11
  text: '4.502'
  text_confidence: 0.0
  position: [27.4454, 67.9646, 1.4996]
  normal: [0.0945, -0.9955, 0.0]
  orientation: [0.706315, 0.033443, 0.033443, 0.706315]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2994.1
  last_seen: 2994.1
  observations:
  - text: '4.502'
    confidence: 0.0
    position: [27.4454, 67.9646, 1.4996]
    normal: [0.0945, -0.9955, 0.0]
    stamp: 2994.1
    reprojection_error_px: 1.406
- id: placard_12
  text: '4.504'
  text_confidence: 1.0
  position: [32.0262, 68.4105, 1.4991]
  normal: [0.0941, -0.9956, 0.0]
  orientation: [0.706321, 0.033316, 0.033316, 0.706321]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3080.0
  last_seen: 3080.0
  observations:
  - text: '4.504'
    confidence: 0.75
    position: [32.0262, 68.4105, 1.4991]
    normal: [0.0941, -0.9956, 0.0]
    stamp: 3080.0
    reprojection_error_px: 1.33
- id: placard_13
  text: '4.501'
  text_confidence: 1.0
  position: [38.1421, 66.9342, 1.4988]
  normal: [-0.0967, 0.9953, 0.0]
  orientation: [-0.034218, 0.706278, 0.706278, -0.034218]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3269.2
  last_seen: 3269.2
  observations:
  - text: '4.501'
    confidence: 0.96
    position: [38.1421, 66.9342, 1.4988]
    normal: [-0.0967, 0.9953, 0.0]
    stamp: 3269.2
    reprojection_error_px: 0.195
- id: placard_14
  text: '4.822'
  text_confidence: 1.0
  position: [47.8363, 70.111, 1.4994]
  normal: [0.0981, -0.9952, 0.0]
  orientation: [0.706253, 0.03474, 0.03474, 0.706253]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4027.5
  last_seen: 4027.5
  observations:
  - text: '4.822'
    confidence: 0.96
    position: [47.8363, 70.111, 1.4994]
    normal: [0.0981, -0.9952, 0.0]
    stamp: 4027.5
    reprojection_error_px: 0.841
- id: placard_15
  text: '4.813'
  text_confidence: 1.0
  position: [45.9739, 66.2985, 1.4995]
  normal: [0.9953, 0.0966, 0.0]
  orientation: [0.475231, 0.523599, 0.523599, 0.475231]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4100.1
  last_seen: 4100.1
  observations:
  - text: '4.813'
    confidence: 0.96
    position: [45.9739, 66.2985, 1.4995]
    normal: [0.9953, 0.0966, 0.0]
    stamp: 4100.1
    reprojection_error_px: 1.379
- id: placard_16
  text: '4.818'
  text_confidence: 1.0
  position: [48.2021, 68.3678, 1.4993]
  normal: [-0.9953, -0.0972, 0.0]
  orientation: [0.523734, -0.475082, -0.475082, 0.523734]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4122.1
  last_seen: 4122.1
  observations:
  - text: '4.818'
    confidence: 0.96
    position: [48.2021, 68.3678, 1.4993]
    normal: [-0.9953, -0.0972, 0.0]
    stamp: 4122.1
    reprojection_error_px: 1.232
- id: placard_17
  text: '4.816'
  text_confidence: 0.0
  position: [48.8528, 61.8471, 1.4996]
  normal: [-0.9949, -0.1007, 0.0]
  orientation: [0.524571, -0.474158, -0.474158, 0.524571]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4332.8
  last_seen: 4332.8
  observations:
  - text: '4.816'
    confidence: 0.0
    position: [48.8528, 61.8471, 1.4996]
    normal: [-0.9949, -0.1007, 0.0]
    stamp: 4332.8
    reprojection_error_px: 0.258
- id: placard_18
  text: '4.813'
  text_confidence: 1.0
  position: [46.3118, 63.0659, 1.4985]
  normal: [0.9955, 0.0946, 0.0]
  orientation: [0.475771, 0.523108, 0.523108, 0.475771]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4343.5
  last_seen: 4343.5
  observations:
  - text: '4.813'
    confidence: 0.96
    position: [46.3118, 63.0659, 1.4985]
    normal: [0.9955, 0.0946, 0.0]
    stamp: 4343.5
    reprojection_error_px: 0.463
- id: placard_19
  text: 4.811A
  text_confidence: 1.0
  position: [46.8222, 57.4379, 1.5001]
  normal: [0.9955, 0.0952, 0.0]
  orientation: [0.475609, 0.523255, 0.523255, 0.475609]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4362.5
  last_seen: 4362.5
  observations:
  - text: 4.811A
    confidence: 0.9
    position: [46.8222, 57.4379, 1.5001]
    normal: [0.9955, 0.0952, 0.0]
    stamp: 4362.5
    reprojection_error_px: 0.237
- id: placard_20
  text: '4.814'
  text_confidence: 1.0
  position: [49.4529, 55.2774, 1.4987]
  normal: [-0.9954, -0.0957, 0.0]
  orientation: [0.523378, -0.475474, -0.475474, 0.523378]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4830.5
  last_seen: 4830.5
  observations:
  - text: '4.814'
    confidence: 0.9
    position: [49.4529, 55.2774, 1.4987]
    normal: [-0.9954, -0.0957, 0.0]
    stamp: 4830.5
    reprojection_error_px: 1.032
- id: placard_21
  text: '4.809'
  text_confidence: 1.0
  position: [47.0727, 54.6994, 1.4992]
  normal: [0.9953, 0.0972, 0.0]
  orientation: [0.47509, 0.523726, 0.523726, 0.47509]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4910.1
  last_seen: 4910.1
  observations:
  - text: '4.809'
    confidence: 0.66
    position: [47.0727, 54.6994, 1.4992]
    normal: [0.9953, 0.0972, 0.0]
    stamp: 4910.1
    reprojection_error_px: 1.47
- id: placard_22
  text: '4.812'
  text_confidence: 1.0
  position: [50.4526, 44.8764, 1.5003]
  normal: [-0.9955, -0.0949, 0.0]
  orientation: [0.523183, -0.475688, -0.475688, 0.523183]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5101.0
  last_seen: 5101.0
  observations:
  - text: '4.812'
    confidence: 0.96
    position: [50.4526, 44.8764, 1.5003]
    normal: [-0.9955, -0.0949, 0.0]
    stamp: 5101.0
    reprojection_error_px: 0.237
- id: placard_23
  text: '4.807'
  text_confidence: 1.0
  position: [48.3214, 42.2116, 1.4983]
  normal: [0.9953, 0.0964, 0.0]
  orientation: [0.475288, 0.523546, 0.523546, 0.475288]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5153.3
  last_seen: 5153.3
  observations:
  - text: '4.807'
    confidence: 0.94
    position: [48.3214, 42.2116, 1.4983]
    normal: [0.9953, 0.0964, 0.0]
    stamp: 5153.3
    reprojection_error_px: 0.118
- id: placard_24
  text: '4.810'
  text_confidence: 1.0
  position: [50.851, 40.7959, 1.4998]
  normal: [-0.9954, -0.0962, 0.0]
  orientation: [0.523498, -0.475342, -0.475342, 0.523498]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5221.2
  last_seen: 5221.2
  observations:
  - text: '4.810'
    confidence: 0.96
    position: [50.851, 40.7959, 1.4998]
    normal: [-0.9954, -0.0962, 0.0]
    stamp: 5221.2
    reprojection_error_px: 1.001
- id: placard_25
  text: '4.805'
  text_confidence: 1.0
  position: [48.4224, 40.4642, 1.4988]
  normal: [0.9954, 0.0953, 0.0]
  orientation: [0.475571, 0.52329, 0.52329, 0.475571]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5252.5
  last_seen: 5252.5
  observations:
  - text: '4.805'
    confidence: 0.96
    position: [48.4224, 40.4642, 1.4988]
    normal: [0.9954, 0.0953, 0.0]
    stamp: 5252.5
    reprojection_error_px: 0.221
- id: placard_26
  text: '4.810'
  text_confidence: 1.0
  position: [51.3528, 35.4185, 1.4985]
  normal: [-0.9953, -0.0965, 0.0]
  orientation: [0.523572, -0.47526, -0.47526, 0.523572]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5366.6
  last_seen: 5366.6
  observations:
  - text: '4.810'
    confidence: 0.96
    position: [51.3528, 35.4185, 1.4985]
    normal: [-0.9953, -0.0965, 0.0]
    stamp: 5366.6
    reprojection_error_px: 0.061
- id: placard_27
  text: '4.809'
  text_confidence: 1.0
  position: [47.5707, 49.5735, 1.4998]
  normal: [0.9955, 0.0952, 0.0]
  orientation: [0.475609, 0.523255, 0.523255, 0.475609]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5617.0
  last_seen: 5617.0
  observations:
  - text: '4.809'
    confidence: 0.96
    position: [47.5707, 49.5735, 1.4998]
    normal: [0.9955, 0.0952, 0.0]
    stamp: 5617.0
    reprojection_error_px: 1.018
- id: placard_28
  text: '4.806'
  text_confidence: 1.0
  position: [52.3527, 25.0166, 1.4998]
  normal: [-0.9957, -0.0924, 0.0]
  orientation: [0.52258, -0.476351, -0.476351, 0.52258]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6009.8
  last_seen: 6009.8
  observations:
  - text: '4.806'
    confidence: 0.96
    position: [52.3527, 25.0166, 1.4998]
    normal: [-0.9957, -0.0924, 0.0]
    stamp: 6009.8
    reprojection_error_px: 0.055
- id: placard_29
  text: '4.804'
  text_confidence: 1.0
  position: [52.7001, 20.6806, 1.4985]
  normal: [-0.9954, -0.0959, 0.0]
  orientation: [0.523432, -0.475414, -0.475414, 0.523432]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6050.7
  last_seen: 6050.7
  observations:
  - text: '4.804'
    confidence: 0.96
    position: [52.7001, 20.6806, 1.4985]
    normal: [-0.9954, -0.0959, 0.0]
    stamp: 6050.7
    reprojection_error_px: 0.123
- id: placard_30
  text: 4.808C
  text_confidence: 1.0
  position: [51.7511, 31.2872, 1.4982]
  normal: [-0.9953, -0.0968, 0.0]
  orientation: [0.523647, -0.475178, -0.475178, 0.523647]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6173.3
  last_seen: 6173.3
  observations:
  - text: 4.808C
    confidence: 0.91
    position: [51.7511, 31.2872, 1.4982]
    normal: [-0.9953, -0.0968, 0.0]
    stamp: 6173.3
    reprojection_error_px: 0.225
- id: placard_31
  text: '4.803'
  text_confidence: 1.0
  position: [50.7206, 16.4736, 1.4993]
  normal: [0.9955, 0.0943, 0.0]
  orientation: [0.475835, 0.52305, 0.52305, 0.475835]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 6503.5
  last_seen: 7866.1
  observations:
  - text: '4.803'
    confidence: 0.96
    position: [50.7207, 16.4729, 1.4997]
    normal: [0.9954, 0.0954, 0.0]
    stamp: 6503.5
    reprojection_error_px: 0.977
  - text: '4.803'
    confidence: 0.87
    position: [50.7205, 16.4744, 1.4988]
    normal: [0.9957, 0.0932, 0.0]
    stamp: 7866.1
    reprojection_error_px: 0.837
- id: placard_32
  text: '4.801'
  text_confidence: 1.0
  position: [50.9719, 13.8336, 1.4987]
  normal: [0.9956, 0.0934, 0.0]
  orientation: [0.476079, 0.522827, 0.522827, 0.476079]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6515.6
  last_seen: 6515.6
  observations:
  - text: '4.801'
    confidence: 0.39
    position: [50.9719, 13.8336, 1.4987]
    normal: [0.9956, 0.0934, 0.0]
    stamp: 6515.6
    reprojection_error_px: 0.944
- id: placard_33
  text: '4.802'
  text_confidence: 1.0
  position: [53.2522, 15.4598, 1.4987]
  normal: [-0.9955, -0.0953, 0.0]
  orientation: [0.523278, -0.475584, -0.475584, 0.523278]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6598.3
  last_seen: 6598.3
  observations:
  - text: '4.802'
    confidence: 0.95
    position: [53.2522, 15.4598, 1.4987]
    normal: [-0.9955, -0.0953, 0.0]
    stamp: 6598.3
    reprojection_error_px: 0.054
- id: placard_34
  text: '4.820'
  text_confidence: 1.0
  position: [53.3392, 10.1838, 1.4995]
  normal: [-0.1003, 0.995, 0.0]
  orientation: [-0.035502, 0.706215, 0.706215, -0.035502]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 7048.4
  last_seen: 7048.4
  observations:
  - text: '4.820'
    confidence: 0.95
    position: [53.3392, 10.1838, 1.4995]
    normal: [-0.1003, 0.995, 0.0]
    stamp: 7048.4
    reprojection_error_px: 0.187
