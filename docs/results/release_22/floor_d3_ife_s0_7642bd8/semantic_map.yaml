format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '2.902'
  text_confidence: 1.0
  position: [15.1672, 31.9458, 1.5069]
  normal: [0.0311, -0.9975, 0.0639]
  orientation: [0.684052, 0.010669, 0.011374, 0.729266]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 196.9
  last_seen: 196.9
  observations:
  - text: '2.902'
    confidence: 0.96
    position: [15.1672, 31.9458, 1.5069]
    normal: [0.0311, -0.9975, 0.0639]
    stamp: 196.9
    reprojection_error_px: 1.373
- id: placard_1
  text: '2.305'
  text_confidence: 1.0
  position: [19.3804, 24.26, 1.5004]
  normal: [0.9959, 0.0844, 0.0323]
  orientation: [0.470653, 0.51221, 0.529006, 0.486086]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 354.8
  last_seen: 354.8
  observations:
  - text: '2.305'
    confidence: 0.96
    position: [19.3804, 24.26, 1.5004]
    normal: [0.9959, 0.0844, 0.0323]
    stamp: 354.8
    reprojection_error_px: 0.12
- id: placard_2
  text: '2.303'
  text_confidence: 1.0
  position: [19.8173, 17.6726, 1.5047]
  normal: [0.998, 0.0567, -0.0287]
  orientation: [0.492547, 0.521316, 0.506539, 0.478587]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 436.7
  last_seen: 436.7
  observations:
  - text: '2.303'
    confidence: 0.96
    position: [19.8173, 17.6726, 1.5047]
    normal: [0.998, 0.0567, -0.0287]
    stamp: 436.7
    reprojection_error_px: 0.082
- id: placard_3
  text: 2.304A
  text_confidence: 1.0
  position: [21.8876, 16.0035, 1.5064]
  normal: [-0.9871, -0.0678, 0.1447]
  orientation: [0.477985, -0.446287, -0.516307, 0.552978]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 484.1
  last_seen: 484.1
  observations:
  - text: 2.304A
    confidence: 0.91
    position: [21.8876, 16.0035, 1.5064]
    normal: [-0.9871, -0.0678, 0.1447]
    stamp: 484.1
    reprojection_error_px: 0.246
- id: placard_4
  text: '2.301'
  text_confidence: 1.0
  position: [20.4164, 8.0927, 1.5048]
  normal: [0.998, 0.0582, -0.0251]
  orientation: [0.491269, 0.520779, 0.507861, 0.479083]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 744.5
  last_seen: 744.5
  observations:
  - text: '2.301'
    confidence: 0.95
    position: [20.4164, 8.0927, 1.5048]
    normal: [0.998, 0.0582, -0.0251]
    stamp: 744.5
    reprojection_error_px: 0.352
- id: placard_5
  text: '2.306'
  text_confidence: 1.0
  position: [20.8939, 5.3264, 1.5027]
  normal: [-0.019, 0.9995, 0.0239]
  orientation: [-0.006627, 0.69858, 0.715469, -0.006787]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 755.4
  last_seen: 755.4
  observations:
  - text: '2.306'
    confidence: 0.96
    position: [20.8939, 5.3264, 1.5027]
    normal: [-0.019, 0.9995, 0.0239]
    stamp: 755.4
    reprojection_error_px: 1.062
- id: placard_6
  text: '2.302'
  text_confidence: 1.0
  position: [22.4079, 8.6207, 1.5099]
  normal: [-0.9508, -0.233, -0.2041]
  orientation: [0.610462, -0.478946, -0.389388, 0.496311]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 770.5
  last_seen: 770.5
  observations:
  - text: '2.302'
    confidence: 0.58
    position: [22.4079, 8.6207, 1.5099]
    normal: [-0.9508, -0.233, -0.2041]
    stamp: 770.5
    reprojection_error_px: 1.035
