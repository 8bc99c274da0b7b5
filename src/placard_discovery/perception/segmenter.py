"""FCN placard segmenter (paper, Sec. "Image Segmentation": a fully convolutional network
inspired by AlexNet, Long et al. 2015).

An AlexNet-like encoder (a wide-stride first convolution with a large kernel, max
pooling, a stack of 3x3 convolutions; ReLU, batch norm), a 1x1 classifier giving one
logit per cell at stride 8, and the FCN-style skip of the stride-4 features, fused and
upsampled bilinearly to the input size. Binary output: placard or not. Small enough
for a CPU (about 0.1 M parameters, tens of ms for 320 x 240).

Weights: ``models/segmenter.pt`` (a plain state dict plus a small config dict, read
with ``torch.load(weights_only=True)``), trained by ``placard-discovery train
segmenter`` (:mod:`placard_discovery.training.segmenter`).
"""

from __future__ import annotations

from pathlib import Path
from typing import Optional, Union

import numpy as np

from placard_discovery.paths import data_path
from placard_discovery.perception.detector import sigmoid

DEFAULT_WEIGHTS = "models/segmenter.pt"
INPUT_SIZE = (320, 240)   # (width, height) the network sees [px]


def _torch():
    import torch
    return torch


def build_fcn(width: int = 16):
    """The FCN (see module doc); ``width`` channels in the first layer."""
    torch = _torch()
    nn = torch.nn

    def block(cin, cout, k=3, s=1):
        return nn.Sequential(nn.Conv2d(cin, cout, k, s, k // 2, bias=False), nn.BatchNorm2d(cout),
                             nn.ReLU(inplace=True))

    class FCN(nn.Module):
        def __init__(self):
            super().__init__()
            w = width
            # AlexNet-like: 7x7 stride-2 "conv1", max pool, then 3x3 layers
            self.stem = nn.Sequential(block(3, w, 7, 2), nn.MaxPool2d(2))          # stride 4
            self.enc4 = nn.Sequential(block(w, 2 * w), block(2 * w, 2 * w))
            self.enc8 = nn.Sequential(nn.MaxPool2d(2), block(2 * w, 4 * w), block(4 * w, 4 * w),
                                      block(4 * w, 4 * w))                         # stride 8
            self.score8 = nn.Conv2d(4 * w, 1, 1)
            self.score4 = nn.Conv2d(2 * w, 1, 1)

        def forward(self, x):
            h, wd = x.shape[-2:]
            f4 = self.enc4(self.stem(x))
            f8 = self.enc8(f4)
            s = nn.functional.interpolate(self.score8(f8), size=f4.shape[-2:], mode="bilinear",
                                          align_corners=False) + self.score4(f4)
            return nn.functional.interpolate(s, size=(h, wd), mode="bilinear", align_corners=False)

    return FCN()


def preprocess(rgb: np.ndarray):
    """(H, W, 3) uint8 RGB -> (1, 3, h, w) float tensor at INPUT_SIZE, zero mean."""
    import cv2
    torch = _torch()
    small = cv2.resize(rgb, INPUT_SIZE, interpolation=cv2.INTER_AREA)
    x = torch.from_numpy(small).permute(2, 0, 1).float().div_(255.0).sub_(0.5)
    return x.unsqueeze(0)


class Segmenter:
    """Binary placard mask of an RGB image with the trained FCN."""

    def __init__(self, weights: Union[str, Path, None] = None, threads: Optional[int] = None,
                 threshold: float = 0.5):
        torch = _torch()
        path = Path(weights) if weights else data_path(DEFAULT_WEIGHTS)
        if not path.is_file():
            raise FileNotFoundError(f"segmenter weights not found: {path} "
                                    "(run `placard-discovery train segmenter`)")
        doc = torch.load(str(path), map_location="cpu", weights_only=True)
        if not isinstance(doc, dict) or "state_dict" not in doc:
            raise ValueError(f"{path}: not a segmenter checkpoint (no state_dict)")
        cfg = doc.get("config", {})
        self.net = build_fcn(int(cfg.get("width", 16)))
        self.net.load_state_dict(doc["state_dict"])
        self.net.eval()
        if threads:
            torch.set_num_threads(int(threads))
        self.threshold = float(threshold)
        self.path = path

    def probabilities(self, rgb: np.ndarray) -> np.ndarray:
        """(H, W) float32 placard probability at the image's resolution."""
        import cv2
        torch = _torch()
        with torch.inference_mode():
            logit = self.net(preprocess(rgb))[0, 0].numpy()
        H, W = rgb.shape[:2]
        logit = cv2.resize(logit, (W, H), interpolation=cv2.INTER_LINEAR)
        return sigmoid(logit)

    def __call__(self, rgb: np.ndarray) -> np.ndarray:
        """(H, W) uint8 binary mask (1: placard)."""
        return (self.probabilities(rgb) > self.threshold).astype(np.uint8)
