format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '3.422'
  text_confidence: 1.0
  position: [16.7265, 15.9695, 1.5066]
  normal: [-0.014, -0.9921, 0.1248]
  orientation: [0.661502, -0.004675, -0.0053, 0.74991]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 16.6
  last_seen: 16.6
  observations:
  - text: '3.422'
    confidence: 0.96
    position: [16.7265, 15.9695, 1.5066]
    normal: [-0.014, -0.9921, 0.1248]
    stamp: 16.6
    reprojection_error_px: 0.0
- id: placard_1
  text: '3.420'
  text_confidence: 1.0
  position: [14.2735, 15.9686, 1.5065]
  normal: [0.0122, -0.9922, 0.1237]
  orientation: [0.661916, 0.004052, 0.004589, 0.749553]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 57.6
  last_seen: 57.6
  observations:
  - text: '3.420'
    confidence: 0.95
    position: [14.2735, 15.9686, 1.5065]
    normal: [0.0122, -0.9922, 0.1237]
    stamp: 57.6
    reprojection_error_px: 0.0
- id: placard_2
  text: '3.418'
  text_confidence: 1.0
  position: [8.9736, 15.9705, 1.507]
  normal: [0.0271, -0.9919, 0.1239]
  orientation: [0.661787, 0.009025, 0.010222, 0.749568]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 123.0
  last_seen: 123.0
  observations:
  - text: '3.418'
    confidence: 0.96
    position: [8.9736, 15.9705, 1.507]
    normal: [0.0271, -0.9919, 0.1239]
    stamp: 123.0
    reprojection_error_px: 0.0
- id: placard_3
  text: 3.414A
  text_confidence: 1.0
  position: [7.6746, 14.6319, 1.5064]
  normal: [0.0116, 0.9922, 0.1239]
  orientation: [0.003864, 0.661838, 0.749624, 0.004377]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 164.8
  last_seen: 164.8
  observations:
  - text: 3.414A
    confidence: 0.82
    position: [7.6746, 14.6319, 1.5064]
    normal: [0.0116, 0.9922, 0.1239]
    stamp: 164.8
    reprojection_error_px: 0.0
- id: placard_4
  text: '3.412'
  text_confidence: 1.0
  position: [4.3738, 14.635, 1.5052]
  normal: [0.024, 0.9903, 0.1365]
  orientation: [0.007966, 0.657024, 0.753773, 0.009139]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 177.6
  last_seen: 177.6
  observations:
  - text: '3.412'
    confidence: 0.96
    position: [4.3738, 14.635, 1.5052]
    normal: [0.024, 0.9903, 0.1365]
    stamp: 177.6
    reprojection_error_px: 0.0
- id: placard_5
  text: 3.414A
  text_confidence: 1.0
  position: [12.7814, 13.2754, 1.5062]
  normal: [0.992, -0.0115, 0.1258]
  orientation: [0.470183, 0.464764, 0.527445, 0.533596]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 298.8
  last_seen: 298.8
  observations:
  - text: 3.414A
    confidence: 0.89
    position: [12.7814, 13.2754, 1.5062]
    normal: [0.992, -0.0115, 0.1258]
    stamp: 298.8
    reprojection_error_px: 0.0
- id: placard_6
  text: 3.414B
  text_confidence: 1.0
  position: [17.9696, 13.275, 1.5063]
  normal: [-0.9912, -0.0071, 0.1319]
  orientation: [0.467513, -0.464189, -0.530057, 0.533853]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 317.4
  last_seen: 317.4
  observations:
  - text: 3.414B
    confidence: 0.89
    position: [17.9696, 13.275, 1.5063]
    normal: [-0.9912, -0.0071, 0.1319]
    stamp: 317.4
    reprojection_error_px: 0.0
- id: placard_7
  text: '3.416'
  text_confidence: 1.0
  position: [6.5238, 15.9693, 1.5063]
  normal: [0.0078, -0.9918, 0.1278]
  orientation: [0.660356, 0.002601, 0.002958, 0.750942]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 380.2
  last_seen: 380.2
  observations:
  - text: '3.416'
    confidence: 0.96
    position: [6.5238, 15.9693, 1.5063]
    normal: [0.0078, -0.9918, 0.1278]
    stamp: 380.2
    reprojection_error_px: 0.0
