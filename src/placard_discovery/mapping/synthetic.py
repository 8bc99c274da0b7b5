"""Synthetic depth frames for tests: a closed box room rendered by ray casting, and the
pose of a horizontal optical frame (z forward, x right, y down) looking along a yaw."""

from __future__ import annotations

import numpy as np


def kinect_K(width: int = 640, height: int = 480, hfov_deg: float = 58.0) -> np.ndarray:
    """3x3 intrinsics of a pinhole camera with square pixels, centres at integers."""
    f = (width / 2.0) / np.tan(np.radians(hfov_deg) / 2.0)
    return np.array([[f, 0.0, (width - 1) / 2.0], [0.0, f, (height - 1) / 2.0], [0.0, 0.0, 1.0]])


def camera_pose(x: float, y: float, z: float, yaw: float) -> np.ndarray:
    """4x4 T_map_camera of an optical frame at (x, y, z) [m] looking along yaw [rad]."""
    T = np.eye(4)
    T[:3, 2] = (np.cos(yaw), np.sin(yaw), 0.0)    # forward
    T[:3, 0] = (np.sin(yaw), -np.cos(yaw), 0.0)   # right
    T[:3, 1] = (0.0, 0.0, -1.0)                   # down
    T[:3, 3] = (x, y, z)
    return T


def box_room_depth(T_map_camera: np.ndarray, K: np.ndarray, width: int, height: int,
                   half_x: float, half_y: float, ceiling_z: float) -> np.ndarray:
    """(height, width) float32 depth [m] along the optical axis of the box room
    [-half_x, half_x] x [-half_y, half_y] x [0, ceiling_z] seen from T_map_camera."""
    u, v = np.meshgrid(np.arange(width), np.arange(height))
    rays = np.stack([(u - K[0, 2]) / K[0, 0], (v - K[1, 2]) / K[1, 1], np.ones(u.shape)], -1)
    d = rays @ T_map_camera[:3, :3].T
    o = T_map_camera[:3, 3]
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.stack([(np.where(d[..., 0] > 0, half_x, -half_x) - o[0]) / d[..., 0],
                      (np.where(d[..., 1] > 0, half_y, -half_y) - o[1]) / d[..., 1],
                      (np.where(d[..., 2] > 0, ceiling_z, 0.0) - o[2]) / d[..., 2]], -1)
    t[~(t > 0)] = np.inf
    return t.min(-1).astype(np.float32)   # the ray has unit optical z: t is the depth
