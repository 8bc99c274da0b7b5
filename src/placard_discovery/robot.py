"""The robot's body, in one place.

``RADIUS_M`` is the simulated base's radius: the simulator's disc
(:class:`~placard_discovery.sim.simulator.RobotConfig`), the controller's swept-disc check
(:class:`~placard_discovery.navigation.regulated_pure_pursuit.ControllerParams`), start
placement and what the worlds call reachable read it from here. The costmap's inscribed
radius is the radius and a padding (costmap_2d's footprint_padding); its default lives in
the C++ core (``InflationParams``, 0.30 m), which the nodes and the runner read, and a
test checks that it equals ``RADIUS_M + INSCRIBED_PADDING_M``. A robot of another size sets
``~inscribed_radius`` (navigator, discovery), ``~controller/robot_radius`` and the
explorer's ``~goal_clearance`` (docs/ros_api.md).

The drive limits are the base's as well: the simulator enforces them
(:class:`~placard_discovery.sim.simulator.RobotConfig`) and the controller keeps its
commands within them (``ControllerParams``; a slower robot sets ``~controller/max_linear_vel``
and the others).
"""

RADIUS_M = 0.25              # [m] the base's radius
INSCRIBED_PADDING_M = 0.05   # [m] the costmap's inscribed radius is RADIUS_M + this
REACHABLE_MARGIN_M = 0.02    # [m] free space "reachable" asks for: RADIUS_M + this to a wall
MAX_LINEAR_VEL = 0.5         # [m/s]
MAX_ANGULAR_VEL = 1.0        # [rad/s]
MAX_LINEAR_ACCEL = 1.0       # [m/s^2]
MAX_ANGULAR_ACCEL = 3.0      # [rad/s^2]
