format_version: 1
frame_id: map
placards:
- id: placard_0
  text: 4.414A
  text_confidence: 1.0
  position: [-20.6767, -6.5193, 1.5065]
  normal: [0.0125, 0.9924, 0.1223]
  orientation: [0.004177, 0.662438, 0.74909, 0.004724]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2565.4
  last_seen: 2565.4
  observations:
  - text: 4.414A
    confidence: 0.89
    position: [-20.6767, -6.5193, 1.5065]
    normal: [0.0125, 0.9924, 0.1223]
    stamp: 2565.4
    reprojection_error_px: 0.212
- id: placard_1
  text: 4.414A
  text_confidence: 1.0
  position: [-21.2765, -11.8818, 1.5064]
  normal: [0.0205, -0.9921, 0.1238]
  orientation: [0.66185, 0.006848, 0.007756, 0.749565]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2959.8
  last_seen: 2959.8
  observations:
  - text: 4.414A
    confidence: 0.88
    position: [-21.2765, -11.8818, 1.5064]
    normal: [0.0205, -0.9921, 0.1238]
    stamp: 2959.8
    reprojection_error_px: 0.229
- id: placard_2
  text: 4.414B
  text_confidence: 1.0
  position: [-31.5298, -10.765, 1.5107]
  normal: [0.9946, -0.0594, 0.0855]
  orientation: [0.492174, 0.463674, 0.50519, 0.536241]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3129.7
  last_seen: 3129.7
  observations:
  - text: 4.414B
    confidence: 0.88
    position: [-31.5298, -10.765, 1.5107]
    normal: [0.9946, -0.0594, 0.0855]
    stamp: 3129.7
    reprojection_error_px: 0.201
- id: placard_3
  text: 4.516A
  text_confidence: 1.0
  position: [-33.4803, -1.7235, 1.5067]
  normal: [-0.9927, -0.01, 0.1205]
  orientation: [0.471267, -0.466554, -0.526595, 0.531914]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4495.0
  last_seen: 4495.0
  observations:
  - text: 4.516A
    confidence: 0.9
    position: [-33.4803, -1.7235, 1.5067]
    normal: [-0.9927, -0.01, 0.1205]
    stamp: 4495.0
    reprojection_error_px: 0.219
- id: placard_4
  text: 4.516B
  text_confidence: 1.0
  position: [-39.1254, -5.7807, 1.5066]
  normal: [0.0121, -0.9923, 0.123]
  orientation: [0.662182, 0.00405, 0.004583, 0.749318]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4603.4
  last_seen: 4603.4
  observations:
  - text: 4.516B
    confidence: 0.91
    position: [-39.1254, -5.7807, 1.5066]
    normal: [0.0121, -0.9923, 0.123]
    stamp: 4603.4
    reprojection_error_px: 0.222
- id: placard_5
  text: 1.414B
  text_confidence: 1.0
  position: [-39.4225, -7.4033, 1.5318]
  normal: [0.2371, 0.9532, -0.1875]
  orientation: [0.093677, 0.764835, 0.632652, 0.077487]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4633.5
  last_seen: 4633.5
  observations:
  - text: 1.414B
    confidence: 0.25
    position: [-39.4225, -7.4033, 1.5318]
    normal: [0.2371, 0.9532, -0.1875]
    stamp: 4633.5
    reprojection_error_px: 0.392
- id: placard_6
  text: '4.440'
  text_confidence: 1.0
  position: [-55.2192, -15.0761, 1.5094]
  normal: [-0.0513, 0.994, 0.0965]
  orientation: [-0.01732, 0.671883, 0.740209, -0.019081]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5777.9
  last_seen: 5777.9
  observations:
  - text: '4.440'
    confidence: 0.96
    position: [-55.2192, -15.0761, 1.5094]
    normal: [-0.0513, 0.994, 0.0965]
    stamp: 5777.9
    reprojection_error_px: 0.219
