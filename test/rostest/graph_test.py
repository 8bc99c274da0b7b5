"""Helpers of the whole-graph rostests (end_to_end, interrupt, bad_input, respawn): the
world's ground truth, a watcher of what the graph publishes, waits in simulated time and
node liveness (and process ids) through the master. Imported by the *_node_test scripts beside it."""

import json
import socket
import threading
import time
from xmlrpc.client import ServerProxy

import rosgraph
import rospy
from move_base_msgs.msg import MoveBaseActionGoal
from std_msgs.msg import String

from placard_discovery.evaluation.metrics import normalize_text, score_placards
from placard_discovery.msg import ExplorationStatus, PlacardArray
from placard_discovery.world.io import load_world

# Every node of sim_ife.launch that must stay up for the whole run.
GRAPH_NODES = ("/sim", "/mapper", "/explorer", "/navigator", "/detector", "/scanner",
               "/discovery", "/semantic_map", "/evaluator")


def ground_truth(world_name):
    """[(centre (x, y, z), text)] of the world file's placards."""
    return [(tuple(p.centre), p.text) for p in load_world(world_name).placards]


class GraphWatcher:
    """Latest /placards, /discovery/state and /explorer/status; every registered text seen;
    the explorer's state changes and its goals to move_base, by their stamps."""

    def __init__(self):
        self.lock = threading.Lock()
        self.placards = []          # [(position (x, y, z), text)] of the latest /placards
        self.max_placards = 0       # the most placards /placards ever held
        self.seen_texts = set()     # every text /placards ever held
        self.discovery_state = ""
        self.discovery_states = []  # [(sim time [s], state)] at each change of /discovery/state
        self.explorer_status = None
        self.transitions = []       # [(stamp [s], state)] of /explorer/status at each change
        self.explorer_goals = []    # [(stamp [s], goal id)] sent by the explorer to move_base
        rospy.Subscriber("/placards", PlacardArray, self._on_placards, queue_size=5)
        rospy.Subscriber("/discovery/state", String, self._on_state, queue_size=20)
        rospy.Subscriber("/explorer/status", ExplorationStatus, self._on_status, queue_size=20)
        rospy.Subscriber("/move_base/goal", MoveBaseActionGoal, self._on_goal, queue_size=20)

    def _on_placards(self, msg):
        reg = [((p.pose.pose.position.x, p.pose.pose.position.y, p.pose.pose.position.z), p.text)
               for p in msg.placards]
        with self.lock:
            self.placards = reg
            self.max_placards = max(self.max_placards, len(reg))
            self.seen_texts.update(normalize_text(t) for _, t in reg)

    def _on_state(self, msg):
        with self.lock:
            if msg.data != self.discovery_state:
                self.discovery_states.append((round(sim_now(), 1), msg.data))
            self.discovery_state = msg.data

    def summary(self):
        """Where the graph stands, for a failing test's message: the discovery node's last
        state changes, the explorer's state and reason, the placards registered."""
        with self.lock:
            st = self.explorer_status
            explorer = "none" if st is None else "state %d (%s)" % (st.state, st.reason)
            return "discovery states %s; explorer %s; %d placards" % (
                self.discovery_states[-8:], explorer, len(self.placards))

    def _on_status(self, msg):
        with self.lock:
            self.explorer_status = msg
            if not self.transitions or self.transitions[-1][1] != msg.state:
                self.transitions.append((msg.header.stamp.to_sec(), msg.state))

    def _on_goal(self, msg):
        # actionlib goal ids are "<caller node>-<n>-<stamp>"
        if msg.goal_id.id.startswith("/explorer-"):
            with self.lock:
                self.explorer_goals.append((msg.goal_id.stamp.to_sec(), msg.goal_id.id))

    def interrupted_intervals(self):
        """[(from, to)] stamps [s] while the explorer reported interrupted (to: inf while it
        still is)."""
        with self.lock:
            tr = list(self.transitions)
        out = []
        for i, (t, state) in enumerate(tr):
            if state == ExplorationStatus.INTERRUPTED:
                out.append((t, tr[i + 1][0] if i + 1 < len(tr) else float("inf")))
        return out

    def goals_while_interrupted(self):
        """Explorer goals stamped strictly inside an interrupted interval."""
        with self.lock:
            goals = list(self.explorer_goals)
        return [(t, gid) for t, gid in goals
                if any(a < t < b for a, b in self.interrupted_intervals())]

    def missing(self, gt):
        """Ground-truth texts with no registered placard within 0.5 m reading them right."""
        with self.lock:
            reg = list(self.placards)
        scores = score_placards(reg, gt)
        right = {m.ground_truth for m in scores.matches if m.text_ok}
        return [gt[i][1] for i in range(len(gt)) if i not in right]


def read_json(path):
    """The JSON document at path; None while it is missing or not completely written."""
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def sim_now():
    return rospy.Time.now().to_sec()


def wait_until(predicate, sim_timeout_s, wall_timeout_s, period_s=0.2):
    """Poll predicate() until it is true, sim_timeout_s of simulated time passed (from the
    first clock) or wall_timeout_s of wall time; returns predicate()'s last value."""
    wall0 = time.monotonic()
    while sim_now() == 0.0 and time.monotonic() - wall0 < wall_timeout_s and not rospy.is_shutdown():
        time.sleep(0.05)
    t0 = sim_now()
    while not rospy.is_shutdown():
        v = predicate()
        if v or sim_now() - t0 > sim_timeout_s or time.monotonic() - wall0 > wall_timeout_s:
            return v
        time.sleep(period_s)
    return predicate()


def node_pids(names=GRAPH_NODES):
    """{name: pid} of the nodes the master knows and that answer getPid (a ping that also
    tells a respawned process from the first one); absent names are dead."""
    master = rosgraph.Master(rospy.get_name())
    out = {}
    for n in names:
        try:
            api = master.lookupNode(n)
            code, _msg, pid = ServerProxy(api).getPid(rospy.get_name())
        except (rosgraph.MasterError, OSError, socket.error):
            continue
        if code == 1:
            out[n] = pid
    return out
