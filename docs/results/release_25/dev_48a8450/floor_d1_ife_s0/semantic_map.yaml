format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '6.404'
  text_confidence: 1.0
  position: [33.8607, 9.6714, 1.5003]
  normal: [0.1762, -0.9844, 0.0]
  orientation: [0.704335, 0.062549, 0.062549, 0.704335]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 19.0
  last_seen: 19.0
  observations:
  - text: '6.404'
    confidence: 0.96
    position: [33.8607, 9.6714, 1.5003]
    normal: [0.1762, -0.9844, 0.0]
    stamp: 19.0
    reprojection_error_px: 0.27
- id: placard_1
  text: '6.405'
  text_confidence: 1.0
  position: [36.7163, 7.3391, 1.4997]
  normal: [-0.1757, 0.9844, 0.0]
  orientation: [-0.062361, 0.704352, 0.704352, -0.062361]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 31.7
  last_seen: 31.7
  observations:
  - text: '6.405'
    confidence: 0.96
    position: [36.7163, 7.3391, 1.4997]
    normal: [-0.1757, 0.9844, 0.0]
    stamp: 31.7
    reprojection_error_px: 1.168
- id: placard_2
  text: '6.402'
  text_confidence: 1.0
  position: [29.0864, 8.8218, 1.4988]
  normal: [0.1783, -0.984, 0.0]
  orientation: [0.704268, 0.063302, 0.063302, 0.704268]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 161.3
  last_seen: 161.3
  observations:
  - text: '6.402'
    confidence: 0.96
    position: [29.0864, 8.8218, 1.4988]
    normal: [0.1783, -0.984, 0.0]
    stamp: 161.3
    reprojection_error_px: 0.841
- id: placard_3
  text: '6.403'
  text_confidence: 1.0
  position: [26.8653, 5.6262, 1.4986]
  normal: [-0.1751, 0.9846, 0.0]
  orientation: [-0.062131, 0.704372, 0.704372, -0.062131]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 175.7
  last_seen: 175.7
  observations:
  - text: '6.403'
    confidence: 0.96
    position: [26.8653, 5.6262, 1.4986]
    normal: [-0.1751, 0.9846, 0.0]
    stamp: 175.7
    reprojection_error_px: 0.063
- id: placard_4
  text: '6.403'
  text_confidence: 1.0
  position: [22.3827, 4.8389, 1.5002]
  normal: [-0.1768, 0.9843, 0.0]
  orientation: [-0.062739, 0.704318, 0.704318, -0.062739]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 363.4
  last_seen: 363.4
  observations:
  - text: '6.403'
    confidence: 0.95
    position: [22.3827, 4.8389, 1.5002]
    normal: [-0.1768, 0.9843, 0.0]
    stamp: 363.4
    reprojection_error_px: 0.257
- id: placard_5
  text: '6.401'
  text_confidence: 1.0
  position: [13.2898, 3.1399, 1.5003]
  normal: [-0.1772, 0.9842, 0.0]
  orientation: [-0.062894, 0.704304, 0.704304, -0.062894]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 590.2
  last_seen: 590.2
  observations:
  - text: '6.401'
    confidence: 0.96
    position: [13.2898, 3.1399, 1.5003]
    normal: [-0.1772, 0.9842, 0.0]
    stamp: 590.2
    reprojection_error_px: 0.248
- id: placard_6
  text: '6.420'
  text_confidence: 1.0
  position: [11.0533, 4.8272, 1.4995]
  normal: [0.9843, 0.1764, 0.0]
  orientation: [0.453766, 0.542306, 0.542306, 0.453766]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 701.6
  last_seen: 701.6
  observations:
  - text: '6.420'
    confidence: 0.96
    position: [11.0533, 4.8272, 1.4995]
    normal: [0.9843, 0.1764, 0.0]
    stamp: 701.6
    reprojection_error_px: 1.342
- id: placard_7
  text: '6.201'
  text_confidence: 1.0
  position: [16.9962, 24.1771, 1.4988]
  normal: [0.9847, 0.1741, 0.0]
  orientation: [0.45439, 0.541784, 0.541784, 0.45439]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1084.3
  last_seen: 1084.3
  observations:
  - text: '6.201'
    confidence: 0.95
    position: [16.9962, 24.1771, 1.4988]
    normal: [0.9847, 0.1741, 0.0]
    stamp: 1084.3
    reprojection_error_px: 0.698
