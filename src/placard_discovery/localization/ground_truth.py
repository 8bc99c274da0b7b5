"""Ground-truth localization: map -> odom chosen so that map -> base_link is the simulator's
true pose, what ``fake_localization`` of the ROS navigation stack publishes. The reference
row of the localization table; a robot has nothing like it."""

from __future__ import annotations

from typing import Callable, Tuple

import numpy as np

from placard_discovery.geometry import planar_matrix
from placard_discovery.localization import Localizer


class GroundTruthLocalizer(Localizer):
    """``truth()``: the true (x, y, yaw) in map now."""

    name = "ground_truth"

    def __init__(self, truth: Callable[[], Tuple[float, float, float]]):
        super().__init__()
        self._truth = truth

    def update(self, stamp: float, T_odom_base: np.ndarray, frame=None) -> None:
        super().update(stamp, T_odom_base, frame)
        self.T_map_odom = self.T_map_base() @ np.linalg.inv(self.T_odom_base)

    def T_map_base(self) -> np.ndarray:
        return planar_matrix(self._truth())

    @property
    def pose(self) -> Tuple[float, float, float]:
        return tuple(float(v) for v in self._truth())
