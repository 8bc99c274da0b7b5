format_version: 1
frame_id: map
placards:
- id: placard_0
  text: 3.414B
  text_confidence: 1.0
  position: [24.1872, 14.6153, 1.5069]
  normal: [-0.1286, 0.9833, 0.1288]
  orientation: [-0.042877, 0.658596, 0.749687, -0.048808]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2398.8
  last_seen: 2398.8
  observations:
  - text: 3.414B
    confidence: 0.91
    position: [24.1872, 14.6153, 1.5069]
    normal: [-0.1286, 0.9833, 0.1288]
    stamp: 2398.8
    reprojection_error_px: 0.193
- id: placard_1
  text: '3.426'
  text_confidence: 0.0
  position: [25.4623, 14.5908, 1.5104]
  normal: [-0.4671, 0.8562, -0.2208]
  orientation: [-0.193082, 0.75704, 0.604826, -0.15426]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2409.5
  last_seen: 2409.5
  observations:
  - text: '3.426'
    confidence: 0.0
    position: [25.4623, 14.5908, 1.5104]
    normal: [-0.4671, 0.8562, -0.2208]
    stamp: 2409.5
    reprojection_error_px: 0.152
- id: placard_2
  text: '3.430'
  text_confidence: 1.0
  position: [29.4804, 15.9787, 1.5089]
  normal: [-0.0552, -0.9923, 0.1105]
  orientation: [0.666627, -0.018518, -0.020692, 0.744874]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2587.8
  last_seen: 2587.8
  observations:
  - text: '3.430'
    confidence: 0.96
    position: [29.4804, 15.9787, 1.5089]
    normal: [-0.0552, -0.9923, 0.1105]
    stamp: 2587.8
    reprojection_error_px: 0.177
- id: placard_3
  text: '3.428'
  text_confidence: 1.0
  position: [28.1981, 14.5665, 1.5235]
  normal: [0.0885, 0.9946, -0.0536]
  orientation: [0.032207, 0.725102, 0.68721, 0.030524]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2605.8
  last_seen: 2605.8
  observations:
  - text: '3.428'
    confidence: 0.96
    position: [28.1981, 14.5665, 1.5235]
    normal: [0.0885, 0.9946, -0.0536]
    stamp: 2605.8
    reprojection_error_px: 0.198
- id: placard_4
  text: 3.516B
  text_confidence: 1.0
  position: [25.687, 7.1512, 1.5094]
  normal: [-0.0827, -0.9914, 0.1014]
  orientation: [0.669702, -0.027884, -0.030872, 0.741464]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2766.3
  last_seen: 2766.3
  observations:
  - text: 3.516B
    confidence: 0.92
    position: [25.687, 7.1512, 1.5094]
    normal: [-0.0827, -0.9914, 0.1014]
    stamp: 2766.3
    reprojection_error_px: 0.098
- id: placard_5
  text: 3.414A
  text_confidence: 1.0
  position: [12.729, 13.3004, 1.5129]
  normal: [0.9957, -0.0821, 0.0425]
  orientation: [0.508974, 0.468738, 0.489081, 0.531064]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3483.1
  last_seen: 3483.1
  observations:
  - text: 3.414A
    confidence: 0.87
    position: [12.729, 13.3004, 1.5129]
    normal: [0.9957, -0.0821, 0.0425]
    stamp: 3483.1
    reprojection_error_px: 0.16
- id: placard_6
  text: '3.512'
  text_confidence: 0.0
  position: [14.1683, 7.4848, 1.4937]
  normal: [-0.0875, 0.9599, 0.2664]
  orientation: [-0.027518, 0.605018, 0.794914, -0.036155]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3659.4
  last_seen: 3659.4
  observations:
  - text: '3.512'
    confidence: 0.0
    position: [14.1683, 7.4848, 1.4937]
    normal: [-0.0875, 0.9599, 0.2664]
    stamp: 3659.4
    reprojection_error_px: 0.205
- id: placard_7
  text: '3.510'
  text_confidence: 1.0
  position: [9.1013, 7.3991, 1.5149]
  normal: [0.0663, 0.9966, 0.0496]
  orientation: [0.022901, 0.688985, 0.724014, 0.024065]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3723.0
  last_seen: 3723.0
  observations:
  - text: '3.510'
    confidence: 0.95
    position: [9.1013, 7.3991, 1.5149]
    normal: [0.0663, 0.9966, 0.0496]
    stamp: 3723.0
    reprojection_error_px: 0.16
- id: placard_8
  text: 3.414A
  text_confidence: 1.0
  position: [6.7541, 8.8641, 1.5122]
  normal: [0.0913, -0.9938, 0.0642]
  orientation: [0.683318, 0.031331, 0.033411, 0.728683]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3755.5
  last_seen: 3755.5
  observations:
  - text: 3.414A
    confidence: 0.9
    position: [6.7541, 8.8641, 1.5122]
    normal: [0.0913, -0.9938, 0.0642]
    stamp: 3755.5
    reprojection_error_px: 0.043
