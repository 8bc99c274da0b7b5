format: placard_discovery_world
version: 1
name: floor_d1
role: development
walls:
  image: floor_d1.walls.png
  resolution: 0.05
  origin: [-3.56054, -8.410398, 0.0]
  negate: 0
  occupied_thresh: 0.65
  free_thresh: 0.196
  unknown: wall
  height: 2.5
start: [31.6961, 7.8621, 0.1772]
doors:
- name: d6_stairs_1
  p1: [18.5847, 4.067]
  p2: [19.4706, 4.2256]
  room: null
  corridor_normal: [-0.1762, 0.9843]
- name: d6_401
  p1: [13.5153, 3.1594]
  p2: [14.4012, 3.318]
  room: '6.401'
  corridor_normal: [-0.1762, 0.9843]
- name: d6_403
  p1: [22.6205, 4.7896]
  p2: [23.5064, 4.9482]
  room: '6.403'
  corridor_normal: [-0.1762, 0.9843]
- name: d6_403_b
  p1: [25.7704, 5.3535]
  p2: [26.6563, 5.5121]
  room: '6.403'
  corridor_normal: [-0.1762, 0.9843]
- name: d6_405
  p1: [32.5132, 6.5607]
  p2: [33.3991, 6.7193]
  room: '6.405'
  corridor_normal: [-0.1762, 0.9843]
- name: d6_405_b
  p1: [37.0904, 7.3802]
  p2: [37.9763, 7.5388]
  room: '6.405'
  corridor_normal: [-0.1762, 0.9843]
- name: d6_407
  p1: [43.7348, 8.5698]
  p2: [44.6207, 8.7284]
  room: '6.407'
  corridor_normal: [-0.1762, 0.9843]
- name: d6_407_b
  p1: [48.9518, 9.5038]
  p2: [49.8377, 9.6624]
  room: '6.407'
  corridor_normal: [-0.1762, 0.9843]
- name: d6_409
  p1: [53.529, 10.3233]
  p2: [54.415, 10.4819]
  room: '6.409'
  corridor_normal: [-0.1762, 0.9843]
- name: d6_409_b
  p1: [62.9788, 12.0151]
  p2: [63.8647, 12.1737]
  room: '6.409'
  corridor_normal: [-0.1762, 0.9843]
- name: d6_411
  p1: [65.735, 12.5086]
  p2: [66.6209, 12.6672]
  room: '6.411'
  corridor_normal: [-0.1762, 0.9843]
- name: d6_411_b
  p1: [69.131, 13.1166]
  p2: [70.0169, 13.2752]
  room: '6.411'
  corridor_normal: [-0.1762, 0.9843]
- name: d6_413
  p1: [72.8223, 13.7774]
  p2: [73.7082, 13.936]
  room: '6.413'
  corridor_normal: [-0.1762, 0.9843]
- name: d6_415
  p1: [89.5562, 16.7734]
  p2: [90.4421, 16.932]
  room: '6.415'
  corridor_normal: [-0.1762, 0.9843]
- name: d6_402
  p1: [27.9751, 8.6436]
  p2: [28.861, 8.8022]
  room: '6.402'
  corridor_normal: [0.1762, -0.9843]
- name: d6_404
  p1: [34.0781, 9.7362]
  p2: [34.964, 9.8948]
  room: '6.404'
  corridor_normal: [0.1762, -0.9843]
- name: d6_406b
  p1: [42.445, 11.2342]
  p2: [43.331, 11.3928]
  room: 6.406B
  corridor_normal: [0.1762, -0.9843]
- name: d6_408
  p1: [46.973, 12.0448]
  p2: [47.859, 12.2035]
  room: '6.408'
  corridor_normal: [0.1762, -0.9843]
- name: d6_410
  p1: [54.5033, 13.393]
  p2: [55.3892, 13.5516]
  room: '6.410'
  corridor_normal: [0.1762, -0.9843]
- name: d6_410_b
  p1: [60.2617, 14.424]
  p2: [61.1477, 14.5826]
  room: '6.410'
  corridor_normal: [0.1762, -0.9843]
- name: d6_412c
  p1: [66.8077, 15.5959]
  p2: [67.6936, 15.7545]
  room: 6.412C
  corridor_normal: [0.1762, -0.9843]
- name: d6_414
  p1: [73.452, 16.7855]
  p2: [74.3379, 16.9441]
  room: '6.414'
  corridor_normal: [0.1762, -0.9843]
- name: d6_416
  p1: [84.3291, 18.7329]
  p2: [85.215, 18.8915]
  room: '6.416'
  corridor_normal: [0.1762, -0.9843]
- name: d6_416_b
  p1: [87.3313, 19.2704]
  p2: [88.2173, 19.429]
  room: '6.416'
  corridor_normal: [0.1762, -0.9843]
