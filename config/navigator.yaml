# Parameters of the navigator node (move_base-compatible action server), every line with
# its default and unit. Load under the node: <rosparam file="$(find placard_discovery)/config/navigator.yaml"/>
global_frame: map                 # default: map
robot_base_frame: base_link       # default: base_link
controller_frequency: 10.0        # default: 10.0 [Hz]
pose_timeout: 2.0                 # default: 2.0 [s] without a robot pose -> abort
map_wait: 2.0                     # default: 2.0 [s] a goal waits this long for a first /map
inflate_map: true                 # default: true (false: /map is already an inflated costmap)
inflation:
  inscribed_radius: 0.30          # default: 0.30 [m] robot radius 0.25 + 0.05 padding
  inflation_radius: 0.9           # default: 0.9 [m]
  cost_scaling_factor: 5.0        # default: 5.0 [1/m]
  lethal_threshold: 100           # default: 100 (input cells >= this are obstacles)
  inflate_unknown: false          # default: false
  unknown_is_obstacle: false      # default: false
cost_weight: 3.0                  # default: 3.0 (step cost 1 + w * cost / 98)
allow_unknown: false              # default: false (plan through unknown cells)
goal_tolerance: 0.0             # default: 0.0 [m] move a blocked goal to the nearest free cell this close
max_deviation: 0.5              # default: 0.5 [m] replan when this far off the path
progress_timeout: 10.0          # default: 10.0 [s] no progress -> one recovery, then abort
progress_min_dist: 0.1               # default: 0.1 [m]
progress_min_angle: 0.1             # default: 0.1 [rad] (final rotation)
recovery_backoff: 0.2           # default: 0.2 [m]
recovery_backoff_vel: 0.1         # default: 0.1 [m/s]
recovery_timeout: 6.0           # default: 6.0 [s]
blocked_replan_period: 1.0      # default: 1.0 [s]
unknown_is_obstacle: false        # default: false (unknown cells in the collision check)
blind_range: 0.5                # default: 0.5 [m] unknown cells nearer than the camera's minimum range ...
blind_half_fov: 0.506         # default: 0.506 [rad] ... within this of its heading count in the check (0: off)
controller:
  max_linear_vel: 0.5             # default: 0.5 [m/s]
  max_angular_vel: 1.0            # default: 1.0 [rad/s]
  max_linear_accel: 1.0           # default: 1.0 [m/s^2]
  max_angular_accel: 3.0          # default: 3.0 [rad/s^2]
  lookahead_time: 1.5           # default: 1.5 [s]
  min_lookahead: 0.3            # default: 0.3 [m]
  max_lookahead: 0.9            # default: 0.9 [m]
  rotate_to_heading_angle: 0.785  # default: 0.785 [rad]
  rotate_gain: 2.0                # default: 2.0 [1/s]
  min_rotate_vel: 0.15            # default: 0.15 [rad/s]
  regulated_min_radius: 0.9     # default: 0.9 [m]
  slow_clearance: 0.6           # default: 0.6 [m]
  min_proximity_scale: 0.3        # default: 0.3
  approach_dist: 0.6            # default: 0.6 [m]
  min_approach_vel: 0.05          # default: 0.05 [m/s]
  xy_goal_tolerance: 0.10       # default: 0.10 [m]
  yaw_goal_tolerance: 0.10    # default: 0.10 [rad]
  robot_radius: 0.25            # default: 0.25 [m]
  collision_padding: 0.04       # default: 0.04 [m]
  collision_horizon: 1.0        # default: 1.0 [s]
  collision_min_dist: 0.15      # default: 0.15 [m]
  collision_dt: 0.05            # default: 0.05 [s]
  look_before_sweep: true       # default: true — turn to see unknown cells the next motion would sweep (outside the camera's view) first
