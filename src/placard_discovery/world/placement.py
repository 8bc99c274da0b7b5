"""Mounting signs on the walls of an occupancy grid.

Shared by the map importer and the procedural generator: find the wall surface behind a
free point, check that a sign of a given width fits flat on it, and scatter distractor
signs on free wall stretches.
"""

from __future__ import annotations

import math

from typing import List, Optional, Sequence, Tuple

import numpy as np

from placard_discovery.robot import RADIUS_M, REACHABLE_MARGIN_M
from placard_discovery.world.model import FREE, WALL, Distractor, World

ROBOT_CLEARANCE_M = round(RADIUS_M + REACHABLE_MARGIN_M, 6)   # 0.27 m: what "reachable" asks of free space

# kind -> (width [m], height [m], centre height [m], texts)
DISTRACTOR_SPECS = {
    "exit_sign": (0.30, 0.15, 2.10, ["EXIT", "EXIT", "SORTIE EXIT"]),
    "poster": (0.42, 0.59, 1.45, ["SEMINAR 4:30 PM", "ROBOTICS TALK", "HACKATHON 2014",
                                  "CAREER FAIR", "LAB 3.418 OPEN HOUSE", "AI COLLOQUIUM"]),
    "notice_board": (0.90, 0.60, 1.40, ["NOTICES", "ROOM 204 MOVED", "CALL 471-9500",
                                        "TA HOURS 2-4", "LOST KEYS 3.12"]),
    "fire_extinguisher_sign": (0.20, 0.30, 1.80, ["FIRE EXTINGUISHER", "FIRE"]),
    "whiteboard": (1.20, 0.80, 1.30, ["x = 4.5 + 2y", "DEADLINE 12/03", "TODO: 1 2 3",
                                      "P(err) = 0.04"]),
    "number_sign": (0.20, 0.10, 1.60, ["B-12", "ZONE 4", "42", "FLOOR 3", "AREA 7"]),
}


def _cell(world_origin, res, x, y) -> Tuple[int, int]:
    return int(np.floor((y - world_origin[1]) / res)), int(np.floor((x - world_origin[0]) / res))


def _occ(grid, origin, res, x, y) -> bool:
    r, c = _cell(origin, res, x, y)
    h, w = grid.shape
    return not (0 <= r < h and 0 <= c < w) or grid[r, c] == WALL


def find_wall_surface(grid: np.ndarray, origin, res: float, p_free: Sequence[float],
                      normal: Sequence[float], max_dist_m: float = 1.0,
                      step_m: float = 0.005) -> Optional[np.ndarray]:
    """The first wall surface point behind free point ``p_free`` marching along
    ``-normal`` (2-D), or None within ``max_dist_m``. Snapped to the cell edge when the
    normal is axis-aligned."""
    p = np.asarray(p_free, float)
    n = np.asarray(normal, float)
    n = n / np.linalg.norm(n)
    if _occ(grid, origin, res, *p):
        return None
    for k in range(1, int(max_dist_m / step_m) + 1):
        q = p - n * step_m * k
        if _occ(grid, origin, res, *q):
            # refine: the edge of the wall cell facing the normal
            r, c = _cell(origin, res, *q)
            s = q.copy()
            if abs(n[0]) > 0.999:
                edge = origin[0] + (c + (1 if n[0] > 0 else 0)) * res
                s[0] = edge
            elif abs(n[1]) > 0.999:
                edge = origin[1] + (r + (1 if n[1] > 0 else 0)) * res
                s[1] = edge
            else:
                s = p - n * step_m * (k - 0.5)
            return s
    return None


