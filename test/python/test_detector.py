"""The passive placard detector: its parts (anchors, NMS, loss targets, metrics), a short
training that lowers the loss, and the committed weights on a freshly rendered frame."""

import numpy as np
import pytest

from placard_discovery.perception.detector import (Detector, box_iou, build_model, decode,
                                                   default_config, kmeans_anchors, nms, preprocess)
from placard_discovery.evaluation.detector_metrics import average_precision, evaluate, match_frame


def test_kmeans_anchors_find_the_box_shapes():
    rng = np.random.default_rng(0)
    shapes = np.array([[6.0, 2.0], [20.0, 7.0], [45.0, 15.0]])
    wh = np.concatenate([s * rng.uniform(0.92, 1.08, size=(200, 2)) for s in shapes])
    a = kmeans_anchors(wh, 3, seed=1)
    assert np.allclose(a, shapes, rtol=0.08)


def test_nms_keeps_the_best_of_overlapping_boxes():
    boxes = np.array([[0, 0, 10, 4], [1, 0, 11, 4], [30, 30, 40, 34], [0.5, 0.2, 10, 4.2]], float)
    scores = np.array([0.9, 0.8, 0.7, 0.95])
    assert nms(boxes, scores, 0.4, 10) == [3, 2]
    assert nms(boxes, scores, 0.99, 2) == [3, 0]
    assert box_iou(boxes[:1], boxes[:1])[0, 0] == pytest.approx(1.0)


def test_decode_puts_a_zero_prediction_at_the_cell_centre_with_the_anchor_size():
    import torch
    cfg = default_config([[10.0, 4.0], [30.0, 10.0]])
    raw = torch.zeros(1, 10, 3, 4)
    boxes, logits = decode(raw, cfg["anchors_px"], 8)
    assert boxes.shape == (1, 3 * 4 * 2, 4)
    # cell (row 1, col 2), anchor 1
    b = boxes[0, (1 * 4 + 2) * 2 + 1].numpy()
    assert np.allclose(b, [20 - 15, 12 - 5, 20 + 15, 12 + 5])


def test_metrics_count_tp_fp_and_ignored():
    gt = np.array([[100, 100, 140, 112]], float)
    ign = np.array([[300, 300, 310, 304]], float)
    det = np.array([[101, 100, 141, 112], [102, 101, 140, 112], [300, 300, 311, 304], [500, 50, 530, 60]], float)
    lab, matched = match_frame(det, np.array([0.9, 0.8, 0.7, 0.6]), gt, ign)
    # the second box on the matched placard is a false positive (VOC), the one on the
    # ignored placard counts neither way
    assert lab.tolist() == [1, 0, -1, 0] and matched.tolist() == [True]
    assert average_precision(np.array([0.9, 0.6]), np.array([True, False]), 1) == pytest.approx(1.0)
    assert average_precision(np.array([0.9, 0.6]), np.array([False, True]), 1) == pytest.approx(0.5)
    # rows: frame, cls, box, occluded, distance, visible
    rows = np.array([[0, 1, 100, 100, 140, 112, 0, 2.0, 1.0], [0, 1, 300, 300, 310, 304, 0, 6.0, 1.0]], float)
    m = evaluate([(np.array([0.9, 0.6]), det[[0, 3]])], [rows], threshold=0.5)
    assert m["ap50"] == pytest.approx(1.0)
    assert m["recall"] == 1.0 and m["recall_within_3m"] == 1.0 and m["fp_per_100_frames"] == 100.0


