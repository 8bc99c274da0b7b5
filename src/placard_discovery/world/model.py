"""The world model: ground-truth walls, doors, placards, distractors and the robot start.

A :class:`World` is what the simulator renders and what the evaluation scores against.
Geometry is in the ``map`` frame (REP 103: x east, y north, z up, metres). The occupancy
grid follows ``nav_msgs/OccupancyGrid``: int8 ``(H, W)``, 100 wall / 0 free, row 0 at
the bottom (``origin_y``), cell ``(row, col)`` spanning
``[origin_x + col*res, origin_x + (col+1)*res)`` in x.

A wall-mounted sign (placard or distractor) has its own frame: x along its width (the
viewer's right when facing it), y up, z = ``normal`` (out of the wall, towards the
viewer); ``centre`` is the centre of its front face.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Dict, List, Optional, Tuple

import numpy as np

PLACARD_WIDTH_M = 0.151   # paper: the 151 x 51 mm GDC placard
PLACARD_HEIGHT_M = 0.051
PLACARD_CENTRE_HEIGHT_M = 1.5
WALL_HEIGHT_M = 2.5

WALL = 100
FREE = 0

# What a world is for (the top-level ``role`` of a world file; None: unassigned):
# development worlds judge changes, training worlds feed the learned models, test worlds
# are run once per release on frozen code (worlds/README.md).
ROLES = ("development", "training", "test")

DISTRACTOR_KINDS = ("exit_sign", "poster", "notice_board", "fire_extinguisher_sign",
                    "whiteboard", "number_sign")
# Placard fonts: sans serif, as room signs are (the ADA Standards 703.2.3 ask for
# sans-serif characters on room identification signs).
FONTS = ("sans", "sans_bold", "sans_condensed", "sans_condensed_bold")


@dataclass
class PlacardStyle:
    """How a placard looks: colours are RGB 0-255."""
    background: Tuple[int, int, int] = (40, 40, 40)
    text_color: Tuple[int, int, int] = (240, 240, 240)
    border: Tuple[int, int, int] = (150, 150, 150)
    border_mm: float = 2.0        # border width [mm]; 0 for none
    font: str = "sans_bold"

    def to_dict(self) -> dict:
        return {"background": list(self.background), "text_color": list(self.text_color),
                "border": list(self.border), "border_mm": self.border_mm, "font": self.font}


def sign_axes(normal: np.ndarray) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(right, up, normal) unit axes of a vertical wall sign facing ``normal``."""
    n = np.asarray(normal, float)
    n = n / np.linalg.norm(n)
    up = np.array([0.0, 0.0, 1.0])
    right = np.cross(up, n)
    right /= np.linalg.norm(right)
    up = np.cross(n, right)
    return right, up, n


@dataclass
class Sign:
    """A flat rectangle on a wall (base of placards and distractors)."""
    id: str
    centre: np.ndarray            # (3,) front-face centre in map [m]
    normal: np.ndarray            # (3,) unit, out of the wall
    width: float                  # [m]
    height: float                 # [m]
    text: str = ""

    def corners(self) -> np.ndarray:
        """(4, 3) corners in map [m]: top-left, top-right, bottom-right, bottom-left as seen
        by a viewer facing the sign."""
        r, u, _ = sign_axes(self.normal)
        c = np.asarray(self.centre, float)
        hw, hh = self.width / 2.0, self.height / 2.0
        return np.array([c - r * hw + u * hh, c + r * hw + u * hh,
                         c + r * hw - u * hh, c - r * hw - u * hh])

    def T_map_sign(self) -> np.ndarray:
        """4x4 pose of the sign frame (x right, y up, z normal) in map."""
        r, u, n = sign_axes(self.normal)
        T = np.eye(4)
        T[:3, 0], T[:3, 1], T[:3, 2], T[:3, 3] = r, u, n, self.centre
        return T


@dataclass
class Placard(Sign):
    """A door placard with a room number."""
    width: float = PLACARD_WIDTH_M
    height: float = PLACARD_HEIGHT_M
    door: Optional[str] = None    # name of the door it labels
    style: Optional[PlacardStyle] = None  # None: chosen from the simulator's seed


@dataclass
class Distractor(Sign):
    """A sign that is not a room placard (EXIT, poster, notice board, ...)."""
    kind: str = "poster"


@dataclass
class Door:
    """A door opening between its two jamb points (map [m], z = 0)."""
    name: str
    p1: np.ndarray                # (2,)
    p2: np.ndarray                # (2,)
    room: Optional[str] = None    # room number text ("3.414B"), None for elevators/stairs
    corridor_normal: Optional[np.ndarray] = None  # (2,) unit, pointing into the corridor side


@dataclass
class World:
    """A building: ground-truth grid, wall height, doors, signs and the robot start."""
    name: str
    grid: np.ndarray              # int8 (H, W): 100 wall, 0 free
    resolution: float             # [m / cell]
    origin: Tuple[float, float]   # map (x, y) of the lower-left corner of cell (0, 0) [m]
    wall_height: float = WALL_HEIGHT_M
    doors: List[Door] = field(default_factory=list)
    placards: List[Placard] = field(default_factory=list)
    distractors: List[Distractor] = field(default_factory=list)
    start: Tuple[float, float, float] = (0.0, 0.0, 0.0)   # x [m], y [m], yaw [rad]
    license: str = ""
    source: str = ""              # file it was loaded from
    role: Optional[str] = None    # one of ROLES; None: unassigned (a user's own file)
    meta: Dict[str, object] = field(default_factory=dict)

    # --- grid geometry
    @property
    def shape(self) -> Tuple[int, int]:
        return self.grid.shape

    @property
    def extent(self) -> Tuple[float, float, float, float]:
        """(x_min, y_min, x_max, y_max) of the grid in map [m]."""
        h, w = self.grid.shape
        x0, y0 = self.origin
        return (x0, y0, x0 + w * self.resolution, y0 + h * self.resolution)

    def world_to_cell(self, x: float, y: float) -> Tuple[int, int]:
        """(row, col) of the cell holding map point (x, y) (may be out of bounds)."""
        return (int(np.floor((y - self.origin[1]) / self.resolution)),
                int(np.floor((x - self.origin[0]) / self.resolution)))

    def cell_to_world(self, row: int, col: int) -> Tuple[float, float]:
        """Map (x, y) of the centre of cell (row, col)."""
        return (self.origin[0] + (col + 0.5) * self.resolution,
                self.origin[1] + (row + 0.5) * self.resolution)

    def is_free(self, x: float, y: float) -> bool:
        r, c = self.world_to_cell(x, y)
        h, w = self.grid.shape
        return 0 <= r < h and 0 <= c < w and self.grid[r, c] == FREE

    def wall_cells(self) -> np.ndarray:
        """(N, 2) (row, col) of the wall cells that border free space: the cells a camera
        can see (the ground truth of wall coverage)."""
        wall = self.grid == WALL
        free = ~wall
        pad = np.pad(free, 1, constant_values=False)
        near_free = (pad[:-2, 1:-1] | pad[2:, 1:-1] | pad[1:-1, :-2] | pad[1:-1, 2:])
        return np.argwhere(wall & near_free)

    def placard_by_id(self, pid: str) -> Placard:
        for p in self.placards:
            if p.id == pid:
                return p
        raise KeyError(pid)

    def signs(self) -> List[Sign]:
        """Placards then distractors."""
        return [*self.placards, *self.distractors]
