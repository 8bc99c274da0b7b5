"""World files: YAML + a wall image, loaded with validation.

Format (``format: placard_discovery_world``, ``version: 1``)::

    format: placard_discovery_world
    version: 1
    name: gdc_3ne
    role: development              # optional: development, training or test (absent:
                                   #   unassigned; worlds/README.md says what each may be used for)
    license: "..."                 # optional, kept with imported maps
    walls:                         # either an image (map_server convention) ...
      image: gdc_3ne.pgm           #   path relative to this file; dark = wall
      resolution: 0.05             #   [m / cell]
      origin: [x, y, yaw]          #   map pose of the image's lower-left corner (yaw must be 0)
      negate: 0                    #   optional, as map_server
      occupied_thresh: 0.65        #   optional
      free_thresh: 0.196           #   optional
      unknown: wall                #   optional: unknown cells are wall (default) or free
      height: 2.5                  #   wall height [m]
    # ... or segments: walls: {segments: [[x1, y1, x2, y2], ...], thickness: 0.1,
    #                          bounds: [x_min, y_min, x_max, y_max], resolution: 0.05, height: 2.5}
    start: [x, y, yaw]             # robot start [m, m, rad]
    doors:
      - {name: d3_404, p1: [x, y], p2: [x, y], room: "3.404", corridor_normal: [nx, ny]}
    placards:
      - id: placard_0
        text: "3.404"
        centre: [x, y, z]          # front-face centre [m]
        normal: [nx, ny, nz]       # unit, out of the wall
        size: [0.151, 0.051]       # width, height [m]
        door: d3_404               # optional
        style: {background: [r, g, b], text_color: [r, g, b], border: [r, g, b],
                border_mm: 2, font: sans_bold}   # optional; absent: chosen by the sim seed
    distractors:
      - {id: distractor_0, kind: exit_sign, text: EXIT, centre: [..], normal: [..], size: [w, h]}

Loading checks every field; a bad file raises :class:`WorldError` naming the field
(the CLI prints it and exits with status 2).
"""

from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Any, List, Optional, Sequence, Union

import numpy as np
import yaml

from placard_discovery.world.model import (DISTRACTOR_KINDS, FONTS, FREE, ROLES, WALL, Distractor,
                                           Door, Placard, PlacardStyle, World, WALL_HEIGHT_M)

FORMAT = "placard_discovery_world"
VERSION = 1


class WorldError(ValueError):
    """A world file that cannot be used; the message names the file and the field."""

    def __init__(self, field: str, message: str, path: Optional[str] = None):
        self.field = field
        where = f"{path}: " if path else ""
        super().__init__(f"{where}field '{field}': {message}")


# ---------------------------------------------------------------- name resolution
def resolve_world_path(name_or_path: Union[str, os.PathLike]) -> Path:
    """A world name ("gdc_3ne") -> worlds/gdc_3ne.yaml of the package; a path stays a path."""
    s = str(name_or_path)
    p = Path(s)
    if p.suffix in (".yaml", ".yml") or os.sep in s or p.exists():
        return p
    from placard_discovery.paths import data_path
    return data_path("worlds", f"{s}.yaml")


def load_world(name_or_path: Union[str, os.PathLike]) -> World:
    """Load and validate a world by name (``worlds/NAME.yaml``) or path."""
    path = resolve_world_path(name_or_path)
    if not path.is_file():
        raise WorldError("file", f"no world file {path}", str(path))
    try:
        with open(path, encoding="utf-8") as f:
            doc = yaml.safe_load(f)
    except yaml.YAMLError as e:
        raise WorldError("file", f"not valid YAML: {e}", str(path)) from None
    return world_from_dict(doc, base_dir=path.parent, path=str(path))


