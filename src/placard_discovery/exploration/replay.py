"""Recorded explorations: the map-update sequences that frontier detectors are tested and
benchmarked on (EWFD == WFD after every update; EWFD's speed-up).

A 2-D range sensor (a Kinect-like camera's horizontal slice: 4.5 m range, 58 deg field of
view, 0.05 m cells) is ray cast in a ground-truth grid in which unknown cells count as
solid (a real SLAM map's unknown border is the inside of a wall). The robot explores with
the frontier explorer of :mod:`placard_discovery.exploration.explorer` on the map it has
built so far: it drives a shortest path over known free cells to the chosen blob, scanning
every ``step_m`` along the way facing its direction of travel, and looks around once on
arrival when the frontier it came for is still there. Every scan that changes the map is
one update: the box of changed cells, their new values and the robot's position.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import List, Optional, Tuple

import numpy as np
import yaml

from placard_discovery import _core
from placard_discovery.exploration.explorer import Explorer

UNKNOWN, FREE, OCCUPIED = -1, 0, 100


# ---------------------------------------------------------------------- ground truth
def load_map_server_yaml(path) -> Tuple[np.ndarray, float, Tuple[float, float]]:
    """A map_server map (YAML + image) as (cells (h, w) int8 -1/0/100, row 0 at the lowest
    y; resolution [m]; origin (x, y) [m]). Raises ValueError naming the bad field."""
    import cv2
    path = Path(path)
    with open(path, encoding="utf-8") as f:
        doc = yaml.safe_load(f)
    if not isinstance(doc, dict):
        raise ValueError(f"{path}: not a map_server YAML mapping")
    for key in ("image", "resolution", "origin"):
        if key not in doc:
            raise ValueError(f"{path}: field '{key}' missing")
    res = float(doc["resolution"])
    if not res > 0:
        raise ValueError(f"{path}: field 'resolution' must be > 0")
    origin = doc["origin"]
    if not (isinstance(origin, list) and len(origin) >= 2):
        raise ValueError(f"{path}: field 'origin' must be [x, y, yaw]")
    image = cv2.imread(str(path.parent / str(doc["image"])), cv2.IMREAD_GRAYSCALE)
    if image is None:
        raise ValueError(f"{path}: field 'image': cannot read {doc['image']}")
    p = image.astype(np.float64) / 255.0
    if not int(doc.get("negate", 0)):
        p = 1.0 - p
    cells = np.full(image.shape, UNKNOWN, dtype=np.int8)
    cells[p > float(doc.get("occupied_thresh", 0.65))] = OCCUPIED
    cells[p < float(doc.get("free_thresh", 0.196))] = FREE
    return np.ascontiguousarray(cells[::-1]), res, (float(origin[0]), float(origin[1]))


# Map_server maps of the Gates Dell Complex to fall back on when a world cannot be loaded.
SHARED_GDC_MAPS = {"gdc_4": "real_4/4.yaml", "gdc_2": "real_2/2.yaml",
                   "gdc_3ne": "simulation_3ne/3ne.yaml"}


def load_ground_truth(world: str = "gdc_4", map_yaml=None):
    """(cells, resolution, origin, start (x, y) or None, source) of a world (by name or
    file, through placard_discovery.world) or of a map_server YAML. A GDC world that the
    world loader cannot give falls back on the shared map it was imported from. Raises
    ValueError when nothing can be loaded."""
    if map_yaml:
        cells, res, origin = load_map_server_yaml(map_yaml)
        return cells, res, origin, None, str(map_yaml)
    try:
        from placard_discovery.world.io import load_world
        w = load_world(world)
        return (w.grid, float(w.resolution), (float(w.origin[0]), float(w.origin[1])),
                (float(w.start[0]), float(w.start[1])), w.source or str(world))
    except (ImportError, ValueError, OSError) as e:
        problem = e
    rel = SHARED_GDC_MAPS.get(str(world))
    from placard_discovery.paths import SOURCE_ROOT
    for base in (SOURCE_ROOT.parent / "shared" / "data" / "gdc", Path("/work/shared/data/gdc")):
        if rel and (base / rel).is_file():
            cells, res, origin = load_map_server_yaml(base / rel)
            return cells, res, origin, None, str((base / rel).resolve())
    raise ValueError(f"cannot load world {world!r}: {problem}")


def default_start(solid: np.ndarray, resolution: float, origin) -> Tuple[float, float]:
    """A start in the largest 4-connected free region: its cell nearest the region's mean."""
    import cv2
    n, labels, stats, _ = cv2.connectedComponentsWithStats((~solid).astype(np.uint8), connectivity=4)
    if n < 2:
        raise ValueError("the ground truth has no free cell")
    best = 1 + int(np.argmax(stats[1:, cv2.CC_STAT_AREA]))
    ys, xs = np.nonzero(labels == best)
    i = int(np.argmin((xs - xs.mean()) ** 2 + (ys - ys.mean()) ** 2))
    return origin[0] + (xs[i] + 0.5) * resolution, origin[1] + (ys[i] + 0.5) * resolution


