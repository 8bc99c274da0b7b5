"""The discovery strategies' state machines (IFE, WD, FE) against a scripted port.

The port here records calls and answers from a hand-made world (one wall with a placard);
the real port objects are the runner (test_runner.py) and the ROS node (rostests).
"""

import math

import numpy as np

from placard_discovery.discovery.frontier_exploration import FrontierExploration
from placard_discovery.discovery.interruptable_exploration import IFEParams, InterruptableFrontierExploration
from placard_discovery.records import Detection, Frame, Observation
from placard_discovery.discovery.wall_scanning import WallScanningDiscovery, WallScanParams

K = np.array([[525.0, 0, 319.5], [0, 525.0, 239.5], [0, 0, 1]])
WALL_X = 3.0                  # the wall x = 3 m, placard centred at y = 0, z = 1.5


def frame_facing_wall(cam_x=0.0, cam_y=0.0, stamp=0.0):
    T = np.eye(4)
    T[:3, :3] = [[0, 0, 1], [-1, 0, 0], [0, -1, 0]]
    T[:3, 3] = [cam_x, cam_y, 1.25]
    depth = np.full((480, 640), WALL_X - cam_x, np.float32)
    return Frame(stamp=stamp, rgb=None, depth=depth, K=K, T_map_camera=T)


PLACARD_BOX = (300.0, 150.0, 340.0, 165.0)    # the placard's box near the image centre


class ScriptedPort:
    def __init__(self, drive_ok=True, scan_text="3.404"):
        self.calls = []
        self.drive_ok = drive_ok
        self.scan_text = scan_text
        self.registered = []
        self.done = False
        self.t = 0.0
        self.pose = (0.0, 0.0, 0.0)

    def now(self): return self.t
    def robot_pose(self): return self.pose
    def is_free(self, x, y): return x < WALL_X - 0.3
    def interrupt_exploration(self, reason): self.calls.append(("interrupt", reason)); return True
    def resume_exploration(self): self.calls.append(("resume",)); return True
    def exploration_done(self): return self.done
    def drive_to(self, x, y, yaw): self.calls.append(("drive", round(x, 2), round(y, 2), round(yaw, 2)))
    def cancel_drive(self): self.calls.append(("cancel",))
    def detect(self): return [Detection.from_box(PLACARD_BOX, 0.9)]
    def latest_frame(self): return frame_facing_wall()
    def log(self, m): pass
    def registered_positions(self): return [o.position for o in self.registered]

    def scan(self, box=None):
        self.calls.append(("scan",))
        if not self.scan_text:
            return []
        return [Observation(self.scan_text, 0.9, [WALL_X, 0.0, 1.5], [-1, 0, 0], stamp=self.t)]

    def register(self, obs):
        self.calls.append(("register", [o.text for o in obs]))
        self.registered += obs

    def costmap(self):
        class C:
            cells = np.zeros((10, 10), np.int8)
            resolution, origin = 0.05, (0.0, 0.0)
        return C


def test_ife_interrupts_drives_scans_registers_and_resumes():
    port = ScriptedPort()
    ife = InterruptableFrontierExploration(port, IFEParams(min_dist_m=0.8, max_dist_m=1.6))
    ife.on_detections(frame_facing_wall(), [Detection.from_box(PLACARD_BOX, 0.9)])
    assert port.calls[0][0] == "interrupt" and ife.state == "approaching"
    kind, x, y, yaw = port.calls[1]
    assert kind == "drive" and math.isclose(x, WALL_X - 0.8, abs_tol=0.03) and abs(yaw) < 0.05
    ife.on_detections(frame_facing_wall(), [Detection.from_box(PLACARD_BOX, 0.9)])   # ignored while busy
    assert len(port.calls) == 2
    ife.on_drive_result(True)
    assert [c[0] for c in port.calls[2:]] == ["scan", "register", "resume"]
    assert ife.state == "exploring" and ife.n_interrupts == 1
    # the registered placard never interrupts again
    ife.on_detections(frame_facing_wall(0.5, 0.1), [Detection.from_box(PLACARD_BOX, 0.9)])
    assert len(port.calls) == 5
    port.done = True
    ife.tick()
    assert ife.finished


def test_ife_bounded_attempts_when_the_scan_reads_nothing():
    port = ScriptedPort(scan_text="")
    ife = InterruptableFrontierExploration(port, IFEParams(max_attempts=2))
    for _ in range(4):
        ife.on_detections(frame_facing_wall(), [Detection.from_box(PLACARD_BOX, 0.9)])
        ife.on_drive_result(True)
    assert ife.n_interrupts == 2
    assert sum(c[0] == "scan" for c in port.calls) == 2


