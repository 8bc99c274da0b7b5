format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '4.508'
  text_confidence: 1.0
  position: [36.2047, 9.8716, 1.5052]
  normal: [0.141, -0.9898, 0.0191]
  orientation: [0.698565, 0.049503, 0.050458, 0.712047]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5.3
  last_seen: 5.3
  observations:
  - text: '4.508'
    confidence: 0.96
    position: [36.2047, 9.8716, 1.5052]
    normal: [0.141, -0.9898, 0.0191]
    stamp: 5.3
    reprojection_error_px: 0.147
- id: placard_1
  text: '4.507'
  text_confidence: 1.0
  position: [38.0224, 7.3595, 1.5057]
  normal: [-0.1288, 0.988, 0.0857]
  orientation: [-0.043789, 0.674711, 0.735235, -0.047717]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 19.0
  last_seen: 19.0
  observations:
  - text: '4.507'
    confidence: 0.96
    position: [38.0224, 7.3595, 1.5057]
    normal: [-0.1288, 0.988, 0.0857]
    stamp: 19.0
    reprojection_error_px: 0.909
- id: placard_2
  text: 4.509A
  text_confidence: 1.0
  position: [39.4575, 7.5642, 1.5038]
  normal: [-0.139, 0.9903, 0.0058]
  orientation: [-0.049117, 0.703323, 0.707449, -0.049405]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 29.2
  last_seen: 29.2
  observations:
  - text: 4.509A
    confidence: 0.9
    position: [39.4575, 7.5642, 1.5038]
    normal: [-0.139, 0.9903, 0.0058]
    stamp: 29.2
    reprojection_error_px: 0.121
- id: placard_3
  text: '4.506'
  text_confidence: 1.0
  position: [31.1031, 9.171, 1.5045]
  normal: [0.1446, -0.9881, -0.0528]
  orientation: [0.723626, 0.05267, 0.049958, 0.686364]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 251.2
  last_seen: 251.2
  observations:
  - text: '4.506'
    confidence: 0.96
    position: [31.1031, 9.171, 1.5045]
    normal: [0.1446, -0.9881, -0.0528]
    stamp: 251.2
    reprojection_error_px: 0.093
- id: placard_4
  text: '4.505'
  text_confidence: 1.0
  position: [33.0159, 6.6936, 1.5047]
  normal: [-0.1328, 0.9908, -0.0245]
  orientation: [-0.047645, 0.714127, 0.696844, -0.046492]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 262.2
  last_seen: 262.2
  observations:
  - text: '4.505'
    confidence: 0.96
    position: [33.0159, 6.6936, 1.5047]
    normal: [-0.1328, 0.9908, -0.0245]
    stamp: 262.2
    reprojection_error_px: 0.495
- id: placard_5
  text: '4.506'
  text_confidence: 1.0
  position: [28.3347, 8.7707, 1.5039]
  normal: [0.1441, -0.9892, -0.0265]
  orientation: [0.714544, 0.051767, 0.050413, 0.695849]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 314.4
  last_seen: 314.4
  observations:
  - text: '4.506'
    confidence: 0.96
    position: [28.3347, 8.7707, 1.5039]
    normal: [0.1441, -0.9892, -0.0265]
    stamp: 314.4
    reprojection_error_px: 0.411
- id: placard_6
  text: '4.504'
  text_confidence: 1.0
  position: [23.3302, 8.072, 1.5047]
  normal: [0.1419, -0.9898, -0.0083]
  orientation: [0.708249, 0.050506, 0.050087, 0.70237]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 332.0
  last_seen: 332.0
  observations:
  - text: '4.504'
    confidence: 0.96
    position: [23.3302, 8.072, 1.5047]
    normal: [0.1419, -0.9898, -0.0083]
    stamp: 332.0
    reprojection_error_px: 0.931
- id: placard_7
  text: '4.503'
  text_confidence: 1.0
  position: [26.972, 5.7967, 1.5092]
  normal: [-0.116, 0.9932, -0.0121]
  orientation: [-0.041327, 0.710153, 0.701646, -0.040832]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 371.5
  last_seen: 371.5
  observations:
  - text: '4.503'
    confidence: 0.94
    position: [26.972, 5.7967, 1.5092]
    normal: [-0.116, 0.9932, -0.0121]
    stamp: 371.5
    reprojection_error_px: 1.465