- id: placard_9
  text: 3.414A
  text_confidence: 1.0
  position: [7.6798, 14.6, 1.5098]
  normal: [-0.057, 0.9969, 0.054]
  orientation: [-0.019649, 0.687451, 0.725668, -0.020741]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 4565.1
  last_seen: 6962.1
  observations:
  - text: 3.414A
    confidence: 0.08
    position: [7.6132, 14.4963, 1.5127]
    normal: [0.0791, 0.9965, 0.0284]
    stamp: 4565.1
    reprojection_error_px: 0.006
  - text: 3.414A
    confidence: 0.91
    position: [7.6856, 14.6091, 1.5095]
    normal: [-0.0689, 0.996, 0.0563]
    stamp: 6962.1
    reprojection_error_px: 0.586
- id: placard_10
  text: '3.404'
  text_confidence: 0.0
  position: [-6.3152, 15.8917, 1.4897]
  normal: [-0.0032, -0.9617, 0.274]
  orientation: [0.602485, -0.000996, -0.00132, 0.798128]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5027.5
  last_seen: 5027.5
  observations:
  - text: '3.404'
    confidence: 0.0
    position: [-6.3152, 15.8917, 1.4897]
    normal: [-0.0032, -0.9617, 0.274]
    stamp: 5027.5
    reprojection_error_px: 0.177
- id: placard_11
  text: '3.502'
  text_confidence: 0.0
  position: [-4.9737, 7.4507, 1.5001]
  normal: [-0.1536, 0.9707, 0.1851]
  orientation: [-0.050025, 0.63637, 0.767393, -0.060325]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 5397.2
  last_seen: 5405.7
  observations:
  - text: '3.502'
    confidence: 0.0
    position: [-4.9638, 7.4318, 1.5036]
    normal: [-0.2061, 0.9686, 0.139]
    stamp: 5397.2
    reprojection_error_px: 0.092
  - text: '3.502'
    confidence: 0.0
    position: [-4.9836, 7.4697, 1.4967]
    normal: [-0.1002, 0.968, 0.2302]
    stamp: 5405.7
    reprojection_error_px: 0.333
- id: placard_12
  text: '3.308'
  text_confidence: 1.0
  position: [6.5233, 7.5223, 1.4951]
  normal: [0.3773, 0.9228, -0.0777]
  orientation: [0.141567, 0.720275, 0.666341, 0.130967]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5765.6
  last_seen: 5765.6
  observations:
  - text: '3.308'
    confidence: 0.61
    position: [6.5233, 7.5223, 1.4951]
    normal: [0.3773, 0.9228, -0.0777]
    stamp: 5765.6
    reprojection_error_px: 0.045
- id: placard_13
  text: 3.516A
  text_confidence: 1.0
  position: [19.3909, 3.6964, 1.5115]
  normal: [0.9949, -0.0751, 0.0669]
  orientation: [0.500817, 0.464452, 0.496653, 0.535539]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 6058.3
  last_seen: 6066.6
  observations:
  - text: 3.516A
    confidence: 0.0
    position: [19.4842, 3.6741, 1.4942]
    normal: [0.9642, 0.06, 0.2585]
    stamp: 6058.3
    reprojection_error_px: 0.249
  - text: 3.516A
    confidence: 0.9
    position: [19.3857, 3.6976, 1.5125]
    normal: [0.995, -0.0825, 0.0562]
    stamp: 6066.6
    reprojection_error_px: 0.057
- id: placard_14
  text: '3.432'
  text_confidence: 0.0
  position: [32.1078, 15.9803, 1.5054]
  normal: [0.6873, -0.5959, -0.4154]
  orientation: [0.765261, 0.349377, 0.224541, 0.491826]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6345.5
  last_seen: 6345.5
  observations:
  - text: '3.432'
    confidence: 0.0
    position: [32.1078, 15.9803, 1.5054]
    normal: [0.6873, -0.5959, -0.4154]
    stamp: 6345.5
    reprojection_error_px: 0.217
- id: placard_15
  text: 3.436A
  text_confidence: 1.0
  position: [34.7628, 14.8775, 1.507]
  normal: [0.9912, -0.0514, 0.1219]
  orientation: [0.480524, 0.456233, 0.515692, 0.543148]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 6804.1
  last_seen: 6804.1
  observations:
  - text: 3.436A
    confidence: 0.91
    position: [34.7628, 14.8775, 1.507]
    normal: [0.9912, -0.0514, 0.1219]
    stamp: 6804.1
    reprojection_error_px: 0.12
