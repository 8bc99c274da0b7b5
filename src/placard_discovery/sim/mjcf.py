"""The world as an MJCF model for MuJoCo rendering.

Walls are one mesh: a vertical quad for every maximal straight run of cell edges between
a wall cell and a free cell (outside the grid counts as wall), facing the free cell, so
the surfaces lie exactly on the grid's cell edges; one draw call for the floor
plan per 8 m tile (the simulator skips tiles outside the camera's view wedge). Only the
free space reachable from the start is kept (the rest is enclosed and never seen). Floor and ceiling are planes. Each placard and distractor is its own thin textured
box (local z along the wall normal: a 2-D texture maps to a box's z faces), 1 mm proud
of the wall. Door openings get a flat frame trim on the corridor side. Rendering
settings follow measured-here.md: no multisampling, no shadows, explicit extent and
near/far planes, an offscreen buffer of the camera's size.
"""

from __future__ import annotations

import io
import math
from dataclasses import dataclass, field
from typing import Dict, List, Tuple

import numpy as np

from placard_discovery.geometry import quaternion_from_matrix
from placard_discovery.sim.appearance import Appearance
from placard_discovery.sim import textures
from placard_discovery.world import placement
from placard_discovery.world.model import WALL, World

SIGN_THICKNESS_M = 0.004
DOOR_TRIM_M = 0.07           # width of a door's side trims on the corridor wall [m]
WALL_TILE_M = 8.0
ZNEAR_M = 0.05
ZFAR_M = 120.0


@dataclass
class BuiltModel:
    xml: str
    assets: Dict[str, bytes]
    geom_labels: Dict[str, Tuple[str, str, str]] = field(default_factory=dict)  # geom name -> (class, id, text)
    wall_boxes: List[Tuple[float, float, float, float]] = field(default_factory=list)  # per walls:k tile, 2-D AABB [m]


def wall_quads(grid: np.ndarray, res: float, origin: Tuple[float, float]) -> np.ndarray:
    """(N, 5) quads [x0, y0, x1, y1, side]: cell-edge runs between wall and free cells,
    2-D endpoints in map [m]; the free side is to the left of (x0, y0) -> (x1, y1)."""
    wall = np.pad(grid == WALL, 1, constant_values=True)
    out = []
    ox, oy = origin
    # horizontal edges: between rows r-1 and r of the padded grid (row index = y)
    a, b = wall[:-1, :], wall[1:, :]          # below, above the edge line
    for kind, m in (("free_above", a & ~b), ("free_below", ~a & b)):
        for r in range(m.shape[0]):
            row = m[r]
            if not row.any():
                continue
            d = np.diff(np.concatenate([[0], row.astype(np.int8), [0]]))
            starts, ends = np.nonzero(d == 1)[0], np.nonzero(d == -1)[0]
            y = oy + (r + 1 - 1) * res   # padded row r+1 starts at grid row r
            for s, e in zip(starts, ends):
                x0, x1 = ox + (s - 1) * res, ox + (e - 1) * res
                # free above (+y): travel direction +x keeps free on the left
                out.append((x0, y, x1, y) if kind == "free_above" else (x1, y, x0, y))
    a, b = wall[:, :-1], wall[:, 1:]          # left, right of the edge line
    for kind, m in (("free_right", a & ~b), ("free_left", ~a & b)):
        for c in range(m.shape[1]):
            col = m[:, c]
            if not col.any():
                continue
            d = np.diff(np.concatenate([[0], col.astype(np.int8), [0]]))
            starts, ends = np.nonzero(d == 1)[0], np.nonzero(d == -1)[0]
            x = ox + c * res
            for s, e in zip(starts, ends):
                y0, y1 = oy + (s - 1) * res, oy + (e - 1) * res
                out.append((x, y1, x, y0) if kind == "free_right" else (x, y0, x, y1))
    return np.array(out, float).reshape(-1, 4)


