format: placard_discovery_world
version: 1
name: floor_t2
role: test
walls:
  image: floor_t2.walls.png
  resolution: 0.05
  origin: [-2.820457, -2.213814, 0.0]
  negate: 0
  occupied_thresh: 0.65
  free_thresh: 0.196
  unknown: wall
  height: 2.5
start: [12.9726, 19.8386, 1.647]
doors:
- name: d4_stairs_1
  p1: [50.7813, 14.9281]
  p2: [50.7127, 15.8255]
  room: null
  corridor_normal: [-0.9971, -0.0761]
- name: d4_stairs_2
  p1: [49.0048, 13.2379]
  p2: [48.9363, 14.1353]
  room: null
  corridor_normal: [0.9971, 0.0761]
- name: d4_301c
  p1: [12.2884, 10.0832]
  p2: [12.2199, 10.9806]
  room: 4.301C
  corridor_normal: [0.9971, 0.0761]
- name: d4_303
  p1: [11.6108, 18.9574]
  p2: [11.5422, 19.8548]
  room: '4.303'
  corridor_normal: [0.9971, 0.0761]
- name: d4_303_b
  p1: [11.2339, 23.893]
  p2: [11.1654, 24.7904]
  room: '4.303'
  corridor_normal: [0.9971, 0.0761]
- name: d4_305
  p1: [8.4624, 60.1874]
  p2: [8.3711, 61.3839]
  room: '4.305'
  corridor_normal: [0.9971, 0.0761]
- name: d4_305_b
  p1: [8.1617, 64.1259]
  p2: [8.0703, 65.3224]
  room: '4.305'
  corridor_normal: [0.9971, 0.0761]
- name: d4_302
  p1: [15.1374, 9.5486]
  p2: [15.0689, 10.446]
  room: '4.302'
  corridor_normal: [-0.9971, -0.0761]
- name: d4_304
  p1: [14.3227, 20.2175]
  p2: [14.2542, 21.1149]
  room: '4.304'
  corridor_normal: [-0.9971, -0.0761]
- name: d4_306a
  p1: [14.041, 23.9068]
  p2: [13.9725, 24.8042]
  room: 4.306A
  corridor_normal: [-0.9971, -0.0761]
- name: d4_308
  p1: [12.857, 39.4117]
  p2: [12.7885, 40.309]
  room: '4.308'
  corridor_normal: [-0.9971, -0.0761]
- name: d4_310
  p1: [12.0918, 49.4325]
  p2: [12.0005, 50.629]
  room: '4.310'
  corridor_normal: [-0.9971, -0.0761]
- name: d4_312
  p1: [13.6773, 4.3724]
  p2: [14.5746, 4.4409]
  room: '4.312'
  corridor_normal: [-0.0761, 0.9971]
- name: d4_314
  p1: [8.9719, 65.993]
  p2: [9.8693, 66.0615]
  room: '4.314'
  corridor_normal: [0.0761, -0.9971]
- name: d4_801
  p1: [49.2865, 9.5487]
  p2: [49.218, 10.446]
  room: '4.801'
  corridor_normal: [0.9971, 0.0761]
- name: d4_803
  p1: [48.3881, 21.3144]
  p2: [48.3195, 22.2118]
  room: '4.803'
  corridor_normal: [0.9971, 0.0761]
- name: d4_803_b
  p1: [48.0112, 26.25]
  p2: [47.9427, 27.1474]
  room: '4.803'
  corridor_normal: [0.9971, 0.0761]
- name: d4_805b
  p1: [47.1889, 37.0187]
  p2: [47.1204, 37.9161]
  room: 4.805B
  corridor_normal: [0.9971, 0.0761]
- name: d4_805b_b
  p1: [46.9338, 40.359]
  p2: [46.8653, 41.2564]
  room: 4.805B
  corridor_normal: [0.9971, 0.0761]
- name: d4_807c
  p1: [45.5824, 58.0574]
  p2: [45.5138, 58.9548]
  room: 4.807C
  corridor_normal: [0.9971, 0.0761]
- name: d4_809
  p1: [45.3768, 60.7496]
  p2: [45.3083, 61.647]
  room: '4.809'
  corridor_normal: [0.9971, 0.0761]
