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
  position: [29.0867, 8.8218, 1.4989]
  normal: [0.1762, -0.9843, 0.0]
  orientation: [0.704334, 0.062556, 0.062556, 0.704334]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 133.5
  last_seen: 133.5
  observations:
  - text: '6.402'
    confidence: 0.83
    position: [29.0867, 8.8218, 1.4989]
    normal: [0.1762, -0.9843, 0.0]
    stamp: 133.5
    reprojection_error_px: 1.452
- id: placard_3
  text: '6.403'
  text_confidence: 1.0
  position: [26.8654, 5.6261, 1.4983]
  normal: [-0.1752, 0.9845, 0.0]
  orientation: [-0.062169, 0.704369, 0.704369, -0.062169]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 148.2
  last_seen: 148.2
  observations:
  - text: '6.403'
    confidence: 0.96
    position: [26.8654, 5.6261, 1.4983]
    normal: [-0.1752, 0.9845, 0.0]
    stamp: 148.2
    reprojection_error_px: 0.083
- id: placard_4
  text: '6.405'
  text_confidence: 1.0
  position: [33.511, 6.8059, 1.5003]
  normal: [-0.1764, 0.9843, 0.0]
  orientation: [-0.062601, 0.70433, 0.70433, -0.062601]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 340.7
  last_seen: 340.7
  observations:
  - text: '6.405'
    confidence: 0.96
    position: [33.511, 6.8059, 1.5003]
    normal: [-0.1764, 0.9843, 0.0]
    stamp: 340.7
    reprojection_error_px: 0.248
- id: placard_5
  text: '6.403'
  text_confidence: 1.0
  position: [22.3826, 4.8389, 1.4997]
  normal: [-0.1754, 0.9845, 0.0]
  orientation: [-0.062258, 0.704361, 0.704361, -0.062258]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 666.9
  last_seen: 666.9
  observations:
  - text: '6.403'
    confidence: 0.96
    position: [22.3826, 4.8389, 1.4997]
    normal: [-0.1754, 0.9845, 0.0]
    stamp: 666.9
    reprojection_error_px: 1.318
- id: placard_6
  text: '6.401'
  text_confidence: 1.0
  position: [13.2896, 3.1399, 1.5]
  normal: [-0.1765, 0.9843, 0.0]
  orientation: [-0.06266, 0.704325, 0.704325, -0.06266]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1028.5
  last_seen: 1028.5
  observations:
  - text: '6.401'
    confidence: 0.96
    position: [13.2896, 3.1399, 1.5]
    normal: [-0.1765, 0.9843, 0.0]
    stamp: 1028.5
    reprojection_error_px: 0.216
- id: placard_7
  text: '6.420'
  text_confidence: 1.0
  position: [11.0532, 4.8272, 1.4986]
  normal: [0.9839, 0.1785, 0.0]
  orientation: [0.453196, 0.542783, 0.542783, 0.453196]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1092.7
  last_seen: 1092.7
  observations:
  - text: '6.420'
    confidence: 0.96
    position: [11.0532, 4.8272, 1.4986]
    normal: [0.9839, 0.1785, 0.0]
    stamp: 1092.7
    reprojection_error_px: 0.65
- id: placard_8
  text: '6.201'
  text_confidence: 1.0
  position: [16.9961, 24.1774, 1.4991]
  normal: [0.9846, 0.175, 0.0]
  orientation: [0.454158, 0.541978, 0.541978, 0.454158]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1333.6
  last_seen: 1333.6
  observations:
  - text: '6.201'
    confidence: 0.9
    position: [16.9961, 24.1774, 1.4991]
    normal: [0.9846, 0.175, 0.0]
    stamp: 1333.6
    reprojection_error_px: 1.555
- id: placard_9
  text: '6.202'
  text_confidence: 1.0
  position: [19.331, 26.423, 1.4994]
  normal: [-0.9844, -0.1762, 0.0]
  orientation: [0.542263, -0.453818, -0.453818, 0.542263]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1407.3
  last_seen: 1407.3
  observations:
  - text: '6.202'
    confidence: 0.83
    position: [19.331, 26.423, 1.4994]
    normal: [-0.9844, -0.1762, 0.0]
    stamp: 1407.3
    reprojection_error_px: 1.646
