"""Navigation: the planner in map metres, the regulated pure pursuit controller's limits and
tolerances, and the Navigator's replanning, recovery, failure and cancel, driven in closed
loop with a kinematic unicycle on hand-made costmaps."""

import math

import numpy as np
import pytest

from placard_discovery import _core
from placard_discovery.navigation import (ControllerParams, GlobalPlanner, Navigator, NavigatorParams,
                                          NavStatus)
from placard_discovery.navigation.local_costmap import LocalCostmap, integrate_unicycle
from placard_discovery.navigation.regulated_pure_pursuit import RegulatedPurePursuit

RES = 0.05


def room_grid(w_m=6.0, h_m=4.0):
    """A walled room, free inside: int8 (H, W), 100 on the one-cell border."""
    g = np.zeros((int(h_m / RES), int(w_m / RES)), np.int8)
    g[0, :] = g[-1, :] = g[:, 0] = g[:, -1] = 100
    return g


def costmap_of(grid):
    params = _core.InflationParams(inscribed_radius=0.30, inflation_radius=0.9, cost_scaling_factor=5.0)
    return _core.inflate(_core.Grid2D(grid, RES, 0.0, 0.0), params)


def drive(nav, costmap, start, goal, dt=0.1, max_t=120.0, frozen=False, on_tick=None):
    """Closed loop with a unicycle (acceleration limits 1 m/s^2, 3 rad/s^2); returns the
    final status, pose, time and every command."""
    pose, vel, t = tuple(start), (0.0, 0.0), 0.0
    status = nav.set_goal(goal, pose, costmap, t)
    cmds = []
    while status == NavStatus.ACTIVE and t < max_t:
        if on_tick is not None:
            costmap = on_tick(t, costmap)
        cmd = nav.step(t, pose, costmap, *vel)
        status = cmd.status
        cmds.append((cmd.v, cmd.w))
        v = float(np.clip(cmd.v, vel[0] - 1.0 * dt, vel[0] + 1.0 * dt))
        w = float(np.clip(cmd.w, vel[1] - 3.0 * dt, vel[1] + 3.0 * dt))
        if not frozen:
            pose = integrate_unicycle(pose, v, w, dt)
            vel = (v, w)
        t += dt
    return status, pose, t, np.asarray(cmds).reshape(-1, 2)


def yaw_err(a, b):
    return abs(math.atan2(math.sin(a - b), math.cos(a - b)))


def test_planner_known_shortest_path_in_metres():
    costmap = costmap_of(room_grid())
    plan = GlobalPlanner(cost_weight=0.0).plan(costmap, (1.0, 2.0), (5.0, 2.0))
    assert plan.found
    # A free straight line: shortcutting leaves the two end points, length exactly 4 m.
    assert len(plan.poses_map) == 2
    assert plan.length_m == pytest.approx(4.0, abs=1e-6)
    assert plan.plan_ms >= 0.0


def test_planner_no_path_and_bad_goals():
    grid = room_grid()
    grid[:, 60] = 100  # a full wall across the room at x = 3 m
    costmap = costmap_of(grid)
    planner = GlobalPlanner()
    plan = planner.plan(costmap, (1.0, 2.0), (5.0, 2.0))
    assert not plan.found and "no path" in plan.reason
    assert planner.plan(costmap, (1.0, 2.0), (3.02, 2.0)).reason == "goal in an obstacle"
    assert planner.plan(costmap, (1.0, 2.0), (3.2, 2.0)).reason == "goal too close to an obstacle"
    assert planner.plan(costmap, (1.0, 2.0), (50.0, 2.0)).reason == "goal outside the costmap"


@pytest.mark.parametrize("start,goal", [
    ((1.0, 1.0, 0.0), (5.0, 3.0, math.pi / 2)),
    ((5.0, 3.0, math.pi), (1.0, 1.2, -2.5)),
    ((3.0, 2.0, 1.0), (3.5, 2.1, -1.0)),     # short hop, large final turn
    ((1.0, 2.0, 0.0), (1.0, 2.0, 3.0)),      # rotation only
])
def test_controller_reaches_goal_within_tolerances_and_limits(start, goal):
    costmap = costmap_of(room_grid())
    nav = Navigator()
    status, pose, t, cmds = drive(nav, costmap, start, goal)
    assert status == NavStatus.SUCCEEDED, nav.reason
    assert math.hypot(pose[0] - goal[0], pose[1] - goal[1]) <= 0.10
    assert yaw_err(pose[2], goal[2]) <= 0.10
    assert np.all(np.abs(cmds[:, 0]) <= 0.5 + 1e-9)
    assert np.all(np.abs(cmds[:, 1]) <= 1.0 + 1e-9)


