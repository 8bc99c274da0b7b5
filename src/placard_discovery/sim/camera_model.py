"""A Kinect-class camera's imperfections, applied to the simulator's ideal RGB-D frame.

The renderer gives a pinhole image with no exposure time, lens or compression. A robot's
camera is not that. :class:`CameraModel` holds the parameters (with units; the defaults are
the realistic camera, :func:`camera_model_for_seed` draws one camera per seed from the
ranges in :data:`SEED_RANGES`), :class:`RealisticCamera` applies them frame after frame
(it keeps the auto-exposure's state). In the order the light takes:

1. **Motion blur** from the robot's motion during the exposure: the frame is the mean of
   ``blur_subframes`` sub-frames at times spread over the exposure, centred on the frame's
   stamp; each is the ideal image warped by the camera's motion between the stamp and
   its time (rotation and translation, through the ideal depth: a near wall smears more
   than a far one when the robot drives; occlusions are not re-rendered). In linear light.
2. **Lens distortion** (plumb_bob: k1, k2, p1, p2, k3): the raw image is the ideal one seen
   through the lens; ``camera_info.D`` says so and the perception path rectifies
   (:mod:`placard_discovery.perception.rectify`, P = K). Raw pixels whose ray falls
   outside the rendered field take the nearest edge pixel.
3. **Auto-exposure and gain**: the exposure (then the gain, once the exposure reaches
   ``exposure_max_s``) follows the scene's mean brightness towards ``ae_target`` with
   time constant ``ae_time_constant_s``; ``unit_exposure_s`` is the exposure at which the
   camera gives the ideal render's brightness (a building's light level).
4. **Sensor noise**: shot noise (variance proportional to the signal, ``full_well_e``
   electrons at gain 1) and read noise (``read_noise_e``), both scaled by the gain, then
   8-bit sRGB.
5. **Compression**: JPEG at ``jpeg_quality`` (compressed_image_transport's default is 80;
   0: none) between the camera and the detector.

Depth (registered to the rectified colour image, as OpenNI's ``depth_registered`` is):
the simulator's sigma(z) noise, then the Kinect's disparity quantization (1/8 pixel of
disparity over a ``baseline_m`` of 7.5 cm), its projector's shadow beside near edges
(a far surface the pattern cannot reach from the projector, ``baseline_m`` to the side),
and missing readings on dark surfaces (``dark_dropout`` of the pixels whose ideal linear
luminance is below ``dark_luminance``; the visible colour stands in for the infrared
reflectance). Specular dropouts are not modelled (the renderer has no gloss).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, fields, replace
from typing import Dict, Optional, Tuple

import cv2
import numpy as np

# sRGB <-> linear: 8-bit to linear by table, linear to 8-bit through a 4096-step table
_SRGB_TO_LIN = np.array([(c / 12.92) if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4
                         for c in np.arange(256) / 255.0], np.float32)
_LIN_STEPS = 4096
_lin = np.arange(_LIN_STEPS) / (_LIN_STEPS - 1)
_LIN_TO_SRGB = np.clip(np.round(255 * np.where(_lin <= 0.0031308, 12.92 * _lin,
                                               1.055 * _lin ** (1 / 2.4) - 0.055)), 0, 255).astype(np.uint8)
LUMA = np.array([0.2126, 0.7152, 0.0722], np.float32)   # linear-light luminance (Rec. 709)
FLOW_STEP = 8           # the motion blur's flow grid [px], resized to the image
BLUR_SPACING_PX = 2.0   # sub-frames are at most this far apart in the image (fewer when slow)


@dataclass
class CameraModel:
    """The realistic camera's parameters (see the module doc); every default is a value a
    Kinect-class camera has. :meth:`ideal` turns every imperfection off."""
    blur_subframes: int = 5             # sub-frames over the exposure (1: no motion blur)
    exposure_min_s: float = 0.002       # [s]
    exposure_max_s: float = 0.033       # the longest exposure at 30 Hz [s]; then gain
    gain_max: float = 8.0               # [x]
    unit_exposure_s: float = 0.04       # exposure giving the ideal render's brightness [s]
    ae_target: float = 0.18             # mean linear luminance the auto-exposure aims for
    ae_time_constant_s: float = 0.3     # its lag [s]; 0: instant
    full_well_e: float = 6000.0         # electrons at full scale, gain 1 (shot noise)
    read_noise_e: float = 8.0           # read noise [electrons]
    distortion: Tuple[float, float, float, float, float] = (0.10, -0.15, 0.0005, -0.0005, 0.0)
                                        # plumb_bob k1, k2, p1, p2, k3
    jpeg_quality: int = 80              # 1..100; 0: no compression
    baseline_m: float = 0.075           # projector to IR camera [m]
    disparity_subpixel: int = 8         # disparity steps per pixel; 0: no quantization
    projector_shadow: bool = True       # no reading where the projector cannot reach
    projector_side: int = 1             # +1: the projector is to the camera's right (+x)
    dark_luminance: float = 0.03        # ideal linear luminance below which ...
    dark_dropout: float = 0.5           # ... this fraction of depth readings is missing

    def validate(self) -> None:
        if self.blur_subframes < 1:
            raise ValueError("blur_subframes must be >= 1")
        if not 0 < self.exposure_min_s <= self.exposure_max_s:
            raise ValueError("need 0 < exposure_min_s <= exposure_max_s")
        if not self.gain_max >= 1.0 or not self.unit_exposure_s > 0 or not 0 < self.ae_target < 1:
            raise ValueError("need gain_max >= 1, unit_exposure_s > 0 and 0 < ae_target < 1")
        if self.ae_time_constant_s < 0 or self.full_well_e <= 0 or self.read_noise_e < 0:
            raise ValueError("need ae_time_constant_s >= 0, full_well_e > 0, read_noise_e >= 0")
        if len(self.distortion) != 5 or not all(math.isfinite(d) for d in self.distortion):
            raise ValueError("distortion must be 5 finite plumb_bob coefficients")
        if not 0 <= self.jpeg_quality <= 100:
            raise ValueError("jpeg_quality must be in 0..100")
        if not 0.0 <= self.dark_dropout <= 1.0 or self.disparity_subpixel < 0:
            raise ValueError("need 0 <= dark_dropout <= 1 and disparity_subpixel >= 0")
        if self.projector_side not in (-1, 1) or not self.baseline_m >= 0:
            raise ValueError("projector_side must be -1 or 1 and baseline_m >= 0")

    @classmethod
    def ideal(cls) -> "CameraModel":
        """No blur, exposure fixed at the unit exposure, no noise, lens, compression or
        depth artefacts: the renderer's image."""
        return cls(blur_subframes=1, exposure_min_s=0.04, exposure_max_s=0.04, unit_exposure_s=0.04,
                   gain_max=1.0, ae_time_constant_s=0.0, full_well_e=float("inf"), read_noise_e=0.0,
                   distortion=(0.0,) * 5, jpeg_quality=0, disparity_subpixel=0,
                   projector_shadow=False, dark_dropout=0.0)

    @property
    def distorted(self) -> bool:
        return any(d != 0.0 for d in self.distortion)


