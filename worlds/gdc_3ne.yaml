format: placard_discovery_world
version: 1
name: gdc_3ne
role: development
license: |
  The gdc_* worlds (gdc_3ne, gdc_2, gdc_4: *.yaml and *.walls.png) are derived from the occupancy
  maps and door lists of the utexas_gdc package of the utexas-bwi/bwi_common repository
  (Gates Dell Complex, University of Texas at Austin), under this licence:

  Copyright (c) 2014, The University of Texas at Austin
  All rights reserved.
  Redistribution and use in source and binary forms, with or without
  modification, are permitted provided that the following conditions are met:
    * Redistributions of source code must retain the above copyright notice,
      this list of conditions and the following disclaimer.
    * Redistributions in binary form must reproduce the above copyright
      notice, this list of conditions and the following disclaimer in the
      documentation and/or other materials provided with the distribution.
    * Neither the name of the <organization> nor the names of its
      contributors may be used to endorse or promote products derived from
      this software without specific prior written permission.
    * All academic uses of this work should cite the following paper:
      "Samuel Barrett, Peter Stone, Sarit Kraus, and Avi Rosenfeld. Teamwork
      with Limited Knowledge of Teammates. In Proceedings of the
      Twenty-Seventh AAAI Conference on Artificial Intelligence, July 2013."
  THIS SOFTWARE IS PROVIDED BY THE COPYRIGHT HOLDERS AND CONTRIBUTORS "AS IS"
  AND ANY EXPRESS OR IMPLIED WARRANTIES, INCLUDING, BUT NOT LIMITED TO, THE
  IMPLIED WARRANTIES OF MERCHANTABILITY AND FITNESS FOR A PARTICULAR PURPOSE
  ARE DISCLAIMED. IN NO EVENT SHALL THE COPYRIGHT HOLDER BE LIABLE FOR ANY
  DIRECT, INDIRECT, INCIDENTAL, SPECIAL, EXEMPLARY, OR CONSEQUENTIAL DAMAGES
  (INCLUDING, BUT NOT LIMITED TO, PROCUREMENT OF SUBSTITUTE GOODS OR
  SERVICES; LOSS OF USE, DATA, OR PROFITS; OR BUSINESS INTERRUPTION) HOWEVER
  CAUSED AND ON ANY THEORY OF LIABILITY, WHETHER IN CONTRACT, STRICT
  LIABILITY, OR TORT (INCLUDING NEGLIGENCE OR OTHERWISE) ARISING IN ANY WAY
  OUT OF THE USE OF THIS SOFTWARE, EVEN IF ADVISED OF THE POSSIBILITY OF
  SUCH DAMAGE.
walls:
  image: gdc_3ne.walls.png
  resolution: 0.05
  origin: [-13.15, -2.0, 0.0]
  negate: 0
  occupied_thresh: 0.65
  free_thresh: 0.196
  unknown: wall
  height: 2.5
start: [14.925, 15.125, 0.0]
doors:
- name: d3_404
  p1: [-7.4, 16.15]
  p2: [-6.55, 16.0]
  room: '3.404'
  corridor_normal: [0.0, -1.0]
- name: d3_508
  p1: [6.75, 7.3]
  p2: [7.65, 7.2]
  room: '3.508'
  corridor_normal: [0.0, 1.0]
- name: d3_402
  p1: [-8.55, 16.1]
  p2: [-7.7, 16.1]
  room: '3.402'
  corridor_normal: [0.0, -1.0]
- name: d3_516a
  p1: [19.4, 3.9]
  p2: [19.4, 5.65]
  room: 3.516A
  corridor_normal: [1.0, 0.0]
- name: d3_502
  p1: [-4.75, 7.25]
  p2: [-3.9, 7.25]
  room: '3.502'
  corridor_normal: [0.0, 1.0]
