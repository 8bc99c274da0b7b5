"""Worlds: the format's validation, the GDC importer, the procedural generator."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from placard_discovery.world import WALL, FREE, WorldError, load_world, save_world
from placard_discovery.world.map_import import import_map, room_text
from placard_discovery.world.procedural import generate_office

GDC = Path(__file__).resolve().parents[3] / "shared" / "data" / "gdc"  # ../shared beside the repo
# the installed entry point's way in (``python -m placard_discovery.cli`` would run a second
# copy of the module as __main__, whose UsageError is another class)
CLI = [sys.executable, "-c", "import sys; from placard_discovery.cli import main; sys.exit(main())"]


def test_room_text_from_door_names():
    assert room_text("d3_414b1") == "3.414B"
    assert room_text("d3_404") == "3.404"
    assert room_text("d2_702_north") == "2.702"
    assert room_text("d4_710a2") == "4.710A"
    assert room_text("d2_elev_east") is None


@pytest.mark.parametrize("name,n_doors", [("gdc_3ne", 25), ("gdc_2", 11), ("gdc_4", 18)])
def test_shipped_gdc_worlds(name, n_doors):
    w = load_world(name)
    assert w.grid.dtype == np.int8 and set(np.unique(w.grid)) <= {WALL, FREE}
    assert len(w.doors) == n_doors
    rooms = [d for d in w.doors if d.room]
    missing = {d.name for d in rooms} - {p.door for p in w.placards}
    # d4_400 of the SLAM map of floor 4 is a line across an open corridor: no wall beside it
    assert missing <= {"d4_400"}
    assert len(w.placards) == len(rooms) - len(missing)
    assert len(w.distractors) >= len(w.placards) / 2
    assert "University of Texas at Austin" in w.license
    assert w.is_free(*w.start[:2])
    for p in w.placards:
        assert abs(p.centre[2] - 1.5) < 1e-6
        assert abs(p.normal[2]) < 1e-9
        # on a wall: wall within 6 cm behind its width (SLAM walls are ragged), free in front
        corners = p.corners()
        behind = [c[:2] - p.normal[:2] * k for c in (corners[0], p.centre, corners[1])
                  for k in (0.02, 0.04, 0.06)]
        assert any(not w.is_free(*q) for q in behind), p
        assert w.is_free(*(p.centre[:2] + p.normal[:2] * 0.05)), p
        assert np.allclose(np.linalg.norm(corners[1] - corners[0]), 0.151)
        assert np.allclose(np.linalg.norm(corners[0] - corners[3]), 0.051)
    texts = {p.text for p in w.placards}
    if name == "gdc_3ne":
        assert {"3.414B", "3.404", "3.516A"} <= texts


def test_placard_is_on_the_corridor_side_beside_its_door():
    w = load_world("gdc_3ne")
    doors = {d.name: d for d in w.doors}
    for p in w.placards:
        d = doors[p.door]
        mid = (d.p1 + d.p2) / 2
        # on the corridor side of the door line, near the door
        assert np.dot(p.centre[:2] - mid, d.corridor_normal) > -0.05
        assert np.linalg.norm(p.centre[:2] - mid) < 1.8
        assert np.dot(p.normal[:2], d.corridor_normal) > 0.99


@pytest.mark.skipif(not (GDC / "simulation_3ne").is_dir(), reason="no ../shared/data/gdc")
def test_import_keep_doors_keeps_more_wall():
    a = import_map(GDC / "simulation_3ne/3ne.yaml", GDC / "simulation_3ne/doors.yaml", "a")
    b = import_map(GDC / "simulation_3ne/3ne.yaml", GDC / "simulation_3ne/doors.yaml", "b",
                   keep_doors=True)
    assert (b.grid == WALL).sum() >= (a.grid == WALL).sum()


def test_save_load_round_trip(tmp_path):
    w = generate_office("t", seed=3)
    save_world(w, tmp_path / "t.yaml")
    w2 = load_world(tmp_path / "t.yaml")
    assert np.array_equal(w.grid, w2.grid)
    assert [p.text for p in w.placards] == [p.text for p in w2.placards]
    for p, q in zip(w.placards, w2.placards):
        assert np.allclose(p.centre, q.centre, atol=1e-4)
    assert len(w2.distractors) == len(w.distractors)


def test_generator_is_seeded_and_office_small_fits():
    a, b, c = generate_office(seed=5), generate_office(seed=5), generate_office(seed=6)
    assert np.array_equal(a.grid, b.grid) and [p.text for p in a.placards] == [p.text for p in b.placards]
    assert not np.array_equal(a.grid, c.grid)
    w = load_world("office_small")
    x0, y0, x1, y1 = w.extent
    assert x1 - x0 <= 20.0 + 1e-6 and y1 - y0 <= 15.0 + 1e-6
    assert len(w.placards) >= 6
    assert len(w.distractors) >= len(w.placards) / 2
    assert len({d.kind for d in w.distractors}) >= 3


def test_ragged_copy_is_a_rotated_slam_like_map_with_its_placards():
    from placard_discovery.world.ragged import ragged_copy
    w = generate_office("o", seed=5, width_m=20, height_m=14)
    r, r2 = ragged_copy(w, seed=5), ragged_copy(w, seed=5)
    assert np.array_equal(r.grid, r2.grid)                       # seeded
    theta = np.radians(r.meta["ragged"]["rotation_deg"])
    assert 1.0 <= abs(np.degrees(theta)) <= 12.0
    # every door of the plan keeps its room, rotated with the building, its opening free
    assert [d.room for d in r.doors] == [d.room for d in w.doors]
    for a, b in zip(w.doors, r.doors):
        assert np.isclose(np.linalg.norm(b.p2 - b.p1), np.linalg.norm(a.p2 - a.p1))
        n = np.array([np.cos(theta) * a.corridor_normal[0] - np.sin(theta) * a.corridor_normal[1],
                      np.sin(theta) * a.corridor_normal[0] + np.cos(theta) * a.corridor_normal[1]])
        assert np.allclose(b.corridor_normal, n, atol=1e-4)   # meta keeps the angle to 1e-3 deg
        assert r.is_free(*((b.p1 + b.p2) / 2))
    # most placards found a wall again, flat on it (wall within 8 cm behind the centre)
    assert len(r.placards) >= 0.8 * len(w.placards)
    for p in r.placards:
        behind = [p.centre[:2] - p.normal[:2] * d for d in np.arange(0.0, 0.081, 0.01)]
        assert any(not r.is_free(*q) for q in behind), p.text
        assert r.is_free(*(p.centre[:2] + p.normal[:2] * 0.1)), p.text
    assert r.is_free(*r.start[:2])
    # a straight wall became many short faces: far more corners (2 x 2 windows with one or
    # three wall cells) on the boundary
    def corners(g):
        wall = (g == WALL).astype(np.int8)
        k = wall[:-1, :-1] + wall[1:, :-1] + wall[:-1, 1:] + wall[1:, 1:]
        return int(np.sum((k == 1) | (k == 3)))
    assert corners(r.grid) > 5 * corners(w.grid)


def _write(tmp_path, doc):
    p = tmp_path / "w.yaml"
    p.write_text(yaml.safe_dump(doc))
    return p


def _valid_doc():
    return {"format": "placard_discovery_world", "version": 1, "name": "seg",
            "walls": {"segments": [[0, 0, 5, 0], [5, 0, 5, 4], [5, 4, 0, 4], [0, 4, 0, 0]],
                      "thickness": 0.1, "bounds": [-0.5, -0.5, 5.5, 4.5]},
            "start": [2.5, 2.0, 0.0],
            "placards": [{"id": "p0", "text": "1.101", "centre": [2.5, 0.06, 1.5],
                          "normal": [0, 1, 0]}]}


def test_segment_walls_load(tmp_path):
    w = load_world(_write(tmp_path, _valid_doc()))
    assert w.grid.shape == (100, 120)
    assert not w.is_free(2.5, 0.0) and w.is_free(2.5, 2.0)


@pytest.mark.parametrize("mutate,field", [
    (lambda d: d.pop("walls"), "walls"),
    (lambda d: d["placards"][0].update(normal=[0, 0]), "placards[0].normal"),
    (lambda d: d["placards"][0].update(centre="here"), "placards[0].centre"),
    (lambda d: d["placards"][0].pop("text"), "placards[0].text"),
    (lambda d: d.update(start=[-3, -3, 0]), "start"),
    (lambda d: d.update(version=7), "version"),
    (lambda d: d.update(role="production"), "role"),
    (lambda d: d.update(role=["test"]), "role"),
    (lambda d: d.update(distractors=[{"id": "x", "kind": "ufo", "centre": [0, 0, 1],
                                      "normal": [1, 0, 0], "size": [1, 1]}]), "distractors[0].kind"),
])
def test_bad_world_names_the_field(tmp_path, mutate, field):
    doc = _valid_doc()
    mutate(doc)
    path = _write(tmp_path, doc)
    with pytest.raises(WorldError) as e:
        load_world(path)
    assert f"field '{field}'" in str(e.value)
    r = subprocess.run([*CLI, "world", "check", str(path)],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and f"field '{field}'" in r.stderr


def test_role_is_optional_and_kept(tmp_path):
    doc = _valid_doc()
    w = load_world(_write(tmp_path, doc))
    assert w.role is None                      # a user's own file: unassigned
    r = subprocess.run([*CLI, "world", "check", str(tmp_path / "w.yaml")],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 0 and "role unassigned" in r.stdout
    w.role = "training"
    save_world(w, tmp_path / "r.yaml")
    assert load_world(tmp_path / "r.yaml").role == "training"
    assert (tmp_path / "r.yaml").read_text().splitlines()[3] == "role: training"


def test_world_show_writes_a_picture(tmp_path):
    out = tmp_path / "map.png"
    r = subprocess.run([*CLI, "world", "show",
                        "office_small", "--out", str(out)], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    import cv2
    img = cv2.imread(str(out))
    assert img is not None and img.shape[0] > 300


def test_world_generate_ragged_writes_a_rotated_world(tmp_path):
    out = tmp_path / "r.yaml"
    r = subprocess.run([*CLI, "world", "generate", "--out", str(out), "--seed", "4", "--ragged"],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    w = load_world(out)
    assert len(w.placards) >= 5
    # the building is rotated: no placard faces along a grid axis
    assert all(np.abs(p.normal[:2]).min() > np.sin(np.radians(0.9)) for p in w.placards)