- name: d4_811b
  p1: [45.0456, 65.087]
  p2: [44.9771, 65.9844]
  room: 4.811B
  corridor_normal: [0.9971, 0.0761]
- name: d4_802
  p1: [51.2914, 8.2475]
  p2: [51.2229, 9.1449]
  room: '4.802'
  corridor_normal: [-0.9971, -0.0761]
- name: d4_804
  p1: [50.4805, 18.8666]
  p2: [50.3891, 20.0631]
  room: '4.804'
  corridor_normal: [-0.9971, -0.0761]
- name: d4_804_b
  p1: [49.9133, 26.295]
  p2: [49.8219, 27.4915]
  room: '4.804'
  corridor_normal: [-0.9971, -0.0761]
- name: d4_806
  p1: [49.6201, 30.1338]
  p2: [49.5516, 31.0312]
  room: '4.806'
  corridor_normal: [-0.9971, -0.0761]
- name: d4_808
  p1: [49.1062, 36.8642]
  p2: [49.0377, 37.7616]
  room: '4.808'
  corridor_normal: [-0.9971, -0.0761]
- name: d4_810
  p1: [48.5085, 44.6914]
  p2: [48.44, 45.5888]
  room: '4.810'
  corridor_normal: [-0.9971, -0.0761]
- name: d4_812
  p1: [47.2675, 60.9441]
  p2: [47.1989, 61.8415]
  room: '4.812'
  corridor_normal: [-0.9971, -0.0761]
- name: d4_814
  p1: [46.9857, 64.6334]
  p2: [46.9172, 65.5308]
  room: '4.814'
  corridor_normal: [-0.9971, -0.0761]
- name: d4_816
  p1: [49.9373, 7.5925]
  p2: [50.8347, 7.6611]
  room: '4.816'
  corridor_normal: [-0.0761, 0.9971]
- name: d4_818
  p1: [45.3005, 68.3158]
  p2: [46.1979, 68.3843]
  room: '4.818'
  corridor_normal: [0.0761, -0.9971]
- name: d4_602a
  p1: [31.3492, 33.6529]
  p2: [32.2466, 33.7214]
  room: 4.602A
  corridor_normal: [0.0761, -0.9971]
placards:
- id: placard_0
  text: 4.301C
  centre: [12.3374, 9.7104, 1.5]
  normal: [0.9971, 0.0761, 0.0]
  size: [0.151, 0.051]
  door: d4_301c
- id: placard_1
  text: '4.303'
  centre: [11.5405, 20.0808, 1.5]
  normal: [0.9971, 0.0761, 0.0]
  size: [0.151, 0.051]
  door: d4_303
- id: placard_2
  text: '4.303'
  centre: [11.1373, 25.1649, 1.5]
  normal: [0.9971, 0.0761, 0.0]
  size: [0.151, 0.051]
  door: d4_303_b
- id: placard_3
  text: '4.305'
  centre: [8.4901, 59.9633, 1.5]
  normal: [0.9971, 0.0761, 0.0]
  size: [0.151, 0.051]
  door: d4_305
- id: placard_4
  text: '4.305'
  centre: [8.1893, 63.9019, 1.5]
  normal: [0.9971, 0.0761, 0.0]
  size: [0.151, 0.051]
  door: d4_305_b
- id: placard_5
  text: '4.302'
  centre: [15.1705, 9.1745, 1.5]
  normal: [-0.9971, -0.0761, 0.0]
  size: [0.151, 0.051]
  door: d4_302
- id: placard_6
  text: '4.304'
  centre: [14.2215, 21.3386, 1.5]
  normal: [-0.9971, -0.0761, 0.0]
  size: [0.151, 0.051]
  door: d4_304
- id: placard_7
  text: 4.306A
  centre: [14.0691, 23.5323, 1.5]
  normal: [-0.9971, -0.0761, 0.0]
  size: [0.151, 0.051]
  door: d4_306a
- id: placard_8
  text: '4.308'
  centre: [12.7186, 40.4296, 1.5]
  normal: [-0.9971, -0.0761, 0.0]
  size: [0.151, 0.051]
  door: d4_308
