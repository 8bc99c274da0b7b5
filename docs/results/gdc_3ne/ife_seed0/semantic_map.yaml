format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '3.422'
  text_confidence: 1.0
  position: [16.7266, 15.9698, 1.5067]
  normal: [-0.0191, -0.992, 0.1252]
  orientation: [0.661342, -0.006364, -0.007218, 0.750023]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 7.9
  last_seen: 7.9
  observations:
  - text: '3.422'
    confidence: 0.95
    position: [16.7266, 15.9698, 1.5067]
    normal: [-0.0191, -0.992, 0.1252]
    stamp: 7.9
    reprojection_error_px: 0.23
- id: placard_1
  text: 3.414B
  text_confidence: 1.0
  position: [24.1736, 14.6315, 1.5062]
  normal: [-0.0001, 0.9939, 0.1105]
  orientation: [-4.2e-05, 0.666913, 0.745136, -4.7e-05]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 113.8
  last_seen: 113.8
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [24.1736, 14.6315, 1.5062]
    normal: [-0.0001, 0.9939, 0.1105]
    stamp: 113.8
    reprojection_error_px: 0.229
- id: placard_2
  text: '3.426'
  text_confidence: 1.0
  position: [25.4747, 14.6252, 1.5078]
  normal: [-0.0084, 0.9931, 0.1173]
  orientation: [-0.002802, 0.664326, 0.747431, -0.003153]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 155.6
  last_seen: 155.6
  observations:
  - text: '3.426'
    confidence: 0.95
    position: [25.4747, 14.6252, 1.5078]
    normal: [-0.0084, 0.9931, 0.1173]
    stamp: 155.6
    reprojection_error_px: 0.198
- id: placard_3
  text: '3.428'
  text_confidence: 1.0
  position: [28.1754, 14.6311, 1.5064]
  normal: [-0.0114, 0.9923, 0.1234]
  orientation: [-0.003792, 0.662049, 0.749439, -0.004293]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 169.2
  last_seen: 169.2
  observations:
  - text: '3.428'
    confidence: 0.96
    position: [28.1754, 14.6311, 1.5064]
    normal: [-0.0114, 0.9923, 0.1234]
    stamp: 169.2
    reprojection_error_px: 0.219
- id: placard_4
  text: '3.432'
  text_confidence: 1.0
  position: [32.1261, 15.9677, 1.5061]
  normal: [-0.0139, -0.992, 0.1254]
  orientation: [0.661261, -0.004621, -0.005241, 0.750123]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 185.4
  last_seen: 185.4
  observations:
  - text: '3.432'
    confidence: 0.95
    position: [32.1261, 15.9677, 1.5061]
    normal: [-0.0139, -0.992, 0.1254]
    stamp: 185.4
    reprojection_error_px: 0.257
- id: placard_5
  text: 3.436A
  text_confidence: 1.0
  position: [34.7804, 14.8754, 1.5064]
  normal: [0.9923, -0.0112, 0.1233]
  orientation: [0.470805, 0.465512, 0.526921, 0.532912]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 260.7
  last_seen: 260.7
  observations:
  - text: 3.436A
    confidence: 0.9
    position: [34.7804, 14.8754, 1.5064]
    normal: [0.9923, -0.0112, 0.1233]
    stamp: 260.7
    reprojection_error_px: 0.193
- id: placard_6
  text: 3.414B
  text_confidence: 1.0
  position: [25.5718, 8.8229, 1.5072]
  normal: [0.0393, -0.9975, 0.0581]
  orientation: [0.686108, 0.013517, 0.014327, 0.727233]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 485.5
  last_seen: 485.5
  observations:
  - text: 3.414B
    confidence: 0.89
    position: [25.5718, 8.8229, 1.5072]
    normal: [0.0393, -0.9975, 0.0581]
    stamp: 485.5
    reprojection_error_px: 1.021
- id: placard_7
  text: '3.430'
  text_confidence: 1.0
  position: [29.4756, 15.9697, 1.5067]
  normal: [-0.0136, -0.9923, 0.1228]
  orientation: [0.662246, -0.004526, -0.005121, 0.749255]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 597.9
  last_seen: 597.9
  observations:
  - text: '3.430'
    confidence: 0.95
    position: [29.4756, 15.9697, 1.5067]
    normal: [-0.0136, -0.9923, 0.1228]
    stamp: 597.9
    reprojection_error_px: 0.228
- id: placard_8
  text: 3.414B
  text_confidence: 1.0
  position: [17.9732, 13.2755, 1.5062]
  normal: [-0.9912, -0.0158, 0.1314]
  orientation: [0.469695, -0.462266, -0.527579, 0.536057]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 735.8
  last_seen: 735.8
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [17.9732, 13.2755, 1.5062]
    normal: [-0.9912, -0.0158, 0.1314]
    stamp: 735.8
    reprojection_error_px: 0.145
