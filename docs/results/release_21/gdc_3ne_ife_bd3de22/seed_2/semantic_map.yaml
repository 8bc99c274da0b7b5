format_version: 1
frame_id: map
placards:
- id: placard_0
  text: 3.436A
  text_confidence: 1.0
  position: [34.7707, 14.8673, 1.5097]
  normal: [0.9932, 0.0579, 0.1006]
  orientation: [0.460202, 0.487789, 0.539572, 0.509057]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 64.5
  last_seen: 64.5
  observations:
  - text: 3.436A
    confidence: 0.9
    position: [34.7707, 14.8673, 1.5097]
    normal: [0.9932, 0.0579, 0.1006]
    stamp: 64.5
    reprojection_error_px: 0.206
- id: placard_1
  text: '3.432'
  text_confidence: 1.0
  position: [32.1251, 15.9685, 1.5064]
  normal: [0.0061, -0.9917, 0.1287]
  orientation: [0.660025, 0.002046, 0.002329, 0.751238]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 80.5
  last_seen: 80.5
  observations:
  - text: '3.432'
    confidence: 0.82
    position: [32.1251, 15.9685, 1.5064]
    normal: [0.0061, -0.9917, 0.1287]
    stamp: 80.5
    reprojection_error_px: 0.232
- id: placard_2
  text: '3.430'
  text_confidence: 1.0
  position: [29.4732, 15.9694, 1.5066]
  normal: [0.0192, -0.9913, 0.1298]
  orientation: [0.659574, 0.006374, 0.007264, 0.751577]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 120.2
  last_seen: 120.2
  observations:
  - text: '3.430'
    confidence: 0.94
    position: [29.4732, 15.9694, 1.5066]
    normal: [0.0192, -0.9913, 0.1298]
    stamp: 120.2
    reprojection_error_px: 0.258
- id: placard_3
  text: '3.428'
  text_confidence: 1.0
  position: [28.1735, 14.6316, 1.5064]
  normal: [0.0165, 0.9914, 0.1295]
  orientation: [0.005499, 0.659727, 0.751459, 0.006264]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 130.8
  last_seen: 130.8
  observations:
  - text: '3.428'
    confidence: 0.95
    position: [28.1735, 14.6316, 1.5064]
    normal: [0.0165, 0.9914, 0.1295]
    stamp: 130.8
    reprojection_error_px: 0.231
- id: placard_4
  text: '3.426'
  text_confidence: 1.0
  position: [25.4728, 14.627, 1.5083]
  normal: [0.008, 0.9936, 0.113]
  orientation: [0.002674, 0.665965, 0.745973, 0.002996]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 144.0
  last_seen: 144.0
  observations:
  - text: '3.426'
    confidence: 0.93
    position: [25.4728, 14.627, 1.5083]
    normal: [0.008, 0.9936, 0.113]
    stamp: 144.0
    reprojection_error_px: 0.278
- id: placard_5
  text: 3.414B
  text_confidence: 1.0
  position: [24.1734, 14.6301, 1.5068]
  normal: [0.0147, 0.9919, 0.1265]
  orientation: [0.004898, 0.660843, 0.750487, 0.005562]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 154.0
  last_seen: 154.0
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [24.1734, 14.6301, 1.5068]
    normal: [0.0147, 0.9919, 0.1265]
    stamp: 154.0
    reprojection_error_px: 0.228
- id: placard_6
  text: 3.436B
  text_confidence: 1.0
  position: [37.1172, 7.664, 1.5111]
  normal: [0.994, 0.0633, 0.089]
  orientation: [0.461831, 0.492169, 0.538088, 0.504919]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 353.9
  last_seen: 353.9
  observations:
  - text: 3.436B
    confidence: 0.92
    position: [37.1172, 7.664, 1.5111]
    normal: [0.994, 0.0633, 0.089]
    stamp: 353.9
    reprojection_error_px: 0.211
- id: placard_7
  text: 3.414B
  text_confidence: 1.0
  position: [25.5775, 8.8212, 1.5074]
  normal: [-0.0287, -0.9892, 0.1435]
  orientation: [0.654344, -0.009501, -0.010978, 0.756058]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 471.5
  last_seen: 471.5
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [25.5775, 8.8212, 1.5074]
    normal: [-0.0287, -0.9892, 0.1435]
    stamp: 471.5
    reprojection_error_px: 0.245
