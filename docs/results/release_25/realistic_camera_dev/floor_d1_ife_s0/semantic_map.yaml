format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '6.404'
  text_confidence: 1.0
  position: [33.8606, 9.6715, 1.5]
  normal: [0.1748, -0.9846, 0.0]
  orientation: [0.704379, 0.062054, 0.062054, 0.704379]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 31.4
  last_seen: 31.4
  observations:
  - text: '6.404'
    confidence: 0.95
    position: [33.8606, 9.6715, 1.5]
    normal: [0.1748, -0.9846, 0.0]
    stamp: 31.4
    reprojection_error_px: 0.245
- id: placard_1
  text: '6.405'
  text_confidence: 1.0
  position: [33.5102, 6.8056, 1.4981]
  normal: [-0.1769, 0.9842, 0.0]
  orientation: [-0.062806, 0.704312, 0.704312, -0.062806]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 113.2
  last_seen: 5684.4
  observations:
  - text: '6.405'
    confidence: 0.96
    position: [33.5106, 6.8056, 1.4981]
    normal: [-0.1757, 0.9844, 0.0]
    stamp: 113.2
    reprojection_error_px: 0.197
  - text: '6.405'
    confidence: 0.96
    position: [33.5098, 6.8055, 1.4982]
    normal: [-0.1782, 0.984, 0.0]
    stamp: 5684.4
    reprojection_error_px: 0.007
- id: placard_2
  text: '6.405'
  text_confidence: 1.0
  position: [36.7169, 7.3392, 1.5]
  normal: [-0.1761, 0.9844, 0.0]
  orientation: [-0.062498, 0.704339, 0.704339, -0.062498]
  width: 0.151
  height: 0.051
  n_observations: 3
  first_seen: 128.9
  last_seen: 7662.2
  observations:
  - text: '6.405'
    confidence: 0.96
    position: [36.7163, 7.3391, 1.4996]
    normal: [-0.176, 0.9844, 0.0]
    stamp: 128.9
    reprojection_error_px: 1.381
  - text: '6.405'
    confidence: 0.96
    position: [36.7183, 7.3395, 1.5001]
    normal: [-0.1764, 0.9843, 0.0]
    stamp: 7653.8
    reprojection_error_px: 0.242
  - text: '6.405'
    confidence: 0.96
    position: [36.7162, 7.3391, 1.5001]
    normal: [-0.1758, 0.9844, 0.0]
    stamp: 7662.2
    reprojection_error_px: 0.32
- id: placard_3
  text: '6.407'
  text_confidence: 1.0
  position: [43.5084, 8.5551, 1.4994]
  normal: [-0.177, 0.9842, 0.0]
  orientation: [-0.062837, 0.704309, 0.704309, -0.062837]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 389.0
  last_seen: 3426.6
  observations:
  - text: '6.407'
    confidence: 0.82
    position: [43.5082, 8.555, 1.4994]
    normal: [-0.1772, 0.9842, 0.0]
    stamp: 389.0
    reprojection_error_px: 1.673
  - text: '6.407'
    confidence: 0.0
    position: [43.5108, 8.5555, 1.4998]
    normal: [-0.1742, 0.9847, 0.0]
    stamp: 3426.6
    reprojection_error_px: 0.484
- id: placard_4
  text: 6.406B
  text_confidence: 1.0
  position: [43.5548, 11.4222, 1.5002]
  normal: [0.1757, -0.9844, 0.0]
  orientation: [0.704351, 0.062363, 0.062363, 0.704351]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 400.1
  last_seen: 400.1
  observations:
  - text: 6.406B
    confidence: 0.92
    position: [43.5548, 11.4222, 1.5002]
    normal: [0.1757, -0.9844, 0.0]
    stamp: 400.1
    reprojection_error_px: 0.216
