format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '4.608'
  text_confidence: 1.0
  position: [11.1215, 49.3692, 1.5064]
  normal: [-0.9945, -0.0685, 0.0797]
  orientation: [0.495868, -0.462904, -0.501378, 0.537081]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 12.5
  last_seen: 12.5
  observations:
  - text: '4.608'
    confidence: 0.96
    position: [11.1215, 49.3692, 1.5064]
    normal: [-0.9945, -0.0685, 0.0797]
    stamp: 12.5
    reprojection_error_px: 1.271
- id: placard_1
  text: '4.606'
  text_confidence: 1.0
  position: [12.2737, 37.8261, 1.5048]
  normal: [-0.9953, -0.0961, 0.0122]
  orientation: [0.52027, -0.472456, -0.47826, 0.526661]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 275.2
  last_seen: 275.2
  observations:
  - text: '4.606'
    confidence: 0.89
    position: [12.2737, 37.8261, 1.5048]
    normal: [-0.9953, -0.0961, 0.0122]
    stamp: 275.2
    reprojection_error_px: 1.202
- id: placard_2
  text: 4.604B
  text_confidence: 1.0
  position: [12.4712, 35.637, 1.505]
  normal: [-0.9936, -0.109, 0.0309]
  orientation: [0.518358, -0.464595, -0.479186, 0.534638]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 351.7
  last_seen: 351.7
  observations:
  - text: 4.604B
    confidence: 0.91
    position: [12.4712, 35.637, 1.505]
    normal: [-0.9936, -0.109, 0.0309]
    stamp: 351.7
    reprojection_error_px: 1.074
- id: placard_3
  text: '4.610'
  text_confidence: 1.0
  position: [10.5715, 55.6956, 1.5037]
  normal: [-0.9891, -0.1185, -0.0873]
  orientation: [0.551524, -0.489374, -0.44835, 0.505289]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 839.6
  last_seen: 839.6
  observations:
  - text: '4.610'
    confidence: 0.96
    position: [10.5715, 55.6956, 1.5037]
    normal: [-0.9891, -0.1185, -0.0873]
    stamp: 839.6
    reprojection_error_px: 0.158
- id: placard_4
  text: '4.610'
  text_confidence: 0.0
  position: [10.0918, 60.2672, 1.495]
  normal: [-0.9816, -0.1786, 0.0675]
  orientation: [0.524266, -0.43749, -0.468086, 0.560931]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 890.6
  last_seen: 890.6
  observations:
  - text: '4.610'
    confidence: 0.0
    position: [10.0918, 60.2672, 1.495]
    normal: [-0.9816, -0.1786, 0.0675]
    stamp: 890.6
    reprojection_error_px: 0.774
- id: placard_5
  text: '4.605'
  text_confidence: 1.0
  position: [7.8023, 55.4338, 1.504]
  normal: [0.9917, 0.1101, -0.0664]
  orientation: [0.487002, 0.544077, 0.509083, 0.455679]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 924.9
  last_seen: 924.9
  observations:
  - text: '4.605'
    confidence: 0.96
    position: [7.8023, 55.4338, 1.504]
    normal: [0.9917, 0.1101, -0.0664]
    stamp: 924.9
    reprojection_error_px: 0.11
- id: placard_6
  text: '4.614'
  text_confidence: 1.0
  position: [7.4512, 66.4321, 1.5046]
  normal: [0.0931, -0.9956, 0.0105]
  orientation: [0.702615, 0.032782, 0.033129, 0.710042]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1041.9
  last_seen: 1041.9
  observations:
  - text: '4.614'
    confidence: 0.96
    position: [7.4512, 66.4321, 1.5046]
    normal: [0.0931, -0.9956, 0.0105]
    stamp: 1041.9
    reprojection_error_px: 0.145
- id: placard_7
  text: '4.502'
  text_confidence: 1.0
  position: [27.4448, 67.9863, 1.5046]
  normal: [0.0487, -0.9937, -0.1013]
  orientation: [0.741847, 0.018153, 0.016398, 0.670123]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1735.6
  last_seen: 1735.6
  observations:
  - text: '4.502'
    confidence: 0.96
    position: [27.4448, 67.9863, 1.5046]
    normal: [0.0487, -0.9937, -0.1013]
    stamp: 1735.6
    reprojection_error_px: 0.185
- id: placard_8
  text: '4.504'
  text_confidence: 1.0
  position: [32.0223, 68.4326, 1.507]
  normal: [0.128, -0.984, 0.1238]
  orientation: [0.660524, 0.04278, 0.048447, 0.748018]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2147.5
  last_seen: 2147.5
  observations:
  - text: '4.504'
    confidence: 0.96
    position: [32.0223, 68.4326, 1.507]
    normal: [0.128, -0.984, 0.1238]
    stamp: 2147.5
    reprojection_error_px: 0.248