def test_ife_retries_an_unread_placard_from_another_viewpoint():
    """A scan that read nothing (a placard half hidden, rejected as cut) is retried from a
    viewpoint at least retry_view_change_m away from the first, not from the same spot."""
    port = ScriptedPort(scan_text="")
    ife = InterruptableFrontierExploration(port, IFEParams(max_attempts=2, retry_view_change_m=0.3))
    drives = []
    for _ in range(2):
        ife.on_detections(frame_facing_wall(), [Detection.from_box(PLACARD_BOX, 0.9)])
        drives.append([c for c in port.calls if c[0] == "drive"][-1])
        ife.on_drive_result(True)
    (_, x0, y0, _), (_, x1, y1, _) = drives
    assert math.isclose(x0, WALL_X - 0.8, abs_tol=0.03)            # the first: nearest along the normal
    assert math.hypot(x1 - x0, y1 - y0) >= 0.3 - 1e-6                # the retry: elsewhere
    assert ife.n_interrupts == 2
    # with no other free viewpoint the retry waits (no attempt is spent on the same view)
    port2 = ScriptedPort(scan_text="")
    port2.is_free = lambda x, y: abs(x - (WALL_X - 0.8)) < 0.05 and abs(y) < 0.05
    ife2 = InterruptableFrontierExploration(port2, IFEParams(max_attempts=2, oblique_deg=(), map_normal=False))
    ife2.on_detections(frame_facing_wall(), [Detection.from_box(PLACARD_BOX, 0.9)])
    ife2.on_drive_result(True)
    ife2.on_detections(frame_facing_wall(stamp=1.0), [Detection.from_box(PLACARD_BOX, 0.9)])
    assert ife2.n_interrupts == 1 and ife2.state == "exploring"


def test_ife_no_free_viewpoint_is_not_an_attempt_and_is_retried_later():
    port = ScriptedPort()
    mapped = {"yet": False}
    port.is_free = lambda x, y: mapped["yet"] and x < WALL_X - 0.3   # nothing free yet
    ife = InterruptableFrontierExploration(port, IFEParams(max_attempts=2, viewpoint_retry_s=3.0))
    for k in range(5):                 # five frames in 1 s: one search, then the wait
        ife.on_detections(frame_facing_wall(stamp=0.2 * k), [Detection.from_box(PLACARD_BOX, 0.9)])
    assert port.calls == [] and ife.state == "exploring"
    assert len(ife.attempts) == 1 and ife.attempts[0].searches == 1 and ife.attempts[0].count == 0
    mapped["yet"] = True               # the space in front of the placard is mapped now
    ife.on_detections(frame_facing_wall(stamp=2.0), [Detection.from_box(PLACARD_BOX, 0.9)])
    assert port.calls == []            # still inside the retry wait
    ife.on_detections(frame_facing_wall(stamp=3.2), [Detection.from_box(PLACARD_BOX, 0.9)])
    assert port.calls[0][0] == "interrupt" and ife.state == "approaching"
    assert ife.attempts[0].count == 1 and ife.n_interrupts == 1


def test_ife_visits_placards_seen_without_a_viewpoint_when_exploration_is_done():
    port = ScriptedPort()
    mapped = {"yet": False}
    port.is_free = lambda x, y: mapped["yet"] and x < WALL_X - 0.3
    ife = InterruptableFrontierExploration(port, IFEParams())
    ife.on_detections(frame_facing_wall(), [Detection.from_box(PLACARD_BOX, 0.9)])   # no viewpoint yet
    assert port.calls == [] and ife.attempts[0].searches == 1
    port.done, mapped["yet"] = True, True      # the robot went elsewhere; exploration ends
    ife.tick()
    assert ife.state == "approaching" and not ife.finished and ife.n_sweep_visits == 1
    assert port.calls[0][0] == "interrupt"     # held for the visit: a reopened frontier sends no goal
    kind, x, y, yaw = port.calls[1]
    assert kind == "drive" and math.isclose(x, WALL_X - 0.8, abs_tol=0.03)
    ife.on_drive_result(True)
    assert [c[0] for c in port.calls[2:]] == ["scan", "register", "resume"]   # the explorer looks again
    ife.tick()
    assert ife.finished and ife.n_interrupts == 0


