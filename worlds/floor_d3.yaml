format: placard_discovery_world
version: 1
name: floor_d3
role: development
walls:
  image: floor_d3.walls.png
  resolution: 0.05
  origin: [-2.221511, -2.921499, 0.0]
  negate: 0
  occupied_thresh: 0.65
  free_thresh: 0.196
  unknown: wall
  height: 2.5
start: [19.6025, 30.737, 0.0646]
doors:
- name: d2_stairs_1
  p1: [20.2009, 11.8112]
  p2: [20.1428, 12.7093]
  room: null
  corridor_normal: [0.9979, 0.0646]
- name: d2_901
  p1: [9.0949, 28.579]
  p2: [9.993, 28.6371]
  room: '2.901'
  corridor_normal: [-0.0646, 0.9979]
- name: d2_903
  p1: [16.5793, 29.0633]
  p2: [17.4774, 29.1214]
  room: '2.903'
  corridor_normal: [-0.0646, 0.9979]
- name: d2_905
  p1: [27.2569, 29.7543]
  p2: [28.0553, 29.8059]
  room: '2.905'
  corridor_normal: [-0.0646, 0.9979]
- name: d2_907b
  p1: [37.0365, 30.3871]
  p2: [37.9346, 30.4453]
  room: 2.907B
  corridor_normal: [-0.0646, 0.9979]
- name: d2_909
  p1: [45.6684, 30.9457]
  p2: [46.5665, 31.0039]
  room: '2.909'
  corridor_normal: [-0.0646, 0.9979]
- name: d2_911
  p1: [70.4665, 32.5505]
  p2: [71.664, 32.628]
  room: '2.911'
  corridor_normal: [-0.0646, 0.9979]
- name: d2_913
  p1: [75.6058, 32.8831]
  p2: [76.5039, 32.9412]
  room: '2.913'
  corridor_normal: [-0.0646, 0.9979]
- name: d2_913_b
  p1: [80.1463, 33.1769]
  p2: [81.0444, 33.235]
  room: '2.913'
  corridor_normal: [-0.0646, 0.9979]
- name: d2_902
  p1: [9.1539, 31.5389]
  p2: [10.052, 31.5971]
  room: '2.902'
  corridor_normal: [0.0646, -0.9979]
- name: d2_902_b
  p1: [15.3908, 31.9426]
  p2: [16.289, 32.0007]
  room: '2.902'
  corridor_normal: [0.0646, -0.9979]
- name: d2_904a
  p1: [18.5343, 32.146]
  p2: [19.4324, 32.2041]
  room: 2.904A
  corridor_normal: [0.0646, -0.9979]
- name: d2_906
  p1: [55.1577, 34.516]
  p2: [56.0558, 34.5741]
  room: '2.906'
  corridor_normal: [0.0646, -0.9979]
- name: d2_906_b
  p1: [58.6504, 34.742]
  p2: [59.5485, 34.8001]
  room: '2.906'
  corridor_normal: [0.0646, -0.9979]
- name: d2_908
  p1: [76.513, 35.898]
  p2: [77.4111, 35.9561]
  room: '2.908'
  corridor_normal: [0.0646, -0.9979]
- name: d2_910
  p1: [8.1821, 29.522]
  p2: [8.124, 30.4201]
  room: '2.910'
  corridor_normal: [0.9979, 0.0646]
- name: d2_912
  p1: [84.5224, 34.4622]
  p2: [84.4643, 35.3603]
  room: '2.912'
  corridor_normal: [-0.9979, -0.0646]
- name: d2_101c
  p1: [69.6848, 54.6963]
  p2: [69.6267, 55.5944]
  room: 2.101C
  corridor_normal: [0.9979, 0.0646]
- name: d2_101c_b
  p1: [69.4555, 58.2388]
  p2: [69.3974, 59.137]
  room: 2.101C
  corridor_normal: [0.9979, 0.0646]
- name: d2_102
  p1: [72.1713, 55.7591]
  p2: [72.1132, 56.6572]
  room: '2.102'
  corridor_normal: [-0.9979, -0.0646]
