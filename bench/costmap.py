"""Inflated costmap: _core.inflate on a world's ground-truth grid, against the
same costs computed from OpenCV's exact distance transform (cv2.distanceTransform,
DIST_L2, DIST_MASK_PRECISE) and numpy: timings, and that the two agree cell for cell;
_core.inflate_region on random 5 x 5 m boxes against a full inflate."""

from __future__ import annotations

import statistics
import time

import numpy as np

DESCRIPTION = "inflated costmap: _core.inflate vs cv2.distanceTransform + numpy, region update"


def add_arguments(parser) -> None:
    parser.add_argument("--world", default="gdc_3ne", help="world name or file (default: gdc_3ne)")
    parser.add_argument("--repeats", type=int, default=20, help="timed runs (default: 20)")


def _cv2_costs(cells: np.ndarray, res: float, p) -> np.ndarray:
    import cv2
    obstacle = cells >= p.lethal_threshold
    d = cv2.distanceTransform(np.where(obstacle, 0, 255).astype(np.uint8), cv2.DIST_L2,
                              cv2.DIST_MASK_PRECISE).astype(np.float64) * res
    cost = np.floor(98.0 * np.exp(-p.cost_scaling_factor * (d - p.inscribed_radius)))
    cost = np.where(d > p.inflation_radius + 1e-9, 0, cost)
    cost = np.where(d <= p.inscribed_radius + 1e-9, 99, cost)
    cost = np.where(obstacle, 100, cost).astype(np.int8)
    unknown = cells == -1
    out = np.maximum(cells, cost)
    return np.where(unknown & (cost < 99), -1, out).astype(np.int8)


def run(args) -> dict:
    from placard_discovery import _core
    from placard_discovery.world.io import load_world

    world = load_world(args.world)
    cells = np.ascontiguousarray(world.grid, dtype=np.int8)
    grid = _core.Grid2D(cells, world.resolution, *world.origin)
    p = _core.InflationParams()
    ours, theirs = [], []
    for _ in range(args.repeats):
        t0 = time.perf_counter()
        costmap = _core.inflate(grid, p)
        ours.append(1e3 * (time.perf_counter() - t0))
        t0 = time.perf_counter()
        ref = _cv2_costs(cells, world.resolution, p)
        theirs.append(1e3 * (time.perf_counter() - t0))
    agree = float(np.mean(costmap.to_array() == ref))
    rng = np.random.default_rng(args.seed)
    region_ms, region_equal = [], True
    edited = cells.copy()
    cm = _core.inflate(grid, p)
    k = int(round(5.0 / world.resolution))
    for _ in range(args.repeats):
        x0, y0 = int(rng.integers(0, cells.shape[1] - k)), int(rng.integers(0, cells.shape[0] - k))
        edited[y0:y0 + k, x0:x0 + k] = rng.choice(np.array([-1, 0, 100], np.int8), size=(k, k), p=[0.3, 0.65, 0.05])
        g = _core.Grid2D(edited, world.resolution, *world.origin)
        t0 = time.perf_counter()
        _core.inflate_region(g, _core.CellBox(x0, y0, x0 + k - 1, y0 + k - 1), cm, p)
        region_ms.append(1e3 * (time.perf_counter() - t0))
        region_equal &= bool(np.array_equal(cm.to_array(), _core.inflate(g, p).to_array()))
    return {
        "grid": [grid.width, grid.height],
        "inflate_ms_median": round(statistics.median(ours), 2),
        "cv2_distance_transform_ms_median": round(statistics.median(theirs), 2),
        "cells_equal_to_cv2": round(agree, 6),
        "region_5m_ms_median": round(statistics.median(region_ms), 2),
        "region_equals_full": region_equal,
    }
