"""Rendering speed of the simulator: RGB + depth frames from poses along the corridors."""

from __future__ import annotations

import math
import time

import numpy as np

DESCRIPTION = "simulator render time: RGB + depth at 640x480 and 320x240, mask pass, realistic camera"


def add_arguments(parser) -> None:
    parser.add_argument("--world", default="gdc_3ne", help="world name or path (default: gdc_3ne)")
    parser.add_argument("--frames", type=int, default=100, help="poses to render (default: 100)")
    parser.add_argument("--warmup", type=int, default=5, help="untimed frames first (default: 5)")


def corridor_poses(world, n: int, rng: np.random.Generator, min_clearance_m: float = 0.6):
    """n robot poses in the start's free component with >= min_clearance_m to walls,
    heading along the longer free direction (down the corridor)."""
    from placard_discovery.world.placement import clearance_m, reachable_mask
    clear = clearance_m(world.grid, world.resolution)
    reach = reachable_mask(world.grid, world.world_to_cell(*world.start[:2]))
    cells = np.argwhere(reach & (clear >= min_clearance_m))
    idx = rng.choice(len(cells), size=min(n, len(cells)), replace=False)
    poses = []
    for r, c in cells[idx]:
        x, y = world.cell_to_world(int(r), int(c))
        # free run lengths along +-x and +-y: look down the longer one
        runs = []
        for yaw in (0.0, math.pi / 2, math.pi, -math.pi / 2):
            k = 0
            while k < 200 and world.is_free(x + math.cos(yaw) * k * 0.1, y + math.sin(yaw) * k * 0.1):
                k += 1
            runs.append(k)
        yaw = (0.0, math.pi / 2, math.pi, -math.pi / 2)[int(np.argmax(runs))]
        poses.append((x, y, yaw + rng.uniform(-0.3, 0.3)))
    return poses


def _median_ms(fn, poses, warmup):
    for p in poses[:warmup]:
        fn(p)
    ts = []
    for p in poses:
        t0 = time.perf_counter()
        fn(p)
        ts.append(time.perf_counter() - t0)
    return 1000.0 * float(np.median(ts)), 1000.0 * float(np.percentile(ts, 90))


def run(args) -> dict:
    from tqdm import tqdm
    from placard_discovery.sim import Simulator
    from placard_discovery.world import load_world
    world = load_world(args.world)
    rng = np.random.default_rng(args.seed)
    poses = corridor_poses(world, args.frames, rng)
    t0 = time.perf_counter()
    sim = Simulator(world, seed=args.seed)
    build_s = time.perf_counter() - t0
    try:
        bar = tqdm(total=4, desc="render bench", unit="pass", leave=False)
        full, full90 = _median_ms(lambda p: sim.render(pose=p), poses, args.warmup)
        bar.update()
        small, _ = _median_ms(lambda p: sim.render(pose=p, width=320, height=240), poses, args.warmup)
        bar.update()
        raw, _ = _median_ms(lambda p: sim._render_pass(sim.T_map_camera(p), 640, 480, False),
                            poses, args.warmup)
        bar.update()
        mask, _ = _median_ms(lambda p: sim.render_mask(sim.T_map_camera(p), 640, 480), poses,
                             args.warmup)
        bar.update()
        bar.close()
        n_tri = int(sim.model.mesh_facenum.sum())
    finally:
        sim.close()
    # the realistic camera (sim.camera_model) on the same poses, standing and turning at
    # 0.8 rad/s (motion blur's sub-frames), the runner's rectification included
    from placard_discovery.perception.rectify import Rectifier
    from placard_discovery.sim.camera_model import CameraModel
    rect = Rectifier()
    real = {}
    with Simulator(world, seed=args.seed, camera_model=CameraModel()) as rsim:
        def frame(p, omega):
            rsim.set_pose(*p, check=False)
            rsim.omega = omega
            f = rsim.render()
            return rect.rectify(f.rgb, f.K, f.D) if f.D is not None else f.rgb
        for name, omega in (("still", 0.0), ("turning", 0.8)):
            real[name] = _median_ms(lambda p: frame(p, omega), poses, args.warmup)[0]
    return {"world": world.name, "n_frames": len(poses),
            "ms_640x480_median": round(full, 2), "ms_320x240_median": round(small, 2),
            "mask_ms_median": round(mask, 2), "ms_640x480_p90": round(full90, 2),
            "gl_pass_ms_640x480_median": round(raw, 2), "wall_mesh_triangles": n_tri,
            "model_build_s": round(build_s, 2),
            "realistic_ms_640x480_median": {k: round(v, 2) for k, v in real.items()},
            "realistic_over_ideal": {k: round(v / full, 2) for k, v in real.items()}}
