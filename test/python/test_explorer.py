"""The interruptible frontier explorer: goal choice, blacklist, done, interrupt/resume."""

import math

import numpy as np
import pytest

from placard_discovery.exploration.explorer import Explorer, ExplorerState
from placard_discovery.exploration.replay import record_exploration

RES = 0.1


def corridor_map():
    """A 60 x 20 free corridor, walls top and bottom, unknown at both ends:
    a frontier blob at x = 0.05 + ... left end (18 cells) and at the right end."""
    cells = np.full((20, 60), 100, np.int8)
    cells[1:19, :] = 0
    cells[1:19, 0] = -1
    cells[1:19, 59] = -1
    return cells


def make(cells, robot_xy, **kw):
    e = Explorer(**kw)
    e.set_map(cells, RES, 0.0, 0.0)
    e.set_robot(*robot_xy)
    return e


def test_idle_until_map_and_pose():
    e = Explorer()
    assert e.next_goal() is None and e.state == ExplorerState.IDLE
    e.set_map(corridor_map(), RES, 0.0, 0.0)
    assert e.next_goal() is None and e.state == ExplorerState.IDLE
    e.set_robot(1.0, 1.0)
    assert e.next_goal() is not None and e.state == ExplorerState.EXPLORING
    # A first map with nothing known yet (or the robot off the grid) is not "done".
    blank = Explorer()
    blank.set_map(np.full((20, 20), -1, np.int8), RES, 0.0, 0.0)
    blank.set_robot(1.0, 1.0)
    assert blank.next_goal() is None and blank.state == ExplorerState.IDLE and blank.reason
    cells = np.full((20, 20), -1, np.int8)
    cells[8:12, 8:12] = 0
    blank.set_map(cells, RES, 0.0, 0.0)
    assert blank.next_goal() is not None and blank.reason == ""
    blank.set_robot(-5.0, 1.0)
    assert blank.next_goal() is None and blank.state == ExplorerState.IDLE


def test_nearest_centroid_then_blacklist_then_done():
    e = make(corridor_map(), (1.5, 1.0))
    g = e.next_goal()
    # the left blob: cells x = 1 (column next to the unknown one), y = 1..18
    assert g.centroid == pytest.approx((0.15, 1.0))
    assert (g.x, g.y) == pytest.approx(g.centroid) and g.blob_size == 18
    assert g.distance_m == pytest.approx(1.35)
    assert e.status()["frontiers_left"] == 2 and e.status()["has_goal"]
    e.on_goal_result(False)                      # unreachable: never chosen again
    assert e.blacklist == [pytest.approx((0.15, 1.0))]
    g = e.next_goal()
    assert g.centroid == pytest.approx((5.85, 1.0))
    assert math.isclose(g.yaw, 0.0, abs_tol=1e-9)
    e.on_goal_result(False)
    assert e.next_goal() is None
    assert e.done and e.state == ExplorerState.DONE and e.status()["state_name"] == "done"
    assert (e.goals_sent, e.goals_failed) == (2, 2)


def test_blacklist_radius_and_refresh_after_success():
    cells = corridor_map()
    e = make(cells, (1.5, 1.0), blacklist_radius_m=0.0)
    e.next_goal()
    # The robot got there and saw the left end: a wall. The list is refreshed.
    cells[1:19, 0] = 100
    e.set_map(cells, RES, 0.0, 0.0)
    e.on_goal_result(True)
    assert [b.centroid for b in e.blobs] == [pytest.approx((5.85, 1.0))]
    assert not e.blacklist
    # A failure with radius 0 blocks only that exact goal; a neighbouring centroid is fine.
    assert e.next_goal() is not None
    e.on_goal_result(False)
    assert e.next_goal() is None and e.done


