"""IFE's GetWaypoint: box depth -> cloud -> robust plane -> first free viewpoint."""

import math

import numpy as np
import pytest

from placard_discovery.discovery.viewpoint import (
    box_cloud, candidate_distances, fit_plane, get_waypoint)

W, H = 640, 480
K = np.array([[525.0, 0, 319.5], [0, 525.0, 239.5], [0, 0, 1]])


def camera_facing_wall(cam_xy, wall_x):
    """Camera at cam_xy, height 1.25 m, looking along +x at a wall x = wall_x."""
    T = np.eye(4)
    # optical frame: z forward (= map +x), x right (= map -y), y down (= map -z)
    T[:3, :3] = np.array([[0, 0, 1], [-1, 0, 0], [0, -1, 0]], dtype=float)
    T[:3, 3] = [cam_xy[0], cam_xy[1], 1.25]
    v, u = np.mgrid[0:H, 0:W]
    ray_x = (u - K[0, 2]) / K[0, 0]  # optical x per unit z
    depth = np.full((H, W), wall_x - cam_xy[0], dtype=np.float32)
    return T, depth, ray_x


def test_plane_of_a_wall_and_normal_towards_camera():
    T, depth, _ = camera_facing_wall((0.0, 0.0), 2.0)
    rng = np.random.default_rng(1)
    depth += rng.normal(0, 0.005, depth.shape).astype(np.float32)
    depth[200:220, 300:330] = np.nan          # invalid pixels are dropped
    depth[240:250, 300:340] = 0.9             # an outlier blob in front of the wall
    cloud = box_cloud(depth, (280, 180, 360, 280), K, T)
    assert cloud.shape[1] == 3 and len(cloud) > 1000
    plane = fit_plane(cloud, T[:3, 3])
    assert plane.normal == pytest.approx([-1, 0, 0], abs=0.02)
    assert plane.centre[0] == pytest.approx(2.0, abs=0.01)
    assert plane.inlier_ratio > 0.8


def test_first_free_distance_is_chosen():
    T, depth, _ = camera_facing_wall((0.0, 1.0), 3.0)
    # a low obstacle occupies x in [2.15, 2.65]: viewpoints 0.5-0.8 m from the wall are blocked
    is_free = lambda x, y: not (2.15 <= x <= 2.65)
    vp = get_waypoint(depth, (300, 200, 340, 260), K, T, is_free, min_dist_m=0.5, max_dist_m=1.5)
    assert vp is not None
    assert vp.dist_m == pytest.approx(0.9)
    assert vp.x == pytest.approx(3.0 - 0.9, abs=0.02) and vp.y == pytest.approx(1.0, abs=0.02)
    assert math.cos(vp.yaw) == pytest.approx(1.0, abs=1e-3)   # facing +x, the wall


def test_no_viewpoint_when_nothing_is_free_or_no_depth():
    T, depth, _ = camera_facing_wall((0.0, 0.0), 2.0)
    assert get_waypoint(depth, (300, 200, 340, 260), K, T, lambda x, y: False) is None
    depth[:] = np.nan
    assert get_waypoint(depth, (300, 200, 340, 260), K, T, lambda x, y: True) is None


def test_candidate_distances_follow_the_paper():
    d = candidate_distances(1.0, 2.0)
    assert d[0] == 1.0 and d[-1] == pytest.approx(2.0) and len(d) == 11


def test_turned_directions_when_nothing_is_free_along_the_normal():
    from placard_discovery.discovery.viewpoint import PlaneFit, choose_viewpoint
    # a placard on the wall x = 3 facing -x, 0.25 m from a side wall at y = -0.25:
    # cells with |y| < 0.35 are too near a wall for the robot
    plane = PlaneFit(centre=np.array([3.0, 0.0, 1.5]), normal=np.array([-1.0, 0.0, 0.0]),
                     inlier_ratio=1.0, n_points=100)
    is_free = lambda x, y: y >= 0.35 and x < 2.8
    assert choose_viewpoint(plane, is_free, 0.8, 1.6) is None            # the paper's rule
    vp = choose_viewpoint(plane, is_free, 0.8, 1.6, oblique_deg=(15.0, 30.0))
    assert vp is not None and vp.angle_deg == pytest.approx(-15.0)     # the smaller turn first
    assert vp.y >= 0.35 and math.hypot(vp.x - 3.0, vp.y) == pytest.approx(vp.dist_m)
    # it faces the placard's centre
    assert math.atan2(0.0 - vp.y, 3.0 - vp.x) == pytest.approx(vp.yaw)
    assert "deg off the normal" in vp.describe()
    # straight ahead still wins whenever it is free
    assert choose_viewpoint(plane, lambda x, y: True, 0.8, 1.6, (15.0, 30.0)).angle_deg == 0.0


