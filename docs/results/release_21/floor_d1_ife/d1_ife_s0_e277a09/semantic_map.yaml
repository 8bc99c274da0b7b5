format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '6.404'
  text_confidence: 1.0
  position: [33.8568, 9.6931, 1.5063]
  normal: [0.1816, -0.9768, 0.1138]
  orientation: [0.662849, 0.061096, 0.068493, 0.743106]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 8.9
  last_seen: 8.9
  observations:
  - text: '6.404'
    confidence: 0.95
    position: [33.8568, 9.6931, 1.5063]
    normal: [0.1816, -0.9768, 0.1138]
    stamp: 8.9
    reprojection_error_px: 0.531
- id: placard_1
  text: '6.405'
  text_confidence: 1.0
  position: [33.5147, 6.7853, 1.5059]
  normal: [-0.1755, 0.9742, 0.1422]
  orientation: [-0.05828, 0.652291, 0.752726, -0.067254]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 19.6
  last_seen: 19.6
  observations:
  - text: '6.405'
    confidence: 0.96
    position: [33.5147, 6.7853, 1.5059]
    normal: [-0.1755, 0.9742, 0.1422]
    stamp: 19.6
    reprojection_error_px: 0.298
- id: placard_2
  text: '6.402'
  text_confidence: 1.0
  position: [29.0833, 8.8444, 1.5055]
  normal: [0.1577, -0.9869, 0.035]
  orientation: [0.69245, 0.054976, 0.056934, 0.717112]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 265.7
  last_seen: 265.7
  observations:
  - text: '6.402'
    confidence: 0.82
    position: [29.0833, 8.8444, 1.5055]
    normal: [0.1577, -0.9869, 0.035]
    stamp: 265.7
    reprojection_error_px: 1.457
- id: placard_3
  text: '6.403'
  text_confidence: 1.0
  position: [26.8675, 5.6137, 1.5025]
  normal: [-0.2191, 0.9747, 0.0434]
  orientation: [-0.076291, 0.68736, 0.717891, -0.079679]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 279.6
  last_seen: 279.6
  observations:
  - text: '6.403'
    confidence: 0.96
    position: [26.8675, 5.6137, 1.5025]
    normal: [-0.2191, 0.9747, 0.0434]
    stamp: 279.6
    reprojection_error_px: 1.281
- id: placard_4
  text: '6.920'
  text_confidence: 1.0
  position: [22.3868, 4.8178, 1.5046]
  normal: [-0.1752, 0.9842, -0.0254]
  orientation: [-0.062984, 0.713255, 0.695364, -0.061404]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 435.9
  last_seen: 435.9
  observations:
  - text: '6.920'
    confidence: 0.52
    position: [22.3868, 4.8178, 1.5046]
    normal: [-0.1752, 0.9842, -0.0254]
    stamp: 435.9
    reprojection_error_px: 0.237
- id: placard_5
  text: 6.406B
  text_confidence: 1.0
  position: [43.5493, 11.4449, 1.5067]
  normal: [0.1929, -0.9734, 0.1236]
  orientation: [0.6588, 0.064637, 0.073188, 0.745955]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1178.4
  last_seen: 1178.4
  observations:
  - text: 6.406B
    confidence: 0.91
    position: [43.5493, 11.4449, 1.5067]
    normal: [0.1929, -0.9734, 0.1236]
    stamp: 1178.4
    reprojection_error_px: 0.207
- id: placard_6
  text: '6.404'
  text_confidence: 1.0
  position: [43.5141, 8.5296, 1.5052]
  normal: [-0.1782, 0.9807, 0.081]
  orientation: [-0.060828, 0.675147, 0.732205, -0.065968]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1205.4
  last_seen: 1205.4
  observations:
  - text: '6.404'
    confidence: 0.87
    position: [43.5141, 8.5296, 1.5052]
    normal: [-0.1782, 0.9807, 0.081]
    stamp: 1205.4
    reprojection_error_px: 0.928
- id: placard_7
  text: '5.408'
  text_confidence: 1.0
  position: [48.0849, 12.2185, 1.5054]
  normal: [0.1564, -0.9837, 0.0889]
  orientation: [0.672859, 0.053157, 0.058111, 0.735567]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1305.5
  last_seen: 1305.5
  observations:
  - text: '5.408'
    confidence: 0.57
    position: [48.0849, 12.2185, 1.5054]
    normal: [0.1564, -0.9837, 0.0889]
    stamp: 1305.5
    reprojection_error_px: 0.808
