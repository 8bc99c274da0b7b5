format: placard_discovery_world
version: 1
name: floor_t1
role: test
walls:
  image: floor_t1.walls.png
  resolution: 0.05
  origin: [-4.199498, -7.58501, 0.0]
  negate: 0
  occupied_thresh: 0.65
  free_thresh: 0.196
  unknown: wall
  height: 2.5
start: [36.3954, 8.5145, 0.1391]
doors:
- name: d4_stairs_1
  p1: [40.8346, 10.5245]
  p2: [41.7259, 10.6493]
  room: null
  corridor_normal: [0.1387, -0.9903]
- name: d4_501
  p1: [16.3089, 4.3136]
  p2: [17.4973, 4.48]
  room: '4.501'
  corridor_normal: [-0.1387, 0.9903]
- name: d4_503
  p1: [27.1036, 5.8251]
  p2: [27.9949, 5.9499]
  room: '4.503'
  corridor_normal: [-0.1387, 0.9903]
- name: d4_505
  p1: [31.7582, 6.4768]
  p2: [32.6495, 6.6016]
  room: '4.505'
  corridor_normal: [-0.1387, 0.9903]
- name: d4_507
  p1: [36.7594, 7.177]
  p2: [37.6507, 7.3018]
  room: '4.507'
  corridor_normal: [-0.1387, 0.9903]
- name: d4_509a
  p1: [39.5819, 7.5722]
  p2: [40.4732, 7.697]
  room: 4.509A
  corridor_normal: [-0.1387, 0.9903]
- name: d4_511
  p1: [49.0396, 8.8965]
  p2: [49.9309, 9.0213]
  room: '4.511'
  corridor_normal: [-0.1387, 0.9903]
- name: d4_513a
  p1: [56.3681, 9.9226]
  p2: [57.2594, 10.0474]
  room: 4.513A
  corridor_normal: [-0.1387, 0.9903]
- name: d4_515
  p1: [61.914, 10.6991]
  p2: [62.8053, 10.8239]
  room: '4.515'
  corridor_normal: [-0.1387, 0.9903]
- name: d4_515_b
  p1: [64.8851, 11.1151]
  p2: [65.7764, 11.2399]
  room: '4.515'
  corridor_normal: [-0.1387, 0.9903]
- name: d4_517
  p1: [77.2643, 12.8484]
  p2: [78.0566, 12.9593]
  room: '4.517'
  corridor_normal: [-0.1387, 0.9903]
- name: d4_519
  p1: [85.2365, 13.9647]
  p2: [86.1278, 14.0894]
  room: '4.519'
  corridor_normal: [-0.1387, 0.9903]
- name: d4_521
  p1: [89.7921, 14.6025]
  p2: [90.6834, 14.7273]
  room: '4.521'
  corridor_normal: [-0.1387, 0.9903]
- name: d4_523c
  p1: [94.3477, 15.2404]
  p2: [95.239, 15.3652]
  room: 4.523C
  corridor_normal: [-0.1387, 0.9903]
- name: d4_523c_b
  p1: [102.2704, 16.3497]
  p2: [103.1617, 16.4745]
  room: 4.523C
  corridor_normal: [-0.1387, 0.9903]
- name: d4_525c
  p1: [105.0433, 16.7379]
  p2: [105.9346, 16.8627]
  room: 4.525C
  corridor_normal: [-0.1387, 0.9903]
- name: d4_502
  p1: [12.3128, 6.5309]
  p2: [13.2041, 6.6557]
  room: '4.502'
  corridor_normal: [0.1387, -0.9903]
- name: d4_502_b
  p1: [18.0568, 7.3352]
  p2: [18.9481, 7.46]
  room: '4.502'
  corridor_normal: [0.1387, -0.9903]
- name: d4_504
  p1: [23.5532, 8.1048]
  p2: [24.4445, 8.2296]
  room: '4.504'
  corridor_normal: [0.1387, -0.9903]