# per-seed ranges of the realistic camera: (low, high), drawn uniformly (log-uniformly
# for the exposure scale); the buildings' light levels and the lenses of a camera family
SEED_RANGES: Dict[str, Tuple[float, float]] = {
    "unit_exposure_s": (0.015, 0.08),
    "k1": (-0.05, 0.20), "k2": (-0.30, 0.05), "p": (-0.002, 0.002),
    "jpeg_quality": (60, 95),
}


def camera_model_for_seed(seed: int, base: Optional[CameraModel] = None) -> CameraModel:
    """The realistic camera of ``seed``: ``base`` (the defaults) with the light level, lens
    and compression drawn from :data:`SEED_RANGES` (the same seed, the same camera)."""
    rng = np.random.default_rng([int(seed), 0xCA3])
    base = base or CameraModel()
    r = SEED_RANGES
    lo, hi = r["unit_exposure_s"]
    return replace(base,
                   unit_exposure_s=float(math.exp(rng.uniform(math.log(lo), math.log(hi)))),
                   distortion=(float(rng.uniform(*r["k1"])), float(rng.uniform(*r["k2"])),
                               float(rng.uniform(*r["p"])), float(rng.uniform(*r["p"])), 0.0),
                   jpeg_quality=int(rng.integers(r["jpeg_quality"][0], r["jpeg_quality"][1] + 1))
                   if base.jpeg_quality else 0)


CAMERAS = ("ideal", "realistic")


def camera_for(name: str, seed: int) -> Optional[CameraModel]:
    """The camera a run asks for by name: None for "ideal" (the renderer's frame), the
    seed's realistic camera for "realistic"."""
    if name not in CAMERAS:
        raise ValueError(f"camera must be one of {CAMERAS}, got {name!r}")
    return camera_model_for_seed(seed) if name == "realistic" else None


