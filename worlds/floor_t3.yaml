format: placard_discovery_world
version: 1
name: floor_t3
role: test
walls:
  image: floor_t3.walls.png
  resolution: 0.05
  origin: [-3.63772, -2.727229, 0.0]
  negate: 0
  occupied_thresh: 0.65
  free_thresh: 0.196
  unknown: wall
  height: 2.5
start: [9.5831, 51.4335, 1.6657]
doors:
- name: d4_stairs_1
  p1: [8.4535, 48.7896]
  p2: [8.3682, 49.6855]
  room: null
  corridor_normal: [0.9955, 0.0947]
- name: d4_stairs_2
  p1: [52.0761, 27.9285]
  p2: [51.9908, 28.8244]
  room: null
  corridor_normal: [-0.9955, -0.0947]
- name: d4_601
  p1: [12.3283, 8.0735]
  p2: [12.243, 8.9695]
  room: '4.601'
  corridor_normal: [0.9955, 0.0947]
- name: d4_603
  p1: [10.1825, 30.6216]
  p2: [10.0972, 31.5176]
  room: '4.603'
  corridor_normal: [0.9955, 0.0947]
- name: d4_605
  p1: [7.7856, 55.8079]
  p2: [7.6719, 57.0025]
  room: '4.605'
  corridor_normal: [0.9955, 0.0947]
- name: d4_602
  p1: [15.1322, 7.6372]
  p2: [15.0565, 8.4336]
  room: '4.602'
  corridor_normal: [-0.9955, -0.0947]
- name: d4_604b
  p1: [12.5743, 34.5158]
  p2: [12.489, 35.4117]
  room: 4.604B
  corridor_normal: [-0.9955, -0.0947]
- name: d4_606
  p1: [12.238, 38.0498]
  p2: [12.1527, 38.9457]
  room: '4.606'
  corridor_normal: [-0.9955, -0.0947]
- name: d4_608
  p1: [11.2669, 48.2537]
  p2: [11.1817, 49.1496]
  room: '4.608'
  corridor_normal: [-0.9955, -0.0947]
- name: d4_610
  p1: [10.6938, 54.2765]
  p2: [10.5801, 55.4711]
  room: '4.610'
  corridor_normal: [-0.9955, -0.0947]
- name: d4_610_b
  p1: [10.1016, 60.4984]
  p2: [9.988, 61.693]
  room: '4.610'
  corridor_normal: [-0.9955, -0.0947]
- name: d4_612
  p1: [13.409, 6.2176]
  p2: [14.3049, 6.3028]
  room: '4.612'
  corridor_normal: [-0.0947, 0.9955]
- name: d4_614
  p1: [7.6773, 66.4454]
  p2: [8.5733, 66.5307]
  room: '4.614'
  corridor_normal: [0.0947, -0.9955]
- name: d4_801
  p1: [51.0534, 12.8136]
  p2: [50.9681, 13.7095]
  room: '4.801'
  corridor_normal: [0.9955, 0.0947]
- name: d4_803
  p1: [50.6839, 16.6961]
  p2: [50.5987, 17.592]
  room: '4.803'
  corridor_normal: [0.9955, 0.0947]
- name: d4_805
  p1: [48.5286, 39.3437]
  p2: [48.4434, 40.2397]
  room: '4.805'
  corridor_normal: [0.9955, 0.0947]
- name: d4_807
  p1: [48.2349, 42.4298]
  p2: [48.1497, 43.3257]
  room: '4.807'
  corridor_normal: [0.9955, 0.0947]
- name: d4_809
  p1: [47.5339, 49.7965]
  p2: [47.4486, 50.6925]
  room: '4.809'
  corridor_normal: [0.9955, 0.0947]
- name: d4_809_b
  p1: [47.046, 54.9233]
  p2: [46.9607, 55.8193]
  room: '4.809'
  corridor_normal: [0.9955, 0.0947]
- name: d4_811a
  p1: [46.7854, 57.661]
  p2: [46.7002, 58.5569]
  room: 4.811A
  corridor_normal: [0.9955, 0.0947]
- name: d4_813
  p1: [46.4065, 61.643]
  p2: [46.2928, 62.8376]
  room: '4.813'
  corridor_normal: [0.9955, 0.0947]
- name: d4_813_b
  p1: [46.0986, 64.8784]
  p2: [45.9849, 66.073]
  room: '4.813'
  corridor_normal: [0.9955, 0.0947]
- name: d4_802
  p1: [53.2413, 15.6838]
  p2: [53.1276, 16.8784]
  room: '4.802'
  corridor_normal: [-0.9955, -0.0947]
