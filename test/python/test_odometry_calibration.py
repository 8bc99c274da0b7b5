"""The online calibration of the odometry's scale errors from registrations."""

import math

import numpy as np

from placard_discovery.geometry import planar_matrix, planar_pose
from placard_discovery.localization.odometry_calibration import CalibrationParams, OdometryCalibration


def _arc(d, th):
    """A step driven as an arc: distance d along it, turn th."""
    return planar_matrix((d * math.cos(th / 2), d * math.sin(th / 2), th))


def _steps(rng, n, rot_scale, dist_scale):
    """(odometry step, true step) pairs: turns in place and arcs, straight drives."""
    out = []
    for i in range(n):
        if i % 2:
            d, th = rng.uniform(0.0, 0.05), rng.choice([-1, 1]) * rng.uniform(0.15, 0.4)
        else:
            d, th = rng.uniform(0.2, 0.4), rng.uniform(-0.03, 0.03)
        out.append((_arc(d * dist_scale, th * rot_scale), _arc(d, th)))
    return out


def test_scales_come_from_the_registrations_and_ignore_outliers_and_corridors():
    rng = np.random.default_rng(0)
    cal = OdometryCalibration()
    pinned = np.diag([1e4, 1e4, 1e5])
    corridor = np.diag([10.0, 1e4, 1e5])      # the clouds do not pin the length of travel
    for i, (T_odo, T_true) in enumerate(_steps(rng, 240, 1.04, 0.985)):
        x, y, th = planar_pose(T_true)
        reg = planar_matrix((x + rng.normal(0, 0.005), y + rng.normal(0, 0.005), th + rng.normal(0, 0.002)))
        if i % 10 == 3:                        # a wrong registration now and then
            reg = reg @ planar_matrix((0.2, -0.1, 0.05))
        info = pinned
        if i % 4 == 2:                         # a corridor: the registration keeps the odometry's length
            xo, yo, _ = planar_pose(T_odo)
            reg, info = planar_matrix((xo, yo, th)), corridor
        cal.observe(T_odo, reg, info)
    assert abs(cal.rotation_scale - 1.04) < 0.003, cal.rotation_scale
    assert abs(cal.distance_scale - 0.985) < 0.004, cal.distance_scale
    # the corrected step is the true one
    T_odo, T_true = _arc(0.3 * 0.985, 0.25 * 1.04), _arc(0.3, 0.25)
    err = planar_pose(np.linalg.inv(T_true) @ cal.correct(T_odo))
    assert math.hypot(err[0], err[1]) < 0.002 and abs(err[2]) < 0.002, err


def test_nothing_is_corrected_before_enough_steps_told_and_never_beyond_the_bound():
    cal = OdometryCalibration(CalibrationParams(min_samples=5, max_scale_error=0.1))
    T = _arc(0.0, 0.3)
    for _ in range(4):
        cal.observe(T, _arc(0.0, 0.3 / 1.08), np.eye(3))
    assert cal.rotation_scale == 1.0 and np.allclose(cal.correct(T), T)
    cal.observe(T, _arc(0.0, 0.3 / 1.08), np.eye(3))
    assert abs(cal.rotation_scale - 1.08) < 1e-9
    for _ in range(20):                        # 15 % off: clamped to the 10 % bound
        cal.observe(T, _arc(0.0, 0.3 / 1.15), np.eye(3))
    assert abs(cal.rotation_scale - 1.1) < 1e-9
    for _ in range(50):                        # 60 % off: not a scale error, dropped
        cal.observe(T, _arc(0.0, 0.3 / 1.6), np.eye(3))
    assert cal.samples[0] == 25
