format: placard_discovery_world
version: 1
name: office_small
role: development
walls:
  image: office_small.walls.png
  resolution: 0.05
  origin: [0.0, 0.0, 0.0]
  negate: 0
  occupied_thresh: 0.65
  free_thresh: 0.196
  unknown: wall
  height: 2.5
start: [1.3837, 8.55, 0.0]
doors:
- name: d2_401
  p1: [0.95, 7.55]
  p2: [1.85, 7.55]
  room: '2.401'
  corridor_normal: [0.0, 1.0]
- name: d2_403b
  p1: [5.35, 7.55]
  p2: [6.25, 7.55]
  room: 2.403B
  corridor_normal: [0.0, 1.0]
- name: d2_405
  p1: [7.4, 7.55]
  p2: [8.3, 7.55]
  room: '2.405'
  corridor_normal: [0.0, 1.0]
- name: d2_407a
  p1: [13.15, 7.55]
  p2: [14.05, 7.55]
  room: 2.407A
  corridor_normal: [0.0, 1.0]
- name: d2_409
  p1: [15.4, 7.55]
  p2: [16.3, 7.55]
  room: '2.409'
  corridor_normal: [0.0, 1.0]
- name: d2_402
  p1: [1.8, 9.55]
  p2: [2.7, 9.55]
  room: '2.402'
  corridor_normal: [0.0, -1.0]
- name: d2_404
  p1: [5.9, 9.55]
  p2: [6.8, 9.55]
  room: '2.404'
  corridor_normal: [0.0, -1.0]
- name: d2_406
  p1: [9.4, 9.55]
  p2: [10.3, 9.55]
  room: '2.406'
  corridor_normal: [0.0, -1.0]
- name: d2_408
  p1: [16.2, 9.55]
  p2: [17.1, 9.55]
  room: '2.408'
  corridor_normal: [0.0, -1.0]
placards:
- id: placard_0
  text: '2.401'
  centre: [0.7245, 7.551, 1.5]
  normal: [0.0, 1.0, 0.0]
  size: [0.151, 0.051]
  door: d2_401
- id: placard_1
  text: 2.403B
  centre: [5.1245, 7.551, 1.5]
  normal: [0.0, 1.0, 0.0]
  size: [0.151, 0.051]
  door: d2_403b
- id: placard_2
  text: '2.405'
  centre: [7.1745, 7.551, 1.5]
  normal: [0.0, 1.0, 0.0]
  size: [0.151, 0.051]
  door: d2_405
- id: placard_3
  text: 2.407A
  centre: [12.9245, 7.551, 1.5]
  normal: [0.0, 1.0, 0.0]
  size: [0.151, 0.051]
  door: d2_407a
- id: placard_4
  text: '2.409'
  centre: [15.1745, 7.551, 1.5]
  normal: [0.0, 1.0, 0.0]
  size: [0.151, 0.051]
  door: d2_409
- id: placard_5
  text: '2.402'
  centre: [2.9255, 9.549, 1.5]
  normal: [0.0, -1.0, 0.0]
  size: [0.151, 0.051]
  door: d2_402
- id: placard_6
  text: '2.404'
  centre: [7.0255, 9.549, 1.5]
  normal: [0.0, -1.0, 0.0]
  size: [0.151, 0.051]
  door: d2_404
- id: placard_7
  text: '2.406'
  centre: [10.5255, 9.549, 1.5]
  normal: [0.0, -1.0, 0.0]
  size: [0.151, 0.051]
  door: d2_406
- id: placard_8
  text: '2.408'
  centre: [17.3255, 9.549, 1.5]
  normal: [0.0, -1.0, 0.0]
  size: [0.151, 0.051]
  door: d2_408
distractors:
- id: distractor_0
  kind: number_sign
  text: B-12
  centre: [8.949, 13.525, 1.6]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_1
  kind: poster
  text: ROBOTICS TALK
  centre: [11.725, 0.151, 1.45]
  normal: [0.0, 1.0, 0.0]
  size: [0.42, 0.59]
- id: distractor_2
  kind: whiteboard
  text: x = 4.5 + 2y
  centre: [18.675, 14.849, 1.3]
  normal: [0.0, -1.0, 0.0]
  size: [1.2, 0.8]
- id: distractor_3
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [15.101, 3.775, 1.8]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_4
  kind: number_sign
  text: AREA 7
  centre: [13.351, 10.525, 1.6]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_5
  kind: number_sign
  text: ZONE 4
  centre: [3.699, 5.375, 1.6]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_6
  kind: whiteboard
  text: 'TODO: 1 2 3'
  centre: [18.825, 7.399, 1.3]
  normal: [0.0, -1.0, 0.0]
  size: [1.2, 0.8]
meta: {generator: procedural.generate_office, seed: 0, width_m: 20.0, height_m: 15.0}
