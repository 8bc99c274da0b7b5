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
        m = json.loads((out / s / "seed_0" / "metrics.json").read_text())
        assert 0 < m["explored_fraction"] <= 1 and m["reachable_m2"] > 10
        assert m["provenance"]["git_revision"] == summary["provenance"]["git_revision"]
        assert "detector.pt" not in m["provenance"]["models"]        # oracle boxes: no detector
        assert ("segmenter.pt" in m["provenance"]["models"]) == (s == "ife")
    # one trial: no spread (n/a, not 0); the revision and the explored floor are shown
    assert summary["strategies"]["ife"]["tpr"]["std"] is None
    assert "± n/a" in report and "± 0.00" not in report
    assert "reachable floor seen" in report and "floor seen %" in report
    assert summary["provenance"]["command"][1:3] == ["evaluate", "--world"]
    rev = summary["provenance"]["git_revision"]
    assert (f"revision {rev[:12]}" if rev else "not a git checkout") in report
    assert (out / "map.png").stat().st_size > 0 and (out / "timeline.png").stat().st_size > 0


def test_evaluate_rejects_an_unknown_strategy(tmp_path):
    r = subprocess.run([sys.executable, "-m", "placard_discovery.cli", "evaluate", "--strategies", "ife,xx",
                        "--out", str(tmp_path)], capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and "xx" in r.stderr


def test_evaluate_refuses_a_folder_of_another_cameras_trials(tmp_path, capsys):
    from placard_discovery.cli import main
    folder = tmp_path / "fe" / "seed_0"
    folder.mkdir(parents=True)
    (folder / "metrics.json").write_text(json.dumps({"seed": 0, "camera": {"model": "realistic"}}))
    assert main(["evaluate", "--world", "office_small", "--strategies", "fe", "--trials", "1",
                 "--out", str(tmp_path), "--no-progress"]) == 2
    assert "realistic camera, not the ideal" in capsys.readouterr().err
