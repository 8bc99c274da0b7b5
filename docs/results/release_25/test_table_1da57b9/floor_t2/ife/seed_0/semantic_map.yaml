format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '4.303'
  text_confidence: 1.0
  position: [11.5401, 20.08, 1.4993]
  normal: [1.0, 0.0001, 0.0]
  orientation: [0.499987, 0.500013, 0.500013, 0.499987]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 15.3
  last_seen: 3174.8
  observations:
  - text: '4.303'
    confidence: 0.96
    position: [11.5405, 20.0807, 1.4987]
    normal: [0.9971, 0.0764, 0.0]
    stamp: 15.3
    reprojection_error_px: 0.34
  - text: '4.303'
    confidence: 0.96
    position: [11.5398, 20.0792, 1.4999]
    normal: [0.9971, -0.0763, 0.0]
    stamp: 3174.8
    reprojection_error_px: 0.268
- id: placard_1
  text: 4.306A
  text_confidence: 1.0
  position: [14.0691, 23.5323, 1.4989]
  normal: [-0.9971, -0.0759, 0.0]
  orientation: [0.518628, -0.48065, -0.48065, 0.518628]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 153.8
  last_seen: 153.8
  observations:
  - text: 4.306A
    confidence: 0.78
    position: [14.0691, 23.5323, 1.4989]
    normal: [-0.9971, -0.0759, 0.0]
    stamp: 153.8
    reprojection_error_px: 1.165
- id: placard_2
  text: '4.303'
  text_confidence: 1.0
  position: [11.1372, 25.165, 1.4986]
  normal: [0.997, 0.0769, 0.0]
  orientation: [0.480378, 0.51888, 0.51888, 0.480378]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 216.4
  last_seen: 216.4
  observations:
  - text: '4.303'
    confidence: 0.95
    position: [11.1372, 25.165, 1.4986]
    normal: [0.997, 0.0769, 0.0]
    stamp: 216.4
    reprojection_error_px: 0.1
- id: placard_3
  text: '4.308'
  text_confidence: 0.0
  position: [12.7191, 40.4264, 1.4983]
  normal: [-0.9966, -0.0821, 0.0]
  orientation: [0.520123, -0.479033, -0.479033, 0.520123]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 372.8
  last_seen: 372.8
  observations:
  - text: '4.308'
    confidence: 0.0
    position: [12.7191, 40.4264, 1.4983]
    normal: [-0.9966, -0.0821, 0.0]
    stamp: 372.8
    reprojection_error_px: 0.148
- id: placard_4
  text: '4.310'
  text_confidence: 1.0
  position: [11.9728, 50.853, 1.4994]
  normal: [-0.9969, -0.0784, 0.0]
  orientation: [0.519233, -0.479997, -0.479997, 0.519233]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 643.8
  last_seen: 643.8
  observations:
  - text: '4.310'
    confidence: 0.96
    position: [11.9728, 50.853, 1.4994]
    normal: [-0.9969, -0.0784, 0.0]
    stamp: 643.8
    reprojection_error_px: 1.248
- id: placard_5
  text: '4.305'
  text_confidence: 0.0
  position: [8.1889, 63.9044, 1.4982]
  normal: [0.9968, 0.08, 0.0]
  orientation: [0.479573, 0.519625, 0.519625, 0.479573]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1150.6
  last_seen: 1150.6
  observations:
  - text: '4.305'
    confidence: 0.0
    position: [8.1889, 63.9044, 1.4982]
    normal: [0.9968, 0.08, 0.0]
    stamp: 1150.6
    reprojection_error_px: 0.019
- id: placard_6
  text: '4.314'
  text_confidence: 1.0
  position: [8.7471, 65.9753, 1.4998]
  normal: [0.0756, -0.9971, 0.0]
  orientation: [0.706601, 0.026741, 0.026741, 0.706601]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1479.1
  last_seen: 1479.1
  observations:
  - text: '4.314'
    confidence: 0.95
    position: [8.7471, 65.9753, 1.4998]
    normal: [0.0756, -0.9971, 0.0]
    stamp: 1479.1
    reprojection_error_px: 0.549
