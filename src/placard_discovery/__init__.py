"""placard_discovery: find, localize and read door placards during frontier exploration.

The ROS-free core of the package. Algorithms live in the sub-packages (world, sim,
mapping, exploration, navigation, perception, discovery, evaluation) and in the C++
core ``placard_discovery._core``; ``placard_discovery.ros`` holds the message
conversions that the nodes in ``scripts/`` use.
"""

__version__ = "0.1.0"
