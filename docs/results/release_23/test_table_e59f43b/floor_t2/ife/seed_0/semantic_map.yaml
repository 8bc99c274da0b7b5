format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '4.303'
  text_confidence: 1.0
  position: [11.5207, 20.0787, 1.5046]
  normal: [0.9968, 0.0777, -0.0178]
  orientation: [0.484442, 0.523679, 0.514415, 0.475872]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 15.3
  last_seen: 15.3
  observations:
  - text: '4.303'
    confidence: 0.96
    position: [11.5207, 20.0787, 1.5046]
    normal: [0.9968, 0.0777, -0.0178]
    stamp: 15.3
    reprojection_error_px: 0.34
- id: placard_1
  text: 4.306A
  text_confidence: 1.0
  position: [14.0876, 23.5354, 1.5046]
  normal: [-0.9973, -0.0687, 0.0272]
  orientation: [0.509826, -0.475908, -0.489023, 0.523875]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 153.8
  last_seen: 153.8
  observations:
  - text: 4.306A
    confidence: 0.78
    position: [14.0876, 23.5354, 1.5046]
    normal: [-0.9973, -0.0687, 0.0272]
    stamp: 153.8
    reprojection_error_px: 1.165
- id: placard_2
  text: '4.303'
  text_confidence: 1.0
  position: [11.1185, 25.1641, 1.5042]
  normal: [0.9967, 0.075, -0.0295]
  orientation: [0.487937, 0.52601, 0.510695, 0.473731]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 216.4
  last_seen: 216.4
  observations:
  - text: '4.303'
    confidence: 0.95
    position: [11.1185, 25.1641, 1.5042]
    normal: [0.9967, 0.075, -0.0295]
    stamp: 216.4
    reprojection_error_px: 0.1
- id: placard_3
  text: '4.308'
  text_confidence: 0.0
  position: [12.7119, 40.4143, 1.4942]
  normal: [-0.9961, -0.0885, 0.0041]
  orientation: [0.520584, -0.476367, -0.47834, 0.522741]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 372.8
  last_seen: 372.8
  observations:
  - text: '4.308'
    confidence: 0.0
    position: [12.7119, 40.4143, 1.4942]
    normal: [-0.9961, -0.0885, 0.0041]
    stamp: 372.8
    reprojection_error_px: 0.148
- id: placard_4
  text: '4.310'
  text_confidence: 1.0
  position: [11.9933, 50.8557, 1.5056]
  normal: [-0.9928, -0.1016, 0.0635]
  orientation: [0.507902, -0.458561, -0.488673, 0.541254]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 643.8
  last_seen: 643.8
  observations:
  - text: '4.310'
    confidence: 0.96
    position: [11.9933, 50.8557, 1.5056]
    normal: [-0.9928, -0.1016, 0.0635]
    stamp: 643.8
    reprojection_error_px: 1.248
- id: placard_5
  text: '4.305'
  text_confidence: 0.0
  position: [8.1913, 63.9065, 1.4972]
  normal: [0.9963, 0.0861, 0.0058]
  orientation: [0.476614, 0.51958, 0.522577, 0.479364]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1150.6
  last_seen: 1150.6
  observations:
  - text: '4.305'
    confidence: 0.0
    position: [8.1913, 63.9065, 1.4972]
    normal: [0.9963, 0.0861, 0.0058]
    stamp: 1150.6
    reprojection_error_px: 0.019
- id: placard_6
  text: '4.314'
  text_confidence: 1.0
  position: [8.7437, 65.9962, 1.5063]
  normal: [0.0893, -0.9909, 0.1009]
  orientation: [0.669809, 0.03011, 0.033318, 0.741174]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1479.1
  last_seen: 1479.1
  observations:
  - text: '4.314'
    confidence: 0.95
    position: [8.7437, 65.9962, 1.5063]
    normal: [0.0893, -0.9909, 0.1009]
    stamp: 1479.1
    reprojection_error_px: 0.549
- id: placard_7
  text: '4.305'
  text_confidence: 1.0
  position: [8.4722, 59.9642, 1.5039]
  normal: [0.9952, 0.0948, -0.0229]
  orientation: [0.48112, 0.529128, 0.517143, 0.470223]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1521.4
  last_seen: 1521.4
  observations:
  - text: '4.305'
    confidence: 0.96
    position: [8.4722, 59.9642, 1.5039]
    normal: [0.9952, 0.0948, -0.0229]
    stamp: 1521.4
    reprojection_error_px: 0.547
