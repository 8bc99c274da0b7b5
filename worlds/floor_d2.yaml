format: placard_discovery_world
version: 1
name: floor_d2
role: development
walls:
  image: floor_d2.walls.png
  resolution: 0.05
  origin: [-6.838944, -8.977995, 0.0]
  negate: 0
  occupied_thresh: 0.65
  free_thresh: 0.196
  unknown: wall
  height: 2.5
start: [36.0454, 7.2333, 0.196]
doors:
- name: d1_stairs_1
  p1: [9.8853, 43.8649]
  p2: [9.71, 44.7476]
  room: null
  corridor_normal: [-0.9809, -0.1948]
- name: d1_401b
  p1: [18.8591, 2.5209]
  p2: [19.7419, 2.6962]
  room: 1.401B
  corridor_normal: [-0.1948, 0.9809]
- name: d1_403b
  p1: [22.4392, 3.2318]
  p2: [23.322, 3.4071]
  room: 1.403B
  corridor_normal: [-0.1948, 0.9809]
- name: d1_403b_b
  p1: [27.2454, 4.1861]
  p2: [28.1281, 4.3614]
  room: 1.403B
  corridor_normal: [-0.1948, 0.9809]
- name: d1_405
  p1: [36.2692, 5.9778]
  p2: [37.152, 6.1531]
  room: '1.405'
  corridor_normal: [-0.1948, 0.9809]
- name: d1_407a
  p1: [41.0754, 6.9322]
  p2: [41.9582, 7.1074]
  room: 1.407A
  corridor_normal: [-0.1948, 0.9809]
- name: d1_409
  p1: [44.4593, 7.6041]
  p2: [45.3421, 7.7793]
  room: '1.409'
  corridor_normal: [-0.1948, 0.9809]
- name: d1_409_b
  p1: [49.6088, 8.6265]
  p2: [50.4916, 8.8018]
  room: '1.409'
  corridor_normal: [-0.1948, 0.9809]
- name: d1_411
  p1: [52.4533, 9.1913]
  p2: [53.336, 9.3666]
  room: '1.411'
  corridor_normal: [-0.1948, 0.9809]
- name: d1_413b
  p1: [75.7485, 13.8168]
  p2: [76.5332, 13.9726]
  room: 1.413B
  corridor_normal: [-0.1948, 0.9809]
- name: d1_415
  p1: [91.295, 16.9037]
  p2: [92.1778, 17.079]
  room: '1.415'
  corridor_normal: [-0.1948, 0.9809]
- name: d1_417
  p1: [95.2674, 17.6925]
  p2: [96.1502, 17.8677]
  room: '1.417'
  corridor_normal: [-0.1948, 0.9809]
- name: d1_402
  p1: [21.0598, 5.5577]
  p2: [21.9426, 5.7329]
  room: '1.402'
  corridor_normal: [0.1948, -0.9809]
- name: d1_402_b
  p1: [26.7488, 6.6873]
  p2: [27.6315, 6.8625]
  room: '1.402'
  corridor_normal: [0.1948, -0.9809]
- name: d1_404
  p1: [30.7702, 7.4858]
  p2: [31.5549, 7.6416]
  room: '1.404'
  corridor_normal: [0.1948, -0.9809]
- name: d1_406
  p1: [33.0752, 7.9434]
  p2: [33.958, 8.1187]
  room: '1.406'
  corridor_normal: [0.1948, -0.9809]
- name: d1_408
  p1: [39.2546, 9.1704]
  p2: [40.1374, 9.3457]
  room: '1.408'
  corridor_normal: [0.1948, -0.9809]
- name: d1_410
  p1: [46.0225, 10.5142]
  p2: [46.9053, 10.6895]
  room: '1.410'
  corridor_normal: [0.1948, -0.9809]
- name: d1_412a
  p1: [56.6647, 12.6273]
  p2: [57.5475, 12.8026]
  room: 1.412A
  corridor_normal: [0.1948, -0.9809]
