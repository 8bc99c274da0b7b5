format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '3.422'
  text_confidence: 1.0
  position: [16.7263, 15.9688, 1.5064]
  normal: [-0.0109, -0.9922, 0.1243]
  orientation: [0.661701, -0.003642, -0.004126, 0.749747]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 16.1
  last_seen: 16.1
  observations:
  - text: '3.422'
    confidence: 0.96
    position: [16.7263, 15.9688, 1.5064]
    normal: [-0.0109, -0.9922, 0.1243]
    stamp: 16.1
    reprojection_error_px: 0.215
- id: placard_1
  text: 3.414B
  text_confidence: 1.0
  position: [24.1735, 14.6314, 1.5062]
  normal: [0.0143, 0.9922, 0.1239]
  orientation: [0.004778, 0.661836, 0.749614, 0.005411]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 86.0
  last_seen: 86.0
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [24.1735, 14.6314, 1.5062]
    normal: [0.0143, 0.9922, 0.1239]
    stamp: 86.0
    reprojection_error_px: 0.214
- id: placard_2
  text: '3.428'
  text_confidence: 1.0
  position: [28.1728, 14.6316, 1.5063]
  normal: [0.0129, 0.9932, 0.116]
  orientation: [0.004305, 0.664803, 0.746991, 0.004837]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 133.3
  last_seen: 133.3
  observations:
  - text: '3.428'
    confidence: 0.96
    position: [28.1728, 14.6316, 1.5063]
    normal: [0.0129, 0.9932, 0.116]
    stamp: 133.3
    reprojection_error_px: 0.404
- id: placard_3
  text: '3.432'
  text_confidence: 1.0
  position: [32.1276, 15.9703, 1.5069]
  normal: [-0.0306, -0.9921, 0.1215]
  orientation: [0.662669, -0.01021, -0.011536, 0.748754]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 148.8
  last_seen: 148.8
  observations:
  - text: '3.432'
    confidence: 0.96
    position: [32.1276, 15.9703, 1.5069]
    normal: [-0.0306, -0.9921, 0.1215]
    stamp: 148.8
    reprojection_error_px: 0.212
- id: placard_4
  text: '3.430'
  text_confidence: 1.0
  position: [29.4719, 15.9717, 1.5073]
  normal: [0.0301, -0.9926, 0.1174]
  orientation: [0.664239, 0.010084, 0.011346, 0.747366]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 251.9
  last_seen: 251.9
  observations:
  - text: '3.430'
    confidence: 0.95
    position: [29.4719, 15.9717, 1.5073]
    normal: [0.0301, -0.9926, 0.1174]
    stamp: 251.9
    reprojection_error_px: 0.2
- id: placard_5
  text: '3.426'
  text_confidence: 1.0
  position: [25.4725, 14.6248, 1.5084]
  normal: [0.0178, 0.9936, 0.1117]
  orientation: [0.005977, 0.666412, 0.74553, 0.006687]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 368.9
  last_seen: 368.9
  observations:
  - text: '3.426'
    confidence: 0.96
    position: [25.4725, 14.6248, 1.5084]
    normal: [0.0178, 0.9936, 0.1117]
    stamp: 368.9
    reprojection_error_px: 0.199
- id: placard_6
  text: 3.414B
  text_confidence: 1.0
  position: [25.5764, 8.8193, 1.5066]
  normal: [-0.0108, -0.9921, 0.1251]
  orientation: [0.661387, -0.003613, -0.004097, 0.750025]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 440.5
  last_seen: 440.5
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [25.5764, 8.8193, 1.5066]
    normal: [-0.0108, -0.9921, 0.1251]
    stamp: 440.5
    reprojection_error_px: 0.216
