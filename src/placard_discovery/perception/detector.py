"""Passive placard detection: a YOLOv2-style single-class detector (paper, section
"Passive detection"; Redmon & Farhadi, "YOLO9000: Better, Faster, Stronger", CVPR 2017).

The paper runs YOLOv2 on every frame so the robot notices placards from afar and at
steep angles while it drives. This is the same idea sized for 2 CPU cores:

* input: the RGB frame downscaled to 320 x 240 (``cv2.INTER_AREA``), values in [0, 1];
* backbone: 7 conv 3x3 + batch norm + leaky ReLU layers, three of stride 2 to a
  stride-8 grid (40 x 30 cells; placards are 10-40 px wide and 3-14 px high at
  320 x 240, too small for YOLOv2's stride 32), the last two dilated (2, 4) for
  context (receptive field ~135 px);
* head: a 1x1 conv predicting, per cell and anchor, (t_x, t_y, t_w, t_h, t_o): box centre
  ``((col + sigmoid(t_x)) * 8, (row + sigmoid(t_y)) * 8)``, size ``anchor * exp(t)``,
  objectness ``sigmoid(t_o)``; anchors are k-means (1 - IoU distance) over the training
  boxes, as YOLOv2 chose its priors;
* post-processing: score threshold, then greedy non-maximum suppression.

:class:`Detector` loads ``models/detector.pt`` (``torch.load(weights_only=True)``: a
dict of the ``state_dict`` and a plain-JSON config: anchors, input size, thresholds)
and turns an RGB image of any size into boxes in that image's pixels.
"""

from __future__ import annotations

import math
import time
from pathlib import Path
from typing import List, Optional, Sequence, Tuple, Union

import numpy as np

from placard_discovery.records import Detection

STRIDE = 8
DEFAULT_INPUT = (320, 240)      # (width, height) [px]


def default_config(anchors_px: Sequence[Sequence[float]]) -> dict:
    """The model config stored with the weights (plain JSON types only)."""
    return {"arch": "placard_yolo_s8", "width": 16, "input_size": list(DEFAULT_INPUT),
            "stride": STRIDE, "anchors_px": [[float(a), float(b)] for a, b in anchors_px],
            "score_threshold": 0.5, "nms_iou": 0.4, "max_detections": 20}


def build_model(config: dict):
    """The torch network for ``config`` (see module doc)."""
    import torch.nn as nn

    def block(cin, cout, stride=1, dilation=1):
        return [nn.Conv2d(cin, cout, 3, stride, padding=dilation, dilation=dilation, bias=False),
                nn.BatchNorm2d(cout), nn.LeakyReLU(0.1, inplace=True)]

    w = int(config["width"])
    na = len(config["anchors_px"])
    layers = (block(3, w, 2) + block(w, 2 * w, 2) + block(2 * w, 2 * w) + block(2 * w, 4 * w, 2)
              + block(4 * w, 4 * w) + block(4 * w, 4 * w, dilation=2) + block(4 * w, 6 * w, dilation=4)
              + [nn.Conv2d(6 * w, na * 5, 1)])
    net = nn.Sequential(*layers)
    # objectness prior ~1e-3 so early training is not swamped by the empty cells
    import torch
    with torch.no_grad():
        head = net[-1]
        head.bias.zero_()
        head.bias.view(na, 5)[:, 4] = -math.log((1 - 1e-3) / 1e-3)
    return net


def fuse_for_inference(net):
    """A copy of ``net`` (eval) with each batch norm folded into its conv."""
    import copy
    import torch.nn as nn
    from torch.nn.utils.fusion import fuse_conv_bn_eval
    net = copy.deepcopy(net).eval()
    mods = list(net)
    out = []
    i = 0
    while i < len(mods):
        if isinstance(mods[i], nn.Conv2d) and i + 1 < len(mods) and isinstance(mods[i + 1], nn.BatchNorm2d):
            out.append(fuse_conv_bn_eval(mods[i], mods[i + 1]))
            i += 2
        else:
            out.append(mods[i])
            i += 1
    return nn.Sequential(*out).eval()


