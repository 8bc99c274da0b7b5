format_version: 1
frame_id: map
placards:
- id: placard_0
  text: 3.436B
  text_confidence: 1.0
  position: [37.1175, 7.664, 1.511]
  normal: [0.9938, 0.0641, 0.0904]
  orientation: [0.461262, 0.49196, 0.538653, 0.505041]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 73.2
  last_seen: 73.2
  observations:
  - text: 3.436B
    confidence: 0.9
    position: [37.1175, 7.664, 1.511]
    normal: [0.9938, 0.0641, 0.0904]
    stamp: 73.2
    reprojection_error_px: 0.19
- id: placard_1
  text: 3.436A
  text_confidence: 1.0
  position: [34.7776, 14.8721, 1.5073]
  normal: [0.9916, 0.0315, 0.1254]
  orientation: [0.460123, 0.47496, 0.538773, 0.521942]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 119.4
  last_seen: 119.4
  observations:
  - text: 3.436A
    confidence: 0.91
    position: [34.7776, 14.8721, 1.5073]
    normal: [0.9916, 0.0315, 0.1254]
    stamp: 119.4
    reprojection_error_px: 0.214
- id: placard_2
  text: '3.432'
  text_confidence: 1.0
  position: [32.1261, 15.9688, 1.5059]
  normal: [0.0038, -0.9959, 0.0903]
  orientation: [0.674426, 0.001278, 0.001399, 0.73834]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 135.4
  last_seen: 135.4
  observations:
  - text: '3.432'
    confidence: 0.94
    position: [32.1261, 15.9688, 1.5059]
    normal: [0.0038, -0.9959, 0.0903]
    stamp: 135.4
    reprojection_error_px: 0.931
- id: placard_3
  text: '3.430'
  text_confidence: 1.0
  position: [29.474, 15.9697, 1.5067]
  normal: [0.0078, -0.9918, 0.1273]
  orientation: [0.660547, 0.002601, 0.002957, 0.750774]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 175.3
  last_seen: 175.3
  observations:
  - text: '3.430'
    confidence: 0.91
    position: [29.474, 15.9697, 1.5067]
    normal: [0.0078, -0.9918, 0.1273]
    stamp: 175.3
    reprojection_error_px: 0.223
- id: placard_4
  text: '3.428'
  text_confidence: 1.0
  position: [28.1738, 14.6304, 1.5068]
  normal: [0.0113, 0.9918, 0.1271]
  orientation: [0.003747, 0.660626, 0.750693, 0.004257]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 185.9
  last_seen: 185.9
  observations:
  - text: '3.428'
    confidence: 0.95
    position: [28.1738, 14.6304, 1.5068]
    normal: [0.0113, 0.9918, 0.1271]
    stamp: 185.9
    reprojection_error_px: 0.227
- id: placard_5
  text: '3.426'
  text_confidence: 1.0
  position: [25.4737, 14.6271, 1.5076]
  normal: [-0.0011, 0.9937, 0.112]
  orientation: [-0.000357, 0.666339, 0.745649, -0.000399]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 199.0
  last_seen: 199.0
  observations:
  - text: '3.426'
    confidence: 0.96
    position: [25.4737, 14.6271, 1.5076]
    normal: [-0.0011, 0.9937, 0.112]
    stamp: 199.0
    reprojection_error_px: 0.376
- id: placard_6
  text: 3.414B
  text_confidence: 1.0
  position: [24.1734, 14.6302, 1.5067]
  normal: [0.0146, 0.9919, 0.1265]
  orientation: [0.004856, 0.660845, 0.750486, 0.005514]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 209.0
  last_seen: 209.0
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [24.1734, 14.6302, 1.5067]
    normal: [0.0146, 0.9919, 0.1265]
    stamp: 209.0
    reprojection_error_px: 0.222
- id: placard_7
  text: '3.422'
  text_confidence: 1.0
  position: [16.7186, 15.9794, 1.5098]
  normal: [0.0586, -0.9929, 0.1033]
  orientation: [0.669282, 0.019742, 0.021899, 0.742424]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 261.6
  last_seen: 261.6
  observations:
  - text: '3.422'
    confidence: 0.95
    position: [16.7186, 15.9794, 1.5098]
    normal: [0.0586, -0.9929, 0.1033]
    stamp: 261.6
    reprojection_error_px: 0.223
