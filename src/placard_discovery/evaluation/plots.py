"""Pictures of a run: the map with the trajectory and the placards, and the timeline of
discoveries. Matplotlib with the Agg backend (no display needed)."""

from __future__ import annotations

from typing import Dict, List, Optional, Sequence, Tuple

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from placard_discovery.evaluation.metrics import PlacardScores  # noqa: E402

TP_COLOR, FP_COLOR, FN_COLOR, WRONG_COLOR = "#1a9850", "#f46d43", "#d73027", "#fdae61"
TRAJECTORY_COLORS = {"ife": "#2166ac", "wd": "#762a83", "fe": "#4d4d4d"}


UNSEEN_COLOR = (0.99, 0.85, 0.55)   # reachable floor the camera never saw


def _draw_grid(ax, world, explored: Optional[np.ndarray] = None,
               unseen: Optional[np.ndarray] = None) -> None:
    x0, y0, x1, y1 = world.extent
    img = np.where(world.grid >= 100, 0.15, 1.0)
    if explored is not None and explored.shape == world.grid.shape:
        img = np.where((explored < 0) & (world.grid < 100), 0.8, img)  # never mapped: grey
    rgb = np.repeat(img[:, :, None], 3, axis=2)
    if unseen is not None and unseen.shape == world.grid.shape:
        rgb[unseen] = UNSEEN_COLOR
    ax.imshow(rgb, vmin=0, vmax=1, origin="lower", extent=(x0, x1, y0, y1),
              interpolation="nearest")


def draw_run_map(world, out_path: str, trajectories: Dict[str, np.ndarray],
                 registered: Sequence[Tuple[Sequence[float], str]],
                 scores: Optional[PlacardScores], title: str = "",
                 explored: Optional[np.ndarray] = None, dpi: int = 110,
                 unseen: Optional[np.ndarray] = None) -> None:
    """The world's walls, each strategy's trajectory (name -> (N, >=2) x, y), and the
    placards: ground truth matched (TP, green, with the text read: orange when wrong),
    missed (FN, red x), registered with no ground truth near (FP, orange triangle).
    ``explored``: the robot's map on the world's grid (cells it never mapped grey);
    ``unseen``: reachable floor the camera never saw (light orange)."""
    x0, y0, x1, y1 = world.extent
    aspect = (y1 - y0) / max(x1 - x0, 1e-6)
    fig, ax = plt.subplots(figsize=(14, max(3.5, 14 * aspect + 1.0)))
    _draw_grid(ax, world, explored, unseen)
    for name, traj in trajectories.items():
        traj = np.asarray(traj)
        if len(traj):
            ax.plot(traj[:, 0], traj[:, 1], "-", lw=1.0, alpha=0.85,
                    color=TRAJECTORY_COLORS.get(name, "#2166ac"), label=f"{name} trajectory")
            ax.plot(traj[0, 0], traj[0, 1], "o", ms=7, mfc="none",
                    color=TRAJECTORY_COLORS.get(name, "#2166ac"))
    matched_gt = {m.ground_truth: m for m in scores.matches} if scores else {}
    matched_reg = {m.registered for m in scores.matches} if scores else set()
    for i, p in enumerate(world.placards):
        cx, cy = p.centre[0], p.centre[1]
        m = matched_gt.get(i)
        if m is None:
            ax.plot(cx, cy, "x", color=FN_COLOR, ms=7, mew=2)
            ax.annotate(p.text, (cx, cy), fontsize=6, color=FN_COLOR, xytext=(3, 3),
                        textcoords="offset points")
        else:
            read = registered[m.registered][1] or "?"
            color = TP_COLOR if m.text_ok else WRONG_COLOR
            ax.plot(cx, cy, "o", color=TP_COLOR, ms=5)
            ax.annotate(read if m.text_ok else f"{read} ({p.text})", (cx, cy), fontsize=6,
                        color=color, xytext=(3, 3), textcoords="offset points")
    for j, (pos, text) in enumerate(registered):
        if j not in matched_reg:
            ax.plot(pos[0], pos[1], "^", color=FP_COLOR, ms=6)
            ax.annotate(text or "?", (pos[0], pos[1]), fontsize=6, color=FP_COLOR,
                        xytext=(3, -8), textcoords="offset points")
    handles = [plt.Line2D([], [], ls="", marker="o", color=TP_COLOR, label="TP (text read)"),
               plt.Line2D([], [], ls="", marker="x", color=FN_COLOR, mew=2, label="FN (missed)"),
               plt.Line2D([], [], ls="", marker="^", color=FP_COLOR, label="FP")]
    if unseen is not None and unseen.any():
        handles.append(plt.Line2D([], [], ls="", marker="s", color=UNSEEN_COLOR,
                                  label="reachable floor never seen"))
    ax.legend(handles=ax.get_legend_handles_labels()[0] + handles, loc="upper right", fontsize=7)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal")
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    if title:
        ax.set_title(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(out_path, dpi=dpi)
    plt.close(fig)


def draw_timeline(out_path: str, series: Dict[str, List[Sequence[float]]], n_gt: int) -> None:
    """Placards registered over simulated time: name -> list of runs, each a sorted list
    of registration times [s]."""
    fig, ax = plt.subplots(figsize=(8, 3.5))
    for name, runs in series.items():
        color = TRAJECTORY_COLORS.get(name, None)
        for k, times in enumerate(runs):
            t = np.concatenate([[0.0], np.sort(np.asarray(times, float))])
            ax.step(t, np.arange(len(t)), where="post", color=color, alpha=0.8,
                    label=name if k == 0 else None)
    ax.axhline(n_gt, color="#999999", ls="--", lw=0.8, label="placards in the world")
    ax.set_xlabel("simulated time [s]")
    ax.set_ylabel("placards registered")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out_path, dpi=110)
    plt.close(fig)


