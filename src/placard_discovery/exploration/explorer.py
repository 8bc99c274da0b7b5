"""The interruptible frontier explorer (paper Sec. III-A and III-B).

Frontier exploration after Yamauchi (1997) on the EWFD detector of
:mod:`placard_discovery.exploration.ewfd`: the goal is the centroid of the nearest
frontier blob (blobs 8-connected, fewer than ``min_blob_cells`` = 10 cells pruned), and the
frontier list is refreshed after each navigation attempt, success or failure. Interruptable
Frontier Exploration pauses it (``interrupt``) while a placard is scanned and goes on
(``resume``) afterwards.

Beyond the paper, as explore_lite does: a goal whose navigation fails is blacklisted (no
blob whose goal lies within ``blacklist_radius_m`` of it is chosen again), so the robot never
retries an unreachable frontier forever (m-explore issues #40 and #6); so is a goal that was
reached (the robot stands within that radius of it) but whose blob is, right after, again
the best choice within that radius (the sensor cannot clear it from there: it would be sent
again and again; ``blacklist_uncleared``, on by default). Exploration is done
when no reachable, non-blacklisted blob remains. Goal ranking is ``goal_rule="nearest"``
(straight-line distance robot to centroid, the paper's rule) or ``"path"`` (path length on
the grid over cells 0..traversable_max; blobs it cannot reach are dropped).

The blob is chosen by its centroid; the point sent to navigation is by default the
centroid when its cell is free and at least ``goal_clearance_m`` from obstacles, else the
blob's nearest such cell (``goal_point="free_centroid"``): a navigation stack refuses goals
in unknown space or against walls (``goal_point="centroid"`` is the paper's pure rule).

No ROS here: the ``explorer`` node (scripts/explorer) wires this class to /map, move_base
and its services.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass
from typing import List, Optional, Tuple

import numpy as np

from placard_discovery import _core
from placard_discovery.exploration.ewfd import Blob, FrontierDetector

GOAL_RULES = ("nearest", "path")
GOAL_POINTS = ("centroid", "closest", "free_centroid")


class ExplorerState(enum.IntEnum):
    """As ExplorationStatus.msg."""
    EXPLORING = 0
    INTERRUPTED = 1
    DONE = 2
    IDLE = 3

    @property
    def label(self) -> str:
        return self.name.lower()


@dataclass
class FrontierGoal:
    """An exploration goal: where to drive (map frame [m]) and why."""
    x: float
    y: float
    yaw: float                       # facing from the robot towards the goal [rad]
    centroid: Tuple[float, float]    # the blob's centroid [m]
    blob_size: int                   # frontier cells of the blob
    distance_m: float                # by the goal rule (straight line or path length)


@dataclass
class ExplorerParams:
    min_blob_cells: int = 10          # blobs smaller than this are pruned [cells]
    blacklist_radius_m: float = 0.5   # a failed goal blocks goals this close to it [m]
    goal_rule: str = "nearest"        # "nearest" (straight line, the paper) or "path"
    goal_point: str = "free_centroid" # drive to the blob's "centroid" (the paper's, may lie in
                                      # unknown space), its "closest" cell to the centroid, or
                                      # "free_centroid": the centroid when its cell is free (and
                                      # clear), else the closest (clear) cell
    detector: str = "ewfd"            # "ewfd" or "wfd" (baseline)
    free_max: int = 0                 # cells 0..free_max are free space for the detector
    traversable_max: Optional[int] = None  # cells 0..this are passable for goal_rule="path" (None: free_max)
    blacklist_uncleared: bool = True  # blacklist a reached goal whose blob is at once the best again
    goal_clearance_m: float = 0.30    # > 0: goal points ("closest", "free_centroid") keep this far
                                      # from obstacle cells; blobs with no such cell are skipped [m]

    def validate(self) -> None:
        if self.min_blob_cells < 1:
            raise ValueError("min_blob_cells must be >= 1")
        if not self.blacklist_radius_m >= 0.0:
            raise ValueError("blacklist_radius_m must be >= 0")
        if self.goal_rule not in GOAL_RULES:
            raise ValueError(f"goal_rule must be one of {GOAL_RULES}, not {self.goal_rule!r}")
        if self.goal_point not in GOAL_POINTS:
            raise ValueError(f"goal_point must be one of {GOAL_POINTS}, not {self.goal_point!r}")
        if not 0 <= self.free_max <= 100:
            raise ValueError("free_max must be in 0..100")
        if not self.goal_clearance_m >= 0.0:
            raise ValueError("goal_clearance_m must be >= 0")


class Explorer:
    """Frontier exploration that can be interrupted and resumed.

    Feed it maps (:meth:`set_map` / :meth:`apply_patch`) and the robot position
    (:meth:`set_robot`); ask :meth:`next_goal`, report :meth:`on_goal_result`.
    """

    def __init__(self, params: Optional[ExplorerParams] = None, **overrides):
        params = params or ExplorerParams()
        for k, v in overrides.items():
            if not hasattr(params, k):
                raise TypeError(f"unknown explorer parameter {k!r}")
            setattr(params, k, v)
        params.validate()
        self.params = params
        self.detector = FrontierDetector(params.detector, params.free_max)
        self.state = ExplorerState.IDLE
        self.reason = ""
        self.goal: Optional[FrontierGoal] = None
        self.blacklist: List[Tuple[float, float]] = []
        self.blobs: List[Blob] = []        # after pruning and the blacklist, at the last refresh
        self.goals_sent = 0
        self.goals_failed = 0
        self.goals_unclearable = 0         # reached, but their frontier stayed: blacklisted
        self._last_reached: Optional[Tuple[float, float]] = None
        self._clear_costmap = None         # the map inflated by goal_clearance_m
        self._clear_geometry = -1
        self._robot: Optional[Tuple[float, float]] = None

    # ------------------------------------------------------------------ inputs
    def set_map(self, cells: np.ndarray, resolution: float, origin_x: float, origin_y: float,
                changed: Optional[Tuple[int, int, int, int]] = None) -> None:
        """A full occupancy grid (h, w) int8; see FrontierDetector.set_map."""
        self.detector.set_map(cells, resolution, origin_x, origin_y, changed)

    def apply_patch(self, x0: int, y0: int, patch: np.ndarray) -> None:
        """A partial update (map_msgs/OccupancyGridUpdate) at cell (x0, y0)."""
        self.detector.apply_patch(x0, y0, patch)

    def set_robot(self, x_m: float, y_m: float) -> None:
        """The robot's position in the map frame [m]."""
        self._robot = (float(x_m), float(y_m))
        self.detector.set_robot(x_m, y_m)

    # ------------------------------------------------------------------ frontier list
    def _near(self, p: Tuple[float, float], q: Tuple[float, float]) -> bool:
        return (p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2 <= max(self.params.blacklist_radius_m, 1e-9) ** 2

    def _blacklisted(self, p: Tuple[float, float]) -> bool:
        r2 = self.params.blacklist_radius_m ** 2
        return any((p[0] - b[0]) ** 2 + (p[1] - b[1]) ** 2 <= r2 for b in self.blacklist)

    def _clearance_costmap(self):
        """The map inflated by goal_clearance_m (Grid2D; cost 0 = free and more than that
        from every obstacle cell, centre to centre, the costmap's inscribed rule), kept up to
        date incrementally with the map's changed boxes; None when not asked for."""
        c = self.params.goal_clearance_m
        if c <= 0.0:
            return None
        d = self.detector
        params = _core.InflationParams(inscribed_radius=c, inflation_radius=c)
        if self._clear_costmap is None or self._clear_geometry != d.geometry_version:
            d.take_changes()
            self._clear_costmap = _core.inflate(d.grid, params)
            self._clear_geometry = d.geometry_version
        else:
            box = d.take_changes()
            if box is not None:
                _core.inflate_region(d.grid, box, self._clear_costmap, params)
        return self._clear_costmap

    def _clear(self, costmap, cells: np.ndarray) -> np.ndarray:
        v = _core.grid_values(costmap, cells)
        return (v >= 0) & (v <= self.params.free_max)

    def _goal_point(self, blob: Blob) -> Optional[Tuple[float, float]]:
        """Where to send the robot for a blob; None when the blob has no cell with the
        clearance asked for."""
        mode = self.params.goal_point
        if mode == "centroid":
            return blob.centroid
        grid, cells = self.detector.grid, self.detector.cells
        costmap = self._clearance_costmap()
        if mode == "free_centroid":
            cell = grid.world_to_cell(*blob.centroid)
            if cell is not None and 0 <= int(cells[cell[1], cell[0]]) <= self.params.free_max and (
                    costmap is None or self._clear(costmap, np.array([cell[1] * grid.width + cell[0]]))[0]):
                return blob.centroid
        if costmap is None:
            return blob.closest
        ok = self._clear(costmap, blob.cells)
        if not ok.any():
            return None
        w, res = grid.width, grid.resolution
        c = blob.cells[ok]
        xs = grid.origin_x + (c % w + 0.5) * res
        ys = grid.origin_y + (c // w + 0.5) * res
        i = int(np.argmin((xs - blob.centroid[0]) ** 2 + (ys - blob.centroid[1]) ** 2))
        return float(xs[i]), float(ys[i])

    def refresh(self) -> List[Blob]:
        """Re-detect frontiers (incrementally with EWFD) and rebuild the blob list without
        pruned and blacklisted blobs."""
        blobs = self.detector.blobs(self.params.min_blob_cells)
        kept = []
        for b in blobs:
            p = self._goal_point(b)
            if p is not None and not self._blacklisted(p):
                kept.append(b)
        self.blobs = kept
        return self.blobs

    def _ranked(self) -> List[Tuple[float, Blob]]:
        if self._robot is None or not self.blobs:
            return []
        rx, ry = self._robot
        if self.params.goal_rule == "nearest":
            ranked = [(math.hypot(b.centroid[0] - rx, b.centroid[1] - ry), b) for b in self.blobs]
        else:
            grid = self.detector.grid
            cell = self.detector.robot_cell()
            if cell == (-1, -1):
                return []
            tmax = self.params.traversable_max
            field_m = _core.path_distance_field(grid, cell[0], cell[1],
                                                self.params.free_max if tmax is None else int(tmax))
            flat = field_m.ravel()
            ranked = []
            for b in self.blobs:
                d = float(flat[b.cells].min())
                if math.isfinite(d):
                    ranked.append((d, b))
        ranked.sort(key=lambda t: t[0])
        return ranked

    # ------------------------------------------------------------------ the state machine
    def next_goal(self) -> Optional[FrontierGoal]:
        """The next goal: the best non-blacklisted blob after a refresh. None while
        interrupted, before the first map and robot pose or while no cell at or near the
        robot is known free (state idle), or when no blob remains (state done; a later call
        looks again)."""
        if self.state == ExplorerState.INTERRUPTED:
            return None
        if not self.detector.has_map or self._robot is None:
            self.state = ExplorerState.IDLE
            return None
        self.refresh()
        if self.detector.start_cell < 0:
            # Nothing known free at or near the robot (a first, empty map; the robot off
            # the grid): not done, just not started.
            self.goal = None
            self.state = ExplorerState.IDLE
            self.reason = "no free cell at or near the robot yet"
            return None
        if self.state == ExplorerState.IDLE:
            self.reason = ""
        ranked = self._ranked()
        # A goal reached (the robot stands at it) whose blob is still the best one, still
        # there (the sensor cannot clear it from here) would be sent forever: blacklist it.
        reached = (self.params.blacklist_uncleared and self._last_reached is not None
                   and self._near(self._robot, self._last_reached))
        while ranked and reached and self._near(self._goal_point(ranked[0][1]), self._last_reached):
            self.blacklist.append(self._goal_point(ranked[0][1]))
            self.goals_unclearable += 1
            ranked.pop(0)
            self.blobs = [b for b in self.blobs if not self._blacklisted(self._goal_point(b))]
            ranked = [(d, b) for d, b in ranked if not self._blacklisted(self._goal_point(b))]
        self._last_reached = None
        if not ranked:
            self.goal = None
            self.state = ExplorerState.DONE
            return None
        dist, blob = ranked[0]
        gx, gy = self._goal_point(blob)
        rx, ry = self._robot
        self.goal = FrontierGoal(x=gx, y=gy, yaw=math.atan2(gy - ry, gx - rx),
                                 centroid=blob.centroid, blob_size=blob.size, distance_m=dist)
        self.state = ExplorerState.EXPLORING
        self.goals_sent += 1
        return self.goal

    def on_goal_result(self, success: bool) -> None:
        """The outcome of navigating to the current goal. A failure blacklists it. The
        frontier list is refreshed either way. Ignored when there is no current goal (a goal
        abandoned by interrupt)."""
        if self.goal is None:
            return
        if not success:
            self.blacklist.append((self.goal.x, self.goal.y))
            self.goals_failed += 1
        else:
            self._last_reached = (self.goal.x, self.goal.y)
        self.goal = None
        self.refresh()

    def goal_cleared(self, radius_m: float = 0.5) -> bool:
        """True when, after a refresh, no frontier cell is left within radius_m of the
        current goal (it was explored on the way; explore_lite would re-plan). False
        without a goal."""
        if self.goal is None:
            return False
        blobs = self.detector.blobs(self.params.min_blob_cells)
        grid = self.detector.grid
        w, res = grid.width, grid.resolution
        r2 = radius_m ** 2
        for b in blobs:
            xs = grid.origin_x + (b.cells % w + 0.5) * res
            ys = grid.origin_y + (b.cells // w + 0.5) * res
            if np.any((xs - self.goal.x) ** 2 + (ys - self.goal.y) ** 2 <= r2):
                return False
        return True

    def interrupt(self, reason: str = "") -> bool:
        """Pause exploration (e.g. to scan a placard); the current goal is abandoned, not
        blacklisted. False when exploration is done."""
        if self.state == ExplorerState.DONE:
            return False
        self._last_reached = None
        self.state = ExplorerState.INTERRUPTED
        self.reason = reason
        self.goal = None
        return True

    def resume(self) -> bool:
        """Go on exploring after interrupt; the next next_goal() picks a fresh goal. False
        when not interrupted."""
        if self.state != ExplorerState.INTERRUPTED:
            return False
        self.state = ExplorerState.EXPLORING
        self.reason = ""
        return True

    @property
    def done(self) -> bool:
        return self.state == ExplorerState.DONE

    def status(self) -> dict:
        """The fields of ExplorationStatus."""
        return {"state": int(self.state), "state_name": self.state.label,
                "frontiers_left": len(self.blobs), "has_goal": self.goal is not None,
                "goal": self.goal, "reason": self.reason}