- id: placard_5
  text: '6.408'
  text_confidence: 1.0
  position: [48.0898, 12.1935, 1.4999]
  normal: [0.1756, -0.9845, 0.0]
  orientation: [0.704355, 0.062323, 0.062323, 0.704355]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 583.4
  last_seen: 583.4
  observations:
  - text: '6.408'
    confidence: 0.95
    position: [48.0898, 12.1935, 1.4999]
    normal: [0.1756, -0.9845, 0.0]
    stamp: 583.4
    reprojection_error_px: 0.765
- id: placard_6
  text: '6.407'
  text_confidence: 1.0
  position: [48.7259, 9.4893, 1.4995]
  normal: [-0.175, 0.9846, 0.0]
  orientation: [-0.062102, 0.704374, 0.704374, -0.062102]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 592.5
  last_seen: 3393.3
  observations:
  - text: '6.407'
    confidence: 0.96
    position: [48.7254, 9.4892, 1.4998]
    normal: [-0.176, 0.9844, 0.0]
    stamp: 592.5
    reprojection_error_px: 0.774
  - text: '6.407'
    confidence: 0.79
    position: [48.7265, 9.4893, 1.4992]
    normal: [-0.1737, 0.9848, 0.0]
    stamp: 3393.3
    reprojection_error_px: 1.69
- id: placard_7
  text: '6.409'
  text_confidence: 1.0
  position: [53.2968, 10.3432, 1.4999]
  normal: [-0.176, 0.9844, 0.0]
  orientation: [-0.062471, 0.704342, 0.704342, -0.062471]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 608.9
  last_seen: 7477.9
  observations:
  - text: '6.409'
    confidence: 0.96
    position: [53.2965, 10.3431, 1.4996]
    normal: [-0.1755, 0.9845, 0.0]
    stamp: 608.9
    reprojection_error_px: 1.153
  - text: '6.409'
    confidence: 0.96
    position: [53.2971, 10.3432, 1.5002]
    normal: [-0.1765, 0.9843, 0.0]
    stamp: 7477.9
    reprojection_error_px: 0.189
- id: placard_8
  text: '6.410'
  text_confidence: 1.0
  position: [55.6148, 13.5712, 1.4999]
  normal: [0.1761, -0.9844, 0.0]
  orientation: [0.70434, 0.062491, 0.062491, 0.70434]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 690.3
  last_seen: 9063.0
  observations:
  - text: '6.410'
    confidence: 0.96
    position: [55.6147, 13.5712, 1.4995]
    normal: [0.1754, -0.9845, 0.0]
    stamp: 690.3
    reprojection_error_px: 1.54
  - text: '6.410'
    confidence: 0.96
    position: [55.6148, 13.5712, 1.5003]
    normal: [0.1767, -0.9843, 0.0]
    stamp: 9063.0
    reprojection_error_px: 0.288
- id: placard_9
  text: '6.302'
  text_confidence: 1.0
  position: [50.5821, 21.5034, 1.4993]
  normal: [-0.9844, -0.176, 0.0]
  orientation: [0.542208, -0.453884, -0.453884, 0.542208]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 949.7
  last_seen: 949.7
  observations:
  - text: '6.302'
    confidence: 0.92
    position: [50.5821, 21.5034, 1.4993]
    normal: [-0.9844, -0.176, 0.0]
    stamp: 949.7
    reprojection_error_px: 1.672
- id: placard_10
  text: 6.301C
  text_confidence: 1.0
  position: [45.698, 35.7669, 1.4997]
  normal: [0.9843, 0.1764, 0.0]
  orientation: [0.45377, 0.542304, 0.542304, 0.45377]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1325.2
  last_seen: 1325.2
  observations:
  - text: 6.301C
    confidence: 0.89
    position: [45.698, 35.7669, 1.4997]
    normal: [0.9843, 0.1764, 0.0]
    stamp: 1325.2
    reprojection_error_px: 0.872
