"""Go-to benchmark (issue 23): after a run, "go to" every placard it registered, one
request after another from where the run ended, on the map the run saved
(occupancy.yaml) and with the placard looked up by its text, as a user would ask.

A request is a success when the robot stands within --tolerance of the pose in front of
the placard and within 15 deg of its heading (goto's own arrival), and the camera then
sees the world's true placard: its centre within the camera's half field of view
(29 deg) and 3 m. Figures: success rate, arrivals, in view, collisions, the median time
and its ratio to the shortest path at 0.5 m/s (the baseline: the planner's shortest
route on the same costmap with no cost weight), and every failure with its reason.
"""

from __future__ import annotations

import math
import os

import numpy as np

DESCRIPTION = "go to every placard a run registered, on the run's own map, one request after another"

HALF_FOV_DEG = 29.0
VIEW_RANGE_M = 3.0


def add_arguments(parser) -> None:
    parser.add_argument("--run", required=True, metavar="DIR",
                        help="a run folder: semantic_map.yaml, occupancy.yaml, trajectory.csv")
    parser.add_argument("--world", default="gdc_3ne", help="the world the run explored (default: gdc_3ne)")
    parser.add_argument("--tolerance", type=float, default=0.2, help="arrival tolerance [m] (default: 0.2)")


def run(args) -> dict:
    from tqdm import tqdm

    from placard_discovery.discovery.goto_placard import lookup
    from placard_discovery.discovery.goto_runner import goto_placard, inflated, open_run_map, start_pose
    from placard_discovery.navigation import GlobalPlanner
    from placard_discovery.sim.simulator import Simulator
    from placard_discovery.world.io import load_world

    world = load_world(args.world)
    smap_path = os.path.join(args.run, "semantic_map.yaml")
    smap, grid = open_run_map(smap_path)
    costmap = inflated(grid)
    shortest = GlobalPlanner(cost_weight=0.0)
    truth = [(np.asarray(p.centre, float), p.text) for p in world.placards]
    sim = Simulator(world, seed=args.seed, start=start_pose(world, smap_path, None, args.seed))
    results = []
    try:
        for placard in tqdm([p for p in smap.placards if p.text], desc="goto", unit="placard"):
            found = lookup(smap.placards, placard.text)
            target = found.target
            start = sim.pose
            r = goto_placard(sim, costmap, target, tolerance_m=args.tolerance)
            r["lookup"] = found.how
            if "goal" in r:
                ref = shortest.plan(costmap, start[:2], r["goal"][:2])
                r["shortest_m"] = round(ref.length_m, 2) if ref.found else None
            r["in_view"] = in_view(sim.pose, target, truth)
            r["success"] = bool(r["arrived"] and r["in_view"])
            results.append(r)
    finally:
        sim.close()

    ok = [r for r in results if r["success"]]
    timed = [r for r in ok if r.get("shortest_m")]
    return {
        "world": args.world, "run": os.path.abspath(args.run), "requests": len(results),
        "success_rate": round(len(ok) / len(results), 4) if results else None,
        "arrived": sum(r["arrived"] for r in results), "in_view": sum(r["in_view"] for r in results),
        "collisions": int(sum(r.get("collisions", 0) for r in results)),
        "time_s_median": round(float(np.median([r["time_s"] for r in ok])), 1) if ok else None,
        "time_ratio_median": round(float(np.median([r["time_s"] / (r["shortest_m"] / 0.5) for r in timed
                                                    if r["shortest_m"] > 0.5])), 2) if timed else None,
        "xy_err_m_max": round(max(r["xy_err"] for r in ok), 3) if ok else None,
        "yaw_err_deg_max": round(max(r["yaw_err_deg"] for r in ok), 2) if ok else None,
        "failures": [{k: r.get(k) for k in ("text", "status", "reason", "arrived", "in_view", "xy_err", "goal")}
                     for r in results if not r["success"]],
        "results": results,
    }


def in_view(pose, target, truth) -> bool:
    """The world's placard nearest the registered one is within the camera's half field of
    view and VIEW_RANGE_M of the robot at ``pose``."""
    centre, _text = min(truth, key=lambda t: np.linalg.norm(t[0][:2] - np.asarray(target.position[:2])))
    dx, dy = centre[0] - pose[0], centre[1] - pose[1]
    bearing = math.degrees(math.atan2(math.sin(math.atan2(dy, dx) - pose[2]), math.cos(math.atan2(dy, dx) - pose[2])))
    return abs(bearing) <= HALF_FOV_DEG and math.hypot(dx, dy) <= VIEW_RANGE_M
