"""The MuJoCo simulator: geometry of the RGB-D frames, determinism, robot motion."""

import math

import numpy as np
import pytest

from placard_discovery.sim import Simulator
from placard_discovery.world import load_world


@pytest.fixture(scope="module")
def world():
    return load_world("office_small")


@pytest.fixture(scope="module")
def sim(world):
    s = Simulator(world, seed=1)
    yield s
    s.close()


def _facing(p, dist):
    x, y = p.centre[:2] + p.normal[:2] * dist
    return x, y, math.atan2(-p.normal[1], -p.normal[0])


def test_depth_is_metres_along_the_optical_axis(sim, world):
    p = world.placards[0]
    f = sim.render(pose=_facing(p, 1.5), noise=False)
    assert f.rgb.shape == (480, 640, 3) and f.rgb.dtype == np.uint8
    assert f.depth.shape == (480, 640) and f.depth.dtype == np.float32
    # the wall plane 1.5 m in front (+ the 1 mm the placard stands proud) everywhere it is seen
    T_cam_map = np.linalg.inv(f.T_map_camera)
    n_cam = T_cam_map[:3, :3] @ p.normal
    assert n_cam[2] < -0.999  # the camera looks straight at the wall
    c = f.depth[240, 320]
    assert abs(c - 1.5) < 0.01, c
    # pixel of the projected placard centre carries its depth
    pc = T_cam_map[:3, :3] @ p.centre + T_cam_map[:3, 3]
    u, v, _ = f.K @ (pc / pc[2])
    assert abs(f.depth[int(round(v)), int(round(u))] - pc[2]) < 0.005
    # optical frame: z forward (= -normal), y down
    assert np.allclose(f.T_map_camera[:3, 2], -p.normal, atol=1e-9)
    assert f.T_map_camera[2, 1] < -0.999
    assert abs(f.T_map_camera[2, 3] - 1.25) < 1e-9


def test_depth_range_and_noise(sim, world):
    p = world.placards[0]
    near = sim.render(pose=_facing(p, 0.4))
    assert np.isnan(near.depth[200:280, 280:360]).all()  # closer than 0.5 m: invalid
    f = sim.render(pose=_facing(p, 1.9))
    patch = f.depth[300:340, 300:340]
    assert np.isfinite(patch).all()
    sigma = 0.0012 + 0.0019 * (1.9 - 0.4) ** 2
    assert 0.6 * sigma < patch.std() < 1.6 * sigma
    assert abs(np.nanmean(patch) - np.nanmean(f.depth_true[300:340, 300:340])) < 0.003


def test_mask_and_visible_placard_corners(sim, world):
    p = world.placards[0]
    f = sim.render(pose=_facing(p, 1.0), mask=True)
    vis = [v for v in sim.visible_signs(f) if v["id"] == p.id]
    assert len(vis) == 1 and vis[0]["text"] == p.text
    corners = np.array(vis[0]["corners_px"])
    # the mask's placard pixels fill the projected quadrilateral
    inst = [k for k, v in f.labels.items() if v["id"] == p.id][0]
    ys, xs = np.nonzero(f.mask == inst)
    assert abs(xs.min() - corners[:, 0].min()) <= 2 and abs(xs.max() - corners[:, 0].max()) <= 2
    assert abs(ys.min() - corners[:, 1].min()) <= 2 and abs(ys.max() - corners[:, 1].max()) <= 2
    assert corners[0, 0] < corners[1, 0] and corners[0, 1] < corners[3, 1]  # TL, TR, BR, BL
    assert {v["class"] for v in f.labels.values()} >= {"wall", "floor", "placard", "distractor"}


def test_same_seed_same_frames_other_seed_other_look(world):
    a, b, c = Simulator(world, seed=7), Simulator(world, seed=7), Simulator(world, seed=8)
    try:
        for s in (a, b, c):
            s.step(0.5, 0.4, 0.2)
            s.step(0.5, 0.4, 0.2)
        fa, fb, fc = a.render(mask=True), b.render(mask=True), c.render()
        assert a.pose == b.pose
        assert np.array_equal(fa.rgb, fb.rgb)
        assert np.array_equal(fa.depth, fb.depth, equal_nan=True)
        assert np.array_equal(fa.mask, fb.mask)
        assert not np.array_equal(fa.rgb, fc.rgb)
        # second frames too (the noise streams advance identically)
        assert np.array_equal(a.render().rgb, b.render().rgb)
    finally:
        for s in (a, b, c):
            s.close()