def test_controller_tolerances_are_parameters():
    costmap = costmap_of(room_grid())
    loose = NavigatorParams(controller=ControllerParams(xy_goal_tolerance_m=0.4, yaw_goal_tolerance_rad=0.6))
    status, pose, t_loose, _ = drive(Navigator(loose), costmap, (1.0, 2.0, 0.0), (4.0, 2.0, 2.0))
    assert status == NavStatus.SUCCEEDED
    assert math.hypot(pose[0] - 4.0, pose[1] - 2.0) <= 0.4
    assert yaw_err(pose[2], 2.0) <= 0.6
    status, pose, t_tight, _ = drive(Navigator(), costmap, (1.0, 2.0, 0.0), (4.0, 2.0, 2.0))
    assert status == NavStatus.SUCCEEDED
    assert math.hypot(pose[0] - 4.0, pose[1] - 2.0) <= 0.10
    # The tight goal is not declared reached early: it takes longer than the loose one.
    assert t_tight > t_loose


def test_unreachable_goal_fails_at_once():
    grid = room_grid()
    grid[:, 60] = 100
    nav = Navigator()
    status = nav.set_goal((5.0, 2.0, 0.0), (1.0, 2.0, 0.0), costmap_of(grid), 0.0)
    assert status == NavStatus.ABORTED
    assert "no path" in nav.reason
    cmd = nav.step(0.1, (1.0, 2.0, 0.0), None)
    assert (cmd.v, cmd.w, cmd.status) == (0.0, 0.0, NavStatus.ABORTED)


def test_replans_when_the_map_changes_under_the_path():
    # Two routes round a central block; the short one closes while the robot drives.
    grid = room_grid(8.0, 6.0)
    grid[40:80, 60:100] = 100         # block at x 3..5 m, y 2..4 m
    open_costmap = costmap_of(grid)
    closed = grid.copy()
    closed[0:40, 75:80] = 100          # shut the lower route (y < 2 m) at x = 3.75 m
    closed_costmap = costmap_of(closed)
    nav = Navigator()

    def close_at_2s(t, costmap):
        return closed_costmap if t >= 2.0 else costmap

    status, pose, t, _ = drive(nav, open_costmap, (1.0, 1.0, 0.0), (7.0, 1.0, 0.0), on_tick=close_at_2s)
    assert status == NavStatus.SUCCEEDED, nav.reason
    assert nav.replans >= 1
    assert nav.plan.poses_map[:, 1].max() > 4.0   # the final plan goes round the top


def test_map_change_leaving_no_path_aborts_with_a_reason():
    grid = room_grid()
    costmap = costmap_of(grid)
    walled = grid.copy()
    walled[:, 70] = 100
    walled_costmap = costmap_of(walled)
    nav = Navigator()
    status, _, t, _ = drive(nav, costmap, (1.0, 2.0, 0.0), (5.0, 2.0, 0.0),
                            on_tick=lambda t, c: walled_costmap if t >= 1.0 else c)
    assert status == NavStatus.ABORTED
    assert "no path" in nav.reason and "map changed" in nav.reason
    assert t < 1.5


def test_no_progress_gives_one_recovery_then_fails():
    # A robot that does not move: after progress_timeout, one recovery, then ABORTED.
    params = NavigatorParams(progress_timeout_s=2.0)
    nav = Navigator(params)
    status, _, t, _ = drive(nav, costmap_of(room_grid()), (1.0, 2.0, 0.0), (5.0, 2.0, 0.0), frozen=True)
    assert status == NavStatus.ABORTED
    assert nav.recoveries == 1
    assert "no progress" in nav.reason
    assert t < 20.0


