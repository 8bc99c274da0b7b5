"""ROS side of the mapper: grids to nav_msgs/OccupancyGrid and map_msgs/OccupancyGridUpdate,
transforms to 4x4 matrices, bumper point clouds, and the slam node's keyframes
(nav_msgs/Path) that frames and placards are anchored on."""

from __future__ import annotations

import numpy as np
from geometry_msgs.msg import Pose
from map_msgs.msg import OccupancyGridUpdate
from nav_msgs.msg import MapMetaData, OccupancyGrid, Path
from sensor_msgs import point_cloud2
from sensor_msgs.msg import PointCloud2
from std_msgs.msg import Header

from placard_discovery.geometry import pose_matrix
from placard_discovery.ros.navigation_msgs import pose_stamped_xyyaw, yaw_from_quaternion


def matrix_from_transform(t) -> np.ndarray:
    """4x4 matrix of a geometry_msgs/Transform. Raises ValueError when it is not finite or
    its quaternion has no length."""
    r, p = t.rotation, t.translation
    return pose_matrix((p.x, p.y, p.z), (r.x, r.y, r.z, r.w))


def cloud_msg(points: np.ndarray, frame_id: str, stamp) -> PointCloud2:
    """An (N, 3) array [m] as a sensor_msgs/PointCloud2 (x, y, z float32)."""
    return point_cloud2.create_cloud_xyz32(Header(stamp=stamp, frame_id=frame_id),
                                           np.asarray(points, float).reshape(-1, 3).tolist())


def cloud_points(msg: PointCloud2) -> np.ndarray:
    """(N, 3) float64 of a PointCloud2's finite x, y, z."""
    pts = np.array(list(point_cloud2.read_points(msg, ("x", "y", "z"), skip_nans=True)), float)
    return pts.reshape(-1, 3)


def grid_msg(grid, frame_id: str, stamp) -> OccupancyGrid:
    """nav_msgs/OccupancyGrid of a _core.Grid2D (row 0 at the origin, REP 103)."""
    info = MapMetaData(map_load_time=stamp, resolution=grid.resolution, width=grid.width,
                       height=grid.height, origin=Pose())
    info.origin.position.x = grid.origin_x
    info.origin.position.y = grid.origin_y
    info.origin.orientation.w = 1.0
    return OccupancyGrid(header=Header(stamp=stamp, frame_id=frame_id), info=info,
                         data=grid.to_array().ravel().tolist())


def update_msg(cells: np.ndarray, box, frame_id: str, stamp) -> OccupancyGridUpdate:
    """map_msgs/OccupancyGridUpdate of the cells of box (a _core.CellBox) of a
    (height, width) int8 array."""
    patch = cells[box.y0:box.y1 + 1, box.x0:box.x1 + 1]
    return OccupancyGridUpdate(header=Header(stamp=stamp, frame_id=frame_id), x=box.x0, y=box.y0,
                               width=patch.shape[1], height=patch.shape[0],
                               data=patch.ravel().tolist())


def keyframes_msg(keyframes, frame_id: str, stamp) -> Path:
    """nav_msgs/Path of a SLAM's keyframes: ``keyframes`` is (stamp [s], (x, y, yaw)) in
    keyframe order (:meth:`placard_discovery.localization.slam.Slam.keyframe_poses`)."""
    import rospy
    out = Path(header=Header(frame_id=frame_id, stamp=stamp))
    out.poses = [pose_stamped_xyyaw(x, y, yaw, frame_id, rospy.Time.from_sec(t)) for t, (x, y, yaw) in keyframes]
    return out


def keyframes_from_msg(msg: Path):
    """(stamps [s], poses (x, y, yaw)) of a keyframes Path; ValueError on a pose that is
    not finite or stamps that go back."""
    stamps = np.array([p.header.stamp.to_sec() for p in msg.poses], float)
    poses = [(p.pose.position.x, p.pose.position.y, yaw_from_quaternion(p.pose.orientation)) for p in msg.poses]
    if not (np.isfinite(stamps).all() and np.isfinite(np.asarray(poses, float)).all()):
        raise ValueError("keyframes: a pose or stamp is not finite")
    if np.any(np.diff(stamps) < 0):
        raise ValueError("keyframes: stamps go back")
    return stamps, poses
