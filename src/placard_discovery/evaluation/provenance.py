"""What produced a figure: the source revision, the model files and the command.

Every metrics.json of a run, evaluate's summary.json and the bench JSON files carry
:func:`provenance` under ``"provenance"``::

    {"git_revision": "<40 hex>" | null, "git_dirty": bool | null,
     "models": {"detector.pt": "<sha256>", "verifier.pt": ..., "segmenter.pt": ...},
     "model_paths": {"detector.pt": "models/detector.pt", ...},
     "created": "2024-05-01T12:00:00+00:00", "command": [argv...]}

``models`` holds only the model files the run used (an oracle detector uses no
detector.pt, the net alone no verifier.pt, FE no segmenter.pt); a file that is missing
has a null hash. Outside a git checkout (an installed package, no ``git``) the revision
and the dirty flag are null. ``git_dirty`` is true when a tracked file differs from the
revision (untracked files do not count). A run or a bench reads the revision when it
starts (``git``, from :func:`git_state`): the code it loaded then, not a commit made while
it ran.
"""

from __future__ import annotations

import datetime
import hashlib
import os
import subprocess
import sys
from pathlib import Path
from typing import Dict, Mapping, Optional, Sequence, Tuple, Union

PathLike = Union[str, Path]
_HASHES: Dict[Tuple[str, int, int], str] = {}


def file_sha256(path: Optional[PathLike]) -> Optional[str]:
    """Hex sha256 of a file; None when there is no such file (cached per path, size, mtime)."""
    if not path:
        return None
    p = Path(path)
    try:
        st = p.stat()
    except OSError:
        return None
    key = (str(p.resolve()), st.st_size, st.st_mtime_ns)
    if key not in _HASHES:
        h = hashlib.sha256()
        with open(p, "rb") as f:
            for chunk in iter(lambda: f.read(1 << 20), b""):
                h.update(chunk)
        _HASHES[key] = h.hexdigest()
    return _HASHES[key]


def git_state(root: Optional[PathLike] = None) -> Tuple[Optional[str], Optional[bool]]:
    """(revision, dirty) of the checkout holding ``root`` (default: the source tree);
    (None, None) when it is not a git checkout or git is not installed."""
    if root is None:
        from placard_discovery.paths import SOURCE_ROOT
        root = SOURCE_ROOT
    env = {**os.environ, "GIT_OPTIONAL_LOCKS": "0"}   # a status must not take index.lock
    try:
        rev = subprocess.run(["git", "-C", str(root), "rev-parse", "HEAD"], capture_output=True,
                             text=True, timeout=10, env=env)
        if rev.returncode != 0:
            return None, None
        st = subprocess.run(["git", "-C", str(root), "status", "--porcelain", "--untracked-files=no"],
                            capture_output=True, text=True, timeout=30, env=env)
    except (OSError, subprocess.SubprocessError):
        return None, None
    return rev.stdout.strip() or None, (bool(st.stdout.strip()) if st.returncode == 0 else None)


def default_model(name: str) -> Path:
    """models/<name> of the package."""
    from placard_discovery.paths import data_path
    return data_path("models", name)


def model_paths(detector: Optional[PathLike] = None, verifier: Optional[PathLike] = "default",
                segmenter: Optional[PathLike] = None, use_detector: bool = True,
                use_segmenter: bool = True) -> Dict[str, Path]:
    """The model files a run loads, by their default names: the detector's weights (None:
    models/detector.pt), its verifier ("default": models/verifier.pt; None or "none": no
    verifier) and the segmenter (None: models/segmenter.pt); ``use_detector`` /
    ``use_segmenter`` false leave those out (oracle detector; FE never scans)."""
    out: Dict[str, Path] = {}
    if use_detector:
        out["detector.pt"] = Path(detector) if detector else default_model("detector.pt")
        if verifier is not None and str(verifier).lower() != "none":
            out["verifier.pt"] = default_model("verifier.pt") if str(verifier) == "default" else Path(verifier)
    if use_segmenter:
        out["segmenter.pt"] = Path(segmenter) if segmenter else default_model("segmenter.pt")
    return out


def _shown(path: Path) -> str:
    """A path relative to the source tree when inside it, else absolute."""
    from placard_discovery.paths import SOURCE_ROOT
    p = path.resolve()
    try:
        return str(p.relative_to(SOURCE_ROOT))
    except ValueError:
        return str(p)


def provenance(models: Optional[Mapping[str, PathLike]] = None,
               command: Optional[Sequence[str]] = None, root: Optional[PathLike] = None,
               git: Optional[Tuple[Optional[str], Optional[bool]]] = None) -> Dict:
    """The provenance record (module doc); ``models``: name -> path of the model files used
    (see :func:`model_paths`); ``command``: default ``sys.argv``; ``git``: the (revision,
    dirty) read when the work started (default: read now)."""
    rev, dirty = git_state(root) if git is None else git
    models = {k: Path(v) for k, v in (models or {}).items()}
    return {"git_revision": rev, "git_dirty": dirty,
            "models": {k: file_sha256(p) for k, p in models.items()},
            "model_paths": {k: _shown(p) for k, p in models.items()},
            "created": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
            "command": list(sys.argv if command is None else command)}


def describe(prov: Optional[Mapping]) -> str:
    """One line for a report: revision (dirty), model hashes (12 hex digits)."""
    if not prov:
        return "revision: not recorded"
    rev = prov.get("git_revision")
    text = f"revision {rev[:12]}" if rev else "revision: not a git checkout"
    if prov.get("git_dirty"):
        text += " (with uncommitted changes)"
    models = prov.get("models") or {}
    if models:
        text += "; models " + ", ".join(f"{k} {(v or 'missing')[:12]}" for k, v in sorted(models.items()))
    return text
