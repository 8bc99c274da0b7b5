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
