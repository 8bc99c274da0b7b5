format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '3.508'
  text_confidence: 1.0
  position: [6.5248, 7.4429, 1.5024]
  normal: [-0.0104, 0.9993, 0.0345]
  orientation: [-0.003612, 0.694775, 0.719209, -0.003739]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 48.4
  last_seen: 48.4
  observations:
  - text: '3.508'
    confidence: 0.96
    position: [6.5248, 7.4429, 1.5024]
    normal: [-0.0104, 0.9993, 0.0345]
    stamp: 48.4
    reprojection_error_px: 0.154
- id: placard_1
  text: '3.510'
  text_confidence: 1.0
  position: [9.1258, 7.4446, 1.5018]
  normal: [-0.0005, 0.9993, 0.0378]
  orientation: [-0.000169, 0.693612, 0.720348, -0.000176]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 106.2
  last_seen: 106.2
  observations:
  - text: '3.510'
    confidence: 0.96
    position: [9.1258, 7.4446, 1.5018]
    normal: [-0.0005, 0.9993, 0.0378]
    stamp: 106.2
    reprojection_error_px: 0.192
- id: placard_2
  text: 3.414A
  text_confidence: 1.0
  position: [6.7767, 8.8076, 1.5026]
  normal: [-0.0066, -0.9996, 0.0274]
  orientation: [0.697334, -0.002306, -0.00237, 0.716739]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 157.4
  last_seen: 157.4
  observations:
  - text: 3.414A
    confidence: 0.9
    position: [6.7767, 8.8076, 1.5026]
    normal: [-0.0066, -0.9996, 0.0274]
    stamp: 157.4
    reprojection_error_px: 0.066
- id: placard_3
  text: '3.502'
  text_confidence: 1.0
  position: [-4.975, 7.443, 1.5024]
  normal: [-0.0013, 0.9994, 0.0337]
  orientation: [-0.000436, 0.695081, 0.718931, -0.000451]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 253.0
  last_seen: 253.0
  observations:
  - text: '3.502'
    confidence: 0.95
    position: [-4.975, 7.443, 1.5024]
    normal: [-0.0013, 0.9994, 0.0337]
    stamp: 253.0
    reprojection_error_px: 0.078
- id: placard_4
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3412, 15.9798, 1.5058]
  normal: [0.0175, -0.9998, 0.0044]
  orientation: [0.705516, 0.006166, 0.006193, 0.70864]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 346.8
  last_seen: 346.8
  observations:
  - text: '3.404'
    confidence: 0.96
    position: [-6.3412, 15.9798, 1.5058]
    normal: [0.0175, -0.9998, 0.0044]
    stamp: 346.8
    reprojection_error_px: 0.003
- id: placard_5
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7753, 15.9561, 1.5016]
  normal: [-0.0025, -0.9999, -0.0103]
  orientation: [0.710741, -0.000881, -0.000872, 0.703453]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 371.9
  last_seen: 371.9
  observations:
  - text: '3.402'
    confidence: 0.96
    position: [-8.7753, 15.9561, 1.5016]
    normal: [-0.0025, -0.9999, -0.0103]
    stamp: 371.9
    reprojection_error_px: 0.183
- id: placard_6
  text: '3.412'
  text_confidence: 1.0
  position: [4.3727, 14.6485, 1.5009]
  normal: [-0.0068, 0.9999, -0.0091]
  orientation: [-0.002399, 0.710319, 0.703872, -0.002377]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 554.6
  last_seen: 554.6
  observations:
  - text: '3.412'
    confidence: 0.96
    position: [4.3727, 14.6485, 1.5009]
    normal: [-0.0068, 0.9999, -0.0091]
    stamp: 554.6
    reprojection_error_px: 0.039
- id: placard_7
  text: '3.416'
  text_confidence: 1.0
  position: [6.5251, 15.9566, 1.5023]
  normal: [-0.0053, -0.9994, 0.0344]
  orientation: [0.694833, -0.001829, -0.001893, 0.719166]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 587.4
  last_seen: 587.4
  observations:
  - text: '3.416'
    confidence: 0.95
    position: [6.5251, 15.9566, 1.5023]
    normal: [-0.0053, -0.9994, 0.0344]
    stamp: 587.4
    reprojection_error_px: 0.086
