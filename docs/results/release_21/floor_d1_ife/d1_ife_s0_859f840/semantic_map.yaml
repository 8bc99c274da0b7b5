format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '6.404'
  text_confidence: 1.0
  position: [33.8571, 9.6911, 1.5066]
  normal: [0.1716, -0.9747, 0.1429]
  orientation: [0.652154, 0.056975, 0.065791, 0.753074]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 8.9
  last_seen: 8.9
  observations:
  - text: '6.404'
    confidence: 0.96
    position: [33.8571, 9.6911, 1.5066]
    normal: [0.1716, -0.9747, 0.1429]
    stamp: 8.9
    reprojection_error_px: 0.238
- id: placard_1
  text: '6.405'
  text_confidence: 1.0
  position: [33.5142, 6.7864, 1.5055]
  normal: [-0.1915, 0.9777, 0.0868]
  orientation: [-0.065239, 0.672582, 0.733698, -0.071167]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 19.7
  last_seen: 19.7
  observations:
  - text: '6.405'
    confidence: 0.96
    position: [33.5142, 6.7864, 1.5055]
    normal: [-0.1915, 0.9777, 0.0868]
    stamp: 19.7
    reprojection_error_px: 1.444
- id: placard_2
  text: '6.405'
  text_confidence: 1.0
  position: [36.7199, 7.3208, 1.5051]
  normal: [-0.1593, 0.9844, 0.0741]
  orientation: [-0.054521, 0.678228, 0.73047, -0.058721]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 33.8
  last_seen: 33.8
  observations:
  - text: '6.405'
    confidence: 0.96
    position: [36.7199, 7.3208, 1.5051]
    normal: [-0.1593, 0.9844, 0.0741]
    stamp: 33.8
    reprojection_error_px: 1.407
- id: placard_3
  text: '6.402'
  text_confidence: 1.0
  position: [29.0849, 8.8404, 1.5051]
  normal: [0.1822, -0.9808, 0.0698]
  orientation: [0.679103, 0.062545, 0.067075, 0.728291]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 197.6
  last_seen: 197.6
  observations:
  - text: '6.402'
    confidence: 0.96
    position: [29.0849, 8.8404, 1.5051]
    normal: [0.1822, -0.9808, 0.0698]
    stamp: 197.6
    reprojection_error_px: 1.356
- id: placard_4
  text: '6.403'
  text_confidence: 1.0
  position: [26.8663, 5.6149, 1.5022]
  normal: [-0.3568, 0.7434, -0.5658]
  orientation: [-0.19633, 0.86275, 0.454343, -0.103392]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 211.1
  last_seen: 211.1
  observations:
  - text: '6.403'
    confidence: 0.8
    position: [26.8663, 5.6149, 1.5022]
    normal: [-0.3568, 0.7434, -0.5658]
    stamp: 211.1
    reprojection_error_px: 1.536
- id: placard_5
  text: '6.403'
  text_confidence: 1.0
  position: [22.387, 4.8196, 1.5046]
  normal: [-0.1852, 0.9818, -0.0418]
  orientation: [-0.067168, 0.718586, 0.689183, -0.06442]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 327.5
  last_seen: 327.5
  observations:
  - text: '6.403'
    confidence: 0.96
    position: [22.387, 4.8196, 1.5046]
    normal: [-0.1852, 0.9818, -0.0418]
    stamp: 327.5
    reprojection_error_px: 0.203
- id: placard_6
  text: '6.401'
  text_confidence: 1.0
  position: [13.293, 3.1204, 1.5058]
  normal: [-0.1596, 0.9833, 0.0869]
  orientation: [-0.054305, 0.673485, 0.734818, -0.059251]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 603.8
  last_seen: 603.8
  observations:
  - text: '6.401'
    confidence: 0.95
    position: [13.293, 3.1204, 1.5058]
    normal: [-0.1596, 0.9833, 0.0869]
    stamp: 603.8
    reprojection_error_px: 1.397
- id: placard_7
  text: '6.420'
  text_confidence: 1.0
  position: [11.0333, 4.8238, 1.5047]
  normal: [0.9836, 0.1783, -0.0252]
  orientation: [0.458895, 0.549565, 0.53588, 0.447467]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 614.6
  last_seen: 614.6
  observations:
  - text: '6.420'
    confidence: 0.96
    position: [11.0333, 4.8238, 1.5047]
    normal: [0.9836, 0.1783, -0.0252]
    stamp: 614.6
    reprojection_error_px: 0.197
