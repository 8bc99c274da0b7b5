format_version: 1
frame_id: map
placards:
- id: placard_0
  text: '3.508'
  text_confidence: 1.0
  position: [6.5253, 7.4441, 1.502]
  normal: [-0.0034, 0.9993, 0.0362]
  orientation: [-0.001184, 0.694183, 0.719796, -0.001228]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 48.1
  last_seen: 48.1
  observations:
  - text: '3.508'
    confidence: 0.96
    position: [6.5253, 7.4441, 1.502]
    normal: [-0.0034, 0.9993, 0.0362]
    stamp: 48.1
    reprojection_error_px: 0.154
- id: placard_1
  text: '3.510'
  text_confidence: 1.0
  position: [9.1263, 7.4417, 1.5027]
  normal: [-0.0025, 0.9998, 0.0184]
  orientation: [-0.000883, 0.700565, 0.713588, -0.000899]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 87.4
  last_seen: 87.4
  observations:
  - text: '3.510'
    confidence: 0.96
    position: [9.1263, 7.4417, 1.5027]
    normal: [-0.0025, 0.9998, 0.0184]
    stamp: 87.4
    reprojection_error_px: 0.054
- id: placard_2
  text: 3.414A
  text_confidence: 1.0
  position: [6.7747, 8.8079, 1.5027]
  normal: [0.0091, -0.9995, 0.0305]
  orientation: [0.696217, 0.003158, 0.003256, 0.717817]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 99.4
  last_seen: 99.4
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [6.7747, 8.8079, 1.5027]
    normal: [0.0091, -0.9995, 0.0305]
    stamp: 99.4
    reprojection_error_px: 0.191
- id: placard_3
  text: '3.512'
  text_confidence: 1.0
  position: [14.175, 7.4424, 1.5025]
  normal: [0.0069, 0.9995, 0.0311]
  orientation: [0.002403, 0.696006, 0.718028, 0.002479]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 120.9
  last_seen: 120.9
  observations:
  - text: '3.512'
    confidence: 0.96
    position: [14.175, 7.4424, 1.5025]
    normal: [0.0069, 0.9995, 0.0311]
    stamp: 120.9
    reprojection_error_px: 0.313
- id: placard_4
  text: 3.436A
  text_confidence: 1.0
  position: [34.7903, 14.8735, 1.5031]
  normal: [0.9992, 0.0143, 0.036]
  orientation: [0.487388, 0.494434, 0.512554, 0.505249]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 381.1
  last_seen: 381.1
  observations:
  - text: 3.436A
    confidence: 0.89
    position: [34.7903, 14.8735, 1.5031]
    normal: [0.9992, 0.0143, 0.036]
    stamp: 381.1
    reprojection_error_px: 0.135
- id: placard_5
  text: '3.432'
  text_confidence: 1.0
  position: [32.1252, 15.9591, 1.5024]
  normal: [-0.0019, -0.9994, -0.035]
  orientation: [0.719364, -0.000695, -0.000671, 0.694633]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 397.0
  last_seen: 397.0
  observations:
  - text: '3.432'
    confidence: 0.94
    position: [32.1252, 15.9591, 1.5024]
    normal: [-0.0019, -0.9994, -0.035]
    stamp: 397.0
    reprojection_error_px: 0.267
- id: placard_6
  text: '3.430'
  text_confidence: 1.0
  position: [29.4737, 15.958, 1.5026]
  normal: [0.004, -0.9997, 0.0246]
  orientation: [0.698346, 0.001396, 0.00143, 0.715758]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 533.0
  last_seen: 533.0
  observations:
  - text: '3.430'
    confidence: 0.96
    position: [29.4737, 15.958, 1.5026]
    normal: [0.004, -0.9997, 0.0246]
    stamp: 533.0
    reprojection_error_px: 0.226
- id: placard_7
  text: '3.426'
  text_confidence: 1.0
  position: [25.4738, 14.6384, 1.5038]
  normal: [-0.0026, 0.9999, 0.0125]
  orientation: [-0.000912, 0.702678, 0.711507, -0.000923]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 548.9
  last_seen: 548.9
  observations:
  - text: '3.426'
    confidence: 0.96
    position: [25.4738, 14.6384, 1.5038]
    normal: [-0.0026, 0.9999, 0.0125]
    stamp: 548.9
    reprojection_error_px: 0.222
- id: placard_8
  text: 3.414B
  text_confidence: 1.0
  position: [24.1742, 14.6423, 1.5026]
  normal: [0.0034, 0.9994, 0.0339]
  orientation: [0.001167, 0.695006, 0.719002, 0.001207]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 558.7
  last_seen: 558.7
  observations:
  - text: 3.414B
    confidence: 0.92
    position: [24.1742, 14.6423, 1.5026]
    normal: [0.0034, 0.9994, 0.0339]
    stamp: 558.7
    reprojection_error_px: 0.105
- id: placard_9
  text: '3.422'
  text_confidence: 1.0
  position: [16.7248, 15.9538, 1.5013]
  normal: [0.0129, -0.999, 0.0419]
  orientation: [0.692112, 0.004483, 0.004675, 0.721761]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 613.8
  last_seen: 613.8
  observations:
  - text: '3.422'
    confidence: 0.96
    position: [16.7248, 15.9538, 1.5013]
    normal: [0.0129, -0.999, 0.0419]
    stamp: 613.8
    reprojection_error_px: 0.089