- id: placard_7
  text: 3.516B
  text_confidence: 1.0
  position: [25.6749, 7.1194, 1.5063]
  normal: [0.0037, -0.9939, 0.1102]
  orientation: [0.667022, 0.001227, 0.001371, 0.745036]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 487.4
  last_seen: 487.4
  observations:
  - text: 3.516B
    confidence: 0.91
    position: [25.6749, 7.1194, 1.5063]
    normal: [0.0037, -0.9939, 0.1102]
    stamp: 487.4
    reprojection_error_px: 0.304
- id: placard_8
  text: '3.512'
  text_confidence: 1.0
  position: [14.1737, 7.4313, 1.5063]
  normal: [0.0126, 0.992, 0.1258]
  orientation: [0.00419, 0.66113, 0.750245, 0.004755]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 560.3
  last_seen: 560.3
  observations:
  - text: '3.512'
    confidence: 0.96
    position: [14.1737, 7.4313, 1.5063]
    normal: [0.0126, 0.992, 0.1258]
    stamp: 560.3
    reprojection_error_px: 0.212
- id: placard_9
  text: '3.510'
  text_confidence: 1.0
  position: [9.1263, 7.432, 1.5063]
  normal: [-0.0108, 0.9918, 0.1275]
  orientation: [-0.003591, 0.660485, 0.75082, -0.004083]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 577.7
  last_seen: 577.7
  observations:
  - text: '3.510'
    confidence: 0.96
    position: [9.1263, 7.432, 1.5063]
    normal: [-0.0108, 0.9918, 0.1275]
    stamp: 577.7
    reprojection_error_px: 0.228
- id: placard_10
  text: '3.508'
  text_confidence: 1.0
  position: [6.5236, 7.4306, 1.5066]
  normal: [0.0131, 0.9919, 0.1266]
  orientation: [0.004349, 0.660808, 0.750526, 0.004939]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 590.3
  last_seen: 590.3
  observations:
  - text: '3.508'
    confidence: 0.96
    position: [6.5236, 7.4306, 1.5066]
    normal: [0.0131, 0.9919, 0.1266]
    stamp: 590.3
    reprojection_error_px: 0.233
- id: placard_11
  text: 3.414A
  text_confidence: 1.0
  position: [6.7744, 8.8189, 1.5065]
  normal: [0.0175, -0.9922, 0.1235]
  orientation: [0.661995, 0.005827, 0.006597, 0.749456]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 663.2
  last_seen: 663.2
  observations:
  - text: 3.414A
    confidence: 0.89
    position: [6.7744, 8.8189, 1.5065]
    normal: [0.0175, -0.9922, 0.1235]
    stamp: 663.2
    reprojection_error_px: 0.22
- id: placard_12
  text: '3.412'
  text_confidence: 1.0
  position: [4.3745, 14.6273, 1.5077]
  normal: [-0.0077, 0.9936, 0.1126]
  orientation: [-0.002571, 0.666096, 0.745856, -0.002879]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 827.4
  last_seen: 827.4
  observations:
  - text: '3.412'
    confidence: 0.95
    position: [4.3745, 14.6273, 1.5077]
    normal: [-0.0077, 0.9936, 0.1126]
    stamp: 827.4
    reprojection_error_px: 0.205
- id: placard_13
  text: '3.416'
  text_confidence: 1.0
  position: [6.5257, 15.9696, 1.5067]
  normal: [-0.0186, -0.9921, 0.1243]
  orientation: [0.66168, -0.006196, -0.007021, 0.749728]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 839.3
  last_seen: 839.3
  observations:
  - text: '3.416'
    confidence: 0.96
    position: [6.5257, 15.9696, 1.5067]
    normal: [-0.0186, -0.9921, 0.1243]
    stamp: 839.3
    reprojection_error_px: 0.23
- id: placard_14
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3265, 15.9704, 1.5069]
  normal: [0.0277, -0.9922, 0.1219]
  orientation: [0.662533, 0.00926, 0.010467, 0.748902]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 948.6
  last_seen: 948.6
  observations:
  - text: '3.404'
    confidence: 0.96
    position: [-6.3265, 15.9704, 1.5069]
    normal: [0.0277, -0.9922, 0.1219]
    stamp: 948.6
    reprojection_error_px: 0.208
