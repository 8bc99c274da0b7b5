"""EWFD vs WFD: the same frontier set after every update of random update
sequences and of a recorded exploration of a GDC world; the FrontierDetector wrapper."""

import numpy as np
import pytest

from placard_discovery import _core
from placard_discovery.exploration.ewfd import FrontierDetector, changed_box


def _random_sequence(rng, h, w, steps):
    """Updates (box, new cells, robot cell) of a random map history: known areas grow,
    obstacles appear (walls right across the map, too), cells turn free or unknown again,
    the robot moves, sometimes into another free region or off the free space."""
    cells = np.full((h, w), -1, np.int8)
    rx, ry = int(rng.integers(w)), int(rng.integers(h))
    for _ in range(steps):
        op = rng.choice(["reveal", "obstacle", "free", "unknown", "wall", "none"],
                        p=[.4, .2, .15, .05, .1, .1])
        x0, y0 = int(rng.integers(w)), int(rng.integers(h))
        x1, y1 = min(w, x0 + int(rng.integers(1, 15))), min(h, y0 + int(rng.integers(1, 15)))
        patch = cells[y0:y1, x0:x1].copy()
        if op == "reveal":
            patch[:] = np.where(rng.random(patch.shape) < 0.85, 0, 100)
        elif op == "obstacle":
            patch[rng.random(patch.shape) < 0.5] = 100
        elif op == "free":
            patch[rng.random(patch.shape) < 0.7] = 0
        elif op == "unknown":
            patch[rng.random(patch.shape) < 0.5] = -1
        elif op == "wall":  # a wall across the map, maybe with a one-cell gap
            if rng.random() < 0.5:
                x0, x1, y1 = 0, w, y0 + 1
                patch = np.full((1, w), 100, np.int8)
            else:
                y0, y1, x1 = 0, h, x0 + 1
                patch = np.full((h, 1), 100, np.int8)
            if rng.random() < 0.3:
                patch.flat[int(rng.integers(patch.size))] = 0
        cells[y0:y1, x0:x1] = patch
        if rng.random() < 0.3:
            free = np.argwhere(cells == 0)
            if len(free) and rng.random() < 0.8:
                ry, rx = map(int, free[rng.integers(len(free))])
            else:
                rx, ry = int(rng.integers(w)), int(rng.integers(h))
        yield x0, y0, patch, rx, ry


def test_ewfd_equals_wfd_after_every_random_update():
    rng = np.random.default_rng(5)
    updates = full = 0
    for _ in range(300):
        h, w = (int(v) for v in rng.integers(4, 50, size=2))
        grid = _core.Grid2D(np.full((h, w), -1, np.int8), 0.05)
        ewfd, wfd = _core.ExpandingWavefrontFrontierDetector(), _core.WavefrontFrontierDetector()
        for x0, y0, patch, rx, ry in _random_sequence(rng, h, w, 50):
            box = _core.patch_grid(grid, x0, y0, patch)
            if rng.random() < 0.2:  # a box larger than the change is fine too
                box = box.grown(int(rng.integers(0, 4)), w, h)
            ewfd.update(grid, box, rx, ry)
            wfd.update(grid, rx, ry)
            assert np.array_equal(ewfd.frontier(), wfd.frontier()), (h, w, x0, y0, patch.shape)
            updates += 1
            full += ewfd.last_update_full
    assert updates == 300 * 50
    assert full < updates / 2  # most updates were incremental


def test_comparison_catches_a_detector_that_misses_changes():
    # The equality check above is not vacuous: an EWFD told a wrong (empty) box diverges.
    rng = np.random.default_rng(1)
    grid = _core.Grid2D(np.full((30, 30), -1, np.int8), 0.05)
    ewfd, wfd = _core.ExpandingWavefrontFrontierDetector(), _core.WavefrontFrontierDetector()
    differed = 0
    for i, (x0, y0, patch, rx, ry) in enumerate(_random_sequence(rng, 30, 30, 60)):
        box = _core.patch_grid(grid, x0, y0, patch)
        ewfd.update(grid, box if i < 3 else _core.CellBox(), rx, ry)
        wfd.update(grid, rx, ry)
        differed += not np.array_equal(ewfd.frontier(), wfd.frontier())
    assert differed > 0


@pytest.fixture(scope="module")
def gdc_exploration():
    from placard_discovery.exploration.replay import load_ground_truth, record_exploration
    try:
        cells, res, origin, start, _ = load_ground_truth("gdc_4")
    except ValueError as e:
        pytest.skip(str(e))
    return record_exploration(cells, res, origin, start, max_updates=600)


def test_ewfd_equals_wfd_on_a_recorded_gdc_exploration(gdc_exploration):
    rec = gdc_exploration
    assert len(rec.updates) >= 600 and rec.goals > 20
    grid = _core.Grid2D(np.full(rec.shape, -1, np.int8), rec.resolution, *rec.origin)
    ewfd, wfd = _core.ExpandingWavefrontFrontierDetector(), _core.WavefrontFrontierDetector()
    searched_e = searched_w = 0
    for i, u in enumerate(rec.updates):
        box = _core.patch_grid(grid, u.x0, u.y0, u.patch)
        rx, ry = grid.world_to_cell(u.robot_x, u.robot_y)
        ewfd.update(grid, box, rx, ry)
        wfd.update(grid, rx, ry)
        assert np.array_equal(ewfd.frontier(), wfd.frontier()), f"update {i}"
        assert ewfd.last_update_full == (i == 0)  # only the first update searches everything
        if i > 0:
            searched_e += ewfd.searched_cells
            searched_w += wfd.searched_cells
    assert len(wfd.frontier()) > 100
    assert searched_e * 10 < searched_w  # the point of EWFD: far less searching


def test_frontier_detector_diffs_full_maps_and_takes_patches():
    cells = np.full((20, 30), -1, np.int8)
    cells[5:15, 5:15] = 0
    for kind in ("ewfd", "wfd"):
        d = FrontierDetector(kind)
        d.set_map(cells, 0.1, -1.0, -1.0)
        d.set_robot(-1.0 + 10 * 0.1 + 0.05, -1.0 + 10 * 0.1 + 0.05)  # cell (10, 10)
        assert d.robot_cell() == (10, 10)
        assert d.frontier().size == 36  # the ring of the 10 x 10 room
        (blob,) = d.blobs(10)
        assert blob.size == 36
        assert blob.centroid == pytest.approx((-1.0 + 10.0 * 0.1, -1.0 + 10.0 * 0.1))
        grown = cells.copy()
        grown[5:15, 15:25] = 0  # the room grows to the right
        d.set_map(grown, 0.1, -1.0, -1.0)
        assert d.frontier().size == 2 * 20 + 2 * 8
        d.apply_patch(25, 5, np.zeros((10, 5), np.int8))  # reaches the grid's right edge
        assert d.frontier().size == 2 * 25 + 8
        assert not d.blobs(100)
    assert changed_box(cells, grown) == (15, 5, 24, 14)
    assert changed_box(cells, cells) is None
    with pytest.raises(ValueError):
        FrontierDetector("bfs")
