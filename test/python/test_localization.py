"""Wheel odometry in the simulator, the localizers, and a trial that runs on the odometry's
pose instead of the simulator's truth."""

import math

import numpy as np
import pytest

from placard_discovery.evaluation.trial_record import trajectory_error
from placard_discovery.geometry import planar_matrix, planar_pose
from placard_discovery.localization import LOCALIZATIONS, make_localizer
from placard_discovery.sim import Simulator
from placard_discovery.sim.wheel_odometry import RANGES, OdometryNoise, WheelOdometry
from placard_discovery.world import load_world


@pytest.fixture(scope="module")
def world():
    return load_world("office_small")


def _drive(sim, commands):
    for v, w, n in commands:
        for _ in range(n):
            sim.step(0.1, v, w)


def test_perfect_odometry_follows_the_true_pose_until_a_wall_stops_the_base(world):
    s = Simulator(world, seed=0)
    try:
        x0, y0, _ = s.pose
        s.set_pose(x0, y0, 0.0)
        _drive(s, [(0.3, 0.4, 20), (0.4, -0.2, 15), (0.0, 0.8, 10)])
        assert s.odom_pose == pytest.approx(s.pose, abs=1e-9)
        # against the corridor wall the base stops; its wheels go on turning
        s.set_pose(x0, y0, math.pi / 2)
        moved = [s.step(0.1, 0.5, 0.0) for _ in range(60)]
        assert not all(moved)
        stalled = s.odom_pose[1] - s.pose[1]
        assert stalled > 0.05, "the odometry should count the wheels' turning against the wall"
        assert s.odom_pose[0] == pytest.approx(s.pose[0], abs=1e-9)
    finally:
        s.close()


def test_scale_errors_scale_distance_and_rotation():
    odo = WheelOdometry(OdometryNoise(distance_scale=0.02, rotation_scale=-0.04), (0.0, 0.0, 0.0))
    for _ in range(100):
        odo.integrate(0.1, 0.0)          # 10 m straight
    assert odo.pose == pytest.approx((10.2, 0.0, 0.0))
    for _ in range(50):
        odo.integrate(0.0, math.pi / 50)  # a half turn in place
    assert odo.pose[2] == pytest.approx(0.96 * math.pi)
    # a quarter arc of radius 1 m: chord along the true arc's, shorter by the scale
    odo = WheelOdometry(OdometryNoise(), (0.0, 0.0, 0.0))
    for _ in range(10):
        odo.integrate(math.pi / 20, math.pi / 20)
    assert odo.pose == pytest.approx((1.0, 1.0, math.pi / 2), abs=1e-9)


def test_the_heading_random_walk_grows_with_the_motion_and_not_standing_still():
    noise = OdometryNoise(heading_noise=0.004)
    finals = []
    for seed in range(200):
        odo = WheelOdometry(noise, (0.0, 0.0, 0.0), seed=seed)
        for _ in range(10):
            odo.integrate(0.0, 0.0)       # standing still: nothing
        assert odo.pose == (0.0, 0.0, 0.0)
        for _ in range(250):
            odo.integrate(0.1, 0.0)       # 25 m
        finals.append(odo.pose[2])
    # the heading error of a random walk over 25 m: std 0.004 sqrt(25) = 0.02 rad
    assert np.std(finals) == pytest.approx(0.02, rel=0.2)
    assert abs(np.mean(finals)) < 0.006


def test_slips_jump_the_heading_and_lose_distance():
    odo = WheelOdometry(OdometryNoise(slip_rate=1.0, slip_heading_std=0.05), (0.0, 0.0, 0.0), seed=3)
    for _ in range(200):
        odo.integrate(0.05, 0.0)          # 10 m: about 10 slips
    assert 3 <= odo.n_slips <= 20
    assert odo.distance_m < 10.0


