"""A run's trajectory for evo (Grupp, "evo: Python package for the evaluation of odometry
and SLAM", 2017), the field's trajectory evaluation: ``trajectory.csv``'s true pose and
estimate as two TUM files (``t x y z qx qy qz qw``; z 0, a rotation about z), and
``placard-discovery trajectory --run DIR --evo`` runs ``evo_ape`` on them with no alignment
(map is fixed at the start), the same figure as ``metrics.json``'s ``ate_rmse_m``.

evo is GPL-3.0: it is installed beside the package (requirements.txt) and run as its own
program, never imported.
"""

from __future__ import annotations

import csv
import math
import os
import shutil
import subprocess
import sys
from typing import List, Sequence, Tuple


def tum_rows(t: Sequence[float], x: Sequence[float], y: Sequence[float], yaw: Sequence[float]) -> List[str]:
    """TUM lines of planar poses."""
    return [f"{ti:.3f} {xi:.4f} {yi:.4f} 0 0 0 {math.sin(a / 2):.8f} {math.cos(a / 2):.8f}"
            for ti, xi, yi, a in zip(t, x, y, yaw)]


def export_tum(run_dir: str, prefix: str) -> Tuple[str, str]:
    """``prefix.true.tum`` and ``prefix.est.tum`` from ``run_dir/trajectory.csv`` (the rows
    with an estimate). Raises ValueError for a file without the estimate's columns."""
    path = os.path.join(run_dir, "trajectory.csv")
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        need = ("t", "x", "y", "yaw", "x_est", "y_est", "yaw_est")
        if reader.fieldnames is None or any(c not in reader.fieldnames for c in need):
            raise ValueError(f"{path}: needs the columns {', '.join(need)}")
        rows = [[float(r[c]) for c in need] for r in reader if r["x_est"] not in ("", None)]
    if not rows:
        raise ValueError(f"{path}: no row with an estimate")
    cols = list(zip(*rows))
    out = (prefix + ".true.tum", prefix + ".est.tum")
    for name, (x, y, yaw) in zip(out, ((cols[1], cols[2], cols[3]), (cols[4], cols[5], cols[6]))):
        with open(name, "w") as f:
            f.write("\n".join(tum_rows(cols[0], x, y, yaw)) + "\n")
    return out


def evo_ape_command(true_tum: str, est_tum: str) -> List[str]:
    """evo's APE of the position, not aligned (its default), as one command."""
    exe = shutil.which("evo_ape") or os.path.join(os.path.dirname(sys.executable), "evo_ape")
    return [exe, "tum", true_tum, est_tum, "--pose_relation", "trans_part", "--no_warnings"]


def register_group(p) -> None:
    p.add_argument("--run", required=True, metavar="DIR", help="a run folder (its trajectory.csv)")
    p.add_argument("--out", default=None, metavar="PREFIX",
                   help="where the TUM files go (default: DIR/trajectory)")
    p.add_argument("--evo", action="store_true",
                   help="run evo_ape on them (position, no alignment) and print its figures")
    p.set_defaults(func=_trajectory)


def _trajectory(args) -> int:
    from placard_discovery.cli import UsageError
    try:
        true_tum, est_tum = export_tum(args.run, args.out or os.path.join(args.run, "trajectory"))
    except (OSError, ValueError) as e:
        raise UsageError(str(e)) from None
    print(f"{true_tum}\n{est_tum}")
    if not args.evo:
        return 0
    cmd = evo_ape_command(true_tum, est_tum)
    try:
        return subprocess.run(cmd, check=False).returncode
    except OSError as e:
        raise UsageError(f"cannot run evo_ape ({e}): pip install evo (requirements.txt)") from None