def sigmoid(x: np.ndarray) -> np.ndarray:
    """The logistic function of logits, without float32's overflow warning (exp(88) is the
    largest float32 exponential; beyond it the probability is 0 or 1 to float precision)."""
    return 1.0 / (1.0 + np.exp(-np.clip(x, -88.0, 88.0)))


def decode(raw, anchors_px, stride: int = STRIDE):
    """Raw head output (N, A*5, Gh, Gw) -> (boxes (N, Gh*Gw*A, 4) x0 y0 x1 y1 [input px],
    objectness logits (N, Gh*Gw*A)). Differentiable."""
    import torch
    n, _, gh, gw = raw.shape
    na = len(anchors_px)
    r = raw.view(n, na, 5, gh, gw).permute(0, 3, 4, 1, 2)  # N, Gh, Gw, A, 5
    anchors = torch.as_tensor(anchors_px, dtype=raw.dtype, device=raw.device)
    ys = torch.arange(gh, dtype=raw.dtype, device=raw.device).view(1, gh, 1, 1)
    xs = torch.arange(gw, dtype=raw.dtype, device=raw.device).view(1, 1, gw, 1)
    cx = (xs + torch.sigmoid(r[..., 0])) * stride
    cy = (ys + torch.sigmoid(r[..., 1])) * stride
    bw = anchors[:, 0] * torch.exp(r[..., 2].clamp(max=6.0))
    bh = anchors[:, 1] * torch.exp(r[..., 3].clamp(max=6.0))
    boxes = torch.stack([cx - bw / 2, cy - bh / 2, cx + bw / 2, cy + bh / 2], -1)
    return boxes.reshape(n, -1, 4), r[..., 4].reshape(n, -1)


