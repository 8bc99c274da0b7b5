format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '2.305'
  text_confidence: 1.0
  position: [19.3689, 24.2548, 1.504]
  normal: [0.9984, 0.055, -0.0109]
  orientation: [0.488685, 0.516359, 0.510772, 0.483397]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 147.0
  last_seen: 147.0
  observations:
  - text: '2.305'
    confidence: 0.96
    position: [19.3689, 24.2548, 1.504]
    normal: [0.9984, 0.055, -0.0109]
    stamp: 147.0
    reprojection_error_px: 0.047
- id: placard_1
  text: '2.303'
  text_confidence: 1.0
  position: [19.8321, 17.6759, 1.5002]
  normal: [0.9964, 0.077, 0.0351]
  orientation: [0.471827, 0.509714, 0.527952, 0.48871]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 206.6
  last_seen: 206.6
  observations:
  - text: '2.303'
    confidence: 0.96
    position: [19.8321, 17.6759, 1.5002]
    normal: [0.9964, 0.077, 0.0351]
    stamp: 206.6
    reprojection_error_px: 0.207
- id: placard_2
  text: 2.304A
  text_confidence: 1.0
  position: [21.8883, 16.0031, 1.5059]
  normal: [-0.9953, -0.0487, 0.0835]
  orientation: [0.49023, -0.466838, -0.507578, 0.533012]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 222.6
  last_seen: 222.6
  observations:
  - text: 2.304A
    confidence: 0.9
    position: [21.8883, 16.0031, 1.5059]
    normal: [-0.9953, -0.0487, 0.0835]
    stamp: 222.6
    reprojection_error_px: 1.355
- id: placard_3
  text: '2.302'
  text_confidence: 1.0
  position: [22.3971, 8.6241, 1.5071]
  normal: [-0.7563, 0.3849, -0.5291]
  orientation: [-0.45703, 0.745427, 0.413682, -0.253633]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 502.8
  last_seen: 502.8
  observations:
  - text: '2.302'
    confidence: 0.96
    position: [22.3971, 8.6241, 1.5071]
    normal: [-0.7563, 0.3849, -0.5291]
    stamp: 502.8
    reprojection_error_px: 1.121
- id: placard_4
  text: '2.306'
  text_confidence: 1.0
  position: [20.8945, 5.3293, 1.5014]
  normal: [-0.0382, 0.9989, 0.0284]
  orientation: [-0.013331, 0.696878, 0.716935, -0.013715]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 638.1
  last_seen: 638.1
  observations:
  - text: '2.306'
    confidence: 0.96
    position: [20.8945, 5.3293, 1.5014]
    normal: [-0.0382, 0.9989, 0.0284]
    stamp: 638.1
    reprojection_error_px: 0.113
- id: placard_5
  text: '2.301'
  text_confidence: 1.0
  position: [20.4176, 8.0926, 1.5052]
  normal: [0.9973, 0.0532, 0.05]
  orientation: [0.47417, 0.500157, 0.525829, 0.498508]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 694.0
  last_seen: 694.0
  observations:
  - text: '2.301'
    confidence: 0.88
    position: [20.4176, 8.0926, 1.5052]
    normal: [0.9973, 0.0532, 0.05]
    stamp: 694.0
    reprojection_error_px: 1.527
- id: placard_6
  text: '2.905'
  text_confidence: 1.0
  position: [27.1334, 29.7116, 1.5059]
  normal: [-0.0915, 0.9921, -0.0862]
  orientation: [-0.033863, 0.736164, 0.675242, -0.03106]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1353.7
  last_seen: 1353.7
  observations:
  - text: '2.905'
    confidence: 0.6
    position: [27.1334, 29.7116, 1.5059]
    normal: [-0.0915, 0.9921, -0.0862]
    stamp: 1353.7
    reprojection_error_px: 0.837
- id: placard_7
  text: '2.902'
  text_confidence: 1.0
  position: [15.1611, 31.9524, 1.505]
  normal: [0.0903, -0.9929, 0.0776]
  orientation: [0.67841, 0.030792, 0.033283, 0.733283]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1480.0
  last_seen: 1480.0
  observations:
  - text: '2.902'
    confidence: 0.95
    position: [15.1611, 31.9524, 1.505]
    normal: [0.0903, -0.9929, 0.0776]
    stamp: 1480.0
    reprojection_error_px: 0.053
- id: placard_8
  text: '2.902'
  text_confidence: 1.0
  position: [10.2793, 31.5908, 1.5042]
  normal: [0.0772, -0.9949, -0.065]
  orientation: [0.729196, 0.028257, 0.026475, 0.683209]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1919.2
  last_seen: 1919.2
  observations:
  - text: '2.902'
    confidence: 0.95
    position: [10.2793, 31.5908, 1.5042]
    normal: [0.0772, -0.9949, -0.065]
    stamp: 1919.2
    reprojection_error_px: 0.108
