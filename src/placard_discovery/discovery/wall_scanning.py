"""GetWaypoints of Wall-Scanning Discovery (the paper, Algorithm 1; after Case et al.).

On the final costmap of a full exploration:

1. ``Preprocess``: threshold the costmap into a binary occupancy image,
2. ``EdgeDetection``: Canny edges between the occupied and the open space,
3. ``GetLineSegments``: probabilistic Hough segments over the edges,
4. per segment, ``GetNormalVector``: the perpendicular pointing away from the occupied
   side; the segment is shifted by ``distance`` along it into the open space,
5. waypoints every ``spacing`` along the shifted segment (its midpoint when it is
   shorter than ``spacing``), each facing the wall (``-normal``). The paper starts them
   at the segment's end; here they are centred on it, which keeps the first one out of
   the perpendicular wall at a corner.

The robot then visits the nearest waypoint first, removing each after success or
failure, and runs ScanImage at each it reaches. ``WallScanParams.wd_scan`` says how:
``"always"`` (the paper's Algorithm 1, the default) runs the active scan at every
reached waypoint; ``"detected"`` runs the passive detector there first and the active
scan only when it finds something (this package's WD before; a cheaper stop). Hough
returns overlapping segments for one wall; waypoints closer than ``spacing / 2`` to an
earlier one facing the same way are merged, which only spares WD duplicate stops (it is
the baseline: built at its best).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import List, Optional, Tuple

import cv2
import numpy as np

from placard_discovery.discovery.port import Strategy


@dataclass
class WallWaypoint:
    x: float       # [m] map
    y: float       # [m] map
    yaw: float     # [rad], facing the wall
    segment: Tuple[float, float, float, float]  # the wall segment (x0, y0, x1, y1) [m]


@dataclass
class WallScanParams:
    threshold: int = 65            # costmap value at or above which a cell is occupied
    spacing_m: float = 1.0         # waypoint spacing along a wall [m]
    distance_m: float = 1.0        # distance from the wall to scan from [m]
    min_distance_m: float = 0.5    # a waypoint not free at distance_m comes nearer, down to this [m]
    canny_low: int = 50
    canny_high: int = 150
    hough_threshold: int = 8       # accumulator votes
    min_segment_m: float = 0.4     # shortest wall segment kept [m]
    max_gap_m: float = 0.15        # gap bridged inside one segment [m]
    # ScanImage at a reached waypoint: "always" the active scan (the paper's Algorithm 1);
    # "detected" only when the passive detector finds something in the frame there
    wd_scan: str = "always"

    ROS_NAMES = {"wd_scan": "scan"}   # the node's parameter names, under ~wd/ (placard_discovery.params)


WD_SCAN_MODES = ("always", "detected")


def preprocess(cells: np.ndarray, threshold: int) -> np.ndarray:
    """Binary image (uint8 0/255, row = grid y): 255 where the cell is known and below
    threshold (open space), 0 where it is occupied or unknown. Thresholding the open
    space rather than the walls keeps Canny's edges on the wall faces: walls in a grid
    are only a few cells thick, and the gradients of a two-cell wall's two faces cancel."""
    return np.where((cells >= 0) & (cells < threshold), 255, 0).astype(np.uint8)


def line_segments(cells: np.ndarray, p: WallScanParams, resolution: float) -> np.ndarray:
    """Hough segments (K, 4) in cell coordinates (x0, y0, x1, y1) over Canny edges."""
    edges = cv2.Canny(preprocess(cells, p.threshold), p.canny_low, p.canny_high)
    lines = cv2.HoughLinesP(edges, rho=1, theta=math.pi / 180, threshold=p.hough_threshold,
                            minLineLength=max(2, int(round(p.min_segment_m / resolution))),
                            maxLineGap=max(1, int(round(p.max_gap_m / resolution))))
    return np.zeros((0, 4)) if lines is None else lines.reshape(-1, 4).astype(float)


