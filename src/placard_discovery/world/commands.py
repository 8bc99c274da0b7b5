"""``placard-discovery world ...``: import, generate, check and draw worlds."""

from __future__ import annotations

from pathlib import Path

from placard_discovery.cli import UsageError

ROLE_HELP = ("what the world is for: development (judge changes), training (learned models) or "
             "test (once per release; see worlds/README.md); default: unassigned")


def register(subparsers) -> None:
    from placard_discovery.world.model import ROLES
    p = subparsers.add_parser("import", help="build a world from a map_server map and a doors.yaml")
    p.add_argument("--map", required=True, metavar="M.yaml", help="map_server map YAML")
    p.add_argument("--doors", required=True, metavar="D.yaml", help="door list (utexas_gdc format)")
    p.add_argument("--out", required=True, metavar="worlds/NAME.yaml", help="world file to write")
    p.add_argument("--name", help="world name (default: the --out file's stem)")
    p.add_argument("--keep-doors", action="store_true",
                   help="keep door openings as mapped (default: clear them)")
    p.add_argument("--license", metavar="FILE", help="licence notice to embed (text file)")
    p.add_argument("--seed", type=int, default=0, help="seed for the distractors (default: 0)")
    p.add_argument("--role", choices=ROLES, help=ROLE_HELP)
    p.set_defaults(func=_import)

    p = subparsers.add_parser("generate", help="generate a seeded procedural office world, or "
                                               "with --floor-plan a whole university floor")
    p.add_argument("--out", required=True, metavar="worlds/NAME.yaml")
    p.add_argument("--name")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--role", choices=ROLES,
                   help=ROLE_HELP + "; with --floor-plan, a reserved seed's role (9001-9999 test, "
                                    "5001-5999 development) unless given, and no other")
    p.add_argument("--floor-plan", action="store_true",
                   help="a whole floor (world.floorplan): 2-4 corridors, rooms, labs, lounges, "
                        "clutter; SLAM-map-like (ragged) unless --drawn")
    p.add_argument("--layout", help="with --floor-plan: L, T, H, U, ring or comb "
                                    "(default: the seed's, LAYOUTS[seed %% 6])")
    p.add_argument("--scale", type=float, default=1.0,
                   help="with --floor-plan: corridor lengths, and the targets of 1500 m^2 "
                        "reachable and 25-45 placards, times this (default: 1)")
    p.add_argument("--drawn", action="store_true",
                   help="with --floor-plan: the drawn, axis-aligned plan, not its SLAM-like copy")
    p.add_argument("--width", type=float, default=20.0, help="building width along x [m] (default: 20)")
    p.add_argument("--height", type=float, default=15.0, help="building depth along y [m] (default: 15)")
    p.add_argument("--corridor", type=float, default=2.0, help="corridor width [m] (default: 2)")
    p.add_argument("--floor", type=int,
                   help="floor number of the room texts (default: 2; --floor-plan: the seed's)")
    p.add_argument("--ragged", action="store_true",
                   help="a SLAM-map-like copy: rotated 1-12 deg against the grid, ragged walls "
                        "(world.ragged; the detector's training data uses these)")
    p.set_defaults(func=_generate)

    p = subparsers.add_parser("check", help="load and validate a world; print a summary "
                                            "(its role, and the area the robot can reach)")
    p.add_argument("world", help="world name (worlds/NAME.yaml) or path")
    p.set_defaults(func=_check)

    p = subparsers.add_parser("show", help="draw a world: walls, doors, placards, distractors")
    p.add_argument("world", help="world name or path")
    p.add_argument("--out", required=True, metavar="map.png")
    p.add_argument("--scale", type=float, default=2.0, help="pixels per grid cell (default: 2)")
    p.add_argument("--crop", type=float, nargs=4, metavar=("X0", "Y0", "X1", "Y1"),
                   help="map region to draw [m]")
    p.set_defaults(func=_show)


def _load(name):
    from placard_discovery.world.io import WorldError, load_world
    try:
        return load_world(name)
    except WorldError as e:
        raise UsageError(str(e)) from None


