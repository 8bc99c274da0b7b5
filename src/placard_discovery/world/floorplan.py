"""A seeded whole-floor generator: university floors like the GDC SLAM maps.

:func:`generate_floor` draws a floor as an architect would, then makes a SLAM map of it:

1. **Corridors.** The seed picks a layout (``LAYOUTS``: L, T, H, U, ring or comb) and
   its dimensions; each corridor is 1.8-3 m wide, the skeleton is mirrored or turned by
   a quarter at random. One corridor gets a pinch point (a 1.2 m wide frame, 1 m long).
2. **Spaces off the corridors**, claimed in turn so that none overlaps another or a
   corridor (every space keeps one wall thickness, 0.15 m, from every other): a lounge or
   two open onto a corridor (no wall, no door), a stairwell or two (a door with no room
   number: :func:`~placard_discovery.world.map_import.place_door_signs` gives it a STAIRS
   sign), then rooms along both sides of every corridor: offices 3-6 m wide and deep,
   labs 7-13 m wide and 6-9 m deep, and a room across the end of a dead-end corridor.
   Where no room fits (a junction, the band between two corridors, the pinch), the
   floor stays solid, as the unmapped shafts and closets of a SLAM map are.
3. **Doors and room numbers.** Each room has a door (0.9 m; some 0.8 m; a lab's may be
   a 1.2 m double door) onto its corridor; labs and some wide offices have a second door
   (named ``..._b``, same room number). Rooms are numbered as
   :mod:`~placard_discovery.world.procedural` numbers them (odd on one side of a
   corridor, even on the other, one in five with a letter), each corridor in a hundred
   of its own: ``"{floor}.{number}{suffix}"``.
4. **Clutter**: furniture-like blocks (0.4-1.5 m) in the rooms and lounges, against a
   wall or free-standing, and a few against corridor walls: at least 1.0 m from one
   another and from the walls they do not touch, clear of the doors (1.3 m) and leaving
   a corridor at least 1.2 m wide, so that none cuts off any free space.
5. **The start** on a corridor's centre line, facing along it.
6. **SLAM-like roughening** (:func:`~placard_discovery.world.ragged.ragged_copy`, the
   default): rotated against the grid, ragged faces, specks; the placards are placed
   beside the doors afresh and distractors scattered on the walls.

A floor is kept when its robot-reachable free space (free cells 4-connected to the
start with ``ROBOT_CLEARANCE_M`` = 0.27 m clearance) is at least ``min_reachable_m2``,
every door is reachable from both sides, and it has ``placards`` (low, high) placards;
else the generator draws again from the same random stream (``meta["attempt"]`` says
how often). Everything follows from the seed.

Seeds 9001-9999 are reserved for test floors and 5001-5999 for development floors
(:func:`reserved_role`; worlds/README.md): the detector's procedural training offices
never use them (:func:`~placard_discovery.training.frames.training_worlds`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import List, Optional, Tuple

import numpy as np

from placard_discovery.world import placement
from placard_discovery.world.map_import import place_door_signs
from placard_discovery.world.model import FREE, WALL, Door, World
from placard_discovery.world.procedural import next_room

GENERATOR = "floorplan.generate_floor"
GENERATOR_VERSION = 1
LAYOUTS = ("L", "T", "H", "U", "ring", "comb")
TEST_FLOOR_SEEDS = range(9001, 10000)         # reserved: test floors (role test)
DEVELOPMENT_FLOOR_SEEDS = range(5001, 6000)  # reserved: development floors
ROBOT_CLEARANCE_M = placement.ROBOT_CLEARANCE_M

WALL_M = 0.15            # interior wall thickness
DOOR_M = 0.9
PINCH_M = 1.2            # clear width of the pinch point
MIN_GAP_M = 1.0          # free passage kept between clutter and other obstacles
DOOR_KEEP_M = 1.3        # no clutter within this of a door, inside the room
_KEY = 0xF1002           # the generator's own stream: seed s draws apart from generate_office(seed=s)


def reserved_role(seed: int) -> Optional[str]:
    """The role a floor seed is reserved for ("test", "development") or None."""
    if seed in TEST_FLOOR_SEEDS:
        return "test"
    if seed in DEVELOPMENT_FLOOR_SEEDS:
        return "development"
    return None


# ------------------------------------------------------------------ plan geometry (cells)
@dataclass(frozen=True)
class _Rect:
    """Cells [r0, r1) x [c0, c1) (rows are y, columns x)."""
    r0: int
    c0: int
    r1: int
    c1: int

    def grow(self, k: int) -> "_Rect":
        return _Rect(self.r0 - k, self.c0 - k, self.r1 + k, self.c1 + k)

    def gap(self, o: "_Rect") -> float:
        """Euclidean gap between the two rectangles [cells] (0 when they touch/overlap)."""
        dr = max(0, o.r0 - self.r1, self.r0 - o.r1)
        dc = max(0, o.c0 - self.c1, self.c0 - o.c1)
        return math.hypot(dr, dc)

    def slice(self):
        return slice(self.r0, self.r1), slice(self.c0, self.c1)

    @property
    def empty(self) -> bool:
        return self.r1 <= self.r0 or self.c1 <= self.c0


@dataclass
class _Corridor:
    index: int
    axis: str             # "x" (runs east-west) or "y"
    rect: _Rect
    numbers: dict = field(default_factory=dict)   # side -> next room number

    def along(self) -> Tuple[int, int]:
        return (self.rect.c0, self.rect.c1) if self.axis == "x" else (self.rect.r0, self.rect.r1)

    def face(self, side: int) -> int:
        """Cell line of the corridor's edge on ``side`` (+1 north/east, -1 south/west)."""
        if self.axis == "x":
            return self.rect.r1 if side > 0 else self.rect.r0
        return self.rect.c1 if side > 0 else self.rect.c0

    def beside(self, side: int, p: int, w: int, depth: int, gap: int) -> _Rect:
        """The rectangle ``w`` along from ``p``, ``depth`` deep, ``gap`` cells off the side."""
        f = self.face(side)
        a, b = (f + gap, f + gap + depth) if side > 0 else (f - gap - depth, f - gap)
        return _Rect(a, p, b, p + w) if self.axis == "x" else _Rect(p, a, p + w, b)

    def normal(self, side: int) -> np.ndarray:
        """Unit (x, y) from a space on ``side`` into the corridor."""
        return np.array([0.0, -side]) if self.axis == "x" else np.array([-float(side), 0.0])


