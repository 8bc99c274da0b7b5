"""``placard-discovery train detector [--quick]``: train the YOLOv2-style placard detector
(:mod:`~placard_discovery.perception.detector`) from scratch on rendered frames
(:mod:`~placard_discovery.training.frames`) and save ``models/detector.pt``.

YOLOv2 training as Redmon & Farhadi describe it, sized for 2 CPU cores: anchors from
k-means over the training boxes; each target box is assigned to the cell holding its
centre and the anchor of best shape IoU; box terms (BCE on the sigmoid centre offsets,
smooth L1 on the log size ratios) on assigned anchors only; objectness on all anchors
except those whose prediction overlaps a target or an ignored placard by IoU > 0.5 (the
"ignore" rule), as a focal loss (Lin et al. 2017; the grid is ~3,600 anchors to ~1
placard) normalised by the number of targets. The net is fully convolutional, so it
trains on random 128 x 96 crops of the 320 x 240 frames (70% around a placard or a
distractor, frames with a placard drawn twice as often), 6x cheaper than whole frames;
validation and the operating threshold use whole frames of held-out worlds and of gdc_2
in a held-out look. Seeded (numpy, torch), single-threaded data, tqdm progress, loss
curve PNG.
"""

from __future__ import annotations

import json
import math
import time
from pathlib import Path
from typing import TYPE_CHECKING, Dict, List

import numpy as np

if TYPE_CHECKING:   # torch is imported where it is used (training only)
    import torch

from placard_discovery.perception.detector import (STRIDE, Detector, build_model, decode,
                                                   default_config, kmeans_anchors, save_checkpoint)
from placard_discovery.training.frames import MOTION_MIXES, FrameSet


def add_arguments(p) -> None:
    p.add_argument("--quick", action="store_true",
                   help="a tiny run (2 worlds, 60 frames, 3 epochs) to results/detector/quick/")
    p.add_argument("--frames", type=int, default=4500, help="training frames to render (default: 4500)")
    p.add_argument("--worlds", type=int, default=40, help="procedural training worlds (default: 40; + gdc_2)")
    p.add_argument("--looks", type=int, default=3,
                   help="appearances per training world: the first over --frames, each other "
                        "over --frames/2 with 30%% of them in gdc_2 (default: 3)")
    p.add_argument("--slam-looks", type=int, default=6,
                   help="parts in the SLAM-map training building (gdc_2) alone, a look each; "
                        "the last is held out for validation (default: 6)")
    p.add_argument("--slam-frames", type=int, default=1125,
                   help="frames per SLAM-building part (default: 1125)")
    p.add_argument("--ragged-looks", type=int, default=2,
                   help="parts of --frames/2 frames over SLAM-map-like copies of the procedural "
                        "offices (rotated against the grid, ragged walls), a look each (default: 2)")
    p.add_argument("--realistic-looks", type=int, default=0,
                   help="more parts of frames/2 frames over the training worlds, each frame "
                        "through a realistic camera drawn per frame (motion blur, auto-exposure, "
                        "gain noise, rectified distortion, JPEG; default: 0)")
    p.add_argument("--realistic-motion", choices=tuple(MOTION_MIXES), default="bench",
                   help="the robot's motion in the realistic parts: 'bench' as the robustness "
                        "bench's realistic row (a third each still, driving, turning up to "
                        "0.8 rad/s), 'turns' two thirds turning at 0.3-1.2 rad/s (default: bench)")
    p.add_argument("--jobs", type=int, default=2, help="processes rendering the looks (default: 2)")
    p.add_argument("--width", type=int, default=16, help="network width (default: 16)")
    p.add_argument("--epochs", type=int, default=30, help="epochs (default: 30)")
    p.add_argument("--crop", default="128x96", help="training crop WxH of the 320x240 frames (default: 128x96)")
    p.add_argument("--batch", type=int, default=32, help="batch size (default: 32)")
    p.add_argument("--lr", type=float, default=3e-3, help="peak learning rate, AdamW (default: 3e-3)")
    p.add_argument("--anchors", type=int, default=3, help="k-means anchors (default: 3)")
    p.add_argument("--threads", type=int, default=2, help="torch threads (default: 2)")
    p.add_argument("--seed", type=int, default=0, help="seed of data and training (default: 0)")
    p.add_argument("--cache", default=None, help="rendered-frame cache folder (default: results/detector/cache)")
    p.add_argument("--out", default=None, help="weights (default: models/detector.pt; --quick: results/detector/quick/detector.pt)")
    p.add_argument("--max-minutes", type=float, default=0.0,
                   help="stop after this many minutes of training, keeping the schedule's end (0: no limit)")


