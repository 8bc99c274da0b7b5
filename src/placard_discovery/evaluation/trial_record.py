"""What a simulated trial records for its evaluation, apart from the system under test.

The runner's loop and the ROS graph's evaluator node hand every view, detection,
collision and pose to a :class:`TrialRecord`; the record holds everything that needs the
true world (wall coverage, the floor seen, which true placards were detected or seen, why a
collision happened), writes ``run.log`` and ``trajectory.csv`` as the run goes (a run
killed before its end keeps them) and, at the end, ``metrics.json`` and the report.
Nothing here feeds back into the robot.
"""

from __future__ import annotations

import csv
import math
import os
from collections import Counter
from typing import Dict, List, Optional, Sequence

import numpy as np

from placard_discovery import _core
from placard_discovery.evaluation.coverage import WallCoverage, reachable_floor
from placard_discovery.evaluation.metrics import FATES, placard_fates, score_placards
from placard_discovery.files import write_json_atomic
from placard_discovery.records import true_camera


class TrialRecord:
    """The evaluation side of one trial on ``world``; files go to ``out_dir`` (None:
    nothing is written; ``resume``: the trajectory is appended). ``sim`` is the simulator,
    or what stands for it (the evaluator node's view of the graph): ``time`` [s], the true
    ``pose`` (x, y, yaw), ``camera`` (a :class:`~placard_discovery.sim.CameraConfig`) and
    ``robot.radius_m``."""

    def __init__(self, world, sim, out_dir: Optional[str] = None, resume: bool = False):
        self.world = world
        self.sim = sim
        self.out_dir = out_dir
        cam = sim.camera
        self.coverage = WallCoverage(world.grid, world.resolution, world.origin,
                                     hfov_rad=2 * math.atan(cam.width / 2 / cam.K()[0, 0]),
                                     min_range_m=cam.min_range_m, max_range_m=cam.max_range_m)
        self.log_lines: List[str] = []
        self.collision_events: List[dict] = []
        self.trajectory: List[Sequence[float]] = []
        self._gt_centres = np.array([p.centre for p in world.placards], float).reshape(-1, 3)
        self._gt_detected = np.zeros(len(self._gt_centres), bool)
        self._traj = self._open_trajectory(resume)
        self._log = self._open_log(resume)
        from placard_discovery.evaluation.provenance import git_state
        self._git = git_state()       # the code this run loaded, not what is checked out at its end

    # ------------------------------------------------------------------ during the run
    def log(self, message: str) -> None:
        line = f"[{self.sim.time:9.1f}] {message}"
        self.log_lines.append(line)
        if self._log is not None:
            self._log.write(line + "\n")
            self._log.flush()

    def view(self, frame, active: bool) -> None:
        """A camera view (where the camera truly was; ``active``: during an active scan) for
        the wall coverage."""
        self.coverage.observe_camera(true_camera(frame), active=active)

    def detections(self, frame, detections) -> None:
        """Mark the true placards whose centre lies in a detection's box (within 6 m, in
        front of the camera), for the placard fates."""
        if not detections:
            return
        T = np.linalg.inv(true_camera(frame))
        P = (T[:3, :3] @ self._gt_centres.T).T + T[:3, 3]
        front = (P[:, 2] > 0.1) & (np.linalg.norm(P, axis=1) < 6.0)
        uv = (frame.K @ P.T).T
        uv = uv[:, :2] / np.maximum(uv[:, 2:3], 1e-9)
        for d in detections:
            x0, y0, x1, y1 = d.box
            self._gt_detected |= front & (uv[:, 0] >= x0 - 2) & (uv[:, 0] <= x1 + 2) & \
                (uv[:, 1] >= y0 - 2) & (uv[:, 1] <= y1 + 2)

    def pose(self, tick: int, estimate: Optional[Sequence[float]] = None) -> None:
        """The true pose now, and the robot's ``estimate`` of it (its localizer's)."""
        row = (round(self.sim.time, 2),) + tuple(round(float(v), 3) for v in self.sim.pose)
        if estimate is not None:
            row += tuple(round(float(v), 3) for v in estimate)
        self.trajectory.append(row)
        if self._traj is not None and tick % 10 == 0:
            self._traj[1].writerow(self.trajectory[-1])

    def collision(self, v: float, w: float, grid, driver: str, path=None) -> None:
        """Why the robot touched a wall: what its own map (``grid``) held where the true
        wall is; with an output folder, a close-up picture of it
        (``collisions/collision_<n>.png``: the robot's map, the true walls, the ``path``
        the navigator followed, the last 20 s of trajectory, the camera's view)."""
        x, y, yaw = self.sim.pose
        world = self.world
        r = self.sim.robot.radius_m + world.resolution
        rows, cols = np.nonzero(world.grid != 0)
        xs = world.origin[0] + (cols + 0.5) * world.resolution
        ys = world.origin[1] + (rows + 0.5) * world.resolution
        near = (xs - x) ** 2 + (ys - y) ** 2 <= r * r
        known = Counter()
        gap = None
        if grid is not None and near.any():
            cx = np.floor((xs[near] - grid.origin_x) / grid.resolution).astype(np.int64)
            cy = np.floor((ys[near] - grid.origin_y) / grid.resolution).astype(np.int64)
            inside = (cx >= 0) & (cy >= 0) & (cx < grid.width) & (cy < grid.height)
            vals = np.full(cx.size, -1, np.int64)
            vals[inside] = _core.grid_values(grid, cy[inside] * grid.width + cx[inside])
            known.update({"unknown": int((vals < 0).sum()), "free": int((vals == 0).sum()),
                          "occupied": int((vals > 0).sum())})
            gap = _gap_to_occupied(grid, cx[inside & (vals <= 0)], cy[inside & (vals <= 0)])
        self.collision_events.append({"t": round(self.sim.time, 1), "x": round(x, 2), "y": round(y, 2),
                                      "yaw": round(yaw, 2), "cmd": [round(v, 2), round(w, 2)],
                                      "driver": driver, "wall_cells_in_robot_map": dict(known),
                                      "cells_to_occupied": gap})
        self.log(f"collision at ({x:.2f}, {y:.2f}), yaw {yaw:.2f}, cmd ({v:.2f}, {w:.2f}), "
                 f"driver {driver}; the true wall cells there are in the robot's map: "
                 + ", ".join(f"{k} {n}" for k, n in sorted(known.items())))
        if self.out_dir:
            self._draw_collision(grid, path, f"collision {len(self.collision_events)} at "
                                 f"t = {self.sim.time:.1f} s, cmd ({v:.2f}, {w:.2f}), {driver}\n"
                                 f"true wall cells there in its map: {dict(known)}")

    def _draw_collision(self, grid, path, title: str) -> None:
        from placard_discovery.evaluation.plots import draw_collision
        folder = os.path.join(self.out_dir, "collisions")
        os.makedirs(folder, exist_ok=True)
        t = self.sim.time
        trail = np.array([p[1:3] for p in self.trajectory if p[0] >= t - 20.0]).reshape(-1, 2)
        cam = self.sim.camera
        draw_collision(os.path.join(folder, f"collision_{len(self.collision_events):02d}.png"), self.world,
                       grid, self.sim.pose, self.sim.robot.radius_m,
                       None if path is None else np.asarray(path, float).reshape(-1, 2), trail,
                       2 * math.atan(cam.width / 2 / cam.K()[0, 0]), title)

    # ------------------------------------------------------------------ the end
    def finish(self, metrics: Dict, registered, strategy=None, explorer_stats: Optional[Dict] = None,
               grid=None, models: Optional[Dict[str, str]] = None) -> Dict:
        """Complete the run's ``metrics`` (scores, coverage, fates, provenance of the code
        and the ``models`` files: name -> path) and write the run's files; returns the
        metrics. ``strategy`` (its stats and attempts) and ``explorer_stats`` where the
        caller has them (the ROS graph's evaluator does not: its fates then come from what
        the camera saw and the detector boxed only)."""
        from placard_discovery.evaluation.provenance import provenance
        if self._traj is not None:
            self._traj[0].close()
        if self._log is not None:
            self._log.close()
            self._log = None
        scores = score_placards(registered, [(p.centre, p.text) for p in self.world.placards])
        first = ("world", "strategy", "seed", "runtime_s")
        m = {k: metrics[k] for k in first if k in metrics}
        m.update(scores.as_dict())
        m.update({k: v for k, v in metrics.items() if k not in first})
        m.update({"coverage_passive": round(self.coverage.passive, 4),
                  "coverage_active": round(self.coverage.active, 4)})
        # the floor the camera saw, of the floor the robot could reach from its start: on
        # the true grid, from the camera's poses, not the robot's map
        start = self.trajectory[0][1:3] if self.trajectory else self.sim.pose[:2]
        reachable = reachable_floor(self.world.grid, self.world.resolution, self.world.origin, start)
        m.update(self.coverage.explored(reachable))
        m.update(trajectory_error(self.trajectory))
        if strategy is not None:
            m.update(strategy.stats())
        m["provenance"] = provenance(models, git=self._git)
        if explorer_stats is not None:
            m["exploration"] = explorer_stats
        m["collision_events"] = self.collision_events
        fates = placard_fates(scores, [p.centre for p in self.world.placards],
                              strategy.attempt_records() if strategy is not None else [],
                              self._gt_detected, self._gt_seen(),
                              unattempted=getattr(strategy, "unattempted_fate", None))
        m["placard_fates"] = {k: fates.count(k) for k in FATES if k in fates}
        m["placards"] = [{"text": p.text, "fate": f} for p, f in zip(self.world.placards, fates)]
        drops = strategy.detection_drops() if hasattr(strategy, "detection_drops") else []
        for p, entry in zip(self.world.placards, m["placards"]):
            if entry["fate"] == "detected_not_attempted":   # what stopped its detections
                entry["dropped"] = drops_near(drops, p.centre[:2])
        if self.out_dir:
            write_json_atomic(os.path.join(self.out_dir, "metrics.json"), m)  # last: complete
            from placard_discovery.evaluation.report import write_run_report
            write_run_report(self.out_dir, self.world, m, scores, registered=registered,
                             trajectory=np.array([r[1:3] for r in self.trajectory]) if self.trajectory
                             else np.zeros((0, 2)),
                             explored=self._grid_on_world(grid), unseen=self.coverage.unseen(reachable))
        return m

    def _gt_seen(self) -> np.ndarray:
        """True placards whose wall (a face cell within 2 cells of the centre) the camera saw."""
        seen = self.coverage.seen
        h, w = seen.shape
        out = np.zeros(len(self._gt_centres), bool)
        for i, (x, y, _) in enumerate(self._gt_centres):
            r, c = self.world.world_to_cell(x, y)
            out[i] = bool(seen[max(r - 2, 0):min(r + 3, h), max(c - 2, 0):min(c + 3, w)].any())
        return out

    def _open_log(self, resume: bool):
        if not self.out_dir:
            return None
        os.makedirs(self.out_dir, exist_ok=True)
        return open(os.path.join(self.out_dir, "run.log"), "a" if resume else "w")

    def _open_trajectory(self, resume: bool):
        if not self.out_dir:
            return None
        os.makedirs(self.out_dir, exist_ok=True)
        path = os.path.join(self.out_dir, "trajectory.csv")
        f = open(path, "a" if resume and os.path.exists(path) else "w", newline="")
        writer = csv.writer(f)
        if f.tell() == 0:
            writer.writerow(["t", "x", "y", "yaw", "x_est", "y_est", "yaw_est"])
        else:
            f.write("# resumed\n")
        return f, writer

    def _grid_on_world(self, grid) -> Optional[np.ndarray]:
        """The robot's final grid resampled onto the world's grid (for the picture)."""
        if grid is None:
            return None
        g = grid.to_array()
        h, w = self.world.grid.shape
        rows, cols = np.mgrid[0:h, 0:w]
        xs = self.world.origin[0] + (cols + 0.5) * self.world.resolution
        ys = self.world.origin[1] + (rows + 0.5) * self.world.resolution
        c = np.floor((xs - grid.origin_x) / grid.resolution).astype(int)
        r = np.floor((ys - grid.origin_y) / grid.resolution).astype(int)
        ok = (r >= 0) & (c >= 0) & (r < g.shape[0]) & (c < g.shape[1])
        out = np.full((h, w), -1, np.int8)
        out[ok] = g[r[ok], c[ok]]
        return out