- id: placard_10
  text: '3.418'
  text_confidence: 1.0
  position: [8.9735, 15.9582, 1.5027]
  normal: [0.016, -0.9994, 0.0318]
  orientation: [0.695747, 0.005572, 0.005752, 0.718243]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 671.7
  last_seen: 671.7
  observations:
  - text: '3.418'
    confidence: 0.96
    position: [8.9735, 15.9582, 1.5027]
    normal: [0.016, -0.9994, 0.0318]
    stamp: 671.7
    reprojection_error_px: 0.155
- id: placard_11
  text: 3.414A
  text_confidence: 1.0
  position: [7.6755, 14.6437, 1.5022]
  normal: [0.0048, 0.9993, 0.0372]
  orientation: [0.00166, 0.693837, 0.720128, 0.001723]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 715.2
  last_seen: 715.2
  observations:
  - text: 3.414A
    confidence: 0.91
    position: [7.6755, 14.6437, 1.5022]
    normal: [0.0048, 0.9993, 0.0372]
    stamp: 715.2
    reprojection_error_px: 0.089
- id: placard_12
  text: '3.412'
  text_confidence: 1.0
  position: [4.3738, 14.6361, 1.5048]
  normal: [-0.0079, 0.9998, 0.0201]
  orientation: [-0.002775, 0.699946, 0.714185, -0.002832]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 728.9
  last_seen: 728.9
  observations:
  - text: '3.412'
    confidence: 0.96
    position: [4.3738, 14.6361, 1.5048]
    normal: [-0.0079, 0.9998, 0.0201]
    stamp: 728.9
    reprojection_error_px: 0.165
- id: placard_13
  text: 3.414A
  text_confidence: 1.0
  position: [12.7949, 13.2749, 1.5018]
  normal: [0.9991, -0.0059, 0.0422]
  orientation: [0.490771, 0.487899, 0.50894, 0.511936]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 845.5
  last_seen: 845.5
  observations:
  - text: 3.414A
    confidence: 0.9
    position: [12.7949, 13.2749, 1.5018]
    normal: [0.9991, -0.0059, 0.0422]
    stamp: 845.5
    reprojection_error_px: 0.095
- id: placard_14
  text: 3.414B
  text_confidence: 1.0
  position: [25.5754, 8.8039, 1.5015]
  normal: [0.0009, -0.9987, 0.0503]
  orientation: [0.689086, 0.00032, 0.000336, 0.724679]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 928.7
  last_seen: 928.7
  observations:
  - text: 3.414B
    confidence: 0.9
    position: [25.5754, 8.8039, 1.5015]
    normal: [0.0009, -0.9987, 0.0503]
    stamp: 928.7
    reprojection_error_px: 0.135
- id: placard_15
  text: '3.428'
  text_confidence: 1.0
  position: [28.1751, 14.6415, 1.5028]
  normal: [-0.0042, 0.9994, 0.0336]
  orientation: [-0.001461, 0.695139, 0.718872, -0.001511]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 987.3
  last_seen: 987.3
  observations:
  - text: '3.428'
    confidence: 0.95
    position: [28.1751, 14.6415, 1.5028]
    normal: [-0.0042, 0.9994, 0.0336]
    stamp: 987.3
    reprojection_error_px: 0.1
- id: placard_16
  text: '3.416'
  text_confidence: 1.0
  position: [6.5248, 15.9564, 1.5022]
  normal: [-0.0016, -0.9993, 0.0366]
  orientation: [0.694029, -0.000544, -0.000565, 0.719946]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1426.7
  last_seen: 1426.7
  observations:
  - text: '3.416'
    confidence: 0.95
    position: [6.5248, 15.9564, 1.5022]
    normal: [-0.0016, -0.9993, 0.0366]
    stamp: 1426.7
    reprojection_error_px: 0.094
- id: placard_17
  text: '3.502'
  text_confidence: 1.0
  position: [-4.976, 7.4438, 1.5022]
  normal: [0.007, 0.9995, 0.0306]
  orientation: [0.002453, 0.696214, 0.717826, 0.00253]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1596.8
  last_seen: 1596.8
  observations:
  - text: '3.502'
    confidence: 0.96
    position: [-4.976, 7.4438, 1.5022]
    normal: [0.007, 0.9995, 0.0306]
    stamp: 1596.8
    reprojection_error_px: 0.143
- id: placard_18
  text: '3.404'
  text_confidence: 1.0
  position: [-6.3246, 15.9574, 1.5023]
  normal: [-0.0012, -0.9995, 0.0325]
  orientation: [0.69552, -0.000433, -0.000447, 0.718506]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1712.2
  last_seen: 1712.2
  observations:
  - text: '3.404'
    confidence: 0.96
    position: [-6.3246, 15.9574, 1.5023]
    normal: [-0.0012, -0.9995, 0.0325]
    stamp: 1712.2
    reprojection_error_px: 0.13
- id: placard_19
  text: '3.402'
  text_confidence: 1.0
  position: [-8.7759, 15.9582, 1.5028]
  normal: [0.004, -0.9996, 0.0283]
  orientation: [0.697023, 0.00141, 0.00145, 0.717045]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1734.4
  last_seen: 1734.4
  observations:
  - text: '3.402'
    confidence: 0.95
    position: [-8.7759, 15.9582, 1.5028]
    normal: [0.004, -0.9996, 0.0283]
    stamp: 1734.4
    reprojection_error_px: 0.185