- id: placard_8
  text: '3.418'
  text_confidence: 1.0
  position: [8.9759, 15.9584, 1.5029]
  normal: [-0.0108, -0.9994, 0.0337]
  orientation: [0.695095, -0.003755, -0.003884, 0.718897]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 600.1
  last_seen: 600.1
  observations:
  - text: '3.418'
    confidence: 0.96
    position: [8.9759, 15.9584, 1.5029]
    normal: [-0.0108, -0.9994, 0.0337]
    stamp: 600.1
    reprojection_error_px: 0.06
- id: placard_9
  text: 3.414A
  text_confidence: 1.0
  position: [7.6766, 14.6449, 1.5019]
  normal: [-0.0249, 0.999, 0.0363]
  orientation: [-0.008642, 0.694083, 0.719788, -0.008962]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 660.7
  last_seen: 660.7
  observations:
  - text: 3.414A
    confidence: 0.92
    position: [7.6766, 14.6449, 1.5019]
    normal: [-0.0249, 0.999, 0.0363]
    stamp: 660.7
    reprojection_error_px: 0.111
- id: placard_10
  text: '3.420'
  text_confidence: 1.0
  position: [14.2764, 15.958, 1.5027]
  normal: [-0.0175, -0.9995, 0.0273]
  orientation: [0.69736, -0.006089, -0.006257, 0.716668]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 842.7
  last_seen: 842.7
  observations:
  - text: '3.420'
    confidence: 0.95
    position: [14.2764, 15.958, 1.5027]
    normal: [-0.0175, -0.9995, 0.0273]
    stamp: 842.7
    reprojection_error_px: 0.102
- id: placard_11
  text: 3.414A
  text_confidence: 1.0
  position: [12.7939, 13.2747, 1.5022]
  normal: [0.9993, 0.0023, 0.0378]
  orientation: [0.489901, 0.491025, 0.509941, 0.508774]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 891.8
  last_seen: 891.8
  observations:
  - text: 3.414A
    confidence: 0.92
    position: [12.7939, 13.2747, 1.5022]
    normal: [0.9993, 0.0023, 0.0378]
    stamp: 891.8
    reprojection_error_px: 0.073
- id: placard_12
  text: '3.422'
  text_confidence: 1.0
  position: [16.7256, 15.956, 1.502]
  normal: [0.0001, -0.9997, 0.0251]
  orientation: [0.698192, 4.0e-05, 4.1e-05, 0.71591]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 943.0
  last_seen: 943.0
  observations:
  - text: '3.422'
    confidence: 0.95
    position: [16.7256, 15.956, 1.502]
    normal: [0.0001, -0.9997, 0.0251]
    stamp: 943.0
    reprojection_error_px: 0.051
- id: placard_13
  text: 3.414B
  text_confidence: 1.0
  position: [24.1751, 14.6428, 1.5021]
  normal: [0.0274, 0.9994, -0.0191]
  orientation: [0.009778, 0.713776, 0.70024, 0.009593]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1052.1
  last_seen: 1052.1
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [24.1751, 14.6428, 1.5021]
    normal: [0.0274, 0.9994, -0.0191]
    stamp: 1052.1
    reprojection_error_px: 0.296
- id: placard_14
  text: 3.414B
  text_confidence: 1.0
  position: [17.9601, 13.2738, 1.5034]
  normal: [-0.9987, 0.0141, 0.0491]
  orientation: [0.484108, -0.491005, -0.515739, 0.508494]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1166.8
  last_seen: 1166.8
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [17.9601, 13.2738, 1.5034]
    normal: [-0.9987, 0.0141, 0.0491]
    stamp: 1166.8
    reprojection_error_px: 0.078
- id: placard_15
  text: '3.428'
  text_confidence: 1.0
  position: [28.175, 14.6409, 1.503]
  normal: [-0.0005, 0.9998, 0.0216]
  orientation: [-0.000188, 0.699425, 0.714706, -0.000192]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1238.0
  last_seen: 1238.0
  observations:
  - text: '3.428'
    confidence: 0.95
    position: [28.175, 14.6409, 1.503]
    normal: [-0.0005, 0.9998, 0.0216]
    stamp: 1238.0
    reprojection_error_px: 0.05
- id: placard_16
  text: '3.432'
  text_confidence: 1.0
  position: [32.1246, 15.957, 1.5021]
  normal: [0.0067, -0.9999, 0.0074]
  orientation: [0.704468, 0.002361, 0.002378, 0.709728]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1255.7
  last_seen: 1255.7
  observations:
  - text: '3.432'
    confidence: 0.96
    position: [32.1246, 15.957, 1.5021]
    normal: [0.0067, -0.9999, 0.0074]
    stamp: 1255.7
    reprojection_error_px: 0.788
