"""The robot's trail: where its centre has been, as evidence of where it fits.

A costmap can close behind the robot: specks seen on a ragged doorway after it drove
through, or a wall face seen from closer, put the inscribed zone across the way it came
in, and a room it stands in becomes a pocket no plan leaves (gdc_4 IFE seed 0 at
bce8d5b ended so, in a 2 m^2 room off a corridor, "no reachable frontier left"). The
robot's own centre passed there without touching anything, so a cell of the trail is
traversable whatever the inscribed zone says of it; an obstacle cell (lethal) never is.
The trail opens such cells to the planner (:class:`~placard_discovery.navigation.
navigator.Navigator`) and to the explorer's reachability, once the plain search has
failed, and nowhere else.
"""

from __future__ import annotations

import math
from typing import List, Optional

import numpy as np

from placard_discovery import _core


class Trail:
    """The robot centre's positions in the map frame, densified to ``spacing_m`` (half a
    5 cm cell: consecutive points lie in the same or 8-adjacent cells)."""

    def __init__(self, spacing_m: float = 0.025):
        self.spacing_m = float(spacing_m)
        self._chunks: List[np.ndarray] = []
        self._last: Optional[np.ndarray] = None
        self._cache = None          # (number of points, grid geometry, flat cell indices)

    def __len__(self) -> int:
        return int(sum(len(c) for c in self._chunks))

    def add(self, x: float, y: float) -> None:
        """The robot's centre is at (x, y) [m]; the segment from the last position is filled
        in. Non-finite positions are ignored."""
        p = np.array([float(x), float(y)])
        if not np.all(np.isfinite(p)):
            return
        if self._last is None:
            self._chunks.append(p[None])
        else:
            d = float(np.hypot(*(p - self._last)))
            if d < self.spacing_m:
                return
            n = int(math.ceil(d / self.spacing_m))
            t = np.arange(1, n + 1)[:, None] / n
            self._chunks.append(self._last + (p - self._last) * t)
        self._last = p

    def points(self) -> np.ndarray:
        """(N, 2) positions [m]."""
        return np.concatenate(self._chunks) if self._chunks else np.zeros((0, 2))

    def cells(self, grid) -> np.ndarray:
        """Flat indices (y * width + x) of the grid cells the trail passed, each once."""
        geometry = (grid.width, grid.height, grid.resolution, grid.origin_x, grid.origin_y)
        n = len(self)
        if self._cache is not None and self._cache[:2] == (n, geometry):
            return self._cache[2]
        pts = self.points()
        cx = np.floor((pts[:, 0] - grid.origin_x) / grid.resolution).astype(np.int64)
        cy = np.floor((pts[:, 1] - grid.origin_y) / grid.resolution).astype(np.int64)
        inside = (cx >= 0) & (cy >= 0) & (cx < grid.width) & (cy < grid.height)
        idx = np.unique(cy[inside] * grid.width + cx[inside])
        self._cache = (n, geometry, idx)
        return idx

    def opened(self, costmap, closed_from: int, open_value: int):
        """A copy of ``costmap`` (Grid2D) in which the trail's cells valued from
        ``closed_from`` up to 99 (the inscribed zone; never 100, an obstacle) hold
        ``open_value``; None when no trail cell is so closed."""
        idx = self.cells(costmap)
        if idx.size == 0:
            return None
        v = _core.grid_values(costmap, idx)
        shut = idx[(v >= closed_from) & (v < 100)]
        if shut.size == 0:
            return None
        cells = costmap.to_array()
        cells.reshape(-1)[shut] = open_value
        return _core.Grid2D(cells, costmap.resolution, costmap.origin_x, costmap.origin_y)
