format_version: 1
frame_id: map
placards:
- id: placard_0
  text: 2.904A
  text_confidence: 1.0
  position: [19.6607, 32.1683, 1.5002]
  normal: [0.0649, -0.9979, 0.0]
  orientation: [0.706734, 0.022949, 0.022949, 0.706734]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 12.2
  last_seen: 12.2
  observations:
  - text: 2.904A
    confidence: 0.91
    position: [19.6607, 32.1683, 1.5002]
    normal: [0.0649, -0.9979, 0.0]
    stamp: 12.2
    reprojection_error_px: 0.234
- id: placard_1
  text: '2.903'
  text_confidence: 1.0
  position: [17.7024, 29.1364, 1.4988]
  normal: [-0.0615, 0.9981, 0.0]
  orientation: [-0.021769, 0.706772, 0.706772, -0.021769]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 24.8
  last_seen: 24.8
  observations:
  - text: '2.903'
    confidence: 0.66
    position: [17.7024, 29.1364, 1.4988]
    normal: [-0.0615, 0.9981, 0.0]
    stamp: 24.8
    reprojection_error_px: 1.299
- id: placard_2
  text: '2.902'
  text_confidence: 1.0
  position: [15.1663, 31.9226, 1.4989]
  normal: [0.0641, -0.9979, 0.0]
  orientation: [0.706744, 0.022657, 0.022657, 0.706744]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 58.5
  last_seen: 58.5
  observations:
  - text: '2.902'
    confidence: 0.96
    position: [15.1663, 31.9226, 1.4989]
    normal: [0.0641, -0.9979, 0.0]
    stamp: 58.5
    reprojection_error_px: 0.641
- id: placard_3
  text: '2.905'
  text_confidence: 1.0
  position: [27.1318, 29.7365, 1.4985]
  normal: [-0.0663, 0.9978, 0.0]
  orientation: [-0.023443, 0.706718, 0.706718, -0.023443]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 295.6
  last_seen: 295.6
  observations:
  - text: '2.905'
    confidence: 0.96
    position: [27.1318, 29.7365, 1.4985]
    normal: [-0.0663, 0.9978, 0.0]
    stamp: 295.6
    reprojection_error_px: 0.609
- id: placard_4
  text: '2.404'
  text_confidence: 1.0
  position: [40.8197, 53.6039, 1.4991]
  normal: [-0.9978, -0.0669, 0.0]
  orientation: [0.516452, -0.482988, -0.482988, 0.516452]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 776.2
  last_seen: 776.2
  observations:
  - text: '2.404'
    confidence: 0.96
    position: [40.8197, 53.6039, 1.4991]
    normal: [-0.9978, -0.0669, 0.0]
    stamp: 776.2
    reprojection_error_px: 1.283
- id: placard_5
  text: '2.401'
  text_confidence: 1.0
  position: [37.8386, 61.2789, 1.4989]
  normal: [0.9979, 0.065, 0.0]
  orientation: [0.483475, 0.515996, 0.515996, 0.483475]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1082.9
  last_seen: 1082.9
  observations:
  - text: '2.401'
    confidence: 0.72
    position: [37.8386, 61.2789, 1.4989]
    normal: [0.9979, 0.065, 0.0]
    stamp: 1082.9
    reprojection_error_px: 1.311
- id: placard_6
  text: '2.404'
  text_confidence: 1.0
  position: [40.5218, 58.7468, 1.5001]
  normal: [-0.998, -0.0638, 0.0]
  orientation: [0.515703, -0.483787, -0.483787, 0.515703]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1096.1
  last_seen: 1096.1
  observations:
  - text: '2.404'
    confidence: 0.95
    position: [40.5218, 58.7468, 1.5001]
    normal: [-0.998, -0.0638, 0.0]
    stamp: 1096.1
    reprojection_error_px: 0.186