- name: d4_804
  p1: [52.8624, 19.6658]
  p2: [52.7771, 20.5617]
  room: '4.804'
  corridor_normal: [-0.9955, -0.0947]
- name: d4_806
  p1: [52.4597, 23.8967]
  p2: [52.3745, 24.7926]
  room: '4.806'
  corridor_normal: [-0.9955, -0.0947]
- name: d4_808c
  p1: [51.7208, 31.6616]
  p2: [51.6355, 32.5575]
  room: 4.808C
  corridor_normal: [-0.9955, -0.0947]
- name: d4_810
  p1: [51.3513, 35.5441]
  p2: [51.266, 36.44]
  room: '4.810'
  corridor_normal: [-0.9955, -0.0947]
- name: d4_810_b
  p1: [50.9581, 39.6754]
  p2: [50.8729, 40.5713]
  room: '4.810'
  corridor_normal: [-0.9955, -0.0947]
- name: d4_812
  p1: [50.5697, 43.7569]
  p2: [50.4844, 44.6529]
  room: '4.812'
  corridor_normal: [-0.9955, -0.0947]
- name: d4_814
  p1: [49.4518, 55.5039]
  p2: [49.3665, 56.3998]
  room: '4.814'
  corridor_normal: [-0.9955, -0.0947]
- name: d4_816
  p1: [48.945, 60.8298]
  p2: [48.8597, 61.7258]
  room: '4.816'
  corridor_normal: [-0.9955, -0.0947]
- name: d4_818
  p1: [48.206, 68.5947]
  p2: [48.1207, 69.4907]
  room: '4.818'
  corridor_normal: [-0.9955, -0.0947]
- name: d4_820
  p1: [52.07, 10.0475]
  p2: [52.966, 10.1327]
  room: '4.820'
  corridor_normal: [-0.0947, 0.9955]
- name: d4_822
  p1: [46.3668, 69.9767]
  p2: [47.2627, 70.062]
  room: '4.822'
  corridor_normal: [0.0947, -0.9955]
- name: d4_501
  p1: [36.8738, 66.8131]
  p2: [37.7698, 66.8984]
  room: '4.501'
  corridor_normal: [-0.0947, 0.9955]
- name: d4_502
  p1: [26.5255, 67.8876]
  p2: [27.3219, 67.9634]
  room: '4.502'
  corridor_normal: [0.0947, -0.9955]
- name: d4_504
  p1: [30.7564, 68.2902]
  p2: [31.6523, 68.3755]
  room: '4.504'
  corridor_normal: [0.0947, -0.9955]
placards:
- id: placard_0
  text: '4.601'
  centre: [12.2719, 9.1987, 1.5]
  normal: [0.9955, 0.0947, 0.0]
  size: [0.151, 0.051]
  door: d4_601
- id: placard_1
  text: '4.603'
  centre: [10.0714, 31.7417, 1.5]
  normal: [0.9955, 0.0947, 0.0]
  size: [0.151, 0.051]
  door: d4_603
- id: placard_2
  text: '4.605'
  centre: [7.8217, 55.4341, 1.5]
  normal: [0.9955, 0.0947, 0.0]
  size: [0.151, 0.051]
  door: d4_605
- id: placard_3
  text: '4.602'
  centre: [15.1531, 7.4127, 1.5]
  normal: [-0.9955, -0.0947, 0.0]
  size: [0.151, 0.051]
  door: d4_602
- id: placard_4
  text: 4.604B
  centre: [12.4523, 35.6347, 1.5]
  normal: [-0.9955, -0.0947, 0.0]
  size: [0.151, 0.051]
  door: d4_604b
- id: placard_5
  text: '4.606'
  centre: [12.2539, 37.8248, 1.5]
  normal: [-0.9955, -0.0947, 0.0]
  size: [0.151, 0.051]
  door: d4_606
- id: placard_6
  text: '4.608'
  centre: [11.1001, 49.3684, 1.5]
  normal: [-0.9955, -0.0947, 0.0]
  size: [0.151, 0.051]
  door: d4_608
- id: placard_7
  text: '4.610'
  centre: [10.5532, 55.695, 1.5]
  normal: [-0.9955, -0.0947, 0.0]
  size: [0.151, 0.051]
  door: d4_610
- id: placard_8
  text: '4.610'
  centre: [10.1026, 60.2719, 1.5]
  normal: [-0.9955, -0.0947, 0.0]
  size: [0.151, 0.051]
  door: d4_610_b
