"""The correlative scan match: a pose from beyond VGICP's basin, found exhaustively; an
ambiguous corridor and too few points refused."""

import math

import numpy as np
import pytest

from placard_discovery.localization.correlative_scan_match import CorrelativeParams, floor_points, match

RNG = np.random.default_rng(3)


def walls(segments, step=0.03, noise=0.01):
    out = []
    for x0, y0, x1, y1 in segments:
        t = np.linspace(0.0, 1.0, int(math.hypot(x1 - x0, y1 - y0) / step) + 1)
        out.append(np.stack([x0 + t * (x1 - x0), y0 + t * (y1 - y0)], axis=1))
    pts = np.vstack(out)
    return pts + RNG.normal(0.0, noise, pts.shape)


def seen_from(points, pose, keep=0.7):
    """The points in the frame of a sensor at ``pose`` (a random share of them)."""
    x, y, yaw = pose
    c, s = math.cos(yaw), math.sin(yaw)
    local = (points - [x, y]) @ np.array([[c, -s], [s, c]])
    return local[RNG.random(len(local)) < keep]


ROOM = walls([(0, 0, 6, 0), (6, 0, 6, 4), (6, 4, 0, 4), (0, 4, 0, 0), (2, 0, 2, 1.5), (4, 4, 4, 2.8)])


@pytest.mark.parametrize("true", [(0.6, -0.4, 0.05), (-0.85, 0.3, -0.07), (0.0, 0.0, 0.0)])
def test_finds_the_pose_from_a_guess_farther_than_vgicp_pairs(true):
    source = seen_from(ROOM, true)
    m, why = match(ROOM, source, (0.0, 0.0, 0.0))
    assert m is not None, why
    assert math.hypot(m.pose[0] - true[0], m.pose[1] - true[1]) <= 0.05
    assert abs(m.pose[2] - true[2]) <= 0.011
    assert m.score > 0.9 and m.ambiguity < 0.8
    if true != (0.0, 0.0, 0.0):
        assert m.guess_score < 0.5 * m.score


def test_a_pose_outside_the_window_is_not_found_there():
    """Searched only within search_m: a source 1.6 m off is matched nowhere near it."""
    m, why = match(ROOM, seen_from(ROOM, (1.6, 0.0, 0.0)), (0.0, 0.0, 0.0))
    assert m is None or abs(m.pose[0] - 1.6) > 0.3


def test_a_featureless_corridor_is_ambiguous_and_refused():
    corridor = walls([(0, 0, 20, 0), (0, 2, 20, 2)])
    m, why = match(corridor, seen_from(corridor, (0.5, 0.0, 0.0)), (0.0, 0.0, 0.0))
    assert m is None and why.startswith("ambiguous")


def test_too_few_points_refused():
    m, why = match(ROOM[:50], seen_from(ROOM, (0.1, 0.0, 0.0)), (0.0, 0.0, 0.0))
    assert m is None and why == "too few points"


def test_floor_points_keep_the_wall_band():
    pts = np.array([[1.0, 2.0, 0.02], [1.0, 2.0, 1.0], [3.0, 4.0, 2.5], [5.0, 6.0, 0.5]])
    assert floor_points(pts, CorrelativeParams()).tolist() == [[1.0, 2.0], [5.0, 6.0]]
