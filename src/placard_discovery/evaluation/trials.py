"""``placard-discovery evaluate``: the paper's evaluation on any world.

Trials of each strategy with seeds 0..N-1 (each seed changes the world's look, the sensor
noise and, for seeds > 0, the start pose) run in parallel worker processes, each in its
own folder ``DIR/<strategy>/seed_<k>/`` with the files of ``placard-discovery run``.
Then ``DIR/summary.json`` holds mean, sample standard deviation (ddof = 1; null for a
single trial, shown as n/a) and count of every numeric metric per strategy, and the
provenance (revision, models, command; the revisions of the trials' own metrics), and
``DIR/report.md`` the paper's two tables with the paper's figures beside ours, the
runtimes, IFE's overhead per placard against FE, and pictures: the final map with every
strategy's trajectory (seed 0) and the timeline of discoveries.
"""

from __future__ import annotations

import json
import math
import os
import time
from dataclasses import replace
from typing import Dict, List, Optional

import numpy as np

from placard_discovery.evaluation.report import PAPER


def _trial(job) -> Dict:
    """Worker: one trial (runs in a fresh process: MuJoCo's GL context is per process)."""
    from placard_discovery.discovery.runner import Trial
    cfg, rerun = job
    os.makedirs(cfg.out_dir, exist_ok=True)
    m = None if rerun else finished_trial(cfg)
    if m is not None:
        return m
    torch_threads(1)
    return Trial(cfg).run()


class TrialFolderError(ValueError):
    """A trial's folder holds a finished trial of another configuration."""


def finished_trial(cfg) -> Optional[Dict]:
    """The metrics of the trial that ran in ``cfg.out_dir`` already (an earlier,
    interrupted evaluate or test table), None when none did; TrialFolderError when it ran
    with another camera (its figures would be mixed into the new ones)."""
    metrics_path = os.path.join(cfg.out_dir, "metrics.json")
    if not os.path.exists(metrics_path):
        return None
    with open(metrics_path) as f:
        m = json.load(f)
    ran_with = (m.get("camera") or {}).get("model", "ideal")
    if ran_with != cfg.camera:
        raise TrialFolderError(f"{metrics_path} was run with the {ran_with} camera, not the "
                               f"{cfg.camera} one: give another output folder")
    return m


def run_trials(configs, rerun: bool, jobs: int, backend: str, address):
    """The trials' metrics as they finish, ``jobs`` workers of ``backend``; a folder
    holding another camera's trial fails here (TrialFolderError), before any trial runs."""
    from placard_discovery.evaluation.backends import map_unordered
    if not rerun:
        for c in configs:
            finished_trial(c)
    return map_unordered(_trial, [(c, rerun) for c in configs], jobs, backend, address)


def torch_threads(n: int) -> None:
    try:
        import torch
        torch.set_num_threads(n)
    except ImportError:
        pass


def summarize(results: List[Dict]) -> Dict[str, Dict[str, float]]:
    """Mean, sample standard deviation (ddof = 1; None for one trial) and count ``n``
    over the trials of every numeric metric."""
    out: Dict[str, Dict[str, float]] = {}
    keys = [k for k, v in results[0].items() if isinstance(v, (int, float)) and not isinstance(v, bool)]
    for k in keys:
        vals = np.array([r[k] for r in results if isinstance(r.get(k), (int, float))
                         and not isinstance(r.get(k), bool)], float)
        if not len(vals):
            continue
        out[k] = {"mean": round(float(vals.mean()), 4),
                  "std": round(float(vals.std(ddof=1)), 4) if len(vals) > 1 else None,
                  "n": int(len(vals))}
    return out


def evaluation_provenance(base, strategies: List[str], results: Dict[str, List[Dict]]) -> Dict:
    """The evaluation's provenance: its own (revision, the models of ``base``, command),
    with the revisions recorded by its trials (an evaluate resumed after a commit mixes
    them) and whether any trial ran with uncommitted changes."""
    from placard_discovery.evaluation.provenance import model_paths, provenance
    prov = provenance(model_paths(base.detector_weights, base.verifier_weights, base.segmenter_weights,
                                  use_detector=base.detector == "yolo",
                                  use_segmenter=any(s != "fe" for s in strategies)))
    trial_prov = [m.get("provenance") or {} for ms in results.values() for m in ms]
    prov["trial_revisions"] = sorted({p.get("git_revision") or "unknown" for p in trial_prov})
    prov["trials_dirty"] = any(bool(p.get("git_dirty")) for p in trial_prov)
    return prov


