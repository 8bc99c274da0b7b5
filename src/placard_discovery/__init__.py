"""placard_discovery: find, localize and read door placards during frontier exploration.

The ROS-free core of the package. Algorithms live in the sub-packages (world, sim,
mapping, exploration, navigation, perception, discovery, evaluation) and in the C++
core ``placard_discovery._core``; ``placard_discovery.ros`` holds the message
conversions that the nodes in ``scripts/`` use.
"""

__version__ = "0.1.0"

# The compiled placard_discovery._core lies in the catkin devel (or install) space, beside
# this source package: catkin's generated __init__ joins the two, but a process that finds
# this source folder first on sys.path (a multiprocessing "spawn" worker inherits the
# path the generated __init__ changed) must join them itself.
__path__ = __import__("pkgutil").extend_path(__path__, __name__)
