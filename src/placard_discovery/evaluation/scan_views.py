"""Views of placards for the active-scan benchmarks (bench scan, bench robustness)."""

from __future__ import annotations

import math

import numpy as np


def active_views(sim, world, rng, n, dmin, dmax, amax_deg, max_tries=60, min_visible=0.97, max_visible=None,
                 at_image_edge=False):
    """n (frame, placard, gt corners, distance, angle) from free poses at dmin..dmax [m] and
    up to amax_deg off the placard's normal, aimed at it, fully in view and unoccluded
    (visible pixels >= min_visible of the projected quadrilateral's area). With
    ``max_visible`` the placard is partly hidden instead (a visible share in [min_visible,
    max_visible)); ``at_image_edge`` turns the camera so that the placard straddles the
    image's left or right edge (partly hidden views behind occluders are rare)."""
    import cv2
    out, tries = [], 0
    while len(out) < n and tries < max_tries * n:
        tries += 1
        p = world.placards[int(rng.integers(len(world.placards)))]
        d = rng.uniform(dmin, dmax)
        a = math.radians(rng.uniform(-amax_deg, amax_deg))
        right = np.cross([0.0, 0.0, 1.0], p.normal)[:2]
        direction = p.normal[:2] * math.cos(a) + right * math.sin(a)
        dz = p.centre[2] - sim.camera.z_m
        if d * d - dz * dz < 0.09:
            continue
        x, y = p.centre[:2] + direction * math.sqrt(d * d - dz * dz)
        if sim.in_collision(x, y):
            continue
        yaw = math.atan2(p.centre[1] - y, p.centre[0] - x) + rng.uniform(-0.2, 0.2)
        if at_image_edge:
            K = sim.camera.K()
            half_fov = math.atan(K[0, 2] / K[0, 0])
            yaw += rng.choice([-1.0, 1.0]) * (half_fov + rng.uniform(-0.5, 0.5) * p.width / d)
        f = sim.render(pose=(x, y, yaw), mask=True)
        vis = [v for v in sim.visible_signs(f) if v["id"] == p.id]
        if not vis:
            continue
        # unoccluded: the visible pixels fill the projected quadrilateral (unoccluded views
        # measure 0.98-1.04 of its area; a share estimated from d and a let 10-18 %
        # occluded placards through, e.g. with the first digit behind a door frame)
        c = np.array(vis[0]["corners_px"])
        share = vis[0]["pixels"] / max(cv2.contourArea(np.float32(c)), 1.0)
        if share < min_visible or (max_visible is not None and share >= max_visible):
            continue
        in_view = not (c[:, 0].min() < 2 or c[:, 1].min() < 2 or c[:, 0].max() > f.width - 3
                       or c[:, 1].max() > f.height - 3)
        if in_view == at_image_edge:
            continue
        out.append((f, p, c, d, math.degrees(a)))
    return out