- id: placard_11
  text: '6.304'
  text_confidence: 1.0
  position: [47.4727, 38.9281, 1.4994]
  normal: [-0.9846, -0.175, 0.0]
  orientation: [0.541993, -0.45414, -0.45414, 0.541993]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1579.8
  last_seen: 1579.8
  observations:
  - text: '6.304'
    confidence: 0.96
    position: [47.4727, 38.9281, 1.4994]
    normal: [-0.9846, -0.175, 0.0]
    stamp: 1579.8
    reprojection_error_px: 1.191
- id: placard_12
  text: '6.303'
  text_confidence: 1.0
  position: [45.0058, 39.605, 1.4994]
  normal: [0.9842, 0.1771, 0.0]
  orientation: [0.453572, 0.542469, 0.542469, 0.453572]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1591.8
  last_seen: 1591.8
  observations:
  - text: '6.303'
    confidence: 0.89
    position: [45.0058, 39.605, 1.4994]
    normal: [0.9842, 0.1771, 0.0]
    stamp: 1591.8
    reprojection_error_px: 1.483
- id: placard_13
  text: '6.306'
  text_confidence: 1.0
  position: [46.343, 42.3782, 1.5002]
  normal: [0.1776, -0.9841, 0.0]
  orientation: [0.704289, 0.06306, 0.06306, 0.704289]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1603.1
  last_seen: 1603.1
  observations:
  - text: '6.306'
    confidence: 0.96
    position: [46.343, 42.3782, 1.5002]
    normal: [0.1776, -0.9841, 0.0]
    stamp: 1603.1
    reprojection_error_px: 0.237
- id: placard_14
  text: '6.410'
  text_confidence: 1.0
  position: [61.3749, 14.5924, 1.4992]
  normal: [0.1725, -0.985, 0.0]
  orientation: [0.704452, 0.061213, 0.061213, 0.704452]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2272.1
  last_seen: 2272.1
  observations:
  - text: '6.410'
    confidence: 0.96
    position: [61.3749, 14.5924, 1.4992]
    normal: [0.1725, -0.985, 0.0]
    stamp: 2272.1
    reprojection_error_px: 1.284
- id: placard_15
  text: '6.409'
  text_confidence: 1.0
  position: [62.7514, 12.0054, 1.5003]
  normal: [-0.177, 0.9842, 0.0]
  orientation: [-0.062823, 0.70431, 0.70431, -0.062823]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2333.2
  last_seen: 2333.2
  observations:
  - text: '6.409'
    confidence: 0.96
    position: [62.7514, 12.0054, 1.5003]
    normal: [-0.177, 0.9842, 0.0]
    stamp: 2333.2
    reprojection_error_px: 0.203
- id: placard_16
  text: '6.411'
  text_confidence: 1.0
  position: [66.8384, 12.732, 1.4992]
  normal: [-0.175, 0.9846, 0.0]
  orientation: [-0.062101, 0.704375, 0.704375, -0.062101]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 2391.6
  last_seen: 8628.4
  observations:
  - text: '6.411'
    confidence: 0.94
    position: [66.8384, 12.732, 1.4999]
    normal: [-0.1758, 0.9844, 0.0]
    stamp: 2391.6
    reprojection_error_px: 0.749
  - text: '6.411'
    confidence: 0.94
    position: [66.8385, 12.7319, 1.4985]
    normal: [-0.1741, 0.9847, 0.0]
    stamp: 8628.4
    reprojection_error_px: 0.469
- id: placard_17
  text: '6.411'
  text_confidence: 1.0
  position: [68.9047, 13.1018, 1.4993]
  normal: [-0.175, 0.9846, 0.0]
  orientation: [-0.062126, 0.704372, 0.704372, -0.062126]
  width: 0.151
  height: 0.051
  n_observations: 3
  first_seen: 2576.1
  last_seen: 8993.8
  observations:
  - text: '6.411'
    confidence: 0.95
    position: [68.9045, 13.1019, 1.4998]
    normal: [-0.1755, 0.9845, 0.0]
    stamp: 2576.1
    reprojection_error_px: 0.497
  - text: '6.411'
    confidence: 0.96
    position: [68.9055, 13.1019, 1.4983]
    normal: [-0.1767, 0.9843, 0.0]
    stamp: 8591.6
    reprojection_error_px: 0.03
  - text: '6.411'
    confidence: 0.96
    position: [68.9041, 13.1016, 1.4998]
    normal: [-0.1729, 0.9849, 0.0]
    stamp: 8993.8
    reprojection_error_px: 0.052