def _import(args) -> int:
    from placard_discovery.world.io import WorldError, save_world
    from placard_discovery.world.map_import import import_map
    lic = ""
    if args.license:
        try:
            lic = Path(args.license).read_text(encoding="utf-8")
        except OSError as e:
            raise UsageError(f"--license: {e}") from None
    out = Path(args.out)
    try:
        world = import_map(args.map, args.doors, args.name or out.stem, keep_doors=args.keep_doors,
                           seed=args.seed, license_text=lic)
    except WorldError as e:
        raise UsageError(str(e)) from None
    world.role = args.role
    save_world(world, out)
    print(f"{out}: {len(world.doors)} doors, {len(world.placards)} placards, "
          f"{len(world.distractors)} distractors, grid {world.grid.shape[1]}x{world.grid.shape[0]}")
    return 0


def _generate(args) -> int:
    from placard_discovery.world.io import save_world
    out = Path(args.out)
    if args.floor_plan:
        return _generate_floor(args, out)
    from placard_discovery.world.procedural import generate_office
    try:
        world = generate_office(args.name or out.stem, seed=args.seed, width_m=args.width,
                                height_m=args.height, corridor_m=args.corridor,
                                floor=2 if args.floor is None else args.floor)
    except ValueError as e:
        raise UsageError(str(e)) from None
    if args.ragged:
        from placard_discovery.world.ragged import ragged_copy
        world = ragged_copy(world, seed=args.seed)
    world.role = args.role
    save_world(world, out)
    print(f"{out}: {len(world.placards)} placards, {len(world.distractors)} distractors")
    return 0


def _generate_floor(args, out: Path) -> int:
    from placard_discovery.world import floorplan
    from placard_discovery.world.io import save_world
    reserved = floorplan.reserved_role(args.seed)
    role = args.role or reserved
    if reserved is not None and role != reserved:
        raise UsageError(f"--seed {args.seed} is reserved for {reserved} floors, not --role {role}")
    if role == "test" and reserved != "test":
        raise UsageError(f"a test floor takes a reserved test seed "
                         f"({floorplan.TEST_FLOOR_SEEDS.start}-{floorplan.TEST_FLOOR_SEEDS.stop - 1}), "
                         f"not {args.seed}")
    if args.layout is not None and args.layout not in floorplan.LAYOUTS:
        raise UsageError(f"--layout must be one of {', '.join(floorplan.LAYOUTS)}, got {args.layout!r}")
    if args.scale <= 0:
        raise UsageError(f"--scale must be > 0, got {args.scale}")
    try:
        world = floorplan.generate_floor(args.name or out.stem, seed=args.seed, layout=args.layout,
                                         scale=args.scale, floor=args.floor,
                                         ragged=not args.drawn, role=role)
    except ValueError as e:
        raise UsageError(str(e)) from None
    st = floorplan.floor_stats(world)
    save_world(world, out)
    print(f"{out}: {world.meta['layout']} floor {world.meta['floor']}, role {role or 'unassigned'}, "
          f"{st['size_m'][0]} x {st['size_m'][1]} m, {st['reachable_m2']:.0f} m^2 reachable, "
          f"{st['doors']} doors, {st['placards']} placards, {st['distractors']} distractors")
    return 0


def _check(args) -> int:
    from placard_discovery.world.placement import ROBOT_CLEARANCE_M, robot_reachable
    w = _load(args.world)
    x0, y0, x1, y1 = w.extent
    reach = float(robot_reachable(w).sum()) * w.resolution ** 2
    print(f"{w.name}: role {w.role or 'unassigned'}, {w.grid.shape[1]}x{w.grid.shape[0]} cells "
          f"of {w.resolution} m ({x1 - x0:.1f} x {y1 - y0:.1f} m), wall height {w.wall_height} m, "
          f"{reach:.0f} m^2 reachable ({ROBOT_CLEARANCE_M} m clearance), "
          f"{len(w.doors)} doors, {len(w.placards)} placards, {len(w.distractors)} distractors, "
          f"start {tuple(round(v, 2) for v in w.start)}")
    return 0


def _show(args) -> int:
    import cv2
    from placard_discovery.world.draw import draw_world
    w = _load(args.world)
    img = draw_world(w, scale=args.scale, crop=tuple(args.crop) if args.crop else None)
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    if not cv2.imwrite(args.out, img):
        raise UsageError(f"--out: cannot write {args.out}")
    print(args.out)
    return 0