# ---------------------------------------------------------------- targets and loss
def build_targets(targets: List[np.ndarray], ignored: List[np.ndarray], anchors: np.ndarray,
                  grid_wh, stride: int = STRIDE):
    """Per batch: assignment arrays for the loss. ``targets[i]``/``ignored[i]`` (K, 4) boxes
    of image i in input px. Returns (batch idx, flat anchor idx, target (tx, ty, log w/a,
    log h/a)) of the assigned anchors, and the list of all boxes per image for the ignore
    rule."""
    gw, gh = grid_wh
    na = len(anchors)
    bi, ai, tv = [], [], []
    for i, boxes in enumerate(targets):
        for x0, y0, x1, y1 in boxes:
            w, h = max(x1 - x0, 1.0), max(y1 - y0, 1.0)
            cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
            col, row = int(np.clip(cx // stride, 0, gw - 1)), int(np.clip(cy // stride, 0, gh - 1))
            inter = np.minimum(anchors[:, 0], w) * np.minimum(anchors[:, 1], h)
            a = int(np.argmax(inter / (anchors[:, 0] * anchors[:, 1] + w * h - inter)))
            bi.append(i)
            ai.append((row * gw + col) * na + a)
            tv.append([np.clip(cx / stride - col, 1e-3, 1 - 1e-3), np.clip(cy / stride - row, 1e-3, 1 - 1e-3),
                       math.log(w / anchors[a, 0]), math.log(h / anchors[a, 1])])
    return (np.array(bi, int), np.array(ai, int), np.array(tv, np.float32).reshape(-1, 4),
            [np.concatenate([t.reshape(-1, 4), g.reshape(-1, 4)]) for t, g in zip(targets, ignored)])


def yolo_loss(raw, anchors: np.ndarray, targets, ignored, stride: int = STRIDE,
              gamma: float = 2.0, alpha: float = 0.25, ignore_iou: float = 0.5) -> Dict[str, "torch.Tensor"]:
    """The loss of one batch (see module doc): {"total", "obj", "box"}."""
    import torch
    import torch.nn.functional as F
    n, _, gh, gw = raw.shape
    na = len(anchors)
    boxes, logits = decode(raw, anchors.tolist(), stride)
    bi, ai, tv, all_boxes = build_targets(targets, ignored, anchors, (gw, gh), stride)
    obj_t = torch.zeros_like(logits)
    weight = torch.ones_like(logits)
    with torch.no_grad():
        for i, b in enumerate(all_boxes):
            if len(b) == 0:
                continue
            gb = torch.as_tensor(b, dtype=boxes.dtype)
            p = boxes[i]
            ix = (torch.minimum(p[:, None, 2], gb[None, :, 2]) - torch.maximum(p[:, None, 0], gb[None, :, 0])).clamp(min=0)
            iy = (torch.minimum(p[:, None, 3], gb[None, :, 3]) - torch.maximum(p[:, None, 1], gb[None, :, 1])).clamp(min=0)
            inter = ix * iy
            area_p = (p[:, 2] - p[:, 0]) * (p[:, 3] - p[:, 1])
            area_g = (gb[:, 2] - gb[:, 0]) * (gb[:, 3] - gb[:, 1])
            iou = inter / (area_p[:, None] + area_g[None, :] - inter + 1e-9)
            weight[i][iou.max(1).values > ignore_iou] = 0.0
        # anchors of ignored placards' own cells: no objectness either way
        ib, ia, _, _ = build_targets([g.reshape(-1, 4) for g in ignored], [np.zeros((0, 4))] * n,
                                     anchors, (gw, gh), stride)
        if len(ib):
            weight[torch.as_tensor(ib), torch.as_tensor(ia)] = 0.0
    npos = max(1, len(bi))
    if len(bi):
        bt, at = torch.as_tensor(bi), torch.as_tensor(ai)
        obj_t[bt, at] = 1.0
        weight[bt, at] = 1.0
    prob = torch.sigmoid(logits)
    ce = F.binary_cross_entropy_with_logits(logits, obj_t, reduction="none")
    p_t = prob * obj_t + (1 - prob) * (1 - obj_t)
    a_t = alpha * obj_t + (1 - alpha) * (1 - obj_t)
    obj = (a_t * (1 - p_t) ** gamma * ce * weight).sum() / npos
    if len(bi):
        r = raw.view(n, na, 5, gh, gw).permute(0, 3, 4, 1, 2).reshape(n, -1, 5)[bt, at]
        t = torch.as_tensor(tv)
        box = (F.binary_cross_entropy_with_logits(r[:, :2], t[:, :2], reduction="sum")
               + F.smooth_l1_loss(r[:, 2:4], t[:, 2:4], reduction="sum", beta=0.1) * 2.0) / npos
    else:
        box = raw.sum() * 0.0
    return {"total": obj + box, "obj": obj, "box": box}


# ---------------------------------------------------------------- data
def distractor_boxes(fs: FrameSet, i: int) -> np.ndarray:
    """Distractor boxes of frame i in input px (hard negatives to aim crops at)."""
    from placard_discovery.training.frames import CLASS_DISTRACTOR
    b = fs.frame_boxes(i)
    b = b[b[:, 1] == CLASS_DISTRACTOR, 2:6]
    s = np.array([fs.images.shape[2] / fs.source_size[0], fs.images.shape[1] / fs.source_size[1]] * 2, np.float32)
    return b * s


def epoch_order(fs: FrameSet, rng: np.random.Generator, positive_weight: float = 2.0) -> np.ndarray:
    """len(fs) frame indices for one epoch, frames with a placard target drawn
    ``positive_weight`` times as often as the others."""
    has = np.array([len(fs.targets(i)[0]) > 0 for i in range(len(fs))], bool)
    p = np.where(has, positive_weight, 1.0)
    return rng.choice(len(fs), size=len(fs), replace=True, p=p / p.sum())


def input_boxes(fs: FrameSet, i: int):
    """(targets, ignored) of frame i in input px."""
    sx = fs.images.shape[2] / fs.source_size[0]
    sy = fs.images.shape[1] / fs.source_size[1]
    s = np.array([sx, sy, sx, sy], np.float32)
    t, g = fs.targets(i)
    return t * s, g * s


def crop_batch(fs: FrameSet, idx, rng: np.random.Generator, crop_wh=(128, 96), aim: float = 0.7,
               jitter: bool = True, scale=(0.75, 1.33)):
    """Images (B, 3, ch, cw) float32 and boxes for random crops of frames ``idx``: a window
    of (cw, ch) / s with s log-uniform in ``scale`` (placards nearer or farther than
    rendered), resized to (cw, ch)."""
    import cv2
    cw, ch = crop_wh
    H, W = fs.images.shape[1:3]
    xs = np.empty((len(idx), 3, ch, cw), np.float32)
    tg, ig = [], []
    for k, i in enumerate(idx):
        t, g = input_boxes(fs, int(i))
        s = math.exp(rng.uniform(math.log(scale[0]), math.log(scale[1]))) if jitter else 1.0
        sw, sh = min(W, int(round(cw / s))), min(H, int(round(ch / s)))
        signs = np.concatenate([t, distractor_boxes(fs, int(i))])
        if len(signs) and rng.random() < aim:
            b = signs[int(rng.integers(len(signs)))]
            cx = rng.uniform(b[2] - sw + 8, b[0] - 8) if b[2] - b[0] < sw - 16 else (b[0] + b[2]) / 2 - sw / 2
            cy = rng.uniform(b[3] - sh + 8, b[1] - 8) if b[3] - b[1] < sh - 16 else (b[1] + b[3]) / 2 - sh / 2
            x0 = int(np.clip(round(cx), 0, W - sw))
            y0 = int(np.clip(round(cy), 0, H - sh))
        else:
            x0, y0 = int(rng.integers(0, W - sw + 1)), int(rng.integers(0, H - sh + 1))
        im = fs.images[int(i), y0:y0 + sh, x0:x0 + sw]
        if (sw, sh) != (cw, ch):
            im = cv2.resize(im, (cw, ch), interpolation=cv2.INTER_AREA if sw > cw else cv2.INTER_LINEAR)
        im = im.astype(np.float32) * (1.0 / 255.0)
        if jitter:
            im = (im - 0.5) * rng.uniform(0.7, 1.3) + 0.5 + rng.uniform(-0.12, 0.12)
            im = im * rng.uniform(0.9, 1.1, size=3)
            im = np.clip(im, 0.0, 1.0)
        xs[k] = im.transpose(2, 0, 1)
        off = np.array([x0, y0, x0, y0], np.float32)
        fac = np.array([cw / sw, ch / sh, cw / sw, ch / sh], np.float32)
        lim = np.array([cw, ch, cw, ch], np.float32)

        def clip(b):
            return np.clip((b - off) * fac, 0, lim)

        tc = clip(t)
        # a target cut by the crop to under half its area is ignored rather than learnt
        keep = ((tc[:, 2] - tc[:, 0]) * (tc[:, 3] - tc[:, 1])
                >= 0.5 * (t[:, 2] - t[:, 0]) * (t[:, 3] - t[:, 1]) * fac[0] * fac[1]) & (tc[:, 3] - tc[:, 1] >= 3)
        gc = np.concatenate([clip(g), tc[~keep]])
        gc = gc[(gc[:, 2] > gc[:, 0]) & (gc[:, 3] > gc[:, 1])]
        tg.append(tc[keep])
        ig.append(gc)
    return xs, tg, ig


# ---------------------------------------------------------------- training
def train(train_fs: FrameSet, config: dict, epochs: int, batch: int, lr: float, seed: int,
          max_minutes: float = 0.0, desc: str = "train detector", crop_wh=(128, 96)):
    """Train a fresh net on ``train_fs``; returns (net, history of per-step losses)."""
    import torch
    from tqdm import tqdm
    torch.manual_seed(seed)
    rng = np.random.default_rng([seed, 0x7A1])
    net = build_model(config)
    opt = torch.optim.AdamW(net.parameters(), lr=lr, weight_decay=5e-4)
    anchors = np.array(config["anchors_px"], float)
    steps_per_epoch = max(1, len(train_fs) // batch)
    total = epochs * steps_per_epoch
    lr_at = warmup_cosine(lr, total)
    history: List[dict] = []
    t0 = time.perf_counter()
    step = 0
    net.train()
    with tqdm(total=total, desc=desc, unit="step", dynamic_ncols=True) as bar:
        for epoch in range(epochs):
            order = epoch_order(train_fs, rng)
            for s in range(steps_per_epoch):
                for gparam in opt.param_groups:
                    gparam["lr"] = lr_at(step)
                xs, tg, ig = crop_batch(train_fs, order[s * batch:(s + 1) * batch], rng, crop_wh)
                raw = net(torch.from_numpy(xs))
                loss = yolo_loss(raw, anchors, tg, ig, int(config["stride"]))
                opt.zero_grad(set_to_none=True)
                loss["total"].backward()
                torch.nn.utils.clip_grad_norm_(net.parameters(), 10.0)
                opt.step()
                history.append({"step": step, "epoch": epoch, **{k: float(v.detach()) for k, v in loss.items()}})
                step += 1
                bar.update(1)
                bar.set_postfix(loss=f"{np.mean([h['total'] for h in history[-50:]]):.3f}", epoch=epoch)
            if max_minutes and (time.perf_counter() - t0) / 60 > max_minutes:
                tqdm.write(f"train detector: stopping after epoch {epoch} ({max_minutes} min budget)")
                break
    net.eval()
    return net, history


def choose_threshold(detector: Detector, val_fs: FrameSet) -> dict:
    """Operating threshold on held-out frames: the score of best F1
    (:func:`~placard_discovery.evaluation.detector_metrics.best_f1_threshold`), with its
    validation metrics and the curve."""
    from placard_discovery.evaluation.detector_metrics import best_f1_threshold, detections_at_floor
    dets = detections_at_floor(detector, val_fs.images, val_fs.source_size, floor=0.05)
    return best_f1_threshold(dets, [val_fs.frame_boxes(i) for i in range(len(val_fs))])


def warmup_cosine(lr: float, total: int):
    """Learning rate of each step: linear warm-up over min(200, total / 10) steps, then
    cosine down to 1 % of ``lr``."""
    warm = min(200, total // 10)

    def lr_at(step: int) -> float:
        if step < warm:
            return lr * (step + 1) / warm
        return lr * 0.5 * (1 + math.cos(math.pi * (step - warm) / max(1, total - warm))) + lr * 0.01
    return lr_at


def save_loss_curve(history: List[dict], path: Path, keys=("total", "obj", "box"),
                    title: str = "placard detector training") -> Path:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    steps = np.array([h["step"] for h in history])
    fig, ax = plt.subplots(figsize=(6, 3.5), dpi=100)
    for key in keys:
        v = np.array([h[key] for h in history])
        k = max(1, len(v) // 100)
        sm = np.convolve(v, np.ones(k) / k, mode="valid")
        ax.plot(steps[:len(sm)] + k // 2, sm, label=key)
    ax.set_xlabel("step")
    ax.set_ylabel("loss (moving mean)")
    ax.set_yscale("log")
    ax.set_title(title)
    ax.legend()
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path)
    plt.close(fig)
    return path


def main(args) -> int:
    import torch
    from placard_discovery.paths import SOURCE_ROOT, data_path
    from placard_discovery.training import frames as dd
    torch.set_num_threads(max(1, int(args.threads)))
    results = SOURCE_ROOT / "results" / "detector"
    cache = Path(args.cache) if args.cache else results / "cache"
    if args.quick:
        frames, worlds, epochs, looks, slam_looks, ragged_looks, realistic_looks = 60, 2, 3, 1, 0, 0, 0
        out = Path(args.out) if args.out else results / "quick" / "detector.pt"
    else:
        frames, worlds, epochs, looks = args.frames, args.worlds, args.epochs, args.looks
        slam_looks, ragged_looks, realistic_looks = args.slam_looks, args.ragged_looks, args.realistic_looks
        out = Path(args.out) if args.out else data_path("models", "detector.pt")
    t0 = time.perf_counter()
    fs = dd.training_set(frames, worlds, args.seed, cache_dir=cache, looks=looks, jobs=args.jobs,
                         slam_looks=slam_looks, slam_frames=args.slam_frames, ragged_looks=ragged_looks,
                         realistic_looks=realistic_looks, realistic_motion_mix=args.realistic_motion)
    render_s = time.perf_counter() - t0
    held, val_worlds, val_look = dd.held_out_split(fs, looks, slam_looks)
    world_names = fs.meta["worlds"]
    val_idx = [i for i, h in enumerate(held) if h]
    train_idx = [i for i, h in enumerate(held) if not h]
    train_fs, val_fs = fs.subset(train_idx), fs.subset(val_idx)
    del fs   # ~4 GB of frames at the defaults: keep one copy
    wh = []
    for i in range(len(train_fs)):
        t, _ = input_boxes(train_fs, i)
        wh += [(b[2] - b[0], b[3] - b[1]) for b in t]
    anchors = kmeans_anchors(np.array(wh), args.anchors, seed=args.seed)
    config = default_config(anchors.round(2).tolist())
    config["width"] = int(args.width)
    print(f"train detector: {len(train_fs)} train frames ({len(wh)} placard boxes), {len(val_fs)} "
          f"validation frames ({', '.join(sorted(val_worlds))}"
          f"{f'; gdc_2 in look {val_look}' if val_look is not None else ''}); anchors {anchors.round(1).tolist()} px")
    t1 = time.perf_counter()
    crop_wh = tuple(int(v) for v in args.crop.lower().split("x"))
    net, history = train(train_fs, config, epochs, args.batch, args.lr, args.seed, args.max_minutes,
                         crop_wh=crop_wh)
    train_s = time.perf_counter() - t1
    det = Detector(net, config, threads=args.threads)
    val = choose_threshold(det, val_fs)
    config["score_threshold"] = float(val["threshold"])
    info = {"frames_train": len(train_fs), "frames_val": len(val_fs), "boxes_train": len(wh),
            "worlds": world_names, "looks": looks, "slam_looks": slam_looks,
            "slam_frames": args.slam_frames, "ragged_looks": ragged_looks,
            "realistic_looks": realistic_looks, "realistic_motion": args.realistic_motion, "val_slam_look": val_look, "width": int(args.width), "val_worlds": sorted(val_worlds), "epochs": epochs,
            "epochs_done": int(history[-1]["epoch"]) + 1 if history else 0, "batch": args.batch,
            "crop": list(crop_wh), "steps": len(history),
            "lr": args.lr, "seed": args.seed, "render_s": round(render_s, 1), "train_s": round(train_s, 1),
            "final_loss": float(np.mean([h["total"] for h in history[-50:]])) if history else None,
            "validation": val, "params": int(sum(p.numel() for p in net.parameters()))}
    save_checkpoint(out, net, config, info)
    # the record and the loss curve: beside an explicit --out, else in results/detector
    if args.out:
        curve_path, info_path = out.parent / f"{out.stem}_loss.png", out.parent / f"{out.stem}_info.json"
    elif args.quick:
        curve_path, info_path = out.parent / "detector_loss.png", results / "quick_info.json"
    else:
        curve_path, info_path = results / "detector_loss.png", results / "train_info.json"
    curve = save_loss_curve(history, curve_path)
    info_path.write_text(json.dumps({**info, "config": config}, indent=2) + "\n")
    print(json.dumps({k: info[k] for k in ("frames_train", "epochs_done", "train_s", "final_loss")}))
    print(f"train detector: validation {json.dumps(val)}")
    print(f"train detector: weights -> {out}, loss curve -> {curve}")
    return 0