# ---------------------------------------------------------------- validation helpers
class _V:
    def __init__(self, path: Optional[str]):
        self.path = path

    def fail(self, field: str, message: str):
        raise WorldError(field, message, self.path)

    def get(self, d: dict, key: str, field: str, default: Any = ..., ) -> Any:
        if not isinstance(d, dict):
            self.fail(field.rsplit(".", 1)[0] if "." in field else field, "must be a mapping")
        if key not in d or d[key] is None:
            if default is ...:
                self.fail(field, "is missing")
            return default
        return d[key]

    def number(self, v: Any, field: str, lo: float = -math.inf, hi: float = math.inf,
               positive: bool = False) -> float:
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            self.fail(field, f"must be a finite number, got {v!r}")
        if positive and v <= 0:
            self.fail(field, f"must be > 0, got {v!r}")
        if not lo <= v <= hi:
            self.fail(field, f"must be in [{lo}, {hi}], got {v!r}")
        return float(v)

    def vector(self, v: Any, n: int, field: str, unit: bool = False) -> np.ndarray:
        if not isinstance(v, (list, tuple)) or len(v) != n:
            self.fail(field, f"must be a list of {n} numbers, got {v!r}")
        a = np.array([self.number(x, f"{field}[{i}]") for i, x in enumerate(v)], float)
        if unit:
            norm = np.linalg.norm(a)
            if norm < 1e-6:
                self.fail(field, "must be a non-zero vector")
            a = a / norm
        return a

    def string(self, v: Any, field: str, allow_empty: bool = True) -> str:
        if isinstance(v, (int, float)) and not isinstance(v, bool):
            v = str(v)
        if not isinstance(v, str) or (not allow_empty and not v):
            self.fail(field, f"must be a {'non-empty ' if not allow_empty else ''}string, got {v!r}")
        return v

    def color(self, v: Any, field: str):
        a = self.vector(v, 3, field)
        if np.any(a < 0) or np.any(a > 255):
            self.fail(field, "colour components must be in 0..255")
        return tuple(int(round(x)) for x in a)

    def seq(self, v: Any, field: str) -> list:
        if v is None:
            return []
        if not isinstance(v, list):
            self.fail(field, "must be a list")
        return v


def read_map_image(image_path: Path, negate: int = 0, occupied_thresh: float = 0.65,
                   free_thresh: float = 0.196, unknown_is_wall: bool = True) -> np.ndarray:
    """A map_server image as an int8 grid (row 0 at the bottom), 100 wall / 0 free.
    Unknown cells (between the thresholds) become wall when ``unknown_is_wall``."""
    import cv2
    img = cv2.imread(str(image_path), cv2.IMREAD_UNCHANGED)
    if img is None:
        raise FileNotFoundError(str(image_path))
    if img.ndim == 3:
        img = img[..., :3].mean(axis=2)
    if img.dtype == np.uint16:
        img = img / 257.0
    p = img.astype(np.float64) / 255.0
    if not negate:
        p = 1.0 - p
    grid = np.full(p.shape, WALL if unknown_is_wall else FREE, np.int8)
    grid[p > occupied_thresh] = WALL
    grid[p < free_thresh] = FREE
    return np.ascontiguousarray(grid[::-1])


def rasterize_segments(segments: np.ndarray, thickness: float, bounds: Sequence[float],
                       resolution: float) -> np.ndarray:
    """Wall segments [[x1, y1, x2, y2], ...] of ``thickness`` [m] as an int8 grid over
    ``bounds`` (x_min, y_min, x_max, y_max); outside the bounds is not part of the grid."""
    import cv2
    x0, y0, x1, y1 = bounds
    w = int(round((x1 - x0) / resolution))
    h = int(round((y1 - y0) / resolution))
    img = np.zeros((h, w), np.uint8)
    t_cells = max(1, int(round(thickness / resolution)))
    for s in segments:
        a = ((s[0] - x0) / resolution, (s[1] - y0) / resolution)
        b = ((s[2] - x0) / resolution, (s[3] - y0) / resolution)
        # rectangle covering the segment, cell-exact for axis-aligned walls
        ca = np.array(a) - 0.5
        cb = np.array(b) - 0.5
        pts = np.round(np.array([ca, cb]) * 16).astype(np.int32)
        cv2.line(img, tuple(pts[0]), tuple(pts[1]), 255, thickness=t_cells, lineType=cv2.LINE_8,
                 shift=4)
    grid = np.where(img > 0, WALL, FREE).astype(np.int8)
    return grid


