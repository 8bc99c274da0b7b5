"""``placard-discovery train verifier [--quick]``: train the second-look verifier
(:mod:`~placard_discovery.perception.verifier`) on the detector's proposals in freshly
rendered full-resolution frames, and save ``models/verifier.pt``.

Data. Frames are rendered as the detector's are (:mod:`~placard_discovery.training.
frames`: the same kinds of parts over procedural offices, gdc_2 and the offices'
ragged copies, in several looks) but from another seed, so that the worlds and frames are
new to the detector and its proposals there are as it makes them on unseen buildings.
Each frame gives crops about

* the detector's proposals (score >= 0.05 after NMS, at most 20): its real mistakes are
  the hard negatives;
* each placard target, twice, its box jittered (size x 0.8-1.25, centre +-15 %);
* each distractor, its box jittered alike (number signs, exit signs ... the look-alikes).

A crop is a *placard* when its box overlaps a placard target (>= 8 px high, at least
half visible) by IoU >= 0.5, *not a placard* when it overlaps no placard by IoU >= 0.3
(nor lies on a small or hidden one), and neither otherwise; crops whose box overlaps a
target by IoU >= 0.3 also learn the box offsets to it. Frames of held-out worlds (every
10th procedural world) and of gdc_2 in the last SLAM look are kept whole for validation:
the operating threshold is the score of best F1 there, as for the detector. With
``--realistic-looks N`` N more parts of half the frames see the procedural offices and
gdc_2 through a realistic camera drawn per frame (motion blur, auto-exposure, gain noise,
rectified distortion, JPEG; the robot's motion from ``--realistic-motion``'s mix, see
:func:`~placard_discovery.training.frames.realistic_motion`), so that the second look
learns a blurred placard as the net does.

The parts are cached per detector (the first 12 hex digits of its file's sha256 in the
name): its proposals are in them.
"""

from __future__ import annotations

import json
import math
import time
from pathlib import Path
from typing import List, Optional

import numpy as np

from placard_discovery.perception.detector import box_iou
from placard_discovery.training.frames import MOTION_MIXES, run_parts
from placard_discovery.training.detector import warmup_cosine
from placard_discovery.perception.verifier import (Verifier, build_verifier, crop_squares,
                                                   default_config, to_input)

TRAIN_PROPOSAL_FLOOR = 0.05
TRAIN_MAX_PROPOSALS = 20


def add_arguments(p) -> None:
    p.add_argument("--quick", action="store_true",
                   help="a tiny run (2 worlds, 60 frames, 2 epochs) to results/verifier/quick/")
    p.add_argument("--frames", type=int, default=2250,
                   help="frames of the first part; the other parts scale with it (default: 2250)")
    p.add_argument("--worlds", type=int, default=40, help="procedural worlds (default: 40; + gdc_2)")
    p.add_argument("--detector", default=None, help="detector weights (default: models/detector.pt)")
    p.add_argument("--jobs", type=int, default=2, help="processes rendering the parts (default: 2)")
    p.add_argument("--realistic-looks", type=int, default=0,
                   help="more parts of frames/2 frames through a realistic camera drawn per "
                        "frame, a look each (default: 0)")
    p.add_argument("--realistic-motion", choices=tuple(MOTION_MIXES), default="bench",
                   help="the robot's motion in them (train detector --help; default: bench)")
    p.add_argument("--epochs", type=int, default=12, help="epochs (default: 12)")
    p.add_argument("--batch", type=int, default=128, help="batch size (default: 128)")
    p.add_argument("--lr", type=float, default=2e-3, help="peak learning rate, AdamW (default: 2e-3)")
    p.add_argument("--threads", type=int, default=2, help="torch threads (default: 2)")
    p.add_argument("--seed", type=int, default=1,
                   help="seed of data and training; not the detector's 0 (default: 1)")
    p.add_argument("--cache", default=None, help="crop cache folder (default: results/verifier/cache)")
    p.add_argument("--out", default=None,
                   help="weights (default: models/verifier.pt; --quick: results/verifier/quick/verifier.pt)")