def test_a_robot_that_cannot_back_off_escapes_to_the_open_side():
    """No progress with a wall close behind (back-off not free) and an obstacle close in
    front: the recovery turns the robot in place to the open side and drives that way."""
    grid = room_grid()
    grid[38:, 14] = 100        # 0.27 m behind the robot at (1.0, 2.0), facing +x, up to the top wall
    grid[38:, 26] = 100        # 0.33 m in front of it, the same: open only to the right (-y)
    costmap = costmap_of(grid)
    nav = Navigator(NavigatorParams(progress_timeout_s=2.0))
    status, _, _, cmds = drive(nav, costmap, (1.0, 2.0, 0.0), (5.0, 2.0, 0.0), frozen=True, max_t=4.0)
    assert status == NavStatus.ACTIVE and nav._recovery is not None
    assert nav._recovery["phase"] == "escape_turn"
    heading = nav._recovery["heading"]
    assert yaw_err(heading, -math.pi / 2) < 0.3          # the open side: right
    assert cmds[-1][0] == 0.0 and cmds[-1][1] < 0.0      # turning in place, clockwise
    obstacles = nav._local.obstacles_near(1.0, 2.0, 1.0)
    clearance = float(LocalCostmap.clearance(np.array([1.0, 2.0]), obstacles)[0])
    assert not nav.controller._motion_free((1.0, 2.0, 0.0), -0.1, 0.0, obstacles, clearance)


def test_cancel_preempts():
    nav = Navigator()
    costmap = costmap_of(room_grid())
    assert nav.set_goal((5.0, 2.0, 0.0), (1.0, 2.0, 0.0), costmap, 0.0) == NavStatus.ACTIVE
    nav.step(0.0, (1.0, 2.0, 0.0), costmap)
    nav.cancel()
    cmd = nav.step(0.1, (1.0, 2.0, 0.0), costmap)
    assert cmd.status == NavStatus.PREEMPTED and (cmd.v, cmd.w) == (0.0, 0.0)


def test_collision_check_stops_the_robot_before_a_new_obstacle():
    # The path runs straight through where an obstacle appears 0.35 m ahead of the robot:
    # the controller must not drive into it.
    grid = room_grid()
    costmap = costmap_of(grid)
    ctrl = RegulatedPurePursuit()
    ctrl.set_path(np.array([[1.0, 2.0], [5.0, 2.0]]), 0.0)
    free = LocalCostmap.from_grid(costmap)
    out = ctrl.compute((1.0, 2.0, 0.0), free, 0.1, 0.5, 0.0)
    assert out.v > 0.3 and not out.blocked
    blocked_grid = grid.copy()
    blocked_grid[30:50, 27:29] = 100   # a wall across the path at x = 1.35..1.45 m
    blocked = LocalCostmap.from_grid(costmap_of(blocked_grid))
    ctrl.set_path(np.array([[1.0, 2.0], [5.0, 2.0]]), 0.0)
    out = ctrl.compute((1.0, 2.0, 0.0), blocked, 0.1, 0.5, 0.0)
    assert out.blocked and out.v == 0.0


@pytest.mark.parametrize("start", [(3.5, 1.5, 1.2), (3.9, 1.0, 1.57)])
def test_a_goal_beside_a_wall_is_reached_head_on(start):
    # A goal at the edge of the inscribed zone (0.33 m from the wall's cell centres) reached
    # heading at the wall: the collision check ends where the robot stops. Checked 0.15 m
    # along the arc whatever the path left, it saw the disc in the wall beyond the goal and
    # stopped 0.13 m short, "no progress" (floor_d1's frontier goals failed so).
    g = room_grid()
    g[60:, :] = 100                               # a wall at y = 3.00 m
    nav = Navigator()
    status, pose, _, _ = drive(nav, costmap_of(g), start, (4.0, 2.699, 0.0), max_t=60.0)
    assert status == NavStatus.SUCCEEDED, nav.reason
    assert math.hypot(pose[0] - 4.0, pose[1] - 2.699) <= 0.1 and pose[1] < 3.0 - 0.25


