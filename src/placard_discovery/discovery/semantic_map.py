"""The semantic map: registered placards, fused from individual observations.

Each active scan yields observations (text, text confidence, position and facing normal
in the ``map`` frame). Observations of the same placard -- within ``merge_radius_m`` of
a registered placard and facing the same way -- are fused: the position is the
confidence-weighted mean, the text the confidence-weighted vote. Every observation is
kept. A robot knows its floor: with ``floor`` (e.g. ``"4"``; none by default) a reading of
another floor's room (``1.414B`` on floor 4: the floor digit is the character misread
most) votes for this floor's (``4.414B``) at ``FLOOR_PRIOR_WEIGHT`` of its confidence; the
observation keeps what was read. After every change the map is written atomically (temporary file, fsync, rename)
so that a crash never loses a registered placard; ``SemanticMap.load`` reads it back.

File format (YAML, ``format_version: 1``)::

    format_version: 1
    frame_id: map
    placards:
      - id: placard_0
        text: "3.414B"            # winning text of the vote ("" if never read)
        text_confidence: 0.93     # vote share of the winning text, in [0, 1]
        position: [x, y, z]       # centre in frame_id [m]
        normal: [nx, ny, nz]      # unit normal out of the wall, towards the viewer
        orientation: [qx, qy, qz, qw]  # placard frame: x along width, y up, z = normal
        width: 0.151              # [m]
        height: 0.051             # [m]
        n_observations: 3
        first_seen: 12.4          # [s], clock of the observations
        last_seen: 40.0           # [s]
        observations:
          - {text: "3.414B", confidence: 0.95, position: [..], normal: [..], stamp: 12.4,
             reprojection_error_px: 0.4}
"""

from __future__ import annotations

import math
import os
import re
import time
from collections import defaultdict
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Sequence

import numpy as np
import yaml

from placard_discovery.files import write_atomic
from placard_discovery.geometry import quaternion_from_matrix
from placard_discovery.records import Observation

FORMAT_VERSION = 1
FLOOR_PRIOR_WEIGHT = 0.5            # a reading of another floor's room, as this floor's
_FLOOR_PART = re.compile(r"^([^.]+)\.(.+)$")   # "4.414B" -> ("4", "414B")
PLACARD_WIDTH_M = 0.151
PLACARD_HEIGHT_M = 0.051


class SemanticMapError(ValueError):
    """A semantic map file that cannot be read; the message names the field."""


@dataclass
class RegisteredPlacard:
    """A placard of the map with every observation fused into it."""

    id: str
    observations: List[Observation] = field(default_factory=list)
    width: float = PLACARD_WIDTH_M
    height: float = PLACARD_HEIGHT_M
    floor: Optional[str] = None       # the floor prior (SemanticMap's)

    # Weight of an observation in the position average: a zero-confidence reading
    # still says where the placard is, so it keeps a small weight.
    _MIN_WEIGHT = 0.05

    def _weights(self) -> np.ndarray:
        return np.array([max(o.confidence, self._MIN_WEIGHT) for o in self.observations])

    @property
    def position(self) -> np.ndarray:
        w = self._weights()
        return (w[:, None] * np.array([o.position for o in self.observations])).sum(0) / w.sum()

    @property
    def normal(self) -> np.ndarray:
        w = self._weights()
        n = (w[:, None] * np.array([o.normal for o in self.observations])).sum(0)
        norm = np.linalg.norm(n)
        return n / norm if norm > 1e-9 else self.observations[-1].normal

    def _votes(self) -> Dict[str, float]:
        votes: Dict[str, float] = defaultdict(float)
        for o in self.observations:
            if o.text:
                text, weight = self._vote(o)
                votes[text] += weight
        return votes

    def _vote(self, o: Observation):
        """(text, weight) of an observation's vote, after the floor prior."""
        m = _FLOOR_PART.match(o.text) if self.floor else None
        if m and m.group(1) != self.floor:
            return f"{self.floor}.{m.group(2)}", o.confidence * FLOOR_PRIOR_WEIGHT
        return o.text, o.confidence

    @property
    def text(self) -> str:
        votes = self._votes()
        if not votes:
            return ""
        # Highest total confidence; ties go to the text seen first (stable).
        order = {self._vote(o)[0]: i for i, o in reversed(list(enumerate(self.observations)))}
        return max(votes, key=lambda t: (votes[t], -order[t]))

    @property
    def text_confidence(self) -> float:
        votes = self._votes()
        total = sum(o.confidence for o in self.observations)
        return float(votes[self.text] / total) if votes and total > 0 else 0.0

    @property
    def first_seen(self) -> float:
        return min(o.stamp for o in self.observations)

    @property
    def last_seen(self) -> float:
        return max(o.stamp for o in self.observations)

    @property
    def orientation(self) -> np.ndarray:
        """Quaternion (x, y, z, w) of the placard frame: x along width, y up, z = normal."""
        return quaternion_from_normal(self.normal)

    def to_dict(self) -> dict:
        return {
            "id": self.id,
            "text": self.text,
            "text_confidence": round(self.text_confidence, 4),
            "position": [round(float(v), 4) for v in self.position],
            "normal": [round(float(v), 4) for v in self.normal],
            "orientation": [round(float(v), 6) for v in self.orientation],
            "width": self.width,
            "height": self.height,
            "n_observations": len(self.observations),
            "first_seen": round(self.first_seen, 3),
            "last_seen": round(self.last_seen, 3),
            "observations": [o.to_dict() for o in self.observations],
        }


