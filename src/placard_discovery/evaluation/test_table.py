"""``placard-discovery test-table``: the release's table on the worlds nothing was tuned on.

Every world of ``worlds/`` whose file says ``role: test`` (worlds/README.md) runs IFE and FE
with seeds 0..N-1 (seed 0 from the world's start, the others from random starts), all
trials of all worlds in one pool of worker processes, each in
``DIR/<world>/<strategy>/seed_<k>/`` with the files of ``placard-discovery run``; each
world gets the summary and report of ``evaluate``, and ``DIR/table.md`` / ``table.json``
the table: per world the means over seeds of the floor seen, TPR, false positives,
misreads, localisation error, runtime, rtf and the collisions of all trials, every missed
placard's fate, FE's floor seen beside IFE's, and each target met or missed.

The table is run once per release on frozen code: a tree with uncommitted changes is
refused (``--allow-dirty`` runs anyway and says so in the table). Nothing in it is for
choosing a rule, a threshold or a model: judge changes on development worlds
(``--role development`` runs the same table there).
"""

from __future__ import annotations

import json
import os
import time
from pathlib import Path
from typing import Dict, List, Sequence

import yaml

from placard_discovery.cli import UsageError

# The test worlds' targets, per world over IFE's seeds (FE: the same floor seen within 0.02).
TARGETS = {"explored_fraction": (">=", 0.95), "tpr": (">=", 0.97), "fp": ("<=", 0.1),
           "read_err": ("<=", 0.03), "loc_err_m": ("<=", 0.05), "collisions_total": ("==", 0)}
FE_FLOOR_TOLERANCE = 0.02


def worlds_with_role(role: str, folder=None) -> List[str]:
    """Names of the worlds in ``folder`` (default: the package's worlds/) whose file
    declares ``role``, sorted; read with yaml.safe_load, headers only."""
    from placard_discovery.paths import data_path
    folder = Path(folder) if folder is not None else data_path("worlds")
    names = []
    for path in sorted(folder.glob("*.yaml")):
        try:
            with open(path, encoding="utf-8") as f:
                doc = yaml.safe_load(f)
        except (OSError, yaml.YAMLError):
            continue
        if isinstance(doc, dict) and doc.get("role") == role and isinstance(doc.get("name"), str):
            names.append(doc["name"])
    return names


def register_group(p) -> None:
    from placard_discovery.evaluation.commands import add_backend_arguments
    p.add_argument("--out", required=True, metavar="DIR", help="output folder (resumable)")
    p.add_argument("--role", default="test", choices=("test", "development"),
                   help="the worlds of this role (default: test)")
    p.add_argument("--worlds", help="comma-separated world names instead of every world of --role")
    p.add_argument("--strategies", default="ife,fe", help="comma-separated (default: ife,fe)")
    p.add_argument("--trials", type=int, default=3, help="seeds 0..N-1 per strategy (default: 3)")
    p.add_argument("--jobs", type=int, default=2, help="parallel worker processes (default: 2)")
    p.add_argument("--time-limit", type=float, default=None, metavar="S",
                   help="simulated seconds per trial (default: the runner's, 4 h)")
    p.add_argument("--camera", choices=("ideal", "realistic"), default=None,
                   help="the simulated camera of every trial (default: run's)")
    add_backend_arguments(p)
    p.add_argument("--allow-dirty", action="store_true",
                   help="run from a tree with uncommitted changes (the table says so)")
    p.add_argument("--no-progress", action="store_true")
    p.set_defaults(func=_main)


