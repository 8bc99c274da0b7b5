"""The map after a loop closure (issue 24, item 3): frames placed on drifted keyframes are
put back where the corrected keyframes say, the bumper contacts and the placards with them;
a trial on the SLAM rebuilds its map and goes on exploring."""

import math

import numpy as np
import pytest

from placard_discovery.discovery.semantic_map import SemanticMap
from placard_discovery.geometry import planar_matrix, planar_pose
from placard_discovery.localization import Localizer
from placard_discovery.mapping.keyframe_rebuild import KeyframeRebuild, RebuildParams
from placard_discovery.mapping.projection import ProjectedMap
from placard_discovery.records import Observation
from placard_discovery.sim import Simulator
from placard_discovery.world import load_world


class Anchors(Localizer):
    """Anchors whose poses the test sets: what a pose graph does to its keyframes."""

    def __init__(self):
        super().__init__()
        self.poses = {}
        self.latest = None

    def anchor(self):
        return None if self.latest is None else (self.latest, self.poses[self.latest])

    def anchor_pose(self, key):
        return self.poses.get(key)


def _occupied(pmap):
    cells = pmap.grid()
    a = cells.to_array()
    ys, xs = np.nonzero(a >= 65)
    return {(int(round(cells.origin_x / cells.resolution)) + x, int(round(cells.origin_y / cells.resolution)) + y)
            for x, y in zip(xs, ys)}


def _agreement(a, b):
    return len(a & b) / max(1, len(a | b))


@pytest.fixture(scope="module")
def turn():
    """Frames of a full turn in place and a short drive in office_small: (true base pose,
    frame, T_base_camera), one every 0.4 s."""
    s = Simulator(load_world("office_small"), seed=0)
    try:
        out = []
        for k in range(200):
            s.step(0.1, 0.25 if k >= 130 else 0.0, 0.0 if k >= 130 else 0.5)
            if k % 4 == 0:
                out.append((s.pose, s.render(), s.T_base_optical()))
        return out
    finally:
        s.close()


def test_a_map_built_on_drifted_keyframes_is_rebuilt_where_the_corrected_ones_are(turn):
    truth = ProjectedMap()
    for pose, f, T_bc in turn:
        truth.insert_depth(f.depth, f.K, planar_matrix(pose) @ T_bc)
    drifted, loc = ProjectedMap(), Anchors()
    rebuild = KeyframeRebuild(drifted, RebuildParams(shift_m=0.10, min_interval_s=0.0))
    for i, (pose, f, T_bc) in enumerate(turn):
        # each frame its own keyframe; the estimate drifts 1 deg and 1 cm per keyframe
        est = (pose[0] + 0.01 * i, pose[1], pose[2] + math.radians(1.0) * i)
        loc.poses[i], loc.latest = est, i
        T = planar_matrix(est) @ T_bc
        drifted.insert_depth(f.depth, f.K, T)
        rebuild.inserted(loc.anchor(), f.depth, f.K, T)
        assert rebuild.due(loc, float(i)) is None, "the anchors have not moved"
    before = _agreement(_occupied(drifted), _occupied(truth))
    for i, (pose, _, _) in enumerate(turn):
        loc.poses[i] = pose                      # the loop closes: the graph puts them right
    loc.latest = len(turn) - 1
    assert rebuild.due(loc, 100.0) is None, "the shift is looked at once per new keyframe"
    loc.poses[len(turn)] = turn[-1][0]
    loc.latest = len(turn)
    why = rebuild.due(loc, 100.0)
    assert why is not None and "moved" in why
    assert rebuild.rebuild(loc, 100.0) == len(turn)
    after = _agreement(_occupied(drifted), _occupied(truth))
    assert before < 0.3 and after > 0.95, (before, after)
    assert rebuild.shift(loc) == 0.0 and rebuild.stats()["rebuilds"] == 1
    # within min_interval_s of the last rebuild nothing is due, however far it moved
    slow = KeyframeRebuild(ProjectedMap(), RebuildParams(min_interval_s=30.0))
    slow.inserted((0, (0.0, 0.0, 0.0)), turn[0][1].depth, turn[0][1].K, np.eye(4))
    slow.last_s = 90.0
    moved = Anchors()
    moved.poses = {0: (1.0, 0.0, 0.0), 1: (1.0, 0.0, 0.0)}
    moved.latest = 1
    assert slow.due(moved, 100.0) is None and slow.due(moved, 121.0) is not None


