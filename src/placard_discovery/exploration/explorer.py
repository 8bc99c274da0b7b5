"""The interruptible frontier explorer (paper Sec. III-A and III-B).

Frontier exploration after Yamauchi (1997) on the EWFD detector of
:mod:`placard_discovery.exploration.ewfd`: the goal is the centroid of the nearest
frontier blob (blobs 8-connected, fewer than ``min_blob_cells`` = 10 cells pruned), and the
frontier list is refreshed after each navigation attempt, success or failure. Interruptable
Frontier Exploration pauses it (``interrupt``) while a placard is scanned and goes on
(``resume``) afterwards.

Beyond the paper, as explore_lite does: a goal whose navigation fails is blacklisted (no
blob whose goal lies within ``blacklist_radius_m`` of it is chosen), so the robot does not
retry an unreachable frontier over and over (m-explore issues #40 and #6). A blacklisting
remembers the frontier as well as the goal point: the failed blob's cells within
``retry_radius_m`` of the goal (the neighbourhood watched for a retry, below). A blob at least
``blacklist_overlap`` of whose cells are among them is the same frontier, blocked (and its
failures counted) wherever its goal point now lies: on a ragged SLAM face the goal point of
one frontier wanders more than the radius from refresh to refresh, and a blacklist of points
alone tries it again and again, each time as a new goal. So is a goal
that was reached (the robot stands within that radius of it) but whose blob is, right
after, again the best choice within that radius (the sensor cannot clear it from there;
``blacklist_uncleared``, on by default). Unlike explore_lite, a blacklisting is not for
ever: a drive fails on the robot's own partial map, and the map changes. A blacklisted goal
is tried again once at least ``retry_changed_cells`` cells within ``retry_radius_m`` of it
changed since its last failure, or once the robot stands ``retry_distance_m`` from every
place it failed from (another side: every place since the first failure, so a goal is not
tried from a side it failed from before), and stays free to be chosen until a goal there
fails again (a nearer goal may come first); after ``max_failures`` failures it stays
blacklisted. A goal whose last failure came with the robot standing at it (within
``blacklist_radius_m``: reached, but the frontier stayed, or stuck at the goal) is not
released from another side: driven there again, the robot would stand where it stood and
see what it saw; only a change of the map near it releases it.
A failure says something about the frontier only when the robot could move: after
``stuck_failures`` goals in a row were blacklisted with the robot never leaving ``stuck_radius_m``
of where it stood, their blacklistings are taken back and exploration ends with the reason
"the robot cannot move" (it looks again once the robot has moved).

Every refresh counts the blobs it drops by reason (``drops``): ``too_small`` (fewer than
``min_blob_cells``), ``blacklisted``, ``no_clear_cell`` (no free cell with
``goal_clearance_m`` on or within ``goal_search_radius_m`` of the blob) and ``unreachable``
(no path over cells with that clearance from the robot to any such cell: a frontier seen
through a gap narrower than the robot). Exploration is done when no blob is left, that is
when no frontier is reachable on the current map; ``reason`` says so with the counts. A
frontier SLAM specks cut into pieces is one blob: cells within ``blob_link_cells`` of each
other are joined (1 is the paper's 8-connectivity). Goal ranking is ``goal_rule="nearest"``
(straight-line distance robot to centroid, the paper's rule) or ``"path"`` (path length on
the grid over cells 0..traversable_max; blobs it cannot reach are dropped).

The blob is chosen by its centroid; the point sent to navigation is by default the
centroid when its cell is free and at least ``goal_clearance_m`` from obstacles, else the
blob's nearest such cell, else the nearest such cell within ``goal_search_radius_m`` of the
blob (``goal_point="free_centroid"``), reachable ones first: a navigation stack refuses
goals in unknown space or against walls (``goal_point="centroid"`` is the paper's pure
rule).

No ROS here: the ``explorer`` node (scripts/explorer) wires this class to /map, move_base
and its services.
"""

from __future__ import annotations

import enum
import math
from collections import Counter
from dataclasses import dataclass, field
from typing import Callable, Dict, List, Optional, Tuple

import numpy as np