- id: placard_7
  text: '2.905'
  text_confidence: 1.0
  position: [27.1311, 29.7141, 1.5052]
  normal: [-0.0918, 0.9936, -0.0661]
  orientation: [-0.033606, 0.729343, 0.682598, -0.031452]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1294.1
  last_seen: 1294.1
  observations:
  - text: '2.905'
    confidence: 0.96
    position: [27.1311, 29.7141, 1.5052]
    normal: [-0.0918, 0.9936, -0.0661]
    stamp: 1294.1
    reprojection_error_px: 0.193
- id: placard_8
  text: 2.907B
  text_confidence: 1.0
  position: [36.9137, 30.3313, 1.5166]
  normal: [-0.0717, 0.996, 0.0537]
  orientation: [-0.024726, 0.687404, 0.725385, -0.026093]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1448.4
  last_seen: 1448.4
  observations:
  - text: 2.907B
    confidence: 0.92
    position: [36.9137, 30.3313, 1.5166]
    normal: [-0.0717, 0.996, 0.0537]
    stamp: 1448.4
    reprojection_error_px: 0.083
- id: placard_9
  text: '2.909'
  text_confidence: 1.0
  position: [45.4454, 30.9172, 1.5046]
  normal: [-0.0582, 0.998, -0.0261]
  orientation: [-0.020845, 0.715985, 0.697509, -0.020307]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1593.2
  last_seen: 1593.2
  observations:
  - text: '2.909'
    confidence: 0.96
    position: [45.4454, 30.9172, 1.5046]
    normal: [-0.0582, 0.998, -0.0261]
    stamp: 1593.2
    reprojection_error_px: 0.196
- id: placard_10
  text: '2.906'
  text_confidence: 1.0
  position: [56.2864, 34.5872, 1.5047]
  normal: [0.0682, -0.9976, -0.0097]
  orientation: [0.710123, 0.02425, 0.024016, 0.70325]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1702.5
  last_seen: 1702.5
  observations:
  - text: '2.906'
    confidence: 0.96
    position: [56.2864, 34.5872, 1.5047]
    normal: [0.0682, -0.9976, -0.0097]
    stamp: 1702.5
    reprojection_error_px: 0.238
- id: placard_11
  text: '2.906'
  text_confidence: 1.0
  position: [59.7718, 34.8395, 1.5048]
  normal: [0.0685, -0.9974, -0.0225]
  orientation: [0.714583, 0.024493, 0.023949, 0.698711]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2190.0
  last_seen: 2190.0
  observations:
  - text: '2.906'
    confidence: 0.95
    position: [59.7718, 34.8395, 1.5048]
    normal: [0.0685, -0.9974, -0.0225]
    stamp: 2190.0
    reprojection_error_px: 0.061
- id: placard_12
  text: '2.911'
  text_confidence: 1.0
  position: [70.2425, 32.5167, 1.5055]
  normal: [-0.0717, 0.9957, 0.0582]
  orientation: [-0.024644, 0.685791, 0.726912, -0.026122]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2218.8
  last_seen: 2218.8
  observations:
  - text: '2.911'
    confidence: 0.95
    position: [70.2425, 32.5167, 1.5055]
    normal: [-0.0717, 0.9957, 0.0582]
    stamp: 2218.8
    reprojection_error_px: 1.251
- id: placard_13
  text: '2.913'
  text_confidence: 1.0
  position: [75.3813, 32.8656, 1.5051]
  normal: [-0.0514, 0.9962, 0.0703]
  orientation: [-0.017583, 0.681567, 0.731301, -0.018866]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2252.7
  last_seen: 2252.7
  observations:
  - text: '2.913'
    confidence: 0.89
    position: [75.3813, 32.8656, 1.5051]
    normal: [-0.0514, 0.9962, 0.0703]
    stamp: 2252.7
    reprojection_error_px: 1.779