- id: placard_8
  text: '4.502'
  text_confidence: 1.0
  position: [17.9333, 7.3215, 1.5046]
  normal: [0.1371, -0.9903, -0.0229]
  orientation: [0.713479, 0.049154, 0.04804, 0.697298]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 724.5
  last_seen: 724.5
  observations:
  - text: '4.502'
    confidence: 0.96
    position: [17.9333, 7.3215, 1.5046]
    normal: [0.1371, -0.9903, -0.0229]
    stamp: 724.5
    reprojection_error_px: 0.366
- id: placard_9
  text: '4.501'
  text_confidence: 1.0
  position: [17.7204, 4.5074, 1.5044]
  normal: [-0.1408, 0.9894, -0.0342]
  orientation: [-0.050777, 0.717293, 0.693185, -0.049071]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 901.2
  last_seen: 901.2
  observations:
  - text: '4.501'
    confidence: 0.95
    position: [17.7204, 4.5074, 1.5044]
    normal: [-0.1408, 0.9894, -0.0342]
    stamp: 901.2
    reprojection_error_px: 0.173
- id: placard_10
  text: '4.502'
  text_confidence: 1.0
  position: [13.3304, 6.6802, 1.5065]
  normal: [0.1425, -0.9897, -0.0122]
  orientation: [0.709601, 0.05083, 0.050212, 0.700972]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1172.6
  last_seen: 1172.6
  observations:
  - text: '4.502'
    confidence: 0.96
    position: [13.3304, 6.6802, 1.5065]
    normal: [0.1425, -0.9897, -0.0122]
    stamp: 1172.6
    reprojection_error_px: 0.388
- id: placard_11
  text: '4.524'
  text_confidence: 1.0
  position: [11.6668, 4.331, 1.5086]
  normal: [0.9805, 0.1926, 0.0393]
  orientation: [0.440304, 0.535236, 0.556707, 0.457966]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1182.4
  last_seen: 1182.4
  observations:
  - text: '4.524'
    confidence: 0.95
    position: [11.6668, 4.331, 1.5086]
    normal: [0.9805, 0.1926, 0.0393]
    stamp: 1182.4
    reprojection_error_px: 0.03
- id: placard_12
  text: '4.510'
  text_confidence: 1.0
  position: [45.1646, 11.1352, 1.5087]
  normal: [0.3477, -0.8889, -0.2984]
  orientation: [0.791767, 0.149339, 0.109778, 0.582024]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1569.6
  last_seen: 1569.6
  observations:
  - text: '4.510'
    confidence: 0.73
    position: [45.1646, 11.1352, 1.5087]
    normal: [0.3477, -0.8889, -0.2984]
    stamp: 1569.6
    reprojection_error_px: 0.627
- id: placard_13
  text: '4.511'
  text_confidence: 1.0
  position: [50.1499, 9.0576, 1.5051]
  normal: [-0.136, 0.9903, 0.0274]
  orientation: [-0.047535, 0.695737, 0.715055, -0.048855]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1883.4
  last_seen: 1883.4
  observations:
  - text: '4.511'
    confidence: 0.95
    position: [50.1499, 9.0576, 1.5051]
    normal: [-0.136, 0.9903, 0.0274]
    stamp: 1883.4
    reprojection_error_px: 0.704
- id: placard_14
  text: '4.510'
  text_confidence: 1.0
  position: [50.467, 11.8767, 1.5058]
  normal: [0.143, -0.9889, -0.0416]
  orientation: [0.719805, 0.051768, 0.049657, 0.69046]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1894.6
  last_seen: 1894.6
  observations:
  - text: '4.510'
    confidence: 0.94
    position: [50.467, 11.8767, 1.5058]
    normal: [0.143, -0.9889, -0.0416]
    stamp: 1894.6
    reprojection_error_px: 0.081
- id: placard_15
  text: 4.513A
  text_confidence: 1.0
  position: [55.7948, 9.857, 1.5067]
  normal: [-0.124, 0.9841, 0.1275]
  orientation: [-0.041355, 0.659212, 0.749346, -0.04701]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1912.8
  last_seen: 1912.8
  observations:
  - text: 4.513A
    confidence: 0.92
    position: [55.7948, 9.857, 1.5067]
    normal: [-0.124, 0.9841, 0.1275]
    stamp: 1912.8
    reprojection_error_px: 0.448