def test_replans_when_the_robot_is_pushed_off_the_path():
    costmap = costmap_of(room_grid(8.0, 6.0))
    nav = Navigator()
    pushed = {"done": False}
    pose, vel, t = (1.0, 1.0, 0.0), (0.0, 0.0), 0.0
    status = nav.set_goal((7.0, 1.0, 0.0), pose, costmap, t)
    while status == NavStatus.ACTIVE and t < 60.0:
        if t >= 3.0 and not pushed["done"]:
            pose = (pose[0], pose[1] + 1.5, pose[2])   # shoved 1.5 m sideways
            pushed["done"] = True
        cmd = nav.step(t, pose, costmap, *vel)
        status = cmd.status
        pose = integrate_unicycle(pose, cmd.v, cmd.w, 0.1)
        vel = (cmd.v, cmd.w)
        t += 0.1
    assert status == NavStatus.SUCCEEDED, nav.reason
    assert nav.replans >= 1
    assert math.hypot(pose[0] - 7.0, pose[1] - 1.0) <= 0.10


def test_goal_tolerance_moves_a_goal_out_of_the_wall_only_when_asked():
    costmap = costmap_of(room_grid())
    goal = (5.0, 3.9, 0.0)  # 0.1 m from the top wall: inscribed zone
    strict = Navigator()
    assert strict.set_goal(goal, (1.0, 2.0, 0.0), costmap, 0.0) == NavStatus.ABORTED
    assert "too close" in strict.reason
    nav = Navigator(NavigatorParams(goal_tolerance_m=0.4))
    status, pose, _, _ = drive(nav, costmap, (1.0, 2.0, 0.0), goal)
    assert status == NavStatus.SUCCEEDED, nav.reason
    assert math.hypot(pose[0] - goal[0], pose[1] - goal[1]) <= 0.4 + 0.10


def test_follows_on_when_the_grid_grows_under_it():
    # Exploration grows the grid (new origin and size): the plan is re-indexed, not lost.
    grid = room_grid(6.0, 4.0)
    small = costmap_of(grid)
    big_cells = np.full((120, 160), 100, np.int8)
    big_cells[20:100, 20:140] = grid     # the same room, 1 m in from the new origin
    big = _core.inflate(_core.Grid2D(big_cells, RES, -1.0, -1.0),
                        _core.InflationParams(inscribed_radius=0.30, inflation_radius=0.9,
                                              cost_scaling_factor=5.0))
    nav = Navigator()
    status, pose, _, _ = drive(nav, small, (1.0, 2.0, 0.0), (5.0, 2.0, 0.0),
                               on_tick=lambda t, c: big if t >= 2.0 else c)
    assert status == NavStatus.SUCCEEDED, nav.reason
    assert nav.replans == 0
    assert math.hypot(pose[0] - 5.0, pose[1] - 2.0) <= 0.10


def test_shipped_config_matches_the_defaults():
    import dataclasses

    import yaml

    from placard_discovery.paths import data_path

    from placard_discovery import params

    doc = yaml.safe_load(data_path("config", "navigator.yaml").read_text())

    def get(name, default):          # "~controller/xy_goal_tolerance" -> doc["controller"][...]
        node = doc
        for part in name.lstrip("~").split("/"):
            node = node[part]
        return node
    shipped = params.read(NavigatorParams, get)
    assert shipped == NavigatorParams()
    assert dataclasses.asdict(shipped.controller) == dataclasses.asdict(ControllerParams())


def test_bad_goals_abort_with_a_reason():
    costmap = costmap_of(room_grid())
    nav = Navigator()
    assert nav.set_goal((float("nan"), 2.0, 0.0), (1.0, 2.0, 0.0), costmap, 0.0) == NavStatus.ABORTED
    assert "not finite" in nav.reason
    assert nav.set_goal((3.0, 2.0, 0.0), (1.0, 2.0, 0.0), None, 0.0) == NavStatus.ABORTED
    assert "costmap" in nav.reason
    assert nav.step(0.0, (1.0, 2.0, 0.0), costmap).status == NavStatus.ABORTED
    fresh = Navigator()
    assert fresh.step(0.0, (1.0, 2.0, 0.0), costmap).status == NavStatus.IDLE