- id: placard_8
  text: '3.420'
  text_confidence: 1.0
  position: [14.2735, 15.9697, 1.5067]
  normal: [0.0133, -0.9918, 0.127]
  orientation: [0.660655, 0.004433, 0.005037, 0.75066]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 276.8
  last_seen: 276.8
  observations:
  - text: '3.420'
    confidence: 0.94
    position: [14.2735, 15.9697, 1.5067]
    normal: [0.0133, -0.9918, 0.127]
    stamp: 276.8
    reprojection_error_px: 0.22
- id: placard_9
  text: 3.414B
  text_confidence: 1.0
  position: [17.9692, 13.2756, 1.5065]
  normal: [-0.9914, -0.0137, 0.1305]
  orientation: [0.469452, -0.462994, -0.527931, 0.535295]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 553.1
  last_seen: 553.1
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [17.9692, 13.2756, 1.5065]
    normal: [-0.9914, -0.0137, 0.1305]
    stamp: 553.1
    reprojection_error_px: 0.219
- id: placard_10
  text: 3.414A
  text_confidence: 1.0
  position: [12.7783, 13.276, 1.5069]
  normal: [0.9913, -0.0188, 0.13]
  orientation: [0.470769, 0.461925, 0.526445, 0.536524]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 567.1
  last_seen: 567.1
  observations:
  - text: 3.414A
    confidence: 0.92
    position: [12.7783, 13.276, 1.5069]
    normal: [0.9913, -0.0188, 0.13]
    stamp: 567.1
    reprojection_error_px: 0.197
- id: placard_11
  text: '3.418'
  text_confidence: 1.0
  position: [8.9701, 15.9761, 1.509]
  normal: [0.0486, -0.993, 0.1073]
  orientation: [0.667887, 0.016328, 0.018185, 0.743861]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 656.4
  last_seen: 656.4
  observations:
  - text: '3.418'
    confidence: 0.95
    position: [8.9701, 15.9761, 1.509]
    normal: [0.0486, -0.993, 0.1073]
    stamp: 656.4
    reprojection_error_px: 0.207
- id: placard_12
  text: 3.414A
  text_confidence: 1.0
  position: [7.6762, 14.631, 1.5066]
  normal: [-0.0138, 0.9921, 0.1246]
  orientation: [-0.004586, 0.661578, 0.749844, -0.005198]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 712.5
  last_seen: 712.5
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [7.6762, 14.631, 1.5066]
    normal: [-0.0138, 0.9921, 0.1246]
    stamp: 712.5
    reprojection_error_px: 0.277
- id: placard_13
  text: '3.412'
  text_confidence: 1.0
  position: [4.3728, 14.6259, 1.508]
  normal: [0.0115, 0.9931, 0.1169]
  orientation: [0.003842, 0.664465, 0.747297, 0.004321]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 726.9
  last_seen: 726.9
  observations:
  - text: '3.412'
    confidence: 0.95
    position: [4.3728, 14.6259, 1.508]
    normal: [0.0115, 0.9931, 0.1169]
    stamp: 726.9
    reprojection_error_px: 0.2
- id: placard_14
  text: '3.416'
  text_confidence: 1.0
  position: [6.5255, 15.9686, 1.5065]
  normal: [-0.0122, -0.9917, 0.1278]
  orientation: [0.66038, -0.004065, -0.004622, 0.750907]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 775.5
  last_seen: 775.5
  observations:
  - text: '3.416'
    confidence: 0.96
    position: [6.5255, 15.9686, 1.5065]
    normal: [-0.0122, -0.9917, 0.1278]
    stamp: 775.5
    reprojection_error_px: 0.231
