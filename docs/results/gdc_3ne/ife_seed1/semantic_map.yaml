format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '3.508'
  text_confidence: 1.0
  position: [6.5243, 7.4423, 1.5025]
  normal: [-0.0031, 0.9995, 0.0321]
  orientation: [-0.001062, 0.69568, 0.718351, -0.001097]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 48.5
  last_seen: 48.5
  observations:
  - text: '3.508'
    confidence: 0.96
    position: [6.5243, 7.4423, 1.5025]
    normal: [-0.0031, 0.9995, 0.0321]
    stamp: 48.5
    reprojection_error_px: 0.25
- id: placard_1
  text: '3.510'
  text_confidence: 1.0
  position: [9.1254, 7.4429, 1.5025]
  normal: [-0.0005, 0.9992, 0.0404]
  orientation: [-0.000177, 0.692673, 0.721251, -0.000184]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 88.0
  last_seen: 88.0
  observations:
  - text: '3.510'
    confidence: 0.96
    position: [9.1254, 7.4429, 1.5025]
    normal: [-0.0005, 0.9992, 0.0404]
    stamp: 88.0
    reprojection_error_px: 0.099
- id: placard_2
  text: 3.414A
  text_confidence: 1.0
  position: [6.7754, 8.8052, 1.5018]
  normal: [0.0045, -0.9995, 0.0325]
  orientation: [0.695518, 0.001577, 0.001629, 0.718505]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 100.3
  last_seen: 100.3
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [6.7754, 8.8052, 1.5018]
    normal: [0.0045, -0.9995, 0.0325]
    stamp: 100.3
    reprojection_error_px: 0.157
- id: placard_3
  text: '3.512'
  text_confidence: 1.0
  position: [14.1749, 7.4442, 1.5019]
  normal: [0.0006, 0.9996, 0.0268]
  orientation: [0.000209, 0.697571, 0.716516, 0.000215]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 122.5
  last_seen: 122.5
  observations:
  - text: '3.512'
    confidence: 0.96
    position: [14.1749, 7.4442, 1.5019]
    normal: [0.0006, 0.9996, 0.0268]
    stamp: 122.5
    reprojection_error_px: 0.058
- id: placard_4
  text: 3.516A
  text_confidence: 1.0
  position: [19.4423, 3.6748, 1.5027]
  normal: [0.9996, -0.007, 0.0288]
  orientation: [0.494467, 0.491013, 0.505372, 0.508928]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 227.3
  last_seen: 227.3
  observations:
  - text: 3.516A
    confidence: 0.85
    position: [19.4423, 3.6748, 1.5027]
    normal: [0.9996, -0.007, 0.0288]
    stamp: 227.3
    reprojection_error_px: 0.21
- id: placard_5
  text: 3.516B
  text_confidence: 1.0
  position: [25.6742, 7.1054, 1.5019]
  normal: [0.0114, -0.9977, 0.0665]
  orientation: [0.683174, 0.003889, 0.004157, 0.730233]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 273.0
  last_seen: 273.0
  observations:
  - text: 3.516B
    confidence: 0.89
    position: [25.6742, 7.1054, 1.5019]
    normal: [0.0114, -0.9977, 0.0665]
    stamp: 273.0
    reprojection_error_px: 0.186
- id: placard_6
  text: 3.414B
  text_confidence: 1.0
  position: [25.568, 8.8117, 1.5042]
  normal: [0.0184, -0.9998, 0.0125]
  orientation: [0.702649, 0.006481, 0.006562, 0.711477]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 285.5
  last_seen: 285.5
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [25.568, 8.8117, 1.5042]
    normal: [0.0184, -0.9998, 0.0125]
    stamp: 285.5
    reprojection_error_px: 0.046
- id: placard_7
  text: '3.428'
  text_confidence: 1.0
  position: [28.1749, 14.6423, 1.5026]
  normal: [0.0007, 0.9995, 0.0313]
  orientation: [0.000247, 0.695949, 0.718091, 0.000255]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 361.5
  last_seen: 361.5
  observations:
  - text: '3.428'
    confidence: 0.95
    position: [28.1749, 14.6423, 1.5026]
    normal: [0.0007, 0.9995, 0.0313]
    stamp: 361.5
    reprojection_error_px: 0.061
