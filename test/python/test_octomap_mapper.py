"""The OctoMap mapper binding: placard_discovery._core.OctoMapper."""

import numpy as np
import pytest

from placard_discovery import _core

W, H = 640, 480
FX = (W / 2) / np.tan(np.radians(29.0))
K = np.array([[FX, 0, (W - 1) / 2], [0, FX, (H - 1) / 2], [0, 0, 1]])


def camera_pose(x, y, z, yaw):
    """4x4 T_map_camera of an optical frame (z forward, x right, y down) looking along yaw."""
    T = np.eye(4)
    T[:3, 2] = (np.cos(yaw), np.sin(yaw), 0)
    T[:3, 0] = (np.sin(yaw), -np.cos(yaw), 0)
    T[:3, 1] = (0, 0, -1)
    T[:3, 3] = (x, y, z)
    return T


def box_room_depth(T, ax, ay, height):
    """Depth [m] of a closed box room [-ax, ax] x [-ay, ay] x [0, height] by ray casting."""
    u, v = np.meshgrid(np.arange(W), np.arange(H))
    rays = np.stack([(u - K[0, 2]) / K[0, 0], (v - K[1, 2]) / K[1, 1], np.ones_like(u, float)], -1)
    d = rays @ T[:3, :3].T
    o = T[:3, 3]
    with np.errstate(divide="ignore", invalid="ignore"):
        tx = (np.where(d[..., 0] > 0, ax, -ax) - o[0]) / d[..., 0]
        ty = (np.where(d[..., 1] > 0, ay, -ay) - o[1]) / d[..., 1]
        tz = (np.where(d[..., 2] > 0, height, 0.0) - o[2]) / d[..., 2]
    t = np.stack([tx, ty, tz], -1)
    t[~(t > 0)] = np.inf
    return t.min(-1).astype(np.float32)


