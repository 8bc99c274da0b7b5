format_version: 1
frame_id: map
placards:
- id: placard_0
  text: 4.509A
  text_confidence: 1.0
  position: [39.4541, 7.5801, 1.4993]
  normal: [-0.1411, 0.99, 0.0]
  orientation: [-0.050029, 0.705335, 0.705335, -0.050029]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 19.9
  last_seen: 19.9
  observations:
  - text: 4.509A
    confidence: 0.91
    position: [39.4541, 7.5801, 1.4993]
    normal: [-0.1411, 0.99, 0.0]
    stamp: 19.9
    reprojection_error_px: 1.484
- id: placard_1
  text: '4.508'
  text_confidence: 1.0
  position: [36.2079, 9.8509, 1.4986]
  normal: [0.1391, -0.9903, 0.0]
  orientation: [0.705387, 0.049283, 0.049283, 0.705387]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 60.1
  last_seen: 60.1
  observations:
  - text: '4.508'
    confidence: 0.96
    position: [36.2079, 9.8509, 1.4986]
    normal: [0.1391, -0.9903, 0.0]
    stamp: 60.1
    reprojection_error_px: 0.194
- id: placard_2
  text: '4.507'
  text_confidence: 1.0
  position: [38.0191, 7.3791, 1.4991]
  normal: [-0.1407, 0.9901, 0.0]
  orientation: [-0.04987, 0.705346, 0.705346, -0.04987]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 132.9
  last_seen: 132.9
  observations:
  - text: '4.507'
    confidence: 0.96
    position: [38.0191, 7.3791, 1.4991]
    normal: [-0.1407, 0.9901, 0.0]
    stamp: 132.9
    reprojection_error_px: 1.242
- id: placard_3
  text: '4.510'
  text_confidence: 0.0
  position: [45.1752, 11.1015, 1.5002]
  normal: [0.1441, -0.9896, 0.0]
  orientation: [0.705258, 0.051096, 0.051096, 0.705258]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 295.8
  last_seen: 295.8
  observations:
  - text: '4.510'
    confidence: 0.0
    position: [45.1752, 11.1015, 1.5002]
    normal: [0.1441, -0.9896, 0.0]
    stamp: 295.8
    reprojection_error_px: 0.47
- id: placard_4
  text: '4.505'
  text_confidence: 1.0
  position: [33.013, 6.7135, 1.4985]
  normal: [-0.1378, 0.9905, 0.0]
  orientation: [-0.048834, 0.705419, 0.705419, -0.048834]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 604.6
  last_seen: 604.6
  observations:
  - text: '4.505'
    confidence: 0.95
    position: [33.013, 6.7135, 1.4985]
    normal: [-0.1378, 0.9905, 0.0]
    stamp: 604.6
    reprojection_error_px: 0.23
- id: placard_5
  text: '4.506'
  text_confidence: 1.0
  position: [31.1056, 9.1518, 1.4984]
  normal: [0.1424, -0.9898, 0.0]
  orientation: [0.705302, 0.050491, 0.050491, 0.705302]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 642.8
  last_seen: 642.8
  observations:
  - text: '4.506'
    confidence: 0.78
    position: [31.1056, 9.1518, 1.4984]
    normal: [0.1424, -0.9898, 0.0]
    stamp: 642.8
    reprojection_error_px: 0.813
- id: placard_6
  text: '4.506'
  text_confidence: 1.0
  position: [28.3348, 8.7536, 1.4988]
  normal: [0.1385, -0.9904, 0.0]
  orientation: [0.705401, 0.04909, 0.04909, 0.705401]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 656.1
  last_seen: 656.1
  observations:
  - text: '4.506'
    confidence: 0.96
    position: [28.3348, 8.7536, 1.4988]
    normal: [0.1385, -0.9904, 0.0]
    stamp: 656.1
    reprojection_error_px: 0.059
- id: placard_7
  text: '4.503'
  text_confidence: 1.0
  position: [26.9765, 5.8279, 1.4995]
  normal: [-0.1404, 0.9901, 0.0]
  orientation: [-0.049764, 0.705354, 0.705354, -0.049764]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 666.6
  last_seen: 666.6
  observations:
  - text: '4.503'
    confidence: 0.46
    position: [26.9765, 5.8279, 1.4995]
    normal: [-0.1404, 0.9901, 0.0]
    stamp: 666.6
    reprojection_error_px: 1.489
