format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '4.303'
  text_confidence: 1.0
  position: [11.5407, 20.081, 1.4992]
  normal: [0.9811, 0.1938, 0.0]
  orientation: [0.448956, 0.546295, 0.546295, 0.448956]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 13.0
  last_seen: 338.0
  observations:
  - text: '4.303'
    confidence: 0.95
    position: [11.5405, 20.0808, 1.4988]
    normal: [0.997, 0.0776, 0.0]
    stamp: 13.0
    reprojection_error_px: 0.164
  - text: '4.303'
    confidence: 0.89
    position: [11.5409, 20.0812, 1.4995]
    normal: [0.9492, 0.3148, 0.0]
    stamp: 338.0
    reprojection_error_px: 0.343
- id: placard_1
  text: 4.306A
  text_confidence: 1.0
  position: [14.0691, 23.5323, 1.4998]
  normal: [-0.9971, -0.0761, 0.0]
  orientation: [0.518667, -0.480609, -0.480609, 0.518667]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 177.5
  last_seen: 177.5
  observations:
  - text: 4.306A
    confidence: 0.9
    position: [14.0691, 23.5323, 1.4998]
    normal: [-0.9971, -0.0761, 0.0]
    stamp: 177.5
    reprojection_error_px: 0.831
- id: placard_2
  text: '4.303'
  text_confidence: 1.0
  position: [11.1371, 25.1649, 1.4982]
  normal: [0.9971, 0.076, 0.0]
  orientation: [0.480635, 0.518642, 0.518642, 0.480635]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 239.3
  last_seen: 239.3
  observations:
  - text: '4.303'
    confidence: 0.95
    position: [11.1371, 25.1649, 1.4982]
    normal: [0.9971, 0.076, 0.0]
    stamp: 239.3
    reprojection_error_px: 0.344
- id: placard_3
  text: '4.304'
  text_confidence: 1.0
  position: [14.2215, 21.3387, 1.4999]
  normal: [-0.9971, -0.0762, 0.0]
  orientation: [0.518706, -0.480566, -0.480566, 0.518706]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 275.7
  last_seen: 275.7
  observations:
  - text: '4.304'
    confidence: 0.96
    position: [14.2215, 21.3387, 1.4999]
    normal: [-0.9971, -0.0762, 0.0]
    stamp: 275.7
    reprojection_error_px: 0.875
- id: placard_4
  text: '4.308'
  text_confidence: 1.0
  position: [12.7187, 40.4296, 1.4988]
  normal: [-0.9969, -0.079, 0.0]
  orientation: [0.51938, -0.479838, -0.479838, 0.51938]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 565.3
  last_seen: 565.3
  observations:
  - text: '4.308'
    confidence: 0.92
    position: [12.7187, 40.4296, 1.4988]
    normal: [-0.9969, -0.079, 0.0]
    stamp: 565.3
    reprojection_error_px: 0.474
- id: placard_5
  text: 4.602A
  text_confidence: 1.0
  position: [30.9744, 33.629, 1.4984]
  normal: [0.0755, -0.9971, 0.0]
  orientation: [0.706602, 0.026704, 0.026704, 0.706602]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1142.6
  last_seen: 1142.6
  observations:
  - text: 4.602A
    confidence: 0.91
    position: [30.9744, 33.629, 1.4984]
    normal: [0.0755, -0.9971, 0.0]
    stamp: 1142.6
    reprojection_error_px: 0.235
- id: placard_6
  text: '4.806'
  text_confidence: 1.0
  position: [49.5225, 31.4055, 1.4995]
  normal: [-0.9972, -0.0751, 0.0]
  orientation: [0.51843, -0.480864, -0.480864, 0.51843]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1293.8
  last_seen: 1293.8
  observations:
  - text: '4.806'
    confidence: 0.75
    position: [49.5225, 31.4055, 1.4995]
    normal: [-0.9972, -0.0751, 0.0]
    stamp: 1293.8
    reprojection_error_px: 1.626
- id: placard_7
  text: '4.803'
  text_confidence: 1.0
  position: [47.936, 27.3732, 1.5001]
  normal: [0.9971, 0.0757, 0.0]
  orientation: [0.480712, 0.518571, 0.518571, 0.480712]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1347.3
  last_seen: 1347.3
  observations:
  - text: '4.803'
    confidence: 0.96
    position: [47.936, 27.3732, 1.5001]
    normal: [0.9971, 0.0757, 0.0]
    stamp: 1347.3
    reprojection_error_px: 0.509
