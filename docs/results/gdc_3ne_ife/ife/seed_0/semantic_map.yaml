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
  position: [24.1742, 14.6319, 1.5059]
  normal: [-0.0017, 0.9945, 0.1051]
  orientation: [-0.000576, 0.668925, 0.743329, -0.00064]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 146.2
  last_seen: 146.2
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [24.1742, 14.6319, 1.5059]
    normal: [-0.0017, 0.9945, 0.1051]
    stamp: 146.2
    reprojection_error_px: 0.53
- id: placard_3
  text: '3.418'
  text_confidence: 1.0
  position: [8.9678, 15.9792, 1.5098]
  normal: [0.0572, -0.9938, 0.0956]
  orientation: [0.672198, 0.019322, 0.021265, 0.739814]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 247.9
  last_seen: 247.9
  observations:
  - text: '3.418'
    confidence: 0.95
    position: [8.9678, 15.9792, 1.5098]
    normal: [0.0572, -0.9938, 0.0956]
    stamp: 247.9
    reprojection_error_px: 0.179
- id: placard_4
  text: '3.416'
  text_confidence: 1.0
  position: [6.5235, 15.969, 1.5066]
  normal: [0.0151, -0.9921, 0.1244]
  orientation: [0.661628, 0.00505, 0.005722, 0.749793]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 260.9
  last_seen: 260.9
  observations:
  - text: '3.416'
    confidence: 0.95
    position: [6.5235, 15.969, 1.5066]
    normal: [0.0151, -0.9921, 0.1244]
    stamp: 260.9
    reprojection_error_px: 0.232
- id: placard_5
  text: '3.412'
  text_confidence: 1.0
  position: [4.3736, 14.6333, 1.5058]
  normal: [0.0214, 0.9913, 0.1298]
  orientation: [0.007125, 0.659578, 0.751559, 0.008119]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 272.7
  last_seen: 272.7
  observations:
  - text: '3.412'
    confidence: 0.96
    position: [4.3736, 14.6333, 1.5058]
    normal: [0.0214, 0.9913, 0.1298]
    stamp: 272.7
    reprojection_error_px: 0.239
- id: placard_6
  text: 3.414A
  text_confidence: 1.0
  position: [7.6765, 14.6313, 1.5064]
  normal: [-0.0142, 0.9921, 0.1249]
  orientation: [-0.00472, 0.661463, 0.749944, -0.005351]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 319.5
  last_seen: 319.5
  observations:
  - text: 3.414A
    confidence: 0.9
    position: [7.6765, 14.6313, 1.5064]
    normal: [-0.0142, 0.9921, 0.1249]
    stamp: 319.5
    reprojection_error_px: 0.218
- id: placard_7
  text: 3.414B
  text_confidence: 1.0
  position: [17.9705, 13.2736, 1.5065]
  normal: [-0.9918, 0.0136, 0.1272]
  orientation: [0.463915, -0.47032, -0.534467, 0.527188]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 376.4
  last_seen: 376.4
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [17.9705, 13.2736, 1.5065]
    normal: [-0.9918, 0.0136, 0.1272]
    stamp: 376.4
    reprojection_error_px: 0.207
- id: placard_8
  text: '3.428'
  text_confidence: 1.0
  position: [28.175, 14.6311, 1.506]
  normal: [-0.0162, 0.996, 0.088]
  orientation: [-0.0055, 0.675255, 0.73754, -0.006007]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 440.5
  last_seen: 440.5
  observations:
  - text: '3.428'
    confidence: 0.96
    position: [28.175, 14.6311, 1.506]
    normal: [-0.0162, 0.996, 0.088]
    stamp: 440.5
    reprojection_error_px: 0.848
- id: placard_9
  text: '3.432'
  text_confidence: 1.0
  position: [32.1263, 15.9684, 1.5063]
  normal: [-0.0118, -0.9915, 0.1294]
  orientation: [0.659744, -0.003914, -0.004458, 0.751467]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 455.9
  last_seen: 455.9
  observations:
  - text: '3.432'
    confidence: 0.96
    position: [32.1263, 15.9684, 1.5063]
    normal: [-0.0118, -0.9915, 0.1294]
    stamp: 455.9
    reprojection_error_px: 0.223