- id: placard_9
  text: '4.612'
  centre: [14.5284, 6.3346, 1.5]
  normal: [-0.0947, 0.9955, 0.0]
  size: [0.151, 0.051]
  door: d4_612
- id: placard_10
  text: '4.614'
  centre: [7.4538, 66.4136, 1.5]
  normal: [0.0947, -0.9955, 0.0]
  size: [0.151, 0.051]
  door: d4_614
- id: placard_11
  text: '4.801'
  centre: [50.9717, 13.8359, 1.5]
  normal: [0.9955, 0.0947, 0.0]
  size: [0.151, 0.051]
  door: d4_801
- id: placard_12
  text: '4.803'
  centre: [50.7207, 16.473, 1.5]
  normal: [0.9955, 0.0947, 0.0]
  size: [0.151, 0.051]
  door: d4_803
- id: placard_13
  text: '4.805'
  centre: [48.4225, 40.4642, 1.5]
  normal: [0.9955, 0.0947, 0.0]
  size: [0.151, 0.051]
  door: d4_805
- id: placard_14
  text: '4.807'
  centre: [48.3215, 42.2115, 1.5]
  normal: [0.9955, 0.0947, 0.0]
  size: [0.151, 0.051]
  door: d4_807
- id: placard_15
  text: '4.809'
  centre: [47.5707, 49.5735, 1.5]
  normal: [0.9955, 0.0947, 0.0]
  size: [0.151, 0.051]
  door: d4_809
- id: placard_16
  text: '4.809'
  centre: [47.0728, 54.6994, 1.5]
  normal: [0.9955, 0.0947, 0.0]
  size: [0.151, 0.051]
  door: d4_809_b
- id: placard_17
  text: 4.811A
  centre: [46.8222, 57.4379, 1.5]
  normal: [0.9955, 0.0947, 0.0]
  size: [0.151, 0.051]
  door: d4_811a
- id: placard_18
  text: '4.813'
  centre: [46.3118, 63.0659, 1.5]
  normal: [0.9955, 0.0947, 0.0]
  size: [0.151, 0.051]
  door: d4_813
- id: placard_19
  text: '4.813'
  centre: [45.974, 66.2984, 1.5]
  normal: [0.9955, 0.0947, 0.0]
  size: [0.151, 0.051]
  door: d4_813_b
- id: placard_20
  text: '4.802'
  centre: [53.2522, 15.4583, 1.5]
  normal: [-0.9955, -0.0947, 0.0]
  size: [0.151, 0.051]
  door: d4_802
- id: placard_21
  text: '4.804'
  centre: [52.7, 20.6805, 1.5]
  normal: [-0.9955, -0.0947, 0.0]
  size: [0.151, 0.051]
  door: d4_804
- id: placard_22
  text: '4.806'
  centre: [52.3526, 25.0171, 1.5]
  normal: [-0.9955, -0.0947, 0.0]
  size: [0.151, 0.051]
  door: d4_806
- id: placard_23
  text: 4.808C
  centre: [51.7509, 31.2873, 1.5]
  normal: [-0.9955, -0.0947, 0.0]
  size: [0.151, 0.051]
  door: d4_808c
- id: placard_24
  text: '4.810'
  centre: [51.3527, 35.4181, 1.5]
  normal: [-0.9955, -0.0947, 0.0]
  size: [0.151, 0.051]
  door: d4_810
- id: placard_25
  text: '4.810'
  centre: [50.851, 40.7958, 1.5]
  normal: [-0.9955, -0.0947, 0.0]
  size: [0.151, 0.051]
  door: d4_810_b
- id: placard_26
  text: '4.812'
  centre: [50.4526, 44.8764, 1.5]
  normal: [-0.9955, -0.0947, 0.0]
  size: [0.151, 0.051]
  door: d4_812
- id: placard_27
  text: '4.814'
  centre: [49.4528, 55.2774, 1.5]
  normal: [-0.9955, -0.0947, 0.0]
  size: [0.151, 0.051]
  door: d4_814
- id: placard_28
  text: '4.816'
  centre: [48.8523, 61.8511, 1.5]
  normal: [-0.9955, -0.0947, 0.0]
  size: [0.151, 0.051]
  door: d4_816
- id: placard_29
  text: '4.818'
  centre: [48.202, 68.3678, 1.5]
  normal: [-0.9955, -0.0947, 0.0]
  size: [0.151, 0.051]
  door: d4_818
