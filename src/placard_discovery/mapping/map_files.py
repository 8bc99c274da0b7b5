"""The robot's map as map_server and map_saver write it: ``NAME.pgm`` (254 free, 0
occupied, 205 unknown; row 0 at the top) and ``NAME.yaml`` (image, resolution, origin,
negate, occupied_thresh, free_thresh), read back in map_server's trinary mode. A run
writes its final OctoMap projection so, and ``placard-discovery goto`` plans on it."""

from __future__ import annotations

import os
from typing import Union

import numpy as np
import yaml

from placard_discovery import _core

FREE_PIXEL, OCCUPIED_PIXEL, UNKNOWN_PIXEL = 254, 0, 205
OCCUPIED_THRESH, FREE_THRESH = 0.65, 0.196


class MapFileError(ValueError):
    """A map file that cannot be read; names the file and the field."""


def save_map(grid: "_core.Grid2D", prefix: str) -> str:
    """Write ``prefix.pgm`` and ``prefix.yaml`` (each beside, then renamed into place);
    cells >= 50 are occupied, 0..49 free, < 0 unknown. Returns the YAML path."""
    import cv2
    cells = grid.to_array()
    img = np.full(cells.shape, UNKNOWN_PIXEL, np.uint8)
    img[(cells >= 0) & (cells < 50)] = FREE_PIXEL
    img[cells >= 50] = OCCUPIED_PIXEL
    folder = os.path.dirname(os.path.abspath(prefix))
    os.makedirs(folder, exist_ok=True)
    name = os.path.basename(prefix)
    if not cv2.imwrite(prefix + ".tmp.pgm", img[::-1]):
        raise OSError(f"cannot write {prefix}.tmp.pgm")
    doc = {"image": name + ".pgm", "resolution": float(grid.resolution),
           "origin": [float(grid.origin_x), float(grid.origin_y), 0.0], "negate": 0,
           "occupied_thresh": OCCUPIED_THRESH, "free_thresh": FREE_THRESH, "mode": "trinary"}
    with open(prefix + ".yaml.tmp", "w", encoding="utf-8") as f:
        yaml.safe_dump(doc, f, sort_keys=False)
    os.replace(prefix + ".tmp.pgm", prefix + ".pgm")
    os.replace(prefix + ".yaml.tmp", prefix + ".yaml")
    return prefix + ".yaml"


def load_map(path: Union[str, os.PathLike]) -> "_core.Grid2D":
    """A map_server YAML and its image as a Grid2D (100 occupied, 0 free, -1 unknown, as
    map_server's trinary mode). Raises MapFileError naming the file and the field."""
    import cv2
    path = str(path)
    try:
        with open(path, encoding="utf-8") as f:
            doc = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as e:
        raise MapFileError(f"{path}: cannot read: {e}") from None
    if not isinstance(doc, dict):
        raise MapFileError(f"{path}: not a map_server YAML mapping")

    def field(name, kind, default=None):
        v = doc.get(name, default)
        if v is None:
            raise MapFileError(f"{path}: '{name}' is missing")
        try:
            return kind(v)
        except (TypeError, ValueError):
            raise MapFileError(f"{path}: '{name}' must be {kind.__name__}, got {v!r}") from None

    resolution = field("resolution", float)
    if not resolution > 0:
        raise MapFileError(f"{path}: 'resolution' must be > 0")
    origin = doc.get("origin")
    if not (isinstance(origin, list) and len(origin) == 3 and all(isinstance(v, (int, float)) for v in origin)):
        raise MapFileError(f"{path}: 'origin' must be [x, y, yaw]")
    if abs(float(origin[2])) > 1e-9:
        raise MapFileError(f"{path}: 'origin' yaw must be 0 (a rotated map is not supported)")
    image = os.path.join(os.path.dirname(os.path.abspath(path)), field("image", str))
    img = cv2.imread(image, cv2.IMREAD_GRAYSCALE)
    if img is None:
        raise MapFileError(f"{path}: 'image' {image} cannot be read")
    p = img.astype(np.float64) / 255.0
    if not field("negate", int, 0):
        p = 1.0 - p
    cells = np.full(p.shape, -1, np.int8)
    cells[p > field("occupied_thresh", float, OCCUPIED_THRESH)] = 100
    cells[p < field("free_thresh", float, FREE_THRESH)] = 0
    return _core.Grid2D(np.ascontiguousarray(cells[::-1]), resolution, float(origin[0]), float(origin[1]))
