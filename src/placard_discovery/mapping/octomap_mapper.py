"""OctoMap mapper helpers: parameters by octomap_server's names and depth-frame checks.

The mapper itself is C++ (``placard_discovery._core.OctoMapper``, include/placard_discovery/
octomap_mapper.hpp; Hornung et al., "OctoMap", Autonomous Robots 2013): depth frames are
ray cast into an ``octomap::OcTree`` and projected to the 2-D grid incrementally. This
module turns parameters and raw depth buffers into what it takes, and raises
:class:`DepthFrameError` for a frame that must be skipped (the node warns and goes on).
"""

from __future__ import annotations

import math
from typing import Callable, Dict, Optional, Tuple

import numpy as np

from placard_discovery import _core

# ROS parameter name -> OctoMapperParams attribute. The defaults live in the C++ struct
# (one place); octomap_server's names where it has them.
PARAM_NAMES: Dict[str, str] = {
    "resolution": "resolution",
    "sensor_model/max_range": "max_range",
    "sensor_model/min_range": "min_range",
    "sensor_model/hit_offset": "hit_offset",
    "sensor_model/hit": "hit",
    "sensor_model/miss": "miss",
    "sensor_model/min": "clamp_min",
    "sensor_model/max": "clamp_max",
    "occupancy_min_z": "occupancy_min_z",
    "occupancy_max_z": "occupancy_max_z",
    "pixel_stride": "pixel_stride",
    "no_return_clears": "no_return_clears",
    "nan_is_no_return": "nan_is_no_return",
    "sensor_model/invalid_guard_range": "invalid_guard_range",
    "sensor_model/guard_frustum_edge": "guard_frustum_edge",
    "sensor_model/guard_frustum_edge_from": "guard_frustum_edge_from",
    "discretize": "discretize",
    "reference_insert": "reference_insert",
    "band_only": "band_only",
    "bounds/min_x": "bound_min_x",
    "bounds/min_y": "bound_min_y",
    "bounds/max_x": "bound_max_x",
    "bounds/max_y": "bound_max_y",
    "grow_margin": "grow_margin",
}

# 16-bit depth encodings (millimetres, 0 = no reading) and the float one (metres)
_DEPTH_ENCODINGS = {"32FC1": np.dtype("<f4"), "16UC1": np.dtype("<u2"), "mono16": np.dtype("<u2")}


class DepthFrameError(ValueError):
    """A depth frame the mapper must skip (the message says why)."""


def mapper_params(get: Callable[[str, object], object]) -> "_core.OctoMapperParams":
    """OctoMapperParams read through ``get(name, default)`` (e.g. a ``rospy.get_param``
    wrapper that prefixes ``~``) for every name of PARAM_NAMES. Raises ValueError naming
    the parameter when a value has the wrong type or is out of range."""
    p = _core.OctoMapperParams()
    for name, attr in PARAM_NAMES.items():
        default = getattr(p, attr)
        value = get(name, default)
        try:
            if isinstance(default, bool):
                if not isinstance(value, (bool, int)):
                    raise TypeError
                value = bool(value)
            elif isinstance(default, int):
                if isinstance(value, bool) or int(value) != value:
                    raise TypeError
                value = int(value)
            else:
                value = float(value)
        except (TypeError, ValueError):
            raise ValueError(f"parameter {name}: expected {type(default).__name__}, got {value!r}")
        setattr(p, attr, value)
    p.validate()
    return p


def params_dict(p: "_core.OctoMapperParams") -> Dict[str, object]:
    """The parameters by their ROS names (for logs and benchmark JSON)."""
    return {name: getattr(p, attr) for name, attr in PARAM_NAMES.items()}


def depth_to_metres(data: bytes, width: int, height: int, step: int, encoding: str,
                    is_bigendian: bool = False) -> np.ndarray:
    """A (height, width) float32 array [m] from a sensor_msgs/Image buffer: 32FC1 metres
    as they are, 16UC1/mono16 millimetres with 0 -> NaN. Raises DepthFrameError on an
    unknown encoding or a buffer that does not hold height x step bytes."""
    dtype = _DEPTH_ENCODINGS.get(encoding)
    if dtype is None:
        raise DepthFrameError(f"unsupported depth encoding {encoding!r} (expected 32FC1 or 16UC1)")
    if width <= 0 or height <= 0:
        raise DepthFrameError(f"empty depth image ({width} x {height})")
    if is_bigendian:
        dtype = dtype.newbyteorder(">")
    if step < width * dtype.itemsize or len(data) < height * step:
        raise DepthFrameError(f"depth buffer of {len(data)} bytes, step {step}, does not hold "
                              f"{width} x {height} {encoding} pixels")
    rows = np.frombuffer(data, dtype=np.uint8, count=height * step).reshape(height, step)
    pixels = rows[:, :width * dtype.itemsize].copy().view(dtype).reshape(height, width)
    if dtype.kind == "u":
        depth = pixels.astype(np.float32) * np.float32(0.001)
        depth[pixels == 0] = np.nan
        return depth
    return pixels.astype(np.float32, copy=False)


def intrinsics(K, info_size: Tuple[int, int], image_size: Tuple[int, int]) -> np.ndarray:
    """The 3x3 K of a camera_info (9 values) for an image of image_size (width, height).
    Raises DepthFrameError when the camera_info is for another size or K is unusable."""
    if tuple(info_size) != tuple(image_size):
        raise DepthFrameError(f"depth image is {image_size[0]} x {image_size[1]} but camera_info "
                              f"says {info_size[0]} x {info_size[1]}")
    K = np.asarray(K, dtype=float).reshape(-1)
    if K.size != 9:
        raise DepthFrameError(f"camera_info K has {K.size} values, expected 9")
    K = K.reshape(3, 3)
    if not (np.isfinite(K).all() and K[0, 0] > 0 and K[1, 1] > 0):
        raise DepthFrameError("camera_info K has no positive finite focal length")
    return K


class RateGate:
    """Lets a frame through at most ``rate_hz`` times per second of its stamps (0: all)."""

    def __init__(self, rate_hz: float):
        if not (rate_hz >= 0 and math.isfinite(rate_hz)):
            raise ValueError(f"insert_rate must be >= 0, got {rate_hz}")
        self.period = 1.0 / rate_hz if rate_hz > 0 else 0.0
        self.last: Optional[float] = None

    def accept(self, stamp_s: float) -> bool:
        if self.last is not None and stamp_s < self.last:
            self.last = None  # time jumped back (bag loop, sim reset): start again
        if self.last is not None and stamp_s - self.last < self.period - 1e-9:
            return False
        self.last = stamp_s
        return True