def test_unknown_cells_beside_the_path_stop_the_robot_but_not_its_own_footprint():
    # A post beside the path that the camera has not seen: unknown cells 0.2 m to the side of
    # the straight path. The controller refuses to brush past them ...
    grid = room_grid()
    grid[36:40, 40:44] = -1          # x 2.0..2.2, y 1.8..2.0: 0.15 m beside the path
    costmap = costmap_of(grid)
    ctrl = RegulatedPurePursuit()
    path = np.array([[1.2, 2.15], [5.0, 2.15]])
    ctrl.set_path(path, 0.0)
    seen_free = LocalCostmap.from_grid(costmap)              # unknown as free: drives on
    assert not ctrl.compute((1.6, 2.15, 0.0), seen_free, 0.1, 0.5, 0.0).blocked
    strict = LocalCostmap.from_grid(costmap, unknown_is_obstacle=True)
    ctrl.set_path(path, 0.0)
    assert ctrl.compute((1.6, 2.15, 0.0), strict, 0.1, 0.5, 0.0).blocked
    # ... unless the robot's footprint has covered them (it stood there: they are free)
    covered = np.zeros(grid.shape, bool)
    covered[36:40, 40:44] = True
    swept = LocalCostmap.from_grid(costmap, unknown_is_obstacle=True, known_free=covered)
    ctrl.set_path(path, 0.0)
    assert not ctrl.compute((1.6, 2.15, 0.0), swept, 0.1, 0.5, 0.0).blocked


def test_unknown_cells_in_the_cameras_blind_range_ahead_stop_the_robot():
    # A wall the camera first meets nearer than its 0.5 m minimum range returns no depth:
    # unknown cells just ahead. Unknown cells beside or behind the robot, or farther, do not count.
    grid = room_grid()
    grid[40:46, 44:48] = -1          # x 2.2..2.4, y 2.0..2.3: 0.3-0.5 m ahead, beside the path
    costmap = costmap_of(grid)
    ctrl = RegulatedPurePursuit()
    path = np.array([[1.2, 2.0], [5.0, 2.0]])
    local = LocalCostmap.from_grid(costmap)
    ctrl.set_path(path, 0.0)
    assert not ctrl.compute((1.9, 2.0, 0.0), local, 0.1, 0.3, 0.0).blocked   # no blind sector
    local.blind = (1.9, 2.0, 0.0, math.radians(29.0), 0.5)
    ctrl.set_path(path, 0.0)
    assert ctrl.compute((1.9, 2.0, 0.0), local, 0.1, 0.3, 0.0).blocked
    blind = [(x, y) for x, y in local.obstacles_near(1.9, 2.0, 1.0) if 2.2 <= x <= 2.4 and 2.0 <= y <= 2.3]
    assert blind and all(math.hypot(x - 1.9, y - 2.0) <= 0.5 and math.atan2(y - 2.0, x - 1.9) <= math.radians(29.0)
                         for x, y in blind)
    assert len(blind) < 24                                       # not the whole patch: the sector's part
    local.blind = (1.9, 2.0, math.pi, math.radians(29.0), 0.5)   # facing away: behind it
    assert not any((2.2 <= x <= 2.4) and (2.0 <= y <= 2.3) for x, y in local.obstacles_near(1.9, 2.0, 1.0))
    local.blind = (1.5, 2.0, 0.0, math.radians(29.0), 0.5)       # 0.7 m away: the camera sees it
    assert not any((2.2 <= x <= 2.4) and (2.0 <= y <= 2.3) for x, y in local.obstacles_near(1.5, 2.0, 1.0))
    # the navigator sets the sector from the robot's pose; 0 turns it off
    assert NavigatorParams().blind_range_m == 0.5
    off = Navigator(NavigatorParams(blind_range_m=0.0))
    off.set_goal((3.0, 2.0, 0.0), (1.9, 2.0, 0.0), costmap, 0.0)
    off.step(0.1, (1.9, 2.0, 0.0), costmap)
    assert off._local.blind is None
    on = Navigator()
    on.set_goal((3.0, 2.0, 0.0), (1.9, 2.0, 0.0), costmap, 0.0)
    on.step(0.1, (1.9, 2.0, 0.0), costmap)
    assert on._local.blind is not None


