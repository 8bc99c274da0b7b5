"""The in-process, lock-step runner: one discovery trial on one simulated clock.

It wires simulator -> mapper -> explorer -> navigator -> detector -> scanner -> strategy
-> semantic map with the same core objects the ROS nodes use, and steps them at fixed
rates of simulated time (defaults: control 10 Hz, camera 5 Hz, map 2 Hz). Nothing
depends on wall-clock time, so a trial is deterministic for its seed, and it runs as fast
as the CPU allows.

Per control tick:

1. camera due: render an RGB-D frame, run the passive detector and hand its detections
   to the strategy;
2. map due: insert the latest depth frame into the OctoMap, re-project the changed box,
   re-inflate the costmap there, and give the explorer the changed cells; when the SLAM's
   pose graph has moved the keyframes the map was built on, rebuild the map from them
   and move the registered placards with them
   (:mod:`placard_discovery.mapping.keyframe_rebuild`);
3. the exploration driver (:mod:`placard_discovery.exploration.driver`, as in the explorer
   node) sends the next frontier goal when nobody holds the navigator;
4. the strategy's drive result and tick (through :class:`~placard_discovery.discovery.
   sim_port.SimDiscoveryPort`, the twin of the ROS node's port); the navigator's step or
   a look-around's turn -> (v, w) -> the simulator's step.

An active scan holds the robot still for ``scan_time_s`` of simulated time (a real robot
waits for a sharp frame and the scanner's compute). The trial ends when the strategy is
finished or at ``time_limit_s``. What needs the true world (coverage, placard fates,
collisions, the files) is :class:`~placard_discovery.evaluation.trial_record.TrialRecord`.
"""

from __future__ import annotations

import copy
import os
import time
from typing import Dict, Optional

from placard_discovery import _core
from placard_discovery.discovery.semantic_map import SemanticMap
from placard_discovery.discovery.run_config import STRATEGIES, RunConfig
from placard_discovery.discovery.sim_port import LocalizedRobot, NavigatorBase, SimDiscoveryPort, frame_detector
from placard_discovery.exploration.driver import ExplorationDriver, Owner
from placard_discovery.exploration.look_around import LookAround
from placard_discovery.localization import make_localizer
from placard_discovery.mapping.keyframe_rebuild import KeyframeRebuild
from placard_discovery.mapping.map_files import save_map
from placard_discovery.mapping.projection import ProjectedMap
from placard_discovery.perception.rectify import Rectifier
from placard_discovery.sim.camera_model import camera_for, describe
from placard_discovery.sim.wheel_odometry import OdometryNoise


