"""The realistic camera: motion blur, lens, auto-exposure, noise, JPEG, Kinect depth."""

import math

import cv2
import numpy as np
import pytest

from placard_discovery.perception.rectify import Rectifier
from placard_discovery.sim.camera_model import (SEED_RANGES, CameraModel, RealisticCamera,
                                                 camera_model_for_seed, camera_model_from_dict,
                                                 projector_shadow, rgb_to_linear)

W, H = 640, 480
K = np.array([[579.4, 0.0, 319.5], [0.0, 579.4, 239.5], [0.0, 0.0, 1.0]])
# the optical frame on a base_link at the origin: z forward = base x, x right = -base y
T_BASE_CAM = np.array([[0.0, 0.0, 1.0, 0.0], [-1.0, 0.0, 0.0, 0.0], [0.0, -1.0, 0.0, 1.25],
                       [0.0, 0.0, 0.0, 1.0]])
FLAT = np.full((H, W), 3.0, np.float32)


def camera(**kw):
    base = CameraModel.ideal()
    for k, v in kw.items():
        setattr(base, k, v)
    return RealisticCamera(base, W, H, K, seed=1)


def grey(level=120):
    return np.full((H, W, 3), level, np.uint8)


def test_the_ideal_model_gives_the_render_back():
    img = np.random.default_rng(0).integers(0, 256, (H, W, 3)).astype(np.uint8)
    out = camera().rgb(img, FLAT, T_BASE_CAM, 0.5, 0.8, 0.0)
    assert np.abs(out.astype(int) - img).max() <= 1


def edge_width(row: np.ndarray) -> int:
    """Pixels of a dark-to-bright step between 10 % and 90 % of it."""
    lo, hi = row.min(), row.max()
    a = np.argmax(row > lo + 0.1 * (hi - lo))
    b = np.argmax(row > lo + 0.9 * (hi - lo))
    return int(b - a)


