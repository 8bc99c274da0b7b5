"""placard_discovery: find, localize and read door placards during frontier exploration.

The ROS-free core of the package. Algorithms live in the sub-packages (world, sim,
mapping, exploration, navigation, perception, discovery, evaluation) and in the C++
core ``placard_discovery._core``; ``placard_discovery.ros`` holds the message
conversions that the nodes in ``scripts/`` use.
"""

__version__ = "0.1.0"

# numpy's OpenBLAS starts one thread per core for every LAPACK call, a 4 x 4 inverse
# included; on a machine whose cores are busy (parallel trials, a ROS graph) those
# threads wait for each other: 7 ms per 4 x 4 inverse instead of 0.02 ms, 27 % of a
# trial's wall time. The stack's matrices are small, so one thread; set before numpy
# loads (the launch files set it for the nodes). A value the user set wins.
if "numpy" not in __import__("sys").modules:
    __import__("os").environ.setdefault("OPENBLAS_NUM_THREADS", "1")

# The compiled placard_discovery._core lies in the catkin devel (or install) space, beside
# this source package: catkin's generated __init__ joins the two, but a process that finds
# this source folder first on sys.path (a multiprocessing "spawn" worker inherits the
# path the generated __init__ changed) must join them itself.
__path__ = __import__("pkgutil").extend_path(__path__, __name__)