- name: d1_412a_b
  p1: [60.49, 13.3869]
  p2: [61.3728, 13.5622]
  room: 1.412A
  corridor_normal: [0.1948, -0.9809]
- name: d1_414c
  p1: [65.3453, 14.3509]
  p2: [66.228, 14.5262]
  room: 1.414C
  corridor_normal: [0.1948, -0.9809]
- name: d1_416
  p1: [74.271, 16.1232]
  p2: [75.0557, 16.279]
  room: '1.416'
  corridor_normal: [0.1948, -0.9809]
- name: d1_418
  p1: [78.2925, 16.9217]
  p2: [79.1753, 17.097]
  room: '1.418'
  corridor_normal: [0.1948, -0.9809]
- name: d1_418_b
  p1: [85.3546, 18.324]
  p2: [86.2374, 18.4992]
  room: '1.418'
  corridor_normal: [0.1948, -0.9809]
- name: d1_420
  p1: [89.0819, 19.064]
  p2: [89.9646, 19.2393]
  room: '1.420'
  corridor_normal: [0.1948, -0.9809]
- name: d1_422
  p1: [92.9072, 19.8236]
  p2: [93.6919, 19.9794]
  room: '1.422'
  corridor_normal: [0.1948, -0.9809]
- name: d1_424
  p1: [15.7117, 2.7116]
  p2: [15.5364, 3.5944]
  room: '1.424'
  corridor_normal: [0.9809, 0.1948]
- name: d1_426
  p1: [97.3676, 18.9251]
  p2: [97.1923, 19.8078]
  room: '1.426'
  corridor_normal: [-0.9809, -0.1948]
- name: d1_501b
  p1: [14.9734, 7.7136]
  p2: [14.7981, 8.5963]
  room: 1.501B
  corridor_normal: [0.9809, 0.1948]
- name: d1_501b_b
  p1: [13.8633, 13.3044]
  p2: [13.688, 14.1872]
  room: 1.501B
  corridor_normal: [0.9809, 0.1948]
- name: d1_503
  p1: [12.2468, 21.4455]
  p2: [12.0715, 22.3283]
  room: '1.503'
  corridor_normal: [0.9809, 0.1948]
- name: d1_505
  p1: [10.2311, 31.5973]
  p2: [9.9974, 32.7743]
  room: '1.505'
  corridor_normal: [0.9809, 0.1948]
- name: d1_507
  p1: [7.855, 43.5637]
  p2: [7.6798, 44.4465]
  room: '1.507'
  corridor_normal: [0.9809, 0.1948]
- name: d1_507_b
  p1: [6.4041, 50.871]
  p2: [6.2288, 51.7538]
  room: '1.507'
  corridor_normal: [0.9809, 0.1948]
- name: d1_509
  p1: [5.6153, 54.8435]
  p2: [5.4401, 55.7263]
  room: '1.509'
  corridor_normal: [0.9809, 0.1948]
- name: d1_511
  p1: [4.9142, 58.3746]
  p2: [4.7389, 59.2573]
  room: '1.511'
  corridor_normal: [0.9809, 0.1948]
- name: d1_511_b
  p1: [4.106, 62.4451]
  p2: [3.9307, 63.3279]
  room: '1.511'
  corridor_normal: [0.9809, 0.1948]
- name: d1_502b
  p1: [15.8351, 13.8999]
  p2: [15.6598, 14.7826]
  room: 1.502B
  corridor_normal: [-0.9809, -0.1948]
- name: d1_504
  p1: [11.8523, 33.9583]
  p2: [11.677, 34.841]
  room: '1.504'
  corridor_normal: [-0.9809, -0.1948]
- name: d1_504_b
  p1: [10.8103, 39.2058]
  p2: [10.6351, 40.0886]
  room: '1.504'
  corridor_normal: [-0.9809, -0.1948]
- name: d1_506
  p1: [6.1946, 62.452]
  p2: [6.0388, 63.2367]
  room: '1.506'
  corridor_normal: [-0.9809, -0.1948]