class _Plan:
    """The floor being drawn: the grid, what is claimed, the doors and clutter."""

    def __init__(self, shape, res: float, rng: np.random.Generator, floor: int):
        self.res, self.rng, self.floor = res, rng, floor
        self.grid = np.full(shape, WALL, np.int8)
        self.claimed = np.zeros(shape, bool)
        self.t = max(1, int(round(WALL_M / res)))
        self.corridors: List[_Corridor] = []
        self.rooms: List[Tuple[_Rect, str]] = []       # (interior, kind)
        self.lounges: List[_Rect] = []
        self.doors: List[Door] = []
        self.door_keep: List[_Rect] = []               # clutter-free zones at doors
        self.pinches: List[_Rect] = []
        self.clutter: List[_Rect] = []
        self.n_stairs = 0

    def cells(self, m: float) -> int:
        return max(1, int(round(m / self.res)))

    def fits(self, r: _Rect) -> bool:
        h, w = self.grid.shape
        margin = self.cells(1.0)
        if r.empty or r.r0 < margin or r.c0 < margin or r.r1 > h - margin or r.c1 > w - margin:
            return False
        return not self.claimed[r.slice()].any()

    def claim(self, r: _Rect) -> None:
        """Free space ``r``, and claim it with a wall thickness around."""
        self.claimed[r.grow(self.t).slice()] = True
        self.grid[r.slice()] = FREE

    def pt(self, r: float, c: float) -> np.ndarray:
        """Map (x, y) [m] of cell-corner coordinates (row r, column c)."""
        return np.array([c * self.res, r * self.res])

    def add_door(self, cor: _Corridor, side: int, q: int, width: int, text: Optional[str],
                 name: str) -> None:
        """Cut a door ``width`` cells wide from ``q`` (along) through the wall between
        ``cor`` and the space one wall thickness off its ``side``."""
        f, t = cor.face(side), self.t
        a, b = (f, f + t) if side > 0 else (f - t, f)
        inward = self.cells(DOOR_KEEP_M)
        if cor.axis == "x":
            self.grid[a:b, q:q + width] = FREE
            p1, p2 = self.pt(f, q), self.pt(f, q + width)
            keep = (_Rect(b, q, b + inward, q + width) if side > 0
                    else _Rect(a - inward, q, a, q + width))
        else:
            self.grid[q:q + width, a:b] = FREE
            p1, p2 = self.pt(q, f), self.pt(q + width, f)
            keep = (_Rect(q, b, q + width, b + inward) if side > 0
                    else _Rect(q, a - inward, q + width, a))
        self.doors.append(Door(name=name, p1=p1, p2=p2, room=text, corridor_normal=cor.normal(side)))
        self.door_keep.append(keep.grow(self.cells(0.3)))


