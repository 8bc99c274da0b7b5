"""Placard corners from a binary segmentation mask (paper, Sec. "Corner Detection").

Two methods, both per contiguous mask region (``cv2.findContours``):

* ``paper``: the paper's recipe. A bounding box with an edge margin, Canny edges of the
  mask, Hough lines over the edges, k-means with K = 4 over the lines, the intersections
  of the four cluster lines that fall inside the box.
* ``refined``: a rough quadrilateral from the region's contour (``cv2.approxPolyDP``),
  a least-squares line fitted to the contour points of each side (half a pixel outward:
  contour points are the centres of the boundary pixels), optionally snapped to the
  intensity edge of the RGB image next to it, and the sub-pixel intersections of
  consecutive sides. Given the camera matrix K and the world's up direction in the camera
  frame (from the camera pose: placards hang on vertical walls), the two short sides
  (the placard's vertical edges, a few pixels long on a distant placard, so their
  directions are the least certain) are turned about their midpoints to pass through the
  vertical vanishing point ``K up`` (Hartley & Zisserman, Sec. 8.6).

Corners are returned as (4, 2) float arrays [px] in the order top-left, top-right,
bottom-right, bottom-left as seen in the image (the order of
:func:`placard_discovery._core.placard_model_corners`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import List, Optional, Tuple

import cv2
import numpy as np

METHODS = ("paper", "refined")
DEFAULT_METHOD = "refined"   # the better one in `placard-discovery bench scan` (docs/active_scan.md)


@dataclass
class CornerParams:
    """Parameters of the corner extraction (defaults for 640 x 480 images)."""
    min_area_px: int = 60            # smallest mask region considered [px^2]
    margin_px: int = 6               # edge margin around a region's bounding box [px]
    canny_low: int = 50              # Canny thresholds on the 0/255 mask
    canny_high: int = 150
    hough_rho_px: float = 1.0        # Hough accumulator resolution [px]
    hough_theta_rad: float = math.pi / 180.0
    hough_threshold_frac: float = 0.25  # votes needed, as a share of the box's shorter side
    kmeans_attempts: int = 5
    approx_eps_frac: float = 0.04    # approxPolyDP tolerance, share of the contour perimeter
    side_trim_frac: float = 0.15     # share of each side dropped next to the rough corners
    snap_to_image: bool = True       # refine each side on the RGB intensity edge
    snap_band_px: float = 6.0        # search band around the mask's side [px]
    snap_max_turn_deg: float = 15.0  # largest turn of a side by the snap [deg]
    complete_by_colour: bool = True  # grow a partial network mask over the placard's colour
    colour_tol: float = 28.0         # Lab distance to the region's median colour still placard
    grow_frac: float = 0.6           # search box growth, share of the region's larger side
    vertical_max_turn_deg: float = 60.0  # largest turn of a short side onto the vertical


def order_corners(pts: np.ndarray) -> np.ndarray:
    """Four points ordered top-left, top-right, bottom-right, bottom-left (image y down):
    clockwise around the centroid, starting at the one with the smallest x + y."""
    pts = np.asarray(pts, float).reshape(4, 2)
    c = pts.mean(axis=0)
    ang = np.arctan2(pts[:, 1] - c[1], pts[:, 0] - c[0])  # clockwise on screen as it grows
    pts = pts[np.argsort(ang)]
    start = int(np.argmin(pts[:, 0] + pts[:, 1]))
    return np.roll(pts, -start, axis=0)


def mask_regions(mask: np.ndarray, min_area_px: int) -> List[np.ndarray]:
    """Outer contours (N, 1, 2) of the contiguous regions of a binary mask, largest first."""
    m = (np.asarray(mask) > 0).astype(np.uint8)
    contours, _ = cv2.findContours(m, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
    contours = [c for c in contours if cv2.contourArea(c) >= min_area_px]
    return sorted(contours, key=cv2.contourArea, reverse=True)


def _intersect(l1: Tuple[np.ndarray, float], l2: Tuple[np.ndarray, float]) -> Optional[np.ndarray]:
    """Intersection of two lines n . p = rho; None when (near) parallel."""
    A = np.array([l1[0], l2[0]])
    if abs(np.linalg.det(A)) < 1e-6:
        return None
    return np.linalg.solve(A, np.array([l1[1], l2[1]]))


def _box(contour: np.ndarray, margin: int, shape) -> Tuple[int, int, int, int]:
    x, y, w, h = cv2.boundingRect(contour)
    H, W = shape[:2]
    return max(0, x - margin), max(0, y - margin), min(W, x + w + margin), min(H, y + h + margin)


def corners_paper(mask: np.ndarray, contour: np.ndarray, params: CornerParams = CornerParams()
                  ) -> Optional[np.ndarray]:
    """The paper's method on one region: box + margin, Canny, Hough, k-means K=4, the
    intersections inside the box. None when it does not give exactly four corners."""
    x0, y0, x1, y1 = _box(contour, params.margin_px, mask.shape)
    region = np.zeros((y1 - y0, x1 - x0), np.uint8)
    cv2.drawContours(region, [contour - [x0, y0]], -1, 255, thickness=cv2.FILLED)
    edges = cv2.Canny(region, params.canny_low, params.canny_high)
    votes = max(5, int(params.hough_threshold_frac * min(region.shape)))
    lines = cv2.HoughLines(edges, params.hough_rho_px, params.hough_theta_rad, votes)
    if lines is None or len(lines) < 4:
        return None
    # A line n . p = rho is a point of the plane once written as its foot point rho * n
    # from the box centre: unique per line (no theta / theta + pi ambiguity) and the four
    # sides of a placard sit far apart.
    c = np.array([(x1 - x0) / 2.0, (y1 - y0) / 2.0])
    feats = []
    for rho, theta in lines[:, 0]:
        n = np.array([math.cos(theta), math.sin(theta)])
        r = rho - n @ c
        feats.append(n * r)
    feats = np.float32(feats)
    if len(np.unique(np.round(feats, 1), axis=0)) < 4:
        return None
    criteria = (cv2.TERM_CRITERIA_EPS + cv2.TERM_CRITERIA_MAX_ITER, 50, 0.01)
    cv2.setRNGSeed(0)
    _, _, centres = cv2.kmeans(feats, 4, None, criteria, params.kmeans_attempts, cv2.KMEANS_PP_CENTERS)
    cl = []
    for f in centres:
        r = float(np.linalg.norm(f))
        if r < 1e-6:
            return None
        n = f / r
        cl.append((n, r + float(n @ c)))  # back to crop coordinates
    pts = []
    for i in range(4):
        for j in range(i + 1, 4):
            p = _intersect(cl[i], cl[j])
            if p is not None and -0.5 <= p[0] <= region.shape[1] - 0.5 and -0.5 <= p[1] <= region.shape[0] - 0.5:
                pts.append(p)
    if len(pts) != 4:
        return None
    return order_corners(np.array(pts) + [x0, y0])


def _rough_quad(contour: np.ndarray, eps_frac: float) -> Optional[np.ndarray]:
    peri = cv2.arcLength(contour, True)
    for f in (eps_frac, eps_frac * 0.5, eps_frac * 1.5, eps_frac * 2.0, eps_frac * 3.0):
        q = cv2.approxPolyDP(contour, f * peri, True)
        if len(q) == 4 and cv2.isContourConvex(q):
            return q[:, 0, :].astype(float)
    # fall back on the minimum-area rectangle
    box = cv2.boxPoints(cv2.minAreaRect(contour))
    return box.astype(float)


def _fit_line(pts: np.ndarray) -> Optional[Tuple[np.ndarray, float]]:
    """Total least squares line n . p = rho through points (N, 2)."""
    if len(pts) < 2:
        return None
    m = pts.mean(axis=0)
    _, _, vt = np.linalg.svd(pts - m, full_matrices=False)
    n = vt[1]
    return n, float(n @ m)


def _gradient_across(grad, n, sx, sy) -> np.ndarray:
    """The image gradient's component along the unit normal ``n`` [grey levels/px],
    bilinearly sampled at the float32 pixel arrays (sx, sy)."""
    gx, gy = grad[0], grad[1]
    return cv2.remap(gx, sx, sy, cv2.INTER_LINEAR) * n[0] + cv2.remap(gy, sx, sy, cv2.INTER_LINEAR) * n[1]


def _snap_side(gray_grad, line, a, b, band_px):
    """Move a side onto the image's intensity edge: for samples along the segment a-b,
    the gradient-magnitude peak (parabolic sub-pixel) along the normal within the band;
    a line fit of the peaks. None when too few peaks."""
    n, rho = line
    H, W = gray_grad[2].shape
    L = float(np.linalg.norm(b - a))
    if L < 4:
        return None
    ts = np.linspace(0.15, 0.85, max(5, int(L * 0.7 / 1.0)))
    offs = np.arange(-band_px, band_px + 0.01, 0.5)
    base = a[None, :] + (b - a)[None, :] * ts[:, None]
    samples = base[:, None, :] + offs[None, :, None] * n[None, None, :]
    sx = samples[..., 0].astype(np.float32)
    sy = samples[..., 1].astype(np.float32)
    if sx.min() < 1 or sy.min() < 1 or sx.max() > W - 2 or sy.max() > H - 2:
        return None
    # gradient component along the normal (the edge crosses the side along n)
    g = np.abs(_gradient_across(gray_grad, n, sx, sy))
    pts = []
    centre_i = len(offs) // 2
    for k in range(len(ts)):
        row = g[k]
        peak = float(row.max())
        if peak < 8.0:
            continue
        # local maxima at least half the strongest: the one nearest the mask's side (the
        # placard's outer edge rather than its frame's inner edge or the text)
        cand = [j for j in range(1, len(row) - 1)
                if row[j] >= 0.5 * peak and row[j] >= row[j - 1] and row[j] >= row[j + 1]]
        if not cand:
            continue
        i = min(cand, key=lambda j: abs(j - centre_i))
        y0, y1, y2 = row[i - 1], row[i], row[i + 1]
        den = y0 - 2 * y1 + y2
        d = 0.5 * (y0 - y2) / den if abs(den) > 1e-9 else 0.0
        off = offs[i] + 0.5 * d
        pts.append(base[k] + off * n)
    if len(pts) < 5:
        return None
    return _fit_line(np.array(pts))


def _corners_of(lines) -> Optional[np.ndarray]:
    """Corners of four sides (side i runs from corner i to corner i + 1)."""
    out = []
    for i in range(4):
        p = _intersect(lines[(i - 1) % 4], lines[i])
        if p is None:
            return None
        out.append(p)
    return np.array(out)


def complete_region(rgb: np.ndarray, contour: np.ndarray, params: CornerParams = CornerParams()
                    ) -> np.ndarray:
    """The region grown over the pixels of its own colour: a network mask that covers only
    part of a placard (a close, large one) is completed to the whole face. The median Lab
    colour of the region's pixels; pixels within ``colour_tol`` of it in a box grown by
    ``grow_frac``; closed (the text is another colour), the component that holds most of
    the region, holes filled. Returns its outer contour (the input one when growing fails
    or leaks far)."""
    x, y, w, h = cv2.boundingRect(contour)
    g = int(params.grow_frac * max(w, h)) + 4
    H, W = rgb.shape[:2]
    x0, y0, x1, y1 = max(0, x - g), max(0, y - g), min(W, x + w + g), min(H, y + h + g)
    lab = cv2.cvtColor(np.ascontiguousarray(rgb[y0:y1, x0:x1]), cv2.COLOR_RGB2LAB).astype(np.float32)
    region = np.zeros((y1 - y0, x1 - x0), np.uint8)
    cv2.drawContours(region, [contour - [x0, y0]], -1, 1, thickness=cv2.FILLED)
    inside = lab[region > 0]
    if len(inside) < 10:
        return contour
    ref = np.median(inside, axis=0)
    near = (np.linalg.norm(lab - ref, axis=2) < params.colour_tol).astype(np.uint8)
    k = max(3, int(0.25 * min(w, h)) | 1)
    near = cv2.morphologyEx(near | region, cv2.MORPH_CLOSE, cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (k, k)))
    n, lbl = cv2.connectedComponents(near)
    if n < 2:
        return contour
    counts = np.bincount(lbl[region > 0], minlength=n)
    counts[0] = 0
    comp = (lbl == int(np.argmax(counts))).astype(np.uint8)
    cs, _ = cv2.findContours(comp, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
    if not cs:
        return contour
    c = max(cs, key=cv2.contourArea) + [x0, y0]
    bx, by, bw, bh = cv2.boundingRect(c)
    # leaked into the wall (same colour) or the box edge: keep the network's region
    if bx <= x0 or by <= y0 or bx + bw >= x1 or by + bh >= y1 or cv2.contourArea(c) > 6.0 * cv2.contourArea(contour):
        return contour
    return c


def vertical_vanishing_point(K: np.ndarray, T_map_camera: np.ndarray) -> np.ndarray:
    """Homogeneous image point (3,) where the images of vertical lines meet: ``K up`` with
    ``up`` the map's z axis in the (optical) camera frame."""
    K = np.asarray(K, float).reshape(3, 3)
    R_map_camera = np.asarray(T_map_camera, float).reshape(4, 4)[:3, :3]
    return K @ (R_map_camera.T @ np.array([0.0, 0.0, 1.0]))