- id: placard_9
  text: '4.501'
  text_confidence: 1.0
  position: [38.1462, 66.9151, 1.5054]
  normal: [-0.0857, 0.9939, 0.0695]
  orientation: [-0.029343, 0.681473, 0.730578, -0.031457]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2505.0
  last_seen: 2505.0
  observations:
  - text: '4.501'
    confidence: 0.94
    position: [38.1462, 66.9151, 1.5054]
    normal: [-0.0857, 0.9939, 0.0695]
    stamp: 2505.0
    reprojection_error_px: 1.452
- id: placard_10
  text: '4.822'
  text_confidence: 1.0
  position: [47.8324, 70.1367, 1.5053]
  normal: [0.1133, -0.9936, -0.0013]
  orientation: [0.706421, 0.040137, 0.040085, 0.705515]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2571.8
  last_seen: 2571.8
  observations:
  - text: '4.822'
    confidence: 0.72
    position: [47.8324, 70.1367, 1.5053]
    normal: [0.1133, -0.9936, -0.0013]
    stamp: 2571.8
    reprojection_error_px: 0.887
- id: placard_11
  text: '4.813'
  text_confidence: 1.0
  position: [45.9538, 66.2961, 1.5064]
  normal: [0.987, 0.106, 0.1204]
  orientation: [0.443182, 0.493336, 0.556794, 0.500189]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2623.4
  last_seen: 2623.4
  observations:
  - text: '4.813'
    confidence: 0.94
    position: [45.9538, 66.2961, 1.5064]
    normal: [0.987, 0.106, 0.1204]
    stamp: 2623.4
    reprojection_error_px: 0.631
- id: placard_12
  text: '4.818'
  text_confidence: 1.0
  position: [48.2163, 68.3653, 1.5031]
  normal: [-0.9931, -0.1151, -0.0234]
  orientation: [0.534149, -0.475799, -0.464793, 0.521793]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2638.1
  last_seen: 2638.1
  observations:
  - text: '4.818'
    confidence: 0.96
    position: [48.2163, 68.3653, 1.5031]
    normal: [-0.9931, -0.1151, -0.0234]
    stamp: 2638.1
    reprojection_error_px: 0.108
- id: placard_13
  text: '4.813'
  text_confidence: 1.0
  position: [46.2931, 63.0683, 1.5044]
  normal: [0.995, 0.0989, -0.0136]
  orientation: [0.477851, 0.527698, 0.520562, 0.47139]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2910.8
  last_seen: 2910.8
  observations:
  - text: '4.813'
    confidence: 0.96
    position: [46.2931, 63.0683, 1.5044]
    normal: [0.995, 0.0989, -0.0136]
    stamp: 2910.8
    reprojection_error_px: 0.316
- id: placard_14
  text: '4.816'
  text_confidence: 1.0
  position: [48.9116, 61.8582, 1.5162]
  normal: [-0.9829, -0.0836, -0.1638]
  orientation: [0.561789, -0.51603, -0.437418, 0.476206]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3050.3
  last_seen: 3050.3
  observations:
  - text: '4.816'
    confidence: 0.95
    position: [48.9116, 61.8582, 1.5162]
    normal: [-0.9829, -0.0836, -0.1638]
    stamp: 3050.3
    reprojection_error_px: 0.433
- id: placard_15
  text: 4.811A
  text_confidence: 1.0
  position: [46.8038, 57.4373, 1.5042]
  normal: [0.9945, 0.1019, -0.0247]
  orientation: [0.479656, 0.531316, 0.518333, 0.467936]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3067.1
  last_seen: 3067.1
  observations:
  - text: 4.811A
    confidence: 0.89
    position: [46.8038, 57.4373, 1.5042]
    normal: [0.9945, 0.1019, -0.0247]
    stamp: 3067.1
    reprojection_error_px: 0.759
- id: placard_16
  text: '4.814'
  text_confidence: 1.0
  position: [49.4724, 55.2799, 1.5064]
  normal: [-0.9848, -0.0996, 0.1421]
  orientation: [0.485846, -0.439181, -0.506755, 0.560601]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3296.8
  last_seen: 3296.8
  observations:
  - text: '4.814'
    confidence: 0.96
    position: [49.4724, 55.2799, 1.5064]
    normal: [-0.9848, -0.0996, 0.1421]
    stamp: 3296.8
    reprojection_error_px: 0.305
- id: placard_17
  text: '4.809'
  text_confidence: 1.0
  position: [47.0542, 54.6986, 1.5045]
  normal: [0.9945, 0.1018, -0.0249]
  orientation: [0.479722, 0.531317, 0.518267, 0.46794]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3374.7
  last_seen: 3374.7
  observations:
  - text: '4.809'
    confidence: 0.96
    position: [47.0542, 54.6986, 1.5045]
    normal: [0.9945, 0.1018, -0.0249]
    stamp: 3374.7
    reprojection_error_px: 0.084