- name: d6_418
  p1: [90.432, 19.8255]
  p2: [91.2195, 19.9665]
  room: '6.418'
  corridor_normal: [0.1762, -0.9843]
- name: d6_420
  p1: [11.1823, 3.7069]
  p2: [11.0237, 4.5928]
  room: '6.420'
  corridor_normal: [0.9843, 0.1762]
- name: d6_422
  p1: [93.4738, 18.4399]
  p2: [93.3152, 19.3258]
  room: '6.422'
  corridor_normal: [-0.9843, -0.1762]
- name: d6_901
  p1: [78.8116, 29.1231]
  p2: [78.653, 30.009]
  room: '6.901'
  corridor_normal: [0.9843, 0.1762]
- name: d6_901_b
  p1: [78.0362, 33.4543]
  p2: [77.8776, 34.3402]
  room: '6.901'
  corridor_normal: [0.9843, 0.1762]
- name: d6_902a
  p1: [77.673, 39.7386]
  p2: [78.5589, 39.8972]
  room: 6.902A
  corridor_normal: [0.1762, -0.9843]
- name: d6_301c
  p1: [45.8712, 34.6545]
  p2: [45.7126, 35.5405]
  room: 6.301C
  corridor_normal: [0.9843, 0.1762]
- name: d6_303
  p1: [45.1839, 38.4935]
  p2: [45.0253, 39.3794]
  room: '6.303'
  corridor_normal: [0.9843, 0.1762]
- name: d6_302
  p1: [50.5724, 21.7308]
  p2: [50.4314, 22.5182]
  room: '6.302'
  corridor_normal: [-0.9843, -0.1762]
- name: d6_304
  p1: [47.4531, 39.1537]
  p2: [47.2945, 40.0397]
  room: '6.304'
  corridor_normal: [-0.9843, -0.1762]
- name: d6_306
  p1: [45.2297, 42.2097]
  p2: [46.1156, 42.3683]
  room: '6.306'
  corridor_normal: [0.1762, -0.9843]
- name: d6_201
  p1: [17.1646, 23.0641]
  p2: [17.0059, 23.95]
  room: '6.201'
  corridor_normal: [0.9843, 0.1762]
- name: d6_203
  p1: [15.8252, 30.5451]
  p2: [15.6666, 31.4311]
  room: '6.203'
  corridor_normal: [0.9843, 0.1762]
- name: d6_202
  p1: [19.3164, 26.6494]
  p2: [19.1578, 27.5353]
  room: '6.202'
  corridor_normal: [-0.9843, -0.1762]
- name: d6_202_b
  p1: [18.7524, 29.7993]
  p2: [18.5938, 30.6853]
  room: '6.202'
  corridor_normal: [-0.9843, -0.1762]
- name: d6_204
  p1: [16.0943, 34.149]
  p2: [16.9802, 34.3076]
  room: '6.204'
  corridor_normal: [0.1762, -0.9843]
placards:
- id: placard_0
  text: '6.401'
  centre: [13.2897, 3.1399, 1.5]
  normal: [-0.1762, 0.9843, 0.0]
  size: [0.151, 0.051]
  door: d6_401
- id: placard_1
  text: '6.403'
  centre: [22.3826, 4.8389, 1.5]
  normal: [-0.1762, 0.9843, 0.0]
  size: [0.151, 0.051]
  door: d6_403
- id: placard_2
  text: '6.403'
  centre: [26.865, 5.6262, 1.5]
  normal: [-0.1762, 0.9843, 0.0]
  size: [0.151, 0.051]
  door: d6_403_b
- id: placard_3
  text: '6.405'
  centre: [33.5111, 6.8059, 1.5]
  normal: [-0.1762, 0.9843, 0.0]
  size: [0.151, 0.051]
  door: d6_405
- id: placard_4
  text: '6.405'
  centre: [36.7163, 7.3391, 1.5]
  normal: [-0.1762, 0.9843, 0.0]
  size: [0.151, 0.051]
  door: d6_405_b
- id: placard_5
  text: '6.407'
  centre: [43.5083, 8.5551, 1.5]
  normal: [-0.1762, 0.9843, 0.0]
  size: [0.151, 0.051]
  door: d6_407
- id: placard_6
  text: '6.407'
  centre: [48.7254, 9.4892, 1.5]
  normal: [-0.1762, 0.9843, 0.0]
  size: [0.151, 0.051]
  door: d6_407_b
- id: placard_7
  text: '6.409'
  centre: [53.2964, 10.3431, 1.5]
  normal: [-0.1762, 0.9843, 0.0]
  size: [0.151, 0.051]
  door: d6_409
- id: placard_8
  text: '6.409'
  centre: [62.7515, 12.0054, 1.5]
  normal: [-0.1762, 0.9843, 0.0]
  size: [0.151, 0.051]
  door: d6_409_b
