"""A run's report: report.md with the metrics table and map.png (map, trajectory,
placards coloured TP / FP / FN with the text read)."""

from __future__ import annotations

import os
from typing import Dict, Optional, Sequence, Tuple

import numpy as np

from placard_discovery.evaluation.metrics import PlacardScores

# The paper's figures (Tables 1 and 2), for the reports' side-by-side columns.
PAPER = {
    "ife": {"coverage_passive": 0.6682, "coverage_active": 0.0415, "tpr": 0.88, "fp": 0.44,
            "read_err": 0.46, "loc_err_m": 0.31, "runtime_s": 3800.0},
    "wd": {"coverage_passive": 0.6892, "coverage_active": 0.2317, "tpr": 0.69, "fp": 2.6,
           "read_err": 0.43, "loc_err_m": 0.47, "runtime_s": 30000.0},
}

ROWS = [("tpr", "TPR"), ("fp", "E[FP]"), ("read_err", "P(err | TP)"), ("loc_err_m", "E[Δx | TP] (m)"),
        ("coverage_passive", "wall coverage, passive"), ("coverage_active", "wall coverage, active"),
        ("explored_fraction", "reachable floor seen"), ("runtime_s", "runtime (simulated s)")]


def _fmt(key: str, v) -> str:
    if v is None:
        return "–"
    if key.startswith("coverage") or key == "explored_fraction":
        return f"{100 * v:.2f} %"
    if key == "runtime_s":
        return f"{v:.0f}"
    return f"{v:.2f}" if isinstance(v, float) else str(v)


def write_run_report(out_dir: str, world, metrics: Dict, scores: PlacardScores,
                     registered: Sequence[Tuple[Sequence[float], str]], trajectory: np.ndarray,
                     explored: Optional[np.ndarray] = None, unseen: Optional[np.ndarray] = None) -> None:
    """report.md and map.png of one run into ``out_dir``; ``explored``: the robot's map on
    the world's grid; ``unseen``: reachable floor the camera never saw (shaded)."""
    from placard_discovery.evaluation.plots import draw_run_map
    from placard_discovery.evaluation.provenance import describe

    s = metrics["strategy"]
    draw_run_map(world, os.path.join(out_dir, "map.png"), {s: trajectory}, registered, scores,
                 title=f"{s.upper()} on {world.name}, seed {metrics['seed']}: "
                       f"{scores.tp}/{scores.n_gt} placards, {scores.fp} FP, "
                       f"{metrics['runtime_s']:.0f} s", explored=explored, unseen=unseen)
    paper = PAPER.get(s, {})
    lines = [f"# {s.upper()} on {world.name}, seed {metrics['seed']}", "",
             f"Ended: {metrics.get('ended', '')}; simulated {metrics['runtime_s']:.0f} s in "
             f"{metrics['wall_s']:.0f} s wall (rtf {metrics['rtf']}); {metrics['n_interrupts']} "
             f"interrupts, {metrics.get('n_scans', 0)} active scans, {metrics['collisions']} collisions.", ""]
    if "explored_fraction" in metrics:
        lines += [f"Reachable floor (0.27 m from walls, connected to the start): "
                  f"{metrics.get('reachable_m2', 0):.1f} m², {100 * metrics['explored_fraction']:.2f} % "
                  f"of it seen by the camera (from the true map and the trajectory).", ""]
    if "waypoints_planned" in metrics:
        lines += [f"Wall waypoints ({metrics.get('wd_scan', '')} scan): {metrics['waypoints_planned']} "
                  f"planned, {metrics.get('waypoints_reached', 0)} reached, "
                  f"{metrics.get('waypoints_failed', 0)} failed, {metrics.get('waypoints_skipped', 0)} "
                  f"not tried.", ""]
    ex = metrics.get("exploration")
    if ex:
        dropped = ", ".join(f"{n} {k.replace('_', ' ')}" for k, n in ex.get("dropped", {}).items() if n)
        lines += [f"Exploration {ex.get('state', '')}: {ex.get('reason') or 'no reason given'}. "
                  f"{ex.get('goals_sent', 0)} frontier goals, {ex.get('goals_failed', 0)} failed and "
                  f"blacklisted ({ex.get('goals_moved', 0)} of a frontier failed before with its goal "
                  f"moved, {ex.get('goals_retried', 0)} retried later, "
                  f"{ex.get('blacklisted_for_good', 0)} for good), {ex.get('goals_invalidated', 0)} "
                  f"dropped as the map changed under them; blobs dropped at the end: {dropped or 'none'}.", ""]
    nav = metrics.get("navigation")
    if nav and nav.get("trail_plans"):
        lines += [f"{nav['trail_plans']} plans went by the robot's trail (cells the inscribed zone "
                  f"closed after the robot had passed them).", ""]
    fates = metrics.get("placard_fates")
    if fates:
        lines += ["Placard fates: " + ", ".join(f"{n} {k.replace('_', ' ')}" for k, n in fates.items())
                  + " (evaluation.metrics.placard_fates).", ""]
    lines += [f"Produced by {describe(metrics.get('provenance'))}.", "",
              "| metric | this run | paper (" + s.upper() + ") |", "|---|---|---|"]
    for key, label in ROWS:
        lines.append(f"| {label} | {_fmt(key, metrics.get(key))} | {_fmt(key, paper.get(key))} |")
    lines += ["", f"TP {scores.tp}, FP {scores.fp}, FN {scores.fn} of {scores.n_gt} placards.", "",
              "![map](map.png)", "", "## Placards", "", "| ground truth | read | error (m) | fate |",
              "|---|---|---|---|"]
    matched = {m.ground_truth: m for m in scores.matches}
    fate_of = [f.get("fate", "") + ("" if not f.get("dropped") else " (" + ", ".join(
        f"{k.replace('_', ' ')} {n}" for k, n in f["dropped"].items()) + ")")
        for f in metrics.get("placards", [])]
    for i, p in enumerate(world.placards):
        m = matched.get(i)
        fate = fate_of[i].replace("_", " ") if i < len(fate_of) else ""
        if m is None:
            lines.append(f"| {p.text} | missed | – | {fate} |")
        else:
            read = registered[m.registered][1] or "?"
            lines.append(f"| {p.text} | {read}{'' if m.text_ok else ' ✗'} | {m.distance_m:.3f} | {fate} |")
    fps = [registered[j] for j in range(len(registered)) if j not in {m.registered for m in scores.matches}]
    for pos, text in fps:
        lines.append(f"| (none: FP at {pos[0]:.2f}, {pos[1]:.2f}) | {text or '?'} | – | false positive |")
    with open(os.path.join(out_dir, "report.md"), "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
