format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '1.405'
  text_confidence: 1.0
  position: [36.0467, 5.9402, 1.5044]
  normal: [-0.2066, 0.9783, -0.0143]
  orientation: [-0.073979, 0.708285, 0.698241, -0.07293]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 9.0
  last_seen: 9.0
  observations:
  - text: '1.405'
    confidence: 0.8
    position: [36.0467, 5.9402, 1.5044]
    normal: [-0.2066, 0.9783, -0.0143]
    stamp: 9.0
    reprojection_error_px: 1.388
- id: placard_1
  text: '1.406'
  text_confidence: 1.0
  position: [34.1826, 8.1438, 1.5069]
  normal: [0.1999, -0.9696, 0.141]
  orientation: [0.651991, 0.066522, 0.076665, 0.751402]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 22.7
  last_seen: 22.7
  observations:
  - text: '1.406'
    confidence: 0.96
    position: [34.1826, 8.1438, 1.5069]
    normal: [0.1999, -0.9696, 0.141]
    stamp: 22.7
    reprojection_error_px: 0.252
- id: placard_2
  text: '1.404'
  text_confidence: 1.0
  position: [31.7782, 7.6737, 1.5038]
  normal: [0.1745, -0.9807, -0.0876]
  orientation: [0.73456, 0.064855, 0.059404, 0.67282]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 35.1
  last_seen: 35.1
  observations:
  - text: '1.404'
    confidence: 0.96
    position: [31.7782, 7.6737, 1.5038]
    normal: [0.1745, -0.9807, -0.0876]
    stamp: 35.1
    reprojection_error_px: 0.284
- id: placard_3
  text: '1.408'
  text_confidence: 1.0
  position: [40.3583, 9.382, 1.5058]
  normal: [0.2164, -0.9757, 0.0347]
  orientation: [0.690582, 0.075661, 0.078337, 0.715007]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 196.3
  last_seen: 196.3
  observations:
  - text: '1.408'
    confidence: 0.91
    position: [40.3583, 9.382, 1.5058]
    normal: [0.2164, -0.9757, 0.0347]
    stamp: 196.3
    reprojection_error_px: 1.364
- id: placard_4
  text: 1.407A
  text_confidence: 1.0
  position: [40.8524, 6.8931, 1.5047]
  normal: [-0.1954, 0.9801, -0.0355]
  orientation: [-0.070673, 0.716069, 0.691085, -0.068207]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 222.4
  last_seen: 222.4
  observations:
  - text: 1.407A
    confidence: 0.91
    position: [40.8524, 6.8931, 1.5047]
    normal: [-0.1954, 0.9801, -0.0355]
    stamp: 222.4
    reprojection_error_px: 0.688
- id: placard_5
  text: '1.410'
  text_confidence: 1.0
  position: [47.1384, 10.6744, 1.5067]
  normal: [0.1885, -0.9718, 0.1416]
  orientation: [0.652145, 0.06266, 0.072258, 0.752037]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 286.3
  last_seen: 286.3
  observations:
  - text: '1.410'
    confidence: 0.96
    position: [47.1384, 10.6744, 1.5067]
    normal: [0.1885, -0.9718, 0.1416]
    stamp: 286.3
    reprojection_error_px: 0.241
- id: placard_6
  text: '1.409'
  text_confidence: 1.0
  position: [44.2474, 7.5587, 1.5062]
  normal: [-0.2682, 0.9613, 0.0627]
  orientation: [-0.09285, 0.678249, 0.722207, -0.098868]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 430.6
  last_seen: 430.6
  observations:
  - text: '1.409'
    confidence: 0.95
    position: [44.2474, 7.5587, 1.5062]
    normal: [-0.2682, 0.9613, 0.0627]
    stamp: 430.6
    reprojection_error_px: 0.102
- id: placard_7
  text: '1.411'
  text_confidence: 1.0
  position: [52.3209, 9.2173, 1.506]
  normal: [-0.1867, 0.9815, -0.0414]
  orientation: [-0.067716, 0.718406, 0.689265, -0.064969]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 645.1
  last_seen: 645.1
  observations:
  - text: '1.411'
    confidence: 0.94
    position: [52.3209, 9.2173, 1.506]
    normal: [-0.1867, 0.9815, -0.0414]
    stamp: 645.1
    reprojection_error_px: 0.13
