"""SLAM benchmark (issue 24), open loop: a trial drives on the true pose (the ground-truth
localization, so every localizer sees the same drive) while the SLAM and the odometry
alone each take every camera frame and odometry reading. Figures: each one's absolute
trajectory error against the truth at the camera's frames (RMSE, max, final; no
alignment: map is fixed at the start), the SLAM's CPU time per frame and its counts
(keyframes, registrations that did not hold, loop closures tried, accepted and
rejected). The baseline is the odometry, in the same run.
"""

from __future__ import annotations

import time

DESCRIPTION = "SLAM and odometry-only pose error on one drive (open loop), with SLAM's time per frame"


def add_arguments(parser) -> None:
    parser.add_argument("--world", default="gdc_3ne", help="world (default: gdc_3ne)")
    parser.add_argument("--seconds", type=float, default=600.0, help="simulated seconds (default: 600)")
    parser.add_argument("--strategy", default="ife", choices=("ife", "fe"), help="who drives (default: ife)")


def run(args) -> dict:
    from placard_discovery.discovery.runner import RunConfig, Trial
    from placard_discovery.evaluation.trial_record import trajectory_error
    from placard_discovery.localization import make_localizer

    trial = Trial(RunConfig(world=args.world, strategy=args.strategy, seed=args.seed,
                            time_limit_s=args.seconds, progress=True))
    sim = trial.sim
    slam = make_localizer("slam", T_base_camera=sim.T_base_optical())
    odom = make_localizer("odometry")
    rows = {"slam": [], "odometry": []}
    cpu = [0.0]
    render = trial._render

    def observed():
        frame = render()
        t0 = time.process_time()
        slam.update(sim.time, sim.T_odom_base(), frame)
        cpu[0] += time.process_time() - t0
        odom.update(sim.time, sim.T_odom_base())
        for name, loc in (("slam", slam), ("odometry", odom)):
            rows[name].append((sim.time,) + tuple(sim.pose) + tuple(loc.pose))
        return frame

    trial._render = trial.port.render = observed
    m = trial.run()
    n = len(rows["slam"])
    return {"world": args.world, "seed": args.seed, "seconds": args.seconds, "frames": n,
            "distance_m": round(sim.odometry.distance_m, 1), "odometry_noise": sim.odometry.noise.as_dict(),
            "slam": {**trajectory_error(rows["slam"]), "ms_per_frame": round(1e3 * cpu[0] / max(n, 1), 2),
                     **{k: (round(v, 3) if isinstance(v, float) else v) for k, v in slam.stats.items()}},
            "odometry": trajectory_error(rows["odometry"]),
            "trial": {k: m.get(k) for k in ("tp", "n_gt", "collisions", "rtf")}}