def _vertical_sides(lines, vertical: np.ndarray, params: CornerParams):
    """The short sides of a quad of lines (n, rho) (n . p = rho, outward n; top, right,
    bottom, left) turned about their midpoints to pass through the homogeneous vanishing
    point ``vertical``; a side that would turn by more than ``vertical_max_turn_deg`` is
    left as it is. None when the quad has no corners."""
    quad = _corners_of(lines)
    if quad is None:
        return None
    side_len = [float(np.linalg.norm(quad[(i + 1) % 4] - quad[i])) for i in range(4)]
    short = (1, 3) if side_len[0] + side_len[2] >= side_len[1] + side_len[3] else (0, 2)
    v = np.asarray(vertical, float).ravel()
    out = list(lines)
    for i in short:
        mid = 0.5 * (quad[i] + quad[(i + 1) % 4])
        # direction from the midpoint to v (v[2] ~ 0: a point at infinity, a direction)
        d = v[:2] - mid * v[2]
        norm = float(np.linalg.norm(d))
        if not np.isfinite(norm) or norm < 1e-12:
            continue
        n_new = np.array([-d[1], d[0]]) / norm
        n_old = lines[i][0]
        if n_new @ n_old < 0:
            n_new = -n_new
        if n_new @ n_old < math.cos(math.radians(params.vertical_max_turn_deg)):
            continue
        out[i] = (n_new, float(n_new @ mid))
    return out