# ---------------------------------------------------------------- dict -> World
def world_from_dict(doc: Any, base_dir: Union[str, Path] = ".", path: Optional[str] = None) -> World:
    v = _V(path)
    if not isinstance(doc, dict):
        v.fail("file", "the world file must be a YAML mapping")
    fmt = v.get(doc, "format", "format")
    if fmt != FORMAT:
        v.fail("format", f"must be '{FORMAT}', got {fmt!r}")
    ver = v.get(doc, "version", "version")
    if ver != VERSION:
        v.fail("version", f"must be {VERSION}, got {ver!r}")
    name = v.string(v.get(doc, "name", "name"), "name", allow_empty=False)
    role = v.get(doc, "role", "role", None)
    if role is not None and role not in ROLES:
        v.fail("role", f"must be one of {', '.join(ROLES)} (or absent: unassigned), got {role!r}")

    walls = v.get(doc, "walls", "walls")
    if not isinstance(walls, dict):
        v.fail("walls", "must be a mapping with 'image' or 'segments'")
    height = v.number(v.get(walls, "height", "walls.height", WALL_HEIGHT_M), "walls.height",
                      0.5, 20.0, positive=True)
    if "image" in walls:
        image = v.string(v.get(walls, "image", "walls.image"), "walls.image", allow_empty=False)
        res = v.number(v.get(walls, "resolution", "walls.resolution"), "walls.resolution",
                       0.001, 1.0, positive=True)
        origin = v.vector(v.get(walls, "origin", "walls.origin"), 3, "walls.origin")
        if abs(origin[2]) > 1e-9:
            v.fail("walls.origin", "a rotated map (yaw != 0) is not supported")
        negate = v.get(walls, "negate", "walls.negate", 0)
        if negate not in (0, 1):
            v.fail("walls.negate", f"must be 0 or 1, got {negate!r}")
        occ = v.number(v.get(walls, "occupied_thresh", "walls.occupied_thresh", 0.65),
                       "walls.occupied_thresh", 0.0, 1.0)
        free = v.number(v.get(walls, "free_thresh", "walls.free_thresh", 0.196),
                        "walls.free_thresh", 0.0, 1.0)
        if free >= occ:
            v.fail("walls.free_thresh", "must be below walls.occupied_thresh")
        unknown = v.get(walls, "unknown", "walls.unknown", "wall")
        if unknown not in ("wall", "free"):
            v.fail("walls.unknown", f"must be 'wall' or 'free', got {unknown!r}")
        image_path = Path(base_dir) / image
        try:
            grid = read_map_image(image_path, negate, occ, free, unknown == "wall")
        except FileNotFoundError:
            v.fail("walls.image", f"cannot read image {image_path}")
        origin_xy = (float(origin[0]), float(origin[1]))
    elif "segments" in walls:
        segs = v.seq(v.get(walls, "segments", "walls.segments"), "walls.segments")
        if not segs:
            v.fail("walls.segments", "must hold at least one segment")
        seg_arr = np.array([v.vector(s, 4, f"walls.segments[{i}]") for i, s in enumerate(segs)])
        thickness = v.number(v.get(walls, "thickness", "walls.thickness", 0.1), "walls.thickness",
                             0.01, 5.0, positive=True)
        res = v.number(v.get(walls, "resolution", "walls.resolution", 0.05), "walls.resolution",
                       0.001, 1.0, positive=True)
        b = v.vector(v.get(walls, "bounds", "walls.bounds"), 4, "walls.bounds")
        if b[2] <= b[0] or b[3] <= b[1]:
            v.fail("walls.bounds", "must be [x_min, y_min, x_max, y_max] with max > min")
        grid = rasterize_segments(seg_arr, thickness, b, res)
        origin_xy = (float(b[0]), float(b[1]))
    else:
        v.fail("walls", "must have 'image' or 'segments'")
    if grid.size == 0 or grid.shape[0] < 2 or grid.shape[1] < 2:
        v.fail("walls", "the wall grid is empty")

    world = World(name=name, grid=grid, resolution=res, origin=origin_xy, wall_height=height,
                  license=v.string(doc.get("license") or "", "license"),
                  source=str(path or ""), role=role)
    world.meta = dict(doc.get("meta") or {}) if isinstance(doc.get("meta"), dict) else {}

    start = v.vector(v.get(doc, "start", "start"), 3, "start")
    world.start = (float(start[0]), float(start[1]), float(start[2]))
    if not world.is_free(start[0], start[1]):
        v.fail("start", f"({start[0]:.2f}, {start[1]:.2f}) is not in free space")

    for i, d in enumerate(v.seq(doc.get("doors"), "doors")):
        f = f"doors[{i}]"
        room = d.get("room") if isinstance(d, dict) else None
        cn = d.get("corridor_normal") if isinstance(d, dict) else None
        world.doors.append(Door(
            name=v.string(v.get(d, "name", f + ".name"), f + ".name", allow_empty=False),
            p1=v.vector(v.get(d, "p1", f + ".p1"), 2, f + ".p1"),
            p2=v.vector(v.get(d, "p2", f + ".p2"), 2, f + ".p2"),
            room=None if room is None else v.string(room, f + ".room"),
            corridor_normal=None if cn is None else v.vector(cn, 2, f + ".corridor_normal", unit=True)))

    ids = set()
    for i, d in enumerate(v.seq(doc.get("placards"), "placards")):
        f = f"placards[{i}]"
        pid = v.string(v.get(d, "id", f + ".id"), f + ".id", allow_empty=False)
        if pid in ids:
            v.fail(f + ".id", f"duplicate id {pid!r}")
        ids.add(pid)
        size = v.vector(v.get(d, "size", f + ".size", [0.151, 0.051]), 2, f + ".size")
        if np.any(size <= 0):
            v.fail(f + ".size", "width and height must be > 0")
        style = None
        if d.get("style") is not None:
            style = _style(v, d["style"], f + ".style")
        normal = v.vector(v.get(d, "normal", f + ".normal"), 3, f + ".normal", unit=True)
        if abs(normal[2]) > 0.2:
            v.fail(f + ".normal", "placards hang on vertical walls (|normal z| must be <= 0.2)")
        world.placards.append(Placard(
            id=pid, text=v.string(v.get(d, "text", f + ".text"), f + ".text", allow_empty=False),
            centre=v.vector(v.get(d, "centre", f + ".centre"), 3, f + ".centre"), normal=normal,
            width=float(size[0]), height=float(size[1]),
            door=None if d.get("door") is None else v.string(d["door"], f + ".door"), style=style))

    for i, d in enumerate(v.seq(doc.get("distractors"), "distractors")):
        f = f"distractors[{i}]"
        did = v.string(v.get(d, "id", f + ".id"), f + ".id", allow_empty=False)
        if did in ids:
            v.fail(f + ".id", f"duplicate id {did!r}")
        ids.add(did)
        kind = v.get(d, "kind", f + ".kind")
        if kind not in DISTRACTOR_KINDS:
            v.fail(f + ".kind", f"must be one of {', '.join(DISTRACTOR_KINDS)}, got {kind!r}")
        size = v.vector(v.get(d, "size", f + ".size"), 2, f + ".size")
        if np.any(size <= 0):
            v.fail(f + ".size", "width and height must be > 0")
        normal = v.vector(v.get(d, "normal", f + ".normal"), 3, f + ".normal", unit=True)
        if abs(normal[2]) > 0.2:
            v.fail(f + ".normal", "signs hang on vertical walls (|normal z| must be <= 0.2)")
        world.distractors.append(Distractor(
            id=did, kind=kind, text=v.string(d.get("text") or "", f + ".text"),
            centre=v.vector(v.get(d, "centre", f + ".centre"), 3, f + ".centre"), normal=normal,
            width=float(size[0]), height=float(size[1])))
    return world