def describe(model: Optional[CameraModel]) -> dict:
    """The camera a run used, for its metrics: {"model": "ideal"} or the realistic one's
    fields."""
    return {"model": "ideal"} if model is None else {"model": "realistic", **asdict(model)}


def camera_model_from_dict(d: dict) -> CameraModel:
    """A CameraModel from a mapping of its fields (a YAML file's), names checked."""
    known = {f.name for f in fields(CameraModel)}
    unknown = set(d) - known
    if unknown:
        raise ValueError(f"unknown camera model field(s): {', '.join(sorted(unknown))}")
    m = CameraModel(**{k: (tuple(float(x) for x in v) if k == "distortion" else v) for k, v in d.items()})
    m.validate()
    return m


def rgb_to_linear(rgb: np.ndarray) -> np.ndarray:
    """8-bit sRGB -> linear float32 in [0, 1]."""
    rgb = np.asarray(rgb, np.uint8)
    if rgb.ndim == 0:
        return _SRGB_TO_LIN[rgb]
    return cv2.LUT(rgb, _SRGB_TO_LIN.reshape(256, 1))


def linear_to_rgb(lin: np.ndarray) -> np.ndarray:
    """Linear float -> 8-bit sRGB (through a 4096-step table)."""
    y = lin * np.float32(_LIN_STEPS - 1)
    y += np.float32(0.5)
    np.clip(y, 0, _LIN_STEPS - 1, out=y)
    return _LIN_TO_SRGB[y.astype(np.uint16)]


def distortion_maps(K: np.ndarray, D, width: int, height: int) -> Tuple[np.ndarray, np.ndarray]:
    """For each raw (distorted) pixel, the ideal pinhole image's pixel its ray comes from:
    float32 (h, w) maps for cv2.remap (the inverse of rectification's maps)."""
    u, v = np.meshgrid(np.arange(width, dtype=np.float64), np.arange(height, dtype=np.float64))
    pts = np.stack([u.ravel(), v.ravel()], 1).reshape(-1, 1, 2)
    und = cv2.undistortPointsIter(pts, K, np.asarray(D, np.float64), None, K,
                                  (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 40, 1e-6))
    und = und.reshape(height, width, 2).astype(np.float32)
    return und[..., 0].copy(), und[..., 1].copy()


def subframe_flow(depth: np.ndarray, K: np.ndarray, T_base_cam: np.ndarray, v: float, omega: float,
                  tau: float, at: Tuple[np.ndarray, np.ndarray]) -> Tuple[np.ndarray, np.ndarray]:
    """Where the points seen at the ideal image's pixels ``at`` = (u, v) arrays appear in
    the image taken ``tau`` seconds later, the robot driving at v [m/s] and turning at
    omega [rad/s] (a constant-twist arc): the flow (du, dv) [px] at those pixels, through
    the ``depth`` (nearest pixel)."""
    h, w = depth.shape
    uu, vv = at
    z = depth[np.clip(np.round(vv).astype(int), 0, h - 1), np.clip(np.round(uu).astype(int), 0, w - 1)]
    z = np.where(np.isfinite(z) & (z > 0.05), z, 100.0).astype(np.float64)
    fx, fy, cx, cy = K[0, 0], K[1, 1], K[0, 2], K[1, 2]
    X = np.stack([(uu - cx) / fx * z, (vv - cy) / fy * z, z, np.ones_like(z)], -1)
    th = omega * tau
    if abs(omega) > 1e-9:
        dx, dy = v / omega * math.sin(th), v / omega * (1 - math.cos(th))
    else:
        dx, dy = v * tau, 0.0
    T_b0_bt = np.eye(4)
    T_b0_bt[:2, :2] = [[math.cos(th), -math.sin(th)], [math.sin(th), math.cos(th)]]
    T_b0_bt[:2, 3] = (dx, dy)
    T_ct_c0 = np.linalg.inv(T_base_cam) @ np.linalg.inv(T_b0_bt) @ T_base_cam
    Xt = X @ T_ct_c0.T
    zt = np.maximum(Xt[..., 2], 1e-3)
    return ((fx * Xt[..., 0] / zt + cx - uu).astype(np.float32),
            (fy * Xt[..., 1] / zt + cy - vv).astype(np.float32))