- id: placard_9
  text: '2.910'
  text_confidence: 1.0
  position: [8.0665, 30.9934, 1.5051]
  normal: [0.9982, 0.0587, 0.0121]
  orientation: [0.482171, 0.511345, 0.517558, 0.488029]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1927.4
  last_seen: 1927.4
  observations:
  - text: '2.910'
    confidence: 0.96
    position: [8.0665, 30.9934, 1.5051]
    normal: [0.9982, 0.0587, 0.0121]
    stamp: 1927.4
    reprojection_error_px: 0.465
- id: placard_10
  text: '2.901'
  text_confidence: 1.0
  position: [8.5212, 28.5239, 1.5014]
  normal: [-0.1937, 0.9087, -0.3697]
  orientation: [-0.086747, 0.822998, 0.55829, -0.058846]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1938.0
  last_seen: 1938.0
  observations:
  - text: '2.901'
    confidence: 0.96
    position: [8.5212, 28.5239, 1.5014]
    normal: [-0.1937, 0.9087, -0.3697]
    stamp: 1938.0
    reprojection_error_px: 0.553
- id: placard_11
  text: 2.907B
  text_confidence: 1.0
  position: [36.9293, 30.3036, 1.5252]
  normal: [-0.0035, 0.9975, -0.0703]
  orientation: [-0.001278, 0.731523, 0.681815, -0.001191]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2341.0
  last_seen: 2341.0
  observations:
  - text: 2.907B
    confidence: 0.91
    position: [36.9293, 30.3036, 1.5252]
    normal: [-0.0035, 0.9975, -0.0703]
    stamp: 2341.0
    reprojection_error_px: 0.152
- id: placard_12
  text: '2.909'
  text_confidence: 1.0
  position: [45.442, 30.9137, 1.5069]
  normal: [-0.0272, 0.9964, 0.0804]
  orientation: [-0.009242, 0.678035, 0.734903, -0.010018]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2461.9
  last_seen: 2461.9
  observations:
  - text: '2.909'
    confidence: 0.96
    position: [45.442, 30.9137, 1.5069]
    normal: [-0.0272, 0.9964, 0.0804]
    stamp: 2461.9
    reprojection_error_px: 1.161
- id: placard_13
  text: '2.906'
  text_confidence: 1.0
  position: [59.7745, 34.8381, 1.5044]
  normal: [0.0714, -0.9974, -0.006]
  orientation: [0.708778, 0.025351, 0.025199, 0.704526]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2742.8
  last_seen: 2742.8
  observations:
  - text: '2.906'
    confidence: 0.95
    position: [59.7745, 34.8381, 1.5044]
    normal: [0.0714, -0.9974, -0.006]
    stamp: 2742.8
    reprojection_error_px: 0.022
- id: placard_14
  text: '2.906'
  text_confidence: 1.0
  position: [56.2821, 34.5862, 1.5042]
  normal: [0.0699, -0.9974, -0.0162]
  orientation: [0.712364, 0.024944, 0.024544, 0.700938]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3009.9
  last_seen: 3009.9
  observations:
  - text: '2.906'
    confidence: 0.95
    position: [56.2821, 34.5862, 1.5042]
    normal: [0.0699, -0.9974, -0.0162]
    stamp: 3009.9
    reprojection_error_px: 0.275
- id: placard_15
  text: '2.911'
  text_confidence: 1.0
  position: [70.242, 32.5163, 1.5055]
  normal: [-0.0551, 0.9979, 0.0333]
  orientation: [-0.019166, 0.694977, 0.718503, -0.019815]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3047.5
  last_seen: 3047.5
  observations:
  - text: '2.911'
    confidence: 0.76
    position: [70.242, 32.5163, 1.5055]
    normal: [-0.0551, 0.9979, 0.0333]
    stamp: 3047.5
    reprojection_error_px: 1.497
- id: placard_16
  text: '2.913'
  text_confidence: 1.0
  position: [75.3809, 32.8661, 1.5041]
  normal: [-0.0727, 0.9972, -0.0182]
  orientation: [-0.025941, 0.713029, 0.700191, -0.025474]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3079.9
  last_seen: 3079.9
  observations:
  - text: '2.913'
    confidence: 0.64
    position: [75.3809, 32.8661, 1.5041]
    normal: [-0.0727, 0.9972, -0.0182]
    stamp: 3079.9
    reprojection_error_px: 1.207
- id: placard_17
  text: '2.908'
  text_confidence: 1.0
  position: [76.3926, 35.8286, 1.5014]
  normal: [0.2778, -0.782, -0.558]
  orientation: [0.869778, 0.149918, 0.079853, 0.463286]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3104.7
  last_seen: 3104.7
  observations:
  - text: '2.908'
    confidence: 0.81
    position: [76.3926, 35.8286, 1.5014]
    normal: [0.2778, -0.782, -0.558]
    stamp: 3104.7
    reprojection_error_px: 1.631
- id: placard_18
  text: '2.913'
  text_confidence: 1.0
  position: [80.0184, 33.2114, 1.5059]
  normal: [-0.0682, 0.9953, -0.0687]
  orientation: [-0.024983, 0.730562, 0.681991, -0.023322]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3566.7
  last_seen: 3566.7
  observations:
  - text: '2.913'
    confidence: 0.96
    position: [80.0184, 33.2114, 1.5059]
    normal: [-0.0682, 0.9953, -0.0687]
    stamp: 3566.7
    reprojection_error_px: 0.503
