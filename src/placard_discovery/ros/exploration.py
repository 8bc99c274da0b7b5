"""ROS side of the explorer: occupancy grids in, status, goals and rviz markers out."""

from __future__ import annotations

import math

import numpy as np
from geometry_msgs.msg import Point, PoseStamped, Vector3
from std_msgs.msg import ColorRGBA, Header
from visualization_msgs.msg import Marker, MarkerArray

from placard_discovery.exploration.explorer import Explorer, FrontierGoal
from placard_discovery.msg import ExplorationStatus
from placard_discovery.ros.navigation_msgs import quaternion_from_yaw


def grid_cells(msg) -> np.ndarray:
    """(height, width) int8 view of a nav_msgs/OccupancyGrid's data (row 0 at the origin).
    Raises ValueError when data and info disagree."""
    h, w = msg.info.height, msg.info.width
    data = _int8_array(msg.data)
    if data.size != h * w:
        raise ValueError(f"OccupancyGrid has {data.size} cells, info says {w} x {h}")
    return data.reshape(h, w)


def update_cells(msg) -> np.ndarray:
    """(height, width) int8 patch of a map_msgs/OccupancyGridUpdate."""
    data = _int8_array(msg.data)
    if data.size != msg.height * msg.width:
        raise ValueError(f"OccupancyGridUpdate has {data.size} cells, says {msg.width} x {msg.height}")
    return data.reshape(msg.height, msg.width)


def _int8_array(data) -> np.ndarray:
    # genpy gives int8[] as a tuple of ints (bytes when it came from a bag or was set so)
    if isinstance(data, (bytes, bytearray)):
        return np.frombuffer(data, dtype=np.int8)
    return np.asarray(data, dtype=np.int8)


def goal_pose(goal: FrontierGoal, frame_id: str, stamp) -> PoseStamped:
    """PoseStamped of an exploration goal, facing from the robot towards it."""
    msg = PoseStamped(header=Header(frame_id=frame_id, stamp=stamp))
    msg.pose.position.x, msg.pose.position.y = goal.x, goal.y
    msg.pose.orientation = quaternion_from_yaw(goal.yaw)
    return msg


def status_msg(explorer: Explorer, frame_id: str, stamp) -> ExplorationStatus:
    s = explorer.status()
    msg = ExplorationStatus(header=Header(frame_id=frame_id, stamp=stamp), state=s["state"],
                            state_name=s["state_name"], frontiers_left=s["frontiers_left"],
                            has_goal=s["has_goal"], reason=s["reason"])
    if explorer.goal is not None:
        msg.goal = goal_pose(explorer.goal, frame_id, stamp)
    return msg


def frontier_markers(explorer: Explorer, frame_id: str, stamp, max_points: int = 20000) -> MarkerArray:
    """Frontier blobs (cell points, one colour per blob), their centroids, the chosen goal
    and the blacklisted goals."""
    header = Header(frame_id=frame_id, stamp=stamp)
    out = MarkerArray(markers=[Marker(header=header, action=Marker.DELETEALL)])
    grid = explorer.detector.grid
    if grid is None:
        return out
    w, res = grid.width, grid.resolution
    ox, oy = grid.origin_x, grid.origin_y
    budget = max_points
    for i, blob in enumerate(explorer.blobs):
        cells = blob.cells[:: max(1, int(math.ceil(blob.size / max(budget, 1))))] if budget > 0 else blob.cells[:0]
        budget -= cells.size
        hue = (i * 0.618034) % 1.0
        m = Marker(header=header, ns="frontier_cells", id=i, type=Marker.POINTS, action=Marker.ADD,
                   scale=Vector3(res, res, 0.0), color=_hsv(hue, 0.8, 1.0, 0.9))
        m.pose.orientation.w = 1.0
        xs = ox + (cells % w + 0.5) * res
        ys = oy + (cells // w + 0.5) * res
        m.points = [Point(float(x), float(y), 0.0) for x, y in zip(xs, ys)]
        out.markers.append(m)
    cen = Marker(header=header, ns="centroids", id=0, type=Marker.SPHERE_LIST, action=Marker.ADD,
                 scale=Vector3(0.15, 0.15, 0.15), color=ColorRGBA(0.2, 0.4, 1.0, 1.0))
    cen.pose.orientation.w = 1.0
    cen.points = [Point(b.centroid[0], b.centroid[1], 0.05) for b in explorer.blobs]
    out.markers.append(cen)
    if explorer.blacklist:
        bl = Marker(header=header, ns="blacklist", id=0, type=Marker.SPHERE_LIST, action=Marker.ADD,
                    scale=Vector3(0.2, 0.2, 0.2), color=ColorRGBA(1.0, 0.1, 0.1, 1.0))
        bl.pose.orientation.w = 1.0
        bl.points = [Point(x, y, 0.05) for x, y in explorer.blacklist]
        out.markers.append(bl)
    if explorer.goal is not None:
        g = Marker(header=header, ns="goal", id=0, type=Marker.SPHERE, action=Marker.ADD,
                   scale=Vector3(0.35, 0.35, 0.35), color=ColorRGBA(0.1, 1.0, 0.2, 1.0),
                   pose=goal_pose(explorer.goal, frame_id, stamp).pose)
        g.pose.position.z = 0.1
        out.markers.append(g)
    return out


def _hsv(h: float, s: float, v: float, a: float) -> ColorRGBA:
    import colorsys
    r, g, b = colorsys.hsv_to_rgb(h, s, v)
    return ColorRGBA(r, g, b, a)
