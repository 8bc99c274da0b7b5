"""Active scan of one RGB-D frame (paper, Sec. "Localization" and "Text Extraction").

FCN mask -> corners per mask region (the short sides through the vertical vanishing
point of the camera pose: placards hang on vertical walls) -> planar pose (C++ DLT homography, Zhang
decomposition, Gauss-Newton) -> pose in ``map`` -> rectified crop -> Tesseract. A pose
is kept only when the solver calls it valid and the depth image agrees with it (the
median depth inside the placard's quadrilateral within ``max_depth_disagreement_m`` of
the solver's placard depth), which rejects false segments of the right shape but the
wrong size.

With ``depth_pose`` (the default) the pose kept is the depth image's, not the
homography's: from four corners of a placard 15 cm wide the homography's normal is off by
1.8 degrees in the median and up to 98 degrees (views of the development worlds, FCN
corners; its position stays within a few cm), while the wall's plane in the depth image
is flat to millimetres. The plane is fitted to the depth pixels inside the quadrilateral
(made vertical: placards hang on vertical walls), the corners' rays are cut with it, and
the four 3-D corners give the centre, the width direction and the placard's measured
size. A quadrilateral narrower or lower than ``min_size_ratio`` of the known size is not
a whole placard (cut by an occluder, such as a door leaf standing out of the wall, or by
the image's edge: its corners would give a tilted pose and a crop that misses a
character) and is rejected, so that the placard is looked at again from another view.
One that measures larger is kept: at 2-2.5 m the corners of a whole placard overshoot by
up to 4 cm, and its crop still holds the whole text. With fewer than
``min_depth_pixels`` valid depth pixels in the quadrilateral the homography's pose is
kept.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import List, Optional, Sequence, Tuple

import cv2
import numpy as np

from placard_discovery.perception.corners import (DEFAULT_METHOD, CornerParams, extract_corners,
                                                  vertical_vanishing_point)
from placard_discovery.perception.ocr import OcrParams, PlacardReader, Reading


@dataclass
class ScannerParams:
    """Parameters of the scanner."""
    corner_method: str = DEFAULT_METHOD     # "refined" or "paper"
    width_m: float = 0.151                  # placard size [m]
    height_m: float = 0.051
    refine_pose: bool = True                # Gauss-Newton refinement of the pose
    max_reprojection_error_px: float = 3.0  # a worse corner fit is not a placard [px]
    max_depth_disagreement_m: float = 0.25  # |median depth - pose depth| allowed [m]
    box_margin_px: float = 8.0              # a detection box is grown by this [px]
    vertical_sides: bool = True             # short sides through the vertical vanishing point
    depth_pose: bool = True                 # the pose from the depth image's plane (module doc)
    min_size_ratio: float = 0.9             # measured / known width or height below: cut (depth_pose)
    min_depth_pixels: int = 30              # fewer valid depth pixels: the homography's pose
    read_text: bool = True


@dataclass
class ScanObservation:
    """One placard seen in one frame."""
    text: str
    confidence: float                 # text confidence [0, 1]
    T_map_placard: np.ndarray         # (4, 4): x along the width, y up, z out of the wall
    corners_px: np.ndarray            # (4, 2) image corners, TL, TR, BR, BL
    reprojection_error_px: float
    T_camera_placard: np.ndarray      # (4, 4) in the optical frame
    depth_m: float = float("nan")     # median depth inside the quadrilateral [m]
    raw_text: str = ""
    matches_pattern: bool = False
    crop: Optional[np.ndarray] = field(default=None, repr=False)

    @property
    def position(self) -> np.ndarray:
        """Placard centre in map [m]."""
        return self.T_map_placard[:3, 3].copy()

    @property
    def normal(self) -> np.ndarray:
        """Unit normal out of the wall, in map."""
        return self.T_map_placard[:3, 2].copy()

    def to_observation(self, stamp: float = 0.0):
        """The semantic map's :class:`Observation` of this reading."""
        from placard_discovery.records import Observation
        return Observation(text=self.text, confidence=self.confidence, position=self.position,
                           normal=self.normal, stamp=stamp,
                           reprojection_error_px=self.reprojection_error_px)