- id: placard_8
  text: 4.602A
  text_confidence: 1.0
  position: [30.9732, 33.6477, 1.505]
  normal: [0.0797, -0.9956, 0.0485]
  orientation: [0.689182, 0.027549, 0.02892, 0.723486]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1756.1
  last_seen: 1756.1
  observations:
  - text: 4.602A
    confidence: 0.9
    position: [30.9732, 33.6477, 1.505]
    normal: [0.0797, -0.9956, 0.0485]
    stamp: 1756.1
    reprojection_error_px: 0.69
- id: placard_9
  text: 4.805B
  text_confidence: 1.0
  position: [47.2188, 36.6454, 1.5045]
  normal: [0.9954, 0.0853, -0.0446]
  orientation: [0.48872, 0.532417, 0.509163, 0.467374]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2057.6
  last_seen: 2057.6
  observations:
  - text: 4.805B
    confidence: 0.91
    position: [47.2188, 36.6454, 1.5045]
    normal: [0.9954, 0.0853, -0.0446]
    stamp: 2057.6
    reprojection_error_px: 0.186
- id: placard_10
  text: 4.805E
  text_confidence: 1.0
  position: [46.8951, 40.2232, 1.5119]
  normal: [0.8244, 0.4914, -0.281]
  orientation: [0.395327, 0.695866, 0.521319, 0.296166]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2162.9
  last_seen: 2162.9
  observations:
  - text: 4.805E
    confidence: 0.9
    position: [46.8951, 40.2232, 1.5119]
    normal: [0.8244, 0.4914, -0.281]
    stamp: 2162.9
    reprojection_error_px: 0.651
- id: placard_11
  text: '4.810'
  text_confidence: 1.0
  position: [48.5393, 44.4678, 1.5055]
  normal: [-0.9935, -0.0958, 0.0623]
  orientation: [0.506868, -0.460355, -0.489995, 0.539502]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2373.1
  last_seen: 2373.1
  observations:
  - text: '4.810'
    confidence: 0.96
    position: [48.5393, 44.4678, 1.5055]
    normal: [-0.9935, -0.0958, 0.0623]
    stamp: 2373.1
    reprojection_error_px: 1.43
- id: placard_12
  text: 4.807C
  text_confidence: 1.0
  position: [45.4711, 59.329, 1.5065]
  normal: [0.9882, 0.0664, 0.138]
  orientation: [0.448375, 0.479521, 0.550988, 0.515201]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2536.2
  last_seen: 2536.2
  observations:
  - text: 4.807C
    confidence: 0.83
    position: [45.4711, 59.329, 1.5065]
    normal: [0.9882, 0.0664, 0.138]
    stamp: 2536.2
    reprojection_error_px: 0.296
- id: placard_13
  text: '4.812'
  text_confidence: 1.0
  position: [47.2893, 60.7209, 1.5061]
  normal: [-0.9914, -0.0779, 0.1056]
  orientation: [0.491042, -0.453979, -0.504721, 0.545928]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2551.9
  last_seen: 2551.9
  observations:
  - text: '4.812'
    confidence: 0.96
    position: [47.2893, 60.7209, 1.5061]
    normal: [-0.9914, -0.0779, 0.1056]
    stamp: 2551.9
    reprojection_error_px: 0.888
- id: placard_14
  text: '4.809'
  text_confidence: 1.0
  position: [45.2667, 61.871, 1.5046]
  normal: [0.9966, 0.0796, -0.0207]
  orientation: [0.48462, 0.524864, 0.514121, 0.4747]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2609.1
  last_seen: 2609.1
  observations:
  - text: '4.809'
    confidence: 0.96
    position: [45.2667, 61.871, 1.5046]
    normal: [0.9966, 0.0796, -0.0207]
    stamp: 2609.1
    reprojection_error_px: 0.298
- id: placard_15
  text: '4.808'
  text_confidence: 1.0
  position: [49.1418, 36.6406, 1.5042]
  normal: [-0.9965, -0.0704, -0.0443]
  orientation: [0.528638, -0.492634, -0.471277, 0.50572]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3224.2
  last_seen: 3224.2
  observations:
  - text: '4.808'
    confidence: 0.96
    position: [49.1418, 36.6406, 1.5042]
    normal: [-0.9965, -0.0704, -0.0443]
    stamp: 3224.2
    reprojection_error_px: 0.369