class _Costmap:
    """A costmap as the strategies see it: 5 cm cells, origin (0, 0)."""

    def __init__(self, cells):
        self.cells, self.resolution, self.origin = cells, 0.05, (0.0, 0.0)


def test_mapped_wall_normal_replaces_a_fit_that_is_off_the_wall():
    from placard_discovery.discovery.viewpoint import (PlaneFit, choose_viewpoint, map_normal_planes,
                                                       map_wall_normal)
    cells = np.zeros((100, 100), np.int8)
    cells[:, 60] = 100                    # a wall x = 3.0 .. 3.05 along y, open to -x
    # the fitted plane is 70 degrees off the wall (a box that let in a door frame)
    off = math.radians(70)
    plane = PlaneFit(centre=np.array([3.0, 2.5, 1.5]), normal=np.array([-math.cos(off), -math.sin(off), 0.0]),
                     inlier_ratio=0.9, n_points=200)
    n = map_wall_normal(_Costmap(cells), plane.centre[:2], plane.normal[:2])
    assert n == pytest.approx([-1.0, 0.0], abs=1e-6)
    # nothing is free along the fitted normal (it runs along the wall into clutter) ...
    is_free = lambda x, y: x < 2.8 and abs(y - 2.5) < 0.3
    assert choose_viewpoint(plane, is_free, 0.8, 1.6, (15.0, 30.0)) is None
    # ... and along the map's normal the paper's first free distance is found; a fit this
    # far off (cosine 0.34) says little of the side, so the other side comes next
    mapped = map_normal_planes(plane, _Costmap(cells))
    assert [m.normal[0] for m in mapped] == pytest.approx([-1.0, 1.0], abs=1e-6)
    vp = choose_viewpoint(mapped[0], is_free, 0.8, 1.6, (15.0, 30.0))
    assert vp is not None and vp.angle_deg == 0.0 and vp.x == pytest.approx(2.2) and vp.y == pytest.approx(2.5)
    # 42 deg off: the fit's side holds; a fit that agrees with the map: no second search
    assert len(map_normal_planes(PlaneFit(plane.centre, np.array([-1.0, -0.9, 0.0]), 0.9, 200),
                                 _Costmap(cells))) == 1
    assert map_normal_planes(PlaneFit(plane.centre, np.array([-1.0, 0.05, 0.0]), 0.9, 200), _Costmap(cells)) == []
    # an L corner (both arms as long) gives no map normal, nor does an empty map
    corner = np.zeros((100, 100), np.int8)
    corner[50:, 60] = 100
    corner[50, 40:61] = 100
    assert map_wall_normal(_Costmap(corner), (3.0, 2.5), (-1.0, 0.0)) is None
    assert map_wall_normal(_Costmap(np.zeros((100, 100), np.int8)), (3.0, 2.5), (-1.0, 0.0)) is None


def test_mapped_wall_normal_of_a_wall_mapped_as_two_faces_beside_a_door():
    """floor_d3's 2.402 (run at 7062116): a 15 cm wall mapped as its two faces, ending at a
    door's jamb 10 cm from the placard; the spread of all cells within 0.3 m was no line,
    and the fit (of the jamb) pointed along the wall."""
    from placard_discovery.discovery.viewpoint import PlaneFit, map_normal_planes, map_wall_normal
    cells = np.zeros((100, 100), np.int8)
    cells[50:, 60:62] = 100               # the west face x = 3.0 .. 3.1, from y = 2.5 north
    cells[50:, 64:66] = 100               # the east face
    cells[50:52, 60:66] = 100             # the jamb, y = 2.5 .. 2.6
    n = map_wall_normal(_Costmap(cells), (3.0, 2.72), (0.25, 0.93))
    assert n is not None and abs(n[0]) > math.cos(math.radians(5))     # within 5 deg of the face
    # the fit (of the jamb) says nothing of the side: the camera's side first
    plane = PlaneFit(np.array([3.0, 2.72, 1.5]), np.array([0.26, 0.97, 0.0]), 0.9, 100,
                     seen_from=np.array([2.2, 4.0, 1.25]))
    assert [round(m.normal[0]) for m in map_normal_planes(plane, _Costmap(cells))] == [-1, 1]