"""``placard-discovery run``: one discovery trial in the simulator."""

from __future__ import annotations

import sys

from placard_discovery.cli import UsageError
from placard_discovery.localization import LOCALIZATIONS
from placard_discovery.sim.wheel_odometry import ODOMETRIES


def register_group(p) -> None:
    p.add_argument("--world", default="gdc_3ne", help="world name (worlds/NAME.yaml) or file (default: gdc_3ne)")
    p.add_argument("--strategy", choices=("ife", "wd", "fe"), default="ife",
                   help="ife: Interruptable Frontier Exploration; wd: Wall-Scanning Discovery; "
                        "fe: frontier exploration only (default: ife)")
    p.add_argument("--seed", type=int, default=0, help="seed of the world's look, noise and start (default: 0)")
    p.add_argument("--out", required=True, metavar="DIR", help="folder for metrics.json, semantic_map.yaml, ...")
    p.add_argument("--resume", action="store_true",
                   help="reload DIR/semantic_map.yaml and keep every placard registered before")
    p.add_argument("--time-limit", type=float, default=None, metavar="S",
                   help="simulated seconds at most (default: 4 h; 16 h for wd)")
    p.add_argument("--detector", choices=("yolo", "oracle"), default="yolo",
                   help="yolo: the trained detector (default); oracle: ground-truth boxes, to "
                        "measure exploration and scanning without detection errors")
    p.add_argument("--detector-threshold", type=float, default=None, metavar="T",
                   help="detector score threshold (default: the model's operating threshold)")
    p.add_argument("--detector-weights", default=None, metavar="F",
                   help="detector checkpoint (default: models/detector.pt)")
    p.add_argument("--verifier-weights", default="default", metavar="F",
                   help="the detector's second-look verifier (default: models/verifier.pt; "
                        "'none': the detector's net alone)")
    p.add_argument("--confirm-frames", type=int, default=None, metavar="N",
                   help="IFE: frames that must see a placard before it interrupts (default: 1)")
    p.add_argument("--wd-scan", choices=("always", "detected"), default=None,
                   help="WD: at each reached wall waypoint, always the active scan (the paper's "
                        "Algorithm 1; default) or only where the passive detector fires there")
    p.add_argument("--replan-on-cleared-goal", action="store_true",
                   help="give up a frontier goal once its frontier was seen on the way, as "
                        "explore_lite re-plans (default: every goal driven to its end, the paper's)")
    p.add_argument("--camera", choices=("ideal", "realistic"), default="ideal",
                   help="the simulated camera: the renderer's pinhole frame (default) or a "
                        "Kinect-class one with motion blur, auto-exposure, noise, lens distortion "
                        "(rectified before perception), JPEG and Kinect depth, drawn per seed")
    p.add_argument("--localization", choices=LOCALIZATIONS, default="ground_truth",
                   help="where the robot's pose comes from: ground_truth (the simulator's, as "
                        "fake_localization; default), odometry (the wheel odometry alone, "
                        "map -> odom fixed at the start: it drifts) or slam (the depth camera's "
                        "keyframe pose graph; docs/localization.md)")
    p.add_argument("--odometry", choices=ODOMETRIES, default="realistic",
                   help="the simulated wheel odometry: realistic (scale errors, heading random "
                        "walk, slips, drawn per seed; default) or ideal (the true motion)")
    p.add_argument("--map-rebuild", choices=("on", "off"), default="off",
                   help="with --localization slam: rebuild the map (and move the placards) when "
                        "the pose graph moves the keyframes it was built on (default off: it "
                        "did not help yet; docs/localization.md)")
    p.add_argument("--floor", default=None, metavar="F",
                   help="the floor the robot is on (the room numbers' part before the period, "
                        "e.g. 4): a reading of another floor's room votes, at half weight, for "
                        "this floor's (default: no prior)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(func=_run)


def _run(args) -> int:
    from placard_discovery.discovery.runner import RunConfig, Trial
    from placard_discovery.discovery.semantic_map import SemanticMapError
    from placard_discovery.world.io import WorldError

    cfg = RunConfig(world=args.world, strategy=args.strategy, seed=args.seed, out_dir=args.out,
                    resume=args.resume, time_limit_s=args.time_limit, detector=args.detector,
                    detector_threshold=args.detector_threshold, detector_weights=args.detector_weights,
                    verifier_weights=args.verifier_weights, camera=args.camera, floor=args.floor,
                    localization=args.localization, odometry=args.odometry,
                    map_rebuild=args.map_rebuild == "on", replan_on_cleared_goal=args.replan_on_cleared_goal, progress=not args.no_progress)
    if args.confirm_frames is not None:
        cfg.ife.confirm_frames = args.confirm_frames
    if args.wd_scan is not None:
        cfg.wd.wd_scan = args.wd_scan
    try:
        trial = Trial(cfg)
    except (WorldError, SemanticMapError) as e:
        raise UsageError(str(e)) from None
    m = trial.run()
    keys = ("world", "strategy", "seed", "runtime_s", "n_gt", "tp", "fp", "fn", "tpr", "read_err",
            "loc_err_m", "n_interrupts", "collisions", "coverage_passive", "coverage_active",
            "explored_fraction", "ate_rmse_m", "rtf")
    width = max(len(k) for k in keys)
    for k in keys:
        print(f"{k:<{width}}  {m.get(k, '–')}")
    print(f"results in {args.out}/ (metrics.json, semantic_map.yaml, trajectory.csv, map.png, report.md)",
          file=sys.stderr)
    return 0