def _gap_to_occupied(grid, cx: np.ndarray, cy: np.ndarray, reach: int = 4) -> Optional[int]:
    """The fewest cells (8-neighbour steps) from one of the cells (cx, cy) of ``grid`` to an
    occupied cell of it, up to ``reach`` (None: none that near, or no cell given): how far
    the touched wall lay from what the robot's map knew as wall."""
    if not len(cx):
        return None
    cells = grid.to_array()
    best = None
    for c, r in zip(cx.tolist(), cy.tolist()):
        win = cells[max(0, r - reach):r + reach + 1, max(0, c - reach):c + reach + 1]
        rr, cc = np.nonzero(win > 0)
        if len(rr):
            d = int(np.max(np.abs(np.stack([rr + max(0, r - reach) - r, cc + max(0, c - reach) - c])), axis=0).min())
            best = d if best is None else min(best, d)
    return best


def drops_near(drops, xy, radius_m: float = 1.0) -> Dict[str, int]:
    """{reason: detections} of a strategy's dropped detections within radius_m of xy."""
    out: Dict[str, int] = {}
    for d in drops:
        if d["position"] is not None and math.dist(d["position"], xy) <= radius_m:
            out[d["reason"]] = out.get(d["reason"], 0) + d["count"]
    return dict(sorted(out.items(), key=lambda kv: -kv[1]))


def trajectory_error(rows: Sequence[Sequence[float]]) -> Dict[str, float]:
    """The absolute trajectory error of the robot's pose estimate, with no alignment (map is
    fixed at the start): RMSE and maximum of the position error [m], RMSE of the heading
    error [deg], over the rows (t, x, y, yaw, x_est, y_est, yaw_est) that have an estimate."""
    est = np.array([r[:7] for r in rows if len(r) >= 7], float).reshape(-1, 7)
    if len(est) == 0:
        return {}
    d = np.hypot(est[:, 1] - est[:, 4], est[:, 2] - est[:, 5])
    dyaw = np.angle(np.exp(1j * (est[:, 3] - est[:, 6])))
    return {"ate_rmse_m": round(float(np.sqrt(np.mean(d ** 2))), 4), "ate_max_m": round(float(d.max()), 4),
            "ate_final_m": round(float(d[-1]), 4),
            "heading_rmse_deg": round(float(np.degrees(np.sqrt(np.mean(dyaw ** 2)))), 3)}
