format_version: 1
frame_id: map
placards:
- id: placard_0
  text: 4.414A
  text_confidence: 1.0
  position: [-21.2755, -11.8821, 1.5057]
  normal: [0.0051, -0.9952, 0.0973]
  orientation: [0.671826, 0.001706, 0.001881, 0.740705]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 939.1
  last_seen: 939.1
  observations:
  - text: 4.414A
    confidence: 0.78
    position: [-21.2755, -11.8821, 1.5057]
    normal: [0.0051, -0.9952, 0.0973]
    stamp: 939.1
    reprojection_error_px: 0.779
- id: placard_1
  text: 4.414A
  text_confidence: 1.0
  position: [-20.6728, -6.4952, 1.499]
  normal: [0.0198, 0.9831, 0.1822]
  orientation: [0.006431, 0.639428, 0.768786, 0.007732]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1016.5
  last_seen: 1016.5
  observations:
  - text: 4.414A
    confidence: 0.84
    position: [-20.6728, -6.4952, 1.499]
    normal: [0.0198, 0.9831, 0.1822]
    stamp: 1016.5
    reprojection_error_px: 0.328
- id: placard_2
  text: '4.500'
  text_confidence: 1.0
  position: [-6.1196, -4.1739, 1.5063]
  normal: [0.9911, -0.0105, 0.1325]
  orientation: [0.468162, 0.463238, 0.529267, 0.534894]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1667.3
  last_seen: 1667.3
  observations:
  - text: '4.500'
    confidence: 0.96
    position: [-6.1196, -4.1739, 1.5063]
    normal: [0.9911, -0.0105, 0.1325]
    stamp: 1667.3
    reprojection_error_px: 0.2
- id: placard_3
  text: '4.100'
  text_confidence: 1.0
  position: [3.8239, 0.7708, 1.5066]
  normal: [0.0282, -0.9927, 0.1176]
  orientation: [0.664143, 0.009447, 0.010633, 0.74747]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1713.3
  last_seen: 1713.3
  observations:
  - text: '4.100'
    confidence: 0.96
    position: [3.8239, 0.7708, 1.5066]
    normal: [0.0282, -0.9927, 0.1176]
    stamp: 1713.3
    reprojection_error_px: 0.182
- id: placard_4
  text: '4.600'
  text_confidence: 1.0
  position: [4.0761, 17.6196, 1.5063]
  normal: [-0.0112, -0.9912, 0.1317]
  orientation: [0.658908, -0.003707, -0.004232, 0.752203]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2037.2
  last_seen: 2037.2
  observations:
  - text: '4.600'
    confidence: 0.96
    position: [4.0761, 17.6196, 1.5063]
    normal: [-0.0112, -0.9912, 0.1317]
    stamp: 2037.2
    reprojection_error_px: 0.2
- id: placard_5
  text: 4.710A
  text_confidence: 1.0
  position: [10.7242, 24.4187, 1.5063]
  normal: [0.0055, -0.9922, 0.1243]
  orientation: [0.661693, 0.001839, 0.002084, 0.74977]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2104.5
  last_seen: 2104.5
  observations:
  - text: 4.710A
    confidence: 0.91
    position: [10.7242, 24.4187, 1.5063]
    normal: [0.0055, -0.9922, 0.1243]
    stamp: 2104.5
    reprojection_error_px: 0.24
- id: placard_6
  text: 4.710A
  text_confidence: 1.0
  position: [11.2735, 30.131, 1.5065]
  normal: [0.0169, 0.9923, 0.1228]
  orientation: [0.005638, 0.662255, 0.74923, 0.006378]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2429.6
  last_seen: 2429.6
  observations:
  - text: 4.710A
    confidence: 0.81
    position: [11.2735, 30.131, 1.5065]
    normal: [0.0169, 0.9923, 0.1228]
    stamp: 2429.6
    reprojection_error_px: 0.211
