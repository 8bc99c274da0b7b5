format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '4.303'
  text_confidence: 1.0
  position: [11.5405, 20.0808, 1.4987]
  normal: [0.9971, 0.0764, 0.0]
  orientation: [0.480529, 0.518741, 0.518741, 0.480529]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 15.3
  last_seen: 15.3
  observations:
  - text: '4.303'
    confidence: 0.96
    position: [11.5405, 20.0808, 1.4987]
    normal: [0.9971, 0.0764, 0.0]
    stamp: 15.3
    reprojection_error_px: 0.334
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
    confidence: 0.15
    position: [14.0691, 23.5323, 1.4989]
    normal: [-0.9971, -0.0759, 0.0]
    stamp: 153.8
    reprojection_error_px: 1.193
- id: placard_2
  text: '4.303'
  text_confidence: 1.0
  position: [11.1372, 25.1649, 1.4986]
  normal: [0.997, 0.0768, 0.0]
  orientation: [0.480404, 0.518856, 0.518856, 0.480404]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 216.4
  last_seen: 216.4
  observations:
  - text: '4.303'
    confidence: 0.94
    position: [11.1372, 25.1649, 1.4986]
    normal: [0.997, 0.0768, 0.0]
    stamp: 216.4
    reprojection_error_px: 0.098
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
    reprojection_error_px: 0.123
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
    reprojection_error_px: 1.251
- id: placard_5
  text: '4.305'
  text_confidence: 1.0
  position: [8.49, 59.9633, 1.4988]
  normal: [0.997, 0.0776, 0.0]
  orientation: [0.480204, 0.519041, 0.519041, 0.480204]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1082.7
  last_seen: 1082.7
  observations:
  - text: '4.305'
    confidence: 0.83
    position: [8.49, 59.9633, 1.4988]
    normal: [0.997, 0.0776, 0.0]
    stamp: 1082.7
    reprojection_error_px: 0.585
- id: placard_6
  text: '4.305'
  text_confidence: 1.0
  position: [8.1893, 63.902, 1.4995]
  normal: [0.9969, 0.079, 0.0]
  orientation: [0.479839, 0.519379, 0.519379, 0.479839]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1171.7
  last_seen: 1171.7
  observations:
  - text: '4.305'
    confidence: 0.96
    position: [8.1893, 63.902, 1.4995]
    normal: [0.9969, 0.079, 0.0]
    stamp: 1171.7
    reprojection_error_px: 1.557
- id: placard_7
  text: '4.314'
  text_confidence: 1.0
  position: [8.7471, 65.9754, 1.4988]
  normal: [0.0783, -0.9969, 0.0]
  orientation: [0.706564, 0.027708, 0.027708, 0.706564]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1179.2
  last_seen: 1179.2
  observations:
  - text: '4.314'
    confidence: 0.96
    position: [8.7471, 65.9754, 1.4988]
    normal: [0.0783, -0.9969, 0.0]
    stamp: 1179.2
    reprojection_error_px: 0.145
- id: placard_8
  text: 4.602A
  text_confidence: 1.0
  position: [30.9744, 33.6288, 1.4989]
  normal: [0.0766, -0.9971, 0.0]
  orientation: [0.706587, 0.02711, 0.02711, 0.706587]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1866.0
  last_seen: 1866.0
  observations:
  - text: 4.602A
    confidence: 0.9
    position: [30.9744, 33.6288, 1.4989]
    normal: [0.0766, -0.9971, 0.0]
    stamp: 1866.0
    reprojection_error_px: 0.385
- id: placard_9
  text: '4.806'
  text_confidence: 1.0
  position: [49.5226, 31.4056, 1.4983]
  normal: [-0.9971, -0.0758, 0.0]
  orientation: [0.518614, -0.480666, -0.480666, 0.518614]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2027.0
  last_seen: 2027.0
  observations:
  - text: '4.806'
    confidence: 0.96
    position: [49.5226, 31.4056, 1.4983]
    normal: [-0.9971, -0.0758, 0.0]
    stamp: 2027.0
    reprojection_error_px: 0.112
- id: placard_10
  text: '4.803'
  text_confidence: 1.0
  position: [47.9359, 27.3731, 1.4986]
  normal: [0.9971, 0.0756, 0.0]
  orientation: [0.480737, 0.518548, 0.518548, 0.480737]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2119.2
  last_seen: 2119.2
  observations:
  - text: '4.803'
    confidence: 0.95
    position: [47.9359, 27.3731, 1.4986]
    normal: [0.9971, 0.0756, 0.0]
    stamp: 2119.2
    reprojection_error_px: 0.062
- id: placard_11
  text: '4.804'
  text_confidence: 1.0
  position: [49.92, 26.0693, 1.5003]
  normal: [-0.9971, -0.0765, 0.0]
  orientation: [0.518764, -0.480503, -0.480503, 0.518764]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2129.8
  last_seen: 2129.8
  observations:
  - text: '4.804'
    confidence: 0.96
    position: [49.92, 26.0693, 1.5003]
    normal: [-0.9971, -0.0765, 0.0]
    stamp: 2129.8
    reprojection_error_px: 0.241
