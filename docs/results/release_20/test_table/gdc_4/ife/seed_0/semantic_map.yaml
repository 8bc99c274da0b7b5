format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '4.500'
  text_confidence: 1.0
  position: [-6.1202, -4.175, 1.5064]
  normal: [0.9915, 0.0112, 0.1294]
  orientation: [0.463878, 0.469165, 0.534369, 0.528348]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 932.9
  last_seen: 932.9
  observations:
  - text: '4.500'
    confidence: 0.96
    position: [-6.1202, -4.175, 1.5064]
    normal: [0.9915, 0.0112, 0.1294]
    stamp: 932.9
    reprojection_error_px: 0.199
- id: placard_1
  text: '4.100'
  text_confidence: 1.0
  position: [3.8217, 0.7748, 1.508]
  normal: [0.0443, -0.992, 0.1179]
  orientation: [0.663969, 0.014813, 0.016675, 0.747428]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 978.2
  last_seen: 978.2
  observations:
  - text: '4.100'
    confidence: 0.96
    position: [3.8217, 0.7748, 1.508]
    normal: [0.0443, -0.992, 0.1179]
    stamp: 978.2
    reprojection_error_px: 0.188
- id: placard_2
  text: '4.600'
  text_confidence: 1.0
  position: [4.0799, 17.6251, 1.5083]
  normal: [-0.045, -0.9928, 0.1106]
  orientation: [0.666673, -0.015085, -0.016857, 0.745007]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1271.6
  last_seen: 1271.6
  observations:
  - text: '4.600'
    confidence: 0.96
    position: [4.0799, 17.6251, 1.5083]
    normal: [-0.045, -0.9928, 0.1106]
    stamp: 1271.6
    reprojection_error_px: 0.182