# ------------------------------------------------------------------ skeletons
def _skeleton(layout: str, rng: np.random.Generator, scale: float) -> List[Tuple[float, float, float, float]]:
    """Corridor centre lines (x0, y0, x1, y1) [m] of ``layout``, axis-aligned."""
    u = lambda a, b: float(rng.uniform(a, b)) * 1.1 * scale  # noqa: E731
    if layout == "L":
        la, lb = u(66, 80), u(46, 56)
        return [(0, 0, la, 0), (la, 0, la, lb)]
    if layout == "T":
        la, lb = u(84, 98), u(42, 52)
        xm = la * float(rng.uniform(0.35, 0.65))
        return [(0, 0, la, 0), (xm, 0, xm, lb)]
    if layout == "H":
        lb, g = u(52, 62), u(30, 38)
        ym = lb * float(rng.uniform(0.4, 0.6))
        return [(0, 0, 0, lb), (g, 0, g, lb), (0, ym, g, ym)]
    if layout == "U":
        lb, g = u(44, 56), u(30, 40)
        return [(0, 0, 0, lb), (g, 0, g, lb), (0, 0, g, 0)]
    if layout == "ring":
        gx, gy = u(46, 56), u(30, 36)
        return [(0, 0, gx, 0), (0, gy, gx, gy), (0, 0, 0, gy), (gx, 0, gx, gy)]
    if layout == "comb":
        la = u(64, 80)
        xs = [la * float(rng.uniform(a, b)) for a, b in ((0.05, 0.15), (0.42, 0.58), (0.85, 0.95))]
        dirs = [1.0 if rng.random() < 0.75 else -1.0 for _ in xs]
        return [(0, 0, la, 0)] + [(x, 0, x, d * u(18, 28)) for x, d in zip(xs, dirs)]
    raise ValueError(f"unknown layout {layout!r}; one of {', '.join(LAYOUTS)}")


def _orient(segs, rng: np.random.Generator):
    """The skeleton mirrored and/or turned by a quarter at random."""
    fx, fy, tr = rng.random() < 0.5, rng.random() < 0.5, rng.random() < 0.5
    out = []
    for x0, y0, x1, y1 in segs:
        pts = []
        for x, y in ((x0, y0), (x1, y1)):
            x, y = (-x if fx else x), (-y if fy else y)
            pts.append((y, x) if tr else (x, y))
        (a, b), (c, d) = pts
        out.append((min(a, c), min(b, d), max(a, c), max(b, d)))
    return out


# ------------------------------------------------------------------ the floor
def _draw_corridors(plan: _Plan, segs, widths, offset) -> None:
    for k, ((x0, y0, x1, y1), wm) in enumerate(zip(segs, widths)):
        w = plan.cells(wm)
        c0, r0 = plan.cells(x0 + offset[0]), plan.cells(y0 + offset[1])
        c1, r1 = plan.cells(x1 + offset[0]), plan.cells(y1 + offset[1])
        lo, hi = w // 2, w - w // 2
        if r0 == r1:
            cor = _Corridor(k, "x", _Rect(r0 - lo, c0 - lo, r0 + hi, c1 + hi))
        else:
            cor = _Corridor(k, "y", _Rect(r0 - lo, c0 - lo, r1 + hi, c0 + hi))
        plan.corridors.append(cor)
        plan.claim(cor.rect)