def test_unknown_cells_beside_a_mapped_wall_keep_counting_as_unknown():
    # Inflation writes the inscribed cost over an unknown cell beside a mapped wall: the
    # costmap alone calls it known. The map it was inflated from still says unknown, and
    # the blind sector takes it from there (floor_d1 seed 0 drove into such a cell at 645 s).
    grid = room_grid()
    grid[46, 48] = 100                 # a mapped wall speck at (2.4, 2.3) ...
    grid[46, 46:48] = -1               # ... and the unknown wall cells beside it, never faced
    costmap = costmap_of(grid)
    assert costmap.to_array()[46, 46] == 99
    blind = (1.95, 2.25, 0.0, math.radians(29.0), 0.5)
    near = lambda local: {(round(x, 3), round(y, 3)) for x, y in local.obstacles_near(1.95, 2.25, 1.0)}
    alone = LocalCostmap.from_grid(costmap)
    alone.blind = blind
    assert (2.325, 2.325) not in near(alone)
    raw = LocalCostmap.from_grid(costmap, unknown=grid < 0)
    raw.blind = blind
    assert {(2.325, 2.325), (2.375, 2.325)} <= near(raw)
    # the navigator reads them from the grid it is given with the costmap
    nav = Navigator()
    g = _core.Grid2D(grid, RES, 0.0, 0.0)
    nav.set_goal((3.0, 2.25, 0.0), (1.95, 2.25, 0.0), costmap, 0.0, grid=g)
    nav.step(0.1, (1.95, 2.25, 0.0), costmap, grid=g)
    assert nav._local.unknown is not None and nav._local.unknown[46, 46]


def test_the_navigator_remembers_its_footprint_as_the_grid_grows():
    from placard_discovery.navigation.navigator import carry_mask
    nav = Navigator(NavigatorParams(blind_range_m=0.0))   # the blind sector would block the way out
    grid = room_grid()
    grid[30:50, 10:30] = -1         # the robot starts in a patch the camera never saw
    costmap = costmap_of(grid)
    status, pose, _, _ = drive(nav, costmap, (1.0, 2.0, 0.0), (3.0, 2.0, 0.0), max_t=30.0)
    assert status == NavStatus.SUCCEEDED
    r, c = int(2.0 / RES), int(1.3 / RES)
    assert nav._swept[r, c] and not nav._swept[r + 8, c]
    # grown by 10 cells on the left and bottom: the same cells, moved
    big = _core.Grid2D(np.zeros((grid.shape[0] + 10, grid.shape[1] + 10), np.int8), RES, -0.5, -0.5)
    moved = carry_mask(nav._swept, nav._grid, big)
    assert moved[r + 10, c + 10] and moved.sum() == nav._swept.sum()


def test_an_arc_over_unknown_cells_the_camera_does_not_see_waits_for_a_look():
    # The path turns left round a corner; beside the robot, left of its heading and outside
    # the camera's 58 deg, lies a patch of unknown cells the arc would sweep (a wall the
    # camera never faced). The robot turns in place towards it before it drives the arc;
    # once the patch is mapped free, it drives on.
    grid = room_grid()
    grid[44:52, 40:46] = -1            # x 2.0..2.3, y 2.2..2.6: ahead-left of (1.9, 2.0)
    costmap = costmap_of(grid)
    path = np.array([[1.9, 2.0], [2.2, 2.1], [2.4, 2.5], [2.5, 3.2]])
    ctrl = RegulatedPurePursuit()
    ctrl.set_path(path, math.pi / 2)
    local = LocalCostmap.from_grid(costmap)
    local.blind = (1.9, 2.0, 0.0, math.radians(29.0), 0.5)
    out = ctrl.compute((1.9, 2.0, 0.0), local, 0.1, 0.1, 0.0)
    assert out.looking and out.w > 0.0 and out.v < 0.1          # slowing, turning left to look
    assert not out.blocked
    seen = LocalCostmap.from_grid(costmap_of(room_grid()))      # the patch mapped free
    seen.blind = local.blind
    ctrl.set_path(path, math.pi / 2)
    out = ctrl.compute((1.9, 2.0, 0.0), seen, 0.1, 0.1, 0.0)
    assert not out.looking and out.v > 0.1
    off = RegulatedPurePursuit(ControllerParams(look_before_sweep=False))
    off.set_path(path, math.pi / 2)
    assert not off.compute((1.9, 2.0, 0.0), local, 0.1, 0.1, 0.0).looking
    # the cells already in the camera's sector are not waited for
    ahead = room_grid()
    ahead[38:42, 48:60] = -1           # x 2.4..3.0, y 1.9..2.1: straight ahead, beyond 0.5 m
    straight = LocalCostmap.from_grid(costmap_of(ahead))
    straight.blind = (1.9, 2.0, 0.0, math.radians(29.0), 0.5)
    ctrl.set_path(np.array([[1.9, 2.0], [5.0, 2.0]]), 0.0)
    assert not ctrl.compute((1.9, 2.0, 0.0), straight, 0.1, 0.3, 0.0).looking