- id: placard_8
  text: '6.202'
  text_confidence: 1.0
  position: [18.7721, 29.5738, 1.4988]
  normal: [-0.9842, -0.1772, 0.0]
  orientation: [0.542492, -0.453544, -0.453544, 0.542492]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1101.5
  last_seen: 1101.5
  observations:
  - text: '6.202'
    confidence: 0.96
    position: [18.7721, 29.5738, 1.4988]
    normal: [-0.9842, -0.1772, 0.0]
    stamp: 1101.5
    reprojection_error_px: 0.143
- id: placard_9
  text: '6.202'
  text_confidence: 1.0
  position: [19.3311, 26.423, 1.4996]
  normal: [-0.9842, -0.1769, 0.0]
  orientation: [0.542416, -0.453635, -0.453635, 0.542416]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1339.4
  last_seen: 1339.4
  observations:
  - text: '6.202'
    confidence: 0.96
    position: [19.3311, 26.423, 1.4996]
    normal: [-0.9842, -0.1769, 0.0]
    stamp: 1339.4
    reprojection_error_px: 1.427
- id: placard_10
  text: '6.405'
  text_confidence: 1.0
  position: [33.5111, 6.8059, 1.5002]
  normal: [-0.1747, 0.9846, 0.0]
  orientation: [-0.062014, 0.704382, 0.704382, -0.062014]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1767.7
  last_seen: 1767.7
  observations:
  - text: '6.405'
    confidence: 0.96
    position: [33.5111, 6.8059, 1.5002]
    normal: [-0.1747, 0.9846, 0.0]
    stamp: 1767.7
    reprojection_error_px: 0.31
- id: placard_11
  text: '6.407'
  text_confidence: 1.0
  position: [43.5084, 8.5551, 1.5]
  normal: [-0.1756, 0.9845, 0.0]
  orientation: [-0.062337, 0.704354, 0.704354, -0.062337]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1927.4
  last_seen: 1927.4
  observations:
  - text: '6.407'
    confidence: 0.96
    position: [43.5084, 8.5551, 1.5]
    normal: [-0.1756, 0.9845, 0.0]
    stamp: 1927.4
    reprojection_error_px: 0.724
- id: placard_12
  text: 6.406B
  text_confidence: 1.0
  position: [43.5548, 11.4222, 1.5]
  normal: [0.1767, -0.9843, 0.0]
  orientation: [0.704321, 0.062707, 0.062707, 0.704321]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1937.2
  last_seen: 1937.2
  observations:
  - text: 6.406B
    confidence: 0.92
    position: [43.5548, 11.4222, 1.5]
    normal: [0.1767, -0.9843, 0.0]
    stamp: 1937.2
    reprojection_error_px: 0.499
- id: placard_13
  text: '6.407'
  text_confidence: 1.0
  position: [48.7254, 9.4892, 1.4999]
  normal: [-0.1768, 0.9842, 0.0]
  orientation: [-0.062773, 0.704315, 0.704315, -0.062773]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2108.9
  last_seen: 2108.9
  observations:
  - text: '6.407'
    confidence: 0.96
    position: [48.7254, 9.4892, 1.4999]
    normal: [-0.1768, 0.9842, 0.0]
    stamp: 2108.9
    reprojection_error_px: 0.837
- id: placard_14
  text: '6.408'
  text_confidence: 1.0
  position: [48.0898, 12.1935, 1.4987]
  normal: [0.1766, -0.9843, 0.0]
  orientation: [0.704323, 0.062685, 0.062685, 0.704323]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2153.2
  last_seen: 2153.2
  observations:
  - text: '6.408'
    confidence: 0.96
    position: [48.0898, 12.1935, 1.4987]
    normal: [0.1766, -0.9843, 0.0]
    stamp: 2153.2
    reprojection_error_px: 0.416
- id: placard_15
  text: '6.409'
  text_confidence: 1.0
  position: [53.2964, 10.3431, 1.5003]
  normal: [-0.1767, 0.9843, 0.0]
  orientation: [-0.062724, 0.704319, 0.704319, -0.062724]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2252.0
  last_seen: 2252.0
  observations:
  - text: '6.409'
    confidence: 0.96
    position: [53.2964, 10.3431, 1.5003]
    normal: [-0.1767, 0.9843, 0.0]
    stamp: 2252.0
    reprojection_error_px: 0.238