def test_goal_cleared_when_its_frontier_is_explored_on_the_way():
    cells = corridor_map()
    e = make(cells, (1.5, 1.0))
    assert not e.goal_cleared()           # no goal yet
    e.next_goal()
    assert not e.goal_cleared(0.3)
    cells[1:19, 0] = 100                  # seen from afar: the left end is a wall
    e.set_map(cells, RES, 0.0, 0.0)
    assert e.goal_cleared(0.3)
    assert e.goal is not None             # the caller decides: cancel, report, re-plan
    e.on_goal_result(True)
    assert e.next_goal().centroid == pytest.approx((5.85, 1.0))


def test_goal_points():
    # An L-shaped frontier: its centroid lies off the frontier, in the unknown corner.
    cells = np.full((20, 20), -1, np.int8)
    cells[0:10, 0:10] = 0
    cells[0:9, 0:9] = 0
    cells[9, 0:10] = 0
    cells[0:10, 9] = 0
    kinds = {k: make(cells, (0.25, 0.25), goal_point=k).next_goal() for k in
             ("centroid", "closest", "free_centroid")}
    c = kinds["centroid"]
    assert (c.x, c.y) == pytest.approx(c.centroid)
    cl = kinds["closest"]
    assert cells[int(cl.y / RES), int(cl.x / RES)] == 0 and (cl.x, cl.y) != pytest.approx(c.centroid)
    fc = kinds["free_centroid"]          # the centroid cell (6, 6) is free here: kept
    assert (fc.x, fc.y) == pytest.approx(c.centroid)
    cells[5:8, 5:8] = 100                # an obstacle under the centroid: the closest cell
    fc = make(cells, (0.25, 0.25), goal_point="free_centroid").next_goal()
    assert cells[int(fc.y / RES), int(fc.x / RES)] == 0 and (fc.x, fc.y) != pytest.approx(fc.centroid)


def test_a_goal_reached_but_not_cleared_is_not_sent_again():
    e = make(corridor_map(), (1.5, 1.0))
    first = e.next_goal()
    e.set_robot(first.x, first.y)          # got there; the map did not change
    e.on_goal_result(True)
    second = e.next_goal()
    assert second.centroid == pytest.approx((5.85, 1.0))
    assert e.goals_unclearable == 1 and e.blacklist == [pytest.approx((0.15, 1.0))]
    off = make(corridor_map(), (1.5, 1.0), blacklist_uncleared=False)
    first = off.next_goal()
    off.set_robot(first.x, first.y)
    off.on_goal_result(True)
    assert off.next_goal().centroid == pytest.approx(first.centroid)   # sent again
    # A reached goal whose blob moved on (the robot saw more) is fine.
    cells = corridor_map()
    e = make(cells, (1.5, 1.0))
    e.next_goal()
    cells[1:19, 0] = 0
    cells = np.hstack([np.full((20, 20), -1, np.int8), cells])  # new geometry: 2 m more to the left
    cells[0, :21] = 100
    cells[19, :21] = 100
    cells[1:19, 1:21] = 0
    e.set_map(cells, RES, -2.0, 0.0)
    e.on_goal_result(True)
    g = e.next_goal()
    assert g.centroid == pytest.approx((-1.85, 1.0)) and not e.blacklist


def test_goal_clearance_keeps_goals_off_walls_and_skips_narrow_blobs():
    # Corridor walls at rows 0 and 19 (y = 0.05 and 1.95 m); the left frontier is column 1.
    # Rows 9 and 10 are 0.9 m from the nearer wall, every other row less.
    cells = corridor_map()
    e = make(cells, (1.5, 1.0), goal_point="closest", goal_clearance_m=0.85)
    g = e.next_goal()
    assert (g.x, g.y) == pytest.approx((0.15, 0.95))
    e = make(cells, (1.5, 1.0), goal_point="closest", goal_clearance_m=0.9)
    assert e.next_goal() is None and e.done   # no cell is more than 0.9 m from a wall
    # free_centroid: the centroid (0.15, 1.0) falls in cell (1, 10), free and clear.
    e = make(cells, (1.5, 1.0), goal_point="free_centroid", goal_clearance_m=0.3)
    g = e.next_goal()
    assert (g.x, g.y) == pytest.approx((0.15, 1.0))
    cells[10, 2] = 100                        # a post right beside it: not clear any more
    e = make(cells, (1.5, 1.0), goal_point="free_centroid", goal_clearance_m=0.3)
    g = e.next_goal()
    assert (g.x, g.y) == pytest.approx((0.15, 0.75))   # row 7: the nearest cell > 0.3 m from it
    with pytest.raises(ValueError):
        Explorer(goal_clearance_m=-1.0)