def test_the_robot_radius_is_one_value():
    from placard_discovery.robot import INSCRIBED_PADDING_M, RADIUS_M
    from placard_discovery.sim.simulator import RobotConfig
    from placard_discovery.world.placement import ROBOT_CLEARANCE_M
    assert RobotConfig().radius_m == ControllerParams().robot_radius_m == RADIUS_M
    assert _core.InflationParams().inscribed_radius == pytest.approx(RADIUS_M + INSCRIBED_PADDING_M)
    assert RADIUS_M < ROBOT_CLEARANCE_M < _core.InflationParams().inscribed_radius
    # the drive limits too: the simulator's base and the controller's commands
    robot, ctrl = RobotConfig(), ControllerParams()
    assert (robot.max_v, robot.max_omega, robot.max_acc, robot.max_alpha) == (
        ctrl.max_linear_vel, ctrl.max_angular_vel, ctrl.max_linear_accel, ctrl.max_angular_accel)


def test_make_plan_plans_without_touching_the_goal_and_takes_a_tolerance():
    costmap = costmap_of(room_grid())
    nav = Navigator()
    assert nav.set_goal((4.0, 2.0, 0.0), (1.0, 2.0, 0.0), costmap, 0.0) == NavStatus.ACTIVE
    plan = nav.plan
    other = nav.make_plan((1.0, 1.0), (5.0, 3.0), costmap)
    assert other.found and other.poses_map[-1] == pytest.approx((5.0, 3.0))
    assert nav.goal == (4.0, 2.0, 0.0) and nav.plan is plan and nav.status == NavStatus.ACTIVE
    wall = (5.0, 3.9)                 # in the inscribed zone: no plan, unless within a tolerance
    assert not nav.make_plan((1.0, 2.0), wall, costmap).found
    near = nav.make_plan((1.0, 2.0), wall, costmap, tolerance_m=0.4)
    assert near.found and math.dist(near.poses_map[-1], wall) <= 0.4


def test_clear_costmaps_forgets_the_swept_cells():
    nav = Navigator(NavigatorParams(blind_range_m=0.0))
    grid = room_grid()
    grid[30:50, 10:30] = -1         # the start patch the camera never saw
    costmap = costmap_of(grid)
    status, _, _, _ = drive(nav, costmap, (1.0, 2.0, 0.0), (3.0, 2.0, 0.0), max_t=30.0)
    assert status == NavStatus.SUCCEEDED and nav._swept.any()
    r, c = int(2.0 / RES), int(1.3 / RES)
    unknown = lambda: bool(nav._local._unknown(nav._local.cells[r:r + 1, c:c + 1], c, r)[0, 0])
    assert not unknown()          # swept: known free for the controller
    nav.clear_costmaps()
    assert not nav._swept.any() and nav._grid is costmap
    assert unknown()              # the map's unknown cell again