def draw_collision(out_path: str, world, grid, pose: Sequence[float], radius_m: float,
                   path: Optional[np.ndarray], trail: Optional[np.ndarray], hfov_rad: float,
                   title: str = "", half_m: float = 2.5, dpi: int = 100) -> None:
    """A close-up of one collision: the robot's own map (``grid``: unknown grey, free
    white, occupied black) with the true walls over it (red), the path the navigator
    followed (blue), the trail of the last seconds (green), the robot's disc and its
    camera's field of view at the contact; ``half_m`` around the robot."""
    x, y, yaw = pose[:3]
    fig, ax = plt.subplots(figsize=(5.2, 5.6))
    if grid is not None:
        cells = grid.to_array()
        img = np.where(cells < 0, 0.75, np.where(cells > 0, 0.0, 1.0))
        ext = (grid.origin_x, grid.origin_x + grid.width * grid.resolution,
               grid.origin_y, grid.origin_y + grid.height * grid.resolution)
        ax.imshow(img, cmap="gray", vmin=0, vmax=1, origin="lower", extent=ext, interpolation="nearest")
    walls = np.ma.masked_where(world.grid < 100, np.ones(world.grid.shape))
    x0, y0, x1, y1 = world.extent
    ax.imshow(walls, cmap="autumn", alpha=0.55, origin="lower", extent=(x0, x1, y0, y1),
              interpolation="nearest")
    if path is not None and len(path):
        ax.plot(path[:, 0], path[:, 1], "-", color="#2166ac", lw=1.5, label="path")
    if trail is not None and len(trail):
        ax.plot(trail[:, 0], trail[:, 1], "-", color="#1a9850", lw=1.2, label="trail")
    ax.add_patch(plt.Circle((x, y), radius_m, fill=False, color="#762a83", lw=1.5))
    r = 1.5
    for a in (yaw - hfov_rad / 2, yaw + hfov_rad / 2):
        ax.plot([x, x + r * np.cos(a)], [y, y + r * np.sin(a)], ":", color="#762a83", lw=1.0)
    ax.plot([x, x + radius_m * np.cos(yaw)], [y, y + radius_m * np.sin(yaw)], "-", color="#762a83", lw=1.5)
    ax.set_xlim(x - half_m, x + half_m)
    ax.set_ylim(y - half_m, y + half_m)
    ax.set_aspect("equal")
    ax.set_title(title, fontsize=8)
    ax.legend(loc="lower left", fontsize=7, framealpha=0.8)
    ax.set_xlabel("x [m] (robot map: grey unknown, black occupied; red: true walls)", fontsize=7)
    fig.tight_layout()
    fig.savefig(out_path, dpi=dpi)
    plt.close(fig)
