"""``placard-discovery train segmenter``: train the FCN placard segmenter on rendered views.

Training data come from the training worlds only (procedural offices and ``gdc_2``;
never ``gdc_3ne`` or ``gdc_4``, which the benchmarks use): views aimed at placards and
at distractor signs (negatives: their pixels are background in the target), from 0.5 to
3.0 m and up to 60 deg off the sign's normal, with the sign anywhere in the image, plus
some views down the free space. The ground-truth mask is the simulator's instance mask
reduced to the placard class. A share of the views (``--realistic-share``) is seen
through a realistic camera drawn per view (:func:`~placard_discovery.sim.camera_model.
camera_model_for_seed`: light level, lens, JPEG; auto-exposure settled on the view, the
robot still, driving or turning), rectified as at run time, so the net learns the camera
the robot has as well as the renderer's. Loss: binary cross-entropy plus soft Dice.
Seeded; progress bars; writes the weights, a loss-curve PNG and a JSON log.
"""

from __future__ import annotations

import json
import math
import time
from pathlib import Path
from typing import List, Tuple

import numpy as np

from placard_discovery.paths import data_path

TRAIN_WORLDS = ("office_small", "procedural:11", "procedural:12", "procedural:13", "gdc_2")
HELD_OUT_WORLDS = ("gdc_3ne", "gdc_4")


def add_arguments(p) -> None:
    p.add_argument("--out", default=str(data_path("models", "segmenter.pt")), help="weights file")
    p.add_argument("--worlds", default=",".join(TRAIN_WORLDS),
                   help="training worlds: names/paths or procedural:SEED (default: %(default)s)")
    p.add_argument("--views-per-world", type=int, default=120, help="rendered views per world")
    p.add_argument("--epochs", type=int, default=10)
    p.add_argument("--batch", type=int, default=16)
    p.add_argument("--lr", type=float, default=3e-3)
    p.add_argument("--crop", type=int, nargs=2, default=(160, 128), metavar=("W", "H"),
                   help="training crop of the 320 x 240 input (the net is fully convolutional)")
    p.add_argument("--width", type=int, default=16, help="channels of the first layer")
    p.add_argument("--threads", type=int, default=2, help="torch threads")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--looks-per-world", type=int, default=3,
                   help="appearance seeds (wall, placard style, lights) each world is rendered in (default: %(default)s)")
    p.add_argument("--realistic-share", type=float, default=0.5,
                   help="share of the views seen through a realistic camera (default: %(default)s)")


def load_training_world(spec: str):
    from placard_discovery.world import load_world
    from placard_discovery.world.procedural import generate_office
    if spec.startswith("procedural:"):
        seed = int(spec.split(":", 1)[1])
        return generate_office(name=f"office_{seed}", seed=seed, width_m=24.0, height_m=16.0)
    if Path(spec).stem in HELD_OUT_WORLDS:
        raise ValueError(f"{spec} is a test world: the segmenter never trains on it")
    from placard_discovery.training.frames import refuse_test_role
    world = load_world(spec)
    refuse_test_role(world, spec)
    return world


