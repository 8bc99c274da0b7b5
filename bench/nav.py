"""Navigation benchmark: random reachable start/goal pairs driven with the
ground-truth grid known; unreachable goals (inside walls, in rooms whose door is closed)
must fail within 2 s.

Figures: success_rate, collisions, time_ratio_median (time taken over shortest path
length / 0.5 m/s; the shortest path is the shortcut A* path with no cost weight on the
same costmap, i.e. the shortest route on which the robot disc fits), plan_ms_median
(every plan of the reachable trials), unreachable_fail_s_median (wall-clock seconds from
sending an unreachable goal to its ABORTED result).
"""

from __future__ import annotations

import math
import time
from pathlib import Path

import numpy as np

DESCRIPTION = "drive random reachable start/goal pairs with the navigator; unreachable goals fail fast"

SHARED_MAPS = {"gdc_3ne": "simulation_3ne", "gdc_2": "real_2", "gdc_4": "real_4"}


def add_arguments(parser) -> None:
    parser.add_argument("--world", default="gdc_3ne", help="world name or file (default: gdc_3ne)")
    parser.add_argument("--trials", type=int, default=60, help="reachable start/goal pairs (default: 60)")
    parser.add_argument("--unreachable", type=int, default=20, help="unreachable goals (default: 20)")
    parser.add_argument("--dt", type=float, default=0.1, help="control period [s] (default: 0.1)")
    parser.add_argument("--min-dist", type=float, default=3.0, help="least start-goal distance [m]")
    parser.add_argument("--simulator", choices=("mujoco", "kinematic"), default="mujoco",
                        help="mujoco: the MuJoCo Simulator (default); kinematic: a unicycle on the grid")
    parser.add_argument("--inscribed-radius", type=float, default=0.30,
                        help="costmap inscribed radius: robot radius 0.25 + padding [m]")
    parser.add_argument("--inflation-radius", type=float, default=0.9, help="[m]")
    parser.add_argument("--cost-scaling", type=float, default=5.0, help="inflation falloff [1/m]")


def run(args) -> dict:
    from tqdm import tqdm

    from placard_discovery import _core
    from placard_discovery.navigation import GlobalPlanner, Navigator, NavStatus

    rng = np.random.default_rng(args.seed)
    world = load_world_grid(args.world)
    grid, res, origin = world["grid"], world["resolution"], world["origin"]
    sim = make_simulator(world, args.simulator, args.seed)
    params = _core.InflationParams(inscribed_radius=args.inscribed_radius,
                                   inflation_radius=args.inflation_radius,
                                   cost_scaling_factor=args.cost_scaling)
    costmap = _core.inflate(_core.Grid2D(grid, res, *origin), params)
    cost = costmap.to_array()
    reference = GlobalPlanner(cost_weight=0.0)

    fits = np.argwhere((cost >= 0) & (cost < 99))  # (row, col) where the robot centre fits

    def cell_point(rc):
        r, c = rc
        return (origin[0] + (c + 0.5) * res + rng.uniform(-0.02, 0.02),
                origin[1] + (r + 0.5) * res + rng.uniform(-0.02, 0.02))

    # --- reachable pairs
    results = []
    plan_ms = []
    bar = tqdm(total=args.trials, desc="nav trials", unit="trial")
    while len(results) < args.trials:
        s = cell_point(fits[rng.integers(len(fits))])
        g = cell_point(fits[rng.integers(len(fits))])
        if math.dist(s, g) < args.min_dist:
            continue
        ref = reference.plan(costmap, s, g)
        if not ref.found:
            continue
        start = (*s, float(rng.uniform(-math.pi, math.pi)))
        goal = (*g, float(rng.uniform(-math.pi, math.pi)))
        r = drive(sim, Navigator(), costmap, start, goal, args.dt,
                  timeout_s=60.0 + 4.0 * ref.length_m / 0.5)
        r["shortest_m"] = ref.length_m
        r["time_ratio"] = r["time_s"] / (ref.length_m / 0.5)
        results.append(r)
        plan_ms.extend(r["plan_ms"])
        bar.update(1)
        bar.set_postfix(ok=sum(x["status"] == "SUCCEEDED" for x in results), coll=sum(x["collisions"] for x in results))
    bar.close()

    # --- unreachable goals: half inside walls, half in rooms behind a closed door
    closed_grid, rooms = close_doors(world, rng)
    closed_costmap = _core.inflate(_core.Grid2D(closed_grid, res, *origin), params)
    closed_cost = closed_costmap.to_array()
    import cv2
    n_lab, labels = cv2.connectedComponents(((closed_cost >= 0) & (closed_cost < 99)).astype(np.uint8), connectivity=8)
    main_label = np.bincount(labels[(closed_cost >= 0) & (closed_cost < 99)]).argmax()
    outside = np.argwhere(labels == main_label)
    walls = np.argwhere(grid >= 100)
    unreachable = []
    for k in range(args.unreachable):
        s = cell_point(outside[rng.integers(len(outside))])
        if k % 2 == 0 or not rooms:
            g = cell_point(walls[rng.integers(len(walls))])
            kind = "wall"
        else:
            room_cells = np.argwhere((labels != main_label) & (labels > 0) & (closed_cost < 99) & (closed_cost >= 0))
            g = cell_point(room_cells[rng.integers(len(room_cells))])
            kind = "closed_room"
        nav = Navigator()
        sim.reset((*s, 0.0))
        t0 = time.perf_counter()
        status = nav.set_goal((*g, 0.0), sim.pose, closed_costmap, 0.0)
        t_sim = 0.0
        while status == NavStatus.ACTIVE and t_sim < 30.0:
            cmd = nav.step(t_sim, sim.pose, closed_costmap)
            status = cmd.status
            sim.step(args.dt, cmd.v, cmd.w)
            t_sim += args.dt
        unreachable.append({"kind": kind, "status": status.name, "reason": nav.reason,
                            "fail_s": time.perf_counter() - t0 + t_sim})

    ok = [r for r in results if r["status"] == "SUCCEEDED"]
    failures = [r for r in results if r["status"] != "SUCCEEDED"]
    return {
        "world": args.world,
        "simulator": sim.name,
        "grid_source": world["source"],
        "trials": len(results),
        "success_rate": round(len(ok) / len(results), 4),
        "collisions": int(sum(r["collisions"] for r in results)),
        "time_ratio_median": round(float(np.median([r["time_ratio"] for r in ok])), 3) if ok else None,
        "plan_ms_median": round(float(np.median(plan_ms)), 2),
        "unreachable_fail_s_median": round(float(np.median([u["fail_s"] for u in unreachable])), 4),
        "unreachable_trials": len(unreachable),
        "unreachable_all_aborted": all(u["status"] == "ABORTED" for u in unreachable),
        "unreachable_kinds": {k: sum(u["kind"] == k for u in unreachable) for k in ("wall", "closed_room")},
        "unreachable_fail_s_max": round(float(max(u["fail_s"] for u in unreachable)), 4),
        "shortest_m_median": round(float(np.median([r["shortest_m"] for r in results])), 2),
        "time_ratio_p90": round(float(np.percentile([r["time_ratio"] for r in ok], 90)), 3) if ok else None,
        "final_xy_err_m_max": round(float(max(r["xy_err"] for r in ok)), 6) if ok else None,
        "final_yaw_err_rad_max": round(float(max(r["yaw_err"] for r in ok)), 6) if ok else None,
        "final_within_tolerance": sum(r["xy_err"] <= 0.10 and r["yaw_err"] <= 0.10 for r in ok),
        "replans_total": int(sum(r["replans"] for r in results)),
        "recoveries_total": int(sum(r["recoveries"] for r in results)),
        "failures": [{k: r[k] for k in ("start", "goal", "status", "reason", "time_s")} for r in failures][:10],
    }


