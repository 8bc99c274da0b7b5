"""Detection metrics of the passive detector on labelled frames (PASCAL VOC style).

Per frame, the placard rows of :mod:`~placard_discovery.training.frames` split
into *ground truth* (a population: e.g. boxes >= 12 px high and >= half visible) and
*ignored* (every other visible placard). Detections are matched greedily by decreasing
score at IoU >= 0.5 to unmatched ground truth (true positive). As in PASCAL VOC, every
other detection is a false positive: a second detection of an already-matched placard
and a loose box on one (IoU < 0.5) included; only a detection that lies on an ignored
placard (IoU >= 0.3 with it, or half of the detection inside it; VOC's "difficult")
counts neither way.

* ``ap50``: area under the all-points interpolated precision/recall curve (VOC 2010+);
* at the operating threshold: ``precision``, ``recall``, ``fp_per_100_frames``;
* ``recall_within_3m``: share of placards within 3 m of the camera, labelled size
  (>= 8 px high) and at least half visible, matched at IoU >= 0.5.
"""

from __future__ import annotations

from typing import Dict, List, Sequence, Tuple

import numpy as np

from placard_discovery.perception.detector import box_iou
from placard_discovery.training.frames import CLASS_PLACARD, MIN_BOX_HEIGHT_PX

IOU_MATCH = 0.5
IOU_IGNORE = 0.3
AP_MIN_HEIGHT_PX = 12.0


def split_rows(rows: np.ndarray, min_height_px: float, max_distance_m: float = np.inf,
               min_visible: float = 0.5) -> Tuple[np.ndarray, np.ndarray]:
    """(ground truth (K, 4), ignored (L, 4)) placard boxes of one frame's rows."""
    p = rows[rows[:, 1] == CLASS_PLACARD]
    h = p[:, 5] - p[:, 3]
    gt = (h >= min_height_px) & (p[:, 8] >= min_visible) & (p[:, 7] <= max_distance_m)
    return p[gt, 2:6], p[~gt, 2:6]


def ioa(det: np.ndarray, boxes: np.ndarray) -> np.ndarray:
    """Share of each detection's area inside each box, (len(det), len(boxes))."""
    ix = np.clip(np.minimum(det[:, None, 2], boxes[None, :, 2]) - np.maximum(det[:, None, 0], boxes[None, :, 0]), 0, None)
    iy = np.clip(np.minimum(det[:, None, 3], boxes[None, :, 3]) - np.maximum(det[:, None, 1], boxes[None, :, 1]), 0, None)
    area = np.maximum((det[:, 2] - det[:, 0]) * (det[:, 3] - det[:, 1]), 1e-9)
    return ix * iy / area[:, None]


def match_frame(det_boxes: np.ndarray, det_scores: np.ndarray, gt: np.ndarray, ignored: np.ndarray
                ) -> Tuple[np.ndarray, np.ndarray]:
    """Per detection: label 1 TP, 0 FP, -1 neither (on an ignored placard); and per gt:
    matched (bool). A duplicate of a matched placard is a FP (module doc)."""
    det_boxes = np.asarray(det_boxes, float).reshape(-1, 4)
    order = np.argsort(-np.asarray(det_scores), kind="stable")
    labels = np.zeros(len(det_boxes), int)
    matched = np.zeros(len(gt), bool)
    iou_g = box_iou(det_boxes, gt) if len(gt) else np.zeros((len(det_boxes), 0))
    ignored = ignored.reshape(-1, 4)
    if len(ignored) and len(det_boxes):
        on_ignored = ((box_iou(det_boxes, ignored) >= IOU_IGNORE) | (ioa(det_boxes, ignored) >= 0.5)).any(1)
    else:
        on_ignored = np.zeros(len(det_boxes), bool)
    for i in order:
        if len(gt):
            cand = np.where(~matched, iou_g[i], -1.0)
            j = int(np.argmax(cand))
            if cand[j] >= IOU_MATCH:
                matched[j] = True
                labels[i] = 1
                continue
        labels[i] = -1 if on_ignored[i] else 0
    return labels, matched