def sample_views(sim, world, rng: np.random.Generator, n: int, max_tries: int = 40,
                 realistic_share: float = 0.0) -> List[Tuple[np.ndarray, np.ndarray]]:
    """n (rgb, placard mask) pairs: 70 % aimed at placards, 20 % at distractors, 10 % random;
    ``realistic_share`` of them through a realistic camera drawn per view."""
    from placard_discovery.perception.rectify import Rectifier
    from placard_discovery.training.frames import drawn_realistic_view
    rectifier = Rectifier()
    T_base_cam = sim.T_base_optical()
    signs_p = list(world.placards)
    signs_d = list(world.distractors)
    out = []
    tries = 0
    while len(out) < n and tries < max_tries * n:
        tries += 1
        u = rng.random()
        if u < 0.7 and signs_p:
            s = signs_p[int(rng.integers(len(signs_p)))]
        elif u < 0.9 and signs_d:
            s = signs_d[int(rng.integers(len(signs_d)))]
        else:
            s = None
        if s is None:
            ex = world.extent
            x, y = rng.uniform(ex[0], ex[2]), rng.uniform(ex[1], ex[3])
            if sim.in_collision(x, y):
                continue
            yaw = rng.uniform(-math.pi, math.pi)
        else:
            d = rng.uniform(0.5, 3.0)
            a = math.radians(rng.uniform(-60.0, 60.0))
            right = np.cross([0.0, 0.0, 1.0], s.normal)[:2]
            direction = s.normal[:2] * math.cos(a) + right * math.sin(a)
            dz = s.centre[2] - sim.camera.z_m
            horiz = math.sqrt(max(d * d - dz * dz, 0.09))
            x, y = s.centre[:2] + direction * horiz
            if sim.in_collision(x, y):
                continue
            yaw = math.atan2(s.centre[1] - y, s.centre[0] - x) + rng.uniform(-0.35, 0.35)
        f = sim.render(pose=(x, y, yaw), mask=True)
        placard_ids = [k for k, v in f.labels.items() if v.get("class") == "placard"]
        target = np.isin(f.mask, placard_ids).astype(np.uint8)
        rgb = f.rgb
        if rng.random() < realistic_share:
            clean = sim.render(pose=(x, y, yaw), noise=False)
            rgb = drawn_realistic_view(rng, clean.rgb, clean.depth_true, f.K, T_base_cam, rectifier)
        out.append((rgb, target))
    return out


def render_dataset(specs: List[str], views_per_world: int, seed: int, realistic_share: float = 0.0,
                   looks_per_world: int = 1):
    """The views of every world, split over ``looks_per_world`` appearance seeds (the
    placard style, wall colours and lights a seed draws: a net that sees one look per
    world misses styles it never saw, e.g. a light placard on a grey wall)."""
    from tqdm import tqdm
    from placard_discovery.sim import Simulator
    rgbs, masks = [], []
    rng = np.random.default_rng(seed)
    looks = max(1, int(looks_per_world))
    for spec in tqdm(specs, desc="worlds", unit="world"):
        world = load_training_world(spec)
        for look in range(looks):
            n = views_per_world // looks + (1 if look < views_per_world % looks else 0)
            with Simulator(world, seed=int(rng.integers(1 << 30))) as sim:
                for rgb, m in sample_views(sim, world, rng, n, realistic_share=realistic_share):
                    rgbs.append(rgb)
                    masks.append(m)
    return rgbs, masks


def to_tensors(rgbs, masks):
    import cv2
    import torch
    from placard_discovery.perception.segmenter import INPUT_SIZE
    X = np.stack([cv2.resize(r, INPUT_SIZE, interpolation=cv2.INTER_AREA) for r in rgbs])
    Y = np.stack([cv2.resize(m.astype(np.float32), INPUT_SIZE, interpolation=cv2.INTER_AREA) for m in masks])
    X = torch.from_numpy(X).permute(0, 3, 1, 2).float().div_(255.0).sub_(0.5)
    Y = torch.from_numpy(Y).unsqueeze(1)
    return X, Y