def _pinch(plan: _Plan) -> None:
    """A 1.2 m wide, 1 m long frame across one corridor, away from its ends; no space is
    built beside it."""
    rng = plan.rng
    for cor in rng.permutation(len(plan.corridors)):
        cor = plan.corridors[int(cor)]
        a, b = cor.along()
        if b - a < plan.cells(12.0):
            continue
        p = int(a + (b - a) * rng.uniform(0.3, 0.7))
        length, margin = plan.cells(1.0), plan.cells(1.0)
        lo, hi = p - margin, p + length + margin      # along: the frame and 1 m each side
        zone_rect = (_Rect(cor.rect.r0, lo, cor.rect.r1, hi) if cor.axis == "x"
                     else _Rect(lo, cor.rect.c0, hi, cor.rect.c1))
        # not at a junction: no other corridor within 3 m
        if any(o is not cor and o.rect.gap(zone_rect) < plan.cells(3.0) for o in plan.corridors):
            continue
        w = (cor.rect.r1 - cor.rect.r0) if cor.axis == "x" else (cor.rect.c1 - cor.rect.c0)
        side_cells = (w - plan.cells(PINCH_M)) // 2
        if side_cells < 1:
            continue
        for s in (-1, 1):   # reserve both sides, then the two jambs of the frame
            band = cor.beside(s, lo, hi - lo, plan.cells(12.0), 0)
            plan.claimed[band.slice()] = True
        if cor.axis == "x":
            plan.grid[cor.rect.r0:cor.rect.r0 + side_cells, p:p + length] = WALL
            plan.grid[cor.rect.r1 - side_cells:cor.rect.r1, p:p + length] = WALL
        else:
            plan.grid[p:p + length, cor.rect.c0:cor.rect.c0 + side_cells] = WALL
            plan.grid[p:p + length, cor.rect.c1 - side_cells:cor.rect.c1] = WALL
        plan.pinches.append(zone_rect.grow(plan.cells(0.5)))
        return


def _spot(plan: _Plan, size, end_m: float):
    """(corridor, side, p, w, d): a random corridor and side, a size ``size()`` (cells
    along, deep) and a random position along the corridor ``end_m`` or more from its
    ends; None where the corridor is too short."""
    rng = plan.rng
    cor = plan.corridors[int(rng.integers(len(plan.corridors)))]
    side = 1 if rng.random() < 0.5 else -1
    a, b = cor.along()
    w, d = size()
    e = plan.cells(end_m)
    if b - a - w <= 2 * e:
        return None
    return cor, side, int(rng.integers(a + e, b - w - e)), w, d


def _lounges(plan: _Plan, n: int) -> None:
    """``n`` open areas onto corridors (no wall between)."""
    rng = plan.rng
    for _ in range(40 * n):
        if len(plan.lounges) >= n:
            return
        got = _spot(plan, lambda: (plan.cells(rng.uniform(10, 16)), plan.cells(rng.uniform(7, 11))), 3.0)
        if got is None:
            continue
        cor, side, p, w, d = got
        probe = cor.beside(side, p, w, d, plan.t + 1)   # its own corridor is claimed
        if plan.fits(probe):
            r = cor.beside(side, p, w, d, 0)
            plan.claim(r)
            plan.lounges.append(r)


def _door_span(plan: _Plan, lo: int, hi: int, width: int) -> Optional[int]:
    """A door position along [lo, hi) leaving 0.5 m of wall at each end (placards)."""
    m = plan.cells(0.5)
    if hi - lo - 2 * m < width:
        return None
    return int(plan.rng.integers(lo + m, hi - m - width + 1))


def _stairs(plan: _Plan, n: int) -> None:
    """``n`` stairwells off the corridors: a door with no room number."""
    for _ in range(40 * n):
        if plan.n_stairs >= n:
            return
        got = _spot(plan, lambda: (plan.cells(3.2), plan.cells(5.5)), 2.0)
        if got is None:
            continue
        cor, side, p, w, d = got
        r = cor.beside(side, p, w, d, plan.t)
        if not plan.fits(r):
            continue
        plan.claim(r)
        plan.rooms.append((r, "stairs"))
        q = _door_span(plan, p, p + w, plan.cells(DOOR_M))
        plan.n_stairs += 1
        plan.add_door(cor, side, q, plan.cells(DOOR_M), None, f"d{plan.floor}_stairs_{plan.n_stairs}")