- id: placard_8
  text: '3.426'
  text_confidence: 1.0
  position: [25.4739, 14.6354, 1.5047]
  normal: [-0.006, 1.0, -0.0047]
  orientation: [-0.002117, 0.708752, 0.705452, -0.002107]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 374.7
  last_seen: 374.7
  observations:
  - text: '3.426'
    confidence: 0.96
    position: [25.4739, 14.6354, 1.5047]
    normal: [-0.006, 1.0, -0.0047]
    stamp: 374.7
    reprojection_error_px: 0.608
- id: placard_9
  text: '3.430'
  text_confidence: 1.0
  position: [29.4747, 15.9575, 1.5026]
  normal: [-0.0034, -0.9992, 0.0388]
  orientation: [0.693254, -0.001193, -0.00124, 0.720691]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 424.7
  last_seen: 424.7
  observations:
  - text: '3.430'
    confidence: 0.96
    position: [29.4747, 15.9575, 1.5026]
    normal: [-0.0034, -0.9992, 0.0388]
    stamp: 424.7
    reprojection_error_px: 0.095
- id: placard_10
  text: 3.414B
  text_confidence: 1.0
  position: [24.1741, 14.6417, 1.5029]
  normal: [0.0087, 0.9993, 0.0377]
  orientation: [0.003018, 0.69366, 0.72029, 0.003134]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 450.6
  last_seen: 450.6
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [24.1741, 14.6417, 1.5029]
    normal: [0.0087, 0.9993, 0.0377]
    stamp: 450.6
    reprojection_error_px: 0.07
- id: placard_11
  text: '3.422'
  text_confidence: 1.0
  position: [16.7251, 15.9563, 1.5022]
  normal: [0.0019, -0.9993, 0.036]
  orientation: [0.694246, 0.000649, 0.000673, 0.719737]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 503.6
  last_seen: 503.6
  observations:
  - text: '3.422'
    confidence: 0.96
    position: [16.7251, 15.9563, 1.5022]
    normal: [0.0019, -0.9993, 0.036]
    stamp: 503.6
    reprojection_error_px: 0.126
- id: placard_12
  text: 3.414A
  text_confidence: 1.0
  position: [12.7925, 13.2752, 1.5023]
  normal: [0.9985, -0.0158, 0.0521]
  orientation: [0.490635, 0.482928, 0.508787, 0.516907]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 569.6
  last_seen: 569.6
  observations:
  - text: 3.414A
    confidence: 0.92
    position: [12.7925, 13.2752, 1.5023]
    normal: [0.9985, -0.0158, 0.0521]
    stamp: 569.6
    reprojection_error_px: 0.119
- id: placard_13
  text: 3.414B
  text_confidence: 1.0
  position: [17.9571, 13.2743, 1.5023]
  normal: [-0.9994, -0.0049, 0.0343]
  orientation: [0.492559, -0.49014, -0.507249, 0.509752]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 583.6
  last_seen: 583.6
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [17.9571, 13.2743, 1.5023]
    normal: [-0.9994, -0.0049, 0.0343]
    stamp: 583.6
    reprojection_error_px: 0.109
- id: placard_14
  text: '3.420'
  text_confidence: 1.0
  position: [14.274, 15.9555, 1.502]
  normal: [0.0094, -0.9991, 0.042]
  orientation: [0.692093, 0.003268, 0.003408, 0.721793]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 647.7
  last_seen: 647.7
  observations:
  - text: '3.420'
    confidence: 0.96
    position: [14.274, 15.9555, 1.502]
    normal: [0.0094, -0.9991, 0.042]
    stamp: 647.7
    reprojection_error_px: 0.216
- id: placard_15
  text: '3.418'
  text_confidence: 1.0
  position: [8.9728, 15.9603, 1.5035]
  normal: [0.0134, -0.9997, 0.0223]
  orientation: [0.69918, 0.00467, 0.004775, 0.714915]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 695.8
  last_seen: 695.8
  observations:
  - text: '3.418'
    confidence: 0.95
    position: [8.9728, 15.9603, 1.5035]
    normal: [0.0134, -0.9997, 0.0223]
    stamp: 695.8
    reprojection_error_px: 0.059
- id: placard_16
  text: 3.414A
  text_confidence: 1.0
  position: [7.6769, 14.6419, 1.5028]
  normal: [-0.013, 0.9995, 0.0274]
  orientation: [-0.004523, 0.697351, 0.7167, -0.004648]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 738.8
  last_seen: 738.8
  observations:
  - text: 3.414A
    confidence: 0.9
    position: [7.6769, 14.6419, 1.5028]
    normal: [-0.013, 0.9995, 0.0274]
    stamp: 738.8
    reprojection_error_px: 0.057
