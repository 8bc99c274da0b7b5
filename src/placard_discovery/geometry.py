"""Rotations and poses, one copy each. Quaternions are (x, y, z, w), ROS's order (MuJoCo's
(w, x, y, z) is made at the one place that needs it, sim/mjcf.py)."""

from __future__ import annotations

import math
from typing import Sequence

import numpy as np


def quaternion_from_matrix(R: np.ndarray) -> np.ndarray:
    """Unit quaternion (x, y, z, w) of a 3x3 rotation matrix (Shepperd's method)."""
    R = np.asarray(R, float)
    t = float(np.trace(R))
    if t > 0:
        s = 2.0 * math.sqrt(t + 1.0)
        q = [(R[2, 1] - R[1, 2]) / s, (R[0, 2] - R[2, 0]) / s, (R[1, 0] - R[0, 1]) / s, 0.25 * s]
    else:
        i = int(np.argmax(np.diag(R)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * math.sqrt(1.0 + R[i, i] - R[j, j] - R[k, k])
        q = [0.0, 0.0, 0.0, (R[k, j] - R[j, k]) / s]
        q[i] = 0.25 * s
        q[j] = (R[j, i] + R[i, j]) / s
        q[k] = (R[k, i] + R[i, k]) / s
    q = np.array(q)
    return q / np.linalg.norm(q)


def matrix_from_quaternion(q: Sequence[float]) -> np.ndarray:
    """3x3 rotation of a quaternion (x, y, z, w), normalized first. Raises ValueError when
    it is not finite or has no length."""
    q = np.asarray(q, float)
    n = float(np.linalg.norm(q))
    if not (np.isfinite(q).all() and n > 1e-9):
        raise ValueError("quaternion is not finite or has no length")
    x, y, z, w = q / n
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def pose_matrix(translation: Sequence[float], q: Sequence[float]) -> np.ndarray:
    """4x4 pose of a translation (x, y, z) and a quaternion (x, y, z, w). Raises ValueError
    when either is not finite or the quaternion has no length."""
    p = np.asarray(translation, float)
    if not np.isfinite(p).all():
        raise ValueError("translation is not finite")
    T = np.eye(4)
    T[:3, :3] = matrix_from_quaternion(q)
    T[:3, 3] = p
    return T


def yaw_from_quaternion(q: Sequence[float]) -> float:
    """Rotation about z [rad] of a quaternion (x, y, z, w)."""
    x, y, z, w = (float(v) for v in q)
    return math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


def quaternion_from_yaw(yaw: float) -> np.ndarray:
    """Quaternion (x, y, z, w) of a rotation by ``yaw`` [rad] about z."""
    return np.array([0.0, 0.0, math.sin(0.5 * yaw), math.cos(0.5 * yaw)])


def yaw_matrix(yaw: float) -> np.ndarray:
    """3x3 rotation by ``yaw`` [rad] about z."""
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def arc_step(x: float, y: float, yaw: float, v: float, omega: float, dt: float) -> tuple:
    """(x, y, yaw) after moving for ``dt`` at constant forward speed ``v`` and turn rate
    ``omega`` (the exact arc; straight, with no turn, for |omega| <= 1e-9). The yaw is not
    wrapped."""
    if abs(omega) > 1e-9:
        yaw2 = yaw + omega * dt
        return (x + v / omega * (math.sin(yaw2) - math.sin(yaw)),
                y - v / omega * (math.cos(yaw2) - math.cos(yaw)), yaw2)
    return x + v * dt * math.cos(yaw), y + v * dt * math.sin(yaw), yaw


def planar_matrix(pose: Sequence[float]) -> np.ndarray:
    """4x4 transform of a planar pose (x [m], y [m], yaw [rad])."""
    x, y, yaw = (float(v) for v in pose)
    T = np.eye(4)
    T[:3, :3] = yaw_matrix(yaw)
    T[:3, 3] = (x, y, 0.0)
    return T


def planar_pose(T: np.ndarray) -> tuple:
    """(x, y, yaw) of a 4x4 transform (its rotation about z; roll and pitch ignored)."""
    return (float(T[0, 3]), float(T[1, 3]), math.atan2(float(T[1, 0]), float(T[0, 0])))
