"""Wall coverage as the paper defines it (Table 1).

- passive: share of the ground-truth wall that the camera observed during the run;
- active: share of the observed wall that was observed during active scans.

"The wall" is the set of wall-face cells of the ground-truth grid: occupied cells with a
free 4-neighbour (the inside of a thick wall can never be seen, so counting it would only
scale the figure). A cell is observed by a frame when a ray of the camera's horizontal
field of view, cast from the camera's position over the ground-truth grid, first hits it
within the depth range (occlusion by other walls included). The walls are 2.5 m high and
the camera's vertical field of view covers them from 0.5 m on, so a 2-D cast suffices.

The same cast gives the explored floor: every cell a ray crosses before its first wall
(up to the depth range; from the camera on, as the robot has been where it stands) is
seen floor. ``explored_fraction`` is the share of the *reachable* floor seen: the free
cells of the ground-truth grid with at least ``REACHABLE_CLEARANCE_M`` (robot radius
0.25 m + 0.02 m) to the nearest wall, 4-connected to the start (:func:`reachable_floor`).
Computed from the true map and the camera's poses only, never from the robot's map.
"""

from __future__ import annotations

import math
from typing import Sequence

import numpy as np

REACHABLE_CLEARANCE_M = 0.27   # robot radius 0.25 m + 0.02 m


def wall_faces(cells: np.ndarray) -> np.ndarray:
    """Boolean (H, W): occupied cells (>= 100) with a free (0) 4-neighbour."""
    occ = cells >= 100
    free = cells == 0
    near_free = np.zeros_like(free)
    near_free[1:, :] |= free[:-1, :]
    near_free[:-1, :] |= free[1:, :]
    near_free[:, 1:] |= free[:, :-1]
    near_free[:, :-1] |= free[:, 1:]
    return occ & near_free


def reachable_floor(cells: np.ndarray, resolution: float, origin, start_xy: Sequence[float],
                    clearance_m: float = REACHABLE_CLEARANCE_M) -> np.ndarray:
    """Boolean (H, W): free cells at least ``clearance_m`` from any wall or unknown cell,
    4-connected to the start (or, when the start cell itself is too close to a wall, to
    the nearest such cell)."""
    import cv2

    from placard_discovery.world.placement import clearance_m as clearance
    ok = (clearance(cells, resolution) >= clearance_m).astype(np.uint8)
    if not ok.any():
        return ok.astype(bool)
    _, labels = cv2.connectedComponents(ok, connectivity=4)
    h, w = cells.shape
    c = int(np.clip(math.floor((start_xy[0] - origin[0]) / resolution), 0, w - 1))
    r = int(np.clip(math.floor((start_xy[1] - origin[1]) / resolution), 0, h - 1))
    if not ok[r, c]:
        rr, cc = np.nonzero(ok)
        k = int(np.argmin((rr - r) ** 2 + (cc - c) ** 2))
        r, c = int(rr[k]), int(cc[k])
    return labels == labels[r, c]


