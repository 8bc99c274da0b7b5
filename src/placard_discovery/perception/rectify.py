"""Rectification of a distorted colour image, as image_proc's ``rectify`` does.

A camera whose ``camera_info`` has distortion coefficients ``D`` (plumb_bob) gives raw
images through its lens; the perception path (detector, scanner) works on the rectified
image, whose camera matrix is the left 3 x 3 of ``camera_info.P`` (image_geometry's rule;
the simulator's P is its K: the rectified image keeps the raw one's size and intrinsics,
corners the lens pushed outside the frame are filled from the nearest edge).
:class:`Rectifier` builds OpenCV's undistortion maps once per (K, D, R, P, size) and
rectifies frame after frame; with no distortion it passes images through. Both drivers use
it: the lock-step runner on each frame, the ``rectify`` node on ``image_raw``.
"""

from __future__ import annotations

from typing import Optional, Sequence, Tuple

import cv2
import numpy as np


def rectified_matrix(K: Sequence[float], P: Optional[Sequence[float]] = None) -> np.ndarray:
    """The rectified image's 3 x 3 camera matrix: P's left 3 x 3 when P is set (a
    camera_info's 12 values), else K."""
    if P is not None and len(P) == 12 and np.any(np.asarray(P, float)):
        return np.asarray(P, np.float64).reshape(3, 4)[:, :3].copy()
    return np.asarray(K, np.float64).reshape(3, 3).copy()


class Rectifier:
    """Undistorts images of one camera (plumb_bob ``D``, intrinsics ``K``)."""

    def __init__(self):
        self._key: Optional[Tuple] = None
        self._maps = None

    def maps(self, K, D, width: int, height: int, R=None, P=None):
        """(map1, map2) for cv2.remap, or None when D is all zero. ``R`` (3 x 3, default
        identity) and ``P`` (3 x 4 or its 12 values, default K) as in camera_info."""
        K = np.asarray(K, np.float64).reshape(3, 3)
        D = np.asarray(D if D is not None else (), np.float64).ravel()
        if D.size == 0 or not np.any(D):
            return None
        new_K = rectified_matrix(K.ravel(), None if P is None else np.asarray(P, float).ravel())
        R = np.eye(3) if R is None or not np.any(R) else np.asarray(R, np.float64).reshape(3, 3)
        if not all(np.all(np.isfinite(a)) for a in (K, D, R, new_K)):
            raise ValueError("camera_info K, D, R and P must be finite")
        key = (K.tobytes(), D.tobytes(), R.tobytes(), new_K.tobytes(), int(width), int(height))
        if key != self._key:
            self._maps = cv2.initUndistortRectifyMap(K, D, R, new_K, (int(width), int(height)),
                                                     cv2.CV_16SC2)
            self._key = key
        return self._maps

    def frame(self, frame):
        """A records.Frame with its colour image rectified (camera matrix K) and no D."""
        if frame.D is not None:
            frame.rgb = self.rectify(frame.rgb, frame.K, frame.D)
            frame.D = None
        return frame

    def rectify(self, image: np.ndarray, K, D, R=None, P=None,
                interpolation: int = cv2.INTER_LINEAR) -> np.ndarray:
        """The rectified image (same size, camera matrix P or K); the image itself when D
        is zero. ``interpolation``: OpenCV's (0 nearest, 1 linear, 2 cubic, 4 Lanczos)."""
        h, w = image.shape[:2]
        m = self.maps(K, D, w, h, R, P)
        if m is None:
            return image
        return cv2.remap(image, m[0], m[1], interpolation, borderMode=cv2.BORDER_REPLICATE)
