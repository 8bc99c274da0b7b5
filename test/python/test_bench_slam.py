"""bench slam: a recorded drive replays to the same figures, and --param reaches the arm."""

import argparse

import pytest

from placard_discovery.benchmark import available, _load


def _args(tmp_path, **kw):
    a = dict(world="office_small", seconds=20.0, strategy="fe", seed=0, frames=str(tmp_path / "drive.npz"),
             arms="odometry,slam", param=[])
    a.update(kw)
    return argparse.Namespace(**a)


def test_a_recorded_drive_replays_to_the_same_figures(tmp_path):
    bench = _load(available()["slam"])
    live = bench.run(_args(tmp_path))
    assert (tmp_path / "drive.npz").exists() and live["frames"] >= 50
    again = bench.run(_args(tmp_path))
    for arm in ("odometry", "slam"):
        assert again[arm]["ate_rmse_m"] == live[arm]["ate_rmse_m"], arm
        assert again[arm].get("keyframes") == live[arm].get("keyframes")
    assert again["distance_m"] == live["distance_m"] and again["odometry_noise"] == live["odometry_noise"]
    # a SlamParams field for the slam arm, on the same frames
    sparse = bench.run(_args(tmp_path, param=["keyframe_distance_m=1.0", "keyframe_angle_rad=1.0"]))
    assert sparse["slam_params"] == {"keyframe_distance_m": 1.0, "keyframe_angle_rad": 1.0}
    assert sparse["slam"]["keyframes"] < live["slam"]["keyframes"]
    with pytest.raises(SystemExit, match="no such SlamParams field"):
        bench.run(_args(tmp_path, param=["nope=1"]))