def _image_gradient(rgb: np.ndarray):
    gray = cv2.cvtColor(rgb, cv2.COLOR_RGB2GRAY) if rgb.ndim == 3 else rgb
    gray = cv2.GaussianBlur(gray.astype(np.float32), (0, 0), 0.8)
    gx = cv2.Sobel(gray, cv2.CV_32F, 1, 0, ksize=3) / 8.0
    gy = cv2.Sobel(gray, cv2.CV_32F, 0, 1, ksize=3) / 8.0
    return gx, gy, cv2.magnitude(gx, gy)


def _sides(contour: np.ndarray, params: CornerParams, grad) -> Optional[list]:
    """The four sides (outward normal, offset) of a region's contour: line fits to the
    contour, snapped to the image edge when ``grad`` is given. None on failure."""
    quad = _rough_quad(contour, params.approx_eps_frac)
    if quad is None:
        return None
    quad = order_corners(quad)
    pts = contour[:, 0, :].astype(float)
    centre = quad.mean(axis=0)
    lines = []
    for i in range(4):
        a, b = quad[i], quad[(i + 1) % 4]
        d = b - a
        L = float(np.linalg.norm(d))
        if L < 2:
            return None
        u = d / L
        s = (pts - a) @ u
        dist = np.abs((pts - a) @ np.array([-u[1], u[0]]))
        sel = (s > params.side_trim_frac * L) & (s < (1 - params.side_trim_frac) * L) & (dist < max(2.0, 0.1 * L))
        line = _fit_line(pts[sel]) if sel.sum() >= 3 else _fit_line(np.array([a, b]))
        if line is None:
            return None
        n, rho = line
        if n @ (a - centre) < 0:  # outward normal
            n, rho = -n, -rho
        rho += 0.5  # contour points are boundary-pixel centres, half a pixel inside
        lines.append((n, rho))
    if grad is not None:
        # Snap each side to the intensity edge next to it, twice: the second pass starts
        # from the corners of the first (a coarse network mask can be a few px off). A
        # side with no edge in the band (out on a plain wall) looks twice as far.
        for band in (params.snap_band_px, 0.5 * params.snap_band_px):
            quad_now = _corners_of(lines)
            if quad_now is None:
                return None
            for i in range(4):
                n, rho = lines[i]
                a, b = quad_now[i], quad_now[(i + 1) % 4]
                snapped = _snap_side(grad, (n, rho), a, b, band)
                if snapped is None and band == params.snap_band_px:
                    snapped = _snap_side(grad, (n, rho), a, b, 2.0 * band)
                if snapped is None:
                    continue
                n2, rho2 = snapped
                if n2 @ n < 0:
                    n2, rho2 = -n2, -rho2
                if n2 @ n > math.cos(math.radians(params.snap_max_turn_deg)):
                    lines[i] = (n2, rho2)
    out = _corners_of(lines)
    if out is None:
        return None
    # a corner may not move far from the rough quad: guards against a bad snap
    if np.max(np.linalg.norm(out - quad, axis=1)) > max(10.0, 0.25 * np.linalg.norm(quad[1] - quad[0])):
        return None
    return lines