- id: placard_10
  text: '6.202'
  text_confidence: 1.0
  position: [18.772, 29.5738, 1.4986]
  normal: [-0.9842, -0.1772, 0.0]
  orientation: [0.542492, -0.453544, -0.453544, 0.542492]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1421.0
  last_seen: 1421.0
  observations:
  - text: '6.202'
    confidence: 0.96
    position: [18.772, 29.5738, 1.4986]
    normal: [-0.9842, -0.1772, 0.0]
    stamp: 1421.0
    reprojection_error_px: 0.156
- id: placard_11
  text: '6.203'
  text_confidence: 1.0
  position: [15.8946, 30.3301, 1.4981]
  normal: [0.9844, 0.1757, 0.0]
  orientation: [0.453951, 0.542152, 0.542152, 0.453951]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1454.5
  last_seen: 1454.5
  observations:
  - text: '6.203'
    confidence: 0.95
    position: [15.8946, 30.3301, 1.4981]
    normal: [0.9844, 0.1757, 0.0]
    stamp: 1454.5
    reprojection_error_px: 0.042
- id: placard_12
  text: '6.204'
  text_confidence: 1.0
  position: [15.8767, 34.0841, 1.4991]
  normal: [0.1756, -0.9845, 0.0]
  orientation: [0.704353, 0.06234, 0.06234, 0.704353]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1465.7
  last_seen: 1465.7
  observations:
  - text: '6.204'
    confidence: 0.96
    position: [15.8767, 34.0841, 1.4991]
    normal: [0.1756, -0.9845, 0.0]
    stamp: 1465.7
    reprojection_error_px: 0.806
- id: placard_13
  text: '6.407'
  text_confidence: 1.0
  position: [43.5084, 8.5551, 1.4984]
  normal: [-0.1769, 0.9842, 0.0]
  orientation: [-0.062787, 0.704314, 0.704314, -0.062787]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2373.9
  last_seen: 2373.9
  observations:
  - text: '6.407'
    confidence: 0.95
    position: [43.5084, 8.5551, 1.4984]
    normal: [-0.1769, 0.9842, 0.0]
    stamp: 2373.9
    reprojection_error_px: 0.1
- id: placard_14
  text: 6.406B
  text_confidence: 1.0
  position: [43.5547, 11.4222, 1.4996]
  normal: [0.1753, -0.9845, 0.0]
  orientation: [0.704365, 0.062207, 0.062207, 0.704365]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2385.4
  last_seen: 2385.4
  observations:
  - text: 6.406B
    confidence: 0.92
    position: [43.5547, 11.4222, 1.4996]
    normal: [0.1753, -0.9845, 0.0]
    stamp: 2385.4
    reprojection_error_px: 1.375
- id: placard_15
  text: '6.408'
  text_confidence: 1.0
  position: [48.0898, 12.1936, 1.499]
  normal: [0.1738, -0.9848, 0.0]
  orientation: [0.704412, 0.061675, 0.061675, 0.704412]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2662.2
  last_seen: 2662.2
  observations:
  - text: '6.408'
    confidence: 0.96
    position: [48.0898, 12.1936, 1.499]
    normal: [0.1738, -0.9848, 0.0]
    stamp: 2662.2
    reprojection_error_px: 0.938
- id: placard_16
  text: '6.407'
  text_confidence: 1.0
  position: [48.7255, 9.4891, 1.4986]
  normal: [-0.1749, 0.9846, 0.0]
  orientation: [-0.062069, 0.704377, 0.704377, -0.062069]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2677.8
  last_seen: 2677.8
  observations:
  - text: '6.407'
    confidence: 0.96
    position: [48.7255, 9.4891, 1.4986]
    normal: [-0.1749, 0.9846, 0.0]
    stamp: 2677.8
    reprojection_error_px: 0.304
