"""``placard-discovery bench NAME``: benchmarks are the files ``bench/NAME.py``.

A benchmark file defines ``DESCRIPTION`` (one line), ``add_arguments(parser)`` and
``run(args) -> dict``: the figures its issue names, each measured against the named
baseline in the same run. The command prints them and writes them as JSON to
``--json F``. Every benchmark gets ``--json`` and ``--seed``. A benchmark that loads
model files also defines ``models(args) -> {name: path}`` (see
:func:`placard_discovery.evaluation.provenance.model_paths`); the JSON file carries
their hashes, the source revision and the command under ``"provenance"``.
"""

from __future__ import annotations

import importlib.util
import json
import os
import platform
import sys
import time
from pathlib import Path
from typing import Dict, Optional


def bench_dir() -> Path:
    """The folder of the benchmark files: $PLACARD_DISCOVERY_BENCH or the package's bench/."""
    env = os.environ.get("PLACARD_DISCOVERY_BENCH")
    if env:
        return Path(env)
    from placard_discovery.paths import data_path
    return data_path("bench")


def available() -> Dict[str, Path]:
    """Benchmark name -> file."""
    return {p.stem: p for p in sorted(bench_dir().glob("*.py")) if not p.stem.startswith("_")}


def _load(path: Path):
    spec = importlib.util.spec_from_file_location(f"placard_discovery_bench_{path.stem}", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def register(subparsers) -> None:
    for name, path in available().items():
        module = _load(path)
        p = subparsers.add_parser(name, help=getattr(module, "DESCRIPTION", ""),
                                  description=getattr(module, "DESCRIPTION", ""))
        p.add_argument("--json", metavar="F", help="write the figures to this JSON file")
        p.add_argument("--seed", type=int, default=0, help="random seed (default: 0)")
        module.add_arguments(p)
        p.set_defaults(func=lambda args, m=module, n=name: _run(n, m, args))


def _run(name: str, module, args) -> int:
    from placard_discovery.evaluation.provenance import git_state
    git = git_state()      # the code the bench loaded
    t0 = time.perf_counter()
    figures = module.run(args)
    figures = dict(figures)
    meta = {"bench": name, "wall_s": round(time.perf_counter() - t0, 2),
            "machine": f"{platform.machine()}, {os.cpu_count()} cores", "python": sys.version.split()[0]}
    print(json.dumps(figures, indent=2))
    models = getattr(module, "models", None)
    write_json(args.json, {**figures, "_meta": meta}, models=models(args) if models else {}, git=git)
    return 0


def write_json(path: Optional[str], doc: dict, models: Optional[dict] = None, git=None) -> None:
    """Write ``doc`` to ``path`` (nothing when path is None), creating the folder, with
    its ``"provenance"`` (revision, the hashes of ``models`` {name: path}, command; ``git``:
    the (revision, dirty) read when the work started, default now)."""
    if not path:
        return
    from placard_discovery.evaluation.provenance import provenance
    doc = {**doc, "provenance": provenance(models or {}, git=git)}
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "w", encoding="utf-8") as f:
        json.dump(doc, f, indent=2)
        f.write("\n")
