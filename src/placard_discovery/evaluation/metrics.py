"""The paper's placard metrics (Table 2): TPR, E[FP], P(err | TP), E[dx | TP].

A registered placard is a true positive when it lies within ``match_radius_m`` (0.5 m)
of a ground-truth placard; each ground-truth placard matches at most one registered
placard, chosen by an optimal assignment on distance (so that two registrations near
one placard count one TP and one FP, whatever their order). Distances are 3-D.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np
from scipy.optimize import linear_sum_assignment


@dataclass
class PlacardMatch:
    registered: int       # index into the registered list
    ground_truth: int     # index into the ground-truth list
    distance_m: float
    text_ok: bool


@dataclass
class PlacardScores:
    n_gt: int
    n_registered: int
    matches: List[PlacardMatch] = field(default_factory=list)

    @property
    def tp(self) -> int:
        return len(self.matches)

    @property
    def fp(self) -> int:
        return self.n_registered - self.tp

    @property
    def fn(self) -> int:
        return self.n_gt - self.tp

    @property
    def tpr(self) -> float:
        return self.tp / self.n_gt if self.n_gt else 0.0

    @property
    def read_err(self) -> float:
        """P(err | TP): share of true positives whose text is not exactly right."""
        return sum(not m.text_ok for m in self.matches) / self.tp if self.tp else 0.0

    @property
    def loc_err_m(self) -> float:
        """E[dx | TP]: mean position error of the true positives [m]."""
        return float(np.mean([m.distance_m for m in self.matches])) if self.tp else 0.0

    def as_dict(self) -> Dict[str, float]:
        return {"n_gt": self.n_gt, "n_registered": self.n_registered, "tp": self.tp,
                "fp": self.fp, "fn": self.fn, "tpr": round(self.tpr, 4),
                "read_err": round(self.read_err, 4), "loc_err_m": round(self.loc_err_m, 4)}


def normalize_text(text: str) -> str:
    return text.strip().upper()


def score_placards(registered: Sequence[Tuple[Sequence[float], str]],
                   ground_truth: Sequence[Tuple[Sequence[float], str]],
                   match_radius_m: float = 0.5) -> PlacardScores:
    """Match registered (position, text) pairs to ground-truth (position, text) pairs."""
    scores = PlacardScores(n_gt=len(ground_truth), n_registered=len(registered))
    if not registered or not ground_truth:
        return scores
    R = np.array([np.asarray(p, dtype=float) for p, _ in registered])
    G = np.array([np.asarray(p, dtype=float) for p, _ in ground_truth])
    D = np.linalg.norm(R[:, None, :] - G[None, :, :], axis=2)
    # Pairs beyond the radius must never be chosen: give them a cost above any real match.
    cost = np.where(D <= match_radius_m, D, 1e6)
    rows, cols = linear_sum_assignment(cost)
    for r, c in zip(rows, cols):
        if D[r, c] <= match_radius_m:
            scores.matches.append(PlacardMatch(
                registered=int(r), ground_truth=int(c), distance_m=float(D[r, c]),
                text_ok=normalize_text(registered[r][1]) == normalize_text(ground_truth[c][1])))
    return scores


# What became of each ground-truth placard, first match wins (see placard_fates).
FATES = ("found", "misread", "scanned_not_read", "drive_failed", "no_viewpoint", "no_waypoint",
         "detected_not_attempted", "seen_not_detected", "never_seen")


def placard_fates(scores: PlacardScores, ground_truth: Sequence[Sequence[float]],
                  attempts: Sequence[Dict], detected: Sequence[bool], seen: Sequence[bool],
                  attempt_radius_m: float = 1.0, unattempted: Optional[str] = None) -> List[str]:
    """The fate of each ground-truth placard (one of FATES), to say where a missed one
    was lost:

    - ``found`` / ``misread``: registered within the match radius, text right / wrong;
    - an attempt of the strategy (dicts with ``position``, ``count``, ``searches``,
      ``scanned``; one with ``far_only`` and no interrupt or scan is only a sighting from
      afar, not an attempt) within ``attempt_radius_m``: ``scanned_not_read`` (a scan from its
      viewpoint registered nothing here), ``drive_failed`` (interrupts spent on drives that
      did not arrive), ``no_viewpoint`` (no free or reachable viewpoint was ever found);
    - else ``unattempted`` when the strategy names one (WD: ``no_waypoint``, no wall
      waypoint faces it: its wall gave no Hough segment or no free waypoint; WD's attempts
      are its waypoints, at the wall point each faces), or ``detected_not_attempted`` (the
      passive detector boxed it, but no attempt followed: plane fit refused, out of range,
      seen as registered), ``seen_not_detected`` (its wall was in the camera's view) or
      ``never_seen``.
    """
    G = np.asarray([np.asarray(p, float)[:2] for p in ground_truth]).reshape(-1, 2)
    fates = [""] * len(G)
    for m in scores.matches:
        fates[m.ground_truth] = "found" if m.text_ok else "misread"
    attempts = [a for a in attempts
                if not (a.get("far_only") and a.get("count", 0) == 0 and not a.get("scanned"))]
    A = np.asarray([np.asarray(a["position"], float)[:2] for a in attempts]).reshape(-1, 2)
    for i, g in enumerate(G):
        if fates[i]:
            continue
        if len(A):
            d = np.linalg.norm(A - g, axis=1)
            j = int(np.argmin(d))
            if d[j] <= attempt_radius_m:
                a = attempts[j]
                fates[i] = ("scanned_not_read" if a.get("scanned") else
                            "drive_failed" if a.get("count", 0) > 0 else "no_viewpoint")
                continue
        fates[i] = (unattempted if unattempted else "detected_not_attempted" if detected[i] else
                    "seen_not_detected" if seen[i] else "never_seen")
    return fates