- id: placard_17
  text: '6.409'
  text_confidence: 1.0
  position: [53.2964, 10.3431, 1.4989]
  normal: [-0.176, 0.9844, 0.0]
  orientation: [-0.062479, 0.704341, 0.704341, -0.062479]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2733.2
  last_seen: 2733.2
  observations:
  - text: '6.409'
    confidence: 0.93
    position: [53.2964, 10.3431, 1.4989]
    normal: [-0.176, 0.9844, 0.0]
    stamp: 2733.2
    reprojection_error_px: 1.33
- id: placard_18
  text: '6.410'
  text_confidence: 1.0
  position: [55.6148, 13.5712, 1.5002]
  normal: [0.176, -0.9844, 0.0]
  orientation: [0.704341, 0.062481, 0.062481, 0.704341]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2746.9
  last_seen: 2746.9
  observations:
  - text: '6.410'
    confidence: 0.96
    position: [55.6148, 13.5712, 1.5002]
    normal: [0.176, -0.9844, 0.0]
    stamp: 2746.9
    reprojection_error_px: 0.258
- id: placard_19
  text: '6.302'
  text_confidence: 1.0
  position: [50.5821, 21.5034, 1.5002]
  normal: [-0.9843, -0.1765, 0.0]
  orientation: [0.542338, -0.453729, -0.453729, 0.542338]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2867.6
  last_seen: 2867.6
  observations:
  - text: '6.302'
    confidence: 0.96
    position: [50.5821, 21.5034, 1.5002]
    normal: [-0.9843, -0.1765, 0.0]
    stamp: 2867.6
    reprojection_error_px: 0.324
- id: placard_20
  text: '6.304'
  text_confidence: 1.0
  position: [47.4727, 38.9282, 1.4987]
  normal: [-0.9843, -0.1764, 0.0]
  orientation: [0.542318, -0.453753, -0.453753, 0.542318]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3334.8
  last_seen: 3334.8
  observations:
  - text: '6.304'
    confidence: 0.96
    position: [47.4727, 38.9282, 1.4987]
    normal: [-0.9843, -0.1764, 0.0]
    stamp: 3334.8
    reprojection_error_px: 0.029
- id: placard_21
  text: '6.306'
  text_confidence: 1.0
  position: [46.343, 42.3781, 1.4989]
  normal: [0.176, -0.9844, 0.0]
  orientation: [0.704343, 0.062457, 0.062457, 0.704343]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3348.2
  last_seen: 3348.2
  observations:
  - text: '6.306'
    confidence: 0.96
    position: [46.343, 42.3781, 1.4989]
    normal: [0.176, -0.9844, 0.0]
    stamp: 3348.2
    reprojection_error_px: 0.767
- id: placard_22
  text: '6.303'
  text_confidence: 1.0
  position: [45.0058, 39.605, 1.4997]
  normal: [0.9843, 0.1765, 0.0]
  orientation: [0.453721, 0.542344, 0.542344, 0.453721]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3360.2
  last_seen: 3360.2
  observations:
  - text: '6.303'
    confidence: 0.96
    position: [45.0058, 39.605, 1.4997]
    normal: [0.9843, 0.1765, 0.0]
    stamp: 3360.2
    reprojection_error_px: 0.838
- id: placard_23
  text: 6.301C
  text_confidence: 1.0
  position: [45.6979, 35.7669, 1.5003]
  normal: [0.9844, 0.176, 0.0]
  orientation: [0.453874, 0.542216, 0.542216, 0.453874]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3376.6
  last_seen: 3376.6
  observations:
  - text: 6.301C
    confidence: 0.89
    position: [45.6979, 35.7669, 1.5003]
    normal: [0.9844, 0.176, 0.0]
    stamp: 3376.6
    reprojection_error_px: 0.232
- id: placard_24
  text: '6.409'
  text_confidence: 1.0
  position: [62.7516, 12.0053, 1.4992]
  normal: [-0.1773, 0.9842, 0.0]
  orientation: [-0.062941, 0.7043, 0.7043, -0.062941]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4034.3
  last_seen: 4034.3
  observations:
  - text: '6.409'
    confidence: 0.96
    position: [62.7516, 12.0053, 1.4992]
    normal: [-0.1773, 0.9842, 0.0]
    stamp: 4034.3
    reprojection_error_px: 0.942