def _room_size(rng: np.random.Generator, lab_share: float) -> Tuple[str, float, float]:
    if rng.random() < lab_share:
        return "lab", float(rng.uniform(8, 14)), float(rng.uniform(6, 10))
    return "office", float(rng.uniform(3, 6)), float(rng.uniform(3, 6))


def _place_room(plan: _Plan, cor: _Corridor, side: int, p: int, end: int, lab_share: float):
    """The first room that fits at ``p`` (drawn size, then shallower, then narrower), or
    None."""
    kind, wm, dm = _room_size(plan.rng, lab_share)
    tries = [(wm, dm), (wm, min(dm, 4.5)), (wm, 3.0)]
    if kind == "lab":
        tries += [(min(wm, 7.0), min(dm, 6.0))]
    tries += [(min(wm, 4.0), min(dm, 4.0)), (3.0, 3.0)]
    for wm2, dm2 in tries:
        w, d = plan.cells(wm2), plan.cells(dm2)
        if p + w > end:
            continue
        r = cor.beside(side, p, w, d, plan.t)
        if plan.fits(r):
            return ("lab" if wm2 >= 7.0 and dm2 >= 6.0 else "office"), r, w
    return None


def _rooms(plan: _Plan, lab_share: float) -> None:
    """Rooms along both sides of every corridor, each with its door(s) and number."""
    rng = plan.rng
    hundreds = rng.permutation(np.arange(1, 10))
    step = plan.cells(0.5)
    for cor in plan.corridors:
        base = 100 * int(hundreds[cor.index % 9])
        cor.numbers = {-1: base + 1, 1: base + 2}
        a, b = cor.along()
        for side in (-1, 1):
            p = a
            while p < b - plan.cells(3.0):
                got = _place_room(plan, cor, side, p, b, lab_share)
                if got is None:
                    p += step
                    continue
                kind, r, w = got
                plan.claim(r)
                plan.rooms.append((r, kind))
                _room_doors(plan, cor, side, r, p, w, kind)
                p += w + plan.t
        _end_rooms(plan, cor)


def _room_doors(plan: _Plan, cor: _Corridor, side: int, r: _Rect, p: int, w: int, kind: str):
    rng = plan.rng
    text, name = next_room(rng, plan.floor, cor.numbers, side)
    if kind == "lab":
        dw = plan.cells(1.2 if rng.random() < 0.3 else DOOR_M)
        two = rng.random() < 0.6
    else:
        dw = plan.cells(0.8 if rng.random() < 0.1 else DOOR_M)
        two = w >= plan.cells(5.0) and rng.random() < 0.15
    if two:   # one door in each half, at least 2 m apart
        half = w // 2
        q1 = _door_span(plan, p, p + half, dw)
        q2 = _door_span(plan, p + half, p + w, dw)
        if q1 is not None and q2 is not None and q2 - q1 >= plan.cells(2.0) + dw:
            plan.add_door(cor, side, q1, dw, text, name)
            plan.add_door(cor, side, q2, dw, text, name + "_b")
            return
    plan.add_door(cor, side, _door_span(plan, p, p + w, dw), dw, text, name)


def _end_rooms(plan: _Plan, cor: _Corridor) -> None:
    """A room across each dead end of ``cor``, its door in the end wall."""
    rng = plan.rng
    cw = (cor.rect.r1 - cor.rect.r0) if cor.axis == "x" else (cor.rect.c1 - cor.rect.c0)
    for end in (-1, 1):
        w = cw + 2 * plan.cells(rng.uniform(1.0, 2.5))
        d = plan.cells(rng.uniform(4, 7))
        # the end as a corridor of its own, across the axis: its "side" is the end
        if cor.axis == "x":
            lo = cor.rect.r0 - (w - cw) // 2
            cap = _Corridor(cor.index, "y", _Rect(lo, cor.rect.c0, lo + w, cor.rect.c1))
        else:
            lo = cor.rect.c0 - (w - cw) // 2
            cap = _Corridor(cor.index, "x", _Rect(cor.rect.r0, lo, cor.rect.r1, lo + w))
        r = cap.beside(end, lo, w, d, plan.t)
        if not plan.fits(r):
            continue
        plan.claim(r)
        plan.rooms.append((r, "office"))
        text, name = next_room(rng, plan.floor, cor.numbers, 1)
        dw = plan.cells(DOOR_M)
        a = cor.rect.c0 if cap.axis == "x" else cor.rect.r0
        q = a + (cw - dw) // 2
        plan.add_door(cap, end, q, dw, text, name)


