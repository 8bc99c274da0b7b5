"""A seeded procedural office floor: a corridor with rooms on both sides.

The building is a rectangle of ``width_m`` x ``height_m`` with walls ``wall_m`` thick; a
straight corridor runs along x through the middle (``corridor_m`` wide), optionally with
a cross corridor along y in longer buildings. Rooms of random widths line both sides of
the corridor, each with one door onto it and a room-number placard on the corridor wall
beside the door (as the importer places them); distractor signs are scattered on the
walls. Everything follows from the seed.
"""

from __future__ import annotations

from typing import List, Tuple

import numpy as np

from placard_discovery.world import placement
from placard_discovery.world.model import (FREE, PLACARD_CENTRE_HEIGHT_M, PLACARD_WIDTH_M, WALL,
                                           Door, Placard, World, sign_axes)


def next_room(rng: np.random.Generator, floor: int, numbers: dict, side) -> Tuple[str, str]:
    """(room text, door name) of the next room on ``side`` of a corridor, US style:
    ``numbers[side]`` is the side's next number (one side odd, the other even), counted
    on by 2; one room in five has a letter (``2.403B``, door ``d2_403b``)."""
    num = numbers[side]
    numbers[side] += 2
    suffix = "" if rng.random() < 0.8 else "ABC"[int(rng.integers(3))]
    return f"{floor}.{num}{suffix}", f"d{floor}_{num}{suffix.lower()}"


def generate_office(name: str = "office", seed: int = 0, width_m: float = 20.0,
                    height_m: float = 15.0, corridor_m: float = 2.0, room_min_m: float = 3.0,
                    room_max_m: float = 5.0, wall_m: float = 0.15, door_m: float = 0.9,
                    floor: int = 2, resolution: float = 0.05,
                    distractor_ratio: float = 0.75) -> World:
    """A procedural office world (see module doc)."""
    if width_m < 2 * room_min_m or height_m < corridor_m + 2 * 2.0:
        raise ValueError("building too small for a corridor with rooms")
    rng = np.random.default_rng(seed)
    res = resolution
    W, H = int(round(width_m / res)), int(round(height_m / res))
    t = max(1, int(round(wall_m / res)))
    grid = np.full((H, W), FREE, np.int8)
    grid[:t, :] = grid[-t:, :] = WALL
    grid[:, :t] = grid[:, -t:] = WALL
    # corridor rows [c0, c1)
    cw = int(round(corridor_m / res))
    mid = H // 2 + int(rng.integers(-H // 10, H // 10 + 1))
    c0, c1 = mid - cw // 2, mid - cw // 2 + cw
    grid[c0 - t:c0, :] = WALL  # south corridor wall
    grid[c1:c1 + t, :] = WALL  # north corridor wall
    # optional cross corridor (long buildings): a free band along y, split rooms there
    cross: List[Tuple[int, int]] = []
    if width_m >= 30.0:
        x = int(W * rng.uniform(0.35, 0.65))
        cross.append((x - cw // 2, x - cw // 2 + cw))
    world = World(name=name, grid=grid, resolution=res, origin=(0.0, 0.0))
    rooms = []  # (side, x0, x1) in cells; side +1 north, -1 south
    for side in (-1, 1):
        x = t
        while x < W - t:
            for a, b in cross:
                if a - t <= x < b + t:
                    x = b + t
            if x >= W - t:
                break
            w = int(round(rng.uniform(room_min_m, room_max_m) / res))
            x1 = min(x + w, W - t)
            if (W - t - x1) * res < room_min_m:
                x1 = W - t  # no sliver of a room at the end
            for a, b in cross:
                if x < a - t < x1 or (x < a - t and x1 >= a - t):
                    x1 = a - t
            if (x1 - x) * res < 1.5:
                if rooms and rooms[-1][0] == side:
                    rooms[-1] = (side, rooms[-1][1], x1)  # merge a sliver into its neighbour
                x = x1 + t
                continue
            rooms.append((side, x, x1))
            x = x1 + t
    for a, b in cross:
        for side in (-1, 1):
            rr = slice(t, c0 - t) if side < 0 else slice(c1 + t, H - t)
            grid[rr, a - t:a] = WALL
            grid[rr, b:b + t] = WALL
            grid[rr, a:b] = FREE
        grid[c0 - t:c0, a:b] = FREE
        grid[c1:c1 + t, a:b] = FREE
    # partition walls between rooms, doors onto the corridor
    dcells = int(round(door_m / res))
    # south side odd numbers, north side even (US style)
    base = 100 * int(rng.integers(1, 6))
    numbers = {-1: base + 1, 1: base + 2}
    for side, x0, x1 in rooms:
        rr = slice(t, c0 - t) if side < 0 else slice(c1 + t, H - t)
        if x1 < W - t:
            grid[rr, x1:x1 + t] = WALL
        if x0 > t:
            grid[rr, x0 - t:x0] = WALL
        lo = x0 + int(0.3 / res)
        hi = x1 - dcells - int(0.45 / res)  # leave room for the placard beside the door
        if hi <= lo:
            continue
        d0 = int(rng.integers(lo, hi + 1))
        wr = slice(c0 - t, c0) if side < 0 else slice(c1, c1 + t)
        grid[wr, d0:d0 + dcells] = FREE
        ycorr = c0 * res if side < 0 else c1 * res
        p1 = np.array([d0 * res, ycorr])
        p2 = np.array([(d0 + dcells) * res, ycorr])
        n2 = np.array([0.0, 1.0 if side < 0 else -1.0])
        text, dname = next_room(rng, floor, numbers, side)
        world.doors.append(Door(name=dname, p1=p1, p2=p2, room=text, corridor_normal=n2))
    # placards beside each door (viewer's right, else left)
    for d in world.doors:
        n2 = d.corridor_normal
        right = sign_axes(np.array([n2[0], n2[1], 0.0]))[0][:2]
        mid_pt = (d.p1 + d.p2) / 2
        half = abs(float(np.dot(d.p2 - d.p1, right))) / 2
        for side in (1.0, -1.0):
            along = mid_pt + right * side * (half + 0.15 + PLACARD_WIDTH_M / 2)
            m = placement.mount(grid, world.origin, res, along + n2 * 0.5, n2, PLACARD_WIDTH_M,
                                PLACARD_CENTRE_HEIGHT_M, max_dist_m=0.9)
            if m is not None:
                world.placards.append(Placard(id=f"placard_{len(world.placards)}", text=d.room,
                                              centre=m[0], normal=m[1], door=d.name))
                break
    # start in the corridor, near its west end
    world.start = (float(1.0 + rng.uniform(0, 1.0)), float((c0 + c1) / 2 * res), 0.0)
    reach = placement.reachable_mask(grid, world.world_to_cell(*world.start[:2]))
    keep = [p.centre for p in world.placards] + [(d.p1 + d.p2) / 2 for d in world.doors]
    n_dis = int(np.ceil(distractor_ratio * len(world.placards)))
    world.distractors = placement.scatter_distractors(world, n_dis, rng, keep_away=keep,
                                                      reachable=reach)
    world.meta = {"generator": "procedural.generate_office", "seed": seed,
                  "width_m": width_m, "height_m": height_m}
    return world
