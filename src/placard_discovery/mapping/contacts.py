"""Bumper contacts as obstacles of the projected map, for good.

A depth camera misses what is beside or below its view and what is thinner than the
mapper's ray spacing: a 5 cm post is cleared again by the rays that pass its voxel. A
bumper contact is certain, and a building's walls do not move, so each contact point
(kobuki_bumper2pc's cloud, in the map frame) keeps its cell occupied in the 2-D projection
whatever the camera's rays say later; the OctoMap itself holds only what the camera saw.
A bumper says which third of the robot's front touched, not the exact point, so each
contact marks the cells within ``mark_radius_m`` of its point: at 5 cm cells a contact
reported one cell beside a 5 cm post still covers it (on floor_d1 the robot kept pushing
into a post whose marked cell was the one next to it). The cells under the robot's
footprint when it touched are left out, as costmap_2d clears the footprint: the robot
stands there, and a mark under it would put the robot inside an obstacle of its own map,
where the controller allows no motion along the wall. Both drivers overlay the same
:class:`ContactLayer` on the mapper's grid.
"""

from __future__ import annotations

from typing import Optional, Tuple

import numpy as np

from placard_discovery import _core

OCCUPIED = 100
# bumper points lie this far outside the robot's edge (the simulator's, and
# kobuki_bumper2pc's pointcloud_radius a little beyond the base) [m]
BUMPER_EDGE_OFFSET_M = 0.02


class ContactLayer:
    """Contact points [m] (map frame) kept occupied, with the cells within
    ``mark_radius_m`` of each, over any grid of the map frame."""

    def __init__(self, mark_radius_m: float = 0.08):
        if not mark_radius_m >= 0.0:
            raise ValueError("mark_radius_m must be >= 0")
        self.mark_radius_m = float(mark_radius_m)
        self._xy = np.zeros((0, 2))
        self._robot = np.zeros((0, 3))     # per point: the robot's (x, y, radius) at contact

    def __len__(self) -> int:
        return len(self._xy)

    def state(self) -> dict:
        """The points and the robot's footprint at each, as plain arrays (a checkpoint)."""
        return {"contact_xy": self._xy.copy(), "contact_robot": self._robot.copy()}

    def set_state(self, state: dict) -> None:
        """Take back what :meth:`state` gave; raises ValueError for arrays of another shape."""
        xy = np.asarray(state["contact_xy"], float).reshape(-1, 2)
        robot = np.asarray(state["contact_robot"], float).reshape(-1, 3)
        if len(xy) != len(robot):
            raise ValueError("contact_xy and contact_robot differ in length")
        self._xy, self._robot = xy, robot

    def add(self, p_map: np.ndarray, robot_xy=None) -> None:
        """Add contact points ((N, 2) or (N, 3) map points [m]; z is dropped; a point
        within 1 cm of one already held is not added again). ``robot_xy``: where the robot
        stood when it touched [m]; its footprint (the disc through the point less
        BUMPER_EDGE_OFFSET_M) is left unmarked."""
        p = np.asarray(p_map, float).reshape(len(p_map), -1)[:, :2]
        for q in p[np.isfinite(p).all(axis=1)]:
            if len(self._xy) == 0 or ((self._xy - q) ** 2).sum(axis=1).min() > 1e-4:
                if robot_xy is None:
                    rb = (np.nan, np.nan, 0.0)
                else:
                    rx, ry = float(robot_xy[0]), float(robot_xy[1])
                    edge = float(np.hypot(q[0] - rx, q[1] - ry)) - BUMPER_EDGE_OFFSET_M
                    rb = (rx, ry, max(0.0, edge))
                self._xy = np.vstack([self._xy, q])
                self._robot = np.vstack([self._robot, rb])

    def remove_in_box(self, x0: float, y0: float, x1: float, y1: float) -> int:
        """Forget the contact points inside [x0, x1] x [y0, y1] (map frame [m]); how many."""
        inside = ((self._xy[:, 0] >= x0) & (self._xy[:, 0] <= x1) &
                  (self._xy[:, 1] >= y0) & (self._xy[:, 1] <= y1))
        self._xy, self._robot = self._xy[~inside], self._robot[~inside]
        return int(inside.sum())

    def _cells(self, grid, xy: np.ndarray, robot: Optional[np.ndarray] = None
               ) -> Tuple[np.ndarray, np.ndarray]:
        """Cells (x, y) on ``grid`` whose centres lie within mark_radius_m of a point (and
        each point's own cell), without those under ``robot`` ((N, 3): x, y, radius per
        point; NaN: none)."""
        res = grid.resolution
        n = int(np.ceil(self.mark_radius_m / res))
        dx, dy = np.meshgrid(np.arange(-n, n + 1), np.arange(-n, n + 1))
        dx, dy = dx.ravel(), dy.ravel()
        cx0 = np.floor((xy[:, 0] - grid.origin_x) / res).astype(np.int64)
        cy0 = np.floor((xy[:, 1] - grid.origin_y) / res).astype(np.int64)
        cx = (cx0[:, None] + dx[None, :])
        cy = (cy0[:, None] + dy[None, :])
        centre_x = grid.origin_x + (cx + 0.5) * res
        centre_y = grid.origin_y + (cy + 0.5) * res
        near = (centre_x - xy[:, :1]) ** 2 + (centre_y - xy[:, 1:2]) ** 2 <= self.mark_radius_m ** 2
        near |= (dx == 0)[None, :] & (dy == 0)[None, :]
        if robot is not None:   # not under the footprint the robot had when it touched
            under = (centre_x - robot[:, :1]) ** 2 + (centre_y - robot[:, 1:2]) ** 2 < robot[:, 2:3] ** 2
            near &= ~under
        cx, cy = cx[near], cy[near]
        inside = (cx >= 0) & (cy >= 0) & (cx < grid.width) & (cy < grid.height)
        return cx[inside], cy[inside]

    def box(self, grid, p_map: np.ndarray) -> "_core.CellBox":
        """The cell box of some map points on ``grid`` (empty when none lies on it)."""
        cx, cy = self._cells(grid, np.asarray(p_map, float).reshape(len(p_map), -1)[:, :2])
        if cx.size == 0:
            return _core.CellBox()
        return _core.CellBox(int(cx.min()), int(cy.min()), int(cx.max()), int(cy.max()))

    def overlay(self, grid) -> "_core.Grid2D":
        """``grid`` with every contact cell on it occupied (the same object when there is
        nothing to mark)."""
        if len(self._xy) == 0 or grid.width == 0:
            return grid
        cx, cy = self._cells(grid, self._xy, self._robot)
        if cx.size == 0:
            return grid
        cells = grid.to_array()
        if np.all(cells[cy, cx] == OCCUPIED):
            return grid
        cells[cy, cx] = OCCUPIED
        return _core.Grid2D(cells, grid.resolution, grid.origin_x, grid.origin_y)


def contact_points(T_map_base: np.ndarray, points_base: np.ndarray) -> np.ndarray:
    """Bumper points (N, 3) in base_link to the map frame with a 4x4 T_map_base."""
    pts = np.asarray(points_base, float).reshape(-1, 3)
    return (T_map_base[:3, :3] @ pts.T).T + T_map_base[:3, 3]

