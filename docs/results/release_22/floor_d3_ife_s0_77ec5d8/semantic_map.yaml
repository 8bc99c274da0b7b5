format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '2.903'
  text_confidence: 1.0
  position: [17.7044, 29.1178, 1.5044]
  normal: [-0.0604, 0.9981, -0.0069]
  orientation: [-0.021456, 0.70923, 0.704328, -0.021308]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 86.9
  last_seen: 86.9
  observations:
  - text: '2.903'
    confidence: 0.96
    position: [17.7044, 29.1178, 1.5044]
    normal: [-0.0604, 0.9981, -0.0069]
    stamp: 86.9
    reprojection_error_px: 0.868
- id: placard_1
  text: '2.902'
  text_confidence: 1.0
  position: [15.1644, 31.9421, 1.5054]
  normal: [0.0504, -0.9965, 0.0663]
  orientation: [0.683044, 0.017256, 0.01844, 0.72994]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 102.6
  last_seen: 102.6
  observations:
  - text: '2.902'
    confidence: 0.96
    position: [15.1644, 31.9421, 1.5054]
    normal: [0.0504, -0.9965, 0.0663]
    stamp: 102.6
    reprojection_error_px: 1.349
- id: placard_2
  text: '2.902'
  text_confidence: 1.0
  position: [10.2798, 31.5896, 1.5038]
  normal: [0.0768, -0.9961, -0.0436]
  orientation: [0.721823, 0.027794, 0.026607, 0.691008]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 151.0
  last_seen: 151.0
  observations:
  - text: '2.902'
    confidence: 0.96
    position: [10.2798, 31.5896, 1.5038]
    normal: [0.0768, -0.9961, -0.0436]
    stamp: 151.0
    reprojection_error_px: 0.094
- id: placard_3
  text: '2.910'
  text_confidence: 1.0
  position: [8.0681, 30.9924, 1.5046]
  normal: [0.998, 0.0601, 0.0183]
  orientation: [0.480282, 0.510098, 0.519498, 0.489133]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 158.9
  last_seen: 158.9
  observations:
  - text: '2.910'
    confidence: 0.96
    position: [8.0681, 30.9924, 1.5046]
    normal: [0.998, 0.0601, 0.0183]
    stamp: 158.9
    reprojection_error_px: 0.431
- id: placard_4
  text: '2.901'
  text_confidence: 1.0
  position: [8.526, 28.5021, 1.5063]
  normal: [-0.0645, 0.9896, 0.1285]
  orientation: [-0.021476, 0.659783, 0.750752, -0.024437]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 358.2
  last_seen: 358.2
  observations:
  - text: '2.901'
    confidence: 0.95
    position: [8.526, 28.5021, 1.5063]
    normal: [-0.0645, 0.9896, 0.1285]
    stamp: 358.2
    reprojection_error_px: 0.25
- id: placard_5
  text: '2.305'
  text_confidence: 1.0
  position: [19.3663, 24.2589, 1.5041]
  normal: [0.9959, 0.0649, -0.0625]
  orientation: [0.498342, 0.531871, 0.499625, 0.468128]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 631.3
  last_seen: 631.3
  observations:
  - text: '2.305'
    confidence: 0.96
    position: [19.3663, 24.2589, 1.5041]
    normal: [0.9959, 0.0649, -0.0625]
    stamp: 631.3
    reprojection_error_px: 0.152
- id: placard_6
  text: '2.303'
  text_confidence: 1.0
  position: [19.8205, 17.6775, 1.5037]
  normal: [0.9964, 0.0816, -0.0225]
  orientation: [0.484507, 0.52582, 0.514136, 0.473741]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 698.6
  last_seen: 698.6
  observations:
  - text: '2.303'
    confidence: 0.96
    position: [19.8205, 17.6775, 1.5037]
    normal: [0.9964, 0.0816, -0.0225]
    stamp: 698.6
    reprojection_error_px: 0.201
