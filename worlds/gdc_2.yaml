format: placard_discovery_world
version: 1
name: gdc_2
role: training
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
  image: gdc_2.walls.png
  resolution: 0.05
  origin: [-53.95, -29.15, 0.0]
  negate: 0
  occupied_thresh: 0.65
  free_thresh: 0.196
  unknown: wall
  height: 2.5
start: [4.125, 16.425, 0.0]
doors:
- name: d2_elev_south
  p1: [1.15, 18.35]
  p2: [1.15, 20.75]
  room: null
  corridor_normal: [1.0, 0.0]
- name: d2_elev_east
  p1: [-5.45, -3.45]
  p2: [-4.15, -3.45]
  room: null
  corridor_normal: [0.0, -1.0]
- name: d2_702_north
  p1: [6.25, 17.45]
  p2: [8.35, 17.45]
  room: '2.702'
  corridor_normal: [0.0, -1.0]
- name: d2_302_south
  p1: [6.15, 0.75]
  p2: [8.05, 0.75]
  room: '2.302'
  corridor_normal: [0.0, 1.0]
- name: d2_702_east
  p1: [5.15, 24.45]
  p2: [5.15, 22.75]
  room: '2.702'
  corridor_normal: [-1.0, 0.0]
- name: d2_102_east
  p1: [-10.05, 17.65]
  p2: [-8.05, 17.65]
  room: '2.102'
  corridor_normal: [0.0, -1.0]
- name: d2_302_east
  p1: [5.25, -4.55]
  p2: [5.25, -6.05]
  room: '2.302'
  corridor_normal: [-1.0, 0.0]
- name: d2_300
  p1: [5.15, -11.75]
  p2: [5.15, -13.45]
  room: '2.300'
  corridor_normal: [-1.0, 0.0]
- name: d2_elev_west
  p1: [-1.85, -3.15]
  p2: [-0.35, -3.15]
  room: null
  corridor_normal: [0.0, -1.0]
- name: d2_102_west
  p1: [-4.65, 17.45]
  p2: [-2.75, 17.45]
  room: '2.102'
  corridor_normal: [0.0, -1.0]
- name: d2_700
  p1: [5.15, 31.75]
  p2: [5.15, 29.95]
  room: '2.700'
  corridor_normal: [-1.0, 0.0]
placards:
- id: placard_0
  text: '2.702'
  centre: [8.5755, 17.447, 1.5]
  normal: [0.0, -1.0, 0.0]
  size: [0.151, 0.051]
  door: d2_702_north
- id: placard_1
  text: '2.302'
  centre: [5.9245, 0.851, 1.5]
  normal: [0.0, 1.0, 0.0]
  size: [0.151, 0.051]
  door: d2_302_south
- id: placard_2
  text: '2.702'
  centre: [4.999, 24.5755, 1.5]
  normal: [-1.0, 0.0, 0.0]
  size: [0.151, 0.051]
  door: d2_702_east
- id: placard_3
  text: '2.102'
  centre: [-7.8245, 17.449, 1.5]
  normal: [0.0, -1.0, 0.0]
  size: [0.151, 0.051]
  door: d2_102_east
- id: placard_4
  text: '2.302'
  centre: [5.049, -6.1755, 1.5]
  normal: [-1.0, 0.0, 0.0]
  size: [0.151, 0.051]
  door: d2_302_east
- id: placard_5
  text: '2.300'
  centre: [5.149, -13.6755, 1.5]
  normal: [-1.0, 0.0, 0.0]
  size: [0.151, 0.051]
  door: d2_300
- id: placard_6
  text: '2.102'
  centre: [-4.8755, 17.449, 1.5]
  normal: [0.0, -1.0, 0.0]
  size: [0.151, 0.051]
  door: d2_102_west
- id: placard_7
  text: '2.700'
  centre: [5.149, 31.8755, 1.5]
  normal: [-1.0, 0.0, 0.0]
  size: [0.151, 0.051]
  door: d2_700
distractors:
- id: distractor_0
  kind: number_sign
  text: ELEVATOR
  centre: [1.551, 20.925, 1.9]
  normal: [1.0, 0.0, 0.0]
  size: [0.25, 0.1]
- id: distractor_1
  kind: number_sign
  text: ELEVATOR
  centre: [-5.725, -3.553, 1.9]
  normal: [0.0, -1.0, 0.0]
  size: [0.25, 0.1]
- id: distractor_2
  kind: number_sign
  text: ELEVATOR
  centre: [-0.075, -3.501, 1.9]
  normal: [0.0, -1.0, 0.0]
  size: [0.25, 0.1]
- id: distractor_3
  kind: number_sign
  text: FLOOR 3
  centre: [-4.125, 30.151, 1.6]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_4
  kind: exit_sign
  text: SORTIE EXIT
  centre: [5.199, 28.975, 2.1]
  normal: [-1.0, 0.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_5
  kind: number_sign
  text: AREA 7
  centre: [-10.501, -11.125, 1.6]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.1]
meta: {source_map: 2.yaml, source_doors: doors.yaml, seed: 0, keep_doors: false}