def _style(v: _V, d: Any, f: str) -> PlacardStyle:
    if not isinstance(d, dict):
        v.fail(f, "must be a mapping")
    s = PlacardStyle()
    if "background" in d:
        s.background = v.color(d["background"], f + ".background")
    if "text_color" in d:
        s.text_color = v.color(d["text_color"], f + ".text_color")
    if "border" in d:
        s.border = v.color(d["border"], f + ".border")
    if "border_mm" in d:
        s.border_mm = v.number(d["border_mm"], f + ".border_mm", 0.0, 10.0)
    if "font" in d:
        if d["font"] not in FONTS:
            v.fail(f + ".font", f"must be one of {', '.join(FONTS)}, got {d['font']!r}")
        s.font = d["font"]
    return s


# ---------------------------------------------------------------- World -> files
class _Dumper(yaml.SafeDumper):
    """Safe dumper writing multi-line strings (the licence) as literal blocks."""


def _str_representer(dumper, data):
    if "\n" in data:
        return dumper.represent_scalar("tag:yaml.org,2002:str", data, style="|")
    return dumper.represent_scalar("tag:yaml.org,2002:str", data)


_Dumper.add_representer(str, _str_representer)

def _r(a, nd=4) -> List[float]:
    return [round(float(x), nd) for x in a]


