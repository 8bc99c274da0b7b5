format: placard_discovery_world
version: 1
name: floor_t4
role: test
walls:
  image: floor_t4.walls.png
  resolution: 0.05
  origin: [-4.608935, -3.472686, 0.0]
  negate: 0
  occupied_thresh: 0.65
  free_thresh: 0.196
  unknown: wall
  height: 2.5
start: [9.5662, 41.9483, 1.7035]
doors:
- name: d1_stairs_1
  p1: [37.1429, 11.6567]
  p2: [38.035, 11.7758]
  room: null
  corridor_normal: [0.1324, -0.9912]
- name: d1_801
  p1: [12.7759, 7.8986]
  p2: [12.6568, 8.7907]
  room: '1.801'
  corridor_normal: [0.9912, 0.1324]
- name: d1_803a
  p1: [12.0612, 13.2511]
  p2: [11.9421, 14.1432]
  room: 1.803A
  corridor_normal: [0.9912, 0.1324]
- name: d1_805
  p1: [9.4473, 32.8274]
  p2: [9.3282, 33.7194]
  room: '1.805'
  corridor_normal: [0.9912, 0.1324]
- name: d1_807
  p1: [8.812, 37.5851]
  p2: [8.7061, 38.3781]
  room: '1.807'
  corridor_normal: [0.9912, 0.1324]
- name: d1_809
  p1: [8.448, 40.3109]
  p2: [8.3289, 41.203]
  room: '1.809'
  corridor_normal: [0.9912, 0.1324]
- name: d1_809_b
  p1: [7.601, 46.6546]
  p2: [7.4819, 47.5467]
  room: '1.809'
  corridor_normal: [0.9912, 0.1324]
- name: d1_811
  p1: [6.1981, 57.1614]
  p2: [6.0789, 58.0535]
  room: '1.811'
  corridor_normal: [0.9912, 0.1324]
- name: d1_802
  p1: [13.9237, 18.9477]
  p2: [13.8045, 19.8398]
  room: '1.802'
  corridor_normal: [-0.9912, -0.1324]
- name: d1_804
  p1: [11.1774, 39.5152]
  p2: [11.0582, 40.4072]
  room: '1.804'
  corridor_normal: [-0.9912, -0.1324]
- name: d1_804_b
  p1: [10.4428, 45.0163]
  p2: [10.3237, 45.9084]
  room: '1.804'
  corridor_normal: [-0.9912, -0.1324]
- name: d1_806
  p1: [9.7149, 50.468]
  p2: [9.5561, 51.6574]
  room: '1.806'
  corridor_normal: [-0.9912, -0.1324]
- name: d1_806_b
  p1: [9.2318, 54.0858]
  p2: [9.073, 55.2753]
  room: '1.806'
  corridor_normal: [-0.9912, -0.1324]
- name: d1_808
  p1: [13.8567, 6.2269]
  p2: [14.7488, 6.3461]
  room: '1.808'
  corridor_normal: [-0.1324, 0.9912]
- name: d1_810
  p1: [6.531, 61.09]
  p2: [7.4231, 61.2091]
  room: '1.810'
  corridor_normal: [0.1324, -0.9912]
- name: d1_901
  p1: [46.4135, 15.5176]
  p2: [46.2943, 16.4097]
  room: '1.901'
  corridor_normal: [0.9912, 0.1324]
- name: d1_903
  p1: [45.9502, 18.9868]
  p2: [45.8311, 19.8789]
  room: '1.903'
  corridor_normal: [0.9912, 0.1324]
- name: d1_905
  p1: [45.2091, 24.5376]
  p2: [45.0899, 25.4296]
  room: '1.905'
  corridor_normal: [0.9912, 0.1324]
- name: d1_907
  p1: [42.4231, 45.4024]
  p2: [42.2642, 46.5918]
  room: '1.907'
  corridor_normal: [0.9912, 0.1324]
