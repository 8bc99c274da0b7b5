"""The paper's placard metrics with an optimal assignment."""

import numpy as np
import pytest

from placard_discovery.evaluation.metrics import score_placards

GT = [((0, 0, 1.5), "3.404"), ((5, 0, 1.5), "3.406"), ((10, 0, 1.5), "3.408")]


def test_tp_fp_fn_and_reading_errors():
    reg = [((0.1, 0, 1.5), "3.404"), ((5.3, 0, 1.5), "3.4O6"), ((20, 0, 1.5), "EXIT")]
    s = score_placards(reg, GT)
    assert (s.tp, s.fp, s.fn) == (2, 1, 1)
    assert s.tpr == pytest.approx(2 / 3)
    assert s.read_err == pytest.approx(0.5)
    assert s.loc_err_m == pytest.approx(0.2)


def test_two_registrations_of_one_placard_are_one_tp_one_fp():
    reg = [((0.4, 0, 1.5), "3.404"), ((0.05, 0, 1.5), "3.404")]
    s = score_placards(reg, GT)
    assert (s.tp, s.fp) == (1, 1)
    assert s.matches[0].registered == 1   # the closer one


def test_assignment_beats_greedy():
    gt = [((0, 0, 0), "a"), ((0.6, 0, 0), "b")]
    reg = [((0.3, 0, 0), "a"), ((-0.1, 0, 0), "a")]  # greedy would give reg0->gt0 and lose gt1?
    s = score_placards(reg, gt)
    assert s.tp == 2


def test_empty_inputs():
    assert score_placards([], GT).fn == 3
    assert score_placards([((0, 0, 0), "x")], []).fp == 1


# ---------------------------------------------------------------- spreads over trials
def test_summary_spreads_are_sample_standard_deviations():
    import numpy as np

    from placard_discovery.evaluation.trials import _ms, summarize
    trials = [{"tpr": 0.76, "tp": 19, "ended": "finished", "collided": False},
              {"tpr": 0.84, "tp": 21, "ended": "finished", "collided": False},
              {"tpr": 0.76, "tp": 19, "ended": "finished", "collided": False}]
    s = summarize(trials)
    assert set(s) == {"tpr", "tp"}                       # numbers only, no bools or text
    assert s["tp"]["mean"] == pytest.approx(59 / 3, abs=1e-4) and s["tp"]["n"] == 3
    assert s["tp"]["std"] == pytest.approx(np.std([19, 21, 19], ddof=1), abs=1e-4)
    assert s["tp"]["std"] == pytest.approx(1.1547, abs=1e-4)   # not the population's 0.9428
    assert _ms({"strategies": {"wd": s}}, "wd", "tpr") == "0.79 ± 0.05"


def test_a_single_trial_has_no_spread():
    from placard_discovery.evaluation.trials import _ms, main_table, summarize
    s = summarize([{"tpr": 1.0, "runtime_s": 1734.0}])
    assert s["tpr"] == {"mean": 1.0, "std": None, "n": 1}
    assert _ms({"strategies": {"ife": s}}, "ife", "tpr") == "1.00 ± n/a"
    assert _ms({"strategies": {"ife": s}}, "ife", "fp") == "–"
    assert "ife" in main_table({"strategies": {"ife": s}})


def test_placard_fates_say_where_each_missed_placard_was_lost():
    from placard_discovery.evaluation.metrics import placard_fates
    gt = [((0, 0, 1.5), "2.101"), ((5, 0, 1.5), "2.102"), ((10, 0, 1.5), "2.103"),
          ((15, 0, 1.5), "2.104"), ((20, 0, 1.5), "2.105"), ((25, 0, 1.5), "2.106"),
          ((30, 0, 1.5), "2.107"), ((35, 0, 1.5), "2.108")]
    registered = [((0.02, 0, 1.5), "2.101"), ((5.0, 0.03, 1.5), "2.1O2")]
    scores = score_placards(registered, gt)
    attempts = [{"position": [10.2, 0.1], "count": 1, "searches": 0, "scanned": True},
                {"position": [15.3, 0.0], "count": 2, "searches": 1, "scanned": False},
                {"position": [19.6, 0.2], "count": 0, "searches": 3, "scanned": False},
                {"position": [40.0, 0.0], "count": 1, "searches": 0, "scanned": True},
                {"position": [25.1, 0.0], "count": 0, "searches": 0, "scanned": False,
                 "far_only": True}]   # seen from afar only: not an attempt
    detected = [False] * 5 + [True, False, False]
    seen = [True] * 7 + [False]
    fates = placard_fates(scores, [p for p, _ in gt], attempts, detected, seen)
    assert fates == ["found", "misread", "scanned_not_read", "drive_failed", "no_viewpoint",
                     "detected_not_attempted", "seen_not_detected", "never_seen"]
    # no strategy attempts (FE): only what the camera and the detector did
    assert placard_fates(score_placards([], gt), [p for p, _ in gt], [], detected, seen)[4:] == \
        ["seen_not_detected", "detected_not_attempted", "seen_not_detected", "never_seen"]