# ---------------------------------------------------------------------- sensor
@dataclass
class RangeSensor2D:
    """A planar range sensor: rays over the field of view, first solid cell ends a ray."""
    max_range_m: float = 4.5
    fov_deg: float = 58.0
    resolution: float = 0.05

    def __post_init__(self):
        step = self.resolution / 2.0                      # sample spacing along a ray [m]
        fov = math.radians(self.fov_deg)
        n_rays = int(math.ceil(fov * self.max_range_m / step)) + 1
        self._angles = np.linspace(-fov / 2, fov / 2, n_rays)
        self._t = np.arange(0.0, self.max_range_m + 1e-9, step)

    def scan(self, solid: np.ndarray, origin, x: float, y: float, yaw: float):
        """Linear indices of the cells seen free and of the solid cells hit from pose
        (x, y [m], yaw [rad]) in the grid solid (h, w) bool."""
        h, w = solid.shape
        a = yaw + self._angles[:, None]
        cx = np.floor((x + self._t * np.cos(a) - origin[0]) / self.resolution).astype(np.int64)
        cy = np.floor((y + self._t * np.sin(a) - origin[1]) / self.resolution).astype(np.int64)
        inside = (cx >= 0) & (cy >= 0) & (cx < w) & (cy < h)
        lin = np.where(inside, cy * w + cx, 0)
        hit = ~inside | solid.ravel()[lin]
        first = np.where(hit.any(axis=1), hit.argmax(axis=1), hit.shape[1])
        k = np.arange(hit.shape[1])[None, :]
        free = np.unique(lin[k < first[:, None]])
        rows = np.flatnonzero(first < hit.shape[1])
        ends = first[rows]
        ok = inside[rows, ends]
        occ = np.unique(lin[rows[ok], ends[ok]])
        return free, occ


# ---------------------------------------------------------------------- recording
@dataclass
class MapUpdate:
    """One map update: new values of the box at cell (x0, y0), robot position [m]."""
    x0: int
    y0: int
    patch: np.ndarray
    robot_x: float
    robot_y: float

    @property
    def box(self) -> Tuple[int, int, int, int]:
        h, w = self.patch.shape
        return self.x0, self.y0, self.x0 + w - 1, self.y0 + h - 1


@dataclass
class RecordedExploration:
    shape: Tuple[int, int]              # (h, w)
    resolution: float
    origin: Tuple[float, float]
    updates: List[MapUpdate] = field(default_factory=list)
    path_length_m: float = 0.0
    goals: int = 0
    finished: bool = False              # the explorer ran out of frontiers

    def known_cells(self) -> int:
        """Cells known after the last update."""
        g = np.full(self.shape, UNKNOWN, np.int8)
        for u in self.updates:
            h, w = u.patch.shape
            g[u.y0:u.y0 + h, u.x0:u.x0 + w] = u.patch
        return int((g != UNKNOWN).sum())