- id: placard_7
  text: '2.402'
  text_confidence: 1.0
  position: [41.0201, 50.6622, 1.499]
  normal: [-0.998, -0.0632, 0.0]
  orientation: [0.515546, -0.483955, -0.483955, 0.515546]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1230.3
  last_seen: 1230.3
  observations:
  - text: '2.402'
    confidence: 0.96
    position: [41.0201, 50.6622, 1.499]
    normal: [-0.998, -0.0632, 0.0]
    stamp: 1230.3
    reprojection_error_px: 1.007
- id: placard_8
  text: '2.909'
  text_confidence: 1.0
  position: [45.4431, 30.9367, 1.4991]
  normal: [-0.0626, 0.998, 0.0]
  orientation: [-0.022149, 0.70676, 0.70676, -0.022149]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1553.8
  last_seen: 1553.8
  observations:
  - text: '2.909'
    confidence: 0.96
    position: [45.4431, 30.9367, 1.4991]
    normal: [-0.0626, 0.998, 0.0]
    stamp: 1553.8
    reprojection_error_px: 0.59
- id: placard_9
  text: '2.906'
  text_confidence: 1.0
  position: [56.2821, 34.5683, 1.4987]
  normal: [0.0654, -0.9979, 0.0]
  orientation: [0.706728, 0.023133, 0.023133, 0.706728]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 1790.1
  last_seen: 1790.1
  observations:
  - text: '2.906'
    confidence: 0.96
    position: [56.2821, 34.5683, 1.4987]
    normal: [0.0654, -0.9979, 0.0]
    stamp: 1790.1
    reprojection_error_px: 0.233
- id: placard_10
  text: '2.906'
  text_confidence: 1.0
  position: [59.7732, 34.8193, 1.4991]
  normal: [0.0638, -0.998, 0.0]
  orientation: [0.706747, 0.022568, 0.022568, 0.706747]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2045.2
  last_seen: 2045.2
  observations:
  - text: '2.906'
    confidence: 0.66
    position: [59.7732, 34.8193, 1.4991]
    normal: [0.0638, -0.998, 0.0]
    stamp: 2045.2
    reprojection_error_px: 1.408
- id: placard_11
  text: '2.911'
  text_confidence: 1.0
  position: [70.2415, 32.5364, 1.4991]
  normal: [-0.0613, 0.9981, 0.0]
  orientation: [-0.021684, 0.706774, 0.706774, -0.021684]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2075.8
  last_seen: 2075.8
  observations:
  - text: '2.911'
    confidence: 0.94
    position: [70.2415, 32.5364, 1.4991]
    normal: [-0.0613, 0.9981, 0.0]
    stamp: 2075.8
    reprojection_error_px: 1.843
- id: placard_12
  text: '2.913'
  text_confidence: 1.0
  position: [75.3799, 32.8838, 1.4992]
  normal: [-0.0609, 0.9981, 0.0]
  orientation: [-0.021546, 0.706778, 0.706778, -0.021546]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2217.9
  last_seen: 2217.9
  observations:
  - text: '2.913'
    confidence: 0.92
    position: [75.3799, 32.8838, 1.4992]
    normal: [-0.0609, 0.9981, 0.0]
    stamp: 2217.9
    reprojection_error_px: 1.763
- id: placard_13
  text: '2.102'
  text_confidence: 1.0
  position: [72.1703, 55.3812, 1.4997]
  normal: [-0.9979, -0.0653, 0.0]
  orientation: [0.516058, -0.483409, -0.483409, 0.516058]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2601.6
  last_seen: 2601.6
  observations:
  - text: '2.102'
    confidence: 0.95
    position: [72.1703, 55.3812, 1.4997]
    normal: [-0.9979, -0.0653, 0.0]
    stamp: 2601.6
    reprojection_error_px: 0.118
- id: placard_14
  text: 2.101C
  text_confidence: 1.0
  position: [69.484, 58.1149, 1.4989]
  normal: [0.9981, 0.0618, 0.0]
  orientation: [0.484313, 0.51521, 0.51521, 0.484313]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2615.2
  last_seen: 2615.2
  observations:
  - text: 2.101C
    confidence: 0.9
    position: [69.484, 58.1149, 1.4989]
    normal: [0.9981, 0.0618, 0.0]
    stamp: 2615.2
    reprojection_error_px: 0.241
