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
  position: [29.4741, 15.9693, 1.5066]
  normal: [0.0045, -0.9914, 0.1305]
  orientation: [0.659345, 0.001512, 0.001724, 0.751837]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 130.9
  last_seen: 130.9
  observations:
  - text: '3.430'
    confidence: 0.95
    position: [29.4741, 15.9693, 1.5066]
    normal: [0.0045, -0.9914, 0.1305]
    stamp: 130.9
    reprojection_error_px: 0.261
- id: placard_3
  text: '3.428'
  text_confidence: 1.0
  position: [28.1735, 14.631, 1.5066]
  normal: [0.014, 0.992, 0.1257]
  orientation: [0.004676, 0.661138, 0.750231, 0.005306]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 141.4
  last_seen: 141.4
  observations:
  - text: '3.428'
    confidence: 0.95
    position: [28.1735, 14.631, 1.5066]
    normal: [0.014, 0.992, 0.1257]
    stamp: 141.4
    reprojection_error_px: 0.229
- id: placard_4
  text: '3.426'
  text_confidence: 1.0
  position: [25.4726, 14.6281, 1.5065]
  normal: [-0.0024, 0.9999, -0.0131]
  orientation: [-0.000872, 0.711716, 0.702467, -0.00086]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 154.4
  last_seen: 154.4
  observations:
  - text: '3.426'
    confidence: 0.96
    position: [25.4726, 14.6281, 1.5065]
    normal: [-0.0024, 0.9999, -0.0131]
    stamp: 154.4
    reprojection_error_px: 0.311
- id: placard_5
  text: 3.414B
  text_confidence: 1.0
  position: [24.1736, 14.6306, 1.5066]
  normal: [0.0111, 0.9921, 0.1252]
  orientation: [0.003699, 0.661365, 0.750043, 0.004195]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 164.5
  last_seen: 164.5
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [24.1736, 14.6306, 1.5066]
    normal: [0.0111, 0.9921, 0.1252]
    stamp: 164.5
    reprojection_error_px: 0.218
- id: placard_6
  text: '3.422'
  text_confidence: 1.0
  position: [16.7237, 15.9707, 1.5071]
  normal: [0.0221, -0.9917, 0.127]
  orientation: [0.660636, 0.007373, 0.008377, 0.750624]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 219.0
  last_seen: 219.0
  observations:
  - text: '3.422'
    confidence: 0.95
    position: [16.7237, 15.9707, 1.5071]
    normal: [0.0221, -0.9917, 0.127]
    stamp: 219.0
    reprojection_error_px: 0.225
- id: placard_7
  text: '3.420'
  text_confidence: 1.0
  position: [14.2735, 15.9696, 1.5067]
  normal: [0.0129, -0.9914, 0.1302]
  orientation: [0.65946, 0.004291, 0.004891, 0.751711]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 234.3
  last_seen: 234.3
  observations:
  - text: '3.420'
    confidence: 0.95
    position: [14.2735, 15.9696, 1.5067]
    normal: [0.0129, -0.9914, 0.1302]
    stamp: 234.3
    reprojection_error_px: 0.234
- id: placard_8
  text: '3.418'
  text_confidence: 1.0
  position: [8.9746, 15.9698, 1.5067]
  normal: [0.0121, -0.9919, 0.1261]
  orientation: [0.66101, 0.004029, 0.004574, 0.750353]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 284.2
  last_seen: 284.2
  observations:
  - text: '3.418'
    confidence: 0.95
    position: [8.9746, 15.9698, 1.5067]
    normal: [0.0121, -0.9919, 0.1261]
    stamp: 284.2
    reprojection_error_px: 0.22
- id: placard_9
  text: '3.416'
  text_confidence: 1.0
  position: [6.5238, 15.9686, 1.5064]
  normal: [0.0135, -0.9918, 0.1269]
  orientation: [0.660712, 0.004507, 0.00512, 0.750609]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 297.1
  last_seen: 297.1
  observations:
  - text: '3.416'
    confidence: 0.96
    position: [6.5238, 15.9686, 1.5064]
    normal: [0.0135, -0.9918, 0.1269]
    stamp: 297.1
    reprojection_error_px: 0.224
