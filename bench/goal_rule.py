"""Which goal rule explores faster: the nearest blob centroid in a straight line (the
paper's rule) or the blob nearest by path length on the map (the option beside it).

Both explore the same world from the same start with the recorder of
placard_discovery.exploration.replay (2-D sensor 4.5 m / 58 deg ray cast in the ground
truth, a scan every --step metres, shortest paths over known free cells) until no frontier
is left; the figures are the distance driven and the scans taken.
"""

from __future__ import annotations

import time

DESCRIPTION = "nearest-centroid vs path-distance goal rule: distance driven to explore a world"


def add_arguments(parser) -> None:
    parser.add_argument("--world", default="gdc_4", help="world name or file (default: gdc_4)")
    parser.add_argument("--map", help="a map_server YAML to use instead of the world")
    parser.add_argument("--max-updates", type=int, default=20000)
    parser.add_argument("--step", type=float, default=0.25, help="scan spacing along the path [m]")


def run(args) -> dict:
    from placard_discovery.exploration.replay import load_ground_truth, record_exploration

    try:
        cells, res, origin, start, source = load_ground_truth(args.world, args.map)
    except ValueError as e:
        from placard_discovery.cli import UsageError
        raise UsageError(f"bench goal_rule: {e}") from None
    out = {"world": args.world if not args.map else str(args.map)}
    for rule in ("nearest", "path"):
        t0 = time.perf_counter()
        rec = record_exploration(cells, res, origin, start, step_m=args.step,
                                 max_updates=args.max_updates, goal_rule=rule, progress=True)
        out[f"{rule}_path_length_m"] = round(rec.path_length_m, 1)
        out[f"{rule}_updates"] = len(rec.updates)
        out[f"{rule}_goals"] = rec.goals
        out[f"{rule}_finished"] = rec.finished
        out[f"{rule}_known_cells"] = rec.known_cells()
        out[f"{rule}_wall_s"] = round(time.perf_counter() - t0, 1)
    out["path_vs_nearest_distance_ratio"] = round(
        out["path_path_length_m"] / max(out["nearest_path_length_m"], 1e-9), 3)
    out["ground_truth"] = source
    return out