def fits_on_wall(grid: np.ndarray, origin, res: float, surface: np.ndarray, normal,
                 width_m: float, margin_m: float = 0.02) -> bool:
    """True when the wall runs flat under a sign of ``width_m`` centred at ``surface``:
    behind every point of its width is wall, in front of it free space."""
    n = np.asarray(normal, float)[:2]
    n = n / np.linalg.norm(n)
    t = np.array([-n[1], n[0]])
    for s in np.linspace(-width_m / 2 - margin_m, width_m / 2 + margin_m, 9):
        q = surface + t * s
        if not _occ(grid, origin, res, *(q - n * 0.015)):
            return False
        if _occ(grid, origin, res, *(q + n * 0.015)) or _occ(grid, origin, res, *(q + n * 0.3)):
            return False
    return True


def mount(grid, origin, res, p_free, normal2, width_m: float, centre_z: float,
          max_dist_m: float = 1.0, proud_m: float = 0.003) -> Optional[Tuple[np.ndarray, np.ndarray]]:
    """(centre (3,), normal (3,)) of a sign on the wall behind ``p_free``, or None. On an
    axis-aligned wall it sits 1 mm proud of the cell edge (no z-fighting); on a wall
    rotated against the grid (a staircase of cells) ``proud_m`` in front of the frontmost
    step across its width, as :func:`mount_relaxed` places it."""
    s = find_wall_surface(grid, origin, res, p_free, normal2, max_dist_m)
    if s is None or not fits_on_wall(grid, origin, res, s, normal2, width_m):
        return None
    n = np.asarray(normal2, float) / np.linalg.norm(normal2)
    if np.abs(n).max() < 0.999:
        dists = _surface_distances(grid, origin, res, p_free, n, width_m, max_dist_m)
        d_wall = float(np.dot(np.asarray(p_free, float) - s, n))
        if dists is None or not np.isfinite(dists).all() or dists.min() < d_wall - 0.06:
            return None  # a speck or a corner in front of the sign
        c = np.asarray(p_free, float) - n * (float(dists.min()) - proud_m)
        return np.array([c[0], c[1], centre_z]), np.array([n[0], n[1], 0.0])
    return (np.array([s[0] + n[0] * 0.001, s[1] + n[1] * 0.001, centre_z]),
            np.array([n[0], n[1], 0.0]))


def _surface_distances(grid, origin, res, p_free, n, width_m: float, max_dist_m: float
                       ) -> Optional[np.ndarray]:
    """Distances [m] along -n from points 5 mm apart across the sign's width (centred at
    ``p_free``) to the wall (inf where none within ``max_dist_m``); None when one of those
    points is itself in a wall (something juts out in front of the sign)."""
    t = np.array([-n[1], n[0]])
    p = np.asarray(p_free, float)
    dists = []
    for s in np.linspace(-width_m / 2, width_m / 2, max(9, int(np.ceil(width_m / 0.005)) + 1)):
        q = p + t * s
        if _occ(grid, origin, res, *q):
            return None
        srf = find_wall_surface(grid, origin, res, q, n, max_dist_m)
        dists.append(np.inf if srf is None else float(np.dot(q - srf, n)))
    return np.array(dists)


def mount_relaxed(grid, origin, res, p_free, normal2, width_m: float, centre_z: float,
                  max_dist_m: float = 1.0, min_hits: int = 7, proud_m: float = 0.003
                  ) -> Optional[Tuple[np.ndarray, np.ndarray]]:
    """Like :func:`mount` for ragged (SLAM) walls: march from points 5 mm apart across the
    sign's width; when the wall lies within 6 cm behind at both ends and at ``min_hits`` of
    9 evenly spread ones, the sign sits ``proud_m`` in front of the frontmost surface found
    (a plate's thickness). On a wall rotated against the grid the face is a staircase of
    cells; a sign on its mean line with the steps' corners poking through (as with 1 mm
    and 9 marching points) shows a line across its text."""
    n = np.asarray(normal2, float) / np.linalg.norm(normal2)
    dists = _surface_distances(grid, origin, res, p_free, n, width_m, max_dist_m)
    if dists is None:
        return None  # something juts out in front of the sign's width
    d = float(dists.min())
    near = dists - d <= 0.06  # wall within 6 cm behind the sign
    spread = near[np.round(np.linspace(0, len(near) - 1, 9)).astype(int)]
    if not (near[0] and near[-1]) or int(spread.sum()) < min_hits:
        return None  # would overhang the end of a wall
    c = np.asarray(p_free, float) - n * (d - proud_m)
    return (np.array([c[0], c[1], centre_z]), np.array([n[0], n[1], 0.0]))