- name: d1_508
  p1: [4.2267, 64.661]
  p2: [5.1095, 64.8363]
  room: '1.508'
  corridor_normal: [0.1948, -0.9809]
placards:
- id: placard_0
  text: 1.401B
  centre: [18.6359, 2.4873, 1.5]
  normal: [-0.1948, 0.9809, 0.0]
  size: [0.151, 0.051]
  door: d1_401b
- id: placard_1
  text: 1.403B
  centre: [22.2131, 3.2129, 1.5]
  normal: [-0.1948, 0.9809, 0.0]
  size: [0.151, 0.051]
  door: d1_403b
- id: placard_2
  text: 1.403B
  centre: [27.0192, 4.1672, 1.5]
  normal: [-0.1948, 0.9809, 0.0]
  size: [0.151, 0.051]
  door: d1_403b_b
- id: placard_3
  text: '1.405'
  centre: [36.0431, 5.9589, 1.5]
  normal: [-0.1948, 0.9809, 0.0]
  size: [0.151, 0.051]
  door: d1_405
- id: placard_4
  text: 1.407A
  centre: [40.8492, 6.9132, 1.5]
  normal: [-0.1948, 0.9809, 0.0]
  size: [0.151, 0.051]
  door: d1_407a
- id: placard_5
  text: '1.409'
  centre: [44.2322, 7.5901, 1.5]
  normal: [-0.1948, 0.9809, 0.0]
  size: [0.151, 0.051]
  door: d1_409
- id: placard_6
  text: '1.409'
  centre: [50.7068, 8.8756, 1.5]
  normal: [-0.1948, 0.9809, 0.0]
  size: [0.151, 0.051]
  door: d1_409_b
- id: placard_7
  text: '1.411'
  centre: [52.3155, 9.2409, 1.5]
  normal: [-0.1948, 0.9809, 0.0]
  size: [0.151, 0.051]
  door: d1_411
- id: placard_8
  text: 1.413B
  centre: [75.5243, 13.7881, 1.5]
  normal: [-0.1948, 0.9809, 0.0]
  size: [0.151, 0.051]
  door: d1_413b
- id: placard_9
  text: '1.415'
  centre: [91.0679, 16.8897, 1.5]
  normal: [-0.1948, 0.9809, 0.0]
  size: [0.151, 0.051]
  door: d1_415
- id: placard_10
  text: '1.417'
  centre: [96.3664, 17.9367, 1.5]
  normal: [-0.1948, 0.9809, 0.0]
  size: [0.151, 0.051]
  door: d1_417
- id: placard_11
  text: '1.402'
  centre: [22.1678, 5.7568, 1.5]
  normal: [0.1948, -0.9809, 0.0]
  size: [0.151, 0.051]
  door: d1_402
- id: placard_12
  text: '1.402'
  centre: [27.8577, 6.8814, 1.5]
  normal: [0.1948, -0.9809, 0.0]
  size: [0.151, 0.051]
  door: d1_402_b
- id: placard_13
  text: '1.404'
  centre: [31.782, 7.6556, 1.5]
  normal: [0.1948, -0.9809, 0.0]
  size: [0.151, 0.051]
  door: d1_404
- id: placard_14
  text: '1.406'
  centre: [34.1871, 8.1229, 1.5]
  normal: [0.1948, -0.9809, 0.0]
  size: [0.151, 0.051]
  door: d1_406
- id: placard_15
  text: '1.408'
  centre: [40.3645, 9.3597, 1.5]
  normal: [0.1948, -0.9809, 0.0]
  size: [0.151, 0.051]
  door: d1_408
- id: placard_16
  text: '1.410'
  centre: [47.1421, 10.6545, 1.5]
  normal: [0.1948, -0.9809, 0.0]
  size: [0.151, 0.051]
  door: d1_410
- id: placard_17
  text: 1.412A
  centre: [56.4485, 12.5584, 1.5]
  normal: [0.1948, -0.9809, 0.0]
  size: [0.151, 0.051]
  door: d1_412a
