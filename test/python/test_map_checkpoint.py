"""The mapper's checkpoint: a respawned mapper goes on with the map it had."""

import numpy as np

from placard_discovery.mapping.projection import ProjectedMap
from placard_discovery.mapping.synthetic import box_room_depth, camera_pose, kinect_K


def _frames(m, poses):
    for x, y, yaw in poses:
        T, K = camera_pose(x, y, 1.25, yaw), kinect_K()
        m.insert_depth(box_room_depth(T, K, 640, 480, 3.01, 2.01, 2.5), K, T)


def test_a_checkpoint_restores_the_map_and_its_contacts(tmp_path):
    a = ProjectedMap()
    _frames(a, [(0.0, 0.0, 0.0), (0.2, 0.1, 2.0)])
    T_base = np.eye(4)
    a.add_contacts(T_base, np.array([[0.3, 0.0, 0.05]]))
    prefix = str(tmp_path / "mapper")
    a.save(prefix, run_id="run-1")
    b = ProjectedMap()
    assert not b.restore(prefix, run_id="run-2")        # another roscore session: start empty
    assert b.grid().width == 0
    assert b.restore(prefix, run_id="run-1")
    assert np.array_equal(b.grid().to_array(), a.grid().to_array())
    assert len(b.contacts) == 1
    # and it goes on as the first would
    _frames(a, [(-0.3, 0.2, 4.0)])
    _frames(b, [(-0.3, 0.2, 4.0)])
    assert np.array_equal(b.grid().to_array(), a.grid().to_array())
    assert not ProjectedMap().restore(str(tmp_path / "none"), run_id="run-1")
    (tmp_path / "mapper.ot").write_bytes(b"not a tree")
    c = ProjectedMap()
    assert not c.restore(prefix, run_id="run-1") and c.grid().width == 0 and len(c.contacts) == 0
