"""A CRNN-class reader of rectified placards, to compare with Tesseract (:mod:`.ocr`).

PP-OCRv4's text-line recogniser (a convolutional encoder and a CTC head, PaddleOCR's
successor to CRNN) through RapidOCR (``rapidocr_onnxruntime``, Apache-2.0), whose wheel
ships the ONNX weights: it runs offline on the CPU with onnxruntime, nothing is
downloaded. Only the recogniser runs (no text detection, no angle classifier): the
input is the same rectified crop Tesseract reads (:func:`.ocr.rectify`, colour, not
binarized), the output goes through the same normalization and pattern
(:func:`.ocr.normalize`), and the confidence is the recogniser's mean character
probability, halved off the pattern as :class:`.ocr.PlacardReader` does. So the two
readers differ in the recogniser alone.
"""

from __future__ import annotations

import os
import re
import tempfile
from typing import Optional, Tuple

import cv2
import numpy as np

from placard_discovery.perception.ocr import OcrParams, Reading, normalize, rectify


class CrnnReader:
    """``read(rgb, corners) -> (Reading, crop)`` and ``read_crop(crop)``, as
    :class:`~placard_discovery.perception.ocr.PlacardReader`."""

    name = "crnn"

    def __init__(self, params: Optional[OcrParams] = None, threads: int = 1):
        try:
            import rapidocr_onnxruntime
            import yaml
        except ImportError as e:   # tools/setup.sh installs it
            raise RuntimeError("the CRNN reader needs rapidocr_onnxruntime (tools/setup.sh installs it)") from e
        self.params = params or OcrParams()
        self._pattern = re.compile(self.params.pattern)
        # the package's own configuration with onnxruntime's thread counts set (RapidOCR's
        # keyword overrides do not reach the sessions in 1.4.4)
        pkg = os.path.dirname(rapidocr_onnxruntime.__file__)
        with open(os.path.join(pkg, "config.yaml")) as f:
            config = yaml.safe_load(f)
        for part in ("Global", "Det", "Cls", "Rec"):
            config[part]["intra_op_num_threads"] = int(threads)
            config[part]["inter_op_num_threads"] = 1
        with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
            yaml.safe_dump(config, f)
        try:
            self._engine = rapidocr_onnxruntime.RapidOCR(config_path=f.name)
        finally:
            os.unlink(f.name)

    def read_crop(self, crop: np.ndarray) -> Reading:
        """Read a rectified RGB crop."""
        bgr = cv2.cvtColor(np.ascontiguousarray(crop), cv2.COLOR_RGB2BGR) if crop.ndim == 3 else crop
        result, _ = self._engine(bgr, use_det=False, use_cls=False, use_rec=True)
        raw, score = (str(result[0][0]), float(result[0][1])) if result else ("", 0.0)
        text = normalize(raw, self.params.pattern)
        ok = bool(self._pattern.match(text))
        conf = score if ok else score * self.params.mismatch_factor
        return Reading(text=text, raw=raw, confidence=float(min(max(conf, 0.0), 1.0)), matches_pattern=ok)

    def read(self, rgb: np.ndarray, corners_px: np.ndarray) -> Tuple[Reading, np.ndarray]:
        """Rectify the placard with image corners (4, 2) [px] and read it: (reading, crop)."""
        crop = rectify(rgb, corners_px, self.params)
        return self.read_crop(crop), crop