- id: placard_25
  text: '6.411'
  text_confidence: 1.0
  position: [66.8384, 12.7319, 1.4985]
  normal: [-0.178, 0.984, 0.0]
  orientation: [-0.063201, 0.704277, 0.704277, -0.063201]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4050.3
  last_seen: 4050.3
  observations:
  - text: '6.411'
    confidence: 0.71
    position: [66.8384, 12.7319, 1.4985]
    normal: [-0.178, 0.984, 0.0]
    stamp: 4050.3
    reprojection_error_px: 0.847
- id: placard_26
  text: '6.411'
  text_confidence: 1.0
  position: [68.9045, 13.1018, 1.4986]
  normal: [-0.1768, 0.9843, 0.0]
  orientation: [-0.062745, 0.704317, 0.704317, -0.062745]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4061.6
  last_seen: 4061.6
  observations:
  - text: '6.411'
    confidence: 0.96
    position: [68.9045, 13.1018, 1.4986]
    normal: [-0.1768, 0.9843, 0.0]
    stamp: 4061.6
    reprojection_error_px: 0.11
- id: placard_27
  text: 6.412C
  text_confidence: 1.0
  position: [67.928, 15.7249, 1.4987]
  normal: [0.1763, -0.9843, 0.0]
  orientation: [0.704334, 0.062562, 0.062562, 0.704334]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4071.1
  last_seen: 4071.1
  observations:
  - text: 6.412C
    confidence: 0.92
    position: [67.928, 15.7249, 1.4987]
    normal: [0.1763, -0.9843, 0.0]
    stamp: 4071.1
    reprojection_error_px: 0.438
- id: placard_28
  text: '6.410'
  text_confidence: 1.0
  position: [61.3749, 14.5924, 1.4998]
  normal: [0.1754, -0.9845, 0.0]
  orientation: [0.704362, 0.06224, 0.06224, 0.704362]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4158.5
  last_seen: 4158.5
  observations:
  - text: '6.410'
    confidence: 0.96
    position: [61.3749, 14.5924, 1.4998]
    normal: [0.1754, -0.9845, 0.0]
    stamp: 4158.5
    reprojection_error_px: 1.144
- id: placard_29
  text: '6.413'
  text_confidence: 1.0
  position: [73.9172, 14.0448, 1.5]
  normal: [-0.2029, 0.9792, 0.0]
  orientation: [-0.072129, 0.703418, 0.703418, -0.072129]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 4697.5
  last_seen: 7312.3
  observations:
  - text: '6.413'
    confidence: 0.95
    position: [73.9178, 14.0452, 1.5]
    normal: [-0.1767, 0.9843, 0.0]
    stamp: 4697.5
    reprojection_error_px: 0.575
  - text: '6.413'
    confidence: 0.0
    position: [73.9066, 14.0362, 1.4997]
    normal: [-0.672, 0.7406, 0.0]
    stamp: 7312.3
    reprojection_error_px: 1.404
- id: placard_30
  text: '6.414'
  text_confidence: 1.0
  position: [74.5617, 16.9735, 1.4997]
  normal: [0.1752, -0.9845, 0.0]
  orientation: [0.704366, 0.062201, 0.062201, 0.704366]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4730.7
  last_seen: 4730.7
  observations:
  - text: '6.414'
    confidence: 0.96
    position: [74.5617, 16.9735, 1.4997]
    normal: [0.1752, -0.9845, 0.0]
    stamp: 4730.7
    reprojection_error_px: 1.095
- id: placard_31
  text: '6.416'
  text_confidence: 1.0
  position: [85.4379, 18.9258, 1.4998]
  normal: [0.1761, -0.9844, 0.0]
  orientation: [0.704337, 0.062521, 0.062521, 0.704337]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5035.1
  last_seen: 5035.1
  observations:
  - text: '6.416'
    confidence: 0.96
    position: [85.4379, 18.9258, 1.4998]
    normal: [0.1761, -0.9844, 0.0]
    stamp: 5035.1
    reprojection_error_px: 1.085
