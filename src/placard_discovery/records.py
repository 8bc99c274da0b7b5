"""The records every part passes around, one class each: an RGB-D :class:`Frame`, a passive
:class:`Detection` (a placard's box in a frame) and an :class:`Observation` (one reading of
one placard from one view, what the semantic map fuses).

The simulator's frames, the ROS port's frames, the detector's output, the oracle's boxes and
the strategies' input are these same classes; nothing here depends on ROS, torch or MuJoCo.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Dict, Optional, Sequence, Tuple

import numpy as np


@dataclass
class Frame:
    """One synchronized RGB-D frame of the camera's optical frame (REP 103: z forward, x
    right, y down)."""

    stamp: float                      # [s]
    rgb: Optional[np.ndarray]         # (H, W, 3) uint8, rgb8 (None where only depth is at hand)
    depth: np.ndarray                 # (H, W) float32 [m] along the optical axis, NaN invalid (REP 118)
    K: np.ndarray                     # (3, 3) intrinsics
    T_map_camera: np.ndarray          # (4, 4) pose of the optical frame in map
    pose: Optional[Tuple[float, float, float]] = None   # robot (x, y, yaw) in map at the stamp
    mask: Optional[np.ndarray] = None                   # simulator: (H, W) int32 instance ids
    labels: Optional[Dict[int, dict]] = None            # simulator: id -> {"class", "id", "text"}
    depth_true: Optional[np.ndarray] = field(default=None, repr=False)  # simulator: noise-free
    D: Optional[np.ndarray] = None    # plumb_bob distortion of rgb (camera_info.D); None: rectified
    # simulator: the true pose of the optical frame where T_map_camera is the robot's estimate
    # (records.true_camera reads it)
    T_map_camera_true: Optional[np.ndarray] = field(default=None, repr=False)

    @property
    def width(self) -> int:
        return int(self.depth.shape[1])

    @property
    def height(self) -> int:
        return int(self.depth.shape[0])

    def without_ground_truth(self) -> "Frame":
        """The frame as a robot's camera gives it (what the strategies read): the
        simulator's pose, mask, labels and noise-free depth left out."""
        return Frame(stamp=self.stamp, rgb=self.rgb, depth=self.depth, K=self.K,
                     T_map_camera=self.T_map_camera, D=self.D)



def true_camera(frame) -> np.ndarray:
    """Where a frame's camera truly was, for the ground truth and the evaluation: its
    ``T_map_camera_true`` where the stack's ``T_map_camera`` is an estimate; a frame
    without one (ground-truth localization, the evaluator node's views) is taken at its
    word."""
    T = getattr(frame, "T_map_camera_true", None)
    return frame.T_map_camera if T is None else T

@dataclass
class Detection:
    """One detected placard: its box in the image's pixels (x right, y down) and a score."""

    x_min: float
    y_min: float
    x_max: float
    y_max: float
    score: float

    @classmethod
    def from_box(cls, box: Sequence[float], score: float) -> "Detection":
        x0, y0, x1, y1 = (float(v) for v in box)
        return cls(x0, y0, x1, y1, float(score))

    @property
    def box(self) -> Tuple[float, float, float, float]:
        return (self.x_min, self.y_min, self.x_max, self.y_max)

    @property
    def height(self) -> float:
        return self.y_max - self.y_min


@dataclass
class Observation:
    """One reading of one placard from one view."""

    text: str
    confidence: float            # text confidence in [0, 1]
    position: np.ndarray         # placard centre in map [m], shape (3,)
    normal: np.ndarray           # unit normal out of the wall, shape (3,)
    stamp: float = 0.0           # [s]
    reprojection_error_px: float = 0.0
    # what the position was placed relative to (a SLAM keyframe and its pose then:
    # placard_discovery.localization.Anchor); None: it never moves. Not in the file.
    anchor: Optional[Tuple[int, Tuple[float, float, float]]] = field(default=None, compare=False, repr=False)

    def __post_init__(self):
        self.position = np.asarray(self.position, dtype=float).reshape(3)
        n = np.asarray(self.normal, dtype=float).reshape(3)
        norm = float(np.linalg.norm(n))
        if not np.all(np.isfinite(self.position)):
            raise ValueError("observation position must be finite")
        if not (norm > 1e-9 and math.isfinite(norm)):
            raise ValueError("observation normal must be a finite non-zero vector")
        self.normal = n / norm
        self.confidence = float(min(max(self.confidence, 0.0), 1.0))

    def to_dict(self) -> dict:
        return {
            "text": self.text,
            "confidence": round(self.confidence, 4),
            "position": [round(float(v), 4) for v in self.position],
            "normal": [round(float(v), 4) for v in self.normal],
            "stamp": round(float(self.stamp), 3),
            "reprojection_error_px": round(float(self.reprojection_error_px), 3),
        }