- id: placard_10
  text: '3.412'
  text_confidence: 1.0
  position: [4.3727, 14.6275, 1.5083]
  normal: [0.0157, 0.9921, 0.1242]
  orientation: [0.005225, 0.661707, 0.749721, 0.00592]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 308.9
  last_seen: 308.9
  observations:
  - text: '3.412'
    confidence: 0.94
    position: [4.3727, 14.6275, 1.5083]
    normal: [0.0157, 0.9921, 0.1242]
    stamp: 308.9
    reprojection_error_px: 0.212
- id: placard_11
  text: 3.414A
  text_confidence: 1.0
  position: [7.6755, 14.6315, 1.5063]
  normal: [-0.0032, 0.9913, 0.1313]
  orientation: [-0.001055, 0.659056, 0.752092, -0.001204]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 349.6
  last_seen: 349.6
  observations:
  - text: 3.414A
    confidence: 0.89
    position: [7.6755, 14.6315, 1.5063]
    normal: [-0.0032, 0.9913, 0.1313]
    stamp: 349.6
    reprojection_error_px: 0.238
- id: placard_12
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3254, 15.969, 1.5064]
  normal: [0.0156, -0.9911, 0.1323]
  orientation: [0.658668, 0.005167, 0.005902, 0.752393]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 537.2
  last_seen: 537.2
  observations:
  - text: '3.404'
    confidence: 0.95
    position: [-6.3254, 15.969, 1.5064]
    normal: [0.0156, -0.9911, 0.1323]
    stamp: 537.2
    reprojection_error_px: 0.247
- id: placard_13
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7762, 15.9689, 1.5064]
  normal: [0.0089, -0.9915, 0.1301]
  orientation: [0.659514, 0.002946, 0.003358, 0.751679]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 549.9
  last_seen: 549.9
  observations:
  - text: '3.402'
    confidence: 0.96
    position: [-8.7762, 15.9689, 1.5064]
    normal: [0.0089, -0.9915, 0.1301]
    stamp: 549.9
    reprojection_error_px: 0.227
- id: placard_14
  text: '3.502'
  text_confidence: 1.0
  position: [-4.9772, 7.4286, 1.5068]
  normal: [0.0219, 0.9925, 0.1203]
  orientation: [0.007321, 0.663183, 0.748376, 0.008261]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 707.9
  last_seen: 707.9
  observations:
  - text: '3.502'
    confidence: 0.93
    position: [-4.9772, 7.4286, 1.5068]
    normal: [0.0219, 0.9925, 0.1203]
    stamp: 707.9
    reprojection_error_px: 0.186
- id: placard_15
  text: '3.508'
  text_confidence: 1.0
  position: [6.5243, 7.4308, 1.5066]
  normal: [0.0052, 0.9913, 0.1313]
  orientation: [0.001727, 0.65906, 0.752086, 0.00197]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 816.9
  last_seen: 816.9
  observations:
  - text: '3.508'
    confidence: 0.96
    position: [6.5243, 7.4308, 1.5066]
    normal: [0.0052, 0.9913, 0.1313]
    stamp: 816.9
    reprojection_error_px: 0.227
- id: placard_16
  text: '3.510'
  text_confidence: 1.0
  position: [9.1256, 7.4311, 1.5065]
  normal: [0.0059, 0.9923, 0.1233]
  orientation: [0.00196, 0.662063, 0.749442, 0.002219]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 878.0
  last_seen: 878.0
  observations:
  - text: '3.510'
    confidence: 0.96
    position: [9.1256, 7.4311, 1.5065]
    normal: [0.0059, 0.9923, 0.1233]
    stamp: 878.0
    reprojection_error_px: 0.222