- id: placard_7
  text: '4.828'
  text_confidence: 1.0
  position: [-22.8358, 31.6372, 1.5107]
  normal: [0.0648, -0.9945, 0.0828]
  orientation: [0.67686, 0.022024, 0.023928, 0.735393]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5876.7
  last_seen: 5876.7
  observations:
  - text: '4.828'
    confidence: 0.96
    position: [-22.8358, 31.6372, 1.5107]
    normal: [0.0648, -0.9945, 0.0828]
    stamp: 5876.7
    reprojection_error_px: 0.126
- id: placard_8
  text: 4.414B
  text_confidence: 1.0
  position: [-31.5212, -10.7728, 1.5068]
  normal: [0.9921, -0.0218, 0.1239]
  orientation: [0.473105, 0.462846, 0.524227, 0.535846]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 9624.2
  last_seen: 9624.2
  observations:
  - text: 4.414B
    confidence: 0.89
    position: [-31.5212, -10.7728, 1.5068]
    normal: [0.9921, -0.0218, 0.1239]
    stamp: 9624.2
    reprojection_error_px: 0.205
- id: placard_9
  text: 4.516A
  text_confidence: 1.0
  position: [-33.4806, -1.7236, 1.5066]
  normal: [-0.9926, -0.0127, 0.1211]
  orientation: [0.471736, -0.465752, -0.526015, 0.532774]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 10365.8
  last_seen: 10365.8
  observations:
  - text: 4.516A
    confidence: 0.91
    position: [-33.4806, -1.7236, 1.5066]
    normal: [-0.9926, -0.0127, 0.1211]
    stamp: 10365.8
    reprojection_error_px: 0.208
- id: placard_10
  text: 1.414B
  text_confidence: 1.0
  position: [-39.4323, -7.408, 1.5333]
  normal: [0.2713, 0.9271, -0.2587]
  orientation: [0.112526, 0.7853, 0.602648, 0.086354]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 10503.3
  last_seen: 10503.3
  observations:
  - text: 1.414B
    confidence: 0.63
    position: [-39.4323, -7.408, 1.5333]
    normal: [0.2713, 0.9271, -0.2587]
    stamp: 10503.3
    reprojection_error_px: 0.415
- id: placard_11
  text: 4.414B
  text_confidence: 1.0
  position: [-39.3255, -12.8812, 1.5063]
  normal: [0.0056, -0.9916, 0.1293]
  orientation: [0.659819, 0.001863, 0.002121, 0.751419]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 11459.4
  last_seen: 11459.4
  observations:
  - text: 4.414B
    confidence: 0.9
    position: [-39.3255, -12.8812, 1.5063]
    normal: [0.0056, -0.9916, 0.1293]
    stamp: 11459.4
    reprojection_error_px: 0.248
- id: placard_12
  text: 4.516B
  text_confidence: 1.0
  position: [-39.1231, -5.782, 1.5061]
  normal: [-0.0151, -0.9926, 0.1206]
  orientation: [0.663066, -0.00503, -0.005679, 0.748522]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 12081.0
  last_seen: 12081.0
  observations:
  - text: 4.516B
    confidence: 0.92
    position: [-39.1231, -5.782, 1.5061]
    normal: [-0.0151, -0.9926, 0.1206]
    stamp: 12081.0
    reprojection_error_px: 0.226
- id: placard_13
  text: '4.440'
  text_confidence: 1.0
  position: [-55.2193, -15.0759, 1.5093]
  normal: [-0.0505, 0.9941, 0.0965]
  orientation: [-0.017068, 0.671919, 0.740189, -0.018802]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 13797.9
  last_seen: 13797.9
  observations:
  - text: '4.440'
    confidence: 0.95
    position: [-55.2193, -15.0759, 1.5093]
    normal: [-0.0505, 0.9941, 0.0965]
    stamp: 13797.9
    reprojection_error_px: 0.212