- id: placard_8
  text: 3.516B
  text_confidence: 1.0
  position: [25.6719, 7.122, 1.5072]
  normal: [0.0284, -0.9922, 0.1215]
  orientation: [0.662693, 0.009475, 0.010706, 0.748755]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 516.0
  last_seen: 516.0
  observations:
  - text: 3.516B
    confidence: 0.92
    position: [25.6719, 7.122, 1.5072]
    normal: [0.0284, -0.9922, 0.1215]
    stamp: 516.0
    reprojection_error_px: 0.21
- id: placard_9
  text: '3.512'
  text_confidence: 1.0
  position: [14.1749, 7.4305, 1.5066]
  normal: [-0.0089, 0.992, 0.1261]
  orientation: [-0.002973, 0.661003, 0.75037, -0.003375]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 560.8
  last_seen: 560.8
  observations:
  - text: '3.512'
    confidence: 0.96
    position: [14.1749, 7.4305, 1.5066]
    normal: [-0.0089, 0.992, 0.1261]
    stamp: 560.8
    reprojection_error_px: 0.223
- id: placard_10
  text: '3.510'
  text_confidence: 1.0
  position: [9.1205, 7.4246, 1.5088]
  normal: [0.0461, 0.9928, 0.1102]
  orientation: [0.015458, 0.66683, 0.744849, 0.017267]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 613.4
  last_seen: 613.4
  observations:
  - text: '3.510'
    confidence: 0.96
    position: [9.1205, 7.4246, 1.5088]
    normal: [0.0461, 0.9928, 0.1102]
    stamp: 613.4
    reprojection_error_px: 0.214
- id: placard_11
  text: '3.508'
  text_confidence: 1.0
  position: [6.5239, 7.4304, 1.5067]
  normal: [0.0088, 0.9919, 0.1265]
  orientation: [0.00293, 0.660848, 0.750507, 0.003327]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 626.2
  last_seen: 626.2
  observations:
  - text: '3.508'
    confidence: 0.96
    position: [6.5239, 7.4304, 1.5067]
    normal: [0.0088, 0.9919, 0.1265]
    stamp: 626.2
    reprojection_error_px: 0.222
- id: placard_12
  text: '3.502'
  text_confidence: 1.0
  position: [-4.9768, 7.4302, 1.5068]
  normal: [0.0144, 0.9921, 0.1242]
  orientation: [0.004793, 0.661709, 0.749726, 0.005431]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 794.1
  last_seen: 794.1
  observations:
  - text: '3.502'
    confidence: 0.94
    position: [-4.9768, 7.4302, 1.5068]
    normal: [0.0144, 0.9921, 0.1242]
    stamp: 794.1
    reprojection_error_px: 0.221
- id: placard_13
  text: 3.414A
  text_confidence: 1.0
  position: [6.7758, 8.8187, 1.5065]
  normal: [-0.0062, -0.9904, 0.1382]
  orientation: [0.656417, -0.002063, -0.002371, 0.754392]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 963.4
  last_seen: 963.4
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [6.7758, 8.8187, 1.5065]
    normal: [-0.0062, -0.9904, 0.1382]
    stamp: 963.4
    reprojection_error_px: 0.323
- id: placard_14
  text: 3.414A
  text_confidence: 1.0
  position: [12.7724, 13.2746, 1.5058]
  normal: [0.9885, -0.0073, 0.1513]
  orientation: [0.462327, 0.45893, 0.534505, 0.538462]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1137.6
  last_seen: 1137.6
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [12.7724, 13.2746, 1.5058]
    normal: [0.9885, -0.0073, 0.1513]
    stamp: 1137.6
    reprojection_error_px: 0.154
- id: placard_15
  text: 3.414B
  text_confidence: 1.0
  position: [17.9706, 13.275, 1.5065]
  normal: [-0.9911, -0.013, 0.1324]
  orientation: [0.468763, -0.462653, -0.528576, 0.535556]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1150.9
  last_seen: 1150.9
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [17.9706, 13.275, 1.5065]
    normal: [-0.9911, -0.013, 0.1324]
    stamp: 1150.9
    reprojection_error_px: 0.237
- id: placard_16
  text: '3.422'
  text_confidence: 1.0
  position: [16.7258, 15.9686, 1.5064]
  normal: [-0.0045, -0.9916, 0.1289]
  orientation: [0.659949, -0.001506, -0.001714, 0.751307]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1202.9
  last_seen: 1202.9
  observations:
  - text: '3.422'
    confidence: 0.88
    position: [16.7258, 15.9686, 1.5064]
    normal: [-0.0045, -0.9916, 0.1289]
    stamp: 1202.9
    reprojection_error_px: 0.225