- id: placard_9
  text: '6.411'
  centre: [66.8384, 12.732, 1.5]
  normal: [-0.1762, 0.9843, 0.0]
  size: [0.151, 0.051]
  door: d6_411
- id: placard_10
  text: '6.411'
  centre: [68.9045, 13.1019, 1.5]
  normal: [-0.1762, 0.9843, 0.0]
  size: [0.151, 0.051]
  door: d6_411_b
- id: placard_11
  text: '6.413'
  centre: [73.9177, 14.0452, 1.5]
  normal: [-0.1762, 0.9843, 0.0]
  size: [0.151, 0.051]
  door: d6_413
- id: placard_12
  text: '6.415'
  centre: [89.4273, 16.7813, 1.5]
  normal: [-0.1762, 0.9843, 0.0]
  size: [0.151, 0.051]
  door: d6_415
- id: placard_13
  text: '6.402'
  centre: [29.0866, 8.8217, 1.5]
  normal: [0.1762, -0.9843, 0.0]
  size: [0.151, 0.051]
  door: d6_402
- id: placard_14
  text: '6.404'
  centre: [33.8606, 9.6714, 1.5]
  normal: [0.1762, -0.9843, 0.0]
  size: [0.151, 0.051]
  door: d6_404
- id: placard_15
  text: 6.406B
  centre: [43.5548, 11.4222, 1.5]
  normal: [0.1762, -0.9843, 0.0]
  size: [0.151, 0.051]
  door: d6_406b
- id: placard_16
  text: '6.408'
  centre: [48.0898, 12.1935, 1.5]
  normal: [0.1762, -0.9843, 0.0]
  size: [0.151, 0.051]
  door: d6_408
- id: placard_17
  text: '6.410'
  centre: [55.6148, 13.5712, 1.5]
  normal: [0.1762, -0.9843, 0.0]
  size: [0.151, 0.051]
  door: d6_410
- id: placard_18
  text: '6.410'
  centre: [61.375, 14.5923, 1.5]
  normal: [0.1762, -0.9843, 0.0]
  size: [0.151, 0.051]
  door: d6_410_b
- id: placard_19
  text: 6.412C
  centre: [67.928, 15.7249, 1.5]
  normal: [0.1762, -0.9843, 0.0]
  size: [0.151, 0.051]
  door: d6_412c
- id: placard_20
  text: '6.414'
  centre: [74.5618, 16.9735, 1.5]
  normal: [0.1762, -0.9843, 0.0]
  size: [0.151, 0.051]
  door: d6_414
- id: placard_21
  text: '6.416'
  centre: [85.4379, 18.9258, 1.5]
  normal: [0.1762, -0.9843, 0.0]
  size: [0.151, 0.051]
  door: d6_416
- id: placard_22
  text: '6.416'
  centre: [88.4446, 19.4387, 1.5]
  normal: [0.1762, -0.9843, 0.0]
  size: [0.151, 0.051]
  door: d6_416_b
- id: placard_23
  text: '6.418'
  centre: [90.2119, 19.7754, 1.5]
  normal: [0.1762, -0.9843, 0.0]
  size: [0.151, 0.051]
  door: d6_418
- id: placard_24
  text: '6.420'
  centre: [11.0533, 4.8272, 1.5]
  normal: [0.9843, 0.1762, 0.0]
  size: [0.151, 0.051]
  door: d6_420
- id: placard_25
  text: '6.422'
  centre: [93.4737, 18.2108, 1.5]
  normal: [-0.9843, -0.1762, 0.0]
  size: [0.151, 0.051]
  door: d6_422
- id: placard_26
  text: '6.901'
  centre: [78.6433, 30.2364, 1.5]
  normal: [0.9843, 0.1762, 0.0]
  size: [0.151, 0.051]
  door: d6_901
- id: placard_27
  text: '6.901'
  centre: [77.9072, 34.5746, 1.5]
  normal: [0.9843, 0.1762, 0.0]
  size: [0.151, 0.051]
  door: d6_901_b
- id: placard_28
  text: 6.902A
  centre: [78.7836, 39.9217, 1.5]
  normal: [0.1762, -0.9843, 0.0]
  size: [0.151, 0.051]
  door: d6_902a
- id: placard_29
  text: 6.301C
  centre: [45.698, 35.7669, 1.5]
  normal: [0.9843, 0.1762, 0.0]
  size: [0.151, 0.051]
  door: d6_301c
- id: placard_30
  text: '6.303'
  centre: [45.0058, 39.605, 1.5]
  normal: [0.9843, 0.1762, 0.0]
  size: [0.151, 0.051]
  door: d6_303
- id: placard_31
  text: '6.302'
  centre: [50.5821, 21.5034, 1.5]
  normal: [-0.9843, -0.1762, 0.0]
  size: [0.151, 0.051]
  door: d6_302