- id: placard_8
  text: '1.409'
  text_confidence: 1.0
  position: [50.7106, 8.8552, 1.5051]
  normal: [-0.1954, 0.9805, 0.0215]
  orientation: [-0.068701, 0.696071, 0.711223, -0.070196]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 655.8
  last_seen: 655.8
  observations:
  - text: '1.409'
    confidence: 0.96
    position: [50.7106, 8.8552, 1.5051]
    normal: [-0.1954, 0.9805, 0.0215]
    stamp: 655.8
    reprojection_error_px: 0.071
- id: placard_9
  text: 1.412A
  text_confidence: 1.0
  position: [56.4374, 12.5852, 1.5093]
  normal: [0.2433, -0.9628, 0.1173]
  orientation: [0.659242, 0.082019, 0.092281, 0.741726]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 757.2
  last_seen: 757.2
  observations:
  - text: 1.412A
    confidence: 0.91
    position: [56.4374, 12.5852, 1.5093]
    normal: [0.2433, -0.9628, 0.1173]
    stamp: 757.2
    reprojection_error_px: 0.194
- id: placard_10
  text: 1.412A
  text_confidence: 1.0
  position: [61.6056, 13.5464, 1.5065]
  normal: [0.1886, -0.9719, 0.1409]
  orientation: [0.652412, 0.062715, 0.072269, 0.7518]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1338.8
  last_seen: 1338.8
  observations:
  - text: 1.412A
    confidence: 0.9
    position: [61.6056, 13.5464, 1.5065]
    normal: [0.1886, -0.9719, 0.1409]
    stamp: 1338.8
    reprojection_error_px: 0.249
- id: placard_11
  text: 1.414C
  text_confidence: 1.0
  position: [66.468, 14.4717, 1.5042]
  normal: [0.1854, -0.9782, -0.0935]
  orientation: [0.736187, 0.069167, 0.062975, 0.670282]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1421.2
  last_seen: 1421.2
  observations:
  - text: 1.414C
    confidence: 0.89
    position: [66.468, 14.4717, 1.5042]
    normal: [0.1854, -0.9782, -0.0935]
    stamp: 1421.2
    reprojection_error_px: 0.268
- id: placard_12
  text: '1.416'
  text_confidence: 1.0
  position: [75.2763, 16.3226, 1.5064]
  normal: [0.203, -0.9712, 0.1248]
  orientation: [0.657991, 0.068048, 0.077147, 0.745966]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1819.9
  last_seen: 1819.9
  observations:
  - text: '1.416'
    confidence: 0.95
    position: [75.2763, 16.3226, 1.5064]
    normal: [0.203, -0.9712, 0.1248]
    stamp: 1819.9
    reprojection_error_px: 0.209
- id: placard_13
  text: 1.413B
  text_confidence: 1.0
  position: [75.5289, 13.7674, 1.5066]
  normal: [-0.1996, 0.9692, 0.1444]
  orientation: [-0.066301, 0.650698, 0.75254, -0.076678]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1828.2
  last_seen: 1828.2
  observations:
  - text: 1.413B
    confidence: 0.91
    position: [75.5289, 13.7674, 1.5066]
    normal: [-0.1996, 0.9692, 0.1444]
    stamp: 1828.2
    reprojection_error_px: 0.221
- id: placard_14
  text: '1.418'
  text_confidence: 1.0
  position: [79.3958, 17.1334, 1.5048]
  normal: [0.1919, -0.9807, 0.0371]
  orientation: [0.690645, 0.066952, 0.06948, 0.716728]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1879.4
  last_seen: 1879.4
  observations:
  - text: '1.418'
    confidence: 0.96
    position: [79.3958, 17.1334, 1.5048]
    normal: [0.1919, -0.9807, 0.0371]
    stamp: 1879.4
    reprojection_error_px: 0.913
- id: placard_15
  text: '1.418'
  text_confidence: 1.0
  position: [86.4667, 18.4915, 1.5062]
  normal: [0.1468, -0.9846, 0.095]
  orientation: [0.67085, 0.049719, 0.054689, 0.737901]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2273.5
  last_seen: 2273.5
  observations:
  - text: '1.418'
    confidence: 0.8
    position: [86.4667, 18.4915, 1.5062]
    normal: [0.1468, -0.9846, 0.095]
    stamp: 2273.5
    reprojection_error_px: 1.921