- id: placard_18
  text: 6.412C
  text_confidence: 1.0
  position: [67.9279, 15.7248, 1.5002]
  normal: [0.1767, -0.9843, 0.0]
  orientation: [0.70432, 0.06272, 0.06272, 0.70432]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2801.8
  last_seen: 2801.8
  observations:
  - text: 6.412C
    confidence: 0.91
    position: [67.9279, 15.7248, 1.5002]
    normal: [0.1767, -0.9843, 0.0]
    stamp: 2801.8
    reprojection_error_px: 0.294
- id: placard_19
  text: '6.413'
  text_confidence: 1.0
  position: [73.9176, 14.0451, 1.4992]
  normal: [-0.1773, 0.9842, 0.0]
  orientation: [-0.062917, 0.704302, 0.704302, -0.062917]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2821.1
  last_seen: 2821.1
  observations:
  - text: '6.413'
    confidence: 0.84
    position: [73.9176, 14.0451, 1.4992]
    normal: [-0.1773, 0.9842, 0.0]
    stamp: 2821.1
    reprojection_error_px: 1.519
- id: placard_20
  text: '6.414'
  text_confidence: 1.0
  position: [74.5618, 16.9735, 1.4999]
  normal: [0.1778, -0.9841, 0.0]
  orientation: [0.704285, 0.063109, 0.063109, 0.704285]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2844.1
  last_seen: 2844.1
  observations:
  - text: '6.414'
    confidence: 0.96
    position: [74.5618, 16.9735, 1.4999]
    normal: [0.1778, -0.9841, 0.0]
    stamp: 2844.1
    reprojection_error_px: 1.052
- id: placard_21
  text: '6.402'
  text_confidence: 1.0
  position: [29.0859, 8.8216, 1.4999]
  normal: [0.1794, -0.9838, 0.0]
  orientation: [0.704233, 0.06369, 0.06369, 0.704233]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 3775.7
  last_seen: 4353.1
  observations:
  - text: '6.402'
    confidence: 0.96
    position: [29.0866, 8.8218, 1.4996]
    normal: [0.1806, -0.9836, 0.0]
    stamp: 3775.7
    reprojection_error_px: 1.473
  - text: '6.402'
    confidence: 0.95
    position: [29.0853, 8.8215, 1.5001]
    normal: [0.1782, -0.984, 0.0]
    stamp: 4353.1
    reprojection_error_px: 0.143
- id: placard_22
  text: '6.403'
  text_confidence: 1.0
  position: [26.865, 5.6261, 1.4994]
  normal: [-0.1739, 0.9848, 0.0]
  orientation: [-0.06173, 0.704407, 0.704407, -0.06173]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3810.1
  last_seen: 3810.1
  observations:
  - text: '6.403'
    confidence: 0.96
    position: [26.865, 5.6261, 1.4994]
    normal: [-0.1739, 0.9848, 0.0]
    stamp: 3810.1
    reprojection_error_px: 1.364
- id: placard_23
  text: '6.403'
  text_confidence: 1.0
  position: [22.3826, 4.8388, 1.4995]
  normal: [-0.1758, 0.9844, 0.0]
  orientation: [-0.062415, 0.704347, 0.704347, -0.062415]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3876.9
  last_seen: 3876.9
  observations:
  - text: '6.403'
    confidence: 0.96
    position: [22.3826, 4.8388, 1.4995]
    normal: [-0.1758, 0.9844, 0.0]
    stamp: 3876.9
    reprojection_error_px: 1.598
