format_version: 1
frame_id: map
placards:
- id: placard_0
  text: 4.414A
  text_confidence: 1.0
  position: [-20.6755, -6.499, 1.5]
  normal: [-0.0011, 1.0, 0.0]
  orientation: [-0.000398, 0.707107, 0.707107, -0.000398]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 853.7
  last_seen: 853.7
  observations:
  - text: 4.414A
    confidence: 0.89
    position: [-20.6755, -6.499, 1.5]
    normal: [-0.0011, 1.0, 0.0]
    stamp: 853.7
    reprojection_error_px: 0.199
- id: placard_1
  text: '4.500'
  text_confidence: 1.0
  position: [-6.099, -4.1745, 1.5001]
  normal: [1.0, -0.0007, 0.0]
  orientation: [0.500186, 0.499814, 0.499814, 0.500186]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1245.6
  last_seen: 1245.6
  observations:
  - text: '4.500'
    confidence: 0.96
    position: [-6.099, -4.1745, 1.5001]
    normal: [1.0, -0.0007, 0.0]
    stamp: 1245.6
    reprojection_error_px: 0.2
- id: placard_2
  text: '4.100'
  text_confidence: 1.0
  position: [3.8254, 0.749, 1.4996]
  normal: [-0.001, -1.0, 0.0]
  orientation: [0.707107, -0.000341, -0.000341, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1341.7
  last_seen: 1341.7
  observations:
  - text: '4.100'
    confidence: 0.96
    position: [3.8254, 0.749, 1.4996]
    normal: [-0.001, -1.0, 0.0]
    stamp: 1341.7
    reprojection_error_px: 0.256
- id: placard_3
  text: '4.600'
  text_confidence: 1.0
  position: [4.0755, 17.599, 1.5]
  normal: [0.0011, -1.0, 0.0]
  orientation: [0.707107, 0.000379, 0.000379, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1620.5
  last_seen: 1620.5
  observations:
  - text: '4.600'
    confidence: 0.93
    position: [4.0755, 17.599, 1.5]
    normal: [0.0011, -1.0, 0.0]
    stamp: 1620.5
    reprojection_error_px: 0.199
- id: placard_4
  text: 4.710A
  text_confidence: 1.0
  position: [10.7245, 24.399, 1.4999]
  normal: [0.0001, -1.0, 0.0]
  orientation: [0.707107, 2.3e-05, 2.3e-05, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1721.5
  last_seen: 1721.5
  observations:
  - text: 4.710A
    confidence: 0.92
    position: [10.7245, 24.399, 1.4999]
    normal: [0.0001, -1.0, 0.0]
    stamp: 1721.5
    reprojection_error_px: 0.317
- id: placard_5
  text: 4.710A
  text_confidence: 1.0
  position: [11.2745, 30.151, 1.5001]
  normal: [0.0001, 1.0, 0.0]
  orientation: [3.6e-05, 0.707107, 0.707107, 3.6e-05]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2107.6
  last_seen: 2107.6
  observations:
  - text: 4.710A
    confidence: 0.74
    position: [11.2745, 30.151, 1.5001]
    normal: [0.0001, 1.0, 0.0]
    stamp: 2107.6
    reprojection_error_px: 0.229
- id: placard_6
  text: '4.828'
  text_confidence: 1.0
  position: [-22.8245, 31.599, 1.5001]
  normal: [0.0006, -1.0, 0.0]
  orientation: [0.707107, 0.000205, 0.000205, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3175.1
  last_seen: 3175.1
  observations:
  - text: '4.828'
    confidence: 0.96
    position: [-22.8245, 31.599, 1.5001]
    normal: [0.0006, -1.0, 0.0]
    stamp: 3175.1
    reprojection_error_px: 0.166
- id: placard_7
  text: 4.414A
  text_confidence: 1.0
  position: [-21.2754, -11.901, 1.5001]
  normal: [-0.0012, -1.0, 0.0]
  orientation: [0.707107, -0.000418, -0.000418, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 7449.7
  last_seen: 7449.7
  observations:
  - text: 4.414A
    confidence: 0.88
    position: [-21.2754, -11.901, 1.5001]
    normal: [-0.0012, -1.0, 0.0]
    stamp: 7449.7
    reprojection_error_px: 0.233
- id: placard_8
  text: 4.414B
  text_confidence: 1.0
  position: [-31.499, -10.7746, 1.5001]
  normal: [1.0, 0.0005, 0.0]
  orientation: [0.499882, 0.500118, 0.500118, 0.499882]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 7659.5
  last_seen: 7659.5
  observations:
  - text: 4.414B
    confidence: 0.9
    position: [-31.499, -10.7746, 1.5001]
    normal: [1.0, 0.0005, 0.0]
    stamp: 7659.5
    reprojection_error_px: 0.209
- id: placard_9
  text: 4.414B
  text_confidence: 1.0
  position: [-39.3255, -12.901, 1.5]
  normal: [0.0007, -1.0, 0.0]
  orientation: [0.707107, 0.000258, 0.000258, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 8161.7
  last_seen: 8161.7
  observations:
  - text: 4.414B
    confidence: 0.92
    position: [-39.3255, -12.901, 1.5]
    normal: [0.0007, -1.0, 0.0]
    stamp: 8161.7
    reprojection_error_px: 0.215
- id: placard_10
  text: 4.516B
  text_confidence: 1.0
  position: [-39.1245, -5.801, 1.4995]
  normal: [0.0012, -1.0, 0.0]
  orientation: [0.707107, 0.000419, 0.000419, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 8329.3
  last_seen: 8329.3
  observations:
  - text: 4.516B
    confidence: 0.91
    position: [-39.1245, -5.801, 1.4995]
    normal: [0.0012, -1.0, 0.0]
    stamp: 8329.3
    reprojection_error_px: 1.04
- id: placard_11
  text: 4.516A
  text_confidence: 1.0
  position: [-33.501, -1.7244, 1.5001]
  normal: [-1.0, -0.0009, 0.0]
  orientation: [0.500214, -0.499786, -0.499786, 0.500214]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 8513.6
  last_seen: 8513.6
  observations:
  - text: 4.516A
    confidence: 0.9
    position: [-33.501, -1.7244, 1.5001]
    normal: [-1.0, -0.0009, 0.0]
    stamp: 8513.6
    reprojection_error_px: 0.213
- id: placard_12
  text: 4.414B
  text_confidence: 1.0
  position: [-39.4254, -7.2989, 1.5001]
  normal: [0.0009, 1.0, 0.0]
  orientation: [0.000315, 0.707107, 0.707107, 0.000315]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 8687.8
  last_seen: 8687.8
  observations:
  - text: 4.414B
    confidence: 0.85
    position: [-39.4254, -7.2989, 1.5001]
    normal: [0.0009, 1.0, 0.0]
    stamp: 8687.8
    reprojection_error_px: 0.23
- id: placard_13
  text: '4.440'
  text_confidence: 1.0
  position: [-55.2255, -15.049, 1.5001]
  normal: [0.0003, 1.0, 0.0]
  orientation: [0.000107, 0.707107, 0.707107, 0.000107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 9761.1
  last_seen: 9761.1
  observations:
  - text: '4.440'
    confidence: 0.95
    position: [-55.2255, -15.049, 1.5001]
    normal: [0.0003, 1.0, 0.0]
    stamp: 9761.1
    reprojection_error_px: 0.207
