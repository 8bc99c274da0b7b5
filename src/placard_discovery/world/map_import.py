"""Importer: a map_server occupancy map plus a door list -> a world.

The door list has the format of the utexas_gdc package (``doors.yaml``: ``name``,
``door_corner_pt_1/2``, ``approach`` with ``from`` naming the space on each side).
Occupied cells become walls and unknown space is solid (a SLAM map's free space mostly
borders unknown cells, and a camera must not see into the void); door openings are
cleared unless ``keep_doors``. Each room door gets one placard on the corridor-side
wall beside the door, flat on the wall, centre 1.5 m above the floor, its text the room
number from the door name (``d3_414b1`` -> ``3.414B``); other doors (elevators, stairs)
get a distractor sign instead. More distractors are scattered on the walls (seeded)
until there is at least one per two placards.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import List, Optional

import numpy as np
import yaml

from placard_discovery.world.io import WorldError, read_map_image, _V
from placard_discovery.world.model import (FREE, PLACARD_CENTRE_HEIGHT_M, PLACARD_WIDTH_M,
                                           Distractor, Door, Placard, World, sign_axes)
from placard_discovery.world import placement

_ROOM_RE = re.compile(r"^d(\d+)_(\d+)([a-z]?)\d*(?:_[a-z]+)?$", re.IGNORECASE)

JAMB_GAP_M = 0.15          # [m] from the door jamb to the placard's near edge
DOOR_CLEAR_DEPTH_M = 0.35  # [m] cleared on each side of a door line


def room_text(door_name: str) -> Optional[str]:
    """The room number of a door name: ``d3_414b1`` -> ``3.414B``, ``d3_404`` -> ``3.404``,
    ``d2_702_north`` -> ``2.702``; None for doors that are not rooms (``d2_elev_east``)."""
    m = _ROOM_RE.match(door_name)
    if not m:
        return None
    return f"{int(m.group(1))}.{m.group(2)}{m.group(3).upper()}"


def _room_label(door_name: str) -> Optional[str]:
    m = _ROOM_RE.match(door_name)
    return None if not m else f"l{int(m.group(1))}_{m.group(2)}{m.group(3).lower()}"


def clear_door(grid: np.ndarray, origin, res: float, p1, p2, depth_m: float = DOOR_CLEAR_DEPTH_M):
    """Mark free the cells of the opening between jambs ``p1`` and ``p2`` (in place)."""
    p1, p2 = np.asarray(p1, float), np.asarray(p2, float)
    L = np.linalg.norm(p2 - p1)
    if L < 1e-6:
        return
    t = (p2 - p1) / L
    n = np.array([-t[1], t[0]])
    lo = np.minimum(p1, p2) - depth_m - res
    hi = np.maximum(p1, p2) + depth_m + res
    r0, c0 = int(np.floor((lo[1] - origin[1]) / res)), int(np.floor((lo[0] - origin[0]) / res))
    r1, c1 = int(np.ceil((hi[1] - origin[1]) / res)), int(np.ceil((hi[0] - origin[0]) / res))
    h, w = grid.shape
    r0, c0, r1, c1 = max(r0, 0), max(c0, 0), min(r1, h), min(c1, w)
    if r0 >= r1 or c0 >= c1:
        return
    rr, cc = np.mgrid[r0:r1, c0:c1]
    x = origin[0] + (cc + 0.5) * res - p1[0]
    y = origin[1] + (rr + 0.5) * res - p1[1]
    s = x * t[0] + y * t[1]
    d = x * n[0] + y * n[1]
    inside = (s >= 0.0) & (s <= L) & (np.abs(d) <= depth_m)
    grid[r0:r1, c0:c1][inside] = FREE


def import_map(map_yaml: str, doors_yaml: str, name: str, keep_doors: bool = False,
               seed: int = 0, distractor_ratio: float = 0.75, license_text: str = "") -> World:
    """Build a world from a map_server map YAML and a doors.yaml (see module doc)."""
    map_yaml, doors_yaml = Path(map_yaml), Path(doors_yaml)
    v = _V(str(map_yaml))
    try:
        mdoc = yaml.safe_load(map_yaml.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError) as e:
        raise WorldError("file", f"cannot read map YAML: {e}", str(map_yaml)) from None
    image = v.string(v.get(mdoc, "image", "image"), "image", allow_empty=False)
    res = v.number(v.get(mdoc, "resolution", "resolution"), "resolution", positive=True)
    origin = v.vector(v.get(mdoc, "origin", "origin"), 3, "origin")
    if abs(origin[2]) > 1e-9:
        v.fail("origin", "a rotated map (yaw != 0) is not supported")
    try:
        grid = read_map_image(map_yaml.parent / image, int(mdoc.get("negate", 0)),
                              float(mdoc.get("occupied_thresh", 0.65)),
                              float(mdoc.get("free_thresh", 0.196)), unknown_is_wall=True)
    except FileNotFoundError:
        v.fail("image", f"cannot read {map_yaml.parent / image}")
    origin_xy = (float(origin[0]), float(origin[1]))

    vd = _V(str(doors_yaml))
    try:
        ddoc = yaml.safe_load(doors_yaml.read_text(encoding="utf-8")) or []
    except (OSError, yaml.YAMLError) as e:
        raise WorldError("file", f"cannot read doors YAML: {e}", str(doors_yaml)) from None
    if not isinstance(ddoc, list):
        vd.fail("file", "must be a list of doors")
    doors: List[Door] = []
    for i, d in enumerate(ddoc):
        f = f"[{i}]"
        dname = vd.string(vd.get(d, "name", f + ".name"), f + ".name", allow_empty=False)
        p1 = vd.vector(vd.get(d, "door_corner_pt_1", f + ".door_corner_pt_1"), 2, f + ".door_corner_pt_1")
        p2 = vd.vector(vd.get(d, "door_corner_pt_2", f + ".door_corner_pt_2"), 2, f + ".door_corner_pt_2")
        approach = vd.seq(vd.get(d, "approach", f + ".approach"), f + ".approach")
        t = p2 - p1
        if np.linalg.norm(t) < 1e-6:
            vd.fail(f + ".door_corner_pt_2", "equals door_corner_pt_1")
        n = np.array([-t[1], t[0]]) / np.linalg.norm(t)
        mid = (p1 + p2) / 2
        room_lbl = _room_label(dname)
        corridor_pt = None
        for j, a in enumerate(approach):
            pt = vd.vector(vd.get(a, "point", f"{f}.approach[{j}].point"), 3,
                           f"{f}.approach[{j}].point")
            frm = str(a.get("from", "")).lower()
            # the corridor side is the side that is not the room (nor an elevator)
            if corridor_pt is None and frm != room_lbl and "elev" not in frm:
                corridor_pt = pt[:2]
        if corridor_pt is not None and np.dot(corridor_pt - mid, n) < 0:
            n = -n
        n = _snap_axis(n)
        doors.append(Door(name=dname, p1=p1, p2=p2, room=room_text(dname), corridor_normal=n))

    if not keep_doors:
        for d in doors:
            clear_door(grid, origin_xy, res, d.p1, d.p2)

    world = World(name=name, grid=grid, resolution=res, origin=origin_xy, doors=doors,
                  license=license_text)
    rng = np.random.default_rng(seed)
    place_door_signs(world)
    # Start in the corridor most doors open onto.
    if doors:
        pts = np.array([(d.p1 + d.p2) / 2 + d.corridor_normal * 1.0 for d in doors])
        world.start = placement.best_start(world, near=np.median(pts, axis=0))
    else:
        world.start = placement.best_start(world)
    placement.top_up_distractors(world, distractor_ratio, rng)
    world.meta = {"source_map": map_yaml.name, "source_doors": doors_yaml.name, "seed": seed,
                  "keep_doors": keep_doors}
    return world


def _snap_axis(n: np.ndarray, max_deg: float = 25.0) -> np.ndarray:
    """The nearest axis direction when ``n`` is within ``max_deg`` of it (drawn doors
    are often a little skewed while the walls beside them are axis-aligned)."""
    k = int(np.argmax(np.abs(n)))
    if np.abs(n[k]) >= np.cos(np.radians(max_deg)):
        out = np.zeros(2)
        out[k] = np.sign(n[k])
        return out
    return n


def place_door_signs(world: World) -> None:
    """One placard per room door (a distractor for the others), beside the door on the
    corridor side."""
    for d in world.doors:
        n2 = d.corridor_normal
        t = d.p2 - d.p1
        L = float(np.linalg.norm(t))
        t = t / L
        mid = (d.p1 + d.p2) / 2
        right3, _, _ = sign_axes(np.array([n2[0], n2[1], 0.0]))
        right = right3[:2]
        is_room = d.room is not None
        width = PLACARD_WIDTH_M if is_room else 0.25
        half = abs(float(np.dot(d.p2 - d.p1, right))) / 2  # door half-width along the wall
        placed = None
        # the viewer's right of the door first, then the left; nearest the jamb first
        z = PLACARD_CENTRE_HEIGHT_M if is_room else 1.9
        for mount in (placement.mount, placement.mount_relaxed):  # clean walls, then ragged
            for gap in (JAMB_GAP_M, 0.05, 0.3, 0.5):
                for side in (1.0, -1.0):
                    along = mid + right * side * (half + gap + width / 2)
                    placed = mount(world.grid, world.origin, world.resolution,
                                   along + n2 * 0.5, n2, width, z, max_dist_m=0.9)
                    if placed is not None:
                        break
                if placed is not None:
                    break
            if placed is not None:
                break
        if placed is None:
            continue
        centre, normal = placed
        if is_room:
            world.placards.append(Placard(id=f"placard_{len(world.placards)}", text=d.room,
                                          centre=centre, normal=normal, door=d.name))
        else:
            label = "ELEVATOR" if "elev" in d.name.lower() else "STAIRS"
            world.distractors.append(Distractor(
                id=f"distractor_{len(world.distractors)}", kind="number_sign", text=label,
                centre=centre, normal=normal, width=width, height=0.10))