def test_small_blobs_are_pruned():
    cells = np.full((12, 12), 100, np.int8)
    cells[1:11, 1:11] = 0
    cells[1:10, 11] = -1          # 9 frontier cells on the right: pruned at 10
    e = make(cells, (0.5, 0.5))
    assert e.next_goal() is None and e.done
    cells[10, 11] = -1            # 10 cells
    e.set_map(cells, RES, 0.0, 0.0)
    assert e.next_goal().blob_size == 10 and e.state == ExplorerState.EXPLORING


def test_interrupt_and_resume():
    e = make(corridor_map(), (1.5, 1.0))
    assert e.next_goal() is not None
    assert e.interrupt("placard seen")
    assert e.state == ExplorerState.INTERRUPTED and e.reason == "placard seen"
    assert e.goal is None and e.next_goal() is None   # no goals while interrupted
    e.on_goal_result(False)                           # the cancelled goal: not blacklisted
    assert not e.blacklist
    assert e.resume() and e.state == ExplorerState.EXPLORING and e.reason == ""
    assert not e.resume()
    assert e.next_goal().centroid == pytest.approx((0.15, 1.0))
    e.on_goal_result(False)
    e.on_goal_result(False)                           # no goal any more: ignored
    e.next_goal()
    e.on_goal_result(False)
    assert e.next_goal() is None and e.done
    # done, it can still be held (a client drives after exploration): resume looks again
    assert e.interrupt("a visit after exploration") and e.state == ExplorerState.INTERRUPTED
    assert e.next_goal() is None and e.resume() and e.next_goal() is None and e.done


def test_path_rule_prefers_the_blob_that_is_nearer_by_path():
    # Two halves of a 4 m x 4 m room split by a wall (x = 2.0 m) with a door at the bottom.
    # Robot high in the left half. Left blob: low on the left edge, 3.3 m away by line and
    # 3.1 m by path. Right blob: high on the right edge, 2.3 m away in a straight line
    # but some 5 m by path, down through the door and up again.
    cells = np.full((40, 40), 100, np.int8)
    cells[1:39, 1:39] = 0
    cells[10:39, 20] = 100               # the wall; door at rows 1..9
    cells[1:11, 0] = -1                  # unknown beyond the left edge, low
    cells[28:39, 39] = -1                # unknown beyond the right edge, high
    robot = (1.55, 3.55)
    by_line = make(cells, robot)
    by_path = make(cells, robot, goal_rule="path")
    gl, gp = by_line.next_goal(), by_path.next_goal()
    assert gl.centroid == pytest.approx((3.85, 3.35))
    assert gl.distance_m == pytest.approx(math.hypot(3.85 - 1.55, 3.35 - 3.55))
    assert gp.centroid == pytest.approx((0.15, 0.6))
    assert 14 * math.sqrt(2) * RES + 11 * RES == pytest.approx(gp.distance_m, abs=1e-5)  # to its nearest cell
    # A blob the path rule cannot reach is dropped: close the door.
    cells[1:10, 20] = 100
    cells[1:11, 0] = 100
    e = make(cells, robot, goal_rule="path")
    assert e.next_goal() is None and e.done


