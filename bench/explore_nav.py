"""The explorer driving the package's Navigator (plan + regulated pure pursuit on the
inflated costmap) in lock step, with the ray-cast 2-D sensor of
placard_discovery.exploration.replay as its mapper: how much of a world it sees before it is
done, and how many goals the navigator refuses, per goal point. A check of how the
explorer's goals suit a real navigation stack (the paper's centroid may lie in unknown
space or against a wall), not a simulation of the robot's camera.
"""

from __future__ import annotations

import collections
import math
import time

import numpy as np

DESCRIPTION = "explorer + navigator lock-step exploration: coverage and refused goals per goal point"


def add_arguments(parser) -> None:
    parser.add_argument("--world", default="gdc_3ne", help="world name or file (default: gdc_3ne)")
    parser.add_argument("--goal-points", default="centroid,free_centroid",
                        help="comma-separated goal_point values to compare")
    parser.add_argument("--clearance", type=float, default=0.30,
                        help="goal_clearance_m for the goal points other than centroid [m]")
    parser.add_argument("--max-sim-s", type=float, default=6000.0, help="simulated time limit [s]")


def explore(gt, res, origin, start, goal_point, clearance, max_sim_s):
    from placard_discovery import _core
    from placard_discovery.exploration.explorer import Explorer
    from placard_discovery.exploration.replay import RangeSensor2D
    from placard_discovery.navigation import Navigator, NavStatus
    from placard_discovery.navigation.local_costmap import integrate_unicycle

    solid = gt != 0
    h, w = gt.shape
    known = np.full((h, w), -1, np.int8)
    sensor = RangeSensor2D(resolution=res)
    ex = Explorer(goal_point=goal_point, goal_clearance_m=0.0 if goal_point == "centroid" else clearance)
    ex.set_map(known, res, *origin)
    nav = Navigator()
    inflation = _core.InflationParams(inscribed_radius=0.30, inflation_radius=0.9,
                                      cost_scaling_factor=5.0)  # the navigator node's
    pose = (float(start[0]), float(start[1]), 0.0)

    def observe() -> bool:
        free, occ = sensor.scan(solid, origin, *pose)
        flat = known.ravel()
        nf, no = free[flat[free] != 0], occ[flat[occ] != 100]
        if nf.size + no.size == 0:
            return False
        flat[nf], flat[no] = 0, 100
        ch = np.concatenate([nf, no])
        ys, xs = ch // w, ch % w
        x0, x1, y0, y1 = xs.min(), xs.max(), ys.min(), ys.max()
        ex.apply_patch(int(x0), int(y0), known[y0:y1 + 1, x0:x1 + 1].copy())
        return True

    for k in range(8):
        pose = (pose[0], pose[1], k * math.pi / 4)
        observe()
    t, dt, v, wv, driven = 0.0, 0.1, 0.0, 0.0, 0.0
    costmap, dirty, last_costmap, status = None, True, -1e9, None
    refused = collections.Counter()
    while t < max_sim_s:
        if dirty and t - last_costmap >= 1.0:  # the costmap at 1 Hz, as a mapper publishes
            costmap = _core.inflate(_core.Grid2D(known, res, *origin), inflation)
            dirty, last_costmap = False, t
        if status != NavStatus.ACTIVE:
            ex.set_robot(pose[0], pose[1])
            if status is not None:
                if status != NavStatus.SUCCEEDED:
                    refused[nav.reason.split(" (")[0]] += 1
                ex.on_goal_result(status == NavStatus.SUCCEEDED)
            goal = ex.next_goal()
            if goal is None:
                break
            status = nav.set_goal((goal.x, goal.y, goal.yaw), pose, costmap, t)
            if status != NavStatus.ACTIVE:
                continue
        cmd = nav.step(t, pose, costmap, v, wv)
        status, v, wv = cmd.status, cmd.v, cmd.w
        new = integrate_unicycle(pose, v, wv, dt)
        driven += math.hypot(new[0] - pose[0], new[1] - pose[1])
        pose, t = new, t + dt
        dirty |= observe()
    return {"free_seen": round(float(((known == 0) & (gt == 0)).sum() / (gt == 0).sum()), 4),
            "done": ex.done, "sim_s": round(t, 1), "driven_m": round(driven, 1),
            "goals": ex.goals_sent, "goals_failed": ex.goals_failed,
            "goals_unclearable": ex.goals_unclearable, "refused": dict(refused.most_common())}


def run(args) -> dict:
    from placard_discovery.exploration.replay import load_ground_truth
    try:
        gt, res, origin, start, source = load_ground_truth(args.world)
    except ValueError as e:
        from placard_discovery.cli import UsageError
        raise UsageError(f"bench explore_nav: {e}") from None
    if start is None:
        from placard_discovery.exploration.replay import default_start
        start = default_start(gt != 0, res, origin)
    out = {"world": args.world, "clearance_m": args.clearance}
    for gp in [g.strip() for g in args.goal_points.split(",") if g.strip()]:
        t0 = time.perf_counter()
        out[gp] = explore(gt, res, origin, start, gp, args.clearance, args.max_sim_s)
        out[gp]["wall_s"] = round(time.perf_counter() - t0, 1)
        print(f"{gp}: {out[gp]}", flush=True)
    out["ground_truth"] = source
    return out