def test_ife_sweep_gives_up_a_placard_with_no_viewpoint_on_the_final_map_and_skips_unreadable():
    port = ScriptedPort(scan_text="")
    ife = InterruptableFrontierExploration(port, IFEParams())
    ife.on_detections(frame_facing_wall(), [Detection.from_box(PLACARD_BOX, 0.9)])
    ife.on_drive_result(True)                  # scanned, read nothing: not visited again
    port.calls.clear()
    port.is_free = lambda x, y: False
    ife.on_detections(frame_facing_wall(0.0, 2.0), [Detection.from_box(PLACARD_BOX, 0.9)])   # another, no viewpoint
    port.done = True
    ife.tick()
    assert ife.finished and port.calls == [] and ife.n_sweep_visits == 0
    assert ife.attempts[1].count == ife.params.max_attempts


def test_ife_failed_drive_resumes_and_far_detections_wait():
    port = ScriptedPort()
    ife = InterruptableFrontierExploration(port, IFEParams(max_range_m=2.0))
    ife.on_detections(frame_facing_wall(), [Detection.from_box(PLACARD_BOX, 0.9)])   # 3 m away: waits
    assert port.calls == []
    ife.on_detections(frame_facing_wall(1.5), [Detection.from_box(PLACARD_BOX, 0.9)])
    ife.on_drive_result(False, "no path")
    assert port.calls[-1] == ("resume",) and ife.state == "exploring"
    assert not any(c[0] == "scan" for c in port.calls)


def test_ife_a_placard_seen_only_from_afar_is_visited_when_exploration_is_done():
    port = ScriptedPort()
    ife = InterruptableFrontierExploration(port, IFEParams(max_range_m=2.0))
    ife.on_detections(frame_facing_wall(), [Detection.from_box(PLACARD_BOX, 0.9)])   # 3 m away: no interrupt
    assert port.calls == [] and ife.stats()["far_sightings"] == 1 and ife.stats()["placard_attempts"] == 0
    assert ife.attempt_records()[0]["far_only"]
    port.done = True                           # never seen nearer; exploration ends
    ife.tick()
    assert ife.state == "approaching" and ife.n_sweep_visits == 1
    assert port.calls[0][0] == "interrupt"
    kind, x, y, yaw = port.calls[1]
    assert kind == "drive" and math.isclose(x, WALL_X - 0.8, abs_tol=0.05)
    # seen nearer while exploring, the sighting becomes an ordinary attempt
    port2 = ScriptedPort()
    ife2 = InterruptableFrontierExploration(port2, IFEParams(max_range_m=2.0))
    ife2.on_detections(frame_facing_wall(), [Detection.from_box(PLACARD_BOX, 0.9)])
    ife2.on_detections(frame_facing_wall(1.5), [Detection.from_box(PLACARD_BOX, 0.9)])
    assert port2.calls[0][0] == "interrupt" and len(ife2.attempts) == 1
    assert ife2.stats() == {"placard_attempts": 1, "far_sightings": 0, "sweep_visits": 0}


def test_ife_unreachable_viewpoint_is_not_an_attempt_but_a_failed_drive_is():
    port = ScriptedPort()
    ife = InterruptableFrontierExploration(port, IFEParams(max_attempts=2, viewpoint_retry_s=3.0))
    for k in range(3):   # the planner finds no path three times: the robot never moves
        port.t = 3.5 * k
        ife.on_detections(frame_facing_wall(1.0, stamp=port.t), [Detection.from_box(PLACARD_BOX, 0.9)])
        assert ife.state == "approaching"
        ife.on_drive_result(False, "no path: the goal is not reachable from the start")
        assert ife.attempts[0].count == 0 and ife.attempts[0].searches == k + 1
        ife.on_detections(frame_facing_wall(1.0, stamp=port.t + 0.2), [Detection.from_box(PLACARD_BOX, 0.9)])
        assert ife.state == "exploring"     # inside the retry wait
    assert ife.n_interrupts == 3
    # drives that moved the robot and then failed are attempts, max_attempts of them
    for k in range(3):
        port.t = 20.0 + 3.5 * k
        ife.on_detections(frame_facing_wall(1.0, stamp=port.t), [Detection.from_box(PLACARD_BOX, 0.9)])
        port.pose = (0.5 * (k + 1), 0.0, 0.0)
        ife.on_drive_result(False, "blocked")
    assert ife.attempts[0].count == 2 and ife.n_interrupts == 5