- id: placard_16
  text: '1.420'
  text_confidence: 1.0
  position: [90.1993, 19.2871, 1.5055]
  normal: [0.1036, -0.9925, 0.0643]
  orientation: [0.683085, 0.035544, 0.037906, 0.728488]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2287.5
  last_seen: 2287.5
  observations:
  - text: '1.420'
    confidence: 0.96
    position: [90.1993, 19.2871, 1.5055]
    normal: [0.1036, -0.9925, 0.0643]
    stamp: 2287.5
    reprojection_error_px: 0.033
- id: placard_17
  text: '1.422'
  text_confidence: 1.0
  position: [92.686, 19.7748, 1.5056]
  normal: [0.182, -0.9819, 0.0526]
  orientation: [0.685376, 0.062967, 0.066371, 0.722419]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2300.3
  last_seen: 2300.3
  observations:
  - text: '1.422'
    confidence: 0.84
    position: [92.686, 19.7748, 1.5056]
    normal: [0.182, -0.9819, 0.0526]
    stamp: 2300.3
    reprojection_error_px: 1.527
- id: placard_18
  text: '1.417'
  text_confidence: 1.0
  position: [96.3635, 17.9017, 1.5111]
  normal: [-0.1285, 0.989, 0.0727]
  orientation: [-0.043941, 0.679486, 0.730845, -0.047262]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2315.2
  last_seen: 2315.2
  observations:
  - text: '1.417'
    confidence: 0.96
    position: [96.3635, 17.9017, 1.5111]
    normal: [-0.1285, 0.989, 0.0727]
    stamp: 2315.2
    reprojection_error_px: 0.749
- id: placard_19
  text: '1.415'
  text_confidence: 1.0
  position: [91.0723, 16.8717, 1.5043]
  normal: [-0.1835, 0.9828, -0.0225]
  orientation: [-0.065906, 0.711975, 0.696129, -0.064439]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2409.8
  last_seen: 2409.8
  observations:
  - text: '1.415'
    confidence: 0.83
    position: [91.0723, 16.8717, 1.5043]
    normal: [-0.1835, 0.9828, -0.0225]
    stamp: 2409.8
    reprojection_error_px: 1.119
- id: placard_20
  text: '1.402'
  text_confidence: 1.0
  position: [27.8559, 6.9018, 1.5053]
  normal: [0.1905, -0.9807, 0.045]
  orientation: [0.687827, 0.066182, 0.069233, 0.719528]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3520.0
  last_seen: 3520.0
  observations:
  - text: '1.402'
    confidence: 0.96
    position: [27.8559, 6.9018, 1.5053]
    normal: [0.1905, -0.9807, 0.045]
    stamp: 3520.0
    reprojection_error_px: 0.815
- id: placard_21
  text: 1.403B
  text_confidence: 1.0
  position: [27.0235, 4.1473, 1.5063]
  normal: [-0.1967, 0.9729, 0.1216]
  orientation: [-0.065994, 0.65942, 0.74515, -0.074574]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3530.6
  last_seen: 3530.6
  observations:
  - text: 1.403B
    confidence: 0.89
    position: [27.0235, 4.1473, 1.5063]
    normal: [-0.1967, 0.9729, 0.1216]
    stamp: 3530.6
    reprojection_error_px: 0.364
- id: placard_22
  text: 1.403B
  text_confidence: 1.0
  position: [22.2182, 3.1925, 1.5067]
  normal: [-0.2029, 0.9699, 0.135]
  orientation: [-0.06768, 0.654156, 0.749326, -0.077526]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3720.0
  last_seen: 3720.0
  observations:
  - text: 1.403B
    confidence: 0.92
    position: [22.2182, 3.1925, 1.5067]
    normal: [-0.2029, 0.9699, 0.135]
    stamp: 3720.0
    reprojection_error_px: 0.217