def _edge_support(grad, lines) -> float:
    """How well a quadrilateral's sides lie on image edges: per side, the median over
    samples along it of the gradient across it [grey levels/px]; the weakest side's. A
    side out on a plain wall scores near zero, one on the placard's outline high; a side
    across the text (strokes here and there) has a low median."""
    quad = _corners_of(lines)
    if quad is None:
        return 0.0
    H, W = grad[0].shape
    support = []
    for i, (n, _) in enumerate(lines):
        a, b = quad[i], quad[(i + 1) % 4]
        ts = np.linspace(0.15, 0.85, max(5, int(0.7 * np.linalg.norm(b - a))))
        p = a[None, :] + (b - a)[None, :] * ts[:, None]
        inside = (p[:, 0] >= 0) & (p[:, 0] <= W - 1) & (p[:, 1] >= 0) & (p[:, 1] <= H - 1)
        if not inside.any():
            return 0.0
        sx, sy = p[inside, 0].astype(np.float32)[None], p[inside, 1].astype(np.float32)[None]
        support.append(float(np.median(np.abs(_gradient_across(grad, n, sx, sy)))))
    return min(support)


def corners_refined(mask: np.ndarray, contour: np.ndarray, params: CornerParams = CornerParams(),
                    rgb: Optional[np.ndarray] = None,
                    vertical: Optional[np.ndarray] = None) -> Optional[np.ndarray]:
    """Line fits to the region's contour (and, with ``rgb``, to the image edge next to
    each side), with ``vertical`` (the homogeneous vertical vanishing point, see
    :func:`vertical_vanishing_point`) the short sides through it, sub-pixel intersections
    of consecutive sides. With ``rgb`` and ``params.complete_by_colour`` the region grown
    over the placard's colour (:func:`complete_region`) is fitted too, and its sides are
    kept when they lie on stronger image edges than the network region's own (a partial
    mask is completed; a mask that already reaches the wall is not grown over it).
    None on failure."""
    grad = _image_gradient(rgb) if rgb is not None and params.snap_to_image else None
    lines = _sides(contour, params, grad)
    if rgb is not None and params.complete_by_colour:
        grown = complete_region(rgb, contour, params)
        if grown is not contour:
            grown_lines = _sides(grown, params, grad)
            if grown_lines is not None and (lines is None or grad is None
                                            or _edge_support(grad, grown_lines) > _edge_support(grad, lines)):
                lines = grown_lines
    if lines is None:
        return None
    if vertical is not None:  # (bounded by its own turn limit: it corrects a sheared mask)
        lines = _vertical_sides(lines, vertical, params)
        if lines is None:
            return None
    return _corners_of(lines)


def extract_corners(mask: np.ndarray, method: str = DEFAULT_METHOD, rgb: Optional[np.ndarray] = None,
                    params: CornerParams = CornerParams(),
                    box: Optional[Tuple[float, float, float, float]] = None,
                    vertical: Optional[np.ndarray] = None) -> List[np.ndarray]:
    """Corners (4, 2) [px] of every placard region of a binary mask (largest first);
    regions where the method fails are left out. ``box`` = (x_min, y_min, x_max, y_max)
    keeps only regions whose centre lies in it; ``vertical`` (the vertical vanishing
    point, :func:`vertical_vanishing_point`) puts the refined method's short sides on it."""
    if method not in METHODS:
        raise ValueError(f"unknown corner method {method!r} (one of {', '.join(METHODS)})")
    out = []
    for contour in mask_regions(mask, params.min_area_px):
        if box is not None:
            m = contour[:, 0, :].mean(axis=0)
            if not (box[0] <= m[0] <= box[2] and box[1] <= m[1] <= box[3]):
                continue
        c = corners_paper(mask, contour, params) if method == "paper" else \
            corners_refined(mask, contour, params, rgb, vertical)
        if c is not None and np.all(np.isfinite(c)):
            out.append(c)
    return out