- id: placard_15
  text: '3.502'
  text_confidence: 1.0
  position: [-4.9759, 7.4306, 1.5061]
  normal: [0.0108, 0.9928, 0.1195]
  orientation: [0.003603, 0.663522, 0.748137, 0.004062]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1026.4
  last_seen: 1026.4
  observations:
  - text: '3.502'
    confidence: 0.95
    position: [-4.9759, 7.4306, 1.5061]
    normal: [0.0108, 0.9928, 0.1195]
    stamp: 1026.4
    reprojection_error_px: 0.24
- id: placard_16
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7763, 15.9689, 1.5064]
  normal: [0.01, -0.9925, 0.1221]
  orientation: [0.66254, 0.003354, 0.003791, 0.74901]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1160.5
  last_seen: 1160.5
  observations:
  - text: '3.402'
    confidence: 0.96
    position: [-8.7763, 15.9689, 1.5064]
    normal: [0.01, -0.9925, 0.1221]
    stamp: 1160.5
    reprojection_error_px: 0.224
- id: placard_17
  text: 3.414A
  text_confidence: 1.0
  position: [7.6776, 14.6289, 1.5071]
  normal: [-0.0282, 0.9925, 0.1191]
  orientation: [-0.009432, 0.663613, 0.747941, -0.01063]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1255.5
  last_seen: 1255.5
  observations:
  - text: 3.414A
    confidence: 0.9
    position: [7.6776, 14.6289, 1.5071]
    normal: [-0.0282, 0.9925, 0.1191]
    stamp: 1255.5
    reprojection_error_px: 0.213
- id: placard_18
  text: 3.414A
  text_confidence: 1.0
  position: [12.7802, 13.2741, 1.5063]
  normal: [0.9917, 0.0053, 0.1284]
  orientation: [0.465547, 0.468035, 0.532549, 0.529717]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1337.1
  last_seen: 1337.1
  observations:
  - text: 3.414A
    confidence: 0.89
    position: [12.7802, 13.2741, 1.5063]
    normal: [0.9917, 0.0053, 0.1284]
    stamp: 1337.1
    reprojection_error_px: 0.236
- id: placard_19
  text: '3.418'
  text_confidence: 1.0
  position: [8.9758, 15.9684, 1.5063]
  normal: [-0.0009, -0.9921, 0.1256]
  orientation: [0.661226, -0.000314, -0.000357, 0.750186]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1373.6
  last_seen: 1373.6
  observations:
  - text: '3.418'
    confidence: 0.95
    position: [8.9758, 15.9684, 1.5063]
    normal: [-0.0009, -0.9921, 0.1256]
    stamp: 1373.6
    reprojection_error_px: 0.22
- id: placard_20
  text: 3.436A
  text_confidence: 1.0
  position: [34.7761, 14.8704, 1.508]
  normal: [0.9929, 0.0425, 0.1111]
  orientation: [0.461218, 0.481391, 0.538195, 0.515641]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1842.6
  last_seen: 1842.6
  observations:
  - text: 3.436A
    confidence: 0.9
    position: [34.7761, 14.8704, 1.508]
    normal: [0.9929, 0.0425, 0.1111]
    stamp: 1842.6
    reprojection_error_px: 0.195
- id: placard_21
  text: 3.516A
  text_confidence: 1.0
  position: [19.4308, 3.6745, 1.5061]
  normal: [0.9915, -0.0029, 0.13]
  orientation: [0.467051, 0.465667, 0.530727, 0.532304]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1975.2
  last_seen: 1975.2
  observations:
  - text: 3.516A
    confidence: 0.91
    position: [19.4308, 3.6745, 1.5061]
    normal: [0.9915, -0.0029, 0.13]
    stamp: 1975.2
    reprojection_error_px: 0.201
