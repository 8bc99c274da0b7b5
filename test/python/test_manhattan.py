"""Headings from a building's wall directions."""

import math

import numpy as np
import pytest

from placard_discovery.localization.manhattan import ManhattanParams, relative_heading, wall_direction
from placard_discovery.world import load_world


@pytest.fixture(scope="module")
def world():
    return load_world("office_small")


def _wall_covs(direction, n=400, clutter=0, rng=None):
    """Covariances of flat vertical wall patches whose normals lie at ``direction`` + k 90 deg
    (in the cloud's frame), and ``clutter`` patches at random directions."""
    rng = rng or np.random.default_rng(0)
    covs = []
    for i in range(n + clutter):
        a = direction + (i % 4) * 0.5 * math.pi if i < n else rng.uniform(-math.pi, math.pi)
        a += rng.normal(0, math.radians(1.0)) if i < n else 0.0
        nrm = np.array([math.cos(a), math.sin(a), 0.0])
        t1 = np.array([-nrm[1], nrm[0], 0.0])
        t2 = np.array([0.0, 0.0, 1.0])
        covs.append(1e-6 * np.outer(nrm, nrm) + 1e-3 * np.outer(t1, t1) + 1e-3 * np.outer(t2, t2))
    return np.array(covs)


def test_the_walls_give_their_direction_modulo_90_deg_and_clutter_none():
    p = ManhattanParams()
    for deg in (-30.0, 0.0, 12.0, 44.0):
        got = wall_direction(_wall_covs(math.radians(deg)), p)
        assert abs(math.degrees(got) - deg) < 0.3, (deg, got)
    assert abs(math.degrees(wall_direction(_wall_covs(math.radians(100.0)), p)) - 10.0) < 0.3
    assert wall_direction(_wall_covs(0.0, n=0, clutter=600), p) is None      # a round hall, clutter
    assert wall_direction(_wall_covs(0.0, n=50), p) is None                  # too few walls


def test_a_keyframe_heading_relative_to_the_walls_is_the_candidate_nearest_the_estimate():
    walls = math.radians(7.0)                # the building's walls in map
    true_yaw = 2.0
    phi = wall_direction(_wall_covs(walls - true_yaw), ManhattanParams())   # as the keyframe sees them
    for off in (-40.0, -3.0, 0.0, 3.0, 40.0):   # the estimate this far off: the nearest candidate
        rel = relative_heading(phi, true_yaw + math.radians(off), walls)
        want = true_yaw - walls + round(math.radians(off) / (0.5 * math.pi)) * 0.5 * math.pi
        assert abs(rel - want) < math.radians(0.3), (off, rel, want)


def test_slam_keeps_the_wall_direction_as_a_graph_variable(world):
    """A turn in place with 5 % rotation error: the walls' heading factors go in, the
    building's direction is estimated (office_small's walls run along the map's axes), and
    the heading ends nearer the truth than without them or no worse."""
    from placard_discovery.localization.slam import Slam, SlamParams
    from placard_discovery.sim import Simulator
    from placard_discovery.sim.wheel_odometry import OdometryNoise
    errs = {}
    for on in (True, False):
        s = Simulator(world, seed=0, odometry_noise=OdometryNoise(rotation_scale=0.05))
        try:
            x0, y0, _ = s.pose
            s.set_pose(x0, y0, 0.0)
            slam = Slam(s.T_base_optical(), SlamParams(manhattan=on))
            for k in range(160):
                s.step(0.1, 0.0, 0.5)
                slam.update(s.time, s.T_odom_base(), s.render() if k % 2 == 0 else None)
            d = slam.pose[2] - s.pose[2]
            errs[on] = abs(math.degrees(math.atan2(math.sin(d), math.cos(d))))
            if on:
                assert slam.stats["manhattan_priors"] >= 10, slam.stats
                w = math.degrees(slam.walls) % 90.0
                assert min(w, 90.0 - w) < 1.5, w
            else:
                assert slam.walls is None and slam.stats["manhattan_priors"] == 0
        finally:
            s.close()
    assert errs[True] < 1.5 and errs[True] <= errs[False] + 0.2, errs