- id: placard_16
  text: '4.806'
  text_confidence: 1.0
  position: [49.542, 31.407, 1.505]
  normal: [-0.9967, -0.0795, 0.0162]
  orientation: [0.515291, -0.475806, -0.483562, 0.523691]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3242.8
  last_seen: 3242.8
  observations:
  - text: '4.806'
    confidence: 0.96
    position: [49.542, 31.407, 1.505]
    normal: [-0.9967, -0.0795, 0.0162]
    stamp: 3242.8
    reprojection_error_px: 0.412
- id: placard_17
  text: '4.803'
  text_confidence: 1.0
  position: [47.9175, 27.3726, 1.5038]
  normal: [0.9915, 0.0966, -0.0866]
  orientation: [0.495308, 0.545888, 0.50047, 0.454098]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3258.4
  last_seen: 3258.4
  observations:
  - text: '4.803'
    confidence: 0.96
    position: [47.9175, 27.3726, 1.5038]
    normal: [0.9915, 0.0966, -0.0866]
    stamp: 3258.4
    reprojection_error_px: 0.222
- id: placard_18
  text: '4.804'
  text_confidence: 1.0
  position: [49.9404, 26.07, 1.5061]
  normal: [-0.9952, -0.0523, 0.0829]
  orientation: [0.491227, -0.46607, -0.506475, 0.533814]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3268.8
  last_seen: 3268.8
  observations:
  - text: '4.804'
    confidence: 0.93
    position: [49.9404, 26.07, 1.5061]
    normal: [-0.9952, -0.0523, 0.0829]
    stamp: 3268.8
    reprojection_error_px: 1.152
- id: placard_19
  text: '4.804'
  text_confidence: 1.0
  position: [50.4924, 18.6426, 1.5059]
  normal: [-0.9925, -0.103, 0.0651]
  orientation: [0.507798, -0.457815, -0.488652, 0.542002]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3428.7
  last_seen: 3428.7
  observations:
  - text: '4.804'
    confidence: 0.95
    position: [50.4924, 18.6426, 1.5059]
    normal: [-0.9925, -0.103, 0.0651]
    stamp: 3428.7
    reprojection_error_px: 1.51
- id: placard_20
  text: '4.803'
  text_confidence: 1.0
  position: [48.2804, 21.1662, 1.5341]
  normal: [0.9856, -0.0031, -0.1692]
  orientation: [0.541509, 0.539795, 0.455012, 0.456457]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3441.8
  last_seen: 3441.8
  observations:
  - text: '4.803'
    confidence: 0.95
    position: [48.2804, 21.1662, 1.5341]
    normal: [0.9856, -0.0031, -0.1692]
    stamp: 3441.8
    reprojection_error_px: 0.361
- id: placard_21
  text: '4.801'
  text_confidence: 1.0
  position: [49.2201, 11.0235, 1.5049]
  normal: [0.9967, 0.0813, -0.0079]
  orientation: [0.481143, 0.52199, 0.517859, 0.477336]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3566.3
  last_seen: 3566.3
  observations:
  - text: '4.801'
    confidence: 0.81
    position: [49.2201, 11.0235, 1.5049]
    normal: [0.9967, 0.0813, -0.0079]
    stamp: 3566.3
    reprojection_error_px: 1.538
- id: placard_22
  text: '4.802'
  text_confidence: 1.0
  position: [51.187, 9.5196, 1.5054]
  normal: [-0.9929, -0.0665, 0.0988]
  orientation: [0.490275, -0.458532, -0.506291, 0.54134]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4390.7
  last_seen: 4390.7
  observations:
  - text: '4.802'
    confidence: 0.95
    position: [51.187, 9.5196, 1.5054]
    normal: [-0.9929, -0.0665, 0.0988]
    stamp: 4390.7
    reprojection_error_px: 1.222
- id: placard_23
  text: '4.816'
  text_confidence: 1.0
  position: [51.0602, 7.6965, 1.4982]
  normal: [-0.0576, 0.9953, 0.0784]
  orientation: [-0.019621, 0.678531, 0.734003, -0.021225]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4464.9
  last_seen: 4464.9
  observations:
  - text: '4.816'
    confidence: 0.79
    position: [51.0602, 7.6965, 1.4982]
    normal: [-0.0576, 0.9953, 0.0784]
    stamp: 4464.9
    reprojection_error_px: 1.246