- id: placard_24
  text: '6.201'
  text_confidence: 1.0
  position: [16.9962, 24.1774, 1.5003]
  normal: [0.9844, 0.1762, 0.0]
  orientation: [0.453814, 0.542267, 0.542267, 0.453814]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4586.9
  last_seen: 4586.9
  observations:
  - text: '6.201'
    confidence: 0.96
    position: [16.9962, 24.1774, 1.5003]
    normal: [0.9844, 0.1762, 0.0]
    stamp: 4586.9
    reprojection_error_px: 0.242
- id: placard_25
  text: '6.202'
  text_confidence: 1.0
  position: [19.331, 26.423, 1.5001]
  normal: [-0.9842, -0.1769, 0.0]
  orientation: [0.542433, -0.453615, -0.453615, 0.542433]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4662.2
  last_seen: 4662.2
  observations:
  - text: '6.202'
    confidence: 0.96
    position: [19.331, 26.423, 1.5001]
    normal: [-0.9842, -0.1769, 0.0]
    stamp: 4662.2
    reprojection_error_px: 0.116
- id: placard_26
  text: '6.203'
  text_confidence: 1.0
  position: [15.8946, 30.3297, 1.4986]
  normal: [0.9845, 0.1751, 0.0]
  orientation: [0.454107, 0.542021, 0.542021, 0.454107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4704.3
  last_seen: 4704.3
  observations:
  - text: '6.203'
    confidence: 0.95
    position: [15.8946, 30.3297, 1.4986]
    normal: [0.9845, 0.1751, 0.0]
    stamp: 4704.3
    reprojection_error_px: 0.071
- id: placard_27
  text: '6.204'
  text_confidence: 1.0
  position: [15.8768, 34.0841, 1.4999]
  normal: [0.176, -0.9844, 0.0]
  orientation: [0.704343, 0.062457, 0.062457, 0.704343]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4716.1
  last_seen: 4716.1
  observations:
  - text: '6.204'
    confidence: 0.95
    position: [15.8768, 34.0841, 1.4999]
    normal: [0.176, -0.9844, 0.0]
    stamp: 4716.1
    reprojection_error_px: 0.455
- id: placard_28
  text: '6.202'
  text_confidence: 1.0
  position: [18.772, 29.5738, 1.4999]
  normal: [-0.9845, -0.1751, 0.0]
  orientation: [0.542018, -0.454111, -0.454111, 0.542018]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4733.5
  last_seen: 4733.5
  observations:
  - text: '6.202'
    confidence: 0.96
    position: [18.772, 29.5738, 1.4999]
    normal: [-0.9845, -0.1751, 0.0]
    stamp: 4733.5
    reprojection_error_px: 0.751
- id: placard_29
  text: '6.401'
  text_confidence: 1.0
  position: [13.2898, 3.1399, 1.5]
  normal: [-0.1756, 0.9845, 0.0]
  orientation: [-0.062331, 0.704354, 0.704354, -0.062331]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5470.3
  last_seen: 5470.3
  observations:
  - text: '6.401'
    confidence: 0.95
    position: [13.2898, 3.1399, 1.5]
    normal: [-0.1756, 0.9845, 0.0]
    stamp: 5470.3
    reprojection_error_px: 0.613
- id: placard_30
  text: '6.420'
  text_confidence: 1.0
  position: [11.0532, 4.8273, 1.4988]
  normal: [0.9841, 0.1775, 0.0]
  orientation: [0.453467, 0.542557, 0.542557, 0.453467]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5481.3
  last_seen: 5481.3
  observations:
  - text: '6.420'
    confidence: 0.96
    position: [11.0532, 4.8273, 1.4988]
    normal: [0.9841, 0.1775, 0.0]
    stamp: 5481.3
    reprojection_error_px: 0.209
- id: placard_31
  text: '6.416'
  text_confidence: 1.0
  position: [85.4379, 18.9259, 1.4993]
  normal: [0.1766, -0.9843, 0.0]
  orientation: [0.704322, 0.062692, 0.062692, 0.704322]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6095.4
  last_seen: 6095.4
  observations:
  - text: '6.416'
    confidence: 0.96
    position: [85.4379, 18.9259, 1.4993]
    normal: [0.1766, -0.9843, 0.0]
    stamp: 6095.4
    reprojection_error_px: 0.368
- id: placard_32
  text: '6.416'
  text_confidence: 1.0
  position: [88.4437, 19.4386, 1.4997]
  normal: [0.178, -0.984, 0.0]
  orientation: [0.704277, 0.063198, 0.063198, 0.704277]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6107.4
  last_seen: 6107.4
  observations:
  - text: '6.416'
    confidence: 0.96
    position: [88.4437, 19.4386, 1.4997]
    normal: [0.178, -0.984, 0.0]
    stamp: 6107.4
    reprojection_error_px: 0.014
- id: placard_33
  text: '6.418'
  text_confidence: 1.0
  position: [90.2121, 19.7755, 1.4997]
  normal: [0.1748, -0.9846, 0.0]
  orientation: [0.70438, 0.062039, 0.062039, 0.70438]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 6119.3
  last_seen: 7329.8
  observations:
  - text: '6.418'
    confidence: 0.96
    position: [90.2125, 19.7755, 1.5]
    normal: [0.1757, -0.9844, 0.0]
    stamp: 6119.3
    reprojection_error_px: 0.098
  - text: '6.418'
    confidence: 0.96
    position: [90.2118, 19.7756, 1.4993]
    normal: [0.1739, -0.9848, 0.0]
    stamp: 7329.8
    reprojection_error_px: 0.525
- id: placard_34
  text: '6.422'
  text_confidence: 1.0
  position: [93.4736, 18.2107, 1.4997]
  normal: [-0.9844, -0.1759, 0.0]
  orientation: [0.542203, -0.45389, -0.45389, 0.542203]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6215.5
  last_seen: 6215.5
  observations:
  - text: '6.422'
    confidence: 0.95
    position: [93.4736, 18.2107, 1.4997]
    normal: [-0.9844, -0.1759, 0.0]
    stamp: 6215.5
    reprojection_error_px: 0.366
- id: placard_35
  text: '6.901'
  text_confidence: 1.0
  position: [77.9072, 34.5746, 1.5001]
  normal: [0.9845, 0.1755, 0.0]
  orientation: [0.453998, 0.542112, 0.542112, 0.453998]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6757.3
  last_seen: 6757.3
  observations:
  - text: '6.901'
    confidence: 0.96
    position: [77.9072, 34.5746, 1.5001]
    normal: [0.9845, 0.1755, 0.0]
    stamp: 6757.3
    reprojection_error_px: 0.282
- id: placard_36
  text: 6.902A
  text_confidence: 1.0
  position: [78.7837, 39.9218, 1.4999]
  normal: [0.1761, -0.9844, 0.0]
  orientation: [0.70434, 0.062492, 0.062492, 0.70434]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6774.7
  last_seen: 6774.7
  observations:
  - text: 6.902A
    confidence: 0.92
    position: [78.7837, 39.9218, 1.4999]
    normal: [0.1761, -0.9844, 0.0]
    stamp: 6774.7
    reprojection_error_px: 0.887
- id: placard_37
  text: '6.901'
  text_confidence: 1.0
  position: [78.6433, 30.2362, 1.4988]
  normal: [0.9846, 0.1751, 0.0]
  orientation: [0.45412, 0.54201, 0.54201, 0.45412]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 8396.7
  last_seen: 8396.7
  observations:
  - text: '6.901'
    confidence: 0.96
    position: [78.6433, 30.2362, 1.4988]
    normal: [0.9846, 0.1751, 0.0]
    stamp: 8396.7
    reprojection_error_px: 0.444
