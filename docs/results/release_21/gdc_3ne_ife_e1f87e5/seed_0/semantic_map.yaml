format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '3.422'
  text_confidence: 1.0
  position: [16.7265, 15.9691, 1.5065]
  normal: [-0.0144, -0.9923, 0.1231]
  orientation: [0.662148, -0.0048, -0.005432, 0.749338]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 16.1
  last_seen: 16.1
  observations:
  - text: '3.422'
    confidence: 0.96
    position: [16.7265, 15.9691, 1.5065]
    normal: [-0.0144, -0.9923, 0.1231]
    stamp: 16.1
    reprojection_error_px: 0.211
- id: placard_1
  text: '3.420'
  text_confidence: 1.0
  position: [14.2739, 15.9697, 1.5067]
  normal: [0.01, -0.9922, 0.1242]
  orientation: [0.661741, 0.003342, 0.003786, 0.749715]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 29.2
  last_seen: 29.2
  observations:
  - text: '3.420'
    confidence: 0.96
    position: [14.2739, 15.9697, 1.5067]
    normal: [0.01, -0.9922, 0.1242]
    stamp: 29.2
    reprojection_error_px: 0.214
- id: placard_2
  text: 3.414B
  text_confidence: 1.0
  position: [24.1753, 14.6304, 1.506]
  normal: [-0.0038, 0.9906, 0.1367]
  orientation: [-0.001248, 0.656983, 0.753903, -0.001432]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 146.5
  last_seen: 146.5
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [24.1753, 14.6304, 1.506]
    normal: [-0.0038, 0.9906, 0.1367]
    stamp: 146.5
    reprojection_error_px: 0.203
- id: placard_3
  text: '3.418'
  text_confidence: 1.0
  position: [8.9744, 15.9699, 1.5068]
  normal: [0.0157, -0.9923, 0.1232]
  orientation: [0.662107, 0.005231, 0.00592, 0.749368]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 281.1
  last_seen: 281.1
  observations:
  - text: '3.418'
    confidence: 0.96
    position: [8.9744, 15.9699, 1.5068]
    normal: [0.0157, -0.9923, 0.1232]
    stamp: 281.1
    reprojection_error_px: 0.211
- id: placard_4
  text: '3.416'
  text_confidence: 1.0
  position: [6.5235, 15.9689, 1.5066]
  normal: [0.0165, -0.9919, 0.1259]
  orientation: [0.661062, 0.00549, 0.006231, 0.750285]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 294.3
  last_seen: 294.3
  observations:
  - text: '3.416'
    confidence: 0.96
    position: [6.5235, 15.9689, 1.5066]
    normal: [0.0165, -0.9919, 0.1259]
    stamp: 294.3
    reprojection_error_px: 0.237
- id: placard_5
  text: '3.412'
  text_confidence: 1.0
  position: [4.3723, 14.627, 1.5085]
  normal: [0.0177, 0.993, 0.1166]
  orientation: [0.005907, 0.664568, 0.747175, 0.006641]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 306.1
  last_seen: 306.1
  observations:
  - text: '3.412'
    confidence: 0.95
    position: [4.3723, 14.627, 1.5085]
    normal: [0.0177, 0.993, 0.1166]
    stamp: 306.1
    reprojection_error_px: 0.222
- id: placard_6
  text: 3.414A
  text_confidence: 1.0
  position: [7.6764, 14.6312, 1.5064]
  normal: [-0.0094, 0.9922, 0.1244]
  orientation: [-0.003148, 0.661667, 0.749783, -0.003567]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 347.4
  last_seen: 347.4
  observations:
  - text: 3.414A
    confidence: 0.9
    position: [7.6764, 14.6312, 1.5064]
    normal: [-0.0094, 0.9922, 0.1244]
    stamp: 347.4
    reprojection_error_px: 0.227
- id: placard_7
  text: '3.508'
  text_confidence: 0.0
  position: [6.5038, 7.6115, 1.4807]
  normal: [-0.1858, 0.8005, -0.5698]
  orientation: [-0.100817, 0.880188, 0.460781, -0.052778]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 448.5
  last_seen: 448.5
  observations:
  - text: '3.508'
    confidence: 0.0
    position: [6.5038, 7.6115, 1.4807]
    normal: [-0.1858, 0.8005, -0.5698]
    stamp: 448.5
    reprojection_error_px: 0.274