def quaternion_from_normal(normal: Sequence[float]) -> np.ndarray:
    """Quaternion (x, y, z, w) of a frame whose z is ``normal`` and whose y is as close to
    the map's up axis as possible (x = y × z lies along the placard's width)."""
    z = np.asarray(normal, dtype=float)
    z = z / np.linalg.norm(z)
    up = np.array([0.0, 0.0, 1.0])
    y = up - z * float(np.dot(up, z))
    if np.linalg.norm(y) < 1e-6:  # facing straight up or down
        y = np.array([0.0, 1.0, 0.0]) - z * z[1]
    y /= np.linalg.norm(y)
    x = np.cross(y, z)
    return quaternion_from_matrix(np.column_stack([x, y, z]))


class SemanticMap:
    """Registered placards, fused from observations and persisted after every change.

    Args:
        path: YAML file written atomically after every change (None: memory only).
        merge_radius_m: observations closer than this to a placard are fused into it [m].
        max_normal_angle_deg: ... and only if their normals differ by less than this [deg].
        frame_id: frame of every position (REP 105: ``map``).
        floor: the floor prior (module doc); None or "": none.
    """

    def __init__(self, path: Optional[str] = None, merge_radius_m: float = 0.3,
                 max_normal_angle_deg: float = 60.0, frame_id: str = "map",
                 floor: Optional[str] = None):
        self.path = path
        self.floor = str(floor).strip() if floor not in (None, "") else None
        if self.floor is not None and (not self.floor or "." in self.floor):
            raise ValueError(f"floor must be the part of a room number before its period, not {floor!r}")
        self.merge_radius_m = float(merge_radius_m)
        self.cos_max_angle = math.cos(math.radians(max_normal_angle_deg))
        self.frame_id = frame_id
        self.placards: List[RegisteredPlacard] = []
        self._next_id = 0

    # -- fusion ------------------------------------------------------------------
    def match(self, position: Sequence[float], normal: Optional[Sequence[float]] = None
              ) -> Optional[RegisteredPlacard]:
        """The registered placard an observation at ``position`` facing ``normal`` belongs
        to (the nearest within the merge radius facing the same way), or None."""
        p = np.asarray(position, dtype=float)
        best, best_d = None, self.merge_radius_m
        for placard in self.placards:
            d = float(np.linalg.norm(placard.position - p))
            if d > best_d:
                continue
            if normal is not None:
                n = np.asarray(normal, dtype=float)
                if float(np.dot(placard.normal, n / np.linalg.norm(n))) < self.cos_max_angle:
                    continue
            best, best_d = placard, d
        return best

    def add(self, obs: Observation) -> RegisteredPlacard:
        """Fuse one observation into the map (a new placard when nothing matches) and
        persist the map. Returns the placard it went to."""
        placard = self.match(obs.position, obs.normal)
        if placard is None:
            placard = RegisteredPlacard(id=f"placard_{self._next_id}", floor=self.floor)
            self._next_id += 1
            self.placards.append(placard)
        placard.observations.append(obs)
        self.save()
        return placard

    def relocate(self, localizer) -> float:
        """Move every observation placed on an anchor of ``localizer``
        (:meth:`placard_discovery.localization.Localizer.correction`) to where its anchor is
        now, and persist the map when one moved. Returns the largest move [m]."""
        worst = 0.0
        for placard in self.placards:
            for o in placard.observations:
                T = localizer.correction(o.anchor)
                if T is None:
                    continue
                moved = T[:3, :3] @ o.position + T[:3, 3]
                worst = max(worst, float(np.linalg.norm(moved - o.position)))
                o.position, o.normal = moved, T[:3, :3] @ o.normal
                o.anchor = (o.anchor[0], localizer.anchor_pose(o.anchor[0]))
        if worst > 0.0:
            self.save()
        return worst

    def find(self, text: str) -> Optional[RegisteredPlacard]:
        """The placard whose fused text is ``text`` (case and surrounding space ignored);
        the most confident one when several read the same."""
        key = text.strip().upper()
        hits = [p for p in self.placards if p.text.strip().upper() == key]
        return max(hits, key=lambda p: (p.text_confidence, len(p.observations))) if hits else None

    def __len__(self) -> int:
        return len(self.placards)

    # -- persistence -------------------------------------------------------------
    def to_dict(self) -> dict:
        return {"format_version": FORMAT_VERSION, "frame_id": self.frame_id,
                "placards": [p.to_dict() for p in self.placards]}

    def save(self, path: Optional[str] = None) -> None:
        """Write the map to ``path`` (default: the map's own) atomically."""
        path = path or self.path
        if not path:
            return
        write_yaml_atomic(path, self.to_dict())

    @classmethod
    def load(cls, path: str, **kwargs) -> "SemanticMap":
        """Read a map written by ``save``. Raises SemanticMapError naming the file and a
        bad field (or what YAML could not read)."""
        try:
            with open(path, "r", encoding="utf-8") as f:
                doc = yaml.safe_load(f)
        except yaml.YAMLError as e:
            where = getattr(e, "problem_mark", None)
            at = f" (line {where.line + 1})" if where is not None else ""
            problem = getattr(e, "problem", None) or str(e).splitlines()[0]
            raise SemanticMapError(f"{path}: not a semantic map: {problem}{at}") from None
        except (OSError, UnicodeDecodeError) as e:
            raise SemanticMapError(f"{path}: cannot be read: {e}") from None
        smap = cls(path=path, **kwargs)
        if not isinstance(doc, dict):
            raise SemanticMapError(f"{path}: top level must be a mapping")
        if doc.get("format_version") != FORMAT_VERSION:
            raise SemanticMapError(f"{path}: format_version must be {FORMAT_VERSION}, "
                                   f"got {doc.get('format_version')!r}")
        smap.frame_id = str(doc.get("frame_id", "map"))
        for i, entry in enumerate(doc.get("placards") or []):
            where = f"{path}: placards[{i}]"
            if not isinstance(entry, dict) or not isinstance(entry.get("observations"), list) \
                    or not entry["observations"]:
                raise SemanticMapError(f"{where}.observations must be a non-empty list")
            placard = RegisteredPlacard(id=str(entry.get("id", f"placard_{i}")),
                                        width=float(entry.get("width", PLACARD_WIDTH_M)),
                                        height=float(entry.get("height", PLACARD_HEIGHT_M)),
                                        floor=smap.floor)
            for j, o in enumerate(entry["observations"]):
                try:
                    placard.observations.append(Observation(
                        text=str(o.get("text", "")), confidence=float(o["confidence"]),
                        position=o["position"], normal=o["normal"],
                        stamp=float(o.get("stamp", 0.0)),
                        reprojection_error_px=float(o.get("reprojection_error_px", 0.0))))
                except (KeyError, TypeError, ValueError, AttributeError) as e:
                    raise SemanticMapError(f"{where}.observations[{j}]: {e}") from None
            smap.placards.append(placard)
        ids = [int(p.id.split("_")[-1]) for p in smap.placards if p.id.split("_")[-1].isdigit()]
        smap._next_id = max(ids, default=-1) + 1
        return smap

    @classmethod
    def open(cls, path: Optional[str], resume: bool = False, keep_previous: bool = False,
             **kwargs) -> "SemanticMap":
        """A map persisted at ``path``: reloaded from it when ``resume`` and it exists,
        otherwise empty. An existing file a fresh map would overwrite is first moved aside
        when ``keep_previous`` (:func:`move_aside`); else it is overwritten at the first
        change."""
        if resume and path and os.path.exists(path):
            return cls.load(path, **kwargs)
        if keep_previous and path and os.path.exists(path):
            move_aside(path, "previous")
        return cls(path=path, **kwargs)


def move_aside(path: str, why: str) -> str:
    """Rename ``path`` to ``<path>.<why>-<its mtime, UTC>`` (a counter added when taken);
    returns the new name."""
    stamp = time.strftime("%Y%m%dT%H%M%SZ", time.gmtime(os.path.getmtime(path)))
    target, n = f"{path}.{why}-{stamp}", 1
    while os.path.exists(target):
        n += 1
        target = f"{path}.{why}-{stamp}-{n}"
    os.replace(path, target)
    return target


def write_yaml_atomic(path: str, doc: dict) -> None:
    """Write ``doc`` as YAML to ``path`` atomically (:func:`placard_discovery.files.write_atomic`)."""
    write_atomic(path, yaml.safe_dump(doc, sort_keys=False, default_flow_style=None))
