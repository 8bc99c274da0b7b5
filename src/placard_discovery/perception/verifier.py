"""Second look: a crop classifier and box refiner that checks the passive detector's
proposals at the camera's full resolution.

The detector (:mod:`~placard_discovery.perception.detector`) sees the frame at
320 x 240, where a placard 2-3 m away is 5-8 px high: enough to find a small text sign
on a wall, not enough to tell a door placard ("3.414B") from a number sign of the same
size and colour ("ZONE 4"), so such placards score low in some looks. Two-stage
detectors (R-CNN and its successors) answer this with a second stage on each proposal;
here it is sized for 2 CPU cores:

* proposals: the detector's boxes above its proposal threshold after NMS, at most
  ``max_proposals`` per frame;
* crop: a square of side ``max(context * max(w, h), min_side_px)`` about each box
  centre, cut from the 640 x 480 frame (edges replicated) and resized to 48 x 48;
* net: 6 conv 3x3 + batch norm + leaky ReLU layers (widths 16-32-32-64-64-96, three of
  stride 2), flattened 6 x 6 features, one hidden layer, then a placard logit and four
  box-edge offsets ``(g - p) / side`` (the proposal's edges ``p`` to the placard's
  ``g``, in crop sides);
* output: the verifier's probability is the detection's score; the box is the refined
  one; greedy NMS again.

:class:`Verifier` loads ``models/verifier.pt`` (``torch.load(weights_only=True)``: the
``state_dict`` and a plain-JSON config).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Tuple, Union

import numpy as np

from placard_discovery.perception.detector import sigmoid

CROP_PX = 48


def default_config() -> dict:
    """The verifier config stored with its weights (plain JSON types only)."""
    return {"arch": "placard_verifier_c48", "width": 16, "crop_px": CROP_PX, "context": 1.6,
            "min_side_px": 24.0, "proposal_threshold": 0.1, "max_proposals": 10,
            "score_threshold": 0.5}


def crop_squares(rgb: np.ndarray, boxes: np.ndarray, crop_px: int = CROP_PX, context: float = 1.6,
                 min_side_px: float = 24.0) -> Tuple[np.ndarray, np.ndarray]:
    """Crops (K, crop_px, crop_px, 3) uint8 of ``rgb`` about each box (x0 y0 x1 y1, rgb's
    pixels) and each crop's side [px] (see module doc)."""
    import cv2
    boxes = np.asarray(boxes, np.float64).reshape(-1, 4)
    out = np.empty((len(boxes), crop_px, crop_px, 3), np.uint8)
    sides = np.maximum(context * np.maximum(boxes[:, 2] - boxes[:, 0], boxes[:, 3] - boxes[:, 1]),
                       min_side_px)
    for k, (b, side) in enumerate(zip(boxes, sides)):
        s = crop_px / side
        cx, cy = (b[0] + b[2]) / 2, (b[1] + b[3]) / 2
        # pixel centres: output pixel u samples input x = (u + 0.5) / s - 0.5 + cx - side / 2
        m = np.array([[s, 0, crop_px / 2 - s * cx - 0.5 + 0.5 * s],
                      [0, s, crop_px / 2 - s * cy - 0.5 + 0.5 * s]])
        interp = cv2.INTER_AREA if s < 1 else cv2.INTER_LINEAR
        if s < 1:   # warpAffine has no area filter: pre-shrink, then a small affine warp
            f = int(math.floor(1 / s))
            small = cv2.resize(rgb, (max(1, rgb.shape[1] // f), max(1, rgb.shape[0] // f)),
                               interpolation=cv2.INTER_AREA) if f > 1 else rgb
            fx, fy = rgb.shape[1] / small.shape[1], rgb.shape[0] / small.shape[0]
            m = m @ np.array([[fx, 0, 0.5 * fx - 0.5], [0, fy, 0.5 * fy - 0.5], [0, 0, 1]])
            src, interp = small, cv2.INTER_LINEAR
        else:
            src = rgb
        out[k] = cv2.warpAffine(src, m, (crop_px, crop_px), flags=interp, borderMode=cv2.BORDER_REPLICATE)
    return out, sides.astype(np.float32)


def build_verifier(config: dict):
    """The torch network for ``config`` (see module doc)."""
    import torch.nn as nn
    w = int(config["width"])
    c = int(config["crop_px"])

    def block(cin, cout, stride=1):
        return [nn.Conv2d(cin, cout, 3, stride, 1, bias=False), nn.BatchNorm2d(cout),
                nn.LeakyReLU(0.1, inplace=True)]
    feat = (block(3, w) + block(w, 2 * w, 2) + block(2 * w, 2 * w) + block(2 * w, 4 * w, 2)
            + block(4 * w, 4 * w) + block(4 * w, 6 * w, 2))
    g = c // 8
    return nn.Sequential(*feat, nn.Flatten(), nn.Linear(6 * w * g * g, 128), nn.LeakyReLU(0.1, inplace=True),
                         nn.Linear(128, 5))


def to_input(crops: np.ndarray) -> np.ndarray:
    """uint8 crops (K, c, c, 3) -> float32 (K, 3, c, c) in [0, 1]."""
    return np.ascontiguousarray(crops.transpose(0, 3, 1, 2), dtype=np.float32) * (1.0 / 255.0)


class Verifier:
    """Proposal boxes in a full-resolution RGB frame -> (placard probability, refined box)
    each (see module doc)."""

    def __init__(self, net, config: dict):
        from placard_discovery.perception.detector import fuse_for_inference
        self.config = dict(config)
        self.net = fuse_for_inference(net)

    @property
    def score_threshold(self) -> float:
        return float(self.config["score_threshold"])

    @staticmethod
    def default_path() -> Path:
        from placard_discovery.paths import data_path
        return data_path("models", "verifier.pt")

    @classmethod
    def load(cls, path: Union[str, Path, None] = None) -> "Verifier":
        """Load weights saved by :func:`~placard_discovery.perception.detector.save_checkpoint`."""
        from placard_discovery.perception.detector import read_checkpoint
        state, config = read_checkpoint(Path(path) if path else cls.default_path(), "verifier")
        net = build_verifier(config)
        net.load_state_dict(state)
        return cls(net.eval(), config)

    def __call__(self, rgb: np.ndarray, boxes: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
        """(probabilities (K,), refined boxes (K, 4)) of proposal ``boxes`` in ``rgb``."""
        import torch
        boxes = np.asarray(boxes, np.float32).reshape(-1, 4)
        if len(boxes) == 0:
            return np.zeros(0, np.float32), boxes
        c = self.config
        crops, sides = crop_squares(rgb, boxes, int(c["crop_px"]), float(c["context"]), float(c["min_side_px"]))
        with torch.inference_mode():
            out = self.net(torch.from_numpy(to_input(crops))).numpy()
        prob = sigmoid(out[:, 0])
        refined = boxes + out[:, 1:5] * sides[:, None]
        h, w = rgb.shape[:2]
        refined[:, [0, 2]] = refined[:, [0, 2]].clip(0, w)
        refined[:, [1, 3]] = refined[:, [1, 3]].clip(0, h)
        return prob.astype(np.float32), refined