- id: placard_14
  text: '2.908'
  text_confidence: 1.0
  position: [76.3952, 35.8181, 1.4976]
  normal: [0.0706, -0.9975, 0.004]
  orientation: [0.705247, 0.02493, 0.02503, 0.708081]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2279.2
  last_seen: 2279.2
  observations:
  - text: '2.908'
    confidence: 0.95
    position: [76.3952, 35.8181, 1.4976]
    normal: [0.0706, -0.9975, 0.004]
    stamp: 2279.2
    reprojection_error_px: 0.017
- id: placard_15
  text: '2.913'
  text_confidence: 1.0
  position: [80.0162, 33.2082, 1.5084]
  normal: [-0.0448, 0.9906, 0.1295]
  orientation: [-0.014904, 0.65958, 0.751294, -0.016977]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2405.1
  last_seen: 2405.1
  observations:
  - text: '2.913'
    confidence: 0.96
    position: [80.0162, 33.2082, 1.5084]
    normal: [-0.0448, 0.9906, 0.1295]
    stamp: 2405.1
    reprojection_error_px: 0.232
- id: placard_16
  text: '2.912'
  text_confidence: 1.0
  position: [84.5402, 34.0873, 1.5058]
  normal: [-0.9913, -0.0549, 0.1195]
  orientation: [0.481981, -0.456012, -0.514187, 0.543469]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2462.6
  last_seen: 2462.6
  observations:
  - text: '2.912'
    confidence: 0.96
    position: [84.5402, 34.0873, 1.5058]
    normal: [-0.9913, -0.0549, 0.1195]
    stamp: 2462.6
    reprojection_error_px: 0.866
- id: placard_17
  text: 2.101C
  text_confidence: 0.0
  position: [69.5858, 54.551, 1.5337]
  normal: [0.9902, 0.0202, -0.1384]
  orientation: [0.528005, 0.538894, 0.468826, 0.459354]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3009.6
  last_seen: 3009.6
  observations:
  - text: 2.101C
    confidence: 0.0
    position: [69.5858, 54.551, 1.5337]
    normal: [0.9902, 0.0202, -0.1384]
    stamp: 3009.6
    reprojection_error_px: 0.223
- id: placard_18
  text: '2.102'
  text_confidence: 1.0
  position: [72.1907, 55.384, 1.5049]
  normal: [-0.9978, -0.0662, -0.0083]
  orientation: [0.518414, -0.485164, -0.481166, 0.514142]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3019.0
  last_seen: 3019.0
  observations:
  - text: '2.102'
    confidence: 0.94
    position: [72.1907, 55.384, 1.5049]
    normal: [-0.9978, -0.0662, -0.0083]
    stamp: 3019.0
    reprojection_error_px: 0.013
- id: placard_19
  text: 2.101C
  text_confidence: 1.0
  position: [69.4635, 58.1143, 1.5056]
  normal: [0.9979, 0.0501, 0.0398]
  orientation: [0.477496, 0.502089, 0.52249, 0.496898]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3103.9
  last_seen: 3103.9
  observations:
  - text: 2.101C
    confidence: 0.91
    position: [69.4635, 58.1143, 1.5056]
    normal: [0.9979, 0.0501, 0.0398]
    stamp: 3103.9
    reprojection_error_px: 1.436
- id: placard_20
  text: '2.104'
  text_confidence: 1.0
  position: [69.8957, 60.3404, 1.5046]
  normal: [0.0612, -0.9981, 0.0055]
  orientation: [0.70484, 0.021595, 0.021714, 0.708705]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3112.5
  last_seen: 3112.5
  observations:
  - text: '2.104'
    confidence: 0.67
    position: [69.8957, 60.3404, 1.5046]
    normal: [0.0612, -0.9981, 0.0055]
    stamp: 3112.5
    reprojection_error_px: 1.225
- id: placard_21
  text: '2.902'
  text_confidence: 1.0
  position: [10.2782, 31.5796, 1.5012]
  normal: [-0.1962, -0.8099, -0.5528]
  orientation: [0.874915, -0.104451, -0.056056, 0.469544]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4688.8
  last_seen: 4688.8
  observations:
  - text: '2.902'
    confidence: 0.56
    position: [10.2782, 31.5796, 1.5012]
    normal: [-0.1962, -0.8099, -0.5528]
    stamp: 4688.8
    reprojection_error_px: 1.54
