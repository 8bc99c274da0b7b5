"""Look-around: an in-place turn of the explorer's robot (beyond the paper).

The paper's frontier explorer assumes a sensor that sees all around; an RGB-D camera sees
only ahead (58 deg). So the exploration driver turns the robot once in place

- at the start, before the first frontier goal (the map is empty behind the robot), and
- after a frontier goal was reached whose frontier is still there (it lay beside or
  behind the robot on arrival): after the turn the goal is reported as reached when the
  frontier is gone, as failed (blacklisted) when it survived the turn, since it cannot
  be seen from there and would be sent again and again.

The turn is open loop in time: ``rate_rad_s`` for one full turn plus ``settle_s``
(the robot's acceleration limit makes it a little short of 360 deg, and the mapper catches
up). :class:`LookAround` decides and times it; whoever drives the robot (the in-process
runner, the explorer node) asks :meth:`LookAround.step` for the turn rate each control
tick. No ROS here.
"""

from __future__ import annotations

import math
from typing import Optional

from placard_discovery.exploration.explorer import Explorer, FrontierGoal


class LookAround:
    """The look-around state of one explorer: idle, or turning until ``until_s``,
    for a frontier goal (``goal``) or for the start (``goal`` None). With ``start_turn``
    the start turn is owed from construction: the driver calls :meth:`resume` when
    exploration starts, as after every interrupt."""

    def __init__(self, explorer: Explorer, rate_rad_s: float = 0.8, settle_s: float = 1.0,
                 persist_radius_m: float = 0.75, start_turn: bool = False):
        if not rate_rad_s > 0.0:
            raise ValueError("look-around rate_rad_s must be > 0")
        if not settle_s >= 0.0 or not persist_radius_m >= 0.0:
            raise ValueError("look-around settle_s and persist_radius_m must be >= 0")
        self.explorer = explorer
        self.rate_rad_s = rate_rad_s          # in-place turn rate [rad/s]
        self.settle_s = settle_s              # added to one full turn's time [s]
        self.persist_radius_m = persist_radius_m  # a blob this close to the goal's is "the same" [m]
        self.active = False
        self.until_s = 0.0                    # end of the current turn [s]
        self.goal: Optional[FrontierGoal] = None
        self.n_turns = 0
        # the start turn is owed (``start_turn``: from the beginning; or it was cancelled):
        # :meth:`resume` starts it
        self.start_pending = bool(start_turn)

    @property
    def duration_s(self) -> float:
        """Length of one look-around [s]."""
        return 2 * math.pi / self.rate_rad_s + self.settle_s

    def start(self, now_s: float, goal: Optional[FrontierGoal] = None) -> None:
        """Begin a turn now, for ``goal`` (its result waits for the turn) or for the start."""
        self.active = True
        self.goal = goal
        self.until_s = now_s + self.duration_s
        self.n_turns += 1

    def cancel(self) -> None:
        """Abandon the turn (an interrupt, another owner of the robot); the goal it was for
        gets no result (as an interrupted goal). A cancelled start turn is owed:
        :meth:`resume` starts it again (the map behind the robot is still empty; IFE
        interrupting for a placard seen in the first frames would otherwise leave the
        corridor behind the start unseen)."""
        if self.active and self.goal is None:
            self.start_pending = True
        self.active = False
        self.goal = None

    def resume(self, now_s: float) -> bool:
        """Exploration starts, or goes on after an interrupt: start the owed start turn,
        if any (True: the caller drives it)."""
        if not self.start_pending or self.active:
            return False
        self.start_pending = False
        self.start(now_s)
        return True

    def frontier_persists(self, goal: FrontierGoal) -> bool:
        """True when, after a refresh, a blob's centroid lies within persist_radius_m of
        the goal's blob centroid."""
        self.explorer.refresh()
        gx, gy = goal.centroid
        return any(math.hypot(b.centroid[0] - gx, b.centroid[1] - gy) < self.persist_radius_m
                   for b in self.explorer.blobs)

    def on_goal_result(self, success: bool, now_s: float, why: str = "") -> bool:
        """A frontier goal ended (set the explorer's robot position first; ``why``: the
        navigator's reason for a failure). Starts a turn and returns True when it was
        reached but its frontier persists; otherwise reports the result to the explorer
        and returns False."""
        goal = self.explorer.goal
        if success and goal is not None and self.frontier_persists(goal):
            self.start(now_s, goal)
            return True
        self.explorer.on_goal_result(success, why)
        return False

    def step(self, now_s: float) -> Optional[float]:
        """The turn rate [rad/s] to command now; None when no turn is active or the turn
        just ended (then the goal it was for, if still the explorer's, gets its result)."""
        if not self.active:
            return None
        if now_s < self.until_s:
            return self.rate_rad_s
        self.active = False
        goal, self.goal = self.goal, None
        if goal is not None and self.explorer.goal is goal:
            persists = self.frontier_persists(goal)
            self.explorer.on_goal_result(not persists, "its frontier survived a look-around" if persists else "")
        return None
