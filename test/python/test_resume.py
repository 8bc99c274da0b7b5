"""A run killed mid-way and restarted with --resume keeps every placard registered before
the kill (the semantic map is written atomically after every change)."""

import os
import signal
import subprocess
import sys
import time

import yaml

from placard_discovery.discovery.semantic_map import SemanticMap


def _texts(path):
    with open(path) as f:
        return {(p["id"], p["text"]) for p in yaml.safe_load(f)["placards"]}


def test_kill_then_resume_keeps_registered_placards(tmp_path):
    out = tmp_path / "run"
    smap = out / "semantic_map.yaml"
    cmd = [sys.executable, "-m", "placard_discovery.cli", "run", "--world", "office_small",
           "--strategy", "ife", "--seed", "0", "--out", str(out), "--no-progress"]
    p = subprocess.Popen(cmd + ["--time-limit", "600"], stdout=subprocess.DEVNULL,
                         stderr=subprocess.DEVNULL, start_new_session=True)
    try:
        deadline = time.time() + 240
        while time.time() < deadline and p.poll() is None:
            if smap.exists() and len(_texts(smap)) >= 2:
                break
            time.sleep(0.2)
        assert p.poll() is None, "the run ended before registering two placards"
        os.killpg(p.pid, signal.SIGKILL)      # no chance to clean up
        p.wait(timeout=30)
    finally:
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGKILL)
    before = _texts(smap)
    assert len(before) >= 2
    SemanticMap.load(str(smap))               # the file is whole, not half-written

    r = subprocess.run(cmd + ["--resume", "--time-limit", "20"], capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, r.stderr[-2000:]
    after = _texts(smap)
    assert before <= after, f"lost {before - after}"
