"""``placard-discovery evaluate``: trials of several strategies, summary and report."""

from __future__ import annotations

import os

from placard_discovery.cli import UsageError


def register_group(p) -> None:
    p.add_argument("--world", default="gdc_3ne", help="world name or file (default: gdc_3ne)")
    p.add_argument("--strategies", default="ife,wd", help="comma-separated of ife, wd, fe (default: ife,wd)")
    p.add_argument("--trials", type=int, default=3, help="trials per strategy, seeds 0..N-1 (default: 3)")
    p.add_argument("--jobs", type=int, default=2, help="parallel worker processes (default: 2)")
    p.add_argument("--out", required=True, metavar="DIR", help="output folder")
    p.add_argument("--detector", choices=("yolo", "oracle"), default="yolo",
                   help="passive detector (oracle: ground-truth boxes; default: yolo)")
    p.add_argument("--time-limit", type=float, default=None, metavar="S", help="simulated seconds per trial")
    p.add_argument("--wd-scan", choices=("always", "detected"), default=None,
                   help="WD: active scan at every reached wall waypoint (always, the paper's; "
                        "default) or only where the passive detector fires (detected)")
    p.add_argument("--rerun", action="store_true", help="run trials again even if DIR has their metrics")
    add_backend_arguments(p)
    p.add_argument("--no-progress", action="store_true")
    p.set_defaults(func=_evaluate)


def add_backend_arguments(p) -> None:
    p.add_argument("--backend", choices=("process", "ray"), default="process",
                   help="process: local worker processes (default); ray: one Ray task per trial")
    p.add_argument("--address", default=None, metavar="A",
                   help="--backend ray: a running Ray cluster (auto, ray://HOST:10001); default: "
                        "a local Ray of --jobs CPUs")


def trial_strategies(args) -> list:
    """The strategies of ``--strategies`` (comma-separated), with ``--trials`` and ``--jobs``
    checked; a UsageError names what is wrong (evaluate and test-table)."""
    from placard_discovery.discovery.runner import STRATEGIES

    strategies = [s.strip() for s in args.strategies.split(",") if s.strip()]
    bad = [s for s in strategies if s not in STRATEGIES]
    if bad or not strategies:
        raise UsageError(f"--strategies: unknown {bad}; choose from {sorted(STRATEGIES)}")
    if args.trials < 1 or args.jobs < 1:
        raise UsageError("--trials and --jobs must be at least 1")
    return strategies


def _evaluate(args) -> int:
    from placard_discovery.discovery.runner import RunConfig
    from placard_discovery.evaluation.trials import TrialFolderError, main_table, run_evaluation
    from placard_discovery.world.io import WorldError, load_world

    strategies = trial_strategies(args)
    try:
        load_world(args.world)
    except WorldError as e:
        raise UsageError(str(e)) from None
    os.makedirs(args.out, exist_ok=True)
    base = RunConfig(world=args.world, detector=args.detector, time_limit_s=args.time_limit)
    if args.wd_scan is not None:
        base.wd.wd_scan = args.wd_scan
    if args.address and args.backend != "ray":
        raise UsageError("--address needs --backend ray")
    try:
        summary = run_evaluation(base, strategies, args.trials, args.jobs, args.out,
                                 progress=not args.no_progress, rerun=args.rerun,
                                 backend=args.backend, address=args.address)
    except TrialFolderError as e:
        raise UsageError(str(e)) from None
    print(main_table(summary))
    print(f"report: {os.path.join(args.out, 'report.md')}")
    return 0