def test_a_frontier_behind_a_gap_narrower_than_the_robot_is_unreachable():
    # As above, but the door is 0.2 m wide: the right blob is seen through it and has free
    # cells with the clearance, but no path with the clearance leads there.
    cells = np.full((40, 40), 100, np.int8)
    cells[1:39, 1:39] = 0
    cells[3:39, 20] = 100
    cells[1:11, 0] = -1
    cells[28:39, 39] = -1
    robot = (1.55, 3.55)
    e = make(cells, robot)
    events = []
    e.on_event = events.append
    assert e.next_goal().centroid == pytest.approx((0.15, 0.6))
    assert e.drops["unreachable"] == 1 and e.drops["blacklisted"] == 0
    cells[1:11, 0] = 100                     # the left end is a wall after all
    e.set_map(cells, RES, 0.0, 0.0)
    e.on_goal_result(True)
    assert e.next_goal() is None and e.done
    assert "no reachable frontier left" in e.reason and "1 unreachable" in e.reason
    assert any("done" in m for m in events)
    assert e.stats()["dropped"]["unreachable"] == 1
    # Without the check, the old rule: the nearest blob by line, whatever the path.
    old = make(cells, robot, check_reachable=False)
    assert old.next_goal().centroid == pytest.approx((3.85, 3.35))


def test_a_blacklisted_goal_is_retried_when_the_map_near_it_changes():
    cells = corridor_map()
    e = make(cells, (1.5, 1.0))
    e.next_goal()
    e.on_goal_result(False, "no path")        # the left end: blacklisted
    assert e.next_goal().centroid == pytest.approx((5.85, 1.0))
    e.on_goal_result(False, "no path")        # the right end too: done
    assert e.next_goal() is None and e.done
    assert e.stats()["dropped"]["blacklisted"] == 2 and "2 blacklisted" in e.reason
    # The map near the left goal changes (30 cells: a cabinet seen beside it): tried again.
    cells[2:8, 3:8] = 100
    e.set_map(cells, RES, 0.0, 0.0)
    again = e.next_goal()
    assert again is not None and again.centroid[0] < 1.0 and e.goals_retried == 1
    assert not e.done
    # A goal that fails max_failures times stays blacklisted, whatever changes.
    strict = make(corridor_map(), (1.5, 1.0), max_failures=1, retry_changed_cells=1)
    strict.next_goal()
    strict.on_goal_result(False)
    c2 = corridor_map()
    c2[5:15, 1:4] = 100
    strict.set_map(c2, RES, 0.0, 0.0)
    assert strict.next_goal().centroid == pytest.approx((5.85, 1.0))


def test_a_blacklisted_goal_is_retried_from_another_side():
    e = make(corridor_map(), (1.5, 1.0), retry_changed_cells=0, retry_distance_m=3.0)
    e.next_goal()
    e.on_goal_result(False)
    e.set_robot(2.0, 1.0)                     # 0.5 m from where it failed: still blocked
    assert e.next_goal().centroid == pytest.approx((5.85, 1.0))
    e.on_goal_result(True)
    e.set_robot(5.0, 1.0)                     # 3.5 m away now: the left end is tried again
    cells = corridor_map()
    cells[1:19, 59] = 100                     # (the right end was a wall)
    e.set_map(cells, RES, 0.0, 0.0)
    assert e.next_goal().centroid == pytest.approx((0.15, 1.0)) and e.goals_retried == 1


def test_another_side_is_every_side_it_failed_from():
    # Failed from x = 1.5, released at x = 5.0 and failed from there: back near 1.5 (3.5 m
    # from the last side, 0 m from the first) it is not released; only a third side is.
    cells = corridor_map()
    cells[1:19, 59] = 100                     # one frontier: the left end
    e = make(cells, (1.5, 1.0), retry_changed_cells=0, retry_distance_m=3.0)
    e.next_goal()
    e.on_goal_result(False)
    e.set_robot(5.0, 1.0)
    assert e.next_goal() is not None and e.goals_retried == 1
    e.on_goal_result(False)                   # failed from x = 5 as well
    e.set_robot(1.6, 1.0)
    assert e.next_goal() is None and e.done
    assert e.entries[0].failed_from == [pytest.approx((1.5, 1.0)), pytest.approx((5.0, 1.0))]