- id: placard_30
  text: '4.820'
  centre: [53.3383, 10.1837, 1.5]
  normal: [-0.0947, 0.9955, 0.0]
  size: [0.151, 0.051]
  door: d4_820
- id: placard_31
  text: '4.822'
  centre: [47.8362, 70.111, 1.5]
  normal: [0.0947, -0.9955, 0.0]
  size: [0.151, 0.051]
  door: d4_822
- id: placard_32
  text: '4.501'
  centre: [38.1435, 66.9345, 1.5]
  normal: [-0.0947, 0.9955, 0.0]
  size: [0.151, 0.051]
  door: d4_501
- id: placard_33
  text: '4.502'
  centre: [27.4478, 67.9648, 1.5]
  normal: [0.0947, -0.9955, 0.0]
  size: [0.151, 0.051]
  door: d4_502
- id: placard_34
  text: '4.504'
  centre: [32.0262, 68.4105, 1.5]
  normal: [0.0947, -0.9955, 0.0]
  size: [0.151, 0.051]
  door: d4_504
distractors:
- id: distractor_0
  kind: number_sign
  text: STAIRS
  centre: [8.3725, 49.9622, 1.9]
  normal: [0.9955, 0.0947, 0.0]
  size: [0.25, 0.1]
- id: distractor_1
  kind: number_sign
  text: STAIRS
  centre: [51.9493, 29.0967, 1.9]
  normal: [-0.9955, -0.0947, 0.0]
  size: [0.25, 0.1]
- id: distractor_2
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [43.4373, 56.3738, 1.8]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_3
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [5.7133, 43.3478, 1.8]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_4
  kind: number_sign
  text: AREA 7
  centre: [52.4873, 41.4238, 1.6]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_5
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [8.7113, 19.1478, 1.8]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_6
  kind: number_sign
  text: AREA 7
  centre: [12.6873, -0.8262, 1.6]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_7
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [16.5133, 34.1478, 1.8]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_8
  kind: number_sign
  text: '42'
  centre: [16.9873, 76.4218, 1.6]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_9
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [40.8873, 59.7738, 1.8]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_10
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [39.9873, 69.1718, 1.8]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_11
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [17.3373, 58.0218, 1.8]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_12
  kind: exit_sign
  text: EXIT
  centre: [40.1373, 78.7218, 2.1]
  normal: [0.0, -1.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_13
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [2.8633, 23.1978, 1.8]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_14
  kind: poster
  text: AI COLLOQUIUM
  centre: [56.6373, 19.2718, 1.45]
  normal: [0.0, -1.0, 0.0]
  size: [0.42, 0.59]
- id: distractor_15
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [17.7873, 28.8738, 1.8]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_16
  kind: exit_sign
  text: EXIT
  centre: [15.8873, 45.9218, 2.1]
  normal: [0.0, -1.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_17
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [53.2133, 17.5978, 1.8]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_18
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [39.0873, 63.3238, 1.8]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_19
  kind: exit_sign
  text: SORTIE EXIT
  centre: [29.4873, 68.3238, 2.1]
  normal: [0.0, 1.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_20
  kind: number_sign
  text: AREA 7
  centre: [9.0633, 7.6478, 1.6]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_21
  kind: exit_sign
  text: EXIT
  centre: [42.6613, 53.4478, 2.1]
  normal: [-1.0, 0.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_22
  kind: number_sign
  text: AREA 7
  centre: [7.4873, 51.8238, 1.6]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_23
  kind: number_sign
  text: ZONE 4
  centre: [56.1373, 41.6218, 1.6]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_24
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [38.5113, 69.7978, 1.8]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_25
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [53.9373, 19.1738, 1.8]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_26
  kind: poster
  text: ROBOTICS TALK
  centre: [56.5613, 39.3478, 1.45]
  normal: [-1.0, 0.0, 0.0]
  size: [0.42, 0.59]
- id: distractor_27
  kind: exit_sign
  text: EXIT
  centre: [50.0373, 46.5218, 2.1]
  normal: [0.0, -1.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_28
  kind: number_sign
  text: '42'
  centre: [18.5633, 15.4978, 1.6]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_29
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [56.2873, 60.5218, 1.8]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_30
  kind: exit_sign
  text: EXIT
  centre: [53.6633, 13.1978, 2.1]
  normal: [1.0, 0.0, 0.0]
  size: [0.3, 0.15]
meta:
  generator: floorplan.generate_floor
  version: 1
  seed: 9003
  layout: U
  floor: 4
  scale: 1.0
  attempt: 0
  ragged: {seed: 9003, rotation_deg: 5.436, max_bump_cells: 2}