def test_a_duplicate_detection_is_a_false_positive_whatever_the_order():
    """VOC: the best-scored box on a placard is its TP; a second one, at IoU >= 0.5 too or
    loose on it, is a FP, and lowers precision and AP."""
    gt = np.array([[100, 100, 140, 112], [200, 100, 240, 112]], float)
    none = np.zeros((0, 4))
    # boxes 0 and 1 at IoU >= 0.5 with placard 0, box 2 loose on it (IoU 0.45)
    det = np.array([[100, 100, 140, 112], [101, 100, 141, 112], [115, 100, 155, 112], [200, 100, 240, 112]], float)
    lab, matched = match_frame(det, np.array([0.6, 0.9, 0.5, 0.8]), gt, none)
    assert lab.tolist() == [0, 1, 0, 1] and matched.all()
    rows = np.array([[0, 1, *g, 0, 2.0, 1.0] for g in gt], float)
    m = evaluate([(np.array([0.6, 0.9, 0.5, 0.8]), det)], [rows], threshold=0.55)
    assert m["recall"] == 1.0 and m["precision"] == pytest.approx(2 / 3)
    assert m["fp_per_100_frames"] == 100.0
    # the duplicates score below both TPs: AP stays 1; above one of them, it drops
    assert m["ap50"] == pytest.approx(1.0)
    m2 = evaluate([(np.array([0.6, 0.9, 0.5, 0.55]), det)], [rows], threshold=0.5)
    assert m2["ap50"] == pytest.approx(0.5 + 0.5 * 2 / 3)


def test_preprocess_downscales_to_the_input():
    x = preprocess(np.full((480, 640, 3), 255, np.uint8))
    assert x.shape == (1, 3, 240, 320) and x.dtype == np.float32 and np.allclose(x, 1.0)
    with pytest.raises(ValueError):
        preprocess(np.zeros((480, 640), np.uint8))


@pytest.fixture(scope="module")
def tiny_set():
    from placard_discovery.training.frames import render_dataset, training_worlds
    worlds = training_worlds(1, seed=3)[:1]
    fs = render_dataset(worlds, [16], seed=3)
    assert not any(n in ("gdc_3ne", "gdc_4") for n in fs.meta["worlds"])
    return fs


def test_the_data_generator_refuses_test_worlds():
    from placard_discovery.training.frames import render_dataset
    from placard_discovery.world import load_world
    with pytest.raises(ValueError, match="never"):
        render_dataset([("gdc_4", lambda: load_world("gdc_4"))], [1], seed=0)


def test_labels_come_from_the_mask(tiny_set):
    fs = tiny_set
    assert fs.images.shape == (16, 240, 320, 3)
    pl = fs.boxes[fs.boxes[:, 1] == 1]
    assert len(pl) >= 4  # aimed frames see placards
    assert np.all(pl[:, 4] > pl[:, 2]) and np.all(pl[:, 5] > pl[:, 3])
    assert np.all((pl[:, 2] >= 0) & (pl[:, 4] <= 640) & (pl[:, 3] >= 0) & (pl[:, 5] <= 480))


def test_other_looks_render_other_appearances_and_concatenate(tiny_set):
    from placard_discovery.training.frames import (concat_framesets, render_dataset,
                                                             training_worlds)
    worlds = training_worlds(1, seed=3)[:1]
    other = render_dataset(worlds, [4], seed=3, appearance=1)
    again = render_dataset(worlds, [4], seed=3, appearance=0)
    assert np.array_equal(again.images, tiny_set.images[:4])   # look 0: the same frames
    assert not np.array_equal(other.images, again.images)        # look 1: another appearance
    both = concat_framesets([tiny_set, other])
    assert len(both) == 20 and both.meta["appearance"] == [0, 1]
    assert np.array_equal(both.frame_boxes(16)[:, 1:], other.frame_boxes(0)[:, 1:])
    assert np.array_equal(both.images[16:], other.images)


def test_slam_building_parts_render_gdc_2_alone_in_looks_of_their_own(tmp_path):
    from placard_discovery.training import frames as dd
    fs = dd.training_set(6, 1, seed=3, cache_dir=tmp_path, looks=1, slam_looks=2, slam_frames=3)
    assert dd.slam_look_ids(1, 2) == [1, 2]
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        "detector_train_6_1_3.npz", "detector_train_slam_3_3_look1.npz", "detector_train_slam_3_3_look2.npz"]
    assert len(fs) == 12 and fs.meta["appearance"] == [0, 1, 2]
    assert fs.meta["frame_look"] == [0] * 6 + [1] * 3 + [2] * 3
    assert fs.meta["frame_world"][6:] == ["gdc_2"] * 6
    # the held-out look is picked by the per-frame lists, which follow a subset
    val = fs.subset([i for i, a in enumerate(fs.meta["frame_look"]) if a == 2])
    assert len(val) == 3 and val.meta["frame_look"] == [2, 2, 2]
    again = dd.training_set(6, 1, seed=3, cache_dir=tmp_path, looks=1, slam_looks=2, slam_frames=3)
    assert np.array_equal(again.images, fs.images)                  # read back from the cache