- id: placard_7
  text: 4.414B
  text_confidence: 1.0
  position: [-39.3265, -12.8806, 1.5066]
  normal: [0.0139, -0.9922, 0.1237]
  orientation: [0.661907, 0.004632, 0.005245, 0.749553]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6474.3
  last_seen: 6474.3
  observations:
  - text: 4.414B
    confidence: 0.88
    position: [-39.3265, -12.8806, 1.5066]
    normal: [0.0139, -0.9922, 0.1237]
    stamp: 6474.3
    reprojection_error_px: 0.222
- id: placard_8
  text: '4.500'
  text_confidence: 1.0
  position: [-6.1201, -4.176, 1.5069]
  normal: [0.9928, 0.0187, 0.1186]
  orientation: [0.464966, 0.473814, 0.533783, 0.523815]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 8036.6
  last_seen: 8036.6
  observations:
  - text: '4.500'
    confidence: 0.95
    position: [-6.1201, -4.176, 1.5069]
    normal: [0.9928, 0.0187, 0.1186]
    stamp: 8036.6
    reprojection_error_px: 0.206
- id: placard_9
  text: '4.100'
  text_confidence: 1.0
  position: [3.8257, 0.7689, 1.5061]
  normal: [-0.0022, -0.9909, 0.1346]
  orientation: [0.657808, -0.000726, -0.000831, 0.753185]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 8129.2
  last_seen: 8129.2
  observations:
  - text: '4.100'
    confidence: 0.96
    position: [3.8257, 0.7689, 1.5061]
    normal: [-0.0022, -0.9909, 0.1346]
    stamp: 8129.2
    reprojection_error_px: 0.227
- id: placard_10
  text: '4.600'
  text_confidence: 1.0
  position: [4.0757, 17.6195, 1.5063]
  normal: [-0.0007, -0.9915, 0.1298]
  orientation: [0.659604, -0.000237, -0.00027, 0.751613]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 8521.5
  last_seen: 8521.5
  observations:
  - text: '4.600'
    confidence: 0.96
    position: [4.0757, 17.6195, 1.5063]
    normal: [-0.0007, -0.9915, 0.1298]
    stamp: 8521.5
    reprojection_error_px: 0.199
- id: placard_11
  text: '4.828'
  text_confidence: 1.0
  position: [-22.8252, 31.6108, 1.504]
  normal: [0.0592, -0.988, 0.1425]
  orientation: [0.654488, 0.019603, 0.022628, 0.755479]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 10108.8
  last_seen: 10108.8
  observations:
  - text: '4.828'
    confidence: 0.95
    position: [-22.8252, 31.6108, 1.504]
    normal: [0.0592, -0.988, 0.1425]
    stamp: 10108.8
    reprojection_error_px: 0.28
- id: placard_12
  text: 4.710A
  text_confidence: 1.0
  position: [11.2837, 30.1185, 1.5106]
  normal: [-0.0592, 0.9943, 0.0886]
  orientation: [-0.020056, 0.674768, 0.737432, -0.021919]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 11846.8
  last_seen: 11846.8
  observations:
  - text: 4.710A
    confidence: 0.9
    position: [11.2837, 30.1185, 1.5106]
    normal: [-0.0592, 0.9943, 0.0886]
    stamp: 11846.8
    reprojection_error_px: 0.187
- id: placard_13
  text: 4.710A
  text_confidence: 1.0
  position: [10.7244, 24.4176, 1.506]
  normal: [0.0016, -0.9915, 0.1304]
  orientation: [0.659403, 0.000539, 0.000614, 0.75179]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 12492.1
  last_seen: 12492.1
  observations:
  - text: 4.710A
    confidence: 0.78
    position: [10.7244, 24.4176, 1.506]
    normal: [0.0016, -0.9915, 0.1304]
    stamp: 12492.1
    reprojection_error_px: 0.225
