"""The inflated costmap binding: placard_discovery._core.inflate / inflate_region."""

import numpy as np
import pytest

from placard_discovery import _core


def _grid(cells, resolution=0.05):
    return _core.Grid2D(np.asarray(cells, dtype=np.int8), resolution, -2.0, 1.0)


def test_wall_costs_fall_off_with_distance():
    cells = np.zeros((21, 40), dtype=np.int8)
    cells[:, 0] = 100  # a wall along the left edge
    small = _core.InflationParams(inscribed_radius=0.25, inflation_radius=0.55, cost_scaling_factor=10.0)
    costmap = _core.inflate(_grid(cells), small).to_array()
    row = costmap[10]
    assert row[0] == _core.LETHAL_COST
    assert (row[1:6] == _core.INSCRIBED_COST).all()      # within 0.25 m
    assert row[6] == int(98 * np.exp(-10 * 0.05))          # 0.30 m
    assert row[11] == int(98 * np.exp(-10 * 0.30))         # 0.55 m
    assert (row[12:] == 0).all()
    assert (np.diff(row.astype(int)) <= 0).all()


def test_matches_a_brute_force_euclidean_reference():
    rng = np.random.default_rng(3)
    cells = rng.choice(np.array([0, 100, -1], dtype=np.int8), size=(25, 31), p=[0.78, 0.02, 0.2])
    params = _core.InflationParams(inscribed_radius=0.1, inflation_radius=0.4,
                                   cost_scaling_factor=5.0, inflate_unknown=True)
    got = _core.inflate(_grid(cells), params).to_array()
    oy, ox = np.nonzero(cells == 100)
    yy, xx = np.mgrid[0:25, 0:31]
    d = np.sqrt(((yy[..., None] - oy) ** 2 + (xx[..., None] - ox) ** 2).min(axis=-1)) * 0.05
    cost = np.where(d <= 0.4, np.floor(98 * np.exp(-5.0 * (d - 0.1))), 0)
    cost = np.where(d <= 0.1 + 1e-9, 99, cost)
    cost = np.where(d == 0, 100, cost)
    want = np.where((cells == -1) & (cost == 0), -1, np.maximum(cells, cost))
    assert np.array_equal(got, want.astype(np.int8))


def test_region_update_equals_full_inflation():
    rng = np.random.default_rng(5)
    cells = np.zeros((60, 80), dtype=np.int8)
    cells[rng.random(cells.shape) < 0.01] = 100
    params = _core.InflationParams()
    costmap = _core.inflate(_grid(cells), params)
    cells[20:25, 30:33] = 100
    cells[40, 70] = -1
    box = _core.CellBox(30, 20, 70, 40)
    out = _core.inflate_region(_grid(cells), box, costmap, params)
    assert out.x0 <= 30 and out.x1 >= 70
    assert np.array_equal(costmap.to_array(), _core.inflate(_grid(cells), params).to_array())


def test_bad_parameters_raise():
    with pytest.raises(ValueError):
        _core.InflationParams(inscribed_radius=0.5, inflation_radius=0.3)
    with pytest.raises(ValueError):
        _core.InflationParams(cost_scaling_factor=-1.0)
    params = _core.InflationParams()
    params.lethal_threshold = 0
    with pytest.raises(ValueError):
        _core.inflate(_grid(np.zeros((3, 3))), params)
