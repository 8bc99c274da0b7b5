"""rviz markers of the semantic map: a quad and a text label per registered placard."""

from __future__ import annotations

from geometry_msgs.msg import Point, Vector3
from std_msgs.msg import ColorRGBA, Header
from visualization_msgs.msg import Marker, MarkerArray

from placard_discovery.ros.conversions import pose_stamped


def semantic_markers(placards, frame_id: str, stamp, ns: str = "placards") -> MarkerArray:
    """MarkerArray with, per placard, a flat cube the placard's size and its text above it."""
    out = MarkerArray(markers=[Marker(action=Marker.DELETEALL, ns=ns)])
    for i, p in enumerate(placards):
        pose = pose_stamped(p.position, p.normal, frame_id, stamp).pose
        header = Header(frame_id=frame_id, stamp=stamp)
        quad = Marker(header=header, ns=ns, id=2 * i, type=Marker.CUBE, action=Marker.ADD,
                      pose=pose, scale=Vector3(p.width, p.height, 0.01),
                      color=ColorRGBA(0.1, 0.4, 1.0, 0.9))
        label = Marker(header=header, ns=ns + "_text", id=2 * i + 1, type=Marker.TEXT_VIEW_FACING,
                       action=Marker.ADD, pose=pose, scale=Vector3(0, 0, 0.15),
                       color=ColorRGBA(1.0, 1.0, 1.0, 1.0),
                       text=f"{p.text or '?'} ({len(p.observations)})")
        label.pose.position.z += 0.2
        out.markers += [quad, label]
    return out