- id: placard_8
  text: '6.201'
  text_confidence: 1.0
  position: [16.9761, 24.1721, 1.5063]
  normal: [0.976, 0.1861, 0.1131]
  orientation: [0.424496, 0.513062, 0.574801, 0.475577]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 939.9
  last_seen: 939.9
  observations:
  - text: '6.201'
    confidence: 0.96
    position: [16.9761, 24.1721, 1.5063]
    normal: [0.976, 0.1861, 0.1131]
    stamp: 939.9
    reprojection_error_px: 0.402
- id: placard_9
  text: '6.202'
  text_confidence: 1.0
  position: [18.7918, 29.576, 1.5042]
  normal: [-0.9811, -0.1844, -0.0587]
  orientation: [0.559962, -0.464518, -0.43802, 0.528019]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 969.8
  last_seen: 969.8
  observations:
  - text: '6.202'
    confidence: 0.96
    position: [18.7918, 29.576, 1.5042]
    normal: [-0.9811, -0.1844, -0.0587]
    stamp: 969.8
    reprojection_error_px: 0.567
- id: placard_10
  text: '6.203'
  text_confidence: 0.0
  position: [15.9015, 30.3493, 1.4927]
  normal: [0.9841, 0.1778, 0.0036]
  orientation: [0.452558, 0.541653, 0.54361, 0.454193]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1060.3
  last_seen: 1060.3
  observations:
  - text: '6.203'
    confidence: 0.0
    position: [15.9015, 30.3493, 1.4927]
    normal: [0.9841, 0.1778, 0.0036]
    stamp: 1060.3
    reprojection_error_px: 0.007
- id: placard_11
  text: '6.204'
  text_confidence: 1.0
  position: [15.8721, 34.103, 1.5048]
  normal: [0.1807, -0.9835, 0.004]
  orientation: [0.702784, 0.064032, 0.064288, 0.705593]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1079.8
  last_seen: 1079.8
  observations:
  - text: '6.204'
    confidence: 0.96
    position: [15.8721, 34.103, 1.5048]
    normal: [0.1807, -0.9835, 0.004]
    stamp: 1079.8
    reprojection_error_px: 0.423
- id: placard_12
  text: '6.202'
  text_confidence: 1.0
  position: [19.339, 26.4234, 1.5008]
  normal: [-0.7662, -0.3544, -0.5361]
  orientation: [0.738397, -0.472036, -0.259405, 0.405783]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1516.8
  last_seen: 1516.8
  observations:
  - text: '6.202'
    confidence: 0.93
    position: [19.339, 26.4234, 1.5008]
    normal: [-0.7662, -0.3544, -0.5361]
    stamp: 1516.8
    reprojection_error_px: 1.641
- id: placard_13
  text: 6.406B
  text_confidence: 1.0
  position: [43.5506, 11.4417, 1.5065]
  normal: [0.1829, -0.9742, 0.1321]
  orientation: [0.655912, 0.061037, 0.069711, 0.749129]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2107.6
  last_seen: 2107.6
  observations:
  - text: 6.406B
    confidence: 0.91
    position: [43.5506, 11.4417, 1.5065]
    normal: [0.1829, -0.9742, 0.1321]
    stamp: 2107.6
    reprojection_error_px: 0.238
- id: placard_14
  text: '6.407'
  text_confidence: 1.0
  position: [43.5121, 8.5346, 1.5065]
  normal: [-0.1781, 0.9737, 0.1423]
  orientation: [-0.059158, 0.652196, 0.752649, -0.068269]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2195.8
  last_seen: 2195.8
  observations:
  - text: '6.407'
    confidence: 0.96
    position: [43.5121, 8.5346, 1.5065]
    normal: [-0.1781, 0.9737, 0.1423]
    stamp: 2195.8
    reprojection_error_px: 0.24
- id: placard_15
  text: '6.407'
  text_confidence: 1.0
  position: [48.727, 9.4663, 1.5066]
  normal: [-0.1429, 0.9884, 0.0519]
  orientation: [-0.049388, 0.686756, 0.723341, -0.052019]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2271.2
  last_seen: 2271.2
  observations:
  - text: '6.407'
    confidence: 0.96
    position: [48.727, 9.4663, 1.5066]
    normal: [-0.1429, 0.9884, 0.0519]
    stamp: 2271.2
    reprojection_error_px: 1.61
