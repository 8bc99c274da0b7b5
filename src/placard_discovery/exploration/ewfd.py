"""Expanding Wavefront Frontier Detection on an occupancy grid (paper Sec. III-A).

EWFD (Quin, Alempijevic, Paul, Liu, "Expanding Wavefront Frontier Detection: An Approach
for Efficiently Detecting Frontier Cells", ACRA 2014) keeps the searched space and the
frontier between map updates and only searches what changed; WFD (Keidar & Kaminka), the
baseline, searches the whole reachable free space from the robot on every update, as
explore_lite's ``frontier_search`` does. Both run in the C++ core
(``placard_discovery._core``, include/placard_discovery/ewfd.hpp) and give the same
frontier set: free cells reachable from the robot over free cells (4-connected) with an
unknown 4-neighbour. Blobs are 8-connected groups of frontier cells; blobs smaller than
``min_blob_cells`` (10 in the paper) are pruned; each has a centroid.

:class:`FrontierDetector` owns a copy of the grid (``nav_msgs/OccupancyGrid`` values: -1
unknown, 0 free, 100 occupied), takes full maps or patches, and runs the detector lazily
with the union of the boxes changed since the last run.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import List, Optional, Tuple

import numpy as np

from placard_discovery import _core

DETECTORS = ("ewfd", "wfd")


def changed_box(before: np.ndarray, after: np.ndarray) -> Optional[Tuple[int, int, int, int]]:
    """(x0, y0, x1, y1), inclusive, of the cells that differ between two (h, w) grids;
    None when they are equal."""
    diff = before != after
    rows = np.flatnonzero(diff.any(axis=1))
    if rows.size == 0:
        return None
    cols = np.flatnonzero(diff[rows[0]:rows[-1] + 1].any(axis=0))
    return int(cols[0]), int(rows[0]), int(cols[-1]), int(rows[-1])


@dataclass
class Blob:
    """An 8-connected frontier blob."""
    cells: np.ndarray          # linear cell indices (y * width + x), ascending
    centroid: Tuple[float, float]   # map (x, y) [m]: mean of the cell centres
    closest: Tuple[float, float]    # map (x, y) [m] of the blob's cell nearest the centroid
    closest_cell: Tuple[int, int]   # that cell (x, y)

    @property
    def size(self) -> int:
        return int(self.cells.size)


class FrontierDetector:
    """Frontier cells and blobs of an occupancy grid kept up to date map after map.

    ``kind`` is "ewfd" (incremental, the default) or "wfd" (full search every time).
    ``free_max``: cells with 0 <= value <= free_max are free space.
    """

    def __init__(self, kind: str = "ewfd", free_max: int = 0):
        if kind not in DETECTORS:
            raise ValueError(f"detector must be one of {DETECTORS}, not {kind!r}")
        self.kind = kind
        self.free_max = int(free_max)
        self._detector = (_core.ExpandingWavefrontFrontierDetector(self.free_max) if kind == "ewfd"
                          else _core.WavefrontFrontierDetector(self.free_max))
        self._blobber = _core.FrontierBlobber()
        self.grid: Optional[_core.Grid2D] = None
        self.cells: Optional[np.ndarray] = None   # (h, w) int8, our copy
        self._pending: Optional[_core.CellBox] = None
        self._robot_xy: Optional[Tuple[float, float]] = None
        self._ran_for: Optional[Tuple[int, int]] = None
        self._frontier = np.zeros(0, dtype=np.int64)
        self.version = 0                          # bumps with every change of the map
        self.geometry_version = 0                 # bumps with every new geometry
        self._unseen: Optional[_core.CellBox] = None   # changed since take_changes()

    # ------------------------------------------------------------------ map input
    def set_map(self, cells: np.ndarray, resolution: float, origin_x: float, origin_y: float,
                changed: Optional[Tuple[int, int, int, int]] = None) -> None:
        """A full map. With the same geometry as before, only the cells that changed are
        searched again (``changed`` = (x0, y0, x1, y1) when the caller knows it, else the
        difference to the previous map); a new geometry restarts the detector."""
        cells = np.ascontiguousarray(cells, dtype=np.int8)
        if cells.ndim != 2:
            raise ValueError("map cells must be a (height, width) array")
        g = self.grid
        same = (g is not None and (g.height, g.width) == cells.shape and g.resolution == resolution
                and g.origin_x == origin_x and g.origin_y == origin_y)
        if not same:
            self.grid = _core.Grid2D(cells, float(resolution), float(origin_x), float(origin_y))
            self.cells = cells.copy()
            self._pending = _core.CellBox(0, 0, cells.shape[1] - 1, cells.shape[0] - 1)
            self.version += 1
            self.geometry_version += 1
            self._unseen = None
            return
        box = changed if changed is not None else changed_box(self.cells, cells)
        if box is None:
            return
        x0, y0, x1, y1 = box
        patch = cells[y0:y1 + 1, x0:x1 + 1]
        self.apply_patch(x0, y0, patch)

    def apply_patch(self, x0: int, y0: int, patch: np.ndarray) -> None:
        """Cells (h, w) written at cell (x0, y0), as a map_msgs/OccupancyGridUpdate."""
        if self.grid is None:
            raise RuntimeError("apply_patch before the first set_map")
        patch = np.ascontiguousarray(patch, dtype=np.int8)
        if patch.size == 0:
            return
        box = _core.patch_grid(self.grid, int(x0), int(y0), patch)
        self.cells[y0:y0 + patch.shape[0], x0:x0 + patch.shape[1]] = patch
        self._pending = box if self._pending is None else self._pending.merged(box)
        self._unseen = box if self._unseen is None else self._unseen.merged(box)
        self.version += 1

    def take_changes(self) -> Optional[_core.CellBox]:
        """The box of cells changed (same geometry) since the last call, for a consumer
        that keeps its own derived grid up to date (None: nothing changed)."""
        box, self._unseen = self._unseen, None
        return box

    def set_robot(self, x_m: float, y_m: float) -> None:
        """The robot's position in the map frame [m]."""
        self._robot_xy = (float(x_m), float(y_m))

    def robot_cell(self) -> Tuple[int, int]:
        """The robot's cell (x, y); (-1, -1) when unknown or off the grid."""
        if self.grid is None or self._robot_xy is None:
            return (-1, -1)
        cell = self.grid.world_to_cell(*self._robot_xy)
        return cell if cell is not None else (-1, -1)

    # ------------------------------------------------------------------ detection
    @property
    def has_map(self) -> bool:
        return self.grid is not None

    def frontier(self) -> np.ndarray:
        """Frontier cells, ascending linear indices; runs the detector if anything changed."""
        self._run()
        return self._frontier

    def _run(self) -> None:
        if self.grid is None:
            return
        rx, ry = self.robot_cell()
        if self._pending is None and self._ran_for == (rx, ry):
            return
        if self.kind == "ewfd":
            box = self._pending if self._pending is not None else _core.CellBox()
            self._detector.update(self.grid, box, rx, ry)
        else:
            self._detector.update(self.grid, rx, ry)
        self._pending = None
        self._ran_for = (rx, ry)
        self._frontier = self._detector.frontier()

    def blobs(self, min_blob_cells: int = 10, link_cells: int = 1) -> List[Blob]:
        """Blobs of at least min_blob_cells frontier cells; cells within link_cells of each
        other (Chebyshev) are one blob (1: 8-connected)."""
        f = self.frontier()
        if self.grid is None or f.size == 0:
            return []
        out = []
        w = self.grid.width
        for b in self._blobber.blobs(self.grid, f, int(min_blob_cells), int(link_cells)):
            cx, cy = int(b.closest_cell % w), int(b.closest_cell // w)
            out.append(Blob(cells=b.cells, centroid=(b.centroid_x, b.centroid_y),
                            closest=self.grid.cell_to_world(cx, cy), closest_cell=(cx, cy)))
        return out

    @property
    def start_cell(self) -> int:
        """Linear start cell of the last run; -1 when the robot had no free cell at or
        near it (off the grid, or nothing known free yet)."""
        return int(self._detector.start_cell)

    @property
    def searched_cells(self) -> int:
        """Cells the detector's last run visited."""
        return int(self._detector.searched_cells)