- id: placard_16
  text: '4.515'
  text_confidence: 1.0
  position: [63.1787, 10.8573, 1.5038]
  normal: [-0.1601, 0.9828, -0.0923]
  orientation: [-0.059602, 0.736605, 0.671497, -0.054334]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2077.4
  last_seen: 2077.4
  observations:
  - text: '4.515'
    confidence: 0.95
    position: [63.1787, 10.8573, 1.5038]
    normal: [-0.1601, 0.9828, -0.0923]
    stamp: 2077.4
    reprojection_error_px: 0.324
- id: placard_17
  text: '4.512'
  text_confidence: 1.0
  position: [67.4045, 14.2239, 1.5064]
  normal: [0.1286, -0.9817, 0.1408]
  orientation: [0.654067, 0.042651, 0.049144, 0.753632]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2250.4
  last_seen: 2250.4
  observations:
  - text: '4.512'
    confidence: 0.96
    position: [67.4045, 14.2239, 1.5064]
    normal: [0.1286, -0.9817, 0.1408]
    stamp: 2250.4
    reprojection_error_px: 0.233
- id: placard_18
  text: '4.515'
  text_confidence: 1.0
  position: [65.9981, 11.2652, 1.5015]
  normal: [-0.3726, 0.8135, -0.4466]
  orientation: [-0.181247, 0.830937, 0.513933, -0.112101]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2273.4
  last_seen: 2273.4
  observations:
  - text: '4.515'
    confidence: 0.94
    position: [65.9981, 11.2652, 1.5015]
    normal: [-0.3726, 0.8135, -0.4466]
    stamp: 2273.4
    reprojection_error_px: 1.477
- id: placard_19
  text: '4.601'
  text_confidence: 1.0
  position: [68.7908, 23.9541, 1.5067]
  normal: [0.9805, 0.1764, 0.0864]
  orientation: [0.433546, 0.51848, 0.56541, 0.472788]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2987.4
  last_seen: 2987.4
  observations:
  - text: '4.601'
    confidence: 0.96
    position: [68.7908, 23.9541, 1.5067]
    normal: [0.9805, 0.1764, 0.0864]
    stamp: 2987.4
    reprojection_error_px: 1.176
- id: placard_20
  text: '4.601'
  text_confidence: 1.0
  position: [68.4, 26.368, 1.5204]
  normal: [0.9886, 0.0722, -0.1321]
  orientation: [0.51226, 0.55104, 0.482471, 0.448516]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3020.9
  last_seen: 3020.9
  observations:
  - text: '4.601'
    confidence: 0.96
    position: [68.4, 26.368, 1.5204]
    normal: [0.9886, 0.0722, -0.1321]
    stamp: 3020.9
    reprojection_error_px: 1.457
- id: placard_21
  text: '4.602'
  text_confidence: 1.0
  position: [71.2096, 26.9711, 1.5047]
  normal: [-0.9909, -0.0691, -0.1152]
  orientation: [0.546087, -0.509316, -0.45365, 0.486403]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3127.4
  last_seen: 3127.4
  observations:
  - text: '4.602'
    confidence: 0.96
    position: [71.2096, 26.9711, 1.5047]
    normal: [-0.9909, -0.0691, -0.1152]
    stamp: 3127.4
    reprojection_error_px: 0.193
- id: placard_22
  text: 4.603B
  text_confidence: 1.0
  position: [67.8273, 30.749, 1.511]
  normal: [0.9927, 0.0897, 0.0803]
  orientation: [0.457403, 0.500609, 0.542586, 0.495756]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3160.2
  last_seen: 3160.2
  observations:
  - text: 4.603B
    confidence: 0.91
    position: [67.8273, 30.749, 1.511]
    normal: [0.9927, 0.0897, 0.0803]
    stamp: 3160.2
    reprojection_error_px: 0.582
- id: placard_23
  text: '4.517'
  text_confidence: 1.0
  position: [78.1906, 12.929, 1.5139]
  normal: [-0.1421, 0.9803, -0.1374]
  orientation: [-0.054236, 0.752182, 0.655019, -0.04723]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3807.2
  last_seen: 3807.2
  observations:
  - text: '4.517'
    confidence: 0.93
    position: [78.1906, 12.929, 1.5139]
    normal: [-0.1421, 0.9803, -0.1374]
    stamp: 3807.2
    reprojection_error_px: 0.251
