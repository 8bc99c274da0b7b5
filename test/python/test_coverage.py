"""Wall coverage: ray casting over the ground-truth grid."""

import math

import numpy as np
import pytest

from placard_discovery.evaluation.coverage import WallCoverage, wall_faces


def room():
    """A 4 x 4 m room (0.05 m cells), one-cell walls, with a pillar in it."""
    cells = np.full((82, 82), -1, dtype=np.int8)
    cells[1:81, 1:81] = 100
    cells[2:80, 2:80] = 0
    cells[38:44, 50:56] = 100    # pillar at x in [2.5, 2.8], y in [1.9, 2.2]
    return cells


def test_faces_are_the_walls_next_to_free_space():
    f = wall_faces(room())
    assert f[1, 40] and f[40, 80] and not f[0, 40] and not f[40, 40]
    assert f[38, 50] and not f[40, 52]       # pillar outline, not its inside


def test_coverage_grows_with_views_and_respects_occlusion():
    cells = room()
    cov = WallCoverage(cells, 0.05, (0.0, 0.0))
    # looking east from the room's west side: the pillar hides part of the east wall
    cov.observe(0.5, 2.05, 0.0)
    seen = cov.seen
    east = seen[:, 80]
    assert east[[20, 60]].all()                      # beside the pillar's shadow
    assert not east[38:44].any()                     # behind the pillar
    assert seen[38:44, 50].any()                     # the pillar's west face instead
    assert 0 < cov.passive < 0.5 and cov.active == 0.0
    # turning around covers more; an active view counts in active
    for yaw in (math.pi / 2, math.pi, -math.pi / 2):
        cov.observe(2.0, 1.0, yaw, active=(yaw == math.pi))
    assert cov.passive > 0.5
    assert 0 < cov.active < 1


def test_nothing_seen_closer_than_min_range():
    cov = WallCoverage(room(), 0.05, (0.0, 0.0), min_range_m=0.5)
    cov.observe(3.9, 2.0, 0.0)     # 0.15 m from the east wall
    assert cov.passive == 0.0


def test_ray_cast_agrees_with_the_rendered_depth():
    """The 2-D cast (usable from a pose alone, in both drivers) against the simulator's
    rendered ground truth of the same views."""
    from placard_discovery.sim import Simulator
    from placard_discovery.world import load_world

    world = load_world("office_small")
    sim = Simulator(world, seed=0)
    try:
        cov = WallCoverage(world.grid, world.resolution, world.origin)
        faces = cov.faces
        x, y, _ = world.start
        ious = []
        for yaw in np.linspace(-math.pi, math.pi, 6, endpoint=False):
            f = sim.render(pose=(x, y, yaw))
            rendered = {tuple(rc) for rc in sim.seen_wall_cells(f) if faces[rc[0], rc[1]]}
            T = f.T_map_camera
            cast = {divmod(int(i), faces.shape[1]) for i in
                    cov.visible(T[0, 3], T[1, 3], math.atan2(T[1, 2], T[0, 2]))}
            if rendered or cast:
                ious.append(len(rendered & cast) / len(rendered | cast))
        assert np.median(ious) > 0.6, ious
    finally:
        sim.close()


# ---------------------------------------------------------------- explored floor
def two_rooms():
    """Two 4 x 4 m rooms side by side (0.05 m cells), one-cell walls; the wall between
    them (x = 4.0-4.05 m) has a 1 m door at y in [0.5, 1.5]."""
    cells = np.full((82, 163), -1, dtype=np.int8)
    cells[1:81, 1:162] = 100
    cells[2:80, 2:80] = 0
    cells[2:80, 83:161] = 0
    cells[10:30, 80:83] = 0      # the door
    return cells


def turn_in_place(cov, x, y, steps=18):
    for yaw in np.linspace(-math.pi, math.pi, steps, endpoint=False):
        cov.observe(x, y, yaw)


def test_reachable_floor_keeps_the_clearance_and_the_start_component():
    from placard_discovery.evaluation.coverage import reachable_floor
    cells = room()
    reach = reachable_floor(cells, 0.05, (0.0, 0.0), (1.0, 1.0))
    # the room's free inside (0.1..3.9 m) less 0.27 m along the walls and round the pillar
    assert reach[40, 20] and not reach[40, 3] and not reach[3, 40]
    assert not reach[41, 48] and not reach[40, 53]        # beside / inside the pillar
    assert 10.0 < reach.sum() * 0.05 ** 2 < 3.4 ** 2
    # a closed-off room is not reachable from the other one
    cells2 = two_rooms()
    cells2[10:30, 80:83] = 100
    r2 = reachable_floor(cells2, 0.05, (0.0, 0.0), (2.0, 2.0))
    assert r2[40, 40] and not r2[40, 120]
    # a start too close to a wall takes the nearest reachable cell's component
    r3 = reachable_floor(cells, 0.05, (0.0, 0.0), (0.12, 2.0))
    assert (r3 == reach).all()


def test_turning_in_place_at_the_centre_sees_the_whole_small_room():
    from placard_discovery.evaluation.coverage import reachable_floor
    cells = np.full((62, 62), -1, dtype=np.int8)      # a 3 x 3 m room, no pillar
    cells[1:61, 1:61] = 100
    cells[2:60, 2:60] = 0
    reach = reachable_floor(cells, 0.05, (0.0, 0.0), (1.55, 1.55))
    cov = WallCoverage(cells, 0.05, (0.0, 0.0))
    turn_in_place(cov, 1.55, 1.55)
    e = cov.explored(reach)
    assert e["explored_fraction"] > 0.98, e
    assert e["reachable_m2"] == pytest.approx(reach.sum() * 0.0025)
    assert not cov.unseen(reach)[reach].mean() > 0.02


def test_facing_a_wall_sees_little_and_walls_block_rays():
    from placard_discovery.evaluation.coverage import reachable_floor
    cells = two_rooms()
    reach = reachable_floor(cells, 0.05, (0.0, 0.0), (2.0, 2.0))
    assert reach[40, 40] and reach[40, 120]               # the door joins the rooms
    # 0.5 m from the west wall, facing it: a thin wedge
    cov = WallCoverage(cells, 0.05, (0.0, 0.0))
    cov.observe(0.6, 2.0, math.pi)
    assert 0 < cov.explored(reach)["explored_fraction"] < 0.02
    # turning in the west room's centre: that room, and of the east one only what the
    # door lets through
    cov = WallCoverage(cells, 0.05, (0.0, 0.0))
    turn_in_place(cov, 2.0, 2.0)
    seen = cov.floor_seen & reach
    west, east = reach[:, :81], reach[:, 81:]
    assert seen[:, :81][west].mean() > 0.97
    assert seen[:, 81:][east].mean() < 0.25
    assert not seen[60:75, 90:150].any()                  # behind the wall, away from the door
    assert seen[15:25, 85:95].any()                       # through the door
    assert 0.5 < cov.explored(reach)["explored_fraction"] < 0.65


def test_floor_pass_does_not_change_the_wall_coverage():
    a = WallCoverage(room(), 0.05, (0.0, 0.0), floor=False)
    b = WallCoverage(room(), 0.05, (0.0, 0.0))
    for pose in ((0.5, 2.05, 0.0), (2.0, 1.0, 1.2), (3.0, 3.0, -2.5)):
        a.observe(*pose)
        b.observe(*pose)
    assert (a.seen == b.seen).all() and a.floor_seen is None and b.floor_seen.any()
