"""What a discovery strategy (IFE, WD, FE) needs from the robot, as one small interface.

The strategies are written against :class:`DiscoveryPort` only, so that the same objects
run in both drivers of DESIGN.md:

- the in-process lock-step runner (:mod:`placard_discovery.discovery.runner`), where the
  port calls the explorer, navigator, scanner and semantic map objects directly;
- the ``discovery`` ROS node, where the port is the explorer's ``~interrupt`` /
  ``~resume`` services, the ``move_base`` action, the scanner's ``~scan`` service and the
  ``/placards/observations`` topic.

Events flow the other way: the driver calls the strategy's ``on_detections`` for each
camera frame with its passive detections, ``on_drive_result`` when a drive it asked for
ends, and ``tick`` at the control rate.
"""

from __future__ import annotations

import math
from typing import List, Optional, Protocol, Sequence, Tuple

import numpy as np

from placard_discovery.records import Detection, Frame, Observation


def free_on_costmap(view, x: float, y: float, free_threshold: int) -> bool:
    """Where the robot may stand, for the viewpoints of every strategy and for go-to: a
    known cell of the costmap ``view`` (``cells``, ``resolution``, ``origin``) whose cost is
    below ``free_threshold``; False off the map, on unknown cells and without a costmap."""
    if view is None or not (math.isfinite(x) and math.isfinite(y)):
        return False
    col = int(math.floor((x - view.origin[0]) / view.resolution))
    row = int(math.floor((y - view.origin[1]) / view.resolution))
    h, w = view.cells.shape
    return 0 <= row < h and 0 <= col < w and 0 <= int(view.cells[row, col]) < free_threshold


class DiscoveryPort(Protocol):
    def now(self) -> float:
        """Current time [s]."""

    def robot_pose(self) -> Tuple[float, float, float]:
        """(x, y, yaw) of base_link in map."""

    def is_free(self, x: float, y: float) -> bool:
        """True when the robot may stand at (x, y) on the current costmap."""

    def costmap(self):
        """The current costmap: an object with ``cells`` ((H, W) int8), ``resolution``
        and ``origin`` ((x, y) [m]); None before the first map came."""

    def interrupt_exploration(self, reason: str) -> bool:
        """Pause frontier exploration (its current goal is abandoned)."""

    def resume_exploration(self) -> bool:
        """Go on with frontier exploration."""

    def exploration_done(self) -> bool:
        """True when no reachable frontier remains."""

    def drive_to(self, x: float, y: float, yaw: float) -> None:
        """Start driving to a pose; the driver calls ``on_drive_result`` when it ends."""

    def cancel_drive(self) -> None:
        """Stop the drive this strategy started (no result is reported)."""

    def scan(self, box: Optional[Sequence[float]] = None) -> List[Observation]:
        """Active scan of the latest frame -> observations (pose in map)."""

    def detect(self) -> List[Detection]:
        """Passive detector on the latest frame (used by WD at its waypoints)."""

    def latest_frame(self) -> Optional[Frame]:
        """The latest RGB-D frame."""

    def register(self, observations: List[Observation]) -> None:
        """Put observations into the semantic map."""

    def registered_positions(self) -> List[np.ndarray]:
        """Positions of the placards registered so far (map [m])."""

    def log(self, message: str) -> None:
        """An info line for the run's log."""


class Strategy:
    """What IFE, WD and FE share: the port, the state name ("done" when finished) and
    the counters the metrics report."""

    name = ""

    def __init__(self, port: DiscoveryPort):
        self.port = port
        self.state = "exploring"
        self.n_interrupts = 0
        self.n_scans = 0
        self.scan_times: List[float] = []   # [s] at each active scan

    @property
    def finished(self) -> bool:
        return self.state == "done"

    def stats(self) -> dict:
        """Strategy-specific counters (JSON scalars) the runner merges into metrics.json,
        e.g. WD's waypoints planned and reached; none here."""
        return {}

    def attempt_records(self) -> List[dict]:
        """The placards the strategy went for, as dicts with ``position`` (map x, y),
        ``count`` (drives), ``searches`` (viewpoint searches that found none), ``scanned``,
        ``registered``: for the evaluation's placard fates. None here."""
        return []

    # the fate of a missed placard no attempt went for (None: what the camera and the
    # passive detector did; see evaluation.metrics.placard_fates)
    unattempted_fate: Optional[str] = None

    def scan_and_register(self) -> List[Observation]:
        """An active scan of the current view; its observations go to the semantic map."""
        observations = self.port.scan()
        self.n_scans += 1
        self.scan_times.append(self.port.now())
        if observations:
            self.port.register(observations)
        return observations
