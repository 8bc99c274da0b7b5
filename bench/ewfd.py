"""EWFD vs WFD (explore_lite's full search) over a recorded exploration of a world.

The exploration is recorded by ray casting the world's ground-truth grid (unknown is solid)
with a 2-D sensor (4.5 m, 58 deg, the grid's 0.05 m cells) from the path the frontier
explorer drives (placard_discovery.exploration.replay). It is then replayed map update by
map update into both detectors on one grid: each update is timed for each detector, and
their frontier sets are compared after every update.
"""

from __future__ import annotations

import time

import numpy as np

DESCRIPTION = "EWFD vs WFD frontier detection on a recorded exploration"

def add_arguments(parser) -> None:
    parser.add_argument("--world", default="gdc_4", help="world name or file (default: gdc_4)")
    parser.add_argument("--map", help="a map_server YAML to use instead of the world")
    parser.add_argument("--max-updates", type=int, default=20000,
                        help="stop recording after this many updates (default: 20000; "
                             "gdc_4 is explored completely in about 4,900)")
    parser.add_argument("--step", type=float, default=0.25, help="scan spacing along the path [m]")
    parser.add_argument("--min-blob-cells", type=int, default=10)


def run(args) -> dict:
    from tqdm import tqdm

    from placard_discovery import _core
    from placard_discovery.exploration.replay import (RangeSensor2D, load_ground_truth,
                                                      record_exploration)

    try:
        cells, res, origin, start, source = load_ground_truth(args.world, args.map)
    except ValueError as e:
        from placard_discovery.cli import UsageError
        raise UsageError(f"bench ewfd: {e}") from None
    t0 = time.perf_counter()
    rec = record_exploration(cells, res, origin, start, sensor=RangeSensor2D(resolution=res),
                             step_m=args.step, max_updates=args.max_updates,
                             min_blob_cells=args.min_blob_cells, progress=True)
    record_s = time.perf_counter() - t0

    grid = _core.Grid2D(np.full(rec.shape, -1, np.int8), res, *origin)
    ewfd = _core.ExpandingWavefrontFrontierDetector()
    wfd = _core.WavefrontFrontierDetector()
    blobber = _core.FrontierBlobber()
    t_e, t_w, t_b, areas, mismatches, fulls = [], [], [], [], 0, 0
    clock = time.perf_counter_ns
    for u in tqdm(rec.updates, desc="replaying", unit="update", mininterval=2.0):
        box = _core.patch_grid(grid, u.x0, u.y0, u.patch)
        areas.append(box.area())
        rx, ry = grid.world_to_cell(u.robot_x, u.robot_y)
        a = clock()
        ewfd.update(grid, box, rx, ry)
        b = clock()
        wfd.update(grid, rx, ry)
        c = clock()
        fe, fw = ewfd.frontier(), wfd.frontier()
        d = clock()
        blobber.blobs(grid, fw, args.min_blob_cells)
        t_b.append(clock() - d)
        t_e.append(b - a)
        t_w.append(c - b)
        fulls += bool(ewfd.last_update_full)
        mismatches += not np.array_equal(fe, fw)
    t_e = np.array(t_e) / 1e6
    t_w = np.array(t_w) / 1e6
    t_b = np.array(t_b) / 1e6
    r = lambda v, n=4: round(float(v), n)
    return {
        "world": args.world if not args.map else str(args.map),
        "updates": len(rec.updates),
        "ewfd_ms_median": r(np.median(t_e)),
        "wfd_ms_median": r(np.median(t_w)),
        "speedup_median": r(np.median(t_w / t_e), 1),
        "identical_all": mismatches == 0,
        # context
        "mismatched_updates": mismatches,
        "speedup_of_medians": r(np.median(t_w) / np.median(t_e), 1),
        "ewfd_ms_p95": r(np.percentile(t_e, 95)), "ewfd_ms_max": r(t_e.max()),
        "wfd_ms_p95": r(np.percentile(t_w, 95)), "wfd_ms_max": r(t_w.max()),
        "ewfd_ms_total": r(t_e.sum(), 1), "wfd_ms_total": r(t_w.sum(), 1),
        "blobs_ms_median": r(np.median(t_b)),
        "ewfd_full_searches": fulls,
        "changed_box_cells_median": int(np.median(areas)),
        "reached_cells_final": int(wfd.searched_cells),
        "known_cells_final": rec.known_cells(),
        "exploration_finished": rec.finished, "goals": rec.goals,
        "path_length_m": r(rec.path_length_m, 1), "record_s": r(record_s, 1),
        "ground_truth": source,
    }
