"""Headings from a building's wall directions."""

import math

import numpy as np

from placard_discovery.localization.manhattan import ManhattanHeading, ManhattanParams, wall_direction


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


def test_a_keyframe_heading_from_its_walls_near_its_estimate_only():
    building = math.radians(7.0)             # the building's walls in map
    m = ManhattanHeading(ManhattanParams(init_keyframes=3))
    for yaw in (0.0, 0.5, 1.0):              # the first keyframes: learning, no heading
        assert m.heading(_wall_covs(building - yaw), yaw) is None
    assert abs(math.degrees(m.direction) - 7.0) < 0.3
    true_yaw = 2.0
    seen = _wall_covs(building - true_yaw)   # the walls as a keyframe at true_yaw sees them
    got = m.heading(seen, true_yaw + math.radians(3.0))   # the estimate 3 deg off
    assert abs(math.degrees(got - true_yaw)) < 0.3
    assert m.heading(seen, true_yaw + math.radians(10.0)) is None          # beyond the window
    assert m.heading(_wall_covs(0.0, n=0, clutter=600), true_yaw) is None  # walls that do not agree
