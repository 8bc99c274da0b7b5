"""Where the robot is: a localizer turns the wheel odometry (odom -> base_link) and,
for SLAM, the camera's frames into map -> odom (REP 105), and so the pose in map that the
mapper, the explorer, the navigator and the strategies use.

* ``ground_truth`` (:mod:`.ground_truth`): the simulator's true pose, as the navigation
  stack's ``fake_localization`` gives it: the reference row, never a robot's;
* ``odometry`` (:mod:`.odometry`): map -> odom fixed at the start, so the pose is the wheel
  odometry's and drifts with it: the baseline;
* ``slam`` (:mod:`.slam`): a keyframe pose graph of the depth camera's clouds (small_gicp)
  and the odometry (GTSAM's iSAM2).

Both drivers (the lock-step runner and the ROS graph's sim node) use the same objects:
``update(stamp, T_odom_base, frame)`` after each step, then ``T_map_odom``,
``T_map_base()`` and ``pose``.

What is placed in map on the localizer's estimate (a depth frame in the OctoMap, a
placard's observation, a bumper contact) keeps its **anchor**: the SLAM's latest keyframe
and that keyframe's pose then (:meth:`Localizer.anchor`). When the pose graph later moves
the keyframe (a loop closure), :meth:`Localizer.correction` is the map-frame transform that
takes the thing to where it now belongs. Ground truth and odometry have no anchors: nothing
they say later moves what was placed.
"""

from __future__ import annotations

from typing import Callable, List, Optional, Sequence, Tuple

import numpy as np

from placard_discovery.geometry import planar_matrix, planar_pose

LOCALIZATIONS = ("ground_truth", "odometry", "slam")

Pose2 = Tuple[float, float, float]
Anchor = Tuple[int, Pose2]     # (keyframe, its (x, y, yaw) in map when the thing was placed)


class Anchors:
    """Anchors and the correction of what was placed on one (module doc)."""

    def anchor(self) -> Optional[Anchor]:
        """What is placed in map now is placed relative to this (module doc); None when
        nothing this localizer says later moves it."""
        return None

    def anchor_pose(self, key: int) -> Optional[Pose2]:
        """Where anchor ``key`` is now; None when this localizer has no such anchor."""
        return None

    def correction(self, anchor: Optional[Anchor]) -> Optional[np.ndarray]:
        """The map-frame transform (4x4) that takes what was placed relative to ``anchor``
        to where it belongs now; None without an anchor or when the anchor has not moved."""
        if anchor is None:
            return None
        now = self.anchor_pose(anchor[0])
        if now is None or tuple(now) == tuple(anchor[1]):
            return None
        return planar_matrix(now) @ np.linalg.inv(planar_matrix(anchor[1]))


class KeyframeAnchors(Anchors):
    """The anchors of a SLAM in another process: its keyframes as it last published them
    (the slam node's ``keyframes``, nav_msgs/Path: keyframe i is the i-th pose, stamped
    with its frame's time). What a node placed from a frame stamped t sits on the latest
    keyframe stamped before t, the one map -> odom came from then."""

    def __init__(self):
        self.stamps = np.zeros(0)
        self.poses: List[Pose2] = []

    def set(self, stamps: Sequence[float], poses: Sequence[Pose2]) -> bool:
        """The keyframes now (stamps increasing). True when they are another SLAM's (fewer
        than before, or another first keyframe: the slam node started again): the old
        anchors then mean nothing, and what sits on them must be let go."""
        if len(stamps) != len(poses):
            raise ValueError("keyframes: as many stamps as poses")
        stamps = np.asarray(stamps, float)
        restarted = len(stamps) < len(self.stamps) or (
            len(stamps) > 0 and len(self.stamps) > 0 and stamps[0] != self.stamps[0])
        self.stamps = stamps
        self.poses = [tuple(float(v) for v in p) for p in poses]
        return bool(restarted)

    def anchor(self) -> Optional[Anchor]:
        return (len(self.poses) - 1, self.poses[-1]) if self.poses else None

    def anchor_at(self, stamp: float) -> Optional[Anchor]:
        """The anchor of what was placed from a frame stamped ``stamp`` [s]; None before
        the first keyframe."""
        i = int(np.searchsorted(self.stamps, stamp, side="left")) - 1
        return (i, self.poses[i]) if i >= 0 else None

    def anchor_pose(self, key: int) -> Optional[Pose2]:
        return self.poses[key] if 0 <= key < len(self.poses) else None


class Localizer(Anchors):
    """The common part: the latest odom -> base and map -> odom."""

    name = ""

    def __init__(self):
        self.T_map_odom = np.eye(4)
        self.T_odom_base = np.eye(4)

    def update(self, stamp: float, T_odom_base: np.ndarray, frame=None) -> None:
        """The odometry's base_link at ``stamp`` (and the frame taken then, if any)."""
        self.T_odom_base = np.asarray(T_odom_base, float)

    def T_map_base(self) -> np.ndarray:
        return self.T_map_odom @ self.T_odom_base

    @property
    def pose(self) -> Pose2:
        """The robot's (x, y, yaw) in map as this localizer has it."""
        return planar_pose(self.T_map_base())

    def landmark(self, name: str, position, normal, anchor: Optional[Anchor]) -> Optional[str]:
        """A named landmark (a placard's text) seen at ``position`` facing ``normal`` (map,
        placed on ``anchor``): a SLAM may close a loop on a name seen before. Returns what
        it did, for the log (None: nothing)."""
        return None


def make_localizer(name: str, truth: Optional[Callable[[], Tuple[float, float, float]]] = None,
                   T_base_camera: Optional[np.ndarray] = None) -> Localizer:
    """The localizer called ``name`` (:data:`LOCALIZATIONS`); ``truth()``: the true pose,
    for ``ground_truth`` only; ``T_base_camera``: the depth camera in base_link, for
    ``slam``."""
    if name == "ground_truth":
        from placard_discovery.localization.ground_truth import GroundTruthLocalizer
        if truth is None:
            raise ValueError("ground_truth localization needs the simulator's true pose")
        return GroundTruthLocalizer(truth)
    if name == "odometry":
        from placard_discovery.localization.odometry import OdometryLocalizer
        return OdometryLocalizer()
    if name == "slam":
        from placard_discovery.localization.slam import Slam
        if T_base_camera is None:
            raise ValueError("slam localization needs the camera's pose on the base")
        return Slam(T_base_camera)
    raise ValueError(f"localization must be one of {', '.join(LOCALIZATIONS)}, got {name!r}")
