"""The paper's placard metrics with an optimal assignment."""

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