def test_noise_per_seed_lies_in_its_ranges_and_repeats():
    a, b = OdometryNoise.sample(4), OdometryNoise.sample(4)
    assert a == b and a != OdometryNoise.sample(5)
    for seed in range(20):
        n = OdometryNoise.sample(seed)
        for k, (lo, hi) in RANGES.items():
            assert lo <= abs(getattr(n, k)) <= hi, (seed, k)
    assert OdometryNoise.named("ideal", 3).ideal and not OdometryNoise.named("realistic", 3).ideal
    with pytest.raises(ValueError, match="odometry"):
        OdometryNoise.named("perfect", 0)
    with pytest.raises(ValueError, match="heading_noise"):
        OdometryNoise(heading_noise=-1.0)
    with pytest.raises(ValueError, match="finite"):
        OdometryNoise(distance_scale=float("nan"))


def test_the_localizers_give_map_to_odom_and_the_pose():
    truth = [(2.0, 1.0, 0.5)]
    gt = make_localizer("ground_truth", lambda: truth[0])
    T_odom_base = planar_matrix((1.8, 1.1, 0.45))
    gt.update(3.0, T_odom_base)
    assert gt.pose == pytest.approx(truth[0])
    assert planar_pose(gt.T_map_odom @ T_odom_base) == pytest.approx(truth[0])
    odo = make_localizer("odometry")
    odo.update(3.0, T_odom_base)
    assert odo.pose == pytest.approx((1.8, 1.1, 0.45)) and np.allclose(odo.T_map_odom, np.eye(4))
    assert set(LOCALIZATIONS) == {"ground_truth", "odometry", "slam"}
    with pytest.raises(ValueError, match="localization"):
        make_localizer("amcl")
    with pytest.raises(ValueError, match="true pose"):
        make_localizer("ground_truth")


def test_trajectory_error_is_the_rmse_of_the_position_without_alignment():
    rows = [(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0), (1.0, 1.0, 0.0, 0.0, 1.0, 0.3, 0.1),
            (2.0, 2.0, 0.0, 0.0, 2.0, 0.4, -0.1)]
    e = trajectory_error(rows)
    assert e["ate_rmse_m"] == pytest.approx(math.sqrt((0.09 + 0.16) / 3), abs=1e-4)
    assert e["ate_max_m"] == pytest.approx(0.4) and e["ate_final_m"] == pytest.approx(0.4)
    assert e["heading_rmse_deg"] == pytest.approx(math.degrees(math.sqrt(0.02 / 3)), abs=1e-3)
    assert trajectory_error([(0.0, 1.0, 2.0, 0.0)]) == {}


def test_a_trial_on_odometry_maps_and_drives_on_the_estimate(tmp_path):
    from placard_discovery.discovery.runner import RunConfig, Trial
    cfg = RunConfig(world="office_small", strategy="fe", seed=0, time_limit_s=25.0, progress=False,
                    localization="odometry", out_dir=str(tmp_path))
    trial = Trial(cfg)
    frames = []
    render = trial._render
    trial.port.render = trial._render = lambda: frames.append(render()) or frames[-1]
    m = trial.run()
    assert m["localization"] == "odometry" and m["odometry"]["rotation_scale"] != 0
    assert m["ate_rmse_m"] > 0.005, "realistic odometry drifts"
    # each frame the stack used sits at the robot's estimate; the true pose is kept beside it
    f = frames[-1]
    assert not np.allclose(f.T_map_camera, f.T_map_camera_true, atol=1e-3)
    est = trial.robot.T_map_base() @ trial.sim.T_base_optical()
    assert np.allclose(f.T_map_camera, est, atol=0.05)
    header = (tmp_path / "trajectory.csv").read_text().splitlines()[0]
    assert header == "t,x,y,yaw,x_est,y_est,yaw_est"
    # evo, the field's trajectory evaluation, gives the same error on the run's file
    import subprocess
    from placard_discovery.evaluation.tum import evo_ape_command, export_tum
    true_tum, est_tum = export_tum(str(tmp_path), str(tmp_path / "trajectory"))
    out = subprocess.run(evo_ape_command(true_tum, est_tum), capture_output=True, text=True, check=True).stdout
    stats = dict(line.split() for line in out.splitlines() if line.strip().split()[:1] in (["rmse"], ["max"]))
    rows = [[float(v) for v in line.split(",")] for line in (tmp_path / "trajectory.csv").read_text().splitlines()[1:]]
    ours = trajectory_error(rows)
    assert float(stats["rmse"]) == pytest.approx(ours["ate_rmse_m"], abs=2e-4)
    assert float(stats["max"]) == pytest.approx(ours["ate_max_m"], abs=2e-4)