def test_a_goal_failed_at_is_not_retried_from_another_side():
    # The robot stood at the goal and its frontier stayed: from any side it would stand
    # there again. It is released by a change of the map near it, not by the robot's side.
    cells = corridor_map()
    cells[1:19, 59] = 100
    e = make(cells, (1.5, 1.0), retry_distance_m=3.0)
    first = e.next_goal()
    e.set_robot(first.x + 0.1, first.y)       # at the goal: the drive failed there
    e.on_goal_result(False, "its frontier survived a look-around")
    assert e.entries[0].at_goal
    e.set_robot(5.0, 1.0)                     # 4.7 m away
    assert e.next_goal() is None and e.done and e.goals_retried == 0
    cells[2:8, 3:8] = 100                     # the map near it changes: tried again
    e.set_map(cells, RES, 0.0, 0.0)
    assert e.next_goal() is not None and e.goals_retried == 1


def test_gain_weight_prefers_a_long_frontier_a_little_farther():
    cells = corridor_map()
    cells[19, 30:59] = -1                     # the right end's frontier runs along the top too
    for gain, left in ((0.0, True), (1.0 / 3.0, False)):
        e = make(cells, (2.3, 1.0), gain_weight=gain)
        g = e.next_goal()
        assert (g.centroid[0] < 1.0) == left, (gain, g)
    with pytest.raises(ValueError):
        Explorer(gain_weight=-1.0)


def test_a_released_goal_waits_for_its_turn():
    # Released for another try, a goal stays free to be chosen until it fails again, even
    # when a nearer goal comes first (it used to be blocked again at the next refresh: on
    # floor_d1 a door's frontier was lost so, and exploration ended at 16 % of the floor).
    e = make(corridor_map(), (1.5, 1.0), retry_changed_cells=0, retry_distance_m=3.0)
    e.next_goal()
    e.on_goal_result(False)                   # the left end: blacklisted
    e.set_robot(5.0, 1.0)                     # 3.5 m away: released, but the right end is nearer
    assert e.next_goal().centroid == pytest.approx((5.85, 1.0)) and e.goals_retried == 1
    e.on_goal_result(False)                   # the right end fails as well
    again = e.next_goal()
    assert again is not None and again.centroid == pytest.approx((0.15, 1.0))
    e.on_goal_result(False)                   # failing again blocks it again
    assert e.next_goal() is None and e.done


def test_failures_in_a_row_without_moving_are_the_robot_not_the_frontiers():
    cells = corridor_map()
    cells[19, 30:40] = -1                     # a third frontier: a gap in the top wall
    e = make(cells, (3.0, 1.0))
    for i in range(2):
        assert e.next_goal() is not None
        e.on_goal_result(False, "no progress")
    assert len(e.blacklist) == 2 and not e.done
    e.next_goal()
    e.on_goal_result(False, "no progress")   # the third in a row, still at (3.0, 1.0)
    assert e.done and "cannot move" in e.reason and e.blacklist == []
    assert e.stats()["goals_stuck"] == 3
    assert e.next_goal() is None and e.done   # still stuck
    e.set_robot(3.5, 1.0)                     # it moved: every frontier is open again
    assert e.next_goal() is not None and not e.done
    # Failures from different places are about the frontiers: blacklisted, not "stuck".
    m = make(cells, (3.0, 1.0))
    for x in (3.0, 3.5, 4.0):
        m.set_robot(x, 1.0)
        m.next_goal()
        m.on_goal_result(False, "no progress")
    assert m.next_goal() is None and m.done and "cannot move" not in m.reason
    assert len(m.blacklist) == 3