- id: placard_8
  text: '4.504'
  text_confidence: 1.0
  position: [23.3327, 8.0532, 1.5002]
  normal: [0.1391, -0.9903, 0.0]
  orientation: [0.705386, 0.049308, 0.049308, 0.705386]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 780.2
  last_seen: 780.2
  observations:
  - text: '4.504'
    confidence: 0.95
    position: [23.3327, 8.0532, 1.5002]
    normal: [0.1391, -0.9903, 0.0]
    stamp: 780.2
    reprojection_error_px: 0.228
- id: placard_9
  text: '4.502'
  text_confidence: 1.0
  position: [17.9348, 7.3025, 1.4986]
  normal: [0.1407, -0.9901, 0.0]
  orientation: [0.705346, 0.049868, 0.049868, 0.705346]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1153.8
  last_seen: 1153.8
  observations:
  - text: '4.502'
    confidence: 0.96
    position: [17.9348, 7.3025, 1.4986]
    normal: [0.1407, -0.9901, 0.0]
    stamp: 1153.8
    reprojection_error_px: 0.761
- id: placard_10
  text: '4.524'
  text_confidence: 1.0
  position: [11.7148, 4.3513, 1.4996]
  normal: [0.9903, 0.1387, 0.0]
  orientation: [0.464019, 0.53356, 0.53356, 0.464019]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1402.8
  last_seen: 1402.8
  observations:
  - text: '4.524'
    confidence: 0.89
    position: [11.7148, 4.3513, 1.4996]
    normal: [0.9903, 0.1387, 0.0]
    stamp: 1402.8
    reprojection_error_px: 1.501
- id: placard_11
  text: '4.502'
  text_confidence: 1.0
  position: [13.3314, 6.6529, 1.4993]
  normal: [0.1407, -0.9901, 0.0]
  orientation: [0.705346, 0.049872, 0.049872, 0.705346]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1436.2
  last_seen: 1436.2
  observations:
  - text: '4.502'
    confidence: 0.63
    position: [13.3314, 6.6529, 1.4993]
    normal: [0.1407, -0.9901, 0.0]
    stamp: 1436.2
    reprojection_error_px: 1.563
- id: placard_12
  text: '4.501'
  text_confidence: 1.0
  position: [17.7179, 4.5264, 1.498]
  normal: [-0.1384, 0.9904, 0.0]
  orientation: [-0.049041, 0.705404, 0.705404, -0.049041]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1612.7
  last_seen: 1612.7
  observations:
  - text: '4.501'
    confidence: 0.96
    position: [17.7179, 4.5264, 1.498]
    normal: [-0.1384, 0.9904, 0.0]
    stamp: 1612.7
    reprojection_error_px: 0.146
- id: placard_13
  text: '4.511'
  text_confidence: 1.0
  position: [50.1507, 9.0778, 1.4987]
  normal: [-0.1384, 0.9904, 0.0]
  orientation: [-0.049046, 0.705404, 0.705404, -0.049046]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1948.7
  last_seen: 1948.7
  observations:
  - text: '4.511'
    confidence: 0.95
    position: [50.1507, 9.0778, 1.4987]
    normal: [-0.1384, 0.9904, 0.0]
    stamp: 1948.7
    reprojection_error_px: 0.646
- id: placard_14
  text: '4.510'
  text_confidence: 1.0
  position: [50.4694, 11.8527, 1.5003]
  normal: [0.1385, -0.9904, 0.0]
  orientation: [0.7054, 0.049096, 0.049096, 0.7054]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2076.1
  last_seen: 2076.1
  observations:
  - text: '4.510'
    confidence: 0.96
    position: [50.4694, 11.8527, 1.5003]
    normal: [0.1385, -0.9904, 0.0]
    stamp: 2076.1
    reprojection_error_px: 0.207
- id: placard_15
  text: 4.513A
  text_confidence: 1.0
  position: [55.7933, 9.8779, 1.4993]
  normal: [-0.1381, 0.9904, 0.0]
  orientation: [-0.048938, 0.705411, 0.705411, -0.048938]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2094.1
  last_seen: 2094.1
  observations:
  - text: 4.513A
    confidence: 0.58
    position: [55.7933, 9.8779, 1.4993]
    normal: [-0.1381, 0.9904, 0.0]
    stamp: 2094.1
    reprojection_error_px: 1.566