- id: placard_9
  text: '4.310'
  centre: [11.9728, 50.853, 1.5]
  normal: [-0.9971, -0.0761, 0.0]
  size: [0.151, 0.051]
  door: d4_310
- id: placard_10
  text: '4.312'
  centre: [14.7001, 4.446, 1.5]
  normal: [-0.0761, 0.9971, 0.0]
  size: [0.151, 0.051]
  door: d4_312
- id: placard_11
  text: '4.314'
  centre: [8.7471, 65.9753, 1.5]
  normal: [0.0761, -0.9971, 0.0]
  size: [0.151, 0.051]
  door: d4_314
- id: placard_12
  text: '4.801'
  centre: [49.2395, 11.0249, 1.5]
  normal: [0.9971, 0.0761, 0.0]
  size: [0.151, 0.051]
  door: d4_801
- id: placard_13
  text: '4.803'
  centre: [48.3881, 21.1885, 1.5]
  normal: [0.9971, 0.0761, 0.0]
  size: [0.151, 0.051]
  door: d4_803
- id: placard_14
  text: '4.803'
  centre: [47.936, 27.3731, 1.5]
  normal: [0.9971, 0.0761, 0.0]
  size: [0.151, 0.051]
  door: d4_803_b
- id: placard_15
  text: 4.805B
  centre: [47.2379, 36.6458, 1.5]
  normal: [0.9971, 0.0761, 0.0]
  size: [0.151, 0.051]
  door: d4_805b
- id: placard_16
  text: 4.805B
  centre: [46.9389, 40.2335, 1.5]
  normal: [0.9971, 0.0761, 0.0]
  size: [0.151, 0.051]
  door: d4_805b_b
- id: placard_17
  text: 4.807C
  centre: [45.4907, 59.3297, 1.5]
  normal: [0.9971, 0.0761, 0.0]
  size: [0.151, 0.051]
  door: d4_807c
- id: placard_18
  text: '4.809'
  centre: [45.2866, 61.8715, 1.5]
  normal: [0.9971, 0.0761, 0.0]
  size: [0.151, 0.051]
  door: d4_809
- id: placard_19
  text: 4.811B
  centre: [45.0882, 64.8641, 1.5]
  normal: [0.9971, 0.0761, 0.0]
  size: [0.151, 0.051]
  door: d4_811b
- id: placard_20
  text: '4.802'
  centre: [51.1688, 9.5174, 1.5]
  normal: [-0.9971, -0.0761, 0.0]
  size: [0.151, 0.051]
  door: d4_802
- id: placard_21
  text: '4.804'
  centre: [50.4723, 18.6398, 1.5]
  normal: [-0.9971, -0.0761, 0.0]
  size: [0.151, 0.051]
  door: d4_804
- id: placard_22
  text: '4.804'
  centre: [49.92, 26.0693, 1.5]
  normal: [-0.9971, -0.0761, 0.0]
  size: [0.151, 0.051]
  door: d4_804_b
- id: placard_23
  text: '4.806'
  centre: [49.5225, 31.4056, 1.5]
  normal: [-0.9971, -0.0761, 0.0]
  size: [0.151, 0.051]
  door: d4_806
- id: placard_24
  text: '4.808'
  centre: [49.1229, 36.6393, 1.5]
  normal: [-0.9971, -0.0761, 0.0]
  size: [0.151, 0.051]
  door: d4_808
- id: placard_25
  text: '4.810'
  centre: [48.5202, 44.4662, 1.5]
  normal: [-0.9971, -0.0761, 0.0]
  size: [0.151, 0.051]
  door: d4_810
- id: placard_26
  text: '4.812'
  centre: [47.2692, 60.7181, 1.5]
  normal: [-0.9971, -0.0761, 0.0]
  size: [0.151, 0.051]
  door: d4_812
- id: placard_27
  text: '4.814'
  centre: [46.9775, 64.4066, 1.5]
  normal: [-0.9971, -0.0761, 0.0]
  size: [0.151, 0.051]
  door: d4_814
- id: placard_28
  text: '4.816'
  centre: [51.0584, 7.6937, 1.5]
  normal: [-0.0761, 0.9971, 0.0]
  size: [0.151, 0.051]
  door: d4_816