- id: placard_12
  text: '4.803'
  text_confidence: 1.0
  position: [48.388, 21.1885, 1.4991]
  normal: [0.9969, 0.0782, 0.0]
  orientation: [0.480064, 0.519171, 0.519171, 0.480064]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2216.8
  last_seen: 2216.8
  observations:
  - text: '4.803'
    confidence: 0.51
    position: [48.388, 21.1885, 1.4991]
    normal: [0.9969, 0.0782, 0.0]
    stamp: 2216.8
    reprojection_error_px: 1.348
- id: placard_13
  text: '4.804'
  text_confidence: 1.0
  position: [50.4724, 18.6398, 1.4989]
  normal: [-0.9972, -0.075, 0.0]
  orientation: [0.51841, -0.480886, -0.480886, 0.51841]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2427.6
  last_seen: 2427.6
  observations:
  - text: '4.804'
    confidence: 0.7
    position: [50.4724, 18.6398, 1.4989]
    normal: [-0.9972, -0.075, 0.0]
    stamp: 2427.6
    reprojection_error_px: 1.376
- id: placard_14
  text: '4.801'
  text_confidence: 1.0
  position: [49.2395, 11.0251, 1.4997]
  normal: [0.9971, 0.0756, 0.0]
  orientation: [0.480725, 0.518559, 0.518559, 0.480725]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2509.9
  last_seen: 2509.9
  observations:
  - text: '4.801'
    confidence: 0.96
    position: [49.2395, 11.0251, 1.4997]
    normal: [0.9971, 0.0756, 0.0]
    stamp: 2509.9
    reprojection_error_px: 0.039
- id: placard_15
  text: '4.802'
  text_confidence: 1.0
  position: [51.1688, 9.5174, 1.4998]
  normal: [-0.9971, -0.0758, 0.0]
  orientation: [0.518608, -0.480672, -0.480672, 0.518608]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2578.2
  last_seen: 2578.2
  observations:
  - text: '4.802'
    confidence: 0.95
    position: [51.1688, 9.5174, 1.4998]
    normal: [-0.9971, -0.0758, 0.0]
    stamp: 2578.2
    reprojection_error_px: 1.005
- id: placard_16
  text: '4.816'
  text_confidence: 1.0
  position: [51.0584, 7.6936, 1.4992]
  normal: [-0.0787, 0.9969, 0.0]
  orientation: [-0.02785, 0.706558, 0.706558, -0.02785]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2632.4
  last_seen: 2632.4
  observations:
  - text: '4.816'
    confidence: 0.95
    position: [51.0584, 7.6936, 1.4992]
    normal: [-0.0787, 0.9969, 0.0]
    stamp: 2632.4
    reprojection_error_px: 1.295
- id: placard_17
  text: '4.808'
  text_confidence: 1.0
  position: [49.1229, 36.6393, 1.5002]
  normal: [-0.9971, -0.0762, 0.0]
  orientation: [0.51871, -0.480562, -0.480562, 0.51871]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3122.8
  last_seen: 3122.8
  observations:
  - text: '4.808'
    confidence: 0.96
    position: [49.1229, 36.6393, 1.5002]
    normal: [-0.9971, -0.0762, 0.0]
    stamp: 3122.8
    reprojection_error_px: 0.228
- id: placard_18
  text: 4.805B
  text_confidence: 1.0
  position: [47.2379, 36.646, 1.5002]
  normal: [0.9971, 0.0766, 0.0]
  orientation: [0.480476, 0.51879, 0.51879, 0.480476]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3162.7
  last_seen: 3162.7
  observations:
  - text: 4.805B
    confidence: 0.9
    position: [47.2379, 36.646, 1.5002]
    normal: [0.9971, 0.0766, 0.0]
    stamp: 3162.7
    reprojection_error_px: 0.211
- id: placard_19
  text: 4.805B
  text_confidence: 1.0
  position: [46.9387, 40.2351, 1.5002]
  normal: [0.9969, 0.0781, 0.0]
  orientation: [0.480075, 0.519161, 0.519161, 0.480075]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3334.9
  last_seen: 3334.9
  observations:
  - text: 4.805B
    confidence: 0.91
    position: [46.9387, 40.2351, 1.5002]
    normal: [0.9969, 0.0781, 0.0]
    stamp: 3334.9
    reprojection_error_px: 0.328
- id: placard_20
  text: '4.810'
  text_confidence: 1.0
  position: [48.5203, 44.4662, 1.4993]
  normal: [-0.997, -0.078, 0.0]
  orientation: [0.51913, -0.480108, -0.480108, 0.51913]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3395.7
  last_seen: 3395.7
  observations:
  - text: '4.810'
    confidence: 0.82
    position: [48.5203, 44.4662, 1.4993]
    normal: [-0.997, -0.078, 0.0]
    stamp: 3395.7
    reprojection_error_px: 1.68
