"""placard-discovery evaluate: trials in spawned worker processes, summary and report."""

import json
import subprocess
import sys


def test_evaluate_runs_trials_in_workers_and_writes_summary_and_report(tmp_path):
    out = tmp_path / "eval"
    r = subprocess.run([sys.executable, "-m", "placard_discovery.cli", "evaluate", "--world", "office_small",
                        "--strategies", "ife,fe", "--trials", "1", "--jobs", "2", "--detector", "oracle",
                        "--time-limit", "15", "--out", str(out), "--no-progress"],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr[-3000:]
    summary = json.loads((out / "summary.json").read_text())
    assert set(summary["strategies"]) == {"ife", "fe"}
    assert summary["strategies"]["ife"]["runtime_s"]["mean"] > 0
    report = (out / "report.md").read_text()
    assert "Table 1: wall coverage" in report and "Table 2: placard discovery" in report
    for s in ("ife", "fe"):
        assert (out / s / "seed_0" / "metrics.json").exists()
    assert (out / "map.png").stat().st_size > 0 and (out / "timeline.png").stat().st_size > 0


def test_evaluate_rejects_an_unknown_strategy(tmp_path):
    r = subprocess.run([sys.executable, "-m", "placard_discovery.cli", "evaluate", "--strategies", "ife,xx",
                        "--out", str(tmp_path)], capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and "xx" in r.stderr