- id: placard_23
  text: 1.401B
  text_confidence: 1.0
  position: [18.6388, 2.4685, 1.5054]
  normal: [-0.2041, 0.9761, 0.0743]
  orientation: [-0.069996, 0.67672, 0.729016, -0.075406]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3735.9
  last_seen: 3735.9
  observations:
  - text: 1.401B
    confidence: 0.91
    position: [18.6388, 2.4685, 1.5054]
    normal: [-0.2041, 0.9761, 0.0743]
    stamp: 3735.9
    reprojection_error_px: 1.274
- id: placard_24
  text: '1.424'
  text_confidence: 1.0
  position: [15.5077, 3.8171, 1.5042]
  normal: [0.9819, 0.179, -0.0617]
  orientation: [0.466716, 0.559478, 0.525971, 0.438765]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3805.1
  last_seen: 3805.1
  observations:
  - text: '1.424'
    confidence: 0.95
    position: [15.5077, 3.8171, 1.5042]
    normal: [0.9819, 0.179, -0.0617]
    stamp: 3805.1
    reprojection_error_px: 0.138
- id: placard_25
  text: 1.501B
  text_confidence: 1.0
  position: [14.7593, 8.8185, 1.5058]
  normal: [0.9762, 0.2058, 0.0681]
  orientation: [0.430015, 0.530117, 0.567551, 0.46038]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3920.9
  last_seen: 3920.9
  observations:
  - text: 1.501B
    confidence: 0.91
    position: [14.7593, 8.8185, 1.5058]
    normal: [0.9762, 0.2058, 0.0681]
    stamp: 3920.9
    reprojection_error_px: 1.433
- id: placard_26
  text: 1.502B
  text_confidence: 1.0
  position: [15.6154, 15.0036, 1.5064]
  normal: [-0.9718, -0.1872, 0.1436]
  orientation: [0.504564, -0.416658, -0.481491, 0.583076]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4045.8
  last_seen: 4045.8
  observations:
  - text: 1.502B
    confidence: 0.91
    position: [15.6154, 15.0036, 1.5064]
    normal: [-0.9718, -0.1872, 0.1436]
    stamp: 4045.8
    reprojection_error_px: 0.291
- id: placard_27
  text: 1.501B
  text_confidence: 1.0
  position: [13.7036, 14.4192, 1.505]
  normal: [0.981, 0.194, 0.0069]
  orientation: [0.447335, 0.544464, 0.548234, 0.450433]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4165.5
  last_seen: 4165.5
  observations:
  - text: 1.501B
    confidence: 0.92
    position: [13.7036, 14.4192, 1.505]
    normal: [0.981, 0.194, 0.0069]
    stamp: 4165.5
    reprojection_error_px: 0.636
- id: placard_28
  text: '1.503'
  text_confidence: 1.0
  position: [12.3, 21.2238, 1.5063]
  normal: [0.9739, 0.2065, 0.0947]
  orientation: [0.423528, 0.522758, 0.574845, 0.465727]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4357.8
  last_seen: 4357.8
  observations:
  - text: '1.503'
    confidence: 0.95
    position: [12.3, 21.2238, 1.5063]
    normal: [0.9739, 0.2065, 0.0947]
    stamp: 4357.8
    reprojection_error_px: 0.94
- id: placard_29
  text: '1.505'
  text_confidence: 1.0
  position: [10.0529, 32.912, 1.5058]
  normal: [0.9805, 0.1834, -0.0709]
  orientation: [0.467438, 0.562971, 0.524392, 0.435406]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4753.0
  last_seen: 4753.0
  observations:
  - text: '1.505'
    confidence: 0.94
    position: [10.0529, 32.912, 1.5058]
    normal: [0.9805, 0.1834, -0.0709]
    stamp: 4753.0
    reprojection_error_px: 0.432
- id: placard_30
  text: '1.504'
  text_confidence: 1.0
  position: [11.8849, 33.735, 1.5051]
  normal: [-0.9822, -0.1787, 0.0578]
  orientation: [0.526992, -0.439753, -0.465946, 0.558382]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4761.7
  last_seen: 4761.7
  observations:
  - text: '1.504'
    confidence: 0.96
    position: [11.8849, 33.735, 1.5051]
    normal: [-0.9822, -0.1787, 0.0578]
    stamp: 4761.7
    reprojection_error_px: 1.23