- id: placard_15
  text: '2.104'
  text_confidence: 1.0
  position: [69.8965, 60.3213, 1.4986]
  normal: [0.0648, -0.9979, 0.0]
  orientation: [0.706735, 0.022939, 0.022939, 0.706735]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 2623.6
  last_seen: 2623.6
  observations:
  - text: '2.104'
    confidence: 0.96
    position: [69.8965, 60.3213, 1.4986]
    normal: [0.0648, -0.9979, 0.0]
    stamp: 2623.6
    reprojection_error_px: 0.073
- id: placard_16
  text: '2.908'
  text_confidence: 1.0
  position: [76.3922, 35.8195, 1.4985]
  normal: [0.0653, -0.9979, 0.0]
  orientation: [0.70673, 0.023085, 0.023085, 0.70673]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3209.4
  last_seen: 3209.4
  observations:
  - text: '2.908'
    confidence: 0.95
    position: [76.3922, 35.8195, 1.4985]
    normal: [0.0653, -0.9979, 0.0]
    stamp: 3209.4
    reprojection_error_px: 0.282
- id: placard_17
  text: '2.913'
  text_confidence: 1.0
  position: [80.0164, 33.234, 1.4984]
  normal: [-0.0628, 0.998, 0.0]
  orientation: [-0.022208, 0.706758, 0.706758, -0.022208]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3358.0
  last_seen: 3358.0
  observations:
  - text: '2.913'
    confidence: 0.96
    position: [80.0164, 33.234, 1.4984]
    normal: [-0.0628, 0.998, 0.0]
    stamp: 3358.0
    reprojection_error_px: 0.307
- id: placard_18
  text: '2.912'
  text_confidence: 1.0
  position: [84.5215, 34.0844, 1.4985]
  normal: [-0.9979, -0.0645, 0.0]
  orientation: [0.515867, -0.483612, -0.483612, 0.515867]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 3392.5
  last_seen: 3392.5
  observations:
  - text: '2.912'
    confidence: 0.95
    position: [84.5215, 34.0844, 1.4985]
    normal: [-0.9979, -0.0645, 0.0]
    stamp: 3392.5
    reprojection_error_px: 0.721
- id: placard_19
  text: '2.406'
  text_confidence: 1.0
  position: [39.6146, 63.7227, 1.499]
  normal: [0.0637, -0.998, 0.0]
  orientation: [0.706747, 0.022544, 0.022544, 0.706747]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4109.5
  last_seen: 4109.5
  observations:
  - text: '2.406'
    confidence: 0.96
    position: [39.6146, 63.7227, 1.499]
    normal: [0.0637, -0.998, 0.0]
    stamp: 4109.5
    reprojection_error_px: 0.463
- id: placard_20
  text: 2.907B
  text_confidence: 1.0
  position: [36.9056, 30.3841, 1.4993]
  normal: [-0.0644, 0.9979, 0.0]
  orientation: [-0.022765, 0.70674, 0.70674, -0.022765]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4314.7
  last_seen: 4314.7
  observations:
  - text: 2.907B
    confidence: 0.92
    position: [36.9056, 30.3841, 1.4993]
    normal: [-0.0644, 0.9979, 0.0]
    stamp: 4314.7
    reprojection_error_px: 0.517
- id: placard_21
  text: '2.305'
  text_confidence: 1.0
  position: [19.3856, 24.2599, 1.4987]
  normal: [0.998, 0.0639, 0.0]
  orientation: [0.483766, 0.515723, 0.515723, 0.483766]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4764.6
  last_seen: 4764.6
  observations:
  - text: '2.305'
    confidence: 0.96
    position: [19.3856, 24.2599, 1.4987]
    normal: [0.998, 0.0639, 0.0]
    stamp: 4764.6
    reprojection_error_px: 0.163
- id: placard_22
  text: '2.902'
  text_confidence: 1.0
  position: [10.2798, 31.5712, 1.4989]
  normal: [0.0661, -0.9978, 0.0]
  orientation: [0.70672, 0.023383, 0.023383, 0.70672]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4956.3
  last_seen: 4956.3
  observations:
  - text: '2.902'
    confidence: 0.96
    position: [10.2798, 31.5712, 1.4989]
    normal: [0.0661, -0.9978, 0.0]
    stamp: 4956.3
    reprojection_error_px: 0.288