- name: d4_506
  p1: [27.2174, 8.6178]
  p2: [28.1088, 8.7426]
  room: '4.506'
  corridor_normal: [0.1387, -0.9903]
- name: d4_506_b
  p1: [31.2283, 9.1794]
  p2: [32.1196, 9.3042]
  room: '4.506'
  corridor_normal: [0.1387, -0.9903]
- name: d4_508
  p1: [36.5762, 9.9282]
  p2: [37.4675, 10.053]
  room: '4.508'
  corridor_normal: [0.1387, -0.9903]
- name: d4_510
  p1: [45.2911, 11.1484]
  p2: [46.1824, 11.2732]
  room: '4.510'
  corridor_normal: [0.1387, -0.9903]
- name: d4_510_b
  p1: [49.4506, 11.7308]
  p2: [50.3419, 11.8556]
  room: '4.510'
  corridor_normal: [0.1387, -0.9903]
- name: d4_512
  p1: [66.2863, 14.0881]
  p2: [67.1776, 14.2129]
  room: '4.512'
  corridor_normal: [0.1387, -0.9903]
- name: d4_514
  p1: [89.9059, 17.3953]
  p2: [90.7972, 17.5201]
  room: '4.514'
  corridor_normal: [0.1387, -0.9903]
- name: d4_516
  p1: [92.976, 17.8251]
  p2: [93.8673, 17.9499]
  room: '4.516'
  corridor_normal: [0.1387, -0.9903]
- name: d4_518
  p1: [96.4422, 18.3105]
  p2: [97.3335, 18.4353]
  room: '4.518'
  corridor_normal: [0.1387, -0.9903]
- name: d4_520
  p1: [100.4035, 18.8651]
  p2: [101.2948, 18.9899]
  room: '4.520'
  corridor_normal: [0.1387, -0.9903]
- name: d4_520_b
  p1: [104.8105, 19.4822]
  p2: [105.7019, 19.607]
  room: '4.520'
  corridor_normal: [0.1387, -0.9903]
- name: d4_522
  p1: [108.0787, 19.9398]
  p2: [108.97, 20.0646]
  room: '4.522'
  corridor_normal: [0.1387, -0.9903]
- name: d4_524
  p1: [11.6781, 4.574]
  p2: [11.5533, 5.4653]
  room: '4.524'
  corridor_normal: [0.9903, 0.1387]
- name: d4_526
  p1: [110.811, 18.4543]
  p2: [110.6862, 19.3456]
  room: '4.526'
  corridor_normal: [-0.9903, -0.1387]
- name: d4_601
  p1: [68.9482, 22.8418]
  p2: [68.8234, 23.7331]
  room: '4.601'
  corridor_normal: [0.9903, 0.1387]
- name: d4_601_b
  p1: [68.4352, 26.5061]
  p2: [68.3104, 27.3974]
  room: '4.601'
  corridor_normal: [0.9903, 0.1387]
- name: d4_603b
  p1: [67.8112, 30.9626]
  p2: [67.6864, 31.8539]
  room: 4.603B
  corridor_normal: [0.9903, 0.1387]
- name: d4_605
  p1: [66.792, 38.2416]
  p2: [66.6672, 39.1329]
  room: '4.605'
  corridor_normal: [0.9903, 0.1387]
- name: d4_607
  p1: [63.7553, 59.93]
  p2: [63.6305, 60.8213]
  room: '4.607'
  corridor_normal: [0.9903, 0.1387]
- name: d4_602
  p1: [71.1804, 27.0924]
  p2: [71.0556, 27.9837]
  room: '4.602'
  corridor_normal: [-0.9903, -0.1387]
- name: d4_604
  p1: [66.7709, 58.5852]
  p2: [66.6461, 59.4765]
  room: '4.604'
  corridor_normal: [-0.9903, -0.1387]