- id: placard_16
  text: '6.410'
  text_confidence: 1.0
  position: [55.6147, 13.5713, 1.4988]
  normal: [0.1772, -0.9842, 0.0]
  orientation: [0.704304, 0.062898, 0.062898, 0.704304]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2300.1
  last_seen: 2300.1
  observations:
  - text: '6.410'
    confidence: 0.95
    position: [55.6147, 13.5713, 1.4988]
    normal: [0.1772, -0.9842, 0.0]
    stamp: 2300.1
    reprojection_error_px: 0.198
- id: placard_17
  text: '6.302'
  text_confidence: 1.0
  position: [50.5822, 21.5034, 1.4987]
  normal: [-0.9844, -0.1761, 0.0]
  orientation: [0.542231, -0.453856, -0.453856, 0.542231]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2465.5
  last_seen: 2465.5
  observations:
  - text: '6.302'
    confidence: 0.89
    position: [50.5822, 21.5034, 1.4987]
    normal: [-0.9844, -0.1761, 0.0]
    stamp: 2465.5
    reprojection_error_px: 1.261
- id: placard_18
  text: '6.410'
  text_confidence: 1.0
  position: [61.375, 14.5923, 1.4996]
  normal: [0.1756, -0.9845, 0.0]
  orientation: [0.704353, 0.06234, 0.06234, 0.704353]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2593.2
  last_seen: 2593.2
  observations:
  - text: '6.410'
    confidence: 0.96
    position: [61.375, 14.5923, 1.4996]
    normal: [0.1756, -0.9845, 0.0]
    stamp: 2593.2
    reprojection_error_px: 1.338
- id: placard_19
  text: '6.409'
  text_confidence: 1.0
  position: [62.7521, 12.0055, 1.5001]
  normal: [-0.1749, 0.9846, 0.0]
  orientation: [-0.062071, 0.704377, 0.704377, -0.062071]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2620.6
  last_seen: 2620.6
  observations:
  - text: '6.409'
    confidence: 0.96
    position: [62.7521, 12.0055, 1.5001]
    normal: [-0.1749, 0.9846, 0.0]
    stamp: 2620.6
    reprojection_error_px: 0.513
- id: placard_20
  text: '6.411'
  text_confidence: 1.0
  position: [66.8384, 12.732, 1.4989]
  normal: [-0.1762, 0.9843, 0.0]
  orientation: [-0.062556, 0.704334, 0.704334, -0.062556]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2682.6
  last_seen: 2682.6
  observations:
  - text: '6.411'
    confidence: 0.95
    position: [66.8384, 12.732, 1.4989]
    normal: [-0.1762, 0.9843, 0.0]
    stamp: 2682.6
    reprojection_error_px: 0.454
- id: placard_21
  text: '6.411'
  text_confidence: 1.0
  position: [68.9045, 13.1019, 1.4989]
  normal: [-0.1772, 0.9842, 0.0]
  orientation: [-0.062881, 0.704305, 0.704305, -0.062881]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2694.2
  last_seen: 2694.2
  observations:
  - text: '6.411'
    confidence: 0.95
    position: [68.9045, 13.1019, 1.4989]
    normal: [-0.1772, 0.9842, 0.0]
    stamp: 2694.2
    reprojection_error_px: 0.234
- id: placard_22
  text: 6.412C
  text_confidence: 1.0
  position: [67.928, 15.7249, 1.4988]
  normal: [0.1753, -0.9845, 0.0]
  orientation: [0.704365, 0.062213, 0.062213, 0.704365]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2703.6
  last_seen: 2703.6
  observations:
  - text: 6.412C
    confidence: 0.92
    position: [67.928, 15.7249, 1.4988]
    normal: [0.1753, -0.9845, 0.0]
    stamp: 2703.6
    reprojection_error_px: 0.373
- id: placard_23
  text: '6.414'
  text_confidence: 1.0
  position: [74.5617, 16.9736, 1.4988]
  normal: [0.176, -0.9844, 0.0]
  orientation: [0.704341, 0.062481, 0.062481, 0.704341]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3141.2
  last_seen: 3141.2
  observations:
  - text: '6.414'
    confidence: 0.85
    position: [74.5617, 16.9736, 1.4988]
    normal: [0.176, -0.9844, 0.0]
    stamp: 3141.2
    reprojection_error_px: 1.293
