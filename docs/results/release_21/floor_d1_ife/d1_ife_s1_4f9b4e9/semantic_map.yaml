format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '6.408'
  text_confidence: 1.0
  position: [48.0882, 12.2027, 1.5018]
  normal: [0.182, -0.9799, -0.0813]
  orientation: [0.732205, 0.06742, 0.062142, 0.674885]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 10.9
  last_seen: 10.9
  observations:
  - text: '6.408'
    confidence: 0.95
    position: [48.0882, 12.2027, 1.5018]
    normal: [0.182, -0.9799, -0.0813]
    stamp: 10.9
    reprojection_error_px: 0.158
- id: placard_1
  text: '6.407'
  text_confidence: 1.0
  position: [48.7272, 9.4805, 1.5022]
  normal: [-0.1788, 0.9839, 0.0062]
  orientation: [-0.063278, 0.702051, 0.706446, -0.063674]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 21.3
  last_seen: 21.3
  observations:
  - text: '6.407'
    confidence: 0.96
    position: [48.7272, 9.4805, 1.5022]
    normal: [-0.1788, 0.9839, 0.0062]
    stamp: 21.3
    reprojection_error_px: 0.204
- id: placard_2
  text: 6.406B
  text_confidence: 1.0
  position: [43.5548, 11.4299, 1.502]
  normal: [0.1688, -0.9855, 0.018]
  orientation: [0.698206, 0.05938, 0.060457, 0.710864]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 234.0
  last_seen: 234.0
  observations:
  - text: 6.406B
    confidence: 0.92
    position: [43.5548, 11.4299, 1.502]
    normal: [0.1688, -0.9855, 0.018]
    stamp: 234.0
    reprojection_error_px: 0.142
- id: placard_3
  text: '6.407'
  text_confidence: 1.0
  position: [43.5103, 8.5473, 1.502]
  normal: [-0.1735, 0.9846, 0.0196]
  orientation: [-0.060966, 0.697479, 0.711295, -0.062173]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 322.5
  last_seen: 322.5
  observations:
  - text: '6.407'
    confidence: 0.96
    position: [43.5103, 8.5473, 1.502]
    normal: [-0.1735, 0.9846, 0.0196]
    stamp: 322.5
    reprojection_error_px: 0.454
- id: placard_4
  text: '6.405'
  text_confidence: 1.0
  position: [36.7184, 7.3339, 1.5008]
  normal: [-0.1655, 0.9861, -0.0135]
  orientation: [-0.059114, 0.709411, 0.699886, -0.05832]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 351.7
  last_seen: 351.7
  observations:
  - text: '6.405'
    confidence: 0.96
    position: [36.7184, 7.3339, 1.5008]
    normal: [-0.1655, 0.9861, -0.0135]
    stamp: 351.7
    reprojection_error_px: 0.095
- id: placard_5
  text: '6.404'
  text_confidence: 1.0
  position: [33.8595, 9.6776, 1.5018]
  normal: [0.1734, -0.9843, 0.034]
  orientation: [0.692353, 0.060503, 0.062595, 0.716288]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 453.8
  last_seen: 453.8
  observations:
  - text: '6.404'
    confidence: 0.96
    position: [33.8595, 9.6776, 1.5018]
    normal: [0.1734, -0.9843, 0.034]
    stamp: 453.8
    reprojection_error_px: 0.355
- id: placard_6
  text: '6.405'
  text_confidence: 1.0
  position: [33.5127, 6.8023, 1.5004]
  normal: [-0.1581, 0.9872, -0.0182]
  orientation: [-0.056607, 0.711258, 0.698439, -0.055587]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 527.4
  last_seen: 527.4
  observations:
  - text: '6.405'
    confidence: 0.96
    position: [33.5127, 6.8023, 1.5004]
    normal: [-0.1581, 0.9872, -0.0182]
    stamp: 527.4
    reprojection_error_px: 0.084
- id: placard_7
  text: '6.409'
  text_confidence: 1.0
  position: [53.297, 10.3394, 1.5006]
  normal: [-0.174, 0.9847, 0.0127]
  orientation: [-0.061364, 0.699926, 0.708855, -0.062146]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 877.5
  last_seen: 877.5
  observations:
  - text: '6.409'
    confidence: 0.96
    position: [53.297, 10.3394, 1.5006]
    normal: [-0.174, 0.9847, 0.0127]
    stamp: 877.5
    reprojection_error_px: 0.264
- id: placard_8
  text: '6.410'
  text_confidence: 1.0
  position: [55.6129, 13.5805, 1.5021]
  normal: [0.1587, -0.9866, -0.0372]
  orientation: [0.717835, 0.057358, 0.055265, 0.691642]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 891.0
  last_seen: 891.0
  observations:
  - text: '6.410'
    confidence: 0.96
    position: [55.6129, 13.5805, 1.5021]
    normal: [0.1587, -0.9866, -0.0372]
    stamp: 891.0
    reprojection_error_px: 0.531
