"""``placard-discovery sim ...``: render frames from the MuJoCo simulator."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from placard_discovery.cli import UsageError


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "render", help="render one RGB-D frame: rgb.png, depth.npy, mask.png, labels.json",
        description="Render the robot camera's frame at a pose and write rgb.png (rgb8), "
                    "depth.npy (float32 metres, NaN invalid), depth.png (a picture of it), "
                    "mask.png (uint16 instance ids) and labels.json (instance classes, the "
                    "visible placards and distractors with text and image corners, K, "
                    "T_map_camera).")
    p.add_argument("--world", required=True, help="world name (worlds/NAME.yaml) or path")
    p.add_argument("--pose", type=float, nargs=3, metavar=("X", "Y", "YAW"),
                   help="robot pose in map [m, m, rad] (default: the world's start)")
    p.add_argument("--out", required=True, metavar="DIR")
    p.add_argument("--seed", type=int, default=0, help="appearance and noise seed (default: 0)")
    p.add_argument("--width", type=int, default=640)
    p.add_argument("--height", type=int, default=480)
    p.add_argument("--no-noise", action="store_true", help="noise-free RGB and depth")
    p.set_defaults(func=_render)

    b = subparsers.add_parser(
        "bag", help="a simulated run as a robot's rosbag (camera, depth, odom, tf)",
        description="Run a trial in-process and write what a TurtleBot-class robot's drivers "
                    "publish (robot.launch's default topics: camera/rgb/image_raw, "
                    "camera/depth_registered/image, their camera_info, odom, tf, tf_static) "
                    "to a rosbag; `rosbag play --clock` of it drives robot.launch.")
    b.add_argument("--world", default="office_small", help="world name or file (default: office_small)")
    b.add_argument("--strategy", choices=("ife", "wd", "fe"), default="ife", help="what drives the robot")
    b.add_argument("--seed", type=int, default=0, help="the world's look and the start (default: 0)")
    b.add_argument("--seconds", type=float, default=35.0, help="simulated seconds recorded (default: 35)")
    b.add_argument("--camera", choices=("ideal", "realistic"), default="ideal", help="the simulated camera")
    b.add_argument("--out", required=True, metavar="F.bag")
    b.set_defaults(func=_bag)


def depth_picture(depth: np.ndarray, max_m: float = 4.5) -> np.ndarray:
    """BGR picture of a depth image: near bright/warm, far dark/cool, NaN black."""
    import cv2
    d = np.nan_to_num(depth, nan=0.0)
    v = np.clip(255.0 * (1.0 - d / max_m), 0, 255).astype(np.uint8)
    img = cv2.applyColorMap(v, cv2.COLORMAP_INFERNO)
    img[~np.isfinite(depth)] = 0
    return img


def _render(args) -> int:
    import cv2
    from placard_discovery.sim.simulator import CameraConfig, Simulator
    from placard_discovery.world.io import WorldError, load_world
    try:
        world = load_world(args.world)
    except WorldError as e:
        raise UsageError(str(e)) from None
    if not (16 <= args.width <= 4096 and 16 <= args.height <= 4096):
        raise UsageError("--width/--height must be in 16..4096")
    cam = CameraConfig(width=args.width, height=args.height)  # 45 deg vertical field of view
    sim = Simulator(world, seed=args.seed, camera=cam)
    try:
        pose = tuple(args.pose) if args.pose else world.start
        if not all(math.isfinite(v) for v in pose):
            raise UsageError("--pose: must be finite numbers")
        if not world.is_free(pose[0], pose[1]):
            raise UsageError(f"--pose: ({pose[0]:.2f}, {pose[1]:.2f}) is not in free space")
        sim.set_pose(*pose, check=False)
        frame = sim.render(mask=True, noise=not args.no_noise)
        visible = sim.visible_signs(frame)
    finally:
        sim.close()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    cv2.imwrite(str(out / "rgb.png"), frame.rgb[..., ::-1])
    np.save(out / "depth.npy", frame.depth)
    cv2.imwrite(str(out / "depth.png"), depth_picture(frame.depth))
    cv2.imwrite(str(out / "mask.png"), frame.mask.astype(np.uint16))
    doc = {"world": world.name, "seed": args.seed, "pose": list(pose), "stamp": frame.stamp,
           "width": frame.width, "height": frame.height, "K": frame.K.tolist(),
           "T_map_camera": frame.T_map_camera.tolist(), "frame_id": "camera_rgb_optical_frame",
           "instances": {str(k): v for k, v in frame.labels.items()},
           "visible": visible}
    with open(out / "labels.json", "w", encoding="utf-8") as f:
        json.dump(doc, f, indent=1)
    n_p = sum(v["class"] == "placard" for v in visible)
    print(f"{out}: rgb.png depth.npy depth.png mask.png labels.json "
          f"({n_p} placards, {len(visible) - n_p} distractors visible)")
    return 0


def _bag(args) -> int:
    from placard_discovery.discovery.run_config import RunConfig
    from placard_discovery.ros.bag_record import record_trial
    from placard_discovery.world.io import WorldError
    if not args.seconds > 0:
        raise UsageError("--seconds must be > 0")
    cfg = RunConfig(world=args.world, strategy=args.strategy, seed=args.seed, time_limit_s=args.seconds,
                    camera=args.camera, progress=False)
    try:
        m = record_trial(cfg, args.out)
    except WorldError as e:
        raise UsageError(str(e)) from None
    print(f"sim bag: {args.out}: {m['frames']} frames, {m['runtime_s']} s simulated, "
          f"{m['n_registered']} placards registered by the recorded run")
    return 0