- id: placard_16
  text: '4.515'
  text_confidence: 1.0
  position: [63.1772, 10.8765, 1.4998]
  normal: [-0.1383, 0.9904, 0.0]
  orientation: [-0.049011, 0.705406, 0.705406, -0.049011]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2199.5
  last_seen: 2199.5
  observations:
  - text: '4.515'
    confidence: 0.96
    position: [63.1772, 10.8765, 1.4998]
    normal: [-0.1383, 0.9904, 0.0]
    stamp: 2199.5
    reprojection_error_px: 1.032
- id: placard_17
  text: '4.515'
  text_confidence: 1.0
  position: [65.9989, 11.2766, 1.4987]
  normal: [-0.1387, 0.9903, 0.0]
  orientation: [-0.049146, 0.705397, 0.705397, -0.049146]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2499.6
  last_seen: 2499.6
  observations:
  - text: '4.515'
    confidence: 0.46
    position: [65.9989, 11.2766, 1.4987]
    normal: [-0.1387, 0.9903, 0.0]
    stamp: 2499.6
    reprojection_error_px: 0.343
- id: placard_18
  text: '4.512'
  text_confidence: 1.0
  position: [67.4066, 14.2042, 1.4991]
  normal: [0.1399, -0.9902, 0.0]
  orientation: [0.705365, 0.049595, 0.049595, 0.705365]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2513.1
  last_seen: 2513.1
  observations:
  - text: '4.512'
    confidence: 0.96
    position: [67.4066, 14.2042, 1.4991]
    normal: [0.1399, -0.9902, 0.0]
    stamp: 2513.1
    reprojection_error_px: 0.338
- id: placard_19
  text: '4.517'
  text_confidence: 1.0
  position: [78.1823, 12.9774, 1.4991]
  normal: [-0.1395, 0.9902, 0.0]
  orientation: [-0.049429, 0.705377, 0.705377, -0.049429]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2695.2
  last_seen: 2695.2
  observations:
  - text: '4.517'
    confidence: 0.81
    position: [78.1823, 12.9774, 1.4991]
    normal: [-0.1395, 0.9902, 0.0]
    stamp: 2695.2
    reprojection_error_px: 1.652
- id: placard_20
  text: '4.519'
  text_confidence: 1.0
  position: [86.2495, 14.1272, 1.4995]
  normal: [-0.1386, 0.9903, 0.0]
  orientation: [-0.049121, 0.705399, 0.705399, -0.049121]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2883.7
  last_seen: 2883.7
  observations:
  - text: '4.519'
    confidence: 0.96
    position: [86.2495, 14.1272, 1.4995]
    normal: [-0.1386, 0.9903, 0.0]
    stamp: 2883.7
    reprojection_error_px: 1.287
- id: placard_21
  text: '4.514'
  text_confidence: 1.0
  position: [89.684, 17.3537, 1.4986]
  normal: [0.1377, -0.9905, 0.0]
  orientation: [0.705421, 0.048801, 0.048801, 0.705421]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3092.3
  last_seen: 3092.3
  observations:
  - text: '4.514'
    confidence: 0.9
    position: [89.684, 17.3537, 1.4986]
    normal: [0.1377, -0.9905, 0.0]
    stamp: 3092.3
    reprojection_error_px: 0.196
- id: placard_22
  text: '4.521'
  text_confidence: 1.0
  position: [89.5681, 14.5767, 1.4986]
  normal: [-0.138, 0.9904, 0.0]
  orientation: [-0.04892, 0.705413, 0.705413, -0.04892]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3103.4
  last_seen: 3103.4
  observations:
  - text: '4.521'
    confidence: 0.96
    position: [89.5681, 14.5767, 1.4986]
    normal: [-0.138, 0.9904, 0.0]
    stamp: 3103.4
    reprojection_error_px: 0.156
- id: placard_23
  text: '4.516'
  text_confidence: 1.0
  position: [92.8525, 17.8023, 1.5]
  normal: [0.1389, -0.9903, 0.0]
  orientation: [0.705391, 0.049228, 0.049228, 0.705391]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3119.9
  last_seen: 3119.9
  observations:
  - text: '4.516'
    confidence: 0.96
    position: [92.8525, 17.8023, 1.5]
    normal: [0.1389, -0.9903, 0.0]
    stamp: 3119.9
    reprojection_error_px: 0.681