- id: placard_23
  text: '2.910'
  text_confidence: 1.0
  position: [8.0873, 30.9944, 1.499]
  normal: [0.998, 0.0631, 0.0]
  orientation: [0.483964, 0.515537, 0.515537, 0.483964]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4964.2
  last_seen: 4964.2
  observations:
  - text: '2.910'
    confidence: 0.96
    position: [8.0873, 30.9944, 1.499]
    normal: [0.998, 0.0631, 0.0]
    stamp: 4964.2
    reprojection_error_px: 0.496
- id: placard_24
  text: '2.901'
  text_confidence: 0.0
  position: [8.5224, 28.5372, 1.4995]
  normal: [-0.0638, 0.998, 0.0]
  orientation: [-0.022574, 0.706746, 0.706746, -0.022574]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 4973.6
  last_seen: 4973.6
  observations:
  - text: '2.901'
    confidence: 0.0
    position: [8.5224, 28.5372, 1.4995]
    normal: [-0.0638, 0.998, 0.0]
    stamp: 4973.6
    reprojection_error_px: 0.333
- id: placard_25
  text: '2.303'
  text_confidence: 1.0
  position: [19.8369, 17.6754, 1.4987]
  normal: [0.9977, 0.0678, 0.0]
  orientation: [0.482752, 0.516673, 0.516673, 0.482752]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5494.8
  last_seen: 5494.8
  observations:
  - text: '2.303'
    confidence: 0.58
    position: [19.8369, 17.6754, 1.4987]
    normal: [0.9977, 0.0678, 0.0]
    stamp: 5494.8
    reprojection_error_px: 1.167
- id: placard_26
  text: 2.304A
  text_confidence: 1.0
  position: [21.8684, 16.0011, 1.4995]
  normal: [-0.998, -0.0631, 0.0]
  orientation: [0.515531, -0.483971, -0.483971, 0.515531]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5544.4
  last_seen: 5544.4
  observations:
  - text: 2.304A
    confidence: 0.89
    position: [21.8684, 16.0011, 1.4995]
    normal: [-0.998, -0.0631, 0.0]
    stamp: 5544.4
    reprojection_error_px: 0.53
- id: placard_27
  text: '2.301'
  text_confidence: 1.0
  position: [20.4369, 8.0941, 1.4982]
  normal: [0.9978, 0.0656, 0.0]
  orientation: [0.483321, 0.51614, 0.51614, 0.483321]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5818.1
  last_seen: 5818.1
  observations:
  - text: '2.301'
    confidence: 0.95
    position: [20.4369, 8.0941, 1.4982]
    normal: [0.9978, 0.0656, 0.0]
    stamp: 5818.1
    reprojection_error_px: 0.181
- id: placard_28
  text: '2.306'
  text_confidence: 1.0
  position: [20.8949, 5.338, 1.4994]
  normal: [-0.0642, 0.9979, 0.0]
  orientation: [-0.0227, 0.706742, 0.706742, -0.0227]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5828.1
  last_seen: 5828.1
  observations:
  - text: '2.306'
    confidence: 0.96
    position: [20.8949, 5.338, 1.4994]
    normal: [-0.0642, 0.9979, 0.0]
    stamp: 5828.1
    reprojection_error_px: 1.37
- id: placard_29
  text: '2.302'
  text_confidence: 1.0
  position: [22.3708, 8.6236, 1.5003]
  normal: [-0.9979, -0.0648, 0.0]
  orientation: [0.515945, -0.48353, -0.48353, 0.515945]
  width: 0.151
  height: 0.051
  n_observations: 1
  first_seen: 5844.8
  last_seen: 5844.8
  observations:
  - text: '2.302'
    confidence: 0.96
    position: [22.3708, 8.6236, 1.5003]
    normal: [-0.9979, -0.0648, 0.0]
    stamp: 5844.8
    reprojection_error_px: 0.114
