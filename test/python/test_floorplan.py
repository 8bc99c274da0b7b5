"""The whole-floor generator (world.floorplan), the committed floors and world roles."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from placard_discovery.world import load_world
from placard_discovery.world.floorplan import (LAYOUTS, door_points, floor_stats, generate_floor,
                                               reachable_near, reserved_role)
from placard_discovery.world.model import ROLES
from placard_discovery.world.placement import robot_reachable

WORLDS = Path(__file__).resolve().parents[2] / "worlds"
FLOORS = {"floor_t1": 9001, "floor_t2": 9002, "floor_t3": 9003, "floor_t4": 9004,
          "floor_d1": 5003, "floor_d2": 5004, "floor_d3": 5009}
CLI = [sys.executable, "-c", "import sys; from placard_discovery.cli import main; sys.exit(main())"]


def _placards_beside_reachable_doors(w):
    """Every placard: on a wall (wall within 6 cm behind it, free in front), on the corridor
    side beside its door, the door reachable from the start from both sides."""
    reach = robot_reachable(w)
    doors = {d.name: d for d in w.doors}
    for p in w.placards:
        d = doors[p.door]
        assert p.text == d.room
        mid = (d.p1 + d.p2) / 2
        assert np.linalg.norm(p.centre[:2] - mid) < 1.8, p
        assert np.dot(p.centre[:2] - mid, d.corridor_normal) > -0.05, p
        behind = [c[:2] - p.normal[:2] * k for c in (p.corners()[0], p.centre, p.corners()[1])
                  for k in (0.02, 0.04, 0.06)]
        assert any(not w.is_free(*q) for q in behind), p
        assert w.is_free(*(p.centre[:2] + p.normal[:2] * 0.05)), p
        assert all(reachable_near(w, reach, q) for q in door_points(w, d)), d.name


def test_small_floor_is_seeded_and_well_formed():
    a = generate_floor("a", seed=4, scale=0.35)
    b = generate_floor("b", seed=4, scale=0.35)
    assert np.array_equal(a.grid, b.grid)
    assert [(p.text, tuple(p.centre)) for p in a.placards] == [(p.text, tuple(p.centre)) for p in b.placards]
    assert [tuple(d.centre) for d in a.distractors] == [tuple(d.centre) for d in b.distractors]
    assert a.start == b.start
    assert a.meta["generator"] == "floorplan.generate_floor" and a.meta["seed"] == 4
    assert a.meta["layout"] == LAYOUTS[4 % len(LAYOUTS)] and "ragged" in a.meta
    st = floor_stats(a)
    assert not st["unreachable_doors"]
    assert len(a.placards) >= 6 and len(a.distractors) >= len(a.placards) / 2
    _placards_beside_reachable_doors(a)
    c = generate_floor("c", seed=5, scale=0.35, ragged=False)
    assert c.grid.shape != a.grid.shape or not np.array_equal(c.grid, a.grid)
    # the drawn plan: axis-aligned doors with one placard each, numbered as the offices are
    assert all(np.abs(d.corridor_normal).max() == 1.0 for d in c.doors)
    assert {p.door for p in c.placards} == {d.name for d in c.doors if d.room}
    assert all(p.text.startswith(f"{c.meta['floor']}.") for p in c.placards)


def test_a_full_size_floor_regenerates_as_committed():
    w = generate_floor("floor_d1", seed=FLOORS["floor_d1"], role="development")
    c = load_world("floor_d1")
    assert np.array_equal(w.grid, c.grid)
    assert [p.text for p in w.placards] == [p.text for p in c.placards]
    assert np.allclose([p.centre for p in w.placards], [p.centre for p in c.placards], atol=1e-4)
    assert floor_stats(w)["reachable_m2"] >= 1500.0


@pytest.mark.parametrize("name", sorted(FLOORS))
def test_committed_floors(name):
    w = load_world(name)
    assert w.role == reserved_role(FLOORS[name]) == ("test" if "_t" in name else "development")
    assert w.meta["generator"] == "floorplan.generate_floor" and w.meta["seed"] == FLOORS[name]
    st = floor_stats(w)
    assert st["reachable_m2"] >= 1500.0, st
    assert 25 <= st["placards"] <= 45, st
    assert not st["unreachable_doors"], st
    assert {p.door for p in w.placards} == {d.name for d in w.doors if d.room}
    _placards_beside_reachable_doors(w)
    assert (WORLDS / f"{name}.walls.png").stat().st_size < 300_000


def test_committed_worlds_all_have_a_role():
    names = sorted(p.stem for p in WORLDS.glob("*.yaml"))
    assert {"gdc_2", "gdc_3ne", "gdc_4", "office_small", *FLOORS} <= set(names)
    roles = {n: load_world(n).role for n in names}
    assert all(r in ROLES for r in roles.values()), roles
    assert roles["gdc_4"] == "test" and roles["gdc_2"] == "training"
    assert roles["gdc_3ne"] == roles["office_small"] == "development"


@pytest.mark.parametrize("name", sorted(p.stem for p in WORLDS.glob("*.yaml")))
def test_no_wall_in_front_of_any_placard(name):
    """A placard's face is clear of the walls: no wall cell 1 mm in front of it anywhere
    across its width (on floors rotated against the grid, the steps of a wall's staircase
    of cells used to poke through placards and cut their text). Distractors are not held
    to it: gdc_4 has one paper sign overhanging a corner by a few millimetres."""
    from placard_discovery.world.placement import _occ
    w = load_world(name)
    for p in w.placards:
        n = np.asarray(p.normal[:2], float)
        t = np.array([-n[1], n[0]])
        c = np.asarray(p.centre[:2], float)
        for s in np.linspace(-p.width / 2, p.width / 2, 61):
            assert not _occ(w.grid, w.origin, w.resolution, *(c + t * s + n * 0.001)), (name, p.id, p.text)


def test_training_generator_refuses_a_test_world():
    from placard_discovery.training.frames import iter_dataset, training_worlds
    w = generate_floor("mine", seed=4, scale=0.35, role="test")
    with pytest.raises(ValueError, match="role is test"):
        next(iter_dataset([("mine", lambda: w)], [1], seed=0))
    with pytest.raises(ValueError, match="role is test"):
        next(iter_dataset([("gdc_4_copy", lambda: load_world("gdc_4"))], [1], seed=0))
    # the offices' seeds never fall on a reserved floor seed
    names = [n for n, _ in training_worlds(40, 0)]
    assert all(reserved_role(int(n.split("_")[1])) is None for n in names if n.startswith("office_"))


def test_cli_floor_plan_roles(tmp_path):
    out = tmp_path / "f.yaml"
    r = subprocess.run([*CLI, "world", "generate", "--floor-plan", "--seed", "9001",
                        "--role", "development", "--out", str(out)],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and "reserved for test" in r.stderr
    r = subprocess.run([*CLI, "world", "generate", "--floor-plan", "--seed", "4", "--scale", "0.35",
                        "--role", "training", "--out", str(out)],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    w = load_world(out)
    assert w.role == "training" and w.meta["seed"] == 4
    r = subprocess.run([*CLI, "world", "check", str(out)], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0 and "role training" in r.stdout and "m^2 reachable" in r.stdout
