"""The passive placard detector on frames of the test worlds gdc_3ne and gdc_4.

Frames: rendered by placard_discovery.training.frames.test_set (half per
world, fixed seeds; 60% aimed at a placard or distractor from 0.6-4.5 m and up to 70 deg
off its normal, 40% uniform free poses), labelled from the ground-truth mask; the test
worlds are never in the training data. Accuracy (placard_discovery.perception.
detector_metrics): ap50 over placards >= 12 px high (640 x 480 px) and at least half
visible; precision, recall (same population), fp_per_100_frames and recall_within_3m
(placards within 3 m, >= 8 px high, at least half visible) at the model's operating
threshold. The shipped detector is the net and its second-look verifier
(models/verifier.pt); the net alone, at its own operating threshold, is measured on the
same frames in the same run (``net_alone``). Time: Detector.detect on the 640 x 480
frames (the downscale to 320 x 240, the net, decoding, NMS, and the verifier's crops,
net and NMS) with ``--threads`` torch threads, median over the frames.
"""

from __future__ import annotations

import time

import numpy as np

DESCRIPTION = "YOLOv2-style placard detector: AP50, recall, FP/100 frames, ms on gdc_3ne + gdc_4"


def add_arguments(parser) -> None:
    parser.add_argument("--frames", type=int, default=600, help="test frames, half per world (default: 600)")
    parser.add_argument("--weights", default=None, help="detector weights (default: models/detector.pt)")
    parser.add_argument("--verifier", default="default",
                        help="verifier weights (default: models/verifier.pt; 'none': the net alone)")
    parser.add_argument("--threads", type=int, default=2, help="torch threads (default: 2)")
    parser.add_argument("--timing-frames", type=int, default=200, help="frames timed (default: 200)")
    parser.add_argument("--figure", default=None, metavar="PNG",
                        help="also draw the placards within 3 m that the net alone missed and the "
                             "second look found, and the shipped detector's misses and false ones")
    parser.add_argument("--cache", default=None,
                        help="rendered-frame cache folder (default: results/detector/cache)")


def models(args) -> dict:
    """The model files this benchmark loads (their hashes go into the JSON's provenance)."""
    from placard_discovery.evaluation.provenance import model_paths
    return model_paths(args.weights, args.verifier, use_segmenter=False)


def run(args) -> dict:
    from tqdm import tqdm

    from placard_discovery.paths import SOURCE_ROOT
    from placard_discovery.perception.detector import Detector
    from placard_discovery.training.frames import test_set
    from placard_discovery.evaluation.detector_metrics import detections_at_floor, evaluate

    if args.frames < 2:
        from placard_discovery.cli import UsageError
        raise UsageError("bench detector: --frames must be >= 2")
    cache = args.cache or str(SOURCE_ROOT / "results" / "detector" / "cache")
    fs = test_set(args.frames, seed=1000 + args.seed, cache_dir=cache, full_res=True)
    rows = [fs.frame_boxes(i) for i in range(len(fs))]
    names = np.array(fs.meta["frame_world"])
    shipped = Detector.load(args.weights, threads=args.threads, verifier=args.verifier)
    net_alone = Detector.load(args.weights, threads=args.threads, verifier=None)

    def accuracy(det):
        dets = detections_at_floor(det, fs.images, fs.source_size, floor=0.05, progress=True)
        m = evaluate(dets, rows, det.score_threshold)
        per_world = {}
        for w in sorted(set(names)):
            idx = np.where(names == w)[0]
            per_world[w] = _rounded(evaluate([dets[i] for i in idx], [rows[i] for i in idx], det.score_threshold))
        return m, per_world, dets

    m, per_world, dets = accuracy(shipped)
    m0, per_world0, dets0 = accuracy(net_alone) if shipped.verifier is not None else (m, per_world, dets)
    if args.figure:
        _figure(args.figure, fs, names, rows, dets, shipped.score_threshold, dets0, net_alone.score_threshold)
    n_t = min(args.timing_frames, len(fs))
    for i in range(5):   # warm-up (oneDNN primitive creation)
        shipped.detect(fs.images[i])
        net_alone.detect(fs.images[i])
    # the reference of notes/measured-here.md (a 9-layer stride-32 conv net, width 16, ~0.44 M
    # parameters, ~13 ms at 320 x 240 with 2 threads on an idle machine), timed interleaved
    # with the detector in the same run, so a loaded machine shows in both
    import torch
    ref = _reference_net().eval()
    x_ref = torch.zeros((1, 3, shipped.input_size[1], shipped.input_size[0]))
    ms, ms_net, ms_ref = [], [], []
    for i in tqdm(range(n_t), desc="time", unit="frame"):
        for det, out in ((shipped, ms), (net_alone, ms_net)):
            t0 = time.perf_counter()
            det.detect(fs.images[i])
            out.append((time.perf_counter() - t0) * 1e3)
        t0 = time.perf_counter()
        with torch.inference_mode():
            ref(x_ref)
        ms_ref.append((time.perf_counter() - t0) * 1e3)
    n_pl = int(np.sum(fs.boxes[:, 1] == 1))
    return {"frames": len(fs), **_rounded({k: m[k] for k in ("ap50", "precision", "recall", "recall_within_3m",
                                                            "fp_per_100_frames")}),
            "ms_median": round(float(np.median(ms)), 2), "ms_p90": round(float(np.percentile(ms, 90)), 2),
            "ms_median_reference_9layer_w16": round(float(np.median(ms_ref)), 2),
            "reference_params": int(sum(p.numel() for p in ref.parameters())),
            "input": f"{shipped.input_size[0]}x{shipped.input_size[1]} from {fs.source_size[0]}x{fs.source_size[1]}"
                     f"{', verifier on 48x48 crops of the full frame' if shipped.verifier is not None else ''}, "
                     f"{args.threads} threads",
            "threshold": shipped.score_threshold, "placards_ap": m["placards_ap"],
            "placards_within_3m": m["placards_within_3m"], "placard_rows": n_pl,
            "distractor_rows": int(np.sum(fs.boxes[:, 1] == 2)), "per_world": per_world,
            "net_alone": {**_rounded({k: m0[k] for k in ("ap50", "precision", "recall", "recall_within_3m",
                                                        "fp_per_100_frames")}),
                          "threshold": net_alone.score_threshold,
                          "ms_median": round(float(np.median(ms_net)), 2), "per_world": per_world0}}