- id: placard_7
  text: '4.305'
  text_confidence: 1.0
  position: [8.49, 59.9633, 1.4985]
  normal: [0.997, 0.078, 0.0]
  orientation: [0.480104, 0.519134, 0.519134, 0.480104]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1521.4
  last_seen: 1521.4
  observations:
  - text: '4.305'
    confidence: 0.96
    position: [8.49, 59.9633, 1.4985]
    normal: [0.997, 0.078, 0.0]
    stamp: 1521.4
    reprojection_error_px: 0.547
- id: placard_8
  text: 4.602A
  text_confidence: 1.0
  position: [30.9743, 33.6288, 1.4992]
  normal: [0.0761, -0.9971, 0.0]
  orientation: [0.706593, 0.026943, 0.026943, 0.706593]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1756.1
  last_seen: 1756.1
  observations:
  - text: 4.602A
    confidence: 0.9
    position: [30.9743, 33.6288, 1.4992]
    normal: [0.0761, -0.9971, 0.0]
    stamp: 1756.1
    reprojection_error_px: 0.69
- id: placard_9
  text: 4.805B
  text_confidence: 1.0
  position: [47.2378, 36.6458, 1.4985]
  normal: [0.9971, 0.0756, 0.0]
  orientation: [0.480735, 0.51855, 0.51855, 0.480735]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2057.6
  last_seen: 2057.6
  observations:
  - text: 4.805B
    confidence: 0.91
    position: [47.2378, 36.6458, 1.4985]
    normal: [0.9971, 0.0756, 0.0]
    stamp: 2057.6
    reprojection_error_px: 0.186
- id: placard_10
  text: 4.805B
  text_confidence: 0.0
  position: [46.9385, 40.2371, 1.4995]
  normal: [0.9967, 0.0806, 0.0]
  orientation: [0.479424, 0.519762, 0.519762, 0.479424]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2072.4
  last_seen: 2072.4
  observations:
  - text: 4.805B
    confidence: 0.0
    position: [46.9385, 40.2371, 1.4995]
    normal: [0.9967, 0.0806, 0.0]
    stamp: 2072.4
    reprojection_error_px: 0.999
- id: placard_11
  text: '4.810'
  text_confidence: 1.0
  position: [48.5203, 44.4663, 1.4988]
  normal: [-0.9971, -0.0756, 0.0]
  orientation: [0.518551, -0.480733, -0.480733, 0.518551]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2103.9
  last_seen: 2103.9
  observations:
  - text: '4.810'
    confidence: 0.96
    position: [48.5203, 44.4663, 1.4988]
    normal: [-0.9971, -0.0756, 0.0]
    stamp: 2103.9
    reprojection_error_px: 0.066
- id: placard_12
  text: '4.808'
  text_confidence: 1.0
  position: [49.123, 36.6394, 1.4987]
  normal: [-0.9972, -0.075, 0.0]
  orientation: [0.5184, -0.480896, -0.480896, 0.5184]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2255.3
  last_seen: 2255.3
  observations:
  - text: '4.808'
    confidence: 0.96
    position: [49.123, 36.6394, 1.4987]
    normal: [-0.9972, -0.075, 0.0]
    stamp: 2255.3
    reprojection_error_px: 0.176
- id: placard_13
  text: '4.806'
  text_confidence: 1.0
  position: [49.5226, 31.4056, 1.4985]
  normal: [-0.9972, -0.0754, 0.0]
  orientation: [0.518504, -0.480784, -0.480784, 0.518504]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2374.5
  last_seen: 2374.5
  observations:
  - text: '4.806'
    confidence: 0.96
    position: [49.5226, 31.4056, 1.4985]
    normal: [-0.9972, -0.0754, 0.0]
    stamp: 2374.5
    reprojection_error_px: 0.232
- id: placard_14
  text: '4.803'
  text_confidence: 1.0
  position: [47.936, 27.3732, 1.499]
  normal: [0.9971, 0.0765, 0.0]
  orientation: [0.4805, 0.518768, 0.518768, 0.4805]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2389.9
  last_seen: 2389.9
  observations:
  - text: '4.803'
    confidence: 0.96
    position: [47.936, 27.3732, 1.499]
    normal: [0.9971, 0.0765, 0.0]
    stamp: 2389.9
    reprojection_error_px: 1.045