def _furnish(plan: _Plan, space: _Rect, n: int, against_share: float, walls=(True, True, True, True)):
    """Up to ``n`` furniture blocks in ``space``: against one of its ``walls`` (south,
    north, west, east: True where it is a wall) or free-standing, each at least
    ``MIN_GAP_M`` from the other blocks, from the walls it does not touch and from the
    sides of ``space`` that are open; never in a door's keep-out zone."""
    rng = plan.rng
    gap = plan.cells(MIN_GAP_M)
    placed = 0
    for _ in range(12 * n):
        if placed >= n:
            return
        a, b = plan.cells(rng.uniform(0.4, 1.5)), plan.cells(rng.uniform(0.4, 1.0))
        h, w = (a, b) if rng.random() < 0.5 else (b, a)
        H, W = space.r1 - space.r0, space.c1 - space.c0
        if h > H - gap - 1 or w > W - gap - 1:
            continue
        r0 = int(rng.integers(space.r0, space.r1 - h + 1))
        c0 = int(rng.integers(space.c0, space.c1 - w + 1))
        if rng.random() < against_share:
            k = int(rng.integers(4))
            if not walls[k]:
                continue
            r0, c0 = [(space.r0, c0), (space.r1 - h, c0), (r0, space.c0), (r0, space.c1 - w)][k]
        blk = _Rect(r0, c0, r0 + h, c0 + w)
        # distance to each side of the space: 0 (touching a wall) or >= gap
        d = (blk.r0 - space.r0, space.r1 - blk.r1, blk.c0 - space.c0, space.c1 - blk.c1)
        if any(0 < x < gap or (x == 0 and not walls[i]) for i, x in enumerate(d)):
            continue
        if any(o.gap(blk) < gap for o in plan.clutter):
            continue
        if any(z.gap(blk) == 0 for z in plan.door_keep):
            continue
        plan.grid[blk.slice()] = WALL
        plan.clutter.append(blk)
        placed += 1


def _corridor_clutter(plan: _Plan, start_rc: Tuple[int, int]) -> None:
    """A few benches and bins against the corridor walls: away from doors, junctions,
    the pinch and the start, leaving at least 1.2 m of corridor."""
    rng = plan.rng
    mids = [(d.p1 + d.p2) / 2 / plan.res for d in plan.doors]   # (col, row) of door centres
    for cor in plan.corridors:
        cw = (cor.rect.r1 - cor.rect.r0) if cor.axis == "x" else (cor.rect.c1 - cor.rect.c0)
        a, b = cor.along()
        for _ in range(int(rng.integers(0, 3))):
            depth = min(plan.cells(rng.uniform(0.3, 0.5)), cw - plan.cells(PINCH_M))
            length = plan.cells(rng.uniform(0.5, 1.2))
            if depth < 2 or b - a <= length + 2 * plan.cells(3.0):
                continue
            p = int(rng.integers(a + plan.cells(3.0), b - length - plan.cells(3.0)))
            side = 1 if rng.random() < 0.5 else -1
            f = cor.face(side)
            lo, hi = (f - depth, f) if side > 0 else (f, f + depth)
            behind = (f, f + 1) if side > 0 else (f - 1, f)
            if cor.axis == "x":
                blk, wall = _Rect(lo, p, hi, p + length), _Rect(behind[0], p, behind[1], p + length)
            else:
                blk, wall = _Rect(p, lo, p + length, hi), _Rect(p, behind[0], p + length, behind[1])
            if not (plan.grid[wall.slice()] == WALL).all():
                continue            # a door, a lounge or another corridor behind it
            if any(o is not cor and o.rect.gap(blk) < plan.cells(2.0) for o in plan.corridors):
                continue
            if any(z.gap(blk) < plan.cells(1.0) for z in plan.pinches + plan.lounges):
                continue
            ctr = np.array([(blk.c0 + blk.c1) / 2, (blk.r0 + blk.r1) / 2])
            if any(np.hypot(*(ctr - m)) < plan.cells(1.8) + length / 2 for m in mids):
                continue
            if math.hypot(ctr[1] - start_rc[0], ctr[0] - start_rc[1]) < plan.cells(2.5):
                continue
            plan.grid[blk.slice()] = WALL
            plan.clutter.append(blk)