def wall_mesh(quads: np.ndarray, height: float) -> Tuple[np.ndarray, np.ndarray]:
    """Vertices (4N, 3) and faces (2N, 3) of the vertical wall quads, wound so that
    each faces the free side (left of its direction)."""
    n = len(quads)
    v = np.zeros((n, 4, 3))
    v[:, 0, :2] = quads[:, 0:2]
    v[:, 1, :2] = quads[:, 2:4]
    v[:, 2, :2] = quads[:, 2:4]
    v[:, 3, :2] = quads[:, 0:2]
    v[:, 2:, 2] = height
    # (v1 - v0) x (v2 - v0) = d x z*h = (dy, -dx, 0)*h: the right of d; free is on the
    # left, so wind v0, v2, v1 / v0, v3, v2 (normal (-dy, dx): left)
    base = (np.arange(n) * 4)[:, None]
    f = np.concatenate([base + np.array([0, 2, 1]), base + np.array([0, 3, 2])], axis=1)
    return v.reshape(-1, 3), f.reshape(-1, 3)


def _png(img: np.ndarray) -> bytes:
    from PIL import Image
    buf = io.BytesIO()
    Image.fromarray(img).save(buf, format="PNG")
    return buf.getvalue()


def _rgba(c, a=1.0) -> str:
    return f"{c[0] / 255:.4f} {c[1] / 255:.4f} {c[2] / 255:.4f} {a}"


def _quat_from_R(R: np.ndarray) -> np.ndarray:
    """Unit quaternion in MuJoCo's order (w, x, y, z) of a rotation matrix."""
    x, y, z, w = quaternion_from_matrix(R)
    return np.array([w, x, y, z])