def normal_towards_free(cells: np.ndarray, seg: np.ndarray, threshold: int,
                        probe_cells: int = 2) -> Optional[np.ndarray]:
    """GetNormalVector: unit normal (cell coordinates) of a segment pointing to its open
    side: probed at three points of the segment, the side whose cell probe_cells away is
    known free while the other side is occupied. None when no probe finds that (an edge
    between open and unknown space is not a wall)."""
    x0, y0, x1, y1 = seg
    d = np.array([x1 - x0, y1 - y0])
    d /= max(np.linalg.norm(d), 1e-9)
    n = np.array([-d[1], d[0]])
    h, w = cells.shape

    def value(q):
        q = np.round(q).astype(int)
        return int(cells[q[1], q[0]]) if 0 <= q[0] < w and 0 <= q[1] < h else -1

    free = {1: 0, -1: 0}
    for t in (0.25, 0.5, 0.75):
        base = np.array([x0, y0]) + t * np.array([x1 - x0, y1 - y0])
        for sign in (1, -1):
            open_side = 0 <= value(base + sign * probe_cells * n) < threshold
            wall_side = any(value(base - sign * k * n) >= threshold for k in (1, 2))
            free[sign] += open_side and wall_side
    if free[1] == free[-1] == 0:
        return None
    return n if free[1] >= free[-1] else -n


