format_version: 1
frame_id: map
placards:
- id: placard_0
  text: 2.904A
  text_confidence: 1.0
  position: [19.6607, 32.1683, 1.5002]
  normal: [0.0649, -0.9979, 0.0]
  orientation: [0.706734, 0.022949, 0.022949, 0.706734]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 12.2
  last_seen: 12.2
  observations:
  - text: 2.904A
    confidence: 0.91
    position: [19.6607, 32.1683, 1.5002]
    normal: [0.0649, -0.9979, 0.0]
    stamp: 12.2
    reprojection_error_px: 0.234
- id: placard_1
  text: '2.903'
  text_confidence: 1.0
  position: [17.7024, 29.1364, 1.4988]
  normal: [-0.0615, 0.9981, 0.0]
  orientation: [-0.021769, 0.706772, 0.706772, -0.021769]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 24.8
  last_seen: 24.8
  observations:
  - text: '2.903'
    confidence: 0.66
    position: [17.7024, 29.1364, 1.4988]
    normal: [-0.0615, 0.9981, 0.0]
    stamp: 24.8
    reprojection_error_px: 1.299
- id: placard_2
  text: '2.902'
  text_confidence: 1.0
  position: [15.1663, 31.9226, 1.4989]
  normal: [0.0641, -0.9979, 0.0]
  orientation: [0.706744, 0.022657, 0.022657, 0.706744]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 58.5
  last_seen: 58.5
  observations:
  - text: '2.902'
    confidence: 0.96
    position: [15.1663, 31.9226, 1.4989]
    normal: [0.0641, -0.9979, 0.0]
    stamp: 58.5
    reprojection_error_px: 0.641
- id: placard_3
  text: '2.905'
  text_confidence: 1.0
  position: [27.1344, 29.7368, 1.4989]
  normal: [-0.0651, 0.9979, 0.0]
  orientation: [-0.02302, 0.706732, 0.706732, -0.02302]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 295.7
  last_seen: 295.7
  observations:
  - text: '2.905'
    confidence: 0.96
    position: [27.1344, 29.7368, 1.4989]
    normal: [-0.0651, 0.9979, 0.0]
    stamp: 295.7
    reprojection_error_px: 0.151
- id: placard_4
  text: 2.907B
  text_confidence: 0.0
  position: [36.9138, 30.3845, 1.5001]
  normal: [-0.0577, 0.9983, 0.0]
  orientation: [-0.020407, 0.706812, 0.706812, -0.020407]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 446.3
  last_seen: 446.3
  observations:
  - text: 2.907B
    confidence: 0.0
    position: [36.9138, 30.3845, 1.5001]
    normal: [-0.0577, 0.9983, 0.0]
    stamp: 446.3
    reprojection_error_px: 0.601
- id: placard_5
  text: '2.305'
  text_confidence: 1.0
  position: [19.3857, 24.2599, 1.4986]
  normal: [0.9979, 0.064, 0.0]
  orientation: [0.483726, 0.515761, 0.515761, 0.483726]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 631.0
  last_seen: 631.0
  observations:
  - text: '2.305'
    confidence: 0.96
    position: [19.3857, 24.2599, 1.4986]
    normal: [0.9979, 0.064, 0.0]
    stamp: 631.0
    reprojection_error_px: 0.098
- id: placard_6
  text: '2.902'
  text_confidence: 1.0
  position: [10.2797, 31.5713, 1.4989]
  normal: [0.065, -0.9979, 0.0]
  orientation: [0.706733, 0.023002, 0.023002, 0.706733]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 797.6
  last_seen: 797.6
  observations:
  - text: '2.902'
    confidence: 0.95
    position: [10.2797, 31.5713, 1.4989]
    normal: [0.065, -0.9979, 0.0]
    stamp: 797.6
    reprojection_error_px: 0.21
- id: placard_7
  text: '2.910'
  text_confidence: 0.0
  position: [8.0866, 30.9995, 1.4998]
  normal: [0.9976, 0.0698, 0.0]
  orientation: [0.48224, 0.517151, 0.517151, 0.48224]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 805.3
  last_seen: 805.3
  observations:
  - text: '2.910'
    confidence: 0.0
    position: [8.0866, 30.9995, 1.4998]
    normal: [0.9976, 0.0698, 0.0]
    stamp: 805.3
    reprojection_error_px: 0.185
