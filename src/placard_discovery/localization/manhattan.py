"""A building's wall directions as a heading reference (the Manhattan-world assumption).

The walls of most buildings run in two perpendicular directions. A keyframe's cloud that
sees enough wall tells its own heading modulo 90 deg: the walls' normals, in base_link,
against the building's wall direction in map. That direction is a variable of the pose
graph (first guessed from the first keyframe that sees walls, then estimated with every
keyframe: the first keyframe's heading is exact, map being fixed at the start), so
nothing assumes the map's axes and an early heading error is not frozen into it. Each
keyframe's heading relative to it, of the four candidates the one nearest the estimate's,
is a factor between the two, used when it lies within ``window_rad`` of the estimate:
the heading the registrations let drift along a corridor (each registered against
keyframes that share its error) is pulled back wherever the walls agree.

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


def relative_heading(phi: float, yaw_estimate: float, direction: float) -> float:
    """A keyframe's heading relative to the building's wall direction (yaw - direction),
    from its walls' direction ``phi`` in its own frame: of the four candidates
    (-phi + k 90 deg), the one nearest the estimates' ``yaw_estimate - direction``."""
    est = yaw_estimate - direction
    rel = -phi
    return rel + QUARTER * round((est - rel) / QUARTER)
