format: placard_discovery_world
version: 1
name: gdc_4
role: test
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
  image: gdc_4.walls.png
  resolution: 0.05
  origin: [-60.45, -23.4, 0.0]
  negate: 0
  occupied_thresh: 0.65
  free_thresh: 0.196
  unknown: wall
  height: 2.5
start: [-12.675, -5.075, 0.0]
doors:
- name: d4_elev_west
  p1: [-2.15, -3.3]
  p2: [-0.15, -3.3]
  room: null
  corridor_normal: [0.0, -1.0]
- name: d4_440
  p1: [-55.0, -15.15]
  p2: [-53.25, -15.15]
  room: '4.440'
  corridor_normal: [0.0, 1.0]
- name: d4_414b1
  p1: [-39.3, -7.35]
  p2: [-37.3, -7.15]
  room: 4.414B
  corridor_normal: [0.0, 1.0]
- name: d4_414b2
  p1: [-39.1, -12.7]
  p2: [-37.5, -12.7]
  room: 4.414B
  corridor_normal: [0.0, -1.0]
- name: d4_414b3
  p1: [-31.65, -11.0]
  p2: [-31.75, -12.2]
  room: 4.414B
  corridor_normal: [1.0, 0.0]
- name: d4_600
  p1: [1.35, 17.85]
  p2: [3.85, 17.85]
  room: '4.600'
  corridor_normal: [0.0, -1.0]
- name: d4_828
  p1: [-24.85, 31.75]
  p2: [-23.4, 31.75]
  room: '4.828'
  corridor_normal: [0.0, -1.0]
- name: d4_100
  p1: [1.65, 0.9]
  p2: [3.6, 0.9]
  room: '4.100'
  corridor_normal: [0.0, -1.0]
- name: d4_elev_east
  p1: [-5.45, -3.3]
  p2: [-4.0, -3.3]
  room: null
  corridor_normal: [0.0, -1.0]
- name: d4_710a2
  p1: [11.5, 30.05]
  p2: [13.0, 30.15]
  room: 4.710A
  corridor_normal: [0.0, 1.0]
- name: d4_500
  p1: [-6.45, -4.4]
  p2: [-6.45, -5.65]
  room: '4.500'
  corridor_normal: [1.0, 0.0]
- name: d4_710a1
  p1: [10.95, 24.6]
  p2: [12.65, 24.6]
  room: 4.710A
  corridor_normal: [0.0, -1.0]
- name: d4_516a
  p1: [-33.45, -1.95]
  p2: [-33.35, -4.1]
  room: 4.516A
  corridor_normal: [-1.0, 0.0]
- name: d4_516b
  p1: [-40.55, -5.9]
  p2: [-39.35, -5.9]
  room: 4.516B
  corridor_normal: [0.0, -1.0]
- name: d4_400
  p1: [-2.3, -11.75]
  p2: [-2.3, -12.9]
  room: '4.400'
  corridor_normal: [1.0, 0.0]
- name: d4_414a1
  p1: [-19.0, -11.55]
  p2: [-20.9, -11.75]
  room: 4.414A
  corridor_normal: [0.0, -1.0]
- name: d4_elev_south
  p1: [1.2, 20.4]
  p2: [1.2, 18.85]
  room: null
  corridor_normal: [1.0, 0.0]
- name: d4_414a2
  p1: [-20.45, -6.55]
  p2: [-19.35, -6.55]
  room: 4.414A
  corridor_normal: [0.0, 1.0]
placards:
- id: placard_0
  text: '4.440'
  centre: [-55.2255, -15.049, 1.5]
  normal: [0.0, 1.0, 0.0]
  size: [0.151, 0.051]
  door: d4_440
- id: placard_1
  text: 4.414B
  centre: [-39.4255, -7.299, 1.5]
  normal: [0.0, 1.0, 0.0]
  size: [0.151, 0.051]
  door: d4_414b1
- id: placard_2
  text: 4.414B
  centre: [-39.3255, -12.901, 1.5]
  normal: [0.0, -1.0, 0.0]
  size: [0.151, 0.051]
  door: d4_414b2