- id: placard_24
  text: '6.413'
  text_confidence: 1.0
  position: [73.9177, 14.0452, 1.4989]
  normal: [-0.1761, 0.9844, 0.0]
  orientation: [-0.062501, 0.704339, 0.704339, -0.062501]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3201.2
  last_seen: 3201.2
  observations:
  - text: '6.413'
    confidence: 0.96
    position: [73.9177, 14.0452, 1.4989]
    normal: [-0.1761, 0.9844, 0.0]
    stamp: 3201.2
    reprojection_error_px: 0.028
- id: placard_25
  text: '6.416'
  text_confidence: 1.0
  position: [85.4379, 18.9259, 1.4995]
  normal: [0.1787, -0.9839, 0.0]
  orientation: [0.704257, 0.063424, 0.063424, 0.704257]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3494.7
  last_seen: 3494.7
  observations:
  - text: '6.416'
    confidence: 0.95
    position: [85.4379, 18.9259, 1.4995]
    normal: [0.1787, -0.9839, 0.0]
    stamp: 3494.7
    reprojection_error_px: 1.285
- id: placard_26
  text: '6.416'
  text_confidence: 1.0
  position: [88.4434, 19.4387, 1.4997]
  normal: [0.1776, -0.9841, 0.0]
  orientation: [0.70429, 0.06305, 0.06305, 0.70429]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3506.8
  last_seen: 3506.8
  observations:
  - text: '6.416'
    confidence: 0.96
    position: [88.4434, 19.4387, 1.4997]
    normal: [0.1776, -0.9841, 0.0]
    stamp: 3506.8
    reprojection_error_px: 0.084
- id: placard_27
  text: '6.418'
  text_confidence: 1.0
  position: [90.2119, 19.7755, 1.4991]
  normal: [0.1762, -0.9844, 0.0]
  orientation: [0.704335, 0.062543, 0.062543, 0.704335]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 3517.9
  last_seen: 3801.8
  observations:
  - text: '6.418'
    confidence: 0.96
    position: [90.2119, 19.7755, 1.4984]
    normal: [0.1773, -0.9842, 0.0]
    stamp: 3517.9
    reprojection_error_px: 0.507
  - text: '6.418'
    confidence: 0.96
    position: [90.212, 19.7754, 1.4998]
    normal: [0.1751, -0.9846, 0.0]
    stamp: 3801.8
    reprojection_error_px: 1.368
- id: placard_28
  text: '6.422'
  text_confidence: 1.0
  position: [93.4737, 18.2108, 1.4996]
  normal: [-0.9844, -0.1759, 0.0]
  orientation: [0.54219, -0.453905, -0.453905, 0.54219]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3578.4
  last_seen: 3578.4
  observations:
  - text: '6.422'
    confidence: 0.95
    position: [93.4737, 18.2108, 1.4996]
    normal: [-0.9844, -0.1759, 0.0]
    stamp: 3578.4
    reprojection_error_px: 0.702
- id: placard_29
  text: '6.415'
  text_confidence: 1.0
  position: [89.4273, 16.7813, 1.499]
  normal: [-0.1741, 0.9847, 0.0]
  orientation: [-0.061787, 0.704402, 0.704402, -0.061787]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3593.7
  last_seen: 3593.7
  observations:
  - text: '6.415'
    confidence: 0.91
    position: [89.4273, 16.7813, 1.499]
    normal: [-0.1741, 0.9847, 0.0]
    stamp: 3593.7
    reprojection_error_px: 1.719
- id: placard_30
  text: '6.901'
  text_confidence: 1.0
  position: [78.6432, 30.2364, 1.4988]
  normal: [0.9845, 0.1756, 0.0]
  orientation: [0.453982, 0.542126, 0.542126, 0.453982]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4020.5
  last_seen: 4020.5
  observations:
  - text: '6.901'
    confidence: 0.87
    position: [78.6432, 30.2364, 1.4988]
    normal: [0.9845, 0.1756, 0.0]
    stamp: 4020.5
    reprojection_error_px: 1.269
