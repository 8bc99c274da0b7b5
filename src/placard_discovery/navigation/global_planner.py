"""Global planner: cost-aware 8-connected A* on the inflated costmap, then line-of-sight
shortcutting (Hart, Nilsson & Raphael 1968; post-smoothing as in Botea et al. 2004).

The search runs in the C++ core (``_core.plan_path``, ``_core.shortcut_path``,
include/placard_discovery/grid_planner.hpp); this module converts between map metres
and cells. Costmap values: -1 unknown, 0 free, 1..98 cost, 99 inscribed, 100 lethal
(``_core.inflate``). Unknown space is not traversable unless ``allow_unknown``.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Optional, Tuple

import numpy as np

from placard_discovery import _core


@dataclass
class Plan:
    """A planned path in the map frame, or why there is none."""

    found: bool
    poses_map: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))  # (N, 2) [m]
    cells: np.ndarray = field(default_factory=lambda: np.zeros((0, 2), np.int32))  # (N, 2) (x, y)
    length_m: float = 0.0
    plan_ms: float = 0.0
    expanded: int = 0
    reason: str = ""


# The largest sliver of traversable cells around the robot taken for a pocket [m^2]: sealed
# by the inscribed zone (specks on a ragged doorway it drove through), not a room. From such
# a start the planner, and the explorer's reachability, may leave through non-lethal cells.
POCKET_MAX_M2 = 2.0
# How far a start in the inscribed zone, unknown space or such a pocket may go through
# non-lethal cells before the search keeps to traversable ones [m].
START_ESCAPE_M = 0.5


class GlobalPlanner:
    """A* + shortcutting in map coordinates.

    lethal_cost: costmap values >= this are never traversed (99: inscribed and lethal);
    cost_weight: a step into a cell of cost c costs length * (1 + cost_weight * c / 98);
    allow_unknown: traverse unknown cells (at unknown_cost); shortcut: smooth the path.
    start_escape_m: a start in the inscribed zone or unknown space may leave it within this
    [m]; so may a start in a pocket of at most pocket_max_m2 of traversable cells sealed by
    the inscribed zone (:data:`POCKET_MAX_M2`).
    """

    def __init__(self, cost_weight: float = 3.0, allow_unknown: bool = False, lethal_cost: int = 99,
                 unknown_cost: int = 50, shortcut: bool = True, start_escape_m: float = START_ESCAPE_M,
                 goal_tolerance_m: float = 0.0, pocket_max_m2: Optional[float] = None):
        self.options = _core.PlannerOptions(
            lethal_cost=int(lethal_cost), allow_unknown=bool(allow_unknown),
            unknown_cost=int(unknown_cost), cost_weight=float(cost_weight))
        self.shortcut = shortcut
        self.start_escape_m = start_escape_m
        self.pocket_max_m2 = POCKET_MAX_M2 if pocket_max_m2 is None else float(pocket_max_m2)
        # A goal cell that cannot be entered is replaced by the nearest one that can within
        # this radius (navfn's default_tolerance); 0: the goal must be traversable.
        self.goal_tolerance_m = goal_tolerance_m

    def plan(self, costmap: "_core.Grid2D", start_xy: Tuple[float, float],
             goal_xy: Tuple[float, float], goal_tolerance_m: Optional[float] = None) -> Plan:
        """Plan from start_xy to goal_xy (map frame [m]) on costmap; ``goal_tolerance_m``
        (None: the planner's) as navfn's make_plan tolerance."""
        tolerance = self.goal_tolerance_m if goal_tolerance_m is None else float(goal_tolerance_m)
        t0 = time.perf_counter()
        self.options.start_escape_cells = max(1, int(math.ceil(self.start_escape_m / costmap.resolution)))
        self.options.pocket_max_cells = int(self.pocket_max_m2 / costmap.resolution ** 2)
        start = costmap.world_to_cell(float(start_xy[0]), float(start_xy[1]))
        goal = costmap.world_to_cell(float(goal_xy[0]), float(goal_xy[1]))
        if start is None:
            return Plan(False, reason="start outside the costmap", plan_ms=_ms(t0))
        if goal is None:
            return Plan(False, reason="goal outside the costmap", plan_ms=_ms(t0))
        goal_xy = (float(goal_xy[0]), float(goal_xy[1]))
        if tolerance > 0.0 and not _core.traversable(costmap, goal, self.options):
            near = self.nearest_traversable(costmap, goal_xy, tolerance)
            if near is not None:
                goal_xy = near
                goal = costmap.world_to_cell(*goal_xy)
        result = _core.plan_path(costmap, start, goal, self.options)
        if not result.found:
            return Plan(False, reason=result.reason, expanded=result.expanded, plan_ms=_ms(t0))
        cells = result.cells
        if self.shortcut:
            cells = _core.shortcut_path(costmap, cells, self.options)
        poses = cells_to_map(costmap, cells)
        # The exact start and goal points replace the centres of their cells.
        poses[0] = start_xy[:2]
        poses[-1] = goal_xy[:2]
        length = float(np.sum(np.linalg.norm(np.diff(poses, axis=0), axis=1))) if len(poses) > 1 else 0.0
        return Plan(True, poses, cells, length, _ms(t0), result.expanded)

    def nearest_traversable(self, costmap: "_core.Grid2D", xy: Tuple[float, float],
                            radius_m: float) -> Optional[Tuple[float, float]]:
        """Centre of the traversable cell nearest to xy within radius_m, or None."""
        cells = costmap.to_array()
        res = costmap.resolution
        cx = int(math.floor((xy[0] - costmap.origin_x) / res))
        cy = int(math.floor((xy[1] - costmap.origin_y) / res))
        k = int(math.ceil(radius_m / res))
        x0, x1 = max(cx - k, 0), min(cx + k, costmap.width - 1)
        y0, y1 = max(cy - k, 0), min(cy + k, costmap.height - 1)
        if x0 > x1 or y0 > y1:
            return None
        win = cells[y0:y1 + 1, x0:x1 + 1].astype(int)
        if self.options.allow_unknown:
            win = np.where(win < 0, self.options.unknown_cost, win)
        ok = (win >= 0) & (win < self.options.lethal_cost)
        ys, xs = np.nonzero(ok)
        if len(xs) == 0:
            return None
        px = costmap.origin_x + (xs + x0 + 0.5) * res
        py = costmap.origin_y + (ys + y0 + 0.5) * res
        d = np.hypot(px - xy[0], py - xy[1])
        i = int(np.argmin(d))
        return (float(px[i]), float(py[i])) if d[i] <= radius_m else None

    def path_clear(self, costmap: "_core.Grid2D", cells: np.ndarray) -> bool:
        """True when the polyline of cells is still traversable in costmap."""
        return bool(_core.path_clear(costmap, np.ascontiguousarray(cells, dtype=np.int32), self.options))


def cells_to_map(costmap: "_core.Grid2D", cells: np.ndarray) -> np.ndarray:
    """(N, 2) cells (x, y) -> (N, 2) map coordinates of their centres [m]."""
    cells = np.asarray(cells, dtype=float).reshape(-1, 2)
    return np.column_stack([costmap.origin_x + (cells[:, 0] + 0.5) * costmap.resolution,
                            costmap.origin_y + (cells[:, 1] + 0.5) * costmap.resolution])


def _ms(t0: float) -> float:
    return (time.perf_counter() - t0) * 1000.0
