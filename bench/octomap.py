"""OctoMap mapper on a scripted corridor tour of a world.

The tour: from the world's start, a look around, then the corridor side of every door
(nearest first), each leg planned with the global planner on the inflated ground-truth
grid and walked in steps of --step metres (turning in place by at most --turn radians).
Every pose is rendered by the MuJoCo simulator (640 x 480, Kinect noise) and inserted into

* the mapper with its defaults (``_core.OctoMapper``; --stride overrides pixel_stride),
* the baseline: the same mapper calling octomap's own ``OcTree::insertPointCloud``
  (reference_insert), same frames, for the timing and to check the maps are identical,
* the mapper with sensor_model/hit_offset = 0 (octomap_server's plain sensor model), for
  the accuracy it gives.

Figures: insert_ms_median (wall time of the insert_depth call: back-projection, ray casting, tree update
and the incremental projection; insert_cpu_ms_median: its thread CPU time, which a
machine shared with other jobs inflates less), project_ms_median (the incremental projection inside it),
full_project_ms_median (projectFull of the whole tree), occupied_iou (occupied cells vs the
ground-truth walls over the cells the mapper knows, i.e. that the camera saw),
free_precision (share of the cells called free that are free in the ground truth) and
incremental_equals_full (the incremental grid equals the full re-projection on every
checked frame).
"""

from __future__ import annotations

import math
import statistics
import time
from typing import List, Tuple

import numpy as np

DESCRIPTION = "OctoMap mapper on a scripted corridor tour: timings, occupied IoU, free precision, incremental == full"


def add_arguments(parser) -> None:
    parser.add_argument("--world", default="gdc_3ne", help="world name or file (default: gdc_3ne)")
    parser.add_argument("--step", type=float, default=0.25, help="distance between frames [m] (default: 0.25)")
    parser.add_argument("--turn", type=float, default=0.3, help="largest turn between frames [rad] (default: 0.3)")
    parser.add_argument("--max-frames", type=int, default=0, help="stop after this many frames (0: the whole tour)")
    parser.add_argument("--stride", type=int, default=0, help="pixel_stride (0: the mapper's default)")
    parser.add_argument("--check-every", type=int, default=1,
                        help="compare incremental and full projection every N frames (default: 1, every frame)")
    parser.add_argument("--no-baseline", action="store_true", help="skip the insertPointCloud baseline")


def _corridor_points(world, costmap, planner) -> List[Tuple[float, float]]:
    pts = []
    for d in world.doors:
        if d.corridor_normal is None:
            continue
        mid = 0.5 * (np.asarray(d.p1) + np.asarray(d.p2))
        p = mid + 0.8 * np.asarray(d.corridor_normal)
        near = planner.nearest_traversable(costmap, (float(p[0]), float(p[1])), 0.6)
        if near is not None:
            pts.append(near)
    return pts


def corridor_tour(world, step_m: float, turn_rad: float) -> List[Tuple[float, float, float]]:
    """Robot poses (x, y, yaw) of the scripted tour (see the module doc)."""
    from placard_discovery import _core
    from placard_discovery.navigation.global_planner import GlobalPlanner

    grid = _core.Grid2D(np.ascontiguousarray(world.grid, dtype=np.int8), world.resolution,
                        world.origin[0], world.origin[1])
    costmap = _core.inflate(grid, _core.InflationParams(inscribed_radius=0.3, inflation_radius=0.6))
    planner = GlobalPlanner(goal_tolerance_m=0.5)
    x, y, yaw = world.start
    poses = [(x, y, yaw + k * turn_rad) for k in range(int(math.ceil(2 * math.pi / turn_rad)) + 1)]
    todo = _corridor_points(world, costmap, planner)
    here = (x, y)
    while todo:
        todo.sort(key=lambda p: math.hypot(p[0] - here[0], p[1] - here[1]))
        goal = todo.pop(0)
        plan = planner.plan(costmap, here, goal)
        if not plan.found or len(plan.poses_map) < 2:
            continue
        for a, b in zip(plan.poses_map[:-1], plan.poses_map[1:]):
            seg = float(np.hypot(*(b - a)))
            if seg < 1e-6:
                continue
            heading = math.atan2(b[1] - a[1], b[0] - a[0])
            last = poses[-1][2]
            turn = math.atan2(math.sin(heading - last), math.cos(heading - last))
            n_turn = int(math.ceil(abs(turn) / turn_rad))
            poses += [(float(a[0]), float(a[1]), last + turn * (k + 1) / n_turn) for k in range(n_turn)]
            n = max(1, int(math.ceil(seg / step_m)))
            poses += [(float(a[0] + (b[0] - a[0]) * k / n), float(a[1] + (b[1] - a[1]) * k / n), heading)
                      for k in range(1, n + 1)]
        here = (float(plan.poses_map[-1][0]), float(plan.poses_map[-1][1]))
    return poses