def test_contacts_and_placards_follow_their_keyframes(tmp_path):
    loc = Anchors()
    loc.poses[0], loc.latest = (2.0, 1.0, 0.5), 0
    pmap = ProjectedMap()
    rebuild = KeyframeRebuild(pmap)
    T_map_base = planar_matrix(loc.poses[0])
    pts = np.array([[0.2, 0.0, 0.1], [0.2, 0.05, 0.1]])
    pmap.add_contacts(T_map_base, pts)
    rebuild.contact(loc.anchor(), T_map_base, pts)
    smap = SemanticMap(str(tmp_path / "semantic_map.yaml"))
    p_map = (T_map_base @ np.array([1.0, 0.0, 1.5, 1.0]))[:3]
    n_map = T_map_base[:3, :3] @ np.array([-1.0, 0.0, 0.0])
    o = Observation(text="3.414B", confidence=0.9, position=p_map, normal=n_map, anchor=loc.anchor())
    smap.add(o)
    fixed = Observation(text="3.416", confidence=0.9, position=[5.0, 5.0, 1.5], normal=[0.0, -1.0, 0.0])
    smap.add(fixed)
    assert smap.relocate(loc) == 0.0, "nothing moved yet"
    loc.poses[0] = (2.5, 1.0, 0.5 + math.pi / 2)     # the graph moves the keyframe
    moved = smap.relocate(loc)
    T_new = planar_matrix(loc.poses[0])
    assert np.allclose(smap.placards[0].position, (T_new @ np.array([1.0, 0.0, 1.5, 1.0]))[:3])
    assert np.allclose(smap.placards[0].normal, T_new[:3, :3] @ np.array([-1.0, 0.0, 0.0]))
    assert moved == pytest.approx(np.linalg.norm(smap.placards[0].position - p_map))
    assert np.allclose(smap.placards[1].position, [5.0, 5.0, 1.5]), "no anchor: it stays"
    assert smap.relocate(loc) == 0.0, "moved once, to where its keyframe is"
    again = SemanticMap.load(str(tmp_path / "semantic_map.yaml"))   # persisted as it moved
    assert np.allclose(again.placards[0].position, smap.placards[0].position, atol=1e-3)
    rebuild.rebuild(loc, 0.0)
    got = pmap.contacts.state()["contact_xy"]
    want = (T_new @ np.c_[pts, np.ones(2)].T).T[:, :2]
    assert np.allclose(np.sort(got, 0), np.sort(want, 0), atol=1e-6)


def test_a_trial_on_the_slam_rebuilds_its_map_and_goes_on(tmp_path):
    from placard_discovery.discovery.runner import RunConfig, Trial
    cfg = RunConfig(world="office_small", strategy="fe", seed=0, time_limit_s=40.0, progress=False,
                    localization="slam", map_rebuild=True, out_dir=str(tmp_path))
    trial = Trial(cfg)
    trial.rebuild.params = RebuildParams(shift_m=0.005, min_interval_s=10.0)   # rebuild at each chance
    m = trial.run()
    log = (tmp_path / "run.log").read_text()
    assert m["map_rebuild"]["rebuilds"] >= 1 and "map rebuilt from" in log, m["map_rebuild"]
    assert m["map_rebuild"]["frames_kept"] >= 10
    assert m["slam"]["keyframes"] >= 10 and abs(m["slam"]["odometry_rotation_scale"] - 1.0) < 0.1
    # the map the explorer and the costmap had after the last rebuild is the rebuilt one
    assert trial.explorer.detector.grid.width == trial.map.grid().width
    assert m["runtime_s"] >= 39.0 and m["collisions"] == 0
    est = planar_pose(trial.robot.T_map_base())
    assert math.hypot(est[0] - trial.sim.pose[0], est[1] - trial.sim.pose[1]) < 0.2
    off = Trial(RunConfig(world="office_small", strategy="fe", seed=0, time_limit_s=1.0, progress=False,
                          localization="slam"))
    assert off.rebuild is None, "off by default"
    off.sim.close()


def test_keyframe_anchors_from_the_slam_nodes_path():
    """What a node in another process than the SLAM anchors on: the latest keyframe before
    a frame's stamp, with the pose the last keyframes message gave it."""
    import rospy
    from placard_discovery.localization import KeyframeAnchors
    from placard_discovery.ros.mapping import keyframes_from_msg, keyframes_msg
    msg = keyframes_msg([(1.0, (0.0, 0.0, 0.0)), (2.0, (0.3, 0.0, 0.1)), (3.5, (0.6, 0.1, 0.2))], "map",
                        rospy.Time.from_sec(3.5))
    stamps, poses = keyframes_from_msg(msg)
    assert np.allclose(stamps, [1.0, 2.0, 3.5]) and np.allclose(poses[2], (0.6, 0.1, 0.2))
    a = KeyframeAnchors()
    assert a.anchor() is None and a.anchor_at(5.0) is None
    assert a.set(stamps, poses) is False
    assert a.anchor_at(0.5) is None
    assert a.anchor_at(2.0)[0] == 0 and a.anchor_at(2.1)[0] == 1 and a.anchor_at(9.0)[0] == 2
    placed = a.anchor_at(2.5)
    assert a.correction(placed) is None, "not moved"
    moved = [(0.0, 0.0, 0.0), (0.3, 0.2, 0.1), (0.6, 0.3, 0.2), (0.9, 0.3, 0.2)]
    assert a.set([1.0, 2.0, 3.5, 4.0], moved) is False
    T = a.correction(placed)
    assert np.allclose(T[:2, 3], [0.0, 0.2]) and np.allclose(T[:3, :3], np.eye(3))
    assert a.set([7.0], [(0.0, 0.0, 0.0)]) is True, "another SLAM's keyframes"
    bad = keyframes_msg([(2.0, (0.0, 0.0, 0.0)), (1.0, (0.0, 0.0, 0.0))], "map", rospy.Time(0))
    with pytest.raises(ValueError, match="stamps go back"):
        keyframes_from_msg(bad)