def record_exploration(ground_truth: np.ndarray, resolution: float, origin,
                       start: Optional[Tuple[float, float]] = None, *,
                       sensor: Optional[RangeSensor2D] = None, step_m: float = 0.25,
                       max_updates: int = 1500, min_blob_cells: int = 10,
                       goal_rule: str = "nearest", progress: bool = False) -> RecordedExploration:
    """Explore ground_truth ((h, w) int8, -1/0/100; unknown is solid) from start [m] with
    the frontier explorer (goal_rule "nearest" or "path") and a ray-cast 2-D sensor;
    returns the map updates."""
    solid = ground_truth != FREE
    origin = (float(origin[0]), float(origin[1]))
    sensor = sensor or RangeSensor2D(resolution=resolution)
    if start is None:
        start = default_start(solid, resolution, origin)
    h, w = solid.shape
    known = np.full((h, w), UNKNOWN, np.int8)
    rec = RecordedExploration(shape=(h, w), resolution=resolution, origin=origin)
    # The recorder looks around on arrival and reports a frontier that survives that as a
    # failure itself, so the explorer's own rule for uncleared goals is not needed here.
    # Its robot is a point: goals on any free frontier cell (no clearance).
    explorer = Explorer(min_blob_cells=min_blob_cells, goal_point="closest", goal_rule=goal_rule,
                        blacklist_uncleared=False, goal_clearance_m=0.0)
    explorer.set_map(known, resolution, *origin)
    bar = None
    if progress:
        from tqdm import tqdm
        bar = tqdm(total=max_updates, desc="recording exploration", unit="update", mininterval=2.0)

    def observe(x: float, y: float, yaw: float) -> None:
        free, occ = sensor.scan(solid, origin, x, y, yaw)
        flat = known.ravel()
        new_free = free[flat[free] != FREE]
        new_occ = occ[flat[occ] != OCCUPIED]
        if new_free.size == 0 and new_occ.size == 0:
            return
        flat[new_free] = FREE
        flat[new_occ] = OCCUPIED
        changed = np.concatenate([new_free, new_occ])
        ys, xs = changed // w, changed % w
        x0, x1, y0, y1 = int(xs.min()), int(xs.max()), int(ys.min()), int(ys.max())
        patch = known[y0:y1 + 1, x0:x1 + 1].copy()
        rec.updates.append(MapUpdate(x0, y0, patch, x, y))
        explorer.apply_patch(x0, y0, patch)
        if bar is not None:
            bar.update(1)

    def look_around(x: float, y: float, yaw: float) -> None:
        for k in range(7):  # 7 x 51.4 deg < 58 deg: no gap
            observe(x, y, yaw + k * 2.0 * math.pi / 7.0)

    x, y = start
    yaw = 0.0
    look_around(x, y, yaw)
    stride = max(1, int(round(step_m / resolution)))
    while len(rec.updates) < max_updates:
        explorer.set_robot(x, y)
        goal = explorer.next_goal()
        if goal is None:
            rec.finished = True
            break
        rec.goals += 1
        grid = explorer.detector.grid
        rcell = grid.world_to_cell(x, y)
        gcell = grid.world_to_cell(goal.x, goal.y)
        field_m = _core.path_distance_field(grid, rcell[0], rcell[1], 0)
        path = _core.descend_path(grid, field_m, gcell[1] * w + gcell[0])
        if path.size == 0:
            explorer.on_goal_result(False)
            continue
        gx, gy = gcell

        def frontier_left() -> bool:
            nb = known[max(gy - 1, 0):gy + 2, max(gx - 1, 0):gx + 2]
            return bool((nb == UNKNOWN).any())

        waypoints = list(path[stride::stride])
        if not waypoints or waypoints[-1] != path[-1]:
            waypoints.append(path[-1])
        for c in waypoints:
            nx, ny = grid.cell_to_world(int(c % w), int(c // w))
            if (nx, ny) != (x, y):
                yaw = math.atan2(ny - y, nx - x)
                rec.path_length_m += math.hypot(nx - x, ny - y)
            x, y = nx, ny
            observe(x, y, yaw)
            if not frontier_left() or len(rec.updates) >= max_updates:
                break
        if frontier_left():
            look_around(x, y, yaw)
        explorer.set_robot(x, y)
        # Reached, but the frontier is still there (it cannot be seen from here): give up on it.
        explorer.on_goal_result(not frontier_left())
    if bar is not None:
        bar.close()
    return rec
