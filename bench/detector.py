"""The passive placard detector on frames of the test worlds gdc_3ne and gdc_4 (issue 7).

Frames: rendered by placard_discovery.perception.detector_data.test_set (half per
world, fixed seeds; 60% aimed at a placard or distractor from 0.6-4.5 m and up to 70 deg
off its normal, 40% uniform free poses), labelled from the ground-truth mask; the test
worlds are never in the training data. Accuracy (placard_discovery.perception.
detector_metrics): ap50 over placards >= 12 px high (640 x 480 px) and at least half
visible; precision, recall (same population), fp_per_100_frames and recall_within_3m
(placards within 3 m, >= 8 px high, at least half visible) at the model's operating
threshold. Time: Detector.detect on 640 x 480 frames (the downscale to 320 x 240,
the net, decoding and NMS) with ``--threads`` torch threads, median over the frames.
"""

from __future__ import annotations

import time

import numpy as np

DESCRIPTION = "YOLOv2-style placard detector: AP50, recall, FP/100 frames, ms on gdc_3ne + gdc_4 (issue 7)"


def add_arguments(parser) -> None:
    parser.add_argument("--frames", type=int, default=600, help="test frames, half per world (default: 600)")
    parser.add_argument("--weights", default=None, help="detector weights (default: models/detector.pt)")
    parser.add_argument("--threads", type=int, default=2, help="torch threads (default: 2)")
    parser.add_argument("--timing-frames", type=int, default=200, help="frames timed (default: 200)")
    parser.add_argument("--cache", default=None,
                        help="rendered-frame cache folder (default: results/detector/cache)")


def run(args) -> dict:
    import cv2
    from tqdm import tqdm

    from placard_discovery.paths import SOURCE_ROOT
    from placard_discovery.perception.detector import Detector
    from placard_discovery.perception.detector_data import test_set
    from placard_discovery.perception.detector_metrics import detections_at_floor, evaluate

    if args.frames < 2:
        from placard_discovery.cli import UsageError
        raise UsageError("bench detector: --frames must be >= 2")
    cache = args.cache or str(SOURCE_ROOT / "results" / "detector" / "cache")
    fs = test_set(args.frames, seed=1000 + args.seed, cache_dir=cache)
    det = Detector.load(args.weights, threads=args.threads)
    dets = detections_at_floor(det, fs.images, fs.source_size, floor=0.05, progress=True)
    rows = [fs.frame_boxes(i) for i in range(len(fs))]
    m = evaluate(dets, rows, det.score_threshold)
    per_world = {}
    names = np.array(fs.meta["frame_world"])
    for w in sorted(set(names)):
        idx = np.where(names == w)[0]
        per_world[w] = evaluate([dets[i] for i in idx], [rows[i] for i in idx], det.score_threshold)
    # timing: full 640 x 480 frames through detect() (the content does not change the cost
    # of the net; the stored 320 x 240 frames are brought back to the camera's size)
    n_t = min(args.timing_frames, len(fs))
    big = [cv2.resize(fs.images[i], tuple(fs.source_size), interpolation=cv2.INTER_LINEAR) for i in range(n_t)]
    for im in big[:5]:
        det.detect(im)  # warm-up (oneDNN primitive creation)
    # the reference of notes/measured-here.md (a 9-layer stride-32 conv net, width 16, ~0.44 M
    # parameters, ~13 ms at 320 x 240 with 2 threads on an idle machine), timed interleaved
    # with the detector in the same run, so a loaded machine shows in both
    import torch
    ref = _reference_net().eval()
    ms, ms_ref = [], []
    for im in tqdm(big, desc="time", unit="frame"):
        t0 = time.perf_counter()
        det.detect(im)
        ms.append((time.perf_counter() - t0) * 1e3)
        x = torch.from_numpy(np.ascontiguousarray(fs.images[0].transpose(2, 0, 1)[None], np.float32))
        t0 = time.perf_counter()
        with torch.inference_mode():
            ref(x)
        ms_ref.append((time.perf_counter() - t0) * 1e3)
    n_pl = int(np.sum(fs.boxes[:, 1] == 1))
    return {"frames": len(fs), "ap50": round(m["ap50"], 4), "precision": round(m["precision"], 4),
            "recall": round(m["recall"], 4), "recall_within_3m": round(m["recall_within_3m"], 4),
            "fp_per_100_frames": round(m["fp_per_100_frames"], 3), "ms_median": round(float(np.median(ms)), 2),
            "ms_p90": round(float(np.percentile(ms, 90)), 2),
            "ms_median_reference_9layer_w16": round(float(np.median(ms_ref)), 2),
            "reference_params": int(sum(p.numel() for p in ref.parameters())),
            "input": f"{det.input_size[0]}x{det.input_size[1]} from {fs.source_size[0]}x{fs.source_size[1]}, "
                     f"{args.threads} threads",
            "threshold": det.score_threshold, "placards_ap": m["placards_ap"],
            "placards_within_3m": m["placards_within_3m"], "placard_rows": n_pl,
            "distractor_rows": int(np.sum(fs.boxes[:, 1] == 2)),
            "per_world": {w: {k: (round(v, 4) if isinstance(v, float) else v) for k, v in d.items()}
                          for w, d in per_world.items()}}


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
