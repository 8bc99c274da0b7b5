format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '3.508'
  text_confidence: 1.0
  position: [6.5245, 7.451, 1.4999]
  normal: [-0.0002, 1.0, 0.0]
  orientation: [-7.5e-05, 0.707107, 0.707107, -7.5e-05]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 64.5
  last_seen: 64.5
  observations:
  - text: '3.508'
    confidence: 0.96
    position: [6.5245, 7.451, 1.4999]
    normal: [-0.0002, 1.0, 0.0]
    stamp: 64.5
    reprojection_error_px: 0.08
- id: placard_1
  text: '3.510'
  text_confidence: 1.0
  position: [9.1256, 7.4509, 1.4999]
  normal: [0.0005, 1.0, 0.0]
  orientation: [0.00017, 0.707107, 0.707107, 0.00017]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 122.5
  last_seen: 122.5
  observations:
  - text: '3.510'
    confidence: 0.95
    position: [9.1256, 7.4509, 1.4999]
    normal: [0.0005, 1.0, 0.0]
    stamp: 122.5
    reprojection_error_px: 0.065
- id: placard_2
  text: 3.414A
  text_confidence: 1.0
  position: [6.7754, 8.7991, 1.4995]
  normal: [0.0004, -1.0, 0.0]
  orientation: [0.707107, 0.000143, 0.000143, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 188.1
  last_seen: 188.1
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [6.7754, 8.7991, 1.4995]
    normal: [0.0004, -1.0, 0.0]
    stamp: 188.1
    reprojection_error_px: 0.08
- id: placard_3
  text: '3.512'
  text_confidence: 1.0
  position: [14.1746, 7.451, 1.4998]
  normal: [-0.0005, 1.0, 0.0]
  orientation: [-0.000193, 0.707107, 0.707107, -0.000193]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 310.0
  last_seen: 310.0
  observations:
  - text: '3.512'
    confidence: 0.95
    position: [14.1746, 7.451, 1.4998]
    normal: [-0.0005, 1.0, 0.0]
    stamp: 310.0
    reprojection_error_px: 0.061
- id: placard_4
  text: 3.516A
  text_confidence: 1.0
  position: [19.451, 3.6746, 1.4999]
  normal: [1.0, 0.0002, 0.0]
  orientation: [0.499954, 0.500046, 0.500046, 0.499954]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 512.7
  last_seen: 512.7
  observations:
  - text: 3.516A
    confidence: 0.92
    position: [19.451, 3.6746, 1.4999]
    normal: [1.0, 0.0002, 0.0]
    stamp: 512.7
    reprojection_error_px: 0.093
- id: placard_5
  text: 3.516B
  text_confidence: 1.0
  position: [25.6746, 7.099, 1.4997]
  normal: [0.001, -1.0, 0.0]
  orientation: [0.707107, 0.000357, 0.000357, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 536.3
  last_seen: 536.3
  observations:
  - text: 3.516B
    confidence: 0.92
    position: [25.6746, 7.099, 1.4997]
    normal: [0.001, -1.0, 0.0]
    stamp: 536.3
    reprojection_error_px: 0.537
- id: placard_6
  text: 3.414B
  text_confidence: 1.0
  position: [25.5755, 8.799, 1.4998]
  normal: [-0.001, -1.0, 0.0]
  orientation: [0.707107, -0.000365, -0.000365, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 549.9
  last_seen: 549.9
  observations:
  - text: 3.414B
    confidence: 0.85
    position: [25.5755, 8.799, 1.4998]
    normal: [-0.001, -1.0, 0.0]
    stamp: 549.9
    reprojection_error_px: 0.026
- id: placard_7
  text: 3.414B
  text_confidence: 1.0
  position: [17.949, 13.2745, 1.4999]
  normal: [-1.0, -0.0002, 0.0]
  orientation: [0.500048, -0.499952, -0.499952, 0.500048]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 721.2
  last_seen: 721.2
  observations:
  - text: 3.414B
    confidence: 0.25
    position: [17.949, 13.2745, 1.4999]
    normal: [-1.0, -0.0002, 0.0]
    stamp: 721.2
    reprojection_error_px: 0.062
- id: placard_8
  text: 3.414A
  text_confidence: 1.0
  position: [12.801, 13.2745, 1.4999]
  normal: [1.0, -0.0001, 0.0]
  orientation: [0.500017, 0.499983, 0.499983, 0.500017]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 747.1
  last_seen: 747.1
  observations:
  - text: 3.414A
    confidence: 0.88
    position: [12.801, 13.2745, 1.4999]
    normal: [1.0, -0.0001, 0.0]
    stamp: 747.1
    reprojection_error_px: 0.121
- id: placard_9
  text: '3.416'
  text_confidence: 1.0
  position: [6.5243, 15.949, 1.4998]
  normal: [-0.0016, -1.0, 0.0]
  orientation: [0.707107, -0.00056, -0.00056, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 796.7
  last_seen: 796.7
  observations:
  - text: '3.416'
    confidence: 0.95
    position: [6.5243, 15.949, 1.4998]
    normal: [-0.0016, -1.0, 0.0]
    stamp: 796.7
    reprojection_error_px: 0.076
- id: placard_10
  text: '3.418'
  text_confidence: 1.0
  position: [8.9755, 15.949, 1.5]
  normal: [0.0009, -1.0, 0.0]
  orientation: [0.707107, 0.000328, 0.000328, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 825.1
  last_seen: 825.1
  observations:
  - text: '3.418'
    confidence: 0.95
    position: [8.9755, 15.949, 1.5]
    normal: [0.0009, -1.0, 0.0]
    stamp: 825.1
    reprojection_error_px: 0.085
- id: placard_11
  text: 3.414A
  text_confidence: 1.0
  position: [7.6745, 14.651, 1.4999]
  normal: [0.0004, 1.0, 0.0]
  orientation: [0.000125, 0.707107, 0.707107, 0.000125]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 876.9
  last_seen: 876.9
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [7.6745, 14.651, 1.4999]
    normal: [0.0004, 1.0, 0.0]
    stamp: 876.9
    reprojection_error_px: 0.013
- id: placard_12
  text: '3.412'
  text_confidence: 1.0
  position: [4.374, 14.653, 1.4996]
  normal: [0.0004, 1.0, 0.0]
  orientation: [0.000137, 0.707107, 0.707107, 0.000137]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 890.8
  last_seen: 890.8
  observations:
  - text: '3.412'
    confidence: 0.95
    position: [4.374, 14.653, 1.4996]
    normal: [0.0004, 1.0, 0.0]
    stamp: 890.8
    reprojection_error_px: 0.028
- id: placard_13
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3245, 15.949, 1.4998]
  normal: [0.0003, -1.0, 0.0]
  orientation: [0.707107, 0.000123, 0.000123, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1125.5
  last_seen: 1125.5
  observations:
  - text: '3.404'
    confidence: 0.96
    position: [-6.3245, 15.949, 1.4998]
    normal: [0.0003, -1.0, 0.0]
    stamp: 1125.5
    reprojection_error_px: 0.056
- id: placard_14
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7754, 15.949, 1.4999]
  normal: [0.0006, -1.0, 0.0]
  orientation: [0.707107, 0.0002, 0.0002, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1140.9
  last_seen: 1140.9
  observations:
  - text: '3.402'
    confidence: 0.96
    position: [-8.7754, 15.949, 1.4999]
    normal: [0.0006, -1.0, 0.0]
    stamp: 1140.9
    reprojection_error_px: 0.116
- id: placard_15
  text: '3.502'
  text_confidence: 1.0
  position: [-4.9756, 7.451, 1.4998]
  normal: [-0.0011, 1.0, 0.0]
  orientation: [-0.000402, 0.707107, 0.707107, -0.000402]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1348.8
  last_seen: 1348.8
  observations:
  - text: '3.502'
    confidence: 0.95
    position: [-4.9756, 7.451, 1.4998]
    normal: [-0.0011, 1.0, 0.0]
    stamp: 1348.8
    reprojection_error_px: 0.062
- id: placard_16
  text: '3.420'
  text_confidence: 1.0
  position: [14.2749, 15.949, 1.4998]
  normal: [-0.0002, -1.0, 0.0]
  orientation: [0.707107, -8.0e-05, -8.0e-05, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 1465.2
  last_seen: 2190.2
  observations:
  - text: '3.420'
    confidence: 0.96
    position: [14.2745, 15.949, 1.4999]
    normal: [-0.0002, -1.0, 0.0]
    stamp: 1465.2
    reprojection_error_px: 0.04
  - text: '3.420'
    confidence: 0.96
    position: [14.2753, 15.949, 1.4998]
    normal: [-0.0002, -1.0, 0.0]
    stamp: 2190.2
    reprojection_error_px: 0.046
- id: placard_17
  text: '3.422'
  text_confidence: 1.0
  position: [16.7254, 15.949, 1.4999]
  normal: [0.0001, -1.0, 0.0]
  orientation: [0.707107, 4.8e-05, 4.8e-05, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1478.2
  last_seen: 1478.2
  observations:
  - text: '3.422'
    confidence: 0.95
    position: [16.7254, 15.949, 1.4999]
    normal: [0.0001, -1.0, 0.0]
    stamp: 1478.2
    reprojection_error_px: 0.096
- id: placard_18
  text: 3.414B
  text_confidence: 1.0
  position: [24.1747, 14.651, 1.4999]
  normal: [-0.0004, 1.0, 0.0]
  orientation: [-0.000155, 0.707107, 0.707107, -0.000155]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1602.4
  last_seen: 1602.4
  observations:
  - text: 3.414B
    confidence: 0.89
    position: [24.1747, 14.651, 1.4999]
    normal: [-0.0004, 1.0, 0.0]
    stamp: 1602.4
    reprojection_error_px: 0.439
- id: placard_19
  text: '3.426'
  text_confidence: 1.0
  position: [25.4739, 14.6529, 1.4996]
  normal: [0.0004, 1.0, 0.0]
  orientation: [0.000154, 0.707107, 0.707107, 0.000154]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1611.7
  last_seen: 1611.7
  observations:
  - text: '3.426'
    confidence: 0.95
    position: [25.4739, 14.6529, 1.4996]
    normal: [0.0004, 1.0, 0.0]
    stamp: 1611.7
    reprojection_error_px: 0.173
- id: placard_20
  text: '3.428'
  text_confidence: 1.0
  position: [28.1743, 14.651, 1.4999]
  normal: [0.0017, 1.0, 0.0]
  orientation: [0.000587, 0.707107, 0.707107, 0.000587]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1669.9
  last_seen: 1669.9
  observations:
  - text: '3.428'
    confidence: 0.96
    position: [28.1743, 14.651, 1.4999]
    normal: [0.0017, 1.0, 0.0]
    stamp: 1669.9
    reprojection_error_px: 0.112
- id: placard_21
  text: '3.430'
  text_confidence: 1.0
  position: [29.4752, 15.9491, 1.5]
  normal: [0.0066, -1.0, 0.0]
  orientation: [0.707103, 0.002332, 0.002332, 0.707103]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 1725.7
  last_seen: 2563.2
  observations:
  - text: '3.430'
    confidence: 0.96
    position: [29.4748, 15.949, 1.4999]
    normal: [0.0007, -1.0, 0.0]
    stamp: 1725.7
    reprojection_error_px: 0.095
  - text: '3.430'
    confidence: 0.96
    position: [29.4756, 15.9491, 1.5]
    normal: [0.0125, -0.9999, 0.0]
    stamp: 2563.2
    reprojection_error_px: 0.018
- id: placard_22
  text: '3.432'
  text_confidence: 1.0
  position: [32.1252, 15.949, 1.4999]
  normal: [-0.0009, -1.0, 0.0]
  orientation: [0.707107, -0.000335, -0.000335, 0.707107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1777.8
  last_seen: 1777.8
  observations:
  - text: '3.432'
    confidence: 0.96
    position: [32.1252, 15.949, 1.4999]
    normal: [-0.0009, -1.0, 0.0]
    stamp: 1777.8
    reprojection_error_px: 0.46
- id: placard_23
  text: 3.436A
  text_confidence: 1.0
  position: [34.801, 14.8747, 1.4999]
  normal: [1.0, -0.0003, 0.0]
  orientation: [0.500076, 0.499924, 0.499924, 0.500076]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1966.9
  last_seen: 1966.9
  observations:
  - text: 3.436A
    confidence: 0.92
    position: [34.801, 14.8747, 1.4999]
    normal: [1.0, -0.0003, 0.0]
    stamp: 1966.9
    reprojection_error_px: 0.228
- id: placard_24
  text: 3.436B
  text_confidence: 1.0
  position: [37.1509, 7.6746, 1.4999]
  normal: [1.0, -0.0002, 0.0]
  orientation: [0.500039, 0.499961, 0.499961, 0.500039]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1999.7
  last_seen: 1999.7
  observations:
  - text: 3.436B
    confidence: 0.81
    position: [37.1509, 7.6746, 1.4999]
    normal: [1.0, -0.0002, 0.0]
    stamp: 1999.7
    reprojection_error_px: 0.089
