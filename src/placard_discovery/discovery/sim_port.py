"""The strategies' :class:`~placard_discovery.discovery.port.DiscoveryPort` in the
in-process runner: the twin of :mod:`placard_discovery.ros.discovery_port`.

Where the ROS port calls the explorer's services, the ``move_base`` action and the
scanner's service, this one calls the same core objects directly: the exploration driver
(:mod:`placard_discovery.exploration.driver`, which also knows who holds the base), the
navigator, the scanner and the semantic map. A strategy's drive result is kept for the
next tick (:meth:`SimDiscoveryPort.deliver`), as the ROS port hands actionlib's results to
its loop.
"""

from __future__ import annotations

import time
from typing import Callable, Dict, List, Optional, Tuple

import numpy as np

from placard_discovery.discovery.port import free_on_costmap
from placard_discovery.discovery.semantic_map import SemanticMap
from placard_discovery.exploration.driver import ExplorationDriver, Owner
from placard_discovery.records import Detection, Frame, Observation


def frame_detector(kind: str, sim, weights=None, threads: int = 1, threshold=None, verifier="default"):
    """frame -> passive detections: the trained detector ("yolo") or the simulator's
    ground-truth boxes ("oracle")."""
    if kind == "oracle":
        from placard_discovery.sim.ground_truth_detector import GroundTruthDetector
        return GroundTruthDetector(sim).detect_frame
    if kind != "yolo":
        raise ValueError(f"detector must be 'yolo' or 'oracle', got {kind!r}")
    from placard_discovery.perception.detector import Detector
    net = Detector.load(weights, threads=threads, score_threshold=threshold, verifier=verifier)
    return lambda frame: net.detect(frame.rgb)


class LocalizedRobot:
    """The simulated robot as the stack knows it: the simulator's clock and wheel speeds,
    and the pose of ``localizer`` (:mod:`placard_discovery.localization`), never the
    simulator's true pose (with ``ground_truth`` localization the two are the same)."""

    def __init__(self, sim, localizer):
        self.sim, self.localizer = sim, localizer
        self.update()

    def update(self, frame=None) -> None:
        """After a simulator step (and with the frame taken then, if any)."""
        self.localizer.update(self.sim.time, self.sim.T_odom_base(), frame)

    @property
    def time(self) -> float:
        return self.sim.time

    @property
    def v(self) -> float:
        return self.sim.v

    @property
    def omega(self) -> float:
        return self.sim.omega

    @property
    def pose(self):
        return self.localizer.pose

    def T_map_base(self) -> np.ndarray:
        return self.localizer.T_map_base()

    def anchor(self):
        """What is placed on the estimate now is placed relative to this (None: it never
        moves; :meth:`placard_discovery.localization.Localizer.anchor`)."""
        return self.localizer.anchor()

    def landmark(self, obs: Observation):
        """A placard read: a SLAM may close a loop on its text (what it did, or None)."""
        return self.localizer.landmark(obs.text, obs.position, obs.normal, obs.anchor)

    def localize(self, frame: Frame) -> Frame:
        """``frame`` (the simulator's, at the true pose) with its camera pose where the
        robot believes it is; the true one stays in ``T_map_camera_true``."""
        if frame.T_map_camera_true is None:
            frame.T_map_camera_true = frame.T_map_camera
        frame.T_map_camera = self.T_map_base() @ self.sim.T_base_optical()
        return frame


class CostmapView:
    """The costmap as the strategies see it (cells, resolution, origin)."""

    def __init__(self, grid):
        self.grid = grid
        self.cells = grid.to_array()
        self.resolution = grid.resolution
        self.origin = (grid.origin_x, grid.origin_y)


class NavigatorBase:
    """The navigator as the exploration driver's base (move_base in the ROS graph);
    ``sim``: the robot (``pose``, ``time``, ``v``, ``omega``); ``costmap()``: the costmap
    it plans on now; ``grid()``: the map that costmap was inflated from (or None)."""

    def __init__(self, navigator, sim, costmap: Callable[[], object],
                 grid: Callable[[], object] = lambda: None):
        self.navigator, self.sim, self.costmap, self.grid = navigator, sim, costmap, grid

    def drive(self, x: float, y: float, yaw: float) -> Optional[str]:
        """Start a drive to (x, y, yaw); None when it started, else why it was refused."""
        status = self.navigator.set_goal((x, y, yaw), self.sim.pose, self.costmap(), self.sim.time,
                                         grid=self.grid())
        return self.navigator.reason if status.name == "ABORTED" else None

    def send_goal(self, goal) -> Optional[str]:
        return self.drive(goal.x, goal.y, goal.yaw)

    def cancel_goal(self) -> None:
        self.navigator.cancel()

    def control(self, driver: ExplorationDriver) -> Tuple[float, float, Optional[str]]:
        """(v, w, ended) for this control tick from whoever holds the robot: the
        look-around's turn, or the navigator's command for the explorer's or the strategy's
        drive. A drive the navigator ends this tick stops the robot and ``ended`` names its
        status (SUCCEEDED, ABORTED, PREEMPTED; the reason is ``navigator.reason``); an
        explorer goal's result goes to the driver here, a strategy's is the caller's."""
        owner = driver.owner
        if owner == Owner.NONE:
            return 0.0, 0.0, None
        if owner == Owner.LOOK:
            w = driver.turn_rate(self.sim.time)
            return 0.0, (0.0 if w is None else w), None
        sim = self.sim
        cmd = self.navigator.step(sim.time, sim.pose, self.costmap(), sim.v, sim.omega, grid=self.grid())
        status = cmd.status.name
        if status not in ("SUCCEEDED", "ABORTED", "PREEMPTED"):
            return cmd.v, cmd.w, None
        if owner == Owner.EXPLORER:
            ok = status == "SUCCEEDED"
            driver.on_goal_result(ok, sim.time, "" if ok else cmd.reason)
        return 0.0, 0.0, status


