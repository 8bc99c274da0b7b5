"""The in-process, lock-step runner: one discovery trial on one simulated clock.

It wires simulator -> mapper -> explorer -> navigator -> detector -> scanner -> strategy
-> semantic map with the same core objects the ROS nodes use, and steps them at fixed
rates of simulated time (defaults: control 10 Hz, camera 5 Hz, map 2 Hz). Nothing
depends on wall-clock time, so a trial is deterministic for its seed, and it runs as fast
as the CPU allows.

Per control tick:

1. camera due: render an RGB-D frame, record wall coverage, run the passive detector
   and hand its detections to the strategy;
2. map due: insert the latest depth frame into the OctoMap, re-project the changed box,
   re-inflate the costmap there, and give the explorer the changed cells;
3. exploration driver (the explorer node's job): while exploring and the navigator is
   free, send the explorer's next frontier goal; report each result back to it;
4. the strategy's tick; the navigator's step -> (v, w) -> the simulator's step.

An active scan holds the robot still for ``scan_time_s`` of simulated time (a real robot
waits for a sharp frame and the scanner's compute). The trial ends when the strategy is
finished or at ``time_limit_s``.

The runner is also the strategies' :class:`~placard_discovery.discovery.port.DiscoveryPort`.
"""

from __future__ import annotations

import copy
import csv
import math
import os
import time
from collections import Counter
from dataclasses import asdict, dataclass, field
from typing import Dict, List, Optional, Sequence

import numpy as np

from placard_discovery import _core
from placard_discovery.discovery.frontier_exploration import FrontierExploration
from placard_discovery.discovery.interruptable_exploration import (IFEParams,
                                                                    InterruptableFrontierExploration)
from placard_discovery.discovery.port import Detection, Frame
from placard_discovery.discovery.semantic_map import Observation, SemanticMap
from placard_discovery.discovery.wall_scanning import WallScanningDiscovery, WallScanParams
from placard_discovery.evaluation.coverage import WallCoverage
from placard_discovery.evaluation.metrics import FATES, placard_fates, score_placards
from placard_discovery.exploration.look_around import LookAround
from placard_discovery.files import write_json_atomic
from placard_discovery.mapping.contacts import ContactLayer, contact_points

STRATEGIES = {"ife": InterruptableFrontierExploration, "wd": WallScanningDiscovery,
              "fe": FrontierExploration}


@dataclass
class RunConfig:
    world: str = "gdc_3ne"
    strategy: str = "ife"
    seed: int = 0
    out_dir: Optional[str] = None
    resume: bool = False
    control_hz: float = 10.0          # navigator + simulator step rate [Hz]
    camera_hz: float = 5.0            # frames rendered, detector run [Hz]
    map_hz: float = 2.0               # depth frames inserted into the OctoMap [Hz]
    scan_time_s: float = 2.0          # the robot stands still this long per active scan [s]
    time_limit_s: Optional[float] = None  # None: 4 h for ife/fe, 16 h for wd (simulated)
    random_start: Optional[bool] = None   # None: the world's start for seed 0, random otherwise
    # costmap (costmap_2d inflation layer names)
    look_around_rad_s: float = 0.8    # in-place turn rate of a look-around [rad/s]
    inscribed_radius_m: float = 0.30  # robot radius 0.25 + padding
    inflation_radius_m: float = 0.9
    cost_scaling_factor: float = 5.0
    free_threshold: int = 60          # cells below this cost are free for viewpoints and WD
    # Register only readings whose text matches the room-number pattern: a quad that
    # reads "EXIT" or "JWT" is a sign, not a placard. A placard read wrongly once is
    # retried (IFE's bounded attempts).
    register_off_pattern: bool = False
    explorer: Optional["ExplorerParams"] = None   # None: the explorer's defaults
    ife: IFEParams = field(default_factory=IFEParams)
    wd: WallScanParams = field(default_factory=WallScanParams)
    detector: str = "yolo"            # "yolo" (trained) or "oracle" (ground-truth boxes)
    detector_threshold: Optional[float] = None   # None: the model's operating threshold
    detector_weights: Optional[str] = None   # None: models/detector.pt
    verifier_weights: Optional[str] = "default"   # the detector's second look; None or "none": the net alone
    segmenter_weights: Optional[str] = None  # None: models/segmenter.pt
    # One torch thread: the trial is one process doing one thing at a time, and with two
    # OpenMP threads on a busy 2-core machine the spinning workers cost 20x (measured:
    # detector 24 ms with 1 thread, 600 ms with 2 while another process ran).
    torch_threads: int = 1
    progress: bool = True

    def limit_s(self) -> float:
        if self.time_limit_s is not None:
            return float(self.time_limit_s)
        return 16 * 3600.0 if self.strategy == "wd" else 4 * 3600.0