- name: d4_606b
  p1: [64.398, 62.191]
  p2: [65.2893, 62.3158]
  room: 4.606B
  corridor_normal: [0.1387, -0.9903]
placards:
- id: placard_0
  text: '4.501'
  centre: [17.7185, 4.5266, 1.5]
  normal: [-0.1387, 0.9903, 0.0]
  size: [0.151, 0.051]
  door: d4_501
- id: placard_1
  text: '4.503'
  centre: [26.9765, 5.828, 1.5]
  normal: [-0.1387, 0.9903, 0.0]
  size: [0.151, 0.051]
  door: d4_503
- id: placard_2
  text: '4.505'
  centre: [33.013, 6.7136, 1.5]
  normal: [-0.1387, 0.9903, 0.0]
  size: [0.151, 0.051]
  door: d4_505
- id: placard_3
  text: '4.507'
  centre: [38.0191, 7.3792, 1.5]
  normal: [-0.1387, 0.9903, 0.0]
  size: [0.151, 0.051]
  door: d4_507
- id: placard_4
  text: 4.509A
  centre: [39.4541, 7.5801, 1.5]
  normal: [-0.1387, 0.9903, 0.0]
  size: [0.151, 0.051]
  door: d4_509a
- id: placard_5
  text: '4.511'
  centre: [50.1507, 9.0778, 1.5]
  normal: [-0.1387, 0.9903, 0.0]
  size: [0.151, 0.051]
  door: d4_511
- id: placard_6
  text: 4.513A
  centre: [55.7933, 9.8779, 1.5]
  normal: [-0.1387, 0.9903, 0.0]
  size: [0.151, 0.051]
  door: d4_513a
- id: placard_7
  text: '4.515'
  centre: [63.1771, 10.8765, 1.5]
  normal: [-0.1387, 0.9903, 0.0]
  size: [0.151, 0.051]
  door: d4_515
- id: placard_8
  text: '4.515'
  centre: [65.9989, 11.2766, 1.5]
  normal: [-0.1387, 0.9903, 0.0]
  size: [0.151, 0.051]
  door: d4_515_b
- id: placard_9
  text: '4.517'
  centre: [78.1808, 12.9772, 1.5]
  normal: [-0.1387, 0.9903, 0.0]
  size: [0.151, 0.051]
  door: d4_517
- id: placard_10
  text: '4.519'
  centre: [86.2493, 14.1272, 1.5]
  normal: [-0.1387, 0.9903, 0.0]
  size: [0.151, 0.051]
  door: d4_519
- id: placard_11
  text: '4.521'
  centre: [89.568, 14.5767, 1.5]
  normal: [-0.1387, 0.9903, 0.0]
  size: [0.151, 0.051]
  door: d4_521
- id: placard_12
  text: 4.523C
  centre: [95.6094, 15.4276, 1.5]
  normal: [-0.1387, 0.9903, 0.0]
  size: [0.151, 0.051]
  door: d4_523c
- id: placard_13
  text: 4.523C
  centre: [102.0387, 16.3783, 1.5]
  normal: [-0.1387, 0.9903, 0.0]
  size: [0.151, 0.051]
  door: d4_523c_b
- id: placard_14
  text: 4.525C
  centre: [104.8172, 16.727, 1.5]
  normal: [-0.1387, 0.9903, 0.0]
  size: [0.151, 0.051]
  door: d4_525c
- id: placard_15
  text: '4.502'
  centre: [13.3313, 6.6528, 1.5]
  normal: [0.1387, -0.9903, 0.0]
  size: [0.151, 0.051]
  door: d4_502
- id: placard_16
  text: '4.502'
  centre: [17.9347, 7.3024, 1.5]
  normal: [0.1387, -0.9903, 0.0]
  size: [0.151, 0.051]
  door: d4_502_b