- id: placard_29
  text: '4.818'
  centre: [46.4281, 68.3312, 1.5]
  normal: [0.0761, -0.9971, 0.0]
  size: [0.151, 0.051]
  door: d4_818
- id: placard_30
  text: 4.602A
  centre: [30.9744, 33.6288, 1.5]
  normal: [0.0761, -0.9971, 0.0]
  size: [0.151, 0.051]
  door: d4_602a
distractors:
- id: distractor_0
  kind: number_sign
  text: STAIRS
  centre: [50.6664, 16.0977, 1.9]
  normal: [-0.9971, -0.0761, 0.0]
  size: [0.25, 0.1]
- id: distractor_1
  kind: number_sign
  text: STAIRS
  centre: [48.8942, 14.7589, 1.9]
  normal: [0.9971, 0.0761, 0.0]
  size: [0.25, 0.1]
- id: distractor_2
  kind: number_sign
  text: B-12
  centre: [41.4045, 59.3872, 1.6]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_3
  kind: number_sign
  text: FLOOR 3
  centre: [55.2545, 17.1872, 1.6]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_4
  kind: poster
  text: CAREER FAIR
  centre: [16.2045, 63.1352, 1.45]
  normal: [0.0, -1.0, 0.0]
  size: [0.42, 0.59]
- id: distractor_5
  kind: notice_board
  text: ROOM 204 MOVED
  centre: [14.6805, 17.6612, 1.4]
  normal: [1.0, 0.0, 0.0]
  size: [0.9, 0.6]
- id: distractor_6
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [12.2545, 62.8352, 1.8]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_7
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [48.1285, 49.7612, 1.8]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_8
  kind: number_sign
  text: B-12
  centre: [52.6785, 31.0612, 1.6]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_9
  kind: poster
  text: LAB 3.418 OPEN HOUSE
  centre: [56.2785, 58.5112, 1.45]
  normal: [-1.0, 0.0, 0.0]
  size: [0.42, 0.59]
- id: distractor_10
  kind: number_sign
  text: FLOOR 3
  centre: [24.8285, 9.9112, 1.6]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_11
  kind: poster
  text: SEMINAR 4:30 PM
  centre: [19.4285, 51.8112, 1.45]
  normal: [-1.0, 0.0, 0.0]
  size: [0.42, 0.59]
- id: distractor_12
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [14.9545, 32.7372, 1.8]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_13
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [52.8805, 17.4612, 1.8]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_14
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [42.0285, 66.6112, 1.8]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_15
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [48.4305, 47.7612, 1.8]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_16
  kind: exit_sign
  text: EXIT
  centre: [2.4805, 17.2112, 2.1]
  normal: [1.0, 0.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_17
  kind: poster
  text: AI COLLOQUIUM
  centre: [18.0285, 1.9612, 1.45]
  normal: [-1.0, 0.0, 0.0]
  size: [0.42, 0.59]
- id: distractor_18
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [56.5285, 45.3112, 1.8]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_19
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [24.2045, 5.1872, 1.8]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_20
  kind: exit_sign
  text: EXIT
  centre: [45.4045, 18.9352, 2.1]
  normal: [0.0, -1.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_21
  kind: number_sign
  text: AREA 7
  centre: [39.7045, 34.2852, 1.6]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_22
  kind: exit_sign
  text: EXIT
  centre: [13.6545, 41.7372, 2.1]
  normal: [0.0, 1.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_23
  kind: poster
  text: CAREER FAIR
  centre: [44.3545, 15.4852, 1.45]
  normal: [0.0, -1.0, 0.0]
  size: [0.42, 0.59]
- id: distractor_24
  kind: exit_sign
  text: SORTIE EXIT
  centre: [1.3305, 34.2112, 2.1]
  normal: [1.0, 0.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_25
  kind: number_sign
  text: FLOOR 3
  centre: [16.9305, 35.1112, 1.6]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.1]
meta:
  generator: floorplan.generate_floor
  version: 1
  seed: 9002
  layout: H
  floor: 4
  scale: 1.0
  attempt: 0
  ragged: {seed: 9002, rotation_deg: 4.367, max_bump_cells: 2}
