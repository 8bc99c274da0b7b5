format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '3.508'
  text_confidence: 1.0
  position: [6.5249, 7.4429, 1.5024]
  normal: [-0.0049, 0.9994, 0.0345]
  orientation: [-0.001718, 0.694786, 0.719212, -0.001779]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 49.2
  last_seen: 49.2
  observations:
  - text: '3.508'
    confidence: 0.96
    position: [6.5249, 7.4429, 1.5024]
    normal: [-0.0049, 0.9994, 0.0345]
    stamp: 49.2
    reprojection_error_px: 0.229
- id: placard_1
  text: '3.510'
  text_confidence: 1.0
  position: [9.1254, 7.4408, 1.5032]
  normal: [-0.0102, 0.9987, 0.0495]
  orientation: [-0.003514, 0.689385, 0.724378, -0.003693]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 106.0
  last_seen: 106.0
  observations:
  - text: '3.510'
    confidence: 0.96
    position: [9.1254, 7.4408, 1.5032]
    normal: [-0.0102, 0.9987, 0.0495]
    stamp: 106.0
    reprojection_error_px: 0.095
- id: placard_2
  text: 3.414A
  text_confidence: 1.0
  position: [6.7764, 8.8073, 1.5026]
  normal: [-0.0116, -0.9993, 0.0368]
  orientation: [0.693964, -0.004025, -0.004176, 0.719986]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 157.8
  last_seen: 157.8
  observations:
  - text: 3.414A
    confidence: 0.9
    position: [6.7764, 8.8073, 1.5026]
    normal: [-0.0116, -0.9993, 0.0368]
    stamp: 157.8
    reprojection_error_px: 0.085
- id: placard_3
  text: '3.512'
  text_confidence: 1.0
  position: [14.1757, 7.4439, 1.5022]
  normal: [-0.028, 0.999, 0.0336]
  orientation: [-0.009733, 0.695075, 0.718801, -0.010065]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 277.9
  last_seen: 277.9
  observations:
  - text: '3.512'
    confidence: 0.95
    position: [14.1757, 7.4439, 1.5022]
    normal: [-0.028, 0.999, 0.0336]
    stamp: 277.9
    reprojection_error_px: 0.074
- id: placard_4
  text: 3.516A
  text_confidence: 1.0
  position: [19.444, 3.6746, 1.5022]
  normal: [0.9993, -0.0057, 0.0357]
  orientation: [0.4924, 0.489596, 0.507386, 0.510292]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 400.3
  last_seen: 400.3
  observations:
  - text: 3.516A
    confidence: 0.9
    position: [19.444, 3.6746, 1.5022]
    normal: [0.9993, -0.0057, 0.0357]
    stamp: 400.3
    reprojection_error_px: 0.174
- id: placard_5
  text: 3.516B
  text_confidence: 1.0
  position: [25.6747, 7.1099, 1.5031]
  normal: [-0.0046, -0.9993, 0.0372]
  orientation: [0.693844, -0.001598, -0.001658, 0.720122]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 442.9
  last_seen: 442.9
  observations:
  - text: 3.516B
    confidence: 0.92
    position: [25.6747, 7.1099, 1.5031]
    normal: [-0.0046, -0.9993, 0.0372]
    stamp: 442.9
    reprojection_error_px: 0.086
- id: placard_6
  text: 3.414B
  text_confidence: 1.0
  position: [25.568, 8.8121, 1.5043]
  normal: [0.0169, -0.9998, 0.0104]
  orientation: [0.703377, 0.005949, 0.006011, 0.710766]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 455.8
  last_seen: 455.8
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [25.568, 8.8121, 1.5043]
    normal: [0.0169, -0.9998, 0.0104]
    stamp: 455.8
    reprojection_error_px: 0.087
- id: placard_7
  text: 3.436B
  text_confidence: 1.0
  position: [37.1382, 7.6716, 1.5038]
  normal: [0.9995, 0.0183, 0.0246]
  orientation: [0.489267, 0.498308, 0.510728, 0.501462]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 551.9
  last_seen: 551.9
  observations:
  - text: 3.436B
    confidence: 0.91
    position: [37.1382, 7.6716, 1.5038]
    normal: [0.9995, 0.0183, 0.0246]
    stamp: 551.9
    reprojection_error_px: 0.111