- id: placard_17
  text: '4.504'
  centre: [23.3327, 8.0532, 1.5]
  normal: [0.1387, -0.9903, 0.0]
  size: [0.151, 0.051]
  door: d4_504
- id: placard_18
  text: '4.506'
  centre: [28.3349, 8.7536, 1.5]
  normal: [0.1387, -0.9903, 0.0]
  size: [0.151, 0.051]
  door: d4_506
- id: placard_19
  text: '4.506'
  centre: [31.1055, 9.1516, 1.5]
  normal: [0.1387, -0.9903, 0.0]
  size: [0.151, 0.051]
  door: d4_506_b
- id: placard_20
  text: '4.508'
  centre: [36.2078, 9.8509, 1.5]
  normal: [0.1387, -0.9903, 0.0]
  size: [0.151, 0.051]
  door: d4_508
- id: placard_21
  text: '4.510'
  centre: [45.1711, 11.1008, 1.5]
  normal: [0.1387, -0.9903, 0.0]
  size: [0.151, 0.051]
  door: d4_510
- id: placard_22
  text: '4.510'
  centre: [50.469, 11.8527, 1.5]
  normal: [0.1387, -0.9903, 0.0]
  size: [0.151, 0.051]
  door: d4_510_b
- id: placard_23
  text: '4.512'
  centre: [67.4066, 14.2041, 1.5]
  normal: [0.1387, -0.9903, 0.0]
  size: [0.151, 0.051]
  door: d4_512
- id: placard_24
  text: '4.514'
  centre: [89.6841, 17.3536, 1.5]
  normal: [0.1387, -0.9903, 0.0]
  size: [0.151, 0.051]
  door: d4_514
- id: placard_25
  text: '4.516'
  centre: [92.8525, 17.8023, 1.5]
  normal: [0.1387, -0.9903, 0.0]
  size: [0.151, 0.051]
  door: d4_516
- id: placard_26
  text: '4.518'
  centre: [97.559, 18.4512, 1.5]
  normal: [0.1387, -0.9903, 0.0]
  size: [0.151, 0.051]
  door: d4_518
- id: placard_27
  text: '4.520'
  centre: [100.0331, 18.8026, 1.5]
  normal: [0.1387, -0.9903, 0.0]
  size: [0.151, 0.051]
  door: d4_520
- id: placard_28
  text: '4.520'
  centre: [106.0745, 19.6536, 1.5]
  normal: [0.1387, -0.9903, 0.0]
  size: [0.151, 0.051]
  door: d4_520_b
- id: placard_29
  text: '4.522'
  centre: [107.9572, 19.9021, 1.5]
  normal: [0.1387, -0.9903, 0.0]
  size: [0.151, 0.051]
  door: d4_522
- id: placard_30
  text: '4.524'
  centre: [11.7148, 4.3514, 1.5]
  normal: [0.9903, 0.1387, 0.0]
  size: [0.151, 0.051]
  door: d4_524
- id: placard_31
  text: '4.526'
  centre: [110.5861, 19.9127, 1.5]
  normal: [-0.9903, -0.1387, 0.0]
  size: [0.151, 0.051]
  door: d4_526
- id: placard_32
  text: '4.601'
  centre: [68.8125, 23.9593, 1.5]
  normal: [0.9903, 0.1387, 0.0]
  size: [0.151, 0.051]
  door: d4_601
- id: placard_33
  text: '4.601'
  centre: [68.463, 26.3832, 1.5]
  normal: [0.9903, 0.1387, 0.0]
  size: [0.151, 0.051]
  door: d4_601_b
- id: placard_34
  text: 4.603B
  centre: [67.8628, 30.7421, 1.5]
  normal: [0.9903, 0.1387, 0.0]
  size: [0.151, 0.051]
  door: d4_603b
- id: placard_35
  text: '4.605'
  centre: [66.6652, 39.2593, 1.5]
  normal: [0.9903, 0.1387, 0.0]
  size: [0.151, 0.051]
  door: d4_605
