"""SLAM benchmark (issue 24), open loop: a trial drives on the true pose (the ground-truth
localization, so every localizer sees the same drive) while each arm takes every camera
frame and odometry reading. Figures: each arm's absolute trajectory error against the
truth at the camera's frames (RMSE, max, final; no alignment: map is fixed at the start),
its CPU time per frame and its counts (keyframes, registrations that did not hold or
disagreed with the odometry, loop closures tried, accepted and rejected, the odometry's
scales as the SLAM calibrated them: beside the simulator's true ones, ``odometry_noise``).

Arms: ``odometry`` (the baseline), ``slam`` (the default :class:`SlamParams`, or as
``--param NAME=VALUE`` changes it), and ``slam_uncalibrated`` (no odometry calibration, no
registration gate, no heading from the walls: the SLAM before them). Every arm reads each depth frame at the
SLAM's pixel step, in millimetres (as a 16UC1 camera gives it). ``--frames F.npz`` keeps
the drive (those depths, each frame's stamp, odometry and true pose): the first run writes
it, a later run replays it and gets the same figures, so arms and changes compare on the
very same frames in a fraction of the time.
"""

from __future__ import annotations

import os
import time
from types import SimpleNamespace

import numpy as np

DESCRIPTION = "SLAM and odometry-only pose error on one drive (open loop), with SLAM's time per frame"
ARMS = ("odometry", "slam", "slam_uncalibrated")


def add_arguments(parser) -> None:
    parser.add_argument("--world", default="gdc_3ne", help="world (default: gdc_3ne)")
    parser.add_argument("--seconds", type=float, default=600.0, help="simulated seconds (default: 600)")
    parser.add_argument("--strategy", default="ife", choices=("ife", "fe"), help="who drives (default: ife)")
    parser.add_argument("--frames", default=None,
                        help="drive file (.npz): replayed when it exists, written by the drive when not")
    parser.add_argument("--arms", default=",".join(ARMS), help=f"comma-separated, of {', '.join(ARMS)}")
    parser.add_argument("--param", action="append", default=[], metavar="NAME=VALUE",
                        help="a SlamParams field for the slam arm (repeatable), e.g. loop_radius_m=3")


def _decimated_K(K, step):
    """The intrinsics of every ``step``-th pixel (pixel u of the decimated image is step*u)."""
    K = np.array(K, float)
    K[:2] /= step
    K[2, 2] = 1.0
    return K


def _frame(depth_mm, K):
    depth = depth_mm.astype(np.float32) * np.float32(1e-3)
    depth[depth_mm == 0] = np.nan
    return SimpleNamespace(depth=depth, K=K)


def slam_overrides(pairs):
    """``NAME=VALUE`` strings as SlamParams fields, each parsed as its default's type."""
    from placard_discovery.localization.slam import SlamParams
    d, out = SlamParams(), {}
    for pair in pairs:
        name, _, value = pair.partition("=")
        if not hasattr(d, name) or name == "pixel_step":
            raise SystemExit(f"bench slam: --param {pair}: no such SlamParams field")
        kind = type(getattr(d, name))
        try:
            if kind is bool:
                out[name] = value.lower() in ("1", "true", "yes", "on")
            elif kind is tuple:
                out[name] = tuple(float(v) for v in value.split(","))
            else:
                out[name] = kind(value)
        except ValueError:
            raise SystemExit(f"bench slam: --param {pair}: not a {kind.__name__}")
    return out


def _arm(name, T_base_camera, overrides):
    """The arm's localizer; a SLAM reads every pixel of the decimated frames."""
    from dataclasses import replace
    from placard_discovery.localization import make_localizer
    from placard_discovery.localization.slam import Slam, SlamParams
    if name == "odometry":
        return make_localizer("odometry")
    p = replace(SlamParams(), pixel_step=1)
    if name == "slam":
        p = replace(p, **overrides)
    if name == "slam_uncalibrated":
        p = replace(p, calibrate_odometry=False, registration_gate_chi2=0.0, manhattan=False)
    return Slam(T_base_camera, p)


