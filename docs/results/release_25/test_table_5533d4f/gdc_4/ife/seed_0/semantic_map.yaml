format_version: 1
frame_id: map
placards:
- id: placard_0
  text: 4.414A
  text_confidence: 1.0
  position: [-20.6756, -6.499, 1.5001]
  normal: [0.0001, 1.0, 0.0]
  orientation: [2.0e-05, 0.707107, 0.707107, 2.0e-05]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2565.4
  last_seen: 2565.4
  observations:
  - text: 4.414A
    confidence: 0.88
    position: [-20.6756, -6.499, 1.5001]
    normal: [0.0001, 1.0, 0.0]
    stamp: 2565.4
    reprojection_error_px: 0.226
- id: placard_1
  text: 4.414A
  text_confidence: 1.0
  position: [-21.2755, -11.901, 1.5001]
  normal: [0.0005, -1.0, 0.0]
  orientation: [0.707107, 0.000164, 0.000164, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2959.8
  last_seen: 2959.8
  observations:
  - text: 4.414A
    confidence: 0.88
    position: [-21.2755, -11.901, 1.5001]
    normal: [0.0005, -1.0, 0.0]
    stamp: 2959.8
    reprojection_error_px: 0.222
- id: placard_2
  text: 4.414B
  text_confidence: 1.0
  position: [-31.499, -10.7745, 1.5001]
  normal: [1.0, -0.0004, 0.0]
  orientation: [0.500091, 0.499909, 0.499909, 0.500091]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3129.7
  last_seen: 3129.7
  observations:
  - text: 4.414B
    confidence: 0.9
    position: [-31.499, -10.7745, 1.5001]
    normal: [1.0, -0.0004, 0.0]
    stamp: 3129.7
    reprojection_error_px: 0.192
- id: placard_3
  text: 4.414B
  text_confidence: 1.0
  position: [-39.3255, -12.901, 1.4997]
  normal: [0.0003, -1.0, 0.0]
  orientation: [0.707107, 9.7e-05, 9.7e-05, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4396.7
  last_seen: 4396.7
  observations:
  - text: 4.414B
    confidence: 0.79
    position: [-39.3255, -12.901, 1.4997]
    normal: [0.0003, -1.0, 0.0]
    stamp: 4396.7
    reprojection_error_px: 0.639
- id: placard_4
  text: 4.516A
  text_confidence: 1.0
  position: [-33.501, -1.7245, 1.5001]
  normal: [-1.0, -0.0005, 0.0]
  orientation: [0.500123, -0.499877, -0.499877, 0.500123]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5205.4
  last_seen: 5205.4
  observations:
  - text: 4.516A
    confidence: 0.9
    position: [-33.501, -1.7245, 1.5001]
    normal: [-1.0, -0.0005, 0.0]
    stamp: 5205.4
    reprojection_error_px: 0.212
- id: placard_5
  text: 4.414B
  text_confidence: 1.0
  position: [-39.4255, -7.299, 1.5001]
  normal: [0.0001, 1.0, 0.0]
  orientation: [4.0e-05, 0.707107, 0.707107, 4.0e-05]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5324.9
  last_seen: 5324.9
  observations:
  - text: 4.414B
    confidence: 0.88
    position: [-39.4255, -7.299, 1.5001]
    normal: [0.0001, 1.0, 0.0]
    stamp: 5324.9
    reprojection_error_px: 0.2
- id: placard_6
  text: 4.516B
  text_confidence: 1.0
  position: [-39.1245, -5.801, 1.5001]
  normal: [-0.0009, -1.0, 0.0]
  orientation: [0.707107, -0.00033, -0.00033, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5347.3
  last_seen: 5347.3
  observations:
  - text: 4.516B
    confidence: 0.9
    position: [-39.1245, -5.801, 1.5001]
    normal: [-0.0009, -1.0, 0.0]
    stamp: 5347.3
    reprojection_error_px: 0.24
- id: placard_7
  text: '4.440'
  text_confidence: 1.0
  position: [-55.2255, -15.049, 1.5001]
  normal: [-0.0003, 1.0, 0.0]
  orientation: [-0.000118, 0.707107, 0.707107, -0.000118]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6287.4
  last_seen: 6287.4
  observations:
  - text: '4.440'
    confidence: 0.96
    position: [-55.2255, -15.049, 1.5001]
    normal: [-0.0003, 1.0, 0.0]
    stamp: 6287.4
    reprojection_error_px: 0.215
- id: placard_8
  text: '4.500'
  text_confidence: 1.0
  position: [-6.099, -4.1746, 1.5001]
  normal: [1.0, -0.0006, 0.0]
  orientation: [0.500159, 0.499841, 0.499841, 0.500159]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 7821.3
  last_seen: 7821.3
  observations:
  - text: '4.500'
    confidence: 0.96
    position: [-6.099, -4.1746, 1.5001]
    normal: [1.0, -0.0006, 0.0]
    stamp: 7821.3
    reprojection_error_px: 0.208
- id: placard_9
  text: '4.100'
  text_confidence: 1.0
  position: [3.8255, 0.749, 1.5001]
  normal: [-0.0005, -1.0, 0.0]
  orientation: [0.707107, -0.000161, -0.000161, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 8329.9
  last_seen: 8329.9
  observations:
  - text: '4.100'
    confidence: 0.96
    position: [3.8255, 0.749, 1.5001]
    normal: [-0.0005, -1.0, 0.0]
    stamp: 8329.9
    reprojection_error_px: 0.2
- id: placard_10
  text: '4.600'
  text_confidence: 1.0
  position: [4.0755, 17.599, 1.5]
  normal: [-0.0002, -1.0, 0.0]
  orientation: [0.707107, -6.3e-05, -6.3e-05, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 8488.4
  last_seen: 8488.4
  observations:
  - text: '4.600'
    confidence: 0.96
    position: [4.0755, 17.599, 1.5]
    normal: [-0.0002, -1.0, 0.0]
    stamp: 8488.4
    reprojection_error_px: 0.219
- id: placard_11
  text: '4.828'
  text_confidence: 1.0
  position: [-22.8245, 31.599, 1.5001]
  normal: [0.0005, -1.0, 0.0]
  orientation: [0.707107, 0.00016, 0.00016, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 10302.3
  last_seen: 10302.3
  observations:
  - text: '4.828'
    confidence: 0.96
    position: [-22.8245, 31.599, 1.5001]
    normal: [0.0005, -1.0, 0.0]
    stamp: 10302.3
    reprojection_error_px: 0.205
- id: placard_12
  text: 4.710A
  text_confidence: 1.0
  position: [11.2745, 30.151, 1.5001]
  normal: [0.0005, 1.0, 0.0]
  orientation: [0.000175, 0.707107, 0.707107, 0.000175]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 11764.7
  last_seen: 11764.7
  observations:
  - text: 4.710A
    confidence: 0.9
    position: [11.2745, 30.151, 1.5001]
    normal: [0.0005, 1.0, 0.0]
    stamp: 11764.7
    reprojection_error_px: 0.174
- id: placard_13
  text: 4.710A
  text_confidence: 1.0
  position: [10.7245, 24.399, 1.5001]
  normal: [-0.0007, -1.0, 0.0]
  orientation: [0.707107, -0.00023, -0.00023, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 12394.8
  last_seen: 12394.8
  observations:
  - text: 4.710A
    confidence: 0.89
    position: [10.7245, 24.399, 1.5001]
    normal: [-0.0007, -1.0, 0.0]
    stamp: 12394.8
    reprojection_error_px: 0.219