def test_wd_waits_for_exploration_then_visits_every_waypoint():
    port = ScriptedPort()

    cells = np.full((80, 120), -1, np.int8)
    cells[10:70, 10:110] = 100
    cells[12:68, 12:108] = 0

    class C:
        resolution, origin = 0.05, (0.0, 0.0)
    C.cells = cells
    port.costmap = lambda: C
    port.pose = (1.0, 1.0, 0.0)
    wd = WallScanningDiscovery(port, WallScanParams(spacing_m=1.0, distance_m=0.8))
    wd.tick()
    assert wd.state == "exploring" and port.calls == []
    port.done = True
    wd.tick()
    n = wd.n_waypoints
    assert n >= 10 and wd.state == "scanning"
    assert port.calls[0][0] == "interrupt"      # held while WD drives
    first = port.calls[1]
    assert first[0] == "drive" and math.hypot(first[1] - 1.0, first[2] - 1.0) < 1.5  # nearest first
    for k in range(n):
        wd.on_drive_result(k % 2 == 0)
    assert wd.finished and wd.n_reached == (n + 1) // 2 and port.calls[-1][0] == "resume"
    assert sum(c[0] == "drive" for c in port.calls) == n
    assert sum(c[0] == "scan" for c in port.calls) == wd.n_reached


def test_fe_never_interrupts():
    port = ScriptedPort()
    fe = FrontierExploration(port)
    fe.on_detections(frame_facing_wall(), [Detection.from_box(PLACARD_BOX, 0.9)])
    assert port.calls == [] and fe.n_detection_frames == 1
    port.done = True
    fe.tick()
    assert fe.finished


def test_ife_confirmation_needs_two_frames():
    port = ScriptedPort()
    ife = InterruptableFrontierExploration(port, IFEParams(confirm_frames=2, confirm_window_s=1.0))
    ife.on_detections(frame_facing_wall(stamp=0.0), [Detection.from_box(PLACARD_BOX, 0.9)])
    assert port.calls == []                           # one sighting
    ife.on_detections(frame_facing_wall(stamp=5.0), [Detection.from_box(PLACARD_BOX, 0.9)])
    assert port.calls == []                           # the first one is too old
    ife.on_detections(frame_facing_wall(stamp=5.4), [Detection.from_box(PLACARD_BOX, 0.9)])
    assert port.calls[0][0] == "interrupt"


def test_ife_counts_why_each_detection_did_not_interrupt_and_where():
    from placard_discovery.evaluation.trial_record import drops_near
    port = ScriptedPort()
    ife = InterruptableFrontierExploration(port, IFEParams(max_range_m=2.0))
    box = [Detection.from_box(PLACARD_BOX, 0.9)]
    ife.on_detections(frame_facing_wall(), box)                   # 3 m away
    ife.on_detections(frame_facing_wall(), box)
    flat = frame_facing_wall(1.5)
    flat.depth[:] = np.nan                                        # no depth in the box
    ife.on_detections(flat, box)
    drops = ife.detection_drops()
    assert {"reason": "far", "position": [3.0, 0.0], "count": 2} in drops
    assert {"reason": "no_plane", "position": None, "count": 1} in drops
    port.registered.append(Observation("3.404", 0.9, [WALL_X, 0.0, 1.5], [-1, 0, 0]))
    ife.on_detections(frame_facing_wall(1.5), box)                # near: but registered already
    assert port.calls == []
    near = drops_near(ife.detection_drops(), (WALL_X, 0.0))
    assert near == {"far": 2, "registered": 1}
    assert drops_near(ife.detection_drops(), (WALL_X, 5.0)) == {}


def test_ife_a_placard_seen_only_while_busy_is_visited_when_exploration_is_done():
    port = ScriptedPort()
    ife = InterruptableFrontierExploration(port)
    ife.on_detections(frame_facing_wall(1.5), [Detection.from_box(PLACARD_BOX, 0.9)])
    assert ife.state == "approaching"
    other = frame_facing_wall(1.5, 2.0)                      # a second placard, 2 m along the wall
    ife.on_detections(other, [Detection.from_box(PLACARD_BOX, 0.9)])   # busy: no interrupt
    assert ife.detection_drops()[0]["reason"] == "busy"
    assert [a.far_only for a in ife.attempts] == [False, True]
    ife.on_drive_result(True)                                # the first is scanned and registered
    port.done = True
    ife.tick()                                               # the sweep visits the second
    assert ife.state == "approaching" and ife.n_sweep_visits == 1
    kind, x, y, _yaw = port.calls[-1]
    assert kind == "drive" and math.isclose(y, 2.0, abs_tol=0.05)