- id: placard_24
  text: 4.523C
  text_confidence: 1.0
  position: [95.6094, 15.4275, 1.4993]
  normal: [-0.1403, 0.9901, 0.0]
  orientation: [-0.049712, 0.705357, 0.705357, -0.049712]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3234.7
  last_seen: 3234.7
  observations:
  - text: 4.523C
    confidence: 0.9
    position: [95.6094, 15.4275, 1.4993]
    normal: [-0.1403, 0.9901, 0.0]
    stamp: 3234.7
    reprojection_error_px: 1.167
- id: placard_25
  text: '4.518'
  text_confidence: 1.0
  position: [97.5608, 18.4516, 1.4982]
  normal: [0.141, -0.99, 0.0]
  orientation: [0.705338, 0.049989, 0.049989, 0.705338]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3249.5
  last_seen: 3249.5
  observations:
  - text: '4.518'
    confidence: 0.96
    position: [97.5608, 18.4516, 1.4982]
    normal: [0.141, -0.99, 0.0]
    stamp: 3249.5
    reprojection_error_px: 0.091
- id: placard_26
  text: '4.520'
  text_confidence: 1.0
  position: [100.0331, 18.8026, 1.5001]
  normal: [0.1379, -0.9904, 0.0]
  orientation: [0.705415, 0.048882, 0.048882, 0.705415]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3624.2
  last_seen: 3624.2
  observations:
  - text: '4.520'
    confidence: 0.96
    position: [100.0331, 18.8026, 1.5001]
    normal: [0.1379, -0.9904, 0.0]
    stamp: 3624.2
    reprojection_error_px: 0.555
- id: placard_27
  text: 4.525C
  text_confidence: 1.0
  position: [104.8172, 16.7269, 1.5001]
  normal: [-0.1407, 0.99, 0.0]
  orientation: [-0.049887, 0.705345, 0.705345, -0.049887]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3794.2
  last_seen: 3794.2
  observations:
  - text: 4.525C
    confidence: 0.91
    position: [104.8172, 16.7269, 1.5001]
    normal: [-0.1407, 0.99, 0.0]
    stamp: 3794.2
    reprojection_error_px: 0.141
- id: placard_28
  text: '4.522'
  text_confidence: 1.0
  position: [107.9572, 19.9022, 1.4985]
  normal: [0.1391, -0.9903, 0.0]
  orientation: [0.705386, 0.049299, 0.049299, 0.705386]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3809.3
  last_seen: 3809.3
  observations:
  - text: '4.522'
    confidence: 0.96
    position: [107.9572, 19.9022, 1.4985]
    normal: [0.1391, -0.9903, 0.0]
    stamp: 3809.3
    reprojection_error_px: 0.254
- id: placard_29
  text: '4.520'
  text_confidence: 1.0
  position: [106.0745, 19.6536, 1.4998]
  normal: [0.1378, -0.9905, 0.0]
  orientation: [0.705419, 0.048825, 0.048825, 0.705419]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3821.1
  last_seen: 3821.1
  observations:
  - text: '4.520'
    confidence: 0.96
    position: [106.0745, 19.6536, 1.4998]
    normal: [0.1378, -0.9905, 0.0]
    stamp: 3821.1
    reprojection_error_px: 0.911
- id: placard_30
  text: '4.526'
  text_confidence: 0.0
  position: [110.5859, 19.9149, 1.4995]
  normal: [-0.9911, -0.1332, 0.0]
  orientation: [0.532258, -0.465512, -0.465512, 0.532258]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3832.6
  last_seen: 3832.6
  observations:
  - text: '4.526'
    confidence: 0.0
    position: [110.5859, 19.9149, 1.4995]
    normal: [-0.9911, -0.1332, 0.0]
    stamp: 3832.6
    reprojection_error_px: 0.259
- id: placard_31
  text: 4.523C
  text_confidence: 1.0
  position: [102.0387, 16.3783, 1.4996]
  normal: [-0.1394, 0.9902, 0.0]
  orientation: [-0.049409, 0.705378, 0.705378, -0.049409]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3943.2
  last_seen: 3943.2
  observations:
  - text: 4.523C
    confidence: 0.91
    position: [102.0387, 16.3783, 1.4996]
    normal: [-0.1394, 0.9902, 0.0]
    stamp: 3943.2
    reprojection_error_px: 0.707