def get_waypoints(cells: np.ndarray, resolution: float, origin_xy: Tuple[float, float],
                  params: WallScanParams = WallScanParams()) -> List[WallWaypoint]:
    """Algorithm 1's GetWaypoints on a costmap (rows = y) -> waypoints in ``map``."""
    ox, oy = origin_xy
    out: List[WallWaypoint] = []
    for seg in line_segments(cells, params, resolution):
        n = normal_towards_free(cells, seg, params.threshold)
        if n is None:
            continue
        # to metres (cell centres), then shift into the open space
        a = np.array([ox + (seg[0] + 0.5) * resolution, oy + (seg[1] + 0.5) * resolution])
        b = np.array([ox + (seg[2] + 0.5) * resolution, oy + (seg[3] + 0.5) * resolution])
        a_s, b_s = a + params.distance_m * n, b + params.distance_m * n
        length = float(np.linalg.norm(b_s - a_s))
        yaw = math.atan2(-n[1], -n[0])
        if length < params.spacing_m:
            points = [(a_s + b_s) / 2]
        else:
            # n = floor(length / spacing) waypoints, spacing apart; centred on the segment
            # rather than starting at its end, where the shifted segment meets the
            # perpendicular wall of a corner
            u = (b_s - a_s) / length
            count = int(length // params.spacing_m)
            first = (length - (count - 1) * params.spacing_m) / 2
            points = [a_s + (first + i * params.spacing_m) * u for i in range(count)]
        seg_m = (float(a[0]), float(a[1]), float(b[0]), float(b[1]))
        for q in points:
            q = _free_along_normal(cells, resolution, origin_xy, q, n, params)
            if q is not None:
                out.append(WallWaypoint(float(q[0]), float(q[1]), yaw, seg_m))
    return merge_duplicates(out, params.spacing_m / 2)


def _free_along_normal(cells: np.ndarray, resolution: float, origin_xy, q: np.ndarray,
                       n: np.ndarray, params: WallScanParams) -> Optional[np.ndarray]:
    """``q`` (distance_m in front of the wall) when its cell is known and below the
    threshold; else the first such point nearer the wall in 0.1 m steps down to
    min_distance_m (across a narrow corridor the shifted point lands in the opposite
    wall); None when none is."""
    h, w = cells.shape
    k_max = int(round((params.distance_m - params.min_distance_m) / 0.1))
    for k in range(max(0, k_max) + 1):
        p = q - 0.1 * k * n
        c = int(math.floor((p[0] - origin_xy[0]) / resolution))
        r = int(math.floor((p[1] - origin_xy[1]) / resolution))
        if 0 <= r < h and 0 <= c < w and 0 <= int(cells[r, c]) < params.threshold:
            return p
    return None


def merge_duplicates(waypoints: List[WallWaypoint], radius_m: float,
                     max_yaw_diff: float = math.radians(30)) -> List[WallWaypoint]:
    """Drop waypoints within radius_m of a kept one facing within max_yaw_diff of it."""
    kept: List[WallWaypoint] = []
    for w in waypoints:
        if not any(math.hypot(w.x - k.x, w.y - k.y) < radius_m
                   and abs(math.remainder(w.yaw - k.yaw, 2 * math.pi)) < max_yaw_diff for k in kept):
            kept.append(w)
    return kept


def wall_point(w: WallWaypoint) -> Tuple[float, float]:
    """The point of its wall segment nearest to the waypoint: the wall it faces."""
    a = np.array(w.segment[:2])
    d = np.array(w.segment[2:]) - a
    t = float(np.clip(np.dot(np.array([w.x, w.y]) - a, d) / max(float(np.dot(d, d)), 1e-12), 0.0, 1.0))
    q = a + t * d
    return float(q[0]), float(q[1])


def nearest(waypoints: List[WallWaypoint], x: float, y: float) -> int:
    """Index of the waypoint nearest to (x, y) (straight-line distance, as the paper's
    GetClosest)."""
    return int(np.argmin([math.hypot(w.x - x, w.y - y) for w in waypoints]))


class WallScanningDiscovery(Strategy):
    """The WD strategy (Algorithm 1, WallScanningDiscovery): explore fully without
    interrupts, then visit the GetWaypoints of the final costmap nearest first, removing
    each after success or failure, and at each reached one run ScanImage: the active scan
    (``wd_scan="always"``, the paper's), or the passive detector and then the active scan
    when it finds something (``"detected"``)."""

    name = "wd"
    unattempted_fate = "no_waypoint"     # a missed placard no waypoint faced

    def __init__(self, port, params: WallScanParams = None):
        super().__init__(port)            # states: exploring | scanning | done
        self.params = params or WallScanParams()
        if self.params.wd_scan not in WD_SCAN_MODES:
            raise ValueError(f"wd_scan must be one of {WD_SCAN_MODES}, got {self.params.wd_scan!r}")
        self.waypoints: List[WallWaypoint] = []
        self.n_waypoints = 0
        self.n_reached = 0                # (n_interrupts stays 0: WD never interrupts)
        self.n_failed = 0                 # drives that ended without reaching the waypoint
        self._current: Optional[WallWaypoint] = None
        self._visits: List[dict] = []     # each waypoint tried: its wall point, reached, read

    def stats(self) -> dict:
        """Waypoints planned, reached, failed and not tried (left when the run ended)."""
        tried = self.n_reached + self.n_failed
        return {"wd_scan": self.params.wd_scan, "waypoints_planned": self.n_waypoints,
                "waypoints_reached": self.n_reached, "waypoints_failed": self.n_failed,
                "waypoints_skipped": max(0, self.n_waypoints - tried)}

    def attempt_records(self) -> List[dict]:
        """Each waypoint as an attempt at the wall point it faces (the nearest point of its
        segment): ``count`` 1 once driven to, ``scanned`` when reached and scanned (or
        looked at by the passive detector, ``wd_scan="detected"``), ``registered`` when the
        scan read a placard; waypoints never tried (the run ended) with count 0."""
        left = [{"position": list(wall_point(w)), "count": 0, "searches": 0, "scanned": False,
                 "registered": False} for w in self.waypoints]
        return self._visits + left

    def tick(self) -> None:
        if self.state == "exploring" and self.port.exploration_done():
            c = self.port.costmap()
            if c is None:          # exploration ended before the first map came: wait for it
                return
            self.waypoints = get_waypoints(c.cells, c.resolution, c.origin, self.params)
            self.n_waypoints = len(self.waypoints)
            self.port.log(f"wd: exploration done; {self.n_waypoints} wall waypoints")
            self.state = "scanning"
            # held from here on: a frontier that reopens while WD drives sends no goal
            self.port.interrupt_exploration("wd: wall scanning")
            self._next()

    def on_detections(self, frame, detections) -> None:
        """Passive detections are not used by WD."""

    def on_drive_result(self, success: bool, reason: str = "") -> None:
        if self.state != "scanning" or self._current is None:
            return
        w = self._current
        visit = {"position": [round(float(v), 3) for v in wall_point(w)], "count": 1, "searches": 0,
                 "scanned": False, "registered": False}
        if success:
            self.n_reached += 1
            read = None
            if self.params.wd_scan == "always" or self.port.detect():
                read = [o.text for o in self.scan_and_register()]
            visit["scanned"] = True
            visit["registered"] = bool(read)
            self.port.log(f"wd: waypoint ({w.x:.2f}, {w.y:.2f}) reached; "
                          + ("no detection there" if read is None else f"scanned: {read}"))
        else:
            self.n_failed += 1
            self.port.log(f"wd: waypoint ({w.x:.2f}, {w.y:.2f}) not reached ({reason})")
        self._visits.append(visit)
        self.waypoints.remove(self._current)
        self._current = None
        self._next()

    def _next(self) -> None:
        if not self.waypoints:
            self.state = "done"
            self.port.resume_exploration()   # as after IFE: the explorer has the last word
            self.port.log(f"wd: done; reached {self.n_reached} of {self.n_waypoints} waypoints "
                          f"({self.n_failed} failed; scan {self.params.wd_scan}, {self.n_scans} scans)")
            return
        x, y, _ = self.port.robot_pose()
        self._current = self.waypoints[nearest(self.waypoints, x, y)]
        self.port.drive_to(self._current.x, self._current.y, self._current.yaw)