def map_scores(grid, world) -> Tuple[float, float, int]:
    """(occupied IoU over the known cells, free precision, known cells) of a mapper grid
    against the world's ground truth (cells outside the world grid are left out)."""
    cells = grid.to_array()
    res = world.resolution
    dx = int(round((grid.origin_x - world.origin[0]) / res))
    dy = int(round((grid.origin_y - world.origin[1]) / res))
    H, W = world.grid.shape
    ys, xs = np.mgrid[0:cells.shape[0], 0:cells.shape[1]]
    wx, wy = xs + dx, ys + dy
    inside = (wx >= 0) & (wy >= 0) & (wx < W) & (wy < H)
    pred = cells[inside]
    truth_wall = world.grid[wy[inside], wx[inside]] == 100
    known = pred != -1
    occ = pred == 100
    union = np.count_nonzero((occ | truth_wall) & known)
    iou = np.count_nonzero(occ & truth_wall & known) / union if union else 0.0
    free = pred == 0
    precision = np.count_nonzero(free & ~truth_wall) / np.count_nonzero(free) if free.any() else 0.0
    return float(iou), float(precision), int(np.count_nonzero(known))


def run(args) -> dict:
    from tqdm import tqdm

    from placard_discovery import _core
    from placard_discovery.mapping.octomap_mapper import params_dict
    from placard_discovery.sim.simulator import Simulator
    from placard_discovery.world.io import load_world

    world = load_world(args.world)
    poses = corridor_tour(world, args.step, args.turn)
    if args.max_frames > 0:
        poses = poses[:args.max_frames]
    params = _core.OctoMapperParams()
    if args.stride > 0:
        params.pixel_stride = args.stride
    mapper = _core.OctoMapper(params)
    base_params = _core.OctoMapperParams()
    for name in ("pixel_stride",):
        setattr(base_params, name, getattr(params, name))
    base_params.reference_insert = True   # octomap's insertPointCloud: the whole 3-D map
    baseline = None if args.no_baseline else _core.OctoMapper(base_params)
    plain_params = _core.OctoMapperParams()
    plain_params.pixel_stride = params.pixel_stride
    plain_params.hit_offset = 0.0
    plain = _core.OctoMapper(plain_params) if params.hit_offset != 0.0 else None

    insert_ms, update_ms, project_ms, full_ms, base_ms, render_ms = [], [], [], [], [], []
    insert_cpu_ms, base_cpu_ms = [], []  # thread CPU time: what the call cost, not waiting for a core
    equal_full, equal_baseline, checked = True, True, 0
    hits = 0
    with Simulator(world, seed=args.seed) as sim:
        for i, pose in enumerate(tqdm(poses, desc="octomap tour", unit="frame")):
            t0 = time.perf_counter()
            frame = sim.render(pose=pose)
            render_ms.append(1e3 * (time.perf_counter() - t0))
            t0, c0 = time.perf_counter(), time.thread_time()
            r = mapper.insert_depth(frame.depth, frame.K, frame.T_map_camera)
            insert_ms.append(1e3 * (time.perf_counter() - t0))
            insert_cpu_ms.append(1e3 * (time.thread_time() - c0))
            update_ms.append(r.update_ms)
            project_ms.append(r.project_ms)
            hits += r.points_hit
            if baseline is not None:
                t0, c0 = time.perf_counter(), time.thread_time()
                baseline.insert_depth(frame.depth, frame.K, frame.T_map_camera)
                base_ms.append(1e3 * (time.perf_counter() - t0))
                base_cpu_ms.append(1e3 * (time.thread_time() - c0))
            if plain is not None:
                plain.insert_depth(frame.depth, frame.K, frame.T_map_camera)
            if i % max(1, args.check_every) == 0 or i == len(poses) - 1:
                t0 = time.perf_counter()
                full = mapper.project_full()
                full_ms.append(1e3 * (time.perf_counter() - t0))
                checked += 1
                if not np.array_equal(full.to_array(), mapper.grid_array()):
                    equal_full = False
                    print(f"frame {i}: incremental grid differs from the full projection")
                if baseline is not None and not np.array_equal(baseline.grid_array(), mapper.grid_array()):
                    equal_baseline = False

    iou, precision, known = map_scores(mapper.grid(), world)
    out = {
        "frames": len(poses),
        "insert_ms_median": round(statistics.median(insert_ms), 2),
        "project_ms_median": round(statistics.median(project_ms), 3),
        "full_project_ms_median": round(statistics.median(full_ms), 2),
        "occupied_iou": round(iou, 4),
        "free_precision": round(precision, 4),
        "incremental_equals_full": bool(equal_full),
        "frames_checked": checked,
        "insert_cpu_ms_median": round(statistics.median(insert_cpu_ms), 2),
        "update_ms_median": round(statistics.median(update_ms), 2),
        "insert_ms_p90": round(float(np.percentile(insert_ms, 90)), 2),
        "render_ms_median": round(statistics.median(render_ms), 2),
        "known_cells": known,
        "points_hit_per_frame": round(hits / max(1, len(poses)), 1),
        "octree_leaves": int(mapper.num_leaves()),
        "grid_size": [mapper.grid().width, mapper.grid().height],
        "params": params_dict(params),
    }
    if baseline is not None:
        out["baseline_insertPointCloud_ms_median"] = round(statistics.median(base_ms), 2)
        out["baseline_insertPointCloud_cpu_ms_median"] = round(statistics.median(base_cpu_ms), 2)
        out["baseline_same_grid"] = bool(equal_baseline)
    if plain is not None:
        piou, pprec, _ = map_scores(plain.grid(), world)
        out["hit_offset_0_occupied_iou"] = round(piou, 4)
        out["hit_offset_0_free_precision"] = round(pprec, 4)
    return out