def average_precision(scores: np.ndarray, tp: np.ndarray, n_gt: int) -> float:
    """VOC all-points AP from the scores and TP flags of the counted (non-ignored) detections."""
    if n_gt == 0:
        return float("nan")
    order = np.argsort(-scores, kind="stable")
    tp = tp[order].astype(float)
    ctp, cfp = np.cumsum(tp), np.cumsum(1 - tp)
    rec = ctp / n_gt
    prec = ctp / np.maximum(ctp + cfp, 1e-9)
    mrec = np.concatenate([[0.0], rec, [1.0]])
    mpre = np.concatenate([[1.0], prec, [0.0]])
    mpre = np.maximum.accumulate(mpre[::-1])[::-1]
    idx = np.where(mrec[1:] != mrec[:-1])[0]
    return float(np.sum((mrec[idx + 1] - mrec[idx]) * mpre[idx + 1]))


def evaluate(per_frame: Sequence[Tuple[np.ndarray, np.ndarray]], rows_per_frame: Sequence[np.ndarray],
             threshold: float) -> Dict[str, float]:
    """Metrics (see module doc) from each frame's (scores (K,), boxes (K, 4)) after NMS at a
    low floor, and its label rows; ``threshold`` the operating score threshold."""
    n_frames = len(per_frame)
    all_s, all_tp = [], []
    n_gt = tp_op = fp_op = 0
    n_near = near_hit = 0
    for (scores, boxes), rows in zip(per_frame, rows_per_frame):
        gt, ign = split_rows(rows, AP_MIN_HEIGHT_PX)
        lab, _ = match_frame(boxes, scores, gt, ign)
        counted = lab >= 0
        all_s.append(scores[counted])
        all_tp.append(lab[counted] == 1)
        n_gt += len(gt)
        op = scores >= threshold
        tp_op += int(np.sum(lab[op] == 1))
        fp_op += int(np.sum(lab[op] == 0))
        gt3, ign3 = split_rows(rows, MIN_BOX_HEIGHT_PX, max_distance_m=3.0)
        _, m3 = match_frame(boxes[op], scores[op], gt3, ign3)
        n_near += len(gt3)
        near_hit += int(m3.sum())
    s = np.concatenate(all_s) if all_s else np.zeros(0)
    t = np.concatenate(all_tp) if all_tp else np.zeros(0, bool)
    return {"frames": n_frames, "placards_ap": n_gt, "placards_within_3m": n_near,
            "ap50": average_precision(s, t, n_gt),
            "precision": tp_op / max(1, tp_op + fp_op), "recall": tp_op / max(1, n_gt),
            "recall_within_3m": near_hit / max(1, n_near),
            "fp_per_100_frames": 100.0 * fp_op / max(1, n_frames), "threshold": float(threshold)}


def detections_at_floor(detector, images: Sequence[np.ndarray], source_size, floor: float = 0.05,
                        progress: bool = False) -> List[Tuple[np.ndarray, np.ndarray]]:
    """Run ``detector`` on each image (detector input size) and return (scores, boxes) after
    NMS at score >= ``floor``, boxes scaled to ``source_size`` (w, h) pixels."""
    sx = source_size[0] / images[0].shape[1]
    sy = source_size[1] / images[0].shape[0]
    out = []
    if progress:
        from tqdm import tqdm
        images = tqdm(images, desc="detect", unit="frame")
    for im in images:
        dets = detector.detect(im, score_threshold=floor)
        b = np.array([d.box for d in dets], float).reshape(-1, 4) * np.array([sx, sy, sx, sy])
        out.append((np.array([d.score for d in dets], float), b))
    return out


def best_f1_threshold(per_frame: Sequence[Tuple[np.ndarray, np.ndarray]], rows_per_frame: Sequence[np.ndarray],
                      thresholds=None) -> Dict:
    """The operating threshold of best F1 (precision and recall over placards >= 12 px
    high; ties: the higher threshold) among ``thresholds`` (default 0.20, 0.225, ...,
    0.95), with its metrics, ``f1`` and the ``curve``."""
    if thresholds is None:
        thresholds = np.round(np.arange(0.20, 0.951, 0.025), 3)
    best, best_f1, curve = None, -1.0, []
    for thr in thresholds:
        m = evaluate(per_frame, rows_per_frame, float(thr))
        f1 = 2 * m["precision"] * m["recall"] / max(1e-9, m["precision"] + m["recall"])
        curve.append({k: round(float(m[k]), 4) for k in ("threshold", "precision", "recall",
                                                         "recall_within_3m", "fp_per_100_frames")})
        if f1 >= best_f1:
            best, best_f1 = m, f1
    return {**best, "f1": best_f1, "curve": curve}