- id: placard_15
  text: '4.804'
  text_confidence: 1.0
  position: [49.92, 26.0693, 1.4998]
  normal: [-0.9972, -0.0751, 0.0]
  orientation: [0.518444, -0.480849, -0.480849, 0.518444]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2400.4
  last_seen: 2400.4
  observations:
  - text: '4.804'
    confidence: 0.96
    position: [49.92, 26.0693, 1.4998]
    normal: [-0.9972, -0.0751, 0.0]
    stamp: 2400.4
    reprojection_error_px: 1.05
- id: placard_16
  text: '4.804'
  text_confidence: 1.0
  position: [50.4724, 18.6398, 1.4988]
  normal: [-0.9972, -0.0747, 0.0]
  orientation: [0.518338, -0.480963, -0.480963, 0.518338]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2522.7
  last_seen: 2522.7
  observations:
  - text: '4.804'
    confidence: 0.96
    position: [50.4724, 18.6398, 1.4988]
    normal: [-0.9972, -0.0747, 0.0]
    stamp: 2522.7
    reprojection_error_px: 0.506
- id: placard_17
  text: '4.803'
  text_confidence: 0.0
  position: [48.3876, 21.1922, 1.4985]
  normal: [0.9967, 0.0812, 0.0]
  orientation: [0.479278, 0.519897, 0.519897, 0.479278]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2535.8
  last_seen: 2535.8
  observations:
  - text: '4.803'
    confidence: 0.0
    position: [48.3876, 21.1922, 1.4985]
    normal: [0.9967, 0.0812, 0.0]
    stamp: 2535.8
    reprojection_error_px: 0.847
- id: placard_18
  text: '4.304'
  text_confidence: 0.5036
  position: [14.2211, 21.3397, 1.4989]
  normal: [-0.9942, 0.1079, 0.0]
  orientation: [-0.472243, 0.526295, 0.526295, -0.472243]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 3085.5
  last_seen: 7097.2
  observations:
  - text: '4.304'
    confidence: 0.7
    position: [14.2217, 21.3387, 1.499]
    normal: [-0.9972, -0.0741, 0.0]
    stamp: 3085.5
    reprojection_error_px: 1.612
  - text: '4.308'
    confidence: 0.69
    position: [14.2206, 21.3407, 1.4988]
    normal: [-0.9573, 0.289, 0.0]
    stamp: 7097.2
    reprojection_error_px: 0.008
- id: placard_19
  text: 4.301C
  text_confidence: 1.0
  position: [12.3374, 9.7104, 1.5003]
  normal: [0.9972, 0.0753, 0.0]
  orientation: [0.480811, 0.51848, 0.51848, 0.480811]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3677.3
  last_seen: 3677.3
  observations:
  - text: 4.301C
    confidence: 0.9
    position: [12.3374, 9.7104, 1.5003]
    normal: [0.9972, 0.0753, 0.0]
    stamp: 3677.3
    reprojection_error_px: 0.315
- id: placard_20
  text: '4.302'
  text_confidence: 1.0
  position: [15.1706, 9.1745, 1.4992]
  normal: [-0.9969, -0.0784, 0.0]
  orientation: [0.51922, -0.480011, -0.480011, 0.51922]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3769.4
  last_seen: 3769.4
  observations:
  - text: '4.302'
    confidence: 0.84
    position: [15.1706, 9.1745, 1.4992]
    normal: [-0.9969, -0.0784, 0.0]
    stamp: 3769.4
    reprojection_error_px: 1.414
- id: placard_21
  text: '4.312'
  text_confidence: 1.0
  position: [14.7038, 4.4494, 1.4985]
  normal: [0.04, 0.9992, 0.0]
  orientation: [0.014139, 0.706965, 0.706965, 0.014139]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4056.5
  last_seen: 4056.5
  observations:
  - text: '4.312'
    confidence: 0.96
    position: [14.7038, 4.4494, 1.4985]
    normal: [0.04, 0.9992, 0.0]
    stamp: 4056.5
    reprojection_error_px: 1.255
- id: placard_22
  text: '4.801'
  text_confidence: 1.0
  position: [49.2394, 11.0254, 1.4984]
  normal: [0.9971, 0.0756, 0.0]
  orientation: [0.480732, 0.518553, 0.518553, 0.480732]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4748.2
  last_seen: 4748.2
  observations:
  - text: '4.801'
    confidence: 0.93
    position: [49.2394, 11.0254, 1.4984]
    normal: [0.9971, 0.0756, 0.0]
    stamp: 4748.2
    reprojection_error_px: 0.128
