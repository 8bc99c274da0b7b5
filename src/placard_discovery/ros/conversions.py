"""Conversions between core objects and this package's ROS messages."""

from __future__ import annotations

import numpy as np
import rospy
from geometry_msgs.msg import PoseStamped, TransformStamped
from std_msgs.msg import Header

from placard_discovery.discovery.semantic_map import RegisteredPlacard, quaternion_from_normal
from placard_discovery.geometry import matrix_from_quaternion
from placard_discovery.records import Observation
from placard_discovery.msg import Placard


def normal_from_quaternion(q) -> np.ndarray:
    """The placard frame's z (its normal) of a geometry_msgs/Quaternion."""
    return matrix_from_quaternion((q.x, q.y, q.z, q.w))[:, 2]


def pose_stamped(position, normal, frame_id: str, stamp) -> PoseStamped:
    """PoseStamped of a placard at ``position`` facing ``normal``."""
    msg = PoseStamped(header=Header(frame_id=frame_id, stamp=stamp))
    msg.pose.position.x, msg.pose.position.y, msg.pose.position.z = (float(v) for v in position)
    q = quaternion_from_normal(normal)
    (msg.pose.orientation.x, msg.pose.orientation.y, msg.pose.orientation.z,
     msg.pose.orientation.w) = (float(v) for v in q)
    return msg


def placard_to_msg(p: RegisteredPlacard, frame_id: str = "map") -> Placard:
    """Placard message of a registered placard."""
    return Placard(
        id=p.id, text=p.text, text_confidence=p.text_confidence,
        pose=pose_stamped(p.position, p.normal, frame_id, rospy.Time.from_sec(p.last_seen)),
        width=p.width, height=p.height, n_observations=len(p.observations),
        first_seen=rospy.Time.from_sec(p.first_seen), last_seen=rospy.Time.from_sec(p.last_seen))


def observation_from_msg(msg: Placard) -> Observation:
    """Observation carried by a Placard message (one reading; pose in its header's frame)."""
    pos = msg.pose.pose.position
    return Observation(text=msg.text, confidence=msg.text_confidence,
                       position=[pos.x, pos.y, pos.z],
                       normal=normal_from_quaternion(msg.pose.pose.orientation),
                       stamp=msg.pose.header.stamp.to_sec() or msg.last_seen.to_sec())


def observation_to_msg(o: Observation, frame_id: str = "map") -> Placard:
    """Placard message of a single observation (n_observations = 1)."""
    t = rospy.Time.from_sec(o.stamp)
    return Placard(text=o.text, text_confidence=o.confidence,
                   pose=pose_stamped(o.position, o.normal, frame_id, t),
                   width=0.151, height=0.051, n_observations=1, first_seen=t, last_seen=t)


def placard_frame_names(placards, prefix: str = "placard_"):
    """A tf frame name per placard, as apriltag_ros names tag frames: ``prefix`` and the
    text with every character but letters, digits and ``_`` as ``_`` (3.414B ->
    placard_3_414B); the id when the text is empty; a name taken already gets the id too."""
    names, taken = [], set()
    for p in placards:
        text = "".join(c if c.isascii() and (c.isalnum() or c == "_") else "_" for c in p.text)
        name = prefix + (text or p.id)
        if name in taken:
            name = f"{name}_{p.id}"
        taken.add(name)
        names.append(name)
    return names


def placard_transforms(placards, frame_id: str, stamp, prefix: str = "placard_"):
    """geometry_msgs/TransformStamped of every placard's frame (axes as Placard.pose) in
    frame_id, for one tf_static message."""
    out = []
    for p, name in zip(placards, placard_frame_names(placards, prefix)):
        pose = pose_stamped(p.position, p.normal, frame_id, stamp)
        t = TransformStamped(header=pose.header, child_frame_id=name)
        t.transform.translation.x = pose.pose.position.x
        t.transform.translation.y = pose.pose.position.y
        t.transform.translation.z = pose.pose.position.z
        t.transform.rotation = pose.pose.orientation
        out.append(t)
    return out