def wall_spots(grid: np.ndarray, res: float) -> List[Tuple[int, int, Tuple[int, int]]]:
    """Free cells with exactly one wall 4-neighbour: (row, col, (drow, dcol) towards the
    wall). Candidate spots for signs on straight walls."""
    wall = grid == WALL
    h, w = grid.shape
    out = []
    dirs = ((1, 0), (-1, 0), (0, 1), (0, -1))
    free = grid == FREE
    pad = np.pad(wall, 1, constant_values=True)
    nb = {d: pad[1 + d[0]:h + 1 + d[0], 1 + d[1]:w + 1 + d[1]] for d in dirs}
    count = sum(nb[d].astype(np.int32) for d in dirs)
    for d in dirs:
        rows, cols = np.nonzero(free & nb[d] & (count == 1))
        out.extend((int(r), int(c), d) for r, c in zip(rows, cols))
    return out


def scatter_distractors(world: World, n: int, rng: np.random.Generator,
                        keep_away: Sequence[np.ndarray] = (), min_sep_m: float = 1.2,
                        start_index: int = 0, kinds: Optional[Sequence[str]] = None,
                        reachable: Optional[np.ndarray] = None) -> List[Distractor]:
    """Place up to ``n`` distractor signs on random straight walls of ``world`` (seeded),
    at least ``min_sep_m`` from every point of ``keep_away`` (2-D) and from each other.
    ``reachable``: optional bool (H, W) mask of the free space the robot can reach."""
    spots = wall_spots(world.grid, world.resolution)
    if reachable is not None:
        spots = [s for s in spots if reachable[s[0], s[1]]]
    if not spots:
        return []
    order = rng.permutation(len(spots))
    kinds = list(kinds or DISTRACTOR_SPECS)
    taken = [np.asarray(p, float)[:2] for p in keep_away]
    out: List[Distractor] = []
    for idx in order:
        if len(out) >= n:
            break
        r, c, d = spots[idx]
        kind = kinds[int(rng.integers(len(kinds)))]
        wd, ht, z, texts = DISTRACTOR_SPECS[kind]
        x, y = world.cell_to_world(r, c)
        if any(np.hypot(x - q[0], y - q[1]) < min_sep_m + wd / 2 for q in taken):
            continue
        n2 = np.array([-d[1], -d[0]], float)  # out of the wall: opposite the wall neighbour
        m = mount(world.grid, world.origin, world.resolution, (x, y), n2, wd,
                  min(z, world.wall_height - ht / 2 - 0.05), max_dist_m=0.2)
        if m is None:
            continue
        centre, normal = m
        text = texts[int(rng.integers(len(texts)))]
        out.append(Distractor(id=f"distractor_{start_index + len(out)}", kind=kind, text=text,
                              centre=centre, normal=normal, width=wd, height=ht))
        taken.append(centre[:2])
    return out


def top_up_distractors(world: World, distractor_ratio: float, rng: np.random.Generator) -> None:
    """Scatter distractors on the walls reachable from ``world.start`` until there are
    ``distractor_ratio`` per placard, away from the signs and door centres there are."""
    reach = reachable_mask(world.grid, world.world_to_cell(*world.start[:2]))
    want = int(np.ceil(distractor_ratio * len(world.placards))) - len(world.distractors)
    keep = [p.centre for p in world.signs()] + [(d.p1 + d.p2) / 2 for d in world.doors]
    world.distractors += scatter_distractors(world, max(want, 0), rng, keep_away=keep,
                                             start_index=len(world.distractors), reachable=reach)