- id: placard_18
  text: 1.412A
  centre: [61.6097, 13.5271, 1.5]
  normal: [0.1948, -0.9809, 0.0]
  size: [0.151, 0.051]
  door: d1_412a_b
- id: placard_19
  text: 1.414C
  centre: [66.4727, 14.4519, 1.5]
  normal: [0.1948, -0.9809, 0.0]
  size: [0.151, 0.051]
  door: d1_414c
- id: placard_20
  text: '1.416'
  centre: [75.2809, 16.3028, 1.5]
  normal: [0.1948, -0.9809, 0.0]
  size: [0.151, 0.051]
  door: d1_416
- id: placard_21
  text: '1.418'
  centre: [79.4014, 17.1159, 1.5]
  normal: [0.1948, -0.9809, 0.0]
  size: [0.151, 0.051]
  door: d1_418
- id: placard_22
  text: '1.418'
  centre: [86.4733, 18.4691, 1.5]
  normal: [0.1948, -0.9809, 0.0]
  size: [0.151, 0.051]
  door: d1_418_b
- id: placard_23
  text: '1.420'
  centre: [90.1918, 19.2533, 1.5]
  normal: [0.1948, -0.9809, 0.0]
  size: [0.151, 0.051]
  door: d1_420
- id: placard_24
  text: '1.422'
  centre: [92.691, 19.7547, 1.5]
  normal: [0.1948, -0.9809, 0.0]
  size: [0.151, 0.051]
  door: d1_422
- id: placard_25
  text: '1.424'
  centre: [15.5273, 3.8224, 1.5]
  normal: [0.9809, 0.1948, 0.0]
  size: [0.151, 0.051]
  door: d1_424
- id: placard_26
  text: '1.426'
  centre: [97.3571, 18.6931, 1.5]
  normal: [-0.9809, -0.1948, 0.0]
  size: [0.151, 0.051]
  door: d1_426
- id: placard_27
  text: 1.501B
  centre: [14.7792, 8.8225, 1.5]
  normal: [0.9809, 0.1948, 0.0]
  size: [0.151, 0.051]
  door: d1_501b
- id: placard_28
  text: 1.501B
  centre: [13.723, 14.4241, 1.5]
  normal: [0.9809, 0.1948, 0.0]
  size: [0.151, 0.051]
  door: d1_501b_b
- id: placard_29
  text: '1.503'
  centre: [12.3206, 21.2303, 1.5]
  normal: [0.9809, 0.1948, 0.0]
  size: [0.151, 0.051]
  door: d1_503
- id: placard_30
  text: '1.505'
  centre: [10.0764, 32.918, 1.5]
  normal: [0.9809, 0.1948, 0.0]
  size: [0.151, 0.051]
  door: d1_505
- id: placard_31
  text: '1.507'
  centre: [7.6658, 44.6736, 1.5]
  normal: [0.9809, 0.1948, 0.0]
  size: [0.151, 0.051]
  door: d1_507
- id: placard_32
  text: '1.507'
  centre: [6.2099, 51.98, 1.5]
  normal: [0.9809, 0.1948, 0.0]
  size: [0.151, 0.051]
  door: d1_507_b
- id: placard_33
  text: '1.509'
  centre: [5.426, 55.9534, 1.5]
  normal: [0.9809, 0.1948, 0.0]
  size: [0.151, 0.051]
  door: d1_509
- id: placard_34
  text: '1.511'
  centre: [4.72, 59.4835, 1.5]
  normal: [0.9809, 0.1948, 0.0]
  size: [0.151, 0.051]
  door: d1_511
- id: placard_35
  text: '1.511'
  centre: [4.17, 62.2279, 1.5]
  normal: [0.9809, 0.1948, 0.0]
  size: [0.151, 0.051]
  door: d1_511_b
- id: placard_36
  text: 1.502B
  centre: [15.5958, 14.9998, 1.5]
  normal: [-0.9809, -0.1948, 0.0]
  size: [0.151, 0.051]
  door: d1_502b
- id: placard_37
  text: '1.504'
  centre: [11.8663, 33.7311, 1.5]
  normal: [-0.9809, -0.1948, 0.0]
  size: [0.151, 0.051]
  door: d1_504