- id: placard_8
  text: 3.414A
  text_confidence: 1.0
  position: [6.7766, 8.8144, 1.5051]
  normal: [-0.0111, -0.9909, 0.1338]
  orientation: [0.65809, -0.003695, -0.004227, 0.752918]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 470.0
  last_seen: 470.0
  observations:
  - text: 3.414A
    confidence: 0.88
    position: [6.7766, 8.8144, 1.5051]
    normal: [-0.0111, -0.9909, 0.1338]
    stamp: 470.0
    reprojection_error_px: 0.242
- id: placard_9
  text: '3.502'
  text_confidence: 1.0
  position: [-4.9767, 7.4311, 1.5066]
  normal: [0.0173, 0.992, 0.1249]
  orientation: [0.005757, 0.661454, 0.749935, 0.006527]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 601.7
  last_seen: 601.7
  observations:
  - text: '3.502'
    confidence: 0.95
    position: [-4.9767, 7.4311, 1.5066]
    normal: [0.0173, 0.992, 0.1249]
    stamp: 601.7
    reprojection_error_px: 0.223
- id: placard_10
  text: '3.510'
  text_confidence: 1.0
  position: [9.1272, 7.4303, 1.5067]
  normal: [-0.0247, 0.992, 0.1235]
  orientation: [-0.008233, 0.661958, 0.749438, -0.009322]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 723.1
  last_seen: 723.1
  observations:
  - text: '3.510'
    confidence: 0.96
    position: [9.1272, 7.4303, 1.5067]
    normal: [-0.0247, 0.992, 0.1235]
    stamp: 723.1
    reprojection_error_px: 0.213
- id: placard_11
  text: '3.512'
  text_confidence: 1.0
  position: [14.1745, 7.4313, 1.5063]
  normal: [0.0077, 0.9926, 0.1211]
  orientation: [0.002575, 0.662896, 0.748701, 0.002908]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 781.9
  last_seen: 781.9
  observations:
  - text: '3.512'
    confidence: 0.96
    position: [14.1745, 7.4313, 1.5063]
    normal: [0.0077, 0.9926, 0.1211]
    stamp: 781.9
    reprojection_error_px: 0.209
- id: placard_12
  text: 3.516A
  text_confidence: 1.0
  position: [19.4302, 3.6756, 1.5066]
  normal: [0.9923, -0.016, 0.1225]
  orientation: [0.47215, 0.464591, 0.525439, 0.533988]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 883.7
  last_seen: 883.7
  observations:
  - text: 3.516A
    confidence: 0.91
    position: [19.4302, 3.6756, 1.5066]
    normal: [0.9923, -0.016, 0.1225]
    stamp: 883.7
    reprojection_error_px: 0.206
- id: placard_13
  text: 3.516B
  text_confidence: 1.0
  position: [25.6749, 7.1072, 1.5027]
  normal: [0.037, -0.987, 0.1567]
  orientation: [0.649242, 0.012173, 0.014257, 0.760351]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 937.0
  last_seen: 937.0
  observations:
  - text: 3.516B
    confidence: 0.91
    position: [25.6749, 7.1072, 1.5027]
    normal: [0.037, -0.987, 0.1567]
    stamp: 937.0
    reprojection_error_px: 0.257
- id: placard_14
  text: 3.414B
  text_confidence: 1.0
  position: [25.55, 8.8429, 1.515]
  normal: [0.0618, -0.9972, 0.0422]
  orientation: [0.691686, 0.021398, 0.022321, 0.721536]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 949.9
  last_seen: 949.9
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [25.55, 8.8429, 1.515]
    normal: [0.0618, -0.9972, 0.0422]
    stamp: 949.9
    reprojection_error_px: 0.101
- id: placard_15
  text: 3.436B
  text_confidence: 1.0
  position: [37.1169, 7.6641, 1.5109]
  normal: [0.9946, 0.0611, 0.0839]
  orientation: [0.463641, 0.493019, 0.536295, 0.504338]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1119.0
  last_seen: 1119.0
  observations:
  - text: 3.436B
    confidence: 0.88
    position: [37.1169, 7.6641, 1.5109]
    normal: [0.9946, 0.0611, 0.0839]
    stamp: 1119.0
    reprojection_error_px: 0.159
- id: placard_16
  text: 3.436A
  text_confidence: 1.0
  position: [34.7819, 14.874, 1.5061]
  normal: [0.9917, 0.0154, 0.1279]
  orientation: [0.463304, 0.470554, 0.535109, 0.526865]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1239.1
  last_seen: 1239.1
  observations:
  - text: 3.436A
    confidence: 0.89
    position: [34.7819, 14.874, 1.5061]
    normal: [0.9917, 0.0154, 0.1279]
    stamp: 1239.1
    reprojection_error_px: 0.22
