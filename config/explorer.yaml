# Parameters of the explorer node (scripts/explorer); every value here is the default.
robot_base_frame: base_link      # default: base_link — the robot frame looked up in tf
global_frame: map                # default: map — used until /map brings its own frame_id
move_base_action: move_base      # default: move_base — the MoveBaseAction server
frequency: 2.0                   # default: 2.0 [Hz] — loop: pose, results, next goal, status
min_blob_cells: 10               # default: 10 [cells] — smaller frontier blobs are pruned (paper)
blacklist_radius: 0.5            # default: 0.5 [m] — a failed goal blocks goals this close
goal_rule: nearest               # default: nearest — nearest centroid (paper) | path (path length)
goal_point: free_centroid        # default: free_centroid — free_centroid | centroid (paper) | closest
goal_clearance: 0.30             # default: 0.30 [m] — goal points this far from obstacles (navigator's inscribed radius)
detector: ewfd                   # default: ewfd — ewfd | wfd (explore_lite's full search)
free_max: 0                      # default: 0 — cells 0..free_max are free space
traversable_max: -1              # default: -1 — cells 0..this passable for goal_rule path (-1: free_max)
blacklist_uncleared: true        # default: true — blacklist a reached goal whose blob is at once the best again
goal_timeout: 0.0                # default: 0.0 [s] — cancel and blacklist a goal after this; 0: never
replan_on_cleared_goal: false    # default: false — re-plan when the goal's frontier is explored on the way
cleared_radius: 0.5              # default: 0.5 [m] — "explored": no frontier cell this close to the goal
autostart: true                  # default: true — false: start interrupted, wait for ~resume
visualize: true                  # default: true — publish ~frontiers markers