- id: placard_17
  text: '3.412'
  text_confidence: 1.0
  position: [4.3737, 14.6385, 1.5037]
  normal: [-0.001, 0.9999, 0.0154]
  orientation: [-0.000366, 0.701644, 0.712527, -0.000371]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 753.2
  last_seen: 753.2
  observations:
  - text: '3.412'
    confidence: 0.95
    position: [4.3737, 14.6385, 1.5037]
    normal: [-0.001, 0.9999, 0.0154]
    stamp: 753.2
    reprojection_error_px: 0.072
- id: placard_18
  text: '3.416'
  text_confidence: 1.0
  position: [6.5251, 15.9558, 1.502]
  normal: [-0.0047, -0.9993, 0.0375]
  orientation: [0.693716, -0.001621, -0.001683, 0.720245]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 797.1
  last_seen: 797.1
  observations:
  - text: '3.416'
    confidence: 0.96
    position: [6.5251, 15.9558, 1.502]
    normal: [-0.0047, -0.9993, 0.0375]
    stamp: 797.1
    reprojection_error_px: 0.117
- id: placard_19
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3287, 15.9613, 1.5037]
  normal: [0.0161, -0.9998, 0.0134]
  orientation: [0.702319, 0.005638, 0.005714, 0.711817]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 928.8
  last_seen: 928.8
  observations:
  - text: '3.404'
    confidence: 0.95
    position: [-6.3287, 15.9613, 1.5037]
    normal: [0.0161, -0.9998, 0.0134]
    stamp: 928.8
    reprojection_error_px: 0.162
- id: placard_20
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7756, 15.9566, 1.5023]
  normal: [0.0051, -0.9992, 0.0385]
  orientation: [0.693342, 0.001782, 0.001852, 0.720605]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 941.8
  last_seen: 941.8
  observations:
  - text: '3.402'
    confidence: 0.96
    position: [-8.7756, 15.9566, 1.5023]
    normal: [0.0051, -0.9992, 0.0385]
    stamp: 941.8
    reprojection_error_px: 0.078
- id: placard_21
  text: '3.502'
  text_confidence: 1.0
  position: [-4.9756, 7.4447, 1.5017]
  normal: [-0.0033, 0.9989, 0.046]
  orientation: [-0.001132, 0.690662, 0.723176, -0.001185]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1047.7
  last_seen: 1047.7
  observations:
  - text: '3.502'
    confidence: 0.96
    position: [-4.9756, 7.4447, 1.5017]
    normal: [-0.0033, 0.9989, 0.046]
    stamp: 1047.7
    reprojection_error_px: 0.236
- id: placard_22
  text: '3.432'
  text_confidence: 1.0
  position: [32.1252, 15.9561, 1.5022]
  normal: [0.0045, -0.9984, 0.0559]
  orientation: [0.687045, 0.001551, 0.00164, 0.726611]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1317.5
  last_seen: 1317.5
  observations:
  - text: '3.432'
    confidence: 0.96
    position: [32.1252, 15.9561, 1.5022]
    normal: [0.0045, -0.9984, 0.0559]
    stamp: 1317.5
    reprojection_error_px: 0.181
- id: placard_23
  text: 3.436A
  text_confidence: 1.0
  position: [34.7903, 14.8765, 1.5033]
  normal: [0.9995, -0.0154, 0.0293]
  orientation: [0.496405, 0.488818, 0.503345, 0.511158]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1396.5
  last_seen: 1396.5
  observations:
  - text: 3.436A
    confidence: 0.91
    position: [34.7903, 14.8765, 1.5033]
    normal: [0.9995, -0.0154, 0.0293]
    stamp: 1396.5
    reprojection_error_px: 0.087
- id: placard_24
  text: 3.436B
  text_confidence: 1.0
  position: [37.1337, 7.6691, 1.5046]
  normal: [0.9994, 0.0236, 0.0242]
  orientation: [0.488052, 0.499703, 0.511948, 0.500012]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1567.3
  last_seen: 1567.3
  observations:
  - text: 3.436B
    confidence: 0.9
    position: [37.1337, 7.6691, 1.5046]
    normal: [0.9994, 0.0236, 0.0242]
    stamp: 1567.3
    reprojection_error_px: 0.092