- id: placard_18
  text: '4.809'
  text_confidence: 1.0
  position: [47.5498, 49.5732, 1.5067]
  normal: [0.9878, 0.0691, 0.1394]
  orientation: [0.44738, 0.479749, 0.552007, 0.514763]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3791.1
  last_seen: 3791.1
  observations:
  - text: '4.809'
    confidence: 0.96
    position: [47.5498, 49.5732, 1.5067]
    normal: [0.9878, 0.0691, 0.1394]
    stamp: 3791.1
    reprojection_error_px: 0.227
- id: placard_19
  text: '4.812'
  text_confidence: 1.0
  position: [50.4724, 44.879, 1.5066]
  normal: [-0.9833, -0.1063, 0.1475]
  orientation: [0.485836, -0.436136, -0.505999, 0.56366]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3808.8
  last_seen: 3808.8
  observations:
  - text: '4.812'
    confidence: 0.96
    position: [50.4724, 44.879, 1.5066]
    normal: [-0.9833, -0.1063, 0.1475]
    stamp: 3808.8
    reprojection_error_px: 0.249
- id: placard_20
  text: '4.807'
  text_confidence: 1.0
  position: [48.3012, 42.2096, 1.5056]
  normal: [0.9936, 0.1068, 0.0358]
  orientation: [0.46399, 0.516521, 0.535376, 0.480928]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3844.2
  last_seen: 3844.2
  observations:
  - text: '4.807'
    confidence: 0.96
    position: [48.3012, 42.2096, 1.5056]
    normal: [0.9936, 0.1068, 0.0358]
    stamp: 3844.2
    reprojection_error_px: 0.692
- id: placard_21
  text: '4.810'
  text_confidence: 1.0
  position: [50.8692, 40.7971, 1.5047]
  normal: [-0.9944, -0.1, 0.033]
  orientation: [0.51569, -0.466421, -0.48209, 0.533014]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3889.0
  last_seen: 3889.0
  observations:
  - text: '4.810'
    confidence: 0.96
    position: [50.8692, 40.7971, 1.5047]
    normal: [-0.9944, -0.1, 0.033]
    stamp: 3889.0
    reprojection_error_px: 0.972
- id: placard_22
  text: '4.805'
  text_confidence: 1.0
  position: [48.4063, 40.4671, 1.5038]
  normal: [0.9939, 0.1085, -0.02]
  orientation: [0.476801, 0.531673, 0.521127, 0.467344]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3941.4
  last_seen: 3941.4
  observations:
  - text: '4.805'
    confidence: 0.95
    position: [48.4063, 40.4671, 1.5038]
    normal: [0.9939, 0.1085, -0.02]
    stamp: 3941.4
    reprojection_error_px: 0.127
- id: placard_23
  text: '4.810'
  text_confidence: 1.0
  position: [51.3961, 35.4211, 1.512]
  normal: [-0.953, 0.1511, -0.2626]
  orientation: [-0.515968, 0.604224, 0.46175, -0.394305]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4022.3
  last_seen: 4022.3
  observations:
  - text: '4.810'
    confidence: 0.75
    position: [51.3961, 35.4211, 1.512]
    normal: [-0.953, 0.1511, -0.2626]
    stamp: 4022.3
    reprojection_error_px: 0.954
- id: placard_24
  text: 4.808C
  text_confidence: 1.0
  position: [51.7705, 31.289, 1.5064]
  normal: [-0.9855, -0.09, 0.144]
  orientation: [0.483186, -0.441082, -0.509889, 0.558561]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4240.5
  last_seen: 4240.5
  observations:
  - text: 4.808C
    confidence: 0.89
    position: [51.7705, 31.289, 1.5064]
    normal: [-0.9855, -0.09, 0.144]
    stamp: 4240.5
    reprojection_error_px: 0.236
- id: placard_25
  text: '4.806'
  text_confidence: 1.0
  position: [52.3725, 25.0203, 1.5064]
  normal: [-0.9852, -0.1086, 0.1323]
  orientation: [0.490588, -0.439504, -0.502074, 0.56043]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4418.3
  last_seen: 4418.3
  observations:
  - text: '4.806'
    confidence: 0.96
    position: [52.3725, 25.0203, 1.5064]
    normal: [-0.9852, -0.1086, 0.1323]
    stamp: 4418.3
    reprojection_error_px: 0.247