- id: placard_7
  text: 2.304A
  text_confidence: 1.0
  position: [21.8867, 16.0042, 1.5054]
  normal: [-0.9943, -0.0603, 0.0876]
  orientation: [0.491856, -0.462925, -0.505398, 0.536983]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 840.0
  last_seen: 840.0
  observations:
  - text: 2.304A
    confidence: 0.91
    position: [21.8867, 16.0042, 1.5054]
    normal: [-0.9943, -0.0603, 0.0876]
    stamp: 840.0
    reprojection_error_px: 1.365
- id: placard_8
  text: '2.302'
  text_confidence: 1.0
  position: [22.4243, 8.6205, 1.5161]
  normal: [-0.9955, -0.0791, -0.0527]
  orientation: [0.532945, -0.492255, -0.466966, 0.505566]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 945.8
  last_seen: 945.8
  observations:
  - text: '2.302'
    confidence: 0.95
    position: [22.4243, 8.6205, 1.5161]
    normal: [-0.9955, -0.0791, -0.0527]
    stamp: 945.8
    reprojection_error_px: 1.118
- id: placard_9
  text: '2.301'
  text_confidence: 1.0
  position: [20.4196, 8.0911, 1.5041]
  normal: [0.998, 0.0626, -0.0132]
  orientation: [0.487268, 0.5188, 0.512013, 0.480893]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1119.8
  last_seen: 1119.8
  observations:
  - text: '2.301'
    confidence: 0.92
    position: [20.4196, 8.0911, 1.5041]
    normal: [0.998, 0.0626, -0.0132]
    stamp: 1119.8
    reprojection_error_px: 0.535
- id: placard_10
  text: '2.306'
  text_confidence: 1.0
  position: [20.8914, 5.3222, 1.5033]
  normal: [-0.0823, 0.9965, -0.0173]
  orientation: [-0.029375, 0.712608, 0.700352, -0.02887]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1130.5
  last_seen: 1130.5
  observations:
  - text: '2.306'
    confidence: 0.96
    position: [20.8914, 5.3222, 1.5033]
    normal: [-0.0823, 0.9965, -0.0173]
    stamp: 1130.5
    reprojection_error_px: 0.03
- id: placard_11
  text: '2.905'
  text_confidence: 1.0
  position: [27.1302, 29.7144, 1.5053]
  normal: [-0.0823, 0.9958, -0.0393]
  orientation: [-0.029694, 0.72024, 0.692501, -0.028551]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1523.1
  last_seen: 1523.1
  observations:
  - text: '2.905'
    confidence: 0.96
    position: [27.1302, 29.7144, 1.5053]
    normal: [-0.0823, 0.9958, -0.0393]
    stamp: 1523.1
    reprojection_error_px: 0.064
- id: placard_12
  text: 2.907B
  text_confidence: 1.0
  position: [36.9204, 30.351, 1.5106]
  normal: [-0.1035, 0.9942, 0.0276]
  orientation: [-0.036162, 0.696352, 0.715825, -0.037173]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1712.2
  last_seen: 1712.2
  observations:
  - text: 2.907B
    confidence: 0.88
    position: [36.9204, 30.351, 1.5106]
    normal: [-0.1035, 0.9942, 0.0276]
    stamp: 1712.2
    reprojection_error_px: 1.109
- id: placard_13
  text: '2.909'
  text_confidence: 1.0
  position: [45.4426, 30.9316, 1.5002]
  normal: [-0.0769, 0.9967, 0.0258]
  orientation: [-0.026858, 0.697422, 0.715627, -0.027559]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2289.2
  last_seen: 2289.2
  observations:
  - text: '2.909'
    confidence: 0.96
    position: [45.4426, 30.9316, 1.5002]
    normal: [-0.0769, 0.9967, 0.0258]
    stamp: 2289.2
    reprojection_error_px: 0.044
- id: placard_14
  text: '2.906'
  text_confidence: 1.0
  position: [56.2802, 34.5889, 1.5051]
  normal: [0.0683, -0.9977, 0.0038]
  orientation: [0.70535, 0.024117, 0.024209, 0.708035]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2531.3
  last_seen: 2531.3
  observations:
  - text: '2.906'
    confidence: 0.96
    position: [56.2802, 34.5889, 1.5051]
    normal: [0.0683, -0.9977, 0.0038]
    stamp: 2531.3
    reprojection_error_px: 0.032