- id: placard_10
  text: '3.430'
  text_confidence: 1.0
  position: [29.4737, 15.9685, 1.5064]
  normal: [0.0096, -0.9923, 0.1237]
  orientation: [0.661921, 0.003191, 0.003613, 0.749558]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 468.9
  last_seen: 468.9
  observations:
  - text: '3.430'
    confidence: 0.96
    position: [29.4737, 15.9685, 1.5064]
    normal: [0.0096, -0.9923, 0.1237]
    stamp: 468.9
    reprojection_error_px: 0.221
- id: placard_11
  text: 3.436B
  text_confidence: 1.0
  position: [37.1128, 7.6624, 1.5111]
  normal: [0.9949, 0.0635, 0.078]
  orientation: [0.464556, 0.495161, 0.535419, 0.502325]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 617.7
  last_seen: 617.7
  observations:
  - text: 3.436B
    confidence: 0.92
    position: [37.1128, 7.6624, 1.5111]
    normal: [0.9949, 0.0635, 0.078]
    stamp: 617.7
    reprojection_error_px: 0.143
- id: placard_12
  text: 3.436A
  text_confidence: 1.0
  position: [34.7698, 14.866, 1.5101]
  normal: [0.9939, 0.0603, 0.0929]
  orientation: [0.461575, 0.490407, 0.538293, 0.506646]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 662.1
  last_seen: 662.1
  observations:
  - text: 3.436A
    confidence: 0.9
    position: [34.7698, 14.866, 1.5101]
    normal: [0.9939, 0.0603, 0.0929]
    stamp: 662.1
    reprojection_error_px: 0.17
- id: placard_13
  text: 3.414B
  text_confidence: 1.0
  position: [25.5764, 8.8182, 1.5048]
  normal: [0.0032, -1.0, 0.001]
  orientation: [0.706737, 0.001121, 0.001122, 0.707474]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 815.0
  last_seen: 815.0
  observations:
  - text: 3.414B
    confidence: 0.9
    position: [25.5764, 8.8182, 1.5048]
    normal: [0.0032, -1.0, 0.001]
    stamp: 815.0
    reprojection_error_px: 0.627
- id: placard_14
  text: 3.516B
  text_confidence: 1.0
  position: [25.6691, 7.1267, 1.5087]
  normal: [0.0481, -0.9935, 0.1029]
  orientation: [0.669528, 0.016201, 0.017964, 0.742393]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 880.0
  last_seen: 880.0
  observations:
  - text: 3.516B
    confidence: 0.91
    position: [25.6691, 7.1267, 1.5087]
    normal: [0.0481, -0.9935, 0.1029]
    stamp: 880.0
    reprojection_error_px: 0.189
- id: placard_15
  text: '3.426'
  text_confidence: 1.0
  position: [25.4728, 14.6266, 1.5078]
  normal: [0.013, 0.9934, 0.1138]
  orientation: [0.004344, 0.665654, 0.746232, 0.00487]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 962.9
  last_seen: 962.9
  observations:
  - text: '3.426'
    confidence: 0.96
    position: [25.4728, 14.6266, 1.5078]
    normal: [0.013, 0.9934, 0.1138]
    stamp: 962.9
    reprojection_error_px: 0.195
- id: placard_16
  text: '3.512'
  text_confidence: 1.0
  position: [14.1743, 7.4305, 1.5066]
  normal: [0.0085, 0.992, 0.1257]
  orientation: [0.002843, 0.661173, 0.750221, 0.003226]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1038.0
  last_seen: 1038.0
  observations:
  - text: '3.512'
    confidence: 0.96
    position: [14.1743, 7.4305, 1.5066]
    normal: [0.0085, 0.992, 0.1257]
    stamp: 1038.0
    reprojection_error_px: 0.216