- id: placard_9
  text: '3.414'
  text_confidence: 0.0
  position: [12.842, 13.2722, 1.4874]
  normal: [0.6395, -0.1392, -0.7561]
  orientation: [0.72967, 0.587895, 0.219106, 0.271945]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 749.7
  last_seen: 749.7
  observations:
  - text: '3.414'
    confidence: 0.0
    position: [12.842, 13.2722, 1.4874]
    normal: [0.6395, -0.1392, -0.7561]
    stamp: 749.7
    reprojection_error_px: 1.304
- id: placard_10
  text: '3.418'
  text_confidence: 1.0
  position: [8.9724, 15.9714, 1.5073]
  normal: [0.0392, -0.9925, 0.1162]
  orientation: [0.664638, 0.013131, 0.014756, 0.746904]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 846.6
  last_seen: 846.6
  observations:
  - text: '3.418'
    confidence: 0.96
    position: [8.9724, 15.9714, 1.5073]
    normal: [0.0392, -0.9925, 0.1162]
    stamp: 846.6
    reprojection_error_px: 0.211
- id: placard_11
  text: 3.414A
  text_confidence: 1.0
  position: [7.6748, 14.6313, 1.5066]
  normal: [0.0099, 0.9925, 0.1217]
  orientation: [0.003299, 0.662684, 0.748883, 0.003728]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 900.1
  last_seen: 900.1
  observations:
  - text: 3.414A
    confidence: 0.86
    position: [7.6748, 14.6313, 1.5066]
    normal: [0.0099, 0.9925, 0.1217]
    stamp: 900.1
    reprojection_error_px: 0.23
- id: placard_12
  text: '3.412'
  text_confidence: 1.0
  position: [4.3738, 14.6267, 1.5078]
  normal: [0.0041, 0.9935, 0.1139]
  orientation: [0.001369, 0.665613, 0.746295, 0.001535]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 914.8
  last_seen: 914.8
  observations:
  - text: '3.412'
    confidence: 0.95
    position: [4.3738, 14.6267, 1.5078]
    normal: [0.0041, 0.9935, 0.1139]
    stamp: 914.8
    reprojection_error_px: 0.19
- id: placard_13
  text: '3.416'
  text_confidence: 1.0
  position: [6.5242, 15.9701, 1.5064]
  normal: [0.0028, -0.9919, 0.127]
  orientation: [0.660696, 0.000926, 0.001052, 0.750652]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1008.5
  last_seen: 1008.5
  observations:
  - text: '3.416'
    confidence: 0.96
    position: [6.5242, 15.9701, 1.5064]
    normal: [0.0028, -0.9919, 0.127]
    stamp: 1008.5
    reprojection_error_px: 0.22
- id: placard_14
  text: '3.508'
  text_confidence: 1.0
  position: [6.5267, 7.4301, 1.5068]
  normal: [-0.0288, 0.992, 0.1228]
  orientation: [-0.009599, 0.662189, 0.749196, -0.01086]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1193.9
  last_seen: 1193.9
  observations:
  - text: '3.508'
    confidence: 0.96
    position: [6.5267, 7.4301, 1.5068]
    normal: [-0.0288, 0.992, 0.1228]
    stamp: 1193.9
    reprojection_error_px: 0.213
- id: placard_15
  text: 3.414A
  text_confidence: 1.0
  position: [6.7743, 8.8193, 1.5065]
  normal: [0.0175, -0.9921, 0.1245]
  orientation: [0.661613, 0.005847, 0.006626, 0.749794]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1257.7
  last_seen: 1257.7
  observations:
  - text: 3.414A
    confidence: 0.87
    position: [6.7743, 8.8193, 1.5065]
    normal: [0.0175, -0.9921, 0.1245]
    stamp: 1257.7
    reprojection_error_px: 0.217
- id: placard_16
  text: '3.512'
  text_confidence: 1.0
  position: [14.1752, 7.4319, 1.5062]
  normal: [-0.0116, 0.9916, 0.1286]
  orientation: [-0.00386, 0.660079, 0.751173, -0.004393]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1280.0
  last_seen: 1280.0
  observations:
  - text: '3.512'
    confidence: 0.95
    position: [14.1752, 7.4319, 1.5062]
    normal: [-0.0116, 0.9916, 0.1286]
    stamp: 1280.0
    reprojection_error_px: 0.252
- id: placard_17
  text: 3.516A
  text_confidence: 1.0
  position: [19.4302, 3.6748, 1.5063]
  normal: [0.9914, -0.0054, 0.131]
  orientation: [0.46737, 0.464841, 0.530292, 0.533178]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1420.8
  last_seen: 1420.8
  observations:
  - text: 3.516A
    confidence: 0.92
    position: [19.4302, 3.6748, 1.5063]
    normal: [0.9914, -0.0054, 0.131]
    stamp: 1420.8
    reprojection_error_px: 0.214
- id: placard_18
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3258, 15.9691, 1.5065]
  normal: [0.0136, -0.9924, 0.1222]
  orientation: [0.662491, 0.004549, 0.005143, 0.749038]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1658.3
  last_seen: 1658.3
  observations:
  - text: '3.404'
    confidence: 0.96
    position: [-6.3258, 15.9691, 1.5065]
    normal: [0.0136, -0.9924, 0.1222]
    stamp: 1658.3
    reprojection_error_px: 0.211
