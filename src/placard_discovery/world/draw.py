"""A picture of a world: walls, doors, placards (with their text), distractors, start."""

from __future__ import annotations

from typing import Optional, Tuple

import numpy as np

from placard_discovery.world.model import WALL, World


def draw_world(world: World, scale: float = 2.0, crop: Optional[Tuple[float, float, float, float]] = None,
               labels: bool = True) -> np.ndarray:
    """BGR uint8 image (north up). ``scale``: pixels per cell; ``crop``: map
    (x_min, y_min, x_max, y_max) to draw."""
    import cv2
    g = world.grid[::-1]  # north up
    img = np.where(g == WALL, 60, 245).astype(np.uint8)
    img = cv2.cvtColor(img, cv2.COLOR_GRAY2BGR)
    h = world.grid.shape[0]
    s = float(scale)
    img = cv2.resize(img, None, fx=s, fy=s, interpolation=cv2.INTER_NEAREST)
    res = world.resolution

    def px(x, y):
        return (int(round((x - world.origin[0]) / res * s)),
                int(round((h - (y - world.origin[1]) / res) * s)))

    font = cv2.FONT_HERSHEY_SIMPLEX
    fs = max(0.35, 0.22 * s)
    for d in world.doors:
        cv2.line(img, px(*d.p1), px(*d.p2), (200, 120, 0), max(1, int(s)))
    for p in world.placards:
        c = p.corners()
        cv2.line(img, px(*c[0][:2]), px(*c[1][:2]), (0, 0, 220), max(2, int(1.5 * s)))
        a = px(*p.centre[:2])
        b = px(*(p.centre[:2] + p.normal[:2] * 0.4))
        cv2.line(img, a, b, (0, 0, 220), 1)
        if labels:
            cv2.putText(img, p.text, (b[0] + 2, b[1] + 4), font, fs, (0, 0, 180), 1, cv2.LINE_AA)
    for dd in world.distractors:
        c = dd.corners()
        cv2.line(img, px(*c[0][:2]), px(*c[1][:2]), (0, 150, 255), max(2, int(1.5 * s)))
        if labels:
            b = px(*(dd.centre[:2] + dd.normal[:2] * 0.3))
            cv2.putText(img, dd.kind.replace("_sign", "")[:8], (b[0] + 2, b[1] + 4), font,
                        fs * 0.8, (0, 110, 200), 1, cv2.LINE_AA)
    x, y, yaw = world.start
    a = px(x, y)
    cv2.circle(img, a, max(3, int(0.25 / res * s)), (0, 160, 0), 2)
    cv2.line(img, a, px(x + 0.5 * np.cos(yaw), y + 0.5 * np.sin(yaw)), (0, 160, 0), 2)
    if crop is not None:
        x0, y0, x1, y1 = crop
        (u0, v1), (u1, v0) = px(x0, y0), px(x1, y1)
        img = img[max(v0, 0):max(v1, 0), max(u0, 0):max(u1, 0)]
    legend = [("wall", (60, 60, 60)), ("door", (200, 120, 0)), ("placard", (0, 0, 220)),
              ("distractor", (0, 150, 255)), ("start", (0, 160, 0))]
    cv2.rectangle(img, (2, 2), (110, 8 + 16 * len(legend)), (255, 255, 255), -1)
    cv2.rectangle(img, (2, 2), (110, 8 + 16 * len(legend)), (120, 120, 120), 1)
    y0 = 16
    for name, col in legend:
        cv2.rectangle(img, (6, y0 - 9), (18, y0 + 1), col, -1)
        cv2.putText(img, name, (22, y0), font, 0.45, (0, 0, 0), 1, cv2.LINE_AA)
        y0 += 16
    caption = f"{world.name}: {len(world.placards)} placards, {len(world.distractors)} distractors"
    (tw, th), _ = cv2.getTextSize(caption, font, 0.5, 1)
    cv2.rectangle(img, (2, img.shape[0] - th - 14), (tw + 10, img.shape[0] - 2), (255, 255, 255), -1)
    cv2.putText(img, caption, (6, img.shape[0] - 8), font, 0.5, (0, 0, 0), 1, cv2.LINE_AA)
    return img
