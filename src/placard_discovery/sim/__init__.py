"""MuJoCo simulator: kinematic diff-drive robot, Kinect-like RGB-D camera, ground truth.

``Simulator(world, seed=...)``: ``step(dt, v, omega)``, ``render(mask=False) -> Frame``,
``pose``, ``time``, ``collisions``, ``visible_signs(frame)``.
"""

from placard_discovery.sim.simulator import CameraConfig, Frame, RobotConfig, Simulator

__all__ = ["Simulator", "Frame", "CameraConfig", "RobotConfig"]