- id: placard_8
  text: 3.436A
  text_confidence: 1.0
  position: [34.794, 14.8746, 1.502]
  normal: [0.9991, 0.0064, 0.0426]
  orientation: [0.487667, 0.490815, 0.51217, 0.508885]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 664.5
  last_seen: 664.5
  observations:
  - text: 3.436A
    confidence: 0.91
    position: [34.794, 14.8746, 1.502]
    normal: [0.9991, 0.0064, 0.0426]
    stamp: 664.5
    reprojection_error_px: 0.081
- id: placard_9
  text: '3.432'
  text_confidence: 1.0
  position: [32.1253, 15.9579, 1.5026]
  normal: [0.0049, -0.9996, 0.0281]
  orientation: [0.697101, 0.001702, 0.00175, 0.716969]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 680.8
  last_seen: 680.8
  observations:
  - text: '3.432'
    confidence: 0.95
    position: [32.1253, 15.9579, 1.5026]
    normal: [0.0049, -0.9996, 0.0281]
    stamp: 680.8
    reprojection_error_px: 0.054
- id: placard_10
  text: '3.430'
  text_confidence: 1.0
  position: [29.4746, 15.9574, 1.5022]
  normal: [-0.0021, -0.9998, -0.0173]
  orientation: [0.713186, -0.000759, -0.000746, 0.700974]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 705.1
  last_seen: 705.1
  observations:
  - text: '3.430'
    confidence: 0.96
    position: [29.4746, 15.9574, 1.5022]
    normal: [-0.0021, -0.9998, -0.0173]
    stamp: 705.1
    reprojection_error_px: 0.523
- id: placard_11
  text: '3.428'
  text_confidence: 1.0
  position: [28.1748, 14.6415, 1.5029]
  normal: [0.0006, 0.9996, 0.0298]
  orientation: [0.000205, 0.696477, 0.717579, 0.000211]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 715.7
  last_seen: 715.7
  observations:
  - text: '3.428'
    confidence: 0.96
    position: [28.1748, 14.6415, 1.5029]
    normal: [0.0006, 0.9996, 0.0298]
    stamp: 715.7
    reprojection_error_px: 0.061
- id: placard_12
  text: '3.426'
  text_confidence: 1.0
  position: [25.4732, 14.6373, 1.5043]
  normal: [-0.0131, 0.999, -0.0423]
  orientation: [-0.004751, 0.721903, 0.691963, -0.004554]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 728.5
  last_seen: 728.5
  observations:
  - text: '3.426'
    confidence: 0.95
    position: [25.4732, 14.6373, 1.5043]
    normal: [-0.0131, 0.999, -0.0423]
    stamp: 728.5
    reprojection_error_px: 0.203
- id: placard_13
  text: 3.414B
  text_confidence: 1.0
  position: [24.1741, 14.6417, 1.5027]
  normal: [0.0095, 0.9994, 0.032]
  orientation: [0.0033, 0.695678, 0.718338, 0.003408]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 737.8
  last_seen: 737.8
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [24.1741, 14.6417, 1.5027]
    normal: [0.0095, 0.9994, 0.032]
    stamp: 737.8
    reprojection_error_px: 0.075
- id: placard_14
  text: '3.422'
  text_confidence: 1.0
  position: [16.725, 15.9595, 1.5031]
  normal: [0.0052, -0.9998, 0.0197]
  orientation: [0.700103, 0.001806, 0.001842, 0.714037]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1079.7
  last_seen: 1079.7
  observations:
  - text: '3.422'
    confidence: 0.95
    position: [16.725, 15.9595, 1.5031]
    normal: [0.0052, -0.9998, 0.0197]
    stamp: 1079.7
    reprojection_error_px: 0.167
- id: placard_15
  text: '3.420'
  text_confidence: 1.0
  position: [14.2741, 15.9569, 1.5024]
  normal: [0.0098, -0.9993, 0.0358]
  orientation: [0.694334, 0.003392, 0.003516, 0.719637]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1113.6
  last_seen: 1113.6
  observations:
  - text: '3.420'
    confidence: 0.96
    position: [14.2741, 15.9569, 1.5024]
    normal: [0.0098, -0.9993, 0.0358]
    stamp: 1113.6
    reprojection_error_px: 0.149
- id: placard_16
  text: '3.418'
  text_confidence: 1.0
  position: [8.9726, 15.9602, 1.5035]
  normal: [0.0145, -0.9997, 0.0208]
  orientation: [0.699713, 0.005077, 0.005184, 0.714387]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1217.3
  last_seen: 1217.3
  observations:
  - text: '3.418'
    confidence: 0.96
    position: [8.9726, 15.9602, 1.5035]
    normal: [0.0145, -0.9997, 0.0208]
    stamp: 1217.3
    reprojection_error_px: 0.037
