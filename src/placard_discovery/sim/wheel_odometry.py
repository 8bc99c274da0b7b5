"""Wheel odometry as a differential-drive robot has it: the pose its encoders integrate,
which drifts from the true pose the simulator moves.

Per control step the wheels report the distance ``ds`` and the rotation ``dtheta`` they
turned through. What the odometry makes of it:

* **scale errors**: a wheel radius a little off scales every distance
  (``distance_scale``, e.g. +1.5 %), a track width a little off every rotation
  (``rotation_scale``, 2-5 % on a gyro-less base);
* **heading random walk**: uneven floor and wheel contact add a zero-mean heading error
  whose variance grows with the motion (``heading_noise`` [rad / sqrt(m + rad)]);
* **slips**: now and then (``slip_rate`` per metre or radian of motion) a wheel slips and
  the odometry's heading jumps (``slip_heading_std`` [rad]) and it loses part of the step's
  distance;
* **stalls**: when a wall stops the base, the wheels go on turning for the rest of the step
  (the simulator hands over the motion the wheels made, not the motion the base made), so
  every contact adds the commanded motion to the odometry and none to the pose.

Each step is integrated as the arc it is (constant speeds over the step, as the simulator
moves the base), so perfect odometry follows the true pose exactly. The odometry
starts at the true start pose (REP 105: odom is continuous; its origin here is map's, so
map -> odom starts as the identity). Deterministic for a seed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from typing import Tuple

import numpy as np

from placard_discovery.geometry import arc_step

ODOMETRIES = ("realistic", "ideal")   # the names OdometryNoise.named knows

# the per-seed ranges of :meth:`OdometryNoise.sample` (magnitudes; scale signs are drawn too)
RANGES = {
    "distance_scale": (0.01, 0.02),       # 1-2 % wheel radius error
    "rotation_scale": (0.02, 0.05),       # 2-5 % effective track width error
    "heading_noise": (0.002, 0.005),      # [rad / sqrt(m + rad)]
    "slip_rate": (0.002, 0.01),           # slips per metre (or radian) driven
}


@dataclass(frozen=True)
class OdometryNoise:
    """How the wheel odometry errs (see module doc); the default is perfect odometry."""

    distance_scale: float = 0.0     # relative error of each reported distance
    rotation_scale: float = 0.0     # relative error of each reported rotation
    heading_noise: float = 0.0      # [rad / sqrt(m + rad)] heading random walk
    slip_rate: float = 0.0          # [1 / (m + rad)] expected slips per unit of motion
    slip_heading_std: float = 0.03  # [rad] heading jump of one slip
    slip_distance_loss: float = 0.5  # fraction of the step's distance one slip loses at most

    def __post_init__(self):
        for f in fields(self):
            v = getattr(self, f.name)
            if not math.isfinite(v):
                raise ValueError(f"odometry noise {f.name} must be finite, got {v}")
        for name in ("heading_noise", "slip_rate", "slip_heading_std"):
            if getattr(self, name) < 0:
                raise ValueError(f"odometry noise {name} must be >= 0, got {getattr(self, name)}")
        if not 0.0 <= self.slip_distance_loss <= 1.0:
            raise ValueError("odometry noise slip_distance_loss must be in [0, 1]")
        if abs(self.distance_scale) >= 0.5 or abs(self.rotation_scale) >= 0.5:
            raise ValueError("odometry scale errors must be below 50 %")

    @property
    def ideal(self) -> bool:
        return (self.distance_scale == 0 and self.rotation_scale == 0 and self.heading_noise == 0
                and self.slip_rate == 0)

    @classmethod
    def sample(cls, seed: int) -> "OdometryNoise":
        """A robot's odometry for trial ``seed``: each magnitude uniform in :data:`RANGES`,
        the scale errors' signs at random."""
        rng = np.random.default_rng(np.random.SeedSequence([int(seed), 0x0D0]))
        v = {k: float(rng.uniform(*r)) for k, r in RANGES.items()}
        for k in ("distance_scale", "rotation_scale"):
            v[k] *= float(rng.choice([-1.0, 1.0]))
        return cls(**v)

    @classmethod
    def named(cls, name: str, seed: int) -> "OdometryNoise":
        """``"realistic"``: :meth:`sample` for the seed; ``"ideal"``: perfect odometry."""
        if name == "ideal":
            return cls()
        if name == "realistic":
            return cls.sample(seed)
        raise ValueError(f"odometry must be 'realistic' or 'ideal', got {name!r}")

    def as_dict(self) -> dict:
        return {f.name: round(float(getattr(self, f.name)), 6) for f in fields(self)}


class WheelOdometry:
    """The pose (x, y, yaw) in ``odom`` the encoders integrate (see module doc)."""

    def __init__(self, noise: OdometryNoise, start: Tuple[float, float, float], seed: int = 0):
        self.noise = noise
        self._pose = np.array(start, float)
        self._rng = np.random.default_rng(np.random.SeedSequence([int(seed), 0x0D1]))
        self.distance_m = 0.0       # the distance the wheels reported, all told
        self.n_slips = 0

    @property
    def pose(self) -> Tuple[float, float, float]:
        return (float(self._pose[0]), float(self._pose[1]), float(self._pose[2]))

    def reset(self, pose: Tuple[float, float, float]) -> None:
        self._pose[:] = pose

    def integrate(self, ds: float, dtheta: float) -> None:
        """The wheels turned through ``ds`` [m] forward and ``dtheta`` [rad] this step."""
        n = self.noise
        ds_m = ds * (1.0 + n.distance_scale)
        dth_m = dtheta * (1.0 + n.rotation_scale)
        motion = abs(ds) + abs(dtheta)
        if motion > 0.0 and not n.ideal:
            if n.heading_noise > 0:
                dth_m += n.heading_noise * math.sqrt(motion) * float(self._rng.standard_normal())
            if n.slip_rate > 0 and self._rng.random() < n.slip_rate * motion:
                self.n_slips += 1
                dth_m += n.slip_heading_std * float(self._rng.standard_normal())
                ds_m *= 1.0 - n.slip_distance_loss * float(self._rng.random())
        x, y, th = arc_step(*self._pose, ds_m, dth_m, 1.0)   # the simulator's arc, over one step
        self._pose[:] = (x, y, math.atan2(math.sin(th), math.cos(th)))
        self.distance_m += abs(ds_m)

