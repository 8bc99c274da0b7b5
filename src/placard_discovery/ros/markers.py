"""rviz markers of the semantic map: a quad and a text label per registered placard."""

from __future__ import annotations

from geometry_msgs.msg import Point, Vector3
from std_msgs.msg import ColorRGBA, Header
from visualization_msgs.msg import Marker, MarkerArray

from placard_discovery.ros.conversions import pose_stamped


def semantic_markers(placards, frame_id: str, stamp, ns: str = "placards") -> MarkerArray:
    """MarkerArray with, per placard, a flat cube the placard's size, a disc on the floor
    below it (a wall-mounted quad is edge-on in a top-down view) and its text above it,
    large and dark enough to read over the map."""
    header = Header(frame_id=frame_id, stamp=stamp)
    out = MarkerArray(markers=[Marker(header=header, action=Marker.DELETEALL, ns=ns)])
    for i, p in enumerate(placards):
        pose = pose_stamped(p.position, p.normal, frame_id, stamp).pose
        quad = Marker(header=header, ns=ns, id=3 * i, type=Marker.CUBE, action=Marker.ADD,
                      pose=pose, scale=Vector3(p.width, p.height, 0.01),
                      color=ColorRGBA(0.1, 0.4, 1.0, 0.9))
        disc = Marker(header=header, ns=ns + "_floor", id=3 * i + 2, type=Marker.CYLINDER,
                      action=Marker.ADD, scale=Vector3(0.3, 0.3, 0.02),
                      color=ColorRGBA(0.1, 0.4, 1.0, 0.9))
        disc.pose.position = Point(p.position[0], p.position[1], 0.02)
        disc.pose.orientation.w = 1.0
        label = Marker(header=header, ns=ns + "_text", id=3 * i + 1, type=Marker.TEXT_VIEW_FACING,
                       action=Marker.ADD, pose=pose, scale=Vector3(0, 0, 0.4),
                       color=ColorRGBA(0.0, 0.1, 0.5, 1.0),
                       text=f"{p.text or '?'} ({len(p.observations)})")
        label.pose.position.z += 0.3
        out.markers += [quad, disc, label]
    return out