- id: placard_8
  text: '4.804'
  text_confidence: 1.0
  position: [49.9201, 26.0693, 1.5003]
  normal: [-0.9971, -0.0755, 0.0]
  orientation: [0.518538, -0.480747, -0.480747, 0.518538]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1358.0
  last_seen: 1358.0
  observations:
  - text: '4.804'
    confidence: 0.96
    position: [49.9201, 26.0693, 1.5003]
    normal: [-0.9971, -0.0755, 0.0]
    stamp: 1358.0
    reprojection_error_px: 0.232
- id: placard_9
  text: '4.804'
  text_confidence: 1.0
  position: [50.4724, 18.6398, 1.4991]
  normal: [-0.9972, -0.0749, 0.0]
  orientation: [0.518376, -0.480922, -0.480922, 0.518376]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1457.8
  last_seen: 1457.8
  observations:
  - text: '4.804'
    confidence: 0.73
    position: [50.4724, 18.6398, 1.4991]
    normal: [-0.9972, -0.0749, 0.0]
    stamp: 1457.8
    reprojection_error_px: 1.743
- id: placard_10
  text: '4.803'
  text_confidence: 1.0
  position: [48.388, 21.1886, 1.4986]
  normal: [0.9971, 0.076, 0.0]
  orientation: [0.480624, 0.518653, 0.518653, 0.480624]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1483.3
  last_seen: 1483.3
  observations:
  - text: '4.803'
    confidence: 0.94
    position: [48.388, 21.1886, 1.4986]
    normal: [0.9971, 0.076, 0.0]
    stamp: 1483.3
    reprojection_error_px: 0.095
- id: placard_11
  text: '4.801'
  text_confidence: 1.0
  position: [49.2395, 11.0253, 1.4996]
  normal: [0.9972, 0.0748, 0.0]
  orientation: [0.480945, 0.518355, 0.518355, 0.480945]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1795.8
  last_seen: 1795.8
  observations:
  - text: '4.801'
    confidence: 0.95
    position: [49.2395, 11.0253, 1.4996]
    normal: [0.9972, 0.0748, 0.0]
    stamp: 1795.8
    reprojection_error_px: 0.05
- id: placard_12
  text: '4.802'
  text_confidence: 1.0
  position: [51.1687, 9.5173, 1.5002]
  normal: [-0.9971, -0.0764, 0.0]
  orientation: [0.518753, -0.480515, -0.480515, 0.518753]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1847.3
  last_seen: 1847.3
  observations:
  - text: '4.802'
    confidence: 0.96
    position: [51.1687, 9.5173, 1.5002]
    normal: [-0.9971, -0.0764, 0.0]
    stamp: 1847.3
    reprojection_error_px: 0.319
- id: placard_13
  text: '4.816'
  text_confidence: 1.0
  position: [51.0584, 7.6937, 1.4997]
  normal: [-0.0756, 0.9971, 0.0]
  orientation: [-0.026734, 0.706601, 0.706601, -0.026734]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2262.1
  last_seen: 2262.1
  observations:
  - text: '4.816'
    confidence: 0.96
    position: [51.0584, 7.6937, 1.4997]
    normal: [-0.0756, 0.9971, 0.0]
    stamp: 2262.1
    reprojection_error_px: 1.181
- id: placard_14
  text: '4.808'
  text_confidence: 1.0
  position: [49.1229, 36.6391, 1.5002]
  normal: [-0.9972, -0.0749, 0.0]
  orientation: [0.518396, -0.480901, -0.480901, 0.518396]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 2521.8
  last_seen: 2664.8
  observations:
  - text: '4.808'
    confidence: 0.96
    position: [49.1229, 36.6393, 1.5002]
    normal: [-0.9971, -0.0757, 0.0]
    stamp: 2521.8
    reprojection_error_px: 0.277
  - text: '4.808'
    confidence: 0.0
    position: [49.1233, 36.6345, 1.4999]
    normal: [-0.9982, -0.0596, 0.0]
    stamp: 2664.8
    reprojection_error_px: 0.841
