"""The Navigator: drive to a pose on a costmap (the "DriveToPose" of DESIGN; move_base's
contract, Marder-Eppstein et al., "The Office Marathon", ICRA 2010).

ROS-free and stepped by its caller: ``set_goal`` plans at once (an unreachable goal is
ABORTED at once, with the planner's reason); each control tick ``step(t, pose, costmap)``
returns a ``NavCommand`` (v, w, status). While ACTIVE it

- replans when the costmap changed under the remaining path, when the robot strays more
  than ``max_deviation_m`` from it, or when the controller finds every motion blocked;
- follows the path with regulated pure pursuit (regulated_pure_pursuit.py);
- watches progress: no progress for ``progress_timeout_s`` -> one recovery (back off
  ``recovery_backoff_m`` if the space behind is free; if it is not, turn in place to the
  heading that leads away from the nearest obstacles and drive that far along it, as
  move_base's rotate recovery turns to clear its view; then turn in place towards the path
  and replan); no progress again -> ABORTED.

It always ends SUCCEEDED or ABORTED with a reason (or PREEMPTED on ``cancel``), never hangs.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass, field
from typing import List, Optional, Tuple

import numpy as np

from placard_discovery.navigation.global_planner import GlobalPlanner, Plan
from placard_discovery.navigation.local_costmap import LocalCostmap
from placard_discovery.navigation.regulated_pure_pursuit import (ControllerParams, RegulatedPurePursuit,
                                                                 wrap_angle)
from placard_discovery.navigation.trail import Trail


class NavStatus(enum.Enum):
    IDLE = 0
    ACTIVE = 1
    SUCCEEDED = 2
    ABORTED = 3
    PREEMPTED = 4


@dataclass
class NavCommand:
    v: float                 # [m/s]
    w: float                 # [rad/s]
    status: NavStatus
    reason: str = ""


@dataclass
class NavigatorParams:
    controller: ControllerParams = field(default_factory=ControllerParams)
    cost_weight: float = 3.0            # planner: step cost 1 + w * cost / 98
    allow_unknown: bool = False         # plan through unknown cells
    goal_tolerance_m: float = 0.0       # a goal in an obstacle moves to the nearest free cell this close
    max_deviation_m: float = 0.5        # replan when this far from the path
    progress_timeout_s: float = 10.0    # [s] without progress -> recovery, then failure
    progress_min_m: float = 0.1         # progress: remaining path shorter by this much
    progress_min_rad: float = 0.1       # ... or, in the final rotation, yaw error smaller by this
    recovery_backoff_m: float = 0.2     # back-off distance of the recovery [m]
    recovery_backoff_vel: float = 0.1   # [m/s]
    recovery_timeout_s: float = 6.0     # the recovery gives up after this long
    blocked_replan_period_s: float = 1.0  # replan at most this often while blocked
    # Unknown cells count in the controller's collision check; the cells the robot's
    # footprint has covered are free whatever the map says (costmap_2d's footprint
    # clearing). Off by default: it stopped the contacts of FE on floor_d1 (seed 0, first
    # 700 s: 0 against 4; every contact there was with wall cells unknown or wrongly free
    # in the robot's map), but on gdc_3ne seed 1 it left the robot stuck at its start (the
    # camera never sees the floor right beside it) and cost 2 placards (docs/navigation.md).
    unknown_is_obstacle: bool = False
    # Unknown cells the camera looks at from nearer than its minimum range count in the
    # controller's check (LocalCostmap.blind): a wall the robot first comes that close to
    # returns no depth and stays unknown (gdc_3ne IFE at e1f87e5: one contact per seed,
    # each with unknown wall cells). The camera's minimum range (0.5 m) and half its
    # horizontal field of view (29 deg), from base_link; 0: off.
    blind_range_m: float = 0.5
    blind_half_fov_rad: float = 0.506   # [rad] (29 deg)

    # the node's names where the unit suffix alone would give two fields one name
    ROS_NAMES = {"progress_min_m": "progress_min_dist", "progress_min_rad": "progress_min_angle"}


class Navigator:
    """Plan, follow, replan, recover; one goal at a time."""

    def __init__(self, params: Optional[NavigatorParams] = None):
        self.params = params or NavigatorParams()
        self.planner = GlobalPlanner(cost_weight=self.params.cost_weight,
                                     allow_unknown=self.params.allow_unknown,
                                     goal_tolerance_m=self.params.goal_tolerance_m)
        self.controller = RegulatedPurePursuit(self.params.controller)
        self.status = NavStatus.IDLE
        self.reason = ""
        self.goal: Optional[Tuple[float, float, float]] = None
        self.plan: Optional[Plan] = None
        self.plan_ms: List[float] = []       # duration of every plan of this goal [ms]
        self.replans = 0
        self.recoveries = 0
        self._grid = None
        self._local: Optional[LocalCostmap] = None
        self._swept: Optional[np.ndarray] = None   # cells the footprint covered, on _grid
        self.trail = Trail()                       # where the robot's centre has been
        self._via_trail = False                    # the plan crosses cells only the trail opens
        self.trail_plans = 0                       # plans (all goals) that went by the trail
        self._last_cmd = (0.0, 0.0)
        self._last_t: Optional[float] = None

    # -- goals --------------------------------------------------------------------------
    def set_goal(self, goal: Tuple[float, float, float], pose: Tuple[float, float, float],
                 costmap, t: float, grid=None) -> NavStatus:
        """Start driving to goal (x, y, yaw in the costmap frame) from pose; plans at once.
        Replaces any current goal. Returns ACTIVE, or ABORTED when there is no path.
        ``grid``: the map the costmap was inflated from (same geometry), or None; the
        controller's unknown-cell rules read its unknown cells (see :meth:`step`)."""
        self.goal = (float(goal[0]), float(goal[1]), float(goal[2]))
        self.plan = None
        self.plan_ms = []
        self.replans = 0
        self.recoveries = 0
        self.status = NavStatus.ACTIVE
        self.reason = ""
        self._recovery = None
        self._blocked_since: Optional[float] = None
        self._last_blocked_replan = -math.inf
        if not all(math.isfinite(v) for v in self.goal):
            return self._abort("goal is not finite")
        if not all(math.isfinite(float(v)) for v in pose[:3]):
            return self._abort("robot pose is not finite")
        if costmap is None:
            return self._abort("no costmap yet")
        self.trail.add(pose[0], pose[1])
        self._use_costmap(costmap, grid)
        if not self._replan(pose, "new goal"):
            return self.status
        self._progress_t = t
        self._best_remaining = math.inf
        self._best_yaw_err = math.inf
        return self.status

    def cancel(self) -> None:
        """Stop pursuing the goal (PREEMPTED)."""
        if self.status == NavStatus.ACTIVE:
            self.status = NavStatus.PREEMPTED
            self.reason = "cancelled"

    def make_plan(self, start_xy: Tuple[float, float], goal_xy: Tuple[float, float], costmap,
                  tolerance_m: Optional[float] = None) -> Plan:
        """A plan from start_xy to goal_xy on costmap without driving it (move_base's
        make_plan); the current goal is untouched."""
        return self.planner.plan(costmap, start_xy, goal_xy, tolerance_m)

    def clear_costmaps(self, grid=None) -> None:
        """move_base's clear_costmaps: forget what this navigator added to the costmap it
        was given (the cells its footprint swept, taken as free by the controller), so
        that the controller reads that costmap alone. ``grid`` as in :meth:`step`."""
        self._swept = None
        if self._grid is not None:
            self._use_costmap(self._grid, grid)

    # -- control tick -------------------------------------------------------------------
    def step(self, t: float, pose: Tuple[float, float, float], costmap=None,
             v_now: Optional[float] = None, w_now: Optional[float] = None, grid=None) -> NavCommand:
        """One control tick at time t [s]: pose (x, y, yaw) of base_link in the costmap frame,
        the current costmap (a new object when the map changed), the measured velocity
        (default: the last command). ``grid``: the map the costmap was inflated from (same
        geometry), read when the costmap is new: the blind sector and look-before-sweep
        rules take its unknown cells (inflation writes the inscribed cost over an unknown
        cell beside a mapped wall, which is how floor_d1 seed 0 drove into one at 645 s);
        None: the costmap's own unknown cells."""
        if self.status != NavStatus.ACTIVE:
            return NavCommand(0.0, 0.0, self.status, self.reason)
        dt = 0.1 if self._last_t is None else float(np.clip(t - self._last_t, 1e-3, 0.5))
        self._last_t = t
        if v_now is None or w_now is None:
            v_now, w_now = self._last_cmd
        p = self.params

        if costmap is not None and costmap is not self._grid:
            resized = not same_geometry(costmap, self._grid)
            self._use_costmap(costmap, grid)
            if resized and self.plan is not None:
                # The grid grew (exploration): the plan's cells are re-indexed from its points.
                cells = cells_of(costmap, self.plan.poses_map)
                self.plan.cells = cells if cells is not None else self.plan.cells[:0]
            if not self._remaining_path_clear():
                if not self._replan(pose, "the map changed under the path"):
                    return self._command(0.0, 0.0)

        self._sweep(pose)
        self.trail.add(pose[0], pose[1])
        if self._recovery is not None:
            return self._command(*self._recover(t, pose, dt, v_now, w_now))

        if p.blind_range_m > 0.0 and not p.unknown_is_obstacle:
            self._local.blind = (pose[0], pose[1], pose[2], p.blind_half_fov_rad, p.blind_range_m)
        out = self.controller.compute(pose, self._local, dt, v_now, w_now)
        if out.done:
            self.status = NavStatus.SUCCEEDED
            self.reason = "goal reached"
            return self._command(0.0, 0.0)
        if not out.rotating_to_goal and out.deviation_m > p.max_deviation_m:
            if not self._replan(pose, f"{out.deviation_m:.2f} m off the path"):
                return self._command(0.0, 0.0)
            out = self.controller.compute(pose, self._local, dt, v_now, w_now)
        if out.blocked and t - self._last_blocked_replan >= p.blocked_replan_period_s:
            self._last_blocked_replan = t
            if not self._replan(pose, "the next motion would collide"):
                return self._command(0.0, 0.0)

        # Progress: the path left shrinks, or in the final rotation the yaw error does.
        if out.rotating_to_goal:
            yaw_err = abs(wrap_angle(self.goal[2] - pose[2]))
            if yaw_err < self._best_yaw_err - p.progress_min_rad:
                self._best_yaw_err = yaw_err
                self._progress_t = t
        elif out.remaining_m < self._best_remaining - p.progress_min_m:
            self._best_remaining = out.remaining_m
            self._progress_t = t
        if t - self._progress_t > p.progress_timeout_s:
            if self.recoveries >= 1:
                self._abort(f"no progress for {p.progress_timeout_s:.0f} s after one recovery")
                return self._command(0.0, 0.0)
            self.recoveries += 1
            self._recovery = {"t0": t, "start": pose[:2], "phase": "backoff"}
            return self._command(*self._recover(t, pose, dt, v_now, w_now))
        return self._command(out.v, out.w)

    # -- internals ----------------------------------------------------------------------
    def _command(self, v: float, w: float) -> NavCommand:
        self._last_cmd = (v, w)
        return NavCommand(v, w, self.status, self.reason)

    def _abort(self, reason: str) -> NavStatus:
        self.status = NavStatus.ABORTED
        self.reason = reason
        self._last_cmd = (0.0, 0.0)
        return self.status

    def _use_costmap(self, costmap, grid=None) -> None:
        old, self._grid = self._grid, costmap
        self._swept = carry_mask(self._swept, old, costmap)
        unknown = grid.to_array() < 0 if grid is not None and same_geometry(grid, costmap) else None
        self._local = LocalCostmap.from_grid(costmap, unknown_is_obstacle=self.params.unknown_is_obstacle,
                                             known_free=self._swept, unknown=unknown)

    def _sweep(self, pose) -> None:
        """Mark the cells under the robot's footprint (centres within its radius) free."""
        g, sw = self._grid, self._swept
        if g is None or sw is None:
            return
        r = self.params.controller.robot_radius_m
        res = g.resolution
        c0 = int(math.floor((pose[0] - r - g.origin_x) / res))
        r0 = int(math.floor((pose[1] - r - g.origin_y) / res))
        n = int(math.ceil(2 * r / res)) + 2
        cols, rows = np.meshgrid(np.arange(c0, c0 + n), np.arange(r0, r0 + n))
        inside = (cols >= 0) & (rows >= 0) & (cols < g.width) & (rows < g.height)
        cx = g.origin_x + (cols + 0.5) * res
        cy = g.origin_y + (rows + 0.5) * res
        under = inside & ((cx - pose[0]) ** 2 + (cy - pose[1]) ** 2 <= r * r)
        sw[rows[under], cols[under]] = True

    def _replan(self, pose, why: str) -> bool:
        plan = self.planner.plan(self._grid, pose[:2], self.goal[:2])
        self._via_trail = False
        if not plan.found and "not reachable from the start" in plan.reason:
            # the inscribed zone closed behind the robot: where its centre has been it fits
            opened = self._opened_by_trail(self._grid)
            if opened is not None:
                again = self.planner.plan(opened, pose[:2], self.goal[:2])
                again.plan_ms += plan.plan_ms
                if again.found:
                    plan, self._via_trail = again, True
                    self.trail_plans += 1
        self.plan_ms.append(plan.plan_ms)
        if not plan.found:
            text = plan.reason if plan.reason.startswith("no path") else f"no path: {plan.reason}"
            self._abort(text if why == "new goal" else f"{text} (replanning because {why})")
            return False
        if why != "new goal":
            self.replans += 1
        self.plan = plan
        self.controller.set_path(plan.poses_map, self.goal[2])
        # A new path is no progress by itself: the best remaining length restarts at the new
        # path's, and the progress clock keeps running.
        self._best_remaining = plan.length_m
        return True

    def _remaining_path_clear(self) -> bool:
        """The path from the robot's closest path point to the goal is still traversable."""
        if self.plan is None:
            return False
        ctrl = self.controller
        remaining_m = ctrl._remaining[ctrl._idx]
        seg = np.linalg.norm(np.diff(self.plan.poses_map, axis=0), axis=1)
        left = np.concatenate([np.cumsum(seg[::-1])[::-1], [0.0]])
        # Vertices strictly ahead of the closest path point, preceded by that point's cell.
        if len(self.plan.cells) != len(self.plan.poses_map):
            return False  # a vertex fell outside a resized grid
        ahead = self.plan.cells[left < remaining_m - 1e-9]
        here = self._grid.world_to_cell(*ctrl.path[ctrl._idx])
        if here is None:
            return False
        cells = np.vstack([np.asarray(here, np.int32).reshape(1, 2), ahead])
        grid = self._grid
        if self._via_trail:
            opened = self._opened_by_trail(grid)
            grid = opened if opened is not None else grid
        return self.planner.path_clear(grid, cells)

    def _opened_by_trail(self, grid):
        """``grid`` with the trail's cells the planner may not enter (the inscribed zone)
        opened to the costliest traversable value; None when the trail crosses none."""
        lethal = self.planner.options.lethal_cost
        return self.trail.opened(grid, lethal, lethal - 1)

    def _recover(self, t, pose, dt, v_now, w_now):
        """Back off (if the space behind is free), then turn towards the path and replan."""
        p = self.params
        rec = self._recovery
        ctrl = self.controller
        if rec["phase"] in ("backoff", "escape_drive"):
            moved = math.hypot(pose[0] - rec["start"][0], pose[1] - rec["start"][1])
            obstacles = self._local.obstacles_near(pose[0], pose[1], 1.0)
            clearance = float(LocalCostmap.clearance(np.array(pose[:2]), obstacles)[0])
            v = p.recovery_backoff_vel * (-1.0 if rec["phase"] == "backoff" else 1.0)
            if (moved < p.recovery_backoff_m and t - rec["t0"] < p.recovery_timeout_s
                    and ctrl._motion_free(pose, v, 0.0, obstacles, clearance)):
                return v, 0.0
            heading = None
            if rec["phase"] == "backoff" and moved < 0.5 * p.recovery_backoff_m:
                heading = self._escape_heading(pose, obstacles, clearance)
            if heading is not None:
                rec.update(phase="escape_turn", heading=heading, t0=t)
            else:
                rec["phase"] = "turn"
                if not self._replan(pose, "recovery"):
                    return 0.0, 0.0
        if rec["phase"] == "escape_turn":
            err = wrap_angle(rec["heading"] - pose[2])
            if abs(err) > 0.15 and t - rec["t0"] < p.recovery_timeout_s:
                return 0.0, ctrl._rotation(err, w_now, dt)
            rec.update(phase="escape_drive", start=pose[:2], t0=t)
            return 0.0, 0.0
        # Turn in place towards the path's first lookahead point, then resume.
        ahead = ctrl.lookahead_point(0, ctrl.p.max_lookahead_m)
        err = wrap_angle(math.atan2(ahead[1] - pose[1], ahead[0] - pose[0]) - pose[2])
        if abs(err) > 0.2 and t - rec["t0"] < p.recovery_timeout_s + 4.0:
            return 0.0, ctrl._rotation(err, w_now, dt)
        self._recovery = None
        self._progress_t = t
        self._best_remaining = math.inf
        self._best_yaw_err = math.inf
        return 0.0, 0.0

    def _escape_heading(self, pose, obstacles, clearance: float,
                        n_headings: int = 24) -> Optional[float]:
        """The heading [rad] whose straight drive of ``recovery_backoff_m`` is free and ends
        farthest from the obstacles (None: no heading is free): where the robot can go when
        it cannot back off."""
        p, ctrl = self.params, self.controller
        best, best_clear = None, -math.inf
        for k in range(n_headings):
            th = pose[2] + 2.0 * math.pi * k / n_headings
            if not ctrl._motion_free((pose[0], pose[1], th), p.recovery_backoff_vel, 0.0, obstacles, clearance):
                continue
            end = np.array([[pose[0] + p.recovery_backoff_m * math.cos(th),
                             pose[1] + p.recovery_backoff_m * math.sin(th)]])
            c = float(LocalCostmap.clearance(end, obstacles)[0])
            if c > best_clear + 1e-9:
                best, best_clear = wrap_angle(th), c
        return best