def test_drive_limits_and_collision(world):
    s = Simulator(world, seed=0)
    try:
        x0, y0, _ = s.pose
        s.set_pose(x0, y0, 0.0)
        s.step(0.1, 5.0, 9.0)
        assert s.v == pytest.approx(0.1) and s.omega == pytest.approx(0.3)  # acceleration limits
        for _ in range(20):
            s.step(0.1, 5.0, 0.0)
        assert s.v <= 0.5 + 1e-9
        assert s.time == pytest.approx(2.1)
        # drive straight at the corridor wall: stops at the robot's radius, counts once
        s.set_pose(x0, y0, math.pi / 2)
        moved = [s.step(0.1, 0.5, 0.0) for _ in range(100)]
        assert not all(moved) and s.collisions == 1
        x, y, _ = s.pose
        r, c = world.world_to_cell(x, y + 0.25 + 0.03)
        assert s.in_collision(x, y + 0.03) and not s.in_collision(x, y)
        # the wall ahead pressed the centre bumper: one point at the bumper's edge, read once
        assert s.bumper == "centre"
        assert s.bumper_points(0.2) == pytest.approx(np.array([[0.27, 0.0, 0.2]]))
        assert s.bumper is None and s.bumper_points().shape == (0, 3)
        # the same wall on the robot's left presses the left bumper (+60 deg)
        s.set_pose(x, y, math.pi / 2 - 1.0)
        while s.step(0.1, 0.3, 0.0):
            pass
        assert s.bumper == "left"
        left = s.bumper_points()[0]
        assert math.atan2(left[1], left[0]) == pytest.approx(math.radians(60))
        # pressed against the wall, a command with a turn still turns the round base
        # (forward blocked, no new contact counted), so the robot can come free
        x, y, th = s.pose
        hits = s.collisions
        for _ in range(10):
            s.step(0.1, 0.05, 0.3)
        assert s.pose[:2] == pytest.approx((x, y), abs=0.02) and s.pose[2] > th + 0.15
        assert s.collisions == hits and s.v == 0.0
        # turning in place is always allowed; backing away frees the robot
        assert s.step(0.1, 0.0, 1.0)
        x, y, _ = s.pose
        s.set_pose(x, y, -math.pi / 2)
        assert s.step(0.5, 0.5, 0.0)
        assert s.step(0.1, (0.2, 0.1)) and s.omega > 0
    finally:
        s.close()


