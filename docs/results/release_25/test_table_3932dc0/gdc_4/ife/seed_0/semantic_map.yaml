format_version: 1
frame_id: map
placards:
- id: placard_0
  text: 4.414A
  text_confidence: 0.0
  position: [-21.2754, -11.901, 1.5001]
  normal: [0.0002, -1.0, 0.0]
  orientation: [0.707107, 6.4e-05, 6.4e-05, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 815.2
  last_seen: 815.2
  observations:
  - text: 4.414A
    confidence: 0.0
    position: [-21.2754, -11.901, 1.5001]
    normal: [0.0002, -1.0, 0.0]
    stamp: 815.2
    reprojection_error_px: 0.244
- id: placard_1
  text: 4.414B
  text_confidence: 1.0
  position: [-31.499, -10.7744, 1.5]
  normal: [1.0, -0.0, 0.0]
  orientation: [0.500007, 0.499993, 0.499993, 0.500007]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1219.0
  last_seen: 1219.0
  observations:
  - text: 4.414B
    confidence: 0.92
    position: [-31.499, -10.7744, 1.5]
    normal: [1.0, -0.0, 0.0]
    stamp: 1219.0
    reprojection_error_px: 0.208
- id: placard_2
  text: 4.414B
  text_confidence: 1.0
  position: [-39.3255, -12.901, 1.5001]
  normal: [-0.0005, -1.0, 0.0]
  orientation: [0.707107, -0.000177, -0.000177, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1693.0
  last_seen: 1693.0
  observations:
  - text: 4.414B
    confidence: 0.89
    position: [-39.3255, -12.901, 1.5001]
    normal: [-0.0005, -1.0, 0.0]
    stamp: 1693.0
    reprojection_error_px: 0.221
- id: placard_3
  text: '4.440'
  text_confidence: 1.0
  position: [-55.2255, -15.049, 1.5001]
  normal: [-0.0004, 1.0, 0.0]
  orientation: [-0.000155, 0.707107, 0.707107, -0.000155]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2765.9
  last_seen: 2765.9
  observations:
  - text: '4.440'
    confidence: 0.95
    position: [-55.2255, -15.049, 1.5001]
    normal: [-0.0004, 1.0, 0.0]
    stamp: 2765.9
    reprojection_error_px: 0.202
- id: placard_4
  text: 4.414B
  text_confidence: 1.0
  position: [-39.4255, -7.299, 1.5001]
  normal: [-0.0001, 1.0, 0.0]
  orientation: [-4.5e-05, 0.707107, 0.707107, -4.5e-05]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3194.0
  last_seen: 3194.0
  observations:
  - text: 4.414B
    confidence: 0.9
    position: [-39.4255, -7.299, 1.5001]
    normal: [-0.0001, 1.0, 0.0]
    stamp: 3194.0
    reprojection_error_px: 0.243
- id: placard_5
  text: 4.516B
  text_confidence: 1.0
  position: [-39.1245, -5.801, 1.5001]
  normal: [0.0002, -1.0, 0.0]
  orientation: [0.707107, 7.2e-05, 7.2e-05, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3304.4
  last_seen: 3304.4
  observations:
  - text: 4.516B
    confidence: 0.91
    position: [-39.1245, -5.801, 1.5001]
    normal: [0.0002, -1.0, 0.0]
    stamp: 3304.4
    reprojection_error_px: 0.215
- id: placard_6
  text: 4.516A
  text_confidence: 1.0
  position: [-33.501, -1.7244, 1.5001]
  normal: [-1.0, 0.0007, 0.0]
  orientation: [-0.499826, 0.500174, 0.500174, -0.499826]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3397.9
  last_seen: 3397.9
  observations:
  - text: 4.516A
    confidence: 0.76
    position: [-33.501, -1.7244, 1.5001]
    normal: [-1.0, 0.0007, 0.0]
    stamp: 3397.9
    reprojection_error_px: 0.136
- id: placard_7
  text: 4.414A
  text_confidence: 1.0
  position: [-20.6754, -6.499, 1.5001]
  normal: [0.0004, 1.0, 0.0]
  orientation: [0.00015, 0.707107, 0.707107, 0.00015]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4261.4
  last_seen: 4261.4
  observations:
  - text: 4.414A
    confidence: 0.77
    position: [-20.6754, -6.499, 1.5001]
    normal: [0.0004, 1.0, 0.0]
    stamp: 4261.4
    reprojection_error_px: 0.167
- id: placard_8
  text: '4.500'
  text_confidence: 1.0
  position: [-6.099, -4.1745, 1.5001]
  normal: [1.0, -0.0002, 0.0]
  orientation: [0.500049, 0.499951, 0.499951, 0.500049]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4617.8
  last_seen: 4617.8
  observations:
  - text: '4.500'
    confidence: 0.96
    position: [-6.099, -4.1745, 1.5001]
    normal: [1.0, -0.0002, 0.0]
    stamp: 4617.8
    reprojection_error_px: 0.203
- id: placard_9
  text: '4.100'
  text_confidence: 1.0
  position: [3.8254, 0.749, 1.5001]
  normal: [0.0004, -1.0, 0.0]
  orientation: [0.707107, 0.00013, 0.00013, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5065.0
  last_seen: 5065.0
  observations:
  - text: '4.100'
    confidence: 0.96
    position: [3.8254, 0.749, 1.5001]
    normal: [0.0004, -1.0, 0.0]
    stamp: 5065.0
    reprojection_error_px: 0.187
- id: placard_10
  text: '4.600'
  text_confidence: 1.0
  position: [4.0755, 17.599, 1.5001]
  normal: [-0.0005, -1.0, 0.0]
  orientation: [0.707107, -0.000171, -0.000171, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5296.7
  last_seen: 5296.7
  observations:
  - text: '4.600'
    confidence: 0.96
    position: [4.0755, 17.599, 1.5001]
    normal: [-0.0005, -1.0, 0.0]
    stamp: 5296.7
    reprojection_error_px: 0.199
- id: placard_11
  text: 4.710A
  text_confidence: 1.0
  position: [10.7245, 24.399, 1.5001]
  normal: [-0.0005, -1.0, 0.0]
  orientation: [0.707107, -0.000177, -0.000177, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5410.1
  last_seen: 5410.1
  observations:
  - text: 4.710A
    confidence: 0.91
    position: [10.7245, 24.399, 1.5001]
    normal: [-0.0005, -1.0, 0.0]
    stamp: 5410.1
    reprojection_error_px: 0.263
- id: placard_12
  text: 4.710A
  text_confidence: 1.0
  position: [11.2745, 30.1509, 1.5001]
  normal: [-0.0003, 1.0, 0.0]
  orientation: [-0.0001, 0.707107, 0.707107, -0.0001]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5796.6
  last_seen: 5796.6
  observations:
  - text: 4.710A
    confidence: 0.9
    position: [11.2745, 30.1509, 1.5001]
    normal: [-0.0003, 1.0, 0.0]
    stamp: 5796.6
    reprojection_error_px: 0.226
- id: placard_13
  text: '4.828'
  text_confidence: 1.0
  position: [-22.8245, 31.599, 1.5001]
  normal: [0.0007, -1.0, 0.0]
  orientation: [0.707107, 0.000244, 0.000244, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 7059.8
  last_seen: 7059.8
  observations:
  - text: '4.828'
    confidence: 0.96
    position: [-22.8245, 31.599, 1.5001]
    normal: [0.0007, -1.0, 0.0]
    stamp: 7059.8
    reprojection_error_px: 0.213