- id: placard_8
  text: '2.901'
  text_confidence: 1.0
  position: [8.5212, 28.5372, 1.5]
  normal: [-0.0632, 0.998, 0.0]
  orientation: [-0.02234, 0.706754, 0.706754, -0.02234]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 851.0
  last_seen: 851.0
  observations:
  - text: '2.901'
    confidence: 0.95
    position: [8.5212, 28.5372, 1.5]
    normal: [-0.0632, 0.998, 0.0]
    stamp: 851.0
    reprojection_error_px: 0.205
- id: placard_9
  text: '2.303'
  text_confidence: 1.0
  position: [19.8369, 17.6755, 1.4989]
  normal: [0.9977, 0.0673, 0.0]
  orientation: [0.482893, 0.516541, 0.516541, 0.482893]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1359.5
  last_seen: 1359.5
  observations:
  - text: '2.303'
    confidence: 0.96
    position: [19.8369, 17.6755, 1.4989]
    normal: [0.9977, 0.0673, 0.0]
    stamp: 1359.5
    reprojection_error_px: 0.939
- id: placard_10
  text: 2.304A
  text_confidence: 1.0
  position: [21.8683, 16.0021, 1.4987]
  normal: [-0.9979, -0.0645, 0.0]
  orientation: [0.515867, -0.483613, -0.483613, 0.515867]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1409.3
  last_seen: 1409.3
  observations:
  - text: 2.304A
    confidence: 0.87
    position: [21.8683, 16.0021, 1.4987]
    normal: [-0.9979, -0.0645, 0.0]
    stamp: 1409.3
    reprojection_error_px: 0.221
- id: placard_11
  text: '2.302'
  text_confidence: 0.0
  position: [22.3716, 8.6133, 1.4996]
  normal: [-0.9975, -0.0701, 0.0]
  orientation: [0.517217, -0.482168, -0.482168, 0.517217]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1655.9
  last_seen: 1655.9
  observations:
  - text: '2.302'
    confidence: 0.0
    position: [22.3716, 8.6133, 1.4996]
    normal: [-0.9975, -0.0701, 0.0]
    stamp: 1655.9
    reprojection_error_px: 0.707
- id: placard_12
  text: '2.306'
  text_confidence: 1.0
  position: [20.8965, 5.3381, 1.499]
  normal: [-0.0634, 0.998, 0.0]
  orientation: [-0.022429, 0.706751, 0.706751, -0.022429]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1666.6
  last_seen: 1666.6
  observations:
  - text: '2.306'
    confidence: 0.96
    position: [20.8965, 5.3381, 1.499]
    normal: [-0.0634, 0.998, 0.0]
    stamp: 1666.6
    reprojection_error_px: 0.787
- id: placard_13
  text: '2.301'
  text_confidence: 1.0
  position: [20.437, 8.0942, 1.4992]
  normal: [0.998, 0.0633, 0.0]
  orientation: [0.483913, 0.515585, 0.515585, 0.483913]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1700.6
  last_seen: 1700.6
  observations:
  - text: '2.301'
    confidence: 0.96
    position: [20.437, 8.0942, 1.4992]
    normal: [0.998, 0.0633, 0.0]
    stamp: 1700.6
    reprojection_error_px: 0.952
- id: placard_14
  text: '2.909'
  text_confidence: 1.0
  position: [45.443, 30.9365, 1.4982]
  normal: [-0.0641, 0.9979, 0.0]
  orientation: [-0.022679, 0.706743, 0.706743, -0.022679]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2548.6
  last_seen: 2548.6
  observations:
  - text: '2.909'
    confidence: 0.96
    position: [45.443, 30.9365, 1.4982]
    normal: [-0.0641, 0.9979, 0.0]
    stamp: 2548.6
    reprojection_error_px: 0.286
