"""SLAM-map-like copies of drawn worlds: rotated against the grid, ragged wall faces.

An occupancy map built by SLAM (the GDC floors) differs from a drawn plan in ways a camera
sees. The building is seldom aligned with the map's grid, so a straight wall becomes a
staircase of short faces; the faces are ragged by a cell or two where the scans were
noisy; stray occupied cells stand off the walls. Rendered, this gives the narrow facets
and stripes of shading on the walls of gdc_2, gdc_3ne and gdc_4, which a drawn
procedural office lacks, and which a detector trained on drawn offices alone has never seen.

:func:`ragged_copy` turns a world into such a map:

1. the grid is rotated by a few degrees about its centre (nearest cell, so walls become
   staircases; outside the old grid is solid, as unknown space is in an imported map);
2. each wall face grows into free space by 0-``max_bump_cells`` cells, as a spatially
   smooth random field decides (Gaussian-filtered white noise);
3. a few stray one-cell specks are dropped within ``speck_band_m`` of the walls;
4. the doors are carried along and their openings cleared again, and the signs are placed
   afresh as :mod:`~placard_discovery.world.map_import` places them on a SLAM map
   (a placard beside each room door, flat on the ragged wall; distractors scattered).

Everything follows from the seed. Used for detector training data
(:mod:`~placard_discovery.training.frames`; the test worlds are never copied)
and by the whole-floor generator (:mod:`~placard_discovery.world.floorplan`). The copy
keeps the world's role.
"""

from __future__ import annotations

import math

import numpy as np

from placard_discovery.world import placement
from placard_discovery.world.model import FREE, WALL, Door, World


def _rotation(theta: float) -> np.ndarray:
    c, s = math.cos(theta), math.sin(theta)
    return np.array([[c, -s], [s, c]])


def rotate_grid(world: World, theta: float):
    """(grid, origin, transform) of ``world``'s grid rotated by ``theta`` [rad] about its
    centre: ``transform(p)`` maps map points (..., 2) of the old world to the new one."""
    import cv2
    res = world.resolution
    x0, y0, x1, y1 = world.extent
    ctr = np.array([(x0 + x1) / 2, (y0 + y1) / 2])
    R = _rotation(theta)
    corners = np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]])
    rc = (corners - ctr) @ R.T + ctr
    lo, hi = rc.min(0) - res, rc.max(0) + res
    W, H = int(math.ceil((hi[0] - lo[0]) / res)), int(math.ceil((hi[1] - lo[1]) / res))
    # source cell (c, r) of each new cell (c', r'): p' = lo + ((c', r') + 0.5) res,
    # p = R^T (p' - ctr) + ctr, (c, r) = (p - origin) / res - 0.5
    b = (R.T @ (lo + 0.5 * res - ctr) + ctr - np.asarray(world.origin)) / res - 0.5
    M = np.hstack([R.T, b[:, None]])
    src = (world.grid == WALL).astype(np.uint8)
    dst = cv2.warpAffine(src, M, (W, H), flags=cv2.INTER_NEAREST | cv2.WARP_INVERSE_MAP,
                         borderMode=cv2.BORDER_CONSTANT, borderValue=1)
    grid = np.where(dst > 0, WALL, FREE).astype(np.int8)

    def transform(p):
        return (np.asarray(p, float) - ctr) @ R.T + ctr

    return grid, (float(lo[0]), float(lo[1])), transform


def roughen(grid: np.ndarray, rng: np.random.Generator, max_bump_cells: int = 2,
            correlation_cells: float = 2.0) -> np.ndarray:
    """``grid`` with each wall face grown into free space by 0-``max_bump_cells`` cells,
    by a smooth random field (Gaussian filter of std ``correlation_cells``)."""
    import cv2
    wall = grid == WALL
    noise = rng.standard_normal(grid.shape).astype(np.float32)
    k = int(2 * math.ceil(3 * correlation_cells) + 1)
    field = cv2.GaussianBlur(noise, (k, k), correlation_cells)
    field /= max(float(field.std()), 1e-6)
    # bump height in cells: about 3 in 4 of the face cells stay, 1 in 5 grows by one, 1 in 25 by two
    bump = np.clip(np.floor(field * 0.9 + 0.4), 0, max_bump_cells)
    dist = cv2.distanceTransform((~wall).astype(np.uint8), cv2.DIST_L1, 3)  # free cells: steps to a wall
    out = grid.copy()
    out[(~wall) & (dist <= bump)] = WALL
    return out


def add_specks(grid: np.ndarray, rng: np.random.Generator, res: float, density: float = 0.004,
               band_m: float = 0.4) -> np.ndarray:
    """``grid`` with one-cell specks on ``density`` of the free cells within ``band_m``
    of a wall (and not touching it)."""
    import cv2
    free = grid == FREE
    dist = cv2.distanceTransform(free.astype(np.uint8), cv2.DIST_L2, 3) * res
    cand = free & (dist > 1.5 * res) & (dist <= band_m)
    out = grid.copy()
    out[cand & (rng.random(grid.shape) < density)] = WALL
    return out


def ragged_copy(world: World, seed: int, max_rotation_deg: float = 12.0, min_rotation_deg: float = 1.0,
                max_bump_cells: int = 2, speck_density: float = 0.004, speck_band_m: float = 0.4,
                distractor_ratio: float = 0.75) -> World:
    """A SLAM-map-like copy of ``world`` (see module doc), named ``world.name``."""
    from placard_discovery.world.map_import import clear_door, place_door_signs
    rng = np.random.default_rng([seed, 0x5A6])
    theta = math.radians(rng.uniform(min_rotation_deg, max_rotation_deg)) * (1 if rng.random() < 0.5 else -1)
    grid, origin, tf = rotate_grid(world, theta)
    R = _rotation(theta)
    grid = roughen(grid, rng, max_bump_cells)
    grid = add_specks(grid, rng, world.resolution, speck_density, speck_band_m)
    doors = []
    for d in world.doors:
        n = None if d.corridor_normal is None else R @ np.asarray(d.corridor_normal, float)
        doors.append(Door(name=d.name, p1=tf(d.p1), p2=tf(d.p2), room=d.room, corridor_normal=n))
        clear_door(grid, origin, world.resolution, doors[-1].p1, doors[-1].p2)
    out = World(name=world.name, grid=grid, resolution=world.resolution, origin=origin,
                wall_height=world.wall_height, doors=doors, license=world.license, role=world.role,
                meta={**world.meta, "ragged": {"seed": seed, "rotation_deg": round(math.degrees(theta), 3),
                                               "max_bump_cells": max_bump_cells}})
    place_door_signs(out)
    sx, sy = tf(world.start[:2])
    out.start = (float(sx), float(sy), float(world.start[2] + theta))
    if not out.is_free(sx, sy):
        out.start = placement.best_start(out)
    placement.top_up_distractors(out, distractor_ratio, rng)
    return out
