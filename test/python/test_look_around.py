"""The look-around of exploration.look_around: timing, the goal result it holds back, and
what it reports after the turn (the runner and the explorer node share it)."""

import math

import numpy as np
import pytest

from placard_discovery.exploration.explorer import Explorer
from placard_discovery.exploration.look_around import LookAround

RES = 0.1


def corridor_map():
    """60 x 20 cells, walls top and bottom, unknown at both ends (two frontier blobs)."""
    cells = np.full((20, 60), 100, np.int8)
    cells[1:19, :] = 0
    cells[1:19, 0] = -1
    cells[1:19, 59] = -1
    return cells


def explorer_at(cells, xy):
    e = Explorer()
    e.set_map(cells, RES, 0.0, 0.0)
    e.set_robot(*xy)
    return e


def test_start_turns_for_one_full_turn_plus_settle():
    look = LookAround(explorer_at(corridor_map(), (1.5, 1.0)), rate_rad_s=0.5, settle_s=2.0)
    assert look.step(0.0) is None and not look.active
    look.start(10.0)
    assert look.duration_s == pytest.approx(2 * math.pi / 0.5 + 2.0)
    assert look.step(10.0) == 0.5 and look.step(10.0 + look.duration_s - 0.01) == 0.5
    assert look.step(10.0 + look.duration_s) is None and not look.active
    assert look.n_turns == 1
    with pytest.raises(ValueError):
        LookAround(Explorer(), rate_rad_s=0.0)


def test_a_failed_goal_goes_straight_to_the_explorer():
    e = explorer_at(corridor_map(), (1.5, 1.0))
    look = LookAround(e)
    goal = e.next_goal()
    assert not look.on_goal_result(False, 5.0) and not look.active
    assert e.blacklist == [pytest.approx((goal.x, goal.y))] and e.goal is None


def test_reached_goal_whose_frontier_is_gone_is_reported_at_once():
    cells = corridor_map()
    e = explorer_at(cells, (1.5, 1.0))
    look = LookAround(e)
    e.next_goal()
    cells[1:19, 0] = 100                        # the left end was a wall
    e.set_map(cells, RES, 0.0, 0.0)
    assert not look.on_goal_result(True, 5.0)
    assert e.goal is None and not e.blacklist and e.goals_failed == 0


def test_persisting_frontier_earns_a_turn_then_a_result():
    # The frontier stays through the turn: reported failed (blacklisted).
    cells = corridor_map()
    e = explorer_at(cells, (1.5, 1.0))
    look = LookAround(e, rate_rad_s=1.0, settle_s=0.0)
    goal = e.next_goal()
    assert look.on_goal_result(True, 0.0) and look.active and look.goal is goal
    assert e.goal is goal                       # the result waits for the turn
    assert look.step(1.0) == 1.0
    assert look.step(2 * math.pi) is None
    assert e.goal is None and e.goals_failed == 1 and e.blacklist == [pytest.approx((goal.x, goal.y))]
    # The turn clears it: reported reached.
    cells = corridor_map()
    e = explorer_at(cells, (1.5, 1.0))
    look = LookAround(e, rate_rad_s=1.0, settle_s=0.0)
    e.next_goal()
    assert look.on_goal_result(True, 0.0)
    cells[1:19, 0] = 100
    e.set_map(cells, RES, 0.0, 0.0)
    assert look.step(10.0) is None
    assert e.goal is None and e.goals_failed == 0 and not e.blacklist


def test_cancel_drops_the_held_goal_result():
    e = explorer_at(corridor_map(), (1.5, 1.0))
    look = LookAround(e, rate_rad_s=1.0, settle_s=0.0)
    e.next_goal()
    assert look.on_goal_result(True, 0.0)
    e.interrupt("placard seen")                 # the explorer abandons its goal
    look.cancel()
    assert look.step(100.0) is None and not e.blacklist and e.goals_failed == 0


def test_an_interrupted_start_turn_is_owed_until_resume():
    e = explorer_at(corridor_map(), (1.5, 1.0))
    look = LookAround(e, rate_rad_s=0.5, settle_s=0.0)
    look.start(0.0)                       # the start turn ...
    look.cancel()                         # ... cut short by an interrupt
    assert not look.active and look.start_pending
    assert look.resume(5.0) and look.active and look.until_s == pytest.approx(5.0 + look.duration_s)
    assert not look.start_pending and not look.resume(6.0)   # owed once
    # a goal's turn cut short is not owed (the goal is abandoned, as an interrupted goal)
    e.next_goal()
    goal = e.goal
    look = LookAround(e, rate_rad_s=0.5)
    look.start(0.0, goal)
    look.cancel()
    assert not look.start_pending and not look.resume(1.0)


def test_the_start_turn_can_be_owed_from_construction():
    e = explorer_at(corridor_map(), (1.5, 1.0))
    assert not LookAround(e).resume(0.0)                  # by default nothing is owed
    look = LookAround(e, rate_rad_s=0.5, settle_s=0.0, start_turn=True)
    assert look.start_pending and not look.active
    assert look.resume(2.0) and look.active and look.goal is None   # exploration starts: the turn
    assert look.step(2.0 + look.duration_s - 0.1) == 0.5
    assert not look.resume(3.0)                           # owed once