# ---------------------------------------------------------------- labels
def label_boxes(boxes: np.ndarray, rows: np.ndarray):
    """Per box (K, 4): class target (1 placard, 0 not, -1 neither) and the placard box it
    learns offsets to (NaN where none), from a frame's label rows (see module doc)."""
    from placard_discovery.training.frames import MIN_BOX_HEIGHT_PX
    from placard_discovery.evaluation.detector_metrics import ioa, split_rows
    boxes = np.asarray(boxes, float).reshape(-1, 4)
    gt, ign = split_rows(rows, MIN_BOX_HEIGHT_PX)
    cls = np.zeros(len(boxes), np.int8)
    target = np.full((len(boxes), 4), np.nan, np.float32)
    if len(boxes) == 0:
        return cls, target
    if len(gt):
        iou = box_iou(boxes, gt)
        j = iou.argmax(1)
        best = iou[np.arange(len(boxes)), j]
        near = best >= 0.3
        target[near] = gt[j[near]]
        cls[best >= 0.5] = 1
        cls[near & (best < 0.5)] = -1
    else:
        best = np.zeros(len(boxes))
    if len(ign):
        on_ign = ((box_iou(boxes, ign) >= 0.3) | (ioa(boxes, ign) >= 0.5)).any(1)
        cls[(best < 0.3) & on_ign] = -1
    return cls, target


def jittered(boxes: np.ndarray, rng: np.random.Generator, copies: int) -> np.ndarray:
    """``copies`` jittered versions of each box: size x 0.8-1.25, centre +-15 % of it."""
    b = np.repeat(np.asarray(boxes, float).reshape(-1, 4), copies, axis=0)
    if len(b) == 0:
        return b
    w, h = b[:, 2] - b[:, 0], b[:, 3] - b[:, 1]
    cx = (b[:, 0] + b[:, 2]) / 2 + rng.uniform(-0.15, 0.15, len(b)) * w
    cy = (b[:, 1] + b[:, 3]) / 2 + rng.uniform(-0.15, 0.15, len(b)) * h
    w = w * np.exp(rng.uniform(math.log(0.8), math.log(1.25), len(b)))
    h = h * np.exp(rng.uniform(math.log(0.8), math.log(1.25), len(b)))
    return np.stack([cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2], 1)


