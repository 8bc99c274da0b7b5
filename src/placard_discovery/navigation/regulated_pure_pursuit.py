"""Regulated pure pursuit path following (Macenski, Singh, Martin & Gines, "Regulated Pure
Pursuit for Robot Path Tracking", Autonomous Robots 2023; pure pursuit: Coulter 1992).

Each tick: find the closest point of the path ahead of the last one, take the point a
lookahead distance further along it (the lookahead grows with speed), steer on the arc
through it (curvature 2 y / L^2 in the robot frame). The linear speed is regulated down
on tight arcs (radius below ``regulated_min_radius_m``), near obstacles (clearance below
``slow_clearance_m``) and towards the goal (remaining path below ``approach_dist_m``);
turns larger than ``rotate_to_heading_angle_rad`` are made in place. Commands respect
|v| <= max_linear_vel, |w| <= max_angular_vel and the acceleration limits. The next
motion is checked for collision against the costmap (the robot disc swept along the
predicted arc); when it would collide, shorter lookaheads are tried (they follow the
collision-free path more tightly) and, failing those, the robot stops and reports it.
Look before sweeping (``look_before_sweep``): a motion whose disc would sweep unknown cells
the camera does not see now (beside the robot on an arc: a depth camera sees only ahead,
and nothing nearer than its minimum range) is not taken; the robot stops and turns in
place towards the nearest of them first, so that they are mapped, or, nearer than the
camera's minimum range, count as obstacles (LocalCostmap's blind sector).
At the goal position the robot rotates in place to the goal yaw; it is done when within
``xy_goal_tolerance_m`` and ``yaw_goal_tolerance_rad``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional, Tuple

import numpy as np

from placard_discovery.navigation.local_costmap import LocalCostmap, integrate_unicycle
from placard_discovery.robot import (MAX_ANGULAR_ACCEL, MAX_ANGULAR_VEL, MAX_LINEAR_ACCEL, MAX_LINEAR_VEL,
                                     RADIUS_M)


def wrap_angle(a: float) -> float:
    """a wrapped to (-pi, pi] [rad]."""
    return math.atan2(math.sin(a), math.cos(a))


@dataclass
class ControllerParams:
    max_linear_vel: float = MAX_LINEAR_VEL        # [m/s] (placard_discovery.robot)
    max_angular_vel: float = MAX_ANGULAR_VEL      # [rad/s]
    max_linear_accel: float = MAX_LINEAR_ACCEL    # [m/s^2]
    max_angular_accel: float = MAX_ANGULAR_ACCEL  # [rad/s^2]
    lookahead_time_s: float = 1.5        # lookahead = speed * this, clamped to [min, max]
    min_lookahead_m: float = 0.3
    max_lookahead_m: float = 0.9
    rotate_to_heading_angle_rad: float = 0.785  # turn in place above this heading error
    rotate_gain: float = 2.0             # w = gain * error in in-place rotations [1/s]
    min_rotate_vel: float = 0.15         # slowest in-place rotation [rad/s]
    regulated_min_radius_m: float = 0.9  # slow on arcs tighter than this
    slow_clearance_m: float = 0.6        # slow when the centre is closer than this to an obstacle
    min_proximity_scale: float = 0.3     # the most the proximity rule slows down
    approach_dist_m: float = 0.6         # slow down over the last metres of the path
    min_approach_vel: float = 0.05       # [m/s]
    xy_goal_tolerance_m: float = 0.10
    yaw_goal_tolerance_rad: float = 0.10
    robot_radius_m: float = RADIUS_M     # the disc checked (placard_discovery.robot)
    collision_padding_m: float = 0.04    # the disc checked is radius + padding (cells are 5 cm squares)
    collision_horizon_s: float = 1.0     # how far ahead the next motion is checked
    collision_min_dist_m: float = 0.15   # ... but at least this far along the arc
    collision_dt_s: float = 0.05
    look_before_sweep: bool = True       # turn to see unknown cells the next motion would sweep first


@dataclass
class ControlOutput:
    v: float
    w: float
    done: bool = False          # at the goal within both tolerances
    blocked: bool = False       # every candidate motion would collide: stopped
    rotating_to_goal: bool = False
    deviation_m: float = 0.0    # distance from the path
    remaining_m: float = 0.0    # path length left [m]
    clearance_m: float = math.inf
    looking: bool = False       # turning in place to see the cells the next motion sweeps


class RegulatedPurePursuit:
    """Regulated pure pursuit on a polyline path in the map frame."""

    def __init__(self, params: Optional[ControllerParams] = None):
        self.p = params or ControllerParams()
        self.path = np.zeros((0, 2))
        self.goal_yaw = 0.0
        self._idx = 0
        self._xy_reached = False

    # -- path ---------------------------------------------------------------------------
    def set_path(self, poses_map: np.ndarray, goal_yaw: float, spacing_m: float = 0.05) -> None:
        """Follow a new path ((N, 2) map points, start to goal) ending at goal_yaw [rad]."""
        self.path = densify(np.asarray(poses_map, dtype=float).reshape(-1, 2), spacing_m)
        seg = np.linalg.norm(np.diff(self.path, axis=0), axis=1)
        # Arc length left from each point to the end [m].
        self._remaining = np.concatenate([np.cumsum(seg[::-1])[::-1], [0.0]])
        self.goal_yaw = float(goal_yaw)
        self._idx = 0
        self._xy_reached = False

    @property
    def goal_xy(self) -> np.ndarray:
        return self.path[-1]

    def closest(self, x: float, y: float, window_m: float = 1.5) -> Tuple[int, float]:
        """Index of the closest path point ahead of the last one (within window_m of path),
        and the distance to it [m]."""
        i0 = self._idx
        i1 = int(np.searchsorted(-self._remaining, -(self._remaining[i0] - window_m), side="right"))
        i1 = min(max(i1, i0 + 1), len(self.path))
        d = np.hypot(self.path[i0:i1, 0] - x, self.path[i0:i1, 1] - y)
        k = int(np.argmin(d))
        return i0 + k, float(d[k])

    def lookahead_point(self, idx: int, dist_m: float) -> np.ndarray:
        """The path point dist_m of arc length after point idx (the end if beyond)."""
        target = self._remaining[idx] - dist_m
        if target <= 0.0:
            return self.path[-1]
        j = int(np.searchsorted(-self._remaining, -target, side="left"))
        j = min(max(j, idx + 1), len(self.path) - 1)
        # Interpolate between j-1 and j, where the remaining length crosses target.
        r0, r1 = self._remaining[j - 1], self._remaining[j]
        t = 0.0 if r0 == r1 else (r0 - target) / (r0 - r1)
        return self.path[j - 1] + t * (self.path[j] - self.path[j - 1])

    # -- control ------------------------------------------------------------------------
    def compute(self, pose: Tuple[float, float, float], costmap: LocalCostmap, dt: float,
                v_now: float = 0.0, w_now: float = 0.0) -> ControlOutput:
        """The command (v [m/s], w [rad/s]) for this tick of dt [s] at pose (x, y, yaw)."""
        p = self.p
        x, y, yaw = pose
        if len(self.path) == 0:
            return ControlOutput(0.0, 0.0, done=True)
        gx, gy = self.path[-1]
        dist_goal = math.hypot(gx - x, gy - y)
        idx, deviation = self.closest(x, y)
        self._idx = idx
        remaining = float(self._remaining[idx]) + deviation

        # Goal position reached (latched, like move_base's latch_xy_goal_tolerance): stop
        # there and rotate to the goal yaw.
        if not self._xy_reached:
            goal_ahead = (gx - x) * math.cos(yaw) + (gy - y) * math.sin(yaw)
            if dist_goal <= 0.5 * p.xy_goal_tolerance_m or (
                    dist_goal <= p.xy_goal_tolerance_m and (goal_ahead <= 0.0 or remaining < 0.02)):
                self._xy_reached = True
        if self._xy_reached:
            err = wrap_angle(self.goal_yaw - yaw)
            # Where the robot will stop once the rotation command is withdrawn (it coasts
            # w^2 / 2 alpha under the deceleration limit): that must be inside the tolerance.
            coast = w_now * abs(w_now) / (2.0 * p.max_angular_accel)
            stop_err = wrap_angle(err - coast)
            if abs(err) <= p.yaw_goal_tolerance_rad and abs(stop_err) <= 0.9 * p.yaw_goal_tolerance_rad:
                return ControlOutput(0.0, 0.0, done=True, rotating_to_goal=True,
                                     deviation_m=deviation, remaining_m=dist_goal)
            w = self._rotation(err, w_now, dt) if abs(err) > 0.5 * p.yaw_goal_tolerance_rad else 0.0
            return ControlOutput(0.0, w, rotating_to_goal=True, deviation_m=deviation,
                                 remaining_m=dist_goal)

        reach = p.max_lookahead_m + p.max_linear_vel * p.collision_horizon_s + p.slow_clearance_m
        obstacles = costmap.obstacles_near(x, y, reach)
        clearance = float(LocalCostmap.clearance(np.array([[x, y]]), obstacles)[0])
        lookahead = float(np.clip(abs(v_now) * p.lookahead_time_s, p.min_lookahead_m, p.max_lookahead_m))
        candidates = [lookahead, 0.5 * lookahead, 0.15]
        for la in candidates:
            v, w = self._pursue(pose, idx, la, remaining, clearance, dt, v_now, w_now)
            # the robot stops at the goal: no farther than the path left and its braking
            reach_m = remaining + v * v / (2.0 * p.max_linear_accel) + abs(v) * dt
            if self._motion_free(pose, v, w, obstacles, clearance, reach_m):
                # only for the motion taken: the unseen cells are looked up once per tick
                unseen = costmap.unseen_near(x, y, reach) if p.look_before_sweep else np.zeros((0, 2))
                bearing = self._unseen_swept(pose, v, w, unseen, reach_m)
                if bearing is not None:
                    return ControlOutput(_ramp(0.0, v_now, p.max_linear_accel * dt),
                                         self._rotation(bearing, w_now, dt), looking=True,
                                         deviation_m=deviation, remaining_m=remaining, clearance_m=clearance)
                return ControlOutput(v, w, deviation_m=deviation, remaining_m=remaining,
                                     clearance_m=clearance)
        # Every candidate collides. Within the goal tolerance that is as close as the robot
        # gets: take the position as reached. Otherwise stop and report it.
        if dist_goal <= p.xy_goal_tolerance_m:
            self._xy_reached = True
            return ControlOutput(0.0, 0.0, rotating_to_goal=True, deviation_m=deviation,
                                 remaining_m=dist_goal)
        return ControlOutput(0.0, 0.0, blocked=True, deviation_m=deviation, remaining_m=remaining,
                             clearance_m=clearance)

    def _pursue(self, pose, idx, lookahead, remaining, clearance, dt, v_now, w_now):
        p = self.p
        x, y, yaw = pose
        tx, ty = self.lookahead_point(idx, lookahead)
        c, s = math.cos(yaw), math.sin(yaw)
        dx = c * (tx - x) + s * (ty - y)      # lookahead point in base_link [m]
        dy = -s * (tx - x) + c * (ty - y)
        heading_err = math.atan2(dy, dx)
        if abs(heading_err) > p.rotate_to_heading_angle_rad:
            v = _ramp(0.0, v_now, p.max_linear_accel * dt)
            return v, self._rotation(heading_err, w_now, dt)
        l2 = dx * dx + dy * dy
        kappa = 2.0 * dy / l2 if l2 > 1e-9 else 0.0
        v = p.max_linear_vel
        if abs(kappa) > 1e-9 and 1.0 / abs(kappa) < p.regulated_min_radius_m:
            v *= (1.0 / abs(kappa)) / p.regulated_min_radius_m
        if clearance < p.slow_clearance_m:
            free_span = max(p.slow_clearance_m - p.robot_radius_m, 1e-6)
            v *= float(np.clip((clearance - p.robot_radius_m) / free_span, p.min_proximity_scale, 1.0))
        if remaining < p.approach_dist_m:
            v = min(v, max(p.max_linear_vel * remaining / p.approach_dist_m, p.min_approach_vel))
        v = _ramp(v, v_now, p.max_linear_accel * dt)
        w = v * kappa
        if abs(w) > p.max_angular_vel:
            w = math.copysign(p.max_angular_vel, w)
            v = abs(w / kappa)
        w = _ramp(w, w_now, p.max_angular_accel * dt)
        return v, w

    def _rotation(self, err: float, w_now: float, dt: float) -> float:
        """In-place rotation rate towards err [rad], slowing so the deceleration limit can stop it."""
        p = self.p
        mag = min(p.max_angular_vel, max(p.min_rotate_vel, p.rotate_gain * abs(err)),
                  math.sqrt(2.0 * p.max_angular_accel * abs(err)))
        return _ramp(math.copysign(mag, err), w_now, p.max_angular_accel * dt)

    def _swept_centres(self, pose, v, w, reach_m: float = math.inf) -> np.ndarray:
        """The disc's centres along (v, w) over the collision horizon (at least
        collision_min_dist_m along the arc), no farther along it than ``reach_m`` (where the
        robot stops: checking beyond the goal blocked the last 0.15 m to a goal beside a
        wall, floor_d1's frontier goals ending "no progress")."""
        p = self.p
        horizon = p.collision_horizon_s
        if abs(v) > 1e-6:
            horizon = min(max(horizon, p.collision_min_dist_m / abs(v)), reach_m / abs(v))
        n = max(1, int(math.ceil(horizon / p.collision_dt_s)))
        return np.asarray([integrate_unicycle(pose, v, w, p.collision_dt_s * (k + 1))[:2] for k in range(n)])

    def _motion_free(self, pose, v, w, obstacles, clearance_now, reach_m: float = math.inf) -> bool:
        """The disc swept along (v, w) for the horizon (up to ``reach_m`` along it) stays
        clear of every obstacle cell (when already too close, it must not get closer)."""
        p = self.p
        if len(obstacles) == 0 or (abs(v) < 1e-6 and abs(w) < 1e-6):
            return True
        clear = LocalCostmap.clearance(self._swept_centres(pose, v, w, reach_m), obstacles)
        limit = min(p.robot_radius_m + p.collision_padding_m, clearance_now - 1e-3)
        return bool(np.all(clear >= limit))

    def _unseen_swept(self, pose, v, w, unseen, reach_m: float = math.inf) -> Optional[float]:
        """The bearing [rad] from the robot's heading to the nearest unseen cell the
        (padded) disc swept along (v, w) would cover, or None. The cells under the robot's
        own footprint are not unseen (the navigator's known_free)."""
        if len(unseen) == 0 or abs(v) < 1e-6:
            return None
        r = self.p.robot_radius_m + self.p.collision_padding_m
        covered = LocalCostmap.clearance(unseen, self._swept_centres(pose, v, w, reach_m)) < r
        if not covered.any():
            return None
        x, y, yaw = pose
        hit = unseen[covered]
        k = int(np.argmin(np.hypot(hit[:, 0] - x, hit[:, 1] - y)))
        return wrap_angle(math.atan2(hit[k, 1] - y, hit[k, 0] - x) - yaw)


def _ramp(target: float, current: float, max_step: float) -> float:
    """target limited to current +- max_step (an acceleration limit over one tick)."""
    return float(np.clip(target, current - max_step, current + max_step))


def densify(points: np.ndarray, spacing_m: float) -> np.ndarray:
    """A polyline resampled so that no two consecutive points are more than spacing_m apart
    (the original vertices are kept)."""
    if len(points) < 2:
        return points.copy()
    out = [points[:1]]
    for a, b in zip(points[:-1], points[1:]):
        n = max(1, int(math.ceil(np.linalg.norm(b - a) / spacing_m)))
        t = np.arange(1, n + 1)[:, None] / n
        out.append(a + t * (b - a))
    return np.concatenate(out)
