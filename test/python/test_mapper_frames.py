"""The mapper node's frame checks (placard_discovery.mapping.octomap_mapper) and message
conversions (placard_discovery.ros.mapping): every bad input the node must skip is refused
with a clear error, and a refused frame leaves the map untouched."""

import numpy as np
import pytest
from geometry_msgs.msg import Transform

from placard_discovery import _core
from placard_discovery.mapping.octomap_mapper import (DepthFrameError, RateGate, depth_to_metres,
                                                      intrinsics, mapper_params, params_dict)
from placard_discovery.mapping.synthetic import box_room_depth, camera_pose, kinect_K
from placard_discovery.ros.mapping import grid_msg, matrix_from_transform, update_msg

W, H = 640, 480


def test_depth_encodings():
    d = np.array([[1.5, np.nan], [np.inf, -1.0]], np.float32)
    got = depth_to_metres(d.tobytes(), 2, 2, 8, "32FC1")
    assert np.array_equal(got, d, equal_nan=True)
    mm = np.array([[1500, 0], [4000, 65535]], np.uint16)
    got = depth_to_metres(mm.tobytes(), 2, 2, 4, "16UC1")
    assert got[0, 0] == pytest.approx(1.5) and np.isnan(got[0, 1]) and got[1, 0] == pytest.approx(4.0)
    # padded rows (step > width * 4) and big-endian
    padded = np.zeros((2, 3), np.float32)
    padded[:, :2] = d
    assert np.array_equal(depth_to_metres(padded.tobytes(), 2, 2, 12, "32FC1"), d, equal_nan=True)
    assert np.array_equal(depth_to_metres(d.astype(">f4").tobytes(), 2, 2, 8, "32FC1", True), d,
                          equal_nan=True)


@pytest.mark.parametrize("args, match", [
    ((b"\0" * 16, 2, 2, 8, "rgb8"), "encoding"),
    ((b"\0" * 15, 2, 2, 8, "32FC1"), "does not hold"),
    ((b"\0" * 16, 2, 2, 4, "32FC1"), "does not hold"),
    ((b"", 0, 2, 0, "32FC1"), "empty"),
])
def test_bad_depth_buffers(args, match):
    with pytest.raises(DepthFrameError, match=match):
        depth_to_metres(*args)


def test_intrinsics_checks():
    K = kinect_K(W, H)
    assert np.array_equal(intrinsics(K.ravel(), (W, H), (W, H)), K)
    with pytest.raises(DepthFrameError, match="camera_info says 320 x 240"):
        intrinsics(K.ravel(), (320, 240), (W, H))
    with pytest.raises(DepthFrameError, match="focal"):
        intrinsics(np.zeros(9), (W, H), (W, H))
    with pytest.raises(DepthFrameError, match="9"):
        intrinsics(np.ones(4), (W, H), (W, H))


def test_rate_gate():
    gate = RateGate(2.0)
    assert [gate.accept(t) for t in (0.0, 0.2, 0.5, 0.9, 1.0)] == [True, False, True, False, True]
    assert gate.accept(0.1)  # time went back: start again
    assert all(RateGate(0.0).accept(t) for t in (0.0, 0.0, 0.01))
    with pytest.raises(ValueError):
        RateGate(-1.0)


def test_mapper_params_by_octomap_server_names():
    given = {"sensor_model/max_range": 3.0, "sensor_model/hit": 0.8, "pixel_stride": 4,
             "bounds/max_x": 5.0, "bounds/max_y": 5.0}
    p = mapper_params(lambda name, default: given.get(name, default))
    assert (p.max_range, p.hit, p.pixel_stride, p.miss) == (3.0, 0.8, 4, pytest.approx(0.4))
    assert params_dict(p)["sensor_model/max_range"] == 3.0
    with pytest.raises(ValueError, match="pixel_stride"):
        mapper_params(lambda name, default: 2.5 if name == "pixel_stride" else default)
    with pytest.raises(ValueError, match="hit"):
        mapper_params(lambda name, default: 0.3 if name == "sensor_model/hit" else default)
    with pytest.raises(ValueError, match="resolution"):
        mapper_params(lambda name, default: "fine" if name == "resolution" else default)


def test_transform_to_matrix():
    T = camera_pose(1.0, 2.0, 0.5, 0.7)
    t = Transform()
    t.translation.x, t.translation.y, t.translation.z = T[:3, 3]
    from placard_discovery.ros.sim_msgs import quaternion_from_matrix
    t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w = quaternion_from_matrix(T[:3, :3])
    assert np.allclose(matrix_from_transform(t), T)
    t.rotation.x = t.rotation.y = t.rotation.z = t.rotation.w = 0.0
    with pytest.raises(ValueError):
        matrix_from_transform(t)
    t.rotation.w, t.translation.x = 1.0, float("nan")
    with pytest.raises(ValueError):
        matrix_from_transform(t)


def test_messages_and_refused_frames_leave_the_map_alone():
    import rospy
    mapper = _core.OctoMapper()
    K = kinect_K(W, H)
    T = camera_pose(0.0, 0.0, 0.5, 0.0)
    r = mapper.insert_depth(box_room_depth(T, K, W, H, 2.01, 1.51, 2.5), K, T)
    grid = mapper.grid()
    m = grid_msg(grid, "map", rospy.Time(3))
    assert (m.info.width, m.info.height, m.header.frame_id) == (grid.width, grid.height, "map")
    assert m.info.origin.position.x == pytest.approx(grid.origin_x)
    assert np.array_equal(np.array(m.data, np.int8).reshape(grid.height, grid.width), grid.to_array())
    u = update_msg(grid.to_array(), r.changed, "map", rospy.Time(3))
    assert (u.x, u.y, u.width, u.height) == (r.changed.x0, r.changed.y0,
                                             r.changed.x1 - r.changed.x0 + 1, r.changed.y1 - r.changed.y0 + 1)
    before = mapper.grid_array()
    for depth in [np.full((H, W), np.nan, np.float32), np.zeros((H, W), np.float32),
                  np.full((H, W), -3.0, np.float32), np.full((H, W), -np.inf, np.float32)]:
        r = mapper.insert_depth(depth, K, T)
        assert r.changed.empty() and r.points_hit == 0
    assert np.array_equal(mapper.grid_array(), before)


def test_config_yaml_lists_the_core_defaults():
    import yaml
    from placard_discovery.paths import data_path
    with open(data_path("config", "mapper.yaml"), encoding="utf-8") as f:
        doc = yaml.safe_load(f)
    core = params_dict(_core.OctoMapperParams())
    assert set(core) <= set(doc)
    for name, value in core.items():
        assert doc[name] == pytest.approx(value), name