- id: placard_32
  text: '6.304'
  centre: [47.4727, 38.9282, 1.5]
  normal: [-0.9843, -0.1762, 0.0]
  size: [0.151, 0.051]
  door: d6_304
- id: placard_33
  text: '6.306'
  centre: [46.343, 42.3781, 1.5]
  normal: [0.1762, -0.9843, 0.0]
  size: [0.151, 0.051]
  door: d6_306
- id: placard_34
  text: '6.201'
  centre: [16.9962, 24.1774, 1.5]
  normal: [0.9843, 0.1762, 0.0]
  size: [0.151, 0.051]
  door: d6_201
- id: placard_35
  text: '6.203'
  centre: [15.895, 30.3285, 1.5]
  normal: [0.9843, 0.1762, 0.0]
  size: [0.151, 0.051]
  door: d6_203
- id: placard_36
  text: '6.202'
  centre: [19.331, 26.423, 1.5]
  normal: [-0.9843, -0.1762, 0.0]
  size: [0.151, 0.051]
  door: d6_202
- id: placard_37
  text: '6.202'
  centre: [18.772, 29.5738, 1.5]
  normal: [-0.9843, -0.1762, 0.0]
  size: [0.151, 0.051]
  door: d6_202_b
- id: placard_38
  text: '6.204'
  centre: [15.8768, 34.0841, 1.5]
  normal: [0.1762, -0.9843, 0.0]
  size: [0.151, 0.051]
  door: d6_204
distractors:
- id: distractor_0
  kind: number_sign
  text: STAIRS
  centre: [18.3095, 4.0437, 1.9]
  normal: [-0.1762, 0.9843, 0.0]
  size: [0.25, 0.1]
- id: distractor_1
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [63.7145, 15.0386, 1.8]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_2
  kind: number_sign
  text: '42'
  centre: [86.6145, 37.7886, 1.6]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_3
  kind: number_sign
  text: ZONE 4
  centre: [45.2885, 37.0146, 1.6]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_4
  kind: number_sign
  text: '42'
  centre: [58.9145, 14.1886, 1.6]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_5
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [41.0645, 10.9886, 1.8]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_6
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [31.9905, 12.8646, 1.8]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_7
  kind: number_sign
  text: AREA 7
  centre: [58.3645, 11.0386, 1.6]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_8
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [61.1645, 11.6906, 1.8]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_9
  kind: number_sign
  text: '42'
  centre: [11.3645, 29.2406, 1.6]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_10
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [47.0145, 8.4886, 1.8]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_11
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [46.4905, 31.2146, 1.8]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_12
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [52.7405, 4.2646, 1.8]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_13
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [79.7645, 6.9906, 1.8]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_14
  kind: number_sign
  text: ZONE 4
  centre: [67.5385, 19.7646, 1.6]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_15
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [20.5145, 24.3886, 1.8]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_16
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [65.6645, 5.4906, 1.8]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_17
  kind: number_sign
  text: ZONE 4
  centre: [54.3145, 21.3906, 1.6]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_18
  kind: number_sign
  text: ZONE 4
  centre: [75.4145, 14.2406, 1.6]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_19
  kind: number_sign
  text: '42'
  centre: [30.5885, -1.4354, 1.6]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_20
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [51.3645, 9.9406, 1.8]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_21
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [22.4885, 8.9646, 1.8]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_22
  kind: number_sign
  text: '42'
  centre: [69.3405, 33.2146, 1.6]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_23
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [74.7645, 40.7886, 1.8]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_24
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [39.3405, 15.2646, 1.8]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_25
  kind: number_sign
  text: B-12
  centre: [72.8885, 8.1146, 1.6]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_26
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [21.2145, 29.8406, 1.8]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_27
  kind: number_sign
  text: '42'
  centre: [30.0405, 2.5146, 1.6]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_28
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [6.4405, 26.8146, 1.8]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_29
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [25.7145, 8.2386, 1.8]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_30
  kind: number_sign
  text: B-12
  centre: [44.1905, 13.4146, 1.6]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_31
  kind: number_sign
  text: '42'
  centre: [95.6145, 16.5906, 1.6]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_32
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [78.3645, 6.7406, 1.8]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_33
  kind: number_sign
  text: B-12
  centre: [10.6905, 10.5146, 1.6]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_34
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [58.5885, 28.2646, 1.8]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_35
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [26.8885, 28.8646, 1.8]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_36
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [11.3645, 20.0386, 1.8]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_37
  kind: number_sign
  text: '42'
  centre: [41.3145, 8.1406, 1.6]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.1]
meta:
  generator: floorplan.generate_floor
  version: 1
  seed: 5003
  layout: comb
  floor: 6
  scale: 1.0
  attempt: 0
  ragged: {seed: 5003, rotation_deg: 10.15, max_bump_cells: 2}