def save_world(world: World, yaml_path: Union[str, Path]) -> Path:
    """Write ``world`` as YAML plus ``<stem>.walls.png`` (the wall grid, map_server
    convention: black wall, white free) beside it."""
    import cv2
    yaml_path = Path(yaml_path)
    yaml_path.parent.mkdir(parents=True, exist_ok=True)
    image_name = yaml_path.stem + ".walls.png"
    img = np.where(world.grid[::-1] == WALL, 0, 254).astype(np.uint8)
    if not cv2.imwrite(str(yaml_path.parent / image_name), img):
        raise OSError(f"cannot write {yaml_path.parent / image_name}")
    doc = {
        "format": FORMAT, "version": VERSION, "name": world.name,
        **({"role": world.role} if world.role else {}),
        "walls": {"image": image_name, "resolution": world.resolution,
                  "origin": [round(world.origin[0], 6), round(world.origin[1], 6), 0.0],
                  "negate": 0, "occupied_thresh": 0.65, "free_thresh": 0.196, "unknown": "wall",
                  "height": world.wall_height},
        "start": _r(world.start),
        "doors": [{"name": d.name, "p1": _r(d.p1), "p2": _r(d.p2), "room": d.room,
                   **({"corridor_normal": _r(d.corridor_normal)} if d.corridor_normal is not None else {})}
                  for d in world.doors],
        "placards": [{"id": p.id, "text": p.text, "centre": _r(p.centre), "normal": _r(p.normal),
                      "size": _r([p.width, p.height]),
                      **({"door": p.door} if p.door else {}),
                      **({"style": p.style.to_dict()} if p.style else {})}
                     for p in world.placards],
        "distractors": [{"id": d.id, "kind": d.kind, "text": d.text, "centre": _r(d.centre),
                         "normal": _r(d.normal), "size": _r([d.width, d.height])}
                        for d in world.distractors],
    }
    if world.meta:
        doc["meta"] = world.meta
    if world.license:
        head = {k: doc.pop(k) for k in ("format", "version", "name", "role") if k in doc}
        doc = {**head, "license": world.license, **doc}
    with open(yaml_path, "w", encoding="utf-8") as f:
        yaml.dump(doc, f, Dumper=_Dumper, sort_keys=False, default_flow_style=None, width=100,
                  allow_unicode=True)
    return yaml_path