- id: placard_32
  text: '4.601'
  text_confidence: 1.0
  position: [68.8125, 23.9593, 1.4998]
  normal: [0.9903, 0.1388, 0.0]
  orientation: [0.464001, 0.533576, 0.533576, 0.464001]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4367.2
  last_seen: 4367.2
  observations:
  - text: '4.601'
    confidence: 0.96
    position: [68.8125, 23.9593, 1.4998]
    normal: [0.9903, 0.1388, 0.0]
    stamp: 4367.2
    reprojection_error_px: 0.957
- id: placard_33
  text: '4.602'
  text_confidence: 1.0
  position: [71.1875, 26.9667, 1.4989]
  normal: [-0.9902, -0.1398, 0.0]
  orientation: [0.533797, -0.463747, -0.463747, 0.533797]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4406.2
  last_seen: 4406.2
  observations:
  - text: '4.602'
    confidence: 0.96
    position: [71.1875, 26.9667, 1.4989]
    normal: [-0.9902, -0.1398, 0.0]
    stamp: 4406.2
    reprojection_error_px: 0.59
- id: placard_34
  text: '4.601'
  text_confidence: 1.0
  position: [68.463, 26.383, 1.4992]
  normal: [0.9903, 0.1387, 0.0]
  orientation: [0.464028, 0.533553, 0.533553, 0.464028]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 4414.9
  last_seen: 6544.4
  observations:
  - text: '4.601'
    confidence: 0.96
    position: [68.463, 26.3832, 1.4987]
    normal: [0.9901, 0.1401, 0.0]
    stamp: 4414.9
    reprojection_error_px: 0.416
  - text: '4.601'
    confidence: 0.95
    position: [68.4631, 26.3828, 1.4998]
    normal: [0.9905, 0.1373, 0.0]
    stamp: 6544.4
    reprojection_error_px: 0.462
- id: placard_35
  text: 4.603B
  text_confidence: 1.0
  position: [67.8627, 30.7422, 1.5002]
  normal: [0.9903, 0.139, 0.0]
  orientation: [0.46396, 0.533611, 0.533611, 0.46396]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4492.4
  last_seen: 4492.4
  observations:
  - text: 4.603B
    confidence: 0.91
    position: [67.8627, 30.7422, 1.5002]
    normal: [0.9903, 0.139, 0.0]
    stamp: 4492.4
    reprojection_error_px: 0.23
- id: placard_36
  text: '4.605'
  text_confidence: 1.0
  position: [66.6651, 39.2593, 1.4987]
  normal: [0.99, 0.1412, 0.0]
  orientation: [0.463345, 0.534146, 0.534146, 0.463345]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5050.2
  last_seen: 5050.2
  observations:
  - text: '4.605'
    confidence: 0.96
    position: [66.6651, 39.2593, 1.4987]
    normal: [0.99, 0.1412, 0.0]
    stamp: 5050.2
    reprojection_error_px: 0.665
- id: placard_37
  text: '4.604'
  text_confidence: 1.0
  position: [66.7869, 58.3597, 1.4988]
  normal: [-0.9903, -0.1391, 0.0]
  orientation: [0.533635, -0.463933, -0.463933, 0.533635]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5437.2
  last_seen: 5437.2
  observations:
  - text: '4.604'
    confidence: 0.96
    position: [66.7869, 58.3597, 1.4988]
    normal: [-0.9903, -0.1391, 0.0]
    stamp: 5437.2
    reprojection_error_px: 0.022
- id: placard_38
  text: '4.607'
  text_confidence: 1.0
  position: [63.6145, 61.0468, 1.4997]
  normal: [0.9904, 0.1385, 0.0]
  orientation: [0.464078, 0.533509, 0.533509, 0.464078]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5451.1
  last_seen: 5451.1
  observations:
  - text: '4.607'
    confidence: 0.94
    position: [63.6145, 61.0468, 1.4997]
    normal: [0.9904, 0.1385, 0.0]
    stamp: 5451.1
    reprojection_error_px: 1.348
- id: placard_39
  text: 4.606B
  text_confidence: 1.0
  position: [65.516, 62.3218, 1.5002]
  normal: [0.138, -0.9904, 0.0]
  orientation: [0.705413, 0.048916, 0.048916, 0.705413]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5478.4
  last_seen: 5478.4
  observations:
  - text: 4.606B
    confidence: 0.9
    position: [65.516, 62.3218, 1.5002]
    normal: [0.138, -0.9904, 0.0]
    stamp: 5478.4
    reprojection_error_px: 0.268
