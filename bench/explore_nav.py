"""The explorer driving the package's Navigator (plan + regulated pure pursuit on the
inflated costmap) in lock step, with the ray-cast 2-D sensor of
placard_discovery.exploration.replay as its mapper: how much of a world it sees before it is
done, and how many goals the navigator refuses, per goal point. A check of how the
explorer's goals suit a real navigation stack (the paper's centroid may lie in unknown
space or against a wall), not a simulation of the robot's camera.

``--variants`` compares explorer rules on the same starts (``--starts N``: seed 0 from the
world's start, seeds 1.. from random starts, as ``run`` draws them): ``default`` (the
explorer's defaults: blacklisted goals retried when the map near them changes, done when no
frontier is reachable) against ``forever``, explore_lite's rule (a failed goal blacklisted
for good, 8-connected blobs, no reachability check). ``explored_fraction`` is the reachable
floor (0.27 m clearance, connected to the start) the sensor saw, as in ``run``'s metrics.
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
    parser.add_argument("--variants", default="default",
                        help="comma-separated explorer rules: default, forever (default: default)")
    parser.add_argument("--starts", type=int, default=1,
                        help="starts per variant: seed 0 = the world's start, others random (default: 1)")


# Explorer rules to compare: the defaults, and explore_lite's (a blacklisting is for ever).
VARIANTS = {
    "default": {},
    "forever": {"max_failures": 1, "retry_changed_cells": 0, "retry_distance_m": 0.0,
                "blob_link_cells": 1, "check_reachable": False, "goal_search_radius_m": 0.0,
                "forgive_invalidated": False},
}


def explore(gt, res, origin, start, goal_point, clearance, max_sim_s, variant="default", reachable=None):
    from placard_discovery import _core
    from placard_discovery.exploration.explorer import Explorer
    from placard_discovery.exploration.replay import RangeSensor2D
    from placard_discovery.navigation import Navigator, NavStatus
    from placard_discovery.navigation.local_costmap import integrate_unicycle

    solid = gt != 0
    h, w = gt.shape
    known = np.full((h, w), -1, np.int8)
    sensor = RangeSensor2D(resolution=res)
    ex = Explorer(goal_point=goal_point, goal_clearance_m=0.0 if goal_point == "centroid" else clearance,
                  **VARIANTS[variant])
    ex.set_map(known, res, *origin)
    nav = Navigator()
    inflation = _core.InflationParams(inscribed_radius=0.30, inflation_radius=0.9,
                                      cost_scaling_factor=5.0)  # the navigator node's
    pose = (float(start[0]), float(start[1]), float(start[2]) if len(start) > 2 else 0.0)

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
        pose = (pose[0], pose[1], pose[2] + math.pi / 4)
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
                ex.on_goal_result(status == NavStatus.SUCCEEDED, nav.reason)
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
    out = {"free_seen": round(float(((known == 0) & (gt == 0)).sum() / (gt == 0).sum()), 4),
           "done": ex.done, "sim_s": round(t, 1), "driven_m": round(driven, 1),
           "goals": ex.goals_sent, "goals_failed": ex.goals_failed,
           "goals_unclearable": ex.goals_unclearable, "refused": dict(refused.most_common()),
           "exploration": ex.stats()}
    if reachable is not None and reachable.any():
        out["explored_fraction"] = round(float((reachable & (known == 0)).sum() / reachable.sum()), 4)
    return out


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
    variants = [v.strip() for v in args.variants.split(",") if v.strip()]
    bad = [v for v in variants if v not in VARIANTS]
    if bad or args.starts < 1:
        from placard_discovery.cli import UsageError
        raise UsageError(f"bench explore_nav: --variants from {sorted(VARIANTS)}, --starts >= 1")
    starts, reach = [tuple(start)], None
    from placard_discovery.world.io import WorldError, load_world
    from placard_discovery.world.placement import robot_reachable, trial_start
    try:
        world = load_world(args.world)
    except WorldError:   # a map_server map: one start, no reachable floor figure
        world = None
    if world is not None:
        starts = [trial_start(world, k) for k in range(args.starts)]
        reach = [robot_reachable(world, start=s) for s in starts]
    out = {"world": args.world, "clearance_m": args.clearance, "starts": [list(map(float, s)) for s in starts]}
    for gp in [g.strip() for g in args.goal_points.split(",") if g.strip()]:
        for variant in variants:
            runs = []
            for k, s in enumerate(starts):
                t0 = time.perf_counter()
                r = explore(gt, res, origin, s, gp, args.clearance, args.max_sim_s, variant,
                            None if reach is None else reach[k])
                r["wall_s"] = round(time.perf_counter() - t0, 1)
                r["seed"] = k
                runs.append(r)
                print(f"{gp} {variant} start {k}: explored {r.get('explored_fraction')}, "
                      f"{r['sim_s']} s, {r['exploration']['reason']}", flush=True)
            key = gp if variants == ["default"] else f"{gp}/{variant}"
            out[key] = runs[0] if len(runs) == 1 else {
                "runs": runs,
                "explored_fraction_mean": round(float(np.mean([r.get("explored_fraction", np.nan) for r in runs])), 4),
                "explored_fraction_min": round(float(np.min([r.get("explored_fraction", np.nan) for r in runs])), 4),
                "sim_s_mean": round(float(np.mean([r["sim_s"] for r in runs])), 1)}
    out["ground_truth"] = source
    return out
