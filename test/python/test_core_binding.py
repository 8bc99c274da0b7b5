"""The pybind11 module placard_discovery._core and its grid type."""

import numpy as np
import pytest

from placard_discovery import _core


def test_grid_round_trips_through_numpy():
    cells = np.full((4, 6), -1, dtype=np.int8)
    cells[1, 2] = 100
    g = _core.Grid2D(cells, 0.05, -1.0, 2.0)
    assert (g.width, g.height) == (6, 4)
    assert np.array_equal(g.to_array(), cells)
    assert g.world_to_cell(-0.875, 2.075) == (2, 1)
    assert g.world_to_cell(5.0, 5.0) is None
    assert g.cell_to_world(2, 1) == pytest.approx((-0.875, 2.075))


def test_changed_box():
    a = np.zeros((5, 5), dtype=np.int8)
    b = a.copy()
    b[3, 1] = 100
    b[4, 2] = -1
    box = _core.changed_box(_core.Grid2D(a, 0.05), _core.Grid2D(b, 0.05))
    assert (box.x0, box.y0, box.x1, box.y1) == (1, 3, 2, 4)
    assert _core.changed_box(_core.Grid2D(a, 0.05), _core.Grid2D(a, 0.05)).empty()
    with pytest.raises(ValueError):
        _core.changed_box(_core.Grid2D(a, 0.05), _core.Grid2D(a[:4], 0.05))


def test_rejects_non_2d_cells():
    with pytest.raises(ValueError):
        _core.Grid2D(np.zeros(5, dtype=np.int8), 0.05)
