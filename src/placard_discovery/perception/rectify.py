"""Rectification of a distorted colour image, as image_proc's ``rectify`` does.

A camera whose ``camera_info`` has distortion coefficients ``D`` (plumb_bob) gives raw
images through its lens; the perception path (detector, scanner) works on the rectified
image, whose camera matrix is ``P`` (here P = K: the rectified image keeps the raw one's
size and intrinsics, corners the lens pushed outside the frame are filled from the nearest
edge). :class:`Rectifier` builds OpenCV's undistortion maps once per (K, D, size) and
rectifies frame after frame; with no distortion it passes images through. Both drivers use
it: the lock-step runner on each frame, the ``rectify`` node on ``image_raw``.
"""

from __future__ import annotations

from typing import Optional, Sequence, Tuple

import cv2
import numpy as np


class Rectifier:
    """Undistorts images of one camera (plumb_bob ``D``, intrinsics ``K``)."""

    def __init__(self):
        self._key: Optional[Tuple] = None
        self._maps = None

    def maps(self, K: np.ndarray, D: Sequence[float], width: int, height: int):
        """(map_x, map_y) for cv2.remap, or None when D is all zero."""
        K = np.asarray(K, np.float64).reshape(3, 3)
        D = np.asarray(D if D is not None else (), np.float64).ravel()
        if D.size == 0 or not np.any(D):
            return None
        if not np.all(np.isfinite(D)) or not np.all(np.isfinite(K)):
            raise ValueError("camera_info K and D must be finite")
        key = (K.tobytes(), D.tobytes(), int(width), int(height))
        if key != self._key:
            self._maps = cv2.initUndistortRectifyMap(K, D, None, K, (int(width), int(height)), cv2.CV_16SC2)
            self._key = key
        return self._maps

    def rectify(self, image: np.ndarray, K: np.ndarray, D: Sequence[float]) -> np.ndarray:
        """The rectified image (same size, camera matrix K); the image itself when D is
        zero."""
        h, w = image.shape[:2]
        m = self.maps(K, D, w, h)
        if m is None:
            return image
        return cv2.remap(image, m[0], m[1], cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