def build_mjcf(world: World, app: Appearance, width: int, height: int, fovy_deg: float,
               seed: int = 0) -> BuiltModel:
    """The MJCF text and its in-memory assets (textures) for ``world``."""
    rng = np.random.default_rng([seed, 0x7E7])
    assets: Dict[str, bytes] = {}
    labels: Dict[str, Tuple[str, str, str]] = {}
    x0, y0, x1, y1 = world.extent
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    sx, sy = (x1 - x0) / 2 + 1, (y1 - y0) / 2 + 1
    H = world.wall_height

    # Free cells the robot cannot reach are enclosed by walls and never seen: render them
    # as wall (SLAM maps are full of such pockets; this drops most of their faces).
    grid = world.grid
    reach = placement.reachable_mask(grid, world.world_to_cell(*world.start[:2]))
    if reach.any():
        grid = np.where(reach, grid, WALL).astype(np.int8)
    quads = wall_quads(grid, world.resolution, world.origin)
    # Wall mesh in square tiles (by quad midpoint), so the simulator can skip the tiles
    # outside the camera's view wedge (big SLAM floors have 10^5 triangles).
    mid = (quads[:, 0:2] + quads[:, 2:4]) / 2 if len(quads) else np.zeros((0, 2))
    tile = np.floor((mid - np.array([x0, y0])) / WALL_TILE_M).astype(int)
    mesh_xml, wall_geom_xml, wall_boxes = [], [], []
    for k, key in enumerate(sorted({tuple(t) for t in tile})):
        q = quads[(tile[:, 0] == key[0]) & (tile[:, 1] == key[1])]
        verts, faces = wall_mesh(q, H)
        vtxt = " ".join(f"{x:.4f} {y:.4f} {z:.4f}" for x, y, z in verts)
        ftxt = " ".join(f"{a} {b} {c}" for a, b, c in faces)
        mesh_xml.append(f'<mesh name="walls{k}" vertex="{vtxt}" face="{ftxt}" inertia="shell"/>')
        wall_geom_xml.append(f'<geom name="walls:{k}" type="mesh" mesh="walls{k}" material="wall" '
                             f'contype="0" conaffinity="0"/>')
        wall_boxes.append((float(verts[:, 0].min()), float(verts[:, 1].min()),
                           float(verts[:, 0].max()), float(verts[:, 1].max())))
        labels[f"walls:{k}"] = ("wall", "walls", "")

    floor_tex = textures.checker(256, app.floor[0], app.floor[1], n=4, jitter=5.0, rng=rng)
    assets["floor.png"] = _png(floor_tex)
    ceil_tex = textures.checker(128, app.ceiling, tuple(max(0, c - 12) for c in app.ceiling), n=2)
    assets["ceiling.png"] = _png(ceil_tex)

    tex_xml, mat_xml, geom_xml = [], [], []
    for p in world.placards:
        img = textures.placard_texture(p.text, p.style or app.placard, p.width, p.height)
        assets[f"sign_{p.id}.png"] = _png(img)
    for d in world.distractors:
        assets[f"sign_{d.id}.png"] = _png(textures.distractor_texture(d, rng))
    for cls, signs in (("placard", world.placards), ("distractor", world.distractors)):
        for s in signs:
            tn = f"sign_{s.id}"
            tex_xml.append(f'<texture name="{tn}" type="2d" file="{tn}.png"/>')
            mat_xml.append(f'<material name="{tn}" texture="{tn}" specular="0.1" shininess="0.1"/>')
            T = s.T_map_sign()
            # the box's local z = normal; the texture's top row must be at +y (up): MuJoCo
            # maps image rows to -y of the face, so the box is built with y = up
            pos = T[:3, 3] - T[:3, 2] * SIGN_THICKNESS_M / 2
            q = _quat_from_R(T[:3, :3])
            gname = f"{cls}:{s.id}"
            geom_xml.append(
                f'<geom name="{gname}" type="box" size="{s.width / 2:.5f} {s.height / 2:.5f} '
                f'{SIGN_THICKNESS_M / 2:.5f}" pos="{pos[0]:.5f} {pos[1]:.5f} {pos[2]:.5f}" '
                f'quat="{q[0]:.7f} {q[1]:.7f} {q[2]:.7f} {q[3]:.7f}" material="{tn}"/>')
            labels[gname] = (cls, s.id, s.text)
    # door frame trims: flat strips on the corridor-side wall around each opening
    signs = world.signs()
    for k, d in enumerate(world.doors):
        if d.corridor_normal is None:
            continue
        n2 = np.asarray(d.corridor_normal, float)
        right = np.array([-n2[1], n2[0]])  # viewer's right facing the wall (z x n)
        mid = (d.p1 + d.p2) / 2
        half = abs(float(np.dot(d.p2 - d.p1, right))) / 2
        srf = placement.find_wall_surface(world.grid, world.origin, world.resolution,
                                          mid + right * (half + 0.04) + n2 * 0.3, n2, 0.6)
        if srf is None:
            continue
        depth = float(np.dot(srf - mid, n2))  # corridor face offset from the door line
        R = np.eye(3)
        R[:, 0], R[:, 1], R[:, 2] = [right[0], right[1], 0], [0, 0, 1], [n2[0], n2[1], 0]
        q = _quat_from_R(R)
        for side in (-1.0, 1.0):
            # the trim stands 4 mm proud of the wall, in front of a sign's face (1 mm): it
            # stops short of any sign beside the door (a placard 5 cm from the door edge
            # had its first 2 cm hidden: floor_d3's 2.101C read as 2.101)
            w = min(DOOR_TRIM_M, trim_room(signs, mid, right * side, n2, half, depth) - 0.005)
            if w < 0.01:
                continue
            c2 = mid + right * side * (half + w / 2) + n2 * (depth + 0.002)
            geom_xml.append(
                f'<geom name="door:{d.name}:{int(side > 0)}" type="box" size="{w / 2:.4f} 1.05 0.002" '
                f'pos="{c2[0]:.4f} {c2[1]:.4f} 1.05" quat="{q[0]:.6f} {q[1]:.6f} {q[2]:.6f} {q[3]:.6f}" '
                f'material="door"/>')
            labels[f"door:{d.name}:{int(side > 0)}"] = ("door", d.name, "")
        c2 = mid + n2 * (depth + 0.002)
        geom_xml.append(
            f'<geom name="door:{d.name}:top" type="box" size="{half + 0.07:.4f} 0.035 0.002" '
            f'pos="{c2[0]:.4f} {c2[1]:.4f} 2.135" quat="{q[0]:.6f} {q[1]:.6f} {q[2]:.6f} {q[3]:.6f}" '
            f'material="door"/>')
        labels[f"door:{d.name}:top"] = ("door", d.name, "")

    lights = "\n    ".join(
        f'<light name="sun{i}" directional="true" castshadow="false" pos="{cx:.2f} {cy:.2f} {H + 5}" '
        f'dir="{dx:.3f} {dy:.3f} {dz:.3f}" diffuse="{dif:.3f} {dif:.3f} {dif:.3f}" specular="0 0 0"/>'
        for i, ((dx, dy, dz), dif) in enumerate(app.lights))
    ha, hd = app.headlight_ambient, app.headlight_diffuse
    xml = f"""<mujoco model="{world.name}">
  <compiler angle="radian"/>
  <statistic extent="1" center="{cx:.3f} {cy:.3f} 1"/>
  <visual>
    <global offwidth="{width}" offheight="{height}" fovy="{fovy_deg}"/>
    <quality offsamples="0" shadowsize="0"/>
    <map znear="{ZNEAR_M}" zfar="{ZFAR_M}"/>
    <headlight ambient="{ha:.3f} {ha:.3f} {ha:.3f}" diffuse="{hd:.3f} {hd:.3f} {hd:.3f}" specular="0 0 0"/>
  </visual>
  <asset>
    <texture name="floor" type="2d" file="floor.png"/>
    <material name="floor" texture="floor" texrepeat="0.5 0.5" texuniform="true" specular="0.05"/>
    <texture name="ceiling" type="2d" file="ceiling.png"/>
    <material name="ceiling" texture="ceiling" texrepeat="0.4 0.4" texuniform="true" specular="0" emission="0.35"/>
    <material name="wall" rgba="{_rgba(app.wall)}" specular="0.05" shininess="0.1"/>
    <material name="door" rgba="{_rgba(app.door)}" specular="0.2" shininess="0.3"/>
    {' '.join(mesh_xml)}
    {' '.join(tex_xml)}
    {' '.join(mat_xml)}
  </asset>
  <worldbody>
    {lights}
    <camera name="rgbd" pos="0 0 1.25" xyaxes="0 -1 0 0 0 1" fovy="{fovy_deg}"/>
    <geom name="floor" type="plane" size="{sx:.2f} {sy:.2f} 4" pos="{cx:.3f} {cy:.3f} 0" material="floor" contype="0" conaffinity="0"/>
    <geom name="ceiling" type="plane" size="{sx:.2f} {sy:.2f} 4" pos="{cx:.3f} {cy:.3f} {H}" euler="3.14159265 0 0" material="ceiling" contype="0" conaffinity="0"/>
    {' '.join(wall_geom_xml)}
    {' '.join(geom_xml)}
  </worldbody>
</mujoco>
"""
    labels["floor"] = ("floor", "floor", "")
    labels["ceiling"] = ("ceiling", "ceiling", "")
    return BuiltModel(xml=xml, assets=assets, geom_labels=labels, wall_boxes=wall_boxes)


def trim_room(signs, mid, outward, normal2, half: float, depth: float) -> float:
    """Room [m] along the corridor wall, out from a door's edge (``half`` from its middle
    ``mid``, towards ``outward``), before the nearest sign on that wall face (``depth``
    off the door line along ``normal2``); inf without one within a metre."""
    room = math.inf
    for s in signs:
        rel = np.asarray(s.centre[:2], float) - mid
        along = float(np.dot(rel, outward))
        if abs(float(np.dot(rel, normal2)) - depth) > 0.05 or not half < along < half + 1.0:
            continue
        room = min(room, along - s.width / 2 - half)
    return room