def run_evaluation(base, strategies: List[str], trials: int, jobs: int, out_dir: str,
                   progress: bool = True, rerun: bool = False, backend: str = "process",
                   address=None) -> Dict:
    """Run every (strategy, seed) trial with ``jobs`` workers of ``backend``
    (:mod:`placard_discovery.evaluation.backends`); write summary and report. A trial
    whose folder has its metrics.json already is not run again (unless ``rerun``)."""
    from tqdm import tqdm

    from placard_discovery.world.io import load_world

    world = load_world(base.world)
    configs = [replace(base, strategy=s, seed=k, out_dir=os.path.join(out_dir, s, f"seed_{k}"),
                       progress=False)
               for k in range(trials) for s in strategies]
    # longest first (WD explores fully, then visits every wall waypoint): the pool's last
    # trials are then short ones, and the whole evaluation ends sooner
    configs.sort(key=lambda c: c.strategy != "wd")
    results: Dict[str, List[Dict]] = {s: [] for s in strategies}
    t0 = time.perf_counter()
    it = run_trials(configs, rerun, jobs, backend, address)
    for m in tqdm(it, total=len(configs), desc=f"evaluate {world.name}", unit="trial", disable=not progress):
        results[m["strategy"]].append(m)
    return write_summary(out_dir, world, base, strategies, trials, results,
                         wall_s=round(time.perf_counter() - t0, 1))