- name: d2_104
  p1: [70.1215, 60.3362]
  p2: [71.0196, 60.3943]
  room: '2.104'
  corridor_normal: [0.0646, -0.9979]
- name: d2_401
  p1: [37.9159, 60.1561]
  p2: [37.8578, 61.0542]
  room: '2.401'
  corridor_normal: [0.9979, 0.0646]
- name: d2_402
  p1: [41.1081, 49.5401]
  p2: [41.05, 50.4382]
  room: '2.402'
  corridor_normal: [-0.9979, -0.0646]
- name: d2_404
  p1: [40.8369, 53.7313]
  p2: [40.7788, 54.6294]
  room: '2.404'
  corridor_normal: [-0.9979, -0.0646]
- name: d2_404_b
  p1: [40.585, 57.6232]
  p2: [40.5269, 58.5213]
  room: '2.404'
  corridor_normal: [-0.9979, -0.0646]
- name: d2_406
  p1: [38.4914, 63.6505]
  p2: [39.3895, 63.7087]
  room: '2.406'
  corridor_normal: [0.0646, -0.9979]
- name: d2_301
  p1: [20.5141, 6.9713]
  p2: [20.456, 7.8694]
  room: '2.301'
  corridor_normal: [0.9979, 0.0646]
- name: d2_303
  p1: [19.8942, 16.5512]
  p2: [19.8361, 17.4494]
  room: '2.303'
  corridor_normal: [0.9979, 0.0646]
- name: d2_305
  p1: [19.468, 23.1375]
  p2: [19.4099, 24.0356]
  room: '2.305'
  corridor_normal: [0.9979, 0.0646]
- name: d2_302
  p1: [22.4472, 7.2968]
  p2: [22.3697, 8.4943]
  room: '2.302'
  corridor_normal: [-0.9979, -0.0646]
- name: d2_304a
  p1: [21.8692, 16.2281]
  p2: [21.8111, 17.1262]
  room: 2.304A
  corridor_normal: [-0.9979, -0.0646]
- name: d2_306
  p1: [21.1196, 5.357]
  p2: [22.0178, 5.4151]
  room: '2.306'
  corridor_normal: [-0.0646, 0.9979]
placards:
- id: placard_0
  text: '2.901'
  centre: [8.5209, 28.5373, 1.5]
  normal: [-0.0646, 0.9979, 0.0]
  size: [0.151, 0.051]
  door: d2_901
- id: placard_1
  text: '2.903'
  centre: [17.7024, 29.1365, 1.5]
  normal: [-0.0646, 0.9979, 0.0]
  size: [0.151, 0.051]
  door: d2_903
- id: placard_2
  text: '2.905'
  centre: [27.1323, 29.7367, 1.5]
  normal: [-0.0646, 0.9979, 0.0]
  size: [0.151, 0.051]
  door: d2_905
- id: placard_3
  text: 2.907B
  centre: [36.9109, 30.3845, 1.5]
  normal: [-0.0646, 0.9979, 0.0]
  size: [0.151, 0.051]
  door: d2_907b
- id: placard_4
  text: '2.909'
  centre: [45.443, 30.9367, 1.5]
  normal: [-0.0646, 0.9979, 0.0]
  size: [0.151, 0.051]
  door: d2_909
- id: placard_5
  text: '2.911'
  centre: [70.2415, 32.5365, 1.5]
  normal: [-0.0646, 0.9979, 0.0]
  size: [0.151, 0.051]
  door: d2_911
- id: placard_6
  text: '2.913'
  centre: [75.3798, 32.884, 1.5]
  normal: [-0.0646, 0.9979, 0.0]
  size: [0.151, 0.051]
  door: d2_913
- id: placard_7
  text: '2.913'
  centre: [80.0168, 33.2342, 1.5]
  normal: [-0.0646, 0.9979, 0.0]
  size: [0.151, 0.051]
  door: d2_913_b
- id: placard_8
  text: '2.902'
  centre: [10.2797, 31.5712, 1.5]
  normal: [0.0646, -0.9979, 0.0]
  size: [0.151, 0.051]
  door: d2_902
