"""The exploration driver: what the explorer node does with the explorer, once.

The explorer (:mod:`~placard_discovery.exploration.explorer`) decides where to go; someone
has to send its goals to the robot's base, give it their results, turn the robot in place
for a look-around (:mod:`~placard_discovery.exploration.look_around`), and know who holds
the base at any moment. :class:`ExplorationDriver` is that someone, for both drivers of
the system: the explorer node (base = the ``move_base`` action) and the in-process runner
(base = the navigator object). Neither has goal logic of its own.

Who holds the base is a small state machine (:class:`Owner`):

- ``NONE``: nobody; the next :meth:`ExplorationDriver.step` sends the explorer's next goal
  (or the owed start turn) unless exploration is interrupted or done;
- ``EXPLORER``: a frontier goal is with the base; its result comes in
  :meth:`~ExplorationDriver.on_goal_result`;
- ``LOOK``: a look-around turn; :meth:`~ExplorationDriver.turn_rate` gives the rate to
  command until it ends;
- ``STRATEGY``: another client drives the base (a discovery strategy's viewpoint drive in
  the runner, :meth:`~ExplorationDriver.take`) until :meth:`~ExplorationDriver.release`.

An interrupt cancels a frontier goal or a turn (the goal gets no result, as in
explore_lite when it is stopped). No ROS here.
"""

from __future__ import annotations

import enum
from typing import Callable, Optional, Protocol, Tuple

from placard_discovery.exploration.explorer import Explorer, ExplorerState, FrontierGoal
from placard_discovery.exploration.look_around import LookAround


class Owner(enum.Enum):
    NONE = "none"
    EXPLORER = "explorer"
    LOOK = "look"
    STRATEGY = "strategy"


class GoalBase(Protocol):
    """The robot's base as the driver uses it (move_base, or the navigator in-process)."""

    def send_goal(self, goal: FrontierGoal) -> Optional[str]:
        """Start driving to the goal; None when accepted, or why it was refused at once
        (then no result follows)."""

    def cancel_goal(self) -> None:
        """Abandon the goal sent last (no result is expected for it)."""


# The driver's defaults, in one place (the explorer node reads its parameters with these).
GOAL_TIMEOUT_S = 0.0           # [s] 0: a goal may take as long as the base needs
REPLAN_ON_CLEARED_GOAL = False # True: give up a goal whose frontier was seen on the way
CLEARED_RADIUS_M = 1.0         # [m] "seen": no frontier cell this close to the goal
PAUSE_REASON = "paused (~pause)"


