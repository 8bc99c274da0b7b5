"""Correlative scan matching (Olson, ICRA 2009) on the floor plane: a loop closure's
initial guess from farther than VGICP's pairing distance.

The target (an older stretch of keyframes' points, projected on the floor plane) becomes
a likelihood field: each cell holds ``exp(-d^2 / 2 sigma^2)`` of its distance ``d`` to the
nearest target point (OpenCV's distance transform). For each heading of a grid around the
guess the source points are rasterized and OpenCV's template matching correlates them
with the field at every translation of the search window at once; a pose's score is the
mean likelihood of the source points there. The best pose is returned unless a pose
farther than ``ambiguity_m`` from it scores nearly as well (a corridor's length, a row of
like rooms): a wrong loop closure is worse than none. The match is exhaustive over the
window, so it cannot be caught in a local minimum as ICP-like registration can; it is only
as fine as the grid (``resolution_m``, ``step_rad``): VGICP refines it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional, Tuple

import numpy as np


@dataclass
class CorrelativeParams:
    resolution_m: float = 0.05       # the field's cells and the translation step [m]
    search_m: float = 1.0            # translations within this of the guess, each axis [m]
    search_rad: float = 0.08         # headings within this of the guess [rad]
    step_rad: float = 0.01           # the heading step [rad]
    sigma_m: float = 0.07            # the likelihood field's fall-off [m]
    z_band_m: Tuple[float, float] = (0.15, 2.0)   # points at these heights are walls [m]
    min_points: int = 100            # fewer source or target points: no match
    min_score: float = 0.5           # the best pose's mean likelihood at least this
    ambiguity_m: float = 0.3         # poses farther than this from the best ...
    max_ambiguity: float = 0.9       # ... scoring above this fraction of it: ambiguous


@dataclass
class Match:
    pose: Tuple[float, float, float]   # the source's (x, y, yaw) in the target's frame
    score: float                       # its mean likelihood, 0..1
    ambiguity: float                   # the best score farther than ambiguity_m, over score
    guess_score: float                 # the guess's own score


def floor_points(points: np.ndarray, params: CorrelativeParams) -> np.ndarray:
    """(N, 2) x, y of the points (N, >= 3; z up) whose height is in ``z_band_m``."""
    p = np.asarray(points, float)
    lo, hi = params.z_band_m
    keep = (p[:, 2] >= lo) & (p[:, 2] <= hi)
    return p[keep, :2]


def _rotate(xy: np.ndarray, yaw: float, t) -> np.ndarray:
    c, s = math.cos(yaw), math.sin(yaw)
    return xy @ np.array([[c, s], [-s, c]]) + np.asarray(t, float)


def match(target_xy: np.ndarray, source_xy: np.ndarray, guess: Tuple[float, float, float],
          params: Optional[CorrelativeParams] = None) -> Tuple[Optional[Match], str]:
    """The source's pose in the target's frame: ``(Match, "")``, or ``(None, why)`` when
    there are too few points, the best score is low or the best pose is ambiguous."""
    import cv2
    p = params or CorrelativeParams()
    target_xy = np.asarray(target_xy, float).reshape(-1, 2)
    source_xy = np.asarray(source_xy, float).reshape(-1, 2)
    if len(target_xy) < p.min_points or len(source_xy) < p.min_points:
        return None, "too few points"
    res = p.resolution_m
    S = max(1, int(round(p.search_m / res)))
    n = max(0, int(round(p.search_rad / p.step_rad)))
    yaws = guess[2] + p.step_rad * np.arange(-n, n + 1)
    placed = [_rotate(source_xy, yaw, guess[:2]) for yaw in yaws]
    everything = np.vstack(placed)
    margin = (S + 2) * res + 3.0 * p.sigma_m
    lo = everything.min(axis=0) - margin
    size = np.ceil((everything.max(axis=0) + margin - lo) / res).astype(int) + 1   # (cols, rows)
    cells = np.floor((target_xy - lo) / res).astype(int)
    inside = (cells[:, 0] >= 0) & (cells[:, 1] >= 0) & (cells[:, 0] < size[0]) & (cells[:, 1] < size[1])
    if inside.sum() < p.min_points:
        return None, "too few target points near the guess"
    free = np.full((size[1], size[0]), 255, np.uint8)
    free[cells[inside, 1], cells[inside, 0]] = 0
    d = cv2.distanceTransform(free, cv2.DIST_L2, cv2.DIST_MASK_PRECISE) * res
    field = np.exp(-0.5 * (d / p.sigma_m) ** 2).astype(np.float32)
    scores = np.empty((len(yaws), 2 * S + 1, 2 * S + 1), np.float32)
    for k, pts in enumerate(placed):
        pix = np.floor((pts - lo) / res).astype(int)
        pmin, pmax = pix.min(axis=0), pix.max(axis=0)
        template = np.zeros((pmax[1] - pmin[1] + 1, pmax[0] - pmin[0] + 1), np.float32)
        np.add.at(template, (pix[:, 1] - pmin[1], pix[:, 0] - pmin[0]), 1.0)
        crop = field[pmin[1] - S:pmax[1] + S + 1, pmin[0] - S:pmax[0] + S + 1]
        scores[k] = cv2.matchTemplate(crop, template, cv2.TM_CCORR)   # [i, j]: shift (j - S, i - S)
    scores /= len(source_xy)
    k, i, j = np.unravel_index(int(np.argmax(scores)), scores.shape)
    best = float(scores[k, i, j])
    ii, jj = np.mgrid[0:2 * S + 1, 0:2 * S + 1]
    far = np.hypot(ii - i, jj - j) * res > p.ambiguity_m
    second = float(scores[:, far].max()) if far.any() else 0.0
    m = Match(pose=(guess[0] + (j - S) * res, guess[1] + (i - S) * res, float(yaws[k])),
              score=best, ambiguity=second / best if best > 0 else 1.0,
              guess_score=float(scores[n, S, S]))
    if best < p.min_score:
        return None, f"best score {best:.2f} under {p.min_score:.2f}"
    if m.ambiguity > p.max_ambiguity:
        return None, f"ambiguous: a pose {p.ambiguity_m:.2f} m away scores {m.ambiguity:.2f} of the best"
    return m, ""
