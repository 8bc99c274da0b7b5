"""Textures of the wall signs: placards with their room number, and distractors.

Text is rendered with the DejaVu TrueType fonts (Debian's fonts-dejavu-core, present
with matplotlib) through Pillow; every texture is an RGB uint8 array whose rows run top
to bottom as a viewer sees the sign.
"""

from __future__ import annotations

import functools
from pathlib import Path
from typing import Tuple

import numpy as np

from placard_discovery.world.model import Distractor, PlacardStyle

FONT_DIRS = ("/usr/share/fonts/truetype/dejavu", "/usr/share/fonts/dejavu")
FONT_FILES = {
    "sans": "DejaVuSans.ttf",
    "sans_bold": "DejaVuSans-Bold.ttf",
    "sans_condensed": "DejaVuSansCondensed.ttf",
    "sans_condensed_bold": "DejaVuSansCondensed-Bold.ttf",
    "serif": "DejaVuSerif.ttf",
    "serif_bold": "DejaVuSerif-Bold.ttf",
    "mono_bold": "DejaVuSansMono-Bold.ttf",
}
PX_PER_M = 2000.0  # texture resolution of placards: 2 px per mm


@functools.lru_cache(maxsize=64)
def _font(name: str, size_px: int):
    from PIL import ImageFont
    fname = FONT_FILES.get(name, FONT_FILES["sans_bold"])
    for d in FONT_DIRS:
        p = Path(d) / fname
        if p.is_file():
            return ImageFont.truetype(str(p), size_px)
    try:
        return ImageFont.load_default(size=size_px)
    except TypeError:  # old Pillow
        return ImageFont.load_default()


def _fit_text(draw, text: str, font_name: str, box_w: int, box_h: int):
    """The largest font (binary search on size) whose rendering of ``text`` fits the box."""
    lo, hi = 4, max(5, box_h * 2)
    best = _font(font_name, lo)
    while lo <= hi:
        mid = (lo + hi) // 2
        f = _font(font_name, mid)
        l, t, r, b = draw.textbbox((0, 0), text, font=f)
        if r - l <= box_w and b - t <= box_h:
            best, lo = f, mid + 1
        else:
            hi = mid - 1
    return best


def _draw_centered(draw, text, font, cx, cy, fill):
    l, t, r, b = draw.textbbox((0, 0), text, font=font)
    draw.text((cx - (l + r) / 2, cy - (t + b) / 2), text, font=font, fill=fill)


def placard_texture(text: str, style: PlacardStyle, width_m: float = 0.151,
                    height_m: float = 0.051) -> np.ndarray:
    """RGB uint8 (H, W) image of a placard: background, border, the room number filling
    most of the face."""
    from PIL import Image, ImageDraw
    W, H = int(round(width_m * PX_PER_M)), int(round(height_m * PX_PER_M))
    img = Image.new("RGB", (W, H), tuple(style.background))
    d = ImageDraw.Draw(img)
    b = int(round(style.border_mm * PX_PER_M / 1000.0))
    if b > 0:
        d.rectangle([0, 0, W - 1, H - 1], outline=tuple(style.border), width=b)
    margin = b + int(0.12 * H)
    f = _fit_text(d, text, style.font, W - 2 * margin - int(0.06 * W), int(0.62 * H))
    _draw_centered(d, text, f, W / 2, H / 2, tuple(style.text_color))
    return np.asarray(img, np.uint8)