- id: placard_23
  text: '4.802'
  text_confidence: 1.0
  position: [51.1688, 9.5173, 1.4995]
  normal: [-0.9972, -0.0753, 0.0]
  orientation: [0.518482, -0.480809, -0.480809, 0.518482]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4837.2
  last_seen: 4837.2
  observations:
  - text: '4.802'
    confidence: 0.96
    position: [51.1688, 9.5173, 1.4995]
    normal: [-0.9972, -0.0753, 0.0]
    stamp: 4837.2
    reprojection_error_px: 1.033
- id: placard_24
  text: '4.816'
  text_confidence: 1.0
  position: [51.0585, 7.6937, 1.4992]
  normal: [-0.076, 0.9971, 0.0]
  orientation: [-0.02688, 0.706596, 0.706596, -0.02688]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4917.1
  last_seen: 4917.1
  observations:
  - text: '4.816'
    confidence: 0.96
    position: [51.0585, 7.6937, 1.4992]
    normal: [-0.076, 0.9971, 0.0]
    stamp: 4917.1
    reprojection_error_px: 0.086
- id: placard_25
  text: 4.807C
  text_confidence: 1.0
  position: [45.4907, 59.3297, 1.4986]
  normal: [0.9971, 0.0765, 0.0]
  orientation: [0.480486, 0.518781, 0.518781, 0.480486]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5695.6
  last_seen: 5695.6
  observations:
  - text: 4.807C
    confidence: 0.92
    position: [45.4907, 59.3297, 1.4986]
    normal: [0.9971, 0.0765, 0.0]
    stamp: 5695.6
    reprojection_error_px: 0.206
- id: placard_26
  text: '4.812'
  text_confidence: 1.0
  position: [47.2692, 60.7181, 1.4986]
  normal: [-0.9971, -0.0765, 0.0]
  orientation: [0.518779, -0.480487, -0.480487, 0.518779]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5796.8
  last_seen: 5796.8
  observations:
  - text: '4.812'
    confidence: 0.96
    position: [47.2692, 60.7181, 1.4986]
    normal: [-0.9971, -0.0765, 0.0]
    stamp: 5796.8
    reprojection_error_px: 0.249
- id: placard_27
  text: '4.809'
  text_confidence: 1.0
  position: [45.2865, 61.8716, 1.4988]
  normal: [0.9971, 0.0757, 0.0]
  orientation: [0.480708, 0.518575, 0.518575, 0.480708]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5853.3
  last_seen: 5853.3
  observations:
  - text: '4.809'
    confidence: 0.96
    position: [45.2865, 61.8716, 1.4988]
    normal: [0.9971, 0.0757, 0.0]
    stamp: 5853.3
    reprojection_error_px: 0.233
- id: placard_28
  text: '4.814'
  text_confidence: 1.0
  position: [46.9775, 64.4066, 1.4993]
  normal: [-0.997, -0.0778, 0.0]
  orientation: [0.519081, -0.480161, -0.480161, 0.519081]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6446.4
  last_seen: 6446.4
  observations:
  - text: '4.814'
    confidence: 0.96
    position: [46.9775, 64.4066, 1.4993]
    normal: [-0.997, -0.0778, 0.0]
    stamp: 6446.4
    reprojection_error_px: 1.249
- id: placard_29
  text: 4.811B
  text_confidence: 1.0
  position: [45.0882, 64.8641, 1.4999]
  normal: [0.997, 0.0768, 0.0]
  orientation: [0.480424, 0.518838, 0.518838, 0.480424]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6507.0
  last_seen: 6507.0
  observations:
  - text: 4.811B
    confidence: 0.91
    position: [45.0882, 64.8641, 1.4999]
    normal: [0.997, 0.0768, 0.0]
    stamp: 6507.0
    reprojection_error_px: 0.894
- id: placard_30
  text: '4.818'
  text_confidence: 1.0
  position: [46.4268, 68.3312, 1.4998]
  normal: [0.0761, -0.9971, 0.0]
  orientation: [0.706594, 0.026925, 0.026925, 0.706594]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6607.9
  last_seen: 6607.9
  observations:
  - text: '4.818'
    confidence: 0.96
    position: [46.4268, 68.3312, 1.4998]
    normal: [0.0761, -0.9971, 0.0]
    stamp: 6607.9
    reprojection_error_px: 1.009
