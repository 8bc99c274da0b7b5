"""Conversions for the perception nodes: sensor_msgs/Image <-> numpy (no cv_bridge),
detections -> PlacardDetectionArray."""

from __future__ import annotations

import numpy as np

_CHANNELS = {"rgb8": 3, "bgr8": 3, "rgba8": 4, "bgra8": 4, "mono8": 1}


def rgb_from_image_msg(msg) -> np.ndarray:
    """(H, W, 3) uint8 RGB view/copy of a sensor_msgs/Image in rgb8, bgr8, rgba8, bgra8 or
    mono8. Raises ValueError on another encoding or an inconsistent size."""
    enc = msg.encoding.lower()
    if enc not in _CHANNELS:
        raise ValueError(f"unsupported image encoding '{msg.encoding}' (rgb8, bgr8, rgba8, bgra8, mono8)")
    c = _CHANNELS[enc]
    h, w, step = int(msg.height), int(msg.width), int(msg.step)
    if h <= 0 or w <= 0 or step < w * c or len(msg.data) < step * h:
        raise ValueError(f"image {w}x{h} step {step}: {len(msg.data)} bytes of data is inconsistent")
    a = np.frombuffer(msg.data, np.uint8, count=step * h).reshape(h, step)[:, :w * c].reshape(h, w, c)
    if enc == "rgb8":
        return a
    if enc == "bgr8":
        return a[..., ::-1]
    if enc == "rgba8":
        return a[..., :3]
    if enc == "bgra8":
        return a[..., 2::-1]
    return np.repeat(a, 3, axis=2)


def image_msg_from_rgb(rgb: np.ndarray, header=None):
    """sensor_msgs/Image (rgb8) of an (H, W, 3) uint8 array."""
    from sensor_msgs.msg import Image
    rgb = np.ascontiguousarray(rgb, np.uint8)
    msg = Image(height=rgb.shape[0], width=rgb.shape[1], encoding="rgb8", is_bigendian=0,
                step=rgb.shape[1] * 3, data=rgb.tobytes())
    if header is not None:
        msg.header = header
    return msg


def detections_msg(detections, header):
    """PlacardDetectionArray with ``header`` (the image's stamp and frame) of core
    :class:`~placard_discovery.records.Detection` objects."""
    from placard_discovery.msg import PlacardDetection, PlacardDetectionArray
    return PlacardDetectionArray(header=header, detections=[
        PlacardDetection(x_min=d.x_min, y_min=d.y_min, x_max=d.x_max, y_max=d.y_max, score=d.score)
        for d in detections])