- id: placard_15
  text: '2.906'
  text_confidence: 1.0
  position: [56.2821, 34.5683, 1.4986]
  normal: [0.0658, -0.9978, 0.0]
  orientation: [0.706724, 0.023261, 0.023261, 0.706724]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2825.9
  last_seen: 2825.9
  observations:
  - text: '2.906'
    confidence: 0.96
    position: [56.2821, 34.5683, 1.4986]
    normal: [0.0658, -0.9978, 0.0]
    stamp: 2825.9
    reprojection_error_px: 0.369
- id: placard_16
  text: '2.906'
  text_confidence: 1.0
  position: [59.7731, 34.8194, 1.4985]
  normal: [0.0659, -0.9978, 0.0]
  orientation: [0.706723, 0.023307, 0.023307, 0.706723]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3038.9
  last_seen: 3038.9
  observations:
  - text: '2.906'
    confidence: 0.96
    position: [59.7731, 34.8194, 1.4985]
    normal: [0.0659, -0.9978, 0.0]
    stamp: 3038.9
    reprojection_error_px: 0.233
- id: placard_17
  text: '2.911'
  text_confidence: 1.0
  position: [70.2415, 32.5363, 1.498]
  normal: [-0.0644, 0.9979, 0.0]
  orientation: [-0.022768, 0.70674, 0.70674, -0.022768]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3098.9
  last_seen: 3098.9
  observations:
  - text: '2.911'
    confidence: 0.96
    position: [70.2415, 32.5363, 1.498]
    normal: [-0.0644, 0.9979, 0.0]
    stamp: 3098.9
    reprojection_error_px: 0.221
- id: placard_18
  text: '2.913'
  text_confidence: 1.0
  position: [75.3799, 32.8838, 1.4986]
  normal: [-0.0608, 0.9982, 0.0]
  orientation: [-0.021504, 0.70678, 0.70678, -0.021504]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3137.8
  last_seen: 3137.8
  observations:
  - text: '2.913'
    confidence: 0.57
    position: [75.3799, 32.8838, 1.4986]
    normal: [-0.0608, 0.9982, 0.0]
    stamp: 3137.8
    reprojection_error_px: 1.035
- id: placard_19
  text: '2.102'
  text_confidence: 0.0
  position: [72.1705, 55.3848, 1.499]
  normal: [-0.9984, -0.0567, 0.0]
  orientation: [0.513989, -0.485609, -0.485609, 0.513989]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3539.5
  last_seen: 3539.5
  observations:
  - text: '2.102'
    confidence: 0.0
    position: [72.1705, 55.3848, 1.499]
    normal: [-0.9984, -0.0567, 0.0]
    stamp: 3539.5
    reprojection_error_px: 0.35
- id: placard_20
  text: 2.101C
  text_confidence: 1.0
  position: [69.4839, 58.1149, 1.4988]
  normal: [0.9982, 0.0595, 0.0]
  orientation: [0.484909, 0.514649, 0.514649, 0.484909]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3552.6
  last_seen: 3552.6
  observations:
  - text: 2.101C
    confidence: 0.92
    position: [69.4839, 58.1149, 1.4988]
    normal: [0.9982, 0.0595, 0.0]
    stamp: 3552.6
    reprojection_error_px: 1.601
- id: placard_21
  text: '2.908'
  text_confidence: 1.0
  position: [76.3922, 35.8195, 1.4989]
  normal: [0.0642, -0.9979, 0.0]
  orientation: [0.706743, 0.022694, 0.022694, 0.706743]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4419.1
  last_seen: 4419.1
  observations:
  - text: '2.908'
    confidence: 0.96
    position: [76.3922, 35.8195, 1.4989]
    normal: [0.0642, -0.9979, 0.0]
    stamp: 4419.1
    reprojection_error_px: 0.288
- id: placard_22
  text: '2.913'
  text_confidence: 0.0
  position: [80.0203, 33.2342, 1.4999]
  normal: [-0.0562, 0.9984, 0.0]
  orientation: [-0.01989, 0.706827, 0.706827, -0.01989]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4552.1
  last_seen: 4552.1
  observations:
  - text: '2.913'
    confidence: 0.0
    position: [80.0203, 33.2342, 1.4999]
    normal: [-0.0562, 0.9984, 0.0]
    stamp: 4552.1
    reprojection_error_px: 1.077