- id: placard_9
  text: '2.902'
  centre: [15.1662, 31.9225, 1.5]
  normal: [0.0646, -0.9979, 0.0]
  size: [0.151, 0.051]
  door: d2_902_b
- id: placard_10
  text: 2.904A
  centre: [19.6607, 32.1683, 1.5]
  normal: [0.0646, -0.9979, 0.0]
  size: [0.151, 0.051]
  door: d2_904a
- id: placard_11
  text: '2.906'
  centre: [56.2821, 34.5682, 1.5]
  normal: [0.0646, -0.9979, 0.0]
  size: [0.151, 0.051]
  door: d2_906
- id: placard_12
  text: '2.906'
  centre: [59.7732, 34.8192, 1.5]
  normal: [0.0646, -0.9979, 0.0]
  size: [0.151, 0.051]
  door: d2_906_b
- id: placard_13
  text: '2.908'
  centre: [76.3923, 35.8195, 1.5]
  normal: [0.0646, -0.9979, 0.0]
  size: [0.151, 0.051]
  door: d2_908
- id: placard_14
  text: '2.910'
  centre: [8.0873, 30.9944, 1.5]
  normal: [0.9979, 0.0646, 0.0]
  size: [0.151, 0.051]
  door: d2_910
- id: placard_15
  text: '2.912'
  centre: [84.5212, 34.0858, 1.5]
  normal: [-0.9979, -0.0646, 0.0]
  size: [0.151, 0.051]
  door: d2_912
- id: placard_16
  text: 2.101C
  centre: [69.6884, 54.5707, 1.5]
  normal: [0.9979, 0.0646, 0.0]
  size: [0.151, 0.051]
  door: d2_101c
- id: placard_17
  text: 2.101C
  centre: [69.4841, 58.1149, 1.5]
  normal: [0.9979, 0.0646, 0.0]
  size: [0.151, 0.051]
  door: d2_101c_b
- id: placard_18
  text: '2.102'
  centre: [72.1701, 55.3827, 1.5]
  normal: [-0.9979, -0.0646, 0.0]
  size: [0.151, 0.051]
  door: d2_102
- id: placard_19
  text: '2.104'
  centre: [69.8965, 60.3212, 1.5]
  normal: [0.0646, -0.9979, 0.0]
  size: [0.151, 0.051]
  door: d2_104
- id: placard_20
  text: '2.401'
  centre: [37.8387, 61.2789, 1.5]
  normal: [0.9979, 0.0646, 0.0]
  size: [0.151, 0.051]
  door: d2_401
- id: placard_21
  text: '2.402'
  centre: [41.02, 50.6622, 1.5]
  normal: [-0.9979, -0.0646, 0.0]
  size: [0.151, 0.051]
  door: d2_402
- id: placard_22
  text: '2.404'
  centre: [40.8195, 53.6044, 1.5]
  normal: [-0.9979, -0.0646, 0.0]
  size: [0.151, 0.051]
  door: d2_404
- id: placard_23
  text: '2.404'
  centre: [40.5218, 58.7469, 1.5]
  normal: [-0.9979, -0.0646, 0.0]
  size: [0.151, 0.051]
  door: d2_404_b
- id: placard_24
  text: '2.406'
  centre: [39.6146, 63.7227, 1.5]
  normal: [0.0646, -0.9979, 0.0]
  size: [0.151, 0.051]
  door: d2_406
- id: placard_25
  text: '2.301'
  centre: [20.437, 8.0941, 1.5]
  normal: [0.9979, 0.0646, 0.0]
  size: [0.151, 0.051]
  door: d2_301
- id: placard_26
  text: '2.303'
  centre: [19.837, 17.6754, 1.5]
  normal: [0.9979, 0.0646, 0.0]
  size: [0.151, 0.051]
  door: d2_303
- id: placard_27
  text: '2.305'
  centre: [19.3858, 24.26, 1.5]
  normal: [0.9979, 0.0646, 0.0]
  size: [0.151, 0.051]
  door: d2_305