- id: placard_8
  text: '6.407'
  text_confidence: 1.0
  position: [48.728, 9.4659, 1.5067]
  normal: [-0.1532, 0.9778, 0.1429]
  orientation: [-0.050828, 0.652648, 0.753672, -0.058696]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1315.0
  last_seen: 1315.0
  observations:
  - text: '6.407'
    confidence: 0.96
    position: [48.728, 9.4659, 1.5067]
    normal: [-0.1532, 0.9778, 0.1429]
    stamp: 1315.0
    reprojection_error_px: 0.237
- id: placard_9
  text: '6.410'
  text_confidence: 1.0
  position: [55.6088, 13.5937, 1.5059]
  normal: [0.2016, -0.979, 0.0304]
  orientation: [0.692688, 0.070574, 0.072753, 0.714079]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1616.0
  last_seen: 1616.0
  observations:
  - text: '6.410'
    confidence: 0.74
    position: [55.6088, 13.5937, 1.5059]
    normal: [0.2016, -0.979, 0.0304]
    stamp: 1616.0
    reprojection_error_px: 1.722
- id: placard_10
  text: '6.405'
  text_confidence: 1.0
  position: [53.3409, 10.3203, 1.5102]
  normal: [0.0208, 0.998, -0.0598]
  orientation: [0.007579, 0.727917, 0.685586, 0.007138]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1687.3
  last_seen: 1687.3
  observations:
  - text: '6.405'
    confidence: 0.37
    position: [53.3409, 10.3203, 1.5102]
    normal: [0.0208, 0.998, -0.0598]
    stamp: 1687.3
    reprojection_error_px: 1.056
- id: placard_11
  text: '6.410'
  text_confidence: 1.0
  position: [61.3695, 14.6149, 1.5059]
  normal: [0.1909, -0.981, 0.0357]
  orientation: [0.691181, 0.066635, 0.069054, 0.716282]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1803.9
  last_seen: 1803.9
  observations:
  - text: '6.410'
    confidence: 0.94
    position: [61.3695, 14.6149, 1.5059]
    normal: [0.1909, -0.981, 0.0357]
    stamp: 1803.9
    reprojection_error_px: 1.577
- id: placard_12
  text: 6.301C
  text_confidence: 1.0
  position: [45.68, 35.7597, 1.5052]
  normal: [0.9646, 0.2383, 0.1126]
  orientation: [0.410651, 0.524447, 0.587259, 0.459834]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2318.7
  last_seen: 2318.7
  observations:
  - text: 6.301C
    confidence: 0.91
    position: [45.68, 35.7597, 1.5052]
    normal: [0.9646, 0.2383, 0.1126]
    stamp: 2318.7
    reprojection_error_px: 0.84
- id: placard_13
  text: '6.303'
  text_confidence: 1.0
  position: [44.9839, 39.6016, 1.5046]
  normal: [0.9841, 0.1746, -0.031]
  orientation: [0.461211, 0.550262, 0.533456, 0.447125]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2780.9
  last_seen: 2780.9
  observations:
  - text: '6.303'
    confidence: 0.95
    position: [44.9839, 39.6016, 1.5046]
    normal: [0.9841, 0.1746, -0.031]
    stamp: 2780.9
    reprojection_error_px: 0.233
- id: placard_14
  text: '6.304'
  text_confidence: 1.0
  position: [47.494, 38.9324, 1.5046]
  normal: [-0.9847, -0.1719, -0.027]
  orientation: [0.548541, -0.461076, -0.448801, 0.533938]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2791.2
  last_seen: 2791.2
  observations:
  - text: '6.304'
    confidence: 0.96
    position: [47.494, 38.9324, 1.5046]
    normal: [-0.9847, -0.1719, -0.027]
    stamp: 2791.2
    reprojection_error_px: 0.297
- id: placard_15
  text: '6.306'
  text_confidence: 1.0
  position: [46.3408, 42.3853, 1.5005]
  normal: [0.158, -0.9869, 0.032]
  orientation: [0.693507, 0.055176, 0.056971, 0.716071]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2841.4
  last_seen: 2841.4
  observations:
  - text: '6.306'
    confidence: 0.96
    position: [46.3408, 42.3853, 1.5005]
    normal: [0.158, -0.9869, 0.032]
    stamp: 2841.4
    reprojection_error_px: 0.371
- id: placard_16
  text: 6.412C
  text_confidence: 1.0
  position: [67.923, 15.7473, 1.5056]
  normal: [0.19, -0.9812, 0.0327]
  orientation: [0.692284, 0.0664, 0.068606, 0.715281]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3373.5
  last_seen: 3373.5
  observations:
  - text: 6.412C
    confidence: 0.84
    position: [67.923, 15.7473, 1.5056]
    normal: [0.19, -0.9812, 0.0327]
    stamp: 3373.5
    reprojection_error_px: 1.443