def projector_shadow(depth: np.ndarray, fx: float, baseline_m: float, side: int = 1) -> np.ndarray:
    """Pixels the projector (``baseline_m`` to the camera's +x for side +1, -x for -1)
    cannot light, row by row: a point's projector column is u - fx b / z, and a pixel is
    shadowed when a nearer surface covers its column (a pixel beyond it on the projector's
    side has a projector column at or before its own). ``depth`` NaN or inf for no
    surface. Bool (h, w)."""
    if side < 0:
        return projector_shadow(depth[:, ::-1], fx, baseline_m, 1)[:, ::-1]
    surface = np.isfinite(depth) & (depth > 0)
    with np.errstate(divide="ignore", invalid="ignore"):
        s = np.where(surface, np.float32(fx * baseline_m) / depth, np.float32(0.0)).astype(np.float32)
    np.subtract(np.arange(depth.shape[1], dtype=np.float32)[None, :], s, out=s)
    # the least projector column of the pixels beyond each one (none beyond the last)
    beyond = np.minimum.accumulate(s[:, :0:-1], axis=1)[:, ::-1]
    out = np.zeros(depth.shape, bool)
    out[:, :-1] = surface[:, :-1] & (beyond <= s[:, :-1] - np.float32(0.5))
    return out


class RealisticCamera:
    """Applies a :class:`CameraModel` to ideal frames, one after another (the auto-exposure
    remembers); deterministic for ``seed``."""

    def __init__(self, model: CameraModel, width: int, height: int, K: np.ndarray, seed: int = 0):
        model.validate()
        self.model = model
        self.width, self.height = int(width), int(height)
        self.K = np.asarray(K, float)
        self._rng = np.random.default_rng([int(seed), 0xCA4])
        n = 3 * self.width * self.height
        self._bank = self._rng.standard_normal(3 * n, dtype=np.float32)   # 3 frames of noise
        self._maps = distortion_maps(self.K, model.distortion, self.width, self.height) \
            if model.distorted else None
        # the blur's flow is computed every FLOW_STEP raw pixels (at their ideal pixels)
        ys = np.arange(FLOW_STEP // 2, self.height, FLOW_STEP)
        xs = np.arange(FLOW_STEP // 2, self.width, FLOW_STEP)
        if self._maps is None:
            cu, cv = np.meshgrid(xs.astype(np.float64), ys.astype(np.float64))
        else:
            cu, cv = (m[np.ix_(ys, xs)].astype(np.float64) for m in self._maps)
        self._coarse = (cu, cv)
        self.exposure_s = min(max(model.unit_exposure_s, model.exposure_min_s), model.exposure_max_s)
        self.gain = 1.0
        self._dark_luma = int(np.searchsorted(_SRGB_TO_LIN, model.dark_luminance))  # 8-bit level
        self.reset()

    def reset(self) -> None:
        """Forget the auto-exposure's state (a camera switched on afresh)."""
        self._ae = None          # the auto-exposure's exposure-times-gain [s], log-smoothed
        self._stamp = None

    @property
    def D(self) -> np.ndarray:
        return np.asarray(self.model.distortion, float)

    # ------------------------------------------------------------------ colour
    def _expose(self, mean_lin: float, stamp: float) -> float:
        """Move the auto-exposure towards the scene; the exposure-times-gain now [s]."""
        m = self.model
        want = m.unit_exposure_s * m.ae_target / max(mean_lin, 1e-4)
        want = min(max(want, m.exposure_min_s), m.exposure_max_s * m.gain_max)
        if self._ae is None or m.ae_time_constant_s <= 0:
            self._ae = want
        else:
            dt = max(0.0, stamp - self._stamp)
            a = 1.0 - math.exp(-dt / m.ae_time_constant_s)
            self._ae = math.exp(math.log(self._ae) + a * (math.log(want) - math.log(self._ae)))
        self._stamp = stamp
        self.exposure_s = min(max(self._ae, m.exposure_min_s), m.exposure_max_s)
        self.gain = min(max(self._ae / self.exposure_s, 1.0), m.gain_max)
        return self.exposure_s * self.gain

    def rgb(self, rgb: np.ndarray, depth_true: np.ndarray, T_base_cam: np.ndarray,
            v: float, omega: float, stamp: float,
            exposure: Optional[Tuple[float, float]] = None) -> np.ndarray:
        """The raw colour image (uint8 rgb8) the camera gives for the ideal render ``rgb``
        (its noise-free depth ``depth_true`` for the blur's warp), the robot moving at
        (v, omega) at ``stamp`` [s]. ``exposure``: (seconds, gain) instead of the
        auto-exposure's (a bench's fixed setting)."""
        m = self.model
        lin = rgb_to_linear(rgb)
        if exposure is None:
            mean_lin = float(np.dot(cv2.mean(lin)[:3], LUMA))   # the scene at the unit exposure
            product = self._expose(mean_lin, stamp)
        else:
            self.exposure_s, self.gain = float(exposure[0]), float(exposure[1])
            product = self.exposure_s * self.gain
        scale = product / m.unit_exposure_s
        maps = self._maps
        flows = self._blur_flows(depth_true, T_base_cam, v, omega)
        if not flows:
            acc = lin if maps is None else cv2.remap(lin, maps[0], maps[1], cv2.INTER_LINEAR,
                                                     borderMode=cv2.BORDER_REPLICATE)
        else:
            acc = np.zeros_like(lin)
            if maps is None:
                u = np.arange(self.width, dtype=np.float32)[None, :]
                vv = np.arange(self.height, dtype=np.float32)[:, None]
            else:
                u, vv = maps
            size = (self.width, self.height)
            for du, dv in flows:
                # the sub-frame at tau: I_tau(p) = I(p - flow(p)) at the ideal pixel p of
                # each raw pixel (the lens)
                mx = u - cv2.resize(du, size, interpolation=cv2.INTER_LINEAR)
                my = vv - cv2.resize(dv, size, interpolation=cv2.INTER_LINEAR)
                acc += cv2.remap(lin, mx, my, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
            acc *= np.float32(1.0 / len(flows))
        out = acc * np.float32(scale)
        if math.isfinite(m.full_well_e):
            # shot noise var = x g / full_well, read noise sd = read_noise g / full_well
            var = out * np.float32(self.gain / m.full_well_e)
            var += np.float32((m.read_noise_e * self.gain / m.full_well_e) ** 2)
            off = int(self._rng.integers(0, self._bank.size - out.size + 1))
            out = cv2.add(out, cv2.multiply(cv2.sqrt(var), self._bank[off:off + out.size].reshape(out.shape)))
        raw = linear_to_rgb(out)
        if m.jpeg_quality > 0:
            ok, buf = cv2.imencode(".jpg", cv2.cvtColor(raw, cv2.COLOR_RGB2BGR),
                                   [cv2.IMWRITE_JPEG_QUALITY, int(m.jpeg_quality)])
            raw = cv2.cvtColor(cv2.imdecode(buf, cv2.IMREAD_COLOR), cv2.COLOR_BGR2RGB)
        return raw

    def _blur_flows(self, depth_true, T_base_cam, v, omega):
        """The sub-frames' coarse flows over the exposure (centred on the stamp), as many
        as keep them BLUR_SPACING_PX apart, at most blur_subframes; [] for a sharp frame."""
        m = self.model
        if m.blur_subframes < 2 or (abs(v) < 1e-6 and abs(omega) < 1e-6):
            return []
        half = 0.5 * self.exposure_s
        a = subframe_flow(depth_true, self.K, T_base_cam, v, omega, -half, self._coarse)
        b = subframe_flow(depth_true, self.K, T_base_cam, v, omega, half, self._coarse)
        extent = float(np.max(np.hypot(b[0] - a[0], b[1] - a[1])))
        n = min(m.blur_subframes, int(math.ceil(extent / BLUR_SPACING_PX)) + 1)
        if n < 2:
            return []
        taus = [self.exposure_s * ((k + 0.5) / n - 0.5) for k in range(n)]
        return [subframe_flow(depth_true, self.K, T_base_cam, v, omega, t, self._coarse) for t in taus]

    # ------------------------------------------------------------------ depth
    def depth(self, depth: np.ndarray, depth_true: np.ndarray, rgb_ideal: np.ndarray) -> np.ndarray:
        """The depth image (float32 m, NaN no reading) from the simulator's noisy ``depth``:
        quantized, with the projector's shadow and the dark surfaces' dropouts."""
        m = self.model
        out = depth
        fx = float(self.K[0, 0])
        if m.disparity_subpixel > 0 and m.baseline_m > 0:
            fb = fx * m.baseline_m * m.disparity_subpixel
            with np.errstate(divide="ignore", invalid="ignore"):
                steps = np.round(fb / out)
                out = np.where(steps > 0, fb / steps, np.nan).astype(np.float32)
        if m.projector_shadow and m.baseline_m > 0:
            out = np.where(projector_shadow(depth_true, fx, m.baseline_m, m.projector_side), np.nan, out)
        if m.dark_dropout > 0:
            # the sRGB luma of the ideal image against the threshold's sRGB value
            dark = cv2.cvtColor(np.ascontiguousarray(rgb_ideal), cv2.COLOR_RGB2GRAY) < self._dark_luma
            if dark.any():
                drop = dark & (self._rng.random(dark.shape, dtype=np.float32) < m.dark_dropout)
                out = np.where(drop, np.nan, out)
        return out.astype(np.float32, copy=False)