- id: placard_17
  text: '3.432'
  text_confidence: 1.0
  position: [32.124, 15.9698, 1.5068]
  normal: [0.016, -0.9924, 0.1224]
  orientation: [0.662392, 0.005326, 0.006023, 0.749114]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1258.1
  last_seen: 1258.1
  observations:
  - text: '3.432'
    confidence: 0.94
    position: [32.124, 15.9698, 1.5068]
    normal: [0.016, -0.9924, 0.1224]
    stamp: 1258.1
    reprojection_error_px: 0.211
- id: placard_18
  text: '3.430'
  text_confidence: 1.0
  position: [29.474, 15.9686, 1.5063]
  normal: [0.0105, -0.993, 0.1178]
  orientation: [0.664159, 0.003523, 0.003966, 0.747572]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1299.8
  last_seen: 1299.8
  observations:
  - text: '3.430'
    confidence: 0.96
    position: [29.474, 15.9686, 1.5063]
    normal: [0.0105, -0.993, 0.1178]
    stamp: 1299.8
    reprojection_error_px: 0.206
- id: placard_19
  text: '3.428'
  text_confidence: 1.0
  position: [28.1736, 14.6317, 1.5064]
  normal: [0.0159, 0.9921, 0.1242]
  orientation: [0.005311, 0.661726, 0.749703, 0.006017]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1310.4
  last_seen: 1310.4
  observations:
  - text: '3.428'
    confidence: 0.96
    position: [28.1736, 14.6317, 1.5064]
    normal: [0.0159, 0.9921, 0.1242]
    stamp: 1310.4
    reprojection_error_px: 0.23
- id: placard_20
  text: '3.426'
  text_confidence: 1.0
  position: [25.4732, 14.6287, 1.5074]
  normal: [0.0129, 0.9968, 0.0789]
  orientation: [0.004375, 0.678642, 0.734441, 0.004735]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1324.0
  last_seen: 1324.0
  observations:
  - text: '3.426'
    confidence: 0.95
    position: [25.4732, 14.6287, 1.5074]
    normal: [0.0129, 0.9968, 0.0789]
    stamp: 1324.0
    reprojection_error_px: 0.306
- id: placard_21
  text: 3.414A
  text_confidence: 1.0
  position: [12.7805, 13.2755, 1.5066]
  normal: [0.9924, -0.0129, 0.122]
  orientation: [0.471539, 0.465451, 0.526173, 0.533055]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1670.8
  last_seen: 1670.8
  observations:
  - text: 3.414A
    confidence: 0.88
    position: [12.7805, 13.2755, 1.5066]
    normal: [0.9924, -0.0129, 0.122]
    stamp: 1670.8
    reprojection_error_px: 0.211
- id: placard_22
  text: 3.414B
  text_confidence: 1.0
  position: [17.9701, 13.2741, 1.5064]
  normal: [-0.9917, 0.0022, 0.1286]
  orientation: [0.466241, -0.46726, -0.531752, 0.530591]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1722.1
  last_seen: 1722.1
  observations:
  - text: 3.414B
    confidence: 0.9
    position: [17.9701, 13.2741, 1.5064]
    normal: [-0.9917, 0.0022, 0.1286]
    stamp: 1722.1
    reprojection_error_px: 0.198
- id: placard_23
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3248, 15.9678, 1.5061]
  normal: [0.0059, -0.992, 0.1265]
  orientation: [0.66088, 0.00196, 0.002226, 0.750485]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2030.5
  last_seen: 2030.5
  observations:
  - text: '3.404'
    confidence: 0.96
    position: [-6.3248, 15.9678, 1.5061]
    normal: [0.0059, -0.992, 0.1265]
    stamp: 2030.5
    reprojection_error_px: 0.228
- id: placard_24
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7765, 15.9692, 1.5066]
  normal: [0.0147, -0.9924, 0.1223]
  orientation: [0.662448, 0.004893, 0.005533, 0.749072]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2062.3
  last_seen: 2062.3
  observations:
  - text: '3.402'
    confidence: 0.96
    position: [-8.7765, 15.9692, 1.5066]
    normal: [0.0147, -0.9924, 0.1223]
    stamp: 2062.3
    reprojection_error_px: 0.213