class ExplorationDriver:
    """Sends the explorer's goals to ``base``, turns for ``look`` (None: no look-around),
    and keeps :attr:`owner`. ``goal_timeout_s`` > 0: a goal not reached in that long fails;
    ``replan_on_cleared_goal``: a goal whose frontier was explored on the way (nothing
    within ``cleared_radius_m``; checked when the explorer's map changed) counts as
    reached and the next one is sent, as explore_lite re-plans (off by default: the paper
    drives every goal to its end, and the camera sees the corridor walls better so)."""

    def __init__(self, explorer: Explorer, base: GoalBase, look: Optional[LookAround] = None,
                 goal_timeout_s: float = GOAL_TIMEOUT_S, replan_on_cleared_goal: bool = REPLAN_ON_CLEARED_GOAL,
                 cleared_radius_m: float = CLEARED_RADIUS_M, log: Optional[Callable[[str], None]] = None):
        if goal_timeout_s < 0.0 or cleared_radius_m < 0.0:
            raise ValueError("goal_timeout_s and cleared_radius_m must be >= 0")
        self.explorer = explorer
        self.base = base
        self.look = look
        self.goal_timeout_s = goal_timeout_s
        self.replan_on_cleared_goal = replan_on_cleared_goal
        self.cleared_radius_m = cleared_radius_m
        self.log = log or (lambda _message: None)
        self.owner = Owner.NONE
        self._goal_sent_s = 0.0
        self._checked_version = -1     # the explorer's map version the cleared check saw
        self.n_cleared = 0             # goals given up because their frontier was seen
        self.paused = False            # a hold only :meth:`pause` lifts (std_srvs/SetBool ~pause)

    # ------------------------------------------------------------------ queries
    @property
    def interrupted(self) -> bool:
        return self.explorer.state == ExplorerState.INTERRUPTED

    @property
    def done(self) -> bool:
        """Exploration is done and nobody holds the base."""
        return self.explorer.done and self.owner == Owner.NONE

    # ------------------------------------------------------------------ the loop
    def step(self, now_s: float, robot_xy: Optional[Tuple[float, float]]) -> None:
        """Called at the explorer's rate with the robot's position (None: unknown): checks
        the goal in flight, starts an owed start turn, sends the next goal when the base
        is free."""
        if robot_xy is not None:
            self.set_robot(robot_xy)
        if self.paused and not self.interrupted:
            self.interrupt(PAUSE_REASON)     # refused while the start turn runs: tried again
        if self.owner == Owner.EXPLORER:
            if self.goal_timeout_s > 0.0 and now_s - self._goal_sent_s > self.goal_timeout_s:
                self.base.cancel_goal()
                self.owner = Owner.NONE
                self.explorer.on_goal_result(False, f"not reached in {self.goal_timeout_s:.0f} s")
            elif self.replan_on_cleared_goal and self._goal_cleared():
                self.log("the goal's frontier was explored on the way: re-planning")
                self.base.cancel_goal()
                self.owner = Owner.NONE
                self.n_cleared += 1
                self.explorer.on_goal_result(True)
        if self.owner != Owner.NONE or robot_xy is None or self.interrupted:
            return
        if self._start_look(now_s):
            return
        goal = self.explorer.next_goal()
        if goal is None:
            return
        refused = self.base.send_goal(goal)
        if refused is not None:
            self.explorer.on_goal_result(False, refused)
            return
        self.owner = Owner.EXPLORER
        self._goal_sent_s = now_s

    def _goal_cleared(self) -> bool:
        """The goal's frontier is gone; looked at once per change of the explorer's map."""
        version = self.explorer.detector.version
        if version == self._checked_version:
            return False
        self._checked_version = version
        return self.explorer.goal_cleared(self.cleared_radius_m)

    def on_goal_result(self, success: bool, now_s: float, why: str = "") -> None:
        """The base finished the explorer's goal (``why``: the reason of a failure). A
        reached goal whose frontier persists earns a look-around; otherwise the explorer
        gets the result."""
        if self.owner != Owner.EXPLORER:
            return
        self.owner = Owner.NONE
        if self.look is None:
            self.explorer.on_goal_result(success, why)
        elif self.look.on_goal_result(success, now_s, why):
            self.owner = Owner.LOOK
            self.log("goal reached, its frontier persists: looking around")

    def turn_rate(self, now_s: float) -> Optional[float]:
        """While a look-around turns: the rate to command [rad/s]; None otherwise (and on
        the tick the turn ends, when the base is free again)."""
        if self.owner != Owner.LOOK:
            return None
        w = self.look.step(now_s)
        if w is None:
            self.owner = Owner.NONE
            self.log("look-around done")
        return w

    def set_robot(self, robot_xy: Tuple[float, float]) -> None:
        """The robot's latest position [m] (map frame), for results between steps."""
        self.explorer.set_robot(float(robot_xy[0]), float(robot_xy[1]))

    # ------------------------------------------------------------------ who holds the base
    def interrupt(self, reason: str = "") -> bool:
        """Pause exploration (done or not: Explorer.interrupt): a frontier goal or a turn
        in progress is abandoned. Refused (False) while the start turn runs: until it
        ends the robot has not seen around its start, and a drive from there meets
        unmapped cells on every side (floor_d3 IFE seed 0: a placard seen in the first
        frames, its viewpoint drives failed four times in a row)."""
        if self.owner == Owner.LOOK and self.look is not None and self.look.goal is None:
            self.log(f"interrupt ({reason}) refused: the start turn first")
            return False
        if not self.explorer.interrupt(reason):
            return False
        self.cancel()
        return True

    def resume(self, now_s: float) -> bool:
        """Go on exploring after an interrupt (the start turn first, if it is owed). False
        when not interrupted, or while paused."""
        if self.paused:
            self.log("resume refused: paused (lift the pause first)")
            return False
        if not self.explorer.resume():
            return False
        if self.owner == Owner.NONE:
            self._start_look(now_s)
        return True

    def pause(self, on: bool, now_s: float) -> bool:
        """A user's hold (a tool that speaks std_srvs/SetBool): on interrupts exploration
        and refuses every :meth:`resume` (a discovery strategy's after its scan too) until
        it is lifted; off lifts it and resumes. True when the state changed."""
        if on:
            if self.paused:
                return False
            self.paused = True
            if not self.interrupted:
                self.interrupt(PAUSE_REASON)
            return True
        if not self.paused:
            return False
        self.paused = False
        if self.interrupted:
            self.resume(now_s)
        return True

    def take(self) -> None:
        """Another client takes the base (its own goal): ours is abandoned."""
        self.cancel()
        self.owner = Owner.STRATEGY

    def release(self) -> None:
        """The other client is done with the base."""
        if self.owner == Owner.STRATEGY:
            self.owner = Owner.NONE

    def start(self, now_s: float) -> None:
        """Exploration starts: the start turn, when one is owed."""
        if self.owner == Owner.NONE and not self.interrupted:
            self._start_look(now_s)

    def _start_look(self, now_s: float) -> bool:
        if self.look is not None and self.look.resume(now_s):
            self.owner = Owner.LOOK
            self.log("looking around before exploring")
            return True
        return False

    def cancel(self) -> None:
        """Abandon our goal or turn, if we hold the base (no result follows)."""
        if self.owner == Owner.EXPLORER:
            self.base.cancel_goal()
        elif self.owner == Owner.LOOK:
            self.look.cancel()
        if self.owner in (Owner.EXPLORER, Owner.LOOK):
            self.owner = Owner.NONE