class Trial:
    """One trial; ``run()`` returns the metrics dict (also written to out_dir)."""

    def __init__(self, config: RunConfig):
        from placard_discovery.evaluation.trial_record import TrialRecord
        from placard_discovery.exploration.explorer import Explorer
        from placard_discovery.navigation.navigator import Navigator
        from placard_discovery.sim.simulator import Simulator
        from placard_discovery.world.io import load_world
        from placard_discovery.world.placement import trial_start

        if config.strategy not in STRATEGIES:
            raise ValueError(f"strategy must be one of {sorted(STRATEGIES)}, got {config.strategy!r}")
        self.cfg = config
        self.world = load_world(config.world)
        out = config.out_dir        # a bad semantic map file fails before the slow set-up
        self.semantic_map = SemanticMap.open(os.path.join(out, "semantic_map.yaml") if out else None,
                                             resume=config.resume, floor=config.floor)
        self.sim = Simulator(self.world, seed=config.seed,
                             start=trial_start(self.world, config.seed, config.random_start),
                             camera_model=camera_for(config.camera, config.seed),
                             odometry_noise=OdometryNoise.named(config.odometry, config.seed))
        # the robot as the stack knows it: the simulator's clock and wheels, the localizer's pose
        self.robot = LocalizedRobot(self.sim, make_localizer(config.localization, lambda: self.sim.pose,
                                                             self.sim.T_base_optical()))
        self.rectifier = Rectifier()   # what image_proc's rectify does for the ROS graph
        self.record = TrialRecord(self.world, self.sim, out, resume=config.resume)
        self.log = self.record.log
        self.map = ProjectedMap()
        # after a loop closure (keeps nothing without a SLAM's anchors); None: never
        self.rebuild = KeyframeRebuild(self.map) if config.map_rebuild else None
        self.inflation = _core.InflationParams(
            inscribed_radius=config.inscribed_radius_m, inflation_radius=config.inflation_radius_m,
            cost_scaling_factor=config.cost_scaling_factor)
        self.explorer = Explorer(copy.deepcopy(config.explorer))
        self.explorer.on_event = self.log
        self.navigator = Navigator()
        self.detect = frame_detector(config.detector, self.sim, config.detector_weights, config.torch_threads,
                                     config.detector_threshold, config.verifier_weights)
        self.scanner = None  # FE never scans
        if config.strategy != "fe":
            from placard_discovery.perception.scanner import Scanner
            from placard_discovery.perception.segmenter import Segmenter
            self.scanner = Scanner(segmenter=Segmenter(config.segmenter_weights,
                                                       threads=config.torch_threads))
        # a camera sees ahead only: the start turn is owed, and done when exploration starts
        look = LookAround(self.explorer, rate_rad_s=config.look_around_rad_s, start_turn=True)
        base = NavigatorBase(self.navigator, self.robot, lambda: self.port.costmap_grid,
                             lambda: self.port.map_grid)
        self.driver = ExplorationDriver(self.explorer, base, look,
                                        replan_on_cleared_goal=config.replan_on_cleared_goal)
        self.timing = {"render": 0.0, "localize": 0.0, "detect": 0.0, "map": 0.0, "plan_control": 0.0,
                       "scan": 0.0}
        self.port = SimDiscoveryPort(self.robot, base, self.driver, self.semantic_map,
                                     render=self._render, detect=self.detect, on_view=self.record.view,
                                     scanner=self.scanner, free_threshold=config.free_threshold,
                                     scan_time_s=config.scan_time_s,
                                     register_off_pattern=config.register_off_pattern,
                                     log=self.log, timing=self.timing)
        params = {"ife": config.ife, "wd": config.wd}.get(config.strategy)
        self.strategy = STRATEGIES[config.strategy](self.port, params)
        self.port.attach(self.strategy)
        self.grid: Optional[_core.Grid2D] = None      # the mapper's projection
        self.n_frames = self.n_map_updates = self.n_bumper_hits = 0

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
        self.driver.start(self.sim.time)   # the start turn, before the first frontier goal
        wall0 = time.perf_counter()
        tick = 0
        reason = "time limit"
        try:
            while self.sim.time < limit:
                if tick % cam_every == 0:
                    self._camera_tick()
                if tick % map_every == 0:
                    self._map_tick()
                if self.grid is not None:
                    self.driver.step(self.sim.time, self.robot.pose[:2])
                self.port.deliver()
                self.strategy.tick()
                if self.strategy.finished:
                    reason = "finished"
                    break
                v, w = self._control()
                hits = self.sim.collisions
                self.sim.step(dt, v, w)
                self.robot.update()
                if self.sim.collisions > hits:
                    self.record.collision(v, w, self.grid, self.driver.owner.value,
                                          path=self.navigator.controller.path)
                if self.sim.bumper is not None:
                    self._bumper_tick()
                self.record.pose(tick, self.robot.pose)
                tick += 1
                if bar is not None and tick % int(cfg.control_hz) == 0:
                    bar.update(1)
                    bar.set_postfix(placards=len(self.semantic_map), interrupts=self.strategy.n_interrupts,
                                    refresh=False)
        finally:
            if bar is not None:
                bar.close()
        wall_s = time.perf_counter() - wall0
        self.log(f"run ended ({reason}) at t = {self.sim.time:.1f} s after {wall_s:.0f} s wall; "
                 f"exploration {self.explorer.state.label}: {self.explorer.reason or 'no reason'}")
        return self._finish(wall_s, reason)

    def _render(self):
        t0 = time.perf_counter()
        frame = self.robot.localize(self.rectifier.frame(self.sim.render()))   # rectified, at the estimate
        self.timing["render"] += time.perf_counter() - t0
        return frame

    def _camera_tick(self) -> None:
        self.port.frame = frame = self._render()
        t1 = time.perf_counter()
        self.robot.update(frame)       # a SLAM takes the frame, and may move the estimate
        self.robot.localize(frame)
        self.timing["localize"] += time.perf_counter() - t1
        t1 = time.perf_counter()
        self.n_frames += 1
        self.record.view(frame, active=False)
        detections = self.detect(frame)
        self.timing["detect"] += time.perf_counter() - t1
        self.record.detections(frame, detections)
        self.strategy.on_detections(self.port.latest_frame(), detections)

    def _map_tick(self) -> None:
        if self.port.frame is None:
            return
        t0 = time.perf_counter()
        f = self.port.frame
        res = self.map.insert_depth(f.depth, f.K, f.T_map_camera)
        self._map_changed(res.changed, res.resized)
        if self.rebuild is not None:
            self.rebuild.inserted(self.robot.anchor(), f.depth, f.K, f.T_map_camera)
            self._rebuild_if_due()
        self.timing["map"] += time.perf_counter() - t0

    def _rebuild_if_due(self) -> None:
        """The map rebuilt and the placards moved when the pose graph moved their keyframes."""
        why = self.rebuild.due(self.robot.localizer, self.sim.time)
        if why is not None:
            n = self.rebuild.rebuild(self.robot.localizer, self.sim.time)
            moved = self.semantic_map.relocate(self.robot.localizer)
            self.log(f"map rebuilt from {n} frames ({why}); registered placards moved by up to "
                     f"{moved:.2f} m")
            self._map_changed(None, True)

    def _bumper_tick(self) -> None:
        """A pressed bumper marks the wall it touched in the map for good, as the mapper
        node does with kobuki_bumper2pc's cloud: a wall beside or below the camera's view
        (or thinner than its ray spacing) is then an obstacle to the planner and the
        explorer as well."""
        pts = self.sim.bumper_points()
        if len(pts) == 0:
            return
        self.n_bumper_hits += 1
        _, box = self.map.add_contacts(self.robot.T_map_base(), pts)
        if self.rebuild is not None:
            self.rebuild.contact(self.robot.anchor(), self.robot.T_map_base(), pts)
        if box is not None and self.grid is not None:
            self._map_changed(box, False)

    def _map_changed(self, changed, resized: bool) -> None:
        """Bring the projection (with the contacts over it), the costmap and the
        explorer's map up to date after the cells in ``changed`` changed (``resized``:
        all of them, on a grid that may have moved)."""
        if self.grid is not None and not resized and changed.empty():
            return
        grid = self.map.grid()
        costmap = self.port.costmap_grid
        if costmap is None or resized:
            costmap = _core.inflate(grid, self.inflation)
        else:
            _core.inflate_region(grid, changed, costmap, self.inflation)
        cells = grid.to_array()
        if self.grid is None or resized:
            self.explorer.set_map(cells, grid.resolution, grid.origin_x, grid.origin_y)
        else:
            b = changed
            self.explorer.apply_patch(b.x0, b.y0, cells[b.y0:b.y1 + 1, b.x0:b.x1 + 1])
        self.grid = grid
        # the navigator re-reads the costmap when it is a new object
        self.port.set_costmap(_core.Grid2D(costmap.to_array(), grid.resolution, grid.origin_x, grid.origin_y),
                              grid)
        self.n_map_updates += 1

    def _control(self):
        """(v, w) for this tick from whoever holds the robot; ends their goal when the
        navigator does."""
        if self.sim.time < self.port.hold_until_s:
            return 0.0, 0.0
        owner = self.driver.owner
        t0 = time.perf_counter()
        v, w, ended = self.port.base.control(self.driver)
        self.timing["plan_control"] += time.perf_counter() - t0
        if ended is not None and owner == Owner.STRATEGY:
            self.port.drive_ended(ended, self.navigator.reason)
        return v, w

    # ------------------------------------------------------------------ results
    def _finish(self, wall_s: float, reason: str) -> Dict:
        from placard_discovery.evaluation.provenance import model_paths
        cfg, t = self.cfg, self.sim.time
        m = {"world": self.world.name, "strategy": cfg.strategy, "seed": cfg.seed, "runtime_s": round(t, 1),
             "n_interrupts": self.strategy.n_interrupts, "n_scans": self.strategy.n_scans,
             "collisions": self.sim.collisions, "bumper_hits": self.n_bumper_hits, "wall_s": round(wall_s, 1),
             "rtf": round(t / wall_s, 2) if wall_s > 0 else 0.0,
             "registration_times": [round(r, 1) for r in self.port.registrations],
             "ended": reason, "timing_s": {k: round(v, 1) for k, v in self.timing.items()},
             "camera": describe(self.sim.camera_model), "localization": cfg.localization,
             "map_rebuild": self.rebuild.stats() if self.rebuild is not None else None,
             "slam": dict(getattr(self.robot.localizer, "stats", {})) or None,
             "odometry": dict(self.sim.odometry.noise.as_dict(), slips=self.sim.odometry.n_slips),
             "navigation": {"trail_plans": self.navigator.trail_plans,
                            "trail_points": len(self.navigator.trail)}}
        models = model_paths(cfg.detector_weights, cfg.verifier_weights, cfg.segmenter_weights,
                             use_detector=cfg.detector == "yolo", use_segmenter=self.scanner is not None)
        m = self.record.finish(m, [(p.position, p.text) for p in self.semantic_map.placards],
                               self.strategy, self.explorer.stats(), grid=self.grid, models=models)
        if cfg.out_dir and self.grid is not None:
            # the robot's map as map_saver writes it: what `placard-discovery goto` plans on
            save_map(self.map.grid(), os.path.join(cfg.out_dir, "occupancy"))
        self.sim.close()
        return m


def run_trial(config: RunConfig) -> Dict:
    return Trial(config).run()