- id: placard_38
  text: '1.504'
  centre: [10.844, 38.9826, 1.5]
  normal: [-0.9809, -0.1948, 0.0]
  size: [0.151, 0.051]
  door: d1_504_b
- id: placard_39
  text: '1.506'
  centre: [6.2086, 62.2249, 1.5]
  normal: [-0.9809, -0.1948, 0.0]
  size: [0.151, 0.051]
  door: d1_506
- id: placard_40
  text: '1.508'
  centre: [5.3356, 64.8552, 1.5]
  normal: [0.1948, -0.9809, 0.0]
  size: [0.151, 0.051]
  door: d1_508
distractors:
- id: distractor_0
  kind: number_sign
  text: STAIRS
  centre: [9.9138, 43.5902, 1.9]
  normal: [-0.9809, -0.1948, 0.0]
  size: [0.25, 0.1]
- id: distractor_1
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [46.2861, 13.371, 1.8]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_2
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [17.3101, 6.447, 1.8]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_3
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [4.6861, 26.621, 1.8]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_4
  kind: number_sign
  text: B-12
  centre: [92.4861, 13.573, 1.6]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_5
  kind: number_sign
  text: ZONE 4
  centre: [11.0101, 13.647, 1.6]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_6
  kind: number_sign
  text: AREA 7
  centre: [94.1861, 22.623, 1.6]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_7
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [16.4361, 47.973, 1.8]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_8
  kind: number_sign
  text: B-12
  centre: [90.0101, 15.847, 1.6]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_9
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [51.3361, 11.723, 1.8]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_10
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [78.6121, 13.097, 1.8]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_11
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [32.2361, 5.021, 1.8]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_12
  kind: number_sign
  text: FLOOR 3
  centre: [2.4861, 69.871, 1.6]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_13
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [33.3861, -1.379, 1.8]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_14
  kind: exit_sign
  text: EXIT
  centre: [8.0361, 15.423, 2.1]
  normal: [0.0, 1.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_15
  kind: number_sign
  text: ZONE 4
  centre: [9.6621, 34.447, 1.6]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_16
  kind: number_sign
  text: AREA 7
  centre: [6.2361, 27.123, 1.6]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_17
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [1.3121, 33.397, 1.8]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_18
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [5.7121, 20.197, 1.8]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_19
  kind: number_sign
  text: '42'
  centre: [24.1361, 6.171, 1.6]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_20
  kind: number_sign
  text: ZONE 4
  centre: [20.1601, 40.897, 1.6]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_21
  kind: number_sign
  text: FLOOR 3
  centre: [3.7361, 56.921, 1.6]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_22
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [23.6101, 0.947, 1.8]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_23
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [8.1601, 37.297, 1.8]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_24
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [76.2361, 19.673, 1.8]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_25
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [22.5621, 7.747, 1.8]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_26
  kind: number_sign
  text: AREA 7
  centre: [47.9861, 11.973, 1.6]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_27
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [4.2361, 70.221, 1.8]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_28
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [21.0621, 1.047, 1.8]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_29
  kind: exit_sign
  text: EXIT
  centre: [81.7861, 18.523, 2.1]
  normal: [0.0, 1.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_30
  kind: number_sign
  text: FLOOR 3
  centre: [27.9601, 9.297, 1.6]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_31
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [31.5861, -1.627, 1.8]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_32
  kind: number_sign
  text: FLOOR 3
  centre: [20.6861, 36.273, 1.6]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_33
  kind: number_sign
  text: AREA 7
  centre: [52.5621, 19.447, 1.6]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_34
  kind: number_sign
  text: AREA 7
  centre: [11.1861, 4.971, 1.6]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.1]
meta:
  generator: floorplan.generate_floor
  version: 1
  seed: 5004
  layout: L
  floor: 1
  scale: 1.0
  attempt: 0
  ragged: {seed: 5004, rotation_deg: 11.231, max_bump_cells: 2}