def _drive(args, record):
    """Drive the trial on the true pose; ``record(sim, frame)`` for each frame with depth."""
    from placard_discovery.discovery.runner import RunConfig, Trial
    trial = Trial(RunConfig(world=args.world, strategy=args.strategy, seed=args.seed,
                            time_limit_s=args.seconds, progress=True))
    sim = trial.sim
    render = trial._render

    def observed():
        frame = render()
        if frame.depth is not None:
            record(sim, frame)
        return frame

    trial._render = trial.port.render = observed
    m = trial.run()
    return sim, {k: m.get(k) for k in ("tp", "n_gt", "collisions", "rtf")}


def run(args) -> dict:
    from placard_discovery.evaluation.trial_record import trajectory_error
    from placard_discovery.localization.slam import SlamParams
    arms = [a for a in args.arms.split(",") if a]
    if not arms or any(a not in ARMS for a in arms):
        raise SystemExit(f"bench slam: --arms must name some of {', '.join(ARMS)}")
    step = SlamParams().pixel_step
    overrides = slam_overrides(args.param)
    rows = {a: [] for a in arms}
    cpu = {a: 0.0 for a in arms}
    locs = {}

    def feed(stamp, true, T_odom_base, frame):
        for a, loc in locs.items():
            t0 = time.process_time()
            loc.update(stamp, T_odom_base, frame)
            cpu[a] += time.process_time() - t0
            rows[a].append((stamp,) + tuple(true) + tuple(loc.pose))

    doc = {"world": args.world, "seed": args.seed, "seconds": args.seconds, "slam_params": overrides}
    if args.frames and os.path.exists(args.frames):
        d = dict(np.load(args.frames, allow_pickle=False))
        if int(d["pixel_step"]) != step:
            raise SystemExit(f"bench slam: {args.frames} holds every {int(d['pixel_step'])}th pixel, "
                             f"the SLAM reads every {step}th")
        K = _decimated_K(d["K"], step)
        locs.update({a: _arm(a, d["T_base_camera"], overrides) for a in arms})
        for i in range(len(d["stamp"])):
            feed(float(d["stamp"][i]), d["true"][i], d["odom"][i], _frame(d["depth_mm"][i], K))
        doc.update(frames_file=args.frames, distance_m=round(float(d["distance_m"]), 1),
                   odometry_noise={k: float(v) for k, v in zip(d["noise_keys"], d["noise_values"])})
    else:
        keep = {"stamp": [], "true": [], "odom": [], "depth_mm": []}

        def record(sim, frame):
            if not locs:
                locs.update({a: _arm(a, sim.T_base_optical(), overrides) for a in arms})
                keep["K"], keep["K_step"] = frame.K, _decimated_K(frame.K, step)
            stamp, true, T_odom_base = sim.time, tuple(sim.pose), sim.T_odom_base()
            depth = frame.depth[::step, ::step]
            mm = np.where(np.isfinite(depth), np.clip(np.round(depth * 1e3), 0, 65535), 0).astype(np.uint16)
            feed(stamp, true, T_odom_base, _frame(mm, keep["K_step"]))
            if args.frames:
                keep["stamp"].append(stamp)
                keep["true"].append(true)
                keep["odom"].append(T_odom_base)
                keep["depth_mm"].append(mm)

        sim, trial = _drive(args, record)
        noise = sim.odometry.noise.as_dict()
        doc.update(distance_m=round(sim.odometry.distance_m, 1), odometry_noise=noise, trial=trial)
        if args.frames:
            np.savez_compressed(args.frames, stamp=np.array(keep["stamp"]), true=np.array(keep["true"]),
                                odom=np.array(keep["odom"]), depth_mm=np.array(keep["depth_mm"]), K=keep["K"],
                                pixel_step=step, T_base_camera=sim.T_base_optical(),
                                distance_m=sim.odometry.distance_m,
                                noise_keys=np.array(list(noise)), noise_values=np.array(list(noise.values()), float))
            doc["frames_file"] = args.frames
    doc["frames"] = len(next(iter(rows.values())))
    for a in arms:
        fig = {**trajectory_error(rows[a]), "ms_per_frame": round(1e3 * cpu[a] / max(doc["frames"], 1), 2)}
        loc = locs.get(a)
        if hasattr(loc, "stats"):
            fig.update(loc.stats)
        doc[a] = fig
    return doc
