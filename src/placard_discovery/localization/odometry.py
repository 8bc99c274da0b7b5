"""Odometry-only localization: map -> odom stays what it was at the start (the identity:
odom's origin is the start pose in map), so the robot's pose in map is its wheel
odometry's and drifts with it. The baseline a SLAM node is judged against."""

from __future__ import annotations

from typing import Optional

import numpy as np

from placard_discovery.localization import Localizer


class OdometryLocalizer(Localizer):
    """``T_map_odom``: map -> odom for the whole run (default identity)."""

    name = "odometry"

    def __init__(self, T_map_odom: Optional[np.ndarray] = None):
        super().__init__()
        if T_map_odom is not None:
            self.T_map_odom = np.asarray(T_map_odom, float).copy()