class WallCoverage:
    """Accumulates which wall-face cells the camera saw, passively and in active scans.

    Args:
        cells: ground-truth grid (H, W), rows = y; >= 100 wall, 0 free, -1 unknown (solid).
        resolution: [m] per cell; origin: (x, y) of cell (0, 0)'s corner [m].
        hfov_rad: horizontal field of view; min_range_m / max_range_m: depth range.
        floor: also mark the floor cells each ray crosses before its first wall
            (``floor_seen``), for :meth:`explored`.
    """

    def __init__(self, cells: np.ndarray, resolution: float, origin, hfov_rad: float = math.radians(58),
                 min_range_m: float = 0.5, max_range_m: float = 4.5, floor: bool = True):
        self.solid = (cells >= 100) | (cells < 0)
        self.faces = wall_faces(cells)
        self.res = float(resolution)
        self.origin = (float(origin[0]), float(origin[1]))
        self.hfov = float(hfov_rad)
        self.min_range = float(min_range_m)
        self.max_range = float(max_range_m)
        self.seen = np.zeros_like(self.faces)
        self.seen_active = np.zeros_like(self.faces)
        self.floor_seen = np.zeros_like(self.faces) if floor else None
        # rays half a cell apart at max range (walls seen at grazing angles need them);
        # samples every half cell along each
        n_rays = max(2, int(math.ceil(2 * self.hfov * self.max_range / self.res)))
        self._angles = np.linspace(-self.hfov / 2, self.hfov / 2, n_rays)
        self._ranges = np.arange(0.0, self.max_range, self.res / 2)
        self._rays = np.arange(n_rays)

    def visible(self, x: float, y: float, yaw: float) -> np.ndarray:
        """Flat indices of the wall-face cells seen from a camera at (x, y) facing yaw."""
        return self._cast(x, y, yaw, floor=False)[0]

    def _cast(self, x: float, y: float, yaw: float, floor: bool):
        """(wall-face flat indices seen, floor flat indices crossed or None)."""
        h, w = self.solid.shape
        a = yaw + self._angles
        px = x + np.cos(a)[:, None] * self._ranges[None, :]
        py = y + np.sin(a)[:, None] * self._ranges[None, :]
        cx = np.floor((px - self.origin[0]) / self.res).astype(int)
        cy = np.floor((py - self.origin[1]) / self.res).astype(int)
        inside = (cx >= 0) & (cy >= 0) & (cx < w) & (cy < h)
        hit = np.ones_like(inside)  # outside the grid counts as solid
        hit[inside] = self.solid[cy[inside], cx[inside]]
        first = np.argmax(hit, axis=1)            # first solid sample along each ray
        rays = self._rays
        hit_first = hit[rays, first]
        ok = hit_first & inside[rays, first]
        ok &= (self._ranges[first] >= self.min_range)
        idx = cy[rays[ok], first[ok]] * w + cx[rays[ok], first[ok]]
        idx = np.unique(idx)
        floor_idx = None
        if floor:
            # the samples before each ray's first solid one (all of them when it hits
            # nothing within range) are free and inside the grid
            n = np.where(hit_first, first, len(self._ranges))
            before = np.arange(len(self._ranges))[None, :] < n[:, None]
            floor_idx = cy[before] * w + cx[before]
        return idx[self.faces.ravel()[idx]], floor_idx

    def observe(self, x: float, y: float, yaw: float, active: bool = False) -> None:
        """Record one camera frame from (x, y, yaw) of the optical axis in map."""
        idx, floor_idx = self._cast(x, y, yaw, floor=self.floor_seen is not None)
        self.seen.ravel()[idx] = True
        if active:
            self.seen_active.ravel()[idx] = True
        if floor_idx is not None:
            self.floor_seen.ravel()[floor_idx] = True

    def observe_camera(self, T_map_camera: np.ndarray, active: bool = False) -> None:
        """Record one camera frame from the 4x4 pose of its optical frame in map (the
        optical z axis is the viewing direction)."""
        T = T_map_camera
        self.observe(T[0, 3], T[1, 3], math.atan2(T[1, 2], T[0, 2]), active=active)

    def explored(self, reachable: np.ndarray) -> dict:
        """``explored_fraction`` (seen reachable floor / reachable floor, 4 decimals) and
        ``reachable_m2`` for a :func:`reachable_floor` mask."""
        if self.floor_seen is None:
            raise ValueError("WallCoverage(floor=False) keeps no floor")
        n = int(reachable.sum())
        seen = int((self.floor_seen & reachable).sum())
        return {"explored_fraction": round(seen / n, 4) if n else 0.0,
                "reachable_m2": round(n * self.res ** 2, 2)}

    def unseen(self, reachable: np.ndarray) -> np.ndarray:
        """Boolean (H, W): reachable floor no ray crossed (for the run's picture)."""
        return reachable & ~self.floor_seen

    @property
    def passive(self) -> float:
        total = int(self.faces.sum())
        return float(self.seen.sum()) / total if total else 0.0

    @property
    def active(self) -> float:
        seen = int(self.seen.sum())
        return float(self.seen_active.sum()) / seen if seen else 0.0