def test_slam_takes_the_heading_error_out_of_a_turn_in_place(world):
    """A full turn in place with a rotation scale error of 5 %: the odometry ends 18 deg
    off; the keyframes' registration (and the loop back to the first view) bring the SLAM's
    heading within a third of that."""
    from placard_discovery.localization.slam import Slam
    s = Simulator(world, seed=0, odometry_noise=OdometryNoise(rotation_scale=0.05))
    try:
        x0, y0, _ = s.pose
        s.set_pose(x0, y0, 0.0)
        slam = Slam(s.T_base_optical())
        for k in range(160):               # 0.5 rad/s for 16 s: 8 rad, one turn and a quarter
            s.step(0.1, 0.0, 0.5)
            frame = s.render() if k % 2 == 0 else None
            slam.update(s.time, s.T_odom_base(), frame)
        def heading_error(pose):
            return abs(math.atan2(math.sin(pose[2] - s.pose[2]), math.cos(pose[2] - s.pose[2])))
        odo = heading_error(s.odom_pose)
        assert odo > math.radians(15)
        assert heading_error(slam.pose) < odo / 3, (math.degrees(heading_error(slam.pose)), slam.stats)
        assert slam.stats["keyframes"] >= 20 and slam.stats["loops_accepted"] >= 1
    finally:
        s.close()


@pytest.mark.parametrize("calibrate", [True, False])
def test_slam_learns_the_rotation_scale_and_keeps_it_through_a_blind_turn(world, calibrate):
    """A turn and a quarter in place with a 5 % rotation scale error, seen by the camera,
    then a full turn with the camera blind (no depth: nothing to register). The seen turn's
    registrations calibrate the odometry, so the blind turn costs the SLAM under 2 deg;
    without the calibration it costs the odometry's 18 deg."""
    from placard_discovery.localization.slam import Slam, SlamParams
    s = Simulator(world, seed=0, odometry_noise=OdometryNoise(rotation_scale=0.05))
    try:
        x0, y0, _ = s.pose
        s.set_pose(x0, y0, 0.0)
        slam = Slam(s.T_base_optical(), SlamParams(calibrate_odometry=calibrate))
        for k in range(160):               # 0.5 rad/s for 16 s: seen
            s.step(0.1, 0.0, 0.5)
            slam.update(s.time, s.T_odom_base(), s.render() if k % 2 == 0 else None)
        before = slam.pose[2] - s.pose[2]
        for k in range(126):               # one more turn, blind
            s.step(0.1, 0.0, 0.5)
            slam.update(s.time, s.T_odom_base(), None)
        after = slam.pose[2] - s.pose[2]
        cost = abs(math.degrees(math.atan2(math.sin(after - before), math.cos(after - before))))
        if calibrate:
            assert abs(slam.calibration.rotation_scale - 1.05) < 0.01, slam.calibration.rotation_scale
            assert cost < 2.0, cost
        else:
            assert cost > 15.0, cost
    finally:
        s.close()


