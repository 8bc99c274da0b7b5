"""Wall coverage as the paper defines it (Table 1).

- passive: share of the ground-truth wall that the camera observed during the run;
- active: share of the observed wall that was observed during active scans.

"The wall" is the set of wall-face cells of the ground-truth grid: occupied cells with a
free 4-neighbour (the inside of a thick wall can never be seen, so counting it would only
scale the figure). A cell is observed by a frame when a ray of the camera's horizontal
field of view, cast from the camera's position over the ground-truth grid, first hits it
within the depth range (occlusion by other walls included). The walls are 2.5 m high and
the camera's vertical field of view covers them from 0.5 m on, so a 2-D cast suffices.
"""

from __future__ import annotations

import math

import numpy as np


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


class WallCoverage:
    """Accumulates which wall-face cells the camera saw, passively and in active scans.

    Args:
        cells: ground-truth grid (H, W), rows = y; >= 100 wall, 0 free, -1 unknown (solid).
        resolution: [m] per cell; origin: (x, y) of cell (0, 0)'s corner [m].
        hfov_rad: horizontal field of view; min_range_m / max_range_m: depth range.
    """

    def __init__(self, cells: np.ndarray, resolution: float, origin, hfov_rad: float = math.radians(58),
                 min_range_m: float = 0.5, max_range_m: float = 4.5):
        self.solid = (cells >= 100) | (cells < 0)
        self.faces = wall_faces(cells)
        self.res = float(resolution)
        self.origin = (float(origin[0]), float(origin[1]))
        self.hfov = float(hfov_rad)
        self.min_range = float(min_range_m)
        self.max_range = float(max_range_m)
        self.seen = np.zeros_like(self.faces)
        self.seen_active = np.zeros_like(self.faces)
        # rays half a cell apart at max range (walls seen at grazing angles need them);
        # samples every half cell along each
        n_rays = max(2, int(math.ceil(2 * self.hfov * self.max_range / self.res)))
        self._angles = np.linspace(-self.hfov / 2, self.hfov / 2, n_rays)
        self._ranges = np.arange(0.0, self.max_range, self.res / 2)

    def visible(self, x: float, y: float, yaw: float) -> np.ndarray:
        """Flat indices of the wall-face cells seen from a camera at (x, y) facing yaw."""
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
        rays = np.arange(len(a))
        ok = hit[rays, first] & inside[rays, first]
        ok &= (self._ranges[first] >= self.min_range)
        idx = cy[rays[ok], first[ok]] * w + cx[rays[ok], first[ok]]
        idx = np.unique(idx)
        return idx[self.faces.ravel()[idx]]

    def observe(self, x: float, y: float, yaw: float, active: bool = False) -> None:
        """Record one camera frame from (x, y, yaw) of the optical axis in map."""
        idx = self.visible(x, y, yaw)
        self.seen.ravel()[idx] = True
        if active:
            self.seen_active.ravel()[idx] = True

    @property
    def passive(self) -> float:
        total = int(self.faces.sum())
        return float(self.seen.sum()) / total if total else 0.0

    @property
    def active(self) -> float:
        seen = int(self.seen.sum())
        return float(self.seen_active.sum()) / seen if seen else 0.0