def test_realistic_parts_see_the_same_poses_through_a_realistic_camera(tiny_set, tmp_path):
    from placard_discovery.training import frames as dd
    worlds = dd.training_worlds(1, seed=3)[:1]
    real = dd.render_dataset(worlds, [4], seed=3, realistic=True)
    ideal = tiny_set.subset(range(4))
    assert np.array_equal(real.boxes, ideal.boxes)           # the poses' labels
    assert real.meta["realistic"] and not tiny_set.meta["realistic"]
    diff = np.abs(real.images.astype(np.int16) - ideal.images.astype(np.int16)).mean(axis=(1, 2, 3))
    assert np.all(diff > 1.0)                                 # every frame through the camera
    fs = dd.training_set(6, 1, seed=3, cache_dir=tmp_path, looks=1, realistic_looks=1)
    assert dd.realistic_look_ids(1, 0, 0, 1) == [1]
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        "detector_train_6_1_3.npz", "detector_train_realistic_6_1_3_look1.npz"]
    assert len(fs) == 9 and fs.meta["frame_look"] == [0] * 6 + [1] * 3
    dd.training_set(6, 1, seed=3, cache_dir=tmp_path, looks=1, realistic_looks=1,
                    realistic_motion_mix="turns")
    assert (tmp_path / "detector_train_realistic_turns_6_1_3_look1.npz").is_file()


def test_motion_mixes_draw_their_shares_and_the_bench_mix_is_unchanged(tmp_path):
    from placard_discovery.training import frames as dd
    rng, old = np.random.default_rng(5), np.random.default_rng(5)
    for _ in range(200):          # the bench's draws as before the mixes (its figures stay comparable)
        kind = int(old.integers(3))
        want = (0.0, 0.0) if kind == 0 else ((float(old.uniform(0.1, 0.5)), 0.0) if kind == 1
                                             else (0.0, float(old.uniform(-0.8, 0.8))))
        assert dd.realistic_motion(rng) == want
    rng = np.random.default_rng(1)
    draws = np.array([dd.realistic_motion(rng, "turns") for _ in range(3000)])
    turning = draws[:, 1] != 0
    assert abs(turning.mean() - 2 / 3) < 0.03 and abs((draws[:, 0] > 0).mean() - 1 / 6) < 0.03
    w = np.abs(draws[turning, 1])
    assert w.min() >= 0.3 and w.max() <= 1.2 and abs(np.median(w) - 0.75) < 0.05
    assert abs((draws[turning, 1] > 0).mean() - 0.5) < 0.04
    with pytest.raises(ValueError, match="one of"):
        dd.training_set(6, 1, seed=3, cache_dir=tmp_path, realistic_looks=1, realistic_motion_mix="spin")