- id: placard_24
  text: '4.304'
  text_confidence: 1.0
  position: [14.1204, 21.2676, 1.4931]
  normal: [-0.9999, 0.0021, -0.0147]
  orientation: [-0.503119, 0.504192, 0.496846, -0.495789]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 4984.6
  last_seen: 6975.7
  observations:
  - text: '4.304'
    confidence: 0.7
    position: [14.2396, 21.3399, 1.5041]
    normal: [-0.9957, -0.085, -0.0364]
    stamp: 4984.6
    reprojection_error_px: 1.185
  - text: '4.304'
    confidence: 0.87
    position: [14.0245, 21.2094, 1.4843]
    normal: [-0.9974, 0.0722, 0.0029]
    stamp: 6975.7
    reprojection_error_px: 0.011
- id: placard_25
  text: 4.301C
  text_confidence: 1.0
  position: [12.318, 9.71, 1.5045]
  normal: [0.9953, 0.0871, -0.0427]
  orientation: [0.487807, 0.53235, 0.510081, 0.467401]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5111.1
  last_seen: 5111.1
  observations:
  - text: 4.301C
    confidence: 0.9
    position: [12.318, 9.71, 1.5045]
    normal: [0.9953, 0.0871, -0.0427]
    stamp: 5111.1
    reprojection_error_px: 0.447
- id: placard_26
  text: '4.302'
  text_confidence: 0.0
  position: [15.1665, 9.1644, 1.4965]
  normal: [-0.9964, -0.085, 0.0012]
  orientation: [0.520506, -0.477999, -0.478564, 0.521121]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5142.9
  last_seen: 5142.9
  observations:
  - text: '4.302'
    confidence: 0.0
    position: [15.1665, 9.1644, 1.4965]
    normal: [-0.9964, -0.085, 0.0012]
    stamp: 5142.9
    reprojection_error_px: 0.032
- id: placard_27
  text: '4.312'
  text_confidence: 1.0
  position: [14.7083, 4.4111, 1.5087]
  normal: [0.2923, 0.8956, -0.3354]
  orientation: [0.128374, 0.806969, 0.569315, 0.090568]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5418.9
  last_seen: 5418.9
  observations:
  - text: '4.312'
    confidence: 0.96
    position: [14.7083, 4.4111, 1.5087]
    normal: [0.2923, 0.8956, -0.3354]
    stamp: 5418.9
    reprojection_error_px: 0.722
- id: placard_28
  text: '4.814'
  text_confidence: 1.0
  position: [47.0215, 64.3824, 1.5127]
  normal: [-0.9876, -0.1556, -0.0227]
  orientation: [0.543584, -0.464625, -0.454186, 0.531371]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 6389.1
  last_seen: 6726.0
  observations:
  - text: '4.814'
    confidence: 0.94
    position: [47.0007, 64.4041, 1.5066]
    normal: [-0.9987, -0.0483, 0.0144]
    stamp: 6389.1
    reprojection_error_px: 1.348
  - text: '4.814'
    confidence: 0.95
    position: [47.042, 64.3611, 1.5188]
    normal: [-0.9638, -0.2598, -0.0591]
    stamp: 6726.0
    reprojection_error_px: 0.117
- id: placard_29
  text: 4.811B
  text_confidence: 1.0
  position: [45.0681, 64.8631, 1.5057]
  normal: [0.9942, 0.0548, 0.0922]
  orientation: [0.463102, 0.489328, 0.536725, 0.507958]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6480.4
  last_seen: 6480.4
  observations:
  - text: 4.811B
    confidence: 0.91
    position: [45.0681, 64.8631, 1.5057]
    normal: [0.9942, 0.0548, 0.0922]
    stamp: 6480.4
    reprojection_error_px: 0.8
- id: placard_30
  text: '4.818'
  text_confidence: 1.0
  position: [46.4296, 68.362, 1.5072]
  normal: [0.038, -0.9921, 0.1197]
  orientation: [0.663312, 0.012701, 0.014324, 0.748098]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6565.3
  last_seen: 6565.3
  observations:
  - text: '4.818'
    confidence: 0.96
    position: [46.4296, 68.362, 1.5072]
    normal: [0.038, -0.9921, 0.1197]
    stamp: 6565.3
    reprojection_error_px: 0.162