- id: placard_17
  text: '3.430'
  text_confidence: 1.0
  position: [29.4748, 15.9558, 1.502]
  normal: [-0.0016, -0.9993, 0.038]
  orientation: [0.693555, -0.000544, -0.000565, 0.720403]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1298.4
  last_seen: 1298.4
  observations:
  - text: '3.430'
    confidence: 0.96
    position: [29.4748, 15.9558, 1.502]
    normal: [-0.0016, -0.9993, 0.038]
    stamp: 1298.4
    reprojection_error_px: 0.231
- id: placard_18
  text: 3.436A
  text_confidence: 1.0
  position: [34.792, 14.8765, 1.5027]
  normal: [0.9994, -0.0172, 0.0306]
  orientation: [0.496499, 0.488033, 0.503215, 0.511945]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1433.4
  last_seen: 1433.4
  observations:
  - text: 3.436A
    confidence: 0.9
    position: [34.792, 14.8765, 1.5027]
    normal: [0.9994, -0.0172, 0.0306]
    stamp: 1433.4
    reprojection_error_px: 0.091
- id: placard_19
  text: 3.436B
  text_confidence: 1.0
  position: [37.1393, 7.6707, 1.5036]
  normal: [0.9994, 0.0216, 0.0281]
  orientation: [0.487557, 0.498231, 0.512438, 0.50146]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1467.7
  last_seen: 1467.7
  observations:
  - text: 3.436B
    confidence: 0.9
    position: [37.1393, 7.6707, 1.5036]
    normal: [0.9994, 0.0216, 0.0281]
    stamp: 1467.7
    reprojection_error_px: 0.066
- id: placard_20
  text: '3.426'
  text_confidence: 1.0
  position: [25.4742, 14.6376, 1.5041]
  normal: [0.0052, 0.9986, -0.0533]
  orientation: [0.001901, 0.725692, 0.688015, 0.001802]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1636.9
  last_seen: 1636.9
  observations:
  - text: '3.426'
    confidence: 0.94
    position: [25.4742, 14.6376, 1.5041]
    normal: [0.0052, 0.9986, -0.0533]
    stamp: 1636.9
    reprojection_error_px: 0.261
- id: placard_21
  text: 3.414B
  text_confidence: 1.0
  position: [25.5751, 8.8067, 1.5024]
  normal: [-0.0003, -0.9994, 0.0353]
  orientation: [0.694514, -0.000108, -0.000112, 0.71948]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1754.3
  last_seen: 1754.3
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [25.5751, 8.8067, 1.5024]
    normal: [-0.0003, -0.9994, 0.0353]
    stamp: 1754.3
    reprojection_error_px: 0.073
- id: placard_22
  text: 3.516B
  text_confidence: 1.0
  position: [25.6744, 7.1046, 1.5017]
  normal: [0.0126, -0.9978, 0.0648]
  orientation: [0.683816, 0.0043, 0.004588, 0.729628]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1942.3
  last_seen: 1942.3
  observations:
  - text: 3.516B
    confidence: 0.92
    position: [25.6744, 7.1046, 1.5017]
    normal: [0.0126, -0.9978, 0.0648]
    stamp: 1942.3
    reprojection_error_px: 0.11
- id: placard_23
  text: '3.512'
  text_confidence: 1.0
  position: [14.175, 7.44, 1.5033]
  normal: [-0.0083, 0.999, 0.0441]
  orientation: [-0.002876, 0.691339, 0.722519, -0.003006]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1986.8
  last_seen: 1986.8
  observations:
  - text: '3.512'
    confidence: 0.96
    position: [14.175, 7.44, 1.5033]
    normal: [-0.0083, 0.999, 0.0441]
    stamp: 1986.8
    reprojection_error_px: 0.088
- id: placard_24
  text: 3.516A
  text_confidence: 1.0
  position: [19.4426, 3.6748, 1.5025]
  normal: [0.9993, -0.0063, 0.0364]
  orientation: [0.492365, 0.489247, 0.507406, 0.51064]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2107.9
  last_seen: 2107.9
  observations:
  - text: 3.516A
    confidence: 0.92
    position: [19.4426, 3.6748, 1.5025]
    normal: [0.9993, -0.0063, 0.0364]
    stamp: 2107.9
    reprojection_error_px: 0.152