- name: d1_907_b
  p1: [41.8341, 49.8132]
  p2: [41.6753, 51.0027]
  room: '1.907'
  corridor_normal: [0.9912, 0.1324]
- name: d1_909
  p1: [41.3907, 53.1338]
  p2: [41.2716, 54.0258]
  room: '1.909'
  corridor_normal: [0.9912, 0.1324]
- name: d1_911a
  p1: [40.3451, 60.9643]
  p2: [40.2393, 61.7572]
  room: 1.911A
  corridor_normal: [0.9912, 0.1324]
- name: d1_902
  p1: [48.994, 15.4586]
  p2: [48.8749, 16.3507]
  room: '1.902'
  corridor_normal: [-0.9912, -0.1324]
- name: d1_904c
  p1: [45.4403, 42.0724]
  p2: [45.2815, 43.2619]
  room: 1.904C
  corridor_normal: [-0.9912, -0.1324]
- name: d1_904c_b
  p1: [44.858, 46.4337]
  p2: [44.6992, 47.6232]
  room: 1.904C
  corridor_normal: [-0.9912, -0.1324]
- name: d1_906
  p1: [44.1896, 51.4393]
  p2: [44.0705, 52.3314]
  room: '1.906'
  corridor_normal: [-0.9912, -0.1324]
- name: d1_906_b
  p1: [43.6271, 55.6519]
  p2: [43.508, 56.544]
  room: '1.906'
  corridor_normal: [-0.9912, -0.1324]
- name: d1_908
  p1: [43.1903, 58.9229]
  p2: [43.0712, 59.815]
  room: '1.908'
  corridor_normal: [-0.9912, -0.1324]
- name: d1_908_b
  p1: [42.6477, 62.9868]
  p2: [42.5286, 63.8789]
  room: '1.908'
  corridor_normal: [-0.9912, -0.1324]
- name: d1_910
  p1: [47.8483, 10.8162]
  p2: [48.7404, 10.9353]
  room: '1.910'
  corridor_normal: [-0.1324, 0.9912]
- name: d1_912c
  p1: [40.5293, 65.6297]
  p2: [41.4214, 65.7488]
  room: 1.912C
  corridor_normal: [0.1324, -0.9912]
- name: d1_201
  p1: [17.3785, 60.3189]
  p2: [18.2706, 60.438]
  room: '1.201'
  corridor_normal: [-0.1324, 0.9912]
- name: d1_203
  p1: [33.1882, 62.4299]
  p2: [34.0803, 62.549]
  room: '1.203'
  corridor_normal: [-0.1324, 0.9912]
- name: d1_202a
  p1: [19.7108, 62.4967]
  p2: [20.6029, 62.6159]
  room: 1.202A
  corridor_normal: [0.1324, -0.9912]
- name: d1_204
  p1: [31.6548, 64.0916]
  p2: [32.5469, 64.2107]
  room: '1.204'
  corridor_normal: [0.1324, -0.9912]
- name: d1_206
  p1: [33.7363, 64.3695]
  p2: [34.6284, 64.4886]
  room: '1.206'
  corridor_normal: [0.1324, -0.9912]
- name: d1_401c
  p1: [21.5913, 7.6128]
  p2: [22.4834, 7.7319]
  room: 1.401C
  corridor_normal: [-0.1324, 0.9912]
- name: d1_403
  p1: [25.4074, 8.1224]
  p2: [26.2995, 8.2415]
  room: '1.403'
  corridor_normal: [-0.1324, 0.9912]
- name: d1_405c
  p1: [43.0013, 10.4716]
  p2: [43.8934, 10.5907]
  room: 1.405C
  corridor_normal: [-0.1324, 0.9912]
- name: d1_402c
  p1: [30.254, 10.7368]
  p2: [31.1461, 10.8559]
  room: 1.402C
  corridor_normal: [0.1324, -0.9912]
placards:
- id: placard_0
  text: '1.801'
  centre: [12.6556, 8.9171, 1.5]
  normal: [0.9912, 0.1324, 0.0]
  size: [0.151, 0.051]
  door: d1_801
