"""Shared fixtures of the Python tests."""

import math

import numpy as np
import pytest


@pytest.fixture(scope="session")
def placard_view():
    """A freshly rendered 640 x 480 frame 1.6 m in front of office_small's first placard,
    turned 0.2 rad: (rgb, ground-truth placard boxes (K, 4))."""
    from placard_discovery.training.frames import label_frame
    from placard_discovery.sim import Simulator
    from placard_discovery.world import load_world
    world = load_world("office_small")
    p = world.placards[0]
    with Simulator(world, seed=11) as sim:
        x, y = p.centre[:2] + p.normal[:2] * 1.6
        yaw = math.atan2(-p.normal[1], -p.normal[0]) + 0.2
        frame = sim.render(mask=True, pose=(x, y, yaw))
        rows = [r for r in label_frame(sim, frame) if r[0] == 1]
    assert rows
    return frame.rgb, np.array([r[1:5] for r in rows], float)