class Scanner:
    """(rgb, depth, K, T_map_camera, optional box) -> placard observations."""

    def __init__(self, segmenter=None, reader: Optional[PlacardReader] = None,
                 params: Optional[ScannerParams] = None, corner_params: Optional[CornerParams] = None,
                 ocr_params: Optional[OcrParams] = None):
        from placard_discovery import _core
        self._core = _core
        self.params = params or ScannerParams()
        if segmenter is None:
            from placard_discovery.perception.segmenter import Segmenter
            segmenter = Segmenter()
        self.segmenter = segmenter
        self.reader = reader
        if self.reader is None and self.params.read_text:
            self.reader = PlacardReader(ocr_params)
        self.corner_params = corner_params or CornerParams()
        self.pose_options = _core.PlanarPoseOptions()
        self.pose_options.width_m = self.params.width_m
        self.pose_options.height_m = self.params.height_m
        self.pose_options.refine = self.params.refine_pose
        self.pose_options.max_reprojection_error_px = self.params.max_reprojection_error_px
        self.rejected: List[Tuple[np.ndarray, str]] = []  # (corners, reason) of the last scan
        self.last_mask: Optional[np.ndarray] = None

    def solve_pose(self, corners_px: np.ndarray, K: np.ndarray):
        """The C++ planar pose of one set of corners."""
        return self._core.solve_planar_pose(np.asarray(corners_px, float), np.asarray(K, float),
                                            self.pose_options)

    def scan(self, rgb: np.ndarray, depth: Optional[np.ndarray], K: np.ndarray, T_map_camera: np.ndarray,
             box: Optional[Sequence[float]] = None, mask: Optional[np.ndarray] = None) -> List[ScanObservation]:
        """Observations of the placards in a frame (all of them, or those whose mask region
        lies in ``box`` = (x_min, y_min, x_max, y_max) [px]). ``mask`` skips the FCN."""
        rgb = np.asarray(rgb)
        if rgb.ndim != 3 or rgb.shape[2] != 3 or rgb.dtype != np.uint8:
            raise ValueError("rgb must be an (H, W, 3) uint8 image")
        K = np.asarray(K, float).reshape(3, 3)
        T_map_camera = np.asarray(T_map_camera, float).reshape(4, 4)
        if mask is None:
            mask = self.segmenter(rgb)
        self.last_mask = mask
        if box is not None and not any(box):
            box = None
        if box is not None:
            m = self.params.box_margin_px
            box = (box[0] - m, box[1] - m, box[2] + m, box[3] + m)
        self.rejected = []
        out = []
        vertical = vertical_vanishing_point(K, T_map_camera) if self.params.vertical_sides else None
        for corners in extract_corners(mask, self.params.corner_method, rgb=rgb,
                                       params=self.corner_params, box=box, vertical=vertical):
            pose = self.solve_pose(corners, K)
            if not pose.valid:
                self.rejected.append((corners, pose.reason))
                continue
            T_cp = np.eye(4)
            T_cp[:3, :3] = pose.R_camera_placard
            T_cp[:3, 3] = pose.t_camera_placard
            d = self._depth_in_quad(depth, corners)
            if np.isfinite(d) and abs(d - T_cp[2, 3]) > self.params.max_depth_disagreement_m:
                self.rejected.append((corners, f"depth {d:.2f} m, pose {T_cp[2, 3]:.2f} m"))
                continue
            if self.params.depth_pose:
                fit = depth_plane_pose(depth, corners, K, T_map_camera, self.params.min_depth_pixels)
                if fit is not None:
                    T_depth, size = fit
                    known = np.array([self.params.width_m, self.params.height_m])
                    if np.any(size < self.params.min_size_ratio * known):
                        self.rejected.append((corners, "measures %.1f x %.1f cm, not %.1f x %.1f cm: cut "
                                              "by an occluder or the image edge"
                                              % tuple(100.0 * np.r_[size, known])))
                        continue
                    T_cp = T_depth
            reading, crop = (self.reader.read(rgb, corners) if self.reader is not None
                             else (Reading("", "", 0.0, False), None))
            out.append(ScanObservation(
                text=reading.text, confidence=reading.confidence, T_map_placard=T_map_camera @ T_cp,
                corners_px=corners, reprojection_error_px=float(pose.reprojection_error_px),
                T_camera_placard=T_cp, depth_m=d, raw_text=reading.raw,
                matches_pattern=reading.matches_pattern, crop=crop))
        return out

    @staticmethod
    def _depth_in_quad(depth: Optional[np.ndarray], corners: np.ndarray) -> float:
        if depth is None:
            return float("nan")
        m = np.zeros(depth.shape[:2], np.uint8)
        cv2.fillConvexPoly(m, np.round(corners).astype(np.int32), 1)
        v = depth[m > 0]
        v = v[np.isfinite(v)]
        return float(np.median(v)) if v.size else float("nan")


