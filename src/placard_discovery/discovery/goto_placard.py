"""Go to a registered placard ("go to 3.414B"): which placard, where to stand, arrived.

Both drivers use these: ``placard-discovery goto`` (the simulator, the navigator
in-process) and the ``goto_placard`` node (a GoToPlacard action over move_base).

- :func:`lookup`: the placard whose text is the query (case and surrounding space
  ignored); else those of the same room number (the text without a trailing letter, so
  "3.414" and "3.414C" both give 3.414A and 3.414B); else those one edit away ("3.41B"
  -> 3.414B). One candidate is the target; several are choices a user picks from, and
  nothing is driven.
- :func:`stand_pose`: in front of the placard, facing it: the first free cell along its
  normal from ``min_dist_m`` to ``max_dist_m``, then obliquely (IFE's viewpoint rule,
  :func:`~placard_discovery.discovery.viewpoint.choose_viewpoint`).
- :func:`arrived`: within ``tolerance_m`` of that pose and ``tolerance_deg`` of its yaw.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from types import SimpleNamespace
from typing import Callable, List, Optional, Sequence, Tuple

import numpy as np

from placard_discovery.discovery.port import free_on_costmap
from placard_discovery.discovery.viewpoint import PlaneFit, Viewpoint, choose_viewpoint

SUFFIX = re.compile(r"[A-Z]$")


@dataclass
class Lookup:
    """What a query found: ``how`` is exact, room (same room number), near (one edit) or
    none; ``choices`` every candidate, best first; ``target`` the one to drive to when
    there is exactly one."""

    query: str
    how: str
    choices: List = field(default_factory=list)

    @property
    def target(self):
        return self.choices[0] if len(self.choices) == 1 else None

    def describe(self) -> str:
        texts = ", ".join(p.text for p in self.choices)
        if self.how == "none":
            return f"no registered placard reads {self.query!r} or one like it"
        if self.target is not None:
            return f"{self.query!r}: {self.target.text} ({self.how} match)"
        return f"{self.query!r} matches {len(self.choices)} placards ({self.how}): {texts}; say which"


def _key(text: str) -> str:
    return text.strip().upper()


def _room(text: str) -> str:
    return SUFFIX.sub("", _key(text))


def edit_distance(a: str, b: str) -> int:
    """Levenshtein distance (insertions, deletions, substitutions)."""
    prev = list(range(len(b) + 1))
    for i, ca in enumerate(a, 1):
        cur = [i]
        for j, cb in enumerate(b, 1):
            cur.append(min(prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (ca != cb)))
        prev = cur
    return prev[-1]


def lookup(placards: Sequence, query: str) -> Lookup:
    """The placards (objects with ``text``, ``text_confidence``) ``query`` names; see the
    module docstring. Several exact hits (one door read twice) give the most confident."""
    key = _key(query)
    read = [p for p in placards if p.text]
    by_confidence = lambda ps: sorted(ps, key=lambda p: (-p.text_confidence, _key(p.text)))
    exact = [p for p in read if _key(p.text) == key]
    if exact:
        return Lookup(query, "exact", by_confidence(exact)[:1])
    room = [p for p in read if _room(p.text) == _room(key)] if key else []
    if room:
        return Lookup(query, "room", sorted(room, key=lambda p: _key(p.text)))
    near = [p for p in read if key and edit_distance(_key(p.text), key) == 1]
    if near:
        return Lookup(query, "near", by_confidence(near))
    return Lookup(query, "none")


def stand_pose(position: Sequence[float], normal: Sequence[float], is_free: Callable[[float, float], bool],
               min_dist_m: float = 0.8, max_dist_m: float = 1.6,
               oblique_deg: Sequence[float] = (15.0, 30.0, 45.0)) -> Optional[Viewpoint]:
    """Where to stand in front of a placard at ``position`` facing ``normal`` (map frame),
    facing it; None when no candidate cell is free."""
    plane = PlaneFit(centre=np.asarray(position, float), normal=np.asarray(normal, float),
                     inlier_ratio=1.0, n_points=0)
    return choose_viewpoint(plane, is_free, min_dist_m, max_dist_m, oblique_deg)


def arrived(pose: Tuple[float, float, float], goal: Tuple[float, float, float],
            tolerance_m: float = 0.2, tolerance_deg: float = 15.0) -> bool:
    """True when ``pose`` (x, y, yaw) is within the tolerances of ``goal``."""
    yaw_err = math.atan2(math.sin(pose[2] - goal[2]), math.cos(pose[2] - goal[2]))
    return math.hypot(pose[0] - goal[0], pose[1] - goal[1]) <= tolerance_m and \
        abs(math.degrees(yaw_err)) <= tolerance_deg


def costmap_free(costmap, free_threshold: int = 60) -> Callable[[float, float], bool]:
    """is_free(x, y) on a costmap Grid2D: a known cell of cost below ``free_threshold``
    (the discovery ports' rule for viewpoints)."""
    view = SimpleNamespace(cells=costmap.to_array(), resolution=costmap.resolution,
                           origin=(costmap.origin_x, costmap.origin_y))
    return lambda x, y: free_on_costmap(view, float(x), float(y), free_threshold)