def _main(args) -> int:
    from placard_discovery.evaluation.commands import trial_strategies
    from placard_discovery.evaluation.provenance import git_state
    from placard_discovery.evaluation.trials import TrialFolderError
    from placard_discovery.world.io import WorldError, load_world

    strategies = trial_strategies(args)
    worlds = ([w.strip() for w in args.worlds.split(",") if w.strip()] if args.worlds
              else worlds_with_role(args.role))
    if not worlds:
        raise UsageError(f"no world with role {args.role!r} in worlds/ (worlds/README.md)")
    for w in worlds:
        try:
            world = load_world(w)
        except WorldError as e:
            raise UsageError(str(e)) from None
        if world.role != args.role:
            raise UsageError(f"--worlds: {w} has role {world.role!r}, not {args.role!r}")
    _, dirty = git_state()
    if dirty and not args.allow_dirty:
        raise UsageError("the tree has uncommitted changes: the table is run on frozen code "
                         "(commit first, or --allow-dirty)")
    try:
        table = run_table(worlds, strategies, args.trials, args.jobs, args.out,
                          time_limit_s=args.time_limit, progress=not args.no_progress,
                          backend=args.backend, address=args.address, camera=args.camera)
    except TrialFolderError as e:
        raise UsageError(str(e)) from None
    print(format_table(table))
    print(f"table: {os.path.join(args.out, 'table.md')}")
    return 0


def run_table(worlds: Sequence[str], strategies: Sequence[str], trials: int, jobs: int, out_dir: str,
              time_limit_s=None, progress: bool = True, rerun: bool = False, backend: str = "process",
              address=None, camera=None) -> Dict:
    """Run every (world, strategy, seed) trial in one pool; write each world's summary
    and report, then table.json and table.md; return the table."""
    from tqdm import tqdm

    from placard_discovery.discovery.runner import RunConfig
    from placard_discovery.evaluation.trials import run_trials, write_summary
    from placard_discovery.world.io import load_world

    os.makedirs(out_dir, exist_ok=True)
    camera = camera or RunConfig.camera
    configs = [RunConfig(world=w, strategy=s, seed=k, time_limit_s=time_limit_s, progress=False,
                         camera=camera, out_dir=os.path.join(out_dir, w, s, f"seed_{k}"))
               for w in worlds for k in range(trials) for s in strategies]
    results: Dict[str, Dict[str, List[Dict]]] = {w: {s: [] for s in strategies} for w in worlds}
    t0 = time.perf_counter()
    it = run_trials(configs, rerun, jobs, backend, address)
    for m in tqdm(it, total=len(configs), desc="test table", unit="trial", disable=not progress):
        results[m["world"]][m["strategy"]].append(m)
    rows = []
    for w in worlds:
        world = load_world(w)
        res = results[w]
        write_summary(os.path.join(out_dir, w), world, RunConfig(world=w, time_limit_s=time_limit_s, camera=camera),
                      list(strategies), trials, res)
        rows.append(world_row(world, res))
    from placard_discovery.evaluation.provenance import model_paths, provenance
    table = {"worlds": rows, "strategies": list(strategies), "trials": trials, "camera": camera,
             "targets": {k: list(v) for k, v in TARGETS.items()},
             "wall_s": round(time.perf_counter() - t0, 1),
             "provenance": provenance(model_paths(None, "default", None))}
    with open(os.path.join(out_dir, "table.json"), "w") as f:
        json.dump(table, f, indent=2)
        f.write("\n")
    with open(os.path.join(out_dir, "table.md"), "w", encoding="utf-8") as f:
        f.write(table_markdown(table) + "\n")
    return table


def _mean(ms: List[Dict], key: str):
    vals = [m[key] for m in ms if isinstance(m.get(key), (int, float))]
    return round(sum(vals) / len(vals), 4) if vals else None