def test_planner_leaves_a_pocket_sealed_by_the_inscribed_zone():
    # A 1.3 m^2 closet whose 0.6 m door is exactly twice the inscribed radius: the start's
    # traversable cells are sealed in. The search leaves such a pocket through non-lethal
    # cells near the start (as from a start in the inscribed zone); never through a wall.
    g = np.zeros((80, 120), np.int8)
    g[0, :] = g[-1, :] = g[:, 0] = g[:, -1] = 100
    g[24, 0:21] = 100
    g[54, 0:21] = 100
    g[24:55, 20] = 100
    g[34:45, 20] = 0                          # the door: 11 cells, its jambs 0.6 m apart
    costmap = _core.inflate(_core.Grid2D(g, RES, 0.0, 0.0),
                            _core.InflationParams(inscribed_radius=0.30, inflation_radius=0.30))
    start, goal = (0.75, 1.97), (5.0, 1.97)
    assert not GlobalPlanner(pocket_max_m2=0.0).plan(costmap, start, goal).found
    plan = GlobalPlanner().plan(costmap, start, goal)
    assert plan.found
    values = _core.grid_values(costmap, plan.cells[:, 1].astype(np.int64) * 120 + plan.cells[:, 0])
    assert np.all(values < 100)
    # A closed closet stays closed.
    g[34:45, 20] = 100
    closed = _core.inflate(_core.Grid2D(g, RES, 0.0, 0.0),
                           _core.InflationParams(inscribed_radius=0.30, inflation_radius=0.30))
    assert not GlobalPlanner().plan(closed, start, goal).found


def sealed_room():
    """A room 2 x 5 m (larger than a pocket) whose 0.6 m door, in the wall x = 2 m, the
    inscribed zone closes: the jambs' 0.30 m zones meet on the door's line, as specks
    seen on a doorway after the robot drove through close it."""
    g = np.zeros((100, 140), np.int8)
    g[0, :] = g[-1, :] = g[:, 0] = g[:, -1] = 100
    g[:, 40] = 100
    g[44:55, 40] = 0                          # the door: 11 cells, its jambs 0.6 m apart
    return g


def test_trail_opens_the_inscribed_zone_it_passed_and_never_a_wall():
    from placard_discovery.navigation.trail import Trail
    costmap = _core.inflate(_core.Grid2D(sealed_room(), RES, 0.0, 0.0),
                            _core.InflationParams(inscribed_radius=0.30, inflation_radius=0.30))
    trail = Trail()
    assert trail.opened(costmap, 99, 98) is None                 # no trail: nothing to open
    trail.add(4.0, 2.475)
    trail.add(1.5, 2.475)                                        # through the door, filled in
    trail.add(float("nan"), 1.0)                                 # ignored
    pts = trail.points()
    assert len(pts) == 101 and np.all(np.diff(pts[:, 0]) < 0)
    assert np.max(np.abs(np.diff(pts[:, 0]))) <= trail.spacing_m + 1e-9
    opened = trail.opened(costmap, 99, 98)
    a, b = costmap.to_array(), opened.to_array()
    changed = a != b
    assert changed.any() and np.all(a[changed] == 99) and np.all(b[changed] == 98)
    rows, cols = np.nonzero(changed)
    assert np.all(rows == 49)                                    # the trail's own cells only
    trail.add(2.5, 1.0)                                          # across the wall x = 2 m
    a2 = trail.opened(costmap, 99, 98).to_array()
    assert np.all(a2[costmap.to_array() == 100] == 100)          # a wall cell stays a wall


def test_navigator_leaves_a_room_the_inscribed_zone_closed_behind_it():
    # The robot drove into the room; then the zone closed the door. No plan leaves a room
    # this large by the pocket escape, but the trail it came in by is open to it.
    costmap = costmap_of(sealed_room())
    start, goal = (1.0, 2.475, 0.0), (5.0, 2.475, 0.0)
    nav = Navigator()
    assert nav.set_goal(goal, start, costmap, 0.0) == NavStatus.ABORTED
    assert "not reachable from the start" in nav.reason
    assert nav.trail_plans == 0
    nav = Navigator()
    for x in np.arange(5.0, 0.99, -0.1):                       # how it came in
        nav.trail.add(x, 2.475)
    status, pose, _, _ = drive(nav, costmap, start, goal, max_t=60.0)
    assert status == NavStatus.SUCCEEDED, nav.reason
    assert nav.trail_plans >= 1                                # counted for the run's metrics
    assert math.hypot(pose[0] - goal[0], pose[1] - goal[1]) < 0.2