def distractor_texture(sign: Distractor, rng: np.random.Generator) -> np.ndarray:
    """RGB uint8 image of a distractor sign of its kind (content drawn from ``rng``)."""
    from PIL import Image, ImageDraw
    ppm = 600.0 if max(sign.width, sign.height) > 0.5 else 1200.0
    W, H = max(16, int(round(sign.width * ppm))), max(16, int(round(sign.height * ppm)))
    kind = sign.kind
    text = sign.text or kind.upper()
    if kind == "exit_sign":
        bg, fg = ((20, 140, 60), (245, 245, 245)) if rng.random() < 0.5 else ((250, 250, 250), (200, 20, 20))
        img = Image.new("RGB", (W, H), bg)
        d = ImageDraw.Draw(img)
        f = _fit_text(d, text, "sans_bold", int(W * 0.8), int(H * 0.6))
        _draw_centered(d, text, f, W / 2, H / 2, fg)
        d.polygon([(int(W * 0.04), H // 2), (int(W * 0.1), int(H * 0.3)), (int(W * 0.1), int(H * 0.7))], fill=fg)
    elif kind == "fire_extinguisher_sign":
        img = Image.new("RGB", (W, H), (200, 25, 25))
        d = ImageDraw.Draw(img)
        # a stylised extinguisher: body, head, hose
        d.rounded_rectangle([int(W * 0.38), int(H * 0.2), int(W * 0.62), int(H * 0.7)], radius=W // 12,
                            fill=(250, 250, 250))
        d.rectangle([int(W * 0.44), int(H * 0.12), int(W * 0.56), int(H * 0.2)], fill=(250, 250, 250))
        d.line([(int(W * 0.56), int(H * 0.15)), (int(W * 0.75), int(H * 0.3))], fill=(250, 250, 250),
               width=max(2, W // 30))
        f = _fit_text(d, text, "sans_bold", int(W * 0.9), int(H * 0.15))
        _draw_centered(d, text, f, W / 2, H * 0.85, (250, 250, 250))
    elif kind == "number_sign":
        bg = tuple(int(x) for x in rng.integers(0, 256, 3)) if rng.random() < 0.5 else (30, 60, 140)
        lum = 0.3 * bg[0] + 0.6 * bg[1] + 0.1 * bg[2]
        fg = (20, 20, 20) if lum > 140 else (245, 245, 245)
        img = Image.new("RGB", (W, H), bg)
        d = ImageDraw.Draw(img)
        f = _fit_text(d, text, "sans_bold", int(W * 0.85), int(H * 0.65))
        _draw_centered(d, text, f, W / 2, H / 2, fg)
    elif kind == "whiteboard":
        img = Image.new("RGB", (W, H), (238, 240, 242))
        d = ImageDraw.Draw(img)
        d.rectangle([0, 0, W - 1, H - 1], outline=(160, 160, 165), width=max(3, W // 60))
        ink = [(30, 30, 160), (20, 20, 20), (160, 20, 20), (20, 120, 40)]
        for k in range(int(rng.integers(3, 7))):
            col = ink[int(rng.integers(len(ink)))]
            y = int(H * (0.12 + 0.13 * k))
            if rng.random() < 0.5:
                f = _font("sans", max(8, H // 11))
                d.text((int(W * rng.uniform(0.05, 0.3)), y), text if k == 0 else
                       f"{int(rng.integers(1, 999))} {['x', 'y', 'z', 'n', 'k'][int(rng.integers(5))]}"
                       f" = {rng.uniform(0, 9):.1f}", font=f, fill=col)
            else:
                pts = [(int(W * (0.05 + 0.9 * i / 12)), y + int(rng.integers(-H // 30, H // 30 + 1)))
                       for i in range(13)]
                d.line(pts, fill=col, width=max(2, H // 120))
    elif kind == "notice_board":
        img = Image.new("RGB", (W, H), (176, 128, 80))
        d = ImageDraw.Draw(img)
        d.rectangle([0, 0, W - 1, H - 1], outline=(90, 60, 35), width=max(4, W // 40))
        for k in range(int(rng.integers(4, 9))):
            pw, ph = int(W * rng.uniform(0.15, 0.3)), int(H * rng.uniform(0.2, 0.4))
            x0, y0 = int(rng.integers(W // 20, W - pw - W // 20)), int(rng.integers(H // 20, H - ph - H // 20))
            paper = [(250, 250, 245), (250, 240, 150), (200, 230, 250), (250, 210, 210)][int(rng.integers(4))]
            d.rectangle([x0, y0, x0 + pw, y0 + ph], fill=paper)
            line = text if k == 0 else [f"ROOM {int(rng.integers(100, 700))}", f"{int(rng.integers(1, 9))}.{int(rng.integers(100, 600))}",
                                        "MEETING", "FOR SALE", f"CALL x{int(rng.integers(1000, 9999))}"][int(rng.integers(5))]
            f = _fit_text(d, line, "sans_bold", int(pw * 0.9), int(ph * 0.3))
            _draw_centered(d, line, f, x0 + pw / 2, y0 + ph * 0.3, (20, 20, 20))
            for j in range(3):
                yy = int(y0 + ph * (0.55 + 0.13 * j))
                d.line([(x0 + pw // 10, yy), (x0 + pw - pw // 10, yy)], fill=(120, 120, 120), width=2)
    else:  # poster
        c1 = tuple(int(x) for x in rng.integers(0, 256, 3))
        c2 = tuple(int(x) for x in rng.integers(0, 256, 3))
        img = Image.new("RGB", (W, H), c1)
        d = ImageDraw.Draw(img)
        for k in range(int(rng.integers(2, 6))):
            x0, y0 = int(rng.integers(0, W)), int(rng.integers(int(H * 0.3), H))
            r = int(rng.integers(W // 10, W // 3))
            d.ellipse([x0 - r, y0 - r, x0 + r, y0 + r], fill=tuple(int(x) for x in rng.integers(0, 256, 3)))
        d.rectangle([0, 0, W, int(H * 0.28)], fill=c2)
        lum = 0.3 * c2[0] + 0.6 * c2[1] + 0.1 * c2[2]
        f = _fit_text(d, text, "sans_bold", int(W * 0.9), int(H * 0.12))
        _draw_centered(d, text, f, W / 2, H * 0.14, (15, 15, 15) if lum > 140 else (245, 245, 245))
    return np.asarray(img, np.uint8)


def checker(size: int, c1: Tuple[int, int, int], c2: Tuple[int, int, int], n: int = 8,
            jitter: float = 0.0, rng: np.random.Generator = None) -> np.ndarray:
    """RGB uint8 (size, size) tiles of two colours (floor texture), with optional per-pixel
    jitter for a carpet-like look."""
    y, x = np.mgrid[0:size, 0:size]
    t = ((x * n // size + y * n // size) % 2).astype(bool)
    img = np.where(t[..., None], np.array(c1, np.float32), np.array(c2, np.float32))
    if jitter > 0 and rng is not None:
        img += rng.normal(0.0, jitter, img.shape).astype(np.float32)
    return np.clip(img, 0, 255).astype(np.uint8)
