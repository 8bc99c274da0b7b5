"""The test-table command: which worlds it takes, its rows and targets, its refusals."""

import pytest

from placard_discovery.evaluation import test_table as tt


def test_worlds_with_role_reads_the_headers(tmp_path):
    (tmp_path / "a.yaml").write_text("format: placard_discovery_world\nname: a\nrole: test\n")
    (tmp_path / "b.yaml").write_text("format: placard_discovery_world\nname: b\nrole: development\n")
    (tmp_path / "c.yaml").write_text("name: c\n")
    (tmp_path / "d.yaml").write_text(": not yaml: [\n")
    assert tt.worlds_with_role("test", tmp_path) == ["a"]
    assert tt.worlds_with_role("development", tmp_path) == ["b"]
    # the package's own worlds: gdc_4 is a test world, gdc_3ne is not
    assert "gdc_4" in tt.worlds_with_role("test") and "gdc_3ne" not in tt.worlds_with_role("test")


class _World:
    name, role = "w", "test"
    placards = [object()] * 10


def _m(seed, **kw):
    m = {"seed": seed, "tp": 10, "explored_fraction": 0.97, "tpr": 1.0, "fp": 0, "read_err": 0.0,
         "loc_err_m": 0.02, "runtime_s": 1000.0, "rtf": 8.0, "collisions": 0, "reachable_m2": 1600.0,
         "placard_fates": {"found": 10}, "exploration": {"reason": "no frontier left"}}
    m.update(kw)
    return m


def test_a_row_meets_or_misses_each_target():
    res = {"ife": [_m(0), _m(1, tp=9, tpr=0.9, collisions=2,
                              placard_fates={"found": 9, "drive_failed": 1}), _m(2)],
           "fe": [_m(0, explored_fraction=0.90), _m(1, explored_fraction=0.92), _m(2)]}
    row = tt.world_row(_World(), res)
    assert row["tpr"] == pytest.approx(0.9667, abs=1e-4) and not row["met"]["tpr"]
    assert row["collisions_total"] == 2 and not row["met"]["collisions_total"]
    assert row["met"]["explored_fraction"] and row["met"]["fp"] and row["met"]["loc_err_m"]
    assert row["missed_fates"] == {"drive_failed": 1}
    assert not row["met"]["fe_same_floor"]          # 0.97 against 0.93
    md = tt.table_markdown({"worlds": [row], "trials": 3, "provenance": None})
    assert "| w | test | 10 |" in md and "✗" in md and "1 drive failed" in md


def test_the_command_refuses_worlds_of_another_role(tmp_path):
    from placard_discovery.cli import main
    assert main(["test-table", "--out", str(tmp_path), "--worlds", "gdc_3ne"]) == 2
    assert main(["test-table", "--out", str(tmp_path), "--strategies", "xx"]) == 2


def test_a_finished_trial_is_reused_only_with_its_camera(tmp_path, capsys):
    import json

    from placard_discovery.cli import main
    from placard_discovery.discovery.run_config import RunConfig
    from placard_discovery.evaluation.trials import TrialFolderError, _trial
    folder = tmp_path / "floor_t1" / "ife" / "seed_0"
    folder.mkdir(parents=True)
    (folder / "metrics.json").write_text(json.dumps({"seed": 0, "tp": 3, "camera": {"model": "ideal"}}))
    assert _trial((RunConfig(camera="ideal", out_dir=str(folder)), False))["tp"] == 3
    with pytest.raises(TrialFolderError, match="ideal camera, not the realistic"):
        _trial((RunConfig(camera="realistic", out_dir=str(folder)), False))
    # the command refuses the folder before it runs any trial
    assert main(["test-table", "--out", str(tmp_path), "--worlds", "floor_t1", "--camera", "realistic",
                 "--allow-dirty", "--no-progress"]) == 2
    assert "ideal camera, not the realistic" in capsys.readouterr().err
    md = tt.table_markdown({"worlds": [], "trials": 1, "camera": "realistic", "provenance": None})
    assert "realistic camera" in md