- id: placard_28
  text: '2.302'
  centre: [22.371, 8.6201, 1.5]
  normal: [-0.9979, -0.0646, 0.0]
  size: [0.151, 0.051]
  door: d2_302
- id: placard_29
  text: 2.304A
  centre: [21.8683, 16.0021, 1.5]
  normal: [-0.9979, -0.0646, 0.0]
  size: [0.151, 0.051]
  door: d2_304a
- id: placard_30
  text: '2.306'
  centre: [20.8949, 5.338, 1.5]
  normal: [-0.0646, 0.9979, 0.0]
  size: [0.151, 0.051]
  door: d2_306
distractors:
- id: distractor_0
  kind: number_sign
  text: STAIRS
  centre: [20.2392, 11.5381, 1.9]
  normal: [0.9979, 0.0646, 0.0]
  size: [0.25, 0.1]
- id: distractor_1
  kind: number_sign
  text: AREA 7
  centre: [3.7535, 30.4295, 1.6]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_2
  kind: number_sign
  text: B-12
  centre: [62.7275, 23.5535, 1.6]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_3
  kind: exit_sign
  text: EXIT
  centre: [76.0535, 40.5275, 2.1]
  normal: [0.0, -1.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_4
  kind: number_sign
  text: ZONE 4
  centre: [20.1775, 34.1035, 1.6]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_5
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [74.1535, 35.6775, 1.8]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_6
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [89.9035, 38.5775, 1.8]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_7
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [66.9035, 56.0295, 1.8]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_8
  kind: exit_sign
  text: EXIT
  centre: [64.6035, 52.6775, 2.1]
  normal: [0.0, -1.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_9
  kind: exit_sign
  text: EXIT
  centre: [14.1535, 41.7275, 2.1]
  normal: [0.0, -1.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_10
  kind: number_sign
  text: FLOOR 3
  centre: [42.1275, 33.9035, 1.6]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_11
  kind: number_sign
  text: AREA 7
  centre: [49.2795, 30.1535, 1.6]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_12
  kind: number_sign
  text: B-12
  centre: [22.6295, 6.5535, 1.6]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_13
  kind: poster
  text: LAB 3.418 OPEN HOUSE
  centre: [44.0275, 24.5535, 1.45]
  normal: [-1.0, 0.0, 0.0]
  size: [0.42, 0.59]
- id: distractor_14
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [23.3295, 37.9035, 1.8]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_15
  kind: exit_sign
  text: EXIT
  centre: [71.9775, 58.9035, 2.1]
  normal: [-1.0, 0.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_16
  kind: number_sign
  text: B-12
  centre: [34.1795, 60.4535, 1.6]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_17
  kind: exit_sign
  text: SORTIE EXIT
  centre: [71.9795, 64.8035, 2.1]
  normal: [1.0, 0.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_18
  kind: exit_sign
  text: EXIT
  centre: [29.5295, 50.4535, 2.1]
  normal: [1.0, 0.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_19
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [55.1775, 37.5535, 1.8]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_20
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [31.7795, 29.6535, 1.8]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_21
  kind: exit_sign
  text: SORTIE EXIT
  centre: [32.0035, 40.2275, 2.1]
  normal: [0.0, -1.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_22
  kind: notice_board
  text: CALL 471-9500
  centre: [24.0535, 29.5795, 1.4]
  normal: [0.0, 1.0, 0.0]
  size: [0.9, 0.6]
- id: distractor_23
  kind: number_sign
  text: B-12
  centre: [82.6775, 50.0035, 1.6]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_24
  kind: exit_sign
  text: SORTIE EXIT
  centre: [29.1295, 56.5535, 2.1]
  normal: [1.0, 0.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_25
  kind: exit_sign
  text: EXIT
  centre: [41.0535, 23.7295, 2.1]
  normal: [0.0, 1.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_26
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [51.4535, 35.8795, 1.8]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.3]
meta:
  generator: floorplan.generate_floor
  version: 1
  seed: 5009
  layout: comb
  floor: 2
  scale: 1.0
  attempt: 0
  ragged: {seed: 5009, rotation_deg: 3.703, max_bump_cells: 2}