def world_row(world, results: Dict[str, List[Dict]]) -> Dict:
    """One world's row: IFE's means over seeds (collisions summed), per-seed figures,
    FE's floor seen, missed placards' fates and the targets met."""
    ife, fe = results.get("ife", []), results.get("fe", [])
    row = {"world": world.name, "role": world.role, "placards": len(world.placards),
           "reachable_m2": ife[0].get("reachable_m2") if ife else None, "seeds": [m["seed"] for m in ife]}
    for k in ("explored_fraction", "tpr", "fp", "read_err", "loc_err_m", "runtime_s", "rtf"):
        row[k] = _mean(ife, k)
    row["collisions_total"] = sum(int(m.get("collisions", 0)) for m in ife)
    row["found_per_seed"] = [m.get("tp", 0) for m in ife]
    row["collisions_per_seed"] = [m.get("collisions", 0) for m in ife]
    fates: Dict[str, int] = {}
    for m in ife:
        for k, n in (m.get("placard_fates") or {}).items():
            if k != "found":
                fates[k] = fates.get(k, 0) + n
    row["missed_fates"] = fates
    row["exploration_ended"] = [(m.get("exploration") or {}).get("reason", "") for m in ife]
    if fe:
        row["fe_explored_fraction"] = _mean(fe, "explored_fraction")
        row["fe_collisions_total"] = sum(int(m.get("collisions", 0)) for m in fe)
    met = {}
    for k, (op, target) in TARGETS.items():
        v = row.get(k)
        met[k] = v is not None and {">=": v >= target, "<=": v <= target, "==": v == target}[op]
    if fe and row["explored_fraction"] is not None and row.get("fe_explored_fraction") is not None:
        met["fe_same_floor"] = abs(row["explored_fraction"] - row["fe_explored_fraction"]) <= FE_FLOOR_TOLERANCE
    row["met"] = met
    return row


def _f(v, digits=2, pct=False):
    if v is None:
        return "–"
    return f"{100 * v:.1f} %" if pct else f"{v:.{digits}f}"


def table_markdown(table: Dict) -> str:
    from placard_discovery.evaluation.provenance import describe
    mark = lambda ok: "" if ok else " ✗"
    L = [f"Produced by {describe(table.get('provenance'))}; {table.get('camera', 'ideal')} camera; "
         f"{table['trials']} seeds per strategy; "
         "means over IFE's seeds, collisions summed; ✗ marks a missed target "
         f"(floor seen ≥ 0.95, TPR ≥ 0.97, FP ≤ 0.1, misread ≤ 0.03, Δx ≤ 0.05 m, 0 collisions; "
         f"FE's floor seen within {FE_FLOOR_TOLERANCE} of IFE's).", "",
         "| world | role | placards | reachable m² | floor seen (IFE / FE) | TPR (found per seed) | FP | "
         "misread | Δx (m) | collisions (per seed) | sim s | rtf | missed placards' fates |",
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in table["worlds"]:
        met = r["met"]
        fates = ", ".join(f"{n} {k.replace('_', ' ')}" for k, n in r["missed_fates"].items()) or "–"
        fe = r.get("fe_explored_fraction")
        L.append(
            f"| {r['world']} | {r['role']} | {r['placards']} | {_f(r['reachable_m2'], 0)} | "
            f"{_f(r['explored_fraction'], pct=True)}{mark(met['explored_fraction'])} / "
            f"{_f(fe, pct=True)}{mark(met.get('fe_same_floor', True))} | "
            f"{_f(r['tpr'])}{mark(met['tpr'])} ({', '.join(map(str, r['found_per_seed']))}) | "
            f"{_f(r['fp'])}{mark(met['fp'])} | {_f(r['read_err'])}{mark(met['read_err'])} | "
            f"{_f(r['loc_err_m'], 3)}{mark(met['loc_err_m'])} | {r['collisions_total']}"
            f"{mark(met['collisions_total'])} ({', '.join(map(str, r['collisions_per_seed']))}) | "
            f"{_f(r['runtime_s'], 0)} | {_f(r['rtf'], 1)} | {fates} |")
    return "\n".join(L)


def format_table(table: Dict) -> str:
    rows = ["world          floor  FE     TPR   FP    misread  dx m   collisions  sim s"]
    for r in table["worlds"]:
        rows.append(f"{r['world']:<14} {_f(r['explored_fraction'])}   {_f(r.get('fe_explored_fraction'))}   "
                    f"{_f(r['tpr'])}  {_f(r['fp'])}  {_f(r['read_err'])}     {_f(r['loc_err_m'], 3)}  "
                    f"{r['collisions_total']:>10}  {_f(r['runtime_s'], 0)}")
    return "\n".join(rows)