- id: placard_1
  text: 1.803A
  centre: [12.1031, 13.1301, 1.5]
  normal: [0.9912, 0.1324, 0.0]
  size: [0.151, 0.051]
  door: d1_803a
- id: placard_2
  text: '1.805'
  centre: [9.552, 32.4625, 1.5]
  normal: [0.9912, 0.1324, 0.0]
  size: [0.151, 0.051]
  door: d1_805
- id: placard_3
  text: '1.807'
  centre: [8.8523, 37.363, 1.5]
  normal: [0.9912, 0.1324, 0.0]
  size: [0.151, 0.051]
  door: d1_807
- id: placard_4
  text: '1.809'
  centre: [8.3525, 41.3328, 1.5]
  normal: [0.9912, 0.1324, 0.0]
  size: [0.151, 0.051]
  door: d1_809
- id: placard_5
  text: '1.809'
  centre: [7.4525, 47.9216, 1.5]
  normal: [0.9912, 0.1324, 0.0]
  size: [0.151, 0.051]
  door: d1_809_b
- id: placard_6
  text: '1.811'
  centre: [6.3045, 56.595, 1.5]
  normal: [0.9912, 0.1324, 0.0]
  size: [0.151, 0.051]
  door: d1_811
- id: placard_7
  text: '1.802'
  centre: [13.9795, 18.3746, 1.5]
  normal: [-0.9912, -0.1324, 0.0]
  size: [0.151, 0.051]
  door: d1_802
- id: placard_8
  text: '1.804'
  centre: [11.177, 39.2876, 1.5]
  normal: [-0.9912, -0.1324, 0.0]
  size: [0.151, 0.051]
  door: d1_804
- id: placard_9
  text: '1.804'
  centre: [10.2785, 46.1299, 1.5]
  normal: [-0.9912, -0.1324, 0.0]
  size: [0.151, 0.051]
  door: d1_804_b
- id: placard_10
  text: '1.806'
  centre: [9.726, 50.3428, 1.5]
  normal: [-0.9912, -0.1324, 0.0]
  size: [0.151, 0.051]
  door: d1_806
- id: placard_11
  text: '1.806'
  centre: [9.2281, 53.9587, 1.5]
  normal: [-0.9912, -0.1324, 0.0]
  size: [0.151, 0.051]
  door: d1_806_b
- id: placard_12
  text: '1.808'
  centre: [14.9636, 6.4408, 1.5]
  normal: [-0.1324, 0.9912, 0.0]
  size: [0.151, 0.051]
  door: d1_808
- id: placard_13
  text: '1.810'
  centre: [7.65, 61.2137, 1.5]
  normal: [0.1324, -0.9912, 0.0]
  size: [0.151, 0.051]
  door: d1_810
- id: placard_14
  text: '1.901'
  centre: [46.3046, 16.7899, 1.5]
  normal: [0.9912, 0.1324, 0.0]
  size: [0.151, 0.051]
  door: d1_901
- id: placard_15
  text: '1.903'
  centre: [46.002, 18.8671, 1.5]
  normal: [0.9912, 0.1324, 0.0]
  size: [0.151, 0.051]
  door: d1_903
- id: placard_16
  text: '1.905'
  centre: [45.2543, 24.3161, 1.5]
  normal: [0.9912, 0.1324, 0.0]
  size: [0.151, 0.051]
  door: d1_905
- id: placard_17
  text: '1.907'
  centre: [42.4534, 45.1789, 1.5]
  normal: [0.9912, 0.1324, 0.0]
  size: [0.151, 0.051]
  door: d1_907
- id: placard_18
  text: '1.907'
  centre: [41.6558, 51.2276, 1.5]
  normal: [0.9912, 0.1324, 0.0]
  size: [0.151, 0.051]
  door: d1_907_b
- id: placard_19
  text: '1.909'
  centre: [41.2522, 54.2507, 1.5]
  normal: [0.9912, 0.1324, 0.0]
  size: [0.151, 0.051]
  door: d1_909