- name: d3_428
  p1: [28.4, 14.45]
  p2: [29.3, 14.45]
  room: '3.428'
  corridor_normal: [0.0, 1.0]
- name: d3_430
  p1: [29.7, 16.2]
  p2: [30.6, 16.2]
  room: '3.430'
  corridor_normal: [0.0, -1.0]
- name: d3_422
  p1: [15.65, 16.15]
  p2: [16.5, 16.15]
  room: '3.422'
  corridor_normal: [0.0, -1.0]
- name: d3_420
  p1: [14.5, 16.1]
  p2: [15.35, 16.1]
  room: '3.420'
  corridor_normal: [0.0, -1.0]
- name: d3_414a2
  p1: [5.7, 8.95]
  p2: [6.55, 8.95]
  room: 3.414A
  corridor_normal: [0.0, -1.0]
- name: d3_414a3
  p1: [12.65, 14.35]
  p2: [12.65, 13.5]
  room: 3.414A
  corridor_normal: [1.0, 0.0]
- name: d3_414a1
  p1: [5.6, 14.45]
  p2: [7.3, 14.45]
  room: 3.414A
  corridor_normal: [0.0, 1.0]
- name: d3_516b
  p1: [25.9, 7.3]
  p2: [26.8, 7.3]
  room: 3.516B
  corridor_normal: [0.0, -1.0]
- name: d3_426
  p1: [25.6, 14.45]
  p2: [26.45, 14.45]
  room: '3.426'
  corridor_normal: [0.0, 1.0]
- name: d3_436a
  p1: [34.65, 15.0]
  p2: [34.65, 15.85]
  room: 3.436A
  corridor_normal: [1.0, 0.0]
- name: d3_436b
  p1: [37.0, 7.9]
  p2: [37.0, 8.75]
  room: 3.436B
  corridor_normal: [1.0, 0.0]
- name: d3_412
  p1: [4.5, 14.5]
  p2: [5.35, 14.5]
  room: '3.412'
  corridor_normal: [0.0, 1.0]
- name: d3_416
  p1: [6.75, 16.1]
  p2: [7.65, 16.1]
  room: '3.416'
  corridor_normal: [0.0, -1.0]
- name: d3_418
  p1: [7.9, 16.15]
  p2: [8.75, 16.15]
  room: '3.418'
  corridor_normal: [0.0, -1.0]
- name: d3_512
  p1: [14.4, 7.25]
  p2: [15.25, 7.25]
  room: '3.512'
  corridor_normal: [0.0, 1.0]
- name: d3_510
  p1: [7.9, 7.25]
  p2: [8.75, 7.25]
  room: '3.510'
  corridor_normal: [0.0, 1.0]
- name: d3_414b3
  p1: [18.1, 13.5]
  p2: [18.1, 14.35]
  room: 3.414B
  corridor_normal: [-1.0, 0.0]
- name: d3_414b2
  p1: [24.4, 14.5]
  p2: [25.3, 14.4]
  room: 3.414B
  corridor_normal: [0.0, 1.0]
- name: d3_414b1
  p1: [23.6, 8.9]
  p2: [25.35, 8.9]
  room: 3.414B
  corridor_normal: [0.0, -1.0]
- name: d3_432
  p1: [31.0, 16.2]
  p2: [31.9, 16.2]
  room: '3.432'
  corridor_normal: [0.0, -1.0]
placards:
- id: placard_0
  text: '3.404'
  centre: [-6.3245, 15.949, 1.5]
  normal: [0.0, -1.0, 0.0]
  size: [0.151, 0.051]
  door: d3_404
- id: placard_1
  text: '3.508'
  centre: [6.5245, 7.451, 1.5]
  normal: [0.0, 1.0, 0.0]
  size: [0.151, 0.051]
  door: d3_508
- id: placard_2
  text: '3.402'
  centre: [-8.7755, 15.949, 1.5]
  normal: [0.0, -1.0, 0.0]
  size: [0.151, 0.051]
  door: d3_402