- id: placard_3
  text: 4.414B
  centre: [-31.499, -10.7745, 1.5]
  normal: [1.0, 0.0, 0.0]
  size: [0.151, 0.051]
  door: d4_414b3
- id: placard_4
  text: '4.600'
  centre: [4.0755, 17.599, 1.5]
  normal: [0.0, -1.0, 0.0]
  size: [0.151, 0.051]
  door: d4_600
- id: placard_5
  text: '4.828'
  centre: [-22.8245, 31.599, 1.5]
  normal: [0.0, -1.0, 0.0]
  size: [0.151, 0.051]
  door: d4_828
- id: placard_6
  text: '4.100'
  centre: [3.8255, 0.749, 1.5]
  normal: [0.0, -1.0, 0.0]
  size: [0.151, 0.051]
  door: d4_100
- id: placard_7
  text: 4.710A
  centre: [11.2745, 30.151, 1.5]
  normal: [0.0, 1.0, 0.0]
  size: [0.151, 0.051]
  door: d4_710a2
- id: placard_8
  text: '4.500'
  centre: [-6.099, -4.1745, 1.5]
  normal: [1.0, 0.0, 0.0]
  size: [0.151, 0.051]
  door: d4_500
- id: placard_9
  text: 4.710A
  centre: [10.7245, 24.399, 1.5]
  normal: [0.0, -1.0, 0.0]
  size: [0.151, 0.051]
  door: d4_710a1
- id: placard_10
  text: 4.516A
  centre: [-33.501, -1.7245, 1.5]
  normal: [-1.0, 0.0, 0.0]
  size: [0.151, 0.051]
  door: d4_516a
- id: placard_11
  text: 4.516B
  centre: [-39.1245, -5.801, 1.5]
  normal: [0.0, -1.0, 0.0]
  size: [0.151, 0.051]
  door: d4_516b
- id: placard_12
  text: 4.414A
  centre: [-21.2755, -11.901, 1.5]
  normal: [0.0, -1.0, 0.0]
  size: [0.151, 0.051]
  door: d4_414a1
- id: placard_13
  text: 4.414A
  centre: [-20.6755, -6.499, 1.5]
  normal: [0.0, 1.0, 0.0]
  size: [0.151, 0.051]
  door: d4_414a2
distractors:
- id: distractor_0
  kind: number_sign
  text: ELEVATOR
  centre: [-5.725, -3.451, 1.9]
  normal: [0.0, -1.0, 0.0]
  size: [0.25, 0.1]
- id: distractor_1
  kind: number_sign
  text: ELEVATOR
  centre: [1.501, 20.675, 1.9]
  normal: [1.0, 0.0, 0.0]
  size: [0.25, 0.1]
- id: distractor_2
  kind: exit_sign
  text: EXIT
  centre: [26.675, -11.551, 2.1]
  normal: [0.0, -1.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_3
  kind: exit_sign
  text: SORTIE EXIT
  centre: [29.449, 25.375, 2.1]
  normal: [-1.0, 0.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_4
  kind: number_sign
  text: ZONE 4
  centre: [-51.651, -12.325, 1.6]
  normal: [-1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_5
  kind: whiteboard
  text: DEADLINE 12/03
  centre: [14.575, 30.201, 1.3]
  normal: [0.0, 1.0, 0.0]
  size: [1.2, 0.8]
- id: distractor_6
  kind: exit_sign
  text: SORTIE EXIT
  centre: [-21.525, -13.499, 2.1]
  normal: [0.0, 1.0, 0.0]
  size: [0.3, 0.15]
- id: distractor_7
  kind: number_sign
  text: AREA 7
  centre: [-56.749, -7.575, 1.6]
  normal: [1.0, 0.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_8
  kind: number_sign
  text: B-12
  centre: [-30.125, -12.299, 1.6]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.1]
- id: distractor_9
  kind: fire_extinguisher_sign
  text: FIRE
  centre: [-13.875, -13.799, 1.8]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.3]
- id: distractor_10
  kind: number_sign
  text: ZONE 4
  centre: [-39.375, -19.849, 1.6]
  normal: [0.0, 1.0, 0.0]
  size: [0.2, 0.1]
meta: {source_map: 4.yaml, source_doors: doors.yaml, seed: 0, keep_doors: false}