def write_summary(out_dir: str, world, base, strategies: List[str], trials: int,
                  results: Dict[str, List[Dict]], wall_s=None) -> Dict:
    """One world's trials (sorted by seed in place) -> DIR/summary.json and DIR/report.md;
    returns the summary (evaluate and test-table)."""
    for s in strategies:
        results[s].sort(key=lambda m: m["seed"])
    summary = {"world": world.name, "trials": trials,
               "strategies": {s: summarize(results[s]) for s in strategies if results[s]},
               **({"wall_s": wall_s} if wall_s is not None else {}),
               "provenance": evaluation_provenance(base, list(strategies), results)}
    with open(os.path.join(out_dir, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2)
        f.write("\n")
    write_evaluation_report(out_dir, world, results, summary)
    return summary


def _ms(summary, s, k, pct=False, digits=2):
    """``mean ± sample std`` of a metric; ``mean ± n/a`` for a single trial."""
    e = summary["strategies"].get(s, {}).get(k)
    if e is None:
        return "–"
    scale = 100.0 if pct else 1.0
    std = e.get("std")
    spread = "n/a" if std is None else f"{scale * std:.{digits}f}"
    return f"{scale * e['mean']:.{digits}f} ± {spread}"


def write_evaluation_report(out_dir: str, world, results: Dict[str, List[Dict]], summary: Dict) -> None:
    from placard_discovery.discovery.semantic_map import SemanticMap
    from placard_discovery.evaluation.metrics import score_placards
    from placard_discovery.evaluation.plots import draw_run_map, draw_timeline
    from placard_discovery.evaluation.provenance import describe

    strategies = [s for s in results if results[s]]
    # pictures: every strategy's seed-0 trajectory on one map; registered placards of IFE
    trajectories, registered, scores = {}, [], None
    for s in strategies:
        folder = os.path.join(out_dir, s, f"seed_{results[s][0]['seed']}")
        path = os.path.join(folder, "trajectory.csv")
        if os.path.exists(path):
            rows = [line.split(",") for line in open(path) if line[:1].isdigit() or line[:1] == "-"]
            trajectories[s] = np.array([[float(r[1]), float(r[2])] for r in rows]) if rows else np.zeros((0, 2))
        if s == strategies[0]:
            smap_path = os.path.join(folder, "semantic_map.yaml")
            if os.path.exists(smap_path):
                smap = SemanticMap.load(smap_path)
                registered = [(p.position, p.text) for p in smap.placards]
                scores = score_placards(registered, [(p.centre, p.text) for p in world.placards])
    draw_run_map(world, os.path.join(out_dir, "map.png"), trajectories, registered, scores,
                 title=f"{world.name}: trajectories (seed 0); placards of {strategies[0].upper()}")
    draw_timeline(os.path.join(out_dir, "timeline.png"),
                  {s: [m.get("registration_times", []) for m in results[s]] for s in strategies},
                  len(world.placards))

    L = [f"# Evaluation on {world.name}", "",
         f"{summary['trials']} trials per strategy (seeds 0..{summary['trials'] - 1}); "
         f"mean ± sample std (n/a for one trial); the paper's figures (Gazebo model of GDC 3, "
         f"10 IFE and 5 WD trials) beside ours.", "",
         f"Produced by {describe(summary.get('provenance'))}{_trial_revisions(summary)}.", "",
         "## Table 1: wall coverage", "",
         "| % wall coverage | passive | active | paper passive | paper active | % reachable floor seen |",
         "|---|---|---|---|---|---|"]
    for s in strategies:
        p = PAPER.get(s, {})
        paper = f"{100 * p['coverage_passive']:.2f} | {100 * p['coverage_active']:.2f}" if p else "– | –"
        L.append(f"| {s.upper()} | {_ms(summary, s, 'coverage_passive', True)} | "
                 f"{_ms(summary, s, 'coverage_active', True)} | {paper} | "
                 f"{_ms(summary, s, 'explored_fraction', True)} |")
    L += ["", "## Table 2: placard discovery", "",
          "| placards | TPR | E[FP] | P(err \\| TP) | E[Δx \\| TP] (m) | paper TPR | paper E[FP] | paper P(err) | paper E[Δx] |",
          "|---|---|---|---|---|---|---|---|---|"]
    for s in strategies:
        p = PAPER.get(s)
        paper = (f"{p['tpr']:.2f} | {p['fp']:.2f} | {p['read_err']:.2f} | {p['loc_err_m']:.2f}"
                 if p else "– | – | – | –")
        L.append(f"| {s.upper()} | {_ms(summary, s, 'tpr')} | {_ms(summary, s, 'fp')} | "
                 f"{_ms(summary, s, 'read_err')} | {_ms(summary, s, 'loc_err_m', digits=3)} | {paper} |")
    L += ["", "## Runtime", "", "| strategy | runtime (simulated s) | paper | interrupts | collisions | rtf |",
          "|---|---|---|---|---|---|"]
    for s in strategies:
        p = PAPER.get(s, {})
        L.append(f"| {s.upper()} | {_ms(summary, s, 'runtime_s', digits=0)} | "
                 f"{p.get('runtime_s', '–')} | {_ms(summary, s, 'n_interrupts', digits=1)} | "
                 f"{_ms(summary, s, 'collisions', digits=1)} | {_ms(summary, s, 'rtf', digits=1)} |")
    if "ife" in results and "wd" in results:
        ife = {m["seed"]: m for m in results["ife"]}
        ratios = [m["runtime_s"] / ife[m["seed"]]["runtime_s"] for m in results["wd"]
                  if m["seed"] in ife and ife[m["seed"]]["runtime_s"] > 0]
        if ratios:
            L += ["", f"WD runtime / IFE runtime on the same seed: {np.mean(ratios):.1f} "
                      f"(paper: about 30000 / 3800 = 7.9)."]
    if "ife" in results and "fe" in results:
        fe = {m["seed"]: m for m in results["fe"]}
        per = [(m["runtime_s"] - fe[m["seed"]]["runtime_s"]) / m["tp"] for m in results["ife"]
               if m["seed"] in fe and m["tp"] > 0]
        if per:
            L += ["", f"IFE's extra time over FE per placard found: {np.mean(per):.1f} s "
                      f"(paper: \"on the order of ten seconds\")."]
    L += ["", "## Pictures", "", "![map](map.png)", "", "![timeline](timeline.png)", "",
          "## Trials", "",
          "| strategy | seed | runtime s | TP | FP | FN | read err | loc err m | floor seen % | "
          "collisions | missed placards' fates | exploration ended | folder |",
          "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for s in strategies:
        for m in results[s]:
            floor = f"{100 * m['explored_fraction']:.1f}" if "explored_fraction" in m else "–"
            lost = ", ".join(f"{n} {k.replace('_', ' ')}" for k, n in m.get("placard_fates", {}).items()
                             if k != "found") or "–"
            ended = (m.get("exploration") or {}).get("reason", "–")
            L.append(f"| {s} | {m['seed']} | {m['runtime_s']:.0f} | {m['tp']} | {m['fp']} | {m['fn']} | "
                     f"{m['read_err']:.2f} | {m['loc_err_m']:.3f} | {floor} | {m['collisions']} | "
                     f"{lost} | {ended} | [{s}/seed_{m['seed']}]({s}/seed_{m['seed']}/report.md) |")
    with open(os.path.join(out_dir, "report.md"), "w", encoding="utf-8") as f:
        f.write("\n".join(L) + "\n")


def _trial_revisions(summary: Dict) -> str:
    """What the trials' own provenance adds to the evaluation's: other revisions, dirt."""
    prov = summary.get("provenance") or {}
    revs = [r for r in prov.get("trial_revisions", []) if r != prov.get("git_revision")]
    text = ""
    if revs:
        text += "; trials at " + ", ".join(r[:12] for r in revs)
    if prov.get("trials_dirty") and not prov.get("git_dirty"):
        text += "; some trials ran with uncommitted changes"
    return text


def main_table(summary: Dict) -> str:
    """A short text table of the summary (printed at the end of evaluate and demo)."""
    rows = ["strategy  TPR    E[FP]  P(err)  E[dx] m  runtime s  passive  active  floor"]
    for s, m in summary["strategies"].items():
        g = lambda k: m.get(k, {}).get("mean", math.nan)
        rows.append(f"{s:<8}  {g('tpr'):.2f}   {g('fp'):.2f}   {g('read_err'):.2f}    {g('loc_err_m'):.3f}    "
                    f"{g('runtime_s'):7.0f}    {100 * g('coverage_passive'):5.1f}%  {100 * g('coverage_active'):5.1f}%"
                    f"  {100 * g('explored_fraction'):5.1f}%")
    return "\n".join(rows)
