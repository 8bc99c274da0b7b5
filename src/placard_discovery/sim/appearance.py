"""Randomized appearance by seed: materials, lighting, placard style, camera noise.

One seed gives one look of a building (every placard of a building shares one style,
as real ones do); the same seed always gives the same look.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import List, Tuple

import numpy as np

from placard_discovery.world.model import FONTS, PlacardStyle

RGB = Tuple[int, int, int]

WALL_COLOURS: List[RGB] = [(232, 228, 218), (220, 220, 215), (236, 230, 205), (205, 215, 222),
                           (226, 214, 196), (200, 205, 190), (240, 238, 235)]
FLOOR_COLOURS: List[Tuple[RGB, RGB]] = [((120, 120, 125), (112, 112, 117)),   # grey carpet
                                        ((150, 120, 90), (141, 113, 85)),     # wood
                                        ((190, 188, 180), (178, 176, 168)),   # tiles
                                        ((90, 95, 110), (84, 88, 103)),       # blue carpet
                                        ((160, 150, 135), (146, 137, 123))]   # terrazzo
DOOR_COLOURS: List[RGB] = [(120, 80, 45), (150, 110, 70), (90, 90, 95), (180, 180, 175),
                           (60, 70, 90)]
PLACARD_STYLES: List[Tuple[RGB, RGB, RGB]] = [  # background, text, border
    ((35, 35, 38), (245, 245, 245), (160, 160, 160)),
    ((245, 245, 240), (20, 20, 20), (60, 60, 60)),
    ((25, 55, 120), (250, 250, 250), (200, 200, 200)),
    ((120, 30, 30), (250, 245, 230), (210, 190, 150)),
    ((200, 190, 160), (30, 30, 30), (100, 90, 70)),
    ((30, 90, 60), (245, 245, 245), (220, 220, 220)),
    ((90, 90, 95), (255, 255, 255), (40, 40, 40)),
]


@dataclass
class Appearance:
    wall: RGB = WALL_COLOURS[0]
    floor: Tuple[RGB, RGB] = FLOOR_COLOURS[0]
    ceiling: RGB = (235, 235, 235)
    door: RGB = DOOR_COLOURS[0]
    placard: PlacardStyle = field(default_factory=PlacardStyle)
    headlight_ambient: float = 0.62
    headlight_diffuse: float = 0.18
    lights: List[Tuple[Tuple[float, float, float], float]] = field(default_factory=list)  # (dir, diffuse)
    rgb_noise_std: float = 2.0     # [0-255 levels]
    depth_noise_scale: float = 1.0  # multiplies the Kinect sigma(z)


def random_appearance(seed: int) -> Appearance:
    """The appearance of seed ``seed`` (seed 0 is a plain, well-lit office)."""
    rng = np.random.default_rng([seed, 0xA99])
    bg, fg, border = PLACARD_STYLES[int(rng.integers(len(PLACARD_STYLES)))]
    style = PlacardStyle(background=bg, text_color=fg, border=border,
                         border_mm=float(rng.choice([0.0, 1.0, 2.0, 3.0])),
                         font=FONTS[int(rng.integers(len(FONTS)))])
    lights = []
    for _ in range(2):
        az = rng.uniform(0, 2 * np.pi)
        # steep, weak directional lights: walls of different orientation differ a little
        # (SLAM walls' many small side faces would stripe strongly otherwise)
        el = rng.uniform(np.radians(60), np.radians(85))
        d = (float(np.cos(el) * np.cos(az)), float(np.cos(el) * np.sin(az)), float(-np.sin(el)))
        lights.append((d, float(rng.uniform(0.12, 0.22))))
    return Appearance(
        wall=WALL_COLOURS[int(rng.integers(len(WALL_COLOURS)))],
        floor=FLOOR_COLOURS[int(rng.integers(len(FLOOR_COLOURS)))],
        ceiling=tuple(int(x) for x in rng.integers(225, 246, 3)),
        door=DOOR_COLOURS[int(rng.integers(len(DOOR_COLOURS)))],
        placard=style,
        headlight_ambient=float(rng.uniform(0.58, 0.68)),
        headlight_diffuse=float(rng.uniform(0.15, 0.22)),
        lights=lights,
        rgb_noise_std=float(rng.uniform(1.0, 3.0)),
        depth_noise_scale=float(rng.uniform(0.9, 1.1)),
    )