def test_sim_render_command_writes_the_frame(tmp_path):
    import json
    import subprocess
    import sys
    import cv2
    cli = [sys.executable, "-c", "import sys; from placard_discovery.cli import main; sys.exit(main())"]
    r = subprocess.run([*cli, "sim", "render", "--world", "office_small", "--pose", "3.9", "8.6",
                        "-0.45", "--out", str(tmp_path)], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    rgb = cv2.imread(str(tmp_path / "rgb.png"))
    depth = np.load(tmp_path / "depth.npy")
    mask = cv2.imread(str(tmp_path / "mask.png"), cv2.IMREAD_UNCHANGED)
    assert rgb.shape == (480, 640, 3) and depth.shape == (480, 640) and depth.dtype == np.float32
    assert mask.dtype == np.uint16
    doc = json.loads((tmp_path / "labels.json").read_text())
    vis = {v["text"]: v for v in doc["visible"] if v["class"] == "placard"}
    assert "2.403B" in vis
    c = np.array(vis["2.403B"]["corners_px"])
    inst = [int(k) for k, v in doc["instances"].items() if v["text"] == "2.403B"][0]
    ys, xs = np.nonzero(mask == inst)
    assert abs(xs.mean() - c[:, 0].mean()) < 3 and abs(ys.mean() - c[:, 1].mean()) < 3
    bad = subprocess.run([*cli, "sim", "render", "--world", "office_small", "--pose", "-5", "-5", "0",
                          "--out", str(tmp_path / "x")], capture_output=True, text=True, timeout=120)
    assert bad.returncode == 2 and "--pose" in bad.stderr


def test_view_culling_does_not_change_frames(world):
    s = Simulator(world, seed=2)
    try:
        for pose in [(3.9, 8.6, -0.45), (10.0, 8.5, 3.0), (15.0, 8.0, 1.2)]:
            s.cull = True
            a = s.render(pose=pose, noise=False, mask=True)
            s.cull = False
            b = s.render(pose=pose, noise=False, mask=True)
            assert np.array_equal(a.rgb, b.rgb) and np.array_equal(a.mask, b.mask)
    finally:
        s.close()


def test_seen_wall_cells_lie_on_the_walls_in_view(sim, world):
    p = world.placards[0]
    f = sim.render(pose=_facing(p, 1.5))
    cells = sim.seen_wall_cells(f)
    assert len(cells) > 20
    assert (world.grid[cells[:, 0], cells[:, 1]] == 100).all()
    # the cell behind the placard is among them, a wall cell behind the camera is not
    r, c = world.world_to_cell(*(p.centre[:2] - p.normal[:2] * 0.02))
    assert any((cells[:, 0] == r) & (np.abs(cells[:, 1] - c) <= 1))
    wc = set(map(tuple, world.wall_cells()))
    # (a ray grazing a corner may end in the corner cell, which only touches free space
    # diagonally)
    assert sum(t in wc for t in map(tuple, cells)) >= 0.9 * len(cells)


def test_contact_is_the_disc_against_the_wall_cells_squares(world):
    # in_collision is the exact overlap of the robot's disc with a wall cell's square, not
    # the distance between cell centres at the robot's cell (off by up to 3.5 cm)
    from placard_discovery.sim.simulator import Simulator
    s = Simulator(world, seed=0)
    try:
        res = world.resolution
        rng = np.random.default_rng(3)
        walls = np.argwhere(world.grid != 0)
        checked = 0
        for r, c in walls[rng.choice(len(walls), 60, replace=False)]:
            cx = world.origin[0] + (c + 0.5) * res
            cy = world.origin[1] + (r + 0.5) * res
            for _ in range(5):
                a, d = rng.uniform(0, 2 * np.pi), rng.uniform(0.2, 0.32)
                x, y = cx + d * np.cos(a), cy + d * np.sin(a)
                rr, cc = world.world_to_cell(x, y)
                if not (3 <= rr < world.grid.shape[0] - 3 and 3 <= cc < world.grid.shape[1] - 3):
                    continue
                # brute force over every wall square of the grid
                px = world.origin[0] + (walls[:, 1] + 0.5) * res
                py = world.origin[1] + (walls[:, 0] + 0.5) * res
                exact = np.sqrt(np.maximum(np.abs(px - x) - res / 2, 0) ** 2
                                + np.maximum(np.abs(py - y) - res / 2, 0) ** 2).min()
                assert s.wall_distance(x, y) == pytest.approx(exact, abs=1e-9)
                assert s.in_collision(x, y) == (exact < s.robot.radius_m)
                checked += 1
        assert checked > 100
    finally:
        s.close()


def test_door_trims_stop_short_of_the_signs_beside_the_door():
    """A door's side trim stands 4 mm proud of the wall, in front of a sign's face: it must
    end before the sign (floor_d3's 2.101C, 5 cm from its door, had its C hidden)."""
    import re

    from placard_discovery.sim.appearance import Appearance
    from placard_discovery.sim.mjcf import build_mjcf
    from placard_discovery.world.io import load_world
    world = load_world("floor_d3")
    xml = build_mjcf(world, Appearance(), 64, 48, 45.0).xml
    trims = {}
    for m in re.finditer(r'<geom name="door:([^:"]+):([01])" type="box" size="([0-9.]+) [^"]*" pos="([-0-9.]+) ([-0-9.]+)', xml):
        trims[(m.group(1), m.group(2))] = (float(m.group(3)), np.array([float(m.group(4)), float(m.group(5))]))
    assert trims
    doors = {d.name: d for d in world.doors}
    checked = 0
    for p in world.placards:
        for (name, _side), (half_w, centre) in trims.items():
            d = doors[name]
            if p.door != name:
                continue
            n2 = np.asarray(d.corridor_normal, float)
            right = np.array([-n2[1], n2[0]])
            gap = abs(float(np.dot(np.asarray(p.centre[:2]) - centre, right))) - p.width / 2 - half_w
            checked += 1
            assert gap >= 0.004, (p.text, name, gap)
    assert checked > 0
