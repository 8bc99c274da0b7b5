"""Worlds: the ground truth the simulator renders and the evaluation scores against.

``load_world("gdc_3ne")`` (or a path) -> :class:`World`; importers from map_server maps
(:mod:`.map_import`) and a seeded procedural office generator (:mod:`.procedural`).
"""

from placard_discovery.world.model import (PLACARD_HEIGHT_M, PLACARD_WIDTH_M, FREE, WALL,
                                           Distractor, Door, Placard, PlacardStyle, Sign,
                                           World, sign_axes)
from placard_discovery.world.io import WorldError, load_world, resolve_world_path, save_world

__all__ = ["World", "Placard", "Distractor", "Door", "Sign", "PlacardStyle", "WorldError",
           "load_world", "save_world", "resolve_world_path", "sign_axes", "FREE", "WALL",
           "PLACARD_WIDTH_M", "PLACARD_HEIGHT_M"]