def depth_plane_pose(depth: Optional[np.ndarray], corners: np.ndarray, K: np.ndarray,
                     T_map_camera: np.ndarray, min_pixels: int = 30):
    """The placard's pose from the depth image: ``(T_camera_placard (4, 4), (width, height)
    [m])``, or None with fewer than ``min_pixels`` valid depth pixels inside the corners'
    quadrilateral (TL, TR, BR, BL [px]).

    The plane is the least-squares plane of those pixels' points (one pass dropping
    points more than 3 robust sigmas or 1 cm off it), its normal made horizontal in map
    (a vertical wall) and turned towards the camera; the corners' rays are cut with it."""
    if depth is None:
        return None
    corners = np.asarray(corners, float).reshape(4, 2)
    m = np.zeros(depth.shape[:2], np.uint8)
    cv2.fillConvexPoly(m, np.round(corners).astype(np.int32), 1)
    v, u = np.nonzero(m)
    z = depth[v, u].astype(float)
    ok = np.isfinite(z) & (z > 0)
    if int(ok.sum()) < min_pixels:
        return None
    Kinv = np.linalg.inv(np.asarray(K, float).reshape(3, 3))
    pts = (Kinv @ np.vstack([u[ok], v[ok], np.ones(int(ok.sum()))])).T * z[ok, None]
    c, n = _plane(pts)
    r = np.abs((pts - c) @ n)
    keep = r <= max(3.0 * 1.4826 * float(np.median(r)), 0.01)
    if not keep.all() and keep.sum() >= min_pixels:
        c, n = _plane(pts[keep])
    R_mc = np.asarray(T_map_camera, float).reshape(4, 4)[:3, :3]
    n_map = R_mc @ n
    n_map[2] = 0.0
    if np.linalg.norm(n_map) < 1e-6:        # a horizontal plane: not a wall
        return None
    n = R_mc.T @ (n_map / np.linalg.norm(n_map))
    if n @ c > 0:                           # out of the wall, towards the camera
        n = -n
    rays = (Kinv @ np.c_[corners, np.ones(4)].T).T
    P = rays * ((n @ c) / (rays @ n))[:, None]
    width = 0.5 * (np.linalg.norm(P[1] - P[0]) + np.linalg.norm(P[2] - P[3]))
    height = 0.5 * (np.linalg.norm(P[3] - P[0]) + np.linalg.norm(P[2] - P[1]))
    x = (P[1] - P[0]) + (P[2] - P[3])
    x -= (x @ n) * n
    x /= np.linalg.norm(x)
    T = np.eye(4)
    T[:3, 0], T[:3, 1], T[:3, 2] = x, np.cross(n, x), n
    T[:3, 3] = P.mean(axis=0)
    return T, np.array([width, height])


def _plane(pts: np.ndarray):
    """(centroid, unit normal) of the least-squares plane of (N, 3) points."""
    c = pts.mean(axis=0)
    return c, np.linalg.svd(pts - c, full_matrices=False)[2][2]
