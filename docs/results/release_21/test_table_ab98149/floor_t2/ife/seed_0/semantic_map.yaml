format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '4.306'
  text_confidence: 1.0
  position: [14.1906, 23.5545, 1.5361]
  normal: [-0.872, 0.396, -0.2879]
  orientation: [-0.434562, 0.674608, 0.501638, -0.32314]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 11.4
  last_seen: 11.4
  observations:
  - text: '4.306'
    confidence: 0.95
    position: [14.1906, 23.5545, 1.5361]
    normal: [-0.872, 0.396, -0.2879]
    stamp: 11.4
    reprojection_error_px: 0.603
- id: placard_1
  text: '4.805'
  text_confidence: 1.0
  position: [46.8669, 40.2122, 1.5197]
  normal: [0.6843, 0.6881, -0.2415]
  orientation: [0.300506, 0.728311, 0.569285, 0.234891]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2864.2
  last_seen: 2864.2
  observations:
  - text: '4.805'
    confidence: 0.74
    position: [46.8669, 40.2122, 1.5197]
    normal: [0.6843, 0.6881, -0.2415]
    stamp: 2864.2
    reprojection_error_px: 0.544
- id: placard_2
  text: '4.818'
  text_confidence: 1.0
  position: [46.4317, 68.3582, 1.5068]
  normal: [0.0541, -0.9985, 0.0014]
  orientation: [0.706359, 0.019111, 0.019137, 0.707337]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3404.6
  last_seen: 3404.6
  observations:
  - text: '4.818'
    confidence: 0.94
    position: [46.4317, 68.3582, 1.5068]
    normal: [0.0541, -0.9985, 0.0014]
    stamp: 3404.6
    reprojection_error_px: 1.176