- id: placard_23
  text: '2.912'
  text_confidence: 1.0
  position: [84.5214, 34.0859, 1.4986]
  normal: [-0.998, -0.0638, 0.0]
  orientation: [0.515692, -0.4838, -0.4838, 0.515692]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4567.2
  last_seen: 4567.2
  observations:
  - text: '2.912'
    confidence: 0.96
    position: [84.5214, 34.0859, 1.4986]
    normal: [-0.998, -0.0638, 0.0]
    stamp: 4567.2
    reprojection_error_px: 0.339
- id: placard_24
  text: 2.101C
  text_confidence: 0.0
  position: [69.688, 54.5744, 1.5003]
  normal: [0.9975, 0.0714, 0.0]
  orientation: [0.481829, 0.517533, 0.517533, 0.481829]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4813.8
  last_seen: 4813.8
  observations:
  - text: 2.101C
    confidence: 0.0
    position: [69.688, 54.5744, 1.5003]
    normal: [0.9975, 0.0714, 0.0]
    stamp: 4813.8
    reprojection_error_px: 0.54
- id: placard_25
  text: '2.104'
  text_confidence: 0.0
  position: [69.8992, 60.3222, 1.4999]
  normal: [0.0515, -0.9987, 0.0]
  orientation: [0.706872, 0.018223, 0.018223, 0.706872]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4895.1
  last_seen: 4895.1
  observations:
  - text: '2.104'
    confidence: 0.0
    position: [69.8992, 60.3222, 1.4999]
    normal: [0.0515, -0.9987, 0.0]
    stamp: 4895.1
    reprojection_error_px: 0.63
- id: placard_26
  text: '2.404'
  text_confidence: 1.0
  position: [40.5219, 58.7469, 1.4993]
  normal: [-0.9978, -0.0657, 0.0]
  orientation: [0.516167, -0.483292, -0.483292, 0.516167]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5667.5
  last_seen: 5667.5
  observations:
  - text: '2.404'
    confidence: 0.93
    position: [40.5219, 58.7469, 1.4993]
    normal: [-0.9978, -0.0657, 0.0]
    stamp: 5667.5
    reprojection_error_px: 1.43
- id: placard_27
  text: '2.401'
  text_confidence: 1.0
  position: [37.8386, 61.2789, 1.4986]
  normal: [0.998, 0.0629, 0.0]
  orientation: [0.484021, 0.515484, 0.515484, 0.484021]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5680.5
  last_seen: 5680.5
  observations:
  - text: '2.401'
    confidence: 0.96
    position: [37.8386, 61.2789, 1.4986]
    normal: [0.998, 0.0629, 0.0]
    stamp: 5680.5
    reprojection_error_px: 0.892
- id: placard_28
  text: '2.406'
  text_confidence: 1.0
  position: [39.6146, 63.7228, 1.499]
  normal: [0.0657, -0.9978, 0.0]
  orientation: [0.706725, 0.023234, 0.023234, 0.706725]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5755.7
  last_seen: 5755.7
  observations:
  - text: '2.406'
    confidence: 0.95
    position: [39.6146, 63.7228, 1.499]
    normal: [0.0657, -0.9978, 0.0]
    stamp: 5755.7
    reprojection_error_px: 1.31
- id: placard_29
  text: '2.404'
  text_confidence: 1.0
  position: [40.8195, 53.6056, 1.4995]
  normal: [-0.9979, -0.0646, 0.0]
  orientation: [0.515897, -0.483581, -0.483581, 0.515897]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5896.4
  last_seen: 5896.4
  observations:
  - text: '2.404'
    confidence: 0.96
    position: [40.8195, 53.6056, 1.4995]
    normal: [-0.9979, -0.0646, 0.0]
    stamp: 5896.4
    reprojection_error_px: 1.467
- id: placard_30
  text: '2.402'
  text_confidence: 1.0
  position: [41.02, 50.6622, 1.4989]
  normal: [-0.998, -0.0637, 0.0]
  orientation: [0.515678, -0.483815, -0.483815, 0.515678]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6675.9
  last_seen: 6675.9
  observations:
  - text: '2.402'
    confidence: 0.96
    position: [41.02, 50.6622, 1.4989]
    normal: [-0.998, -0.0637, 0.0]
    stamp: 6675.9
    reprojection_error_px: 0.731