- id: placard_19
  text: 2.101C
  text_confidence: 0.0
  position: [69.6353, 54.5732, 1.5142]
  normal: [0.9763, 0.1912, -0.1014]
  orientation: [0.471631, 0.572965, 0.517508, 0.425983]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4470.9
  last_seen: 4470.9
  observations:
  - text: 2.101C
    confidence: 0.0
    position: [69.6353, 54.5732, 1.5142]
    normal: [0.9763, 0.1912, -0.1014]
    stamp: 4470.9
    reprojection_error_px: 0.252
- id: placard_20
  text: '2.102'
  text_confidence: 1.0
  position: [72.1889, 55.3841, 1.5045]
  normal: [-0.9978, -0.0658, 0.0057]
  orientation: [0.514732, -0.481889, -0.484628, 0.517658]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4480.2
  last_seen: 4480.2
  observations:
  - text: '2.102'
    confidence: 0.96
    position: [72.1889, 55.3841, 1.5045]
    normal: [-0.9978, -0.0658, 0.0057]
    stamp: 4480.2
    reprojection_error_px: 0.243
- id: placard_21
  text: '2.104'
  text_confidence: 1.0
  position: [69.8936, 60.3395, 1.5044]
  normal: [0.0581, -0.9981, -0.0209]
  orientation: [0.714171, 0.020781, 0.02035, 0.699366]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4972.3
  last_seen: 4972.3
  observations:
  - text: '2.104'
    confidence: 0.96
    position: [69.8936, 60.3395, 1.5044]
    normal: [0.0581, -0.9981, -0.0209]
    stamp: 4972.3
    reprojection_error_px: 0.447
- id: placard_22
  text: 2.101C
  text_confidence: 1.0
  position: [69.4631, 58.1151, 1.5063]
  normal: [0.9959, 0.0399, 0.0817]
  orientation: [0.469444, 0.488652, 0.530339, 0.509492]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5192.7
  last_seen: 5192.7
  observations:
  - text: 2.101C
    confidence: 0.91
    position: [69.4631, 58.1151, 1.5063]
    normal: [0.9959, 0.0399, 0.0817]
    stamp: 5192.7
    reprojection_error_px: 1.305
- id: placard_23
  text: '2.404'
  text_confidence: 1.0
  position: [40.5439, 58.7563, 1.5064]
  normal: [-0.9959, -0.0794, 0.0436]
  orientation: [0.50804, -0.469153, -0.490066, 0.530685]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6510.5
  last_seen: 6510.5
  observations:
  - text: '2.404'
    confidence: 0.96
    position: [40.5439, 58.7563, 1.5064]
    normal: [-0.9959, -0.0794, 0.0436]
    stamp: 6510.5
    reprojection_error_px: 0.813
- id: placard_24
  text: '2.401'
  text_confidence: 1.0
  position: [37.8183, 61.2765, 1.5067]
  normal: [0.9869, 0.0795, 0.1401]
  orientation: [0.444659, 0.481916, 0.554888, 0.51199]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6523.9
  last_seen: 6523.9
  observations:
  - text: '2.401'
    confidence: 0.96
    position: [37.8183, 61.2765, 1.5067]
    normal: [0.9869, 0.0795, 0.1401]
    stamp: 6523.9
    reprojection_error_px: 0.232
- id: placard_25
  text: '2.406'
  text_confidence: 1.0
  position: [39.6132, 63.7434, 1.5057]
  normal: [0.0553, -0.9961, 0.0693]
  orientation: [0.6819, 0.01892, 0.02028, 0.730919]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6534.7
  last_seen: 6534.7
  observations:
  - text: '2.406'
    confidence: 0.96
    position: [39.6132, 63.7434, 1.5057]
    normal: [0.0553, -0.9961, 0.0693]
    stamp: 6534.7
    reprojection_error_px: 1.171
- id: placard_26
  text: '2.404'
  text_confidence: 1.0
  position: [40.8447, 53.6097, 1.5071]
  normal: [-0.9966, -0.0693, 0.0451]
  orientation: [0.505257, -0.471353, -0.493105, 0.528573]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6807.5
  last_seen: 6807.5
  observations:
  - text: '2.404'
    confidence: 0.95
    position: [40.8447, 53.6097, 1.5071]
    normal: [-0.9966, -0.0693, 0.0451]
    stamp: 6807.5
    reprojection_error_px: 0.972
- id: placard_27
  text: '2.402'
  text_confidence: 1.0
  position: [41.0378, 50.6591, 1.504]
  normal: [-0.9972, -0.0741, -0.0125]
  orientation: [0.521423, -0.484129, -0.478102, 0.514932]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 7223.4
  last_seen: 7223.4
  observations:
  - text: '2.402'
    confidence: 0.95
    position: [41.0378, 50.6591, 1.504]
    normal: [-0.9972, -0.0741, -0.0125]
    stamp: 7223.4
    reprojection_error_px: 0.073
