"""GetWaypoint of Interruptable Frontier Exploration (the paper, Algorithm 2).

From a passive detection -- the detector's box in an RGB frame and the depth frame taken
with it -- choose a viewpoint from which to scan the placard:

1. keep the depth pixels inside the box (``Filter(depth, box)``),
2. back-project them into a cloud in ``map`` (``GetPointCloud``),
3. fit a plane to the cloud, robust to the wall edges and background that a loose box
   lets in (RANSAC, then a least-squares refit on the inliers), and turn its normal
   towards the camera (``FitToPlane``),
4. try positions ``centre + dist * normal`` for dist from ``min_dist_m`` to ``max_dist_m``
   in steps of ``0.1 * (max - min)`` and return the first one that is free on the
   costmap, facing ``-normal``;
5. beyond the paper: when none is, the same distances along directions turned from the
   normal (``oblique_deg``, e.g. 15 then 30 deg, either side), facing the placard's
   centre. A placard close to a corridor's side wall has no free cell straight in front
   of it (on gdc_3ne, 3.436B sits 0.25 m from one: lost in every trial before).

The variable distance is what lets IFE look past a low obstacle in front of the wall.

6. beyond the paper: a plane fitted to one frame's box can be wrong (a box that lets in a
   door frame or the side wall of a corner: floor_d1 6.422's fit was 70 degrees off its
   wall, and no viewpoint along it was ever free). When no viewpoint along the fitted
   normal is free, the wall of the map at the placard gives a second normal
   (``map_wall_normal``: the principal line of the mapped obstacle cells around it) and
   the same search runs along that (``map_normal_planes``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import List, Optional, Sequence, Tuple

import numpy as np

MIN_WALL_NORMAL_XY = 0.5   # a placard's plane: horizontal part of its unit normal at least this


@dataclass
class PlaneFit:
    """A plane fitted to a placard's cloud, in ``map``."""

    centre: np.ndarray     # (3,) [m], median of the inliers
    normal: np.ndarray     # (3,) unit, pointing towards the camera
    inlier_ratio: float    # share of the cloud within the RANSAC threshold
    n_points: int
    seen_from: Optional[np.ndarray] = None   # (3,) the camera it was fitted from [m]


@dataclass
class Viewpoint:
    """A pose to scan a placard from (map frame, REP 103)."""

    x: float               # [m]
    y: float               # [m]
    yaw: float             # [rad], facing the placard's centre
    dist_m: float          # distance from the placard's centre [m]
    plane: PlaneFit
    angle_deg: float = 0.0  # direction from the placard, turned from its normal [deg]

    @property
    def placard_xy(self) -> Tuple[float, float]:
        return float(self.plane.centre[0]), float(self.plane.centre[1])

    def describe(self) -> str:
        """For the logs: position, distance and, if turned, the angle off the normal."""
        turned = f", {self.angle_deg:+.0f} deg off the normal" if self.angle_deg else ""
        return f"({self.x:.2f}, {self.y:.2f}) at {self.dist_m:.2f} m{turned}"


def box_cloud(depth: np.ndarray, box: Sequence[float], K: np.ndarray, T_map_camera: np.ndarray,
              shrink: float = 0.15, stride: int = 1, min_depth_m: float = 0.3,
              max_depth_m: float = 6.0) -> np.ndarray:
    """Points of ``depth`` inside ``box`` = (x_min, y_min, x_max, y_max) [px], in ``map``.

    The box is shrunk by ``shrink`` of its size on every side: a detector box is a little
    loose and its border pixels often fall on the wall beside or behind the placard.
    Invalid depth (NaN, inf, <= 0, outside [min, max]) is dropped. Returns (N, 3).
    """
    h, w = depth.shape[:2]
    x0, y0, x1, y1 = (float(v) for v in box)
    dx, dy = (x1 - x0) * shrink, (y1 - y0) * shrink
    u0, u1 = max(int(math.floor(x0 + dx)), 0), min(int(math.ceil(x1 - dx)), w)
    v0, v1 = max(int(math.floor(y0 + dy)), 0), min(int(math.ceil(y1 - dy)), h)
    if u1 <= u0 or v1 <= v0:
        return np.zeros((0, 3))
    vs, us = np.mgrid[v0:v1:stride, u0:u1:stride]
    z = depth[v0:v1:stride, u0:u1:stride].astype(float)
    ok = np.isfinite(z) & (z >= min_depth_m) & (z <= max_depth_m)
    if not ok.any():
        return np.zeros((0, 3))
    z, us, vs = z[ok], us[ok].astype(float), vs[ok].astype(float)
    fx, fy, cx, cy = K[0, 0], K[1, 1], K[0, 2], K[1, 2]
    p_camera = np.stack([(us - cx) * z / fx, (vs - cy) * z / fy, z, np.ones_like(z)])
    return (T_map_camera @ p_camera)[:3].T