# ---------------------------------------------------------------- data
def parts(frames: int, worlds: int, seed: int, realistic_looks: int = 0,
          motion: str = "bench") -> List[dict]:
    """The data's parts (cf. training.frames.training_set): look 0 over every training world
    (15 % gdc_2), looks 1-2 at half the frames (30 % gdc_2), six SLAM-building looks 3-8
    at a quarter (gdc_2 alone; look 8 is held out), two ragged-office looks 9-10 at half,
    then ``realistic_looks`` looks from 11 at half (15 % gdc_2) through realistic cameras
    moving as the mix ``motion`` draws."""
    from placard_discovery.training.frames import frames_per_world, realistic_look_ids
    out = [dict(look=0, procedural=worlds, per=frames_per_world(frames, worlds, 0.15), ragged=False)]
    out += [dict(look=a, procedural=worlds, per=frames_per_world(frames // 2, worlds, 0.3), ragged=False)
            for a in (1, 2)]
    out += [dict(look=a, procedural=0, per=frames_per_world(frames // 4, 0, 1.0), ragged=False)
            for a in range(3, 9)]
    for a in (9, 10):
        n = frames // 2
        per = [n // worlds] * worlds
        per[-1] += n - sum(per)
        out.append(dict(look=a, procedural=worlds, per=per, ragged=True))
    out += [dict(look=a, procedural=worlds, per=frames_per_world(frames // 2, worlds, 0.15),
                 ragged=False, realistic=motion) for a in realistic_look_ids(3, 6, 2, realistic_looks)]
    for p in out:
        p["seed"] = seed
    return out


VAL_LOOK = 8


def render_part(part: dict, detector_path: Optional[str], path: Optional[str], position: int = 0) -> dict:
    """Crops (training frames) and whole frames (held-out ones) of one part; saved to
    ``path`` (npz, no pickle) when given."""
    import torch
    from tqdm import tqdm
    from placard_discovery.perception.detector import Detector
    from placard_discovery.training.frames import (CLASS_DISTRACTOR, held_out_worlds, iter_dataset,
                                                            training_worlds)
    torch.set_num_threads(1)
    det = Detector.load(detector_path, threads=1, verifier=None)
    rng = np.random.default_rng([part["seed"], part["look"], 0x5EC])
    worlds = training_worlds(part["procedural"], part["seed"], part["ragged"])
    val_worlds = held_out_worlds([n for n, _ in training_worlds(part["procedural"], part["seed"])]) \
        if part["procedural"] else set()
    cfg = default_config()
    crops, prop, cls, tgt = [], [], [], []
    val_images, val_rows, val_names = [], [], []
    total = int(sum(part["per"]))
    with tqdm(total=total, desc=f"render verifier data (look {part['look']})", unit="frame",
              dynamic_ncols=True, position=position) as bar:
        for name, rgb, rows in iter_dataset(worlds, part["per"], part["seed"], appearance=part["look"],
                                            realistic=bool(part.get("realistic")),
                                            motion=part.get("realistic") or "bench"):
            rows = np.array(rows, np.float32).reshape(-1, 8)
            rows = np.concatenate([np.zeros((len(rows), 1), np.float32), rows], 1)
            if name in val_worlds or part["look"] == VAL_LOOK:
                rows[:, 0] = len(val_images)
                val_images.append(rgb)
                val_rows.append(rows)
                val_names.append(name)
            else:
                _, b = det.proposals(rgb, TRAIN_PROPOSAL_FLOOR, TRAIN_MAX_PROPOSALS)
                placards = rows[rows[:, 1] == 1, 2:6]
                distractors = rows[rows[:, 1] == CLASS_DISTRACTOR, 2:6]
                extra = np.concatenate([jittered(placards, rng, 2), jittered(distractors, rng, 1)])
                boxes = np.concatenate([b, extra]).astype(np.float32)
                c, t = label_boxes(boxes, rows)
                im, _ = crop_squares(rgb, boxes, cfg["crop_px"], cfg["context"], cfg["min_side_px"])
                crops.append(im)
                prop.append(boxes)
                cls.append(c)
                tgt.append(t)
            bar.update(1)
    c = cfg["crop_px"]
    out = {"crops": np.concatenate(crops) if crops else np.zeros((0, c, c, 3), np.uint8),
           "boxes": np.concatenate(prop) if prop else np.zeros((0, 4), np.float32),
           "cls": np.concatenate(cls) if cls else np.zeros(0, np.int8),
           "target": np.concatenate(tgt) if tgt else np.zeros((0, 4), np.float32),
           "val_images": np.stack(val_images) if val_images else np.zeros((0, 480, 640, 3), np.uint8),
           "val_rows": np.concatenate(val_rows) if val_rows else np.zeros((0, 9), np.float32),
           "meta": np.array(json.dumps({"part": part, "val_frame_world": val_names}))}
    if path is not None:
        Path(path).parent.mkdir(parents=True, exist_ok=True)
        tmp = Path(path).with_name(Path(path).name + ".tmp.npz")
        np.savez(tmp, **out)
        tmp.replace(path)
    return out


def load_parts(plist: List[dict], detector_path: Optional[str], cache: Optional[Path], jobs: int):
    """The parts' arrays, rendered where not cached (in ``jobs`` processes)."""
    from placard_discovery.evaluation.provenance import file_sha256
    from placard_discovery.perception.detector import Detector
    det = (file_sha256(detector_path or Detector.default_path()) or "none")[:12]
    paths = [None if cache is None else str(cache / (
        f"verifier_{p['seed']}_look{p['look']}_{sum(p['per'])}_{p['procedural']}"
        + (f"_realistic_{p['realistic']}" if p.get("realistic") else "") + f"_{det}.npz")) for p in plist]
    todo_idx = [k for k, path in enumerate(paths) if path is None or not Path(path).is_file()]
    todo = [(plist[k], detector_path, paths[k], k % 8) for k in todo_idx]
    done = {todo_idx[j]: d for j, d in run_parts(render_part, todo, jobs if cache is not None else 1).items()}

    def load(path):
        with np.load(path, allow_pickle=False) as z:
            return {key: z[key] for key in z.files}
    return [done[k] if k in done else load(paths[k]) for k in range(len(plist))]


# ---------------------------------------------------------------- training
def augment(x: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Photometric jitter per crop (contrast, brightness, channel gain), as the detector's."""
    n = len(x)
    x = (x - 0.5) * rng.uniform(0.7, 1.3, (n, 1, 1, 1)) + 0.5 + rng.uniform(-0.12, 0.12, (n, 1, 1, 1))
    x = x * rng.uniform(0.9, 1.1, (n, 3, 1, 1))
    return np.clip(x, 0.0, 1.0).astype(np.float32)


def train(crops, boxes, cls, target, config: dict, epochs: int, batch: int, lr: float, seed: int,
          desc: str = "train verifier"):
    """Train a fresh verifier; returns (net, per-step history)."""
    import torch
    import torch.nn.functional as F
    from tqdm import tqdm
    torch.manual_seed(seed)
    rng = np.random.default_rng([seed, 0xC40])
    net = build_verifier(config)
    opt = torch.optim.AdamW(net.parameters(), lr=lr, weight_decay=5e-4)
    use = np.where((cls >= 0) | ~np.isnan(target[:, 0]))[0]
    sides = np.maximum(config["context"] * np.maximum(boxes[:, 2] - boxes[:, 0], boxes[:, 3] - boxes[:, 1]),
                       config["min_side_px"]).astype(np.float32)
    offsets = np.nan_to_num((target - boxes) / sides[:, None]).astype(np.float32)
    has_box = ~np.isnan(target[:, 0])
    steps_per_epoch = max(1, len(use) // batch)
    lr_at = warmup_cosine(lr, epochs * steps_per_epoch)
    history = []
    step = 0
    net.train()
    with tqdm(total=epochs * steps_per_epoch, desc=desc, unit="step", dynamic_ncols=True) as bar:
        for epoch in range(epochs):
            order = rng.permutation(use)
            for s in range(steps_per_epoch):
                idx = np.sort(order[s * batch:(s + 1) * batch])
                for g in opt.param_groups:
                    g["lr"] = lr_at(step)
                x = torch.from_numpy(augment(to_input(crops[idx]), rng))
                out = net(x)
                c = torch.from_numpy(cls[idx].astype(np.float32))
                wc = (c >= 0).float()
                l_cls = (F.binary_cross_entropy_with_logits(out[:, 0], c.clamp(min=0), reduction="none") * wc
                         ).sum() / wc.sum().clamp(min=1)
                hb = torch.from_numpy(has_box[idx])
                if hb.any():
                    l_box = F.smooth_l1_loss(out[hb, 1:5], torch.from_numpy(offsets[idx][has_box[idx]]),
                                             beta=0.02, reduction="sum") / hb.sum() * 5.0
                else:
                    l_box = out.sum() * 0.0
                loss = l_cls + l_box
                opt.zero_grad(set_to_none=True)
                loss.backward()
                opt.step()
                history.append({"step": step, "epoch": epoch, "total": float(loss.detach()), "cls": float(l_cls.detach()),
                                "box": float(l_box.detach())})
                step += 1
                bar.update(1)
                bar.set_postfix(loss=f"{np.mean([h['total'] for h in history[-50:]]):.3f}", epoch=epoch)
    net.eval()
    return net, history


def choose_threshold(detector, images: np.ndarray, rows: np.ndarray) -> dict:
    """The cascade's operating threshold on held-out whole frames (``rows``: all frames'
    label rows, column 0 the frame): best F1, the detector's rule."""
    from placard_discovery.evaluation.detector_metrics import best_f1_threshold, detections_at_floor
    dets = detections_at_floor(detector, images, (images.shape[2], images.shape[1]), floor=0.05)
    return best_f1_threshold(dets, [rows[rows[:, 0] == i] for i in range(len(images))])


def main(args) -> int:
    import torch
    from placard_discovery.paths import SOURCE_ROOT, data_path
    from placard_discovery.perception.detector import Detector, save_checkpoint
    from placard_discovery.training.detector import save_loss_curve
    torch.set_num_threads(max(1, int(args.threads)))
    results = SOURCE_ROOT / "results" / "verifier"
    cache = Path(args.cache) if args.cache else results / "cache"
    if args.quick:
        plist = [dict(look=0, procedural=2, per=[30, 20, 10], ragged=False, seed=args.seed)]
        epochs = 2
        out = Path(args.out) if args.out else results / "quick" / "verifier.pt"
    else:
        plist = parts(args.frames, args.worlds, args.seed, args.realistic_looks, args.realistic_motion)
        epochs = args.epochs
        out = Path(args.out) if args.out else data_path("models", "verifier.pt")
    t0 = time.perf_counter()
    data = load_parts(plist, args.detector, cache, args.jobs)
    render_s = time.perf_counter() - t0
    crops = np.concatenate([d["crops"] for d in data])
    boxes = np.concatenate([d["boxes"] for d in data])
    cls = np.concatenate([d["cls"] for d in data])
    target = np.concatenate([d["target"] for d in data])
    val_images = np.concatenate([d["val_images"] for d in data])
    offset, vrows = 0, []
    for d in data:
        r = d["val_rows"].copy()
        r[:, 0] += offset
        vrows.append(r)
        offset += len(d["val_images"])
    val_rows = np.concatenate(vrows)
    config = default_config()
    print(f"train verifier: {len(crops)} crops ({int((cls == 1).sum())} placards, {int((cls == 0).sum())} "
          f"not, {int((cls < 0).sum())} neither), {len(val_images)} validation frames")
    t1 = time.perf_counter()
    net, history = train(crops, boxes, cls, target, config, epochs, args.batch, args.lr, args.seed)
    train_s = time.perf_counter() - t1
    del crops
    det = Detector.load(args.detector, threads=args.threads, verifier=Verifier(net, config))
    val = choose_threshold(det, val_images, val_rows) if len(val_images) else {"threshold": 0.5}
    config["score_threshold"] = float(val["threshold"])
    info = {"parts": plist, "crops": int(len(cls)), "placard_crops": int((cls == 1).sum()),
            "frames_val": int(len(val_images)), "epochs": epochs, "batch": args.batch, "lr": args.lr,
            "seed": args.seed, "steps": len(history), "render_s": round(render_s, 1),
            "train_s": round(train_s, 1), "detector": str(args.detector or Detector.default_path().name),
            "final_loss": float(np.mean([h["total"] for h in history[-50:]])) if history else None,
            "validation": val, "params": int(sum(p.numel() for p in net.parameters()))}
    save_checkpoint(out, net, config, info)
    if args.out or args.quick:
        curve_path, info_path = out.parent / f"{out.stem}_loss.png", out.parent / f"{out.stem}_info.json"
    else:
        curve_path, info_path = results / "verifier_loss.png", results / "train_info.json"
    save_loss_curve(history, curve_path, keys=("total", "cls", "box"), title="placard verifier training")
    info_path.parent.mkdir(parents=True, exist_ok=True)
    info_path.write_text(json.dumps({**info, "config": config}, indent=2) + "\n")
    print(f"train verifier: validation {json.dumps({k: v for k, v in val.items() if k != 'curve'})}")
    print(f"train verifier: weights -> {out}, loss curve -> {curve_path}")
    return 0