def box_iou(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """IoU matrix (len(a), len(b)) of x0 y0 x1 y1 boxes."""
    a = np.asarray(a, float).reshape(-1, 4)
    b = np.asarray(b, float).reshape(-1, 4)
    ix = np.clip(np.minimum(a[:, None, 2], b[None, :, 2]) - np.maximum(a[:, None, 0], b[None, :, 0]), 0, None)
    iy = np.clip(np.minimum(a[:, None, 3], b[None, :, 3]) - np.maximum(a[:, None, 1], b[None, :, 1]), 0, None)
    inter = ix * iy
    area_a = (a[:, 2] - a[:, 0]) * (a[:, 3] - a[:, 1])
    area_b = (b[:, 2] - b[:, 0]) * (b[:, 3] - b[:, 1])
    return inter / np.maximum(area_a[:, None] + area_b[None, :] - inter, 1e-9)


def nms(boxes: np.ndarray, scores: np.ndarray, iou: float, max_out: int) -> List[int]:
    """Greedy non-maximum suppression: indices kept, by decreasing score."""
    order = np.argsort(-scores, kind="stable")
    keep: List[int] = []
    while len(order) and len(keep) < max_out:
        i = int(order[0])
        keep.append(i)
        if len(order) == 1:
            break
        rest = order[1:]
        order = rest[box_iou(boxes[i:i + 1], boxes[rest])[0] <= iou]
    return keep


def kmeans_anchors(wh: np.ndarray, k: int, seed: int = 0, iters: int = 100) -> np.ndarray:
    """YOLOv2 anchor priors: k-means over box (w, h) with distance 1 - IoU (boxes sharing
    a centre), k-means++ seeding. Returns (k, 2) sorted by area."""
    wh = np.asarray(wh, float).reshape(-1, 2)
    if len(wh) < k:
        raise ValueError(f"need at least {k} boxes for {k} anchors, got {len(wh)}")
    rng = np.random.default_rng(seed)

    def iou_wh(a, b):
        inter = np.minimum(a[:, None, 0], b[None, :, 0]) * np.minimum(a[:, None, 1], b[None, :, 1])
        return inter / (a[:, None].prod(-1) + b[None, :].prod(-1) - inter)

    centres = [wh[int(rng.integers(len(wh)))]]
    for _ in range(1, k):
        d = (1 - iou_wh(wh, np.array(centres))).min(1) ** 2
        centres.append(wh[int(rng.choice(len(wh), p=d / d.sum()))])
    c = np.array(centres)
    for _ in range(iters):
        assign = np.argmax(iou_wh(wh, c), 1)
        new = np.array([np.median(wh[assign == j], 0) if np.any(assign == j) else c[j] for j in range(k)])
        if np.allclose(new, c):
            break
        c = new
    return c[np.argsort(c.prod(1))]


def preprocess(rgb: np.ndarray, input_size=DEFAULT_INPUT) -> np.ndarray:
    """RGB uint8 (H, W, 3) -> float32 (1, 3, h, w) in [0, 1] at ``input_size`` (w, h)."""
    import cv2
    if rgb.ndim != 3 or rgb.shape[2] != 3:
        raise ValueError(f"expected an (H, W, 3) RGB image, got shape {rgb.shape}")
    w, h = int(input_size[0]), int(input_size[1])
    if rgb.shape[1] != w or rgb.shape[0] != h:
        interp = cv2.INTER_AREA if rgb.shape[1] > w else cv2.INTER_LINEAR
        rgb = cv2.resize(rgb, (w, h), interpolation=interp)
    x = np.ascontiguousarray(rgb.transpose(2, 0, 1), dtype=np.float32)
    x *= 1.0 / 255.0
    return x[None]


class Detector:
    """RGB image -> placard boxes with scores (see module doc).

    ``Detector.load(path)`` (default ``models/detector.pt``); ``detect(rgb)`` -> list of
    :class:`Detection` in ``rgb``'s pixels; ``threads`` torch intra-op threads (set here,
    process-wide, as torch has no per-model setting). With a ``verifier``
    (:class:`~placard_discovery.perception.verifier.Verifier`) the net's boxes are
    proposals: the verifier's probability on a full-resolution crop of each is its
    score, and its refined box the box; ``score_threshold`` is then the verifier's.
    """

    def __init__(self, net, config: dict, threads: int = 2, score_threshold: Optional[float] = None,
                 verifier=None):
        import torch
        self.threads = int(threads)
        if self.threads > 0:
            torch.set_num_threads(self.threads)
        self.config = dict(config)
        self.verifier = verifier
        if verifier is not None:
            self.config["score_threshold"] = verifier.score_threshold
        if score_threshold is not None:
            self.config["score_threshold"] = float(score_threshold)
        self.net = fuse_for_inference(net)
        self.input_size = tuple(int(v) for v in self.config["input_size"])
        self.anchors_px = [tuple(a) for a in self.config["anchors_px"]]
        self.last_ms: float = float("nan")

    @property
    def score_threshold(self) -> float:
        return float(self.config["score_threshold"])

    @staticmethod
    def default_path() -> Path:
        from placard_discovery.paths import data_path
        return data_path("models", "detector.pt")

    @classmethod
    def load(cls, path: Union[str, Path, None] = None, threads: int = 2,
             score_threshold: Optional[float] = None, verifier="default") -> "Detector":
        """Load weights saved by :func:`save_checkpoint` (``weights_only=True``);
        ``verifier``: a :class:`~placard_discovery.perception.verifier.Verifier`, the path
        of its weights, ``"default"`` (``models/verifier.pt``), or None or ``"none"`` (the
        net alone)."""
        from placard_discovery.perception.verifier import Verifier
        if isinstance(verifier, (str, Path)):
            verifier = (None if str(verifier).lower() == "none"
                        else Verifier.load(None if verifier == "default" else verifier))
        state, config = read_checkpoint(Path(path) if path else cls.default_path(), "detector")
        net = build_model(config)
        net.load_state_dict(state)
        return cls(net.eval(), config, threads=threads, score_threshold=score_threshold, verifier=verifier)

    def scores_and_boxes(self, rgb: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
        """All (scores (K,), boxes (K, 4)) above a small floor (0.01) before NMS, in input px."""
        import torch
        x = preprocess(rgb, self.input_size)
        with torch.inference_mode():
            boxes, logits = decode(self.net(torch.from_numpy(x)), self.anchors_px, int(self.config["stride"]))
        logits = logits[0].numpy()
        keep = logits > math.log(0.01 / 0.99)
        b = boxes[0].numpy()[keep]
        sx, sy = rgb.shape[1] / self.input_size[0], rgb.shape[0] / self.input_size[1]
        b = b * np.array([sx, sy, sx, sy], np.float32)
        b[:, [0, 2]] = b[:, [0, 2]].clip(0, rgb.shape[1])
        b[:, [1, 3]] = b[:, [1, 3]].clip(0, rgb.shape[0])
        return sigmoid(logits[keep]), b

    def proposals(self, rgb: np.ndarray, floor: float, max_out: int) -> Tuple[np.ndarray, np.ndarray]:
        """The net's (scores, boxes) in ``rgb``'s pixels with score >= ``floor`` after greedy
        NMS, at most ``max_out``, by decreasing score."""
        scores, boxes = self.scores_and_boxes(rgb)
        m = scores >= floor
        scores, boxes = scores[m], boxes[m]
        keep = nms(boxes, scores, float(self.config["nms_iou"]), max_out)
        return scores[keep], boxes[keep]

    def detect(self, rgb: np.ndarray, score_threshold: Optional[float] = None) -> List[Detection]:
        """Placards in ``rgb`` (H, W, 3) uint8, by decreasing score, boxes in its pixels."""
        t0 = time.perf_counter()
        thr = self.score_threshold if score_threshold is None else float(score_threshold)
        max_out = int(self.config["max_detections"])
        if self.verifier is None:
            scores, boxes = self.proposals(rgb, thr, max_out)
        else:
            v = self.verifier.config
            _, boxes = self.proposals(rgb, float(v["proposal_threshold"]), int(v["max_proposals"]))
            scores, boxes = self.verifier(rgb, boxes)
            m = scores >= thr
            scores, boxes = scores[m], boxes[m]
            keep = nms(boxes, scores, float(self.config["nms_iou"]), max_out)
            scores, boxes = scores[keep], boxes[keep]
        out = [Detection(*(float(v) for v in b), float(sc)) for b, sc in zip(boxes, scores)]
        self.last_ms = (time.perf_counter() - t0) * 1e3
        return out


def read_checkpoint(path: Path, what: str) -> Tuple[dict, dict]:
    """(state_dict, config) of a checkpoint saved by :func:`save_checkpoint`, read with
    ``torch.load(weights_only=True)``; ``what`` ("detector", "verifier") names it and its
    training command in the errors."""
    import torch
    if not path.is_file():
        raise FileNotFoundError(f"{what} weights not found: {path} "
                                f"(train them: placard-discovery train {what})")
    ckpt = torch.load(path, map_location="cpu", weights_only=True)
    if not isinstance(ckpt, dict) or "state_dict" not in ckpt or "config" not in ckpt:
        raise ValueError(f"{path}: not a {what} checkpoint (needs 'state_dict' and 'config')")
    return ckpt["state_dict"], ckpt["config"]


def save_checkpoint(path: Union[str, Path], net, config: dict, extra: Optional[dict] = None) -> Path:
    """Save ``{"state_dict", "config", "info"}``: tensors and plain JSON types only, so that
    ``torch.load(weights_only=True)`` reads it."""
    import json
    import torch
    json.dumps(config)  # must be plain JSON
    doc = {"state_dict": {k: v.detach().cpu().clone() for k, v in net.state_dict().items()},
           "config": config, "info": json.loads(json.dumps(extra or {}))}
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    torch.save(doc, path)
    return path
