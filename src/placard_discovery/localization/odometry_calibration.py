"""Online calibration of the wheel odometry's scale errors, from the SLAM's registrations.

A wheel radius a little off scales every distance the odometry reports, an effective
track width a little off every rotation (2-5 % on a gyro-less base: 7-18 deg per turn in
place). These errors are systematic: the same sign, step after step, so a pose graph that
trusts the odometry where the clouds do not pin the motion (a turn facing a blank wall, the
length of a corridor) drifts by them. Each registration that held between two consecutive
keyframes says how far the base truly turned and, where the clouds pin the direction of
travel, how far it truly drove; the odometry's own figures over the same step against
these give the two scales:

* **rotation**: steps that turn at least ``min_rotation_rad``; the odometry's turn over the
  registration's;
* **distance**: steps that drive at least ``min_distance_m`` and turn less than
  ``min_rotation_rad``, whose registration is well constrained along the direction of
  travel (the information there at least ``min_along_fraction`` of the strongest
  translational one: a corridor's length is not); the odometry's distance over the
  registration's along that direction.

Each scale is the weighted median (weights: the turn, the distance) of the ratios of the last
``window`` such steps, so a wrong registration or a wheel slip does not move it; it is used
once ``min_samples`` steps informed it, and never beyond ``max_scale_error``. The corrected
step divides the distance and the turn by their scales and keeps the step's sideways part
(the chord's angle from its own turn).
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass
from typing import Optional

import numpy as np

from placard_discovery.geometry import planar_matrix, planar_pose


@dataclass
class CalibrationParams:
    min_rotation_rad: float = 0.1      # a step turning this much informs the rotation scale
    min_distance_m: float = 0.15       # a step driving this far (and turning less) the distance scale
    min_along_fraction: float = 0.2    # ... if the registration pins its direction this well
    min_samples: int = 10              # a scale is applied once this many steps informed it
    window: int = 300                  # the last steps each scale is the median of
    max_scale_error: float = 0.1       # estimates beyond +-10 % are clamped (and ratios beyond 25 % dropped)


def _weighted_median(values: np.ndarray, weights: np.ndarray) -> float:
    order = np.argsort(values)
    c = np.cumsum(weights[order])
    return float(values[order][np.searchsorted(c, 0.5 * c[-1])])


class OdometryCalibration:
    """The odometry's distance and rotation scales (reported over true; 1.0 until known)."""

    def __init__(self, params: Optional[CalibrationParams] = None):
        self.params = params or CalibrationParams()
        n = self.params.window
        self._rot = deque(maxlen=n)     # (ratio, weight)
        self._dist = deque(maxlen=n)
        self.rotation_scale = 1.0
        self.distance_scale = 1.0

    @property
    def samples(self):
        return len(self._rot), len(self._dist)

    def observe(self, T_odometry: np.ndarray, T_registered: np.ndarray, information: np.ndarray) -> None:
        """One step between consecutive keyframes: the odometry's motion (4x4, raw), the
        registration's (4x4) and its 3x3 information over (x, y, yaw)."""
        p = self.params
        xo, yo, tho = planar_pose(T_odometry)
        xr, yr, thr = planar_pose(T_registered)
        lo, hi = 1.0 / (1.0 + 2.5 * p.max_scale_error), 1.0 + 2.5 * p.max_scale_error
        if abs(tho) >= p.min_rotation_rad:
            ratio = tho / thr if abs(thr) > 1e-6 else 0.0
            if lo <= ratio <= hi:
                self._rot.append((ratio, abs(tho)))
                self.rotation_scale = self._estimate(self._rot)
            return
        d = math.hypot(xo, yo)
        if d < p.min_distance_m:
            return
        u = np.array([xo, yo]) / d
        info_xy = np.asarray(information, float)[:2, :2]
        if u @ info_xy @ u < p.min_along_fraction * np.linalg.eigvalsh(info_xy)[-1]:
            return
        along = float(u @ np.array([xr, yr]))
        ratio = d / along if along > 1e-6 else 0.0
        if lo <= ratio <= hi:
            self._dist.append((ratio, d))
            self.distance_scale = self._estimate(self._dist)

    def _estimate(self, pairs) -> float:
        p = self.params
        if len(pairs) < p.min_samples:
            return 1.0
        a = np.array(pairs, float)
        s = _weighted_median(a[:, 0], a[:, 1])
        return float(np.clip(s, 1.0 - p.max_scale_error, 1.0 + p.max_scale_error))

    def correct(self, T_odometry: np.ndarray, turn: Optional[float] = None) -> np.ndarray:
        """The odometry's step (4x4) with the scales taken out; ``turn``: the odometry's
        rotation over the step with its whole turns (the step's own yaw, within +-pi,
        loses them) [rad]."""
        x, y, th = planar_pose(T_odometry)
        if turn is not None:
            th = float(turn)
        d = math.hypot(x, y)
        thc = th / self.rotation_scale
        if d < 1e-9:
            return planar_matrix((0.0, 0.0, thc))
        phi = math.atan2(y, x) - 0.5 * th + 0.5 * thc     # the chord's angle from the corrected turn
        dc = d / self.distance_scale
        return planar_matrix((dc * math.cos(phi), dc * math.sin(phi), thc))