- id: placard_20
  text: 1.911A
  centre: [40.2991, 61.9927, 1.5]
  normal: [0.9912, 0.1324, 0.0]
  size: [0.151, 0.051]
  door: d1_911a
- id: placard_21
  text: '1.902'
  centre: [48.8296, 16.5722, 1.5]
  normal: [-0.9912, -0.1324, 0.0]
  size: [0.151, 0.051]
  door: d1_902
- id: placard_22
  text: 1.904C
  centre: [45.2264, 43.482, 1.5]
  normal: [-0.9912, -0.1324, 0.0]
  size: [0.151, 0.051]
  door: d1_904c
- id: placard_23
  text: 1.904C
  centre: [44.6292, 47.8413, 1.5]
  normal: [-0.9912, -0.1324, 0.0]
  size: [0.151, 0.051]
  door: d1_904c_b
- id: placard_24
  text: '1.906'
  centre: [44.0302, 52.5535, 1.5]
  normal: [-0.9912, -0.1324, 0.0]
  size: [0.151, 0.051]
  door: d1_906
- id: placard_25
  text: '1.906'
  centre: [43.4281, 56.7608, 1.5]
  normal: [-0.9912, -0.1324, 0.0]
  size: [0.151, 0.051]
  door: d1_906_b
- id: placard_26
  text: '1.908'
  centre: [43.026, 60.0364, 1.5]
  normal: [-0.9912, -0.1324, 0.0]
  size: [0.151, 0.051]
  door: d1_908
- id: placard_27
  text: '1.908'
  centre: [42.6771, 62.6119, 1.5]
  normal: [-0.9912, -0.1324, 0.0]
  size: [0.151, 0.051]
  door: d1_908_b
- id: placard_28
  text: '1.910'
  centre: [47.2778, 10.7405, 1.5]
  normal: [-0.1324, 0.9912, 0.0]
  size: [0.151, 0.051]
  door: d1_910
- id: placard_29
  text: 1.912C
  centre: [41.6469, 65.7633, 1.5]
  normal: [0.1324, -0.9912, 0.0]
  size: [0.151, 0.051]
  door: d1_912c
- id: placard_30
  text: '1.201'
  centre: [18.4914, 60.4882, 1.5]
  normal: [-0.1324, 0.9912, 0.0]
  size: [0.151, 0.051]
  door: d1_201
- id: placard_31
  text: '1.203'
  centre: [34.3024, 62.5893, 1.5]
  normal: [-0.1324, 0.9912, 0.0]
  size: [0.151, 0.051]
  door: d1_203
- id: placard_32
  text: 1.202A
  centre: [19.4873, 62.4664, 1.5]
  normal: [0.1324, -0.9912, 0.0]
  size: [0.151, 0.051]
  door: d1_202a
- id: placard_33
  text: '1.204'
  centre: [33.12, 64.2666, 1.5]
  normal: [0.1324, -0.9912, 0.0]
  size: [0.151, 0.051]
  door: d1_204
- id: placard_34
  text: '1.206'
  centre: [33.3648, 64.3144, 1.5]
  normal: [0.1324, -0.9912, 0.0]
  size: [0.151, 0.051]
  door: d1_206
- id: placard_35
  text: 1.401C
  centre: [21.3604, 7.638, 1.5]
  normal: [-0.1324, 0.9912, 0.0]
  size: [0.151, 0.051]
  door: d1_401c
- id: placard_36
  text: '1.403'
  centre: [25.1772, 8.1426, 1.5]
  normal: [-0.1324, 0.9912, 0.0]
  size: [0.151, 0.051]
  door: d1_403
- id: placard_37
  text: 1.405C
  centre: [44.1142, 10.6409, 1.5]
  normal: [-0.1324, 0.9912, 0.0]
  size: [0.151, 0.051]
  door: d1_405c
