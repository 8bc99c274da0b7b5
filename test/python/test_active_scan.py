"""Active scan pieces: corners (paper and refined), OCR, the planar pose binding, and the
Scanner on simulator views (with the ground-truth mask, so no trained weights are needed)."""

import math

import cv2
import numpy as np
import pytest

from placard_discovery import _core
from placard_discovery.perception.corners import extract_corners, order_corners, vertical_vanishing_point
from placard_discovery.perception.ocr import DEFAULT_PATTERN, normalize

K = np.array([[579.4, 0, 319.5], [0, 579.4, 239.5], [0, 0, 1.0]])


def _Ry(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def _project(R, t):
    obj = np.c_[_core.placard_model_corners(), np.zeros(4)]
    p = (K @ (R @ obj.T + t[:, None])).T
    return p[:, :2] / p[:, 2:]


def _draw(corners, S=8):
    """Anti-aliased placard (dark) on a light wall, and its binary mask."""
    big = np.zeros((480 * S, 640 * S), np.uint8)
    cv2.fillPoly(big, [np.round((corners + 0.5) * S - 0.5).astype(np.int32)], 255)
    frac = cv2.resize(big, (640, 480), interpolation=cv2.INTER_AREA).astype(float) / 255
    rgb = (200.0 * (1 - frac[..., None]) + 40.0 * frac[..., None]).astype(np.uint8).repeat(3, axis=2)
    return rgb, (frac > 0.5).astype(np.uint8)


def _views(n, seed=0):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        d, yaw = rng.uniform(0.6, 2.5), math.radians(rng.uniform(-50, 50))
        R = np.diag([1.0, -1.0, -1.0]) @ _Ry(yaw)
        t = np.array([rng.uniform(-0.2, 0.2), rng.uniform(-0.1, 0.1), d])
        yield R, t, _project(R, t)


def test_order_corners():
    pts = np.array([[10, 20], [0, 0], [10, 0], [0, 20]], float)
    np.testing.assert_array_equal(order_corners(pts), [[0, 0], [10, 0], [10, 20], [0, 20]])


@pytest.mark.parametrize("method,bound_px", [("paper", 2.0), ("refined", 0.6)])
def test_corners_on_drawn_placards(method, bound_px):
    errs = []
    for R, t, c in _views(40):
        rgb, mask = _draw(c)
        out = extract_corners(mask, method, rgb=rgb)
        assert len(out) == 1, method
        errs.append(np.linalg.norm(out[0] - c, axis=1).mean())
    assert np.median(errs) < bound_px, (method, np.median(errs))



@pytest.fixture(scope="module")
def low_contrast_view():
    """office_small seed 3's placard_2 from 1.2 m: a beige plate in a thin dark frame on a
    wall of nearly its colour (the view of scanner.test). (rgb, its true mask, corners)."""
    pytest.importorskip("mujoco")
    from placard_discovery.sim import Simulator
    from placard_discovery.world import load_world
    with Simulator(load_world("office_small"), seed=3) as sim:
        f = sim.render(pose=(7.174, 8.751, -math.pi / 2), mask=True)
    inst = [k for k, v in f.labels.items() if v.get("id") == "placard_2"]
    mask = np.isin(f.mask, inst).astype(np.uint8)
    (truth,) = extract_corners(mask, "refined", rgb=f.rgb)
    return f.rgb, mask, truth


@pytest.mark.parametrize("grow", [(6, 2, 2), (8, 2, 2), (6, 6, 2), (-0.3, 0, 0)],
                         ids=["bleeds-6px", "bleeds-8px", "bleeds-both-sides", "covers-70pc"])
def test_refined_corners_complete_a_partial_mask_and_do_not_grow_over_the_wall(low_contrast_view, grow):
    """A network mask that spills a few px onto the wall (left, right, up/down [px]) or
    covers only part of the plate (negative: the share of its width cut from the right)
    still gives the plate's corners."""
    rgb, mask, truth = low_contrast_view
    ys, xs = np.nonzero(mask)
    left, right, v = grow
    net = np.zeros_like(mask)
    if left < 0:
        net[ys.min():ys.max() + 1, xs.min():int(xs.max() + left * (xs.max() - xs.min()))] = 1
    else:
        net[ys.min() - v:ys.max() + v + 1, xs.min() - left:xs.max() + right + 1] = 1
    out = extract_corners(net, "refined", rgb=rgb)
    assert len(out) == 1
    assert np.abs(out[0] - truth).max() < 0.5, out[0].round(1).tolist()

def test_two_placards_two_regions_and_box_filter():
    _, _, c1 = next(_views(1, seed=3))
    c2 = c1 + [150.0, 120.0]
    rgb1, m1 = _draw(c1)
    _, m2 = _draw(c2)
    mask = np.maximum(m1, m2)
    assert len(extract_corners(mask, "refined")) == 2
    x0, y0 = c2.min(axis=0)
    x1, y1 = c2.max(axis=0)
    only = extract_corners(mask, "refined", box=(x0, y0, x1, y1))
    assert len(only) == 1 and np.abs(only[0] - c2).max() < 2.0
    assert extract_corners(np.zeros((480, 640), np.uint8), "paper") == []
    with pytest.raises(ValueError):
        extract_corners(mask, "nonsense")


def test_vertical_sides_fix_a_sheared_mask():
    """A distant placard's mask sheared by +-3 px (top right, bottom left): the short sides
    fitted to it slant; through the vertical vanishing point of a level camera they do not."""
    T_map_camera = np.eye(4)
    T_map_camera[:3, :3] = [[1, 0, 0], [0, 0, 1], [0, -1, 0]]  # optical frame, level camera
    v = vertical_vanishing_point(K, T_map_camera)
    assert abs(v[2]) < 1e-12 and abs(v[0]) < 1e-12  # image vertical, at infinity
    free, fixed = [], []
    for d, yaw, x in ((2.2, 0.0, 0.0), (2.0, 0.4, -0.3), (2.4, -0.5, 0.25)):
        R = np.diag([1.0, -1.0, -1.0]) @ _Ry(yaw)
        c = _project(R, np.array([x, 0.0, d]))
        _, mask = _draw(c + np.array([[3.0, 0], [3.0, 0], [-3.0, 0], [-3.0, 0]]))
        (a,) = extract_corners(mask, "refined")
        (b,) = extract_corners(mask, "refined", vertical=v)
        free.append(np.linalg.norm(a - c, axis=1).mean())
        fixed.append(np.linalg.norm(b - c, axis=1).mean())
    assert min(free) > 2.0, free
    assert max(fixed) < 1.5 and all(b < 0.5 * a for a, b in zip(free, fixed)), (free, fixed)


def test_pose_from_drawn_corners_matches_ippe_accuracy():
    obj = np.c_[_core.placard_model_corners(), np.zeros(4)]
    ours, ippe = [], []
    for R, t, c in _views(40, seed=5):
        rgb, mask = _draw(c)
        corners = extract_corners(mask, "refined", rgb=rgb)[0]
        pose = _core.solve_planar_pose(corners, K)
        assert pose.valid, pose.reason
        ours.append(np.linalg.norm(pose.t_camera_placard - t))
        _, _, tv = cv2.solvePnP(obj, corners, K, None, flags=cv2.SOLVEPNP_IPPE)
        ippe.append(np.linalg.norm(tv.ravel() - t))
    assert np.median(ours) < 0.02
    assert np.median(ours) <= np.median(ippe) * 1.05


def test_pose_binding_invalid_not_nan():
    pose = _core.solve_planar_pose(np.array([[0, 0], [1, 0], [2, 0], [3, 0]], float), K)
    assert not pose.valid and pose.reason in ("degenerate", "bad_input")
    assert np.all(np.isfinite(pose.t_camera_placard)) and np.all(np.isfinite(pose.R_camera_placard))
    with pytest.raises(ValueError):
        _core.solve_planar_pose(np.zeros((4, 3)), K)


def test_normalize_and_pattern():
    import re
    assert normalize(" 3.4I4B\n") == "3.414B"
    assert normalize("3,4O4") == "3.404"
    assert normalize("3.4148") == "3.414B" and normalize("V3.512") == "3.512"
    assert normalize("13.512") == "3.512" and normalize("EXIT") == "EXIT"
    assert re.match(DEFAULT_PATTERN, "3.414B") and re.match(DEFAULT_PATTERN, "3.404")
    assert not re.match(DEFAULT_PATTERN, "EXIT")


def _warp_texture(text, corners):
    from placard_discovery.sim.textures import placard_texture
    from placard_discovery.world.model import PlacardStyle
    tex = placard_texture(text, PlacardStyle())
    h, w = tex.shape[:2]
    M = cv2.getPerspectiveTransform(np.float32([[0, 0], [w, 0], [w, h], [0, h]]), np.float32(corners))
    img = np.full((480, 640, 3), 190, np.uint8)
    warped = cv2.warpPerspective(tex, M, (640, 480), flags=cv2.INTER_AREA)
    inside = cv2.warpPerspective(np.full((h, w), 255, np.uint8), M, (640, 480)) > 127
    img[inside] = warped[inside]
    return img


@pytest.mark.parametrize("name", ["tesseract", "crnn"])
def test_ocr_reads_warped_placards(name):
    if name == "tesseract":
        pytest.importorskip("pytesseract")
        from placard_discovery.perception.ocr import PlacardReader
        reader = PlacardReader()
    else:   # tools/setup.sh installs rapidocr_onnxruntime: no skip
        from placard_discovery.perception.crnn_reader import CrnnReader
        reader = CrnnReader()
    texts = ["3.414B", "2.104", "4.202A"]
    for text, (R, t, c) in zip(texts, _views(3, seed=11)):
        c = _project(R, np.array([0.0, 0.0, 1.0]))  # 1 m away, readable
        reading, crop = reader.read(_warp_texture(text, c), c)
        assert crop.shape == (153, 453, 3)
        assert reading.text == text and reading.matches_pattern
        assert 0.3 < reading.confidence <= 1.0
    reading, _ = reader.read(_warp_texture("EXIT", c), c)
    assert not reading.matches_pattern and reading.confidence <= 0.5


def test_binarize_resolution():
    from placard_discovery.perception.ocr import OcrParams, binarize
    crop = np.full((153, 453, 3), 200, np.uint8)
    cv2.putText(crop, "3.414B", (40, 110), cv2.FONT_HERSHEY_SIMPLEX, 3.0, (30, 30, 30), 8)
    full, half = binarize(crop), binarize(crop, OcrParams(), px_per_mm=1.5)
    assert full.shape[0] > 1.8 * half.shape[0] and set(np.unique(half)) <= {0, 255}
    assert (half == 0).mean() < 0.5  # dark text on white
    with pytest.raises(ValueError):
        binarize(crop, OcrParams(), px_per_mm=0.0)


def test_scanner_on_rendered_views_with_ground_truth_mask():
    pytest.importorskip("mujoco")
    pytest.importorskip("pytesseract")
    from placard_discovery.perception.ocr import PlacardReader
    from placard_discovery.perception.scanner import Scanner
    from placard_discovery.sim import Simulator
    from placard_discovery.world import load_world
    world = load_world("office_small")
    scanner = Scanner(segmenter=lambda rgb: None, reader=PlacardReader())
    n_ok = n_text = n = 0
    with Simulator(world, seed=1) as sim:
        for p in world.placards[:4]:
            right = np.cross([0.0, 0.0, 1.0], p.normal)[:2]
            x, y = p.centre[:2] + (p.normal[:2] * math.cos(0.3) + right * math.sin(0.3)) * 1.1
            if sim.in_collision(x, y):
                continue
            f = sim.render(pose=(x, y, math.atan2(p.centre[1] - y, p.centre[0] - x)), mask=True)
            inst = [k for k, v in f.labels.items() if v.get("id") == p.id]
            mask = np.isin(f.mask, inst).astype(np.uint8)
            obs = scanner.scan(f.rgb, f.depth, f.K, f.T_map_camera, mask=mask)
            n += 1
            if obs and np.linalg.norm(obs[0].position - p.centre) < 0.03:
                n_ok += 1
                assert np.dot(obs[0].normal, p.normal) > math.cos(math.radians(5))
                n_text += obs[0].text == p.text
    assert n >= 3
    assert n_ok == n
    assert n_text >= n - 1


def _wall_depth(R, t):
    """Depth [m] of the infinite plane through the placard (normal R[:, 2], point t)."""
    u, v = np.meshgrid(np.arange(640.0), np.arange(480.0))
    rays = np.linalg.inv(K) @ np.vstack([u.ravel(), v.ravel(), np.ones(u.size)])
    n = R[:, 2]
    return ((n @ t) / (n @ rays)).reshape(480, 640).astype(np.float32)


# the optical frame of a camera looking along map +x, level (x right, y down, z ahead)
T_MAP_CAMERA = np.eye(4)
T_MAP_CAMERA[:3, :3] = np.array([[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]])


def test_depth_plane_pose_gives_the_wall_normal_and_the_placard_size():
    from placard_discovery.perception.scanner import depth_plane_pose
    rng = np.random.default_rng(3)
    for R, t, corners in _views(20, seed=2):
        depth = _wall_depth(R, t) + rng.normal(0.0, 0.002, (480, 640)).astype(np.float32)
        depth[rng.random((480, 640)) < 0.2] = np.nan            # dropout
        # corners with half a pixel of noise, as the corner extraction gives them
        T, size = depth_plane_pose(depth, corners + rng.normal(0, 0.5, (4, 2)), K, T_MAP_CAMERA)
        assert np.degrees(np.arccos(np.clip(T[:3, 2] @ R[:, 2], -1, 1))) < 2.0
        assert np.linalg.norm(T[:3, 3] - t) < 0.01
        assert np.all(size > 0.9 * np.array([0.151, 0.051]))    # min_size_ratio
        assert np.allclose(size, [0.151, 0.051], rtol=0.12)
        assert T[:3, 0] @ R[:, 0] > 0.99 and T[:3, 1] @ R[:, 1] > 0.99   # x along the width, y up
        # the right fifth hidden behind an occluder: the visible part measures short
        cut = corners.copy()
        cut[[1, 2]] = corners[[0, 3]] + 0.8 * (corners[[1, 2]] - corners[[0, 3]])
        assert depth_plane_pose(depth, cut, K, T_MAP_CAMERA)[1][0] < 0.151 * 0.85
    # no depth inside the quadrilateral: nothing to say
    assert depth_plane_pose(np.full((480, 640), np.nan, np.float32), corners, K, T_MAP_CAMERA) is None