def test_a_frontier_cut_by_specks_is_one_blob():
    # An 18-cell frontier at the left end cut by occupied specks every 6 cells: pieces of
    # 5 cells each, all pruned at 8-connectivity; one blob when one-cell gaps link.
    cells = corridor_map()
    cells[1:19, 59] = 100
    for y in (6, 12):
        cells[y, 1] = 100
    cells[1:19, 2:4] = 0
    e8 = make(cells, (1.5, 1.0), blob_link_cells=1, min_blob_cells=8)
    assert e8.next_goal() is None and e8.drops["too_small"] == 3
    e = make(cells, (1.5, 1.0), min_blob_cells=8)
    g = e.next_goal()
    assert g is not None and g.blob_size == 16


def test_bad_parameters():
    with pytest.raises(ValueError):
        Explorer(goal_rule="random")
    with pytest.raises(ValueError):
        Explorer(min_blob_cells=0)
    with pytest.raises(TypeError):
        Explorer(min_blob_size=3)


def test_explores_a_building_until_done():
    # Three rooms off a corridor, doors one metre wide; unknown outside is solid.
    gt = np.full((80, 120), 100, np.int8)
    gt[35:45, 5:115] = 0                          # corridor
    for x0 in (10, 50, 90):
        gt[5:30, x0:x0 + 20] = 0                  # rooms below ...
        gt[30:35, x0 + 5:x0 + 15] = 0             # ... with doors
        gt[50:75, x0:x0 + 20] = 0                 # rooms above ...
        gt[45:50, x0 + 5:x0 + 15] = 0
    rec = record_exploration(gt, RES, (0.0, 0.0), (1.0, 4.0), max_updates=5000)
    assert rec.finished
    known = np.full(gt.shape, -1, np.int8)
    for u in rec.updates:
        h, w = u.patch.shape
        known[u.y0:u.y0 + h, u.x0:u.x0 + w] = u.patch
    seen_free = ((known == 0) & (gt == 0)).sum() / (gt == 0).sum()
    assert seen_free > 0.98
    assert not ((known == 0) & (gt != 0)).any()   # the sensor never sees through walls


def test_goal_clearance_is_updated_incrementally_and_exactly():
    from placard_discovery import _core
    rng = np.random.default_rng(0)
    cells = np.full((60, 80), -1, np.int8)
    e = Explorer(goal_point="closest", goal_clearance_m=0.3)
    e.set_map(cells, RES, 0.0, 0.0)
    params = _core.InflationParams(inscribed_radius=0.3, inflation_radius=0.3)
    for _ in range(100):
        x0, y0 = int(rng.integers(0, 70)), int(rng.integers(0, 50))
        patch = np.where(rng.random((8, 8)) < 0.8, 0, 100).astype(np.int8)
        e.apply_patch(x0, y0, patch)
        cells[y0:y0 + 8, x0:x0 + 8] = patch
        full = _core.inflate(_core.Grid2D(cells, RES), params).to_array()
        assert np.array_equal(e._clearance_costmap().to_array(), full)


def test_a_failed_frontier_stays_blacklisted_when_its_goal_point_wanders():
    # A ragged SLAM face: the left end's frontier (4 m) fails; then a wall is seen along
    # its lower part and its goal point moves 0.75 m, beyond blacklist_radius_m. It is the
    # same frontier (most of its cells failed before): still blocked. Matching points only
    # (blacklist_overlap 0, a blacklist of goal points) sends it again as a new goal.
    def tall():
        cells = np.full((42, 60), 100, np.int8)
        cells[1:41, :] = 0
        cells[1:41, 0] = -1
        cells[1:41, 59] = 100
        return cells

    for overlap, blocked in ((0.5, True), (0.0, False)):
        cells = tall()
        e = make(cells, (1.5, 2.0), retry_changed_cells=0, retry_distance_m=0.0,
                 blacklist_overlap=overlap)
        g = e.next_goal()
        assert g.centroid == pytest.approx((0.15, 2.1))
        e.on_goal_result(False, "no path")
        cells[1:16, 0] = 100                   # the lower part is a wall: the face shrinks
        e.set_map(cells, RES, 0.0, 0.0)
        again = e.next_goal()
        if blocked:
            assert again is None and e.done and e.drops["blacklisted"] == 1
        else:
            assert again is not None and again.y - g.y > 0.5
            e.on_goal_result(False, "no path")
            assert len(e.entries) == 2            # a new entry for the same frontier