- id: placard_8
  text: '3.508'
  text_confidence: 1.0
  position: [6.5235, 7.4305, 1.5066]
  normal: [0.0168, 0.9926, 0.12]
  orientation: [0.005623, 0.663303, 0.748303, 0.006343]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 541.4
  last_seen: 541.4
  observations:
  - text: '3.508'
    confidence: 0.96
    position: [6.5235, 7.4305, 1.5066]
    normal: [0.0168, 0.9926, 0.12]
    stamp: 541.4
    reprojection_error_px: 0.0
- id: placard_9
  text: '3.404'
  text_confidence: 1.0
  position: [-6.324, 15.9682, 1.5063]
  normal: [-0.0103, -0.9923, 0.1231]
  orientation: [0.662153, -0.00342, -0.00387, 0.749351]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 621.0
  last_seen: 621.0
  observations:
  - text: '3.404'
    confidence: 0.96
    position: [-6.324, 15.9682, 1.5063]
    normal: [-0.0103, -0.9923, 0.1231]
    stamp: 621.0
    reprojection_error_px: 0.0
- id: placard_10
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7747, 15.9682, 1.5061]
  normal: [-0.0144, -0.9925, 0.1211]
  orientation: [0.662875, -0.004799, -0.005421, 0.748695]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 659.8
  last_seen: 659.8
  observations:
  - text: '3.402'
    confidence: 0.95
    position: [-8.7747, 15.9682, 1.5061]
    normal: [-0.0144, -0.9925, 0.1211]
    stamp: 659.8
    reprojection_error_px: 0.0
- id: placard_11
  text: '3.502'
  text_confidence: 1.0
  position: [-4.9759, 7.432, 1.5058]
  normal: [-0.0036, 0.9964, 0.0845]
  orientation: [-0.001238, 0.676589, 0.736358, -0.001347]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 762.0
  last_seen: 762.0
  observations:
  - text: '3.502'
    confidence: 0.95
    position: [-4.9759, 7.432, 1.5058]
    normal: [-0.0036, 0.9964, 0.0845]
    stamp: 762.0
    reprojection_error_px: 0.0
- id: placard_12
  text: 3.414A
  text_confidence: 1.0
  position: [6.7756, 8.8179, 1.5057]
  normal: [0.0101, -0.9947, 0.1023]
  orientation: [0.669949, 0.003409, 0.003778, 0.74239]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 880.2
  last_seen: 880.2
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [6.7756, 8.8179, 1.5057]
    normal: [0.0101, -0.9947, 0.1023]
    stamp: 880.2
    reprojection_error_px: 0.0
- id: placard_13
  text: '3.512'
  text_confidence: 1.0
  position: [14.1743, 7.4315, 1.5063]
  normal: [0.0057, 0.992, 0.1258]
  orientation: [0.001899, 0.661116, 0.750278, 0.002155]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 932.8
  last_seen: 932.8
  observations:
  - text: '3.512'
    confidence: 0.96
    position: [14.1743, 7.4315, 1.5063]
    normal: [0.0057, 0.992, 0.1258]
    stamp: 932.8
    reprojection_error_px: 0.0
- id: placard_14
  text: '3.510'
  text_confidence: 1.0
  position: [9.1241, 7.4307, 1.5066]
  normal: [0.019, 0.9919, 0.1253]
  orientation: [0.006319, 0.661292, 0.750068, 0.007168]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1026.4
  last_seen: 1026.4
  observations:
  - text: '3.510'
    confidence: 0.95
    position: [9.1241, 7.4307, 1.5066]
    normal: [0.019, 0.9919, 0.1253]
    stamp: 1026.4
    reprojection_error_px: 0.0