def drive(sim, nav, costmap, start, goal, dt, timeout_s):
    """One trial: the navigator in closed loop with the simulator until it ends (goto's
    drive, placard_discovery.discovery.goto_runner.drive_to)."""
    from placard_discovery.discovery.goto_runner import drive_to

    sim.reset(start)
    r = drive_to(sim, nav, costmap, goal, dt, timeout_s)
    return {"start": [round(v, 3) for v in start], "goal": [round(v, 3) for v in goal], **r}


def load_world_grid(name: str) -> dict:
    """The world's ground-truth grid (int8 (H, W), 100 wall, 0 free; row 0 at the bottom)
    and doors: from the world file when the world package has it, else from the shared map."""
    try:
        from placard_discovery.world.io import load_world
        w = load_world(name)
        doors = [(np.asarray(d.p1, float), np.asarray(d.p2, float), d.room) for d in w.doors]
        return {"grid": np.ascontiguousarray(w.grid, dtype=np.int8), "resolution": w.resolution,
                "origin": tuple(w.origin), "doors": doors, "source": str(w.source), "world": w}
    except Exception:  # noqa: BLE001 -- no world package or world file yet: use the shared map
        if name not in SHARED_MAPS:
            raise
    import cv2
    import yaml
    folder = Path("/work/shared/data/gdc") / SHARED_MAPS[name]
    meta_file = next(p for p in folder.glob("*.yaml") if p.name != "doors.yaml")
    meta = yaml.safe_load(meta_file.read_text())
    image = cv2.imread(str(folder / meta["image"]), cv2.IMREAD_GRAYSCALE)[::-1]
    occ = (255 - image.astype(float)) / 255.0
    free = occ < meta["free_thresh"]
    grid = np.where(free, 0, 100).astype(np.int8)  # unknown is solid wall
    doors = [(np.asarray(d["door_corner_pt_1"], float), np.asarray(d["door_corner_pt_2"], float), d["name"])
             for d in yaml.safe_load((folder / "doors.yaml").read_text())]
    return {"grid": grid, "resolution": float(meta["resolution"]), "origin": tuple(meta["origin"][:2]),
            "doors": doors, "source": str(meta_file), "world": None}