def test_box_room_is_mapped_and_incremental_equals_full():
    mapper = _core.OctoMapper()
    for i in range(8):
        T = camera_pose(0.1, 0.0, 0.5, i * np.pi / 4)
        r = mapper.insert_depth(box_room_depth(T, 2.01, 1.51, 2.5), K, T)
        assert r.points_hit == (W // 8) * (H // 8)
        assert np.array_equal(mapper.project_full().to_array(), mapper.grid_array())
    g = mapper.grid()
    cells = g.to_array()
    assert g.resolution == pytest.approx(0.05)
    cx, cy = g.world_to_cell(0.0, 0.0)
    assert cells[cy, cx] == 0                         # interior free
    wx, wy = g.world_to_cell(2.01, 0.0)
    assert cells[wy, wx] == 100                       # the east wall
    ox, oy = g.world_to_cell(2.5, 0.0)
    assert cells[oy, ox] == -1                        # behind the wall: unknown
    assert mapper.occupancy_at(2.01, 0.0, 1.0) > 0.5
    assert mapper.occupancy_at(0.5, 0.0, 1.0) < 0.5
    assert mapper.occupancy_at(10.0, 0.0, 1.0) == -1


def test_params_and_intrinsics_forms():
    p = _core.OctoMapperParams()
    assert (p.resolution, p.max_range, p.hit, p.miss, p.clamp_min, p.clamp_max) == \
        pytest.approx((0.05, 4.5, 0.7, 0.4, 0.12, 0.97))
    p.pixel_stride = 8
    p.bound_min_x, p.bound_min_y, p.bound_max_x, p.bound_max_y = -3, -3, 3, 3
    mapper = _core.OctoMapper(p)
    assert (mapper.grid().width, mapper.grid().height) == (120, 120)
    T = camera_pose(0, 0, 0.5, 0)
    depth = box_room_depth(T, 2.01, 1.51, 2.5)
    r1 = mapper.insert_depth(depth, K.ravel(), T)                             # CameraInfo.K
    r2 = mapper.insert_depth(depth, (K[0, 0], K[1, 1], K[0, 2], K[1, 2]), T)  # fx, fy, cx, cy
    assert r1.points_hit == r2.points_hit and not r1.resized
    p.hit = 0.3
    with pytest.raises(ValueError):
        _core.OctoMapper(p)


def test_bad_input_raises_or_is_dropped_without_touching_the_map():
    mapper = _core.OctoMapper()
    T = camera_pose(0, 0, 0.5, 0)
    mapper.insert_depth(box_room_depth(T, 2.01, 1.51, 2.5), K, T)
    before = mapper.grid_array()
    leaves = mapper.num_leaves()
    depth = np.full((H, W), np.nan, np.float32)
    depth[::2, ::3] = 0.0
    depth[1::2, ::3] = -2.0
    depth[::2, 1::3] = -np.inf
    r = mapper.insert_depth(depth, K, T)
    assert r.points_hit == 0 and r.rays_free == 0 and r.points_dropped > 0
    assert r.changed.empty()
    bad_pose = T.copy()
    bad_pose[0, 3] = np.nan
    for args in [(depth, np.zeros((3, 3)), T), (depth, K, bad_pose), (depth, K[:2], T),
                 (depth[0], K, T), (depth, K, T * 2)]:
        with pytest.raises(ValueError):
            mapper.insert_depth(*args)
    assert np.array_equal(mapper.grid_array(), before)
    assert mapper.num_leaves() == leaves
    mapper.reset()
    assert mapper.num_leaves() == 0 and mapper.grid().width == 0


def test_insert_points_and_write_binary(tmp_path):
    mapper = _core.OctoMapper()
    ys = np.linspace(-1, 1, 41)
    zs = np.linspace(0.2, 1.2, 21)
    pts = np.array([(2.02, y, z) for y in ys for z in zs])
    r = mapper.insert_points(pts, np.array([0.0, 0.0, 0.5]))
    assert r.points_hit == len(pts)
    g = mapper.grid()
    x, y = g.world_to_cell(2.02, 0.0)
    assert g.to_array()[y, x] == 100
    path = tmp_path / "map.bt"
    assert mapper.write_binary(str(path))
    assert path.stat().st_size > 100



def test_a_contact_stays_occupied_whatever_the_camera_clears():
    from placard_discovery.mapping.contacts import ContactLayer, contact_points
    mapper = _core.OctoMapper()
    T = camera_pose(0.1, 0.0, 0.5, 0.0)
    layer = ContactLayer()
    mapper.insert_depth(box_room_depth(T, 2.01, 1.51, 2.5), K, T)
    g = mapper.grid()
    assert layer.overlay(g) is g                      # nothing to mark: the same grid
    x, y = g.world_to_cell(1.0, 0.0)
    centre = (g.origin_x + (x + 0.5) * g.resolution, g.origin_y + (y + 0.5) * g.resolution)
    T_map_base = np.eye(4)
    T_map_base[:3, 3] = (centre[0] - 0.27, centre[1], 0.0)
    p = contact_points(T_map_base, np.array([[0.27, 0.0, 0.2]]))
    assert p == pytest.approx(np.array([[centre[0], centre[1], 0.2]]))
    layer.add(p)
    assert layer.box(g, p) == _core.CellBox(x - 1, y - 1, x + 1, y + 1)   # 8 cm: the 3 x 3 around
    assert layer.box(g, np.array([[99.0, 0.0, 0.0]])).empty()
    for _ in range(10):                               # the camera clears it again and again
        mapper.insert_depth(box_room_depth(T, 2.01, 1.51, 2.5), K, T)
    assert mapper.grid().to_array()[y, x] == 0
    over = layer.overlay(mapper.grid())
    changed = over.to_array() != mapper.grid().to_array()
    assert over.to_array()[y, x] == 100 and len(layer) == 1
    assert changed[y - 1:y + 2, x - 1:x + 2].all() and np.count_nonzero(changed) == 9
    layer.add(p + 0.005)                              # the same contact again: not a new point
    assert len(layer) == 1
    # the robot's footprint when it touched stays free: a mark there would put the robot
    # inside an obstacle of its own map
    beside = ContactLayer()
    beside.add(p, robot_xy=T_map_base[:2, 3])
    marked = beside.overlay(mapper.grid()).to_array() != mapper.grid().to_array()
    assert marked[y, x] and marked[y, x + 1] and not marked[y, x - 1]   # x - 1 is 0.22 m from it
    point = ContactLayer(mark_radius_m=0.0)           # only the point's own cell
    point.add(p)
    assert np.count_nonzero(point.overlay(mapper.grid()).to_array() != mapper.grid().to_array()) == 1


def test_clear_box_frees_the_known_voxels_inside_it_and_nothing_else():
    """octomap_server's clear_bbx: the east wall inside the box becomes free in the
    projection (as a full projection says), the wall outside and unknown space stay, the
    next frame maps it again; a box with min > max is refused."""
    from placard_discovery.mapping.projection import ProjectedMap
    m = ProjectedMap()
    T = camera_pose(0.1, 0.0, 0.5, 0.0)
    m.insert_depth(box_room_depth(T, 2.01, 1.51, 2.5), K, T)
    g = m.grid()
    cell = lambda x, y: g.to_array()[g.world_to_cell(x, y)[1], g.world_to_cell(x, y)[0]]
    assert cell(2.01, 0.0) == 100 and cell(2.01, 0.6) == 100 and cell(2.5, 0.0) == -1
    T_base = np.eye(4)
    T_base[:3, 3] = (0.5, 0.0, 0.0)
    m.add_contacts(T_base, np.array([[0.27, 0.0, 0.2], [0.27, 0.9, 0.2]]))
    leaves, contacts = m.clear_box((0.7, -0.2, -1.0), (2.6, 0.2, 3.0))
    assert leaves > 0 and contacts == 1 and len(m.contacts) == 1
    g = m.grid()
    assert cell(2.01, 0.0) == 0 and cell(0.77, 0.0) == 0        # the wall and the contact: free
    assert cell(2.01, 0.6) == 100 and cell(0.77, 0.9) == 100    # outside the box: kept
    assert cell(2.5, 0.0) == -1                                 # unknown stays unknown
    assert np.array_equal(m.octomap.project_full().to_array(), m.octomap.grid_array())
    assert m.clear_box((0.7, -0.2, -1.0), (2.6, 0.2, 3.0)) == (0, 0)   # nothing left to clear
    for _ in range(4):                                          # seen again: a wall again
        m.insert_depth(box_room_depth(T, 2.01, 1.51, 2.5), K, T)
    g = m.grid()
    assert cell(2.01, 0.0) == 100
    with pytest.raises(ValueError):
        m.clear_box((1.0, 0.0, 0.0), (0.0, 1.0, 1.0))
    with pytest.raises(ValueError):
        m.clear_box((np.nan, 0.0, 0.0), (1.0, 1.0, 1.0))