- id: placard_17
  text: 3.516A
  text_confidence: 1.0
  position: [19.4304, 3.675, 1.5065]
  normal: [0.9919, -0.0089, 0.1264]
  orientation: [0.469441, 0.465229, 0.528257, 0.53304]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1135.4
  last_seen: 1135.4
  observations:
  - text: 3.516A
    confidence: 0.9
    position: [19.4304, 3.675, 1.5065]
    normal: [0.9919, -0.0089, 0.1264]
    stamp: 1135.4
    reprojection_error_px: 0.206
- id: placard_18
  text: '3.510'
  text_confidence: 1.0
  position: [9.1254, 7.4312, 1.5064]
  normal: [0.0017, 0.9929, 0.1188]
  orientation: [0.000577, 0.663766, 0.74794, 0.00065]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1186.7
  last_seen: 1186.7
  observations:
  - text: '3.510'
    confidence: 0.95
    position: [9.1254, 7.4312, 1.5064]
    normal: [0.0017, 0.9929, 0.1188]
    stamp: 1186.7
    reprojection_error_px: 0.211
- id: placard_19
  text: '3.508'
  text_confidence: 1.0
  position: [6.5238, 7.4316, 1.5063]
  normal: [0.0116, 0.9913, 0.1311]
  orientation: [0.003853, 0.659132, 0.752005, 0.004395]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1199.4
  last_seen: 1199.4
  observations:
  - text: '3.508'
    confidence: 0.95
    position: [6.5238, 7.4316, 1.5063]
    normal: [0.0116, 0.9913, 0.1311]
    stamp: 1199.4
    reprojection_error_px: 0.226
- id: placard_20
  text: 3.414A
  text_confidence: 1.0
  position: [6.7748, 8.8186, 1.5063]
  normal: [0.0129, -0.9918, 0.1268]
  orientation: [0.660743, 0.004287, 0.00487, 0.750585]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1250.5
  last_seen: 1250.5
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [6.7748, 8.8186, 1.5063]
    normal: [0.0129, -0.9918, 0.1268]
    stamp: 1250.5
    reprojection_error_px: 0.236
- id: placard_21
  text: '3.502'
  text_confidence: 1.0
  position: [-4.9767, 7.4316, 1.5064]
  normal: [0.0175, 0.9925, 0.1213]
  orientation: [0.005855, 0.662815, 0.748731, 0.006614]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1408.3
  last_seen: 1408.3
  observations:
  - text: '3.502'
    confidence: 0.96
    position: [-4.9767, 7.4316, 1.5064]
    normal: [0.0175, 0.9925, 0.1213]
    stamp: 1408.3
    reprojection_error_px: 0.247
- id: placard_22
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3254, 15.9693, 1.5062]
  normal: [0.0132, -0.9911, 0.1325]
  orientation: [0.6586, 0.004376, 0.005, 0.752464]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1531.9
  last_seen: 1531.9
  observations:
  - text: '3.404'
    confidence: 0.96
    position: [-6.3254, 15.9693, 1.5062]
    normal: [0.0132, -0.9911, 0.1325]
    stamp: 1531.9
    reprojection_error_px: 0.201
- id: placard_23
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7767, 15.9697, 1.5068]
  normal: [0.0167, -0.9926, 0.1202]
  orientation: [0.663237, 0.005575, 0.006291, 0.748362]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1544.3
  last_seen: 1544.3
  observations:
  - text: '3.402'
    confidence: 0.96
    position: [-8.7767, 15.9697, 1.5068]
    normal: [0.0167, -0.9926, 0.1202]
    stamp: 1544.3
    reprojection_error_px: 0.212
- id: placard_24
  text: 3.414A
  text_confidence: 1.0
  position: [12.7803, 13.2752, 1.5064]
  normal: [0.9915, -0.0106, 0.1296]
  orientation: [0.46895, 0.46397, 0.528577, 0.534251]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1773.1
  last_seen: 1773.1
  observations:
  - text: 3.414A
    confidence: 0.89
    position: [12.7803, 13.2752, 1.5064]
    normal: [0.9915, -0.0106, 0.1296]
    stamp: 1773.1
    reprojection_error_px: 0.209
