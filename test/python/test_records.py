"""The shared records: one Frame, one Detection, one Observation for every part."""

import numpy as np
import pytest

from placard_discovery.records import Detection, Frame, Observation


def test_a_detection_from_a_box_is_the_same_detection():
    d = Detection.from_box((1, 2, 30, 12), 0.8)
    assert d == Detection(1.0, 2.0, 30.0, 12.0, 0.8)
    assert d.box == (1.0, 2.0, 30.0, 12.0) and d.height == 10.0


def test_the_strategies_frame_keeps_the_camera_and_drops_the_ground_truth():
    depth = np.ones((4, 6), np.float32)
    f = Frame(stamp=1.5, rgb=np.zeros((4, 6, 3), np.uint8), depth=depth, K=np.eye(3), T_map_camera=np.eye(4),
              pose=(1.0, 2.0, 0.3), mask=np.ones((4, 6), np.int32), labels={10: {"class": "placard"}},
              depth_true=depth)
    g = f.without_ground_truth()
    assert (g.width, g.height) == (6, 4) and g.stamp == 1.5 and g.rgb is f.rgb and g.depth is f.depth
    assert g.pose is None and g.mask is None and g.labels is None and g.depth_true is None


def test_an_observation_is_normalised_and_refuses_what_is_not_finite():
    o = Observation("3.414B", 1.4, [1, 2, 1.5], [0, 2, 0])
    assert o.confidence == 1.0 and np.allclose(o.normal, [0, 1, 0])
    with pytest.raises(ValueError, match="position"):
        Observation("x", 0.5, [np.nan, 0, 0], [1, 0, 0])
    with pytest.raises(ValueError, match="normal"):
        Observation("x", 0.5, [0, 0, 0], [0, 0, 0])
