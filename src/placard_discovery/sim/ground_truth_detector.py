"""Ground-truth placard boxes from the simulator: an upper bound for the passive detector
(``run --detector oracle``), to measure exploration and scanning apart from detection
errors. Simulation only."""

from __future__ import annotations

from typing import List

import numpy as np

from placard_discovery.records import Detection


class GroundTruthDetector:
    """Boxes of the placards the simulator says are visible (at least ``min_height_px``
    high and ``min_pixels`` unoccluded)."""

    def __init__(self, sim, min_height_px: float = 8.0, min_pixels: int = 30):
        self.sim = sim
        self.min_height_px = min_height_px
        self.min_pixels = min_pixels

    def detect_frame(self, frame) -> List[Detection]:
        h, w = frame.rgb.shape[:2]
        out = []
        for s in self.sim.visible_signs(frame, min_pixels=self.min_pixels, classes=("placard",)):
            uv = np.asarray(s["corners_px"])
            x0, y0 = np.clip(uv.min(0), 0, [w - 1, h - 1])
            x1, y1 = np.clip(uv.max(0), 0, [w - 1, h - 1])
            if y1 - y0 >= self.min_height_px and x1 > x0:
                out.append(Detection(float(x0), float(y0), float(x1), float(y1), 1.0))
        return out
