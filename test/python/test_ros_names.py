"""ROS-side naming helpers: the placards' tf frame names (apriltag_ros-style) and the
parameter aliases (explore_lite's names)."""

from types import SimpleNamespace

import numpy as np
import rospy

from placard_discovery.ros import params as ros_params
from placard_discovery.ros.conversions import placard_frame_names, placard_transforms


def placard(pid, text, x=1.0):
    return SimpleNamespace(id=pid, text=text, position=np.array([x, 2.0, 1.5]), normal=np.array([0.0, -1.0, 0.0]))


def test_frame_names_follow_the_text_and_stay_unique():
    ps = [placard("placard_1", "3.414B"), placard("placard_2", ""), placard("placard_3", "3.414B"),
          placard("placard_4", "2.1 é/x")]
    assert placard_frame_names(ps) == ["placard_3_414B", "placard_placard_2", "placard_3_414B_placard_3",
                                       "placard_2_1___x"]
    assert placard_frame_names(ps[:1], prefix="door_") == ["door_3_414B"]


def test_transforms_carry_the_placard_pose():
    t, = placard_transforms([placard("placard_1", "3.414B", x=4.0)], "map", rospy.Time(5))
    assert t.header.frame_id == "map" and t.child_frame_id == "placard_3_414B"
    assert (t.transform.translation.x, t.transform.translation.y, t.transform.translation.z) == (4.0, 2.0, 1.5)
    q = t.transform.rotation
    assert abs(q.x ** 2 + q.y ** 2 + q.z ** 2 + q.w ** 2 - 1.0) < 1e-9


def test_an_alias_is_taken_when_set_and_wins(monkeypatch):
    server = {}
    monkeypatch.setattr(rospy, "get_param", lambda name, default=None: server.get(name, default))
    monkeypatch.setattr(rospy, "logwarn", lambda *a: server.setdefault("warned", a))
    assert ros_params.param_or_alias("frequency", "planner_frequency", 2.0) == 2.0
    server["~frequency"] = 3.0
    assert ros_params.param_or_alias("frequency", "planner_frequency", 2.0) == 3.0
    server["~planner_frequency"] = 5.0
    assert ros_params.param_or_alias("frequency", "planner_frequency", 2.0) == 5.0
    assert "warned" in server