- id: placard_22
  text: '2.910'
  text_confidence: 1.0
  position: [8.0667, 30.993, 1.5047]
  normal: [0.9977, 0.0629, -0.024]
  orientation: [0.489775, 0.521641, 0.50928, 0.478168]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4697.1
  last_seen: 4697.1
  observations:
  - text: '2.910'
    confidence: 0.95
    position: [8.0667, 30.993, 1.5047]
    normal: [0.9977, 0.0629, -0.024]
    stamp: 4697.1
    reprojection_error_px: 0.042
- id: placard_23
  text: '2.901'
  text_confidence: 1.0
  position: [8.523, 28.5179, 1.5023]
  normal: [0.0576, 0.9323, -0.3571]
  orientation: [0.025404, 0.823363, 0.566677, 0.017484]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4707.9
  last_seen: 4707.9
  observations:
  - text: '2.901'
    confidence: 0.95
    position: [8.523, 28.5179, 1.5023]
    normal: [0.0576, 0.9323, -0.3571]
    stamp: 4707.9
    reprojection_error_px: 0.59
- id: placard_24
  text: '2.404'
  text_confidence: 1.0
  position: [40.5422, 58.7493, 1.5049]
  normal: [-0.9977, -0.0669, -0.008]
  orientation: [0.51854, -0.484912, -0.481026, 0.514384]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5501.7
  last_seen: 5501.7
  observations:
  - text: '2.404'
    confidence: 0.95
    position: [40.5422, 58.7493, 1.5049]
    normal: [-0.9977, -0.0669, -0.008]
    stamp: 5501.7
    reprojection_error_px: 0.244
- id: placard_25
  text: '2.401'
  text_confidence: 1.0
  position: [37.8184, 61.2781, 1.5048]
  normal: [0.998, 0.0616, -0.0134]
  orientation: [0.487595, 0.518615, 0.511701, 0.481095]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5516.8
  last_seen: 5516.8
  observations:
  - text: '2.401'
    confidence: 0.96
    position: [37.8184, 61.2781, 1.5048]
    normal: [0.998, 0.0616, -0.0134]
    stamp: 5516.8
    reprojection_error_px: 0.022
- id: placard_26
  text: '2.406'
  text_confidence: 1.0
  position: [39.6131, 63.7427, 1.5049]
  normal: [0.0627, -0.998, 0.0117]
  orientation: [0.702613, 0.022058, 0.022317, 0.71088]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5650.5
  last_seen: 5650.5
  observations:
  - text: '2.406'
    confidence: 0.54
    position: [39.6131, 63.7427, 1.5049]
    normal: [0.0627, -0.998, 0.0117]
    stamp: 5650.5
    reprojection_error_px: 1.35
- id: placard_27
  text: '2.404'
  text_confidence: 1.0
  position: [40.8424, 53.6032, 1.5058]
  normal: [-0.9973, -0.0734, 0.0054]
  orientation: [0.51664, -0.480005, -0.482584, 0.519415]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6124.8
  last_seen: 6124.8
  observations:
  - text: '2.404'
    confidence: 0.95
    position: [40.8424, 53.6032, 1.5058]
    normal: [-0.9973, -0.0734, 0.0054]
    stamp: 6124.8
    reprojection_error_px: 0.877
- id: placard_28
  text: '2.402'
  text_confidence: 1.0
  position: [41.0399, 50.6632, 1.5053]
  normal: [-0.9981, -0.0532, 0.031]
  orientation: [0.505117, -0.478932, -0.493998, 0.521007]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6138.3
  last_seen: 6138.3
  observations:
  - text: '2.402'
    confidence: 0.93
    position: [41.0399, 50.6632, 1.5053]
    normal: [-0.9981, -0.0532, 0.031]
    stamp: 6138.3
    reprojection_error_px: 1.703