- id: placard_9
  text: 6.301C
  text_confidence: 1.0
  position: [45.6888, 35.7645, 1.5024]
  normal: [0.9851, 0.1718, 0.0038]
  orientation: [0.454154, 0.54021, 0.542285, 0.455899]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1379.2
  last_seen: 1379.2
  observations:
  - text: 6.301C
    confidence: 0.9
    position: [45.6888, 35.7645, 1.5024]
    normal: [0.9851, 0.1718, 0.0038]
    stamp: 1379.2
    reprojection_error_px: 0.61
- id: placard_10
  text: '6.304'
  text_confidence: 1.0
  position: [47.4801, 38.9296, 1.5014]
  normal: [-0.9877, -0.1507, -0.0429]
  orientation: [0.547761, -0.470526, -0.450768, 0.524759]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1660.1
  last_seen: 1660.1
  observations:
  - text: '6.304'
    confidence: 0.96
    position: [47.4801, 38.9296, 1.5014]
    normal: [-0.9877, -0.1507, -0.0429]
    stamp: 1660.1
    reprojection_error_px: 0.263
- id: placard_11
  text: '6.303'
  text_confidence: 1.0
  position: [44.9976, 39.6038, 1.5022]
  normal: [0.9866, 0.162, 0.0205]
  orientation: [0.452993, 0.533429, 0.544479, 0.462377]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1670.0
  last_seen: 1670.0
  observations:
  - text: '6.303'
    confidence: 0.96
    position: [44.9976, 39.6038, 1.5022]
    normal: [0.9866, 0.162, 0.0205]
    stamp: 1670.0
    reprojection_error_px: 0.591
- id: placard_12
  text: '6.306'
  text_confidence: 1.0
  position: [46.3425, 42.3861, 1.5016]
  normal: [0.1964, -0.9794, -0.0473]
  orientation: [0.720111, 0.071496, 0.068187, 0.686789]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1832.3
  last_seen: 1832.3
  observations:
  - text: '6.306'
    confidence: 0.96
    position: [46.3425, 42.3861, 1.5016]
    normal: [0.1964, -0.9794, -0.0473]
    stamp: 1832.3
    reprojection_error_px: 0.336
- id: placard_13
  text: '6.302'
  text_confidence: 1.0
  position: [50.5883, 21.5051, 1.5006]
  normal: [-0.9882, -0.1396, -0.0632]
  orientation: [0.550427, -0.478149, -0.44883, 0.516677]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2016.7
  last_seen: 2016.7
  observations:
  - text: '6.302'
    confidence: 0.95
    position: [50.5883, 21.5051, 1.5006]
    normal: [-0.9882, -0.1396, -0.0632]
    stamp: 2016.7
    reprojection_error_px: 0.451
- id: placard_14
  text: '6.410'
  text_confidence: 1.0
  position: [61.3731, 14.5996, 1.5018]
  normal: [0.1542, -0.9879, 0.0156]
  orientation: [0.699459, 0.054262, 0.055116, 0.710475]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2189.9
  last_seen: 2189.9
  observations:
  - text: '6.410'
    confidence: 0.96
    position: [61.3731, 14.5996, 1.5018]
    normal: [0.1542, -0.9879, 0.0156]
    stamp: 2189.9
    reprojection_error_px: 0.648
- id: placard_15
  text: '6.409'
  text_confidence: 1.0
  position: [62.7532, 11.9954, 1.5026]
  normal: [-0.1711, 0.9853, 0.0034]
  orientation: [-0.0606, 0.703287, 0.705703, -0.060808]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2200.0
  last_seen: 2200.0
  observations:
  - text: '6.409'
    confidence: 0.95
    position: [62.7532, 11.9954, 1.5026]
    normal: [-0.1711, 0.9853, 0.0034]
    stamp: 2200.0
    reprojection_error_px: 0.562
- id: placard_16
  text: '6.411'
  text_confidence: 1.0
  position: [66.8398, 12.723, 1.5026]
  normal: [-0.1716, 0.9849, 0.0232]
  orientation: [-0.060203, 0.696248, 0.712613, -0.061618]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2248.8
  last_seen: 2248.8
  observations:
  - text: '6.411'
    confidence: 0.94
    position: [66.8398, 12.723, 1.5026]
    normal: [-0.1716, 0.9849, 0.0232]
    stamp: 2248.8
    reprojection_error_px: 0.711
- id: placard_17
  text: '6.411'
  text_confidence: 1.0
  position: [68.9066, 13.091, 1.5027]
  normal: [-0.1767, 0.9836, -0.036]
  orientation: [-0.063864, 0.716884, 0.691523, -0.061604]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2260.1
  last_seen: 2260.1
  observations:
  - text: '6.411'
    confidence: 0.96
    position: [68.9066, 13.091, 1.5027]
    normal: [-0.1767, 0.9836, -0.036]
    stamp: 2260.1
    reprojection_error_px: 0.596
- id: placard_18
  text: 6.412C
  text_confidence: 1.0
  position: [67.9265, 15.7337, 1.502]
  normal: [0.174, -0.9845, -0.0213]
  orientation: [0.711853, 0.062421, 0.061108, 0.696875]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2269.4
  last_seen: 2269.4
  observations:
  - text: 6.412C
    confidence: 0.91
    position: [67.9265, 15.7337, 1.502]
    normal: [0.174, -0.9845, -0.0213]
    stamp: 2269.4
    reprojection_error_px: 0.35