def _start(plan: _Plan) -> Tuple[float, float, float]:
    """On the first corridor's centre line, a quarter along it (or near), facing along
    it, 2 m or more from a lounge and the pinch."""
    cor = plan.corridors[0]
    a, b = cor.along()
    for frac in (0.25, 0.35, 0.15, 0.45, 0.55, 0.65, 0.75):
        p = int(a + (b - a) * frac)
        if cor.axis == "x":
            rc = ((cor.rect.r0 + cor.rect.r1) // 2, p)
            yaw = 0.0
        else:
            rc = (p, (cor.rect.c0 + cor.rect.c1) // 2)
            yaw = math.pi / 2
        here = _Rect(rc[0], rc[1], rc[0] + 1, rc[1] + 1)
        if not any(z.gap(here) < plan.cells(2.0) for z in plan.pinches + plan.lounges):
            break
    return ((rc[1] + 0.5) * plan.res, (rc[0] + 0.5) * plan.res, yaw)


def _draw(name: str, layout: str, scale: float, floor: int, resolution: float,
          rng: np.random.Generator) -> World:
    """One drawn (axis-aligned) floor from ``rng``."""
    segs = _orient(_skeleton(layout, rng, scale), rng)
    widths = [float(rng.uniform(2.4, 3.0)) if k == 0 else float(rng.uniform(1.8, 2.8))
              for k in range(len(segs))]
    x0 = min(s[0] for s in segs) - 12.0
    y0 = min(s[1] for s in segs) - 12.0
    x1 = max(s[2] for s in segs) + 12.0
    y1 = max(s[3] for s in segs) + 12.0
    shape = (int(math.ceil((y1 - y0) / resolution)), int(math.ceil((x1 - x0) / resolution)))
    plan = _Plan(shape, resolution, rng, floor)
    _draw_corridors(plan, segs, widths, (-x0, -y0))
    _pinch(plan)
    _lounges(plan, int(round(rng.uniform(1.0, 2.0) * len(segs) * scale)))
    _stairs(plan, int(rng.integers(1, 3)))
    _rooms(plan, lab_share=float(rng.uniform(0.55, 0.7)))
    start = _start(plan)
    srow, scol = int(start[1] / resolution), int(start[0] / resolution)
    for r, kind in plan.rooms:
        if kind == "stairs":
            continue
        n = int(rng.integers(1, 4)) if kind == "office" else int(rng.integers(4, 10))
        _furnish(plan, r, n, against_share=0.7)
    for r in plan.lounges:
        _furnish(plan, r, int(rng.integers(2, 6)), against_share=0.0, walls=(False,) * 4)
    _corridor_clutter(plan, (srow, scol))
    # crop to the building, 1 m of solid around it
    free = np.argwhere(plan.grid == FREE)
    m = plan.cells(1.0)
    r0, c0 = free.min(0) - m
    r1, c1 = free.max(0) + 1 + m
    world = World(name=name, grid=np.ascontiguousarray(plan.grid[r0:r1, c0:c1]),
                  resolution=resolution, origin=(0.0, 0.0))
    shift = np.array([c0 * resolution, r0 * resolution])
    for d in plan.doors:
        d.p1, d.p2 = d.p1 - shift, d.p2 - shift
    world.doors = plan.doors
    world.start = (start[0] - shift[0], start[1] - shift[1], start[2])
    return world


def door_points(world: World, d: Door, off_m: float = 0.6) -> Tuple[np.ndarray, np.ndarray]:
    """(corridor side, room side) points ``off_m`` off the centre of door ``d``."""
    mid = (d.p1 + d.p2) / 2
    n = np.asarray(d.corridor_normal, float)
    return mid + n * off_m, mid - n * off_m


def reachable_near(world: World, reach: np.ndarray, p, radius_m: float = 0.3) -> bool:
    """True when a cell of ``reach`` lies within ``radius_m`` of map point ``p`` (a speck
    of a SLAM map may shadow the point itself)."""
    r, c = world.world_to_cell(*p)
    k = int(math.ceil(radius_m / world.resolution))
    rr, cc = np.mgrid[-k:k + 1, -k:k + 1]
    disk = (rr ** 2 + cc ** 2) <= k * k
    rr, cc = rr[disk] + r, cc[disk] + c
    h, w = reach.shape
    inside = (rr >= 0) & (rr < h) & (cc >= 0) & (cc < w)
    return bool(reach[rr[inside], cc[inside]].any())


def floor_stats(world: World, clearance: float = ROBOT_CLEARANCE_M) -> dict:
    """Reachable area [m^2], the doors not reachable from both sides (from the start, with
    ``clearance``), and the counts."""
    reach = placement.robot_reachable(world, clearance)
    bad = [d.name for d in world.doors
           if not all(reachable_near(world, reach, p) for p in door_points(world, d))]
    x0, y0, x1, y1 = world.extent
    return {"reachable_m2": float(reach.sum() * world.resolution ** 2),
            "unreachable_doors": bad, "doors": len(world.doors), "placards": len(world.placards),
            "distractors": len(world.distractors), "size_m": (round(x1 - x0, 1), round(y1 - y0, 1))}


def generate_floor(name: str = "floor", seed: int = 0, layout: Optional[str] = None,
                   scale: float = 1.0, floor: Optional[int] = None, ragged: bool = True,
                   resolution: float = 0.05, distractor_ratio: Optional[float] = None,
                   min_reachable_m2: Optional[float] = None,
                   placards: Optional[Tuple[int, int]] = None, role: Optional[str] = None,
                   max_attempts: int = 12) -> World:
    """A seeded university floor (see module doc). ``layout``: one of ``LAYOUTS`` (default:
    ``LAYOUTS[seed % 6]``); ``scale``: corridor lengths (a small floor for fast tests;
    the targets ``min_reachable_m2`` = 1500 m^2 and ``placards`` = (25, 45) scale with
    it: area and fewest placards by ``scale ** 1.25``, most by ``scale``);
    ``floor``: the room numbers' floor (default: the seed's, 1-6); ``ragged``: the
    SLAM-map-like copy (default), else the drawn plan with its signs."""
    rng = np.random.default_rng([seed, _KEY])
    layout = layout or LAYOUTS[seed % len(LAYOUTS)]
    floor = int(rng.integers(1, 7)) if floor is None else int(floor)
    dr = float(rng.uniform(0.6, 1.0)) if distractor_ratio is None else float(distractor_ratio)
    if min_reachable_m2 is None:   # rooms keep their size: a small floor has less per metre
        min_reachable_m2 = 1500.0 * scale ** 1.25
    if placards is None:
        placards = (int(25 * scale ** 1.25), int(math.ceil(45 * scale)))
    last = None
    for attempt in range(max_attempts):
        w = _draw(name, layout, scale, floor, resolution, rng)
        w.meta = {"generator": GENERATOR, "version": GENERATOR_VERSION, "seed": int(seed),
                  "layout": layout, "floor": floor, "scale": scale, "attempt": attempt}
        n_rooms = sum(d.room is not None for d in w.doors)
        if not placards[0] <= n_rooms <= placards[1]:
            last = f"{n_rooms} room doors"
            continue
        if ragged:
            from placard_discovery.world.ragged import ragged_copy
            w = ragged_copy(w, seed=seed, distractor_ratio=dr)
        else:
            place_door_signs(w)
            placement.top_up_distractors(w, dr, np.random.default_rng([seed, _KEY, 1]))
        st = floor_stats(w)
        last = (f"{st['reachable_m2']:.0f} m^2 reachable, {st['placards']} placards, "
                f"unreachable doors {st['unreachable_doors']}")
        if (st["reachable_m2"] >= min_reachable_m2 and not st["unreachable_doors"]
                and placards[0] <= st["placards"] <= placards[1]):
            w.role = role
            return w
    raise ValueError(f"no floor for seed {seed} in {max_attempts} attempts (last: {last})")