- id: placard_24
  text: '4.519'
  text_confidence: 1.0
  position: [86.2601, 14.0673, 1.5184]
  normal: [-0.1719, 0.9803, -0.0976]
  orientation: [-0.064225, 0.738011, 0.669196, -0.058236]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3996.5
  last_seen: 3996.5
  observations:
  - text: '4.519'
    confidence: 0.96
    position: [86.2601, 14.0673, 1.5184]
    normal: [-0.1719, 0.9803, -0.0976]
    stamp: 3996.5
    reprojection_error_px: 1.187
- id: placard_25
  text: '4.514'
  text_confidence: 1.0
  position: [89.6801, 17.3736, 1.5058]
  normal: [0.1617, -0.9856, 0.049]
  orientation: [0.687289, 0.055988, 0.058802, 0.721832]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4200.5
  last_seen: 4200.5
  observations:
  - text: '4.514'
    confidence: 0.94
    position: [89.6801, 17.3736, 1.5058]
    normal: [0.1617, -0.9856, 0.049]
    stamp: 4200.5
    reprojection_error_px: 1.565
- id: placard_26
  text: '4.521'
  text_confidence: 1.0
  position: [89.5697, 14.5568, 1.5047]
  normal: [-0.1447, 0.9891, -0.028]
  orientation: [-0.052011, 0.715038, 0.695311, -0.050576]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4282.5
  last_seen: 4282.5
  observations:
  - text: '4.521'
    confidence: 0.96
    position: [89.5697, 14.5568, 1.5047]
    normal: [-0.1447, 0.9891, -0.028]
    stamp: 4282.5
    reprojection_error_px: 0.215
- id: placard_27
  text: 4.523C
  text_confidence: 1.0
  position: [95.611, 15.4092, 1.5051]
  normal: [-0.152, 0.9855, 0.0758]
  orientation: [-0.051981, 0.677788, 0.731271, -0.056083]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4412.1
  last_seen: 4412.1
  observations:
  - text: 4.523C
    confidence: 0.73
    position: [95.611, 15.4092, 1.5051]
    normal: [-0.152, 0.9855, 0.0758]
    stamp: 4412.1
    reprojection_error_px: 1.647
- id: placard_28
  text: '4.516'
  text_confidence: 1.0
  position: [92.8497, 17.8222, 1.5051]
  normal: [0.1249, -0.9919, 0.023]
  orientation: [0.697543, 0.043731, 0.044751, 0.713805]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4485.0
  last_seen: 4485.0
  observations:
  - text: '4.516'
    confidence: 0.92
    position: [92.8497, 17.8222, 1.5051]
    normal: [0.1249, -0.9919, 0.023]
    stamp: 4485.0
    reprojection_error_px: 1.451
- id: placard_29
  text: '4.518'
  text_confidence: 1.0
  position: [97.5548, 18.4712, 1.5067]
  normal: [0.1647, -0.9762, 0.1413]
  orientation: [0.652956, 0.054684, 0.063045, 0.752784]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4579.1
  last_seen: 4579.1
  observations:
  - text: '4.518'
    confidence: 0.96
    position: [97.5548, 18.4712, 1.5067]
    normal: [0.1647, -0.9762, 0.1413]
    stamp: 4579.1
    reprojection_error_px: 0.232
- id: placard_30
  text: '4.520'
  text_confidence: 1.0
  position: [100.0309, 18.8219, 1.5046]
  normal: [0.1398, -0.9896, -0.0343]
  orientation: [0.717372, 0.050422, 0.04872, 0.693153]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4591.3
  last_seen: 4591.3
  observations:
  - text: '4.520'
    confidence: 0.96
    position: [100.0309, 18.8219, 1.5046]
    normal: [0.1398, -0.9896, -0.0343]
    stamp: 4591.3
    reprojection_error_px: 0.398
- id: placard_31
  text: 4.523C
  text_confidence: 0.0
  position: [102.0387, 16.3925, 1.4944]
  normal: [-0.1504, 0.9854, 0.0792]
  orientation: [-0.051337, 0.676579, 0.732473, -0.055578]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4606.5
  last_seen: 4606.5
  observations:
  - text: 4.523C
    confidence: 0.0
    position: [102.0387, 16.3925, 1.4944]
    normal: [-0.1504, 0.9854, 0.0792]
    stamp: 4606.5
    reprojection_error_px: 0.252
