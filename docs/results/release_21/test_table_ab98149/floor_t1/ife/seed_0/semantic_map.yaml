format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '4.505'
  text_confidence: 1.0
  position: [33.0142, 6.7097, 1.499]
  normal: [-0.1376, 0.9905, 0.0076]
  orientation: [-0.048596, 0.702728, 0.708106, -0.048968]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 339.6
  last_seen: 339.6
  observations:
  - text: '4.505'
    confidence: 0.94
    position: [33.0142, 6.7097, 1.499]
    normal: [-0.1376, 0.9905, 0.0076]
    stamp: 339.6
    reprojection_error_px: 0.187
