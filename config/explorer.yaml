# Parameters of the explorer node (scripts/explorer); every value here is the default.
robot_base_frame: base_link      # default: base_link — the robot frame looked up in tf
global_frame: map                # default: map — used until /map brings its own frame_id
move_base_action: move_base      # default: move_base — the MoveBaseAction server
frequency: 2.0                   # default: 2.0 [Hz] — loop: pose, results, next goal, status (explore_lite's planner_frequency, when set, wins)
min_blob_cells: 10               # default: 10 [cells] — smaller frontier blobs are pruned (paper)
min_frontier_size: 0.0           # default: 0.0 [m] — explore_lite's: > 0 replaces min_blob_cells by this length over the map's resolution
costmap_topic: map               # default: map — explore_lite's: the occupancy grid read (or remap map)
costmap_updates_topic: map_updates  # default: map_updates — explore_lite's: its updates
blacklist_radius: 0.5            # default: 0.5 [m] — a failed goal blocks goals this close
blacklist_overlap: 0.5           # default: 0.5 — ... and blobs with this fraction of their cells in a failed frontier's; 0: points only
goal_rule: nearest               # default: nearest — nearest centroid (paper) | path (path length)
gain_weight: 0.0                 # default: 0.0 [m/m] — rank by distance - gain_weight * frontier length (explore_lite: 1/3)
goal_point: free_centroid        # default: free_centroid — free_centroid | centroid (paper) | closest
goal_clearance: 0.30             # default: 0.30 [m] — goal points this far from obstacles (navigator's inscribed radius)
detector: ewfd                   # default: ewfd — ewfd | wfd (explore_lite's full search)
free_max: 0                      # default: 0 — cells 0..free_max are free space
traversable_max: -1              # default: -1 — cells 0..this passable for goal_rule path (-1: free_max)
blacklist_uncleared: true        # default: true — blacklist a reached goal whose blob is at once the best again
goal_search_radius: 1.0          # default: 1.0 [m] — a blob with no clear cell: goal at the nearest clear cell this close
blob_link_cells: 2               # default: 2 [cells] — frontier cells this close are one blob (1: 8-connected, the paper)
check_reachable: true            # default: true — drop blobs with no path (with goal_clearance) to their goal
retry_changed_cells: 25          # default: 25 [cells] — retry a blacklisted goal once this many cells near it changed; 0: never
retry_radius: 1.0                # default: 1.0 [m] — the neighbourhood of retry_changed_cells
retry_distance: 3.0              # default: 3.0 [m] — ... or once the robot is this far from where it failed; 0: never
max_failures: 4                  # default: 4 — failures after which a goal stays blacklisted
forgive_invalidated: true        # default: true — a goal failing after the map changed under it is not blacklisted
stuck_failures: 3                # default: 3 — failures in a row without moving: the robot is stuck, blacklistings taken back; 0: never
stuck_radius: 0.3                # default: 0.3 [m] — "without moving": within this of where it stood
goal_timeout: 0.0                # default: 0.0 [s] — cancel and blacklist a goal after this; 0: never (explore_lite's progress_timeout, when set, wins)
replan_on_cleared_goal: true     # default: true — re-plan when the goal's frontier is explored on the way (paper: false)
cleared_radius: 1.0              # default: 1.0 [m] — "explored": no frontier cell this close to the goal
autostart: true                  # default: true — false: start interrupted, wait for ~resume
visualize: true                  # default: true — publish ~frontiers markers
look_around: true                # default: true — turn in place at the start and after a reached goal whose frontier persists
look_around_rate: 0.8            # default: 0.8 [rad/s] — turn rate of the look-around
look_around_settle: 1.0          # default: 1.0 [s] — added to one full turn's time
cmd_rate: 10.0                   # default: 10.0 [Hz] — cmd_vel rate during a look-around