- id: placard_31
  text: '1.504'
  text_confidence: 1.0
  position: [10.8639, 38.9865, 1.5058]
  normal: [-0.9805, -0.1803, 0.0781]
  orientation: [0.521696, -0.4345, -0.469863, 0.564155]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4814.8
  last_seen: 4814.8
  observations:
  - text: '1.504'
    confidence: 0.96
    position: [10.8639, 38.9865, 1.5058]
    normal: [-0.9805, -0.1803, 0.0781]
    stamp: 4814.8
    reprojection_error_px: 1.217
- id: placard_32
  text: '1.507'
  text_confidence: 1.0
  position: [7.6455, 44.6695, 1.5065]
  normal: [0.971, 0.1947, 0.1388]
  orientation: [0.415893, 0.507569, 0.583677, 0.478254]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5358.1
  last_seen: 5358.1
  observations:
  - text: '1.507'
    confidence: 0.93
    position: [7.6455, 44.6695, 1.5065]
    normal: [0.971, 0.1947, 0.1388]
    stamp: 5358.1
    reprojection_error_px: 0.346
- id: placard_33
  text: '1.507'
  text_confidence: 1.0
  position: [6.1924, 51.977, 1.5043]
  normal: [0.9815, 0.1912, 0.0133]
  orientation: [0.446663, 0.542057, 0.549333, 0.452659]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5549.9
  last_seen: 5549.9
  observations:
  - text: '1.507'
    confidence: 0.71
    position: [6.1924, 51.977, 1.5043]
    normal: [0.9815, 0.1912, 0.0133]
    stamp: 5549.9
    reprojection_error_px: 1.214
- id: placard_34
  text: '1.509'
  text_confidence: 1.0
  position: [5.4089, 55.9475, 1.5039]
  normal: [0.983, 0.1828, -0.0152]
  orientation: [0.455411, 0.547902, 0.539641, 0.448544]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5593.3
  last_seen: 5593.3
  observations:
  - text: '1.509'
    confidence: 0.95
    position: [5.4089, 55.9475, 1.5039]
    normal: [0.983, 0.1828, -0.0152]
    stamp: 5593.3
    reprojection_error_px: 0.739
- id: placard_35
  text: '1.511'
  text_confidence: 1.0
  position: [4.701, 59.4796, 1.5041]
  normal: [0.9761, 0.2036, -0.0761]
  orientation: [0.462684, 0.569175, 0.527404, 0.428728]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5686.9
  last_seen: 5686.9
  observations:
  - text: '1.511'
    confidence: 0.95
    position: [4.701, 59.4796, 1.5041]
    normal: [0.9761, 0.2036, -0.0761]
    stamp: 5686.9
    reprojection_error_px: 0.493
- id: placard_36
  text: '1.508'
  text_confidence: 1.0
  position: [5.3338, 64.8756, 1.5046]
  normal: [0.1877, -0.9821, 0.0181]
  orientation: [0.697547, 0.066059, 0.067267, 0.710309]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5809.0
  last_seen: 5809.0
  observations:
  - text: '1.508'
    confidence: 0.96
    position: [5.3338, 64.8756, 1.5046]
    normal: [0.1877, -0.9821, 0.0181]
    stamp: 5809.0
    reprojection_error_px: 0.068
- id: placard_37
  text: '1.506'
  text_confidence: 1.0
  position: [6.2275, 62.2286, 1.5046]
  normal: [-0.9786, -0.2037, -0.0287]
  orientation: [0.55641, -0.452503, -0.439697, 0.540663]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5823.6
  last_seen: 5823.6
  observations:
  - text: '1.506'
    confidence: 0.96
    position: [6.2275, 62.2286, 1.5046]
    normal: [-0.9786, -0.2037, -0.0287]
    stamp: 5823.6
    reprojection_error_px: 0.804
- id: placard_38
  text: '1.511'
  text_confidence: 1.0
  position: [4.1497, 62.223, 1.5049]
  normal: [0.9809, 0.1946, -0.0005]
  orientation: [0.448846, 0.546614, 0.546341, 0.448622]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5889.9
  last_seen: 5889.9
  observations:
  - text: '1.511'
    confidence: 0.95
    position: [4.1497, 62.223, 1.5049]
    normal: [0.9809, 0.1946, -0.0005]
    stamp: 5889.9
    reprojection_error_px: 0.458