- id: placard_3
  text: 3.516A
  centre: [19.451, 3.6745, 1.5]
  normal: [1.0, 0.0, 0.0]
  size: [0.151, 0.051]
  door: d3_516a
- id: placard_4
  text: '3.502'
  centre: [-4.9755, 7.451, 1.5]
  normal: [0.0, 1.0, 0.0]
  size: [0.151, 0.051]
  door: d3_502
- id: placard_5
  text: '3.428'
  centre: [28.1745, 14.651, 1.5]
  normal: [0.0, 1.0, 0.0]
  size: [0.151, 0.051]
  door: d3_428
- id: placard_6
  text: '3.430'
  centre: [29.4745, 15.949, 1.5]
  normal: [0.0, -1.0, 0.0]
  size: [0.151, 0.051]
  door: d3_430
- id: placard_7
  text: '3.422'
  centre: [16.7255, 15.949, 1.5]
  normal: [0.0, -1.0, 0.0]
  size: [0.151, 0.051]
  door: d3_422
- id: placard_8
  text: '3.420'
  centre: [14.2745, 15.949, 1.5]
  normal: [0.0, -1.0, 0.0]
  size: [0.151, 0.051]
  door: d3_420
- id: placard_9
  text: 3.414A
  centre: [6.7755, 8.799, 1.5]
  normal: [0.0, -1.0, 0.0]
  size: [0.151, 0.051]
  door: d3_414a2
- id: placard_10
  text: 3.414A
  centre: [12.801, 13.2745, 1.5]
  normal: [1.0, 0.0, 0.0]
  size: [0.151, 0.051]
  door: d3_414a3
- id: placard_11
  text: 3.414A
  centre: [7.6755, 14.651, 1.5]
  normal: [0.0, 1.0, 0.0]
  size: [0.151, 0.051]
  door: d3_414a1
- id: placard_12
  text: 3.516B
  centre: [25.6745, 7.099, 1.5]
  normal: [0.0, -1.0, 0.0]
  size: [0.151, 0.051]
  door: d3_516b
- id: placard_13
  text: '3.426'
  centre: [25.4745, 14.653, 1.5]
  normal: [0.0, 1.0, 0.0]
  size: [0.151, 0.051]
  door: d3_426
- id: placard_14
  text: 3.436A
  centre: [34.801, 14.8745, 1.5]
  normal: [1.0, 0.0, 0.0]
  size: [0.151, 0.051]
  door: d3_436a
- id: placard_15
  text: 3.436B
  centre: [37.151, 7.6745, 1.5]
  normal: [1.0, 0.0, 0.0]
  size: [0.151, 0.051]
  door: d3_436b
- id: placard_16
  text: '3.412'
  centre: [4.3745, 14.653, 1.5]
  normal: [0.0, 1.0, 0.0]
  size: [0.151, 0.051]
  door: d3_412
- id: placard_17
  text: '3.416'
  centre: [6.5245, 15.949, 1.5]
  normal: [0.0, -1.0, 0.0]
  size: [0.151, 0.051]
  door: d3_416
- id: placard_18
  text: '3.418'
  centre: [8.9755, 15.949, 1.5]
  normal: [0.0, -1.0, 0.0]
  size: [0.151, 0.051]
  door: d3_418
- id: placard_19
  text: '3.512'
  centre: [14.1745, 7.451, 1.5]
  normal: [0.0, 1.0, 0.0]
  size: [0.151, 0.051]
  door: d3_512
- id: placard_20
  text: '3.510'
  centre: [9.1255, 7.451, 1.5]
  normal: [0.0, 1.0, 0.0]
  size: [0.151, 0.051]
  door: d3_510
- id: placard_21
  text: 3.414B
  centre: [17.949, 13.2745, 1.5]
  normal: [-1.0, 0.0, 0.0]
  size: [0.151, 0.051]
  door: d3_414b3