def carry_mask(mask: Optional[np.ndarray], old, new) -> np.ndarray:
    """A bool mask on grid ``old`` carried over to grid ``new`` (same resolution; a grown
    or moved grid keeps the cells both cover; another resolution starts empty)."""
    out = np.zeros((new.height, new.width), bool)
    if mask is None or old is None or abs(old.resolution - new.resolution) > 1e-9:
        return out
    if same_geometry(old, new):
        return mask
    dc = int(round((old.origin_x - new.origin_x) / new.resolution))
    dr = int(round((old.origin_y - new.origin_y) / new.resolution))
    h, w = mask.shape
    r0, c0 = max(dr, 0), max(dc, 0)
    r1, c1 = min(dr + h, new.height), min(dc + w, new.width)
    if r1 > r0 and c1 > c0:
        out[r0:r1, c0:c1] = mask[r0 - dr:r1 - dr, c0 - dc:c1 - dc]
    return out


def same_geometry(a, b) -> bool:
    """True when two grids have the same size, resolution and origin."""
    if a is None or b is None:
        return False
    return (a.width, a.height, a.resolution, a.origin_x, a.origin_y) == \
        (b.width, b.height, b.resolution, b.origin_x, b.origin_y)


def cells_of(grid, points_map: np.ndarray) -> Optional[np.ndarray]:
    """(N, 2) int32 cells (x, y) of map points [m]; None when one lies outside the grid."""
    pts = np.asarray(points_map, dtype=float).reshape(-1, 2)
    cx = np.floor((pts[:, 0] - grid.origin_x) / grid.resolution).astype(np.int64)
    cy = np.floor((pts[:, 1] - grid.origin_y) / grid.resolution).astype(np.int64)
    if np.any(cx < 0) or np.any(cy < 0) or np.any(cx >= grid.width) or np.any(cy >= grid.height):
        return None
    return np.column_stack([cx, cy]).astype(np.int32)
