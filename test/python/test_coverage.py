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
