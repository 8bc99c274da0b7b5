"""Rectification and text reading of a placard (paper, Sec. "Text Extraction").

The homography of the four image corners to a fixed-size fronto-parallel crop
(``cv2.warpPerspective`` from the full-resolution frame, bicubic, 3 px per mm of the
151 x 51 mm placard) removes the perspective; for Tesseract the crop is area-averaged
down to 1.5 px per mm (text about 50 px high, near Tesseract's preferred size; the
bicubic 3 px/mm crop averaged down is smoother than a direct 1.5 px/mm warp), its frame
cut off, binarized (Gaussian blur, Otsu, dark text on white) and read as a single text
line (``--psm 7``) with a character whitelist. A reading off the pattern is retried on
the next preprocessing variant (``OcrParams.variants``: the 3 px/mm crop itself), and
the first reading that matches is kept (else the most confident one).
The text is normalized (upper case, no blanks, look-alike letters mapped to digits where
the pattern wants digits) and checked against a configurable pattern (default: room
numbers such as ``3.414B`` or ``3.404``); the confidence is Tesseract's mean word
confidence, halved when the text does not match the pattern.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Optional, Tuple

import cv2
import numpy as np

DEFAULT_PATTERN = r"^\d\.\d{3}[A-Z]?$"
DEFAULT_WHITELIST = "0123456789.ABCDEFGHIJKLMNOPQRSTUVWXYZ-"


@dataclass
class OcrParams:
    """Parameters of the reader."""
    px_per_mm: float = 3.0             # rectified crop resolution [px/mm]
    width_m: float = 0.151             # placard size [m]
    height_m: float = 0.051
    border_frac: Tuple[float, float] = (0.03, 0.08)  # share of width / height cut off (the frame)
    blur_px: float = 1.5               # Gaussian sigma before Otsu [px of the 3 px/mm crop]
    pad_px: int = 20                   # white padding around the binarized crop [px of the 3 px/mm crop]
    # Tesseract input resolutions tried in turn [px/mm] (the crop is area-averaged down)
    variants: Tuple[float, ...] = (1.5, 3.0)
    whitelist: str = DEFAULT_WHITELIST
    pattern: str = DEFAULT_PATTERN     # regular expression a valid text matches
    psm: int = 7                       # Tesseract page segmentation mode: one text line
    mismatch_factor: float = 0.5       # confidence factor for a text off the pattern

    @property
    def crop_size(self) -> Tuple[int, int]:
        """(width, height) of the rectified crop [px]."""
        return (int(round(self.width_m * 1000 * self.px_per_mm)),
                int(round(self.height_m * 1000 * self.px_per_mm)))


@dataclass
class Reading:
    """Text read from one placard view."""
    text: str                # normalized text ("" when nothing was read)
    raw: str                 # Tesseract's output
    confidence: float        # [0, 1]
    matches_pattern: bool


def rectify(rgb: np.ndarray, corners_px: np.ndarray, params: OcrParams = OcrParams()) -> np.ndarray:
    """Fronto-parallel crop (crop_size) of the placard with image corners (4, 2) [px]
    (top-left, top-right, bottom-right, bottom-left)."""
    w, h = params.crop_size
    dst = np.float32([[0, 0], [w - 1, 0], [w - 1, h - 1], [0, h - 1]])
    H = cv2.getPerspectiveTransform(np.float32(corners_px).reshape(4, 2), dst)
    return cv2.warpPerspective(rgb, H, (w, h), flags=cv2.INTER_CUBIC, borderMode=cv2.BORDER_REPLICATE)


def binarize(crop: np.ndarray, params: OcrParams = OcrParams(), px_per_mm: Optional[float] = None) -> np.ndarray:
    """Dark text on white, border cut off, padded: Tesseract's preferred input, at
    ``px_per_mm`` (default: the crop's own resolution; lower ones are area-averaged)."""
    g = cv2.cvtColor(crop, cv2.COLOR_RGB2GRAY) if crop.ndim == 3 else crop
    h, w = g.shape
    mx, my = int(params.border_frac[0] * w), int(params.border_frac[1] * h)
    g = g[my:h - my, mx:w - mx]
    scale = 1.0 if px_per_mm is None else px_per_mm / params.px_per_mm
    if scale <= 0:
        raise ValueError(f"px_per_mm must be positive, got {px_per_mm}")
    if scale != 1.0:
        g = cv2.resize(g, None, fx=scale, fy=scale,
                       interpolation=cv2.INTER_AREA if scale < 1.0 else cv2.INTER_CUBIC)
    if params.blur_px > 0:
        g = cv2.GaussianBlur(g, (0, 0), params.blur_px * scale)
    _, b = cv2.threshold(g, 0, 255, cv2.THRESH_BINARY + cv2.THRESH_OTSU)
    if (b == 0).mean() > 0.5:  # the text is the minority class: make it black
        b = 255 - b
    p = max(1, int(round(params.pad_px * scale)))
    return cv2.copyMakeBorder(b, p, p, p, p, cv2.BORDER_CONSTANT, value=255)


# letters Tesseract gives for digits in digit positions of a room number
_TO_DIGIT = str.maketrans({"O": "0", "D": "0", "Q": "0", "I": "1", "L": "1", "Z": "2", "S": "5",
                           "G": "6", "T": "7"})


# digits Tesseract gives for the letter suffix of a room number (small text: B -> 8)
_TO_LETTER = {"8": "B", "4": "A", "0": "D", "6": "G", "5": "S", "2": "Z", "1": "I", "7": "T"}
_ROOM_CORE = re.compile(r"\d\.\d{3}[A-Z]?")


def normalize(raw: str, pattern: str = DEFAULT_PATTERN) -> str:
    """Upper case, blanks and stray punctuation dropped. With the default room-number
    pattern, where the pattern fixes a character's kind: look-alike letters in the digit
    part become digits (``3.4I4B`` -> ``3.414B``), a comma read for the period is fixed, a
    fourth digit after the three (impossible in a room number) becomes its look-alike
    letter (``3.4148`` -> ``3.414B``), and stray characters around the number are dropped
    (``V3.512`` -> ``3.512``)."""
    t = re.sub(r"\s+", "", raw.upper()).replace(",", ".").strip(".-_")
    if pattern != DEFAULT_PATTERN:
        return t
    if len(t) >= 5 and t[1] == ".":
        t = t[0].translate(_TO_DIGIT) + "." + t[2:5].translate(_TO_DIGIT) + t[5:]
    if re.fullmatch(r"\d\.\d{4}", t) and t[-1] in _TO_LETTER:
        t = t[:-1] + _TO_LETTER[t[-1]]
    if not re.fullmatch(pattern, t):
        m = _ROOM_CORE.search(t)
        if m:
            t = m.group(0)
    return t


class PlacardReader:
    """Tesseract reader of rectified placards (see module doc)."""

    def __init__(self, params: Optional[OcrParams] = None):
        import pytesseract  # imported here: only the scanner needs it
        self._tess = pytesseract
        self.params = params or OcrParams()
        self._pattern = re.compile(self.params.pattern)
        self._config = f"--psm {self.params.psm} -c tessedit_char_whitelist={self.params.whitelist}"

    def read_crop(self, crop: np.ndarray) -> Reading:
        """Read a rectified crop: each of ``params.variants`` in turn until a reading
        matches the pattern; else the most confident reading."""
        best = None
        for ppm in self.params.variants or (self.params.px_per_mm,):
            reading = self._read_binary(binarize(crop, self.params, ppm))
            if reading.matches_pattern:
                return reading
            if best is None or reading.confidence > best.confidence:
                best = reading
        return best

    def _read_binary(self, img: np.ndarray) -> Reading:
        data = self._tess.image_to_data(img, config=self._config, output_type=self._tess.Output.DICT)
        words, confs = [], []
        for word, conf in zip(data["text"], data["conf"]):
            word = word.strip()
            if word:
                words.append(word)
                confs.append(max(0.0, float(conf)))
        raw = "".join(words)
        text = normalize(raw, self.params.pattern)
        ok = bool(self._pattern.match(text))
        conf = (sum(confs) / len(confs) / 100.0) if confs else 0.0
        if not ok:
            conf *= self.params.mismatch_factor
        return Reading(text=text, raw=raw, confidence=float(min(max(conf, 0.0), 1.0)), matches_pattern=ok)

    def read(self, rgb: np.ndarray, corners_px: np.ndarray) -> Tuple[Reading, np.ndarray]:
        """Rectify the placard with image corners (4, 2) [px] and read it: (reading, crop)."""
        crop = rectify(rgb, corners_px, self.params)
        return self.read_crop(crop), crop