- id: placard_36
  text: '4.607'
  centre: [63.6145, 61.0468, 1.5]
  normal: [0.9903, 0.1387, 0.0]
  size: [0.151, 0.051]
  door: d4_607
- id: placard_37
  text: '4.602'
  centre: [71.1874, 26.9666, 1.5]
  normal: [-0.9903, -0.1387, 0.0]
  size: [0.151, 0.051]
  door: d4_602
- id: placard_38
  text: '4.604'
  centre: [66.7868, 58.3597, 1.5]
  normal: [-0.9903, -0.1387, 0.0]
  size: [0.151, 0.051]
  door: d4_604
- id: placard_39
  text: 4.606B
  centre: [65.5161, 62.3218, 1.5]
  normal: [0.1387, -0.9903, 0.0]
  size: [0.151, 0.051]
  door: d4_606b
distractors:
- id: distractor_0
  kind: number_sign
  text: STAIRS
  centre: [42.0018, 10.6621, 1.9]
  normal: [0.1387, -0.9903, 0.0]
  size: [0.25, 0.1]
- id: distractor_1
  kind: exit_sign
  text: SORTIE EXIT
  centre: [60.7015, 64.69, 2.1]
  normal: [1.0, 0.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_2
  kind: exit_sign
  text: EXIT
  centre: [72.9255, 40.666, 2.1]
  normal: [0.0, 1.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_3
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [47.0255, 13.214, 1.8]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_4
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [44.1495, 16.84, 1.8]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_5
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [28.8755, 6.066, 1.8]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_6
  kind: exit_sign
  text: EXIT
  centre: [72.8495, 59.49, 2.1]
  normal: [-1.0, 0.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_7
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [7.3755, 8.164, 1.8]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_8
  kind: exit_sign
  text: EXIT
  centre: [74.2495, 49.14, 2.1]
  normal: [-1.0, 0.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_9
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [15.8755, 0.214, 1.8]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_10
  kind: number_sign
  text: B-12
  centre: [55.5515, 42.74, 1.6]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_11
  kind: poster
  text: AI COLLOQUIUM
  centre: [60.6755, 67.614, 1.45]
  normal: [0.0, -1.0, 0.0]
  size: [0.42, 0.59]
- id: distractor_12
  kind: number_sign
  text: '42'
  centre: [85.9495, 19.64, 1.6]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_13
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [66.5255, 64.066, 1.8]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_14
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [10.6015, 12.34, 1.8]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_15
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [63.5755, 28.916, 1.8]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_16
  kind: number_sign
  text: ZONE 4
  centre: [76.8495, 30.64, 1.6]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_17
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [19.9255, 4.816, 1.8]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_18
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [32.9755, 9.566, 1.8]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_19
  kind: number_sign
  text: ZONE 4
  centre: [55.2515, 44.89, 1.6]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_20
  kind: number_sign
  text: ZONE 4
  centre: [54.1015, 8.44, 1.6]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_21
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [49.7755, 16.416, 1.8]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_22
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [42.8995, 3.29, 1.8]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_23
  kind: exit_sign
  text: EXIT
  centre: [68.9495, 17.04, 2.1]
  normal: [-1.0, 0.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_24
  kind: number_sign
  text: ZONE 4
  centre: [83.0255, 13.666, 1.6]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_25
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [81.9255, 4.216, 1.8]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_26
  kind: number_sign
  text: B-12
  centre: [35.2755, 11.664, 1.6]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_27
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [72.1495, 20.24, 1.8]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_28
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [39.9515, 2.49, 1.8]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_29
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [92.9515, 8.94, 1.8]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.3]
meta:
  generator: floorplan.generate_floor
  version: 1
  seed: 9001
  layout: T
  floor: 4
  scale: 1.0
  attempt: 0
  ragged: {seed: 9001, rotation_deg: 7.971, max_bump_cells: 2}