- id: placard_15
  text: '2.906'
  text_confidence: 1.0
  position: [59.7709, 34.8379, 1.5044]
  normal: [0.0616, -0.998, -0.0125]
  orientation: [0.711165, 0.021933, 0.021661, 0.702349]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2777.3
  last_seen: 2777.3
  observations:
  - text: '2.906'
    confidence: 0.95
    position: [59.7709, 34.8379, 1.5044]
    normal: [0.0616, -0.998, -0.0125]
    stamp: 2777.3
    reprojection_error_px: 0.547
- id: placard_16
  text: '2.911'
  text_confidence: 1.0
  position: [70.243, 32.5173, 1.5052]
  normal: [-0.0557, 0.9969, 0.055]
  orientation: [-0.019164, 0.687136, 0.725994, -0.020248]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2850.7
  last_seen: 2850.7
  observations:
  - text: '2.911'
    confidence: 0.96
    position: [70.243, 32.5173, 1.5052]
    normal: [-0.0557, 0.9969, 0.055]
    stamp: 2850.7
    reprojection_error_px: 1.021
- id: placard_17
  text: '2.908'
  text_confidence: 1.0
  position: [76.3908, 35.8387, 1.5045]
  normal: [0.0735, -0.9963, -0.0442]
  orientation: [0.72209, 0.026589, 0.025438, 0.69082]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3056.4
  last_seen: 3056.4
  observations:
  - text: '2.908'
    confidence: 0.96
    position: [76.3908, 35.8387, 1.5045]
    normal: [0.0735, -0.9963, -0.0442]
    stamp: 3056.4
    reprojection_error_px: 0.138
- id: placard_18
  text: '2.913'
  text_confidence: 1.0
  position: [75.3811, 32.8644, 1.5042]
  normal: [-0.0544, 0.9963, -0.066]
  orientation: [-0.019901, 0.729787, 0.683131, -0.018629]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3067.2
  last_seen: 3067.2
  observations:
  - text: '2.913'
    confidence: 0.95
    position: [75.3811, 32.8644, 1.5042]
    normal: [-0.0544, 0.9963, -0.066]
    stamp: 3067.2
    reprojection_error_px: 0.302
- id: placard_19
  text: '2.913'
  text_confidence: 1.0
  position: [80.019, 33.2099, 1.5061]
  normal: [-0.0522, 0.9979, -0.0385]
  orientation: [-0.018824, 0.720351, 0.693118, -0.018112]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3350.2
  last_seen: 3350.2
  observations:
  - text: '2.913'
    confidence: 0.96
    position: [80.019, 33.2099, 1.5061]
    normal: [-0.0522, 0.9979, -0.0385]
    stamp: 3350.2
    reprojection_error_px: 0.078
- id: placard_20
  text: '2.912'
  text_confidence: 1.0
  position: [84.5401, 34.0854, 1.5043]
  normal: [-0.9973, -0.0698, -0.0247]
  orientation: [0.523493, -0.488141, -0.476252, 0.510743]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3383.6
  last_seen: 3383.6
  observations:
  - text: '2.912'
    confidence: 0.96
    position: [84.5401, 34.0854, 1.5043]
    normal: [-0.9973, -0.0698, -0.0247]
    stamp: 3383.6
    reprojection_error_px: 0.224
- id: placard_21
  text: 2.101C
  text_confidence: 0.0
  position: [69.6415, 54.5537, 1.5128]
  normal: [0.9539, -0.223, -0.201]
  orientation: [0.607129, 0.481554, 0.392777, 0.495203]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4244.7
  last_seen: 4244.7
  observations:
  - text: 2.101C
    confidence: 0.0
    position: [69.6415, 54.5537, 1.5128]
    normal: [0.9539, -0.223, -0.201]
    stamp: 4244.7
    reprojection_error_px: 0.53