def _figure(path, fs, names, rows, dets, thr, dets0, thr0, per_kind: int = 8) -> None:
    """A gallery of 640 x 480 crops: placards within 3 m the net alone missed and the
    shipped detector found (green: its box; the net's best score -> the shipped one), then
    the shipped detector's misses (red: ground truth) and false detections (red)."""
    import cv2
    from placard_discovery.perception.detector import box_iou
    from placard_discovery.training.frames import CLASS_PLACARD, MIN_BOX_HEIGHT_PX
    rescued, missed, false = [], [], []
    for i, r in enumerate(rows):
        p = r[(r[:, 1] == CLASS_PLACARD) & (r[:, 5] - r[:, 3] >= MIN_BOX_HEIGHT_PX) & (r[:, 8] >= 0.5)
              & (r[:, 7] <= 3.0)]
        (s, b), (s0, b0) = dets[i], dets0[i]
        b, s, b0_op = b[s >= thr], s[s >= thr], b0[s0 >= thr0]
        for g in p[:, 2:6]:
            hit = len(b) > 0 and box_iou(g[None], b)[0].max() >= 0.5
            hit0 = len(b0_op) > 0 and box_iou(g[None], b0_op)[0].max() >= 0.5
            net_txt = f"net {s0[int(np.argmax(box_iou(g[None], b0)[0]))]:.2f}" if len(b0) else "net -"
            if hit and not hit0:
                j = int(np.argmax(box_iou(g[None], b)[0]))
                rescued.append((i, g, b[j], f"{net_txt} -> {s[j]:.2f}", (0, 200, 0)))
            elif not hit:
                missed.append((i, g, g, f"missed ({net_txt})", (230, 0, 0)))
        placards = r[r[:, 1] == CLASS_PLACARD, 2:6]
        for k, bb in enumerate(b):
            if not len(placards) or box_iou(bb[None], placards)[0].max() < 0.3:
                false.append((i, bb, bb, f"false {s[k]:.2f}", (230, 0, 0)))
    tiles = []
    for i, g, box, text, colour in rescued[:per_kind] + missed[:per_kind] + false[:per_kind]:
        cx, cy = (g[0] + g[2]) / 2, (g[1] + g[3]) / 2
        half = max(40.0, 1.5 * max(g[2] - g[0], g[3] - g[1]))
        x0, y0 = int(np.clip(cx - half, 0, 640 - 2 * half)), int(np.clip(cy - half, 0, 480 - 2 * half))
        crop = fs.images[i][y0:y0 + int(2 * half), x0:x0 + int(2 * half)].copy()
        sc = 160 / crop.shape[0]
        tile = cv2.resize(crop, (160, 160), interpolation=cv2.INTER_LINEAR)
        q = ((np.asarray(box) - [x0, y0, x0, y0]) * sc).round().astype(int)
        cv2.rectangle(tile, (q[0], q[1]), (q[2], q[3]), colour, 1)
        cv2.putText(tile, f"{names[i]} f{i}", (3, 11), cv2.FONT_HERSHEY_SIMPLEX, 0.33, (255, 255, 0), 1)
        cv2.putText(tile, text, (3, 154), cv2.FONT_HERSHEY_SIMPLEX, 0.33, (255, 255, 0), 1)
        tiles.append(tile)
    if not tiles:
        return
    cols = 8
    while len(tiles) % cols:
        tiles.append(np.zeros_like(tiles[0]))
    grid = np.vstack([np.hstack(tiles[k:k + cols]) for k in range(0, len(tiles), cols)])
    cv2.imwrite(str(path), cv2.cvtColor(grid, cv2.COLOR_RGB2BGR))


def _rounded(d: dict) -> dict:
    return {k: (round(v, 4) if isinstance(v, float) else v) for k, v in d.items()}


def _reference_net():
    """The timing reference: 9 conv layers (3x3, batch norm folded away, leaky ReLU),
    width 16 doubling to 128, then 224 and 32, five 2x2 max-pools to stride 32, ~0.44 M parameters."""
    import torch.nn as nn
    ch = [3, 16, 32, 64, 128, 224]
    layers = []
    for a, b in zip(ch[:-1], ch[1:]):
        layers += [nn.Conv2d(a, b, 3, padding=1), nn.LeakyReLU(0.1), nn.MaxPool2d(2)]
    layers += [nn.Conv2d(224, 32, 3, padding=1), nn.LeakyReLU(0.1),
               nn.Conv2d(32, 32, 3, padding=1), nn.LeakyReLU(0.1),
               nn.Conv2d(32, 32, 3, padding=1), nn.LeakyReLU(0.1), nn.Conv2d(32, 15, 1)]
    return nn.Sequential(*layers)