def fit_plane(cloud: np.ndarray, camera_xyz: Sequence[float], threshold_m: float = 0.02,
              iterations: int = 100, rng: Optional[np.random.Generator] = None
              ) -> Optional[PlaneFit]:
    """RANSAC plane through ``cloud`` (N, 3), refitted by least squares (SVD) on its
    inliers; the normal points towards ``camera_xyz``. None for fewer than 10 points or
    a degenerate cloud."""
    n = len(cloud)
    if n < 10:
        return None
    rng = rng or np.random.default_rng(0)
    best_inliers, best_count = None, 0
    for _ in range(iterations):
        a, b, c = cloud[rng.choice(n, 3, replace=False)]
        normal = np.cross(b - a, c - a)
        norm = np.linalg.norm(normal)
        if norm < 1e-9:
            continue
        normal /= norm
        inliers = np.abs((cloud - a) @ normal) < threshold_m
        count = int(inliers.sum())
        if count > best_count:
            best_inliers, best_count = inliers, count
            if count > 0.95 * n:
                break
    if best_inliers is None or best_count < 3:
        return None
    pts = cloud[best_inliers]
    centroid = pts.mean(axis=0)
    _, s, vt = np.linalg.svd(pts - centroid, full_matrices=False)
    if s[1] < 1e-6:  # collinear points: no plane
        return None
    normal = vt[2] / np.linalg.norm(vt[2])
    if float(np.dot(normal, np.asarray(camera_xyz, dtype=float) - centroid)) < 0:
        normal = -normal
    return PlaneFit(centre=np.median(pts, axis=0), normal=normal,
                    inlier_ratio=best_count / n, n_points=n,
                    seen_from=np.asarray(camera_xyz, dtype=float).copy())


def map_wall_normal(costmap, centre_xy: Sequence[float], hint_xy: Sequence[float],
                    radius_m: float = 0.8, lethal: int = 100, min_cells: int = 5,
                    corner_ratio: float = 0.6, near_m: float = 0.05) -> Optional[np.ndarray]:
    """The unit (x, y) normal of the mapped wall at ``centre_xy``, on the side of
    ``hint_xy`` (a direction, e.g. the fitted normal): of the lines of obstacle cells
    (cost >= ``lethal``) of ``costmap`` (``cells``, ``resolution``, ``origin``) passing
    within ``near_m`` of the centre (every 5 deg and half a cell), the one with the
    longest unbroken run of cells within ``radius_m``, refined by the principal axis of
    that run's cells. A wall mapped as its two faces, or ending at a door's jamb beside
    the placard, still gives its face's line. None with fewer than ``min_cells`` cells
    on it, or when a line 45 deg or more from it runs ``corner_ratio`` as long (a
    corner, a pillar, clutter)."""
    cells = np.asarray(costmap.cells)
    res = float(costmap.resolution)
    ox, oy = float(costmap.origin[0]), float(costmap.origin[1])
    k = int(math.ceil(radius_m / res))
    c0 = int(math.floor((centre_xy[0] - ox) / res))
    r0 = int(math.floor((centre_xy[1] - oy) / res))
    h, w = cells.shape
    ra, rb, ca, cb = max(0, r0 - k), min(h, r0 + k + 1), max(0, c0 - k), min(w, c0 + k + 1)
    if ra >= rb or ca >= cb:
        return None
    rows, cols = np.nonzero(cells[ra:rb, ca:cb] >= lethal)
    rel = np.stack([ox + (cols + ca + 0.5) * res, oy + (rows + ra + 0.5) * res], axis=1) - \
        np.asarray(centre_xy[:2], float)
    rel = rel[np.hypot(rel[:, 0], rel[:, 1]) <= radius_m]
    if len(rel) < min_cells:
        return None
    angles = np.radians(np.arange(0.0, 180.0, 5.0))
    offsets = np.arange(-near_m, near_m + 1e-9, 0.5 * res)
    runs = np.zeros(len(angles), int)          # the longest run along each direction
    best, best_cells = 0, None
    for i, a in enumerate(angles):
        across = rel @ np.array([-math.sin(a), math.cos(a)])
        along = rel @ np.array([math.cos(a), math.sin(a)])
        for o in offsets:
            on = np.abs(across - o) <= 0.5 * res
            r = _longest_run(along[on], 1.5 * res)
            if r > runs[i]:
                runs[i] = r
                if r > runs[best] or best_cells is None:
                    best, best_cells = i, on
    if best_cells is None or runs[best] < min_cells:
        return None
    apart = np.abs(((np.degrees(angles - angles[best]) + 90.0) % 180.0) - 90.0) >= 45.0
    if runs[apart].max() >= corner_ratio * runs[best]:
        return None
    on = rel[best_cells]
    _, evecs = np.linalg.eigh(np.cov((on - on.mean(axis=0)).T))
    line = evecs[:, 1]
    normal = np.array([-line[1], line[0]])
    if float(np.dot(normal, np.asarray(hint_xy, dtype=float)[:2])) < 0:
        normal = -normal
    return normal