- id: placard_15
  text: '3.508'
  text_confidence: 1.0
  position: [6.5343, 7.4161, 1.5107]
  normal: [-0.0683, 0.9928, 0.0984]
  orientation: [-0.023059, 0.67102, 0.740643, -0.025452]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 804.6
  last_seen: 804.6
  observations:
  - text: '3.508'
    confidence: 0.86
    position: [6.5343, 7.4161, 1.5107]
    normal: [-0.0683, 0.9928, 0.0984]
    stamp: 804.6
    reprojection_error_px: 0.186
- id: placard_16
  text: '3.510'
  text_confidence: 1.0
  position: [9.1264, 7.4303, 1.5068]
  normal: [-0.0112, 0.9918, 0.1271]
  orientation: [-0.003725, 0.66063, 0.75069, -0.004233]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 820.1
  last_seen: 820.1
  observations:
  - text: '3.510'
    confidence: 0.95
    position: [9.1264, 7.4303, 1.5068]
    normal: [-0.0112, 0.9918, 0.1271]
    stamp: 820.1
    reprojection_error_px: 0.226
- id: placard_17
  text: 3.414A
  text_confidence: 1.0
  position: [6.7742, 8.8201, 1.5068]
  normal: [0.0182, -0.9918, 0.1268]
  orientation: [0.660743, 0.006056, 0.006879, 0.750557]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 832.1
  last_seen: 832.1
  observations:
  - text: 3.414A
    confidence: 0.9
    position: [6.7742, 8.8201, 1.5068]
    normal: [0.0182, -0.9918, 0.1268]
    stamp: 832.1
    reprojection_error_px: 0.216
- id: placard_18
  text: '3.502'
  text_confidence: 1.0
  position: [-4.9734, 7.4289, 1.5073]
  normal: [-0.0294, 0.992, 0.1229]
  orientation: [-0.009799, 0.662145, 0.749229, -0.011087]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 942.3
  last_seen: 942.3
  observations:
  - text: '3.502'
    confidence: 0.95
    position: [-4.9734, 7.4289, 1.5073]
    normal: [-0.0294, 0.992, 0.1229]
    stamp: 942.3
    reprojection_error_px: 0.229
- id: placard_19
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3225, 15.971, 1.5068]
  normal: [-0.0278, -0.9895, 0.1416]
  orientation: [0.655074, -0.009204, -0.010614, 0.755434]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 984.1
  last_seen: 984.1
  observations:
  - text: '3.404'
    confidence: 0.95
    position: [-6.3225, 15.971, 1.5068]
    normal: [-0.0278, -0.9895, 0.1416]
    stamp: 984.1
    reprojection_error_px: 0.224
- id: placard_20
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7765, 15.9695, 1.5067]
  normal: [0.0117, -0.9922, 0.1238]
  orientation: [0.661893, 0.003899, 0.004415, 0.749575]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 996.4
  last_seen: 996.4
  observations:
  - text: '3.402'
    confidence: 0.96
    position: [-8.7765, 15.9695, 1.5067]
    normal: [0.0117, -0.9922, 0.1238]
    stamp: 996.4
    reprojection_error_px: 0.219
- id: placard_21
  text: '3.512'
  text_confidence: 1.0
  position: [14.1762, 7.4358, 1.5051]
  normal: [-0.0705, 0.9877, 0.1397]
  orientation: [-0.023375, 0.655456, 0.754392, -0.026904]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1317.4
  last_seen: 1317.4
  observations:
  - text: '3.512'
    confidence: 0.95
    position: [14.1762, 7.4358, 1.5051]
    normal: [-0.0705, 0.9877, 0.1397]
    stamp: 1317.4
    reprojection_error_px: 0.281
- id: placard_22
  text: 3.516B
  text_confidence: 1.0
  position: [25.6703, 7.1245, 1.5081]
  normal: [0.0437, -0.9922, 0.1166]
  orientation: [0.66446, 0.014612, 0.016427, 0.747]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1430.8
  last_seen: 1430.8
  observations:
  - text: 3.516B
    confidence: 0.91
    position: [25.6703, 7.1245, 1.5081]
    normal: [0.0437, -0.9922, 0.1166]
    stamp: 1430.8
    reprojection_error_px: 0.194