- id: placard_32
  text: 4.525C
  text_confidence: 1.0
  position: [104.82, 16.7087, 1.5043]
  normal: [-0.1337, 0.9907, -0.0268]
  orientation: [-0.048012, 0.714906, 0.696002, -0.046743]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4620.1
  last_seen: 4620.1
  observations:
  - text: 4.525C
    confidence: 0.86
    position: [104.82, 16.7087, 1.5043]
    normal: [-0.1337, 0.9907, -0.0268]
    stamp: 4620.1
    reprojection_error_px: 1.004
- id: placard_33
  text: '4.520'
  text_confidence: 1.0
  position: [106.0694, 19.6744, 1.5066]
  normal: [0.1528, -0.9816, 0.115]
  orientation: [0.663239, 0.051306, 0.057586, 0.744423]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4792.0
  last_seen: 4792.0
  observations:
  - text: '4.520'
    confidence: 0.96
    position: [106.0694, 19.6744, 1.5066]
    normal: [0.1528, -0.9816, 0.115]
    stamp: 4792.0
    reprojection_error_px: 0.921
- id: placard_34
  text: '4.526'
  text_confidence: 1.0
  position: [110.6237, 19.9275, 1.5065]
  normal: [-0.978, -0.1943, 0.0757]
  orientation: [0.525467, -0.431334, -0.465308, 0.566855]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4932.6
  last_seen: 4932.6
  observations:
  - text: '4.526'
    confidence: 0.96
    position: [110.6237, 19.9275, 1.5065]
    normal: [-0.978, -0.1943, 0.0757]
    stamp: 4932.6
    reprojection_error_px: 0.12
- id: placard_35
  text: '4.522'
  text_confidence: 1.0
  position: [107.9527, 19.9197, 1.5042]
  normal: [0.1218, -0.9915, -0.0451]
  orientation: [0.721538, 0.044163, 0.042213, 0.689675]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4944.4
  last_seen: 4944.4
  observations:
  - text: '4.522'
    confidence: 0.96
    position: [107.9527, 19.9197, 1.5042]
    normal: [0.1218, -0.9915, -0.0451]
    stamp: 4944.4
    reprojection_error_px: 0.273
- id: placard_36
  text: '4.605'
  text_confidence: 1.0
  position: [66.6408, 39.2559, 1.5072]
  normal: [0.9851, 0.1577, 0.0689]
  orientation: [0.442708, 0.519198, 0.556285, 0.474331]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5446.8
  last_seen: 5446.8
  observations:
  - text: '4.605'
    confidence: 0.96
    position: [66.6408, 39.2559, 1.5072]
    normal: [0.9851, 0.1577, 0.0689]
    stamp: 5446.8
    reprojection_error_px: 0.98
- id: placard_37
  text: '4.604'
  text_confidence: 1.0
  position: [66.8053, 58.3605, 1.5053]
  normal: [-0.9873, -0.1347, 0.084]
  orientation: [0.509864, -0.445026, -0.48411, 0.554642]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6005.6
  last_seen: 6005.6
  observations:
  - text: '4.604'
    confidence: 0.96
    position: [66.8053, 58.3605, 1.5053]
    normal: [-0.9873, -0.1347, 0.084]
    stamp: 6005.6
    reprojection_error_px: 1.376
- id: placard_38
  text: '4.607'
  text_confidence: 1.0
  position: [63.5956, 61.0447, 1.5043]
  normal: [0.9903, 0.137, -0.021]
  orientation: [0.469337, 0.538746, 0.527523, 0.45956]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6255.4
  last_seen: 6255.4
  observations:
  - text: '4.607'
    confidence: 0.96
    position: [63.5956, 61.0447, 1.5043]
    normal: [0.9903, 0.137, -0.021]
    stamp: 6255.4
    reprojection_error_px: 0.123
- id: placard_39
  text: 4.606B
  text_confidence: 1.0
  position: [65.5079, 62.3481, 1.5087]
  normal: [0.1762, -0.9778, 0.1135]
  orientation: [0.663133, 0.059266, 0.06642, 0.74319]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6307.7
  last_seen: 6307.7
  observations:
  - text: 4.606B
    confidence: 0.91
    position: [65.5079, 62.3481, 1.5087]
    normal: [0.1762, -0.9778, 0.1135]
    stamp: 6307.7
    reprojection_error_px: 0.214
