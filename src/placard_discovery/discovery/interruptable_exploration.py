"""Interruptable Frontier Exploration, IFE (the paper, Sec. "IFE Discovery", Algorithm 2).

Frontier exploration runs; every camera frame goes through the passive detector. When a
placard is detected, exploration is interrupted, a viewpoint in front of the placard is
chosen from the depth inside the detection box (GetWaypoint, :mod:`.viewpoint`), the
robot drives there facing the placard, the active scan reads and localizes it, the
observations go into the semantic map, and exploration resumes.

Beyond the paper, so that the robot does not loop on one placard:

- a detection whose plane lies within ``revisit_radius_m`` of a registered placard does
  not interrupt again;
- nor does one near a placard already attempted ``max_attempts`` times (a failed drive or
  an unreadable scan may be retried once from a later, different view: the retry's
  viewpoint lies at least ``retry_view_change_m`` from every viewpoint a scan of it read
  nothing from, further along the normal or turned from it; on floor_d3, seed 0, at
  aa76e4d, 2.101C, half hidden by a door leaf, was rejected as cut and retried 0.1 s later
  from the same spot, which spent both attempts);
- a placard for which no viewpoint is free yet (seen from afar, the space in front of it
  not mapped yet) is not an attempt: it is looked at again ``viewpoint_retry_s`` later,
  when the robot has come nearer (counting it as an attempt lost 5 of 25 placards on
  gdc_3ne, seed 0: two detections 0.2 s apart spent both attempts);
- nor is a drive that fails before the robot has moved (``unmoved_m``; the planner found
  no path to a free viewpoint, e.g. one in a pocket the map does not connect yet): the
  placard is looked at again ``viewpoint_retry_s`` later, as above (on gdc_3ne, seed 0,
  3.502 was lost so: two unreachable viewpoints 0.2 s apart spent both attempts, and
  the robot passed 0.6 m from it half a minute later);
- a placard seen but never looked at (no viewpoint was free while exploring, or the drive
  failed) is visited when exploration is done, nearest first, from a viewpoint on the
  final costmap (``sweep``): on gdc_3ne, seed 0, a placard seen from a corridor the
  robot then left for good was lost otherwise;
- when nothing along the normal is free, GetWaypoint also tries directions turned by
  ``oblique_deg`` from it (:func:`~.viewpoint.choose_viewpoint`), and then, when the mapped
  wall at the placard lies more than 20 degrees off the fitted plane, the same search
  along the map's normal (``map_normal``; :func:`~.viewpoint.map_normal_planes`);
- detections farther than ``max_range_m`` (depth too noisy to fit a plane) wait until the
  robot is closer; a placard seen only from that far is remembered, and the sweep visits
  it when exploration is done (on gdc_3ne, seed 0, with the explorer re-planning once a
  goal's frontier was seen, 3.516B was seen only from that far and lost); so is one
  detected only while IFE drives to or scans another placard;
- with ``confirm_frames`` > 1, a placard must be detected at the same place in that many
  frames within ``confirm_window_s`` before it interrupts (a detector run at a low
  threshold for recall then costs few false interrupts).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import List, Optional, Tuple

import numpy as np

from placard_discovery.discovery.port import DiscoveryPort, Strategy
from placard_discovery.records import Detection, Frame
from placard_discovery.discovery.viewpoint import (MIN_WALL_NORMAL_XY, PlaneFit, Viewpoint, box_cloud,
                                                   choose_viewpoint, fit_plane, map_normal_planes)


@dataclass
class IFEParams:
    min_dist_m: float = 0.8          # nearest viewing distance tried [m]
    max_dist_m: float = 1.6          # farthest viewing distance tried [m]
    revisit_radius_m: float = 0.6    # detections this close to a known placard are ignored [m]
    max_attempts: int = 2            # interrupts per placard at most
    max_range_m: float = 4.0         # detections farther than this wait [m]
    min_inlier_ratio: float = 0.5    # plane fit quality needed to trust the box's depth
    confirm_frames: int = 1          # frames that must see a placard (within revisit_radius_m)
    confirm_window_s: float = 2.0    # ... within this time before it interrupts [s]
    viewpoint_retry_s: float = 3.0   # no free or reachable viewpoint yet: look again after [s]
    retry_view_change_m: float = 0.3  # a retry after a scan that read nothing: this far from it [m]
    unmoved_m: float = 0.1           # a failed drive that moved the robot less is no attempt [m]
    sweep: bool = True               # exploration done: visit placards seen but never scanned
    # no viewpoint free along the normal: try directions turned this far from it [deg]
    oblique_deg: Tuple[float, ...] = (15.0, 30.0)
    # still none: search along the normal of the mapped wall at the placard as well
    map_normal: bool = True

    ROS_NAMES = {"oblique_deg": "oblique_angles"}   # the node's parameter names (placard_discovery.params)


@dataclass
class Attempt:
    """A placard the strategy interrupted for (or could find no viewpoint for)."""

    position: np.ndarray             # plane centre, map [m]
    count: int = 0                   # interrupts for it
    registered: bool = False
    searches: int = 0                # viewpoint searches that found none
    retry_at: float = -math.inf      # no viewpoint search before this stamp [s]
    plane: Optional[PlaneFit] = None  # the latest plane fit of its detections
    scanned: bool = False            # a scan was made from one of its viewpoints
    far_only: bool = False           # only sighted so far (beyond max_range_m, or while busy): no interrupt yet
    unread_from: List[Tuple[float, float]] = field(default_factory=list)  # viewpoints whose scan read nothing


class InterruptableFrontierExploration(Strategy):
    """The IFE strategy; see the module docstring. Drive it with on_detections,
    on_drive_result and tick (port.py)."""

    name = "ife"

    def __init__(self, port: DiscoveryPort, params: Optional[IFEParams] = None):
        super().__init__(port)           # states: exploring | approaching | done
        self.params = params or IFEParams()
        self.attempts: List[Attempt] = []
        self._sightings: List[tuple] = []  # (stamp, plane centre) of recent candidates
        self._target: Optional[Attempt] = None
        self._viewpoint: Optional[Viewpoint] = None
        self._drive_from: Tuple[float, float] = (math.nan, math.nan)   # robot (x, y) at the drive's start
        self._sweep_visit = False          # the drive is a visit after exploration
        self.n_sweep_visits = 0            # placards visited after exploration (sweep)
        self._drops: dict = {}             # (reason, (x, y) to 0.1 m or None) -> detections dropped

    def stats(self) -> dict:
        """Placards attempted (each with its bounded tries) and sweep visits after exploration."""
        far = sum(a.far_only and a.count == 0 for a in self.attempts)
        return {"placard_attempts": len(self.attempts) - far, "far_sightings": far,
                "sweep_visits": self.n_sweep_visits}

    def attempt_records(self) -> List[dict]:
        """Each attempt as a plain dict (for the evaluation's placard fates)."""
        return [{"position": [round(float(v), 3) for v in a.position[:2]], "count": a.count,
                 "searches": a.searches, "scanned": a.scanned, "registered": a.registered,
                 "far_only": a.far_only}
                for a in self.attempts]

    def detection_drops(self) -> List[dict]:
        """Detections that did not interrupt: reason (busy: IFE was on its way to or
        scanning another; no_plane, low_inliers, not_a_wall, registered, far, attempted,
        retry_wait, unconfirmed), where (x, y) [m] to 0.1 m (None: no depth in the box),
        how many."""
        return [{"reason": r, "position": None if xy is None else list(xy), "count": n}
                for (r, xy), n in sorted(self._drops.items(), key=lambda kv: (kv[0][0], str(kv[0][1])))]

    # -- events ---------------------------------------------------------------------------
    def tick(self) -> None:
        if self.state == "exploring" and self.port.exploration_done():
            if self.params.sweep and self._sweep_next():
                return
            self.state = "done"
            self.port.log(f"ife: exploration done; {self.n_interrupts} interrupts, "
                          f"{self.n_sweep_visits} visits after exploration, "
                          f"{len(self.port.registered_positions())} placards registered")

    def on_detections(self, frame: Frame, detections: List[Detection]) -> None:
        if not detections:
            return
        if self.state != "exploring":    # approaching or scanning another placard
            for det in detections:
                self._sighting_while_busy(frame, det)
            return
        p = self.params
        camera_xyz = frame.T_map_camera[:3, 3]
        registered = self.port.registered_positions()
        for det in sorted(detections, key=lambda d: -d.score):
            cloud = box_cloud(frame.depth, det.box, frame.K, frame.T_map_camera)
            plane = fit_plane(cloud, camera_xyz)
            if plane is None or plane.inlier_ratio < p.min_inlier_ratio:
                self._drop("no_plane" if plane is None else "low_inliers", cloud, plane)
                continue
            if np.linalg.norm(plane.normal[:2]) < MIN_WALL_NORMAL_XY:
                self._drop("not_a_wall", cloud, plane)
                continue   # a fit across floor or door frame, not the placard's wall: no viewpoint
            far = np.linalg.norm(plane.centre - camera_xyz) > p.max_range_m
            if self._near_any(plane.centre, registered):
                self._drop("registered", cloud, plane)
                continue
            attempt = self._attempt_near(plane.centre)
            if far:
                if attempt is None:   # remembered for the sweep, in case it is never seen nearer
                    self.attempts.append(Attempt(position=plane.centre.copy(), plane=plane, far_only=True))
                self._drop("far", cloud, plane)
                continue
            if attempt is not None and (attempt.registered or attempt.count >= p.max_attempts
                                        or frame.stamp < attempt.retry_at):
                self._drop("attempted" if attempt.registered or attempt.count >= p.max_attempts
                           else "retry_wait", cloud, plane)
                continue
            if not self._confirmed(frame.stamp, plane.centre):
                self._drop("unconfirmed", cloud, plane)
                continue
            if attempt is None:
                attempt = Attempt(position=plane.centre.copy())
                self.attempts.append(attempt)
            attempt.plane = plane
            attempt.far_only = False
            viewpoint = self._find_viewpoint(attempt)
            if viewpoint is None:
                attempt.searches += 1
                attempt.retry_at = frame.stamp + p.viewpoint_retry_s
                self.port.log(f"ife: no free viewpoint yet for the placard at "
                              f"({plane.centre[0]:.2f}, {plane.centre[1]:.2f}), normal "
                              f"({plane.normal[0]:.2f}, {plane.normal[1]:.2f}) (search {attempt.searches})")
                continue
            if self._interrupt(attempt, viewpoint):
                attempt.count += 1
            else:                     # refused (the start turn first) or failed: later
                attempt.retry_at = frame.stamp + 1.0
            return

    def on_drive_result(self, success: bool, reason: str = "") -> None:
        if self.state != "approaching":
            return
        target = self._target
        if success:
            target.scanned = True
            observations = self.scan_and_register()
            near = [o for o in observations
                    if np.linalg.norm(o.position - target.position) < self.params.revisit_radius_m]
            target.registered = bool(near)
            if not near:
                target.unread_from.append((self._viewpoint.x, self._viewpoint.y))
            self.port.log(f"ife: scanned: {[o.text for o in observations]}"
                          + ("" if near else " (not the placard that interrupted)"))
        else:
            x, y, _ = self.port.robot_pose()
            moved = math.hypot(x - self._drive_from[0], y - self._drive_from[1])
            if moved < self.params.unmoved_m and not self._sweep_visit:
                # nothing was spent: as when no viewpoint was free, look again later
                target.count -= 1
                target.searches += 1
                target.retry_at = self.port.now() + self.params.viewpoint_retry_s
                self.port.log(f"ife: viewpoint not reachable from here ({reason}); looked at again "
                              f"in {self.params.viewpoint_retry_s:.0f} s (search {target.searches})")
            else:
                self.port.log(f"ife: viewpoint not reached ({reason})")
        self._target = self._viewpoint = None
        self._sweep_visit = False
        self.state = "exploring"
        self.port.resume_exploration()   # after a visit too: the explorer looks again

    # -- internals ------------------------------------------------------------------------
    def _sighting_while_busy(self, frame: Frame, det: Detection) -> None:
        """A detection while IFE drives to or scans another placard does not interrupt;
        one on a wall, not near a registered placard or an attempt, is remembered as a
        sighting (as one from afar) for the sweep, in case exploration never shows it
        again (office_small seed 0: 2.404 and 2.405 were boxed in the first minute only
        while IFE was busy)."""
        cloud = box_cloud(frame.depth, det.box, frame.K, frame.T_map_camera)
        plane = fit_plane(cloud, frame.T_map_camera[:3, 3])
        self._drop("busy", cloud, plane)
        if plane is None or plane.inlier_ratio < self.params.min_inlier_ratio or \
                np.linalg.norm(plane.normal[:2]) < MIN_WALL_NORMAL_XY:
            return
        if self._near_any(plane.centre, self.port.registered_positions()) or \
                self._attempt_near(plane.centre) is not None:
            return
        self.attempts.append(Attempt(position=plane.centre.copy(), plane=plane, far_only=True))

    def _drop(self, reason: str, cloud: np.ndarray, plane) -> None:
        """Count a detection that did not interrupt, by reason, where it was (the plane's
        centre, or the box cloud's median): the evaluation names, for a placard detected
        and never attempted, what stopped it (:meth:`detection_drops`)."""
        if plane is not None:
            where = plane.centre[:2]
        elif len(cloud):
            where = np.median(np.asarray(cloud)[:, :2], axis=0)
        else:
            where = None
        key = (reason, None if where is None else (round(float(where[0]), 1), round(float(where[1]), 1)))
        self._drops[key] = self._drops.get(key, 0) + 1

    def _confirmed(self, stamp: float, centre: np.ndarray) -> bool:
        """Record a sighting; True once confirm_frames sightings (this one included) of
        frames within the window lie within revisit_radius_m of each other."""
        p = self.params
        if p.confirm_frames <= 1:
            return True
        self._sightings = [(t, c) for t, c in self._sightings if stamp - t <= p.confirm_window_s]
        frames = {t for t, c in self._sightings if np.linalg.norm(c - centre) < p.revisit_radius_m}
        self._sightings.append((stamp, centre.copy()))
        return len(frames - {stamp}) + 1 >= p.confirm_frames

    def _find_viewpoint(self, attempt: Attempt) -> Optional[Viewpoint]:
        """GetWaypoint's search along the attempt's fitted normal (and turned from it); when
        none is free, along the mapped wall's normal (``map_normal``). A viewpoint within
        ``retry_view_change_m`` of one the attempt's scans read nothing from is not free."""
        p = self.params
        plane, unread = attempt.plane, attempt.unread_from

        def is_free(x: float, y: float) -> bool:
            return (all(math.hypot(x - ux, y - uy) >= p.retry_view_change_m for ux, uy in unread)
                    and self.port.is_free(x, y))

        viewpoint = choose_viewpoint(plane, is_free, p.min_dist_m, p.max_dist_m, p.oblique_deg)
        if viewpoint is not None or not p.map_normal:
            return viewpoint
        costmap = self.port.costmap()
        for mapped in (map_normal_planes(plane, costmap) if costmap is not None else []):
            viewpoint = choose_viewpoint(mapped, is_free, p.min_dist_m, p.max_dist_m, p.oblique_deg)
            if viewpoint is not None:
                self.port.log(f"ife: no free viewpoint along the fitted normal ({plane.normal[0]:.2f}, "
                              f"{plane.normal[1]:.2f}) of the placard at ({plane.centre[0]:.2f}, "
                              f"{plane.centre[1]:.2f}); the mapped wall's ({mapped.normal[0]:.2f}, "
                              f"{mapped.normal[1]:.2f}) gives {viewpoint.describe()}")
                return viewpoint
        return None

    def _sweep_next(self) -> bool:
        """Exploration is done: drive to the nearest placard seen but never scanned that
        has attempts left and a free viewpoint on the final costmap (True), giving up on
        those with none; False when no such placard is left."""
        p = self.params
        registered = self.port.registered_positions()
        x, y, _ = self.port.robot_pose()
        pending = [a for a in self.attempts
                   if not a.registered and not a.scanned and a.count < p.max_attempts
                   and a.plane is not None and not self._near_any(a.position, registered)]
        pending.sort(key=lambda a: math.hypot(a.position[0] - x, a.position[1] - y))
        for attempt in pending:
            viewpoint = self._find_viewpoint(attempt)
            if viewpoint is None:
                attempt.count = p.max_attempts
                n = attempt.plane.normal
                self.port.log(f"ife: no free viewpoint on the final map for the placard at "
                              f"({attempt.position[0]:.2f}, {attempt.position[1]:.2f}), normal "
                              f"({n[0]:.2f}, {n[1]:.2f}): given up")
                continue
            attempt.count += 1
            self.n_sweep_visits += 1
            self._target, self._viewpoint = attempt, viewpoint
            self._sweep_visit = True
            self.state = "approaching"
            # held for the drive, so that a frontier reopening meanwhile sends no goal
            self.port.interrupt_exploration(f"visit of the placard at ({attempt.position[0]:.2f}, "
                                            f"{attempt.position[1]:.2f})")
            self.port.log(f"ife: exploration done, visiting the placard seen at "
                          f"({attempt.position[0]:.2f}, {attempt.position[1]:.2f}): viewpoint "
                          f"{viewpoint.describe()}")
            self.port.drive_to(viewpoint.x, viewpoint.y, viewpoint.yaw)
            return True
        return False

    def _near_any(self, position: np.ndarray, points) -> bool:
        """True when ``position`` lies within revisit_radius_m of one of ``points``."""
        return any(np.linalg.norm(position - q) < self.params.revisit_radius_m for q in points)

    def _attempt_near(self, position: np.ndarray) -> Optional[Attempt]:
        best, best_d = None, self.params.revisit_radius_m
        for a in self.attempts:
            d = float(np.linalg.norm(a.position - position))
            if d < best_d:
                best, best_d = a, d
        return best

    def _interrupt(self, attempt: Attempt, viewpoint: Viewpoint) -> bool:
        """Interrupt exploration and drive to the viewpoint; False when the interrupt was
        refused or failed (not held, so no drive)."""
        x, y = viewpoint.placard_xy
        reason = f"placard at ({x:.2f}, {y:.2f})"
        if not self.port.interrupt_exploration(reason):
            return False
        self.n_interrupts += 1
        self._target, self._viewpoint = attempt, viewpoint
        self.state = "approaching"
        self.port.log(f"ife: interrupt #{self.n_interrupts}: {reason}, viewpoint "
                      f"{viewpoint.describe()}")
        self._drive_from = self.port.robot_pose()[:2]
        self.port.drive_to(viewpoint.x, viewpoint.y, viewpoint.yaw)
        return True
