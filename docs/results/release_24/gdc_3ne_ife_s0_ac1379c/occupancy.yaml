image: occupancy.png
resolution: 0.05
origin:
- -11.55
- 0.30000000000000004
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