class SimDiscoveryPort:
    """``sim``: the robot (:class:`LocalizedRobot`); ``render()``: a frame taken now (the
    latest one is :attr:`frame`); ``on_view(frame, active)``: each view, for the
    evaluation's coverage; ``detect(frame)``: the passive detector; ``timing``: seconds
    spent, by part (``scan`` added here)."""

    def __init__(self, sim, base: NavigatorBase, driver: ExplorationDriver, semantic_map: SemanticMap,
                 render: Callable[[], object], detect: Callable[[object], List[Detection]],
                 on_view: Callable[[object, bool], None] = lambda _frame, _active: None,
                 scanner=None, free_threshold: int = 60, scan_time_s: float = 2.0,
                 register_off_pattern: bool = False, log: Callable[[str], None] = print,
                 timing: Optional[Dict[str, float]] = None):
        self.sim = sim
        self.base = base                 # the navigator, shared with the exploration driver
        self.driver = driver
        self.semantic_map = semantic_map
        self.render = render
        self.on_view = on_view
        self._detect = detect
        self.scanner = scanner
        self.free_threshold = free_threshold
        self.scan_time_s = scan_time_s
        self.register_off_pattern = register_off_pattern
        self.log = log
        self.timing = timing if timing is not None else {}
        self.strategy = None
        self.frame = None                # the latest simulator frame
        self.costmap_grid = None         # the navigator's costmap (_core.Grid2D)
        self.map_grid = None             # the map it was inflated from (_core.Grid2D)
        self.hold_until_s = -1.0         # the robot stands still until then (scans) [s]
        self.registrations: List[float] = []   # simulated time of each new placard
        self._view: Optional[CostmapView] = None
        self._result = None              # a strategy drive's result, for the next tick

    def attach(self, strategy) -> None:
        self.strategy = strategy

    def set_costmap(self, costmap, grid=None) -> None:
        """The new costmap, and the map it was inflated from."""
        self.costmap_grid = costmap
        self.map_grid = grid
        self._view = None

    def drive_ended(self, status: str, reason: str) -> None:
        """The navigator ended the strategy's drive (``status``: its terminal name)."""
        self.driver.release()
        if status != "PREEMPTED":
            self._result = (status == "SUCCEEDED", reason)

    def deliver(self) -> None:
        """Hand a drive result kept since the last tick to the strategy."""
        if self._result is not None:
            (ok, why), self._result = self._result, None
            self.strategy.on_drive_result(ok, why)

    # ------------------------------------------------------------------ DiscoveryPort
    def now(self) -> float:
        return self.sim.time

    def robot_pose(self):
        return self.sim.pose

    def costmap(self):
        """The costmap's view, or None before the first map (as the ROS port)."""
        if self.costmap_grid is None:
            return None
        if self._view is None:
            self._view = CostmapView(self.costmap_grid)
        return self._view

    def is_free(self, x: float, y: float) -> bool:
        return free_on_costmap(self.costmap(), x, y, self.free_threshold)

    def interrupt_exploration(self, reason: str) -> bool:
        return self.driver.interrupt(reason)

    def resume_exploration(self) -> bool:
        return self.driver.resume(self.sim.time)

    def exploration_done(self) -> bool:
        return self.driver.done

    def drive_to(self, x: float, y: float, yaw: float) -> None:
        self.driver.take()
        refused = self.base.drive(x, y, yaw)
        if refused is not None:
            self.driver.release()
            self._result = (False, refused)

    def cancel_drive(self) -> None:
        if self.driver.owner == Owner.STRATEGY:
            self.base.cancel_goal()
            self.driver.release()

    def _fresh_frame(self):
        """A frame taken now, standing still (an active view)."""
        if self.frame is None or self.frame.stamp < self.sim.time:
            self.frame = self.render()
        self.on_view(self.frame, True)
        return self.frame

    def detect(self) -> List[Detection]:
        return self._detect(self._fresh_frame())

    def scan(self, box=None) -> List[Observation]:
        frame = self._fresh_frame()
        t0 = time.perf_counter()
        found = self.scanner.scan(frame.rgb, frame.depth, frame.K, frame.T_map_camera, box=box)
        self.timing["scan"] = self.timing.get("scan", 0.0) + time.perf_counter() - t0
        for _, why in self.scanner.rejected:
            self.log(f"scan: a quadrilateral rejected: {why}")
        self.hold_until_s = self.sim.time + self.scan_time_s
        out = [o.to_observation(stamp=frame.stamp) for o in found
               if o.matches_pattern or self.register_off_pattern]
        anchor = self.sim.anchor()     # the frame sits on the estimate now: on this anchor
        for o in out:
            o.anchor = anchor
        return out

    def latest_frame(self) -> Optional[Frame]:
        f = self.frame
        return None if f is None else f.without_ground_truth()

    def register(self, observations: List[Observation]) -> None:
        for o in observations:
            did = self.sim.landmark(o)
            if did is not None:
                self.log(f"localization: {did}")
            before = len(self.semantic_map)
            placard = self.semantic_map.add(o)
            if len(self.semantic_map) > before:
                self.registrations.append(self.sim.time)
                self.log(f"registered {placard.id} '{placard.text}' at "
                         f"({placard.position[0]:.2f}, {placard.position[1]:.2f})")

    def registered_positions(self) -> List[np.ndarray]:
        return [p.position for p in self.semantic_map.placards]