def test_scale_jitter_keeps_boxes_on_their_placards(tiny_set):
    """A box of a zoomed crop, scaled back and matched against its source frame, lands on
    one of the frame's placard boxes."""
    import cv2
    from placard_discovery.training.detector import crop_batch, input_boxes
    rng = np.random.default_rng(0)
    idx = [i for i in range(len(tiny_set)) if len(tiny_set.targets(i)[0])][:4]
    checked = 0
    for _ in range(4):
        xs, tg, _ = crop_batch(tiny_set, idx, rng, (128, 96), aim=1.0, scale=(0.6, 1.6))
        for i, x, boxes in zip(idx, xs, tg):
            src = cv2.cvtColor(tiny_set.images[i], cv2.COLOR_RGB2GRAY).astype(np.float32)
            crop = cv2.cvtColor(np.ascontiguousarray(x.transpose(1, 2, 0)), cv2.COLOR_RGB2GRAY)
            truth = input_boxes(tiny_set, i)[0]
            for x0, y0, x1, y1 in boxes:
                if x1 - x0 < 8 or y1 - y0 < 4:
                    continue
                # the box with a margin, brought back to the source frame's scale
                m = 3
                a0, b0 = int(max(0, x0 - m)), int(max(0, y0 - m))
                a1, b1 = int(min(128, x1 + m)), int(min(96, y1 + m))
                t = crop[b0:b1, a0:a1]
                th, tw = t.shape
                best = None
                for (u0, v0, u1, v1) in truth:
                    s = (u1 - u0) / (x1 - x0)
                    tt = cv2.resize(t, (max(3, round(tw * s)), max(3, round(th * s))))
                    r = cv2.matchTemplate(src, tt, cv2.TM_CCOEFF_NORMED)
                    _, score, _, loc = cv2.minMaxLoc(r)
                    err = abs(loc[0] + (x0 - a0) * s - u0) + abs(loc[1] + (y0 - b0) * s - v0)
                    best = err if best is None else min(best, err)
                assert best is not None and best < 3.0
                checked += 1
    assert checked >= 4


def test_a_short_training_lowers_the_loss(tiny_set):
    import torch
    from placard_discovery.training.detector import crop_batch, input_boxes, train, yolo_loss
    wh = []
    for i in range(len(tiny_set)):
        t, _ = input_boxes(tiny_set, i)
        wh += [(b[2] - b[0], b[3] - b[1]) for b in t]
    cfg = default_config(kmeans_anchors(np.array(wh), 2, seed=0).tolist())
    anchors = np.array(cfg["anchors_px"])
    # a fixed batch of crops of the training frames, scored before and after training
    xs, tg, ig = crop_batch(tiny_set, np.arange(len(tiny_set)), np.random.default_rng(5), jitter=False)
    assert sum(len(t) for t in tg) >= 3

    def loss_of(net):
        net.train()  # batch statistics: 50 steps are too few for batch norm's running means
        with torch.no_grad():
            return float(yolo_loss(net(torch.from_numpy(xs)), anchors, tg, ig)["total"])

    torch.manual_seed(0)
    before = loss_of(build_model(cfg))
    net, hist = train(tiny_set, cfg, epochs=25, batch=8, lr=5e-3, seed=0, desc="test train")
    assert len(hist) == 50
    after = loss_of(net)
    assert after < 0.8 * before, (before, after)


def test_committed_weights_detect_a_placard_in_a_fresh_frame(placard_view):
    import torch
    ckpt = torch.load(Detector.default_path(), map_location="cpu", weights_only=True)
    assert set(ckpt) >= {"state_dict", "config"}
    assert Detector.default_path().stat().st_size <= 20 * 2 ** 20
    rgb, gt = placard_view
    for det in (Detector.load(threads=2), Detector.load(threads=2, verifier=None)):
        dets = det.detect(rgb)
        assert dets, "no detection"
        assert box_iou(np.array([d.box for d in dets]), gt).max() >= 0.5


def test_held_out_split_keeps_whole_worlds_and_the_last_slam_look():
    from types import SimpleNamespace
    from placard_discovery.training.frames import held_out_split
    worlds = [f"office_{k}" for k in range(20)] + ["gdc_2"]
    frames = [("office_0", 0), ("office_1", 0), ("office_10", 2), ("gdc_2", 3), ("gdc_2", 8), ("office_1", 11)]
    fs = SimpleNamespace(meta={"worlds": worlds, "frame_world": [w for w, _ in frames],
                               "frame_look": [a for _, a in frames]})
    held, val_worlds, val_look = held_out_split(fs, looks=3, slam_looks=6)
    assert val_worlds == {"office_0", "office_10"} and val_look == 8
    assert held == [True, False, True, False, True, False]
    held, _, val_look = held_out_split(fs, looks=3, slam_looks=1)   # one SLAM part: kept for training
    assert val_look is None and held == [True, False, True, False, False, False]
