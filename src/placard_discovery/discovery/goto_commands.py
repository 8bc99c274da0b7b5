"""``placard-discovery goto``: in the simulator, drive to a room's placard on a run's map."""

from __future__ import annotations

import json


def register_group(p) -> None:
    p.add_argument("--world", default="gdc_3ne", help="the world the run explored (default: gdc_3ne)")
    p.add_argument("--map", required=True, metavar="F",
                   help="the run's semantic_map.yaml (its occupancy.yaml and trajectory.csv beside it)")
    p.add_argument("--room", required=True, metavar="TEXT",
                   help='the placard\'s text, e.g. 3.414B; "3.414" lists 3.414A and 3.414B')
    p.add_argument("--occupancy", metavar="F", default=None,
                   help="the map to plan on, map_server YAML (default: occupancy.yaml beside --map)")
    p.add_argument("--start", nargs=3, type=float, metavar=("X", "Y", "YAW"), default=None,
                   help="start pose (default: where the run ended, from trajectory.csv beside --map)")
    p.add_argument("--seed", type=int, default=0, help="the world's look; the start without a trajectory")
    p.add_argument("--tolerance", type=float, default=0.2, metavar="M",
                   help="arrived: within this of the pose in front of the placard [m] (default: 0.2)")
    p.add_argument("--json", metavar="F", help="write the result to this JSON file")
    p.set_defaults(func=run)


def run(args) -> int:
    from placard_discovery.cli import UsageError
    from placard_discovery.discovery.goto_placard import lookup
    from placard_discovery.discovery.goto_runner import goto_placard, inflated, open_run_map, start_pose
    from placard_discovery.discovery.semantic_map import SemanticMapError
    from placard_discovery.mapping.map_files import MapFileError
    from placard_discovery.sim.simulator import Simulator
    from placard_discovery.world.io import WorldError, load_world

    try:
        world = load_world(args.world)
        smap, grid = open_run_map(args.map, args.occupancy)
    except (OSError, SemanticMapError, MapFileError, WorldError) as e:
        raise UsageError(str(e)) from None
    found = lookup(smap.placards, args.room)
    print(f"goto: {found.describe()}")
    if found.target is None:
        return 1
    sim = Simulator(world, seed=args.seed, start=start_pose(world, args.map, args.start, args.seed))
    try:
        result = goto_placard(sim, inflated(grid), found.target, tolerance_m=args.tolerance)
    finally:
        sim.close()
    result["lookup"] = found.how
    print("goto: %s %s after %.1f s simulated (%s), %.2f m and %.1f deg from the pose in front of it, "
          "%d collisions" % (found.target.text, "reached" if result["arrived"] else "NOT reached",
                             result.get("time_s", 0.0), result["status"], result.get("xy_err", float("nan")),
                             result.get("yaw_err_deg", float("nan")), result.get("collisions", 0)))
    if args.json:
        with open(args.json, "w", encoding="utf-8") as f:
            json.dump(result, f, indent=2)
    return 0 if result["arrived"] else 1