- id: placard_26
  text: '4.803'
  text_confidence: 0.0
  position: [50.7315, 16.473, 1.4974]
  normal: [0.9564, 0.1977, 0.2149]
  orientation: [0.395653, 0.485799, 0.604327, 0.492186]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4613.4
  last_seen: 4613.4
  observations:
  - text: '4.803'
    confidence: 0.0
    position: [50.7315, 16.473, 1.4974]
    normal: [0.9564, 0.1977, 0.2149]
    stamp: 4613.4
    reprojection_error_px: 0.42
- id: placard_27
  text: '4.801'
  text_confidence: 1.0
  position: [50.9547, 13.8356, 1.5038]
  normal: [0.8068, 0.243, -0.5386]
  orientation: [0.523171, 0.703969, 0.385527, 0.286513]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4625.6
  last_seen: 4625.6
  observations:
  - text: '4.801'
    confidence: 0.95
    position: [50.9547, 13.8356, 1.5038]
    normal: [0.8068, 0.243, -0.5386]
    stamp: 4625.6
    reprojection_error_px: 1.634
- id: placard_28
  text: '4.802'
  text_confidence: 1.0
  position: [53.2706, 15.4599, 1.5048]
  normal: [-0.9951, -0.0926, 0.0352]
  orientation: [0.513378, -0.467811, -0.484574, 0.531774]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4733.1
  last_seen: 4733.1
  observations:
  - text: '4.802'
    confidence: 0.96
    position: [53.2706, 15.4599, 1.5048]
    normal: [-0.9951, -0.0926, 0.0352]
    stamp: 4733.1
    reprojection_error_px: 1.362
- id: placard_29
  text: '4.804'
  text_confidence: 1.0
  position: [52.719, 20.6807, 1.5046]
  normal: [-0.9949, -0.0988, -0.022]
  orientation: [0.529869, -0.479839, -0.46939, 0.518331]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4954.0
  last_seen: 4954.0
  observations:
  - text: '4.804'
    confidence: 0.96
    position: [52.719, 20.6807, 1.5046]
    normal: [-0.9949, -0.0988, -0.022]
    stamp: 4954.0
    reprojection_error_px: 0.811
- id: placard_30
  text: '4.820'
  text_confidence: 1.0
  position: [53.3444, 10.1629, 1.504]
  normal: [-0.1809, 0.9801, 0.0817]
  orientation: [-0.061761, 0.674795, 0.732356, -0.067029]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5199.2
  last_seen: 5199.2
  observations:
  - text: '4.820'
    confidence: 0.96
    position: [53.3444, 10.1629, 1.504]
    normal: [-0.1809, 0.9801, 0.0817]
    stamp: 5199.2
    reprojection_error_px: 0.28
- id: placard_31
  text: '4.603'
  text_confidence: 1.0
  position: [10.0545, 31.7421, 1.5036]
  normal: [0.9922, 0.1155, -0.0476]
  orientation: [0.481264, 0.540562, 0.515392, 0.458855]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5917.9
  last_seen: 5917.9
  observations:
  - text: '4.603'
    confidence: 0.96
    position: [10.0545, 31.7421, 1.5036]
    normal: [0.9922, 0.1155, -0.0476]
    stamp: 5917.9
    reprojection_error_px: 0.103
- id: placard_32
  text: '4.601'
  text_confidence: 1.0
  position: [12.2526, 9.1968, 1.5055]
  normal: [0.9917, 0.1056, 0.0731]
  orientation: [0.455164, 0.506222, 0.544701, 0.489761]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6518.6
  last_seen: 6518.6
  observations:
  - text: '4.601'
    confidence: 0.96
    position: [12.2526, 9.1968, 1.5055]
    normal: [0.9917, 0.1056, 0.0731]
    stamp: 6518.6
    reprojection_error_px: 1.488
- id: placard_33
  text: '4.612'
  text_confidence: 1.0
  position: [14.5315, 6.3147, 1.5057]
  normal: [-0.0881, 0.9915, 0.0957]
  orientation: [-0.029773, 0.671761, 0.739444, -0.032773]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6541.5
  last_seen: 6541.5
  observations:
  - text: '4.612'
    confidence: 0.96
    position: [14.5315, 6.3147, 1.5057]
    normal: [-0.0881, 0.9915, 0.0957]
    stamp: 6541.5
    reprojection_error_px: 0.932
- id: placard_34
  text: '4.602'
  text_confidence: 1.0
  position: [15.1547, 7.4145, 1.4988]
  normal: [-0.9976, -0.0673, -0.0143]
  orientation: [0.520249, -0.486315, -0.479399, 0.51285]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6865.1
  last_seen: 6865.1
  observations:
  - text: '4.602'
    confidence: 0.96
    position: [15.1547, 7.4145, 1.4988]
    normal: [-0.9976, -0.0673, -0.0143]
    stamp: 6865.1
    reprojection_error_px: 0.054
