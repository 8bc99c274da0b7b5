"""Go to a registered placard: the look-up rules, the pose in front of it, the arrival,
and a drive in the simulator on office_small's map (discovery.goto_placard, goto_runner)."""

import math
from types import SimpleNamespace

import numpy as np
import pytest

from placard_discovery import _core
from placard_discovery.discovery.goto_placard import arrived, costmap_free, edit_distance, lookup, stand_pose


def p(text, conf=0.9):
    return SimpleNamespace(text=text, text_confidence=conf)


MAP = [p("3.414A"), p("3.414B"), p("3.420", 0.8), p("3.420", 0.95), p("2.101C"), p("")]


def test_exact_then_the_room_number_then_one_edit():
    assert lookup(MAP, " 3.414b ").target.text == "3.414B" and lookup(MAP, "3.414B").how == "exact"
    two = lookup(MAP, "3.420")
    assert two.how == "exact" and two.target.text_confidence == 0.95        # one door read twice
    room = lookup(MAP, "3.414")
    assert room.how == "room" and room.target is None and [c.text for c in room.choices] == ["3.414A", "3.414B"]
    assert "say which" in room.describe()
    assert [c.text for c in lookup(MAP, "3.414C").choices] == ["3.414A", "3.414B"]
    assert lookup(MAP, "2.101").target.text == "2.101C"
    near = lookup(MAP, "2.10C")
    assert near.how == "near" and near.target.text == "2.101C"
    assert lookup(MAP, "5.999").how == "none" and lookup(MAP, "").how == "none"
    assert edit_distance("3.414B", "3.41B") == 1 and edit_distance("abc", "abc") == 0


def room_costmap():
    g = np.zeros((80, 120), np.int8)           # 6 x 4 m at 5 cm, walls all round
    g[0, :] = g[-1, :] = g[:, 0] = g[:, -1] = 100
    g[30:50, 20:23] = 100                      # a pillar 1 m in front of the west wall's placard
    return _core.inflate(_core.Grid2D(g, 0.05, 0.0, 0.0), _core.InflationParams(
        inscribed_radius=0.30, inflation_radius=0.9, cost_scaling_factor=5.0))


def test_the_pose_in_front_faces_the_placard_and_avoids_what_is_in_the_way():
    cm = room_costmap()
    vp = stand_pose((3.0, 3.98, 1.5), (0.0, -1.0, 0.0), costmap_free(cm))     # on the north wall
    assert vp.x == pytest.approx(3.0) and vp.y == pytest.approx(3.98 - 0.8) and vp.dist_m == pytest.approx(0.8)
    assert vp.yaw == pytest.approx(math.pi / 2)                                 # facing it
    blocked = stand_pose((0.02, 2.0, 1.5), (1.0, 0.0, 0.0), costmap_free(cm))  # the pillar in front
    assert blocked is not None and costmap_free(cm)(blocked.x, blocked.y)
    assert blocked.dist_m > 1.2 and blocked.angle_deg == 0.0                   # it looks past the pillar
    assert stand_pose((3.0, 3.98, 1.5), (0.0, 0.0, 1.0), costmap_free(cm)) is None   # not a wall's normal


def test_arrived_needs_both_position_and_heading():
    assert arrived((1.0, 1.0, 0.1), (1.1, 1.1, 0.0))
    assert not arrived((1.0, 1.0, 0.0), (1.2, 1.2, 0.0))
    assert not arrived((1.0, 1.0, 0.5), (1.0, 1.0, 0.0))
    assert arrived((1.0, 1.0, math.pi - 0.1), (1.0, 1.0, -math.pi + 0.1))


def test_goto_drives_to_a_placard_of_office_small_and_faces_it():
    from placard_discovery.discovery.goto_runner import goto_placard, inflated
    from placard_discovery.discovery.semantic_map import SemanticMap
    from placard_discovery.records import Observation
    from placard_discovery.sim.simulator import Simulator
    from placard_discovery.world.io import load_world
    world = load_world("office_small")
    smap = SemanticMap()
    for wp in world.placards:
        smap.add(Observation(text=wp.text, confidence=0.9, position=wp.centre, normal=wp.normal))
    grid = _core.Grid2D(np.ascontiguousarray(world.grid, np.int8), world.resolution, *world.origin)
    target = max(smap.placards, key=lambda q: math.dist(q.position[:2], world.start[:2]))
    sim = Simulator(world, seed=0)
    try:
        r = goto_placard(sim, inflated(grid), target)
    finally:
        sim.close()
    assert r["arrived"], r
    assert r["collisions"] == 0 and r["xy_err"] <= 0.2 and r["yaw_err_deg"] <= 15.0


def test_free_on_costmap_is_a_known_cheap_cell_of_the_map():
    from types import SimpleNamespace

    from placard_discovery.discovery.port import free_on_costmap
    cells = np.array([[0, 59, 60], [-1, 0, 100]], np.int8)
    view = SimpleNamespace(cells=cells, resolution=0.5, origin=(1.0, 2.0))
    assert free_on_costmap(view, 1.1, 2.1, 60) and free_on_costmap(view, 1.6, 2.1, 60)
    assert not free_on_costmap(view, 2.1, 2.1, 60)        # cost 60: not below the threshold
    assert not free_on_costmap(view, 1.1, 2.6, 60)        # unknown
    assert not free_on_costmap(view, 0.9, 2.1, 60) and not free_on_costmap(view, 2.6, 2.1, 60)
    assert not free_on_costmap(view, float("nan"), 2.1, 60) and not free_on_costmap(None, 1.1, 2.1, 60)