- id: placard_17
  text: 3.414A
  text_confidence: 1.0
  position: [6.7757, 8.819, 1.5066]
  normal: [-0.0067, -0.991, 0.134]
  orientation: [0.658008, -0.002217, -0.002538, 0.753004]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 952.0
  last_seen: 952.0
  observations:
  - text: 3.414A
    confidence: 0.9
    position: [6.7757, 8.819, 1.5066]
    normal: [-0.0067, -0.991, 0.134]
    stamp: 952.0
    reprojection_error_px: 0.295
- id: placard_18
  text: 3.414A
  text_confidence: 1.0
  position: [12.7733, 13.2739, 1.506]
  normal: [0.9881, 0.0037, 0.1537]
  orientation: [0.459116, 0.460845, 0.538053, 0.536035]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1095.2
  last_seen: 1095.2
  observations:
  - text: 3.414A
    confidence: 0.9
    position: [12.7733, 13.2739, 1.506]
    normal: [0.9881, 0.0037, 0.1537]
    stamp: 1095.2
    reprojection_error_px: 0.125
- id: placard_19
  text: 3.414B
  text_confidence: 1.0
  position: [17.9693, 13.2747, 1.5062]
  normal: [-0.9907, -0.0104, 0.1357]
  orientation: [0.467288, -0.462394, -0.530026, 0.535636]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1108.7
  last_seen: 1108.7
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [17.9693, 13.2747, 1.5062]
    normal: [-0.9907, -0.0104, 0.1357]
    stamp: 1108.7
    reprojection_error_px: 0.273
- id: placard_20
  text: '3.512'
  text_confidence: 1.0
  position: [14.1848, 7.4168, 1.5112]
  normal: [-0.0638, 0.994, 0.0884]
  orientation: [-0.021617, 0.674782, 0.737322, -0.023621]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1361.2
  last_seen: 1361.2
  observations:
  - text: '3.512'
    confidence: 0.91
    position: [14.1848, 7.4168, 1.5112]
    normal: [-0.0638, 0.994, 0.0884]
    stamp: 1361.2
    reprojection_error_px: 0.175
- id: placard_21
  text: 3.516A
  text_confidence: 1.0
  position: [19.431, 3.6754, 1.5068]
  normal: [0.9922, -0.0133, 0.1242]
  orientation: [0.471045, 0.464782, 0.526579, 0.533675]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1479.2
  last_seen: 1479.2
  observations:
  - text: 3.516A
    confidence: 0.92
    position: [19.431, 3.6754, 1.5068]
    normal: [0.9922, -0.0133, 0.1242]
    stamp: 1479.2
    reprojection_error_px: 0.24
- id: placard_22
  text: 3.516B
  text_confidence: 1.0
  position: [25.6744, 7.1201, 1.5065]
  normal: [-0.0, -0.9914, 0.1308]
  orientation: [0.659247, -1.6e-05, -1.9e-05, 0.751926]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1524.6
  last_seen: 1524.6
  observations:
  - text: 3.516B
    confidence: 0.92
    position: [25.6744, 7.1201, 1.5065]
    normal: [-0.0, -0.9914, 0.1308]
    stamp: 1524.6
    reprojection_error_px: 0.204
- id: placard_23
  text: 3.414B
  text_confidence: 1.0
  position: [25.5463, 8.8457, 1.5159]
  normal: [0.0628, -0.9972, 0.0397]
  orientation: [0.692582, 0.021793, 0.022676, 0.720653]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1537.1
  last_seen: 1537.1
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [25.5463, 8.8457, 1.5159]
    normal: [0.0628, -0.9972, 0.0397]
    stamp: 1537.1
    reprojection_error_px: 0.111
- id: placard_24
  text: 3.436B
  text_confidence: 1.0
  position: [37.1218, 7.6689, 1.509]
  normal: [0.9924, 0.0511, 0.1121]
  orientation: [0.458868, 0.483082, 0.540667, 0.513567]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1658.3
  last_seen: 1658.3
  observations:
  - text: 3.436B
    confidence: 0.91
    position: [37.1218, 7.6689, 1.509]
    normal: [0.9924, 0.0511, 0.1121]
    stamp: 1658.3
    reprojection_error_px: 0.186
