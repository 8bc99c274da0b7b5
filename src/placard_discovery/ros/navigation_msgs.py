"""Message conversions of the navigator node: OccupancyGrid -> Grid2D, plans -> nav_msgs/Path,
poses <-> (x, y, yaw)."""

from __future__ import annotations

import math
from typing import Tuple

import numpy as np
from geometry_msgs.msg import PoseStamped, Quaternion
from nav_msgs.msg import OccupancyGrid, Path
from std_msgs.msg import Header

from placard_discovery import _core, geometry


def yaw_from_quaternion(q) -> float:
    """Rotation about z [rad] of a geometry_msgs/Quaternion."""
    return geometry.yaw_from_quaternion((q.x, q.y, q.z, q.w))


def quaternion_from_yaw(yaw: float) -> Quaternion:
    """geometry_msgs/Quaternion of a rotation by ``yaw`` [rad] about z."""
    return Quaternion(*(float(v) for v in geometry.quaternion_from_yaw(yaw)))


def grid_from_msg(msg: OccupancyGrid) -> "_core.Grid2D":
    """A Grid2D of an OccupancyGrid (raises ValueError on a malformed message or a rotated
    origin, which the planner does not support)."""
    w, h = int(msg.info.width), int(msg.info.height)
    if w <= 0 or h <= 0 or len(msg.data) != w * h:
        raise ValueError(f"OccupancyGrid of {w} x {h} cells carries {len(msg.data)} values")
    if not msg.info.resolution > 0.0:
        raise ValueError("OccupancyGrid resolution must be > 0")
    if abs(yaw_from_quaternion(msg.info.origin.orientation)) > 1e-6:
        raise ValueError("OccupancyGrid origin is rotated; only axis-aligned grids are supported")
    cells = np.asarray(msg.data, dtype=np.int8).reshape(h, w)
    return _core.Grid2D(cells, float(msg.info.resolution), float(msg.info.origin.position.x),
                        float(msg.info.origin.position.y))


def path_msg(poses_map: np.ndarray, goal_yaw: float, frame_id: str, stamp) -> Path:
    """nav_msgs/Path of a planned polyline; each pose faces the next point, the last the goal yaw."""
    header = Header(frame_id=frame_id, stamp=stamp)
    out = Path(header=header)
    pts = np.asarray(poses_map, dtype=float).reshape(-1, 2)
    for i, (x, y) in enumerate(pts):
        if i + 1 < len(pts):
            yaw = math.atan2(pts[i + 1, 1] - y, pts[i + 1, 0] - x)
        else:
            yaw = goal_yaw
        ps = PoseStamped(header=header)
        ps.pose.position.x, ps.pose.position.y = float(x), float(y)
        ps.pose.orientation = quaternion_from_yaw(yaw)
        out.poses.append(ps)
    return out


def pose_stamped_xyyaw(x: float, y: float, yaw: float, frame_id: str, stamp) -> PoseStamped:
    ps = PoseStamped(header=Header(frame_id=frame_id, stamp=stamp))
    ps.pose.position.x, ps.pose.position.y = float(x), float(y)
    ps.pose.orientation = quaternion_from_yaw(yaw)
    return ps


def xyyaw_of_transform(t) -> Tuple[float, float, float]:
    """(x, y, yaw) of a geometry_msgs/TransformStamped."""
    tr = t.transform
    return tr.translation.x, tr.translation.y, yaw_from_quaternion(tr.rotation)
