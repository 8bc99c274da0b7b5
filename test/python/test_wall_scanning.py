"""WD's GetWaypoints on a hand-made costmap."""

import math

import numpy as np

from placard_discovery.discovery.wall_scanning import WallScanParams, get_waypoints, nearest


def room(w=120, h=80):
    """A 6 x 4 m room at 0.05 m: wall ring two cells thick, free inside, unknown outside."""
    cells = np.full((h, w), -1, dtype=np.int8)
    cells[10:70, 10:110] = 100
    cells[12:68, 12:108] = 0
    return cells


def test_waypoints_line_every_wall_inside_the_room_facing_it():
    cells = room()
    wps = get_waypoints(cells, 0.05, (0.0, 0.0), WallScanParams(spacing_m=1.0, distance_m=0.8))
    assert len(wps) >= 10
    inner = (0.6, 0.6, 5.4, 3.4)  # inner wall faces [m]
    for w in wps:
        # inside the room, 0.8 m from the inner face of the wall it scans, facing it
        assert inner[0] < w.x < inner[2] and inner[1] < w.y < inner[3]
        x0, y0, x1, y1 = w.segment
        d = np.array([x1 - x0, y1 - y0]) / np.hypot(x1 - x0, y1 - y0)
        off = np.array([w.x - x0, w.y - y0])
        dist = abs(off[0] * d[1] - off[1] * d[0])
        assert abs(dist - 0.8) < 0.1, (w, dist)
        facing = np.array([math.cos(w.yaw), math.sin(w.yaw)])
        assert abs(facing @ d) < 1e-6 and facing @ off < 0   # perpendicular, towards the wall
        assert min(w.x - inner[0], inner[2] - w.x, w.y - inner[1], inner[3] - w.y) > 0.7
    faces = {round(math.degrees(w.yaw)) % 360 for w in wps}
    assert faces == {0, 90, 180, 270}
    # none duplicated
    for i, a in enumerate(wps):
        for b in wps[i + 1:]:
            assert math.hypot(a.x - b.x, a.y - b.y) > 0.3 or abs(a.yaw - b.yaw) > 0.5
    assert 0 <= nearest(wps, 1.0, 1.0) < len(wps)


def test_short_segment_gets_its_midpoint():
    cells = np.zeros((60, 60), dtype=np.int8)
    cells[30:32, 20:32] = 100      # a 0.6 m wall stub, shorter than the spacing
    wps = get_waypoints(cells, 0.05, (0.0, 0.0),
                        WallScanParams(spacing_m=1.0, distance_m=0.5, min_segment_m=0.3))
    assert wps
    assert all(abs(w.x - 1.3) < 0.2 for w in wps)


def test_a_narrow_corridor_brings_the_waypoints_nearer_their_wall():
    """Across a 0.9 m corridor, 1.0 m in front of one wall is inside the other: the
    waypoint comes nearer its wall until its cell is free (down to min_distance_m)."""
    cells = np.full((80, 120), -1, dtype=np.int8)
    cells[20:60, 10:110] = 100
    cells[32:50, 12:108] = 0          # free band y in [1.6, 2.5): 0.9 m wide
    p = WallScanParams(spacing_m=1.0, distance_m=1.0, min_distance_m=0.5)
    wps = get_waypoints(cells, 0.05, (0.0, 0.0), p)
    along_corridor = [w for w in wps if abs(math.sin(w.yaw)) > 0.99]   # facing +-y
    assert len(along_corridor) >= 8
    for w in along_corridor:
        r, c = int(w.y / 0.05), int(w.x / 0.05)
        assert 0 <= cells[r, c] < p.threshold, w
        wall_y = 1.6 if math.sin(w.yaw) < 0 else 2.5     # the face it looks at
        assert p.min_distance_m - 0.06 <= abs(w.y - wall_y) < p.distance_m, w


class _WallPort:
    """A port over one closed room's costmap: every drive's result is given by the test;
    the passive detector fires only at waypoints with x > 3 m (the east half)."""

    def __init__(self):
        cells = np.full((80, 120), -1, np.int8)
        cells[10:70, 10:110] = 100
        cells[12:68, 12:108] = 0
        self.cells = cells
        self.pose = (1.0, 1.0, 0.0)
        self.goal = None
        self.scans, self.detects = [], 0
        self.done = False
        self.held = []                    # ("interrupt" | "resume") calls, in order

    def costmap(self):
        port = self

        class C:
            cells, resolution, origin = port.cells, 0.05, (0.0, 0.0)
        return C

    def exploration_done(self): return self.done
    def robot_pose(self): return self.pose
    def now(self): return 0.0
    def log(self, m): pass
    def drive_to(self, x, y, yaw): self.goal = (x, y, yaw)
    def register(self, obs): pass
    def interrupt_exploration(self, reason): self.held.append("interrupt"); return True
    def resume_exploration(self): self.held.append("resume"); return True

    def detect(self):
        from placard_discovery.records import Detection
        self.detects += 1
        return [Detection(300.0, 150.0, 340.0, 165.0, 0.9)] if self.goal[0] > 3.0 else []

    def scan(self, box=None):
        self.scans.append(self.goal)
        return []


