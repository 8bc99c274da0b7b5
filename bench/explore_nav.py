"""The exploration driver (:mod:`placard_discovery.exploration.driver`, the runner's and
the explorer node's) driving the package's Navigator (plan + regulated pure pursuit on the
inflated costmap) in lock step, with the ray-cast 2-D sensor of
placard_discovery.exploration.replay as its mapper: how much of a world it sees before it is
done, and how many goals the navigator refuses, per goal point. The loop is the runner's
without the camera: the map (and with it the explorer's map and the costmap) is updated at
the runner's map rate, 2 Hz; look-around turns and re-planning on a cleared goal are the
driver's. A check of how the explorer's goals suit a real navigation stack (the paper's
centroid may lie in unknown space or against a wall), not a simulation of the camera.

``--variants`` compares explorer rules on the same starts (``--starts N``: seed 0 from the
world's start, seeds 1.. from random starts, as ``run`` draws them): ``default`` (the
explorer's and the driver's defaults: blacklisted goals retried when the map near them
changes, done when no frontier is reachable) against ``forever``, explore_lite's rule (a
failed goal blacklisted for good, 8-connected blobs, no reachability check),
``replan_on_cleared`` (a goal whose frontier was seen on the way given up for the next, as
explore_lite re-plans) and ``gain`` (blobs ranked by distance minus a third of their
length, explore_lite's scales). ``explored_fraction`` is the reachable floor (0.27 m
clearance, connected to the start) the sensor saw, as in ``run``'s metrics;
``explored_at`` the same at fixed times.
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
                        help=f"comma-separated explorer rules: {', '.join(VARIANTS)} (default: default)")
    parser.add_argument("--starts", type=int, default=1,
                        help="starts per variant: seed 0 = the world's start, others random (default: 1)")


# Rules to compare: (explorer overrides, exploration driver overrides).
VARIANTS = {
    "default": ({}, {}),
    "forever": ({"max_failures": 1, "retry_changed_cells": 0, "retry_distance_m": 0.0,
                 "blob_link_cells": 1, "check_reachable": False, "goal_search_radius_m": 0.0,
                 "forgive_invalidated": False}, {}),
    "replan_on_cleared": ({}, {"replan_on_cleared_goal": True}),
    "gain": ({"gain_weight": 1.0 / 3.0}, {}),
}
MAP_HZ, CONTROL_HZ = 2.0, 10.0          # the runner's map and control rates
EXPLORED_AT_S = (500, 1000, 2000, 3000, 4000, 6000)


class _Robot:
    """What the navigator's base reads of the robot: its pose, its speeds and the clock."""

    def __init__(self, pose):
        self.pose, self.time, self.v, self.omega = pose, 0.0, 0.0, 0.0


def explore(gt, res, origin, start, goal_point, clearance, max_sim_s, variant="default", reachable=None):
    from placard_discovery import _core
    from placard_discovery.discovery.sim_port import NavigatorBase
    from placard_discovery.exploration.driver import ExplorationDriver, Owner
    from placard_discovery.exploration.explorer import Explorer
    from placard_discovery.exploration.look_around import LookAround
    from placard_discovery.exploration.replay import RangeSensor2D
    from placard_discovery.navigation import Navigator
    from placard_discovery.navigation.local_costmap import integrate_unicycle

    explorer_kw, driver_kw = VARIANTS[variant]
    solid = gt != 0
    h, w = gt.shape
    known = np.full((h, w), -1, np.int8)
    sensor = RangeSensor2D(resolution=res)
    ex = Explorer(goal_point=goal_point, goal_clearance_m=0.0 if goal_point == "centroid" else clearance,
                  **explorer_kw)
    ex.set_map(known, res, *origin)
    inflation = _core.InflationParams()   # the robot's
    grid = _core.Grid2D(known, res, *origin)
    costmap = [_core.inflate(grid, inflation), None]   # [the inflated map, the navigator's copy]
    robot = _Robot((float(start[0]), float(start[1]), float(start[2]) if len(start) > 2 else 0.0))
    nav = Navigator()
    base = NavigatorBase(nav, robot, lambda: costmap[1])
    driver = ExplorationDriver(ex, base, LookAround(ex, start_turn=True), **driver_kw)

    def seen() -> float:
        """The reachable floor the sensor has seen so far."""
        return round(float((reachable & (known == 0)).sum() / reachable.sum()), 4)

    refused = collections.Counter()
    time_s = collections.Counter()     # what the robot did: drive, turn (in place), look, stopped
    explored_at = {}

    def observe() -> None:
        """One map update: the sensor's scan into the map, the explorer's map and the
        costmap (re-inflated in the changed box), as the runner's map tick."""
        free, occ = sensor.scan(solid, origin, *robot.pose)
        flat = known.ravel()
        nf, no = free[flat[free] != 0], occ[flat[occ] != 100]
        if nf.size + no.size == 0 and costmap[1] is not None:
            return
        flat[nf], flat[no] = 0, 100
        ch = np.concatenate([nf, no])
        if ch.size:
            ys, xs = ch // w, ch % w
            x0, x1, y0, y1 = int(xs.min()), int(xs.max()), int(ys.min()), int(ys.max())
            ex.apply_patch(x0, y0, known[y0:y1 + 1, x0:x1 + 1].copy())
            _core.inflate_region(_core.Grid2D(known, res, *origin), _core.CellBox(x0, y0, x1, y1),
                                 costmap[0], inflation)
        costmap[1] = _core.Grid2D(costmap[0].to_array(), res, *origin)   # a new object: re-read

    dt = 1.0 / CONTROL_HZ
    map_every = int(round(CONTROL_HZ / MAP_HZ))
    tick, driven, t = 0, 0.0, 0.0
    observe()
    driver.start(0.0)
    while t < max_sim_s:
        if tick % map_every == 0:
            observe()
        due = EXPLORED_AT_S[len(explored_at)] if len(explored_at) < len(EXPLORED_AT_S) else None
        if reachable is not None and reachable.any() and due is not None and t >= due:
            explored_at[due] = seen()
        driver.step(t, robot.pose[:2])
        if driver.done:
            break
        looking = driver.owner == Owner.LOOK
        v, wv, ended = base.control(driver)
        if ended not in (None, "SUCCEEDED"):
            refused[nav.reason.split(" (")[0]] += 1
        doing = "look" if looking else (
            "drive" if abs(v) > 0.05 else "turn" if abs(wv) > 0.05 else "stopped")
        time_s[doing] += dt
        new = integrate_unicycle(robot.pose, v, wv, dt)
        driven += math.hypot(new[0] - robot.pose[0], new[1] - robot.pose[1])
        t, tick = t + dt, tick + 1
        robot.pose, robot.time, robot.v, robot.omega = new, t, v, wv
    out = {"free_seen": round(float(((known == 0) & (gt == 0)).sum() / (gt == 0).sum()), 4),
           "done": ex.done, "sim_s": round(t, 1), "driven_m": round(driven, 1),
           "goals": ex.goals_sent, "goals_failed": ex.goals_failed,
           "goals_unclearable": ex.goals_unclearable, "look_arounds": driver.look.n_turns,
           "goals_cleared_on_the_way": driver.n_cleared,
           "time_s": {k: round(v, 1) for k, v in sorted(time_s.items())},
           "refused": dict(refused.most_common()), "exploration": ex.stats()}
    if reachable is not None and reachable.any():
        out["explored_fraction"] = seen()
        out["explored_at"] = {str(k): f for k, f in explored_at.items()}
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