def reachable_mask(grid: np.ndarray, seed_rc: Tuple[int, int]) -> np.ndarray:
    """Bool (H, W): free cells 4-connected to ``seed_rc``."""
    import cv2
    free = (grid == FREE).astype(np.uint8)
    n, labels = cv2.connectedComponents(free, connectivity=4)
    lab = labels[seed_rc]
    if lab == 0:
        return np.zeros_like(free, bool)
    return labels == lab


def robot_reachable(world: World, clearance: float = ROBOT_CLEARANCE_M,
                    start: Optional[Sequence[float]] = None) -> np.ndarray:
    """Bool (H, W): the free cells with at least ``clearance`` [m] to the nearest wall
    that are 4-connected to the start (``world.start`` unless given) through such cells:
    where the robot's centre can go (empty when the start itself lacks the clearance)."""
    ok = clearance_m(world.grid, world.resolution) >= clearance
    x, y = (world.start if start is None else start)[:2]
    r, c = world.world_to_cell(x, y)
    h, w = ok.shape
    if not (0 <= r < h and 0 <= c < w) or not ok[r, c]:
        return np.zeros_like(ok)
    return reachable_mask(np.where(ok, FREE, WALL).astype(np.int8), (r, c))


def clearance_m(grid: np.ndarray, res: float) -> np.ndarray:
    """float32 (H, W): distance of each cell centre to the nearest wall cell [m]."""
    import cv2
    free = (grid == FREE).astype(np.uint8)
    free[0, :] = free[-1, :] = 0
    free[:, 0] = free[:, -1] = 0
    return cv2.distanceTransform(free, cv2.DIST_L2, 5) * res


def best_start(world: World, near: Optional[Sequence[float]] = None,
               robot_radius_m: float = RADIUS_M) -> Tuple[float, float, float]:
    """A start pose in wide free space: the cell of most clearance (or the cell nearest
    ``near`` with clearance >= 2 radii)."""
    clear = clearance_m(world.grid, world.resolution)
    if near is not None:
        ok = np.argwhere(clear >= 2 * robot_radius_m)
        if len(ok):
            pts = np.array([world.cell_to_world(r, c) for r, c in ok])
            i = int(np.argmin(np.hypot(pts[:, 0] - near[0], pts[:, 1] - near[1])))
            return (float(pts[i, 0]), float(pts[i, 1]), 0.0)
    r, c = np.unravel_index(int(np.argmax(clear)), clear.shape)
    x, y = world.cell_to_world(int(r), int(c))
    return (float(x), float(y), 0.0)


def trial_start(world: World, seed: int, random: Optional[bool] = None) -> Tuple[float, float, float]:
    """A trial's start pose: the world's own start for seed 0 and a :func:`random_start`
    for the others (``random`` True / False forces either)."""
    if not (random if random is not None else seed != 0):
        return tuple(world.start)
    return random_start(world, seed)


def random_start(world: World, seed: int, min_clearance_m: float = 0.6) -> Tuple[float, float, float]:
    """A random start pose for a trial's seed: a cell at least ``min_clearance_m`` from
    walls, connected to the world's start through cells with 0.3 m clearance, and a random
    heading; everything follows from the seed (the runner's and the benches' starts)."""
    from placard_discovery import _core
    clear = clearance_m(world.grid, world.resolution)
    rng = np.random.default_rng([seed, 0x57A27])
    r0, c0 = world.world_to_cell(world.start[0], world.start[1])
    passable = _core.Grid2D(np.where(clear >= 0.3, 0, 100).astype(np.int8), world.resolution,
                            *world.origin)
    reach = _core.path_distance_field(passable, int(c0), int(r0), 0)
    cells = [rc for rc in np.argwhere(clear >= min_clearance_m) if math.isfinite(reach[rc[0], rc[1]])]
    if not cells:
        raise ValueError(f"{world.name}: no start cell with {min_clearance_m} m clearance")
    r, c = cells[rng.integers(len(cells))]
    x, y = world.cell_to_world(int(r), int(c))
    return (x, y, float(rng.uniform(-math.pi, math.pi)))