- id: placard_22
  text: 2.101C
  text_confidence: 1.0
  position: [69.4652, 58.1117, 1.5049]
  normal: [0.9973, 0.0642, 0.0348]
  orientation: [0.475171, 0.506762, 0.52472, 0.49201]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4296.4
  last_seen: 4296.4
  observations:
  - text: 2.101C
    confidence: 0.87
    position: [69.4652, 58.1117, 1.5049]
    normal: [0.9973, 0.0642, 0.0348]
    stamp: 4296.4
    reprojection_error_px: 0.89
- id: placard_23
  text: '2.104'
  text_confidence: 1.0
  position: [69.8947, 60.3403, 1.5047]
  normal: [0.0622, -0.9977, 0.0274]
  orientation: [0.69703, 0.021703, 0.022305, 0.716366]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4305.0
  last_seen: 4305.0
  observations:
  - text: '2.104'
    confidence: 0.96
    position: [69.8947, 60.3403, 1.5047]
    normal: [0.0622, -0.9977, 0.0274]
    stamp: 4305.0
    reprojection_error_px: 0.389
- id: placard_24
  text: '2.102'
  text_confidence: 1.0
  position: [72.1898, 55.3844, 1.5043]
  normal: [-0.9974, -0.0604, -0.04]
  orientation: [0.525087, -0.49425, -0.47486, 0.504488]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4453.5
  last_seen: 4453.5
  observations:
  - text: '2.102'
    confidence: 0.96
    position: [72.1898, 55.3844, 1.5043]
    normal: [-0.9974, -0.0604, -0.04]
    stamp: 4453.5
    reprojection_error_px: 0.063
- id: placard_25
  text: '2.402'
  text_confidence: 1.0
  position: [41.0376, 50.666, 1.5041]
  normal: [-0.9982, -0.0542, -0.0247]
  orientation: [0.519687, -0.492219, -0.480204, 0.507002]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5284.2
  last_seen: 5284.2
  observations:
  - text: '2.402'
    confidence: 0.95
    position: [41.0376, 50.666, 1.5041]
    normal: [-0.9982, -0.0542, -0.0247]
    stamp: 5284.2
    reprojection_error_px: 0.137
- id: placard_26
  text: '2.404'
  text_confidence: 1.0
  position: [40.5495, 58.7416, 1.5083]
  normal: [-0.9994, -0.0272, 0.0195]
  orientation: [0.501811, -0.488324, -0.497916, 0.511669]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5380.5
  last_seen: 5380.5
  observations:
  - text: '2.404'
    confidence: 0.96
    position: [40.5495, 58.7416, 1.5083]
    normal: [-0.9994, -0.0272, 0.0195]
    stamp: 5380.5
    reprojection_error_px: 1.241
- id: placard_27
  text: '2.401'
  text_confidence: 1.0
  position: [37.8195, 61.278, 1.5043]
  normal: [0.9948, 0.0824, -0.06]
  orientation: [0.49308, 0.535621, 0.504375, 0.464315]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5396.0
  last_seen: 5396.0
  observations:
  - text: '2.401'
    confidence: 0.75
    position: [37.8195, 61.278, 1.5043]
    normal: [0.9948, 0.0824, -0.06]
    stamp: 5396.0
    reprojection_error_px: 1.212
- id: placard_28
  text: '2.406'
  text_confidence: 1.0
  position: [39.613, 63.7417, 1.5051]
  normal: [0.0464, -0.9958, 0.0793]
  orientation: [0.678318, 0.015807, 0.017113, 0.734399]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5436.3
  last_seen: 5436.3
  observations:
  - text: '2.406'
    confidence: 0.96
    position: [39.613, 63.7417, 1.5051]
    normal: [0.0464, -0.9958, 0.0793]
    stamp: 5436.3
    reprojection_error_px: 1.39
- id: placard_29
  text: '2.404'
  text_confidence: 1.0
  position: [40.8609, 53.6106, 1.5115]
  normal: [-0.9947, 0.0222, -0.1006]
  orientation: [-0.51866, 0.53037, 0.479446, -0.468861]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6137.8
  last_seen: 6137.8
  observations:
  - text: '2.404'
    confidence: 0.96
    position: [40.8609, 53.6106, 1.5115]
    normal: [-0.9947, 0.0222, -0.1006]
    stamp: 6137.8
    reprojection_error_px: 0.411