- id: placard_17
  text: '3.416'
  text_confidence: 1.0
  position: [6.5245, 15.9557, 1.502]
  normal: [0.0007, -0.9992, 0.0399]
  orientation: [0.692843, 0.000251, 0.000261, 0.721088]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1230.2
  last_seen: 1230.2
  observations:
  - text: '3.416'
    confidence: 0.96
    position: [6.5245, 15.9557, 1.502]
    normal: [0.0007, -0.9992, 0.0399]
    stamp: 1230.2
    reprojection_error_px: 0.074
- id: placard_18
  text: '3.412'
  text_confidence: 1.0
  position: [4.3734, 14.6386, 1.5039]
  normal: [-0.0083, 0.9993, -0.0373]
  orientation: [-0.002984, 0.720168, 0.693787, -0.002875]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1242.1
  last_seen: 1242.1
  observations:
  - text: '3.412'
    confidence: 0.96
    position: [4.3734, 14.6386, 1.5039]
    normal: [-0.0083, 0.9993, -0.0373]
    stamp: 1242.1
    reprojection_error_px: 0.257
- id: placard_19
  text: 3.414A
  text_confidence: 1.0
  position: [7.6762, 14.6412, 1.503]
  normal: [-0.0047, 0.9995, 0.0323]
  orientation: [-0.001628, 0.695574, 0.718451, -0.001682]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1283.5
  last_seen: 1283.5
  observations:
  - text: 3.414A
    confidence: 0.89
    position: [7.6762, 14.6412, 1.503]
    normal: [-0.0047, 0.9995, 0.0323]
    stamp: 1283.5
    reprojection_error_px: 0.064
- id: placard_20
  text: 3.414B
  text_confidence: 1.0
  position: [17.9565, 13.275, 1.5023]
  normal: [-0.9993, -0.0075, 0.0371]
  orientation: [0.49248, -0.488806, -0.507272, 0.511084]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1609.5
  last_seen: 1609.5
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [17.9565, 13.275, 1.5023]
    normal: [-0.9993, -0.0075, 0.0371]
    stamp: 1609.5
    reprojection_error_px: 0.076
- id: placard_21
  text: 3.414A
  text_confidence: 1.0
  position: [12.7937, 13.2749, 1.5021]
  normal: [0.9991, -0.0057, 0.0432]
  orientation: [0.490495, 0.487686, 0.509206, 0.512139]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1623.8
  last_seen: 1623.8
  observations:
  - text: 3.414A
    confidence: 0.92
    position: [12.7937, 13.2749, 1.5021]
    normal: [0.9991, -0.0057, 0.0432]
    stamp: 1623.8
    reprojection_error_px: 0.087
- id: placard_22
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3244, 15.9554, 1.5019]
  normal: [-0.0061, -0.9992, 0.0391]
  orientation: [0.693131, -0.002105, -0.002189, 0.720805]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1748.0
  last_seen: 1748.0
  observations:
  - text: '3.404'
    confidence: 0.95
    position: [-6.3244, 15.9554, 1.5019]
    normal: [-0.0061, -0.9992, 0.0391]
    stamp: 1748.0
    reprojection_error_px: 0.164
- id: placard_23
  text: '3.502'
  text_confidence: 1.0
  position: [-4.9764, 7.4438, 1.5021]
  normal: [0.0018, 0.9999, 0.0115]
  orientation: [0.000637, 0.703036, 0.711154, 0.000644]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1790.9
  last_seen: 1790.9
  observations:
  - text: '3.502'
    confidence: 0.96
    position: [-4.9764, 7.4438, 1.5021]
    normal: [0.0018, 0.9999, 0.0115]
    stamp: 1790.9
    reprojection_error_px: 0.019
- id: placard_24
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7758, 15.9567, 1.5022]
  normal: [0.0045, -0.9996, 0.0294]
  orientation: [0.696628, 0.001558, 0.001604, 0.717429]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1927.3
  last_seen: 1927.3
  observations:
  - text: '3.402'
    confidence: 0.96
    position: [-8.7758, 15.9567, 1.5022]
    normal: [0.0045, -0.9996, 0.0294]
    stamp: 1927.3
    reprojection_error_px: 0.186
