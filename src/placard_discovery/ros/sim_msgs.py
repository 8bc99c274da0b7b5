"""Messages of the sim node: depth images, camera_info, odometry and transforms."""

from __future__ import annotations

import numpy as np

from placard_discovery.geometry import quaternion_from_matrix, quaternion_from_yaw


def transform_msg(T: np.ndarray, parent: str, child: str, stamp):
    """geometry_msgs/TransformStamped of a 4x4 pose of ``child`` in ``parent``."""
    from geometry_msgs.msg import TransformStamped
    t = TransformStamped()
    t.header.stamp = stamp
    t.header.frame_id = parent
    t.child_frame_id = child
    t.transform.translation.x, t.transform.translation.y, t.transform.translation.z = \
        (float(v) for v in T[:3, 3])
    q = (float(v) for v in quaternion_from_matrix(T[:3, :3]))
    (t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z,
     t.transform.rotation.w) = q
    return t


def depth_msg(depth: np.ndarray, header):
    """sensor_msgs/Image 32FC1 [m] (REP 118: NaN for no reading)."""
    from sensor_msgs.msg import Image
    d = np.ascontiguousarray(depth, np.float32)
    return Image(header=header, height=d.shape[0], width=d.shape[1], encoding="32FC1",
                 is_bigendian=0, step=d.shape[1] * 4, data=d.tobytes())


def camera_info_msg(K: np.ndarray, width: int, height: int, header, D=None):
    """sensor_msgs/CameraInfo of a pinhole camera with plumb_bob distortion ``D`` (None:
    none); the rectified image's P is K."""
    from sensor_msgs.msg import CameraInfo
    m = CameraInfo(header=header, width=int(width), height=int(height), distortion_model="plumb_bob")
    m.D = [0.0] * 5 if D is None else [float(v) for v in np.asarray(D).ravel()]
    m.K = [float(v) for v in np.asarray(K).reshape(-1)]
    m.R = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
    P = np.zeros((3, 4))
    P[:, :3] = K
    m.P = [float(v) for v in P.reshape(-1)]
    return m


def odometry_msg(pose, v: float, omega: float, stamp, frame_id="odom", child_frame_id="base_link",
                 pose_variance=None):
    """nav_msgs/Odometry of a planar pose (x, y, yaw) and body twist (v, omega);
    ``pose_variance``: one variance for every pose and twist axis (None: a wheel
    odometry's, 0.01 m^2 in x, y and 0.05 rad^2 in yaw; 1e-6 on the others)."""
    from nav_msgs.msg import Odometry
    m = Odometry()
    m.header.stamp = stamp
    m.header.frame_id = frame_id
    m.child_frame_id = child_frame_id
    x, y, yaw = pose
    m.pose.pose.position.x, m.pose.pose.position.y = float(x), float(y)
    (m.pose.pose.orientation.x, m.pose.pose.orientation.y, m.pose.pose.orientation.z,
     m.pose.pose.orientation.w) = (float(v) for v in quaternion_from_yaw(yaw))
    m.twist.twist.linear.x = float(v)
    m.twist.twist.angular.z = float(omega)
    for i in (0, 7, 14, 21, 28, 35):
        m.pose.covariance[i] = m.twist.covariance[i] = 1e-6 if pose_variance is None else pose_variance
    if pose_variance is None:
        m.pose.covariance[0] = m.pose.covariance[7] = 0.01
        m.pose.covariance[35] = 0.05
    return m


def camera_msgs(frame, header):
    """(rgb, rgb camera_info, depth, depth camera_info) of one rendered frame, as the sim
    node publishes and ``sim bag`` records them: the colour image through its lens (its
    camera_info's D), the depth registered to the rectified image (no distortion)."""
    from placard_discovery.ros.perception_msgs import image_msg_from_rgb
    info = camera_info_msg(frame.K, frame.width, frame.height, header)
    rgb_info = info if frame.D is None else camera_info_msg(frame.K, frame.width, frame.height, header, frame.D)
    return image_msg_from_rgb(frame.rgb, header), rgb_info, depth_msg(frame.depth, header), info


def base_transforms(sim, frames, stamp, T_map_odom=None):
    """The wheel odometry's odom -> base (and map -> odom ``T_map_odom``, the localizer's,
    when given) as TransformStamped, ``frames`` naming map, odom and base."""
    tfs = [transform_msg(sim.T_odom_base(), frames["odom"], frames["base"], stamp)]
    if T_map_odom is not None:
        tfs.append(transform_msg(T_map_odom, frames["map"], frames["odom"], stamp))
    return tfs


def sim_odometry_msg(sim, stamp, frames):
    """nav_msgs/Odometry of the simulator's wheel odometry, with covariances of its noise
    (perfect odometry: tiny ones)."""
    var = 1e-6 if sim.odometry.noise.ideal else None
    return odometry_msg(sim.odom_pose, sim.v, sim.omega, stamp, frames["odom"], frames["base"],
                        pose_variance=var)


def static_transforms(sim, frames, stamp):
    """base -> camera_link -> optical frame as TransformStamped."""
    return [transform_msg(sim.T_base_camera_link(), frames["base"], frames["camera"], stamp),
            transform_msg(sim.T_camera_link_optical(), frames["camera"], frames["optical"], stamp)]