def random_crops(X, Y, idx, rng: np.random.Generator, crop):
    """Crops (W, H) of the samples idx: around placard pixels (jittered) when there are
    any and a coin says so, else anywhere."""
    import torch
    cw, ch = int(crop[0]), int(crop[1])
    H, W = X.shape[-2:]
    xs, ys = [], []
    for i in idx:
        fg = torch.nonzero(Y[i, 0] > 0.5)
        if len(fg) and rng.random() < 0.75:
            cy, cx = (int(v) for v in fg[int(rng.integers(len(fg)))])
            x0 = int(np.clip(cx - cw // 2 + rng.integers(-cw // 3, cw // 3 + 1), 0, W - cw))
            y0 = int(np.clip(cy - ch // 2 + rng.integers(-ch // 3, ch // 3 + 1), 0, H - ch))
        else:
            x0, y0 = int(rng.integers(0, W - cw + 1)), int(rng.integers(0, H - ch + 1))
        xs.append(X[i, :, y0:y0 + ch, x0:x0 + cw])
        ys.append(Y[i, :, y0:y0 + ch, x0:x0 + cw])
    return torch.stack(xs), torch.stack(ys)


def loss_fn(logits, target):
    import torch
    bce = torch.nn.functional.binary_cross_entropy_with_logits(logits, target, pos_weight=torch.tensor(3.0))
    p = torch.sigmoid(logits)
    inter = (p * target).sum(dim=(1, 2, 3))
    dice = 1.0 - (2 * inter + 1.0) / (p.sum(dim=(1, 2, 3)) + target.sum(dim=(1, 2, 3)) + 1.0)
    return bce + dice.mean()


def main(args) -> int:
    import torch
    from tqdm import tqdm
    from placard_discovery.perception.segmenter import build_fcn
    torch.manual_seed(args.seed)
    torch.set_num_threads(args.threads)
    specs = [s.strip() for s in args.worlds.split(",") if s.strip()]
    for s in specs:
        if Path(s.split(":")[0]).stem in HELD_OUT_WORLDS:
            print(f"train segmenter: {s} is a test world, refusing to train on it")
            return 2
    t0 = time.time()
    if not 0.0 <= args.realistic_share <= 1.0:
        print("train segmenter: --realistic-share must be in [0, 1]")
        return 2
    rgbs, masks = render_dataset(specs, args.views_per_world, args.seed, args.realistic_share,
                                 args.looks_per_world)
    X, Y = to_tensors(rgbs, masks)
    n = len(X)
    rng = np.random.default_rng(args.seed)
    idx = rng.permutation(n)
    n_val = max(1, n // 10)
    val, tr = idx[:n_val], idx[n_val:]
    print(f"train segmenter: {n} views ({len(tr)} train, {n_val} validation), "
          f"placard pixels {float(Y.mean()):.4f}, rendered in {time.time() - t0:.0f} s")
    net = build_fcn(args.width)
    opt = torch.optim.AdamW(net.parameters(), lr=args.lr, weight_decay=1e-4)
    steps = args.epochs * math.ceil(len(tr) / args.batch)
    sched = torch.optim.lr_scheduler.OneCycleLR(opt, max_lr=args.lr, total_steps=steps)
    log = {"train_loss": [], "val_loss": [], "val_iou": []}
    for epoch in range(args.epochs):
        net.train()
        perm = rng.permutation(tr)
        losses = []
        for b in tqdm(range(0, len(perm), args.batch), desc=f"epoch {epoch + 1}/{args.epochs}", leave=False):
            j = perm[b:b + args.batch]
            x, y = random_crops(X, Y, j, rng, args.crop)
            if rng.random() < 0.5:  # horizontal flip (text is not read here)
                x, y = x.flip(-1), y.flip(-1)
            x = x * float(rng.uniform(0.7, 1.3)) + float(rng.uniform(-0.15, 0.15))  # contrast, brightness
            loss = loss_fn(net(x), y)
            opt.zero_grad()
            loss.backward()
            opt.step()
            sched.step()
            losses.append(float(loss.detach()))
        net.eval()
        with torch.inference_mode():
            lv = net(X[val])
            vl = float(loss_fn(lv, Y[val]))
            pred, gt = lv > 0, Y[val] > 0.5
            iou = float((pred & gt).sum()) / max(1.0, float((pred | gt).sum()))
        log["train_loss"].append(float(np.mean(losses)))
        log["val_loss"].append(vl)
        log["val_iou"].append(iou)
        print(f"epoch {epoch + 1}: train loss {np.mean(losses):.4f}, val loss {vl:.4f}, val IoU {iou:.3f}")
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    config = {"width": args.width, "input_size": [320, 240], "seed": args.seed, "worlds": specs,
              "views": n, "epochs": args.epochs, "realistic_share": args.realistic_share,
              "looks_per_world": args.looks_per_world}
    torch.save({"state_dict": net.state_dict(), "config": config}, str(out))
    log.update(config=config, seconds=round(time.time() - t0, 1))
    out.with_suffix(".json").write_text(json.dumps(log, indent=2) + "\n")
    _plot(log, out.with_name(out.stem + "_loss.png"))
    print(f"train segmenter: wrote {out} ({out.stat().st_size / 1024:.0f} KiB) in {time.time() - t0:.0f} s")
    return 0


def _plot(log, path: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ep = np.arange(1, len(log["train_loss"]) + 1)
    ax.plot(ep, log["train_loss"], label="train loss")
    ax.plot(ep, log["val_loss"], label="validation loss")
    ax.plot(ep, log["val_iou"], label="validation IoU")
    ax.set_xlabel("epoch")
    ax.set_title("FCN placard segmenter")
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
