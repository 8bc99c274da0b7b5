# Parameters of the mapper node (scripts/mapper); every value here is the default.
# Core parameters carry octomap_server's names where it has them.
frame_id: map                    # default: map — the fixed frame of the map and of the tf lookup
insert_rate: 0.0                 # default: 0.0 [Hz] — insert at most this often (by stamp); 0: every frame
map_period: 2.0                  # default: 2.0 [s] — full /map at least this often (and on growth); else /map_updates
tf_timeout: 0.2                  # default: 0.2 [s] — wait this long for the camera pose at the frame's stamp
bumper_mark_radius: 0.08         # default: 0.08 [m] — a bumper contact marks the cells this close to its point
checkpoint: ""                   # default: "" — file prefix of the map kept for a respawn; "": ROS_HOME/placard_discovery/<node name>
checkpoint_period: 10.0          # default: 10.0 [s] — write the checkpoint this often (when frames came in); 0: no checkpoint
rebuild: false                   # default: false — follow the slam node's keyframes: rebuild the map when they move
rebuild_shift: 0.10              # default: 0.10 [m] — rebuild the map once the slam node's keyframes it was built on moved this far
rebuild_min_interval: 30.0       # default: 30.0 [s] — at most one rebuild per this much time
resolution: 0.05                 # default: 0.05 [m] — voxel and grid cell size (paper: 0.05 m grid)
sensor_model/max_range: 4.5      # default: 4.5 [m] — rays are cut here (Kinect range)
sensor_model/min_range: 0.0      # default: 0.0 [m] — returns closer than this are dropped
sensor_model/hit_offset: 0.025   # default: 0.025 [m] — returns move this far further along their ray (half a voxel)
sensor_model/hit: 0.7            # default: 0.7 — occupancy probability of a hit
sensor_model/miss: 0.4           # default: 0.4 — occupancy probability of a miss
sensor_model/min: 0.12           # default: 0.12 — lower clamping probability
sensor_model/max: 0.97           # default: 0.97 — upper clamping probability
occupancy_min_z: 0.1             # default: 0.1 [m] — lowest voxel centre projected (above the floor)
occupancy_max_z: 1.5             # default: 1.5 [m] — highest voxel centre projected (robot height)
pixel_stride: 8                  # default: 8 [px] — use every 8th pixel along rows and columns
no_return_clears: true           # default: true — +inf or beyond-range depth clears free space up to max_range
nan_is_no_return: false          # default: false — NaN depth clears like +inf (the simulator's NaN also means "too near")
sensor_model/invalid_guard_range: 0.5  # default: 0.5 [m] — a pixel without a reading guards its ray's first 0.5 m from the frame's other rays; 0: off
sensor_model/guard_frustum_edge: true  # default: true — the image's side columns' rays guard their near part too ...
sensor_model/guard_frustum_edge_from: 0.25  # default: 0.25 [m] — ... from here to invalid_guard_range (nearer: the robot itself)
discretize: false                # default: false — one endpoint per voxel before ray casting (octomap's discretize)
reference_insert: false          # default: false — use octomap's OcTree::insertPointCloud itself (slower, whole 3-D map, same grid)
band_only: true                  # default: true — keep only the projected z band (+1 voxel) in the tree; false: the whole 3-D map
bounds/min_x: 0.0                # default: 0.0 [m] — fixed grid bounds in map; all four 0: the grid grows
bounds/min_y: 0.0                # default: 0.0 [m]
bounds/max_x: 0.0                # default: 0.0 [m]
bounds/max_y: 0.0                # default: 0.0 [m]
grow_margin: 2.0                 # default: 2.0 [m] — room added on each side when the grid grows