- id: placard_21
  text: 4.807C
  text_confidence: 1.0
  position: [45.4907, 59.3297, 1.4996]
  normal: [0.9972, 0.0754, 0.0]
  orientation: [0.480791, 0.518498, 0.518498, 0.480791]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3519.7
  last_seen: 3519.7
  observations:
  - text: 4.807C
    confidence: 0.91
    position: [45.4907, 59.3297, 1.4996]
    normal: [0.9972, 0.0754, 0.0]
    stamp: 3519.7
    reprojection_error_px: 1.293
- id: placard_22
  text: '4.812'
  text_confidence: 1.0
  position: [47.2693, 60.7181, 1.4987]
  normal: [-0.997, -0.0773, 0.0]
  orientation: [0.518956, -0.480297, -0.480297, 0.518956]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3600.0
  last_seen: 3600.0
  observations:
  - text: '4.812'
    confidence: 0.96
    position: [47.2693, 60.7181, 1.4987]
    normal: [-0.997, -0.0773, 0.0]
    stamp: 3600.0
    reprojection_error_px: 0.04
- id: placard_23
  text: '4.809'
  text_confidence: 1.0
  position: [45.2866, 61.8715, 1.5002]
  normal: [0.9971, 0.076, 0.0]
  orientation: [0.480622, 0.518654, 0.518654, 0.480622]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3736.2
  last_seen: 3736.2
  observations:
  - text: '4.809'
    confidence: 0.96
    position: [45.2866, 61.8715, 1.5002]
    normal: [0.9971, 0.076, 0.0]
    stamp: 3736.2
    reprojection_error_px: 0.292
- id: placard_24
  text: '4.814'
  text_confidence: 1.0
  position: [46.9776, 64.4066, 1.4985]
  normal: [-0.9972, -0.0753, 0.0]
  orientation: [0.518492, -0.480798, -0.480798, 0.518492]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3792.8
  last_seen: 3792.8
  observations:
  - text: '4.814'
    confidence: 0.95
    position: [46.9776, 64.4066, 1.4985]
    normal: [-0.9972, -0.0753, 0.0]
    stamp: 3792.8
    reprojection_error_px: 0.121
- id: placard_25
  text: '4.818'
  text_confidence: 1.0
  position: [46.4281, 68.3312, 1.5]
  normal: [0.0774, -0.997, 0.0]
  orientation: [0.706576, 0.027385, 0.027385, 0.706576]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3804.9
  last_seen: 3804.9
  observations:
  - text: '4.818'
    confidence: 0.95
    position: [46.4281, 68.3312, 1.5]
    normal: [0.0774, -0.997, 0.0]
    stamp: 3804.9
    reprojection_error_px: 0.114
- id: placard_26
  text: 4.811B
  text_confidence: 1.0
  position: [45.0881, 64.8641, 1.499]
  normal: [0.9969, 0.0782, 0.0]
  orientation: [0.480042, 0.519191, 0.519191, 0.480042]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4025.5
  last_seen: 4025.5
  observations:
  - text: 4.811B
    confidence: 0.92
    position: [45.0881, 64.8641, 1.499]
    normal: [0.9969, 0.0782, 0.0]
    stamp: 4025.5
    reprojection_error_px: 1.053
- id: placard_27
  text: '4.304'
  text_confidence: 1.0
  position: [14.2214, 21.3387, 1.4998]
  normal: [-0.9982, -0.0592, 0.0]
  orientation: [0.514592, -0.484969, -0.484969, 0.514592]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 4743.3
  last_seen: 6704.3
  observations:
  - text: '4.304'
    confidence: 0.96
    position: [14.2215, 21.3386, 1.5001]
    normal: [-0.9971, -0.076, 0.0]
    stamp: 4743.3
    reprojection_error_px: 0.342
  - text: '4.304'
    confidence: 0.25
    position: [14.2211, 21.3392, 1.4987]
    normal: [-1.0, 0.0055, 0.0]
    stamp: 6704.3
    reprojection_error_px: 0.049
- id: placard_28
  text: 4.301C
  text_confidence: 1.0
  position: [12.3374, 9.7104, 1.4997]
  normal: [0.9971, 0.0765, 0.0]
  orientation: [0.480502, 0.518766, 0.518766, 0.480502]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4847.6
  last_seen: 4847.6
  observations:
  - text: 4.301C
    confidence: 0.78
    position: [12.3374, 9.7104, 1.4997]
    normal: [0.9971, 0.0765, 0.0]
    stamp: 4847.6
    reprojection_error_px: 1.271
- id: placard_29
  text: '4.302'
  text_confidence: 1.0
  position: [15.1706, 9.1746, 1.4983]
  normal: [-0.997, -0.0773, 0.0]
  orientation: [0.518969, -0.480282, -0.480282, 0.518969]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4909.1
  last_seen: 4909.1
  observations:
  - text: '4.302'
    confidence: 0.96
    position: [15.1706, 9.1746, 1.4983]
    normal: [-0.997, -0.0773, 0.0]
    stamp: 4909.1
    reprojection_error_px: 0.117
