"""The map after a loop closure: the OctoMap rebuilt from the frames it was built of, each at
its keyframe's corrected pose.

Every depth frame goes into the OctoMap at the localizer's estimate then, that is relative
to the SLAM's latest keyframe (its *anchor*, :meth:`placard_discovery.localization.
Localizer.anchor`). A ray-cast map cannot take a frame back out, so when the pose graph
later moves keyframes (a loop closure, or the slow settling of the graph), the cells they
marked are where the old poses put them. :class:`KeyframeRebuild` keeps every frame
inserted, decimated to the mapper's own pixel stride (the pixels the mapper reads, nothing
more: 9.6 kB a frame at 640 x 480 and stride 8), with its camera pose relative to its
anchor, and the bumper contacts with theirs. Rebuilt at the poses they went in at, the map
is the live one (cells differ only by the depth's float16 rounding: 18 of 33,000 known
cells after 150 s of office_small); one kept frame per keyframe instead left 290 cells
changed, 200 of them free cells turned occupied (noise the later frames had cleared).
When an anchor the map was built on has moved by more than ``shift_m`` (its translation plus its turn times the sensor's range: the farthest any cell
it marked moved), a fresh OctoMap is built from the kept frames at the anchors' poses
now, with the contacts moved the same way, and replaces the old one; at most once per
``min_interval_s``. The drivers then hand the whole new map to the costmap and the explorer
(frontiers recomputed; the goal in flight is checked as after any map change) and move the
semantic map's observations by the same anchors.

The rebuild costs one insertion per frame the map was built of, as mapping them did
(``stats`` keeps the seconds). Ground truth and odometry have no anchors: nothing is kept
and nothing is ever rebuilt.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Dict, List, Optional, Tuple

import numpy as np

from placard_discovery.geometry import planar_matrix
from placard_discovery.mapping.projection import ProjectedMap


@dataclass
class RebuildParams:
    shift_m: float = 0.10           # rebuild once a frame's cells may have moved this far [m]
                                    # (two cells of the 5 cm map)
    min_interval_s: float = 30.0    # ... at most once per this much time [s]

    def validate(self) -> None:
        if not (self.shift_m > 0.0 and self.min_interval_s >= 0.0):
            raise ValueError("shift_m must be > 0 and min_interval_s >= 0")


@dataclass
class _KeptFrame:
    depth: np.ndarray               # the pixels the mapper reads (float16 [m])
    shape: Tuple[int, int]          # the full frame's (height, width)
    K: np.ndarray
    T_anchor_camera: np.ndarray


class KeyframeRebuild:
    """``pmap``: the map both drivers hold (its OctoMap and contact layer are replaced by
    :meth:`rebuild`)."""

    def __init__(self, pmap: ProjectedMap, params: Optional[RebuildParams] = None):
        self.params = params or RebuildParams()
        self.params.validate()
        self.pmap = pmap
        self.stride = int(pmap.params.pixel_stride)
        self.reach_m = float(pmap.params.max_range)   # a turn moves a cell this far out the most
        self.frames: Dict[int, List[_KeptFrame]] = {}
        self.built: Dict[int, Tuple[float, float, float]] = {}   # anchor -> its pose in the map now
        self.contacts: List[Tuple[int, np.ndarray, np.ndarray]] = []  # (anchor, T_anchor_base, points)
        self.boxes: List[Tuple[np.ndarray, np.ndarray]] = []   # cleared boxes (clear_bbx), in map
        self.last_s = -math.inf
        self._checked: Optional[int] = None     # the anchor the shift was last looked at
        self.n_rebuilds = 0
        self.seconds = 0.0

    # ------------------------------------------------------------------ what went in
    def inserted(self, anchor, depth: np.ndarray, K: np.ndarray, T_map_camera: np.ndarray) -> None:
        """A depth frame just went into the map at ``T_map_camera``, placed on ``anchor``."""
        if anchor is None:
            return
        key, pose = anchor
        self.built.setdefault(key, pose)
        T = np.linalg.inv(planar_matrix(pose)) @ np.asarray(T_map_camera, float)
        s = self.stride
        kept = _KeptFrame(np.asarray(depth[s // 2::s, s // 2::s], dtype=np.float16), depth.shape[:2],
                          np.array(K, float), T)
        self.frames.setdefault(key, []).append(kept)

    def contact(self, anchor, T_map_base: np.ndarray, points_base: np.ndarray) -> None:
        """Bumper points (N, 3) in base_link just went into the map at ``T_map_base``."""
        if anchor is None:
            return
        key, pose = anchor
        self.built.setdefault(key, pose)
        self.contacts.append((key, np.linalg.inv(planar_matrix(pose)) @ np.asarray(T_map_base, float),
                              np.array(points_base, float)))

    def cleared(self, lo, hi, localizer) -> None:
        """The box [lo, hi] (map frame) was set free (octomap_server's clear_bbx, which
        forgets the contacts in it too): the rebuild clears it again, after the frames
        that saw it went back in."""
        lo, hi = np.asarray(lo, float), np.asarray(hi, float)
        self.boxes.append((lo, hi))
        kept = []
        for key, T_anchor_base, pts in self.contacts:
            pose = localizer.anchor_pose(key)
            if pose is not None:
                xy = (planar_matrix(pose) @ T_anchor_base @ np.c_[pts, np.ones(len(pts))].T)[:2].T
                inside = np.all((xy >= lo[:2]) & (xy <= hi[:2]), axis=1)
                if inside.any():
                    pts = pts[~inside]
            if len(pts):
                kept.append((key, T_anchor_base, pts))
        self.contacts = kept

    # ------------------------------------------------------------------ when
    def shift(self, localizer) -> float:
        """How far a cell of the map may lie from where the anchors now put it [m]: the
        largest translation plus turn times the sensor's range over the anchors."""
        keys = [k for k in self.built if localizer.anchor_pose(k) is not None]
        if not keys:
            return 0.0
        then = np.array([self.built[k] for k in keys])
        now = np.array([localizer.anchor_pose(k) for k in keys])
        d = now - then
        dyaw = np.abs(np.arctan2(np.sin(d[:, 2]), np.cos(d[:, 2])))
        return float(np.max(np.hypot(d[:, 0], d[:, 1]) + dyaw * self.reach_m))

    def due(self, localizer, now_s: float) -> Optional[str]:
        """Why the map should be rebuilt now, or None. The anchors move only when the
        localizer makes a new one (a keyframe), so they are looked at once per anchor."""
        anchor = localizer.anchor()
        if anchor is None or not self.built or now_s - self.last_s < self.params.min_interval_s:
            return None
        if anchor[0] == self._checked:
            return None
        self._checked = anchor[0]
        worst = self.shift(localizer)
        if worst < self.params.shift_m:
            return None
        return f"the pose graph moved the map's keyframes by up to {worst:.2f} m"

    # ------------------------------------------------------------------ the rebuild
    def rebuild(self, localizer, now_s: float) -> int:
        """A fresh OctoMap (and contact layer) from the kept frames at the anchors' poses
        now, in place of the map's; returns the frames inserted."""
        t0 = time.perf_counter()
        fresh = ProjectedMap(self.pmap.params, self.pmap.mark_radius_m)
        n, s = 0, self.stride
        for key, frames in self.frames.items():
            pose = localizer.anchor_pose(key)
            if pose is None:
                continue
            T_map_anchor = planar_matrix(pose)
            for kept in frames:
                full = np.full(kept.shape, np.nan, np.float32)
                full[s // 2::s, s // 2::s] = kept.depth
                try:
                    fresh.insert_depth(full, kept.K, T_map_anchor @ kept.T_anchor_camera)
                except ValueError:
                    continue    # it went in once; a pose the graph made unusable is left out
                n += 1
        for key, T_anchor_base, pts in self.contacts:
            pose = localizer.anchor_pose(key)
            if pose is not None:
                fresh.add_contacts(planar_matrix(pose) @ T_anchor_base, pts)
        for lo, hi in self.boxes:
            fresh.octomap.clear_box(lo, hi)
        self.pmap.octomap, self.pmap.contacts = fresh.octomap, fresh.contacts
        for key in self.built:
            pose = localizer.anchor_pose(key)
            if pose is not None:
                self.built[key] = pose
        self.last_s = now_s
        self.n_rebuilds += 1
        self.seconds += time.perf_counter() - t0
        return n

    def stats(self) -> dict:
        return {"rebuilds": self.n_rebuilds, "frames_kept": sum(len(f) for f in self.frames.values()),
                "seconds": round(self.seconds, 2)}
