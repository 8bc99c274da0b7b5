"""The detector's second-look verifier: crops, labels, training, the committed weights."""

import numpy as np
import pytest

from placard_discovery.perception.detector import Detector, box_iou
from placard_discovery.perception.verifier import Verifier, build_verifier, crop_squares, default_config
from placard_discovery.training.verifier import jittered, label_boxes, train


def test_a_crop_is_the_square_about_the_box_at_the_crop_size():
    rgb = np.zeros((480, 640, 3), np.uint8)
    rgb[200:220, 300:340] = 255          # a 40 x 20 px white box, side 1.6 * 40 = 64 px
    crops, sides = crop_squares(rgb, [[300, 200, 340, 220]], crop_px=48, context=1.6, min_side_px=24)
    assert crops.shape == (1, 48, 48, 3) and sides[0] == pytest.approx(64.0)
    white = crops[0, :, :, 0] > 127
    ys, xs = np.nonzero(white)
    # 40 x 20 px at 48 / 64 = 30 x 15 px, centred
    assert xs.min() == pytest.approx(9, abs=1) and xs.max() == pytest.approx(38, abs=1)
    assert ys.min() == pytest.approx(16, abs=1) and ys.max() == pytest.approx(31, abs=1)
    # a small box gets the minimum side; one at the image corner is padded, not shifted
    crops, sides = crop_squares(rgb, [[0, 0, 6, 6], [630, 470, 640, 480]], min_side_px=24)
    assert list(sides) == [24.0, 24.0] and crops.shape == (2, 48, 48, 3)


def test_labels_follow_the_iou_rules():
    # frame rows: frame, cls, x0, y0, x1, y1, occluded, distance, visible
    rows = np.array([[0, 1, 100, 100, 140, 120, 0, 2.0, 1.0],    # a target
                     [0, 1, 300, 100, 304, 104, 0, 4.0, 1.0],    # a placard too small: ignored
                     [0, 2, 500, 100, 540, 120, 0, 2.0, 1.0]], np.float32)   # a distractor
    boxes = np.array([[101, 101, 141, 121],     # on the target: placard
                      [115, 100, 155, 125],     # IoU 0.38: neither, learns the box
                      [300, 100, 305, 105],     # on the ignored one: neither
                      [500, 100, 540, 120]])    # the distractor: not a placard
    cls, target = label_boxes(boxes, rows)
    assert list(cls) == [1, -1, -1, 0]
    assert np.allclose(target[0], [100, 100, 140, 120]) and np.allclose(target[1], target[0])
    assert np.isnan(target[2:]).all()


def test_jitter_stays_on_the_box():
    rng = np.random.default_rng(0)
    b = np.array([[100, 100, 140, 120]], float)
    j = jittered(b, rng, 200)
    assert j.shape == (200, 4)
    iou = box_iou(j, b)[:, 0]
    assert iou.min() > 0.35 and np.median(iou) > 0.6


def test_a_short_training_separates_bright_boxes_from_dark_ones():
    import torch
    rng = np.random.default_rng(0)
    n = 256
    crops = rng.integers(0, 60, (n, 48, 48, 3)).astype(np.uint8)
    cls = (np.arange(n) % 2).astype(np.int8)
    crops[cls == 1, 18:30, 12:36] = 230          # a bright plate in the middle: "placard"
    boxes = np.tile(np.array([[100, 100, 130, 115]], np.float32), (n, 1))
    target = np.where(cls[:, None] == 1, boxes + 2.0, np.nan).astype(np.float32)
    cfg = default_config()
    net, hist = train(crops, boxes, cls, target, cfg, epochs=6, batch=32, lr=3e-3, seed=0, desc="test")
    assert len(hist) == 6 * (n // 32)
    assert np.mean([h["total"] for h in hist[-8:]]) < 0.5 * np.mean([h["total"] for h in hist[:8]])
    with torch.no_grad():
        out = net.eval()(torch.from_numpy(crops.transpose(0, 3, 1, 2).astype(np.float32) / 255))
    acc = ((out[:, 0] > 0).numpy() == (cls == 1)).mean()
    assert acc > 0.95


def test_committed_verifier_confirms_a_placard_and_refines_its_box(placard_view):
    import torch
    ckpt = torch.load(Verifier.default_path(), map_location="cpu", weights_only=True)
    assert set(ckpt) >= {"state_dict", "config"}
    v = Verifier.load()
    net_alone = Detector.load(threads=2, verifier=None)
    cascade = Detector.load(threads=2)
    assert cascade.verifier is not None and cascade.score_threshold == v.score_threshold
    assert Detector.load(threads=2, verifier="none").verifier is None
    rgb, gt = placard_view
    props = net_alone.detect(rgb, score_threshold=0.1)
    assert props
    prob, refined = v(rgb, np.array([d.box for d in props]))
    best = int(np.argmax(box_iou(np.array([d.box for d in props]), gt).max(1)))
    assert prob[best] >= v.score_threshold
    assert box_iou(refined[best:best + 1], gt).max() >= 0.5
    # an empty wall crop is not a placard
    wall = np.array([[0, 0, 40, 20]], float) + np.array([gt[0, 0] - 200, gt[0, 1], gt[0, 0] - 200, gt[0, 1]])
    assert v(rgb, wall.clip(0))[0][0] < v.score_threshold


def test_the_verifier_net_has_the_documented_shape():
    import torch
    cfg = default_config()
    net = build_verifier(cfg)
    out = net(torch.zeros(2, 3, cfg["crop_px"], cfg["crop_px"]))
    assert tuple(out.shape) == (2, 5)


def test_realistic_parts_render_through_a_realistic_camera_and_cache_per_detector(tmp_path):
    from placard_discovery.training import verifier as tv
    plist = tv.parts(40, 1, seed=1, realistic_looks=2, motion="turns")
    real = [p for p in plist if p.get("realistic")]
    assert [p["look"] for p in real] == [11, 12] and all(p["realistic"] == "turns" for p in real)
    assert not any(p.get("realistic") for p in tv.parts(40, 1, seed=1))
    part = dict(real[0], per=[2, 1])                          # 2 frames of one office, 1 of gdc_2
    ideal = dict(part, realistic=None)
    a, b = tv.load_parts([part, ideal], None, tmp_path, jobs=1)
    names = sorted(p.name for p in tmp_path.iterdir())
    assert len(names) == 2 and sum("_realistic_turns_" in n for n in names) == 1
    assert all(n.endswith(".npz") and len(n.rsplit("_", 1)[1]) == len("0123456789ab.npz") for n in names)
    assert len(a["crops"]) and len(b["crops"])
    meta = __import__("json").loads(str(a["meta"]))
    assert meta["part"]["realistic"] == "turns"
