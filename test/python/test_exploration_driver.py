"""exploration.driver: who holds the base, goals and their results, look-arounds,
interrupts and timeouts (the runner and the explorer node share it)."""

import pytest

from placard_discovery.exploration.driver import ExplorationDriver, Owner
from placard_discovery.exploration.explorer import Explorer, ExplorerState
from placard_discovery.exploration.look_around import LookAround

from test_look_around import RES, corridor_map


class RecordingBase:
    """A base that records what it was asked; ``refuse``: the reason it refuses goals."""

    def __init__(self, refuse=None):
        self.sent, self.cancelled, self.refuse = [], 0, refuse

    def send_goal(self, goal):
        self.sent.append(goal)
        return self.refuse

    def cancel_goal(self):
        self.cancelled += 1


def make(look=True, start_turn=False, **kw):
    e = Explorer()
    e.set_map(corridor_map(), RES, 0.0, 0.0)
    base = RecordingBase(kw.pop("refuse", None))
    la = LookAround(e, rate_rad_s=1.0, settle_s=0.0, start_turn=start_turn) if look else None
    return ExplorationDriver(e, base, la, **kw), e, base


def test_a_goal_is_sent_when_nobody_holds_the_base_and_its_result_goes_to_the_explorer():
    d, e, base = make(look=False)
    d.step(0.0, None)                      # no robot position yet: nothing is sent
    assert base.sent == [] and d.owner == Owner.NONE
    d.step(0.0, (1.5, 1.0))
    assert len(base.sent) == 1 and d.owner == Owner.EXPLORER
    d.step(1.0, (1.5, 1.0))                # the base is busy: no second goal
    assert len(base.sent) == 1
    goal = base.sent[0]
    d.on_goal_result(False, 2.0, "no path")
    assert d.owner == Owner.NONE and e.blacklist == [pytest.approx((goal.x, goal.y))]
    d.step(3.0, (1.5, 1.0))                # the other end of the corridor next
    assert len(base.sent) == 2 and base.sent[1].x != pytest.approx(goal.x)


def test_a_refused_goal_fails_at_once():
    d, e, base = make(look=False, refuse="start is in an obstacle")
    d.step(0.0, (1.5, 1.0))
    assert d.owner == Owner.NONE and e.goals_failed == 1 and len(e.blacklist) == 1


def test_the_start_turn_comes_first_and_the_goal_after_it():
    d, e, base = make(start_turn=True)
    d.start(0.0)
    assert d.owner == Owner.LOOK
    d.step(0.5, (1.5, 1.0))
    assert base.sent == []
    assert d.turn_rate(1.0) == 1.0
    assert d.turn_rate(7.0) is None and d.owner == Owner.NONE
    d.step(7.1, (1.5, 1.0))
    assert len(base.sent) == 1 and d.owner == Owner.EXPLORER


def test_interrupt_cancels_the_goal_and_waits_for_the_start_turn():
    d, e, base = make(start_turn=True)
    d.start(0.0)
    # the robot has not seen around its start yet: an interrupt waits for the turn
    assert not d.interrupt("placard") and d.owner == Owner.LOOK
    assert e.state != ExplorerState.INTERRUPTED
    d.take()                               # another client taking the base owes the turn
    assert d.owner == Owner.STRATEGY
    d.release()
    assert d.resume(2.0) is False          # (not interrupted)
    d.start(2.0)
    assert d.owner == Owner.LOOK           # the start turn was owed
    assert d.turn_rate(9.0) is None
    d.step(9.0, (1.5, 1.0))
    assert d.owner == Owner.EXPLORER
    assert d.interrupt("placard") and base.cancelled == 1 and d.owner == Owner.NONE
    d.on_goal_result(True, 10.0)           # a late result of the cancelled goal: ignored
    assert e.goal is None and e.goals_failed == 0
    assert d.resume(11.0) and d.owner == Owner.NONE    # no turn is owed any more


def test_another_client_holds_the_base_until_it_releases_it():
    d, e, base = make(look=False)
    d.step(0.0, (1.5, 1.0))
    d.take()
    assert d.owner == Owner.STRATEGY and base.cancelled == 1
    d.step(1.0, (1.5, 1.0))
    assert len(base.sent) == 1 and not d.done
    d.release()
    d.step(2.0, (1.5, 1.0))
    assert len(base.sent) == 2


def test_a_goal_not_reached_in_time_fails():
    d, e, base = make(look=False, goal_timeout_s=30.0)
    d.step(0.0, (1.5, 1.0))
    d.step(29.0, (1.5, 1.0))
    assert d.owner == Owner.EXPLORER
    d.step(31.0, (1.5, 1.0))
    assert base.cancelled == 1 and e.goals_failed == 1
    assert d.owner == Owner.EXPLORER       # and the next goal went out in the same step
    assert len(base.sent) == 2


def test_done_only_when_the_explorer_is_done_and_the_base_is_free():
    d, e, base = make(look=False)
    cells = corridor_map()
    cells[1:19, 0] = cells[1:19, 59] = 100     # closed: no frontier
    e.set_map(cells, RES, 0.0, 0.0)
    d.step(0.0, (1.5, 1.0))
    assert e.done and d.done and base.sent == []
    d.take()
    assert not d.done
    with pytest.raises(ValueError):
        ExplorationDriver(e, base, goal_timeout_s=-1.0)


def test_a_goal_whose_frontier_was_seen_on_the_way_gives_way_to_the_next():
    for replan in (True, False):
        d, e, base = make(look=False, replan_on_cleared_goal=replan)
        d.step(0.0, (1.5, 1.0))
        assert base.sent[0].x < 1.0            # the left end, nearer
        d.step(1.0, (1.2, 1.0))                # the map did not change: nothing to look at
        assert base.cancelled == 0
        cells = corridor_map()
        cells[1:19, 0] = 100                   # the left end turns out to be a wall
        e.apply_patch(0, 0, cells[:, :1].copy())
        d.step(2.0, (1.0, 1.0))
        if replan:                             # given up (as reached) and the right end sent
            assert base.cancelled == 1 and d.n_cleared == 1 and e.goals_failed == 0
            assert len(base.sent) == 2 and base.sent[1].x > 5.0 and d.owner == Owner.EXPLORER
        else:                                  # the paper's: driven to its end
            assert base.cancelled == 0 and len(base.sent) == 1


def test_a_pause_holds_against_every_resume_until_it_is_lifted():
    d, e, base = make(look=False)
    d.step(0.0, (1.5, 1.0))
    assert d.owner == Owner.EXPLORER
    assert d.pause(True, 1.0) and base.cancelled == 1 and e.state == ExplorerState.INTERRUPTED
    assert not d.pause(True, 1.5)            # already paused
    assert d.resume(2.0) is False            # a strategy's resume after its scan: refused
    d.step(3.0, (1.5, 1.0))
    assert len(base.sent) == 1 and e.state == ExplorerState.INTERRUPTED
    assert d.pause(False, 4.0) and e.state != ExplorerState.INTERRUPTED
    d.step(5.0, (1.5, 1.0))
    assert len(base.sent) == 2
    assert not d.pause(False, 6.0)           # not paused


def test_a_pause_during_the_start_turn_interrupts_when_the_turn_ends():
    d, e, base = make(start_turn=True)
    d.start(0.0)
    assert d.pause(True, 0.1) and d.owner == Owner.LOOK     # the start turn first
    assert d.turn_rate(9.0) is None
    d.step(9.0, (1.5, 1.0))
    assert base.sent == [] and e.state == ExplorerState.INTERRUPTED
