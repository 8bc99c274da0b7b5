"""A building's wall directions as a heading reference (the Manhattan-world assumption).

The walls of most buildings run in two perpendicular directions. A keyframe's cloud that
sees enough wall tells its own heading modulo 90 deg: the walls' normals, in base_link,
against the building's wall direction in map. That direction is learned from the first
keyframes (the circular mean of their estimated heading plus their walls' direction,
while the estimate is still good), so nothing assumes the map's axes. Later a keyframe's
heading measured this way, of the four candidates the one nearest its estimate, goes into
the pose graph as a heading prior, when it lies within ``window_rad`` of the estimate: the
heading the registrations let drift along a corridor (each registered against keyframes
that share its error) is pulled back wherever the walls agree.

A keyframe whose walls do not agree (a round hall, clutter, a wing at 45 deg: the mean of
exp(4 i alpha) under ``min_strength``) gives nothing, and a measurement farther than the
window from the estimate (another wing's direction, a drift beyond it) is not used.

The walls' normals come from the clouds' covariances (small_gicp's, 10 neighbours): the
eigenvector of the smallest eigenvalue of a planar (flat) and vertical patch.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional

import numpy as np

QUARTER = 0.5 * math.pi


@dataclass
class ManhattanParams:
    min_normals: int = 100             # wall patches a keyframe needs
    min_strength: float = 0.6          # |mean exp(4 i alpha)| of its walls' directions, in [0, 1]
    max_normal_z: float = 0.2          # a wall's normal is this near horizontal
    max_flatness: float = 0.1          # smallest over middle eigenvalue of a wall patch
    init_keyframes: int = 10           # the building's direction: the mean over this many
    window_rad: float = math.radians(4.0)   # a heading this far from the estimate is not used
    sigma_rad: float = math.radians(0.5)    # the prior's sigma


def wall_direction(covs: np.ndarray, params: ManhattanParams) -> Optional[float]:
    """The direction of the walls in a cloud's frame, modulo 90 deg (in [-45, 45) deg),
    from its points' 3x3 (or 4x4) covariances; None when too few walls agree."""
    covs = np.asarray(covs, float)[:, :3, :3]
    if len(covs) < params.min_normals:
        return None
    w, V = np.linalg.eigh(covs)
    n = V[:, :, 0]
    wall = (np.abs(n[:, 2]) < params.max_normal_z) & (w[:, 0] < params.max_flatness * w[:, 1])
    if wall.sum() < params.min_normals:
        return None
    z = np.exp(4j * np.arctan2(n[wall, 1], n[wall, 0])).mean()
    if abs(z) < params.min_strength:
        return None
    return float(np.angle(z)) / 4.0


class ManhattanHeading:
    """The building's wall direction in map and the keyframes' headings it gives."""

    def __init__(self, params: Optional[ManhattanParams] = None):
        self.params = params or ManhattanParams()
        self._init = []          # exp(4 i (yaw + phi)) of the first keyframes
        self.direction: Optional[float] = None   # in map, modulo 90 deg

    def heading(self, covs: np.ndarray, yaw_estimate: float) -> Optional[float]:
        """The heading [rad] of a keyframe whose cloud has these covariances (base_link),
        near ``yaw_estimate``; None while the building's direction is being learned, when
        its walls do not agree, or when the heading is beyond the window."""
        p = self.params
        phi = wall_direction(covs, p)
        if phi is None:
            return None
        if self.direction is None:
            self._init.append(np.exp(4j * (yaw_estimate + phi)))
            if len(self._init) >= p.init_keyframes:
                self.direction = float(np.angle(np.mean(self._init))) / 4.0
            return None
        yaw = self.direction - phi
        yaw += QUARTER * round((yaw_estimate - yaw) / QUARTER)
        if abs(math.atan2(math.sin(yaw - yaw_estimate), math.cos(yaw - yaw_estimate))) > p.window_rad:
            return None
        return yaw