- id: placard_17
  text: '3.420'
  text_confidence: 1.0
  position: [14.2733, 15.9693, 1.5066]
  normal: [0.015, -0.9913, 0.1305]
  orientation: [0.659339, 0.004973, 0.00567, 0.751808]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1215.7
  last_seen: 1215.7
  observations:
  - text: '3.420'
    confidence: 0.95
    position: [14.2733, 15.9693, 1.5066]
    normal: [0.015, -0.9913, 0.1305]
    stamp: 1215.7
    reprojection_error_px: 0.233
- id: placard_18
  text: '3.418'
  text_confidence: 1.0
  position: [8.9674, 15.98, 1.5101]
  normal: [0.059, -0.9933, 0.099]
  orientation: [0.670891, 0.01992, 0.022, 0.740962]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1273.4
  last_seen: 1273.4
  observations:
  - text: '3.418'
    confidence: 0.96
    position: [8.9674, 15.98, 1.5101]
    normal: [0.059, -0.9933, 0.099]
    stamp: 1273.4
    reprojection_error_px: 0.211
- id: placard_19
  text: '3.416'
  text_confidence: 1.0
  position: [6.5233, 15.9695, 1.5067]
  normal: [0.0123, -0.9917, 0.1277]
  orientation: [0.660408, 0.004091, 0.004652, 0.750881]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1286.4
  last_seen: 1286.4
  observations:
  - text: '3.416'
    confidence: 0.94
    position: [6.5233, 15.9695, 1.5067]
    normal: [0.0123, -0.9917, 0.1277]
    stamp: 1286.4
    reprojection_error_px: 0.227
- id: placard_20
  text: 3.414A
  text_confidence: 1.0
  position: [7.6765, 14.6311, 1.5065]
  normal: [-0.0162, 0.9913, 0.1303]
  orientation: [-0.005394, 0.659412, 0.751737, -0.006149]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1311.5
  last_seen: 1311.5
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [7.6765, 14.6311, 1.5065]
    normal: [-0.0162, 0.9913, 0.1303]
    stamp: 1311.5
    reprojection_error_px: 0.223
- id: placard_21
  text: '3.412'
  text_confidence: 1.0
  position: [4.3741, 14.6291, 1.5077]
  normal: [0.0056, 0.9933, 0.1154]
  orientation: [0.001869, 0.665072, 0.746774, 0.002099]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1366.7
  last_seen: 1366.7
  observations:
  - text: '3.412'
    confidence: 0.95
    position: [4.3741, 14.6291, 1.5077]
    normal: [0.0056, 0.9933, 0.1154]
    stamp: 1366.7
    reprojection_error_px: 0.218
- id: placard_22
  text: 3.516A
  text_confidence: 1.0
  position: [19.43, 3.675, 1.5065]
  normal: [0.9918, -0.0052, 0.1277]
  orientation: [0.468204, 0.465771, 0.529577, 0.532344]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1760.3
  last_seen: 1760.3
  observations:
  - text: 3.516A
    confidence: 0.92
    position: [19.43, 3.675, 1.5065]
    normal: [0.9918, -0.0052, 0.1277]
    stamp: 1760.3
    reprojection_error_px: 0.224
- id: placard_23
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3254, 15.9694, 1.5066]
  normal: [0.0126, -0.9915, 0.1295]
  orientation: [0.659718, 0.004203, 0.004788, 0.751486]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2152.8
  last_seen: 2152.8
  observations:
  - text: '3.404'
    confidence: 0.96
    position: [-6.3254, 15.9694, 1.5066]
    normal: [0.0126, -0.9915, 0.1295]
    stamp: 2152.8
    reprojection_error_px: 0.227
- id: placard_24
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7763, 15.9689, 1.5064]
  normal: [0.0103, -0.9917, 0.128]
  orientation: [0.660287, 0.003435, 0.003906, 0.750995]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2167.8
  last_seen: 2167.8
  observations:
  - text: '3.402'
    confidence: 0.95
    position: [-8.7763, 15.9689, 1.5064]
    normal: [0.0103, -0.9917, 0.128]
    stamp: 2167.8
    reprojection_error_px: 0.218