def test_a_wandering_frontier_counts_its_failures_on_one_entry():
    # Released (the robot moved to another side), the frontier fails again with its goal
    # point moved: the failure is counted on its first entry, which moves to the new point.
    cells = np.full((42, 60), 100, np.int8)
    cells[1:41, :] = 0
    cells[1:41, 0] = -1
    e = make(cells, (1.5, 2.0), retry_changed_cells=0, retry_distance_m=3.0, max_failures=2)
    g = e.next_goal()
    e.on_goal_result(False)
    cells[1:16, 0] = 100
    e.set_map(cells, RES, 0.0, 0.0)
    e.set_robot(4.8, 2.0)                       # 3.3 m from where it failed: released
    again = e.next_goal()
    assert again is not None and again.x < 1.0 and again.y - g.y > 0.5
    e.on_goal_result(False)
    assert len(e.entries) == 1 and e.entries[0].failures == 2 and e.goals_moved == 1
    assert (e.entries[0].x, e.entries[0].y) == pytest.approx((again.x, again.y))
    e.set_robot(1.5, 2.0)
    assert e.next_goal() is None and e.done     # two failures: blacklisted for good
    with pytest.raises(ValueError):
        Explorer(blacklist_overlap=1.5)


def closet_map():
    """A 1.3 m^2 closet (x 1..9, y 13..26) in the corner of a hall whose right end is
    unknown; the closet's door, 0.6 m in the wall x = 10, is exactly twice the 0.3 m goal
    clearance: the jambs' clearance zones meet on the door's line."""
    cells = np.full((40, 60), 100, np.int8)
    cells[1:39, 1:59] = 0
    cells[1:39, 59] = -1
    cells[12, 0:11] = 100
    cells[27, 0:11] = 100
    cells[12:28, 10] = 100
    cells[17:23, 10] = 0
    return cells


def test_a_robot_in_a_pocket_sealed_by_the_clearance_is_not_done():
    # The robot stands in the closet, whose clear cells the clearance zone seals off
    # (a speck on a ragged doorway it drove through does the same): the hall's frontier
    # is reachable the way the planner leaves such a pocket (over non-lethal cells
    # within START_ESCAPE_M), so exploration goes on instead of ending "unreachable".
    e = make(closet_map(), (0.75, 1.95))
    goal = e.next_goal()
    assert goal is not None and goal.centroid[0] > 5.0, (e.reason, e.drops)
    assert e.drops["unreachable"] == 0
    # In a room larger than a pocket (the closet 4 m deep) the clearance still holds...
    big = np.full((80, 60), 100, np.int8)
    big[1:79, 1:59] = 0
    big[1:79, 59] = -1
    big[:, 10] = 100
    big[37:43, 10] = 0
    e = make(big, (0.45, 3.95))
    assert e.next_goal() is None and e.drops["unreachable"] == 1
    # ... but not across the trail the robot came in by: it fits where its centre passed.
    e = make(big, (3.0, 4.0))
    for x in np.arange(3.0, 0.44, -0.1):
        e.set_robot(x, 4.0)
    goal = e.next_goal()
    assert goal is not None and goal.centroid[0] > 5.0, (e.reason, e.drops)
    assert e.drops["unreachable"] == 0