- id: placard_38
  text: 1.402C
  centre: [30.1304, 10.7148, 1.5]
  normal: [0.1324, -0.9912, 0.0]
  size: [0.151, 0.051]
  door: d1_402c
distractors:
- id: distractor_0
  kind: number_sign
  text: STAIRS
  centre: [38.3116, 11.782, 1.9]
  normal: [0.1324, -0.9912, 0.0]
  size: [0.25, 0.1]
- id: distractor_1
  kind: exit_sign
  text: EXIT
  centre: [47.6901, 25.2523, 2.1]
  normal: [-1.0, 0.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_2
  kind: exit_sign
  text: EXIT
  centre: [53.1901, 48.6023, 2.1]
  normal: [-1.0, 0.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_3
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [36.9401, 66.8523, 1.8]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_4
  kind: number_sign
  text: AREA 7
  centre: [11.7401, 35.3523, 1.6]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_5
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [5.2161, 51.8283, 1.8]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_6
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [26.9161, 4.4283, 1.8]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_7
  kind: exit_sign
  text: EXIT
  centre: [15.9421, 62.4023, 2.1]
  normal: [1.0, 0.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_8
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [48.9401, 62.0523, 1.8]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_9
  kind: number_sign
  text: B-12
  centre: [39.9421, 8.0523, 1.6]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_10
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [41.9161, 10.3283, 1.8]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_11
  kind: exit_sign
  text: EXIT
  centre: [27.3161, 8.3783, 2.1]
  normal: [0.0, 1.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_12
  kind: poster
  text: AI COLLOQUIUM
  centre: [12.0661, 59.6283, 1.45]
  normal: [0.0, 1.0, 0.0]
  size: [0.42, 0.59]
- id: distractor_13
  kind: number_sign
  text: FLOOR 3
  centre: [13.3901, 22.7023, 1.6]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_14
  kind: exit_sign
  text: EXIT
  centre: [13.7921, 21.1023, 2.1]
  normal: [1.0, 0.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_15
  kind: number_sign
  text: B-12
  centre: [13.4161, 57.4763, 1.6]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_16
  kind: number_sign
  text: '42'
  centre: [38.3661, 58.1763, 1.6]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_17
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [14.6161, 61.8263, 1.8]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_18
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [19.5161, 69.4763, 1.8]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_19
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [6.8401, 51.1523, 1.8]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_20
  kind: exit_sign
  text: EXIT
  centre: [44.4401, 49.5523, 2.1]
  normal: [-1.0, 0.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_21
  kind: exit_sign
  text: SORTIE EXIT
  centre: [37.5161, 64.8763, 2.1]
  normal: [0.0, -1.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_22
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [3.3421, 17.3023, 1.8]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_23
  kind: number_sign
  text: B-12
  centre: [45.2161, 12.7263, 1.6]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_24
  kind: number_sign
  text: B-12
  centre: [6.7921, 64.7023, 1.6]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_25
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [50.5661, 23.0763, 1.8]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_26
  kind: exit_sign
  text: SORTIE EXIT
  centre: [44.6161, 21.2783, 2.1]
  normal: [0.0, 1.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_27
  kind: number_sign
  text: B-12
  centre: [45.7401, 39.8523, 1.6]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_28
  kind: number_sign
  text: '42'
  centre: [43.5401, 22.6023, 1.6]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_29
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [49.2921, 57.8523, 1.8]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_30
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [14.1161, 48.2763, 1.8]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_31
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [24.5661, 71.4263, 1.8]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_32
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [54.3661, 39.8283, 1.8]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_33
  kind: exit_sign
  text: SORTIE EXIT
  centre: [33.2421, 49.2523, 2.1]
  normal: [1.0, 0.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_34
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [16.4661, 6.9283, 1.8]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.3]
meta:
  generator: floorplan.generate_floor
  version: 1
  seed: 9004
  layout: ring
  floor: 1
  scale: 1.0
  attempt: 0
  ragged: {seed: 9004, rotation_deg: 7.606, max_bump_cells: 2}
