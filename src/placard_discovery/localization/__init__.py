"""Where the robot is: a localizer turns the wheel odometry (odom -> base_link) and,
for SLAM, the camera's frames into map -> odom (REP 105), and so the pose in map that the
mapper, the explorer, the navigator and the strategies use.

* ``ground_truth`` (:mod:`.ground_truth`): the simulator's true pose, as the navigation
  stack's ``fake_localization`` gives it: the reference row, never a robot's;
* ``odometry`` (:mod:`.odometry`): map -> odom fixed at the start, so the pose is the wheel
  odometry's and drifts with it: the baseline;
* ``slam`` (:mod:`.slam`): a keyframe pose graph of the depth camera's clouds (small_gicp)
  and the odometry (GTSAM's iSAM2).

Both drivers (the lock-step runner and the ROS graph's sim node) use the same objects:
``update(stamp, T_odom_base, frame)`` after each step, then ``T_map_odom``,
``T_map_base()`` and ``pose``.
"""

from __future__ import annotations

from typing import Callable, Optional, Tuple

import numpy as np

from placard_discovery.geometry import planar_pose

LOCALIZATIONS = ("ground_truth", "odometry", "slam")


class Localizer:
    """The common part: the latest odom -> base and map -> odom."""

    name = ""

    def __init__(self):
        self.T_map_odom = np.eye(4)
        self.T_odom_base = np.eye(4)

    def update(self, stamp: float, T_odom_base: np.ndarray, frame=None) -> None:
        """The odometry's base_link at ``stamp`` (and the frame taken then, if any)."""
        self.T_odom_base = np.asarray(T_odom_base, float)

    def T_map_base(self) -> np.ndarray:
        return self.T_map_odom @ self.T_odom_base

    @property
    def pose(self) -> Tuple[float, float, float]:
        """The robot's (x, y, yaw) in map as this localizer has it."""
        return planar_pose(self.T_map_base())


def make_localizer(name: str, truth: Optional[Callable[[], Tuple[float, float, float]]] = None,
                   T_base_camera: Optional[np.ndarray] = None) -> Localizer:
    """The localizer called ``name`` (:data:`LOCALIZATIONS`); ``truth()``: the true pose,
    for ``ground_truth`` only; ``T_base_camera``: the depth camera in base_link, for
    ``slam``."""
    if name == "ground_truth":
        from placard_discovery.localization.ground_truth import GroundTruthLocalizer
        if truth is None:
            raise ValueError("ground_truth localization needs the simulator's true pose")
        return GroundTruthLocalizer(truth)
    if name == "odometry":
        from placard_discovery.localization.odometry import OdometryLocalizer
        return OdometryLocalizer()
    if name == "slam":
        from placard_discovery.localization.slam import Slam
        if T_base_camera is None:
            raise ValueError("slam localization needs the camera's pose on the base")
        return Slam(T_base_camera)
    raise ValueError(f"localization must be one of {', '.join(LOCALIZATIONS)}, got {name!r}")