def close_doors(world: dict, rng, n: int = 6):
    """A copy of the grid with n doors drawn shut (a wall across the two jambs)."""
    import cv2
    grid = world["grid"].copy()
    res, (ox, oy) = world["resolution"], world["origin"]
    doors = list(world["doors"])
    rng.shuffle(doors)
    closed = []
    for p1, p2, name in doors[:n]:
        a = (int((p1[0] - ox) / res), int((p1[1] - oy) / res))
        b = (int((p2[0] - ox) / res), int((p2[1] - oy) / res))
        # Extend the line a little past the jambs so no gap stays at the ends.
        d = np.subtract(b, a).astype(float)
        d /= max(np.linalg.norm(d), 1e-9)
        a = tuple(int(v) for v in np.round(np.asarray(a) - 3 * d))
        b = tuple(int(v) for v in np.round(np.asarray(b) + 3 * d))
        cv2.line(grid, a, b, 100, thickness=3)
        closed.append(name)
    return grid, closed


class KinematicSim:
    """A kinematic stand-in for the MuJoCo simulator: a unicycle
    (radius 0.25 m, |v| <= 0.5 m/s, |w| <= 1.0 rad/s, acceleration limits) on the
    ground-truth grid; a motion that would bring the disc onto a wall cell is refused,
    stops the robot and counts a collision."""

    name = "kinematic unicycle on the ground-truth grid (stand-in for the MuJoCo simulator)"

    def __init__(self, grid, resolution, origin, radius_m=0.25, max_v=0.5, max_w=1.0,
                 max_accel=1.0, max_alpha=3.0):
        self.grid, self.res, self.origin = grid, resolution, origin
        self.radius, self.max_v, self.max_w = radius_m, max_v, max_w
        self.max_accel, self.max_alpha = max_accel, max_alpha
        self.collisions = 0
        self.reset((0.0, 0.0, 0.0))

    def reset(self, pose):
        self.pose = tuple(float(v) for v in pose)
        self.velocity = (0.0, 0.0)

    def collides(self, x, y) -> bool:
        """The robot disc at (x, y) overlaps a wall cell (exact disc-square test)."""
        res, (ox, oy) = self.res, self.origin
        r = self.radius
        c0, c1 = int(math.floor((x - r - ox) / res)), int(math.floor((x + r - ox) / res))
        r0, r1 = int(math.floor((y - r - oy) / res)), int(math.floor((y + r - oy) / res))
        h, w = self.grid.shape
        if c0 < 0 or r0 < 0 or c1 >= w or r1 >= h:
            return True
        rows, cols = np.nonzero(self.grid[r0:r1 + 1, c0:c1 + 1] >= 100)
        if len(rows) == 0:
            return False
        lo_x = ox + (cols + c0) * res
        lo_y = oy + (rows + r0) * res
        nx = np.clip(x, lo_x, lo_x + res)
        ny = np.clip(y, lo_y, lo_y + res)
        return bool(np.any((nx - x) ** 2 + (ny - y) ** 2 < r * r))

    def step(self, dt, v_cmd, w_cmd):
        from placard_discovery.navigation.local_costmap import integrate_unicycle
        v0, w0 = self.velocity
        v = float(np.clip(np.clip(v_cmd, -self.max_v, self.max_v), v0 - self.max_accel * dt, v0 + self.max_accel * dt))
        w = float(np.clip(np.clip(w_cmd, -self.max_w, self.max_w), w0 - self.max_alpha * dt, w0 + self.max_alpha * dt))
        n = 4
        pose = self.pose
        for _ in range(n):
            nxt = integrate_unicycle(pose, v, w, dt / n)
            if (abs(v) > 0 or abs(w) > 0) and self.collides(nxt[0], nxt[1]):
                self.collisions += 1
                self.velocity = (0.0, 0.0)
                self.pose = pose
                return
            pose = nxt
        self.pose = (pose[0], pose[1], math.atan2(math.sin(pose[2]), math.cos(pose[2])))
        self.velocity = (v, w)


class MujocoSim:
    """The MuJoCo simulator (placard_discovery.sim.Simulator) behind the bench's small
    interface: reset(pose), step(dt, v, w), pose, velocity, collisions."""

    name = "placard_discovery.sim.Simulator (MuJoCo world; diff drive, ground-truth collisions)"

    def __init__(self, world_obj, seed: int):
        from placard_discovery.sim.simulator import Simulator
        self.sim = Simulator(world_obj, seed=seed)

    def reset(self, pose):
        self.sim.set_pose(*pose)

    @property
    def pose(self):
        return self.sim.pose

    @property
    def velocity(self):
        return self.sim.velocity

    @property
    def collisions(self):
        return self.sim.collisions

    def step(self, dt, v, w):
        self.sim.step(dt, v, w)


def make_simulator(world: dict, kind: str = "mujoco", seed: int = 0):
    """The MuJoCo simulator (default), or the kinematic stand-in on request."""
    if kind == "kinematic":
        return KinematicSim(world["grid"], world["resolution"], world["origin"])
    if world.get("world") is None:
        raise SystemExit(f"bench nav: no world file for {world['source']}; use --simulator kinematic")
    return MujocoSim(world["world"], seed)
