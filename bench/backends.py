"""Evaluation backends (issue 23): the same trials through local worker processes (the
baseline, ``evaluate --jobs J``) and through Ray tasks (``evaluate --backend ray``, a
local Ray of J CPUs), each into its own folder. Figures: whether every trial's
metrics.json is the same under both (all but the wall-clock fields: wall_s, rtf,
timing_s, provenance's created), each backend's wall time, and Ray's overhead
per trial ((ray - process) / trials; Ray's start-up included, as a user pays it).
"""

from __future__ import annotations

import json
import os
import time

DESCRIPTION = "the same trials on local processes and on Ray: identical metrics, Ray's overhead per trial"

WALL_CLOCK = {"wall_s", "rtf", "timing_s"}


def add_arguments(parser) -> None:
    parser.add_argument("--world", default="office_small", help="(default: office_small)")
    parser.add_argument("--strategies", default="ife,fe", help="(default: ife,fe)")
    parser.add_argument("--trials", type=int, default=2, help="seeds per strategy (default: 2: 4 trials)")
    parser.add_argument("--jobs", type=int, default=2, help="workers of either backend (default: 2)")
    parser.add_argument("--time-limit", type=float, default=60.0, help="simulated seconds per trial (default: 60)")
    parser.add_argument("--out", default="/tmp/placard_discovery_bench_backends", help="work folder")


def comparable(m: dict) -> dict:
    out = {k: v for k, v in m.items() if k not in WALL_CLOCK and k != "provenance"}
    prov = m.get("provenance") or {}
    out["provenance"] = {k: v for k, v in prov.items() if k != "created"}
    return out


def run(args) -> dict:
    import shutil

    from placard_discovery.discovery.runner import RunConfig
    from placard_discovery.evaluation.trials import run_evaluation

    strategies = [s.strip() for s in args.strategies.split(",") if s.strip()]
    base = RunConfig(world=args.world, time_limit_s=args.time_limit)
    walls, metrics = {}, {}
    for backend in ("process", "ray"):
        out = os.path.join(args.out, backend)
        shutil.rmtree(out, ignore_errors=True)
        t0 = time.perf_counter()
        run_evaluation(base, strategies, args.trials, args.jobs, out, progress=False, rerun=True, backend=backend)
        walls[backend] = time.perf_counter() - t0
        metrics[backend] = {}
        for s in strategies:
            for k in range(args.trials):
                with open(os.path.join(out, s, f"seed_{k}", "metrics.json")) as f:
                    metrics[backend][f"{s}/seed_{k}"] = comparable(json.load(f))
    trials = len(metrics["process"])
    differ = sorted(k for k in metrics["process"] if metrics["process"][k] != metrics["ray"].get(k))
    return {
        "world": args.world, "trials": trials, "jobs": args.jobs, "time_limit_s": args.time_limit,
        "identical_metrics": not differ, "differing_trials": differ,
        "process_wall_s": round(walls["process"], 1), "ray_wall_s": round(walls["ray"], 1),
        "ray_overhead_s_per_trial": round((walls["ray"] - walls["process"]) / trials, 2),
    }
