"""``placard-discovery goto``: drive the simulated robot to a registered placard on the
map a run saved (its ``occupancy.yaml``, as map_saver writes it, and its
``semantic_map.yaml``): the look-up, the pose in front of the placard and the arrival are
:mod:`placard_discovery.discovery.goto_placard`'s, the drive the core Navigator's, in
closed loop with the simulator (no camera: the map is the run's)."""

from __future__ import annotations

import csv
import math
import os
from typing import Dict, Optional, Sequence, Tuple

from placard_discovery import _core
from placard_discovery.discovery.goto_placard import arrived, costmap_free, stand_pose

ROBOT_INFLATION = dict(inscribed_radius=0.30, inflation_radius=0.9, cost_scaling_factor=5.0)


def drive_to(sim, nav, costmap, goal: Tuple[float, float, float], dt: float = 0.1,
             timeout_s: float = 300.0) -> Dict:
    """The navigator in closed loop with the simulator from where the robot stands to
    ``goal`` until it ends (or ``timeout_s`` simulated); then the robot coasts to a stop.
    The status, reason, simulated time, collisions and the final errors."""
    from placard_discovery.navigation import NavStatus

    c0 = sim.collisions
    t = 0.0
    status = nav.set_goal(goal, sim.pose, costmap, t)
    while status == NavStatus.ACTIVE and t < timeout_s:
        cmd = nav.step(t, sim.pose, costmap, *sim.velocity)
        status = cmd.status
        if status != NavStatus.ACTIVE:
            break
        sim.step(dt, cmd.v, cmd.w)
        t += dt
    for _ in range(10):          # the acceleration limits: measure once it has stopped
        sim.step(dt, 0.0, 0.0)
    x, y, yaw = sim.pose
    return {"status": status.name if status != NavStatus.ACTIVE else "TIMEOUT", "reason": nav.reason,
            "time_s": t, "collisions": sim.collisions - c0,
            "xy_err": math.hypot(x - goal[0], y - goal[1]),
            "yaw_err": abs(math.atan2(math.sin(yaw - goal[2]), math.cos(yaw - goal[2]))),
            "plan_ms": list(nav.plan_ms), "replans": nav.replans, "recoveries": nav.recoveries}


def inflated(grid) -> "_core.Grid2D":
    return _core.inflate(grid, _core.InflationParams(**ROBOT_INFLATION))


def goto_placard(sim, costmap, placard, tolerance_m: float = 0.2, tolerance_deg: float = 15.0,
                 dt: float = 0.1, timeout_s: Optional[float] = None) -> Dict:
    """Drive to the pose in front of ``placard`` (a RegisteredPlacard) on ``costmap`` (an
    inflated Grid2D). ``timeout_s`` None: 60 s plus four times the straight line at 0.5 m/s."""
    from placard_discovery.navigation import Navigator

    vp = stand_pose(placard.position, placard.normal, costmap_free(costmap))
    out = {"text": placard.text, "placard": [round(float(v), 3) for v in placard.position[:2]]}
    if vp is None:
        return {**out, "status": "NO_POSE", "reason": "no free cell in front of the placard", "arrived": False}
    goal = (vp.x, vp.y, vp.yaw)
    if timeout_s is None:
        timeout_s = 60.0 + 4.0 * math.hypot(vp.x - sim.pose[0], vp.y - sim.pose[1]) / 0.5
    r = drive_to(sim, Navigator(), costmap, goal, dt, timeout_s)   # its tolerances are tighter than arrived's
    r.pop("plan_ms")
    yaw_err = r.pop("yaw_err")
    return {**out, **r, "goal": [round(v, 3) for v in goal], "viewpoint_dist_m": round(vp.dist_m, 2),
            "viewpoint_angle_deg": vp.angle_deg,
            "arrived": r["status"] == "SUCCEEDED" and arrived(sim.pose, goal, tolerance_m, tolerance_deg),
            "time_s": round(r["time_s"], 1), "xy_err": round(r["xy_err"], 3),
            "yaw_err_deg": round(math.degrees(yaw_err), 2)}


def last_pose(trajectory_csv: str) -> Optional[Tuple[float, float, float]]:
    """The last (x, y, yaw) of a run's trajectory.csv, or None without one."""
    try:
        with open(trajectory_csv, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError:
        return None
    if not rows:
        return None
    return tuple(float(rows[-1][k]) for k in ("x", "y", "yaw"))


def open_run_map(semantic_map_path: str, occupancy_path: Optional[str] = None):
    """(semantic map, occupancy grid) of a run folder's files; the occupancy defaults to
    ``occupancy.yaml`` beside the semantic map."""
    from placard_discovery.discovery.semantic_map import SemanticMap
    from placard_discovery.mapping.map_files import load_map
    if not os.path.isfile(semantic_map_path):
        raise FileNotFoundError(f"no semantic map {semantic_map_path}")
    smap = SemanticMap.load(semantic_map_path)
    occupancy_path = occupancy_path or os.path.join(os.path.dirname(os.path.abspath(semantic_map_path)),
                                                    "occupancy.yaml")
    return smap, load_map(occupancy_path)


def start_pose(world, semantic_map_path: str, start: Optional[Sequence[float]], seed: int):
    """--start, else where the run ended (its trajectory.csv), else the world's start for seed."""
    if start is not None:
        return tuple(float(v) for v in start)
    pose = last_pose(os.path.join(os.path.dirname(os.path.abspath(semantic_map_path)), "trajectory.csv"))
    if pose is not None:
        return pose
    from placard_discovery.world.placement import trial_start
    return trial_start(world, seed, True)
