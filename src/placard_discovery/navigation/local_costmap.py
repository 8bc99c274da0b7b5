"""Obstacle look-ups around the robot on the inflated costmap: clearance to the nearest
lethal cell and a swept-disc collision check of a predicted motion (unicycle arcs)."""

from __future__ import annotations

import math
from typing import Optional, Tuple

import numpy as np


def integrate_unicycle(pose: Tuple[float, float, float], v: float, w: float, dt: float):
    """Exact unicycle motion over dt [s] at (v [m/s], w [rad/s]): the new (x, y, yaw)."""
    x, y, th = pose
    if abs(w) < 1e-9:
        return x + v * dt * math.cos(th), y + v * dt * math.sin(th), th
    th2 = th + w * dt
    r = v / w
    return x + r * (math.sin(th2) - math.sin(th)), y - r * (math.cos(th2) - math.cos(th)), th2


class LocalCostmap:
    """A view of a costmap as an (H, W) int8 array with its geometry.

    lethal_value: cells >= this are obstacles for the clearance (100: only obstacles, not
    the inscribed zone); unknown_is_obstacle: count unknown (-1) cells as obstacles too,
    except those ``known_free`` marks (the cells the robot's footprint has covered).
    ``unknown``: (H, W) bool, the unknown cells of the map the costmap was inflated from
    (inflation writes the inscribed cost over unknown cells beside a wall, so the costmap
    alone no longer shows them), or None: the costmap's own -1 cells.
    ``blind``: (x, y, yaw, half_fov_rad, range_m) of a depth camera whose near range is
    blind, or None: the unknown cells inside that sector count as obstacles (a surface
    nearer than a camera's minimum range returns no depth, so it stays unknown however
    long the camera looks at it; free space there would have been seen from farther).
    """

    def __init__(self, cells: np.ndarray, resolution: float, origin_x: float, origin_y: float,
                 lethal_value: int = 100, unknown_is_obstacle: bool = False,
                 known_free: Optional[np.ndarray] = None, unknown: Optional[np.ndarray] = None):
        self.cells = cells
        self.resolution = float(resolution)
        self.origin_x = float(origin_x)
        self.origin_y = float(origin_y)
        self.lethal_value = lethal_value
        self.unknown_is_obstacle = unknown_is_obstacle
        # (H, W) bool or None: unknown cells known to be free all the same (the robot's own
        # footprint has been there), never obstacles
        self.known_free = known_free
        self.unknown = unknown
        self.blind: Optional[Tuple[float, float, float, float, float]] = None

    @classmethod
    def from_grid(cls, grid, **kwargs) -> "LocalCostmap":
        return cls(grid.to_array(), grid.resolution, grid.origin_x, grid.origin_y, **kwargs)

    def cell_of(self, x: float, y: float):
        """(col, row) of a map point, or None outside."""
        c = int(math.floor((x - self.origin_x) / self.resolution))
        r = int(math.floor((y - self.origin_y) / self.resolution))
        h, w = self.cells.shape
        return (c, r) if 0 <= c < w and 0 <= r < h else None

    def value_at(self, x: float, y: float) -> int:
        """The cost at a map point; 100 outside the grid."""
        cr = self.cell_of(x, y)
        return 100 if cr is None else int(self.cells[cr[1], cr[0]])

    def obstacles_near(self, x: float, y: float, radius_m: float) -> np.ndarray:
        """(K, 2) map centres of the obstacle cells within a square of half-size radius_m;
        cells outside the grid count as obstacles along the border."""
        res = self.resolution
        h, w = self.cells.shape
        c0 = int(math.floor((x - radius_m - self.origin_x) / res))
        c1 = int(math.floor((x + radius_m - self.origin_x) / res))
        r0 = int(math.floor((y - radius_m - self.origin_y) / res))
        r1 = int(math.floor((y + radius_m - self.origin_y) / res))
        cc0, cc1, rr0, rr1 = max(c0, 0), min(c1, w - 1), max(r0, 0), min(r1, h - 1)
        pts = []
        if cc0 <= cc1 and rr0 <= rr1:
            win = self.cells[rr0:rr1 + 1, cc0:cc1 + 1]
            mask = win >= self.lethal_value
            if self.unknown_is_obstacle:
                mask |= self._unknown(win, cc0, rr0)
            elif self.blind is not None:
                mask |= self._blind_unknown(win, cc0, rr0)
            rows, cols = np.nonzero(mask)
            pts.append(np.column_stack([self.origin_x + (cols + cc0 + 0.5) * res,
                                        self.origin_y + (rows + rr0 + 0.5) * res]))
        # The outside of the grid is solid: the nearest outside cell centres on each side.
        if c0 < 0 or c1 >= w or r0 < 0 or r1 >= h:
            border = []
            if c0 < 0:
                border.append((self.origin_x - 0.5 * res, y))
            if c1 >= w:
                border.append((self.origin_x + (w + 0.5) * res, y))
            if r0 < 0:
                border.append((x, self.origin_y - 0.5 * res))
            if r1 >= h:
                border.append((x, self.origin_y + (h + 0.5) * res))
            pts.append(np.asarray(border, dtype=float))
        return np.concatenate(pts) if pts else np.zeros((0, 2))

    def unseen_near(self, x: float, y: float, radius_m: float) -> np.ndarray:
        """(K, 2) map centres of the unknown cells (less ``known_free``) within a square of
        half-size radius_m that the camera (``blind``: its pose and half field of view)
        does not see now: outside its sector, no frame maps them before the robot gets
        there. Empty without a camera sector or when unknown cells are obstacles anyway."""
        if self.blind is None or self.unknown_is_obstacle:
            return np.zeros((0, 2))
        res = self.resolution
        h, w = self.cells.shape
        c0 = max(int(math.floor((x - radius_m - self.origin_x) / res)), 0)
        c1 = min(int(math.floor((x + radius_m - self.origin_x) / res)), w - 1)
        r0 = max(int(math.floor((y - radius_m - self.origin_y) / res)), 0)
        r1 = min(int(math.floor((y + radius_m - self.origin_y) / res)), h - 1)
        if c0 > c1 or r0 > r1:
            return np.zeros((0, 2))
        rows, cols = np.nonzero(self._unknown(self.cells[r0:r1 + 1, c0:c1 + 1], c0, r0))
        px = self.origin_x + (cols + c0 + 0.5) * res
        py = self.origin_y + (rows + r0 + 0.5) * res
        outside = self._bearing(px, py) > self.blind[3]
        return np.column_stack([px[outside], py[outside]])

    def _bearing(self, px: np.ndarray, py: np.ndarray) -> np.ndarray:
        """|angle| [rad] between the camera's heading (``blind``) and each map point."""
        bx, by, byaw = self.blind[:3]
        off = np.arctan2(py - by, px - bx) - byaw
        return np.abs(np.arctan2(np.sin(off), np.cos(off)))

    def _unknown(self, win: np.ndarray, c0: int, r0: int) -> np.ndarray:
        """Unknown cells of the window (top-left cell c0, r0) that ``known_free`` does not mark."""
        if self.unknown is None:
            unknown = win < 0
        else:
            unknown = self.unknown[r0:r0 + win.shape[0], c0:c0 + win.shape[1]].copy()
        if self.known_free is not None:
            unknown &= ~self.known_free[r0:r0 + win.shape[0], c0:c0 + win.shape[1]]
        return unknown

    def _blind_unknown(self, win: np.ndarray, c0: int, r0: int) -> np.ndarray:
        """Unknown cells of the window (top-left cell c0, r0) inside the blind sector."""
        bx, by, _, half_fov, rng = self.blind
        unknown = self._unknown(win, c0, r0)
        if not unknown.any():
            return unknown
        res = self.resolution
        rows, cols = np.nonzero(unknown)
        px = self.origin_x + (cols + c0 + 0.5) * res
        py = self.origin_y + (rows + r0 + 0.5) * res
        inside = ((px - bx) ** 2 + (py - by) ** 2 <= rng * rng) & (self._bearing(px, py) <= half_fov)
        out = np.zeros_like(unknown)
        out[rows[inside], cols[inside]] = True
        return out

    @staticmethod
    def clearance(points_xy: np.ndarray, obstacles: np.ndarray) -> np.ndarray:
        """Distance [m] from each point to the nearest obstacle cell centre (inf if none)."""
        points_xy = np.atleast_2d(points_xy)
        if len(obstacles) == 0:
            return np.full(len(points_xy), np.inf)
        d2 = ((points_xy[:, None, :] - obstacles[None, :, :]) ** 2).sum(axis=2)
        return np.sqrt(d2.min(axis=1))