def test_motion_blur_spreads_an_edge_by_the_turn_during_the_exposure():
    img = grey(30)
    img[:, W // 2:] = 220
    cam = camera(blur_subframes=9)
    sharp = cam.rgb(img, FLAT, T_BASE_CAM, 0.0, 0.0, 0.0)
    assert edge_width(sharp[H // 2, :, 1].astype(float)) <= 1
    turning = cam.rgb(img, FLAT, T_BASE_CAM, 0.0, 0.8, 0.0)
    expected = 0.8 * cam.exposure_s * K[0, 0]          # 0.8 rad/s for 40 ms: 18.5 px
    assert edge_width(turning[H // 2, :, 1].astype(float)) == pytest.approx(0.8 * expected, abs=3)
    # driving straight at a wall 3 m ahead hardly blurs its centre, more its sides
    ahead = cam.rgb(img, FLAT, T_BASE_CAM, 0.5, 0.0, 0.0)
    assert edge_width(ahead[H // 2, :, 1].astype(float)) <= 2


def dot_image(u, v):
    img = np.zeros((H, W, 3), np.uint8)
    cv2.circle(img, (int(u), int(v)), 3, (255, 255, 255), -1)
    return img


def centroid(img):
    ys, xs = np.nonzero(img[..., 0] > 60)
    w = img[ys, xs, 0].astype(float)
    return float((xs * w).sum() / w.sum()), float((ys * w).sum() / w.sum())


def test_the_lens_distorts_as_camera_info_says_and_rectification_undoes_it():
    D = (0.15, -0.2, 0.001, -0.001, 0.0)
    cam = camera(distortion=D)
    p = (560.0, 420.0)
    raw = cam.rgb(dot_image(*p), FLAT, T_BASE_CAM, 0.0, 0.0, 0.0)
    ray = np.array([[(p[0] - K[0, 2]) / K[0, 0], (p[1] - K[1, 2]) / K[1, 1], 1.0]])
    where, _ = cv2.projectPoints(ray, np.zeros(3), np.zeros(3), K, np.array(D))
    assert centroid(raw) == pytest.approx(tuple(where.ravel()), abs=0.5)
    assert math.dist(centroid(raw), p) > 5.0           # the lens moved it (7.7 px)
    rect = Rectifier().rectify(raw, K, cam.D)
    assert centroid(rect) == pytest.approx(p, abs=0.5)
    assert Rectifier().rectify(raw, K, np.zeros(5)) is raw


def test_auto_exposure_follows_the_scene_with_a_lag():
    cam = camera(exposure_min_s=0.001, exposure_max_s=0.033, gain_max=8.0, unit_exposure_s=0.02,
                 ae_target=0.18, ae_time_constant_s=0.3)
    bright, dark = grey(230), grey(40)
    cam.rgb(bright, FLAT, T_BASE_CAM, 0, 0, 0.0)
    e_bright = cam.exposure_s * cam.gain
    out = cam.rgb(dark, FLAT, T_BASE_CAM, 0, 0, 0.2)   # a dark room: the camera lags
    e_lag = cam.exposure_s * cam.gain
    want = 0.02 * 0.18 / rgb_to_linear(np.uint8(40))
    frac = math.log(e_lag / e_bright) / math.log(want / e_bright)
    assert frac == pytest.approx(1 - math.exp(-0.2 / 0.3), abs=1e-6)
    for k in range(2, 30):
        out = cam.rgb(dark, FLAT, T_BASE_CAM, 0, 0, 0.2 * k)
    assert cam.exposure_s == pytest.approx(0.033) and cam.gain > 1.5   # exposure first, then gain
    assert float(rgb_to_linear(out).mean()) == pytest.approx(0.18, rel=0.05)


def test_noise_grows_with_the_gain():
    stds = []
    for unit in (0.01, 0.15):                         # a bright building, a dim one (gain ~4.5)
        cam = camera(unit_exposure_s=unit, exposure_min_s=0.001, exposure_max_s=0.033, gain_max=8.0,
                     full_well_e=6000.0, read_noise_e=8.0)
        out = cam.rgb(grey(118), FLAT, T_BASE_CAM, 0, 0, 0.0)
        stds.append(float(out[..., 1].std()))
    assert 0.5 < stds[0] < stds[1] / 1.8


def test_jpeg_costs_a_little():
    img = np.random.default_rng(2).integers(60, 200, (H, W, 3)).astype(np.uint8)
    img = cv2.GaussianBlur(img, (9, 9), 3)
    out = camera(jpeg_quality=80).rgb(img, FLAT, T_BASE_CAM, 0, 0, 0.0)
    assert 0 < np.abs(out.astype(int) - img).mean() < 3.0


def test_depth_is_quantized_in_disparity():
    cam = camera(disparity_subpixel=8, baseline_m=0.075)
    z = np.linspace(3.9, 4.1, W, dtype=np.float32)[None, :].repeat(4, 0)
    q = cam.depth(z.copy(), z, np.full((4, W, 3), 128, np.uint8))
    steps = np.diff(np.unique(q))
    fb8 = K[0, 0] * 0.075 * 8
    assert steps.mean() == pytest.approx(4.0 ** 2 / fb8, rel=0.1)   # ~4.6 cm at 4 m


def test_the_projector_shadows_the_far_wall_beside_a_near_edge():
    z = np.full((10, W), 3.0, np.float32)
    z[:, 300:] = 1.0                                   # a near box from column 300 on
    shadow = projector_shadow(z, K[0, 0], 0.075, side=1)
    width = K[0, 0] * 0.075 * (1 / 1.0 - 1 / 3.0)     # 29 px, left of the box (projector at +x)
    cols = np.nonzero(shadow[5])[0]
    assert cols.max() == 299 and len(cols) == pytest.approx(width, abs=1.5)
    mirror = projector_shadow(z, K[0, 0], 0.075, side=-1)
    assert not mirror[:, :300].any()                   # from the other side the box hides nothing
    # dark surfaces lose about dark_dropout of their readings
    rgb = np.full((10, W, 3), 200, np.uint8)
    rgb[:, :320] = 20
    d = camera(dark_dropout=0.5, dark_luminance=0.03).depth(np.full((10, W), 2.0, np.float32),
                                                          np.full((10, W), 2.0, np.float32), rgb)
    assert np.isnan(d[:, :320]).mean() == pytest.approx(0.5, abs=0.05) and not np.isnan(d[:, 320:]).any()


def test_one_camera_per_seed_within_its_ranges():
    a, b, c = camera_model_for_seed(3), camera_model_for_seed(3), camera_model_for_seed(4)
    assert a == b and a != c
    lo, hi = SEED_RANGES["unit_exposure_s"]
    assert lo <= a.unit_exposure_s <= hi and SEED_RANGES["k1"][0] <= a.distortion[0] <= SEED_RANGES["k1"][1]
    a.validate()
    assert camera_model_from_dict({"jpeg_quality": 0}).jpeg_quality == 0
    with pytest.raises(ValueError, match="blur_frames"):
        camera_model_from_dict({"blur_frames": 3})
    with pytest.raises(ValueError):
        camera_model_from_dict({"distortion": [0.1, 0.0]})


def test_a_training_view_is_exposed_settled_and_rectified():
    """training/frames.realistic_view: a fresh camera's frame after its auto-exposure has
    settled on the view, rectified back onto the render's pixels."""
    from placard_discovery.training.frames import realistic_view
    model = CameraModel.ideal()
    model.distortion = (0.15, -0.2, 0.001, -0.001, 0.0)
    model.ae_target, model.exposure_min_s, model.exposure_max_s = 0.18, 0.001, 0.2
    p = (560.0, 420.0)
    img = dot_image(*p)
    img[..., 1:] = 90                    # a dim scene: the exposure goes up to mid-grey
    out = realistic_view(model, img, FLAT, K, T_BASE_CAM, seed=3)
    assert out.shape == img.shape and out.dtype == np.uint8
    assert float(np.dot(cv2.mean(rgb_to_linear(out))[:3], [0.2126, 0.7152, 0.0722])) == pytest.approx(0.18, rel=0.05)
    assert centroid(out) == pytest.approx(p, abs=0.5)
