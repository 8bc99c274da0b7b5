"""mapping.map_files: the map as map_saver writes it and map_server reads it (trinary)."""

import numpy as np
import pytest
import yaml

from placard_discovery import _core
from placard_discovery.mapping.map_files import MapFileError, load_map, save_map


def test_save_and_load_keep_free_occupied_and_unknown(tmp_path):
    cells = np.full((40, 60), -1, np.int8)
    cells[5:30, 5:50] = 0
    cells[5, 5:50] = 100
    cells[12, 20] = 70            # a cost >= 50: occupied
    grid = _core.Grid2D(cells, 0.05, -1.5, 2.25)
    path = save_map(grid, str(tmp_path / "occupancy"))
    doc = yaml.safe_load(open(path))
    assert doc["image"] == "occupancy.pgm" and doc["origin"] == [-1.5, 2.25, 0.0] and doc["mode"] == "trinary"
    back = load_map(path)
    assert (back.width, back.height, back.resolution, back.origin_x, back.origin_y) == (60, 40, 0.05, -1.5, 2.25)
    want = np.where(cells >= 50, 100, cells)
    assert np.array_equal(back.to_array(), want)   # row 0 at the bottom both ways


def test_a_bad_map_file_names_the_field(tmp_path):
    save_map(_core.Grid2D(np.zeros((4, 4), np.int8), 0.05, 0.0, 0.0), str(tmp_path / "m"))
    doc = yaml.safe_load(open(tmp_path / "m.yaml"))
    for key, value, field in [("resolution", -1, "resolution"), ("origin", [0, 0], "origin"),
                              ("origin", [0, 0, 0.5], "origin"), ("image", "missing.pgm", "image"),
                              ("negate", "x", "negate")]:
        bad = dict(doc, **{key: value})
        (tmp_path / "bad.yaml").write_text(yaml.safe_dump(bad))
        with pytest.raises(MapFileError, match=field):
            load_map(tmp_path / "bad.yaml")
    with pytest.raises(MapFileError, match="cannot read"):
        load_map(tmp_path / "none.yaml")
