"""placard_discovery.geometry: the one copy of quaternions, poses and yaw."""

import math

import numpy as np
import pytest

from placard_discovery import geometry


def random_rotations(n, seed=0):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        q = rng.normal(size=4)
        yield geometry.matrix_from_quaternion(q), q / np.linalg.norm(q)


def test_quaternion_and_matrix_round_trip_in_every_branch():
    cases = list(random_rotations(200))
    # Shepperd's branches: trace > 0 and each diagonal element largest (180 deg turns)
    cases += [(np.diag(d), None) for d in ([1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0])]
    for R, q in cases:
        assert np.allclose(R @ R.T, np.eye(3)) and np.linalg.det(R) == pytest.approx(1.0)
        p = geometry.quaternion_from_matrix(R)
        assert np.linalg.norm(p) == pytest.approx(1.0)
        assert np.allclose(geometry.matrix_from_quaternion(p), R, atol=1e-9)
        if q is not None:
            assert np.allclose(p, q, atol=1e-9) or np.allclose(p, -q, atol=1e-9)


def test_ros_order_and_known_values():
    # 90 deg about z: (x, y, z, w) = (0, 0, sin 45, cos 45)
    Rz = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    assert geometry.quaternion_from_matrix(Rz) == pytest.approx([0, 0, math.sqrt(0.5), math.sqrt(0.5)])
    for yaw in (-3.0, -1.0, 0.0, 0.5, 2.5):
        q = geometry.quaternion_from_yaw(yaw)
        assert geometry.yaw_from_quaternion(q) == pytest.approx(yaw)
        assert np.allclose(geometry.matrix_from_quaternion(q), geometry.yaw_matrix(yaw))
    T = geometry.pose_matrix((1.0, 2.0, 3.0), geometry.quaternion_from_yaw(0.5))
    assert np.allclose(T[:3, 3], (1, 2, 3)) and np.allclose(T[:3, :3], geometry.yaw_matrix(0.5))


def test_bad_quaternion_or_translation():
    with pytest.raises(ValueError):
        geometry.matrix_from_quaternion((0.0, 0.0, 0.0, 0.0))
    with pytest.raises(ValueError):
        geometry.matrix_from_quaternion((math.nan, 0.0, 0.0, 1.0))
    with pytest.raises(ValueError):
        geometry.pose_matrix((math.inf, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0))