def _longest_run(along: np.ndarray, max_gap: float) -> int:
    """The most positions of ``along`` (1-D) in one run with no gap over ``max_gap``."""
    if len(along) == 0:
        return 0
    breaks = np.nonzero(np.diff(np.sort(along)) > max_gap)[0] + 1
    return int(np.diff(np.concatenate([[0], breaks, [len(along)]])).max())


def map_normal_planes(plane: PlaneFit, costmap, min_angle_deg: float = 20.0,
                      ambiguous_cos: float = 0.5) -> List[PlaneFit]:
    """``plane`` with its normal replaced by the mapped wall's (``map_wall_normal``), to
    search again: the fitted normal's side and, when the fit runs nearly along the wall
    (cosine with the wall's normal under ``ambiguous_cos``: it was a door frame or a side
    wall, and says little of the side), the other side too, the side the camera saw it
    from (``seen_from``) first: no camera sees a placard through its wall. Empty when the map
    gives no normal or one within ``min_angle_deg`` of the fit (the same search again
    would change nothing)."""
    fitted = plane.normal[:2] / max(float(np.linalg.norm(plane.normal[:2])), 1e-9)
    n = map_wall_normal(costmap, plane.centre[:2], fitted)
    if n is None:
        return []
    cos = float(np.clip(np.dot(n, fitted), -1.0, 1.0))
    if math.degrees(math.acos(cos)) < min_angle_deg:
        return []
    sides = [n]
    if cos < ambiguous_cos:
        sides = [n, -n]
        if plane.seen_from is not None and float(np.dot(n, plane.seen_from[:2] - plane.centre[:2])) < 0:
            sides = [-n, n]
    return [PlaneFit(centre=plane.centre.copy(), normal=np.array([m[0], m[1], 0.0]),
                     inlier_ratio=plane.inlier_ratio, n_points=plane.n_points, seen_from=plane.seen_from)
            for m in sides]


def candidate_distances(min_dist_m: float, max_dist_m: float) -> np.ndarray:
    """The paper's viewing distances: min, min + 0.1 (max - min), ... up to max."""
    step = 0.1 * (max_dist_m - min_dist_m)
    if step <= 0:
        return np.array([min_dist_m])
    return min_dist_m + step * np.arange(11)


def choose_viewpoint(plane: PlaneFit, is_free, min_dist_m: float = 0.8,
                     max_dist_m: float = 1.6, oblique_deg: Sequence[float] = ()) -> Optional[Viewpoint]:
    """The paper's rule: the first viewpoint along the placard's (horizontal) normal,
    nearest first, for which ``is_free(x, y)`` holds. Beyond the paper, when none is, the
    same distances along directions turned by each of ``oblique_deg`` (either side, in
    the order given) from the normal, facing the placard's centre: a placard beside a
    corridor's side wall has no free cell straight in front of it. None when none is."""
    n_xy = plane.normal[:2]
    norm = float(np.linalg.norm(n_xy))
    if norm < MIN_WALL_NORMAL_XY:  # a plane facing up or down is a floor or ceiling, not a placard
        return None
    n_xy = n_xy / norm
    cx, cy = float(plane.centre[0]), float(plane.centre[1])
    for angle in [0.0] + [s * abs(a) for a in oblique_deg for s in (1.0, -1.0)]:
        c, s_ = math.cos(math.radians(angle)), math.sin(math.radians(angle))
        d_xy = np.array([c * n_xy[0] - s_ * n_xy[1], s_ * n_xy[0] + c * n_xy[1]])
        for dist in candidate_distances(min_dist_m, max_dist_m):
            x, y = cx + dist * d_xy[0], cy + dist * d_xy[1]
            if is_free(float(x), float(y)):
                return Viewpoint(x=float(x), y=float(y), yaw=math.atan2(cy - y, cx - x),
                                 dist_m=float(dist), plane=plane, angle_deg=float(angle))
    return None


def get_waypoint(depth: np.ndarray, box: Sequence[float], K: np.ndarray,
                 T_map_camera: np.ndarray, is_free, min_dist_m: float = 0.8,
                 max_dist_m: float = 1.6, min_inlier_ratio: float = 0.5
                 ) -> Optional[Viewpoint]:
    """Algorithm 2's GetWaypoint: detection box + depth -> a free viewpoint facing the
    placard, or None (no valid depth in the box, no plane, or no free viewpoint)."""
    cloud = box_cloud(depth, box, K, T_map_camera)
    plane = fit_plane(cloud, T_map_camera[:3, 3])
    if plane is None or plane.inlier_ratio < min_inlier_ratio:
        return None
    return choose_viewpoint(plane, is_free, min_dist_m, max_dist_m)