- id: placard_31
  text: '6.901'
  text_confidence: 1.0
  position: [77.9071, 34.5747, 1.4997]
  normal: [0.9842, 0.1771, 0.0]
  orientation: [0.453581, 0.542461, 0.542461, 0.453581]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4132.9
  last_seen: 4132.9
  observations:
  - text: '6.901'
    confidence: 0.96
    position: [77.9071, 34.5747, 1.4997]
    normal: [0.9842, 0.1771, 0.0]
    stamp: 4132.9
    reprojection_error_px: 1.22
- id: placard_32
  text: 6.902A
  text_confidence: 1.0
  position: [78.7836, 39.9217, 1.4994]
  normal: [0.175, -0.9846, 0.0]
  orientation: [0.704374, 0.062103, 0.062103, 0.704374]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4147.8
  last_seen: 4147.8
  observations:
  - text: 6.902A
    confidence: 0.92
    position: [78.7836, 39.9217, 1.4994]
    normal: [0.175, -0.9846, 0.0]
    stamp: 4147.8
    reprojection_error_px: 0.924
- id: placard_33
  text: 6.301C
  text_confidence: 1.0
  position: [45.6979, 35.7669, 1.4981]
  normal: [0.9843, 0.1766, 0.0]
  orientation: [0.453696, 0.542366, 0.542366, 0.453696]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5375.5
  last_seen: 5375.5
  observations:
  - text: 6.301C
    confidence: 0.92
    position: [45.6979, 35.7669, 1.4981]
    normal: [0.9843, 0.1766, 0.0]
    stamp: 5375.5
    reprojection_error_px: 0.204
- id: placard_34
  text: '6.304'
  text_confidence: 1.0
  position: [47.4727, 38.9282, 1.4994]
  normal: [-0.9846, -0.1748, 0.0]
  orientation: [0.541937, -0.454208, -0.454208, 0.541937]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5593.3
  last_seen: 5593.3
  observations:
  - text: '6.304'
    confidence: 0.88
    position: [47.4727, 38.9282, 1.4994]
    normal: [-0.9846, -0.1748, 0.0]
    stamp: 5593.3
    reprojection_error_px: 1.66
- id: placard_35
  text: '6.303'
  text_confidence: 1.0
  position: [45.0057, 39.605, 1.4985]
  normal: [0.9844, 0.1761, 0.0]
  orientation: [0.45385, 0.542236, 0.542236, 0.45385]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5603.0
  last_seen: 5603.0
  observations:
  - text: '6.303'
    confidence: 0.78
    position: [45.0057, 39.605, 1.4985]
    normal: [0.9844, 0.1761, 0.0]
    stamp: 5603.0
    reprojection_error_px: 0.828
- id: placard_36
  text: '6.306'
  text_confidence: 1.0
  position: [46.3431, 42.3781, 1.4987]
  normal: [0.1759, -0.9844, 0.0]
  orientation: [0.704345, 0.062437, 0.062437, 0.704345]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5776.4
  last_seen: 5776.4
  observations:
  - text: '6.306'
    confidence: 0.96
    position: [46.3431, 42.3781, 1.4987]
    normal: [0.1759, -0.9844, 0.0]
    stamp: 5776.4
    reprojection_error_px: 0.095
- id: placard_37
  text: '6.203'
  text_confidence: 1.0
  position: [15.895, 30.3285, 1.5003]
  normal: [0.9842, 0.177, 0.0]
  orientation: [0.453595, 0.54245, 0.54245, 0.453595]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6893.4
  last_seen: 6893.4
  observations:
  - text: '6.203'
    confidence: 0.95
    position: [15.895, 30.3285, 1.5003]
    normal: [0.9842, 0.177, 0.0]
    stamp: 6893.4
    reprojection_error_px: 0.248
- id: placard_38
  text: '6.204'
  text_confidence: 1.0
  position: [15.8768, 34.0841, 1.4992]
  normal: [0.1776, -0.9841, 0.0]
  orientation: [0.70429, 0.063049, 0.063049, 0.70429]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6937.0
  last_seen: 6937.0
  observations:
  - text: '6.204'
    confidence: 0.95
    position: [15.8768, 34.0841, 1.4992]
    normal: [0.1776, -0.9841, 0.0]
    stamp: 6937.0
    reprojection_error_px: 1.303