def test_a_trial_record_scores_a_run_without_a_strategy(tmp_path):
    """The ROS evaluator's use: the truth of the graph in place of the simulator, no
    strategy or explorer stats; the metrics and files are the runner's."""
    import json
    import math
    from types import SimpleNamespace

    from placard_discovery.evaluation.trial_record import TrialRecord
    from placard_discovery.records import Detection
    from placard_discovery.sim.simulator import CameraConfig, RobotConfig
    from placard_discovery.world.io import load_world

    world = load_world("office_small")
    target = world.placards[0]
    # stand 1.5 m in front of the first placard, facing it
    x, y = target.centre[0] + 1.5 * target.normal[0], target.centre[1] + 1.5 * target.normal[1]
    yaw = math.atan2(-target.normal[1], -target.normal[0])
    truth = SimpleNamespace(time=0.0, pose=(x, y, yaw), camera=CameraConfig(), robot=RobotConfig())
    record = TrialRecord(world, truth, str(tmp_path))
    from placard_discovery.sim.simulator import Simulator
    with Simulator(world, seed=0, start=(x, y, yaw)) as sim:
        frame = sim.render()
        T, K = frame.T_map_camera, frame.K
    record.view(SimpleNamespace(T_map_camera=T), active=False)
    P = np.linalg.inv(T) @ np.append(target.centre, 1.0)
    u, v = (K @ P[:3])[:2] / P[2]
    record.detections(SimpleNamespace(T_map_camera=T, K=K), [Detection(u - 20, v - 8, u + 20, v + 8, 0.9)])
    record.pose(0)
    record.log("exploring")
    assert (tmp_path / "run.log").read_text() == "[      0.0] exploring\n"   # kept as it goes: a killed run has it
    truth.time = 10.0
    m = record.finish({"world": world.name, "strategy": "ife", "seed": 0, "runtime_s": 10.0, "wall_s": 1.0,
                       "rtf": 10.0, "n_interrupts": 0, "collisions": 0},
                      [(target.centre, target.text)])
    assert m["tp"] == 1 and "exploration" not in m and m["placards"][0]["fate"] == "found"
    assert set(m["placard_fates"]) <= {"found", "seen_not_detected", "never_seen", "detected_not_attempted"}
    assert json.loads((tmp_path / "metrics.json").read_text())["tp"] == 1
    assert (tmp_path / "run.log").exists() and (tmp_path / "trajectory.csv").read_text().startswith("t,x,y,yaw")


def test_a_collision_is_logged_with_what_the_robot_map_held_and_pictured(tmp_path):
    from types import SimpleNamespace

    from placard_discovery import _core
    from placard_discovery.evaluation.trial_record import TrialRecord
    from placard_discovery.sim.simulator import CameraConfig, RobotConfig
    from placard_discovery.world.io import load_world

    world = load_world("office_small")
    rows, cols = np.nonzero(world.grid >= 100)
    r, c = rows[len(rows) // 2], cols[len(cols) // 2]       # against a true wall cell
    x = world.origin[0] + (c + 0.5) * world.resolution
    y = world.origin[1] + (r + 0.5) * world.resolution + 0.2
    truth = SimpleNamespace(time=5.0, pose=(x, y, 0.0), camera=CameraConfig(), robot=RobotConfig())
    record = TrialRecord(world, truth, str(tmp_path))
    record.pose(0)
    cells = np.full(world.grid.shape, -1, np.int8)           # the robot mapped nothing
    grid = _core.Grid2D(cells, world.resolution, world.origin[0], world.origin[1])
    record.collision(0.1, 0.3, grid, "explorer", path=np.array([[x - 1, y], [x, y], [x + 1, y]]))
    event = record.collision_events[0]
    held = event["wall_cells_in_robot_map"]
    assert held["unknown"] >= 1 and held["free"] == 0 and held["occupied"] == 0
    assert (tmp_path / "collisions" / "collision_01.png").stat().st_size > 1000
    assert "collision at" in record.log_lines[-1]