- id: placard_15
  text: 4.805B
  text_confidence: 1.0
  position: [47.2379, 36.6459, 1.5002]
  normal: [0.9971, 0.0759, 0.0]
  orientation: [0.480663, 0.518616, 0.518616, 0.480663]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2616.1
  last_seen: 2616.1
  observations:
  - text: 4.805B
    confidence: 0.92
    position: [47.2379, 36.6459, 1.5002]
    normal: [0.9971, 0.0759, 0.0]
    stamp: 2616.1
    reprojection_error_px: 0.29
- id: placard_16
  text: 4.805B
  text_confidence: 1.0
  position: [46.9388, 40.2335, 1.4992]
  normal: [0.9972, 0.075, 0.0]
  orientation: [0.480879, 0.518416, 0.518416, 0.480879]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2631.1
  last_seen: 2631.1
  observations:
  - text: 4.805B
    confidence: 0.92
    position: [46.9388, 40.2335, 1.4992]
    normal: [0.9972, 0.075, 0.0]
    stamp: 2631.1
    reprojection_error_px: 0.505
- id: placard_17
  text: '4.810'
  text_confidence: 1.0
  position: [48.5204, 44.4662, 1.4988]
  normal: [-0.9968, -0.0793, 0.0]
  orientation: [0.519459, -0.479753, -0.479753, 0.519459]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2761.9
  last_seen: 2761.9
  observations:
  - text: '4.810'
    confidence: 0.74
    position: [48.5204, 44.4662, 1.4988]
    normal: [-0.9968, -0.0793, 0.0]
    stamp: 2761.9
    reprojection_error_px: 1.226
- id: placard_18
  text: 4.807C
  text_confidence: 1.0
  position: [45.4907, 59.3296, 1.5002]
  normal: [0.9971, 0.0767, 0.0]
  orientation: [0.48044, 0.518823, 0.518823, 0.48044]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2932.1
  last_seen: 2932.1
  observations:
  - text: 4.807C
    confidence: 0.9
    position: [45.4907, 59.3296, 1.5002]
    normal: [0.9971, 0.0767, 0.0]
    stamp: 2932.1
    reprojection_error_px: 0.217
- id: placard_19
  text: '4.812'
  text_confidence: 1.0
  position: [47.2692, 60.7181, 1.4996]
  normal: [-0.9972, -0.0752, 0.0]
  orientation: [0.518467, -0.480824, -0.480824, 0.518467]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2948.1
  last_seen: 2948.1
  observations:
  - text: '4.812'
    confidence: 0.96
    position: [47.2692, 60.7181, 1.4996]
    normal: [-0.9972, -0.0752, 0.0]
    stamp: 2948.1
    reprojection_error_px: 1.181
- id: placard_20
  text: '4.809'
  text_confidence: 1.0
  position: [45.2865, 61.8716, 1.4994]
  normal: [0.997, 0.0778, 0.0]
  orientation: [0.480166, 0.519076, 0.519076, 0.480166]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3041.9
  last_seen: 3041.9
  observations:
  - text: '4.809'
    confidence: 0.96
    position: [45.2865, 61.8716, 1.4994]
    normal: [0.997, 0.0778, 0.0]
    stamp: 3041.9
    reprojection_error_px: 1.409
- id: placard_21
  text: 4.811B
  text_confidence: 1.0
  position: [45.0881, 64.8647, 1.4995]
  normal: [0.9971, 0.0759, 0.0]
  orientation: [0.480658, 0.518621, 0.518621, 0.480658]
  width: 0.151
  height: 0.051
  n_observations: 2
  first_seen: 3279.8
  last_seen: 6850.3
  observations:
  - text: 4.811B
    confidence: 0.91
    position: [45.0881, 64.8642, 1.4987]
    normal: [0.9971, 0.0761, 0.0]
    stamp: 3279.8
    reprojection_error_px: 0.068
  - text: 4.811B
    confidence: 0.87
    position: [45.0881, 64.8652, 1.5003]
    normal: [0.9971, 0.0757, 0.0]
    stamp: 6850.3
    reprojection_error_px: 0.195