- id: placard_15
  text: 3.414B
  text_confidence: 1.0
  position: [25.5757, 8.8183, 1.5062]
  normal: [-0.0025, -0.9922, 0.1244]
  orientation: [0.661669, -0.000845, -0.000957, 0.749795]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1193.2
  last_seen: 1193.2
  observations:
  - text: 3.414B
    confidence: 0.89
    position: [25.5757, 8.8183, 1.5062]
    normal: [-0.0025, -0.9922, 0.1244]
    stamp: 1193.2
    reprojection_error_px: 0.0
- id: placard_16
  text: 3.516B
  text_confidence: 1.0
  position: [25.6756, 7.1189, 1.5064]
  normal: [-0.0127, -0.9923, 0.1233]
  orientation: [0.662084, -0.004246, -0.004806, 0.749402]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1236.6
  last_seen: 1236.6
  observations:
  - text: 3.516B
    confidence: 0.91
    position: [25.6756, 7.1189, 1.5064]
    normal: [-0.0127, -0.9923, 0.1233]
    stamp: 1236.6
    reprojection_error_px: 0.0
- id: placard_17
  text: '3.432'
  text_confidence: 1.0
  position: [32.1249, 15.9675, 1.5062]
  normal: [0.0089, -0.9919, 0.1266]
  orientation: [0.660844, 0.00295, 0.003351, 0.75051]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1432.02
  last_seen: 1432.02
  observations:
  - text: '3.432'
    confidence: 0.95
    position: [32.1249, 15.9675, 1.5062]
    normal: [0.0089, -0.9919, 0.1266]
    stamp: 1432.02
    reprojection_error_px: 0.0
- id: placard_18
  text: '3.428'
  text_confidence: 1.0
  position: [28.1715, 14.6277, 1.5075]
  normal: [0.0343, 0.9925, 0.1174]
  orientation: [0.011468, 0.664223, 0.747335, 0.012903]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1447.42
  last_seen: 1447.42
  observations:
  - text: '3.428'
    confidence: 0.95
    position: [28.1715, 14.6277, 1.5075]
    normal: [0.0343, 0.9925, 0.1174]
    stamp: 1447.42
    reprojection_error_px: 0.0
- id: placard_19
  text: '3.426'
  text_confidence: 1.0
  position: [25.4733, 14.6268, 1.5078]
  normal: [0.0089, 0.9934, 0.1144]
  orientation: [0.002968, 0.665422, 0.746454, 0.00333]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1499.62
  last_seen: 1499.62
  observations:
  - text: '3.426'
    confidence: 0.96
    position: [25.4733, 14.6268, 1.5078]
    normal: [0.0089, 0.9934, 0.1144]
    stamp: 1499.62
    reprojection_error_px: 0.0
- id: placard_20
  text: 3.414B
  text_confidence: 1.0
  position: [24.1735, 14.6307, 1.5066]
  normal: [0.0139, 0.9919, 0.1264]
  orientation: [0.004639, 0.66091, 0.750432, 0.005268]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1508.82
  last_seen: 1508.82
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [24.1735, 14.6307, 1.5066]
    normal: [0.0139, 0.9919, 0.1264]
    stamp: 1508.82
    reprojection_error_px: 0.0
- id: placard_21
  text: '3.430'
  text_confidence: 1.0
  position: [29.4758, 15.9696, 1.5067]
  normal: [-0.0182, -0.9921, 0.1241]
  orientation: [0.661756, -0.006058, -0.006863, 0.749663]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1584.02
  last_seen: 1584.02
  observations:
  - text: '3.430'
    confidence: 0.95
    position: [29.4758, 15.9696, 1.5067]
    normal: [-0.0182, -0.9921, 0.1241]
    stamp: 1584.02
    reprojection_error_px: 0.0
- id: placard_22
  text: 3.516A
  text_confidence: 1.0
  position: [19.4322, 3.6744, 1.5061]
  normal: [0.9919, 0.0002, 0.1274]
  orientation: [0.467014, 0.46713, 0.530956, 0.530824]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1708.42
  last_seen: 1708.42
  observations:
  - text: 3.516A
    confidence: 0.91
    position: [19.4322, 3.6744, 1.5061]
    normal: [0.9919, 0.0002, 0.1274]
    stamp: 1708.42
    reprojection_error_px: 0.0