- id: placard_32
  text: '6.415'
  text_confidence: 1.0
  position: [89.423, 16.7804, 1.4981]
  normal: [-0.1774, 0.9841, 0.0]
  orientation: [-0.062974, 0.704297, 0.704297, -0.062974]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5412.6
  last_seen: 5412.6
  observations:
  - text: '6.415'
    confidence: 0.96
    position: [89.423, 16.7804, 1.4981]
    normal: [-0.1774, 0.9841, 0.0]
    stamp: 5412.6
    reprojection_error_px: 0.957
- id: placard_33
  text: '6.422'
  text_confidence: 1.0
  position: [93.4731, 18.2152, 1.4984]
  normal: [-0.9848, -0.1737, 0.0]
  orientation: [0.541678, -0.454516, -0.454516, 0.541678]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5427.6
  last_seen: 5427.6
  observations:
  - text: '6.422'
    confidence: 0.29
    position: [93.4731, 18.2152, 1.4984]
    normal: [-0.9848, -0.1737, 0.0]
    stamp: 5427.6
    reprojection_error_px: 0.127
- id: placard_34
  text: '6.418'
  text_confidence: 1.0
  position: [90.2119, 19.7754, 1.5003]
  normal: [0.1765, -0.9843, 0.0]
  orientation: [0.704327, 0.062638, 0.062638, 0.704327]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5440.7
  last_seen: 5440.7
  observations:
  - text: '6.418'
    confidence: 0.96
    position: [90.2119, 19.7754, 1.5003]
    normal: [0.1765, -0.9843, 0.0]
    stamp: 5440.7
    reprojection_error_px: 0.231
- id: placard_35
  text: '6.416'
  text_confidence: 1.0
  position: [88.444, 19.4387, 1.4981]
  normal: [0.1751, -0.9846, 0.0]
  orientation: [0.704371, 0.062137, 0.062137, 0.704371]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5539.5
  last_seen: 5539.5
  observations:
  - text: '6.416'
    confidence: 0.96
    position: [88.444, 19.4387, 1.4981]
    normal: [0.1751, -0.9846, 0.0]
    stamp: 5539.5
    reprojection_error_px: 0.04
- id: placard_36
  text: '6.901'
  text_confidence: 1.0
  position: [77.9072, 34.5747, 1.5002]
  normal: [0.9844, 0.1762, 0.0]
  orientation: [0.453815, 0.542266, 0.542266, 0.453815]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6069.7
  last_seen: 6069.7
  observations:
  - text: '6.901'
    confidence: 0.96
    position: [77.9072, 34.5747, 1.5002]
    normal: [0.9844, 0.1762, 0.0]
    stamp: 6069.7
    reprojection_error_px: 0.394
- id: placard_37
  text: '6.901'
  text_confidence: 1.0
  position: [78.6433, 30.2363, 1.5002]
  normal: [0.9843, 0.1767, 0.0]
  orientation: [0.453683, 0.542376, 0.542376, 0.453683]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6103.0
  last_seen: 6103.0
  observations:
  - text: '6.901'
    confidence: 0.96
    position: [78.6433, 30.2363, 1.5002]
    normal: [0.9843, 0.1767, 0.0]
    stamp: 6103.0
    reprojection_error_px: 0.264
- id: placard_38
  text: 6.902A
  text_confidence: 1.0
  position: [78.7836, 39.9217, 1.499]
  normal: [0.1765, -0.9843, 0.0]
  orientation: [0.704326, 0.062646, 0.062646, 0.704326]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6339.7
  last_seen: 6339.7
  observations:
  - text: 6.902A
    confidence: 0.9
    position: [78.7836, 39.9217, 1.499]
    normal: [0.1765, -0.9843, 0.0]
    stamp: 6339.7
    reprojection_error_px: 0.227