- id: placard_22
  text: '4.818'
  text_confidence: 1.0
  position: [46.4282, 68.3313, 1.4997]
  normal: [0.0762, -0.9971, 0.0]
  orientation: [0.706592, 0.026965, 0.026965, 0.706592]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3380.5
  last_seen: 3380.5
  observations:
  - text: '4.818'
    confidence: 0.96
    position: [46.4282, 68.3313, 1.4997]
    normal: [0.0762, -0.9971, 0.0]
    stamp: 3380.5
    reprojection_error_px: 1.021
- id: placard_23
  text: '4.814'
  text_confidence: 1.0
  position: [46.9775, 64.4066, 1.4987]
  normal: [-0.9971, -0.0765, 0.0]
  orientation: [0.518778, -0.480488, -0.480488, 0.518778]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3496.8
  last_seen: 3496.8
  observations:
  - text: '4.814'
    confidence: 0.96
    position: [46.9775, 64.4066, 1.4987]
    normal: [-0.9971, -0.0765, 0.0]
    stamp: 3496.8
    reprojection_error_px: 0.19
- id: placard_24
  text: '4.305'
  text_confidence: 1.0
  position: [8.4901, 59.9633, 1.4989]
  normal: [0.9971, 0.0755, 0.0]
  orientation: [0.48076, 0.518527, 0.518527, 0.48076]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4754.2
  last_seen: 4754.2
  observations:
  - text: '4.305'
    confidence: 0.95
    position: [8.4901, 59.9633, 1.4989]
    normal: [0.9971, 0.0755, 0.0]
    stamp: 4754.2
    reprojection_error_px: 0.787
- id: placard_25
  text: '4.305'
  text_confidence: 1.0
  position: [8.1893, 63.902, 1.5002]
  normal: [0.9971, 0.0759, 0.0]
  orientation: [0.48065, 0.518628, 0.518628, 0.48065]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4768.9
  last_seen: 4768.9
  observations:
  - text: '4.305'
    confidence: 0.96
    position: [8.1893, 63.902, 1.5002]
    normal: [0.9971, 0.0759, 0.0]
    stamp: 4768.9
    reprojection_error_px: 0.246
- id: placard_26
  text: '4.314'
  text_confidence: 1.0
  position: [8.7471, 65.9754, 1.4988]
  normal: [0.0768, -0.9971, 0.0]
  orientation: [0.706585, 0.027157, 0.027157, 0.706585]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4776.2
  last_seen: 4776.2
  observations:
  - text: '4.314'
    confidence: 0.96
    position: [8.7471, 65.9754, 1.4988]
    normal: [0.0768, -0.9971, 0.0]
    stamp: 4776.2
    reprojection_error_px: 0.181
- id: placard_27
  text: '4.310'
  text_confidence: 1.0
  position: [11.9729, 50.853, 1.4987]
  normal: [-0.9971, -0.0761, 0.0]
  orientation: [0.518677, -0.480598, -0.480598, 0.518677]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5190.6
  last_seen: 5190.6
  observations:
  - text: '4.310'
    confidence: 0.96
    position: [11.9729, 50.853, 1.4987]
    normal: [-0.9971, -0.0761, 0.0]
    stamp: 5190.6
    reprojection_error_px: 0.338
- id: placard_28
  text: 4.301C
  text_confidence: 1.0
  position: [12.3374, 9.7104, 1.4994]
  normal: [0.9971, 0.0756, 0.0]
  orientation: [0.480737, 0.518548, 0.518548, 0.480737]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5632.3
  last_seen: 5632.3
  observations:
  - text: 4.301C
    confidence: 0.89
    position: [12.3374, 9.7104, 1.4994]
    normal: [0.9971, 0.0756, 0.0]
    stamp: 5632.3
    reprojection_error_px: 1.456
- id: placard_29
  text: '4.302'
  text_confidence: 0.0
  position: [15.1709, 9.1722, 1.4983]
  normal: [-0.9969, -0.079, 0.0]
  orientation: [0.519379, -0.479839, -0.479839, 0.519379]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5956.7
  last_seen: 5956.7
  observations:
  - text: '4.302'
    confidence: 0.0
    position: [15.1709, 9.1722, 1.4983]
    normal: [-0.9969, -0.079, 0.0]
    stamp: 5956.7
    reprojection_error_px: 0.042
