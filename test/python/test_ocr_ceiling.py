"""The OCR ceiling: rendered placards, rectified with their ground-truth image corners,
read by Tesseract. Views at 0.8-2.0 m and up to 40 deg off the placard normal (target: at
least 95 % read exactly). The scanner's OCR, on estimated corners, works under this ceiling.
"""

import math

import cv2
import numpy as np
import pytest

from placard_discovery.sim import Simulator
from placard_discovery.world import load_world

pytesseract = pytest.importorskip("pytesseract")

RECT_W, RECT_H = 453, 153  # 3 px per mm of the 151 x 51 mm placard
FOCAL_PX = 579.4           # fy of the 640 x 480, 45 deg camera


def read_rectified(rgb, corners_px):
    """Warp the placard to a fronto-parallel crop, binarize, Tesseract one line."""
    dst = np.float32([[0, 0], [RECT_W - 1, 0], [RECT_W - 1, RECT_H - 1], [0, RECT_H - 1]])
    M = cv2.getPerspectiveTransform(np.float32(corners_px), dst)
    crop = cv2.warpPerspective(rgb, M, (RECT_W, RECT_H), flags=cv2.INTER_CUBIC)
    g = cv2.cvtColor(crop, cv2.COLOR_RGB2GRAY)
    my, mx = int(0.08 * RECT_H), int(0.03 * RECT_W)  # drop the border
    g = cv2.GaussianBlur(g[my:RECT_H - my, mx:RECT_W - mx], (0, 0), 1.5)
    _, b = cv2.threshold(g, 0, 255, cv2.THRESH_BINARY + cv2.THRESH_OTSU)
    if (b == 0).mean() > 0.5:  # the text is the minority: make it black on white
        b = 255 - b
    b = cv2.copyMakeBorder(b, 20, 20, 20, 20, cv2.BORDER_CONSTANT, value=255)
    cfg = "--psm 7 -c tessedit_char_whitelist=0123456789.ABCDEFGHIJKLMNOPQRSTUVWXYZ"
    return pytesseract.image_to_string(b, config=cfg).strip().replace(" ", "")


def views(sim, world, rng, n):
    """Up to n (frame, placard, corners) at random 0.8-2.0 m, |angle| <= 40 deg, fully in
    view and unoccluded, from free robot poses."""
    out, tries = [], 0
    while len(out) < n and tries < 40 * n:
        tries += 1
        p = world.placards[int(rng.integers(len(world.placards)))]
        d = rng.uniform(0.8, 2.0)
        a = math.radians(rng.uniform(-40.0, 40.0))
        right = np.cross([0.0, 0.0, 1.0], p.normal)[:2]
        direction = p.normal[:2] * math.cos(a) + right * math.sin(a)
        dz = p.centre[2] - sim.camera.z_m
        x, y = p.centre[:2] + direction * math.sqrt(d * d - dz * dz)
        if sim.in_collision(x, y):
            continue
        f = sim.render(pose=(x, y, math.atan2(p.centre[1] - y, p.centre[0] - x)))
        vis = [v for v in sim.visible_signs(f) if v["id"] == p.id]
        full_px = p.width * p.height * (FOCAL_PX / d) ** 2 * math.cos(a)
        if not vis or vis[0]["pixels"] < 0.9 * full_px:
            continue  # occluded or cut by the image border
        c = np.array(vis[0]["corners_px"])
        if c.min() < 0 or c[:, 0].max() > 639 or c[:, 1].max() > 479:
            continue
        out.append((f, p, c, d, math.degrees(a)))
    return out


def test_ocr_ceiling_at_least_95_percent():
    rng = np.random.default_rng(2024)
    results = []
    for name, seeds in (("office_small", (0, 1, 2, 3)), ("gdc_3ne", (5,))):
        world = load_world(name)
        for seed in seeds:
            with Simulator(world, seed=seed) as sim:
                for f, p, c, d, a in views(sim, world, rng, 10):
                    text = read_rectified(f.rgb, c)
                    results.append((text == p.text, p.text, text, round(d, 2), round(a), seed))
    assert len(results) >= 45
    rate = sum(r[0] for r in results) / len(results)
    misses = [r[1:] for r in results if not r[0]]
    print(f"OCR ceiling: {rate:.3f} exact of {len(results)}; misses {misses}")
    assert rate >= 0.95, misses
