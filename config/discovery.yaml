# Parameters of the discovery node (scripts/discovery); every value here is the default.
strategy: ife                    # default: ife — ife | wd | fe
global_frame: map                # default: map
robot_base_frame: base_link      # default: base_link
explorer_ns: explorer            # default: explorer (relative: the node's namespace) — the explorer's ~interrupt, ~resume, ~status
scan_service: scanner/scan       # default: scanner/scan — the scanner's ScanPlacard service
move_base_action: move_base      # default: move_base — the MoveBaseAction server
inscribed_radius: 0.30           # default: 0.30 [m] — costmap for viewpoint checks (as the navigator's)
inflation_radius: 0.9            # default: 0.9 [m]
cost_scaling_factor: 5.0         # default: 5.0 [1/m]
free_threshold: 60               # default: 60 — cells of lower cost are free for a viewpoint
text_pattern: '^\d\.\d{3}[A-Z]?$'   # default: the room-number pattern (regular expression) — readings registered
register_off_pattern: false      # default: false — also register readings off the room-number pattern
service_timeout: 10.0            # default: 10.0 [s] — the explorer's ~interrupt / ~resume calls give up after this
scan_timeout: 60.0               # default: 60.0 [s] — the scanner's ~scan call gives up after this
confirm_timeout: 5.0             # default: 5.0 [s] — an observation /placards does not show this long after it was published is published again ...
confirm_tries: 5                 # default: 5 — ... this many publications at most
confirm_radius: 0.5              # default: 0.5 [m] — /placards shows an observation: a placard this close to it
# IFE (Algorithm 2)
min_dist: 0.8                    # default: 0.8 [m] — nearest viewing distance tried
max_dist: 1.6                    # default: 1.6 [m] — farthest viewing distance tried
revisit_radius: 0.6              # default: 0.6 [m] — detections this close to a known placard are ignored
max_attempts: 2                  # default: 2 — interrupts per placard at most
max_range: 4.0                   # default: 4.0 [m] — farther detections wait until the robot is closer
min_inlier_ratio: 0.5            # default: 0.5 — a box's depth on its fitted wall plane below this share is not trusted
confirm_frames: 1                # default: 1 — frames that must see a placard before it interrupts ...
confirm_window: 2.0              # default: 2.0 [s] — ... within this long
unmoved: 0.1                     # default: 0.1 [m] — a failed drive that moved the robot less is no attempt
viewpoint_retry: 3.0             # default: 3.0 [s] — no free viewpoint yet (not an attempt): look again after
retry_view_change: 0.3           # default: 0.3 [m] — a retry after a scan that read nothing: this far from its viewpoint
oblique_angles: [15.0, 30.0]     # default: [15, 30] [deg] — nothing free along the normal: directions turned this far
map_normal: true                 # default: true — still nothing: search along the normal of the mapped wall at the placard
sweep: true                      # default: true — exploration done: visit placards seen but never scanned
# WD (Algorithm 1)
wd:
  threshold: 65                  # default: 65 — costmap value at or above which a cell is occupied
  spacing: 1.0                   # default: 1.0 [m] — waypoint spacing along a wall
  distance: 1.0                  # default: 1.0 [m] — scanning distance from the wall
  min_distance: 0.5              # default: 0.5 [m] — a waypoint not free at distance comes nearer, down to this
  canny_low: 50                  # default: 50 — Canny's low threshold on the occupied cells
  canny_high: 150                # default: 150 — Canny's high threshold
  hough_threshold: 8             # default: 8 [votes] — the probabilistic Hough transform's threshold
  min_segment: 0.4               # default: 0.4 [m] — shortest wall segment kept
  max_gap: 0.15                  # default: 0.15 [m] — gap bridged inside one segment
  scan: always                   # default: always — always: active scan at every reached waypoint (the paper); detected: only where the passive detector fires
