"""Keyframe pose-graph SLAM from the depth camera and the wheel odometry: map -> odom.

The glue is ours; the two hard parts are libraries (the comparison that chose them:
docs/localization.md):

* **registration**: small_gicp's VGICP (Koide 2024; MIT) aligns each new keyframe's cloud
  to a local map of the last keyframes (a Gaussian voxel map in the previous keyframe's
  frame; the odometry's motion as the initial guess) and, for loop closures, to the map
  of an older keyframe and its neighbours near the current estimate. Its Gauss-Newton Hessian is
  the measurement's information: in a corridor the walls pin the heading and the side
  offset, not the distance along it, and the odometry then carries that direction;
* **pose graph**: GTSAM's iSAM2 (BSD) over planar poses (``Pose2``), with one odometry
  factor (sigmas from the motion: :class:`SlamParams`) and one registration factor (Huber
  kernel) between consecutive keyframes, and a loop-closure factor (Cauchy kernel)
  for each accepted older match.

A keyframe is made every ``keyframe_distance_m`` or ``keyframe_angle_rad`` of odometry
motion. Its cloud is the depth frame (every ``pixel_step``-th pixel, 0.5 to
``max_depth_m``) in base_link between ``min_height_m`` and ``max_height_m`` (no floor, no
ceiling), voxel-downsampled. The odometry's scale errors (a wheel
radius, a track width) are estimated from the registrations and taken out of every step
(:mod:`.odometry_calibration`), and a registration the calibrated step does not allow is
not believed. Optional (``manhattan``, off): heading factors from the building's wall
directions (:mod:`.manhattan`). The pose between keyframes is the latest keyframe's
estimate times the odometry since, so corrected; ``T_map_odom`` jumps when a loop
closes. Each keyframe keeps
its stamp and its cloud; the latest keyframe is the **anchor** of what is placed in map on
the estimate (:meth:`Slam.anchor`), so that what was built on the old poses follows the
graph (:mod:`placard_discovery.mapping.keyframe_rebuild`, the semantic map).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Dict, List, Optional, Tuple

import numpy as np

from placard_discovery.geometry import planar_matrix, planar_pose
from placard_discovery.localization import Anchor, Localizer, Pose2
from placard_discovery.localization.correlative_scan_match import CorrelativeParams, floor_points, match
from placard_discovery.localization.manhattan import ManhattanParams, relative_heading, wall_direction
from placard_discovery.localization.odometry_calibration import OdometryCalibration


@dataclass
class SlamParams:
    keyframe_distance_m: float = 0.3       # a new keyframe after this much travel
    keyframe_angle_rad: float = 0.3        # ... or this much turn
    pixel_step: int = 4                    # every n-th depth pixel in each direction
    max_depth_m: float = 4.0               # farther readings are left out [m]
    # only readings between these heights in base_link are registered: the floor and the
    # ceiling say nothing of x, y or the heading, and a depth camera's disparity steps lay
    # terraces on them that move with the camera and pull a registration toward no motion
    # (gdc_3ne seed 1: turns in place registered 20 % short; docs/localization.md)
    min_height_m: float = 0.05             # [m]
    max_height_m: float = 2.3              # [m]
    voxel_m: float = 0.05                  # downsampling of each keyframe's cloud [m]
    # register each keyframe with its readings cut nearer by the distance it drove forward
    # since the previous one plus one map voxel: the depth cut moves with the camera, so
    # the new view reaches past the older ones' far edge, and the points just past it pair
    # with the edge's voxels and pull the registration toward no motion (gdc_3ne: drives
    # registered 3.8-4.5 mm short on average, 1.5 mm with the cut; floor_d1's flat walls:
    # no bias). The cut also takes the far points that pin the heading: off, it lost on
    # two of three drives (docs/localization.md). The full cloud always goes into the map
    source_depth_cut: bool = False
    min_points: int = 200                  # a sparser cloud (points, then voxels) is not registered
    # VGICP's pairing distance [m]; small_gicp's Gaussian voxel map pairs a point only with
    # the voxel it falls in, so the local voxel, not this, bounds a registration's reach: a
    # guess a voxel off at the walls' range (2.8 deg at 3 m) pairs nothing
    # (docs/localization.md, "Registrations that fail")
    max_correspondence_m: float = 0.25
    local_map_keyframes: int = 8           # the last keyframes the new one is aligned to
    local_voxel_m: float = 0.1             # the local map's voxels [m]
    min_inlier_fraction: float = 0.3       # a registration pairs at least this much of its source
    information_scale: float = 1.0         # VGICP's Hessian times this is the factor's information
    # the odometry factor's sigmas: a fraction of the motion, and a floor
    odom_distance_sigma: float = 0.03      # of the distance driven
    odom_rotation_sigma: float = 0.06      # of the angle turned
    odom_heading_per_m: float = 0.01       # heading sigma per metre driven [rad/m]
    odom_sigma_floor: Tuple[float, float, float] = (0.005, 0.005, 0.003)   # [m, m, rad]
    # a registration this far (chi-square, 3 dof: 99.9 %) from the calibrated odometry's
    # step, over the odometry's sigmas and the registrations' own (a p90 of those measured
    # on the development worlds' keyframes), is not believed; 0: no gate
    registration_gate_chi2: float = 16.27
    registration_sigma_floor: Tuple[float, float, float] = (0.03, 0.03, 0.009)   # [m, m, rad]
    # loop closures
    loop_radius_m: float = 2.0             # older keyframes this near the estimate are tried
    loop_min_gap: int = 15                 # ... and at least this many keyframes older
    loop_max_candidates: int = 2           # per keyframe, the nearest
    loop_max_correction_m: float = 1.0     # a match this far from the estimate is not believed
    loop_max_correction_rad: float = 0.35
    # a loop closure's first alignment: a correlative scan match of the floor-plane points
    # (:mod:`.correlative_scan_match`) over a window of +-1 m and +-4.6 deg around the
    # estimate, where it is unambiguous; VGICP refines it and must stay near it
    loop_correlative: bool = True
    loop_correlative_agree_m: float = 0.15     # VGICP this far from the match: not it [m]
    loop_correlative_agree_rad: float = 0.05
    loop_coarse_voxel_m: float = 0.0       # loop closures first aligned on voxels this big (0: not)
    loop_coarse_correspondence_m: float = 1.0   # ... pairing this far [m]
    # loop closures proposed by a landmark seen again (a placard's text read twice): the
    # two sightings give the keyframes' relative pose, the clouds' registration checks it
    landmark_loops: bool = True
    landmark_max_correction_m: float = 0.5  # registered this far from the landmarks' guess: not it
    landmark_max_correction_rad: float = 0.2
    # the odometry's scale errors, estimated from the registrations and taken out of each
    # step before it goes into the graph (:mod:`.odometry_calibration`)
    calibrate_odometry: bool = True
    # odometry factors put in with scales this far from the current ones are put in again
    # with the current ones (the steps before the calibration warmed up above all); 0: never
    recalibrate_tolerance: float = 0.002
    # heading factors from the building's wall directions (:mod:`.manhattan`); off: they
    # mended floor_d1 and lost on gdc_3ne seed 1 (docs/localization.md)
    manhattan: bool = False


@dataclass
class Keyframe:
    index: int
    stamp: float
    odom: np.ndarray        # 4x4 T_odom_base at the stamp
    odom_turn: float        # the odometry's heading then, unwrapped (turns counted) [rad]
    cloud: object           # small_gicp.PointCloud in base_link (with covariances)
    n_points: int
    source: object = None   # the cloud it is registered with, cut nearer (source_depth_cut;
                            # None: the cloud itself)

    @property
    def registered(self):
        return self.cloud if self.source is None else self.source


@dataclass
class _OdometryFactor:
    """An odometry factor in the graph: between keyframes i and j, its index in iSAM2, the
    raw step and turn, and the scales it was put in with."""
    i: int
    j: int
    index: int
    T_raw: np.ndarray
    turn: float
    rotation_scale: float
    distance_scale: float


class Slam(Localizer):
    """``T_base_camera``: the depth camera's optical frame in base_link (4x4). Map is fixed
    at the start: map -> odom starts as the identity (odom's origin is the start pose in
    map), as with odometry alone."""

    name = "slam"

    def __init__(self, T_base_camera: np.ndarray, params: Optional[SlamParams] = None):
        import importlib
        import gtsam
        importlib.import_module("small_gicp")   # fail here, not at the first keyframe
        super().__init__()
        self.params = params or SlamParams()
        self.T_base_camera = np.asarray(T_base_camera, float)
        self.keyframes: List[Keyframe] = []
        self.poses: Dict[int, Tuple[float, float, float]] = {}   # keyframe -> (x, y, yaw) in map
        self._gtsam = gtsam
        self._isam = gtsam.ISAM2(gtsam.ISAM2Params())
        self.calibration = OdometryCalibration()
        self.manhattan = ManhattanParams()
        self.correlative = CorrelativeParams()
        self.walls: Optional[float] = None   # the building's wall direction in map (a graph variable)
        self._walls_key = gtsam.symbol("w", 0)
        self._odom_turn = 0.0       # the odometry's heading, unwrapped [rad]
        self.landmarks: Dict[str, List[Tuple[int, np.ndarray]]] = {}   # name -> [(keyframe, T_kf_landmark)]
        self._odometry_factors: List[_OdometryFactor] = []
        self.stats = {"keyframes": 0, "registrations": 0, "registration_failed": 0,
                      "registration_gated": 0, "loops_tried": 0,
                      "loops_accepted": 0, "loops_rejected": 0, "corrections_m": 0.0,
                      "loops_correlative": 0, "loops_correlative_refused": 0,
                      "landmark_loops_tried": 0, "landmark_loops_accepted": 0,
                      "odometry_distance_scale": 1.0, "odometry_rotation_scale": 1.0,   # as calibrated
                      "manhattan_priors": 0, "odometry_factors_recalibrated": 0}

    # ------------------------------------------------------------------ Localizer
    def update(self, stamp: float, T_odom_base: np.ndarray, frame=None) -> None:
        yaw_before = planar_pose(self.T_odom_base)[2]
        super().update(stamp, T_odom_base, frame)
        dyaw = planar_pose(self.T_odom_base)[2] - yaw_before
        self._odom_turn += math.atan2(math.sin(dyaw), math.cos(dyaw))
        self._follow_odometry()
        if frame is None or frame.depth is None:
            return
        if self.keyframes:
            last = self.keyframes[-1]
            d = planar_pose(np.linalg.inv(last.odom) @ self.T_odom_base)
            if (math.hypot(d[0], d[1]) < self.params.keyframe_distance_m
                    and abs(d[2]) < self.params.keyframe_angle_rad):
                return
        self._add_keyframe(stamp, frame)

    def _follow_odometry(self) -> None:
        """map -> odom for the pose now: the latest keyframe's estimate times the odometry
        since it, with the odometry's scales taken out."""
        if not self.keyframes:
            return
        kf = self.keyframes[-1]
        T_since = np.linalg.inv(kf.odom) @ self.T_odom_base
        if self.params.calibrate_odometry:
            T_since = self.calibration.correct(T_since, self._odom_turn - kf.odom_turn)
        self.T_map_odom = planar_matrix(self.poses[kf.index]) @ T_since @ np.linalg.inv(self.T_odom_base)

    # ------------------------------------------------------------------ keyframes
    def _cloud(self, frame, cut_m: float = 0.0):
        """The frame's cloud in base_link (None when too sparse), its size, and the cloud
        it is registered with: the readings nearer than ``max_depth_m - cut_m`` (None: the
        same)."""
        import small_gicp
        p = self.params
        s = max(1, int(p.pixel_step))
        depth = frame.depth[::s, ::s]
        h, w = depth.shape
        v, u = np.mgrid[0:h, 0:w]
        u, v = u.ravel() * s, v.ravel() * s
        z = depth.ravel().astype(np.float64)
        ok = np.isfinite(z) & (z > 0.0) & (z <= p.max_depth_m)
        K = frame.K
        z, u, v = z[ok], u[ok], v[ok]
        pts = np.stack([(u - K[0, 2]) * z / K[0, 0], (v - K[1, 2]) * z / K[1, 1], z], axis=1)
        pts = pts @ self.T_base_camera[:3, :3].T + self.T_base_camera[:3, 3]
        band = (pts[:, 2] >= p.min_height_m) & (pts[:, 2] <= p.max_height_m)
        pts, z = pts[band], z[band]
        if len(pts) < p.min_points:
            return None, len(pts), None
        cloud, _ = small_gicp.preprocess_points(pts, downsampling_resolution=p.voxel_m, num_neighbors=10)
        if cloud.size() < p.min_points:     # a pole, a corner: too few voxels to register on
            return None, cloud.size(), None
        source = None
        near = z <= p.max_depth_m - cut_m if cut_m > 0 else None
        if near is not None and not near.all():
            source, _ = small_gicp.preprocess_points(pts[near], downsampling_resolution=p.voxel_m,
                                                     num_neighbors=10)
            if source.size() < p.min_points:
                source = None
        return cloud, cloud.size(), source

    def _register(self, anchor: Keyframe, around: List[Keyframe], source: Keyframe, guess: np.ndarray,
                  coarse: bool = False, cut: bool = False):
        """``source``'s pose in ``anchor``'s frame (4x4) and its 3x3 planar information,
        aligned to the map of the keyframes ``around`` (at their estimates), or None when it
        did not hold; ``guess``: the initial pose in ``anchor``'s frame; ``coarse``: first
        aligned on a coarser map with a wider pairing, for a guess farther off."""
        import small_gicp
        p = self.params
        cloud = source.registered if cut else source.cloud
        T_anchor_map = np.linalg.inv(planar_matrix(self.poses[anchor.index]))

        def voxel_map(size):
            m = small_gicp.GaussianVoxelMap(size)
            for kf in around:
                if kf.cloud is not None:
                    m.insert(kf.cloud, T_anchor_map @ planar_matrix(self.poses[kf.index]))
            return m

        local = voxel_map(p.local_voxel_m)
        if coarse and p.loop_coarse_voxel_m > 0:
            c = small_gicp.align(voxel_map(p.loop_coarse_voxel_m), cloud, init_T_target_source=guess,
                                 max_correspondence_distance=p.loop_coarse_correspondence_m, max_iterations=30)
            if c.converged:
                guess = np.asarray(c.T_target_source, float)
        r = small_gicp.align(local, cloud, init_T_target_source=guess,
                             max_correspondence_distance=p.max_correspondence_m, max_iterations=30)
        # not converged in max_iterations: measured to be off (gdc_3ne: 15 cm median), dropped
        if not r.converged or r.num_inliers < p.min_inlier_fraction * cloud.size():
            return None
        H = np.asarray(r.H, float)
        # small_gicp's tangent is (rx, ry, rz, tx, ty, tz); keep (tx, ty, rz), marginalize the rest
        keep, drop = [3, 4, 2], [0, 1, 5]
        Hkk, Hkd, Hdd = H[np.ix_(keep, keep)], H[np.ix_(keep, drop)], H[np.ix_(drop, drop)]
        info = Hkk - Hkd @ np.linalg.solve(Hdd + 1e-9 * np.eye(3), Hkd.T)
        info = 0.5 * (info + info.T) * p.information_scale
        w, V = np.linalg.eigh(info)
        info = (V * np.maximum(w, 1e-6)) @ V.T
        return np.asarray(r.T_target_source, float), info

    def _odometry_sigmas(self, d: Tuple[float, float, float]) -> np.ndarray:
        p = self.params
        dist, ang = math.hypot(d[0], d[1]), abs(d[2])
        fx, fy, fth = p.odom_sigma_floor
        return np.array([max(fx, p.odom_distance_sigma * dist), max(fy, p.odom_distance_sigma * dist),
                         max(fth, p.odom_rotation_sigma * ang + p.odom_heading_per_m * dist)])

    def _disagrees(self, T_odo: np.ndarray, T_reg: np.ndarray, odo_sigmas: np.ndarray) -> bool:
        """A registration farther from the (calibrated) odometry's step than both their
        errors allow: its Mahalanobis distance over the odometry's sigmas and the
        registrations' own floor beyond ``registration_gate_chi2``."""
        p = self.params
        if p.registration_gate_chi2 <= 0:
            return False
        r = np.array(planar_pose(np.linalg.inv(T_odo) @ T_reg))
        var = np.square(odo_sigmas) + np.square(p.registration_sigma_floor)
        return float(r @ (r / var)) > p.registration_gate_chi2

    def _between(self, i: int, j: int, T: np.ndarray, noise):
        g = self._gtsam
        x, y, th = planar_pose(T)
        return g.BetweenFactorPose2(i, j, g.Pose2(x, y, th), noise)

    def _add_keyframe(self, stamp: float, frame) -> None:
        g = self._gtsam
        cut = 0.0
        T_raw = np.linalg.inv(self.keyframes[-1].odom) @ self.T_odom_base if self.keyframes else None
        if T_raw is not None and self.params.source_depth_cut:
            ahead = T_raw[0, 3]                      # base x: the camera's axis
            cut = ahead + self.params.local_voxel_m if ahead > 0 else 0.0
        cloud, n, source = self._cloud(frame, cut)
        if cloud is None and self.keyframes:
            return   # nothing to register: wait for a frame with depth
        k = len(self.keyframes)
        kf = Keyframe(k, float(stamp), self.T_odom_base.copy(), self._odom_turn, cloud, n, source)
        graph, values = g.NonlinearFactorGraph(), g.Values()
        pose_now = planar_pose(self.T_map_odom @ self.T_odom_base)   # the odometry's prediction
        if k == 0:
            graph.add(g.PriorFactorPose2(0, g.Pose2(*pose_now),
                                         g.noiseModel.Diagonal.Sigmas(np.array([1e-4, 1e-4, 1e-5]))))
        else:
            prev = self.keyframes[-1]
            T_odo = (self.calibration.correct(T_raw, kf.odom_turn - prev.odom_turn)
                     if self.params.calibrate_odometry else T_raw)
            d = planar_pose(T_odo)
            sig = self._odometry_sigmas(d)
            # its index: its place in this graph until iSAM2 gives it one (below)
            odometry = _OdometryFactor(prev.index, k, graph.size(), T_raw, kf.odom_turn - prev.odom_turn,
                                       self.calibration.rotation_scale, self.calibration.distance_scale)
            graph.add(self._between(prev.index, k, T_odo, g.noiseModel.Diagonal.Sigmas(sig)))
            self.stats["registrations"] += 1
            around = self.keyframes[-self.params.local_map_keyframes:]
            reg = (self._register(prev, around, kf, T_odo, cut=True)
                   if cloud is not None and any(a.cloud is not None for a in around) else None)
            if reg is None:
                self.stats["registration_failed"] += 1
            else:
                T, info = reg
                self.calibration.observe(T_raw, T, info)   # every one: the median sorts them
                self.stats["odometry_distance_scale"] = round(self.calibration.distance_scale, 5)
                self.stats["odometry_rotation_scale"] = round(self.calibration.rotation_scale, 5)
                if self._disagrees(T_odo, T, sig):
                    self.stats["registration_gated"] += 1
                else:
                    noise = g.noiseModel.Robust.Create(g.noiseModel.mEstimator.Huber.Create(1.345),
                                                       g.noiseModel.Gaussian.Information(info))
                    graph.add(self._between(prev.index, k, T, noise))
            xp = self.poses[prev.index]
            pose_now = planar_pose(planar_matrix(xp) @ T_odo)
        values.insert(k, g.Pose2(*pose_now))
        self.keyframes.append(kf)
        self.stats["keyframes"] += 1
        if k > 0 and cloud is not None:
            self._loop_closures(kf, pose_now, graph)
        if cloud is not None and self.params.manhattan:
            self._wall_heading(k, pose_now, cloud, graph, values)
        result = self._isam.update(graph, values)
        if k > 0:
            odometry.index = result.getNewFactorsIndices()[odometry.index]
            self._odometry_factors.append(odometry)
            self._recalibrate()
        before = self.poses.get(k - 1)
        self._read_estimate()
        if before is not None:
            self.stats["corrections_m"] = round(max(self.stats["corrections_m"], math.hypot(
                before[0] - self.poses[k - 1][0], before[1] - self.poses[k - 1][1])), 4)
        self._follow_odometry()

    def _recalibrate(self) -> None:
        """Put the odometry factors whose scales are more than ``recalibrate_tolerance``
        off the calibration's now in again with its scales: the first steps went in before
        it had warmed up (gdc_3ne seed 1: 3.5 turns in the first 50 s, 3 % off)."""
        p, cal = self.params, self.calibration
        if not p.calibrate_odometry or p.recalibrate_tolerance <= 0:
            return
        rot, dist = cal.rotation_scale, cal.distance_scale
        stale = [f for f in self._odometry_factors
                 if abs(f.rotation_scale - rot) > p.recalibrate_tolerance
                 or abs(f.distance_scale - dist) > p.recalibrate_tolerance]
        if not stale:
            return
        g = self._gtsam
        graph = g.NonlinearFactorGraph()
        for f in stale:
            T = cal.correct(f.T_raw, f.turn)
            graph.add(self._between(f.i, f.j, T, g.noiseModel.Diagonal.Sigmas(
                self._odometry_sigmas(planar_pose(T)))))
        result = self._isam.update(graph, g.Values(), [f.index for f in stale])
        for f, index in zip(stale, result.getNewFactorsIndices()):
            f.index, f.rotation_scale, f.distance_scale = index, rot, dist
        self.stats["odometry_factors_recalibrated"] += len(stale)

    def _wall_heading(self, k: int, pose_now, cloud, graph, values) -> None:
        """Keyframe k's heading from its walls (:mod:`.manhattan`): a factor (Cauchy kernel,
        the position free) between the building's wall direction, a variable of the graph
        (a Pose2 whose heading is it), and the keyframe."""
        p = self.manhattan
        phi = wall_direction(np.asarray(cloud.covs()), p)
        if phi is None:
            return
        g = self._gtsam
        if self.walls is None:           # its first guess; estimated with every keyframe after
            self.walls = pose_now[2] + phi
            values.insert(self._walls_key, g.Pose2(0.0, 0.0, self.walls))
            graph.add(g.PriorFactorPose2(self._walls_key, g.Pose2(0.0, 0.0, self.walls),
                                         g.noiseModel.Diagonal.Sigmas(np.array([1e-3, 1e-3, 10.0]))))
        rel = relative_heading(phi, pose_now[2], self.walls)
        off = rel - (pose_now[2] - self.walls)
        if abs(math.atan2(math.sin(off), math.cos(off))) > p.window_rad:
            return
        c, s = math.cos(self.walls), math.sin(self.walls)
        x, y = c * pose_now[0] + s * pose_now[1], -s * pose_now[0] + c * pose_now[1]   # position: free
        noise = g.noiseModel.Robust.Create(g.noiseModel.mEstimator.Cauchy.Create(1.0),
                                           g.noiseModel.Diagonal.Sigmas(np.array([1e3, 1e3, p.sigma_rad])))
        graph.add(g.BetweenFactorPose2(self._walls_key, k, g.Pose2(x, y, rel), noise))
        self.stats["manhattan_priors"] += 1

    def _read_estimate(self) -> None:
        est = self._isam.calculateEstimate()
        for kf in self.keyframes:
            p = est.atPose2(kf.index)
            self.poses[kf.index] = (p.x(), p.y(), p.theta())
        if self.walls is not None:
            self.walls = est.atPose2(self._walls_key).theta()

    def _loop_closures(self, kf: Keyframe, pose_now, graph) -> None:
        p = self.params
        cands = []
        for old in self.keyframes[:max(0, kf.index - p.loop_min_gap)]:
            if old.cloud is None:
                continue
            xo = self.poses[old.index]
            dist = math.hypot(xo[0] - pose_now[0], xo[1] - pose_now[1])
            if dist <= p.loop_radius_m:
                cands.append((dist, old))
        for _, old in sorted(cands, key=lambda c: c[0])[:p.loop_max_candidates]:
            self.stats["loops_tried"] += 1
            guess = np.linalg.inv(planar_matrix(self.poses[old.index])) @ planar_matrix(pose_now)
            lo = max(0, old.index - p.local_map_keyframes // 2)
            around = self.keyframes[lo:lo + p.local_map_keyframes]
            start = self._correlative_match(old, around, kf, guess)[0] if p.loop_correlative else None
            reg = self._register(old, around, kf, guess if start is None else start, coarse=True)
            if reg is None:
                self.stats["loops_rejected"] += 1
                continue
            T, info = reg
            if start is not None and self._strays(start, T):
                self.stats["loops_rejected"] += 1
                continue
            corr = np.linalg.inv(guess) @ T
            dx, dy, dth = planar_pose(corr)
            if math.hypot(dx, dy) > p.loop_max_correction_m or abs(dth) > p.loop_max_correction_rad:
                self.stats["loops_rejected"] += 1
                continue
            self.stats["loops_accepted"] += 1
            graph.add(self._loop_factor(old.index, kf.index, T, info))

    def _correlative_match(self, anchor: Keyframe, around: List[Keyframe], source: Keyframe,
                           guess: np.ndarray) -> Tuple[Optional[np.ndarray], str]:
        """``source``'s pose in ``anchor``'s frame (4x4) by a correlative scan match of its
        floor-plane points to those of ``around`` (at their estimates) near ``guess``, or
        None and why (too few points, a poor or an ambiguous match)."""
        T_anchor_map = np.linalg.inv(planar_matrix(self.poses[anchor.index]))
        target = []
        for a in around:
            if a.cloud is not None:
                T = T_anchor_map @ planar_matrix(self.poses[a.index])
                pts = np.asarray(a.cloud.points())[:, :3]
                target.append(floor_points(pts @ T[:3, :3].T + T[:3, 3], self.correlative))
        source = floor_points(np.asarray(source.cloud.points()), self.correlative)
        m, why = match(np.vstack(target), source, planar_pose(guess), self.correlative)
        if m is None:
            self.stats["loops_correlative_refused"] += 1
            return None, why
        self.stats["loops_correlative"] += 1
        return planar_matrix(m.pose), ""

    def _strays(self, start: np.ndarray, T: np.ndarray) -> bool:
        """VGICP ended farther from the correlative match it started at than
        ``loop_correlative_agree``: not the match's basin."""
        p = self.params
        dx, dy, dth = planar_pose(np.linalg.inv(start) @ T)
        return math.hypot(dx, dy) > p.loop_correlative_agree_m or abs(dth) > p.loop_correlative_agree_rad

    def _loop_factor(self, i: int, j: int, T: np.ndarray, info: np.ndarray):
        """A loop closure between keyframes i and j: the registration's pose and
        information, under a Cauchy kernel (a wrong match weighs little)."""
        g = self._gtsam
        return self._between(i, j, T, g.noiseModel.Robust.Create(
            g.noiseModel.mEstimator.Cauchy.Create(1.0), g.noiseModel.Gaussian.Information(info)))

    def landmark(self, name: str, position, normal, anchor: Optional[Anchor]) -> Optional[str]:
        """A placard's text seen at ``position``/``normal`` (map, on ``anchor``). Seen before
        from a keyframe at least ``loop_min_gap`` older, the two sightings give the keyframes'
        relative pose (a loop closure proposed wherever the estimate has drifted to); the
        new keyframe's cloud is matched to the old one's map around that guess (with
        ``loop_correlative``: correlatively, refused where ambiguous, VGICP refining it),
        the registration must converge within ``landmark_max_correction`` of the guess,
        and the factor (Cauchy kernel, the registration's information) goes into the graph.
        Two doors of one lab read the same: the registration is what tells them apart."""
        p = self.params
        if not name or anchor is None or anchor[0] not in self.poses:
            return None
        k, then = anchor
        yaw = math.atan2(float(normal[1]), float(normal[0]))
        T_k_lm = np.linalg.inv(planar_matrix(then)) @ planar_matrix((float(position[0]), float(position[1]), yaw))
        seen = self.landmarks.setdefault(name, [])
        old = [(i, T) for i, T in seen if k - i >= p.loop_min_gap]
        seen.append((k, T_k_lm))
        if not p.landmark_loops or not old or self.keyframes[k].cloud is None:
            return None
        g = self._gtsam
        i, T_i_lm = old[0]                 # the first sighting: the least drifted
        guess = T_i_lm @ np.linalg.inv(T_k_lm)    # keyframe k in keyframe i's frame
        self.stats["landmark_loops_tried"] += 1
        lo = max(0, i - p.local_map_keyframes // 2)
        around = self.keyframes[lo:lo + p.local_map_keyframes]
        if p.loop_correlative:
            # the sightings' guess is as good as the placard's fitted normal (degrees): an
            # exhaustive match around it, where it is unambiguous, is where VGICP starts
            start, why = self._correlative_match(self.keyframes[i], around, self.keyframes[k], guess)
            if start is None:
                return f"'{name}' seen again: keyframes {i} and {k} not matched ({why})"
        else:
            start = guess
        reg = self._register(self.keyframes[i], around, self.keyframes[k], start)
        if reg is None:
            return f"'{name}' seen again: keyframes {i} and {k} did not register"
        T, info = reg
        if p.loop_correlative and self._strays(start, T):
            return f"'{name}' seen again: keyframes {i} and {k} registered away from their match"
        dx, dy, dth = planar_pose(np.linalg.inv(guess) @ T)
        if math.hypot(dx, dy) > p.landmark_max_correction_m or abs(dth) > p.landmark_max_correction_rad:
            return f"'{name}' seen again: keyframes {i} and {k} registered {math.hypot(dx, dy):.2f} m from its guess"
        before = planar_matrix(self.poses[k])
        graph = g.NonlinearFactorGraph()
        graph.add(self._loop_factor(i, k, T, info))
        self._isam.update(graph, g.Values())
        self._isam.update()
        self._read_estimate()
        self._follow_odometry()
        self.stats["landmark_loops_accepted"] += 1
        moved = planar_pose(np.linalg.inv(before) @ planar_matrix(self.poses[k]))
        return (f"'{name}' seen again: loop closed between keyframes {i} and {k}; keyframe {k} moved "
                f"{math.hypot(moved[0], moved[1]):.2f} m, {math.degrees(moved[2]):+.1f} deg")

    def anchor(self) -> Optional[Anchor]:
        """The latest keyframe and its pose now: the estimate is that pose times the
        odometry since it (None before the first keyframe)."""
        if not self.keyframes:
            return None
        k = self.keyframes[-1].index
        return k, self.poses[k]

    def anchor_pose(self, key: int) -> Optional[Pose2]:
        return self.poses.get(key)

    def keyframe_poses(self) -> List[Tuple[float, Tuple[float, float, float]]]:
        """(stamp, (x, y, yaw) in map) of every keyframe as the graph has it now."""
        return [(kf.stamp, self.poses[kf.index]) for kf in self.keyframes]