from placard_discovery import _core
from placard_discovery.exploration.ewfd import Blob, FrontierDetector
from placard_discovery.navigation.global_planner import POCKET_MAX_M2, START_ESCAPE_M
from placard_discovery.navigation.trail import Trail

GOAL_RULES = ("nearest", "path")
GOAL_POINTS = ("centroid", "closest", "free_centroid")
DROP_REASONS = ("too_small", "blacklisted", "no_clear_cell", "unreachable")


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
class BlacklistEntry:
    """A goal whose drive failed (or whose frontier the sensor could not clear from it)."""
    x: float
    y: float                                 # the goal point that failed last [m]
    failures: int                            # times a goal here failed
    window: Optional[np.ndarray]             # the map around it at the last failure
    failed_from: List[Tuple[float, float]] = field(default_factory=list)  # robot positions [m]
    released: bool = False                   # may be tried again: blocks nothing until it fails again
    at_goal: bool = False                    # the last failure came with the robot at the goal:
                                             # another side would bring it back there
    cells: Optional[np.ndarray] = None       # the failed blobs' frontier cells near their goals
                                             # (sorted map-cell keys, see Explorer._keys)


@dataclass
class ExplorerParams:
    min_blob_cells: int = 10          # blobs smaller than this are pruned [cells]
    blacklist_radius_m: float = 0.5   # a failed goal blocks goals this close to it [m]
    blacklist_overlap: float = 0.5    # ... and blobs with at least this fraction of their cells
                                      # in a failed blob's cells (the same frontier); 0: points only
    goal_rule: str = "nearest"        # "nearest" (straight line, the paper) or "path"
    goal_point: str = "free_centroid" # drive to the blob's "centroid" (the paper's, may lie in
                                      # unknown space), its "closest" cell to the centroid, or
                                      # "free_centroid": the centroid when its cell is free (and
                                      # clear), else the closest (clear) cell
    detector: str = "ewfd"            # "ewfd" or "wfd" (baseline)
    free_max: int = 0                 # cells 0..free_max are free space for the detector
    traversable_max: Optional[int] = None  # cells 0..this are passable for goal_rule="path" (None: free_max)
    blacklist_uncleared: bool = True  # blacklist a reached goal whose blob is at once the best again
    goal_clearance_m: float = _core.InflationParams().inscribed_radius
                                      # > 0: goal points ("closest", "free_centroid") keep this
                                      # far from obstacle cells; blobs with no such cell are
                                      # skipped (default: the robot's inscribed radius) [m]
    goal_search_radius_m: float = 1.0 # a blob with no clear cell of its own: its goal is the
                                      # nearest clear cell this close to it [m]; 0: none
    blob_link_cells: int = 2          # frontier cells this close (Chebyshev, cells) are one blob;
                                      # 1: 8-connected (the paper); 2 bridges a one-cell speck
    check_reachable: bool = True      # drop blobs with no path over clear cells to their goal
    retry_changed_cells: int = 25     # a blacklisted goal is retried once this many cells within
                                      # retry_radius_m of it changed since it failed; 0: never
    retry_radius_m: float = 1.0       # [m]
    retry_distance_m: float = 3.0     # ... or once the robot is this far from every position it
                                      # failed from [m]; 0: never
    max_failures: int = 4             # after this many failures a goal stays blacklisted
    forgive_invalidated: bool = True  # a goal that fails after the map changed under it (now
                                      # against a wall or in unknown space) is not blacklisted
    stuck_failures: int = 3           # this many failures in a row without the robot moving:
                                      # it is stuck, not the frontiers (0: never)
    stuck_radius_m: float = 0.3       # "without moving": within this of where it stood (more
                                      # than the navigator's recovery backs off) [m]
    gain_weight: float = 0.0          # rank by distance - gain_weight * frontier length (m of
                                      # distance one m of frontier is worth; explore_lite's
                                      # gain/potential scale is 1/3); 0: distance alone (paper)

    def validate(self) -> None:
        if self.min_blob_cells < 1:
            raise ValueError("min_blob_cells must be >= 1")
        if not self.blacklist_radius_m >= 0.0:
            raise ValueError("blacklist_radius_m must be >= 0")
        if not 0.0 <= self.blacklist_overlap <= 1.0:
            raise ValueError("blacklist_overlap must be in [0, 1]")
        if self.goal_rule not in GOAL_RULES:
            raise ValueError(f"goal_rule must be one of {GOAL_RULES}, not {self.goal_rule!r}")
        if self.goal_point not in GOAL_POINTS:
            raise ValueError(f"goal_point must be one of {GOAL_POINTS}, not {self.goal_point!r}")
        if not 0 <= self.free_max <= 100:
            raise ValueError("free_max must be in 0..100")
        if not self.goal_clearance_m >= 0.0:
            raise ValueError("goal_clearance_m must be >= 0")
        if self.blob_link_cells < 1:
            raise ValueError("blob_link_cells must be >= 1")
        for name in ("goal_search_radius_m", "retry_radius_m", "retry_distance_m"):
            if not getattr(self, name) >= 0.0:
                raise ValueError(f"{name} must be >= 0")
        if not self.gain_weight >= 0.0:
            raise ValueError("gain_weight must be >= 0")
        if self.stuck_failures < 0 or not self.stuck_radius_m >= 0.0:
            raise ValueError("stuck_failures and stuck_radius_m must be >= 0")
        if self.retry_changed_cells < 0 or self.max_failures < 1:
            raise ValueError("retry_changed_cells must be >= 0 and max_failures >= 1")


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
        self.entries: List[BlacklistEntry] = []
        self.blobs: List[Blob] = []        # after pruning and the blacklist, at the last refresh
        self.drops: Dict[str, int] = dict.fromkeys(DROP_REASONS, 0)  # at the last refresh
        self.goals_sent = 0
        self.goals_failed = 0
        self.goals_unclearable = 0         # reached, but their frontier stayed: blacklisted
        self.goals_retried = 0             # blacklisted goals tried again
        self.goals_invalidated = 0         # failed after the map changed under them: dropped
        self.goals_stuck = 0               # failed while the robot could not move: forgiven
        self.goals_moved = 0               # failures of a frontier failed before, its goal point
                                           # farther than blacklist_radius_m from the last one
        self.on_event: Optional[Callable[[str], None]] = None   # log sink (the driver's log)
        self._last_reached: Optional[Tuple[float, float]] = None
        self._clear_costmap = None         # the map inflated by goal_clearance_m
        self.trail = Trail()               # where the robot's centre has been
        self._clear_geometry = -1
        self._reach = None                 # path lengths over clear cells from the robot
        self._robot: Optional[Tuple[float, float]] = None
        self._goal_points: Dict[int, Optional[Tuple[float, float]]] = {}
        self._goal_keys: Optional[np.ndarray] = None   # the current goal's frontier cells near it
        self._done_at = None               # (map version, robot's 20-cell block) when found done
        self._stuck: List[Tuple[float, float, Optional[BlacklistEntry]]] = []  # failures in a
                                           # row without moving: (robot x, y, entry added)
        self._stuck_at: Optional[Tuple[float, float]] = None  # where the robot could not move

    def _event(self, message: str) -> None:
        if self.on_event is not None:
            self.on_event(f"explorer: {message}")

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
        self.trail.add(x_m, y_m)
        self.detector.set_robot(x_m, y_m)

    # ------------------------------------------------------------------ the blacklist
    @property
    def blacklist(self) -> List[Tuple[float, float]]:
        """Blacklisted goal points (x, y) [m], blocking or not."""
        return [(e.x, e.y) for e in self.entries]

    def _near(self, p: Tuple[float, float], q: Tuple[float, float]) -> bool:
        return (p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2 <= max(self.params.blacklist_radius_m, 1e-9) ** 2

    def _keys(self, blob: Blob, near: Optional[Tuple[float, float]] = None) -> Optional[np.ndarray]:
        """A blob's cells (those within retry_radius_m of ``near`` when given) as sorted keys
        that keep their meaning when the grid grows (its origin moves by whole cells); None
        when frontiers are matched by points only."""
        if self.params.blacklist_overlap <= 0.0:
            return None
        grid = self.detector.grid
        w, res = grid.width, grid.resolution
        cx, cy = blob.cells % w, blob.cells // w
        if near is not None:
            dx = grid.origin_x + (cx + 0.5) * res - near[0]
            dy = grid.origin_y + (cy + 0.5) * res - near[1]
            keep = dx * dx + dy * dy <= self.params.retry_radius_m ** 2
            cx, cy = cx[keep], cy[keep]
        ox, oy = int(round(grid.origin_x / res)), int(round(grid.origin_y / res))
        return np.unique((cy + oy) * (1 << 32) + (cx + ox))

    def _same_frontier(self, e: BlacklistEntry, p: Tuple[float, float],
                       keys: Optional[np.ndarray]) -> bool:
        """Is a blob with goal point p and cells keys the frontier of entry e?"""
        if self._near(p, (e.x, e.y)):
            return True
        if keys is None or e.cells is None or keys.size == 0 or e.cells.size == 0:
            return False
        if keys[-1] < e.cells[0] or keys[0] > e.cells[-1]:   # sorted by row: no shared row
            return False
        shared = np.count_nonzero(np.isin(keys, e.cells, assume_unique=True))
        return shared >= self.params.blacklist_overlap * keys.size

    def _window(self, x: float, y: float) -> Optional[np.ndarray]:
        """A copy of the map within retry_radius_m of (x, y); None off the grid."""
        grid, cells = self.detector.grid, self.detector.cells
        r = int(math.ceil(self.params.retry_radius_m / grid.resolution))
        cx = int(math.floor((x - grid.origin_x) / grid.resolution))
        cy = int(math.floor((y - grid.origin_y) / grid.resolution))
        x0, y0 = max(cx - r, 0), max(cy - r, 0)
        x1, y1 = min(cx + r, grid.width - 1), min(cy + r, grid.height - 1)
        if x1 < x0 or y1 < y0:
            return None
        return cells[y0:y1 + 1, x0:x1 + 1].copy()

    def _changed_since(self, e: BlacklistEntry) -> int:
        """Cells near e that differ from the map at its last failure (the grid may have
        grown: its origin and size change, the cells keep their map positions)."""
        now = self._window(e.x, e.y)
        if now is None or e.window is None:
            return 0
        if now.shape != e.window.shape:
            return now.size   # cut by a grid edge then or now: the grid grew there
        return int(np.count_nonzero(now != e.window))

    def _blacklist_add(self, x: float, y: float, why: str,
                       keys: Optional[np.ndarray] = None, at_goal: Optional[bool] = None) -> BlacklistEntry:
        """Count a failure of the goal (x, y) on its frontier's entry (a new one if none);
        ``at_goal``: the robot stood at the goal (None: it did when it is within
        ``blacklist_radius_m`` of it now)."""
        e = next((b for b in self.entries if self._same_frontier(b, (x, y), keys)), None)
        if e is None:
            e = BlacklistEntry(x=x, y=y, failures=0, window=None)
            self.entries.append(e)
        elif not self._near((x, y), (e.x, e.y)):
            self.goals_moved += 1
            why += f"; the frontier that failed at ({e.x:.2f}, {e.y:.2f})"
            e.x, e.y = x, y
        if keys is not None:
            e.cells = keys if e.cells is None else np.union1d(e.cells, keys)
        e.failures += 1
        e.released = False
        e.window = self._window(x, y)
        if self._robot is not None:
            e.failed_from.append(self._robot)
        e.at_goal = bool(at_goal if at_goal is not None else
                         self._robot is not None and self._near(self._robot, (x, y)))
        final = e.failures >= self.params.max_failures
        self._event(f"goal ({x:.2f}, {y:.2f}) blacklisted ({why}; failure {e.failures} of "
                    f"{self.params.max_failures}" + (": for good)" if final else
                                                    ": retried when the map near it changes)"))
        return e

    def _blocking(self, e: BlacklistEntry) -> bool:
        """Does this entry still block its goal? It does not once the map near it changed
        or the robot can try from another side (below max_failures)."""
        p = self.params
        if e.failures >= p.max_failures:
            return True
        if e.released:
            return False
        changed = self._changed_since(e) if p.retry_changed_cells > 0 else 0
        if p.retry_changed_cells > 0 and changed >= p.retry_changed_cells:
            why = f"{changed} cells near it changed"
        elif (p.retry_distance_m > 0 and not e.at_goal and self._robot is not None and e.failed_from and
              all(math.hypot(self._robot[0] - fx, self._robot[1] - fy) >= p.retry_distance_m
                  for fx, fy in e.failed_from)):
            why = "the robot can try from another side"
        else:
            return True
        self._event(f"blacklisted goal ({e.x:.2f}, {e.y:.2f}) may be tried again: {why}")
        # Released until a goal here fails again (whenever the explorer gets to it; a
        # nearer goal may come first): the next failure sets the window anew and adds its
        # side to the sides it failed from.
        e.released = True
        self.goals_retried += 1
        return False

    def _blacklisted(self, p: Tuple[float, float], keys: Optional[np.ndarray] = None) -> bool:
        return any(self._same_frontier(e, p, keys) and self._blocking(e) for e in self.entries)

    # ------------------------------------------------------------------ goal points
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

    @staticmethod
    def _box_indices(costmap, x0: int, y0: int, x1: int, y1: int) -> np.ndarray:
        """Flat cell indices of the box [x0, x1] x [y0, y1] clipped to the grid, as a
        (rows, cols) array (empty when the box lies outside)."""
        w, h = costmap.width, costmap.height
        x0, y0, x1, y1 = max(x0, 0), max(y0, 0), min(x1, w - 1), min(y1, h - 1)
        if x1 < x0 or y1 < y0:
            return np.zeros((0, 0), np.int64)
        return np.arange(y0, y1 + 1, dtype=np.int64)[:, None] * w + np.arange(x0, x1 + 1)

    def _clear_in_box(self, costmap, x0: int, y0: int, x1: int, y1: int):
        """(xs, ys) of the clear cells in the box [x0, x1] x [y0, y1] (clipped to the
        grid), looked up without copying the costmap."""
        idx = self._box_indices(costmap, x0, y0, x1, y1).ravel()
        idx = idx[self._clear(costmap, idx)]
        return idx % costmap.width, idx // costmap.width

    def _reachability(self):
        """Path lengths [m] over clear cells from the robot's nearest clear cell ((h, w)
        float32, inf where unreachable); None when not checked (no clearance, no robot, no
        clear cell near the robot: then nothing is dropped as unreachable)."""
        costmap = self._clearance_costmap()
        if not self.params.check_reachable or costmap is None or self._robot is None:
            return None
        # where the robot's centre has been it fits, even where the clearance closed after it
        opened = self.trail.opened(costmap, self.params.free_max + 1, self.params.free_max)
        costmap = costmap if opened is None else opened
        grid = self.detector.grid
        cell = grid.world_to_cell(*self._robot)
        if cell is None:
            return None
        # the robot may stand closer to a wall than the clearance: start from the nearest
        # clear cell within 1 m
        r = int(math.ceil(1.0 / grid.resolution))
        xs, ys = self._clear_in_box(costmap, cell[0] - r, cell[1] - r, cell[0] + r, cell[1] + r)
        if xs.size == 0:
            return None
        i = int(np.argmin((xs - cell[0]) ** 2 + (ys - cell[1]) ** 2))
        reach = _core.path_distance_field(costmap, int(xs[i]), int(ys[i]), self.params.free_max).ravel()
        if np.count_nonzero(np.isfinite(reach)) * grid.resolution ** 2 <= POCKET_MAX_M2:
            reach = self._reach_out_of_pocket(costmap, cell, reach)
        return reach

    def _reach_out_of_pocket(self, costmap, cell: Tuple[int, int], reach: np.ndarray) -> np.ndarray:
        """The robot stands in a pocket of clear cells sealed by the inscribed zone (specks
        on a doorway it drove through): as the planner does from such a start, it may leave
        over non-lethal cells within START_ESCAPE_M, so the clear cells it reaches that way
        seed the path lengths too (plus their straight-line distance)."""
        grid = self.detector.grid
        w, res = costmap.width, grid.resolution
        r = max(1, int(math.ceil(START_ESCAPE_M / res)))
        box = self._box_indices(costmap, cell[0] - r, cell[1] - r, cell[0] + r, cell[1] + r)
        x0, y0 = int(box[0, 0] % w), int(box[0, 0] // w)
        v = _core.grid_values(costmap, box.ravel()).reshape(box.shape)
        passable = (v >= 0) & (v < 100)     # known and not an obstacle cell
        seen = np.zeros_like(passable)
        todo = [(cell[1] - y0, cell[0] - x0)]
        if not passable[todo[0]]:
            return reach
        seen[todo[0]] = True
        while todo:                          # 8-connected flood over passable cells
            cy, cx = todo.pop()
            for dy in (-1, 0, 1):
                for dx in (-1, 0, 1):
                    ny, nx = cy + dy, cx + dx
                    if 0 <= ny < seen.shape[0] and 0 <= nx < seen.shape[1] and passable[ny, nx] \
                            and not seen[ny, nx]:
                        seen[ny, nx] = True
                        todo.append((ny, nx))
        clear = seen & (v <= self.params.free_max)
        seeds = box[clear]
        sx, sy = seeds % w, seeds // w
        order = np.argsort((sx - cell[0]) ** 2 + (sy - cell[1]) ** 2)
        for k in order[:64]:
            if np.isfinite(reach[seeds[k]]):
                continue
            more = _core.path_distance_field(costmap, int(sx[k]), int(sy[k]), self.params.free_max).ravel()
            more += res * math.hypot(float(sx[k] - cell[0]), float(sy[k] - cell[1]))
            reach = np.minimum(reach, more)
        return reach

    def _goal_point(self, blob: Blob) -> Optional[Tuple[float, float]]:
        """Where to send the robot for a blob (cached per refresh); None when there is no
        cell with the clearance asked for (``_find_goal_point`` says why)."""
        key = id(blob)
        if key not in self._goal_points:
            self._goal_points[key] = self._find_goal_point(blob)[0]
        return self._goal_points[key]

    def _find_goal_point(self, blob: Blob) -> Tuple[Optional[Tuple[float, float]], str]:
        """(goal point, "") or (None, drop reason)."""
        mode = self.params.goal_point
        if mode == "centroid":
            return blob.centroid, ""
        grid, cells = self.detector.grid, self.detector.cells
        costmap = self._clearance_costmap()
        reach = self._reach
        ok_reach = (lambda idx: np.isfinite(reach[idx])) if reach is not None else \
            (lambda idx: np.ones(np.size(idx), bool))
        if mode == "free_centroid":
            cell = grid.world_to_cell(*blob.centroid)
            if cell is not None and 0 <= int(cells[cell[1], cell[0]]) <= self.params.free_max:
                idx = np.array([cell[1] * grid.width + cell[0]])
                if costmap is None or (self._clear(costmap, idx)[0] and ok_reach(idx)[0]):
                    return blob.centroid, ""
        if costmap is None:
            return blob.closest, ""
        w, res = grid.width, grid.resolution
        ok = self._clear(costmap, blob.cells)
        candidates = blob.cells[ok]
        if candidates.size == 0 and self.params.goal_search_radius_m > 0:
            candidates = self._clear_cells_near(costmap, blob)
        if candidates.size == 0:
            return None, "no_clear_cell"
        candidates = candidates[ok_reach(candidates)]
        if candidates.size == 0 and ok.any() and self.params.goal_search_radius_m > 0:
            # the blob's own clear cells are cut off: a reachable clear cell near it
            near = self._clear_cells_near(costmap, blob)
            candidates = near[ok_reach(near)]
        if candidates.size == 0:
            return None, "unreachable"
        xs = grid.origin_x + (candidates % w + 0.5) * res
        ys = grid.origin_y + (candidates // w + 0.5) * res
        i = int(np.argmin((xs - blob.centroid[0]) ** 2 + (ys - blob.centroid[1]) ** 2))
        return (float(xs[i]), float(ys[i])), ""

    def _clear_cells_near(self, costmap, blob: Blob) -> np.ndarray:
        """Linear indices of clear cells within goal_search_radius_m of a blob cell."""
        grid = self.detector.grid
        w = grid.width
        r = self.params.goal_search_radius_m / grid.resolution
        ri = int(math.ceil(r))
        bx, by = blob.cells % w, blob.cells // w
        xs, ys = self._clear_in_box(costmap, int(bx.min()) - ri, int(by.min()) - ri,
                                    int(bx.max()) + ri, int(by.max()) + ri)
        if xs.size == 0:
            return np.zeros(0, np.int64)
        # nearest blob cell of each candidate (blobs are small: a plain broadcast)
        step = max(1, bx.size // 64)
        d2 = ((xs[:, None] - bx[None, ::step]) ** 2 + (ys[:, None] - by[None, ::step]) ** 2).min(1)
        keep = d2 <= r * r
        return (ys[keep].astype(np.int64) * w + xs[keep]).astype(np.int64)

    def refresh(self) -> List[Blob]:
        """Re-detect frontiers (incrementally with EWFD) and rebuild the blob list without
        pruned, blacklisted, unclearable and unreachable blobs; ``drops`` counts them."""
        p = self.params
        blobs = self.detector.blobs(1, p.blob_link_cells)
        self._goal_points = {}
        self._reach = self._reachability() if blobs else None
        drops = Counter()
        kept = []
        for b in blobs:
            if b.size < p.min_blob_cells:
                drops["too_small"] += 1
                continue
            point, why = self._find_goal_point(b)
            self._goal_points[id(b)] = point
            if point is None:
                drops[why] += 1
            elif self.entries and self._blacklisted(point, self._keys(b)):
                drops["blacklisted"] += 1
            else:
                kept.append(b)
        self.blobs = kept
        self.drops = {k: int(drops.get(k, 0)) for k in DROP_REASONS}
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
        gw = self.params.gain_weight * self.detector.grid.resolution
        ranked.sort(key=lambda t: t[0] - gw * t[1].size)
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
        # done, and neither the map nor the robot's cell changed since: still done
        rc = self.detector.robot_cell()
        look = (self.detector.version, rc[0] // 20, rc[1] // 20)
        if self._stuck_at is not None:
            if math.hypot(self._robot[0] - self._stuck_at[0],
                          self._robot[1] - self._stuck_at[1]) <= self.params.stuck_radius_m:
                self.goal = None
                self.state = ExplorerState.DONE
                return None
            self._stuck_at = None
            self._event("the robot moved again: exploring")
            self._done_at = None
        if self.state == ExplorerState.DONE and look == self._done_at:
            return None
        self._done_at = None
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
            gx, gy = self._goal_point(ranked[0][1])
            self._blacklist_add(gx, gy, "reached, but its frontier stays",
                                self._keys(ranked[0][1], (gx, gy)), at_goal=True)
            self.goals_unclearable += 1
            ranked.pop(0)
            gone = {id(b) for b in self.blobs if self._blacklisted(self._goal_point(b), self._keys(b))}
            self.drops["blacklisted"] += len(gone)
            self.blobs = [b for b in self.blobs if id(b) not in gone]
            ranked = [(d, b) for d, b in ranked if id(b) not in gone]
        self._last_reached = None
        if not ranked:
            self.goal = None
            if self.state != ExplorerState.DONE:
                self.reason = self.done_reason()
                self._event(f"done: {self.reason}")
            self.state = ExplorerState.DONE
            self._done_at = look
            return None
        dist, blob = ranked[0]
        gx, gy = self._goal_point(blob)
        rx, ry = self._robot
        self.goal = FrontierGoal(x=gx, y=gy, yaw=math.atan2(gy - ry, gx - rx),
                                 centroid=blob.centroid, blob_size=blob.size, distance_m=dist)
        self._goal_keys = self._keys(blob, (gx, gy))
        if self.state == ExplorerState.DONE:
            self.reason = ""
            self._event("a frontier is reachable again: exploring")
        self.state = ExplorerState.EXPLORING
        self.goals_sent += 1
        return self.goal

    def done_reason(self) -> str:
        """Why no goal is left, with the blobs dropped at the last refresh by reason."""
        n = sum(self.drops.values())
        if n == 0:
            return "no frontier left"
        counts = ", ".join(f"{v} {k.replace('_', ' ')}" for k, v in self.drops.items() if v)
        return f"no reachable frontier left ({n} blobs dropped: {counts})"

    def on_goal_result(self, success: bool, why: str = "") -> None:
        """The outcome of navigating to the current goal (``why``: the navigator's reason
        for a failure). A failure blacklists it until the map near it changes. The frontier
        list is refreshed either way. Ignored when there is no current goal (a goal
        abandoned by interrupt)."""
        if self.goal is None:
            return
        entry = None
        if not success and self.params.forgive_invalidated and not self._goal_still_valid():
            # The map changed under the goal while driving (it now lies against a wall or in
            # unknown space): its frontier was seen, not proven unreachable. The blob's new
            # goal point comes with the refresh.
            self._event(f"goal ({self.goal.x:.2f}, {self.goal.y:.2f}) dropped, not blacklisted: "
                        f"the map changed there ({why or 'drive failed'})")
            self.goals_invalidated += 1
        elif not success:
            entry = self._blacklist_add(self.goal.x, self.goal.y, why or "drive failed",
                                        self._goal_keys)
            self.goals_failed += 1
        else:
            self._last_reached = (self.goal.x, self.goal.y)
        if success or entry is not None:
            self._note_motion(success, entry, (self.goal.x, self.goal.y))
        self.goal = None
        self.refresh()

    def _note_motion(self, success: bool, entry: Optional[BlacklistEntry],
                     goal: Tuple[float, float]) -> None:
        """Count blacklisting failures in a row without the robot moving (a goal dropped
        because the map changed under it neither counts nor breaks the row); at
        ``stuck_failures`` the robot is stuck: take their blacklistings back and end with
        that reason. A goal the robot stood at (within twice the radius) does not count."""
        p, here = self.params, self._robot
        if success or here is None or p.stuck_failures == 0:
            self._stuck = []
            return
        if math.hypot(goal[0] - here[0], goal[1] - here[1]) <= 2 * p.stuck_radius_m:
            return
        if self._stuck and math.hypot(here[0] - self._stuck[0][0],
                                      here[1] - self._stuck[0][1]) > p.stuck_radius_m:
            self._stuck = []
        self._stuck.append((here[0], here[1], entry))
        if len(self._stuck) < p.stuck_failures:
            return
        for _, _, e in self._stuck:
            if e is not None:
                e.failures -= 1
                if e.failures <= 0 and e in self.entries:
                    self.entries.remove(e)
        n = len(self._stuck)
        self._stuck = []
        self._stuck_at = here
        self.goals_stuck += n
        self.state = ExplorerState.DONE
        self.reason = (f"the robot cannot move: {n} goals in a row failed at "
                       f"({here[0]:.2f}, {here[1]:.2f}); their blacklistings are taken back")
        self._event(f"done: {self.reason}")

    def _goal_still_valid(self) -> bool:
        """The current goal's cell is still free with the goal clearance (always true for
        goal_point "centroid" or no clearance)."""
        if self.params.goal_point == "centroid":
            return True
        costmap = self._clearance_costmap()
        cell = self.detector.grid.world_to_cell(self.goal.x, self.goal.y)
        if cell is None:
            return False
        idx = np.array([cell[1] * self.detector.grid.width + cell[0]])
        if costmap is None:
            v = int(self.detector.cells[cell[1], cell[0]])
            return 0 <= v <= self.params.free_max
        return bool(self._clear(costmap, idx)[0])

    def goal_cleared(self, radius_m: float = 0.5) -> bool:
        """True when, after a refresh, no frontier cell is left within radius_m of the
        current goal (it was explored on the way; explore_lite would re-plan). False
        without a goal."""
        if self.goal is None:
            return False
        blobs = self.detector.blobs(self.params.min_blob_cells, self.params.blob_link_cells)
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
        blacklisted. When done, too: a client that drives after exploration is done (IFE's
        visits, WD's wall waypoints) holds it, so a frontier that reopens meanwhile sends
        no goal; resume() looks again. True."""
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

    def stats(self) -> dict:
        """Counters for a run's metrics: goals and the blobs dropped at the last refresh."""
        return {"goals_sent": self.goals_sent, "goals_failed": self.goals_failed,
                "goals_invalidated": self.goals_invalidated, "goals_stuck": self.goals_stuck,
                "goals_unclearable": self.goals_unclearable, "goals_retried": self.goals_retried,
                "goals_moved": self.goals_moved,
                "blacklisted": len(self.entries),
                "blacklisted_for_good": sum(e.failures >= self.params.max_failures for e in self.entries),
                "frontiers_left": len(self.blobs), "dropped": dict(self.drops),
                "state": self.state.label, "reason": self.reason}
