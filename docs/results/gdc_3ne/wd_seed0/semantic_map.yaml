format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '3.512'
  text_confidence: 1.0
  position: [14.1736, 7.4215, 1.5056]
  normal: [0.0276, 0.9933, 0.1125]
  orientation: [0.009267, 0.666064, 0.745765, 0.010376]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2067.1
  last_seen: 2067.1
  observations:
  - text: '3.512'
    confidence: 0.96
    position: [14.1736, 7.4215, 1.5056]
    normal: [0.0276, 0.9933, 0.1125]
    stamp: 2067.1
    reprojection_error_px: 0.617
- id: placard_1
  text: 3.516R
  text_confidence: 1.0
  position: [19.5119, 3.6637, 1.4888]
  normal: [0.7585, 0.1817, -0.6259]
  orientation: [0.558386, 0.707912, 0.339586, 0.267858]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2309.9
  last_seen: 2309.9
  observations:
  - text: 3.516R
    confidence: 0.46
    position: [19.5119, 3.6637, 1.4888]
    normal: [0.7585, 0.1817, -0.6259]
    stamp: 2309.9
    reprojection_error_px: 2.109
- id: placard_2
  text: 3.436E
  text_confidence: 0.0
  position: [37.1168, 7.6107, 1.5114]
  normal: [0.9975, -0.0692, -0.0114]
  orientation: [0.51994, 0.485119, 0.479641, 0.514068]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2893.9
  last_seen: 2893.9
  observations:
  - text: 3.436E
    confidence: 0.0
    position: [37.1168, 7.6107, 1.5114]
    normal: [0.9975, -0.0692, -0.0114]
    stamp: 2893.9
    reprojection_error_px: 0.174
- id: placard_3
  text: 3.414B
  text_confidence: 1.0
  position: [24.1752, 14.6213, 1.5054]
  normal: [-0.0252, 0.989, 0.1461]
  orientation: [-0.008316, 0.653374, 0.756929, -0.009634]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3117.9
  last_seen: 3117.9
  observations:
  - text: 3.414B
    confidence: 0.86
    position: [24.1752, 14.6213, 1.5054]
    normal: [-0.0252, 0.989, 0.1461]
    stamp: 3117.9
    reprojection_error_px: 0.11
- id: placard_4
  text: '3.416'
  text_confidence: 0.0
  position: [6.5348, 15.8601, 1.484]
  normal: [0.3024, -0.7084, -0.6378]
  orientation: [0.886563, 0.181342, 0.085285, 0.41695]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3528.3
  last_seen: 3528.3
  observations:
  - text: '3.416'
    confidence: 0.0
    position: [6.5348, 15.8601, 1.484]
    normal: [0.3024, -0.7084, -0.6378]
    stamp: 3528.3
    reprojection_error_px: 1.166
- id: placard_5
  text: '3.412'
  text_confidence: 1.0
  position: [4.3444, 14.6204, 1.5079]
  normal: [0.055, 0.9983, 0.0184]
  orientation: [0.019272, 0.700303, 0.713315, 0.01963]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3548.2
  last_seen: 3548.2
  observations:
  - text: '3.412'
    confidence: 0.96
    position: [4.3444, 14.6204, 1.5079]
    normal: [0.055, 0.9983, 0.0184]
    stamp: 3548.2
    reprojection_error_px: 0.025
- id: placard_6
  text: 3.414A
  text_confidence: 1.0
  position: [7.6793, 14.6562, 1.4989]
  normal: [0.6818, 0.5213, -0.5132]
  orientation: [0.385411, 0.77979, 0.44227, 0.218592]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3723.9
  last_seen: 3723.9
  observations:
  - text: 3.414A
    confidence: 0.7
    position: [7.6793, 14.6562, 1.4989]
    normal: [0.6818, 0.5213, -0.5132]
    stamp: 3723.9
    reprojection_error_px: 1.3
- id: placard_7
  text: '3.502'
  text_confidence: 1.0
  position: [-4.9658, 7.4058, 1.5086]
  normal: [-0.0874, 0.9903, 0.1076]
  orientation: [-0.029378, 0.66733, 0.743462, -0.03273]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4553.9
  last_seen: 4553.9
  observations:
  - text: '3.502'
    confidence: 0.96
    position: [-4.9658, 7.4058, 1.5086]
    normal: [-0.0874, 0.9903, 0.1076]
    stamp: 4553.9
    reprojection_error_px: 0.122
