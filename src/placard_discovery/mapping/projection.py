"""The map both drivers publish: the OctoMap's 2-D projection with the bumper contacts
over it (:mod:`placard_discovery.mapping.contacts`).

:class:`ProjectedMap` is what the mapper node and the in-process runner hold: depth frames
go into the OctoMap (``_core.OctoMapper``), bumper clouds into the contact layer, and each
returns the cell box of the projection that changed, for an incremental ``map_updates``
or costmap re-inflation. :meth:`ProjectedMap.save` and :meth:`ProjectedMap.restore` keep
a checkpoint of both (the tree with its log-odds, the contact points), so that a mapper
node that dies and is respawned goes on with the map it had.
"""

from __future__ import annotations

import os
from typing import Optional, Tuple

import numpy as np

from placard_discovery import _core
from placard_discovery.mapping.contacts import ContactLayer, contact_points


class ProjectedMap:
    def __init__(self, params: Optional["_core.OctoMapperParams"] = None, mark_radius_m: float = 0.08):
        self.params = params or _core.OctoMapperParams()
        self.mark_radius_m = mark_radius_m
        self.reset()

    def reset(self) -> None:
        self.octomap = _core.OctoMapper(self.params)
        self.contacts = ContactLayer(self.mark_radius_m)

    def insert_depth(self, depth: np.ndarray, K: np.ndarray, T_map_camera: np.ndarray):
        """One depth frame into the OctoMap; the mapper's result (``changed`` box,
        ``resized``, point counts). Raises ValueError for a frame it cannot take."""
        return self.octomap.insert_depth(depth, K, T_map_camera)

    def add_contacts(self, T_map_base: np.ndarray, points_base: np.ndarray
                     ) -> Tuple[np.ndarray, Optional["_core.CellBox"]]:
        """Bumper points (N, 3) in base_link, with the base's pose then: their map points
        and the changed box of the projection (None before the first frame)."""
        p_map = contact_points(T_map_base, points_base)
        self.contacts.add(p_map, robot_xy=T_map_base[:2, 3])
        grid = self.octomap.grid()
        return p_map, (self.contacts.box(grid, p_map) if grid.width > 0 else None)

    def clear_box(self, lo, hi) -> Tuple[int, int]:
        """octomap_server's clear_bbx: the OctoMap's leaves inside the box [lo, hi] (x, y, z
        in the map frame [m]) set free, and the contact points inside its x-y extent
        forgotten. Returns (leaves changed, contacts removed); ValueError for a box with
        lo > hi or a non-finite corner."""
        lo, hi = np.asarray(lo, float).reshape(3), np.asarray(hi, float).reshape(3)
        leaves = self.octomap.clear_box(lo, hi)
        return leaves, self.contacts.remove_in_box(lo[0], lo[1], hi[0], hi[1])

    def grid(self) -> "_core.Grid2D":
        """The projection with every contact cell occupied."""
        return self.contacts.overlay(self.octomap.grid())

    # -- checkpoint -------------------------------------------------------------------------
    def save(self, prefix: str, run_id: str = "") -> None:
        """Write the checkpoint: ``prefix.ot`` (the OctoMap with its log-odds) and
        ``prefix.npz`` (the contact points and ``run_id``, which names the session it
        belongs to), each written beside and renamed into place. Raises OSError."""
        folder = os.path.dirname(os.path.abspath(prefix))
        os.makedirs(folder, exist_ok=True)
        if not self.octomap.write(prefix + ".ot.tmp"):
            raise OSError(f"cannot write {prefix}.ot.tmp")
        with open(prefix + ".npz.tmp", "wb") as f:
            np.savez(f, run_id=np.array(run_id), resolution=np.array(self.params.resolution),
                     **self.contacts.state())
        os.replace(prefix + ".ot.tmp", prefix + ".ot")
        os.replace(prefix + ".npz.tmp", prefix + ".npz")

    def restore(self, prefix: str, run_id: str = "") -> bool:
        """Load a checkpoint written by :meth:`save` with the same ``run_id`` and
        resolution; False (the map unchanged) when there is none, it belongs to another
        run, or it cannot be read."""
        try:
            with np.load(prefix + ".npz", allow_pickle=False) as z:
                if str(z["run_id"]) != run_id or float(z["resolution"]) != self.params.resolution:
                    return False
                contacts = ContactLayer(self.mark_radius_m)
                contacts.set_state({k: z[k] for k in z.files})
        except (OSError, KeyError, ValueError):
            return False
        if not self.octomap.read(prefix + ".ot"):
            return False
        self.contacts = contacts
        return True
