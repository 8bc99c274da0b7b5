"""The move_base action client the explorer and the discovery node drive through.

- Each goal has a serial. actionlib's done callback only queues ``(serial, status,
  text)``: it runs with the goal's mutex held, which ``cancel_goal()`` (called by a node
  with its own lock held) takes too, so handing the result over from the callback could
  deadlock. The node takes results from its own loop (:meth:`take_result`).
- Results of goals cancelled or replaced by a newer one are dropped.
- A goal the server never acknowledges within ``ack_timeout_s`` fails (a goal sent while
  move_base was down, e.g. respawning, is lost without a trace: actionlib would wait for
  its acknowledgement for ever). A goal the server acknowledged and then forgets (a
  respawned server) is LOST by actionlib itself, which ends it too.
"""

from __future__ import annotations

import queue
from typing import Callable, Optional, Tuple

import actionlib
import rospy
from actionlib.action_client import CommState
from actionlib_msgs.msg import GoalStatus
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal

ACK_TIMEOUT_S = 10.0      # [s] simulated (or wall) time


class MoveBaseClient:
    """See the module docstring. ``now``: the clock [s] (default ``rospy.Time.now``)."""

    def __init__(self, action: str, ack_timeout_s: float = ACK_TIMEOUT_S,
                 now: Optional[Callable[[], float]] = None):
        self.client = actionlib.SimpleActionClient(action, MoveBaseAction)
        self.ack_timeout_s = float(ack_timeout_s)
        self._now = now or (lambda: rospy.Time.now().to_sec())
        self.serial = 0
        self.active: Optional[int] = None      # serial of the goal move_base works on
        self._sent_at = 0.0
        self._results: "queue.Queue[Tuple[int, int, str]]" = queue.Queue()

    @property
    def resolved_name(self) -> str:
        return self.client.action_client.ns

    def wait_for_server(self, timeout_s: float) -> bool:
        return self.client.wait_for_server(rospy.Duration(timeout_s))

    def send(self, goal: MoveBaseGoal) -> int:
        """Send a goal (replacing any current one); returns its serial."""
        self.serial += 1
        serial = self.active = self.serial
        self._sent_at = self._now()
        self.client.send_goal(goal, done_cb=lambda status, _result, s=serial: self._results.put(
            (s, status, self.client.get_goal_status_text())))
        return serial

    def fail(self, text: str) -> int:
        """A goal that could not be sent (no server): it fails at the next take_result."""
        self.serial += 1
        serial = self.active = self.serial
        self._results.put((serial, GoalStatus.ABORTED, text))
        return serial

    def cancel(self) -> None:
        """Cancel the current goal; its result, when it comes, is dropped."""
        if self.active is not None:
            self.active = None
            self.client.cancel_goal()

    def take_result(self) -> Optional[Tuple[int, str]]:
        """(status, text) of the current goal once it ended, else None."""
        while True:
            try:
                serial, status, text = self._results.get_nowait()
            except queue.Empty:
                break
            if serial == self.active:
                self.active = None
                return status, text
        if self.active is not None and self._unacknowledged() and \
                self._now() - self._sent_at > self.ack_timeout_s:
            self.active = None
            self.client.cancel_goal()
            return GoalStatus.ABORTED, (f"{self.resolved_name} did not acknowledge the goal in "
                                        f"{self.ack_timeout_s:.0f} s")
        return None

    def _unacknowledged(self) -> bool:
        gh = self.client.gh
        return gh is not None and gh.get_comm_state() == CommState.WAITING_FOR_GOAL_ACK
