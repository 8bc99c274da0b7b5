format_version: 1
frame_id: map
placards:
- id: placard_0
  text: 4.414A
  text_confidence: 1.0
  position: [-21.2763, -11.8803, 1.5066]
  normal: [0.0112, -0.9924, 0.1224]
  orientation: [0.662428, 0.003729, 0.004217, 0.749104]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1326.9
  last_seen: 1326.9
  observations:
  - text: 4.414A
    confidence: 0.89
    position: [-21.2763, -11.8803, 1.5066]
    normal: [0.0112, -0.9924, 0.1224]
    stamp: 1326.9
    reprojection_error_px: 0.212
- id: placard_1
  text: 4.414B
  text_confidence: 1.0
  position: [-31.5188, -10.7735, 1.5062]
  normal: [0.9915, -0.0125, 0.1298]
  orientation: [0.469345, 0.463467, 0.528108, 0.534805]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1501.3
  last_seen: 1501.3
  observations:
  - text: 4.414B
    confidence: 0.91
    position: [-31.5188, -10.7735, 1.5062]
    normal: [0.9915, -0.0125, 0.1298]
    stamp: 1501.3
    reprojection_error_px: 0.216
- id: placard_2
  text: 4.516B
  text_confidence: 1.0
  position: [-39.1256, -5.7811, 1.5063]
  normal: [0.0154, -0.992, 0.1256]
  orientation: [0.661191, 0.005137, 0.005828, 0.750177]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1760.4
  last_seen: 1760.4
  observations:
  - text: 4.516B
    confidence: 0.9
    position: [-39.1256, -5.7811, 1.5063]
    normal: [0.0154, -0.992, 0.1256]
    stamp: 1760.4
    reprojection_error_px: 0.209
- id: placard_3
  text: 1.414B
  text_confidence: 0.0
  position: [-39.4302, -7.4093, 1.5362]
  normal: [0.2526, 0.9347, -0.25]
  orientation: [0.104042, 0.783693, 0.607047, 0.080591]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1776.1
  last_seen: 1776.1
  observations:
  - text: 1.414B
    confidence: 0.0
    position: [-39.4302, -7.4093, 1.5362]
    normal: [0.2526, 0.9347, -0.25]
    stamp: 1776.1
    reprojection_error_px: 0.561