def test_a_placard_read_again_closes_a_loop_the_clouds_confirm(world):
    """A turn and a quarter in place with 5 % rotation error, a landmark (a point on the
    room's wall, as a placard's reading would give it) seen at the start and again at the
    end: the two sightings' guess is registered and the loop closed; the same name seen 2 m
    from where it was (another door of the same lab) is not believed."""
    from placard_discovery.localization.slam import Slam
    s = Simulator(world, seed=0, odometry_noise=OdometryNoise(rotation_scale=0.05))
    try:
        x0, y0, _ = s.pose
        s.set_pose(x0, y0, 0.0)
        slam = Slam(s.T_base_optical())
        p_true = np.array([x0 + 2.0, y0 + 0.3, 1.5, 1.0])     # ahead at the start
        n_true = np.array([-1.0, 0.0, 0.0])

        def sighting(shift=0.0):
            """The landmark as the estimate places it (the true view, at the estimate)."""
            T = slam.T_map_base() @ np.linalg.inv(planar_matrix(s.pose))
            p = T @ (p_true + np.array([0.0, shift, 0.0, 0.0]))
            return p[:3], T[:3, :3] @ n_true

        for k in range(12):
            s.step(0.1, 0.0, 0.5 if k >= 2 else 0.0)
            slam.update(s.time, s.T_odom_base(), s.render() if k % 2 == 0 else None)
        p, n = sighting()
        assert slam.landmark("2.404", p, n, slam.anchor()) is None, "seen once"
        for k in range(150):
            s.step(0.1, 0.0, 0.5 if k < 135 else 0.0)
            slam.update(s.time, s.T_odom_base(), s.render() if k % 2 == 0 else None)
        p, n = sighting(shift=2.0)
        said = slam.landmark("2.404", p, n, slam.anchor())
        assert slam.stats["landmark_loops_accepted"] == 0 and "2.404" in said, said
        p, n = sighting()
        said = slam.landmark("2.404", p, n, slam.anchor())
        assert slam.stats["landmark_loops_accepted"] == 1 and "loop closed" in said, (said, slam.stats)
        assert slam.stats["landmark_loops_tried"] == 2
    finally:
        s.close()


def _hall(tmp_path, size_m=15.0):
    """A world of one empty hall (walls ``size_m`` apart), the start in its middle."""
    import cv2
    n = int(round(size_m / 0.05))
    img = np.full((n, n), 255, np.uint8)
    img[:6] = img[-6:] = 0
    img[:, :6] = img[:, -6:] = 0
    cv2.imwrite(str(tmp_path / "hall.walls.png"), img)
    (tmp_path / "hall.yaml").write_text(
        "format: placard_discovery_world\nversion: 1\nname: hall\nrole: development\n"
        "walls:\n  image: hall.walls.png\n  resolution: 0.05\n  origin: [0.0, 0.0, 0.0]\n"
        "  negate: 0\n  occupied_thresh: 0.65\n  free_thresh: 0.196\n  unknown: wall\n"
        f"  height: 2.5\nstart: [{size_m / 2}, {size_m / 2}, 0.0]\ndoors: []\n")
    return load_world(str(tmp_path / "hall.yaml"))


def test_floor_and_ceiling_alone_are_not_registered(tmp_path):
    """A turn in place in the middle of a hall whose walls are beyond the camera's range:
    with only the floor and the ceiling in view nothing can tell the turn, and the SLAM
    follows the odometry. Registered, the floor and the ceiling (whose disparity steps move
    with the camera) pull the estimate toward no motion."""
    from placard_discovery.localization.slam import Slam, SlamParams
    world = _hall(tmp_path)
    off = {}
    for name, params in (("band", SlamParams()),
                         ("everything", SlamParams(min_height_m=-math.inf, max_height_m=math.inf))):
        s = Simulator(world, seed=0)
        try:
            slam = Slam(s.T_base_optical(), params)
            for k in range(130):                 # 0.5 rad/s for 13 s
                s.step(0.1, 0.0, 0.5)
                slam.update(s.time, s.T_odom_base(), s.render() if k % 2 == 0 else None)
            d = slam.pose[2] - s.odom_pose[2]
            off[name] = abs(math.degrees(math.atan2(math.sin(d), math.cos(d))))
        finally:
            s.close()
    assert off["band"] < 0.01, off
    assert off["everything"] > 0.2, off