- id: placard_22
  text: 3.414B
  centre: [24.1745, 14.651, 1.5]
  normal: [0.0, 1.0, 0.0]
  size: [0.151, 0.051]
  door: d3_414b2
- id: placard_23
  text: 3.414B
  centre: [25.5755, 8.799, 1.5]
  normal: [0.0, -1.0, 0.0]
  size: [0.151, 0.051]
  door: d3_414b1
- id: placard_24
  text: '3.432'
  centre: [32.1255, 15.949, 1.5]
  normal: [0.0, -1.0, 0.0]
  size: [0.151, 0.051]
  door: d3_432
distractors:
- id: distractor_0
  kind: number_sign
  text: FLOOR 3
  centre: [-1.825, 2.101, 1.6]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_1
  kind: poster
  text: AI COLLOQUIUM
  centre: [4.101, 20.425, 1.45]
  normal: [1.0, 0.0, 0.0]
  size: [0.42, 0.59]
- id: distractor_2
  kind: notice_board
  text: TA HOURS 2-4
  centre: [5.651, 10.875, 1.4]
  normal: [1.0, 0.0, 0.0]
  size: [0.9, 0.6]
- id: distractor_3
  kind: exit_sign
  text: SORTIE EXIT
  centre: [30.175, 8.799, 2.1]
  normal: [0.0, -1.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_4
  kind: number_sign
  text: B-12
  centre: [3.849, 16.875, 1.6]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_5
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [-7.449, 6.525, 1.8]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_6
  kind: poster
  text: AI COLLOQUIUM
  centre: [34.499, 18.875, 1.45]
  normal: [-1.0, 0.0, 0.0]
  size: [0.42, 0.59]
- id: distractor_7
  kind: number_sign
  text: B-12
  centre: [30.951, 20.375, 1.6]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_8
  kind: number_sign
  text: FLOOR 3
  centre: [28.475, 2.101, 1.6]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_9
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [15.825, 14.651, 1.8]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_10
  kind: whiteboard
  text: x = 4.5 + 2y
  centre: [24.825, 21.299, 1.3]
  normal: [0.0, -1.0, 0.0]
  size: [1.2, 0.8]
- id: distractor_11
  kind: whiteboard
  text: x = 4.5 + 2y
  centre: [7.951, 20.075, 1.3]
  normal: [1.0, 0.0, 0.0]
  size: [1.2, 0.8]
- id: distractor_12
  kind: poster
  text: AI COLLOQUIUM
  centre: [26.799, 5.775, 1.45]
  normal: [-1.0, 0.0, 0.0]
  size: [0.42, 0.59]
- id: distractor_13
  kind: poster
  text: SEMINAR 4:30 PM
  centre: [42.875, 7.451, 1.45]
  normal: [0.0, 1.0, 0.0]
  size: [0.42, 0.59]
- id: distractor_14
  kind: exit_sign
  text: SORTIE EXIT
  centre: [-11.299, 16.475, 2.1]
  normal: [1.0, 0.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_15
  kind: whiteboard
  text: x = 4.5 + 2y
  centre: [11.549, 17.425, 1.3]
  normal: [-1.0, 0.0, 0.0]
  size: [1.2, 0.8]
- id: distractor_16
  kind: number_sign
  text: AREA 7
  centre: [35.275, 21.299, 1.6]
  normal: [0.0, -1.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_17
  kind: poster
  text: ROBOTICS TALK
  centre: [-7.449, 3.525, 1.45]
  normal: [1.0, 0.0, 0.0]
  size: [0.42, 0.59]
- id: distractor_18
  kind: fire_extinguisher_sign
  text: FIRE EXTINGUISHER
  centre: [-4.625, 16.301, 1.8]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.3]
meta: {source_map: 3ne.yaml, source_doors: doors.yaml, seed: 0, keep_doors: false}