def _run_wd(wd_scan, fail_every=3, stop_after=None):
    from placard_discovery.discovery.wall_scanning import WallScanningDiscovery
    port = _WallPort()
    wd = WallScanningDiscovery(port, WallScanParams(spacing_m=1.0, distance_m=0.8, wd_scan=wd_scan))
    port.done = True
    wd.tick()
    k = 0
    while not wd.finished and (stop_after is None or k < stop_after):
        port.pose = port.goal
        wd.on_drive_result(k % fail_every != 0)      # every third drive fails
        k += 1
    return wd, port


def test_wd_scan_always_scans_every_reached_waypoint_as_the_paper():
    wd, port = _run_wd("always")
    s = wd.stats()
    assert s["wd_scan"] == "always" and s["waypoints_planned"] >= 10
    assert s["waypoints_reached"] + s["waypoints_failed"] == s["waypoints_planned"]
    assert s["waypoints_failed"] == (s["waypoints_planned"] + 2) // 3 and s["waypoints_skipped"] == 0
    assert len(port.scans) == wd.n_scans == s["waypoints_reached"]
    assert port.detects == 0                        # ScanImage alone, no passive check first
    assert any(g[0] < 3.0 for g in port.scans)      # also where a detector would see nothing
    # the explorer is held from the first waypoint to the end (a reopened frontier sends no goal)
    assert port.held == ["interrupt", "resume"] and wd.finished


def test_wd_scan_detected_scans_only_where_the_detector_fires():
    wd, port = _run_wd("detected")
    s = wd.stats()
    assert s["wd_scan"] == "detected"
    assert port.detects == s["waypoints_reached"]   # the detector at every reached waypoint
    assert 0 < len(port.scans) < s["waypoints_reached"]
    assert all(g[0] > 3.0 for g in port.scans)
    # the same waypoints and drives as "always"
    wd2, _ = _run_wd("always")
    assert wd2.stats()["waypoints_planned"] == s["waypoints_planned"]
    assert wd2.stats()["waypoints_reached"] == s["waypoints_reached"]


def test_wd_stats_count_waypoints_left_when_the_run_ends():
    wd, _ = _run_wd("always", stop_after=4)
    s = wd.stats()
    assert not wd.finished
    assert s["waypoints_reached"] == 2 and s["waypoints_failed"] == 2   # drives 0 and 3 failed
    assert s["waypoints_skipped"] == s["waypoints_planned"] - 4


def test_wd_scan_rejects_an_unknown_mode():
    import pytest
    from placard_discovery.discovery.wall_scanning import WallScanningDiscovery
    with pytest.raises(ValueError, match="wd_scan"):
        WallScanningDiscovery(_WallPort(), WallScanParams(wd_scan="sometimes"))


def test_wd_attempts_are_its_waypoints_at_their_wall_points_for_the_fates():
    from placard_discovery.evaluation.metrics import placard_fates, score_placards
    wd, port = _run_wd("always", stop_after=4)
    records = wd.attempt_records()
    assert len(records) == wd.stats()["waypoints_planned"]
    tried = [r for r in records if r["count"]]
    assert [r["scanned"] for r in tried] == [False, True, True, False]   # drives 0 and 3 failed
    inner = (0.6, 0.6, 5.4, 3.4)          # the room's inner faces (x0, y0, x1, y1) [m]
    for r in records:                     # each on a wall face, not at the waypoint
        x, y = r["position"]
        assert min(abs(x - inner[0]), abs(x - inner[2]), abs(y - inner[1]), abs(y - inner[3])) < 0.06, r
    # a placard beside a scanned waypoint's wall point, one beside a failed one, one far
    # from every waypoint (outside the room: no waypoint faces it)
    gt = [tuple(tried[1]["position"]) + (1.5,), tuple(tried[0]["position"]) + (1.5,), (20.0, 20.0, 1.5)]
    fates = placard_fates(score_placards([], [(g, "x") for g in gt]), gt, records, [True] * 3, [True] * 3,
                          unattempted=wd.unattempted_fate)
    assert fates == ["scanned_not_read", "drive_failed", "no_waypoint"]


def test_wd_waits_for_the_first_map_when_exploration_ends_before_it():
    """A node that starts and finds the explorer done before its first /map came (a
    respawn): WD waits for the map instead of failing on it, then plans its waypoints."""
    from placard_discovery.discovery.wall_scanning import WallScanningDiscovery
    port = _WallPort()
    cells, port.cells = port.cells, None
    port.costmap = lambda: None
    wd = WallScanningDiscovery(port, WallScanParams(spacing_m=1.0, distance_m=0.8))
    port.done = True
    wd.tick()
    assert wd.state == "exploring" and port.goal is None and port.held == []
    del port.costmap                       # the map came
    port.cells = cells
    wd.tick()
    assert wd.state == "scanning" and wd.n_waypoints > 0 and port.goal is not None