@pytest.mark.parametrize("tolerance", [0.002, 0.0])
def test_a_blind_turn_before_the_calibration_is_mended_once_it_has_warmed_up(world, tolerance):
    """One frame, a full turn in place with the camera blind and a 5 % rotation scale error
    (18 deg: its one odometry step goes in uncalibrated), then a turn and a quarter seen,
    which calibrates the odometry: the blind step is put in again with the learned scale
    (``recalibrate_tolerance``) and the heading is mended; without, it keeps the 18 deg.
    (No loop closures, so that nothing else could mend it.)"""
    from placard_discovery.localization.slam import Slam, SlamParams
    s = Simulator(world, seed=0, odometry_noise=OdometryNoise(rotation_scale=0.05))
    try:
        x0, y0, _ = s.pose
        s.set_pose(x0, y0, 0.0)
        slam = Slam(s.T_base_optical(), SlamParams(recalibrate_tolerance=tolerance, loop_min_gap=10 ** 6))
        slam.update(s.time, s.T_odom_base(), s.render())
        for k in range(126):               # 0.5 rad/s for 12.6 s: a full turn, blind
            s.step(0.1, 0.0, 0.5)
            slam.update(s.time, s.T_odom_base(), None)
        for k in range(160):               # a turn and a quarter, seen
            s.step(0.1, 0.0, 0.5)
            slam.update(s.time, s.T_odom_base(), s.render() if k % 2 == 0 else None)
        d = slam.pose[2] - s.pose[2]
        error = abs(math.degrees(math.atan2(math.sin(d), math.cos(d))))
        if tolerance > 0:
            assert slam.stats["odometry_factors_recalibrated"] >= 1
            assert error < 2.0, (error, slam.stats)
        else:
            assert slam.stats["odometry_factors_recalibrated"] == 0
            assert error > 15.0, (error, slam.stats)
    finally:
        s.close()


def test_the_source_depth_cut_registers_only_the_nearer_readings(world):
    """``source_depth_cut``: a keyframe that drove forward is registered with its readings
    nearer than the depth cut by that distance and a map voxel (so its far edge lies inside
    the older keyframes' view); the whole cloud stays the keyframe's, for the map."""
    from placard_discovery.localization.slam import Slam, SlamParams
    s = Simulator(world, seed=0)
    try:
        slam = Slam(s.T_base_optical(), SlamParams(source_depth_cut=True))
        frame = s.render()
        cloud, n, source = slam._cloud(frame, 1.0)
        T_camera_base = np.linalg.inv(s.T_base_optical())

        def depths(c):
            pts = np.asarray(c.points())[:, :3]
            return pts @ T_camera_base[2, :3] + T_camera_base[2, 3]      # along the optical axis

        p = slam.params
        assert source is not None and 0 < source.size() < n
        assert depths(source).max() <= p.max_depth_m - 1.0 + p.voxel_m
        assert depths(cloud).max() > p.max_depth_m - 1.0 + p.voxel_m
        slam.update(s.time, s.T_odom_base(), frame)
        for k in range(10):                 # forward: one keyframe, cut by its travel + a voxel
            s.step(0.1, 0.5, 0.0)
            slam.update(s.time, s.T_odom_base(), s.render() if k == 9 else None)
        kf = slam.keyframes[-1]
        assert len(slam.keyframes) == 2 and kf.source is not None and kf.registered is kf.source
        ahead = (np.linalg.inv(slam.keyframes[0].odom) @ kf.odom)[0, 3]
        assert ahead > 0.3
        assert depths(kf.source).max() <= p.max_depth_m - ahead - p.local_voxel_m + p.voxel_m
        assert Slam(s.T_base_optical())._cloud(frame, 0.0)[2] is None   # no cut: the cloud itself
    finally:
        s.close()