class _Costmap:
    """The costmap as the strategies see it (cells, resolution, origin)."""

    def __init__(self, grid: "_core.Grid2D"):
        self.grid = grid
        self.cells = grid.to_array()
        self.resolution = grid.resolution
        self.origin = (grid.origin_x, grid.origin_y)


class Trial:
    """One trial; ``run()`` returns the metrics dict (also written to out_dir)."""

    def __init__(self, config: RunConfig):
        from placard_discovery.exploration.explorer import Explorer
        from placard_discovery.navigation.navigator import Navigator
        from placard_discovery.sim.simulator import Simulator
        from placard_discovery.world.io import load_world

        if config.strategy not in STRATEGIES:
            raise ValueError(f"strategy must be one of {sorted(STRATEGIES)}, got {config.strategy!r}")
        self.cfg = config
        self.world = load_world(config.world)
        out = config.out_dir        # a bad semantic map file fails before the slow set-up
        self.semantic_map = SemanticMap.open(os.path.join(out, "semantic_map.yaml") if out else None,
                                             resume=config.resume)
        self.sim = Simulator(self.world, seed=config.seed, start=self._start_pose())
        self.mapper = _core.OctoMapper(_core.OctoMapperParams())
        self.inflation = _core.InflationParams(
            inscribed_radius=config.inscribed_radius_m, inflation_radius=config.inflation_radius_m,
            cost_scaling_factor=config.cost_scaling_factor)
        self.explorer = Explorer(copy.deepcopy(config.explorer))
        self.explorer.on_event = self.log
        self.navigator = Navigator()
        if config.detector == "oracle":
            self.detector = GroundTruthDetector(self.sim)
        elif config.detector == "yolo":
            from placard_discovery.perception.detector import Detector
            self.detector = Detector.load(config.detector_weights, threads=config.torch_threads,
                                          score_threshold=config.detector_threshold,
                                          verifier=config.verifier_weights)
        else:
            raise ValueError(f"detector must be 'yolo' or 'oracle', got {config.detector!r}")
        self.scanner = None  # FE never scans
        if config.strategy != "fe":
            from placard_discovery.perception.scanner import Scanner
            from placard_discovery.perception.segmenter import Segmenter
            self.scanner = Scanner(segmenter=Segmenter(config.segmenter_weights,
                                                       threads=config.torch_threads))
        params = {"ife": config.ife, "wd": config.wd}.get(config.strategy)
        self.strategy = STRATEGIES[config.strategy](self, params)
        self.coverage = WallCoverage(self.world.grid, self.world.resolution, self.world.origin,
                                     hfov_rad=2 * math.atan(self.sim.camera.width / 2 / self.sim.camera.K()[0, 0]),
                                     min_range_m=self.sim.camera.min_range_m,
                                     max_range_m=self.sim.camera.max_range_m)
        self.grid: Optional[_core.Grid2D] = None      # the mapper's projection
        self.costmap_grid: Optional[_core.Grid2D] = None
        self._costmap_view: Optional[_Costmap] = None
        self.frame = None                              # latest simulator frame
        self._nav_owner: Optional[str] = None          # None | "explorer" | "strategy" | "look"
        # a camera sees ahead only: the start turn is owed, and done when exploration starts
        self.look = LookAround(self.explorer, rate_rad_s=config.look_around_rad_s, start_turn=True)
        self._pending_result = None                    # strategy drive result for next tick
        self._hold_until = -1.0                        # robot held still until [s] (scans)
        self.trajectory: List[Sequence[float]] = []
        self.registrations: List[float] = []           # simulated time of each new placard
        self.log_lines: List[str] = []
        self.collision_events: List[dict] = []
        self._gt_centres = np.array([p.centre for p in self.world.placards], float).reshape(-1, 3)
        self._gt_detected = np.zeros(len(self._gt_centres), bool)
        self.n_frames = 0
        self.n_map_updates = 0
        self.n_bumper_hits = 0
        self.contacts = ContactLayer()                 # bumper contacts, obstacles for good
        self.timing = {"render": 0.0, "detect": 0.0, "map": 0.0, "plan_control": 0.0, "scan": 0.0}

    # ------------------------------------------------------------------ set-up
    def _start_pose(self):
        w, cfg = self.world, self.cfg
        randomized = cfg.random_start if cfg.random_start is not None else cfg.seed != 0
        if not randomized:
            return tuple(w.start)
        from placard_discovery.world.placement import random_start
        return random_start(w, cfg.seed)

    # ------------------------------------------------------------------ the loop
    def run(self) -> Dict:
        cfg = self.cfg
        dt = 1.0 / cfg.control_hz
        cam_every = max(1, int(round(cfg.control_hz / cfg.camera_hz)))
        map_every = max(1, int(round(cfg.control_hz / cfg.map_hz)))
        limit = cfg.limit_s()
        bar = None
        if cfg.progress:
            from tqdm import tqdm
            # No ETA: the total is only the time limit; a run ends when the strategy is done.
            bar = tqdm(total=int(limit), unit="sim s", desc=f"{cfg.strategy} {self.world.name} seed {cfg.seed}",
                       dynamic_ncols=True,
                       bar_format="{desc}: {n_fmt} sim s (limit {total_fmt}) [{elapsed}, {rate_fmt}{postfix}]")
        traj_file = self._open_trajectory()
        if self.look.resume(self.sim.time):   # the start turn, before the first frontier goal
            self._nav_owner = "look"
        wall0 = time.perf_counter()
        tick = 0
        reason = "time limit"
        try:
            while self.sim.time < limit:
                if tick % cam_every == 0:
                    self._camera_tick()
                if tick % map_every == 0:
                    self._map_tick()
                self._exploration_driver()
                if self._pending_result is not None:
                    ok, why = self._pending_result
                    self._pending_result = None
                    self.strategy.on_drive_result(ok, why)
                self.strategy.tick()
                if self.strategy.finished:
                    reason = "finished"
                    break
                v, w = self._control(dt)
                hits = self.sim.collisions
                self.sim.step(dt, v, w)
                if self.sim.collisions > hits:
                    self._log_collision(v, w)
                if self.sim.bumper is not None:
                    self._bumper_tick()
                x, y, yaw = self.sim.pose
                self.trajectory.append((round(self.sim.time, 2), round(x, 3), round(y, 3), round(yaw, 3)))
                if traj_file is not None and tick % 10 == 0:
                    traj_file[1].writerow(self.trajectory[-1])
                tick += 1
                if bar is not None and tick % int(cfg.control_hz) == 0:
                    bar.update(1)
                    bar.set_postfix(placards=len(self.semantic_map), interrupts=self.strategy.n_interrupts,
                                    refresh=False)
        finally:
            if bar is not None:
                bar.close()
            if traj_file is not None:
                traj_file[0].close()
        wall_s = time.perf_counter() - wall0
        self.log(f"run ended ({reason}) at t = {self.sim.time:.1f} s after {wall_s:.0f} s wall; "
                 f"exploration {self.explorer.state.label}: {self.explorer.reason or 'no reason'}")
        return self._finish(wall_s, reason)

    def _camera_tick(self) -> None:
        t0 = time.perf_counter()
        self.frame = self.sim.render()
        t1 = time.perf_counter()
        self.timing["render"] += t1 - t0
        self.n_frames += 1
        self._observe_coverage(active=False)
        detections = self._detect(self.frame)
        self.timing["detect"] += time.perf_counter() - t1
        if detections:
            self._note_detected(detections)
        self.strategy.on_detections(self._port_frame(), detections)

    def _detect(self, frame) -> List[Detection]:
        if isinstance(self.detector, GroundTruthDetector):
            return self.detector.detect_frame(frame)
        return [Detection(tuple(float(v) for v in d.box), float(d.score))
                for d in self.detector.detect(frame.rgb)]

    def _note_detected(self, detections: List[Detection]) -> None:
        """Evaluation only: mark the true placards whose centre lies in a detection's box
        (within 6 m, in front of the camera), for the placard fates."""
        T = np.linalg.inv(self.frame.T_map_camera)
        P = (T[:3, :3] @ self._gt_centres.T).T + T[:3, 3]
        front = (P[:, 2] > 0.1) & (np.linalg.norm(P, axis=1) < 6.0)
        uv = (self.frame.K @ P.T).T
        uv = uv[:, :2] / np.maximum(uv[:, 2:3], 1e-9)
        for d in detections:
            x0, y0, x1, y1 = d.box
            self._gt_detected |= front & (uv[:, 0] >= x0 - 2) & (uv[:, 0] <= x1 + 2) & \
                (uv[:, 1] >= y0 - 2) & (uv[:, 1] <= y1 + 2)

    def _gt_seen(self) -> np.ndarray:
        """Evaluation only: true placards whose wall (a face cell within 2 cells of the
        centre) the camera saw."""
        seen = self.coverage.seen
        h, w = seen.shape
        out = np.zeros(len(self._gt_centres), bool)
        for i, (x, y, _) in enumerate(self._gt_centres):
            r, c = self.world.world_to_cell(x, y)
            out[i] = bool(seen[max(r - 2, 0):min(r + 3, h), max(c - 2, 0):min(c + 3, w)].any())
        return out

    def _observe_coverage(self, active: bool) -> None:
        T = self.frame.T_map_camera
        yaw = math.atan2(T[1, 2], T[0, 2])   # optical z axis in map
        self.coverage.observe(T[0, 3], T[1, 3], yaw, active=active)

    def _map_tick(self) -> None:
        if self.frame is None:
            return
        t0 = time.perf_counter()
        res = self.mapper.insert_depth(self.frame.depth, self.frame.K, self.frame.T_map_camera)
        self._map_changed(res.changed, res.resized)
        self.timing["map"] += time.perf_counter() - t0

    def _bumper_tick(self) -> None:
        """A pressed bumper marks the wall it touched in the map for good, as the mapper
        node does with kobuki_bumper2pc's cloud: a wall beside or below the camera's view
        (or thinner than its ray spacing) is then an obstacle to the planner and the
        explorer as well."""
        pts = self.sim.bumper_points()
        if len(pts) == 0:
            return
        p_map = contact_points(self.sim.T_map_base(), pts)
        self.contacts.add(p_map, robot_xy=self.sim.pose[:2])
        self.n_bumper_hits += 1
        if self.grid is not None:
            self._map_changed(self.contacts.box(self.grid, p_map), False)

    def _map_changed(self, changed, resized: bool) -> None:
        """Bring the projection (with the contacts over it), the costmap and the
        explorer's map up to date after the cells in ``changed`` changed."""
        if self.grid is None or resized or not changed.empty():
            grid = self.contacts.overlay(self.mapper.grid())
            if self.costmap_grid is None or resized:
                self.costmap_grid = _core.inflate(grid, self.inflation)
            else:
                _core.inflate_region(grid, changed, self.costmap_grid, self.inflation)
            cells = grid.to_array()
            if self.grid is None or resized:
                self.explorer.set_map(cells, grid.resolution, grid.origin_x, grid.origin_y)
            else:
                b = changed
                self.explorer.apply_patch(b.x0, b.y0, cells[b.y0:b.y1 + 1, b.x0:b.x1 + 1])
            self.grid = grid
            # the navigator re-reads the costmap when it is a new object
            self.costmap_grid = _core.Grid2D(self.costmap_grid.to_array(), grid.resolution,
                                             grid.origin_x, grid.origin_y)
            self._costmap_view = None
            self.n_map_updates += 1

    def _exploration_driver(self) -> None:
        """What the explorer node does: send the explorer's next frontier goal whenever
        the navigator is free and exploration is not interrupted."""
        if self._nav_owner is not None or self.grid is None:
            return
        if self.explorer.state.label == "interrupted":
            return
        x, y, _ = self.sim.pose
        self.explorer.set_robot(x, y)
        goal = self.explorer.next_goal()
        if goal is None:
            return
        status = self.navigator.set_goal((goal.x, goal.y, goal.yaw), self.sim.pose,
                                         self.costmap_grid, self.sim.time)
        if status.name == "ABORTED":
            self.explorer.on_goal_result(False, self.navigator.reason)
        else:
            self._nav_owner = "explorer"

    def _log_collision(self, v: float, w: float) -> None:
        """Why the robot touched a wall: what its own map held where the true wall is."""
        x, y, yaw = self.sim.pose
        world = self.world
        r = self.sim.robot.radius_m + world.resolution
        rows, cols = np.nonzero(world.grid != 0)
        xs = world.origin[0] + (cols + 0.5) * world.resolution
        ys = world.origin[1] + (rows + 0.5) * world.resolution
        near = (xs - x) ** 2 + (ys - y) ** 2 <= r * r
        known = Counter()
        if self.grid is not None and near.any():
            g = self.grid
            cx = np.floor((xs[near] - g.origin_x) / g.resolution).astype(np.int64)
            cy = np.floor((ys[near] - g.origin_y) / g.resolution).astype(np.int64)
            inside = (cx >= 0) & (cy >= 0) & (cx < g.width) & (cy < g.height)
            vals = np.full(cx.size, -1, np.int64)
            vals[inside] = _core.grid_values(g, cy[inside] * g.width + cx[inside])
            known.update({"unknown": int((vals < 0).sum()), "free": int((vals == 0).sum()),
                          "occupied": int((vals > 0).sum())})
        event = {"t": round(self.sim.time, 1), "x": round(x, 2), "y": round(y, 2), "yaw": round(yaw, 2),
                 "cmd": [round(v, 2), round(w, 2)], "driver": self._nav_owner or "none",
                 "wall_cells_in_robot_map": dict(known)}
        self.collision_events.append(event)
        self.log(f"collision at ({x:.2f}, {y:.2f}), yaw {yaw:.2f}, cmd ({v:.2f}, {w:.2f}), "
                 f"driver {event['driver']}; the true wall cells there are in the robot's map: "
                 + ", ".join(f"{k} {n}" for k, n in sorted(known.items())))

    def _frontier_goal_result(self, ok: bool, why: str = "") -> None:
        """A frontier goal ended: a reached goal whose frontier is still there earns one
        look-around (exploration.look_around), else the explorer gets the result."""
        x, y, _ = self.sim.pose
        self.explorer.set_robot(x, y)
        if self.look.on_goal_result(ok, self.sim.time, why):
            self._nav_owner = "look"

    def _control(self, dt: float):
        if self.sim.time < self._hold_until or self._nav_owner is None:
            return 0.0, 0.0
        if self._nav_owner == "look":
            w = self.look.step(self.sim.time)
            if w is None:
                self._nav_owner = None
                return 0.0, 0.0
            return 0.0, w
        t0 = time.perf_counter()
        cmd = self.navigator.step(self.sim.time, self.sim.pose, self.costmap_grid, self.sim.v, self.sim.omega)
        self.timing["plan_control"] += time.perf_counter() - t0
        if cmd.status.name in ("SUCCEEDED", "ABORTED", "PREEMPTED"):
            owner, self._nav_owner = self._nav_owner, None
            ok = cmd.status.name == "SUCCEEDED"
            if owner == "explorer":
                self._frontier_goal_result(ok, "" if ok else cmd.reason)
            elif owner == "strategy" and cmd.status.name != "PREEMPTED":
                self._pending_result = (ok, cmd.reason)
            return 0.0, 0.0
        return cmd.v, cmd.w

    # ------------------------------------------------------------------ DiscoveryPort
    def now(self) -> float:
        return self.sim.time

    def robot_pose(self):
        return self.sim.pose

    def costmap(self):
        if self._costmap_view is None:
            self._costmap_view = _Costmap(self.costmap_grid)
        return self._costmap_view

    def is_free(self, x: float, y: float) -> bool:
        if self.costmap_grid is None:
            return False
        c = self.costmap_grid.world_to_cell(x, y)
        if c is None:
            return False
        v = int(self.costmap().cells[c[1], c[0]])
        return 0 <= v < self.cfg.free_threshold

    def interrupt_exploration(self, reason: str) -> bool:
        if not self.explorer.interrupt(reason):
            return False
        if self._nav_owner == "explorer":
            self.navigator.cancel()
            self._nav_owner = None
        elif self._nav_owner == "look":
            self._nav_owner = None
            self.look.cancel()
        return True

    def resume_exploration(self) -> bool:
        if not self.explorer.resume():
            return False
        if self._nav_owner is None and self.look.resume(self.sim.time):
            self._nav_owner = "look"      # the start turn an interrupt cut short
        return True

    def exploration_done(self) -> bool:
        return self.explorer.done and self._nav_owner is None

    def drive_to(self, x: float, y: float, yaw: float) -> None:
        if self._nav_owner == "explorer":
            self.navigator.cancel()
        if self._nav_owner == "look":
            self.look.cancel()
        status = self.navigator.set_goal((x, y, yaw), self.sim.pose, self.costmap_grid, self.sim.time)
        if status.name == "ABORTED":
            self._nav_owner = None
            self._pending_result = (False, self.navigator.reason)
        else:
            self._nav_owner = "strategy"

    def cancel_drive(self) -> None:
        if self._nav_owner == "strategy":
            self.navigator.cancel()
            self._nav_owner = None

    def _fresh_frame(self):
        """A frame taken now, standing still (active views count as active coverage)."""
        if self.frame is None or self.frame.stamp < self.sim.time:
            t0 = time.perf_counter()
            self.frame = self.sim.render()
            self.timing["render"] += time.perf_counter() - t0
        self._observe_coverage(active=True)
        return self.frame

    def detect(self) -> List[Detection]:
        return self._detect(self._fresh_frame())

    def scan(self, box=None) -> List[Observation]:
        frame = self._fresh_frame()
        t0 = time.perf_counter()
        found = self.scanner.scan(frame.rgb, frame.depth, frame.K, frame.T_map_camera, box=box)
        self.timing["scan"] += time.perf_counter() - t0
        self._hold_until = self.sim.time + self.cfg.scan_time_s
        return [o.to_observation(stamp=frame.stamp) for o in found
                if o.matches_pattern or self.cfg.register_off_pattern]

    def latest_frame(self) -> Optional[Frame]:
        return None if self.frame is None else self._port_frame()

    def _port_frame(self) -> Frame:
        f = self.frame
        return Frame(stamp=f.stamp, rgb=f.rgb, depth=f.depth, K=f.K, T_map_camera=f.T_map_camera)

    def register(self, observations: List[Observation]) -> None:
        for o in observations:
            before = len(self.semantic_map)
            placard = self.semantic_map.add(o)
            if len(self.semantic_map) > before:
                self.registrations.append(self.sim.time)
                self.log(f"registered {placard.id} '{placard.text}' at "
                         f"({placard.position[0]:.2f}, {placard.position[1]:.2f})")

    def registered_positions(self) -> List[np.ndarray]:
        return [p.position for p in self.semantic_map.placards]

    def log(self, message: str) -> None:
        self.log_lines.append(f"[{self.sim.time:9.1f}] {message}")

    # ------------------------------------------------------------------ results
    def _open_trajectory(self):
        if not self.cfg.out_dir:
            return None
        os.makedirs(self.cfg.out_dir, exist_ok=True)
        path = os.path.join(self.cfg.out_dir, "trajectory.csv")
        f = open(path, "a" if self.cfg.resume and os.path.exists(path) else "w", newline="")
        writer = csv.writer(f)
        if f.tell() == 0:
            writer.writerow(["t", "x", "y", "yaw"])
        else:
            f.write("# resumed\n")
        return f, writer

    def metrics(self, wall_s: float) -> Dict:
        reg = [(p.position, p.text) for p in self.semantic_map.placards]
        gt = [(p.centre, p.text) for p in self.world.placards]
        scores = score_placards(reg, gt)
        m = {"world": self.world.name, "strategy": self.cfg.strategy, "seed": self.cfg.seed,
             "runtime_s": round(self.sim.time, 1), **scores.as_dict(),
             "n_interrupts": self.strategy.n_interrupts, "n_scans": self.strategy.n_scans,
             "collisions": self.sim.collisions, "bumper_hits": self.n_bumper_hits, "wall_s": round(wall_s, 1),
             "rtf": round(self.sim.time / wall_s, 2) if wall_s > 0 else 0.0,
             "coverage_passive": round(self.coverage.passive, 4),
             "coverage_active": round(self.coverage.active, 4),
             "registration_times": [round(t, 1) for t in self.registrations]}
        # the floor the camera saw, of the floor the robot could reach from its start: on
        # the true grid, from the camera's poses (evaluation.coverage), not the robot's map
        from placard_discovery.evaluation.coverage import reachable_floor
        from placard_discovery.evaluation.provenance import model_paths, provenance
        start = self.trajectory[0][1:3] if self.trajectory else self.sim.pose[:2]
        self.reachable = reachable_floor(self.world.grid, self.world.resolution, self.world.origin, start)
        m.update(self.coverage.explored(self.reachable))
        m.update(self.strategy.stats())
        cfg = self.cfg
        m["provenance"] = provenance(model_paths(cfg.detector_weights, cfg.verifier_weights,
                                                 cfg.segmenter_weights, use_detector=cfg.detector == "yolo",
                                                 use_segmenter=self.scanner is not None))
        return m, scores

    def _finish(self, wall_s: float, reason: str) -> Dict:
        m, scores = self.metrics(wall_s)
        m["ended"] = reason
        # why exploration ended (or where it stood): goals, retries, blobs dropped by reason
        m["exploration"] = self.explorer.stats()
        m["collision_events"] = self.collision_events
        fates = placard_fates(scores, [p.centre for p in self.world.placards],
                              self.strategy.attempt_records(), self._gt_detected, self._gt_seen())
        m["placard_fates"] = {k: fates.count(k) for k in FATES if k in fates}
        m["placards"] = [{"text": p.text, "fate": f} for p, f in zip(self.world.placards, fates)]
        m["timing_s"] = {k: round(v, 1) for k, v in self.timing.items()}
        out = self.cfg.out_dir
        if out:
            with open(os.path.join(out, "run.log"), "w") as f:
                f.write("\n".join(self.log_lines) + "\n")
            write_json_atomic(os.path.join(out, "metrics.json"), m)   # last: the trial is complete
            from placard_discovery.evaluation.report import write_run_report
            write_run_report(out, self.world, m, scores,
                             registered=[(p.position, p.text) for p in self.semantic_map.placards],
                             trajectory=np.array([r[1:3] for r in self.trajectory]) if self.trajectory
                             else np.zeros((0, 2)),
                             explored=self.grid_on_world(), unseen=self.coverage.unseen(self.reachable))
        self.sim.close()
        return m

    def grid_on_world(self) -> Optional[np.ndarray]:
        """The mapper's final grid resampled onto the world's grid (for the picture)."""
        if self.grid is None:
            return None
        g = self.grid.to_array()
        h, w = self.world.grid.shape
        rows, cols = np.mgrid[0:h, 0:w]
        xs = self.world.origin[0] + (cols + 0.5) * self.world.resolution
        ys = self.world.origin[1] + (rows + 0.5) * self.world.resolution
        c = np.floor((xs - self.grid.origin_x) / self.grid.resolution).astype(int)
        r = np.floor((ys - self.grid.origin_y) / self.grid.resolution).astype(int)
        ok = (r >= 0) & (c >= 0) & (r < g.shape[0]) & (c < g.shape[1])
        out = np.full((h, w), -1, np.int8)
        out[ok] = g[r[ok], c[ok]]
        return out


class GroundTruthDetector:
    """Boxes of the placards the simulator says are visible (at least ``min_height_px``
    high and ``min_pixels`` unoccluded): an upper bound for the passive detector, to
    measure exploration and scanning apart from detection errors. Simulation only."""

    def __init__(self, sim, min_height_px: float = 8.0, min_pixels: int = 30):
        self.sim = sim
        self.min_height_px = min_height_px
        self.min_pixels = min_pixels

    def detect_frame(self, frame) -> List[Detection]:
        h, w = frame.rgb.shape[:2]
        out = []
        for s in self.sim.visible_signs(frame, min_pixels=self.min_pixels, classes=("placard",)):
            uv = np.asarray(s["corners_px"])
            x0, y0 = np.clip(uv.min(0), 0, [w - 1, h - 1])
            x1, y1 = np.clip(uv.max(0), 0, [w - 1, h - 1])
            if y1 - y0 >= self.min_height_px and x1 > x0:
                out.append(Detection((float(x0), float(y0), float(x1), float(y1)), 1.0))
        return out


def run_trial(config: RunConfig) -> Dict:
    return Trial(config).run()
